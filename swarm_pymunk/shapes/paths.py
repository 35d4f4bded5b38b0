"""Paths of a motion: the pose and its rates at time t (`motion.Frame`), from a `motion:` block.

    LinearPath      a = v t, θ = ω t, σ = exp(r t)
    WaypointPath    timed poses, linear or cubic in (a, θ, ln σ), held or repeated at the end

t is the motion's own time, s (0 when the shape becomes the target).
"""

from __future__ import annotations

import math
from typing import Protocol

import numpy as np
from scipy.interpolate import CubicSpline

from swarm_pymunk.schema.motion import LinearMotion, WaypointMotion
from swarm_pymunk.shapes.motion import Frame


class Path(Protocol):
    """A pose that depends on time."""

    pivot: np.ndarray

    def frame(self, t: float) -> Frame:
        """The pose and its rates at time t, s."""

    def knots(self, duration: float) -> np.ndarray:
        """Times in [0, duration] at which the pose should be sampled to see its extremes, s."""


class LinearPath:
    """Constant rates: offset v t, angle ω t, scale exp(r t) about `pivot`.

    Args:
        pivot: (2,) c, m.
        velocity: (2,) v, m/s.
        omega: ω, rad/s.
        rate: r, 1/s.
    """

    def __init__(self, pivot: np.ndarray, velocity: np.ndarray, omega: float, rate: float):
        self.pivot = np.asarray(pivot, dtype=float)
        self.velocity = np.asarray(velocity, dtype=float)
        self.omega = float(omega)
        self.rate = float(rate)
        self._zero = np.zeros(2)

    def frame(self, t: float) -> Frame:
        """The pose at t and its constant rates."""
        return Frame(
            self.pivot,
            self.velocity * t,
            self.omega * t,
            math.exp(self.rate * t),
            self.velocity,
            self._zero,
            self.omega,
            0.0,
            self.rate,
            0.0,
        )

    def knots(self, duration: float) -> np.ndarray:
        """The two ends and 64 times between (the scale and offset are monotone)."""
        return np.linspace(0.0, duration, 66)


class WaypointPath:
    """Poses at times T_k, interpolated in (a_x, a_y, θ, ln σ).

    Before the first waypoint the first pose is held, after the last the last one (at rest),
    unless `repeat`: then time wraps around the list's span. `cubic` is a C² spline, clamped
    (at rest) at both ends, periodic when repeating through equal first and last poses.

    Args:
        times: (K,) strictly increasing, s.
        poses: (K, 4) rows (a_x, a_y, θ, ln σ).
        pivot: (2,) c, m.
        cubic: a cubic spline, else piecewise linear.
        repeat: wrap around after the last waypoint.
    """

    def __init__(
        self, times: np.ndarray, poses: np.ndarray, pivot: np.ndarray, cubic: bool, repeat: bool
    ):
        self.times = np.asarray(times, dtype=float)
        self.poses = np.asarray(poses, dtype=float)
        self.pivot = np.asarray(pivot, dtype=float)
        self.repeat = bool(repeat)
        self._spline: CubicSpline | None = None
        if cubic:
            closed = self.repeat and np.array_equal(self.poses[0], self.poses[-1])
            self._spline = CubicSpline(
                self.times, self.poses, axis=0, bc_type="periodic" if closed else "clamped"
            )

    def _local(self, t: float) -> tuple[float, bool]:
        """The path's time for run time t and whether the pose is held there (at rest)."""
        t0, t1 = self.times[0], self.times[-1]
        if self.repeat and t > t1:
            return t0 + (t - t0) % (t1 - t0), False
        if t <= t0:
            return t0, True
        if t >= t1:
            return t1, True
        return t, False

    def frame(self, t: float) -> Frame:
        """The interpolated pose at t and its first two derivatives."""
        tau, held = self._local(float(t))
        if self._spline is not None:
            x = self._spline(tau)
            dx = np.zeros(4) if held else self._spline(tau, 1)
            ddx = np.zeros(4) if held else self._spline(tau, 2)
        else:
            last = len(self.times) - 2
            k = int(np.clip(np.searchsorted(self.times, tau, side="right") - 1, 0, last))
            span = self.times[k + 1] - self.times[k]
            slope = (self.poses[k + 1] - self.poses[k]) / span
            x = self.poses[k] + (tau - self.times[k]) * slope
            dx = np.zeros(4) if held else slope
            ddx = np.zeros(4)
        return Frame(
            self.pivot,
            x[:2].copy(),
            float(x[2]),
            math.exp(float(x[3])),
            np.asarray(dx[:2], dtype=float).copy(),
            np.asarray(ddx[:2], dtype=float).copy(),
            float(dx[2]),
            float(ddx[2]),
            float(dx[3]),
            float(ddx[3]),
        )

    def knots(self, duration: float) -> np.ndarray:
        """The waypoint times within the run (repeated if so) and 32 times per segment."""
        t0, t1 = self.times[0], self.times[-1]
        end = min(duration, t1) if not self.repeat else duration
        n = max(int(32 * len(self.times) * max(end, 1e-9) / max(t1 - t0, 1e-9)), 64)
        return np.unique(np.concatenate([[0.0, end], np.linspace(0.0, end, min(n, 20_000))]))


def make_path(spec: LinearMotion | WaypointMotion, centre: np.ndarray) -> Path:
    """The path of a `linear` or `waypoints` block; `centre` is the default pivot (2,), m."""
    pivot = np.asarray(spec.pivot if spec.pivot is not None else centre, dtype=float)
    if isinstance(spec, LinearMotion):
        velocity = np.asarray(spec.resolved_velocity, dtype=float)
        return LinearPath(pivot, velocity, spec.angular_velocity, spec.scale_rate)
    times = np.array([p.t for p in spec.points])
    poses = np.array([[*p.offset, p.angle, math.log(p.scale)] for p in spec.points])
    return WaypointPath(times, poses, pivot, spec.interpolation == "cubic", spec.repeat)
