"""Differential-drive robots, as pure numpy: feedback linearisation, motor curve, traction.

A diff-drive robot is a disc of mass m and moment of inertia I (m r²/2 for a uniform disc),
centre q, heading θ, two wheels on the axle through q, `wheel_base` b apart. Heading and its
left normal:

    h(θ) = (cos θ, sin θ),   n(θ) = (−sin θ, cos θ),   ḣ = ω n,   ṅ = −ω h.

The wheels roll without slipping sideways (the nonholonomic constraint v·n = 0, so v = s h
with forward speed s) and push along h with forces F_L, F_R (left wheel at q + (b/2) n, right
at q − (b/2) n). Their sum drives the body and their difference turns it:

    m ṡ = F_L + F_R,    I ω̇ = (b/2) (F_R − F_L).

**Feedback linearisation** (the paper's §3 remark: robots transformable into eq. (1) by a
diffeomorphism; Lawton, Beard & Young, IEEE T-RA 19(6), 2003, "hand position"). The controller
works on the point p = q + L h(θ) a distance L = `offset` ahead of the axle. Differentiating,

    ṗ = s h + L ω n,
    p̈ = ṡ h + s ω n + L ω̇ n − L ω² h = (ṡ − L ω²) h + (s ω + L ω̇) n.

Asking p̈ = u (the paper's double integrator, q̈ = u) and solving the two components:

    ṡ = u·h + L ω²,          ω̇ = (u·n − s ω) / L,
    F = F_L + F_R = m (u·h + L ω²),      τ = I (u·n − s ω) / L,
    F_R = F/2 + τ/b,         F_L = F/2 − τ/b.

The map (q, θ) ↦ p is a diffeomorphism for L > 0 (at L = 0 the lateral component of u is
lost), so the paper's laws apply to the points p unchanged, as long as the wheels deliver the
forces asked for. The controller uses its nominal m and I (`wheel_commands`).

**Sampled law.** Chipmunk's step (heading and position move with the old ω and v, then the
velocities take the forces) turns the continuous law into a first-order scheme whose error per
step, (−L ω̇ ω h + (u·h ω + L ω³/2) n) dt², is some twenty times the point robots' on a turning
start. Held for a time T, the forces that land ṗ exactly on ṗ + u T are found by projecting
ṗ + u T on the frame the robot will have after the turn ω T: s⁺ = (ṗ + u T)·h(θ + ωT),
ω⁺ = (ṗ + u T)·n(θ + ωT) / L, F = (m/T)(s⁺ cos ωT − d s), τ = (I/T)(ω⁺ − d ω), d the floor-drag
factor (`linearise(..., period=T)`). With T = dt the offset point then follows eq. (1) as
closely as a point robot does (tested against scipy).

**The plant** (`wheel_wrench`, applied by `robots.plant` every physics step, true m and I):
each wheel's motor follows a DC torque–speed line,
F ∈ F_max·[−1 − v_w/v_max, 1 − v_w/v_max] ∩ [−F_max, F_max] at wheel speed v_w (the force
falls to zero at `max_wheel_speed`), taken implicitly so that a step never overshoots the
top speed (`motor_bounds`). The floor holds each wheel sideways with the lateral force
that makes v·n vanish after the step (Chipmunk moves θ by ω dt before the
velocity update, so the constraint is exact for the step:
F_n = (m/dt) [(d v_h + dt F_h / m) tan(ω dt) − d v_n], d the floor-drag factor of the step),
shared equally by the two wheels (a lateral force at a wheel on the axle has no moment about q).
Traction is Coulomb: each wheel carries m g / 2 and its force, longitudinal and lateral
together, is at most μ m g / 2 (`wheel_friction` μ, the friction circle). A wheel asked for more
is scaled back onto the circle in the direction asked for: the motor spins the wheel
(longitudinal slip) or the robot slides sideways (the lateral force saturates; v·n ≠ 0
persists until traction catches it). Kinetic and static friction are the same μ.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class DiffDriveParams:
    """One diff-drive model (all robots share it).

    Attributes:
        wheel_base: b, distance between the wheels, m.
        offset: L, distance of the controlled point ahead of the axle, m (> 0).
        max_wheel_force: F_max, stall force of one wheel's motor at the floor, N.
        max_wheel_speed: v_max, no-load speed of a wheel over the floor, m/s.
        wheel_friction: μ, tyre–floor Coulomb coefficient.
    """

    wheel_base: float
    offset: float
    max_wheel_force: float
    max_wheel_speed: float
    wheel_friction: float

    @classmethod
    def from_spec(cls, spec: object) -> DiffDriveParams:
        """Build from a validated `robots.model` block of kind diffdrive.

        Raises:
            ValueError: for a model of another kind (point robots have no wheels).
        """
        if getattr(spec, "kind", None) != "diffdrive":
            kind = getattr(spec, "kind", spec)
            raise ValueError(f"wheels need robots.model of kind diffdrive, not {kind!r}")
        return cls(
            float(spec.wheel_base),
            float(spec.offset),
            float(spec.max_wheel_force),
            float(spec.max_wheel_speed),
            float(spec.wheel_friction),
        )


@dataclass(frozen=True, slots=True)
class Wrench:
    """What the wheels apply to the bodies in one physics step.

    Attributes:
        force: (N, 2) world-frame force on the centre, N.
        torque: (N,) torque about the centre, N·m (counter-clockwise positive).
        wheels: (N, 2, 2) per wheel [left, right] the (longitudinal, lateral) force after the
            motor and traction limits, N.
        skidding: (N,) bool, a wheel was asked for more than its friction circle holds.
    """

    force: np.ndarray
    torque: np.ndarray
    wheels: np.ndarray
    skidding: np.ndarray


def frame(theta: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Heading h and left normal n, each (N, 2), of headings θ (N,), rad."""
    c, s = np.cos(theta), np.sin(theta)
    return np.stack([c, s], axis=1), np.stack([-s, c], axis=1)


