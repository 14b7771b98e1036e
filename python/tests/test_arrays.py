"""numpy shapes and dtypes, and the exact boundaries: arcs that join up, lie on their ellipses,
and enclose the cells' exact areas."""

from __future__ import annotations

import pickle

import numpy as np
import pytest

import ptzcov

CASES = ["data/case_study_I.json", "data/case_study_II.json", "data/partition_shapes.json",
         "tests/regressions/cases/grad_narrow_gaussian.json",
         "tests/regressions/cases/cg_tangent_equal_disks.json", "data/region.json"]


@pytest.mark.parametrize("path", CASES)
def test_shapes_and_dtypes(path):
    ev = ptzcov.evaluate(ptzcov.load_scenario(path))
    n = len(ev.report["agents"])
    for name, shape in [("qualities", (n,)), ("axes", (n, 2)), ("centres", (n, 2)),
                        ("guaranteed_axes", (n, 2)), ("cell_areas", (n,)), ("gradient", (n, 6)),
                        ("gradient_right", (n, 6)), ("gradient_left", (n, 6)), ("shares", (n,))]:
        a = getattr(ev, name)
        assert a.shape == shape and a.dtype == np.float64, name
    assert ev.cell_pieces.shape == (n,) and ev.cell_pieces.dtype == np.int64
    assert ev.kinks.dtype == bool
    for i, agent in enumerate(ev.report["agents"]):
        assert list(ev.gradient[i]) == [agent["gradient"][k] for k in ptzcov.STATE_NAMES]
        if "gradient_right" in agent:
            assert ev.kinks[i]
            assert list(ev.gradient_left[i]) == [agent["gradient_left"][k]
                                                 for k in ptzcov.STATE_NAMES]
        else:
            assert not ev.kinks[i] and np.isnan(ev.gradient_right[i]).all()
    assert ev.areas["region"] == ev.report["region_area"]
    assert np.isclose(ev.shares.sum(), ev.H, rtol=1e-12, atol=1e-15)


def test_kinks_appear_where_the_cli_reports_one_sided_derivatives():
    ev = ptzcov.evaluate(ptzcov.load_scenario("data/partition_shapes.json"))
    assert ev.kinks.any() and not ev.kinks.all()
    assert np.isfinite(ev.gradient_right[ev.kinks]).all()


def polygon_area(pts: np.ndarray) -> float:
    x, y = pts[:, 0], pts[:, 1]
    return 0.5 * float(np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1]))


@pytest.mark.parametrize("path", CASES)
def test_boundaries_join_up_lie_on_their_curves_and_enclose_the_exact_areas(path):
    ev = ptzcov.evaluate(ptzcov.load_scenario(path))
    b = ev.boundaries
    assert len(b["cells"]) == len(ev.qualities) and len(b["common"]) == len(ev.common_regions)
    scale = np.sqrt(ev.areas["region"])
    for loops in b["cells"] + b["common"]:
        for lp in loops:
            for k, arc in enumerate(lp.arcs):
                assert arc.kind in ("ellipse", "segment")
                ends = arc.point([arc.start, arc.end])
                assert np.allclose(ends, [arc.start_point, arc.end_point], atol=1e-9 * scale)
                assert arc.end_point == lp.arcs[(k + 1) % len(lp.arcs)].start_point or \
                    np.allclose(arc.end_point, lp.arcs[(k + 1) % len(lp.arcs)].start_point,
                                atol=1e-12 * scale)
    polygons = ev.sample(4096)
    for i, loops in enumerate(polygons["cells"]):
        assert len(loops) == len(b["cells"][i])
        assert ev.cell_pieces[i] == sum(lp.outer for lp in b["cells"][i])
        area = sum(polygon_area(p) for p in loops)
        assert area == pytest.approx(ev.cell_areas[i], rel=1e-5, abs=1e-9 * scale**2)
    for k, loops in enumerate(polygons["common"]):
        area = sum(polygon_area(p) for p in loops)
        assert area == pytest.approx(ev.common_regions[k]["area"], rel=1e-5,
                                     abs=1e-9 * scale**2)


def test_scenarios_round_trip_through_dicts_and_pickles():
    s = ptzcov.load_scenario("data/case_study_II.json")
    d = s.to_dict()
    assert ptzcov.Scenario.from_dict(d).to_dict() == d
    assert pickle.loads(pickle.dumps(s)).to_dict() == d
    assert ptzcov.evaluate(pickle.loads(pickle.dumps(s))).report == ptzcov.evaluate(s).report
    assert s.n_agents == len(d["agents"])
    toml, json_ = (ptzcov.load_scenario(f"data/case_study_I.{e}").to_dict() for e in ("toml", "json"))
    assert toml.pop("description") != json_.pop("description") and toml == json_


def test_help_is_useful():
    assert "eval --json" in ptzcov.evaluate.__doc__
    assert "GIL" in ptzcov.evaluate.__doc__
    assert ptzcov.Scenario.from_dict.__doc__ and ptzcov.ScenarioError.__doc__


@pytest.mark.parametrize("path", ["data/case_study_I.json", "data/region.json"])
def test_simulation_arrays_have_one_row_per_recorded_step(path):
    run = ptzcov.simulate(ptzcov.load_scenario(path), mode="fixed", t_final=0.5)
    T, n = len(run.time), ptzcov.load_scenario(path).n_agents
    assert run.states.shape == (T, n, 6) and run.states.dtype == np.float64
    assert run.H.shape == run.covered_area.shape == run.step_length.shape == (T,)
    assert run.ground_tracks.shape == (T, n, 2)
    assert run.summary["steps"] == T - 1 and run.final.n_agents == n


def test_long_calls_release_the_gil():
    """While a simulation runs in another thread, this thread keeps running Python code: the
    longest pause between its loop iterations stays far below the simulation's duration (with
    the GIL held it would span the whole run)."""
    import threading
    import time

    s = ptzcov.load_scenario("data/case_study_I.json")
    worker = threading.Thread(target=ptzcov.simulate, args=(s,))
    start = time.perf_counter()
    worker.start()
    last, longest = time.perf_counter(), 0.0
    while worker.is_alive():
        now = time.perf_counter()
        longest, last = max(longest, now - last), now
    duration = time.perf_counter() - start
    worker.join()
    assert duration > 0.1 and longest < duration / 3, (longest, duration)
