"""Compiled sensing + pair-force kernel (numba): one pass over a cell list per control tick.

The same model as `sensing.Sensor` + `control.Controller` (the numpy reference, kept as the
test oracle and as `control.backend: numpy`): robot i senses robots strictly within the
sensing range, with noise and dropout drawn from the same counter-based hash of
(seed, tick, i, j), and sums eq. 4 and eq. 5 over what it senses.

Only what the law uses is visited: for repulsion, robots within δ (a cell list of cell size
δ, plus 6 noise standard deviations when sensing is noisy); for proximity, each robot's G_d
neighbours. Both count a neighbour only if it is within sensing range, as `Sensor` does.

Locality holds bit for bit: cells are a fixed grid anchored at the origin, and robot i visits
its 3 × 3 cells in a fixed order and, within a cell, robots by index, then its G_d neighbours
by index; so the terms i adds, and their order, depend only on the robots it senses.
Results differ from the numpy reference only by floating-point rounding (another summation
order), and, with noise, when a reading is off by more than 6 standard deviations.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

_OFFSET = np.int64(1 << 30)


@njit(cache=True, inline="always")
def _mix(x):
    x = x + np.uint64(0x9E3779B97F4A7C15)
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


@njit(cache=True, inline="always")
def _uniform(h, i, j):
    """The same numbers as sensing.pair_uniforms, for the tick-and-stream hash h."""
    x = _mix(h ^ np.uint64(i))
    x = _mix(x ^ (np.uint64(j) * np.uint64(0xD6E8FEB86659FD93)))
    return (np.float64(x >> np.uint64(11)) + 0.5) * (1.0 / 9007199254740992.0)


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
def _ipow(x, n):
    """X ** n for a small non-negative integer n, by multiplications."""
    out = 1.0
    for _ in range(n):
        out *= x
    return out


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
def verlet_lists(q, alive, order, sorted_keys, reach):
    """Every living robot's neighbours closer than `reach`, as CSR sorted by index.

    `order`, `sorted_keys` come from `cell_order` with cell size `reach`. Returns (ptr, idx):
    robot i's neighbours are idx[ptr[i]:ptr[i + 1]], ascending.
    """
    n = q.shape[0]
    m = sorted_keys.shape[0]
    r2 = reach * reach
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
            cx, cy = _cell(q[i, 0], q[i, 1], reach)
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
def state_within(q, v, limit2):
    """True when every robot's speed² ≤ limit2 (m²/s²) and every coordinate is finite.

    q, v: (N, 2) positions (m) and velocities (m/s), removed robots included (they keep
    finite stale values). A NaN speed fails the test (NaN <= x is false).
    """
    for i in range(q.shape[0]):
        s2 = v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1]
        if not s2 <= limit2:
            return False
        if not (np.isfinite(q[i, 0]) and np.isfinite(q[i, 1])):
            return False
    return True


@njit(cache=True, inline="always")
def _unit(rx, ry, r, i, j):
    """(rx, ry) / r, or ±x by index order for coincident robots (as the numpy reference)."""
    if r > 0.0:
        return rx / r, ry / r
    return (1.0 if i < j else -1.0), 0.0


@njit(cache=True, inline="always")
def _sense(rx, ry, i, j, sensing):
    """Robot i's reading of q_i − q_j: (seen, rx, ry) after dropout and noise."""
    if sensing.dropout > 0.0 and _uniform(sensing.dropout_hash, i, j) < sensing.dropout:
        return False, rx, ry
    if sensing.noise_std > 0.0:
        u1 = _uniform(sensing.noise_radius_hash, i, j)
        u2 = _uniform(sensing.noise_angle_hash, i, j)
        rad = sensing.noise_std * math.sqrt(-2.0 * math.log(u1))
        ang = 2.0 * math.pi * u2
        rx = rx + rad * math.cos(ang)
        ry = ry + rad * math.sin(ang)
    return True, rx, ry


