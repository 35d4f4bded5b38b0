"""A shape's motion as pure maths: the similarity T(t), its velocity and acceleration fields.

T(t) maps a point p of the shape as written to q = c + a + σ R(θ) (p − c) (pivot c, offset a,
angle θ, scale σ > 0; m, rad). With r = q − c − a, λ = σ̇/σ, ω = θ̇, J the quarter turn
(J r = (−r_y, r_x)) and L = λ I + ω J, a point fixed in the shape moves with

    V(q) = ȧ + L r                                   (the frame's velocity, m/s)
    A(q) = ä + (L̇ + L²) r = ä + (λ̇ + λ² − ω²) r + (ω̇ + 2 λ ω) J r     (m/s²).

Every function takes one `Frame` (the pose and its rates at one time) and (N, 2) arrays: one
pose per tick for the whole swarm, never a loop over robots. `docs/moving.md` derives the
feed-forward that uses them.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np


class Frame(NamedTuple):
    """The similarity at one time and its first two time derivatives.

    Attributes:
        pivot: (2,) c, m.
        offset: (2,) a, m.
        angle: θ, rad.
        scale: σ > 0.
        velocity: (2,) ȧ, m/s.
        acceleration: (2,) ä, m/s².
        omega: θ̇, rad/s.
        omega_dot: θ̈, rad/s².
        rate: λ = σ̇/σ = d(ln σ)/dt, 1/s.
        rate_dot: λ̇, 1/s².
    """

    pivot: np.ndarray
    offset: np.ndarray
    angle: float
    scale: float
    velocity: np.ndarray
    acceleration: np.ndarray
    omega: float = 0.0
    omega_dot: float = 0.0
    rate: float = 0.0
    rate_dot: float = 0.0

    @property
    def rigid_translation(self) -> bool:
        """No rotation and no scale now (T(t) q = q + a)."""
        return self.angle == 0.0 and self.scale == 1.0

    @property
    def moving(self) -> bool:
        """The frame's velocity or acceleration is not zero somewhere."""
        return bool(
            np.any(self.velocity)
            or np.any(self.acceleration)
            or self.omega
            or self.omega_dot
            or self.rate
            or self.rate_dot
        )


def identity_frame(pivot: np.ndarray | tuple[float, float] = (0.0, 0.0)) -> Frame:
    """The pose of a shape that has not moved: a = 0, θ = 0, σ = 1, at rest."""
    zero = np.zeros(2)
    return Frame(np.asarray(pivot, dtype=float), zero, 0.0, 1.0, zero, zero)


def _turn(v: np.ndarray, cos: float, sin: float) -> np.ndarray:
    """R v for rows v (N, 2) and R the rotation of (cos, sin)."""
    return np.column_stack([cos * v[:, 0] - sin * v[:, 1], sin * v[:, 0] + cos * v[:, 1]])


def to_shape(frame: Frame, q: np.ndarray) -> np.ndarray:
    """T⁻¹ q = c + R(−θ)(q − c − a)/σ (N, 2): world points q (N, 2) in the shape as written."""
    q = np.asarray(q, dtype=float)
    if frame.rigid_translation:
        return q - frame.offset
    r = q - (frame.pivot + frame.offset)
    return frame.pivot + _turn(r, np.cos(frame.angle), -np.sin(frame.angle)) / frame.scale


def to_world(frame: Frame, p: np.ndarray) -> np.ndarray:
    """T p = c + a + σ R(θ)(p − c) (N, 2) for points p (N, 2) of the shape as written."""
    p = np.asarray(p, dtype=float)
    if frame.rigid_translation:
        return p + frame.offset
    turned = _turn(p - frame.pivot, np.cos(frame.angle), np.sin(frame.angle))
    return frame.pivot + frame.offset + frame.scale * turned


def gradient_to_world(frame: Frame, g: np.ndarray) -> np.ndarray:
    """∇_q s = R(θ) ∇_p s₀ / σ (N, 2) from the shape-frame gradient g (N, 2) (chain rule)."""
    if frame.rigid_translation:
        return g
    return _turn(g, np.cos(frame.angle), np.sin(frame.angle)) / frame.scale


