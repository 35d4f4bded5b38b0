"""The sensed-obstacle term of eq. 3 behind one interface, numpy or compiled.

    term(q, alive) -> ObstacleTerm

Every obstacle or wall surface within range of a robot pushes it like eq. 4 (`obstacles`).
`NumpyObstacleForces` is the reference (`obstacles.obstacle_term`, vectorised over robots,
a loop over surfaces); `CompiledObstacleForces` is its numba twin (`obstacle_kernels`, one
pass over robots with the surfaces inside), which packs the surfaces once per run. They
differ only by floating-point rounding. `make_obstacle_forces` chooses one, once per run
(the twin pattern of `swarm_pymunk.laws`).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from swarm_pymunk.laws.obstacle_kernels import pack, packed_term
from swarm_pymunk.laws.obstacles import ObstacleLaw, ObstacleTerm, Surfaces, obstacle_term


class ObstacleForces(Protocol):
    """What the control law asks of a sensed-obstacle implementation."""

    law: ObstacleLaw

    def term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm:
        """The push (N, 2), m/s², energy and clips for the robots `alive` (N,) at q (N, 2)."""
        ...


def make_obstacle_forces(law: ObstacleLaw, surfaces: Surfaces, compiled: bool) -> ObstacleForces:
    """The compiled implementation, or the numpy reference (`control.backend: numpy`)."""
    if compiled:
        return CompiledObstacleForces(law, surfaces)
    return NumpyObstacleForces(law, surfaces)


class NumpyObstacleForces:
    """The reference: `obstacles.obstacle_term` on the living robots."""

    def __init__(self, law: ObstacleLaw, surfaces: Surfaces):
        self.law = law
        self.surfaces = surfaces

    def term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm:
        """The push (N, 2), m/s², energy and clips for the living robots at q (N, 2)."""
        if alive.all():
            return obstacle_term(self.law, self.surfaces, q)
        return on_living(obstacle_term(self.law, self.surfaces, q[alive]), alive)


class CompiledObstacleForces:
    """The numba twin, on surfaces packed once (`obstacle_kernels.pack`)."""

    def __init__(self, law: ObstacleLaw, surfaces: Surfaces):
        self.law = law
        self.surfaces = surfaces
        self.packed = pack(surfaces)

    def term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm:
        """The push (N, 2), m/s², energy and clips for the living robots at q (N, 2)."""
        if alive.all():
            return packed_term(self.law, self.packed, q)
        return on_living(packed_term(self.law, self.packed, q[alive]), alive)


def on_living(inner: ObstacleTerm, alive: np.ndarray) -> ObstacleTerm:
    """A term of the living robots (rows of `alive` (N,)) spread to all N rows (0 elsewhere)."""
    u = np.zeros((len(alive), 2))
    u[alive] = inner.u
    return ObstacleTerm(u, inner.energy, inner.clips)
