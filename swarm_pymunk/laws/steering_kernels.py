"""Compiled (numba) twin of `swarm_pymunk.laws.steering`: one pass over robots.

The distances come from the compiled obstacle query (`obstacle_kernels.surface_distances`,
surfaces whose bounding circle is `range` or more away left at inf); the nearest surface,
the `local` choice and the rate are computed per robot. The surfaces are static: `prepare`
packs them once per run (`steering_forces.Steering` does). Equal to the numpy reference up to
rounding (tested to 1e-12; σ identical).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from swarm_pymunk.laws import obstacle_kernels
from swarm_pymunk.laws.obstacle_kernels import PackedSurfaces
from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.laws.steering import LOCAL, SteerParams, SteerTerm


class Prepared(NamedTuple):
    """The static surfaces as the steering kernels read them (`prepare`, once per run).

    Attributes:
        packed: the obstacle query's arrays (`obstacle_kernels.pack`).
        count: K, the number of surfaces.
    """

    packed: PackedSurfaces
    count: int


def prepare(surfaces: Surfaces) -> Prepared:
    """Pack `surfaces` for `packed_steer_term`."""
    return Prepared(obstacle_kernels.pack(surfaces), surfaces.count)


@njit(cache=True)
def _rates(d, normal, pull, previous, gain, direction, band, reach, rate, sigma):
    """Fill rate (N,) and sigma (N,) from d (N, K), normal (N, K, 2), pull (N, 2)."""
    for i in range(d.shape[0]):
        best, k = math.inf, -1
        for j in range(d.shape[1]):
            if d[i, j] < best:
                best, k = d[i, j], j
        if not best < reach:
            rate[i], sigma[i] = 0.0, 0
            continue
        s = direction
        if direction == 0:
            px, py = pull[i, 0], pull[i, 1]
            norm = math.sqrt(px * px + py * py)
            z = 0.0
            if norm > 0.0:
                z = -((px / norm) * normal[i, k, 1] - (py / norm) * normal[i, k, 0])
            p = previous[i]
            if p != 0 and p * z >= -band:
                s = p
            else:
                s = 1 if z >= 0.0 else -1
        x = max(2.0 * best - reach, 0.0) / reach
        x = 1.0 - x * x
        sigma[i] = s
        rate[i] = gain * s * (x * x)


def steer_term(
    params: SteerParams,
    surfaces: Surfaces,
    q: np.ndarray,
    pull: np.ndarray,
    previous: np.ndarray,
) -> SteerTerm:
    """Compiled `steering.steer_term` (the same term; equal up to rounding)."""
    return packed_steer_term(params, prepare(surfaces), q, pull, previous)


def packed_steer_term(
    params: SteerParams,
    prepared: Prepared,
    q: np.ndarray,
    pull: np.ndarray,
    previous: np.ndarray,
) -> SteerTerm:
    """`steer_term` on surfaces prepared beforehand (`prepare`), for robots at q (N, 2)."""
    n = len(q)
    rate, sigma = np.zeros(n), np.zeros(n, dtype=np.int8)
    if prepared.count == 0:
        return SteerTerm(rate, sigma)
    q = np.ascontiguousarray(q, dtype=np.float64)
    d = np.empty((n, prepared.count))
    normal = np.zeros((n, prepared.count, 2))
    obstacle_kernels.surface_distances(q, prepared.packed, float(params.range), d, normal)
    pull = np.ascontiguousarray(pull, dtype=np.float64)
    previous = np.ascontiguousarray(previous, dtype=np.int8)
    direction = LOCAL if params.direction == LOCAL else int(params.direction)
    _rates(
        d,
        normal,
        pull,
        previous,
        float(params.gain),
        direction,
        float(params.hysteresis),
        float(params.range),
        rate,
        sigma,
    )
    return SteerTerm(rate, sigma)
