"""The atlas's refinement stage on its runs: `--only`, the breaking points, their JSON.

Between stage 1 (the ladders) and stage 2 (pairs): every numeric factor's breaking points
per mode (`points`), the explanation checks (`mechanisms`), and breaking_points.json.
"""

from __future__ import annotations

import json
from typing import TYPE_CHECKING, Any

from swarm_pymunk.atlas.design import Factor
from swarm_pymunk.atlas.points import DURATION_FACTOR, Settings, find_points, write_json

if TYPE_CHECKING:
    from pathlib import Path

    from swarm_pymunk.atlas.records import AtlasResult, Runs
    from swarm_pymunk.schema.scenario import Scenario
    from swarm_pymunk.sweep.expand import RunSpec

__all__ = ["IN_PROCESS", "select_factors", "stage_points", "write_points"]

IN_PROCESS = 8
"""Refinement rounds of at most this many new runs are simulated in the atlas's process."""


def select_factors(factors: list[Factor], only: list[str] | None) -> list[Factor]:
    """The factors named by `--only` (all when None), in the table's order.

    Raises:
        InputError: a name that is not a factor of this scenario (one line, the valid names).
    """
    if not only:
        return factors
    from swarm_pymunk.errors import InputError

    names = [f.name for f in factors]
    unknown = [n for n in only if n not in names]
    if unknown:
        raise InputError(
            f"--only: no factor {unknown[0]!r} in this scenario's atlas (factors: "
            f"{', '.join(names)})"
        )
    return [f for f in factors if f.name in only]


def _key(v: Any) -> str:
    return json.dumps(v, sort_keys=True, default=str)


class _Cells:
    """rows(factor, [(value, seed)], duration) on the atlas's store (`points.Rows`)."""

    def __init__(self, runs: Runs):
        self.runs = runs
        self.specs: dict[str, RunSpec] = {}

    def _run(self, specs: list[RunSpec]) -> None:
        """Run a refinement round here (at most IN_PROCESS new runs, or one worker), or pooled.

        A fresh process pool per round of a few runs costs more than the runs themselves.
        """
        done = self.runs.store.done_ids()
        todo = [r for r in {r.run_id: r for r in specs}.values() if r.run_id not in done]
        e = self.runs.execute
        pooled = e["scheduler"] is not None or (e["workers"] or 2) > 1
        if pooled and len(todo) > IN_PROCESS:
            self.runs.run(specs)
            return
        from swarm_pymunk.sweep.worker import run_one

        options = self.runs.options()
        for r in todo:
            self.runs.ran += self.runs.store.put(run_one(r, options))

    def __call__(
        self, f: Factor, cells: list[tuple[Any, int]], duration: float
    ) -> list[dict[str, Any]]:
        by_value: dict[str, tuple[Any, list[int]]] = {}
        for v, s in cells:
            by_value.setdefault(_key(v), (v, []))[1].append(s)
        specs = [
            r
            for v, seeds in by_value.values()
            for r in self.runs.expand({f.key: [v]}, f.context, sorted(set(seeds)), duration)
        ]
        self._run(specs)
        for r in specs:
            self.specs[r.run_id] = r
        by_id = {r.run_id: r for r in specs}
        got = self.runs.rows(specs)
        return [{**row, f.key: by_id[row["run_id"]].overrides[f.key]} for row in got]


def stage_points(
    runs: Runs, scenario: Scenario, result: AtlasResult, settings: Settings
) -> list[RunSpec]:
    """Refine every numeric factor's breaking points into result.points; the runs it made."""
    from swarm_pymunk.atlas.mechanisms import explanation_checks

    cells = _Cells(runs)
    for fr in result.factors:
        f = fr.factor
        if not f.numeric or not fr.levels[f.nominal_index].rate >= 0.5:
            continue
        ladder = runs.expand({f.key: list(f.levels)}, f.context)
        by_id = {r.run_id: r for r in ladder}
        rows = [{**row, f.key: by_id[row["run_id"]].overrides[f.key]} for row in runs.rows(ladder)]
        result.points += find_points(f, rows, result.criteria[f.name], cells, settings)
    result.checks = explanation_checks(runs, scenario, result, settings, cells)
    return list(cells.specs.values())


def write_points(result: AtlasResult) -> Path:
    """breaking_points.json in result.out (`points.write_json`)."""
    meta = {
        "quick": result.quick,
        "screening_seeds": list(result.plan.seeds),
        "duration": result.plan.duration,
        "duration_check": result.plan.duration * DURATION_FACTOR,
        "criteria": {
            name: [{"mode": c.mode, "metric": c.metric, "min": c.low, "max": c.high} for c in crit]
            for name, crit in result.criteria.items()
        },
        "checks": result.checks,
    }
    return write_json(result.out, result.scenario, result.points, meta)
