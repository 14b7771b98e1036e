"""ptzcov: exact conic geometry for PTZ-camera swarm coverage, from Python.

The compiled core (``ptzcov._native``) runs the same library code as the ``ptzcov`` command
line and hands back the JSON it prints; this package turns it into numpy arrays. So every
value equals the CLI's (``ptzcov eval --json``, ``check-gradient --json``, ``simulate``,
``arrangement``), and bad input raises :class:`ScenarioError` with the CLI's messages, one line
per problem.

>>> import ptzcov
>>> ev = ptzcov.evaluate(ptzcov.load_scenario("data/case_study_II.json"))
>>> ev.H, ev.gradient.shape                                    # doctest: +SKIP
(1.6784890970915476, (6, 6))

Drawing: :mod:`ptzcov.plot` (matplotlib, imported only when used). Sweeps over many scenarios,
locally or on Dask: :func:`ptzcov.sweep`.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from typing import Any, NamedTuple, Sequence, TypedDict, Unpack

import numpy as np

from . import _native
from ._native import Scenario, ScenarioError, load_scenario

__all__ = [
    "Arc",
    "Boundary",
    "Evaluation",
    "Scenario",
    "ScenarioError",
    "SimulateOptions",
    "Simulation",
    "STATE_NAMES",
    "arrangement",
    "check_gradient",
    "evaluate",
    "load_scenario",
    "simulate",
    "sweep",
]

#: The six states of an agent, in the order of every ``(…, 6)`` array.
STATE_NAMES = ("x", "y", "z", "theta", "h", "delta")


class Arc(NamedTuple):
    """One exact sub-arc of a region's boundary, traversed with the region on its left.

    ``kind == "ellipse"``: the point at parameter t is
    ``centre + R(angle) @ (axes[0] cos t, axes[1] sin t)``, from ``start`` to ``end``
    (counter-clockwise when ``end > start``). ``kind == "segment"`` (an edge of Ω): the point is
    ``centre + R(angle) @ (axes[0] t, 0)`` for t from ``start`` to ``end`` in [-1, 1].
    ``start_point`` and ``end_point`` are the arrangement's vertices.
    """

    kind: str
    centre: tuple[float, float]
    axes: tuple[float, float]
    angle: float
    start: float
    end: float
    start_point: tuple[float, float]
    end_point: tuple[float, float]

    def point(self, t: np.ndarray | float) -> np.ndarray:
        """The points at parameters ``t``, shape ``(…, 2)``."""
        t = np.asarray(t, dtype=np.float64)
        if self.kind == "ellipse":
            u, v = self.axes[0] * np.cos(t), self.axes[1] * np.sin(t)
        else:
            u, v = self.axes[0] * t, np.zeros_like(t)
        c, s = math.cos(self.angle), math.sin(self.angle)
        return np.stack([self.centre[0] + c * u - s * v, self.centre[1] + s * u + c * v], -1)

    def sample(self, n_points: int) -> np.ndarray:
        """Points along the arc, its ends exact: ``n_points`` per full turn of an ellipse
        (at least 2), the two ends of a segment. Shape ``(m, 2)``."""
        if self.kind == "segment":
            return np.array([self.start_point, self.end_point], dtype=np.float64)
        m = max(2, math.ceil(n_points * abs(self.end - self.start) / (2 * math.pi)) + 1)
        pts = self.point(np.linspace(self.start, self.end, m))
        pts[0], pts[-1] = self.start_point, self.end_point
        return pts


class Boundary(NamedTuple):
    """One closed boundary loop: an outer boundary (counter-clockwise) or a hole (clockwise)."""

    outer: bool
    arcs: tuple[Arc, ...]

    def sample(self, n_points: int = 64) -> np.ndarray:
        """The loop as a closed polygon, ``(m, 2)``, first point repeated at the end."""
        parts = [a.sample(n_points)[:-1] for a in self.arcs]
        pts = np.concatenate(parts) if parts else np.zeros((0, 2))
        return np.concatenate([pts, pts[:1]])


def _loops(raw: list[dict]) -> list[Boundary]:
    return [
        Boundary(
            lp["outer"],
            tuple(
                Arc(a["kind"], tuple(a["center"]), tuple(a["axes"]), a["angle"], a["start"],
                    a["end"], tuple(a["from"]), tuple(a["to"]))
                for a in lp["arcs"]
            ),
        )
        for lp in raw
    ]


def _states(vectors: Sequence[dict | None]) -> np.ndarray:
    """``(n, 6)`` from state vectors ``{"x": …, …}``; a missing one is a row of NaN."""
    out = np.full((len(vectors), 6), np.nan)
    for i, v in enumerate(vectors):
        if v is not None:
            out[i] = [v[k] for k in STATE_NAMES]
    return out


@dataclass(frozen=True, eq=False)
class Evaluation:
    """The model and the partition at a scenario's states: ``ptzcov eval --json`` as arrays.

    ``report`` is the CLI's JSON as a dict, unchanged; the attributes are views of it:
    ``H``; ``areas`` (``region``, ``covered``, ``neutral``); per agent ``qualities`` (n,),
    ``axes`` (n, 2) the semi-axes (a, b), ``centres`` (n, 2), ``guaranteed_axes`` (n, 2),
    ``cell_areas`` (n,), ``cell_pieces`` (n,) int64, ``cell_masses`` (n,) or None when φ ≡ 1,
    ``gradient`` (n, 6) in :data:`STATE_NAMES` order, ``gradient_right`` and ``gradient_left``
    (n, 6), NaN in the rows of agents where H is differentiable (``kinks`` is False there),
    ``neighbors`` and ``shares``; ``common_regions`` (dicts: agents, quality, area[, mass]).
    The exact boundaries (:attr:`boundaries`, :meth:`sample`) are computed when first asked for.
    """

    scenario: Scenario
    report: dict
    _boundaries: dict = field(default_factory=dict, repr=False)
    H: float = field(init=False)
    areas: dict = field(init=False, repr=False)
    qualities: np.ndarray = field(init=False, repr=False)
    axes: np.ndarray = field(init=False, repr=False)
    centres: np.ndarray = field(init=False, repr=False)
    guaranteed_axes: np.ndarray = field(init=False, repr=False)
    cell_areas: np.ndarray = field(init=False, repr=False)
    cell_pieces: np.ndarray = field(init=False, repr=False)
    cell_masses: np.ndarray | None = field(init=False, repr=False)
    gradient: np.ndarray = field(init=False, repr=False)
    gradient_right: np.ndarray = field(init=False, repr=False)
    gradient_left: np.ndarray = field(init=False, repr=False)
    kinks: np.ndarray = field(init=False, repr=False)
    neighbors: list = field(init=False, repr=False)
    shares: np.ndarray = field(init=False, repr=False)
    common_regions: list = field(init=False, repr=False)
    arrangement: dict = field(init=False, repr=False)

    def __post_init__(self) -> None:
        r, agents = self.report, self.report["agents"]
        col = lambda key, dtype=np.float64: np.array([a[key] for a in agents], dtype=dtype)
        pairs = lambda key: np.array([a[key] for a in agents], dtype=np.float64).reshape(-1, 2)
        values = dict(
            H=r["H"],
            areas={"region": r["region_area"], "covered": r["covered_area"],
                   "neutral": r["neutral_area"]},
            qualities=col("quality"),
            axes=np.array([[a["a"], a["b"]] for a in agents], dtype=np.float64).reshape(-1, 2),
            centres=pairs("center"),
            guaranteed_axes=pairs("guaranteed_axes"),
            cell_areas=col("cell_area"),
            cell_pieces=col("cell_pieces", np.int64),
            cell_masses=col("cell_mass") if agents and "cell_mass" in agents[0] else None,
            gradient=_states([a["gradient"] for a in agents]),
            gradient_right=_states([a.get("gradient_right") for a in agents]),
            gradient_left=_states([a.get("gradient_left") for a in agents]),
            kinks=np.array(["gradient_right" in a for a in agents], dtype=bool),
            neighbors=[a["neighbors"] for a in agents],
            shares=np.array([a["local"]["share"] for a in agents], dtype=np.float64),
            common_regions=r["common_regions"],
            arrangement=r["arrangement"],
        )
        for k, v in values.items():
            object.__setattr__(self, k, v)

    @property
    def boundaries(self) -> dict[str, list[list[Boundary]]]:
        """``{"cells": [loops of W_i for each agent], "common": [loops of each W_c^l]}``, every
        loop made of exact :class:`Arc` records in user coordinates."""
        if not self._boundaries:
            raw = json.loads(_native.boundaries_json(self.scenario))
            self._boundaries.update(cells=[_loops(c) for c in raw["cells"]],
                                    common=[_loops(c) for c in raw["common"]])
        return self._boundaries

    def sample(self, n_points: int = 64) -> dict[str, list[list[np.ndarray]]]:
        """The boundaries as closed polygons for plotting: for each cell and each common region
        a list of ``(m, 2)`` arrays, one per loop (holes included), ``n_points`` per full turn."""
        return {k: [[lp.sample(n_points) for lp in region] for region in v]
                for k, v in self.boundaries.items()}

    def __repr__(self) -> str:
        return f"<ptzcov.Evaluation H={self.H!r}, {len(self.qualities)} agents>"


def evaluate(scenario: Scenario) -> Evaluation:
    """Evaluates the model at the scenario's states, exactly as ``ptzcov eval --json``.

    Returns an :class:`Evaluation`: H, the areas, each agent's quality, footprint, cell, gradient
    (``(n, 6)``, one-sided derivatives where H has a kink) and neighbours, the common regions,
    and each region's boundary as exact arcs. Raises :class:`ScenarioError` if the scenario is
    outside the range the model can be evaluated in (the CLI's message). Releases the GIL.
    """
    return Evaluation(scenario, json.loads(_native.eval_json(scenario)))


def check_gradient(scenario: Scenario, rel_tol: float = 1e-6, abs_tol: float = 1e-9) -> dict:
    """The analytic gradient against Richardson-extrapolated finite differences of the exact H,
    every agent and state: the dict ``ptzcov check-gradient --json`` prints (``components``,
    ``max_relative_error``, ``failures``, ``events``, the tolerances). A component passes if its
    relative error is at most ``rel_tol`` or its absolute error at most ``abs_tol``; failures are
    counted, not raised. Releases the GIL.
    """
    return json.loads(_native.check_gradient_json(scenario, rel_tol, abs_tol))


@dataclass(frozen=True)
class Simulation:
    """A run under the control law, as ``ptzcov simulate`` writes it.

    ``summary``: ``summary.json`` as a dict (final and initial H, covered fraction, steps, why it
    stopped, the time it stopped at, wall seconds, kernel counters). ``time`` (T,), ``states``
    (T, n, 6) in :data:`STATE_NAMES` order, ``H``, ``covered_area`` and ``step_length`` (T,):
    ``trajectory.json`` and ``objective.csv``. ``final``: the scenario at the final states
    (``final.json``). ``files``: the text files of the run's folder by name (no SVGs).
    """

    summary: dict
    time: np.ndarray
    states: np.ndarray
    H: np.ndarray
    covered_area: np.ndarray
    step_length: np.ndarray
    final: Scenario
    files: dict = field(repr=False)

    @property
    def ground_tracks(self) -> np.ndarray:
        """Each agent's ground position (x, y) over time, ``(T, n, 2)``."""
        return self.states[:, :, :2]


class SimulateOptions(TypedDict, total=False):
    """The keyword options of :func:`simulate`, passed on to the native ``simulate_files``
    (whose signature, in ``_native.pyi``, gives their defaults: none, and ``record_steps=False``).
    """

    rtol: float
    atol: float
    output_dt: float
    record_steps: bool


def simulate(
    scenario: Scenario,
    mode: str = "flow",
    t_final: float | None = None,
    **options: Unpack[SimulateOptions],
) -> Simulation:
    """Simulates the scenario under the control law, as ``ptzcov simulate`` does, with its
    options.

    ``mode``: ``"flow"`` (the default: the projected flow integrated adaptively with local error
    control ``rtol``/``atol`` and event location, sampled every ``output_dt``, by default the
    scenario's dt), ``"monotone"`` (steps of dt, each accepted only if H does not decrease) or
    ``"fixed"`` (explicit steps of dt, as in the paper). ``t_final`` overrides the scenario's
    final time; ``record_steps`` keeps every accepted step (``files["steps.csv"]``).
    Returns a :class:`Simulation`; raises :class:`ScenarioError` for a bad option (the CLI's
    messages where the CLI has one). Releases the GIL while it runs.
    """
    files = _native.simulate_files(scenario, mode, t_final, **options)
    traj = json.loads(files["trajectory.json"])
    time = np.array(traj["time"], dtype=np.float64)
    states = np.array([[a[k] for k in STATE_NAMES] for a in traj["agents"]], dtype=np.float64)
    states = states.reshape(len(traj["agents"]), 6, len(time)).transpose(2, 0, 1)
    rows = [line.split(",") for line in files["objective.csv"].splitlines()[1:]]
    obj = np.array(rows, dtype=np.float64).reshape(-1, 4)
    return Simulation(
        summary=json.loads(files["summary.json"]),
        time=time,
        states=states,
        H=obj[:, 1],
        covered_area=obj[:, 2],
        step_length=obj[:, 3],
        final=Scenario.from_json(files["final.json"]),
        files=files,
    )


def arrangement(ellipses: Any) -> dict:
    """Builds the arrangement of full ellipses given as an ``(n, 5)`` array of rows
    ``(cx, cy, a, b, theta)`` (centre, semi-axis a along direction theta in radians, semi-axis b
    across it): the dict ``ptzcov arrangement`` prints (``vertices``, ``edges``, ``faces``,
    ``seconds``). A bad row raises :class:`ScenarioError` with the CLI's message,
    ``ellipses:ROW: …`` with ROW counted from 1. Releases the GIL.
    """
    arr = np.asarray(ellipses, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 5:
        message = f"ellipses: expected an (n, 5) array, got shape {arr.shape}"
        err = ScenarioError(message)
        err.problems = [message]
        raise err
    return json.loads(_native.arrangement_json(arr.tolist()))


from .sweep import sweep  # noqa: E402  (sweep uses the functions above)
