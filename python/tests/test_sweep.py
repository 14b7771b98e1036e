"""Sweeps: on a 2-worker Dask LocalCluster on loopback and in a local process pool, equal to the
serial result."""

from __future__ import annotations

import pytest

import ptzcov

PATHS = ["data/case_study_I.json", "data/case_study_II.json", "data/partition_shapes.json",
         "data/region.json", "tests/regressions/cases/hmax_1e-300.json"]


def n_agents(scenario):
    return {"agents": scenario.n_agents}


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                       host="127.0.0.1", dashboard_address=None)
    with distributed.Client(cluster) as c:
        yield c
    cluster.close()


def serial(fn, **options):
    return ptzcov.sweep(PATHS, fn, max_workers=1, table=False, **options)


@pytest.mark.parametrize("fn,options", [("evaluate", {}), ("check_gradient", {"rel_tol": 1e-5}),
                                        (n_agents, {})])
def test_dask_and_the_process_pool_equal_the_serial_sweep(client, fn, options):
    want = serial(fn, **options)
    assert [r["scenario"] for r in want] == list(range(len(PATHS)))
    assert "error" in want[-1] and "error" not in want[0]
    scenarios = [ptzcov.load_scenario(p) for p in PATHS[:-1]] + [PATHS[-1]]
    assert ptzcov.sweep(scenarios, fn, client=client, table=False, **options) == want
    assert ptzcov.sweep(PATHS, fn, max_workers=2, table=False, **options) == want


def test_rows_hold_the_named_function_s_values():
    rows = serial("evaluate")
    ev = ptzcov.evaluate(ptzcov.load_scenario(PATHS[1]))
    assert rows[1]["H"] == ev.H and rows[1]["agents"] == len(ev.qualities)
    sims = ptzcov.sweep(PATHS[:1], "simulate", t_final=1.0, table=False)
    assert sims[0]["end_time"] == pytest.approx(1.0) and sims[0]["stop"] == "final_time"
    with pytest.raises(ValueError, match="not one of"):
        ptzcov.sweep(PATHS, "nothing")
