"""The memory a thin-plate-spline fit holds at its peak, checked against the limit in force.

A fit's size is first known where its constraints are placed (while a shape is built, so
also while a scenario with `range: auto` loads), before the dense system is allocated: the
command sets its memory limit around what it runs (`limited`), and the fit checks itself
against it (`check_fit`). Outside a command (the Python API) there is no limit.

Pure: imports only `errors`, so that shapes never reach the input layer.
"""

from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar

from swarm_pymunk.errors import InputError

__all__ = [
    "MEMORY_LIMIT_ENV",
    "TPS_COPIES",
    "FitTooLarge",
    "check_fit",
    "limited",
    "tps_fit_bytes",
]

MEMORY_LIMIT_ENV = "SWARM_PYMUNK_MEMORY_LIMIT"
"""The environment variable of the memory limit (`input.budget` reads it)."""
TPS_COPIES = 3
"""Dense (m+3)² float64 matrices a TPS fit holds at its peak: the system, its LU factors and
the solver's work copy (measured: 854 MiB peak for 5,940 constraints, 3 × 282 MiB)."""

_LIMIT: ContextVar[int | None] = ContextVar("swarm_pymunk_memory_limit", default=None)
"""The limit the command set for what it runs now (`limited`), bytes; None: no limit."""


class FitTooLarge(InputError):
    """A shape's fit that would exceed the memory limit in force."""


@contextmanager
def limited(limit: int | None) -> Iterator[None]:
    """Within the block, fits checked at their site (`check_fit`) obey `limit` bytes."""
    token = _LIMIT.set(limit)
    try:
        yield
    finally:
        _LIMIT.reset(token)


def tps_fit_bytes(n_points: int) -> int:
    """Peak bytes of fitting a thin-plate spline through `n_points` constraints."""
    return TPS_COPIES * 8 * (int(n_points) + 3) ** 2


def check_fit(n_points: int, key: str = "shape") -> None:
    """Raise FitTooLarge when a TPS fit of `n_points` would exceed the limit in force."""
    limit, need = _LIMIT.get(), tps_fit_bytes(n_points)
    if limit is None or need <= limit:
        return
    raise FitTooLarge(
        f"the fit of {key} would hold about {_mib(need)} in memory ({key} fit "
        f"({n_points:,} constraints)), above the limit of {_mib(limit)}: use a larger "
        f"{key}.spacing (fewer boundary points); or raise the limit with --memory-limit SIZE "
        f"or {MEMORY_LIMIT_ENV}=SIZE (e.g. 32G, or none)"
    )


def _mib(n: int) -> str:
    return f"{n / 2**20:.3g} MiB"
