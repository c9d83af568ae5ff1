"""Parameter sweeps: the C++ threaded sweep, or its points distributed over the workers
of a dask.distributed Client (docs/python.md). Both give the same results, bit for bit,
timing fields aside: the points are evaluated by the same C++ (study/sweep.h), their
results travel as bytes (study/sweep_transport.h) and the MAC cross-check along mu and
the files are done afterwards by the same C++ as the CLI's."""

from __future__ import annotations

import json
import os
import time
import uuid
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core
from ._api import Analysis, Case, _as_case, _value_text, _warn

Values = Union[str, float, Sequence[float], np.ndarray]


def _values_text(values: Values) -> str:
    """The CLI's range text: "start:stop:step" as given, or "a,b,c"."""
    if isinstance(values, str):
        return values
    v = np.atleast_1d(np.asarray(values, dtype=float))
    return ",".join(_value_text(float(x)) for x in v)


def sweep_spec(mu: Optional[Values] = None,
               vary: Optional[Mapping[str, Values]] = None) -> _core.SweepSpec:
    """The points of a sweep, as the CLI's --mu and --vary (io/sweep_spec.h): every
    combination, mu innermost. Raises InputError (messages name --mu, --vary)."""
    return _core.SweepSpec(None if mu is None else _values_text(mu),
                           [f"{k}={_values_text(v)}" for k, v in (vary or {}).items()])


class SweepPoint:
    """One point: index, label ("mu=0.3 x_I=-0.05"), values of the varied keys, mu,
    seconds (wall time of its analysis) and its Analysis (see rotoraero.Analysis; the
    periodic response interpolant is not kept on points of a Dask sweep)."""

    def __init__(self, t: tuple):
        self.index: int = t[0]
        self.label: str = t[1]
        self.values: dict[str, float] = dict(t[2])
        self.seconds: float = t[3]
        self.analysis = Analysis(t[4])
        self.mu: float = self.analysis.mu
        self.ok: bool = self.analysis.ok
        self.failure: str = self.analysis.failure

    def __repr__(self) -> str:
        return f"<rotoraero.SweepPoint {self.index} {self.label} {'ok' if self.ok else 'FAILED'}>"


class SweepResult:
    """The points of a sweep in order (first varied key outermost, mu innermost), the
    number that failed, the workers' threads (jobs) and wall time; to_dict() is the
    CLI's results.json; write(dir) writes the CLI's files."""

    def __init__(self, core: _core.Sweep, files: Optional[list[str]] = None):
        self._core = core
        self.points: list[SweepPoint] = [SweepPoint(core.point(i)) for i in range(len(core))]
        self.failed: int = core.failed
        self.jobs: int = core.jobs
        self.seconds: float = core.seconds
        self.files: list[str] = files or []

    def to_dict(self) -> dict[str, Any]:
        """The document of results.json (`rotoraero sweep --format json`)."""
        return json.loads(self._core.json())

    def summary(self) -> str:
        """The CLI's table: one line per point."""
        return self._core.summary()

    def write(self, output: Union[str, os.PathLike], plots: bool = True,
              tip_mu: Optional[float] = None) -> list[str]:
        """Writes results.csv, points.csv, tip_response.csv, results.json and the plots
        into `output` (the CLI's sweep files); returns the paths written."""
        files, warning = self._core.write(os.fspath(output), bool(plots), tip_mu)
        _warn(warning)
        self.files = files
        return files

    def __len__(self) -> int:
        return len(self.points)

    def __getitem__(self, i: int) -> SweepPoint:
        return self.points[i]

    def __repr__(self) -> str:
        return (f"<rotoraero.SweepResult {len(self.points)} points, {self.failed} failed, "
                f"{self.seconds:.1f} s>")


def evaluate_point(source: tuple[str, str, list[str]], overrides: list[str], index: int,
                   tip_points: int) -> bytes:
    """The work of one sweep point on a Dask worker: its case from `source` (text, path,
    overrides: nothing read from disk), structure and analysis; the result as bytes.
    The GIL is released while it runs."""
    text, path, sets = source
    return _core.evaluate_point(text, path, list(sets), list(overrides), int(index),
                                int(tip_points))


def _dask_sweep(case: Case, spec: _core.SweepSpec, client: Any, track: bool,
                tip_points: int, evaluate: Callable[..., bytes]) -> _core.Sweep:
    from distributed import as_completed

    t0 = time.perf_counter()
    plan, warning = _core.prepare_sweep(case._core, spec)  # every point validated first
    _warn(warning)
    source = (case.text, case.path, case.overrides)
    tag = uuid.uuid4().hex[:8]
    futures = []
    index = {}
    for i in range(len(plan)):
        f = client.submit(evaluate, source, plan.overrides(i), i, tip_points,
                          key=f"rotoraero-point-{tag}-{i}", pure=False)
        futures.append(f)
        index[f.key] = i
    # A point whose task raised or whose workers died (distributed's KilledWorker after
    # its allowed failures) is a failed point; the others are kept.
    for f in as_completed(futures):
        i = index[f.key]
        try:
            plan.set_point(i, f.result())
        except Exception as e:  # noqa: BLE001 - any failure of the task fails its point
            plan.fail_point(i, f"dask: {type(e).__name__}: {e}")
        f.release()
    jobs = sum(client.nthreads().values())
    return plan.finish(track, jobs, time.perf_counter() - t0)


def sweep(case: Union[Case, str, os.PathLike], mu: Optional[Values] = None,
          vary: Optional[Mapping[str, Values]] = None, jobs: int = 0, client: Any = None,
          output: Union[str, os.PathLike, None] = None, track: bool = True,
          plots: bool = True, tip_mu: Optional[float] = None, tip_points: int = 73,
          evaluate: Optional[Callable[..., bytes]] = None) -> SweepResult:
    """Analyses every combination of advance ratio and varied case keys, as `rotoraero
    sweep`.

    mu: advance ratios, "0:0.5:0.05", a number or a sequence (default: the case's);
    vary: {"blade.x_I": [-0.05, 0, 0.05]} or {"blade.x_I": "-0.05:0.05:0.05"}; jobs:
    threads of the C++ sweep (0: all cores); client: a dask.distributed Client, whose
    workers then evaluate the points (the case travels as its text, the workers need
    rotoraero importable); output: directory for the CLI's files (results.csv,
    points.csv, tip_response.csv, results.json, plots unless plots is False); track:
    the MAC cross-check of the labels along mu; evaluate: with a client, replaces
    evaluate_point on the workers (same arguments, returns its bytes; for wrapping it).

    Every point's case is loaded and validated first (InputError, nothing computed). A
    point whose analysis fails, whose task raises or whose worker dies is kept as failed
    with the reason; the others are not lost. Results equal the threaded sweep's bit for
    bit, timing fields (seconds, phase_seconds, jobs) aside."""
    c = _as_case(case)
    spec = sweep_spec(mu, vary)
    if output is not None:
        _core.check_output_directory(os.fspath(output))
    if client is None:
        if evaluate is not None:
            raise ValueError("evaluate: only with a Dask client")
        core, warning = _core.run_sweep(c._core, spec, int(jobs), bool(track), int(tip_points))
        _warn(warning)
    else:
        core = _dask_sweep(c, spec, client, bool(track), int(tip_points),
                           evaluate or evaluate_point)
    result = SweepResult(core)
    if output is not None:
        result.write(output, plots=plots, tip_mu=tip_mu)
    return result
