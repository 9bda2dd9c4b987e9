#!/usr/bin/env python3
"""stripview.write before and after a change, in one run (BENCHMARKS.md, "The Python package"):
1000 frames x 1000 plates (68 MB), each write in a process of its own, the two packages
alternating (ABAB), the median of each, their ratio, and whether they wrote the same bytes.

    python3 bench/python/bench_write_ab.py BEFORE AFTER [--rounds 4] [--dir /tmp/stripview-ab]

BEFORE, AFTER: folders holding a built `stripview` package (e.g. a copy of build/python from
each commit).
"""
import argparse
import os
import statistics
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("before")
ap.add_argument("after")
ap.add_argument("--rounds", type=int, default=4)
ap.add_argument("--dir", default="/tmp/stripview-ab")
a = ap.parse_args()
os.makedirs(a.dir, exist_ok=True)
one = r'''
import os, sys, time, numpy as np, stripview
frames, plates = 1000, 1000
plate = {"name": "p", "pitch": 0.0087, "length": 0.0137, "height": 0.006, "thickness": 0.0014,
         "window_length": 0.0104, "window_height": 0.003}
k = np.zeros((frames, plates, 10)); x = np.arange(plates) * plate["pitch"]
k[:, :, 0], k[:, :, 3] = x, x + plate["pitch"]
field = np.ones((frames, plates, 4)); times = np.arange(frames) * 1e-3
t0 = time.perf_counter()
stripview.write(sys.argv[1], times, [plate], np.zeros(plates, dtype=int), k, [("stress", "MPa", field)])
print(time.perf_counter() - t0)
'''
t = {"before": [], "after": []}
out = {v: os.path.join(a.dir, v + ".svr") for v in t}
for _ in range(a.rounds):
    for v in t:
        env = {**os.environ, "PYTHONPATH": os.path.abspath(getattr(a, v))}
        took = subprocess.run([sys.executable, "-c", one, out[v]], env=env, capture_output=True, text=True, check=True)
        t[v].append(float(took.stdout))
size = os.path.getsize(out["after"])
for v in t:
    m = statistics.median(t[v])
    print(f"{v}: {', '.join(f'{x:.3f}' for x in t[v])} s, median {m:.3f} s ({size / 1e6 / m:.0f} MB/s)")
print(f"after / before: {statistics.median(t['after']) / statistics.median(t['before']):.2f}")
with open(out["before"], "rb") as f, open(out["after"], "rb") as g:
    print("the same bytes:", f.read() == g.read())
