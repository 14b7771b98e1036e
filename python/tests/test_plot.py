"""Plotting writes PNGs (Agg backend), the partition drawn from the exact arcs."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import ptzcov
import ptzcov.plot


def test_partition_objective_and_tracks_write_pngs(tmp_path):
    s = ptzcov.load_scenario("data/case_study_II.json")
    ax = ptzcov.plot.partition(ptzcov.evaluate(s))
    ax.figure.savefig(tmp_path / "partition.png")
    run = ptzcov.simulate(s, t_final=1.0)
    ax = ptzcov.plot.objective(run)
    ax.figure.savefig(tmp_path / "objective.png")
    ax = ptzcov.plot.trajectories(run)
    ax.figure.savefig(tmp_path / "tracks.png")
    for name in ("partition", "objective", "tracks"):
        data = (tmp_path / f"{name}.png").read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 5000, name


@pytest.mark.parametrize("path", ["data/partition_shapes.json", "data/case_study_I.json"])
def test_boundary_paths_follow_the_arcs(path):
    """Each cell's matplotlib path, flattened, encloses the cell's exact area and passes
    through its vertices."""
    ev = ptzcov.evaluate(ptzcov.load_scenario(path))
    for i, loops in enumerate(ev.boundaries["cells"]):
        if not loops:
            assert ev.cell_areas[i] == 0
            continue
        p = ptzcov.plot.boundary_path(loops)
        area = 0.0
        for poly in p.to_polygons(closed_only=True):
            x, y = poly[:, 0], poly[:, 1]
            area += 0.5 * (np.dot(x[:-1], y[1:]) - np.dot(x[1:], y[:-1]))
        # Bezier arcs deviate from the ellipse by ~1e-4 of the radius per quarter turn.
        assert area == pytest.approx(ev.cell_areas[i], rel=2e-3)
        for lp in loops:
            for arc in lp.arcs:
                assert np.min(np.abs(p.vertices - arc.end_point).sum(1)) == 0.0
