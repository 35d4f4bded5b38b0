"""Compiled (numba) twins of `robots.diffdrive` and of the point robots' speed governor.

The numpy functions in `diffdrive` and `limits` are the reference and carry the derivation;
these compute the same values (tested to 1e-12) for the per-step plant, the wheel commands
and the top speed of point robots, one loop over robots instead of some forty (N,)
temporaries a call. Which of the two a run uses is chosen once, by `robots.twins`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swarm_pymunk.robots.diffdrive import DiffDriveParams, Wrench


def _vector(a: np.ndarray) -> np.ndarray:
    """`a` as a C-contiguous float64 array (itself when it already is one)."""
    return np.ascontiguousarray(a, dtype=np.float64)


def _per_robot(x: np.ndarray | float, n: int) -> np.ndarray:
    """A scalar or (N,) value as a contiguous (N,) float64 array (no copy when it is one)."""
    a = np.asarray(x, dtype=np.float64)
    if a.shape == (n,) and a.flags.c_contiguous:
        return a
    return np.ascontiguousarray(np.broadcast_to(a, (n,)))


@njit(cache=True)
def _govern(force, v, mass, dt, max_speed, cap, damping, out):
    vmax2 = max_speed * max_speed
    for i in range(force.shape[0]):
        m = mass[i]
        cx, cy = damping * v[i, 0], damping * v[i, 1]
        nx, ny = cx + force[i, 0] * dt / m, cy + force[i, 1] * dt / m
        speed2 = nx * nx + ny * ny
        if speed2 > vmax2:
            k = max_speed / math.sqrt(speed2)
            nx, ny = nx * k, ny * k
        fx, fy = (nx - cx) * m / dt, (ny - cy) * m / dt
        norm2 = fx * fx + fy * fy
        if cap[i] < math.inf and norm2 > cap[i] * cap[i]:
            k = cap[i] / math.sqrt(norm2)
            fx, fy = fx * k, fy * k
        out[i, 0], out[i, 1] = fx, fy


def speed_governor(
    force: np.ndarray,
    v: np.ndarray,
    mass: np.ndarray | float,
    dt: float,
    max_speed: float,
    max_force: np.ndarray | float | None = None,
    damping: float = 1.0,
) -> np.ndarray:
    """Compiled `limits.speed_governor` (same arguments; `max_force` may be (N,)): (N, 2), N."""
    n = len(force)
    cap = _per_robot(math.inf if max_force is None else max_force, n)
    out = np.empty((n, 2))
    _govern(_vector(force), _vector(v), _per_robot(mass, n), dt, max_speed, cap, damping, out)
    return out


@njit(cache=True, inline="always")
def _motor(cmd, speed, f_max, slope, relax):
    hi = min(max((f_max - slope * speed) / relax, -f_max), f_max)
    lo = min(max((-f_max - slope * speed) / relax, -f_max), f_max)
    return min(max(cmd, lo), hi)


@njit(cache=True)
def _wrench(cmd, theta, v, omega, mass, inertia, params, dt, gravity, damping, out):
    b, f_max, v_max, mu = params
    slope = f_max / v_max
    skid = np.zeros(theta.shape[0], dtype=np.bool_)
    for i in range(theta.shape[0]):
        c, s = math.cos(theta[i]), math.sin(theta[i])
        v_h = v[i, 0] * c + v[i, 1] * s
        v_n = -v[i, 0] * s + v[i, 1] * c
        relax = 1.0 + slope * dt / min(0.5 * mass[i], 2.0 * inertia[i] / (b * b))
        spin = 0.5 * b * omega[i]
        left = _motor(cmd[i, 0], v_h - spin, f_max, slope, relax)
        right = _motor(cmd[i, 1], v_h + spin, f_max, slope, relax)
        ahead = damping * v_h + dt * (left + right) / mass[i]
        lat = 0.5 * (mass[i] / dt) * (ahead * math.tan(omega[i] * dt) - damping * v_n)
        cap = 0.5 * mu * mass[i] * gravity
        norm_l = math.sqrt(left * left + lat * lat)
        norm_r = math.sqrt(right * right + lat * lat)
        k_l = cap / norm_l if norm_l > cap else 1.0
        k_r = cap / norm_r if norm_r > cap else 1.0
        skid[i] = norm_l > cap or norm_r > cap
        out[i, 0, 0], out[i, 0, 1] = left * k_l, lat * k_l
        out[i, 1, 0], out[i, 1, 1] = right * k_r, lat * k_r
        f_h = out[i, 0, 0] + out[i, 1, 0]
        f_n = out[i, 0, 1] + out[i, 1, 1]
        out[i, 2, 0] = f_h * c - f_n * s
        out[i, 2, 1] = f_h * s + f_n * c
        out[i, 3, 0] = 0.5 * b * (out[i, 1, 0] - out[i, 0, 0])
    return skid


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
    """Compiled `diffdrive.wheel_wrench` (same arguments, same `Wrench`)."""
    n = len(theta)
    out = np.zeros((n, 4, 2))  # rows: left wheel, right wheel, force, [torque, -]
    record = (
        params.wheel_base,
        params.max_wheel_force,
        params.max_wheel_speed,
        params.wheel_friction,
    )
    skid = _wrench(
        _vector(commands),
        _vector(theta),
        _vector(v),
        _vector(omega),
        _per_robot(mass, n),
        _per_robot(inertia, n),
        record,
        float(dt),
        float(gravity),
        float(damping),
        out,
    )
    return Wrench(out[:, 2], out[:, 3, 0], out[:, :2], skid)  # views of one buffer


@njit(cache=True)
def _commands(u, theta, v, omega, mass, inertia, b, L, period, damping, out):
    for i in range(theta.shape[0]):
        c, s = math.cos(theta[i]), math.sin(theta[i])
        v_h = v[i, 0] * c + v[i, 1] * s
        if period <= 0.0:  # the continuous law
            forward = mass[i] * (u[i, 0] * c + u[i, 1] * s + L * omega[i] * omega[i])
            torque = inertia[i] * (-u[i, 0] * s + u[i, 1] * c - v_h * omega[i]) / L
        else:  # the sampled law
            turn = omega[i] * period
            c1, s1 = math.cos(theta[i] + turn), math.sin(theta[i] + turn)
            tx = v[i, 0] - L * omega[i] * s + period * u[i, 0]
            ty = v[i, 1] + L * omega[i] * c + period * u[i, 1]
            s_next = tx * c1 + ty * s1
            omega_next = (-tx * s1 + ty * c1) / L
            forward = (mass[i] / period) * (s_next * math.cos(turn) - damping * v_h)
            torque = (inertia[i] / period) * (omega_next - damping * omega[i])
        out[i, 0] = 0.5 * forward - torque / b
        out[i, 1] = 0.5 * forward + torque / b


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
    """Compiled `diffdrive.wheel_commands` (same arguments): [F_L, F_R] (N, 2), N."""
    n = len(theta)
    out = np.empty((n, 2))
    _commands(
        _vector(u),
        _vector(theta),
        _vector(v),
        _vector(omega),
        _per_robot(mass, n),
        _per_robot(inertia, n),
        params.wheel_base,
        params.offset,
        0.0 if period is None else float(period),
        float(damping),
        out,
    )
    return out


@njit(cache=True)
def _points(q, v, theta, omega, L, p, pd):
    for i in range(theta.shape[0]):
        c, s = math.cos(theta[i]), math.sin(theta[i])
        p[i, 0], p[i, 1] = q[i, 0] + L * c, q[i, 1] + L * s
        pd[i, 0], pd[i, 1] = v[i, 0] - L * omega[i] * s, v[i, 1] + L * omega[i] * c


def control_points(
    q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray, offset: float
) -> tuple[np.ndarray, np.ndarray]:
    """Compiled `diffdrive.control_points` (`control_point` and `control_point_velocity`), one pass.

    Returns p = q + L h(θ) (N, 2), m, and ṗ = v + L ω n(θ) (N, 2), m/s.
    """
    p, pd = np.empty_like(q, dtype=np.float64), np.empty_like(v, dtype=np.float64)
    _points(_vector(q), _vector(v), _vector(theta), _vector(omega), float(offset), p, pd)
    return p, pd
