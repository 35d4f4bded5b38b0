"""One process at a time writes into a result directory: an exclusive `flock` it holds.

The lock is held from `resultdir.claim` (a run) or the start of a render until the final
manifest is written, and goes with the process, a kill included.
"""

from __future__ import annotations

import fcntl
import os
from pathlib import Path

from swarm_pymunk.errors import ResultDirError

__all__ = ["lock", "release"]


_HELD: dict[str, int] = {}
"""Result directories this process is writing a run into: resolved path -> locked fd."""


def lock(directory: Path) -> None:
    """Hold an exclusive `flock` on `directory` for the run this process writes into it.

    A second process claiming the directory meanwhile is refused instead of replacing a
    live run's files; the lock goes with `release`, or with the process (a kill included).
    Where the file system cannot lock a directory, runs go unlocked, as before.

    Raises:
        ResultDirError: another live process holds the lock.
    """
    key = str(directory.resolve())
    if key in _HELD:
        return
    try:
        fd = os.open(directory, os.O_RDONLY)
    except OSError:
        return
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        os.close(fd)
        raise ResultDirError(
            directory,
            "another run is writing into it (or rendering it): choose another --out, "
            "or wait for it to end",
        ) from None
    except OSError:  # no locks on this file system
        os.close(fd)
        return
    _HELD[key] = fd


def release(directory: Path) -> None:
    """Drop this process's lock on `directory` (no-op when it holds none)."""
    fd = _HELD.pop(str(Path(directory).resolve()), None)
    if fd is not None:
        os.close(fd)
