"""A seeded property sweep: random swarms (including tied qualities, duplicate agents and empty
cells) whose analytic gradient is checked against finite differences of the exact H, on Dask.

    python examples/python/validation_sweep.py [--count N] [--seed S] [--scheduler ADDRESS]

Without --scheduler it starts a LocalCluster of 2 workers on loopback; with
--scheduler tcp://HOST:8786 it runs on that cluster (each worker needs ptzcov installed; the
scenarios travel as JSON). Prints the failures, the counts and the timing; exit code 1 if a
component failed.
"""

from __future__ import annotations

import argparse
import math
import random
import sys
import time
from pathlib import Path

import ptzcov

ROOT = Path(__file__).resolve().parents[2]
LIMITS = {"z_min": 0.3, "z_max": 2.0, "h_max": 0.8, "delta_min": 0.25, "delta_max": 0.6}


def inside(p: tuple, region: list) -> bool:
    """Whether point p lies inside the convex counter-clockwise polygon, 0.05 clear of its
    edges."""
    for (x0, y0), (x1, y1) in zip(region, region[1:] + region[:1]):
        cross = (x1 - x0) * (p[1] - y0) - (y1 - y0) * (p[0] - x0)
        if cross < 0.05 * math.hypot(x1 - x0, y1 - y0):
            return False
    return True


def random_swarm(rng: random.Random, region: list) -> dict:
    """A scenario on the case studies' region: 2-7 agents drawn inside it, some duplicated
    (identical footprints, so tied qualities and common regions), some mirrored in pan (equal
    quality, a tie without a duplicate), some so high or narrow their guaranteed region is
    empty or covered by another's (an empty cell)."""
    agents = []
    for _ in range(rng.randint(2, 7)):
        kind = rng.random()
        if agents and kind < 0.15:
            agents.append(dict(agents[rng.randrange(len(agents))]))  # a duplicate
            continue
        x, y = rng.uniform(0.2, 2.9), rng.uniform(0.1, 2.2)
        while not inside((x, y), region):
            x, y = rng.uniform(0.2, 2.9), rng.uniform(0.1, 2.2)
        a = {"x": x, "y": y,
             "z": rng.uniform(0.5, 1.9), "theta": rng.uniform(-math.pi, math.pi),
             "h": rng.uniform(-0.5, 0.5), "delta": rng.uniform(0.27, 0.58),
             "r": rng.choice([0.02, 0.05, 0.1]), **LIMITS}
        if agents and kind < 0.25:  # the same z and zoom as another: equal quality
            other = agents[rng.randrange(len(agents))]
            a.update(z=other["z"], h=-other["h"], delta=other["delta"])
        elif kind < 0.32:  # large uncertainty: the guaranteed region may vanish
            a["r"] = rng.uniform(0.3, 0.6)
        agents.append(a)
    return {"region": region, "camera": "ptz", "density": {"kind": "uniform"},
            "agents": agents}


def scenarios(count: int, seed: int) -> list:
    rng = random.Random(seed)
    region = ptzcov.load_scenario(str(ROOT / "data" / "case_study_II.json")).to_dict()["region"]
    return [random_swarm(rng, region) for _ in range(count)]


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=40)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--scheduler", help="address of a Dask scheduler, e.g. tcp://host:8786")
    parser.add_argument("--rel-tol", type=float, default=1e-6)
    parser.add_argument("--abs-tol", type=float, default=1e-9)
    args = parser.parse_args()
    from dask.distributed import Client, LocalCluster

    if args.scheduler:
        client, cluster = Client(args.scheduler), None
    else:
        cluster = LocalCluster(n_workers=2, threads_per_worker=1, host="127.0.0.1",
                               dashboard_address=None)
        client = Client(cluster)
    try:
        items = scenarios(args.count, args.seed)
        start = time.perf_counter()
        rows = ptzcov.sweep(items, "check_gradient", client=client, table=False,
                            rel_tol=args.rel_tol, abs_tol=args.abs_tol)
        seconds = time.perf_counter() - start
        evals = ptzcov.sweep(items, "evaluate", client=client, table=False)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    invalid = [r for r in rows if "error" in r]
    failed = [r for r in rows if r.get("failures")]
    for r in failed:
        print(f"scenario {r['scenario']}: {r['failures']} of {r['components']} components "
              f"fail: {r['failed']} (max relative error {r['max_relative_error']:.2e})")
    for r in invalid:
        print(f"scenario {r['scenario']} refused: {r['error'].splitlines()[0]}")
    ok = [e for e in evals if "error" not in e]
    print(f"{len(rows)} scenarios (seed {args.seed}): "
          f"{len(rows) - len(invalid)} checked, {len(invalid)} refused by validation, "
          f"{len(failed)} with failing components; "
          f"{sum(e['common_regions'] > 0 for e in ok)} with common regions, "
          f"{sum(e['empty_cells'] > 0 for e in ok)} with empty cells, "
          f"{sum(e['kinks'] > 0 for e in ok)} with kinks; "
          f"gradient check {seconds:.2f} s ({seconds / max(len(rows), 1) * 1e3:.1f} ms each)")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