class SensingParams(NamedTuple):
    """What the kernel needs to know of `sensing.Sensor` at one tick.

    range: sensing radius, m (robots strictly within it are sensed); noise_std: per-axis
    std of the noise on a reading, m; dropout: probability a reading is missed; the three
    hashes: the (seed, tick, stream) keys of `sensing.stream_hash` for streams 1, 2, 3.
    """

    range: float
    noise_std: float
    dropout: float
    dropout_hash: np.uint64
    noise_radius_hash: np.uint64
    noise_angle_hash: np.uint64


class RepulsionParams(NamedTuple):
    """Eq. 4, g = gain · r^-exponent for r < range (δ), clipped below floor (m)."""

    range: float
    exponent: int
    gain: float
    smooth: bool
    floor: float


class ProximityParams(NamedTuple):
    """Eq. 5, g = gain · (range − r)^-exponent for range − band <= r < range (ε, ε')."""

    range: float
    band: float
    exponent: int
    gain: float
    smooth: bool
    floor: float


class Adjacency(NamedTuple):
    """Neighbour lists as CSR: robot i's neighbours are idx[ptr[i]:ptr[i + 1]], ascending."""

    ptr: np.ndarray
    idx: np.ndarray


class PairSums(NamedTuple):
    """What `pair_accelerations` returns (see there)."""

    acceleration: np.ndarray
    repulsion_clips: int
    proximity_clips: int
    min_distance: float
    repulsion_energy: float


class PairLaw(NamedTuple):
    """Both laws' fields as plain values (an absent term off, with harmless zeros).

    slope1, value1: what eq. 4's smooth cutoff subtracts (gain·k·δ^-(k+1), gain·δ^-k);
    slope2: eq. 5's (gain·k·ε'^-(k+1)); 0 without a smooth cutoff.
    """

    rep_on: bool
    delta: float
    k1: int
    gain1: float
    smooth1: bool
    floor1: float
    slope1: float
    value1: float
    prox_on: bool
    eps: float
    band: float
    k2: int
    gain2: float
    floor2: float
    slope2: float


def _py_ipow(x: float, n: int) -> float:
    """`_ipow` in Python (the same multiplications, so the same rounding)."""
    out = 1.0
    for _ in range(n):
        out *= x
    return out


def pair_law(repulsion: RepulsionParams | None, proximity: ProximityParams | None) -> PairLaw:
    """The laws' fields as one flat record (absent terms off, with harmless zeros)."""
    slope1 = value1 = slope2 = 0.0
    if repulsion is not None and repulsion.smooth:
        k, g, d = repulsion.exponent, repulsion.gain, repulsion.range
        slope1, value1 = g * k * _py_ipow(1.0 / d, k + 1), g * _py_ipow(1.0 / d, k)
    if proximity is not None and proximity.smooth:
        k, g, b = proximity.exponent, proximity.gain, proximity.band
        slope2 = g * k * _py_ipow(1.0 / b, k + 1)
    rep = repulsion or RepulsionParams(0.0, 0, 0.0, False, 0.0)
    prox = proximity or ProximityParams(0.0, 0.0, 0, 0.0, False, 0.0)
    return PairLaw(
        repulsion is not None,
        float(rep.range),
        int(rep.exponent),
        float(rep.gain),
        bool(rep.smooth),
        float(rep.floor),
        float(slope1),
        float(value1),
        proximity is not None,
        float(prox.range),
        float(prox.band),
        int(prox.exponent),
        float(prox.gain),
        float(prox.floor),
        float(slope2),
    )


