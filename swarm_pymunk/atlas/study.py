"""Run the atlas: the three stages of `design` on the sweep machinery, then the page.

    result = run_atlas("scenarios/paper/fig4c-star-repulsion.yaml", quick=True, workers=2)

Every run goes through `sweep.expand` (so a run is the same RunSpec, with the same run_id,
as in a sweep) and `sweep.execute_runs` into one SQLite store in the output directory:
rerunning the command skips finished runs, and stages 2 and 3 are decided again from the
stored rows, so they resume too.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path
from typing import Any

from swarm_pymunk.atlas.analysis import breaking_points, interaction, level_stats
from swarm_pymunk.atlas.design import Factor, Plan, edge_level, factors_for, plan_for
from swarm_pymunk.atlas.modes import combined, criteria_for, derived, judge, judged, thresholds
from swarm_pymunk.atlas.page import write_page
from swarm_pymunk.atlas.points import Settings
from swarm_pymunk.atlas.records import AtlasResult, FactorResult, Grid, Pair
from swarm_pymunk.atlas.stage import select_factors, stage_points, write_points
from swarm_pymunk.atlas.text import findings
from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.sweep.dispatch import Progress, execute_runs
from swarm_pymunk.sweep.effects import describe, factor_effect
from swarm_pymunk.sweep.expand import RunSpec, expand
from swarm_pymunk.sweep.load import load_sweep
from swarm_pymunk.sweep.runner import check_runs_memory, render_run_video
from swarm_pymunk.sweep.spec import Threshold
from swarm_pymunk.sweep.store import STORE_NAME, Store
from swarm_pymunk.sweep.summary import pick_best_worst
from swarm_pymunk.sweep.table import write_tables
from swarm_pymunk.sweep.worker import RunOptions

__all__ = ["default_out", "run_atlas"]


def default_out(scenario_path: str | os.PathLike[str]) -> Path:
    """renders/atlas/<scenario file stem>/."""
    from swarm_pymunk.input.scenario import default_name

    return Path("renders") / "atlas" / default_name(Path(scenario_path))


class _Runs:
    """Expands cells into RunSpecs, executes what the store lacks, and hands back rows."""

    def __init__(self, path: Path, plan: Plan, store: Store, execute: dict[str, Any]):
        self.path, self.plan, self.store, self.execute = path, plan, store, execute
        self.specs: dict[str, RunSpec] = {}
        self.ran = self.resumed = 0

    def expand(
        self,
        parameters: dict[str, list[Any]],
        context: dict[str, Any],
        seeds: list[int] | None = None,
        duration: float | None = None,
    ) -> list[RunSpec]:
        """The runs of a grid over `parameters` (every seed), with fixed overrides."""
        spec = load_sweep(
            {
                "base": str(self.path),
                "parameters": parameters,
                "overrides": {**self.plan.fixed, **context},
                "seeds": list(self.plan.seeds if seeds is None else seeds),
                "duration": self.plan.duration if duration is None else duration,
                "success": self.plan.success,
                "invalid": "record",
            }
        )
        runs = expand(spec)
        for r in runs:
            self.specs[r.run_id] = r
        return runs

    def run(self, runs: list[RunSpec]) -> None:
        """Execute the runs the store lacks (all of them, deduplicated)."""
        e = self.execute
        local = e["scheduler"] in (None, "local")
        parallel = max(1, min(e["parallel"], len(runs)))
        check_runs_memory(runs, parallel, e["memory_limit"], local)
        options = self.options()
        ran, resumed = execute_runs(
            runs,
            self.store,
            options=options,
            workers=e["workers"],
            scheduler=e["scheduler"],
            progress=e["progress"],
        )
        self.ran += ran
        self.resumed += resumed

    def options(self) -> RunOptions:
        """What the workers do besides simulating: the plan's thresholds, `modes.derived`."""
        success = {k: Threshold(**v) for k, v in self.plan.success.items()}
        return RunOptions(success=success, derive=derived)

    def rows(self, runs: list[RunSpec]) -> list[dict[str, Any]]:
        """Stored rows of `runs`, in order (missing ones left out)."""
        return self.store.rows([r.run_id for r in runs])


