"""A Monte Carlo over blade properties on a local Dask cluster: the centre of mass
offset x_I ~ U(-0.05, 0.05) chords and the mass radius of gyration k_m2 ~ U(0.02, 0.03) R
of the stiff in-plane blade (blade.x_I, blade.km2), each sample one analysis at mu on a
worker, and the distribution of the least-damped lag exponent (largest real part of
the modes of type lag; --mode lag1 for one mode).

    /usr/bin/python3 examples/python/montecarlo.py [--samples 200] [--workers 2]
        [--mu 0.3] [--modes 6] [--seed 1] [-o out/montecarlo]

Each sample's case travels to its worker as data (its text and overrides): the workers
need rotoraero importable, not the case file. Writes OUT/montecarlo.csv (x_I, km2, the
least-damped lag exponent, its mode, failure) and, with matplotlib, OUT/montecarlo.png.
Samples are independent configurations, not a grid, so this uses Client.map over
analyses rather than rotoraero.sweep."""

import argparse
import csv
import math
import sys
import time
from pathlib import Path

import numpy as np
import rotoraero

ROOT = Path(__file__).resolve().parents[2]


def least_damped_lag(case: rotoraero.Case, mu: float, mode: str = "") -> tuple:
    """(real part per rev, label, failure) of the least-damped lag mode at mu (or of the
    mode labelled `mode`)."""
    a = rotoraero.analyze(case, mu=mu)
    if not a.ok:
        return math.nan, "", a.failure
    lags = [m for m in a.modes if (m.label == mode if mode else m.type == "lag")]
    if not lags:
        return math.nan, "", "no lag mode labelled"
    m = max(lags, key=lambda m: m.zeta)
    return m.zeta, m.label, ""


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--samples", type=int, default=200)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--mu", type=float, default=0.3)
    ap.add_argument("--modes", type=int, default=6, help="solution.modes (the paper's 6)")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--mode", default="", help="a mode label (lag1) instead of the least-damped lag mode")
    ap.add_argument("-o", "--output", default="out/montecarlo")
    args = ap.parse_args()

    rng = np.random.default_rng(args.seed)
    x_i = rng.uniform(-0.05, 0.05, args.samples)
    km2 = rng.uniform(0.02, 0.03, args.samples)
    base = rotoraero.load_case(ROOT / "cases" / "stiff-inplane.toml",
                               {"solution.modes": args.modes})
    # Validated here, before any work: a bad value is an InputError now.
    cases = [base.with_overrides({"blade.x_I": float(x), "blade.km2": float(k)})
             for x, k in zip(x_i, km2)]

    from distributed import Client, LocalCluster

    t0 = time.perf_counter()
    with LocalCluster(n_workers=args.workers, threads_per_worker=1,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        futures = client.map(least_damped_lag, cases, [args.mu] * len(cases),
                             [args.mode] * len(cases), pure=False)
        results = []
        for f in futures:
            try:
                results.append(f.result())
            except Exception as e:  # a worker lost: the sample fails, the others stay
                results.append((math.nan, "", f"dask: {type(e).__name__}: {e}"))
    seconds = time.perf_counter() - t0

    out = Path(args.output)
    out.mkdir(parents=True, exist_ok=True)
    with open(out / "montecarlo.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["x_I", "km2", "lag_real", "mode", "failure"])
        for x, k, (z, label, why) in zip(x_i, km2, results):
            w.writerow([repr(float(x)), repr(float(k)), repr(z), label, why])
    zeta = np.array([z for z, _, _ in results])
    ok = np.isfinite(zeta)
    print(f"{args.samples} samples on {args.workers} workers in {seconds:.1f} s, "
          f"{int((~ok).sum())} failed; wrote {out / 'montecarlo.csv'}")
    if ok.any():
        q = np.percentile(zeta[ok], [0, 5, 50, 95, 100])
        print("least-damped lag exponent, real part per rev: min {:.5f}  5% {:.5f}  "
              "median {:.5f}  95% {:.5f}  max {:.5f}; unstable in {} of {}".format(
                  *q, int((zeta[ok] >= 0).sum()), int(ok.sum())))
        try:
            import matplotlib

            matplotlib.use("Agg")
            import matplotlib.pyplot as plt
        except ImportError:
            print("matplotlib not installed: CSV only (apt-get install python3-matplotlib)")
        else:
            fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
            ax1.hist(zeta[ok], bins=max(5, int(ok.sum()) // 10))
            ax1.set_xlabel("least-damped lag exponent, real part per rev")
            ax1.set_ylabel("samples")
            s = ax2.scatter(x_i[ok], km2[ok], c=zeta[ok])
            ax2.set_xlabel("x_I, chords")
            ax2.set_ylabel("k_m2 / R")
            fig.colorbar(s, ax=ax2, label="real part per rev")
            fig.suptitle(f"Stiff in-plane blade, mu = {args.mu:g}, {args.modes} modes")
            fig.tight_layout()
            fig.savefig(out / "montecarlo.png", dpi=120)
            print(f"wrote {out / 'montecarlo.png'}")
    return 0 if ok.all() else 1


if __name__ == "__main__":
    sys.exit(main())