# long: the whole pair sum of a range of robots, the law's fields as locals (one loop body)
@njit(cache=True)
def _pair_range(
    lo, hi, q, alive, sensing, law, near_ptr, near_idx, graph_ptr, graph_idx, c2, want_energy, acc
):
    """Robots lo..hi−1's pair sums into acc; [rep clips, prox clips, min d², energy] (4,).

    The energy is summed pair by pair in pair order (main's single-pass kernel's order:
    the same sums bit for bit). Tallies are scalars and the law's fields locals, so that
    numba can keep them in registers.
    """
    r2max = sensing.range * sensing.range
    rep_on, delta, k1, gain1, floor1 = law.rep_on, law.delta, law.k1, law.gain1, law.floor1
    smooth1, slope1, value1 = law.smooth1, law.slope1, law.value1
    prox_on, eps, k2, gain2, floor2 = law.prox_on, law.eps, law.k2, law.gain2, law.floor2
    slope2 = law.slope2
    inner = eps - law.band
    rep_clips = 0
    prox_clips = 0
    min_d2 = np.inf
    energy = 0.0
    for i in range(lo, hi):
        if not alive[i]:
            continue
        xi = q[i, 0]
        yi = q[i, 1]
        ax = 0.0
        ay = 0.0
        if rep_on:
            for p in range(near_ptr[i], near_ptr[i + 1]):
                j = near_idx[p]
                rx = xi - q[j, 0]
                ry = yi - q[j, 1]
                d2 = rx * rx + ry * ry
                if d2 >= c2 or d2 >= r2max:
                    continue
                if d2 < min_d2:
                    min_d2 = d2
                if want_energy and j > i and d2 < delta * delta:
                    r0 = math.sqrt(d2)
                    rc = max(r0, floor1)
                    g = gain1 * _ipow(1.0 / rc, k1)
                    if smooth1:
                        g = g - value1 + slope1 * (rc - delta)
                    if r0 < floor1:  # the floor's constant force: a linear potential
                        g += (gain1 * k1 * _ipow(1.0 / floor1, k1 + 1) - slope1) * (floor1 - r0)
                    energy += g
                seen, rx, ry = _sense(rx, ry, i, j, sensing)
                if not seen:
                    continue
                r = math.sqrt(rx * rx + ry * ry)
                if r >= delta:
                    continue
                ux, uy = _unit(rx, ry, r, i, j)
                if r < floor1:
                    rep_clips += 1
                rc = max(r, floor1)
                mag = gain1 * k1 * _ipow(1.0 / rc, k1 + 1) - slope1
                ax += mag * ux
                ay += mag * uy
        if prox_on:
            for e in range(graph_ptr[i], graph_ptr[i + 1]):
                j = graph_idx[e]
                if not alive[j]:
                    continue
                rx = xi - q[j, 0]
                ry = yi - q[j, 1]
                if rx * rx + ry * ry >= r2max:
                    continue
                seen, rx, ry = _sense(rx, ry, i, j, sensing)
                if not seen:
                    continue
                r = math.sqrt(rx * rx + ry * ry)
                if r < inner:
                    continue
                ux, uy = _unit(rx, ry, r, i, j)
                gap = eps - r
                if gap < floor2:
                    prox_clips += 1
                gc = max(gap, floor2)
                mag = gain2 * k2 * _ipow(1.0 / gc, k2 + 1) - slope2
                ax -= mag * ux
                ay -= mag * uy
        acc[i, 0] = ax
        acc[i, 1] = ay
    out = np.empty(4)
    out[0] = rep_clips
    out[1] = prox_clips
    out[2] = min_d2
    out[3] = energy
    return out


@njit(cache=True)
def _pair_serial(
    q, alive, sensing, law, near_ptr, near_idx, graph_ptr, graph_idx, c2, want_energy, acc
):
    """Every living robot's pair sum in index order; [rep clips, prox clips, min d², energy]."""
    return _pair_range(
        0,
        q.shape[0],
        q,
        alive,
        sensing,
        law,
        near_ptr,
        near_idx,
        graph_ptr,
        graph_idx,
        c2,
        want_energy,
        acc,
    )