def _key(v: Any) -> str:
    return json.dumps(v, sort_keys=True, default=str)


def _select(
    runs: list[RunSpec], rows: dict[str, dict[str, Any]], where: dict[str, Any]
) -> list[dict[str, Any]]:
    """Rows of the runs whose swept values match `where`."""
    want = {k: _key(v) for k, v in where.items()}
    return [
        rows[r.run_id]
        for r in runs
        if r.run_id in rows and all(_key(r.overrides.get(k)) == v for k, v in want.items())
    ]


def run_atlas(  # long: the three stages in order, each a few lines
    scenario_path: str | os.PathLike[str],
    *,
    quick: bool = False,
    out: str | os.PathLike[str] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Progress | None = None,
    memory_limit: int | None = None,
    videos: bool = True,
    only: list[str] | None = None,
    precision: float = 0.05,
    budget: int = 120,
    duration_check: bool = True,
) -> AtlasResult:
    """Run (or resume) the atlas of a scenario and write atlas.html and atlas.png.

    Args:
        scenario_path: the scenario file.
        quick: fewer levels, two seeds, one interaction grid (`design.QUICK`).
        out: output directory (default renders/atlas/<scenario stem>/).
        workers: local processes, or the LocalCluster's size.
        scheduler: None (process pool), 'local' (Dask LocalCluster) or an address.
        progress: told of every finished run, stage by stage.
        memory_limit: bytes the runs may hold (`swarm_pymunk.input.budget`), or None.
        videos: render the best and worst runs' videos.
        only: names of the factors to study (default: all), e.g. ['ground_friction'].
        precision: refine each breaking point until its 95 % interval is within ± this
            fraction of the estimate (`refine`) ...
        budget: ... or this many refinement runs are spent (per breaking point).
        duration_check: rerun the cells beside each breaking point at 2.5 × the duration.

    Raises:
        ScenarioError: the scenario is invalid. BudgetError, StoreError, SweepRuntimeError:
        as for `run_sweep`. KeyboardInterrupt: finished runs stay in the store.
    """
    t0 = time.perf_counter()
    path = Path(scenario_path).resolve()
    scenario = load_scenario(path)
    factors, plan = factors_for(scenario, quick=quick), plan_for(scenario, quick=quick)
    factors = select_factors(factors, only)
    out_dir = Path(out) if out is not None else default_out(scenario_path)
    _prepare(out_dir)
    result = AtlasResult(scenario.name, out_dir, quick, plan, tolerance=scenario.metrics.tolerance)
    result.criteria = {f.name: criteria_for(scenario, f.key) for f in factors}
    settings = Settings(precision, budget, duration=plan.duration, duration_check=duration_check)
    parallel = (workers or os.cpu_count() or 1) if scheduler in (None, "local") else 1
    execute = {
        "workers": workers,
        "scheduler": scheduler,
        "progress": progress,
        "memory_limit": memory_limit,
        "parallel": parallel,
    }
    with Store(out_dir / STORE_NAME) as store:
        runs = _Runs(path, plan, store, execute)
        ladders = _stage1(runs, factors, result)
        refined = stage_points(runs, scenario, result, settings)
        corners = _stage2(runs, result)
        grids = _stage3(runs, result)
        every = [r for group in (ladders, refined, corners, grids) for r in group]
        rows = runs.rows(list({r.run_id: r for r in every}.values()))
        write_tables(out_dir, rows, [f.key for f in factors])
        result.total = len({r.run_id for r in every})
        result.ran, result.resumed = runs.ran, result.total - runs.ran
        result.best, result.worst = pick_best_worst(rows)
        if videos:
            for row in (result.best, result.worst):
                if row is not None:
                    result.videos[row["run_id"]] = render_run_video(
                        out_dir, row, runs.specs[row["run_id"]]
                    )
    result.findings = findings(result)
    result.json = write_points(result)
    result.wall_time = time.perf_counter() - t0
    write_page(result)
    return result


