"""The bindings' values equal the CLI's JSON, and their errors the CLI's messages, for every
scenario in data/ and tests/regressions/cases/."""

from __future__ import annotations

import json

import numpy as np
import pytest

import ptzcov
from conftest import ROOT, SCENARIOS, cli, rel


@pytest.mark.parametrize("path", SCENARIOS, ids=rel)
def test_evaluate_equals_eval_json_or_raises_its_messages(path):
    run = cli("eval", rel(path), "--json")
    if run.code == 0:
        ev = ptzcov.evaluate(ptzcov.load_scenario(rel(path)))
        assert ev.report == run.json()
        assert ev.H == run.json()["H"]
        return
    assert run.code == 2, run.errors
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.evaluate(ptzcov.load_scenario(rel(path)))
    assert str(err.value).splitlines() == run.errors
    assert err.value.problems == run.errors
    assert isinstance(err.value, ValueError)


def test_the_issue_s_one_liner_prints_eval_s_H():
    import subprocess
    import sys

    code = ("import ptzcov; print(ptzcov.evaluate(ptzcov.load_scenario("
            "'data/case_study_II.json')).H)")
    out = subprocess.run([sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True,
                         check=True).stdout
    assert float(out) == cli("eval", "data/case_study_II.json", "--json").json()["H"]
    assert out.strip() == repr(cli("eval", "data/case_study_II.json", "--json").json()["H"])


@pytest.mark.parametrize("name", ["case_study_I.json", "partition_shapes.json",
                                  "../tests/regressions/cases/grad_narrow_gaussian.json"])
def test_check_gradient_equals_check_gradient_json(name):
    path = f"data/{name}"
    for tols in [(), ("--rel-tol", "1e-3", "--abs-tol", "1e-7")]:
        run = cli("check-gradient", path, "--json", *tols)
        assert run.code in (0, 1)
        kwargs = dict(zip(["rel_tol", "abs_tol"], map(float, tols[1::2])))
        assert ptzcov.check_gradient(ptzcov.load_scenario(path), **kwargs) == run.json()


@pytest.mark.parametrize("mode", ["flow", "monotone", "fixed"])
def test_simulate_equals_the_run_folder(tmp_path, mode):
    out = tmp_path / "run"
    run = cli("simulate", "data/case_study_I.json", "--out", out, "--t-final", "3",
              "--mode", mode, "--quiet")
    assert run.code == 0, run.errors
    sim = ptzcov.simulate(ptzcov.load_scenario("data/case_study_I.json"), mode=mode, t_final=3)
    summary = json.loads((out / "summary.json").read_text())
    assert summary.pop("seconds") > 0 and sim.summary.pop("seconds") > 0
    assert sim.summary == summary
    csv = np.loadtxt(out / "trajectory.csv", delimiter=",", skiprows=1)
    T, n = csv.shape[0], (csv.shape[1] - 1) // 6
    assert sim.states.shape == (T, n, 6) and sim.time.shape == (T,)
    assert np.array_equal(sim.time, csv[:, 0])
    assert np.array_equal(sim.states.reshape(T, -1), csv[:, 1:])
    obj = np.loadtxt(out / "objective.csv", delimiter=",", skiprows=1)
    assert np.array_equal(np.column_stack([sim.time, sim.H, sim.covered_area, sim.step_length]),
                          obj)
    assert sim.final.to_dict() == json.loads((out / "final.json").read_text())
    assert np.array_equal(sim.ground_tracks, sim.states[:, :, :2])


def test_arrangement_equals_the_cli_on_the_example_list():
    run = cli("arrangement", "data/ellipses_example.txt")
    rows = [list(map(float, l.split())) for l in
            (ROOT / "data/ellipses_example.txt").read_text().splitlines()
            if l.strip() and not l.lstrip().startswith("#")]
    got = ptzcov.arrangement(np.array(rows))
    want = run.json()
    assert got.pop("seconds") >= 0 and want.pop("seconds") >= 0
    assert got == want


def test_flow_options_and_recorded_steps_equal_the_cli_s(tmp_path):
    out = tmp_path / "run"
    run = cli("simulate", "data/case_study_II.json", "--out", out, "--t-final", "2", "--rtol",
              "1e-4", "--output-dt", "0.25", "--record", "steps", "--quiet")
    assert run.code == 0, run.errors
    sim = ptzcov.simulate(ptzcov.load_scenario("data/case_study_II.json"), t_final=2, rtol=1e-4,
                          output_dt=0.25, record_steps=True)
    for name in ("trajectory.csv", "objective.csv", "final.json", "steps.csv"):
        assert sim.files[name] == (out / name).read_text(), name
    assert np.allclose(np.diff(sim.time), 0.25)
