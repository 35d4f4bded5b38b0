"""Is a polygon simple? The crossing edges of a polygon that doubles back on itself.

Edge k joins vertex k to vertex k+1 (the last edge closes the ring back to vertex 0).
Pure numpy; O(n²) edge pairs, vectorised a block of edges against all the others.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

MAX_POLYGON_POINTS = 5000
"""Most vertices of a polygon shape (its outline is resampled anyway: simplify larger ones)."""

BLOCK_PAIRS = 2**20
"""Edge pairs tested at once (a few (rows, n) float arrays of this size: ~8 MiB each)."""


def _orient(a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Sign of the turn a -> b -> c: (..., 2) arrays broadcast; +1 left, -1 right, 0 collinear."""
    cross = (b[..., 0] - a[..., 0]) * (c[..., 1] - a[..., 1]) - (b[..., 1] - a[..., 1]) * (
        c[..., 0] - a[..., 0]
    )
    scale = np.abs(b - a).max(axis=-1) * np.abs(c - a).max(axis=-1)
    return np.where(np.abs(cross) <= 1e-12 * np.maximum(scale, 1e-300), 0, np.sign(cross))


def _on(a: np.ndarray, b: np.ndarray, p: np.ndarray) -> np.ndarray:
    """P (collinear with a, b) lies within the box of segment ab."""
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    return np.all((lo <= p) & (p <= hi), axis=-1)


def crossing_edges(points: Sequence[Sequence[float]]) -> tuple[int, int] | None:
    """The first pair of edges (k, m), k < m, that cross, touch or fold back; None if simple.

    Adjacent edges share a vertex and cross only by folding back onto each other
    (collinear, opposite directions). Repeated consecutive vertices are ignored.
    """
    p = np.asarray(points, dtype=float)
    keep = np.ones(len(p), dtype=bool)
    keep[1:] = np.any(p[1:] != p[:-1], axis=1)
    p = p[keep]
    if len(p) > 1 and np.all(p[0] == p[-1]):
        p = p[:-1]
    n = len(p)
    if n < 3:
        return None
    a, b = p, np.roll(p, -1, axis=0)  # edge k: a[k] -> b[k]
    d = b - a
    nxt = np.roll(np.arange(n), -1)
    fold = (_orient(a, b, b[nxt]) == 0) & (np.einsum("ij,ij->i", d, d[nxt]) < 0)
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    m = np.arange(n)
    rows = max(1, BLOCK_PAIRS // n)  # edges k per block, each against every edge m
    for k0 in range(0, n, rows):  # bounded: n <= MAX_POLYGON_POINTS, n / rows blocks
        k = np.arange(k0, min(k0 + rows, n))
        # only edges whose boxes meet can cross or touch: test those pairs (kk, mm)
        near = np.all((lo[k][:, None] <= hi[None]) & (lo[None] <= hi[k][:, None]), axis=-1)
        near &= m[None] >= k[:, None] + 2  # later edges, not the next one
        near[k == 0, n - 1] = False  # edge n-1 is adjacent to edge 0
        r, mm = np.nonzero(near)
        kk = k[r]
        o1, o2 = _orient(a[kk], b[kk], a[mm]), _orient(a[kk], b[kk], b[mm])
        o3, o4 = _orient(a[mm], b[mm], a[kk]), _orient(a[mm], b[mm], b[kk])
        hit = ((o1 * o2 < 0) & (o3 * o4 < 0)) | (
            ((o1 == 0) & _on(a[kk], b[kk], a[mm]))
            | ((o2 == 0) & _on(a[kk], b[kk], b[mm]))
            | ((o3 == 0) & _on(a[mm], b[mm], a[kk]))
            | ((o4 == 0) & _on(a[mm], b[mm], b[kk]))
        )
        first = np.full(len(k), n)  # each k's first crossing m (n: none)
        np.minimum.at(first, r[hit], mm[hit])
        found = fold[k] | (first < n)
        if found.any():
            e = int(k[np.argmax(found)])
            if fold[e]:
                f = int(nxt[e])
                return (e, f) if e < f else (f, e)
            return e, int(first[e - k0])
    return None


def check_simple(points: list) -> list:
    """Raise ValueError naming the crossing edges unless the polygon is simple."""
    if len(points) > MAX_POLYGON_POINTS:
        raise ValueError(
            f"expected at most {MAX_POLYGON_POINTS:,} vertices, got {len(points):,}: simplify it"
        )
    found = crossing_edges(points)
    if found is not None:
        k, m = found
        n = len(points)
        raise ValueError(
            f"the polygon crosses itself: edge {k} ({_edge(points, k, n)}) meets edge {m} "
            f"({_edge(points, m, n)}); expected a simple polygon, its vertices in order "
            "around the outline"
        )
    return points


def _edge(points: list, k: int, n: int) -> str:
    def show(v: Sequence[float]) -> str:
        return f"[{v[0]:g}, {v[1]:g}]"

    return f"{show(points[k % n])} to {show(points[(k + 1) % n])}"
