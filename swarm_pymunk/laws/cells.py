"""Neighbour search by cell lists (numba): who is near whom, and the nearest pair.

Robots are sorted into a fixed grid of square cells anchored at the origin (`cell_order`);
a robot's neighbours closer than the cell side are in its own and the eight adjacent cells.
From that order come the Verlet lists the repulsion visits (`verlet_lists`, kept by
`VerletLists`, rebuilt only when a robot has moved far enough to matter) and the exact
smallest distance between two robots (`min_pair_distance`). Lists are ascending by robot
index, so a robot's sums never depend on the grid, on when the lists were rebuilt, or on
robots it cannot see.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit


class Adjacency(NamedTuple):
    """Neighbour lists as CSR: robot i's neighbours are idx[ptr[i]:ptr[i + 1]], ascending.

    ptr: (N + 1,) int64; idx: (ptr[N],) int64.
    """

    ptr: np.ndarray
    idx: np.ndarray

    @classmethod
    def empty(cls, n: int) -> Adjacency:
        """No neighbours for any of n robots."""
        return cls(np.zeros(n + 1, dtype=np.int64), np.zeros(0, dtype=np.int64))


_OFFSET = np.int64(1 << 30)


@njit(cache=True, inline="always")
def _lower_bound(a, x):
    lo = 0
    hi = a.shape[0]
    while lo < hi:
        mid = (lo + hi) >> 1
        if a[mid] < x:
            lo = mid + 1
        else:
            hi = mid
    return lo


@njit(cache=True, inline="always")
def _cell(x, y, h):
    """The cell (cx, cy) of a point at (x, y) m in a grid of side h m (offset to be >= 0)."""
    return np.int64(math.floor(x / h)) + _OFFSET, np.int64(math.floor(y / h)) + _OFFSET


@njit(cache=True, inline="always")
def _key(cx, cy):
    """A cell's sort key: column-major, so a column's three cells are one key range."""
    return (cx << np.int64(31)) | cy


@njit(cache=True)
def cell_order(q, alive, h, order):
    """Sort robots by (cell key, index); returns (order, sorted keys).

    `order` is the previous tick's permutation (any permutation of 0..N-1 is correct): robots
    move little between ticks, so an insertion sort from it is close to O(N). The result is
    the same whatever permutation it starts from, because (key, index) is a total order.
    """
    n = q.shape[0]
    keys = np.empty(n, dtype=np.int64)
    for i in range(n):
        if alive[i]:
            cx, cy = _cell(q[i, 0], q[i, 1], h)
            keys[i] = _key(cx, cy)
        else:
            keys[i] = np.iinfo(np.int64).max
    out = order.copy()
    sk = np.empty(n, dtype=np.int64)
    for a in range(n):
        sk[a] = keys[out[a]]
    moves = 0
    for a in range(1, n):
        idx = out[a]
        key = sk[a]
        b = a - 1
        while b >= 0 and (sk[b] > key or (sk[b] == key and out[b] > idx)):
            sk[b + 1] = sk[b]
            out[b + 1] = out[b]
            b -= 1
            moves += 1
        sk[b + 1] = key
        out[b + 1] = idx
        if moves > 64 * n:  # far from sorted (first tick, big jumps): sort from scratch
            out = np.argsort(keys, kind="mergesort")
            for c in range(n):
                sk[c] = keys[out[c]]
            break
    return out, sk


@njit(cache=True)
def verlet_lists(q, alive, order, sorted_keys, radius):
    """Every living robot's neighbours closer than `radius`, as CSR sorted by index.

    `order`, `sorted_keys` come from `cell_order` with cell size `radius`. Returns (ptr, idx):
    robot i's neighbours are idx[ptr[i]:ptr[i + 1]], ascending.
    """
    n = q.shape[0]
    m = sorted_keys.shape[0]
    r2 = radius * radius
    ptr = np.zeros(n + 1, dtype=np.int64)
    for sweep in range(2):  # count, then fill
        if sweep == 1:
            for i in range(n):
                ptr[i + 1] += ptr[i]
            idx = np.empty(ptr[n], dtype=np.int64)
            fill = ptr[:-1].copy()
        for i in range(n):
            if not alive[i]:
                continue
            cx, cy = _cell(q[i, 0], q[i, 1], radius)
            for dx in range(-1, 2):
                first, last = _key(cx + dx, cy - 1), _key(cx + dx, cy + 1)
                p = _lower_bound(sorted_keys, first)
                while p < m and sorted_keys[p] <= last:
                    j = order[p]
                    p += 1
                    if j == i:
                        continue
                    rx = q[i, 0] - q[j, 0]
                    ry = q[i, 1] - q[j, 1]
                    if rx * rx + ry * ry < r2:
                        if sweep == 0:
                            ptr[i + 1] += 1
                        else:
                            idx[fill[i]] = j
                            fill[i] += 1
            if sweep == 1:  # ascending neighbour indices: i's summation order is its own
                a, b = ptr[i], ptr[i + 1]
                for u in range(a + 1, b):
                    v = idx[u]
                    w = u - 1
                    while w >= a and idx[w] > v:
                        idx[w + 1] = idx[w]
                        w -= 1
                    idx[w + 1] = v
    return ptr, idx


@njit(cache=True)
def max_displacement2(q, ref, alive):
    """Largest squared distance a living robot moved from `ref`, m²."""
    out = 0.0
    for i in range(q.shape[0]):
        if alive[i]:
            dx = q[i, 0] - ref[i, 0]
            dy = q[i, 1] - ref[i, 1]
            d2 = dx * dx + dy * dy
            if d2 > out:
                out = d2
    return out


@njit(cache=True)
def _min_pair_d2(q, alive, order, sorted_keys, h):
    """Smallest squared distance between living robots in the same or adjacent cells of h.

    Robots are visited in cell order, so each of the three columns' first keys only grows:
    one forward pointer per column instead of a binary search per robot.
    """
    n = q.shape[0]
    m = sorted_keys.shape[0]
    best = np.inf
    start = np.zeros(3, dtype=np.int64)
    for a in range(n):
        i = order[a]
        if not alive[i]:
            continue
        cx, cy = _cell(q[i, 0], q[i, 1], h)
        for dx in range(-1, 2):
            first, last = _key(cx + dx, cy - 1), _key(cx + dx, cy + 1)
            p = start[dx + 1]
            while p < m and sorted_keys[p] < first:
                p += 1
            start[dx + 1] = p
            while p < m and sorted_keys[p] <= last:
                j = order[p]
                p += 1
                if j == i:
                    continue
                rx = q[i, 0] - q[j, 0]
                ry = q[i, 1] - q[j, 1]
                d2 = rx * rx + ry * ry
                if d2 < best:
                    best = d2
    return best


def min_pair_distance(
    q: np.ndarray, guess: float, order: np.ndarray | None = None
) -> tuple[float, np.ndarray]:
    """Smallest distance between two of the positions q (N, 2), m (inf for fewer than two).

    Exact: a cell list of size h finds every pair closer than h, so a minimum below h is the
    minimum; h starts at `guess` (m; the last frame's answer is a good one) and grows 4×
    until that holds or one cell spans the swarm. The same value as
    `metrics.min_pair_distance` (scipy's KD-tree: the same differences, squares, sum and
    root), 4 ms instead of 66 at 100,000 robots. `order`: the cell order of the last call
    (a warm start for the sort); returns (distance, this call's order). NaN when a
    position is not finite; at most MAX_CELL_GROWTH passes.
    """
    n = len(q)
    if order is None or len(order) != n:
        order = np.arange(n, dtype=np.int64)
    if n < 2:
        return math.inf, order
    q = np.ascontiguousarray(q, dtype=float)
    alive = np.ones(n, dtype=np.bool_)
    span = float(np.max(q.max(axis=0) - q.min(axis=0)))
    if not math.isfinite(span):  # a position is inf or NaN: no cell size covers them
        return math.nan, order
    h = float(guess) if math.isfinite(guess) and guess > 1e-9 else 1e-9
    for _ in range(MAX_CELL_GROWTH):  # h × 4 per pass: past any finite span well before
        order, keys = cell_order(q, alive, h, order)
        best = _min_pair_d2(q, alive, order, keys, h)
        if best < h * h or h > span:
            return math.sqrt(best), order
        h *= 4.0
    return math.sqrt(best), order


MAX_CELL_GROWTH = 600
"""Passes of `min_pair_distance` (4**600 × 1e-9 m is beyond any float span)."""


class VerletLists:
    """Verlet lists of pairs within cell + skin (skin = cell / 2), rebuilt lazily.

    They are rebuilt once a robot has moved skin / 2 (or the living set changed): any pair
    closer than `cell` now was closer than cell + skin at the last build, so the kernel sees
    every pair it needs. Each list is ascending, so a robot's sum never depends on when (or
    because of whom) the lists were rebuilt.
    """

    def __init__(self, cell: float):
        self.cell = float(cell)
        self.skin = 0.5 * self.cell
        self._order: np.ndarray | None = None  # last cell order (a warm start for the sort)
        self._built_at: np.ndarray | None = None  # positions at the last build
        self._built_alive: np.ndarray | None = None
        self._lists: Adjacency | None = None

    def lists(self, q: np.ndarray, alive: np.ndarray) -> Adjacency:
        """The lists for positions q (N, 2), rebuilt only when they could miss a pair."""
        if (
            self._lists is None
            or self._built_at.shape != q.shape
            or not np.array_equal(self._built_alive, alive)
            or max_displacement2(q, self._built_at, alive) > (0.5 * self.skin) ** 2
        ):
            radius = self.cell + self.skin
            if self._order is None or len(self._order) != len(q):
                self._order = np.arange(len(q), dtype=np.int64)
            order, keys = cell_order(q, alive, radius, self._order)
            self._order = order
            ptr, idx = verlet_lists(q, alive, order, keys, radius)
            self._lists = Adjacency(ptr, idx)
            self._built_at, self._built_alive = q.copy(), alive.copy()
        return self._lists
