"""Execute RunSpecs on an executor, storing each row the moment its run finishes.

`execute_runs` is the engine under `runner.run_sweep` and the atlas: invalid runs are
written by this process, the rest run on a local process pool or a Dask cluster
(`executors`), bounded in flight; a worker that dies is replaced and its runs retried one
at a time, so a run that kills its worker becomes an error row.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, CancelledError, Future, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from swarm_pymunk.sweep.executors import ExecutorHandle, open_executor
from swarm_pymunk.sweep.expand import RunSpec
from swarm_pymunk.sweep.store import Store
from swarm_pymunk.sweep.worker import RunOptions, run_one

__all__ = ["DIED", "TABLE_EVERY", "Progress", "Task", "execute_runs"]

TABLE_EVERY = 30.0
"""Seconds between regenerations of results.csv while a sweep runs."""

Task = Callable[[RunSpec, RunOptions], dict[str, Any]]


class Progress:
    """What `run_sweep` reports as runs finish; these do nothing (the command draws a bar)."""

    def start(self, total: int, rows: list[dict[str, Any]]) -> None:
        """The sweep has `total` runs; `rows` were finished before (resumed)."""

    def add(self, row: dict[str, Any] | None) -> None:
        """One run finished (None: by another process sharing the store)."""

    def close(self) -> None:
        """The sweep stopped (finished, failed or interrupted)."""


def _crash_row(rs: RunSpec, message: str) -> dict[str, Any]:
    row: dict[str, Any] = {"run_id": rs.run_id, "seed": rs.seed, **rs.overrides}
    row.update(
        success=False,
        wall_time=None,
        task_time=None,
        error=message,
        status="error",
        reason="",
        traceback="",
        warnings=[],
        version=rs.version,
    )
    return row


DIED = "the worker process died while running this run (a crash in native code or the OOM killer)"


def _execute(
    runs: list[RunSpec],
    handle: ExecutorHandle,
    store: Store,
    options: RunOptions,
    progress: Progress,
    *,
    task: Task = run_one,
    every: Callable[[], None] | None = None,
) -> int:
    """Submit runs (bounded in flight), store each row as it completes; return rows stored.

    A process pool breaks when a worker dies (segfault, OOM kill): it is replaced, and the
    runs that were in flight are retried one at a time, so the run that kills its worker
    when alone is recorded as an error row and the innocent ones run normally.
    """
    d = _Dispatch(runs, handle, store, options, progress, task)
    last_table = time.monotonic()
    while d.pending or d.inflight:
        pool_broke = d.submit()
        done, _ = wait(list(d.inflight), timeout=1.0, return_when=FIRST_COMPLETED)
        broken = [b for b in map(d.settle, done) if b is not None]
        if broken or pool_broke:
            d.recover(broken, pool_broke)
        if every is not None and time.monotonic() - last_table > TABLE_EVERY:
            every()
            last_table = time.monotonic()
    return d.stored


class _Dispatch:
    """The runs of one `_execute`: pending, in flight, suspected of killing their worker."""

    def __init__(
        self,
        runs: list[RunSpec],
        handle: ExecutorHandle,
        store: Store,
        options: RunOptions,
        progress: Progress,
        task: Task,
    ):
        self.pending = deque(runs)
        self.inflight: dict[Future[dict[str, Any]], RunSpec] = {}
        self.suspects: set[str] = set()
        self.stored = 0
        self.handle, self.store, self.options, self.progress, self.task = (
            handle,
            store,
            options,
            progress,
            task,
        )

    def _put(self, row: dict[str, Any]) -> None:
        self.stored += self.store.put(row)
        self.progress.add(row)

    def submit(self) -> bool:
        """Fill the executor up to its capacity (one at a time while suspects remain).

        Returns:
            True when the pool was found broken while submitting.
        """
        capacity = 1 if self.suspects else self.handle.capacity()
        while self.pending and len(self.inflight) < capacity:
            rs = self.pending.popleft()
            if self.store.has(rs.run_id):  # another sweep on this store finished it meanwhile
                self.progress.add(None)
                continue
            try:
                self.inflight[self.handle.executor.submit(self.task, rs, self.options)] = rs
            except BrokenProcessPool:  # broke since the last wait
                self.pending.appendleft(rs)
                return True
        return False

    def settle(self, fut: Future[dict[str, Any]]) -> RunSpec | None:
        """Store a finished future's row; return its RunSpec if the pool broke under it."""
        rs = self.inflight.pop(fut)
        try:
            row = fut.result()
        except BrokenProcessPool:
            return rs
        except CancelledError:
            self.pending.appendleft(rs)
            return None
        except Exception as exc:  # the task itself never raises: infrastructure failed
            row = _crash_row(rs, f"the worker failed: {type(exc).__name__}: {exc}")
        self.suspects.discard(rs.run_id)
        self._put(row)
        return None

    def recover(self, broken: list[RunSpec], pool_broke: bool) -> None:
        """A broken pool: settle every unfinished future, restart, retry or blame a run."""
        rest, _ = wait(list(self.inflight))
        broken += [b for b in map(self.settle, rest) if b is not None]
        self.handle.restart()
        if len(broken) == 1 and not pool_broke:  # alone in the pool: this run kills it
            self.suspects.discard(broken[0].run_id)
            self._put(_crash_row(broken[0], DIED))
        else:
            self.suspects |= {b.run_id for b in broken}
            self.pending.extendleft(reversed(broken))


