"""Type stubs of the compiled core ``ptzcov._native`` (PyO3). The public API is re-exported, with
numpy results, by ``ptzcov``; the ``*_json`` functions return the CLI's JSON text."""

from os import PathLike
from typing import Any, Sequence

class ScenarioError(ValueError):
    """A scenario, an option or an ellipse list is invalid: one line per problem, as the CLI
    prints them (without ``error: ``)."""

    problems: list[str]

class Scenario:
    """A validated scenario: Ω, the agents (states and limits), camera mode, quality, density
    and simulation settings. Pickles as its JSON."""

    @staticmethod
    def load(path: str | PathLike[str]) -> Scenario:
        """Reads and validates a scenario file (.json or .toml)."""
    @staticmethod
    def from_dict(d: dict[str, Any]) -> Scenario:
        """Validates a dict shaped like a scenario file."""
    @staticmethod
    def from_json(text: str) -> Scenario:
        """Validates the JSON text of a scenario file."""
    def to_dict(self) -> dict[str, Any]:
        """The scenario as a dict shaped like its file."""
    def to_json(self) -> str:
        """The scenario as the JSON text of its file."""
    @property
    def n_agents(self) -> int:
        """How many agents."""

def load_scenario(path: str | PathLike[str]) -> Scenario:
    """Reads and validates a scenario file (.json or .toml)."""

def scenario_from_json(text: str) -> Scenario:
    """Validates the JSON text of a scenario file."""

def eval_json(scenario: Scenario) -> str:
    """What ``ptzcov eval --json`` prints."""

def boundaries_json(scenario: Scenario) -> str:
    """Each cell's and common region's boundary loops as exact arc records."""

def check_gradient_json(scenario: Scenario, rel_tol: float = 1e-6, abs_tol: float = 1e-9) -> str:
    """What ``ptzcov check-gradient --json`` prints."""

def simulate_files(
    scenario: Scenario,
    mode: str = "flow",
    t_final: float | None = None,
    rtol: float | None = None,
    atol: float | None = None,
    output_dt: float | None = None,
    record_steps: bool = False,
) -> dict[str, str]:
    """The text files of the run folder ``ptzcov simulate`` writes, by name."""

def arrangement_json(ellipses: Sequence[Sequence[float]]) -> str:
    """What ``ptzcov arrangement`` prints for rows ``(cx, cy, a, b, theta)``."""
