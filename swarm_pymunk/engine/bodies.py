"""What the pymunk adapter is built from: plain frozen records, no scenario, no pymunk.

    World(Bodies, statics: list[Disc | Segment | Polygon], Physics)

`run.physical` builds these from a scenario and a prepared run; the adapter knows nothing of
robot models, laws or the scenario's schema: bodies that turn have a finite moment of
inertia, the others an infinite one, and that is all it needs of a robot model.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

SHUFFLED_ABOVE = 10_000
"""Swarms larger than this insert their shapes in a shuffled order (`insertion_order`)."""


@dataclass(frozen=True, slots=True)
class Bodies:
    """The robots' discs, in robot order (the order of every batch record).

    Attributes:
        positions: (N, 2) start centres, m.
        headings: (N,) start body angles, rad (0: facing +x).
        radii: (N,) disc radii, m.
        masses: (N,) masses, kg.
        inertias: (N,) moments of inertia, kg·m², for bodies turned by torques (diff-drive
            robots); None for bodies that never turn (point robots: an infinite moment, so
            contact friction slides them rather than rolling them like free pucks).
        frictions: (N,) contact friction coefficients.
        elasticities: (N,) contact elasticities.
    """

    positions: np.ndarray
    headings: np.ndarray
    radii: np.ndarray
    masses: np.ndarray
    inertias: np.ndarray | None
    frictions: np.ndarray
    elasticities: np.ndarray

    @property
    def turns(self) -> bool:
        """Whether the bodies turn (a finite moment of inertia)."""
        return self.inertias is not None


@dataclass(frozen=True, slots=True)
class Physics:
    """Chipmunk's settings for one run.

    Attributes:
        dt: the fixed physics step, s.
        iterations: solver iterations per step.
        ground_drag: γ, 1/s: every velocity decays by exp(−γ dt) per step (`Space.damping`).
        collision_slop: overlap Chipmunk allows before it corrects, m.
        collisions: whether robots collide with each other (they always meet static shapes).
    """

    dt: float
    iterations: int
    ground_drag: float
    collision_slop: float
    collisions: bool


@dataclass(frozen=True, slots=True)
class Disc:
    """A static disc: centre (x, y), m; radius, m; contact friction and elasticity."""

    center: tuple[float, float]
    radius: float
    friction: float
    elasticity: float


@dataclass(frozen=True, slots=True)
class Segment:
    """A static thick segment from a to b, m, of half-thickness `radius`, m."""

    a: tuple[float, float]
    b: tuple[float, float]
    radius: float
    friction: float
    elasticity: float


@dataclass(frozen=True, slots=True)
class Polygon:
    """A static convex polygon (Chipmunk takes the convex hull of `points`, m)."""

    points: tuple[tuple[float, float], ...]
    friction: float
    elasticity: float


Static = Disc | Segment | Polygon
"""A static shape of the world (obstacles and arena walls), added in list order."""


def insertion_order(n: int) -> np.ndarray:
    """The order (n,) in which the robots' shapes enter Chipmunk's bounding-box tree.

    Chipmunk builds the tree by incremental insertion; shapes inserted in spatial order (a
    start on a star or a ring, in robot order) make it degenerate: 100,000 robots take 19 s
    to insert and the steps after slow down, shuffled 1 s. The tree's shape sets the order
    of Chipmunk's contacts (hence the solver's rounding), so up to `SHUFFLED_ABOVE` robots
    keep robot order (every scenario file and golden), and larger swarms use one fixed
    pseudo-random permutation (deterministic, seed-independent). Bodies are always added
    in robot order, so batch records stay in robot order.
    """
    if n <= SHUFFLED_ABOVE:
        return np.arange(n)
    return np.random.default_rng(0x5EED).permutation(n)
