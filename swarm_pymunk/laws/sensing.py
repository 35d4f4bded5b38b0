"""Who senses whom: relative positions of neighbours within range, with noise and dropout.

Vectorised over all robots, but observably local: what robot i senses depends only on the
robots within its range. Pairs are sorted by (i, j), and noise and dropout are drawn from a
counter-based hash of (seed, tick, i, j), so moving a robot that i cannot sense never changes
a bit of what i senses, nor of the order in which i sums its neighbours' forces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

_MASK64 = np.uint64(0xFFFFFFFFFFFFFFFF)


@dataclass(frozen=True, slots=True)
class Sensed:
    """Directed sensed pairs at one control tick, sorted by (src, dst).

    Attributes:
        src: (P,) int64, the robot that senses.
        dst: (P,) int64, the robot it senses.
        rel: (P, 2) float64, m: the sensed q_src − q_dst (noise included).
        keys: (P,) int64, src · N + dst (sorted), for lookups of static-graph edges.
        min_distance: smallest true distance among pairs in range (dropped ones included),
            m; inf when none.
    """

    src: np.ndarray
    dst: np.ndarray
    rel: np.ndarray
    keys: np.ndarray
    min_distance: float = float("inf")


def _splitmix64(x: np.ndarray) -> np.ndarray:
    """The splitmix64 finaliser on uint64 arrays (wrapping arithmetic)."""
    with np.errstate(over="ignore"):
        x = (x + np.uint64(0x9E3779B97F4A7C15)) & _MASK64
        x = ((x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)) & _MASK64
        x = ((x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)) & _MASK64
        return x ^ (x >> np.uint64(31))


def _mix_int(x: int) -> int:
    """splitmix64 on a Python int (the same bits as `_splitmix64`)."""
    m = 0xFFFFFFFFFFFFFFFF
    x = (x + 0x9E3779B97F4A7C15) & m
    x = ((x ^ (x >> 30)) * 0xBF58476D1CE4E5B9) & m
    x = ((x ^ (x >> 27)) * 0x94D049BB133111EB) & m
    return x ^ (x >> 31)


def stream_hash(seed: int, tick: int, stream: int) -> int:
    """The per-(seed, tick, stream) key that pair hashes start from, as a uint64 value."""
    m = 0xFFFFFFFFFFFFFFFF
    h = _mix_int((seed & m) ^ ((stream * 0x632BE59BD9B4E019) & m))
    return _mix_int(h ^ (tick & m))


def pair_uniforms(
    seed: int, tick: int, src: np.ndarray, dst: np.ndarray, stream: int
) -> np.ndarray:
    """Uniform numbers in (0, 1), one per pair, from a hash of (seed, tick, src, dst, stream).

    Returns (P,) float64. Counter-based, so the value for a pair never depends on other pairs.
    """
    h = np.uint64(stream_hash(seed, tick, stream))
    with np.errstate(over="ignore"):
        x = _splitmix64(h ^ src.astype(np.uint64))
        x = _splitmix64(x ^ (dst.astype(np.uint64) * np.uint64(0xD6E8FEB86659FD93)))
    return ((x >> np.uint64(11)).astype(np.float64) + 0.5) * (1.0 / 9007199254740992.0)


class Sensor:
    """Range sensing for N robots, with Gaussian noise on relative positions and dropout.

    Args:
        sensing_range: radius, m; a robot senses robots strictly within it (r < range).
        noise_std: std of the noise per axis on each sensed relative position, m.
        dropout: probability in [0, 1) that a neighbour in range is missed at a tick.
        seed: seed of the noise and dropout hash.
    """

    def __init__(
        self, sensing_range: float, noise_std: float = 0.0, dropout: float = 0.0, seed: int = 0
    ):
        self.range = float(sensing_range)
        self.noise_std = float(noise_std)
        self.dropout = float(dropout)
        self.seed = int(seed)

    def sense(self, q: np.ndarray, alive: np.ndarray | None = None, tick: int = 0) -> Sensed:
        """Sense at one tick. q: (N, 2) positions, m; alive: (N,) bool or None (all)."""
        n = len(q)
        if self.range <= 0 or n < 2:
            return _empty()
        if alive is None or alive.all():
            idx = None
            tree = cKDTree(q)
        else:
            idx = np.flatnonzero(alive)
            if len(idx) < 2:
                return _empty()
            tree = cKDTree(q[idx])
        pairs = tree.query_pairs(self.range, output_type="ndarray")
        if idx is not None:
            pairs = idx[pairs]
        if len(pairs) == 0:
            return _empty()
        i = np.concatenate([pairs[:, 0], pairs[:, 1]]).astype(np.int64)
        j = np.concatenate([pairs[:, 1], pairs[:, 0]]).astype(np.int64)
        keys = i * n + j
        order = np.argsort(keys, kind="stable")
        i, j, keys = i[order], j[order], keys[order]
        rel = q[i] - q[j]
        dist = np.hypot(rel[:, 0], rel[:, 1])
        inside = dist < self.range  # query_pairs includes r == range
        nearest = float(dist[inside].min()) if inside.any() else float("inf")
        if self.dropout > 0:
            inside &= pair_uniforms(self.seed, tick, i, j, 1) >= self.dropout
        if not inside.all():
            i, j, keys, rel = i[inside], j[inside], keys[inside], rel[inside]
        if self.noise_std > 0 and len(i):
            u1 = pair_uniforms(self.seed, tick, i, j, 2)
            u2 = pair_uniforms(self.seed, tick, i, j, 3)
            rad = self.noise_std * np.sqrt(-2.0 * np.log(u1))
            ang = 2.0 * np.pi * u2
            rel = rel + np.column_stack([rad * np.cos(ang), rad * np.sin(ang)])
        return Sensed(i, j, rel, keys, nearest)


def _empty() -> Sensed:
    z = np.zeros(0, dtype=np.int64)
    return Sensed(z, z, np.zeros((0, 2)), z)
