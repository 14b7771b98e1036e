"""The examples run: the case studies write their PNG figures, the validation sweep runs on a
2-worker LocalCluster (both with short settings)."""

from __future__ import annotations

import subprocess
import sys

from conftest import ROOT


def test_case_studies_write_pngs_of_both_case_studies(tmp_path):
    subprocess.run([sys.executable, "examples/python/case_studies.py", "--out", tmp_path,
                    "--t-final", "2"], cwd=ROOT, check=True, capture_output=True)
    names = {p.name for p in tmp_path.glob("*.png")}
    runs = {f"{c}-{cam}-{when}.png" for c in ("I", "II") for cam in ("ptz", "downward")
            for when in ("initial", "final")}
    assert names == runs | {"I-objective.png", "II-objective.png"}
    assert all((tmp_path / n).read_bytes()[:4] == b"\x89PNG" for n in names)


def test_the_validation_sweep_runs_on_a_local_cluster():
    out = subprocess.run([sys.executable, "examples/python/validation_sweep.py", "--count", "4",
                          "--seed", "3"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "4 scenarios (seed 3): 4 checked" in out.stdout