def _arm(frame: Frame, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The arm r = q − c − a (N, 2) and J r (N, 2)."""
    r = np.asarray(q, dtype=float) - (frame.pivot + frame.offset)
    return r, np.column_stack([-r[:, 1], r[:, 0]])


def frame_velocity(frame: Frame, q: np.ndarray) -> np.ndarray:
    """V(q) = ȧ + λ r + ω J r (N, 2), m/s: the velocity of the shape's point now at q."""
    r, jr = _arm(frame, q)
    return frame.velocity + frame.rate * r + frame.omega * jr


def frame_acceleration(frame: Frame, q: np.ndarray) -> np.ndarray:
    """A(q) = ä + (λ̇ + λ² − ω²) r + (ω̇ + 2λω) J r (N, 2), m/s², of the shape's point at q."""
    r, jr = _arm(frame, q)
    lam, om = frame.rate, frame.omega
    radial = frame.rate_dot + lam * lam - om * om
    return frame.acceleration + radial * r + (frame.omega_dot + 2.0 * lam * om) * jr


def pose(frame: Frame | None) -> tuple[float, float, float, float]:
    """(a_x, a_y, θ, σ) of a frame; (0, 0, 0, 1) for a shape that does not move."""
    if frame is None:
        return (0.0, 0.0, 0.0, 1.0)
    return (float(frame.offset[0]), float(frame.offset[1]), frame.angle, frame.scale)


def tracking_lag(
    frame: Frame | None, q: np.ndarray, s: np.ndarray, grad_s: np.ndarray, distance: np.ndarray
) -> float:
    """Mean over robots of how far each trails the moving ∂S along its motion, m.

        lag_i = −sign(s_i) d_i (n_i · V_i / ‖V_i‖),   n_i = ∇s_i / ‖∇s_i‖

    with d_i the distance to ∂S and V_i the frame's velocity at q_i: positive when a robot is
    behind the boundary (outside where ∂S moves away from it, inside where it comes on); a
    robot where ∂S does not move counts 0. 0 for a static shape or no robot.

    Args:
        frame: the shape's pose and rates, or None.
        q: (M, 2) positions, m.
        s: (M,) the field at q.
        grad_s: (M, 2) its gradient.
        distance: (M,) distance from q to ∂S, m.
    """
    if frame is None or not frame.moving or not len(q):
        return 0.0
    big_v = frame_velocity(frame, q)
    speed = np.hypot(big_v[:, 0], big_v[:, 1])
    norm = np.hypot(grad_s[:, 0], grad_s[:, 1])
    along = np.einsum("ij,ij->i", grad_s, big_v) / np.maximum(speed * norm, 1e-300)
    along = np.where((speed > 0) & (norm > 0), along, 0.0)
    return float(np.mean(-np.sign(s) * distance * along))


def feedforward(
    frame: Frame, q: np.ndarray, v: np.ndarray, damping: float, shape_term: np.ndarray | None
) -> np.ndarray:
    """What eq. 3 adds so that its closed loop, seen in the shape's frame, is the static one.

        u_ff = c V + A + 2 L (v − V) + (σ² − 1) u_s

    (docs/moving.md): the damping acts on the velocity relative to the frame, A and the
    Coriolis-like 2 L w carry the robot with the frame, and the shape term u_s = −k_s ∇f
    (N, 2) is scaled by σ² because ∇_q f = R ∇_p f₀ / σ.

    Args:
        frame: the shape's pose and rates now.
        q: (N, 2) positions, m.
        v: (N, 2) velocities, m/s.
        damping: c, 1/s.
        shape_term: (N, 2) −k_s ∇f at q, m/s² (needed only when σ ≠ 1).

    Returns:
        (N, 2) accelerations, m/s².
    """
    big_v = frame_velocity(frame, q)
    w = np.asarray(v, dtype=float) - big_v
    lam, om = frame.rate, frame.omega
    lw = lam * w + om * np.column_stack([-w[:, 1], w[:, 0]])
    u = damping * big_v + frame_acceleration(frame, q) + 2.0 * lw
    scale2 = frame.scale * frame.scale
    if scale2 != 1.0 and shape_term is not None:
        u += (scale2 - 1.0) * shape_term
    return u
