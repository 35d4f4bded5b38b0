"""Run a sweep: expand, skip what the store has, execute the rest, write the table and summary.

    summary = run_sweep("scenarios/sweeps/mass-friction.yaml", workers=2)

The parent process is the only writer: it stores each row the moment its future completes,
so a killed sweep resumes where it stopped when run again with the same `out`.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from swarm_pymunk.errors import InputError
from swarm_pymunk.input.budget import Estimate, check, expansion_estimate, sweep_estimate
from swarm_pymunk.input.scenario import default_name
from swarm_pymunk.run.interrupts import sigterm_as_interrupt
from swarm_pymunk.sweep.dispatch import Progress, Task, execute_runs
from swarm_pymunk.sweep.executors import SweepRuntimeError
from swarm_pymunk.sweep.expand import RunSpec, count_runs, expand
from swarm_pymunk.sweep.load import load_sweep
from swarm_pymunk.sweep.spec import SweepSpec
from swarm_pymunk.sweep.store import STORE_NAME, Store
from swarm_pymunk.sweep.summary import pick_best_worst, write_summary
from swarm_pymunk.sweep.table import write_tables
from swarm_pymunk.sweep.worker import RunOptions, run_one

__all__ = [
    "Progress",
    "SweepSummary",
    "check_runs_memory",
    "default_out",
    "execute_runs",
    "render_run_video",
    "run_sweep",
    "sigterm_as_interrupt",
]


@dataclass(frozen=True, slots=True)
class SweepSummary:
    """What a sweep produced.

    Attributes:
        out: the output directory.
        total: runs in the sweep.
        ran: runs finished by this call.
        resumed: runs found finished in the store (skipped).
        succeeded: finished runs with success True.
        failed: finished runs whose status is not 'completed' (failed, error, invalid, ...).
        rows: flat rows of the finished runs, in sweep order (as in results.csv).
        csv_path: results.csv.
        summary_path: summary.md.
        best: row of the successful run with the lowest boundary_error_max, or None.
        worst: row of the run with the highest boundary_error_max, or None.
        wall_time: seconds this call took.
    """

    out: Path
    total: int
    ran: int
    resumed: int
    succeeded: int
    failed: int
    rows: list[dict[str, Any]]
    csv_path: Path
    summary_path: Path
    best: dict[str, Any] | None
    worst: dict[str, Any] | None
    wall_time: float

    @property
    def complete(self) -> bool:
        """True when every run of the sweep is in the table."""
        return len(self.rows) == self.total

    def dataframe(self) -> Any:
        """results.csv as a pandas DataFrame (pandas is optional: `notebook.load_table`)."""
        from swarm_pymunk.render.notebook import load_table

        return load_table(self.csv_path)

    def _repr_html_(self) -> str:
        """Jupyter's view: summary.md with its figures embedded."""
        from swarm_pymunk.render.notebook import markdown_html

        return markdown_html(self.summary_path.read_text(), self.out)


def default_out(spec_path: str | os.PathLike[str]) -> Path:
    """renders/sweeps/<sweep file stem, made a safe name>/ (relative to the working directory)."""
    return Path("renders") / "sweeps" / default_name(Path(spec_path))


def run_sweep(
    spec_path: str | os.PathLike[str] | SweepSpec,
    *,
    out: str | os.PathLike[str] | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Progress | None = None,
    memory_limit: int | None = None,
    _task: Task = run_one,
) -> SweepSummary:
    """Run every run of a sweep file that the store in `out` does not have yet.

    Args:
        spec_path: the sweep YAML file (or a loaded SweepSpec, then `out` is required).
        out: output directory (store, results.csv, summary.md, PNGs, runs/); default
            renders/sweeps/<sweep file stem>/.
        workers: local processes (default os.cpu_count()), or the LocalCluster's size.
        scheduler: None for a local process pool, 'local' for a loopback dask LocalCluster,
            or a dask scheduler address such as 'tcp://host:8786'.
        progress: told of every finished run (default: nothing is reported).
        memory_limit: bytes the sweep may hold (`swarm_pymunk.input.budget`), checked before the
            expansion (by run count) and before any run (largest run × parallel runs);
            None for no check.

    Returns:
        A SweepSummary; `rows` are the flat rows of results.csv.

    Raises:
        SweepError (a ScenarioError): the sweep file is invalid (before anything runs).
        BudgetError: the sweep would exceed `memory_limit` (before anything runs).
        StoreError: the store in `out` is damaged (before anything runs).
        SweepRuntimeError: the executor or scheduler cannot be started or reached.
        KeyboardInterrupt: after writing the table of the runs finished so far.
    """
    t0 = time.perf_counter()
    spec = load_sweep(spec_path)
    if out is None and isinstance(spec_path, SweepSpec):
        raise SweepRuntimeError("out is required when the sweep is given as a SweepSpec")
    out_dir = Path(out) if out is not None else default_out(spec_path)  # type: ignore[arg-type]
    parallel = (workers or os.cpu_count() or 1) if scheduler in (None, "local") else 1
    check(expansion_estimate(count_runs(spec)), memory_limit, "the sweep")
    runs = expand(spec)
    local = scheduler in (None, "local")
    check_runs_memory(runs, min(parallel, max(len(runs), 1)), memory_limit, local)
    store = _open_store(out_dir, spec)
    try:
        ran, resumed = _run_missing(
            runs, spec, out_dir, store, workers, scheduler, progress or Progress(), _task
        )
        rows = store.rows([r.run_id for r in runs])
    finally:
        store.close()
    return _finish(spec_path, spec, out_dir, runs, rows, ran, resumed, t0)


