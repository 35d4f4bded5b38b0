"""Who senses whom: relative positions of neighbours within range, with noise and dropout.

Vectorised over all robots, but observably local: what robot i senses depends only on the
robots within its range. Pairs are sorted by (i, j), and noise and dropout are drawn from a
counter-based hash of (seed, tick, i, j) (`splitmix`), so moving a robot that i cannot sense
never changes a bit of what i senses, nor of the order in which i sums its neighbours' forces.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from swarm_pymunk.laws.splitmix import pair_uniforms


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
