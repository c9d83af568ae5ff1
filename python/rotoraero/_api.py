"""Cases, modes, trim and analysis: thin wrappers over rotoraero._core (the C++ library
the CLI runs), with numpy fields. Quantities are nondimensional as in Celi & Friedmann
(1988): lengths by the rotor radius R, time by 1/Omega (frequencies and exponents per
rev), mass per length by m0; angles are in degrees where a name ends in _deg, radians
otherwise."""

from __future__ import annotations

import json
import os
import warnings
from typing import Any, Mapping, Optional, Sequence, Union

import numpy as np

from . import _core

InputError = _core.InputError

OverrideValue = Union[float, int, bool, str, Sequence[float]]
Overrides = Union[Mapping[str, OverrideValue], Sequence[str], None]


class RotoraeroWarning(UserWarning):
    """A warning of the library (the CLI prints it as 'rotoraero: warning: ...')."""


def _warn(text: str) -> None:
    """Each line of `text` as a RotoraeroWarning."""
    for line in text.splitlines():
        warnings.warn(line, RotoraeroWarning, stacklevel=3)


def _value_text(value: OverrideValue) -> str:
    """The TOML text of an override value, as the CLI's --set KEY=VALUE takes it."""
    if isinstance(value, (bool, np.bool_)):
        return "true" if value else "false"
    if isinstance(value, (int, np.integer)):
        return str(int(value))
    if isinstance(value, (float, np.floating)):
        return _core.format_value(float(value))
    if isinstance(value, str):
        return value
    if isinstance(value, (list, tuple, np.ndarray)):
        return "[" + ", ".join(_value_text(v) for v in value) + "]"
    raise TypeError(f"override value {value!r}: expected a number, bool, string or list")


def _override_texts(overrides: Overrides) -> list[str]:
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        return [f"{k}={_value_text(v)}" for k, v in overrides.items()]
    if isinstance(overrides, str):
        return [overrides]
    return [str(o) for o in overrides]


class Case:
    """A validated case (docs/case-file.md) and its source: the file's text, its path
    (which names it in messages) and the overrides. It pickles as that source, so it
    travels to other processes as data, not as a path that must exist there."""

    def __init__(self, core: _core.Case):
        self._core = core

    @property
    def name(self) -> str:
        """[case] name, or the file's stem."""
        return self._core.name

    @property
    def description(self) -> str:
        return self._core.description

    @property
    def path(self) -> str:
        """The case file's path (names the case in messages)."""
        return self._core.path

    @property
    def text(self) -> str:
        """The case file's text, as read."""
        return self._core.text

    @property
    def overrides(self) -> list[str]:
        """The overrides applied, as "section.key=value" (the CLI's --set)."""
        return list(self._core.sets)

    @property
    def mu(self) -> float:
        """flight.mu, the advance ratio of the case."""
        return self._core.mu

    @property
    def model(self) -> str:
        """'elastic-blade' or 'rigid-flap' ([model] type)."""
        return self._core.model

    def with_overrides(self, overrides: Overrides) -> "Case":
        """The case with more overrides (applied after this case's), validated."""
        return Case(_core.case_from_text(self.text, self.path,
                                         self.overrides + _override_texts(overrides)))

    def __reduce__(self):
        return (_case_from_source, (self.text, self.path, self.overrides))

    def __repr__(self) -> str:
        return f"<rotoraero.Case {self.name!r} from {self.path!r}>"


def _case_from_source(text: str, path: str, overrides: list[str]) -> Case:
    return Case(_core.case_from_text(text, path, overrides))


def load_case(path: Union[str, os.PathLike], overrides: Overrides = None) -> Case:
    """Reads and validates a TOML case file, as the CLI does.

    overrides: {"blade.x_I": -0.05, "solution.modes": 6} or ["blade.x_I=-0.05"], the
    CLI's --set KEY=VALUE (values in TOML syntax; enum and string values may be
    unquoted). Raises rotoraero.InputError (a ValueError) with the CLI's one-line message
    and .where ("file:line" or "--set"), .key ("blade.x_I") and .message."""
    return Case(_core.load_case(os.fspath(path), _override_texts(overrides)))


def case_from_text(text: str, name: str = "<text>", overrides: Overrides = None) -> Case:
    """A case from TOML text; `name` names it in messages (its stem is the default case
    name)."""
    return Case(_core.case_from_text(text, name, _override_texts(overrides)))


def _as_case(case: Union[Case, str, os.PathLike]) -> Case:
    return case if isinstance(case, Case) else load_case(case)


