#!/usr/bin/python3
"""Wall times of the Python package against the CLI (docs/python.md, "Cost"): one
analysis through rotoraero.analyze in a running interpreter against `rotoraero analyze
--format json` (a process: start, case read, the same analysis, JSON), and one sweep as
the C++ threaded sweep and on a local Dask cluster of 1 and 2 worker processes.

    PYTHONPATH=build/python /usr/bin/python3 scripts/python-timing.py [--repeat 5]

Wall times on a shared machine are noisy: the median of --repeat runs is printed, with
the spread. This is a measurement script, not a test."""

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

import rotoraero

ROOT = Path(__file__).resolve().parents[1]
CASE = ROOT / "cases" / "stiff-inplane.toml"
BINARY = ROOT / "build" / "apps" / "rotoraero"


def timed(fn, repeat):
    t = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        t.append(time.perf_counter() - t0)
    return statistics.median(t), min(t), max(t)


def show(name, m):
    print(f"  {name:<46} {m[0] * 1e3:9.1f} ms  (min {m[1] * 1e3:.1f}, max {m[2] * 1e3:.1f})")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--modes", type=int, default=6)
    args = ap.parse_args()
    sets = {"solution.modes": args.modes}
    case = rotoraero.load_case(CASE, sets)
    print(f"one analysis, stiff in-plane, mu = 0.3, {args.modes} modes, median of {args.repeat}:")
    cli = [str(BINARY), "analyze", str(CASE), "--set", f"solution.modes={args.modes}",
           "--mu", "0.3", "--format", "json"]
    show("CLI: rotoraero analyze --format json",
         timed(lambda: subprocess.run(cli, check=True, capture_output=True), args.repeat))
    show("Python: rotoraero.analyze(case, mu=0.3)",
         timed(lambda: rotoraero.analyze(case, mu=0.3), args.repeat))
    show("Python: analyze + to_dict()",
         timed(lambda: rotoraero.analyze(case, mu=0.3).to_dict(), args.repeat))
    show("Python: load_case + analyze + to_dict()",
         timed(lambda: rotoraero.analyze(rotoraero.load_case(CASE, sets), mu=0.3).to_dict(),
               args.repeat))
    a = rotoraero.analyze(case, mu=0.3)
    show("Python: to_dict() alone", timed(a.to_dict, args.repeat))

    mu = "0.05:0.4:0.05"
    vary = {"blade.x_I": [-0.05, 0.0]}
    print(f"sweep of 16 points (mu {mu} x 2 x_I), median of {max(1, args.repeat // 2)}:")
    rep = max(1, args.repeat // 2)
    for jobs in (1, 2):
        show(f"C++ threaded sweep, jobs = {jobs}",
             timed(lambda: rotoraero.sweep(case, mu=mu, vary=vary, jobs=jobs), rep))
    from distributed import Client, LocalCluster

    for workers in (1, 2):
        with LocalCluster(n_workers=workers, threads_per_worker=1, dashboard_address=None,
                          silence_logs=40) as cluster, Client(cluster) as client:
            rotoraero.sweep(case, mu=0.1, client=client)  # workers import rotoraero
            show(f"Dask sweep, {workers} worker(s) x 1 thread",
                 timed(lambda: rotoraero.sweep(case, mu=mu, vary=vary, client=client), rep))
    return 0


if __name__ == "__main__":
    sys.exit(main())
