"""Where runs execute: a local process pool or a dask cluster, behind one Executor interface.

    scheduler=None           ProcessPoolExecutor(workers), 'spawn' context
    scheduler="local"        distributed.LocalCluster(n_workers=workers, threads_per_worker=1)
    scheduler="tcp://h:8786" distributed.Client(address) of a running scheduler

dask is the optional extra `cluster` and is imported only when a scheduler is asked for.
"""

from __future__ import annotations

import logging
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Iterator
from concurrent.futures import Executor, Future, ProcessPoolExecutor
from contextlib import contextmanager
from typing import Any

from swarm_pymunk.errors import RunError

__all__ = ["ExecutorHandle", "SweepRuntimeError", "open_executor"]


class SweepRuntimeError(RunError):
    """The sweep itself cannot go on (no scheduler, missing extra, store not writable)."""


CONNECT_TIMEOUT = 20.0
"""Seconds to wait for a remote dask scheduler to answer."""

PARENT_POLL = 1.0
"""Seconds between a pool worker's checks that the sweep process is still alive."""


def _exit_with_parent(parent: int) -> None:
    """Pool initializer: end this worker when the sweep process dies (e.g. SIGKILLed).

    An idle worker of a killed parent otherwise waits on its queue forever.
    """

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(PARENT_POLL)
        os._exit(1)

    threading.Thread(target=watch, name="exit-with-parent", daemon=True).start()


@contextmanager
def _children_ignore_ctrl_c() -> Iterator[None]:
    """Start processes inside this block with SIGINT ignored: Ctrl-C is the sweep's to handle.

    A terminal's Ctrl-C is sent to the whole foreground process group: a pool worker or a
    dask worker that took it would print its own traceback, or end a run early, while the
    sweep process stops them anyway. An ignored signal stays ignored across exec, so a
    worker started here never sees it (the sweep process terminates its workers when
    interrupted). Only the main thread can change the handler; elsewhere this does nothing.
    """
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


class _Pool(ProcessPoolExecutor):
    """A spawn-context process pool whose workers ignore Ctrl-C (see _children_ignore_ctrl_c).

    Workers are started on demand by `submit`; only a submit that may start one changes
    the handler (a Ctrl-C in that millisecond is lost: a second one stops the sweep).
    """

    def submit(self, fn: Any, /, *args: Any, **kwargs: Any) -> Future[Any]:
        if len(getattr(self, "_processes", None) or {}) >= (self._max_workers or 0):
            return super().submit(fn, *args, **kwargs)
        with _children_ignore_ctrl_c():
            return super().submit(fn, *args, **kwargs)


CANCEL_GRACE = 1.0
"""Seconds a terminated pool worker gets to exit before it is killed."""


def _stop_workers(workers: list[Any], manager: threading.Thread | None) -> None:
    """Terminate the pool's workers, kill those left after CANCEL_GRACE s, join the manager.

    A terminated worker mid-run stops that run at a step boundary (the run's own SIGTERM
    handling) and then waits on the pool's queue forever, and the manager thread (which
    Python joins at exit) waits for it: hence the kill. Joining the manager thread here
    matters too: Python 3.11's exit hook writes to the pool's wakeup pipe without the pool's
    lock, and prints `OSError: [Errno 9] Bad file descriptor` when the manager thread closes
    that pipe at the same moment.
    """
    for kill in (False, True):
        for w in workers:
            if w.is_alive():
                w.kill() if kill else w.terminate()
        if manager is not None:
            manager.join(timeout=CANCEL_GRACE)
        if manager is None or not manager.is_alive():
            return


