"""modes, trim and analyze: numpy fields checked against closed forms and a numpy
re-derivation, to_dict() equal to the CLI's JSON, and analyses in Python threads."""

import math
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np
import pytest
import rotoraero
from conftest import SIX, cli_json, without_timing


def test_modes_equal_the_clis_json_and_are_mass_normalized_shapes(stiff):
    m = rotoraero.modes(stiff, count=6, collective_deg=2.5)
    assert m.to_dict() == cli_json("modes", stiff, "--count", 6, "--collective", 2.5)
    assert m.frequencies.shape == (6,) and np.all(np.diff(m.frequencies) >= 0)
    assert m.flap.shape == m.lag.shape == m.torsion_rad.shape == (6, m.x.size)
    np.testing.assert_allclose(m.energy.sum(axis=1), 1.0, rtol=1e-12)
    assert m.labels[0].startswith("lag") or m.labels[0].startswith("flap")


def test_uncoupled_modes_equal_the_clis(stiff):
    m = rotoraero.modes(stiff, count=4, uncoupled=True)
    assert m.to_dict() == cli_json("modes", stiff, "--count", 4, "--uncoupled")


def test_trim_equals_the_clis_json(stiff):
    c = rotoraero.load_case(stiff, SIX)
    t = rotoraero.trim(c, mu=0.3)
    assert t.to_dict() == cli_json("trim", stiff, "--set", "solution.modes=6", "--mu", 0.3)
    assert t.converged
    assert t.theta0 == pytest.approx(math.radians(t.theta0_deg), rel=1e-15)
    assert np.max(np.abs(t.residuals)) == t.to_dict()["residual"]
    assert t.residual_history.size >= 1


def test_rigid_flap_hover_exponents_are_the_closed_form(rigid):
    # beta'' + (gamma/8) beta' + p^2 beta = 0: -gamma/16 +- i sqrt(p^2 - (gamma/16)^2).
    a = rotoraero.analyze(rigid, mu=0.0)
    gamma, p = 5.5, 1.125
    assert a.ok and a.exponents.dtype == np.complex128 and a.exponents.size == 1
    assert a.exponents[0].real == pytest.approx(-gamma / 16, abs=1e-8)
    assert a.exponents[0].imag == pytest.approx(math.sqrt(p**2 - (gamma / 16) ** 2), abs=1e-8)


def test_rigid_flap_analysis_equals_the_clis_json_and_numpy_floquet(rigid):
    a = rotoraero.analyze(rigid, mu=0.3)
    cli = cli_json("analyze", rigid, "--mu", 0.3)
    assert without_timing(a.to_dict()) == without_timing(cli)
    # numpy's eigenvalues of Phi(2 pi): eta = ln(Lambda) / (2 pi), real parts.
    lam = np.linalg.eigvals(a.transition)
    np.testing.assert_allclose(np.sort(np.log(np.abs(lam)) / (2 * np.pi)),
                               np.sort(a.floquet_exponents.real), atol=1e-12)
    # Liouville for this model: det Phi(2 pi) = exp(-gamma pi / 4) (model/rigid_flap.h).
    assert np.linalg.det(a.transition) == pytest.approx(math.exp(-5.5 * math.pi / 4), rel=1e-6)
    # The tip response on its azimuth grid is the state's beta.
    q = a.states(a.psi_deg)
    np.testing.assert_allclose(q[:, 0], a.tip_flap, rtol=0, atol=1e-12)
    assert a.psi_deg[0] == 0.0 and a.psi_deg[-1] == 360.0


def test_the_analysed_blades_own_hub_loads_and_trusted_flags(rigid):
    a = rotoraero.analyze(rigid, mu=0.3)
    h = a.hub_loads
    assert a.trim_type == "propulsive"
    assert h["available"] and h["blades"] == 4 and h["vibratory"]["per_rev"] == 4
    # The CLI's numbers (their physics: tests/analysis/analysis_hub_loads_test.cc).
    cli = cli_json("analyze", rigid, "--mu", 0.3)["trim"]["hub_loads"]
    assert {k: h[k] for k in ("CT", "CH", "CY", "CMx", "CMy")} == \
        {k: cli[k] for k in ("CT", "CH", "CY", "CMx", "CMy")}
    assert a.trusted.dtype == bool and a.trusted.shape == a.exponents.shape
    assert a.trusted.all()


def test_the_trim_command_refuses_the_trims_of_an_analysis(stiff):
    c = rotoraero.load_case(stiff, {"trim.type": "coupled", "solution.modes": 6})
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.trim(c, mu=0.3)
    assert e.value.key == "trim.type"


def test_elastic_analysis_equals_the_clis_json(stiff):
    c = rotoraero.load_case(stiff, SIX)
    a = rotoraero.analyze(c, mu=0.2)
    cli = cli_json("analyze", stiff, "--set", "solution.modes=6", "--mu", 0.2)
    assert without_timing(a.to_dict()) == without_timing(cli)
    assert a.ok and a.stable == cli["stability"]["stable"]
    assert a.labels == [e["mode"] for e in cli["stability"]["exponents"]]
    np.testing.assert_array_equal(a.exponents.real, [e["real"] for e in cli["stability"]["exponents"]])
    np.testing.assert_array_equal(a.tip_torsion_deg, cli["response"]["tip"]["torsion_deg"])
    assert len(a.history) == cli["response"]["iterations"]
    # The trace identity: sum of all exponents = mean tr B (analysis/analysis.h).
    assert a.floquet_exponents.real.sum() == pytest.approx(a.trace_mean, abs=1e-6)
    assert len(a.basis_modes) == 6 and a.modes[0].eigenvector.dtype == np.complex128


def test_analyses_in_python_threads_equal_serial_ones(rigid):
    c = rotoraero.load_case(rigid)
    mus = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
    serial = [without_timing(rotoraero.analyze(c, mu=m).to_dict()) for m in mus]
    with ThreadPoolExecutor(4) as pool:
        threaded = list(pool.map(lambda m: without_timing(rotoraero.analyze(c, mu=m).to_dict()), mus))
    assert threaded == serial


def test_the_gil_is_released_during_an_analysis(stiff):
    # While one thread is inside the C++ analysis, the main thread keeps running Python.
    c = rotoraero.load_case(stiff, SIX)
    inside = threading.Event()
    done = threading.Event()

    def work():
        inside.set()
        rotoraero.analyze(c, mu=0.1)
        done.set()

    t = threading.Thread(target=work)
    t.start()
    inside.wait()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    t.join()
    # Holding the GIL for the whole analysis would leave ticks at 0 or 1.
    assert ticks > 20