def check_runs_memory(runs: list[RunSpec], parallel: int, limit: int | None, local: bool) -> None:
    """The largest run's estimate, `parallel` at a time, plus the expanded runs.

    `local`: each parallel run is a process of this machine (budget.PER_PROCESS).
    """
    if limit is None or not runs:
        return
    worst = max(runs, key=lambda r: r.memory)
    advice = (
        f"the largest run ({worst.run_id}): record fewer frames (record.every), drop "
        "velocities (record.velocities: false), shorten duration or use fewer robots"
    )
    per_run = Estimate({"runs": worst.memory}, advice)
    check(sweep_estimate(len(runs), per_run, parallel, processes=local), limit, "the sweep")


def _open_store(out_dir: Path, spec: SweepSpec) -> Store:
    """Create the output directory, record the sweep file there, open the store."""
    from swarm_pymunk.results.resultdir import claim_kind

    if out_dir.exists() and not out_dir.is_dir():
        raise InputError(f"{out_dir}: is a file, not a directory: choose another --out")
    claim_kind(out_dir, "sweep")  # an atlas's or a run's directory is not a sweep's
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
        (out_dir / "sweep.yaml").write_text(
            yaml.safe_dump(spec.model_dump(mode="json", exclude_defaults=True), sort_keys=False)
        )
    except OSError as exc:
        raise SweepRuntimeError(f"cannot write the sweep output in {out_dir}: {exc}") from exc
    return Store(out_dir / STORE_NAME)


def _run_missing(
    runs: list[RunSpec],
    spec: SweepSpec,
    out_dir: Path,
    store: Store,
    workers: int | None,
    scheduler: str | None,
    progress: Progress,
    task: Task,
) -> tuple[int, int]:
    """Run what the store lacks; return (runs stored now, runs found finished)."""
    ids = [r.run_id for r in runs]
    keep = str((out_dir / "runs").resolve())
    options = RunOptions(
        success=spec.success,
        keep_dir=keep if spec.keep == "trajectories" else None,
        video_dir=keep if spec.videos == "all" else None,
    )
    try:
        ran, resumed = execute_runs(
            runs,
            store,
            options=options,
            workers=workers,
            scheduler=scheduler,
            progress=progress,
            every=lambda: write_tables(out_dir, store.rows(ids), spec.swept_keys),
            _task=task,
        )
    finally:
        write_tables(out_dir, store.rows(ids), spec.swept_keys)
    return ran, resumed


def _finish(
    spec_path: Any,
    spec: SweepSpec,
    out_dir: Path,
    runs: list[RunSpec],
    rows: list[dict[str, Any]],
    ran: int,
    resumed: int,
    t0: float,
) -> SweepSummary:
    """Best and worst runs (with their videos if asked), summary.md, and the SweepSummary."""
    best, worst = pick_best_worst(rows)
    videos = _videos(spec, out_dir, best, worst, rows, {r.run_id: r for r in runs})
    summary_path = write_summary(
        out_dir,
        rows,
        spec.swept_keys,
        title=_title(spec_path, spec),
        total=len(runs),
        best=best,
        worst=worst,
        videos=videos,
    )
    return SweepSummary(
        out=out_dir,
        total=len(runs),
        ran=ran,
        resumed=resumed,
        succeeded=sum(bool(r.get("success")) for r in rows),
        failed=sum(r.get("status") != "completed" for r in rows),
        rows=rows,
        csv_path=out_dir / "results.csv",
        summary_path=summary_path,
        best=best,
        worst=worst,
        wall_time=time.perf_counter() - t0,
    )


def _title(spec_path: Any, spec: SweepSpec) -> str:
    name = Path(spec_path).stem if not isinstance(spec_path, SweepSpec) else "sweep"
    return f"{name} (base {Path(spec.base).name})"


def _videos(
    spec: SweepSpec,
    out_dir: Path,
    best: dict[str, Any] | None,
    worst: dict[str, Any] | None,
    rows: list[dict[str, Any]],
    runs: dict[str, RunSpec],
) -> dict[str, str]:
    """run_id -> video path relative to out (or a note why there is none)."""
    wanted: list[dict[str, Any]] = []
    if spec.videos == "all":
        return {
            r["run_id"]: f"runs/{r['run_id']}/video.mp4"
            for r in rows
            if (out_dir / "runs" / r["run_id"] / "video.mp4").exists()
        }
    if spec.videos in ("best", "all") and best is not None:
        wanted.append(best)
    if spec.videos in ("worst", "all") and worst is not None:
        wanted.append(worst)
    out: dict[str, str] = {}
    for row in wanted:
        out[row["run_id"]] = render_run_video(out_dir, row, runs[row["run_id"]])
    return out


def render_run_video(out_dir: Path, row: dict[str, Any], rs: RunSpec) -> str:
    """Render one run's video (re-simulating it if its trajectory was not kept).

    Returns the video's path relative to `out_dir`, or a note of why there is none.
    """
    from swarm_pymunk.results.result import Result

    run_dir = out_dir / "runs" / row["run_id"]
    video = run_dir / "video.mp4"
    if video.exists():
        return str(video.relative_to(out_dir))
    try:
        from swarm_pymunk.render import render_video
    except ImportError as exc:
        return f"(no video: {exc})"
    try:
        if any((run_dir / name).exists() for name in ("trajectory.zarr", "trajectory.npz")):
            result = Result.load(run_dir)
        else:
            from swarm_pymunk import load_scenario, simulate

            # Runs are deterministic: simulating the resolved scenario again gives the same run.
            result = simulate(load_scenario(yaml.safe_load(rs.scenario_yaml)), out=run_dir)
            result.save(run_dir)
        render_video(result, video)
    except Exception as exc:  # a failed video is reported in the summary, not fatal
        return f"(no video: {type(exc).__name__}: {exc})"
    return str(video.relative_to(out_dir))
