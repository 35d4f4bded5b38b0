"""Dead reckoning and the extended Kalman filter of N robots: N independent 3×3 filters, batched.

State of robot i: x_i = (x, y, θ) (m, m, rad), covariance P_i (3×3); arrays are (N, 3) and
(N, 3, 3), every operation vectorised over robots (no loop over robots).

**Prediction, diff-drive** (one physics step; the encoders' travels d_L, d_R, m, and the
heading noise n_θ, rad). Chipmunk moves a body with the velocities it has at the start of the
step, so the exact discrete motion of a robot that rolls without slipping is

    x⁺ = x + d cos θ,   y⁺ = y + d sin θ,   θ⁺ = θ + (d_R − d_L)/b + n_θ,   d = (d_L + d_R)/2,

with Jacobians F = ∂x⁺/∂x = [[1, 0, −d sin θ], [0, 1, d cos θ], [0, 0, 1]] and
G = ∂x⁺/∂(d_L, d_R, n_θ) = [[c/2, c/2, 0], [s/2, s/2, 0], [−1/b, 1/b, 1]]; each travel errs
by N(0, σ_e² dt) and the heading by N(0, σ_θ² dt), so P⁺ = F P Fᵀ + G diag(σ_e² dt, σ_e² dt,
σ_θ² dt) Gᵀ.

**Prediction, point robots** (the displacement Δ the robot believes it made): x⁺ = x + Δ,
θ unchanged, P⁺ = P + diag(σ_e² dt, σ_e² dt, 0).

**Range update** to a beacon at a (m): z = ‖q − a‖ + N(0, σ_r²); h(x) = ‖(x, y) − a‖,
H = [(x − a_x)/h, (y − a_y)/h, 0]; S = H P Hᵀ + σ_r², K = P Hᵀ / S, x += K (z − h), and the
Joseph form P = (I − K H) P (I − K H)ᵀ + σ_r² K Kᵀ (symmetric and positive whatever the
rounding). Beacons are taken one after another in their order (exact for independent ranges
in a linear filter); robots without a measurement of a beacon keep x and P unchanged.
"""

from __future__ import annotations

import numpy as np


def predict_wheels(
    x: np.ndarray,
    p: np.ndarray | None,
    travel: np.ndarray,
    turn_noise: np.ndarray | float,
    wheel_base: float,
    var_travel: float,
    var_turn: float,
) -> None:
    """One diff-drive prediction in place.

    Args:
        x: (N, 3) estimates (x, y, θ), m and rad, updated in place.
        p: (N, 3, 3) their covariances, updated in place, or None (odometry only).
        travel: (N, 2) measured travels [d_L, d_R] over the step, m (noise included).
        turn_noise: (N,) heading noise of the step, rad (or 0).
        wheel_base: b, m.
        var_travel: σ_e² dt, m², the variance of each travel.
        var_turn: σ_θ² dt, rad², the variance of the heading noise.
    """
    d = 0.5 * (travel[:, 0] + travel[:, 1])
    c, s = np.cos(x[:, 2]), np.sin(x[:, 2])
    if p is not None:  # F P Fᵀ written out: F = I but for F_02 = −d s, F_12 = d c
        f02, f12 = (-d * s)[:, None], (d * c)[:, None]
        p[:, 0, :] += f02 * p[:, 2, :]
        p[:, 1, :] += f12 * p[:, 2, :]
        p[:, :, 0] += p[:, :, 2] * f02
        p[:, :, 1] += p[:, :, 2] * f12
        gx = 0.5 * np.stack([c, s], axis=1)  # (N, 2): ∂(x, y)/∂d_L = ∂(x, y)/∂d_R
        gt = 1.0 / wheel_base
        p[:, :2, :2] += (2.0 * var_travel) * gx[:, :, None] * gx[:, None, :]
        p[:, 2, 2] += 2.0 * var_travel * gt * gt + var_turn
        # cross terms: ∂θ/∂d_L = −1/b and ∂θ/∂d_R = +1/b cancel against the equal ∂(x, y)
    x[:, 0] += d * c
    x[:, 1] += d * s
    x[:, 2] += (travel[:, 1] - travel[:, 0]) / wheel_base + turn_noise


def predict_point(x: np.ndarray, p: np.ndarray | None, delta: np.ndarray, var: float) -> None:
    """One point-robot prediction in place: x += (Δ, 0), P += diag(var, var, 0).

    Args:
        x: (N, 3) estimates, updated in place.
        p: (N, 3, 3) their covariances, updated in place, or None (odometry only).
        delta: (N, 2) believed displacement over the step, m (noise included).
        var: σ_e² dt, m², per axis.
    """
    x[:, :2] += delta
    if p is not None:
        p[:, 0, 0] += var
        p[:, 1, 1] += var


def range_update(
    x: np.ndarray, p: np.ndarray, anchor: np.ndarray, z: np.ndarray, seen: np.ndarray, var: float
) -> None:
    """Fuse one beacon's ranges in place (robots where `seen` is False are left as they are).

    Args:
        x: (N, 3) estimates, updated in place.
        p: (N, 3, 3) covariances, updated in place.
        anchor: (2,) the beacon, m.
        z: (N,) measured ranges, m.
        seen: (N,) bool, the robot measured this beacon.
        var: σ_r², m².
    """
    if not seen.any():
        return
    rel = x[:, :2] - anchor
    h = np.hypot(rel[:, 0], rel[:, 1])
    safe = np.maximum(h, 1e-9)
    jac = np.zeros((len(x), 3))
    jac[:, :2] = rel / safe[:, None]
    ph = np.matmul(p, jac[:, :, None])[:, :, 0]  # P Hᵀ, (N, 3)
    s = np.sum(jac * ph, axis=1) + var
    gain = np.where(seen[:, None], ph / s[:, None], 0.0)  # K, (N, 3)
    x += gain * (z - h)[:, None]
    a = np.eye(3)[None] - gain[:, :, None] * jac[:, None, :]  # I − K H
    p[:] = np.matmul(np.matmul(a, p), a.transpose(0, 2, 1))
    p += var * gain[:, :, None] * gain[:, None, :]


def nees(x: np.ndarray, p: np.ndarray, truth: np.ndarray) -> np.ndarray:
    """(N,) normalised estimation error squared eᵀ P⁻¹ e, e = x − truth (heading wrapped)."""
    e = x - truth
    e[:, 2] = np.remainder(e[:, 2] + np.pi, 2 * np.pi) - np.pi
    return np.einsum("ni,ni->n", e, np.linalg.solve(p, e[:, :, None])[:, :, 0])