def control_point(q: np.ndarray, theta: np.ndarray, offset: float) -> np.ndarray:
    """The controlled point p = q + L h(θ), (N, 2), m, of centres q (N, 2), headings θ (N,)."""
    h, _ = frame(theta)
    return q + offset * h


def disc_inertia(mass: np.ndarray | float, radius: np.ndarray | float) -> np.ndarray | float:
    """Moment of inertia of a uniform disc about its centre, m r² / 2, kg·m² (shapes broadcast)."""
    return 0.5 * mass * radius**2


def control_point_velocity(
    v: np.ndarray, theta: np.ndarray, omega: np.ndarray, offset: float
) -> np.ndarray:
    """Its velocity ṗ = v + L ω n(θ), (N, 2), m/s, of centre velocities v (N, 2), ω (N,) rad/s."""
    _, n = frame(theta)
    return v + (offset * omega)[:, None] * n


def control_points(
    q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray, offset: float
) -> tuple[np.ndarray, np.ndarray]:
    """Both at once: p = q + L h(θ) (N, 2), m, and ṗ = v + L ω n(θ) (N, 2), m/s."""
    return control_point(q, theta, offset), control_point_velocity(v, theta, omega, offset)


def linearise(
    u: np.ndarray,
    theta: np.ndarray,
    v: np.ndarray,
    omega: np.ndarray,
    mass: np.ndarray | float,
    inertia: np.ndarray | float,
    offset: float,
    period: float | None = None,
    damping: float = 1.0,
) -> tuple[np.ndarray, np.ndarray]:
    """Forward force F and torque τ (each (N,)) that give the point p the acceleration u.

    Args:
        u: (N, 2) commanded accelerations of p, m/s².
        theta: (N,) headings, rad.
        v: (N, 2) centre velocities, m/s.
        omega: (N,) angular velocities, rad/s.
        mass: kg, scalar or (N,), as the controller assumes it.
        inertia: kg·m², scalar or (N,), as the controller assumes it.
        offset: L > 0, m.
        period: None for the continuous law F = m (u·h + L ω²), τ = I (u·n − s ω) / L
            (s = v·h). A hold time T, s, for the sampled law: the forces that make
            ṗ(t + T) = ṗ(t) + u T exactly for Chipmunk's step order (the heading turns by
            ω T first): with h⁺, n⁺ the frame of θ + ω T, the new forward speed
            s⁺ = (ṗ + u T)·h⁺ and turn rate ω⁺ = (ṗ + u T)·n⁺ / L, reached with
            F = (m/T)(s⁺ cos ωT − d v·h) and τ = (I/T)(ω⁺ − d ω). Exact when T is one physics
            step; the continuous law errs by O(dt) with a large constant (u·h ω dt² a step).
        damping: d, the floor-drag factor over `period` (exp(−γ T)); sampled law only.
    """
    h, n = frame(theta)
    s = np.einsum("ij,ij->i", v, h)
    if period is None:
        forward = mass * (np.einsum("ij,ij->i", u, h) + offset * omega * omega)
        torque = inertia * (np.einsum("ij,ij->i", u, n) - s * omega) / offset
        return forward, torque
    turn = omega * period
    h1, n1 = frame(theta + turn)
    target = control_point_velocity(v, theta, omega, offset) + period * u
    s1 = np.einsum("ij,ij->i", target, h1)
    omega1 = np.einsum("ij,ij->i", target, n1) / offset
    forward = (mass / period) * (s1 * np.cos(turn) - damping * s)
    torque = (inertia / period) * (omega1 - damping * omega)
    return forward, torque


