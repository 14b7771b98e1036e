"""Shared helpers: the repository's scenarios and the `ptzcov` binary to compare against.

The binary is $PTZCOV_BIN, else the newer of target/release/ptzcov and target/debug/ptzcov
(`cargo build --release` or `cargo test` makes them); .ci/run sets PTZCOV_BIN.
"""

from __future__ import annotations

import json
import os
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCENARIOS = sorted(
    p
    for folder in (ROOT / "data", ROOT / "tests" / "regressions" / "cases")
    for p in list(folder.glob("*.json")) + list(folder.glob("*.toml"))
)


def _binary() -> Path:
    if os.environ.get("PTZCOV_BIN"):
        return Path(os.environ["PTZCOV_BIN"]).resolve()
    built = [ROOT / "target" / p / "ptzcov" for p in ("release", "debug")]
    built = [p for p in built if p.exists()]
    if not built:
        pytest.exit("no ptzcov binary: run `cargo build --release` or set PTZCOV_BIN", 2)
    return max(built, key=lambda p: p.stat().st_mtime)


BIN = _binary()


class Run:
    """A finished CLI run: exit code, stdout, and the stderr lines without `error: `."""

    def __init__(self, proc: subprocess.CompletedProcess):
        self.code = proc.returncode
        self.stdout = proc.stdout
        self.errors = [l.removeprefix("error: ") for l in proc.stderr.splitlines()]

    def json(self):
        return json.loads(self.stdout)


def cli(*args: object) -> Run:
    """Runs the binary with `args` from the repository root."""
    proc = subprocess.run([str(BIN), *map(str, args)], cwd=ROOT, capture_output=True,
                          text=True, timeout=300)
    return Run(proc)


@pytest.fixture(autouse=True)
def _at_root(monkeypatch):
    """Every test runs from the repository root, so paths read as the CLI's do."""
    monkeypatch.chdir(ROOT)


def rel(path: Path) -> str:
    return str(path.relative_to(ROOT))
