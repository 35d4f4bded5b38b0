"""The commands of many runs: sweep and atlas, with their progress bar."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from swarm_pymunk.cli.lines import _warnings_as_lines
from swarm_pymunk.errors import ScenarioWarning


def _sweep(args: argparse.Namespace) -> int:
    from swarm_pymunk.input import budget
    from swarm_pymunk.run.interrupts import sigterm_as_interrupt
    from swarm_pymunk.sweep import SweepWarning, default_out, run_sweep

    limit = budget.memory_limit(args.memory_limit, machine=True)
    try:
        with sigterm_as_interrupt(), _warnings_as_lines(SweepWarning, ScenarioWarning):
            summary = run_sweep(
                args.sweep,
                out=args.out,
                workers=args.workers,
                scheduler=args.scheduler,
                progress=_SweepBar(args.quiet),
                memory_limit=limit,
            )
    except KeyboardInterrupt:
        where = args.out if args.out is not None else default_out(args.sweep)
        print(
            f"interrupted: finished runs are in {where}; run the same command again to resume",
            file=sys.stderr,
        )
        return 1
    if not args.quiet:
        print(
            f"{summary.total} runs ({summary.resumed} resumed, {summary.ran} run now): "
            f"{summary.succeeded} succeeded, {summary.failed} failed; "
            f"{summary.csv_path}, {summary.summary_path}",
            file=sys.stderr,
        )
    return 0


def _atlas(args: argparse.Namespace) -> int:
    from swarm_pymunk.atlas import default_out, run_atlas
    from swarm_pymunk.atlas.options import refine_kwargs
    from swarm_pymunk.input import budget
    from swarm_pymunk.run.interrupts import sigterm_as_interrupt
    from swarm_pymunk.sweep import SweepWarning

    try:
        with sigterm_as_interrupt(), _warnings_as_lines(SweepWarning, ScenarioWarning):
            result = run_atlas(
                args.scenario,
                quick=args.quick,
                out=args.out,
                workers=args.workers,
                scheduler=args.scheduler,
                progress=_SweepBar(args.quiet, "atlas"),
                memory_limit=budget.memory_limit(args.memory_limit, machine=True),
                videos=not args.no_videos,
                **refine_kwargs(args),
            )
    except KeyboardInterrupt:
        where = args.out if args.out is not None else default_out(args.scenario)
        print(f"interrupted: finished runs are in {where}; run it again to resume", file=sys.stderr)
        return 1
    if not args.quiet:
        for line in result.findings:
            print(f"  {line}")
        print(
            f"{result.total} runs ({result.resumed} resumed, {result.ran} run now) in "
            f"{result.wall_time:.0f} s: {result.html}, {result.png}",
            file=sys.stderr,
        )
    return 0


class _SweepBar:
    """A sweep's tqdm bar: done / failed / left in the postfix, tqdm's ETA."""

    def __init__(self, quiet: bool, desc: str = "sweep"):
        self.quiet, self.bar, self.done, self.failed, self.total = quiet, None, 0, 0, 0
        self.desc = desc

    def start(self, total: int, rows: list[dict[str, Any]]) -> None:
        from tqdm.auto import tqdm

        self.total, self.done = total, len(rows)
        self.failed = sum(r.get("status") != "completed" for r in rows)
        self.bar = tqdm(
            total=total,
            initial=self.done,
            unit="run",
            desc=self.desc,
            disable=self.quiet,
            dynamic_ncols=True,
            smoothing=0.05,
            file=sys.stderr,
        )
        self._postfix()

    def _postfix(self) -> None:
        if self.bar is not None:
            left = self.total - self.done
            self.bar.set_postfix(done=self.done, failed=self.failed, left=left, refresh=False)

    def add(self, row: dict[str, Any] | None) -> None:
        self.done += 1
        if row is not None and row.get("status") != "completed":
            self.failed += 1
        self._postfix()
        if self.bar is not None:
            self.bar.update(1)

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()