def wheel_split(forward: np.ndarray, torque: np.ndarray, wheel_base: float) -> np.ndarray:
    """Wheel forces [F_L, F_R] (N, 2), N, with F_L + F_R = F and (b/2)(F_R − F_L) = τ."""
    half = 0.5 * forward
    turn = torque / wheel_base
    return np.stack([half - turn, half + turn], axis=1)


def wheel_commands(
    u: np.ndarray,
    theta: np.ndarray,
    v: np.ndarray,
    omega: np.ndarray,
    mass: np.ndarray | float,
    inertia: np.ndarray | float,
    params: DiffDriveParams,
    period: float | None = None,
    damping: float = 1.0,
) -> np.ndarray:
    """The controller's side: wheel forces [F_L, F_R] (N, 2), N, that realise p̈ = u.

    Uses the controller's nominal mass and inertia; held over a control period and limited
    by the plant (`wheel_wrench`) every physics step. `period` and `damping`: see `linearise`
    (None: the continuous law).
    """
    forward, torque = linearise(
        u, theta, v, omega, mass, inertia, params.offset, period=period, damping=damping
    )
    return wheel_split(forward, torque, params.wheel_base)


def wheel_speeds(
    v: np.ndarray, theta: np.ndarray, omega: np.ndarray, wheel_base: float
) -> np.ndarray:
    """Longitudinal speeds over the floor [v_L, v_R] (N, 2), m/s: s ∓ (b/2) ω."""
    h, _ = frame(theta)
    s = np.einsum("ij,ij->i", v, h)
    spin = 0.5 * wheel_base * omega
    return np.stack([s - spin, s + spin], axis=1)


def motor_bounds(
    speed: np.ndarray,
    max_force: float,
    max_speed: float,
    wheel_mass: np.ndarray | float,
    dt: float,
) -> tuple[np.ndarray, np.ndarray]:
    """The force interval a DC wheel motor can deliver at wheel speed `speed` (any shape).

    The torque–speed line F_max (±1 − v'/v_max) is evaluated at the speed v' = v + dt F / m_w
    the wheel will have after the step (backward Euler), so that a wheel never overshoots
    v_max however stiff the line (the line's time constant m v_max / F_max is often below dt);
    the current limit ±F_max caps both ends.

    Args:
        speed: wheel speeds over the floor, m/s.
        max_force: F_max, N.
        max_speed: v_max, m/s.
        wheel_mass: the smallest effective mass a wheel drives, kg (`wheel_mass`).
        dt: the physics step, s.

    Returns:
        (lo, hi), N, each shaped like `speed`, lo ≤ hi.
    """
    slope = max_force / max_speed
    relax = 1.0 + slope * dt / wheel_mass
    hi = np.clip((max_force - slope * speed) / relax, -max_force, max_force)
    lo = np.clip((-max_force - slope * speed) / relax, -max_force, max_force)
    return lo, hi