class Modes:
    """Rotating natural modes of the blade (the `modes` command).

    frequencies: (n,) per rev; labels, types: "flap1", "flap"; energy: (n, 3) strain
    energy fractions (flap, lag, torsion); x: (m,) stations (element nodes and
    mid-elements) as fractions of R; flap, lag: (n, m) mass-normalized displacements w/R,
    v/R; torsion_rad: (n, m) elastic twist, rad."""

    def __init__(self, core: _core.Modes):
        self._json = core.json
        d = json.loads(self._json)
        self.collective_deg: float = d["collective_deg"]
        self.uncoupled: bool = d["uncoupled"]
        modes = d["modes"]
        self.labels: list[str] = [m["label"] for m in modes]
        self.types: list[str] = [m["type"] for m in modes]
        self.frequencies = np.array([m["frequency"] for m in modes], dtype=float)
        self.energy = np.array([[m["energy"][k] for k in ("flap", "lag", "torsion")]
                                for m in modes], dtype=float).reshape(len(modes), 3)
        self.x = np.array(modes[0]["shape"]["x"] if modes else [], dtype=float)
        self.flap = np.array([m["shape"]["flap"] for m in modes], dtype=float)
        self.lag = np.array([m["shape"]["lag"] for m in modes], dtype=float)
        self.torsion_rad = np.array([m["shape"]["torsion_rad"] for m in modes], dtype=float)

    def to_dict(self) -> dict[str, Any]:
        """The CLI's `modes --format json` document."""
        return json.loads(self._json)

    def __repr__(self) -> str:
        return f"<rotoraero.Modes {', '.join(self.labels)}>"


def modes(case: Union[Case, str, os.PathLike], count: int = 10, uncoupled: bool = False,
          collective_deg: float = 0.0) -> Modes:
    """The first `count` rotating modes at a root pitch `collective_deg` (degrees, in
    [-45, 45]); uncoupled: flap, lag and torsion blocks solved separately. Elastic-blade
    cases only (as the CLI)."""
    m = _core.modes(_as_case(case)._core, int(count), bool(uncoupled), float(collective_deg))
    _warn(m.warning)
    return Modes(m)


class Trim:
    """Propulsive trim (Friedmann & Kottapalli 1982) at advance ratio mu.

    theta0, theta1c, theta1s: collective and cyclic pitch, rad (and *_deg); alpha_R:
    hub-plane angle of attack, rad, nose up (alpha_deg); inflow: lambda, positive down;
    residuals: (5,) the trim equations at the result; residual_history: max |R| per
    Newton iterate; hub_loads: C_T, C_H, C_My, C_Mx of the trim's model (of an
    analysis: Analysis.hub_loads are the analysed blade's own); beta0, beta1c, beta1s:
    the rigid-blade flapping of the trim, rad."""

    def __init__(self, core: _core.TrimResult, doc: dict[str, Any]):
        self._doc = doc
        self.mu: float = doc["mu"]
        self.theta0: float = core.theta0
        self.theta1c: float = core.theta1c
        self.theta1s: float = core.theta1s
        self.alpha_R: float = core.alpha_R
        self.theta0_deg: float = doc["theta0_deg"]
        self.theta1c_deg: float = doc["theta1c_deg"]
        self.theta1s_deg: float = doc["theta1s_deg"]
        self.alpha_deg: float = doc["alpha_deg"]
        self.inflow: float = core.inflow
        self.iterations: int = core.iterations
        self.converged: bool = core.converged
        self.termination: str = core.termination
        self.reason: str = core.reason
        self.message: str = core.message
        self.residuals: np.ndarray = np.asarray(core.residuals)
        self.residual_history: np.ndarray = np.asarray(core.residual_history)
        self.hub_loads: dict[str, float] = dict(core.hub_loads)
        self.weight_coefficient: float = core.weight_coefficient
        self.beta0: float = core.beta0
        self.beta1c: float = core.beta1c
        self.beta1s: float = core.beta1s

    def to_dict(self) -> dict[str, Any]:
        """The CLI's `trim --format json` document."""
        return json.loads(json.dumps(self._doc))

    def __repr__(self) -> str:
        state = "converged" if self.converged else "NOT CONVERGED"
        return (f"<rotoraero.Trim mu={self.mu:g} theta0={self.theta0_deg:.4f} deg "
                f"alpha={self.alpha_deg:.4f} deg {state}>")


def trim(case: Union[Case, str, os.PathLike], mu: Optional[float] = None) -> Trim:
    """Propulsive trim for the case's C_T and flat-plate area at advance ratio `mu` in
    [0, 1] (default: the case's flight.mu). A trim that does not converge is returned
    with converged False and message (the CLI exits 1). Elastic-blade cases only."""
    t = _core.trim(_as_case(case)._core, None if mu is None else float(mu))
    return Trim(t.result, json.loads(t.json))


