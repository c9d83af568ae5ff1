"""sweep with a dask.distributed Client: a LocalCluster of 2 worker processes gives the
threaded sweep's results bit for bit (timing fields aside), files included; a point that
raises is a failed point and a worker that dies loses no point. 12 to 18 s on the shared 2-core machine (the
cluster's start and a worker's restart dominate)."""

import json
import os

import pytest
import rotoraero
from conftest import SIX, without_timing

distributed = pytest.importorskip("distributed")

MU = [0.1, 0.3]
VARY = {"blade.x_I": [0.0, -0.05]}


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None, silence_logs=40) as cluster:
        with distributed.Client(cluster) as c:
            yield c


@pytest.fixture(scope="module")
def case():
    from conftest import CASES
    return rotoraero.load_case(CASES / "stiff-inplane.toml", SIX)


@pytest.fixture(scope="module")
def threaded(case, tmp_path_factory):
    out = tmp_path_factory.mktemp("threaded")
    return rotoraero.sweep(case, mu=MU, vary=VARY, jobs=2, output=out, plots=False), out


def csv_without(path, column):
    rows = [line.split(",") for line in path.read_text().splitlines()]
    k = rows[0].index(column)
    return [r[:k] + r[k + 1:] for r in rows]


def test_dask_sweep_equals_the_threaded_sweep_bit_for_bit(client, case, threaded, tmp_path):
    ref, ref_out = threaded
    r = rotoraero.sweep(case, mu=MU, vary=VARY, client=client, output=tmp_path, plots=False)
    assert r.failed == 0 and len(r) == 4
    assert r.jobs == 2  # the workers' threads
    # json.loads reads each double back exactly, so == is bit for bit.
    assert without_timing(r.to_dict()) == without_timing(ref.to_dict())
    for f in ("results.csv", "tip_response.csv"):
        assert (tmp_path / f).read_bytes() == (ref_out / f).read_bytes(), f
    assert csv_without(tmp_path / "points.csv", "seconds") == csv_without(ref_out / "points.csv", "seconds")
    assert without_timing(json.loads((tmp_path / "results.json").read_text())) == \
        without_timing(json.loads((ref_out / "results.json").read_text()))
    # The eigenvectors the MAC cross-check used travelled exactly.
    for a, b in zip(r, ref):
        for ma, mb in zip(a.analysis.modes, b.analysis.modes):
            assert (ma.eigenvector == mb.eigenvector).all() and ma.note == mb.note


def test_a_point_that_raises_is_a_failed_point(client, case, threaded):
    def evaluate(source, overrides, index, tip_points):
        if index == 1:
            raise RuntimeError("injected failure")
        return rotoraero.evaluate_point(source, overrides, index, tip_points)

    ref, _ = threaded
    r = rotoraero.sweep(case, mu=MU, vary=VARY, client=client, evaluate=evaluate)
    assert r.failed == 1 and not r[1].ok
    assert r[1].failure == "dask: RuntimeError: injected failure"
    d, e = r.to_dict()["points"], ref.to_dict()["points"]
    assert d[1]["analysis"]["ok"] is False and d[1]["analysis"]["failure"] == r[1].failure
    # The other points are the threaded sweep's.
    for i in (0, 2, 3):
        assert without_timing(d[i]) == without_timing(e[i])


def test_a_worker_that_dies_loses_no_point(client, case, threaded, tmp_path):
    marker = tmp_path / "killed"

    def evaluate(source, overrides, index, tip_points):
        if index == 2 and not os.path.exists(marker):
            open(marker, "w").close()
            os._exit(1)  # the worker process dies mid-sweep; the nanny restarts it
        return rotoraero.evaluate_point(source, overrides, index, tip_points)

    ref, _ = threaded
    r = rotoraero.sweep(case, mu=MU, vary=VARY, client=client, evaluate=evaluate)
    assert marker.exists()
    assert r.failed == 0
    assert without_timing(r.to_dict()) == without_timing(ref.to_dict())
