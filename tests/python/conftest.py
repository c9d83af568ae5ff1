"""Shared helpers of the Python tests: the CLI binary and source tree (set by ctest,
tests/python/CMakeLists.txt), and the case files."""

import json
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("ROTORAERO_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("ROTORAERO_BINARY", str(SOURCE / "build" / "apps" / "rotoraero"))
CASES = SOURCE / "cases"
# The paper's six modes keep the elastic analyses short (about 0.3 s a point).
SIX = {"solution.modes": 6}


def cli(*args, check=True):
    """Runs the CLI; returns (status, stdout, stderr)."""
    p = subprocess.run([BINARY, *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and p.returncode != 0:
        raise AssertionError(f"rotoraero {' '.join(map(str, args))}: {p.returncode}\n{p.stderr}")
    return p.returncode, p.stdout, p.stderr


def cli_json(*args):
    return json.loads(cli(*args, "--format", "json")[1])


def without_timing(doc):
    """A JSON document without its timing fields (seconds, phase_seconds, jobs), which
    differ between any two runs."""
    if isinstance(doc, dict):
        return {k: without_timing(v) for k, v in doc.items()
                if k not in ("seconds", "phase_seconds", "jobs")}
    if isinstance(doc, list):
        return [without_timing(v) for v in doc]
    return doc


@pytest.fixture
def stiff():
    return CASES / "stiff-inplane.toml"


@pytest.fixture
def rigid():
    return CASES / "rigid-flap.toml"
