"""A content-addressed cache of computed arrays on disk (fitted TPS systems, their grids).

Fitting a thin-plate spline through a few thousand constraint points is a dense solve that
takes seconds, and `check`, `run`, `render` and every test of a letter scenario fit the same
system again. The cache stores the solution under a hash of everything it was computed from
(the inputs' exact bytes, a version tag of the computation, numpy's and scipy's versions), so a
hit returns bit-for-bit what a fresh computation on this machine returned when it was stored:
trajectories do not depend on whether the cache was warm.

Where: `$SWARM_PYMUNK_CACHE` if set (`off`, `none` or an empty value disable the cache), else
`$XDG_CACHE_HOME/swarm_pymunk`, else `~/.cache/swarm_pymunk`. Entries are `.npz` files written
under a temporary name and renamed, so concurrent writers (sweep workers, parallel tests) never
expose a half-written entry; an unreadable or inconsistent entry is ignored and recomputed, and
a cache directory that cannot be written is skipped silently (the cache only saves time).
"""

from __future__ import annotations

import hashlib
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

__all__ = ["cache_dir", "cached_arrays"]

_OFF = {"", "0", "off", "none", "false", "no"}


def cache_dir() -> Path | None:
    """The cache directory, or None when the cache is switched off."""
    env = os.environ.get("SWARM_PYMUNK_CACHE")
    if env is not None:
        return None if env.strip().lower() in _OFF else Path(env).expanduser()
    xdg = os.environ.get("XDG_CACHE_HOME")
    root = Path(xdg).expanduser() if xdg else Path.home() / ".cache"
    return root / "swarm_pymunk"


def _key(kind: str, parts: tuple[object, ...]) -> str:
    import scipy

    h = hashlib.sha256()
    for item in (kind, np.__version__, scipy.__version__, *parts):
        if isinstance(item, np.ndarray):
            a = np.ascontiguousarray(item)
            h.update(f"{a.dtype.str}{a.shape}".encode())
            h.update(a.tobytes())
        else:
            h.update(repr(item).encode())
        h.update(b"\x00")
    return h.hexdigest()


def cached_arrays(
    kind: str,
    parts: tuple[object, ...],
    compute: Callable[[], dict[str, np.ndarray]],
    names: tuple[str, ...],
) -> dict[str, np.ndarray]:
    """`compute()`, or what it returned for the same `kind` and `parts` before.

    Args:
        kind: what is computed, with a version tag (bump it when the computation changes).
        parts: its inputs: arrays (hashed by dtype, shape and bytes) and plain values (repr).
        compute: returns the arrays, name -> ndarray; called on a miss.
        names: the names `compute` returns (an entry missing one is a miss).
    """
    root = cache_dir()
    if root is None:
        return compute()
    path = root / kind.split("-")[0] / f"{_key(kind, parts)}.npz"
    try:
        with np.load(path, allow_pickle=False) as z:
            if set(names) <= set(z.files):
                return {name: z[name] for name in names}
    except (OSError, ValueError, EOFError, KeyError):
        pass  # absent, truncated or foreign: recompute and replace
    out = compute()
    _store(path, out)
    return out


def _store(path: Path, arrays: dict[str, np.ndarray]) -> None:
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=".npz")
    except OSError:
        return  # read-only home, full disk: the cache only saves time
    try:
        with os.fdopen(fd, "wb") as fh:
            np.savez(fh, **arrays)
        os.replace(tmp, path)
    except OSError:
        try:
            os.unlink(tmp)
        except OSError:
            pass
