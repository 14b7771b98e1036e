"""The paper's two case studies from Python: each run with PTZ and with downward-facing cameras
(as `ptzcov reproduce`: the downward variant sets camera = "downward" and h = 0), written as PNG
figures: the initial partition, the final partition with the ground tracks, and H(t) of both
runs (the paper's Figs. 2-5).

    python examples/python/case_studies.py [--out DIR] [--t-final SECONDS]

Run from the repository root after `maturin develop --release` (see the README's Python section).
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import ptzcov  # noqa: E402
import ptzcov.plot  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def downward(scenario: ptzcov.Scenario) -> ptzcov.Scenario:
    d = scenario.to_dict()
    d["camera"] = "downward"
    for agent in d["agents"]:
        agent["h"] = 0.0
    return ptzcov.Scenario.from_dict(d)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=Path("out/python"))
    parser.add_argument("--t-final", type=float, default=None,
                        help="simulate this long instead of the scenarios' t_final")
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for case in ("I", "II"):
        ptz = ptzcov.load_scenario(str(ROOT / "data" / f"case_study_{case}.json"))
        runs = []
        for camera, scenario in (("ptz", ptz), ("downward", downward(ptz))):
            start = time.perf_counter()
            run = ptzcov.simulate(scenario, t_final=args.t_final)
            runs.append(run)
            s = run.summary
            print(f"{case}-{camera}: H {s['initial_H']:.6f} -> {s['final_H']:.6f}, "
                  f"{s['stop']} at t = {s['end_time']:.1f} s, "
                  f"{time.perf_counter() - start:.2f} s")
            for name, ax in (("initial", ptzcov.plot.partition(scenario)),
                             ("final", ptzcov.plot.trajectories(run))):
                ax.set_title(f"case {case}, {camera}: {name}")
                path = args.out / f"{case}-{camera}-{name}.png"
                ax.figure.savefig(path, dpi=150)
                plt.close(ax.figure)
                print(f"  wrote {path}")
        ax = ptzcov.plot.objective(runs)
        ax.set_title(f"case {case}: H(t)")
        path = args.out / f"{case}-objective.png"
        ax.figure.savefig(path, dpi=150)
        plt.close(ax.figure)
        print(f"  wrote {path}")


if __name__ == "__main__":
    main()
