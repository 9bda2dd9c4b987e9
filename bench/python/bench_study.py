#!/usr/bin/env python3
"""Times of a parameter study (BENCHMARKS.md, "Parameter studies"): 20 demo variants (10
tensions x 2 misalignments, 300 links x 8 plates, 60 frames: 14 MB each) read by
`stripview study` serial and on 2 jobs, by stripview.study here and on a Dask LocalCluster of
2 worker processes; the tables compared.

    PYTHONPATH=build/python python3 bench/python/bench_study.py [--rounds 3] [--dir /tmp/study-bench]
"""
import argparse
import json
import os
import subprocess
import time

import stripview


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--dir", default="/tmp/stripview-study-bench")
    ap.add_argument("--bin", default=os.environ.get("STRIPVIEW_BIN", "build/stripview"))
    a = ap.parse_args()
    runs = os.path.join(a.dir, "runs")
    os.makedirs(runs, exist_ok=True)
    for t in range(10):
        for m in (0, 1e-3):
            out = os.path.join(runs, f"t{600 + 300 * t}_m{m:g}.svr")
            if not os.path.exists(out):
                subprocess.run([a.bin, "demo", "--links", "300", "--across", "8", "--frames", "60", "--no-pins",
                                "--no-pulleys", "--tension", str(600 + 300 * t), "--misalignment", str(m), "-o", out],
                               check=True)
    size = sum(os.path.getsize(os.path.join(runs, n)) for n in os.listdir(runs))


    def best(f):
        times = []
        for _ in range(a.rounds):
            t0 = time.perf_counter()
            r = f()
            times.append(time.perf_counter() - t0)
        return min(times), max(times), r


    def cli(jobs):
        out = os.path.join(a.dir, f"study{jobs}.json")
        subprocess.run([a.bin, "study", runs, "--jobs", str(jobs), "-o", out], check=True)
        return json.load(open(out))


    print(f"20 runs, {size / 1e6:.0f} MB, {os.cpu_count()} cores")
    results = {}
    for name, f in [("stripview study --jobs 1", lambda: cli(1)), ("stripview study --jobs 2", lambda: cli(2)),
                    ("stripview.study, serial", lambda: stripview.study(runs))]:
        lo, hi, results[name] = best(f)
        print(f"{name}: {lo:.3f}-{hi:.3f} s")
    import distributed  # only for the cluster's row

    t0 = time.perf_counter()
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c, \
            distributed.Client(c) as client:
        start = time.perf_counter() - t0
        lo, hi, results["dask"] = best(lambda: stripview.study(runs, client=client))
        print(f"stripview.study on a LocalCluster of 2 workers: {lo:.3f}-{hi:.3f} s (cluster start {start:.2f} s)")
    ref = results["stripview study --jobs 1"]
    print("tables identical:", all(r == ref for r in results.values()))


if __name__ == "__main__":  # the cluster's workers are spawned: they import this file
    main()
