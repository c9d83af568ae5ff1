"""Celi & Friedmann (1988), Fig. 4, from Python: the real part of the first lag
exponent of the stiff in-plane blade against advance ratio, for the centre of mass at
x_I = -0.05, 0 and +0.05 chords (the paper's six coupled modes, as `rotoraero paper`).

    /usr/bin/python3 examples/python/fig4.py [--mu 0:0.5:0.05] [--dask N] [-o out/fig4-py]

Writes OUT/fig4.csv (mu, x_I, real part of lag1 per rev) and, if matplotlib is
installed, OUT/fig4.png. --dask N runs the points on a local Dask cluster of N workers
instead of the C++ threads; --mu 0:0.5:0.25 for a quick run (CI)."""

import argparse
import csv
import math
import os
import sys
from pathlib import Path

import rotoraero

ROOT = Path(__file__).resolve().parents[2]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--mu", default="0:0.5:0.05", help="advance ratios (start:stop:step or a,b,c)")
    ap.add_argument("--dask", type=int, default=0, metavar="N",
                    help="run on a local Dask cluster of N worker processes")
    ap.add_argument("-o", "--output", default="out/fig4-py", help="output directory")
    args = ap.parse_args()

    case = rotoraero.load_case(ROOT / "cases" / "stiff-inplane.toml", {"solution.modes": 6})
    vary = {"blade.x_I": [-0.05, 0.0, 0.05]}
    if args.dask:
        from distributed import Client, LocalCluster

        with LocalCluster(n_workers=args.dask, threads_per_worker=1,
                          dashboard_address=None) as cluster, Client(cluster) as client:
            r = rotoraero.sweep(case, mu=args.mu, vary=vary, client=client)
    else:
        r = rotoraero.sweep(case, mu=args.mu, vary=vary)
    print(f"{len(r)} points in {r.seconds:.1f} s, {r.failed} failed")

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    rows = []
    for p in r:
        a = p.analysis
        zeta = a.exponent("lag1").real if p.ok and "lag1" in a.labels else math.nan
        rows.append((p.mu, p.values["blade.x_I"], zeta))
    with open(out / "fig4.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["mu", "x_I", "lag1_real"])
        w.writerows((repr(m), repr(x), repr(z)) for m, x, z in rows)
    print(f"wrote {out / 'fig4.csv'}")

    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not installed: CSV only (apt-get install python3-matplotlib)")
        return 1 if r.failed else 0
    fig, ax = plt.subplots(figsize=(6, 4))
    for x in vary["blade.x_I"]:
        line = [(m, z) for m, xi, z in rows if xi == x]
        ax.plot([m for m, _ in line], [z for _, z in line], marker="o", label=f"x_I = {x:g} c")
    ax.axhline(0.0, color="grey", lw=0.5)
    ax.set_xlabel("advance ratio mu")
    ax.set_ylabel("real part of lag1 exponent, per rev")
    ax.set_title("Stiff in-plane blade, first lag mode (Celi & Friedmann Fig. 4)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(out / "fig4.png", dpi=120)
    print(f"wrote {out / 'fig4.png'}")
    return 1 if r.failed else 0


if __name__ == "__main__":
    sys.exit(main())
