"""Compiled sensing + pair-force kernel (numba): one pass per control tick.

The same model as `sensing.Sensor` + `pairs.NumpyPairForces` (the numpy reference, kept as
the test oracle and as `control.backend: numpy`): robot i senses robots strictly within the
sensing range, with noise and dropout drawn from the same counter-based hash of
(seed, tick, i, j) (`splitmix`), and sums eq. 4 and eq. 5 over what it senses, with the
clipped power law of `power`.

Only what the law uses is visited: for repulsion, the Verlet lists of robots within δ (plus
6 noise standard deviations when sensing is noisy; `cells`); for proximity, each robot's
G_d neighbours. Both count a neighbour only if it is within sensing range, as `Sensor` does.
An absent law comes with empty lists (`cells.Adjacency.empty`), so its loop visits nothing.

Locality holds bit for bit: robot i visits its neighbours by index, first its Verlet list,
then its G_d neighbours; so the terms i adds, and their order, depend only on the robots it
senses. Results differ from the numpy reference only by floating-point rounding (another
summation order, powers by multiplication), and, with noise, when a reading is off by more
than 6 standard deviations.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from swarm_pymunk.laws.cells import Adjacency
from swarm_pymunk.laws.potentials import ProximityLaw, RepulsionLaw
from swarm_pymunk.laws.power import reciprocal_power, scalar_law
from swarm_pymunk.laws.splitmix import uniform

edge_slope, edge_value, push, potential = scalar_law(reciprocal_power)


class SensingParams(NamedTuple):
    """What the kernel needs to know of `sensing.Sensor` at one tick.

    range: sensing radius, m (robots strictly within it are sensed); noise_std: per-axis
    std of the noise on a reading, m; dropout: probability a reading is missed; the three
    hashes: the (seed, tick, stream) keys of `splitmix.stream_hash` for streams 1, 2, 3.
    """

    range: float
    noise_std: float
    dropout: float
    dropout_hash: np.uint64
    noise_radius_hash: np.uint64
    noise_angle_hash: np.uint64


class PairSums(NamedTuple):
    """What `pair_sums` returns (see there)."""

    acceleration: np.ndarray
    repulsion_clips: int
    proximity_clips: int
    min_distance: float
    repulsion_energy: float


@njit(cache=True, inline="always")
def _unit(rx, ry, r, i, j):
    """(rx, ry) / r, or ±x by index order for coincident robots (as the numpy reference)."""
    if r > 0.0:
        return rx / r, ry / r
    return (1.0 if i < j else -1.0), 0.0


@njit(cache=True, inline="always")
def _sense(rx, ry, i, j, sensing):
    """Robot i's reading of q_i − q_j: (seen, rx, ry) after dropout and noise."""
    ui, uj = np.uint64(i), np.uint64(j)
    if sensing.dropout > 0.0 and uniform(sensing.dropout_hash, ui, uj) < sensing.dropout:
        return False, rx, ry
    if sensing.noise_std > 0.0:
        u1 = uniform(sensing.noise_radius_hash, ui, uj)
        u2 = uniform(sensing.noise_angle_hash, ui, uj)
        rad = sensing.noise_std * math.sqrt(-2.0 * math.log(u1))
        ang = 2.0 * math.pi * u2
        rx = rx + rad * math.cos(ang)
        ry = ry + rad * math.sin(ang)
    return True, rx, ry


# long: the whole pair sum of the swarm, both laws in one loop body
@njit(cache=True)
def _pair_pass(q, alive, sensing, rep, prox, near, graph, c2, want_energy, acc):
    """Every living robot's pair sum into acc; [rep clips, prox clips, min d², energy] (4,).

    The energy is summed pair by pair in pair order. Tallies are scalars, so that numba
    can keep them in registers.
    """
    r2max = sensing.range * sensing.range
    rep_slope, rep_value = edge_slope(rep.range, rep), edge_value(rep.range, rep)
    prox_slope = edge_slope(prox.band, prox)
    inner = prox.range - prox.band
    rep_clips = 0
    prox_clips = 0
    min_d2 = np.inf
    energy = 0.0
    for i in range(q.shape[0]):
        if not alive[i]:
            continue
        xi = q[i, 0]
        yi = q[i, 1]
        ax = 0.0
        ay = 0.0
        for p in range(near.ptr[i], near.ptr[i + 1]):
            j = near.idx[p]
            rx = xi - q[j, 0]
            ry = yi - q[j, 1]
            d2 = rx * rx + ry * ry
            if d2 >= c2 or d2 >= r2max:
                continue
            if d2 < min_d2:
                min_d2 = d2
            if want_energy and j > i and d2 < rep.range * rep.range:
                energy += potential(math.sqrt(d2), rep.range, rep, rep_value, rep_slope)
            seen, rx, ry = _sense(rx, ry, i, j, sensing)
            if not seen:
                continue
            r = math.sqrt(rx * rx + ry * ry)
            if r >= rep.range:
                continue
            ux, uy = _unit(rx, ry, r, i, j)
            if r < rep.floor:
                rep_clips += 1
            mag = push(r, rep, rep_slope)
            ax += mag * ux
            ay += mag * uy
        for e in range(graph.ptr[i], graph.ptr[i + 1]):
            j = graph.idx[e]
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
            gap = prox.range - r
            if gap < prox.floor:
                prox_clips += 1
            mag = push(gap, prox, prox_slope)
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


def pair_sums(
    q: np.ndarray,
    alive: np.ndarray,
    sensing: SensingParams,
    repulsion: RepulsionLaw,
    proximity: ProximityLaw,
    near: Adjacency,
    graph: Adjacency,
    cell: float,
    want_energy: bool,
) -> PairSums:
    """Pair terms of eq. 3 for every living robot, sensing included, in one pass.

    Args:
        q: (N, 2) positions, m.
        alive: (N,) bool, robots still in the world.
        sensing: this tick's `SensingParams`.
        repulsion: eq. 4 (`RepulsionLaw.absent()` for none, with empty `near`).
        proximity: eq. 5 (`ProximityLaw.absent()` for none, with empty `graph`).
        near: Verlet lists (`cells.VerletLists`: every robot within `cell` plus a skin when
            they were built, ascending), visited for repulsion.
        graph: G_d (both directions, ascending), visited for proximity.
        cell: only pairs closer than this (>= δ, plus a margin for noise) repel, m.
        want_energy: also sum g of eq. 4 over undirected pairs within δ (true positions).

    Either term counts only neighbours strictly within the sensing range (true distance),
    as `Sensor` does. Returns a `PairSums`: acceleration (N, 2) −Σ_j ∇_i g_ij, m/s²; the
    pairs clipped at each floor; the smallest true distance below `cell` between robots
    (inf when none, or without repulsion), m; and the repulsion energy (0 unless asked).
    One thread at every size: on a 2-core machine shared with other work, a numba
    parallel pass (prange over chunks) was 5-12× slower than this serial one at 100,000
    robots (a thread waits for a core), and 1.9 ms serial is a tenth of a Chipmunk step.
    """
    acc = np.zeros((q.shape[0], 2))
    t = _pair_pass(
        q, alive, sensing, repulsion, proximity, near, graph, cell * cell, want_energy, acc
    )
    return PairSums(acc, int(t[0]), int(t[1]), math.sqrt(t[2]), float(t[3]))