def wheel_mass(mass: np.ndarray | float, inertia: np.ndarray | float, wheel_base: float):
    """Smallest effective mass one wheel drives, kg: min(m/2, 2 I / b²).

    The wheel speeds respond to the wheel forces through [[1/m + β, 1/m − β], [1/m − β,
    1/m + β]], β = b² / (4 I), whose eigenvalues are 2/m (driving straight) and 2β (turning
    on the spot); the larger one bounds how fast a wheel's speed can change.
    """
    return np.minimum(0.5 * mass, 2.0 * inertia / wheel_base**2)


def lateral_hold(
    v: np.ndarray,
    theta: np.ndarray,
    omega: np.ndarray,
    forward: np.ndarray,
    mass: np.ndarray | float,
    dt: float,
    damping: float = 1.0,
) -> np.ndarray:
    """Total sideways floor force (N,), N, that makes v·n vanish after the step.

    Chipmunk turns the heading by ω dt before it adds F dt / m to a velocity already scaled by
    the floor-drag factor `damping` (d = exp(−γ dt)); with v_h, v_n the components of v in
    the frame of θ, the new lateral velocity is zero for
    F_n = (m/dt) [(d v_h + dt F_h / m) tan(ω dt) − d v_n].
    """
    h, n = frame(theta)
    v_h = np.einsum("ij,ij->i", v, h)
    v_n = np.einsum("ij,ij->i", v, n)
    ahead = damping * v_h + dt * forward / mass
    return (mass / dt) * (ahead * np.tan(omega * dt) - damping * v_n)


def friction_circle(
    longitudinal: np.ndarray, lateral: np.ndarray, cap: np.ndarray | float
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Scale each (longitudinal, lateral) force pair back onto ‖F‖ ≤ cap (shapes broadcast).

    Returns:
        The clipped longitudinal and lateral forces, N, and a bool array: clipped.
    """
    norm = np.hypot(longitudinal, lateral)
    over = norm > cap
    scale = np.where(over, cap / np.maximum(norm, 1e-300), 1.0)
    return longitudinal * scale, lateral * scale, over


def wheel_wrench(
    commands: np.ndarray,
    theta: np.ndarray,
    v: np.ndarray,
    omega: np.ndarray,
    mass: np.ndarray,
    inertia: np.ndarray,
    params: DiffDriveParams,
    dt: float,
    gravity: float,
    damping: float = 1.0,
) -> Wrench:
    """The plant's side, one physics step: wheel commands → force and torque on the bodies.

    Args:
        commands: (N, 2) wheel forces [F_L, F_R] the controller asks for, N.
        theta: (N,) headings before the step, rad.
        v: (N, 2) centre velocities before the step, m/s.
        omega: (N,) angular velocities before the step, rad/s.
        mass: (N,) true masses, kg.
        inertia: (N,) true moments of inertia, kg·m².
        params: the diff-drive model.
        dt: physics step, s.
        gravity: g, m/s².
        damping: the floor-drag factor of one step, exp(−γ dt).

    Returns:
        The `Wrench` (force, torque, per-wheel forces, skidding flags).
    """
    b = params.wheel_base
    lo, hi = motor_bounds(
        wheel_speeds(v, theta, omega, b),
        params.max_wheel_force,
        params.max_wheel_speed,
        wheel_mass(mass, inertia, b)[:, None],
        dt,
    )
    motor = np.clip(commands, lo, hi)
    lateral = lateral_hold(v, theta, omega, motor.sum(axis=1), mass, dt, damping)
    cap = 0.5 * params.wheel_friction * mass * gravity
    lon, lat, over = friction_circle(motor, 0.5 * lateral[:, None], cap[:, None])
    h, n = frame(theta)
    force = lon.sum(axis=1)[:, None] * h + lat.sum(axis=1)[:, None] * n
    torque = 0.5 * b * (lon[:, 1] - lon[:, 0])
    wheels = np.stack([lon, lat], axis=2)
    return Wrench(force, torque, wheels, over.any(axis=1))
