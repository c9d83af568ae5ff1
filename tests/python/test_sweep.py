"""sweep without a client: the C++ threaded sweep, equal to the CLI's files."""

import json

import pytest
import rotoraero
from conftest import SIX, cli, without_timing


def test_threaded_sweep_writes_the_clis_files(tmp_path, stiff):
    c = rotoraero.load_case(stiff, SIX)
    r = rotoraero.sweep(c, mu=[0.1, 0.2], vary={"blade.x_I": [0.0, -0.05]}, jobs=2,
                        output=tmp_path / "py", plots=False)
    cli("sweep", stiff, "--set", "solution.modes=6", "--mu", "0.1,0.2", "--vary",
        "blade.x_I=0,-0.05", "-j", 2, "-o", tmp_path / "cli", "--no-plots")
    assert len(r) == 4 and r.failed == 0
    assert [p.values for p in r] == [{"blade.x_I": 0.0}] * 2 + [{"blade.x_I": -0.05}] * 2
    assert [p.mu for p in r] == [0.1, 0.2, 0.1, 0.2]
    for f in ("results.csv", "tip_response.csv"):
        assert (tmp_path / "py" / f).read_bytes() == (tmp_path / "cli" / f).read_bytes(), f
    py = json.loads((tmp_path / "py" / "results.json").read_text())
    assert without_timing(py) == without_timing(json.loads((tmp_path / "cli" / "results.json").read_text()))
    assert without_timing(r.to_dict()) == without_timing(py)
    # A point of the sweep is the analysis of its case alone (study/sweep.h).
    alone = rotoraero.analyze(c.with_overrides({"blade.x_I": -0.05}), mu=0.2)
    assert without_timing(r[3].analysis.to_dict()) == without_timing(alone.to_dict())


def test_a_failed_point_is_kept_and_the_others_go_on(rigid):
    r = rotoraero.sweep(rigid, mu="0.1:0.3:0.1", vary={"trim.max_iterations": [1, 50]})
    assert len(r) == 6
    failed = [p for p in r if not p.ok]
    assert r.failed == len(failed) >= 1
    assert all(p.values["trim.max_iterations"] == 1 for p in failed)
    assert all(p.ok for p in r if p.values["trim.max_iterations"] == 50)
    assert all(p.failure for p in failed)


def test_a_bad_point_is_an_input_error_before_any_work(rigid):
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.sweep(rigid, mu=[0.1], vary={"model.lock_number": [5.5, -1]})
    _, _, err = cli("sweep", rigid, "--mu", "0.1", "--vary", "model.lock_number=5.5,-1", "-o",
                    "/nonexistent/never", check=False)
    assert err.strip() == "rotoraero: error: " + str(e.value)
    assert "sweep point" in str(e.value) and e.value.key == "model.lock_number"
    with pytest.raises(rotoraero.InputError, match="--mu"):
        rotoraero.sweep(rigid, mu="0:0.5")
