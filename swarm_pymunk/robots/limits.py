"""Actuator and sensing imperfections of issue 13, as pure numpy, seeded and local.

Every draw comes from the counter-based hash of `swarm_pymunk.laws.sensing` keyed by (seed, tick,
robot, component, stream), so robot i's noise never depends on other robots, on N or on the
order of evaluation — the locality test of the sensing layer holds for these too.

* `gain_factors`: `control.gain_error` e — robot i applies (1 + e_i) F, e_i uniform in
  [−e, e], drawn once (tick 0).
* `actuator_noise`: `control.actuator_noise_std` σ, N — zero-mean Gaussian noise on each force
  component (point: x, y; diffdrive: each wheel), a fresh draw per control tick.
* `self_estimate`: `sensing.self_noise_std` σ, m — each robot's estimate of its own position
  (what the shape term uses), a fresh Gaussian error per axis and control tick.
* `DelayLine`: `sensing.delay` k — what robots act on at tick t was sensed at tick t − k (the
  first sensed value until k ticks have passed).
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.laws.splitmix import pair_uniforms

# hash streams; sensing uses 1 (dropout), 2 and 3 (noise)
_GAIN, _ACT_R, _ACT_A, _SELF_R, _SELF_A = 11, 12, 13, 14, 15


def gaussian(seed: int, tick: int, n: int, columns: int, streams: tuple[int, int]):
    """Standard normal draws (n, columns), one per (robot, component), by Box–Muller."""
    robot = np.repeat(np.arange(n, dtype=np.int64), columns)
    comp = np.tile(np.arange(columns, dtype=np.int64), n)
    u1 = pair_uniforms(seed, tick, robot, comp, streams[0])
    u2 = pair_uniforms(seed, tick, robot, comp, streams[1])
    return (np.sqrt(-2.0 * np.log(u1)) * np.cos(2.0 * np.pi * u2)).reshape(n, columns)


def gain_factors(seed: int, n: int, gain_error: float) -> np.ndarray:
    """(N,) actuator gains 1 + e_i, e_i uniform in [−gain_error, gain_error]."""
    if gain_error == 0:
        return np.ones(n)
    robot = np.arange(n, dtype=np.int64)
    u = pair_uniforms(seed, 0, robot, np.zeros(n, dtype=np.int64), _GAIN)
    return 1.0 + gain_error * (2.0 * u - 1.0)


def actuator_noise(seed: int, tick: int, n: int, std: float, columns: int = 2) -> np.ndarray:
    """(N, columns) force noise, N: zero-mean Gaussian with std `std` per component."""
    if std == 0:
        return np.zeros((n, columns))
    return std * gaussian(seed, tick, n, columns, (_ACT_R, _ACT_A))


def self_estimate(q: np.ndarray, seed: int, tick: int, std: float) -> np.ndarray:
    """(N, 2) each robot's estimate of its own position q (N, 2), m."""
    if std == 0:
        return q
    return q + std * gaussian(seed, tick, len(q), 2, (_SELF_R, _SELF_A))


class DelayLine:
    """A k-tick delay of per-tick arrays (a ring buffer, preallocated on the first push).

    Args:
        delay: k ≥ 0 control ticks; 0 passes values through.
    """

    def __init__(self, delay: int):
        if delay < 0:
            raise ValueError(f"delay: expected a non-negative integer, got {delay}")
        self.delay = int(delay)
        self._ring: np.ndarray | None = None
        self._count = 0

    def push(self, value: np.ndarray) -> np.ndarray:
        """Store this tick's value; return the one of `delay` ticks ago (a copy if delayed)."""
        if self.delay == 0:
            return value
        if self._ring is None:
            self._ring = np.repeat(value[None], self.delay + 1, axis=0)
        slot = self._count % (self.delay + 1)
        self._ring[slot] = value
        self._count += 1
        oldest = max(0, self._count - 1 - self.delay) % (self.delay + 1)
        return self._ring[oldest].copy()


def speed_governor(
    force: np.ndarray,
    v: np.ndarray,
    mass: np.ndarray | float,
    dt: float,
    max_speed: float,
    max_force: np.ndarray | float | None = None,
    damping: float = 1.0,
) -> np.ndarray:
    """A point robot's drive limit: never push faster than `max_speed`, brake with ≤ max_force.

    The force is cut so that the speed after the step, ‖d v + F dt / m‖, is at most max_speed
    (backward Euler, as the diffdrive motor curve: no overshoot whatever dt), then clipped to
    ‖F‖ ≤ max_force; a robot pushed faster than max_speed by a contact is braked at most that
    hard.

    Args:
        force: (N, 2) commanded forces, N.
        v: (N, 2) velocities before the step, m/s.
        mass: kg, scalar or (N,) (the true mass: the drive's own speed loop).
        dt: physics step, s.
        max_speed: m/s.
        max_force: N, scalar or (N,), or None for unlimited.
        damping: the floor-drag factor of the step, exp(−γ dt).

    Returns:
        (N, 2) the force applied, N.
    """
    m = np.asarray(mass, dtype=float).reshape(-1, 1) if np.ndim(mass) else float(mass)
    coast = damping * v
    v_next = coast + force * dt / m
    speed = np.hypot(v_next[:, 0], v_next[:, 1])
    scale = np.where(speed > max_speed, max_speed / np.maximum(speed, 1e-300), 1.0)
    out = (v_next * scale[:, None] - coast) * m / dt
    if max_force is not None:
        norm = np.hypot(out[:, 0], out[:, 1])
        out = out * np.where(norm > max_force, max_force / np.maximum(norm, 1e-300), 1.0)[:, None]
    return out
