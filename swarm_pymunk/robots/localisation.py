"""Each robot's estimate of its own pose, as the run goes: odometry, beacons and the EKF.

    Localiser.step(state, force, wrench)   after every physics step: dead reckoning
    Localiser.tick(state)                  at a control tick: beacon ranges, fused (EKF)
    Localiser.estimate(q, tick)            what the shape term acts on (the believed points)
    Localiser.heading_frame(state)         what the diff-drive linearisation acts on

`robots.localisation` of kind `odometry` or `beacons` (the kinds `perfect` and `noisy` need
no state: the control law's own `laws.control.Localisation`). Every robot's estimator is
local: it reads only its own sensors (its wheels' spin, `localisation_wheels`, or for point
robots its own command; its ranges to the beacons, `localisation_beacons`), and its noise
is row i of arrays drawn from the run's one generator in a fixed order (every step, when a
noise is on: (N, 3) normals; every measurement tick: (N, A) normals), so robot i's estimate
never depends on where the other robots are. The maths: `localisation_ekf`, derived in
docs/localisation.md. Vectorised over robots; the EKF of N robots is N 3×3 filters, batched.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.robots.diffdrive import DiffDriveParams, Wrench
from swarm_pymunk.robots.localisation_beacons import visible
from swarm_pymunk.robots.localisation_ekf import predict_point, predict_wheels, range_update
from swarm_pymunk.robots.localisation_wheels import rim_speeds, slipping
from swarm_pymunk.run.state import TickState


@dataclass(frozen=True, slots=True)
class Belief:
    """What the robots believe at one instant (a frame's record).

    Attributes:
        q: (N, 2) believed body centres, m.
        theta: (N,) believed headings, rad.
        trace: (N,) trace of the EKF's covariance of (x, y, θ) (m² + rad²), or None
            without a filter.
    """

    q: np.ndarray
    theta: np.ndarray
    trace: np.ndarray | None


@dataclass(frozen=True, slots=True)
class Drive:
    """What a robot knows of its own drive (for dead reckoning).

    Attributes:
        params: the diff-drive model, or None for point robots.
        caps: (N,) each wheel's friction-circle radius μ m g / 2, N (diff-drive).
        nominal_mass: m_nominal, kg (point robots integrate F / m_nominal).
        step_damping: the floor-drag factor of one step, exp(−γ dt).
    """

    params: DiffDriveParams | None
    caps: np.ndarray
    nominal_mass: float
    step_damping: float


class Localiser:
    """The pose estimators of N robots (`robots.localisation` of kind odometry or beacons).

    Args:
        spec: the validated `robots.localisation` block.
        start: (N, 2) true start centres, m (the estimate starts at the true pose, θ = 0).
        dt: physics step, s.
        ticks_per_fix: control ticks between two beacon measurements (≥ 1).
        drive: the robot's own drive model.
        surfaces: the obstacles that block a beacon's line of sight.
        rng: the run's generator (every draw of the estimators, in a fixed order).
    """

    def __init__(
        self,
        spec: object,
        start: np.ndarray,
        dt: float,
        ticks_per_fix: int,
        drive: Drive,
        surfaces: Surfaces,
        rng: np.random.Generator,
    ):
        n = len(start)
        self.dt = float(dt)
        self.drive = drive
        self.rng = rng
        self.surfaces = surfaces
        self.x = np.zeros((n, 3))
        self.x[:, :2] = start
        self.v_hat = np.zeros((n, 2))  # point robots: the velocity they believe they have
        self.var_travel = float(spec.encoder_std) ** 2 * self.dt
        self.var_turn = float(spec.heading_std) ** 2 * self.dt
        self.noisy = self.var_travel > 0 or self.var_turn > 0
        self.anchors = None
        self.p = None
        if spec.kind == "beacons":
            self.anchors = np.asarray(spec.anchors, dtype=float).reshape(-1, 2)
            self.p = np.zeros((n, 3, 3))
            self.range_var = float(spec.range_std) ** 2
            self.max_range = float(spec.max_range)
            self.ticks_per_fix = max(1, int(ticks_per_fix))
        self.ticks = 0
        self.fixes = 0  # range measurements fused so far (all robots, all beacons)

    @property
    def offset(self) -> float:
        """L, m, of diff-drive robots (0 for point robots)."""
        return self.drive.params.offset if self.drive.params is not None else 0.0

    def estimate(self, q: np.ndarray, tick: int) -> np.ndarray:
        """(N, 2) the believed controlled points (q̂ + L h(θ̂)), m; `q`, `tick` unused."""
        th = self.x[:, 2]
        off = self.offset
        if off == 0.0:
            return self.x[:, :2].copy()
        return self.x[:, :2] + off * np.stack([np.cos(th), np.sin(th)], axis=1)

    def heading_frame(self, state: TickState) -> tuple[np.ndarray, np.ndarray]:
        """Believed headings θ̂ (N,), rad, and the velocities (N, 2), m/s, in that frame.

        The robot measures its velocity in its own frame (forward speed, turn rate); in the
        world it is the true velocity turned by the heading error θ̂ − θ.
        """
        err = self.x[:, 2] - state.theta
        c, s = np.cos(err), np.sin(err)
        v = state.v
        turned = np.stack([c * v[:, 0] - s * v[:, 1], s * v[:, 0] + c * v[:, 1]], axis=1)
        return self.x[:, 2].copy(), turned

    def step(self, state: TickState, force: np.ndarray, wrench: Wrench | None) -> None:
        """Dead reckoning over the physics step that started at `state`.

        Args:
            state: the true state at the start of the step (alive robots only move).
            force: (N, 2) the drive force written for the step, N (point robots).
            wrench: the wheels' wrench of the step (diff-drive), else None.
        """
        n = len(self.x)
        noise = self.rng.standard_normal((n, 3)) if self.noisy else None
        d = self.drive
        if d.params is not None and wrench is not None:
            slip = slipping(wrench.wheels, d.caps)
            rims = rim_speeds(state.v, state.theta, state.omega, wrench.wheels, slip, d.params)
            travel = rims * self.dt
            turn = 0.0
            if noise is not None:
                travel += math.sqrt(self.var_travel) * noise[:, :2]
                turn = math.sqrt(self.var_turn) * noise[:, 2]
            if not state.alive.all():
                travel[~state.alive] = 0.0
                turn = np.where(state.alive, turn, 0.0)
            predict_wheels(
                self.x, self.p, travel, turn, d.params.wheel_base, self.var_travel, self.var_turn
            )
            return
        delta = self.v_hat * self.dt
        if noise is not None:
            delta += math.sqrt(self.var_travel) * noise[:, :2]
        self.v_hat = d.step_damping * self.v_hat + (self.dt / d.nominal_mass) * force
        if not state.alive.all():
            delta[~state.alive] = 0.0
        predict_point(self.x, self.p, delta, self.var_travel)

    def tick(self, state: TickState) -> None:
        """At a control tick: measure and fuse the beacons' ranges when a fix is due."""
        due = self.anchors is not None and self.ticks % self.ticks_per_fix == 0
        self.ticks += 1
        if not due:
            return
        dist, seen = visible(state.q, state.alive, self.anchors, self.max_range, self.surfaces)
        z = dist + math.sqrt(self.range_var) * self.rng.standard_normal(dist.shape)
        for k, anchor in enumerate(self.anchors):
            range_update(self.x, self.p, anchor, z[:, k], seen[:, k], self.range_var)
        self.fixes += int(seen.sum())

    def belief(self) -> Belief:
        """A copy of the estimates now."""
        trace = None
        if self.p is not None:
            trace = np.trace(self.p, axis1=1, axis2=2).copy()
        return Belief(self.x[:, :2].copy(), self.x[:, 2].copy(), trace)


def belief_series(
    q: np.ndarray, alive: np.ndarray, belief: Belief | None, exact: bool
) -> dict[str, float]:
    """A frame's localisation series: mean and max ‖q̂ − q‖ over living robots, m.

    `exact`: the robots know their pose (0); without a belief otherwise (white noise drawn
    per tick, `noisy`) the series are NaN.
    """
    if belief is None:
        value = 0.0 if exact else math.nan
        return {"localisation_error_mean": value, "localisation_error_max": value}
    err = np.hypot(*(belief.q - q)[alive].T)
    if len(err) == 0:
        return {"localisation_error_mean": math.nan, "localisation_error_max": math.nan}
    return {
        "localisation_error_mean": float(err.mean()),
        "localisation_error_max": float(err.max()),
    }


def localisation_tracks(scenario: object) -> tuple[bool, bool]:
    """(estimates, covariance traces) a run of this scenario records, by localisation kind."""
    kind = scenario.robots.localisation.kind
    return kind in ("odometry", "beacons"), kind == "beacons"


def make_localiser(
    scenario: object,
    start: np.ndarray,
    masses: np.ndarray,
    nominal_mass: float,
    rng: np.random.Generator,
) -> Localiser | None:
    """The estimators of a run's `robots.localisation` (None for perfect and noisy)."""
    spec = scenario.robots.localisation
    if spec.kind not in ("odometry", "beacons"):
        return None
    physics, model = scenario.physics, scenario.robots.model
    params = DiffDriveParams.from_spec(model) if model.kind == "diffdrive" else None
    mu = params.wheel_friction if params is not None else 0.0
    drive = Drive(
        params,
        0.5 * mu * physics.gravity * np.asarray(masses, dtype=float),
        float(nominal_mass),
        math.exp(-physics.ground_drag * physics.dt),
    )
    ticks = 1
    if spec.kind == "beacons":
        ticks = max(1, round(1.0 / (spec.rate * scenario.control_period)))
    surfaces = Surfaces.from_scenario(scenario.obstacles, None)
    return Localiser(spec, start, physics.dt, ticks, drive, surfaces, rng)


def own_noise_std(scenario: object) -> float:
    """Std of the white position noise of `noisy` (or the deprecated sensing.self_noise_std), m."""
    spec = scenario.robots.localisation
    if spec.kind == "noisy":
        return float(spec.std)
    return float(scenario.sensing.self_noise_std)