def pair_accelerations(q, alive, sensing, repulsion, near, cell, proximity, graph, want_energy):
    """Pair terms of eq. 3 for every living robot, sensing included, in one pass.

    Args:
        q: (N, 2) positions, m.
        alive: (N,) bool, robots still in the world.
        sensing: a `SensingParams`.
        repulsion: a `RepulsionParams`, or None (no eq. 4 term; `near` is then None too).
        near: `Adjacency` Verlet lists (`verlet_lists`: every robot within `cell` plus a
            skin when they were built, ascending), visited for repulsion.
        cell: only pairs closer than this (>= δ, plus a margin for noise) repel, m.
        proximity: a `ProximityParams`, or None (no eq. 5 term; `graph` is then None too).
        graph: `Adjacency` of G_d (both directions), visited for proximity.
        want_energy: also sum g of eq. 4 over undirected pairs within δ (true positions).

    Either term counts only neighbours strictly within the sensing range (true distance),
    as `Sensor` does. Returns a `PairSums`: acceleration (N, 2) −Σ_j ∇_i g_ij, m/s²; the
    pairs clipped at each floor; the smallest true distance below `cell` between robots
    (inf when none, or without repulsion), m; and the repulsion energy (0 unless asked).
    One thread at every size: on a 2-core machine shared with other work, a numba
    parallel pass (prange over chunks) was 5-12× slower than this serial one at 100,000
    robots (a thread waits for a core), and 1.9 ms serial is a tenth of a Chipmunk step.
    """
    return pair_sums(
        q, alive, sensing, pair_law(repulsion, proximity), near, graph, cell, want_energy
    )


_NONE = np.zeros(1, dtype=np.int64)


def pair_sums(q, alive, sensing, law, near, graph, cell, want_energy):
    """`pair_accelerations` with the laws already flattened (`pair_law`): one kernel call."""
    n = q.shape[0]
    acc = np.zeros((n, 2))
    if law.rep_on and near is None or law.prox_on and graph is None:
        law = law._replace(rep_on=law.rep_on and near is not None)
        law = law._replace(prox_on=law.prox_on and graph is not None)
    near_ptr, near_idx = (near.ptr, near.idx) if law.rep_on else (_NONE, _NONE)
    graph_ptr, graph_idx = (graph.ptr, graph.idx) if law.prox_on else (_NONE, _NONE)
    t = _pair_serial(
        q,
        alive,
        sensing,
        law,
        near_ptr,
        near_idx,
        graph_ptr,
        graph_idx,
        cell * cell,
        want_energy,
        acc,
    )
    return PairSums(acc, int(t[0]), int(t[1]), math.sqrt(t[2]), float(t[3]))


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
    (a warm start for the sort); returns (distance, this call's order).
    """
    n = len(q)
    if order is None or len(order) != n:
        order = np.arange(n, dtype=np.int64)
    if n < 2:
        return math.inf, order
    q = np.ascontiguousarray(q, dtype=float)
    alive = np.ones(n, dtype=np.bool_)
    span = float(np.max(q.max(axis=0) - q.min(axis=0)))
    h = max(float(guess), 1e-9)
    while True:
        order, keys = cell_order(q, alive, h, order)
        best = _min_pair_d2(q, alive, order, keys, h)
        if best < h * h or h > span:
            return math.sqrt(best), order
        h *= 4.0


@njit(cache=True)
def shape_command(s, grad_s, v, shape_gain, damping):
    """−2 k_s s ∇s − c v (N, 2) for s (N,), ∇s (N, 2), v (N, 2): eq. 3's shape and damping.

    One pass, the same operations in the same order as the numpy expression
    `(-2 k_s) * s[:, None] * ∇s − c * v` (so the same values bit for bit).
    """
    n = s.shape[0]
    out = np.empty((n, 2))
    a = -2.0 * shape_gain
    for i in range(n):
        f = a * s[i]
        out[i, 0] = f * grad_s[i, 0] - damping * v[i, 0]
        out[i, 1] = f * grad_s[i, 1] - damping * v[i, 1]
    return out
