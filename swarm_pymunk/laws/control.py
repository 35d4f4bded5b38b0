"""The control law of eq. 3: the shape and damping terms plus what each robot senses.

    u_i = -k_s ∇f(q̂_i) - c v_i - Σ_{j ∈ N_i} ∇_i g_ij(q_i - q_j) - Σ_{k sensed} ∇ g_ik,
    f = s², ∇f = 2 s ∇s

Units: positions m, velocities m/s, u m/s² (an acceleration; the drive stage of
`robots.actuation` turns it into forces). The pair sum comes from a `pairs.PairForces`
implementation (eq. 4 and 5, `potentials`), the sum over sensed obstacle and wall
surfaces k from an `obstacle_forces.ObstacleForces` one, each numpy or compiled, chosen once
per run. q̂_i is robot i's own estimate of its position (q_i unless
`sensing.self_noise_std` > 0); the sensed terms reach u `sensing.delay` control ticks late.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from swarm_pymunk.laws.obstacle_forces import ObstacleForces
from swarm_pymunk.laws.obstacles import ObstacleTerm
from swarm_pymunk.laws.pairs import PairForces, PairTerms
from swarm_pymunk.laws.tick_kernels import shape_command
from swarm_pymunk.robots.limits import DelayLine, self_estimate
from swarm_pymunk.shapes.base import Shape
from swarm_pymunk.shapes.motion import feedforward

if TYPE_CHECKING:
    from swarm_pymunk.laws.steering_forces import Steering


@dataclass(frozen=True, slots=True)
class ControlOutput:
    """One control tick's result.

    Attributes:
        u: (N, 2) commanded accelerations, m/s² (0 for removed robots).
        s: (N,) shape field at the robots' own position estimates.
        grad_s: (N, 2) its gradient.
        pairs: the pair terms of this tick (accelerations, clip counts, nearest pair).
        target: index of the target shape s belongs to.
        obstacle: the sensed-obstacle term of this tick, or None without that interaction.
        exact: s and grad_s are at the true positions (no self-localisation error).
    """

    u: np.ndarray
    s: np.ndarray
    grad_s: np.ndarray
    pairs: PairTerms
    target: int
    obstacle: ObstacleTerm | None = None
    exact: bool = True


class ControlLaw:
    """Eq. 3 for every robot: the shape and damping terms plus what it senses.

    What a robot senses (robots within range, the pair terms; obstacle and wall surfaces
    within range, the obstacle term) reaches u `sensing.delay` control ticks late; the shape
    term uses each robot's own estimate of its position (`sensing.self_noise_std`).

    Args:
        shape_gain: k_s.
        damping: c, 1/s.
        pairs: the pair-force implementation (numpy or compiled), chosen once per run.
        obstacles: the sensed-obstacle term, or None.
        localisation: each robot's estimate of its own position (None: exact).
        delay: k ≥ 0, control ticks between sensing and acting.
        steering: the gyroscopic steering around sensed surfaces (`steering`), or None.
        feedforward: add what the shape's known motion asks (`motion.feedforward`) when the
            target moves (`control.feedforward`).
        movers: the sensed push of moving obstacles (`run.movers`), or None.
    """

    def __init__(
        self,
        shape_gain: float,
        damping: float,
        pairs: PairForces,
        obstacles: ObstacleForces | None = None,
        localisation: Localisation | None = None,
        delay: int = 0,
        steering: Steering | None = None,
        feedforward: bool = False,
        movers: MovingTerm | None = None,
    ):
        self.shape_gain = float(shape_gain)
        self.damping = float(damping)
        self.pairs = pairs
        self.obstacles = obstacles
        self.localisation = localisation
        self.delay = DelayLine(delay)
        self.steering = steering
        self.feedforward = bool(feedforward)
        self.movers = movers

    def shape_and_damping(
        self, q: np.ndarray, v: np.ndarray, shape: Shape
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """S (N,), ∇s (N, 2) and −k_s ∇f − c v (N, 2) at positions q, velocities v."""
        s, grad_s = shape.evaluate(q)
        v = np.asarray(v, dtype=float)
        return s, grad_s, shape_command(s, grad_s, v, self.shape_gain, self.damping)

    def obstacle_term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm | None:
        """The sensed push of static and moving obstacles at q (N, 2), or None without it."""
        obstacle = self.obstacles.term(q, alive) if self.obstacles is not None else None
        moving = self.movers.term(q, alive) if self.movers is not None else None
        if moving is None:
            return obstacle
        return moving if obstacle is None else obstacle.plus(moving)

    def command(
        self,
        q: np.ndarray,
        v: np.ndarray,
        alive: np.ndarray,
        tick: int,
        shape: Shape,
        target: int = 0,
        want_energy: bool = False,
    ) -> ControlOutput:
        """U of eq. 3 at one control tick (`tick` seeds the sensing noise)."""
        own = q if self.localisation is None else self.localisation.estimate(q, tick)
        s, grad_s, u = self.shape_and_damping(own, v, shape)
        terms = self.pairs.pair_terms(q, alive, tick, want_energy)
        sensed = terms.acceleration
        obstacle = self.obstacle_term(q, alive)
        if obstacle is not None:
            sensed = sensed + obstacle.u
        u += self.delay.push(sensed)
        if self.steering is not None:  # F ⊥ v: turns the velocity, does no work
            u += self.steering.force(q, v, (-2.0 * self.shape_gain) * s[:, None] * grad_s, u)
        frame = shape.motion_frame
        if self.feedforward and frame is not None:  # the frame's motion, known as s is
            term = (-2.0 * self.shape_gain) * s[:, None] * grad_s if frame.scale != 1.0 else None
            u += feedforward(frame, own, v, self.damping, term)
        if not alive.all():
            u[~alive] = 0.0
        return ControlOutput(u, s, grad_s, terms, target, obstacle, own is q)


class MovingTerm(Protocol):
    """The sensed push of obstacles that move (`run.movers.MovingObstacles`)."""

    def term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm | None:
        """The push (N, 2), m/s², energy and clips, or None without the obstacle law."""
        ...


@dataclass(frozen=True, slots=True)
class Localisation:
    """Each robot's estimate of its own position: q + Gaussian error (`limits.self_estimate`).

    Attributes:
        std: error per axis, m (> 0).
        seed: key of the error hash.
    """

    std: float
    seed: int

    def estimate(self, q: np.ndarray, tick: int) -> np.ndarray:
        """(N, 2) estimates of q (N, 2) at this control tick, m."""
        return self_estimate(q, self.seed, tick, self.std)
