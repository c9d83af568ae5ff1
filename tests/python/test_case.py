"""load_case: the CLI's validation and messages, raised as rotoraero.InputError."""

import pickle

import pytest
import rotoraero
from conftest import CASES, cli


def test_load_case_reads_the_file_and_applies_overrides(stiff):
    c = rotoraero.load_case(stiff, {"blade.x_I": -0.05, "solution.modes": 6})
    assert c.name == "stiff-inplane"
    assert c.path == str(stiff)
    assert c.overrides == ["blade.x_I=-0.05", "solution.modes=6"]
    assert c.text == stiff.read_text()
    assert c.model == "elastic-blade"


def test_a_bad_override_is_the_clis_error_naming_set_and_key(stiff):
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.load_case(stiff, {"blade.x_I": 7.0})
    status, _, err = cli("modes", stiff, "--set", "blade.x_I=7", check=False)
    assert status == 2
    assert e.value.where == "--set"
    assert e.value.key == "blade.x_I"
    assert err.strip() == "rotoraero: error: " + str(e.value)
    assert isinstance(e.value, ValueError)


def test_a_bad_file_value_names_its_file_and_line(tmp_path, stiff):
    bad = tmp_path / "bad.toml"
    text = stiff.read_text().replace("[flight]\nmu = 0.0", "[flight]\nmu = -3", 1)
    bad.write_text(text)
    line = text.splitlines().index("mu = -3") + 1
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.load_case(bad)
    assert e.value.where == f"{bad}:{line}"
    assert e.value.key == "flight.mu"
    _, _, err = cli("trim", bad, check=False)
    assert err.strip() == "rotoraero: error: " + str(e.value)


def test_a_missing_file_and_an_unknown_key(tmp_path, stiff):
    with pytest.raises(rotoraero.InputError, match="no such file"):
        rotoraero.load_case(tmp_path / "none.toml")
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.load_case(stiff, ["blade.no_such_key=1"])
    _, _, err = cli("modes", stiff, "--set", "blade.no_such_key=1", check=False)
    assert err.strip() == "rotoraero: error: " + str(e.value)


def test_the_model_checks_of_a_command_are_the_clis(rigid):
    # The rigid-flap model has no modes command: the CLI's check, at the same key.
    c = rotoraero.load_case(rigid)
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.modes(c)
    _, _, err = cli("modes", rigid, check=False)
    assert e.value.key == "model.type"
    assert err.strip() == "rotoraero: error: " + str(e.value)
    with pytest.raises(rotoraero.InputError) as e:
        rotoraero.analyze(rotoraero.load_case(rigid, {"model.lock_number": 0}))
    _, _, err = cli("analyze", rigid, "--set", "model.lock_number=0", check=False)
    assert err.strip() == "rotoraero: error: " + str(e.value)


def test_argument_ranges(stiff):
    c = rotoraero.load_case(stiff)
    with pytest.raises(rotoraero.InputError, match="mu"):
        rotoraero.trim(c, mu=1.5)
    with pytest.raises(rotoraero.InputError, match="count"):
        rotoraero.modes(c, count=0)
    with pytest.raises(rotoraero.InputError, match="collective_deg"):
        rotoraero.modes(c, collective_deg=90)


def test_a_case_pickles_as_its_text_not_its_path(tmp_path, stiff):
    path = tmp_path / "moved.toml"
    path.write_text(stiff.read_text())
    c = rotoraero.load_case(path, {"solution.modes": 6})
    data = pickle.dumps(c)
    path.unlink()  # the file is gone: the pickle carries the text
    d = pickle.loads(data)
    assert (d.name, d.path, d.overrides, d.text) == (c.name, c.path, c.overrides, c.text)
    assert rotoraero.modes(d, count=3).to_dict() == rotoraero.modes(c, count=3).to_dict()
