"""Stop a run cleanly on Ctrl-C or SIGTERM: a flag the loop checks between physics steps."""

from __future__ import annotations

import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from types import FrameType
from typing import Any


class GracefulStop:
    """Turn the first SIGINT (Ctrl-C) or SIGTERM (Slurm, `timeout`) into a flag.

    A KeyboardInterrupt raised inside compiled code (numba, Chipmunk) can surface as a
    SystemError; stopping at a step boundary keeps the recorded state whole. A second signal
    interrupts at once. Only the main thread can own signal handlers: elsewhere (dask worker
    threads) nothing is installed, and a signal someone else handles (a sweep, a notebook)
    is left to them.

    Attributes:
        requested: a stop was asked for.
        signal_name: 'SIGINT' or 'SIGTERM', the signal that asked.
    """

    def __init__(self) -> None:
        self.requested = False
        self.signal_name = ""
        self._previous: dict[int, object] = {}
        if threading.current_thread() is not threading.main_thread():
            return
        for sig, default in (
            (signal.SIGINT, signal.default_int_handler),
            (signal.SIGTERM, signal.SIG_DFL),
        ):
            if signal.getsignal(sig) is default:
                self._previous[sig] = default
                signal.signal(sig, self._handle)

    def _handle(self, signum: int, frame: FrameType | None) -> None:
        if self.requested:
            self.restore()
            raise KeyboardInterrupt
        self.requested = True
        self.signal_name = signal.Signals(signum).name

    def restore(self) -> None:
        """Put the previous handlers back."""
        for sig, previous in self._previous.items():
            signal.signal(sig, previous)
        self._previous.clear()


@contextmanager
def sigterm_as_interrupt() -> Iterator[None]:
    """Treat SIGTERM (Slurm's time limit, `timeout`) like Ctrl-C inside the block."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def handler(signum: int, frame: Any) -> None:
        raise KeyboardInterrupt

    previous = signal.signal(signal.SIGTERM, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)