class ExecutorHandle:
    """An Executor plus what the runner needs to drive it: capacity and restart.

    Attributes:
        executor: the concurrent.futures.Executor runs are submitted to.
        kind: 'process' or 'dask'.
        description: for the log line, e.g. '2 local processes'.
    """

    def __init__(self, workers: int | None = None, scheduler: str | None = None):
        if workers is not None and workers < 1:
            raise SweepRuntimeError(f"--workers: expected a positive integer, got {workers}")
        self._workers = workers or os.cpu_count() or 1
        self._scheduler = scheduler
        self._client: Any = None
        self._cluster: Any = None
        self._threads = 0
        self._threads_at = 0.0
        if scheduler is None:
            self.kind = "process"
            self.executor: Executor = self._pool()
            self.description = f"{self._workers} local process{'es' if self._workers > 1 else ''}"
        else:
            self.kind = "dask"
            self.executor = self._dask(scheduler)

    def _pool(self) -> ProcessPoolExecutor:
        # spawn: a fresh interpreter per worker, no inherited locks or threads (dask's default too).
        return _Pool(
            max_workers=self._workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_exit_with_parent,
            initargs=(os.getpid(),),
        )

    def _dask(self, scheduler: str) -> Executor:
        try:
            from distributed import Client, LocalCluster
        except ImportError:
            raise SweepRuntimeError(
                "--scheduler needs dask.distributed: install the 'cluster' extra "
                "(pip install 'swarm_pymunk[cluster]')"
            ) from None
        if scheduler == "local":
            try:
                # the nannies start their workers in here (a Ctrl-C during these seconds
                # is lost; the next one stops the sweep)
                with _children_ignore_ctrl_c():
                    self._cluster = LocalCluster(
                        n_workers=self._workers,
                        threads_per_worker=1,
                        processes=True,
                        host="127.0.0.1",
                        dashboard_address=None,
                        # its workers' WARNING lines (a run cancelled by Ctrl-C, a worker
                        # killed at close) would break the progress bar; errors still show
                        silence_logs=logging.ERROR,
                    )
                self._client = Client(self._cluster)
            except Exception as exc:
                self.close()
                raise SweepRuntimeError(f"cannot start a local dask cluster: {exc}") from exc
            self.description = f"a local dask cluster of {self._workers} workers"
        else:
            try:
                self._client = Client(scheduler, timeout=CONNECT_TIMEOUT)
            except Exception as exc:
                raise SweepRuntimeError(
                    f"cannot connect to the dask scheduler at {scheduler}: {exc}"
                ) from exc
            n = self._nthreads()
            self.description = f"the dask scheduler at {scheduler} ({n} worker threads now)"
        return self._client.get_executor()

    def _nthreads(self) -> int:
        now = time.monotonic()
        if now - self._threads_at > 5.0:
            try:
                self._threads = sum(self._client.nthreads().values())
            except Exception:  # a flaky scheduler connection only affects the queue depth
                pass
            self._threads_at = now
        return self._threads

    def capacity(self) -> int:
        """How many runs to keep submitted at once (bounded, so a kill loses few runs)."""
        if self.kind == "process":
            return 2 * self._workers
        # An adaptive cluster may have no workers yet: keep a few queued on the scheduler.
        return max(2 * self._nthreads(), 4)

    def restart(self) -> None:
        """Replace a broken process pool (a worker died) with a fresh one."""
        if self.kind != "process":
            return
        self.executor.shutdown(wait=False, cancel_futures=True)
        self.executor = self._pool()

    def close(self, cancel: bool = False) -> None:
        """Shut the executor down and any cluster.

        With `cancel` (Ctrl-C, SIGTERM): queued runs are cancelled and the local workers
        terminated, so the sweep exits now instead of waiting for the runs in flight (they
        are lost, as the README says; finished ones are in the store).
        """
        executor = getattr(self, "executor", None)
        if isinstance(executor, ProcessPoolExecutor):
            # private, but the only handle on the workers before Python 3.14's
            # terminate_workers(): without it, exiting waits for every run in flight
            workers = list((getattr(executor, "_processes", None) or {}).values())
            manager = getattr(executor, "_executor_manager_thread", None)  # shutdown forgets it
            executor.shutdown(wait=not cancel, cancel_futures=cancel)
            if cancel:
                _stop_workers(workers, manager)
        elif executor is not None:
            executor.shutdown(wait=not cancel)  # dask's ClientExecutor: wait=False cancels
        if self._client is not None:
            self._client.close()
            self._client = None
        if self._cluster is not None:
            self._cluster.close()
            self._cluster = None


def open_executor(workers: int | None = None, scheduler: str | None = None) -> ExecutorHandle:
    """An ExecutorHandle: `workers` local processes, or the dask `scheduler` ('local' / address)."""
    return ExecutorHandle(workers, scheduler)
