"""Gyroscopic steering around sensed obstacles: a force across the velocity that does no work.

Pure numpy over (N, 2) positions and velocities (the reference; `steering_kernels` is its
compiled twin). For robot i, with d_i the distance to its nearest sensed surface (the
obstacle query of `obstacles`: centre to surface, signed) and ν_i that surface's outward
normal there,

    F_i = gain · σ_i · w(d_i) · J v_i,   J v = (−v_y, v_x)   (v turned 90° counter-clockwise)
    w(d) = 1 for d ≤ range/2,  (1 − x²)² with x = (2d − range)/range below the range,
           0 from the range on                                     (C¹ everywhere)

an acceleration, m/s² (gain in 1/s), added to eq. 3's u. With `scale: pull` the rate is
gain · σ · w · min(‖k_s ∇f‖, ‖u_rest‖) / max(‖v‖, SLOW) instead (gain a number, u_rest the
rest of u): the shape pull's size turned across the velocity, so that robots held at a top
speed (whose velocity follows the force within a step) are turned as hard as they are
pulled, but never harder than the net command (where pull and push balance, a larger turn
would spin a robot on the spot and hold it there). Either way F_i · v_i = 0 whatever
σ and w, so the term changes no energy: dE/dt = −c Σ ‖v‖² as without it (eq. 8, Prop. 5.2).
Near a surface it turns the velocity without changing the speed, as the gyroscopic obstacle
avoidance of Chang & Marsden (F = S v with S skew-symmetric).

σ_i (the turning direction) is +1 (`ccw`: the velocity turns counter-clockwise), −1 (`cw`),
or, `local`, chosen by each robot from what it senses: with p̂ the unit shape pull
−∇f(q̂_i) / ‖∇f‖ and −ν_i the unit direction to the surface's nearest point,

    z_i = p̂ × (−ν_i)  ∈ [−1, 1]  (> 0: the nearest point lies left of the pull)

σ_i = sign(z_i) when robot i starts sensing a surface (+1 at z = 0); afterwards it flips
only when σ_i z_i < −hysteresis (never at the default 1), and it is forgotten (0) when no
surface is within range.
σ = sign(z) turns the velocity towards the side of the nearest point: a robot heading for a
flat wall with the pull slanting along it turns against the pull's slant, away from where
the pull alone slides it (the middle of a wall squarely in the way, the pull's local
minimum) and towards the nearer end.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from swarm_pymunk.laws import obstacles
from swarm_pymunk.laws.obstacles import Surfaces

PULL = 1
"""SteerParams.scale of `pull` (F = gain σ w min(‖k_s ∇f‖, ‖u_rest‖) J v / ‖v‖); `velocity`: 0."""
SLOW = 0.05
"""m/s: below this speed a `pull`-scaled term is linear in v (‖v‖ is replaced by SLOW)."""
LOCAL = 0
"""SteerParams.direction of `local`; `ccw` is +1, `cw` −1."""
DIRECTIONS = {"ccw": 1, "cw": -1, "local": LOCAL}


class SteerParams(NamedTuple):
    """The steering term of one run (the names of the scenario's `steer` block).

    Attributes:
        gain: ≥ 0; the turning rate at a surface, 1/s (`velocity`), or a number (`pull`).
        direction: +1 ccw, −1 cw, 0 local (`DIRECTIONS`).
        hysteresis: the band of z a `local` choice survives, in [0, 1] (1: it never flips).
        range: the steering's sensing range, m (`steer.range`, default the obstacle
            interaction's): w = 0 from there on.
        scale: 0 velocity, `PULL` pull.
    """

    gain: float
    direction: int
    hysteresis: float
    range: float
    scale: int = 0

    @classmethod
    def from_spec(cls, spec: object) -> SteerParams:
        """Build from a validated `obstacle` interaction that has a `steer` block."""
        steer = spec.steer
        return cls(
            gain=float(steer.gain),
            direction=DIRECTIONS[steer.direction],
            hysteresis=float(steer.hysteresis),
            range=float(spec.range if steer.range is None else steer.range),
            scale=PULL if steer.scale == "pull" else 0,
        )


class SteerTerm(NamedTuple):
    """One tick's steering, before the velocity multiplies it.

    Attributes:
        rate: (N,) gain · σ · w(d), 1/s: the term is rate · J v.
        sigma: (N,) int8 turning directions (0: no surface within range).
    """

    rate: np.ndarray
    sigma: np.ndarray


def weight(d: np.ndarray, reach: float) -> np.ndarray:
    """w(d) (any shape): 1 to reach/2, then (1 − x²)², x = (2d − reach)/reach, 0 from reach."""
    x = np.maximum(2.0 * d - reach, 0.0) / reach
    x = 1.0 - x * x
    return np.where(d < reach, x * x, 0.0)


def turn(rate: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The force rate · J v (N, 2), m/s², for rates (N,), 1/s, and velocities v (N, 2), m/s."""
    return np.stack([-rate * v[:, 1], rate * v[:, 0]], axis=1)


def choose(z: np.ndarray, sensed: np.ndarray, previous: np.ndarray, band: float) -> np.ndarray:
    """`local` directions σ (N,) int8 from z (N,), whether a surface is sensed, the last σ."""
    fresh = np.where(z >= 0.0, 1, -1).astype(np.int8)
    keep = (previous != 0) & (previous * z >= -band)
    sigma = np.where(keep, previous, fresh).astype(np.int8)
    return np.where(sensed, sigma, 0).astype(np.int8)


def side(pull: np.ndarray, normal: np.ndarray) -> np.ndarray:
    """The side z = p̂ × (−ν) (N,) of of the nearest point relative to the pull (0 at no pull)."""
    norm = np.hypot(pull[:, 0], pull[:, 1])
    px = np.divide(pull[:, 0], norm, out=np.zeros_like(norm), where=norm > 0)
    py = np.divide(pull[:, 1], norm, out=np.zeros_like(norm), where=norm > 0)
    return -(px * normal[:, 1] - py * normal[:, 0])


def nearest(surfaces: Surfaces, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance (N,), m, and outward normal (N, 2) of each robot's nearest surface (inf: none)."""
    if surfaces.count == 0:
        return np.full(len(q), np.inf), np.zeros((len(q), 2))
    d, normal = obstacles.signed_distances(surfaces, q)
    k = np.argmin(d, axis=1)
    rows = np.arange(len(q))
    return d[rows, k], normal[rows, k]


def steer_rates(
    params: SteerParams,
    d: np.ndarray,
    normal: np.ndarray,
    pull: np.ndarray,
    previous: np.ndarray,
) -> SteerTerm:
    """Rates and directions from the nearest surfaces (d (N,), normal (N, 2)) and pulls (N, 2).

    `previous` (N,) int8 is the last tick's σ (zeros at the start); only `local` reads it.
    """
    sensed = d < params.range
    if params.direction == LOCAL:
        sigma = choose(side(pull, normal), sensed, previous, params.hysteresis)
    else:
        sigma = np.where(sensed, params.direction, 0).astype(np.int8)
    return SteerTerm(params.gain * sigma * weight(d, params.range), sigma)


def steer_term(
    params: SteerParams,
    surfaces: Surfaces,
    q: np.ndarray,
    pull: np.ndarray,
    previous: np.ndarray,
) -> SteerTerm:
    """The steering of robots at q (N, 2) with shape pulls (N, 2) (numpy reference).

    Local: robot i's row depends only on q_i, its pull, its last σ and the surfaces within
    `range` of it (a nearer surface out of range would have d ≥ range: w = 0 and σ = 0).
    """
    d, normal = nearest(surfaces, q)
    return steer_rates(params, d, normal, pull, previous)
