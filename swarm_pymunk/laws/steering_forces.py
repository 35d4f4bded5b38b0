"""The steering stage of a run: the numpy reference or its compiled twin, a delay, σ kept.

`steering` holds the term's maths (the reference) and `steering_kernels` its numba twin;
this module picks one once per run and keeps what a robot remembers between ticks (its
turning direction σ and the sensing delay line).
"""

from __future__ import annotations

from functools import partial

import numpy as np

from swarm_pymunk.laws import steering, steering_kernels
from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.laws.steering import SteerParams
from swarm_pymunk.robots.limits import DelayLine

__all__ = ["Steering"]


class Steering:
    """The steering term of a run: the obstacle query, each robot's σ, the sensing delay.

    What is sensed (the nearest surface, hence σ and w) reaches u `delay` control ticks late,
    as the other sensed terms; the velocity it turns is the robot's current one, so the term
    does no work with any delay.

    Args:
        params: the term.
        surfaces: obstacles and arena walls (those of the obstacle interaction).
        compiled: use the numba twin (`steering_kernels.steer_term`) rather than the numpy
            reference (`steering.steer_term`), chosen once per run like every twin.
        delay: k ≥ 0, control ticks between sensing and acting.
    """

    def __init__(self, params: SteerParams, surfaces: Surfaces, compiled: bool, delay: int = 0):
        self.params = params
        self.surfaces = surfaces
        if compiled:  # the static surfaces packed once per run
            prepared = steering_kernels.prepare(surfaces)
            self._term = partial(steering_kernels.packed_steer_term, prepared=prepared)
        else:
            self._term = partial(steering.steer_term, surfaces=surfaces)
        self.sigma: np.ndarray | None = None
        self.delay = DelayLine(delay)

    def force(
        self, q: np.ndarray, v: np.ndarray, pull: np.ndarray, command: np.ndarray | None = None
    ) -> np.ndarray:
        """F (N, 2), m/s², for robots at q (N, 2) moving at v (N, 2), m/s.

        `pull` (N, 2) is the shape term −k_s ∇f, m/s²: its side picks `local` directions;
        `scale: pull` sizes the term by the smaller of ‖pull‖ and ‖command‖ (N, 2), the rest
        of u (the pull alone when None).
        """
        if self.sigma is None or len(self.sigma) != len(q):
            self.sigma = np.zeros(len(q), dtype=np.int8)
        term = self._term(self.params, q=q, pull=pull, previous=self.sigma)
        self.sigma = term.sigma
        rate = self.delay.push(term.rate)
        v = np.asarray(v, dtype=float)
        if self.params.scale == steering.PULL:
            speed = np.maximum(np.hypot(v[:, 0], v[:, 1]), steering.SLOW)
            size = np.hypot(pull[:, 0], pull[:, 1])
            if command is not None:
                size = np.minimum(size, np.hypot(command[:, 0], command[:, 1]))
            rate = rate * size / speed
        return steering.turn(rate, v)