def _prepare(out_dir: Path) -> None:
    from swarm_pymunk.errors import InputError
    from swarm_pymunk.results.resultdir import claim_kind
    from swarm_pymunk.sweep.executors import SweepRuntimeError

    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: is a file, not a directory: choose another --out")
    claim_kind(out_dir, "atlas")  # a sweep's or a run's directory is not an atlas's
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise SweepRuntimeError(f"cannot write the atlas in {out_dir}: {exc}") from exc
    claim_kind(out_dir, "atlas")  # marks it as an atlas's from now on


def _stage1(runs: _Runs, factors: list[Factor], result: AtlasResult) -> list[RunSpec]:
    """Every factor over its ladder, the others at nominal."""
    by_factor = {f.name: runs.expand({f.key: list(f.levels)}, f.context) for f in factors}
    every = [r for rs in by_factor.values() for r in rs]
    runs.run(every)
    rows = {r["run_id"]: r for r in runs.rows(every)}
    every_row = rows
    for f in factors:
        mine = by_factor[f.name]
        crit = result.criteria[f.name]  # success: every criterion of this factor's ladder
        rows = {
            r.run_id: {**every_row[r.run_id], "success": judge(every_row[r.run_id], crit)["all"]}
            for r in mine
            if r.run_id in every_row
        }
        why = thresholds(crit)
        levels = [level_stats(v, _select(mine, rows, {f.key: v}), why) for v in f.levels]
        table = [{**rows[r.run_id], f.key: r.overrides[f.key]} for r in mine if r.run_id in rows]
        note = describe(f.label, factor_effect(table, f.key), key=f.key)
        result.factors.append(FactorResult(f, levels, breaking_points(f, levels), note))
    return every


def _stage2(runs: _Runs, result: AtlasResult) -> list[RunSpec]:
    """Each pair of breaking factors at their edges (with the references in their context)."""
    edges = []
    for fr in result.factors:
        edge = edge_level(fr.factor, [lv.rate for lv in fr.levels]) if fr.factor.numeric else None
        if edge is not None:
            edges.append((fr.factor, edge))
    cells = []
    for i, (a, ea) in enumerate(edges):
        for b, eb in edges[i + 1 :]:
            context = {**a.context, **b.context}
            grid = {a.key: [a.nominal, ea], b.key: [b.nominal, eb]}
            cells.append((a, ea, b, eb, runs.expand(grid, context)))
    every = [r for *_, rs in cells for r in rs]
    if every:
        runs.run(every)
    stored = runs.rows(every)
    for a, ea, b, eb, rs in cells:
        crit = combined(result.criteria[a.name], result.criteria[b.name])
        rows = {r["run_id"]: r for r in judged(stored, crit)}  # metrics.success's modes
        sel = [
            _select(rs, rows, {a.key: va, b.key: vb})
            for va, vb in ((a.nominal, b.nominal), (ea, b.nominal), (a.nominal, eb), (ea, eb))
        ]
        i_rate, i_margin = interaction(*sel, tolerance=result.tolerance)
        both = level_stats(None, sel[3]).rate
        result.pairs.append(Pair(a, b, ea, eb, both, i_rate, i_margin))
    result.pairs.sort(key=lambda p: (-p.interaction, -abs(p.margin)))
    return every


def _stage3(runs: _Runs, result: AtlasResult) -> list[RunSpec]:
    """Full two-factor grids of the strongest pairs."""
    chosen = [p for p in result.pairs if p.interaction > 0 or abs(p.margin) > 0.1]
    chosen = chosen[: result.plan.grids]
    grids = []
    for p in chosen:
        context = {**p.a.context, **p.b.context}
        grids.append(
            (p, runs.expand({p.a.key: list(p.a.levels), p.b.key: list(p.b.levels)}, context))
        )
    every = [r for _, rs in grids for r in rs]
    if every:
        runs.run(every)
    stored = runs.rows(every)
    for p, rs in grids:
        crit = combined(result.criteria[p.a.name], result.criteria[p.b.name])
        rows = {r["run_id"]: r for r in judged(stored, crit)}  # metrics.success's modes
        rates = [
            [
                level_stats(None, _select(rs, rows, {p.a.key: va, p.b.key: vb})).rate
                for va in p.a.levels
            ]
            for vb in p.b.levels
        ]
        result.grids.append(Grid(p.a, p.b, rates))
    return every