class Analysis:
    """Trim, periodic response and Floquet stability at one advance ratio.

    exponents: complex (n,) characteristic exponents zeta + i omega, per rev, of the
    labelled modes (stable if real < 0), with labels (n,) ("lag1"; "" if unlabelled) and
    modes (n,) with every detail (participations, eigenvector, notes); psi_deg (k,) an
    azimuth grid 0..360 deg and tip_flap, tip_lag (w/R, v/R), tip_torsion_deg (k,) the
    periodic tip response on it; states(psi_deg) the whole periodic state q (modal or
    nodal coordinates); trim; history: the quasilinearization iterations; basis_modes:
    the modes of the analysis basis (label, frequency per rev, energy, nodal shape);
    transition: Phi(2 pi); floquet_exponents: all n exponents of the last
    linearization; phase_seconds: CPU time by phase."""

    def __init__(self, core: _core.Analysis):
        self._core = core
        self._json: Optional[str] = None
        self.mu: float = core.mu
        self.ok: bool = core.ok
        self.failure: str = core.failure
        self.termination: str = core.termination
        self.reason: str = core.reason
        self.modes: list[_core.IdentifiedMode] = list(core.modes)
        self.labels: list[str] = [m.label for m in self.modes]
        self.exponents = np.array([complex(m.zeta, m.omega) for m in self.modes],
                                  dtype=complex)
        self.psi_deg: np.ndarray = core.psi_deg
        self.tip_flap: np.ndarray = core.tip_flap
        self.tip_lag: np.ndarray = core.tip_lag
        self.tip_torsion_deg: np.ndarray = core.tip_torsion_deg
        self.response_converged: bool = core.response_converged
        self.response_message: str = core.response_message
        self.history: list[dict[str, Any]] = core.history
        self.trace_sum_exponents: float = core.trace_sum_exponents
        self.trace_mean: float = core.trace_mean
        self.phase_seconds: dict[str, float] = core.phase_seconds

    @property
    def trim(self) -> Trim:
        return Trim(self._core.trim, self.to_dict()["trim"])

    @property
    def trim_type(self) -> str:
        """trim.type of the analysis: "propulsive", "coupled", "wind-tunnel" or "fixed"."""
        return str(self.to_dict()["trim"]["type"])

    @property
    def hub_loads(self) -> dict[str, Any]:
        """The analysed blade's own hub loads from its periodic response (the JSON's
        trim.hub_loads): available, note, blades, the means CT, CH, CY, CMx, CMy (forces
        by rho pi R^2 (Omega R)^2, moments by rho pi R^3 (Omega R)^2) and vibratory
        (per_rev = N_b and the N_b/rev amplitudes)."""
        return self.to_dict()["trim"]["hub_loads"]

    @property
    def trusted(self) -> np.ndarray:
        """(n,) bool per labelled mode: False where the exponent lies below the round-off
        floor of Phi(2 pi) (docs/solvers.md)."""
        return np.array([e["trusted"] for e in self.to_dict()["stability"]["exponents"]],
                        dtype=bool)

    @property
    def basis_modes(self) -> list[dict[str, Any]]:
        return self._core.basis_modes

    @property
    def transition(self) -> np.ndarray:
        return self._core.transition

    @property
    def floquet_exponents(self) -> np.ndarray:
        return self._core.floquet_exponents

    @property
    def stable(self) -> bool:
        """The CLI's verdict: converged and every exponent's real part < 0."""
        return bool(self.to_dict()["stability"]["stable"])

    def least_damped(self) -> Optional[_core.IdentifiedMode]:
        """The mode of largest real part (least stable), or None."""
        return max(self.modes, key=lambda m: m.zeta, default=None)

    def exponent(self, label: str) -> complex:
        """The exponent of the mode labelled `label` (KeyError if none)."""
        for m in self.modes:
            if m.label == label:
                return complex(m.zeta, m.omega)
        raise KeyError(label)

    def states(self, psi_deg: Union[float, Sequence[float], np.ndarray]) -> np.ndarray:
        """q(psi) of the periodic response, (len(psi_deg), n): the generalized
        coordinates of the analysis basis (or nodal dofs). Not kept for the points of a
        distributed sweep."""
        return self._core.states(np.atleast_1d(np.asarray(psi_deg, dtype=float)).tolist())

    def to_dict(self) -> dict[str, Any]:
        """The CLI's `analyze --format json` document (the same C++ writer)."""
        if self._json is None:
            self._json = self._core.json()
        return json.loads(self._json)

    def __repr__(self) -> str:
        parts = ", ".join(f"{m.label or '?'} {m.zeta:+.4g}" for m in self.modes)
        return f"<rotoraero.Analysis mu={self.mu:g} {'ok' if self.ok else 'FAILED'}: {parts}>"


def analyze(case: Union[Case, str, os.PathLike], mu: Optional[float] = None) -> Analysis:
    """Trim, periodic response by quasilinearization and Floquet stability at advance
    ratio `mu` in [0, 1], or [0, 3] with trim.type = "fixed" (default: the case's
    flight.mu), as `rotoraero analyze`. A solver failure is returned with ok False and
    failure (the CLI exits 1); bad input raises InputError before any work. The GIL is
    released while it runs."""
    a, warning = _core.analyze(_as_case(case)._core, None if mu is None else float(mu))
    _warn(warning)
    return Analysis(a)
