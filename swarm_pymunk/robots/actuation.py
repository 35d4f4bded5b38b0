"""The actuation stage: from the controller's u to what pushes the bodies, per robot model.

    controlled(state) -> (q, v)       what eq. 3 acts on (bodies, or diff-drive offset points)
    hold(u, state) -> held            at a control tick; held until the next (zero-order hold)
    apply(engine, state, held) -> F   before every physics step: writes the step's push

One actuation is chosen per run (`make_actuation`), with the numpy reference or the compiled
twin of its per-step maths (`twins`); all its per-step work is vectorised over robots.

* `PointActuation` (`robots.model: {kind: point}`): F = (1 + e_i) m_nominal u + noise,
  clipped to `control.max_force` and to the traction μ m g (`wheel_friction`, true mass) and
  held; then, every physics step, the drive's top speed (`max_speed`, the speed governor of
  `twins`: the force is cut so that the speed after the step is at most the top speed, and a
  robot pushed faster by a contact is braked with at most the same force cap) and Coulomb
  floor friction. With neither top speed nor traction (the paper's ideal double integrator)
  F is the held force.
* `DiffDriveActuation` (`{kind: diffdrive}`): eq. 3 acts on the offset points p = q + L h(θ).
  The tick holds u (clipped so that m_nominal ‖u‖ ≤ `control.max_force`) and the tick's
  per-wheel force noise; every physics step the sampled feedback linearisation
  (`diffdrive.linearise` with T = dt, exact for Chipmunk's step order) turns the held u into
  wheel forces from the current heading and velocities, the gain error scales them, and the
  plant (`plant.DiffDrivePlant`: motor curve, friction circle) pushes the bodies. Traction
  depends on the current velocity, so the wheels cannot be held: the linearisation is the
  robot's inner loop, run at the physics rate; the shape controller is the outer loop, run
  every `control.period`.

Gain errors e_i (`control.gain_error`) and the actuator noise (`control.actuator_noise_std`)
come from `limits`, keyed by (seed, tick, robot): local and seeded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from swarm_pymunk.engine.protocol import Engine
from swarm_pymunk.robots import limits
from swarm_pymunk.robots.diffdrive import DiffDriveParams, Wrench, disc_inertia
from swarm_pymunk.robots.plant import DiffDrivePlant
from swarm_pymunk.robots.twins import (
    DiffDriveMaths,
    SpeedGovernor,
    make_diffdrive_maths,
    make_speed_governor,
)
from swarm_pymunk.run.state import TickState
from swarm_pymunk.schema.scenario import Scenario


@dataclass(frozen=True, slots=True)
class Actuator:
    """What every actuation shares at a control tick: nominal mass, force limit, gain, noise.

    Attributes:
        nominal_mass: m_nominal, kg (F = m_nominal u).
        max_force: ‖F‖ limit, N, or None (`control.max_force`).
        gain: (N,) 1 + e_i, the per-robot gain error (`limits.gain_factors`).
        noise_std: std of the force noise per component, N (`control.actuator_noise_std`).
        seed: key of the noise hash.
    """

    nominal_mass: float
    max_force: float | None
    gain: np.ndarray
    noise_std: float
    seed: int

    def noise(self, tick: int, n: int) -> np.ndarray | None:
        """(N, 2) this tick's force noise, N, or None without noise."""
        if self.noise_std == 0:
            return None
        return limits.actuator_noise(self.seed, tick, n, self.noise_std)


class OwnPose(Protocol):
    """A robot's own view of its heading (`robots.localisation.Localiser`)."""

    def heading_frame(self, state: TickState) -> tuple[np.ndarray, np.ndarray]:
        """Believed headings (N,), rad, and the velocities (N, 2), m/s, in that frame."""
        ...


class Actuation(Protocol):
    """A robot model's actuation stage (see the module docstring)."""

    width: int
    every_step: bool

    def controlled(self, state: TickState) -> tuple[np.ndarray, np.ndarray]:
        """Positions (N, 2), m, and velocities (N, 2), m/s, that eq. 3 acts on."""
        ...

    def hold(self, u: np.ndarray, state: TickState) -> np.ndarray:
        """At a control tick: what is held (N, width) for the commanded u (N, 2), m/s²."""
        ...

    def apply(self, engine: Engine, state: TickState, held: np.ndarray) -> np.ndarray:
        """Before a physics step: push the bodies; returns the actuator force (N, 2), N."""
        ...


