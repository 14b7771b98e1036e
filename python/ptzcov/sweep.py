"""Sweeps: one function mapped over many scenarios, on a Dask cluster or a local process pool.

>>> import ptzcov
>>> rows = ptzcov.sweep(["data/case_study_I.json", "data/case_study_II.json"], "evaluate")
...                                                            # doctest: +SKIP

With ``client`` a ``dask.distributed.Client`` the tasks run on its cluster (a ``LocalCluster``
or a real one: ``Client("tcp://scheduler:8786")``); otherwise in a local process pool. The
scenarios travel as their JSON (a :class:`ptzcov.Scenario` pickles as its file), so a worker
needs only ``ptzcov`` installed, not the files.
"""

from __future__ import annotations

import functools
import os
from concurrent.futures import ProcessPoolExecutor
from typing import Any, Callable, Iterable

import ptzcov

#: The named functions: what each row holds.
ROWS = ("evaluate", "check_gradient", "simulate")


def _evaluate_row(scenario: ptzcov.Scenario) -> dict:
    ev = ptzcov.evaluate(scenario)
    return {"H": ev.H, "region_area": ev.areas["region"], "covered_area": ev.areas["covered"],
            "neutral_area": ev.areas["neutral"], "agents": len(ev.qualities),
            "common_regions": len(ev.common_regions),
            "empty_cells": int((ev.cell_pieces == 0).sum()), "kinks": int(ev.kinks.sum())}


def _check_gradient_row(scenario: ptzcov.Scenario, **options: Any) -> dict:
    r = ptzcov.check_gradient(scenario, **options)
    return {"components": len(r["components"]), "failures": r["failures"],
            "events": r["events"], "max_relative_error": r["max_relative_error"],
            "failed": [(c["agent"], c["state"]) for c in r["components"] if not c["ok"]]}


def _simulate_row(scenario: ptzcov.Scenario, **options: Any) -> dict:
    s = ptzcov.simulate(scenario, **options).summary
    counters = s.pop("kernel_counters", {})
    return {**s, **{f"kernel_{k}": v for k, v in counters.items()}}


_NAMED: dict[str, Callable[..., dict]] = {
    "evaluate": _evaluate_row,
    "check_gradient": _check_gradient_row,
    "simulate": _simulate_row,
}


def _task(index: int, scenario: Any, fn: Callable[..., Any]) -> dict:
    """One row: the scenario's index, then what ``fn`` gives (a dict's items, or ``value``);
    a scenario that does not load or evaluate gives its error instead of stopping the sweep."""
    try:
        if not isinstance(scenario, ptzcov.Scenario):
            scenario = (ptzcov.Scenario.from_dict(scenario) if isinstance(scenario, dict)
                        else ptzcov.load_scenario(os.fspath(scenario)))
        out = fn(scenario)
    except ValueError as e:
        return {"scenario": index, "error": str(e)}
    return {"scenario": index, **(out if isinstance(out, dict) else {"value": out})}


def _table(rows: list[dict], table: bool | None) -> Any:
    if table is False:
        return rows
    try:
        import pandas
    except ImportError:
        if table:
            raise
        return rows
    return pandas.DataFrame(rows)


def sweep(
    scenarios: Iterable[Any],
    fn: str | Callable[..., Any] = "evaluate",
    client: Any = None,
    *,
    max_workers: int | None = None,
    table: bool | None = None,
    **options: Any,
) -> Any:
    """Maps ``fn`` over ``scenarios`` and returns one row per scenario, in order.

    ``scenarios``: :class:`ptzcov.Scenario` objects, scenario dicts or paths of scenario files
    (made absolute against the current directory and read by the workers: on a cluster without
    a shared file system, pass loaded scenarios).
    ``fn``: ``"evaluate"`` (H, the areas, counts of agents, common regions, empty cells and
    kinks), ``"check_gradient"`` (components, failures, events, largest relative error, the
    failed components), ``"simulate"`` (the run's summary) or any picklable callable taking a
    scenario and returning a dict (or a value, put under ``value``); ``options`` are passed on
    (e.g. ``rel_tol=1e-6`` or ``t_final=10``). A scenario that raises ``ValueError`` (e.g.
    :class:`ptzcov.ScenarioError`) gives a row with its ``error`` instead.

    ``client``: a ``dask.distributed.Client`` to run on its cluster; ``None`` runs in a local
    process pool of ``max_workers`` processes (``max_workers=1``: in this process, serially).
    Rows come back as a list of dicts, or a pandas DataFrame when pandas is installed
    (``table=False`` forces the list, ``table=True`` insists on the DataFrame).
    """
    if isinstance(fn, str) and fn not in _NAMED:
        raise ValueError(f"fn: `{fn}` is not one of {', '.join(ROWS)} (or a callable)")
    func = _NAMED[fn] if isinstance(fn, str) else fn
    if options:
        func = functools.partial(func, **options)
    # Paths are resolved here, against the caller's working directory.
    items = [s if isinstance(s, (ptzcov.Scenario, dict)) else os.path.abspath(os.fspath(s))
             for s in scenarios]
    indices = range(len(items))
    if client is not None:
        futures = client.map(_task, indices, items, fn=func, pure=False)
        rows = client.gather(futures)
    elif max_workers == 1 or len(items) <= 1:
        rows = [_task(k, s, func) for k, s in zip(indices, items)]
    else:
        with ProcessPoolExecutor(max_workers=max_workers) as pool:
            rows = list(pool.map(_task, indices, items, [func] * len(items)))
    return _table(rows, table)