def _on_executor(
    runs: list[RunSpec],
    store: Store,
    options: RunOptions | None,
    workers: int | None,
    scheduler: str | None,
    progress: Progress,
    every: Callable[[], None] | None,
    task: Task,
) -> int:
    """Run on a freshly opened executor, closed (cancelling what is left) however it ends."""
    handle = open_executor(workers, scheduler)
    interrupted = True
    try:
        stored = _execute(
            runs, handle, store, options or RunOptions(), progress, task=task, every=every
        )
        interrupted = False
    finally:
        handle.close(cancel=interrupted)
    return stored


def execute_runs(
    runs: list[RunSpec],
    store: Store,
    *,
    options: RunOptions | None = None,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: Progress | None = None,
    every: Callable[[], None] | None = None,
    _task: Task = run_one,
) -> tuple[int, int]:
    """Run the RunSpecs that `store` does not have yet, storing each row as it finishes.

    The engine under `run_sweep`, for callers that design their own runs (the atlas):
    invalid combinations are written by this process, the rest run on a local process pool
    (`workers`), a loopback Dask LocalCluster (`scheduler='local'`) or a Dask scheduler.

    Args:
        runs: the runs (duplicates by run_id run once).
        store: where rows go; runs it has are skipped (resumed).
        options: what workers do besides simulating (success thresholds, kept results).
        workers: local processes (default os.cpu_count()), or the LocalCluster's size.
        scheduler: None (process pool), 'local' (Dask LocalCluster) or a scheduler address.
        progress: told of every finished run.
        every: called about every TABLE_EVERY seconds while runs go on.

    Returns:
        (runs stored now, runs found finished).

    Raises:
        SweepRuntimeError: the executor or scheduler cannot be started or reached.
    """
    runs = list({r.run_id: r for r in runs}.values())
    progress = progress or Progress()
    done = store.done_ids()
    to_run = [r for r in runs if r.run_id not in done]
    progress.start(len(runs), store.rows([r.run_id for r in runs]))
    ran = 0
    try:
        for rs in (r for r in to_run if r.invalid):  # nothing to simulate: the parent writes it
            row = run_one(rs)
            ran += store.put(row)
            progress.add(row)
        to_simulate = [r for r in to_run if not r.invalid]
        if to_simulate:
            ran += _on_executor(
                to_simulate, store, options, workers, scheduler, progress, every, _task
            )
    finally:
        progress.close()
    return ran, len(runs) - len(to_run)