def floor_friction(
    v: np.ndarray, force: np.ndarray, masses: np.ndarray, mu: float, gravity: float, dt: float
) -> np.ndarray:
    """Coulomb floor friction added to `force` (N, 2), N, given velocities v (N, 2), m/s.

    Implicit (stick-slip) form: the friction impulse over one step is at most μ m g dt and
    never reverses the velocity the step would produce, so robots at rest stay at rest.
    """
    v_next = v + force / masses[:, None] * dt
    speed = np.hypot(v_next[:, 0], v_next[:, 1])
    cap = mu * gravity * dt
    scale = np.where(speed > cap, cap / np.maximum(speed, 1e-300), 1.0)
    return force - (masses * scale / dt)[:, None] * v_next


def clip_norm(f: np.ndarray, cap: np.ndarray | float) -> np.ndarray:
    """Rows of f (N, 2) scaled back to ‖f‖ ≤ cap (scalar or (N,)), in place; returns f.

    Rows within the cap are multiplied by exactly 1 (unchanged, bit for bit); no boolean
    indexing, which cost 4 ms at 100,000 robots when every robot is clipped.
    """
    norm = np.hypot(f[:, 0], f[:, 1])
    over = norm > cap
    if over.any():
        scale = np.divide(cap, norm, out=np.ones_like(norm), where=over)
        f *= scale[:, None]
    return f


class PointActuation:
    """Force-driven discs: the paper's double integrator, with an optional real drive.

    Args:
        actuator: the tick-level limits.
        masses: (N,) true masses, kg (the drive's speed loop and the floor's traction).
        dt: physics step, s.
        max_speed: the drive's top speed, m/s, or None.
        wheel_friction: traction μ (‖F‖ ≤ μ m g), or None.
        gravity: g, m/s².
        step_damping: the floor-drag factor of one step, exp(−γ dt).
        ground_friction: Coulomb floor friction μ (`physics.ground_friction`), added to the
            force before every step.
        governor: the top speed's law, compiled or the numpy reference
            (`twins.make_speed_governor`; default the compiled twin).
    """

    width = 2

    def __init__(
        self,
        actuator: Actuator,
        masses: np.ndarray,
        dt: float,
        max_speed: float | None = None,
        wheel_friction: float | None = None,
        gravity: float = 9.81,
        step_damping: float = 1.0,
        ground_friction: float = 0.0,
        *,
        governor: SpeedGovernor | None = None,
    ):
        self.actuator = actuator
        self.masses = np.asarray(masses, dtype=float)
        self.dt = float(dt)
        self.max_speed = max_speed
        self.step_damping = float(step_damping)
        self.ground_friction = float(ground_friction)
        self.gravity = float(gravity)
        self.governor = make_speed_governor(True) if governor is None else governor
        caps = []
        if actuator.max_force is not None:
            caps.append(np.full(len(self.masses), float(actuator.max_force)))
        if wheel_friction is not None:
            caps.append(float(wheel_friction) * float(gravity) * self.masses)
        self.cap = np.minimum.reduce(caps) if caps else None  # (N,) force cap, N
        self.every_step = max_speed is not None or self.ground_friction > 0

    def controlled(self, state: TickState) -> tuple[np.ndarray, np.ndarray]:
        """The bodies themselves."""
        return state.q, state.v

    def hold(self, u: np.ndarray, state: TickState) -> np.ndarray:
        """F = (1 + e_i) m_nominal u + noise, clipped to the force cap, N (N, 2)."""
        act = self.actuator
        f = (act.nominal_mass * act.gain)[:, None] * u
        noise = act.noise(state.tick, len(u))
        if noise is not None:
            f += noise
        if self.cap is not None:
            clip_norm(f, self.cap)
        return f

    def apply(self, engine: Engine, state: TickState, held: np.ndarray) -> np.ndarray:
        """The held force through the top speed, plus floor friction, written to the engine."""
        force = held
        if self.max_speed is not None:
            force = self.governor.govern(
                held, state.v, self.masses, self.dt, self.max_speed, self.cap, self.step_damping
            )
        if self.ground_friction > 0:
            mu, g = self.ground_friction, self.gravity
            engine.write_forces(floor_friction(state.v, force, self.masses, mu, g, self.dt))
        else:
            engine.write_forces(force)
        return force


