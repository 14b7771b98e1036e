"""Figures with matplotlib (imported only when a function here is called), in the paper's style
and the CLI's colours: the partition drawn from its exact arcs, ground tracks and H(t).

>>> import ptzcov, ptzcov.plot
>>> ev = ptzcov.evaluate(ptzcov.load_scenario("data/case_study_II.json"))
>>> ax = ptzcov.plot.partition(ev)                             # doctest: +SKIP
>>> ax.figure.savefig("partition.png", dpi=150)                # doctest: +SKIP

Each elliptic arc becomes the affine image of matplotlib's unit-circle Bézier arc
(``Path.arc``), so the drawn boundary follows the true ellipse, not a polygon, and ends exactly at
the arrangement's vertices.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any, Sequence

import numpy as np

import ptzcov

if TYPE_CHECKING:  # pragma: no cover
    from matplotlib.axes import Axes
    from matplotlib.path import Path

#: Fill of the cells W_i (as the CLI's SVG).
CELL_FILL = "#dcdcdc"
#: Fill of the common regions W_c^l.
COMMON_FILL = "#b4b4b4"
#: Colour of the ground tracks.
TRACK_COLOR = "blue"


def _axes(ax: Axes | None) -> Axes:
    if ax is not None:
        return ax
    import matplotlib.pyplot as plt

    return plt.figure(figsize=(6, 6)).add_subplot()


def _arc_pieces(arc: ptzcov.Arc) -> tuple[np.ndarray, list[int]]:
    """The vertices (without the start point) and codes of one arc."""
    from matplotlib.path import Path

    if arc.kind == "segment":
        return np.array([arc.end_point], dtype=np.float64), [Path.LINETO]
    lo, hi = sorted((arc.start, arc.end))
    unit = Path.arc(math.degrees(lo), math.degrees(hi))
    v = unit.vertices
    if arc.end < arc.start:
        v = v[::-1]  # a cubic Bézier reversed is its control points reversed
    c, s = math.cos(arc.angle), math.sin(arc.angle)
    x, y = arc.axes[0] * v[:, 0], arc.axes[1] * v[:, 1]
    pts = np.stack([arc.centre[0] + c * x - s * y, arc.centre[1] + s * x + c * y], -1)[1:]
    pts[-1] = arc.end_point
    return pts, [Path.CURVE4] * len(pts)


def boundary_path(loops: Sequence[ptzcov.Boundary]) -> Path:
    """One matplotlib ``Path`` of a region's loops (outer boundaries counter-clockwise, holes
    clockwise, so the nonzero fill rule leaves the holes empty), built from the exact arcs."""
    from matplotlib.path import Path

    verts: list[Any] = []
    codes: list[int] = []
    for lp in loops:
        if not lp.arcs:
            continue
        verts.append(lp.arcs[0].start_point)
        codes.append(Path.MOVETO)
        for arc in lp.arcs:
            pts, cs = _arc_pieces(arc)
            verts.extend(pts)
            codes.extend(cs)
        verts.append(lp.arcs[0].start_point)
        codes.append(Path.CLOSEPOLY)
    return Path(np.array(verts, dtype=np.float64).reshape(-1, 2), codes or None)


def partition(
    evaluation: ptzcov.Evaluation | ptzcov.Scenario,
    ax: Axes | None = None,
    *,
    tracks: np.ndarray | None = None,
    numbers: bool = True,
) -> Axes:
    """Draws the partition: the cells in :data:`CELL_FILL` and the common regions in
    :data:`COMMON_FILL` with black boundaries (exact arcs), Ω in black, the guaranteed regions
    dashed red and the ground positions as numbered black dots, as the CLI's SVG does.
    ``tracks``: ground tracks ``(T, n, 2)`` (e.g. ``Simulation.ground_tracks``), drawn in blue.
    Returns the axes (a new figure's if ``ax`` is None)."""
    from matplotlib.patches import Ellipse, PathPatch, Polygon

    ev = evaluation if isinstance(evaluation, ptzcov.Evaluation) else ptzcov.evaluate(evaluation)
    ax = _axes(ax)
    b = ev.boundaries
    for fill, regions in ((CELL_FILL, b["cells"]), (COMMON_FILL, b["common"])):
        for loops in regions:
            if loops:
                ax.add_patch(PathPatch(boundary_path(loops), facecolor=fill, edgecolor="black",
                                       linewidth=0.8))
    if tracks is not None:
        tracks = np.asarray(tracks)
        for i in range(tracks.shape[1]):
            ax.plot(tracks[:, i, 0], tracks[:, i, 1], color=TRACK_COLOR, linewidth=1.0)
    d = ev.scenario.to_dict()
    ax.add_patch(Polygon(np.array(d["region"], dtype=np.float64), closed=True, fill=False,
                         edgecolor="black", linewidth=1.2))
    for i, agent in enumerate(d["agents"]):
        ga, gb = ev.guaranteed_axes[i]
        if ga > 0 and gb > 0:
            ax.add_patch(Ellipse(tuple(ev.centres[i]), 2 * ga, 2 * gb,
                                 angle=math.degrees(agent["theta"]), fill=False,
                                 edgecolor="red", linestyle="--", linewidth=0.8))
        ax.plot(agent["x"], agent["y"], "k.", markersize=5)
        if numbers:
            ax.annotate(str(i), (agent["x"], agent["y"]), textcoords="offset points",
                        xytext=(3, 3), fontsize=8)
    ax.set_aspect("equal")
    ax.autoscale_view()
    return ax


def objective(
    runs: ptzcov.Simulation | Sequence[ptzcov.Simulation],
    ax: Axes | None = None,
    labels: Sequence[str] | None = None,
) -> Axes:
    """H(t) of one or more runs, axes ``t (s)`` and ``H``; PTZ runs solid black and
    downward-facing dashed red by default, as the paper's Figs. 3 and 5."""
    if isinstance(runs, ptzcov.Simulation):
        runs = [runs]
    ax = _axes(ax)
    for k, run in enumerate(runs):
        ptz = run.summary.get("camera") == "ptz"
        label = labels[k] if labels else ("PTZ" if ptz else "downward-facing")
        ax.plot(run.time, run.H, color="black" if ptz else "red",
                linestyle="-" if ptz else "--", linewidth=1.5, label=label)
    ax.set_xlabel("t (s)")
    ax.set_ylabel("H")
    ax.legend()
    return ax


def trajectories(run: ptzcov.Simulation, ax: Axes | None = None) -> Axes:
    """The final partition with each agent's ground track over the run."""
    return partition(ptzcov.evaluate(run.final), ax, tracks=run.ground_tracks)
