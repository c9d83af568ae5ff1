"""rotoraero: aeroelastic stability and response of hingeless helicopter rotor blades in
forward flight (Celi & Friedmann, AIAA J. 1988), from Python.

The same C++ library as the `rotoraero` command (no second implementation): load_case,
modes, trim, analyze and sweep return objects with numpy fields and a to_dict() equal to
the CLI's JSON; sweep(..., client=dask.distributed.Client(...)) distributes the points
over a Dask cluster. Quantities are nondimensional (R, 1/Omega, m0): frequencies and
characteristic exponents per rev. See docs/python.md."""

from ._api import (Analysis, Case, InputError, Modes, RotoraeroWarning, Trim, analyze,
                   case_from_text, load_case, modes, trim)
from ._sweep import SweepPoint, SweepResult, evaluate_point, sweep, sweep_spec

__version__ = "0.1.0"

__all__ = ["Analysis", "Case", "InputError", "Modes", "RotoraeroWarning", "SweepPoint",
           "SweepResult", "Trim", "analyze", "case_from_text", "evaluate_point",
           "load_case", "modes", "sweep", "sweep_spec", "trim"]
