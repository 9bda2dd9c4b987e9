#!/usr/bin/env python3
"""Times of the Python package (BENCHMARKS.md, "The Python package"): stripview.write of a
68 MB run against a raw write of as many bytes, stripview.open of a ~1 GB run, and
stripview.render against `stripview render` of the same picture.

    PYTHONPATH=build/python python3 bench/python/bench_python.py [--rounds 3] [--dir /tmp/pybench]
"""
import argparse
import os
import subprocess
import time

import numpy as np

import stripview

ap = argparse.ArgumentParser()
ap.add_argument("--rounds", type=int, default=3)
ap.add_argument("--dir", default="/tmp/stripview-pybench")
ap.add_argument("--bin", default=os.environ.get("STRIPVIEW_BIN", "build/stripview"))
a = ap.parse_args()
os.makedirs(a.dir, exist_ok=True)
path = lambda name: os.path.join(a.dir, name)  # noqa: E731

frames, plates = 1000, 1000
plate = {"name": "p", "pitch": 0.0087, "length": 0.0137, "height": 0.006, "thickness": 0.0014,
         "window_length": 0.0104, "window_height": 0.003}
k = np.zeros((frames, plates, 10))
x = np.arange(plates) * plate["pitch"]
k[:, :, 0], k[:, :, 3] = x, x + plate["pitch"]
field = np.ones((frames, plates, 4))
times = np.arange(frames) * 1e-3
for _ in range(a.rounds):
    t0 = time.perf_counter()
    stripview.write(path("w.svr"), times, [plate], np.zeros(plates, dtype=int), k, [("stress", "MPa", field)])
    t1 = time.perf_counter()
    size = os.path.getsize(path("w.svr"))
    raw = np.random.bytes(size)
    t2 = time.perf_counter()
    with open(path("raw.bin"), "wb") as f:
        f.write(raw)
        f.flush()
        os.fsync(f.fileno())
    t3 = time.perf_counter()
    print(f"write {size / 1e6:.1f} MB: stripview.write {t1 - t0:.3f} s ({size / 1e6 / (t1 - t0):.0f} MB/s), "
          f"raw write + fsync {t3 - t2:.3f} s ({size / 1e6 / (t3 - t2):.0f} MB/s)")

big = path("big.svr")
if not os.path.exists(big):
    subprocess.run([a.bin, "demo", "--frames", "9300", "--duration", "155", "-o", big], check=True)
for _ in range(a.rounds):
    t0 = time.perf_counter()
    run = stripview.open(big)
    t1 = time.perf_counter()
    print(f"open {os.path.getsize(big) / 1e9:.2f} GB ({run.frame_count} frames): {1e3 * (t1 - t0):.1f} ms")

demo = path("demo.svr")
subprocess.run([a.bin, "demo", "-o", demo], check=True, capture_output=True)
for _ in range(a.rounds):
    t0 = time.perf_counter()
    stripview.render(demo, "time=0.5", 1280, 720)
    t1 = time.perf_counter()
    subprocess.run([a.bin, "render", demo, "--time", "0.5", "-o", path("r.png")], check=True)
    t2 = time.perf_counter()
    print(f"render 1280x720: stripview.render {t1 - t0:.2f} s, stripview render (a process, PNG written) {t2 - t1:.2f} s")