class DiffDriveActuation:
    """Diff-drive robots: eq. 3 on offset points, linearised onto two wheels every step.

    Args:
        actuator: the tick-level limits (its gain scales both wheels; noise is per wheel).
        params: the diff-drive model.
        radii: (N,) body radii, m (the controller's inertia m_nominal r² / 2).
        dt: physics step, s.
        step_damping: the floor-drag factor of one step, exp(−γ dt).
        plant: the wheels on the floor (true masses and inertias), `plant.DiffDrivePlant`.
        maths: the controller's linearisation, compiled or the numpy reference
            (`twins.make_diffdrive_maths`; default the compiled twin).
    """

    width = 4  # [u_x, u_y, noise_L, noise_R]
    every_step = True

    def __init__(
        self,
        actuator: Actuator,
        params: DiffDriveParams,
        radii: np.ndarray,
        dt: float,
        step_damping: float = 1.0,
        *,
        plant: DiffDrivePlant,
        maths: DiffDriveMaths | None = None,
    ):
        self.actuator = actuator
        self.params = params
        self.inertia = disc_inertia(actuator.nominal_mass, np.asarray(radii, dtype=float))
        self.dt = float(dt)
        self.step_damping = float(step_damping)
        self.plant = plant
        self.maths = make_diffdrive_maths(True) if maths is None else maths
        self.belief: OwnPose | None = None  # the robot's own heading (localisation), or truth
        self.wrench: Wrench | None = None  # the last step's, for the wheel encoders

    def controlled(self, state: TickState) -> tuple[np.ndarray, np.ndarray]:
        """The offset points p = q + L h(θ) and their velocities ṗ = v + L ω n(θ)."""
        return self.maths.control_points(
            state.q, state.v, state.theta, state.omega, self.params.offset
        )

    def hold(self, u: np.ndarray, state: TickState) -> np.ndarray:
        """[u (clipped to m_nominal ‖u‖ ≤ max_force), per-wheel noise] (N, 4)."""
        act = self.actuator
        held = np.zeros((len(u), 4))
        held[:, :2] = u
        if act.max_force is not None:
            clip_norm(held[:, :2], act.max_force / act.nominal_mass)
        noise = act.noise(state.tick, len(u))
        if noise is not None:
            held[:, 2:] = noise
        return held

    def apply(self, engine: Engine, state: TickState, held: np.ndarray) -> np.ndarray:
        """Wheel forces for the held u at the current pose, through the plant to the engine."""
        act = self.actuator
        theta, v = state.theta, state.v
        if self.belief is not None:  # the linearisation acts on the believed heading
            theta, v = self.belief.heading_frame(state)
        wheels = self.maths.wheel_commands(
            held[:, :2],
            theta,
            v,
            state.omega,
            act.nominal_mass,
            self.inertia,
            self.params,
            period=self.dt,
            damping=self.step_damping,
        )
        wheels *= act.gain[:, None]
        wheels += held[:, 2:]
        plant, alive = self.plant, state.alive
        self.wrench = plant.push(engine, wheels, state.v, state.theta, state.omega, alive)
        return self.wrench.force


def make_actuation(
    scenario: Scenario,
    masses: np.ndarray,
    radii: np.ndarray,
    nominal_mass: float,
    seed: int,
    *,
    compiled: bool,
) -> PointActuation | DiffDriveActuation:
    """The actuation stage of `robots.model` for robots of true masses and radii (N,).

    `seed` keys the gain errors and the actuator noise (the run's sensing seed: other
    streams of the same counter-based hash). `compiled`: the compiled twins of the per-step
    maths, else the numpy reference (`control.backend`, chosen once per run).
    """
    control, physics = scenario.control, scenario.physics
    n = len(masses)
    actuator = Actuator(
        nominal_mass=float(nominal_mass),
        max_force=control.max_force,
        gain=limits.gain_factors(seed, n, control.gain_error),
        noise_std=control.actuator_noise_std,
        seed=seed,
    )
    damping = math.exp(-physics.ground_drag * physics.dt)
    model = scenario.robots.model
    if model.kind == "diffdrive":
        params, maths = DiffDriveParams.from_spec(model), make_diffdrive_maths(compiled)
        inertias = disc_inertia(np.asarray(masses, dtype=float), np.asarray(radii, dtype=float))
        plant = DiffDrivePlant(
            params, masses, inertias, physics.dt, physics.gravity, damping, maths
        )
        return DiffDriveActuation(
            actuator, params, radii, physics.dt, damping, plant=plant, maths=maths
        )
    max_speed, wheel_friction = scenario.point_drive
    return PointActuation(
        actuator,
        masses,
        physics.dt,
        max_speed=max_speed,
        wheel_friction=wheel_friction,
        gravity=physics.gravity,
        step_damping=damping,
        ground_friction=physics.ground_friction,
        governor=make_speed_governor(compiled),
    )
