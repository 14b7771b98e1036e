"""Bad input raises ptzcov.ScenarioError (a ValueError) with the CLI's messages, every problem
listed; nothing else leaks (no panic, no partial result)."""

from __future__ import annotations

import json

import numpy as np
import pytest

import ptzcov
from conftest import cli


def broken_case_study() -> dict:
    d = ptzcov.load_scenario("data/case_study_I.json").to_dict()
    d["agents"][0]["z"] = -1.0
    d["agents"][1]["delta"] = 9.0
    d["agents"][2]["r"] = -0.5
    d["simulation"]["dt"] = 0.0
    return d


def test_from_dict_lists_every_problem_as_the_cli_does(tmp_path):
    d = broken_case_study()
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(d))
    run = cli("eval", path, "--json")
    assert run.code == 2 and len(run.errors) >= 4
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.Scenario.from_dict(d)
    assert str(err.value).splitlines() == run.errors == err.value.problems
    with pytest.raises(ptzcov.ScenarioError) as again:
        ptzcov.load_scenario(str(path))
    assert again.value.problems == run.errors


@pytest.mark.parametrize("text", ['{"region": [[0, 0], [1, 0]], "agents": [}',
                                  '{"region": "square", "agents": []}',
                                  '{"agents": []}'])
def test_unreadable_json_gets_the_cli_s_field_and_position(tmp_path, text):
    path = tmp_path / "bad.json"
    path.write_text(text)
    run = cli("eval", path, "--json")
    assert run.code == 2
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.Scenario.from_json(text)
    assert err.value.problems == run.errors


def test_a_missing_file_names_the_file():
    run = cli("eval", "no/such/file.json", "--json")
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.load_scenario("no/such/file.json")
    assert err.value.problems == run.errors and "no/such/file.json" in str(err.value)


def test_bad_ellipse_rows_get_the_cli_s_messages(tmp_path):
    rows = [[0, 0, 1, 1, 0], [0, 0, -1, 1, 0], [1, 1, 1, 0, np.nan], [0, 0, np.inf, 1, 0]]
    path = tmp_path / "e.txt"
    path.write_text("".join(" ".join(repr(float(v)) for v in r) + "\n" for r in rows)
                    .replace("nan", "NaN").replace("inf", "inf"))
    run = cli("arrangement", path)
    assert run.code == 2 and len(run.errors) == 3
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.arrangement(rows)
    assert err.value.problems == [e.replace(str(path), "ellipses") for e in run.errors]
    with pytest.raises(ptzcov.ScenarioError, match=r"\(n, 5\)"):
        ptzcov.arrangement(np.zeros((3, 4)))


def test_bad_options_are_scenario_errors():
    s = ptzcov.load_scenario("data/case_study_I.json")
    with pytest.raises(ptzcov.ScenarioError, match="mode"):
        ptzcov.simulate(s, mode="sideways")
    for t in (-1.0, 0.0, float("nan"), float("inf")):
        with pytest.raises(ptzcov.ScenarioError, match="t_final"):
            ptzcov.simulate(s, t_final=t)
    run = cli("simulate", "data/case_study_I.json", "--out", "/nonexistent/x", "--mode", "fixed",
              "--rtol", "1e-3", "--quiet")
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.simulate(s, mode="fixed", rtol=1e-3)
    assert run.code == 2 and err.value.problems == run.errors
    with pytest.raises(ptzcov.ScenarioError, match="rel_tol"):
        ptzcov.check_gradient(s, rel_tol=0.0)
    # Too many steps of the scenario's dt: the CLI's --t-final message.
    run = cli("simulate", "data/case_study_I.json", "--out", "/nonexistent/x", "--t-final",
              "1e300", "--quiet")
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.simulate(s, t_final=1e300)
    assert err.value.problems == run.errors


def test_from_dict_names_every_non_finite_field_as_the_validator_does():
    d = ptzcov.load_scenario("data/case_study_I.json").to_dict()
    d["agents"][1]["x"] = float("nan")
    d["agents"][2]["delta_max"] = float("inf")
    with pytest.raises(ptzcov.ScenarioError) as err:
        ptzcov.Scenario.from_dict(d)
    assert err.value.problems == ["agents[1].x: not a finite number (NaN)",
                                  "agents[2].delta_max: not a finite number (inf)"]
