"""Shapes that move: s(q, t) = s₀(T(t)⁻¹ q) for a similarity T(t), and blends between targets.

    MovingShape(inner, path).at(t) -> Posed     the shape where it is at time t
    Blend(a, b, beta)                           (1 − β) s_a + β s_b, a morph between targets

A `Posed` shape transforms the robots' positions into the shape as written, evaluates the
inner field there (every kind, through its own compiled kernels) and turns the gradient back:
∇_q s = R(θ) ∇_p s₀ / σ. Its exact distance to ∂S is σ times the inner one at T⁻¹ q (a
similarity scales every distance by σ). A static shape's `at(t)` is the shape itself.
"""

from __future__ import annotations

import math

import numpy as np

from swarm_pymunk.shapes.base import Bounds, Shape
from swarm_pymunk.shapes.distance import BoundaryCurves
from swarm_pymunk.shapes.motion import (
    Frame,
    gradient_to_world,
    to_shape,
    to_world,
    tracking_lag,
)
from swarm_pymunk.shapes.paths import Path


class Posed(Shape):
    """A shape carried to one pose by a similarity (`motion.Frame`).

    Args:
        inner: the shape as written (its own frame).
        frame: the pose and its rates now.
    """

    def __init__(self, inner: Shape, frame: Frame):
        self.inner = inner
        self.motion_frame = frame

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """s(q) = s₀(T⁻¹ q) (N,) and ∇s = R ∇s₀ / σ (N, 2) for q (N, 2), m."""
        s, g = self.inner.evaluate(to_shape(self.motion_frame, q))
        return s, gradient_to_world(self.motion_frame, g)

    @property
    def bounds(self) -> Bounds:
        """The box around the inner box's four corners carried by T, m."""
        x0, y0, x1, y1 = self.inner.bounds
        corners = to_world(self.motion_frame, np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]))
        lo, hi = corners.min(axis=0), corners.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The inner boundary's polylines carried by T, each (M, 2), m."""
        return [to_world(self.motion_frame, line) for line in self.inner.boundary(resolution)]

    @property
    def constraint_points(self) -> np.ndarray | None:
        """The inner constraint points carried by T, (m, 2), or None."""
        pts = self.inner.constraint_points
        return None if pts is None else to_world(self.motion_frame, pts)

    def boundary_curves(self) -> BoundaryCurves | None:
        """The inner sampled ∂S carried by T (built on first use, for coverage)."""
        curves = self.__dict__.get("_boundary_curves")
        if curves is None:
            inner = self.inner.boundary_curves()
            if inner is None:
                return None
            frame = self.motion_frame
            carried = inner.carried(lambda p: to_world(frame, p), frame.scale)
            curves = self.__dict__["_boundary_curves"] = carried
        return curves

    def distance(self, q: np.ndarray) -> np.ndarray:
        """σ · (the inner distance at T⁻¹ q) (N,), m: a similarity scales distances by σ."""
        return self.motion_frame.scale * self.inner.distance(to_shape(self.motion_frame, q))


class MovingShape(Shape):
    """A shape carried by a path: at time t it is `Posed(inner, path.frame(t))`.

    Used as a plain Shape (a capacity check, `range: auto`), it is the shape at t = 0.

    Args:
        inner: the shape as written.
        path: its motion (`shapes.paths`).
    """

    def __init__(self, inner: Shape, path: Path):
        self.inner = inner
        self.path = path
        self._start = Posed(inner, path.frame(0.0))

    def at(self, t: float) -> Shape:
        """The shape where it is at motion time t, s."""
        return Posed(self.inner, self.path.frame(t))

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The field s (N,) and ∇s (N, 2) of the shape at t = 0."""
        return self._start.evaluate(q)

    @property
    def bounds(self) -> Bounds:
        """The box of the shape at t = 0, m."""
        return self._start.bounds

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """∂S at t = 0."""
        return self._start.boundary(resolution)

    @property
    def constraint_points(self) -> np.ndarray | None:
        """The constraint points at t = 0."""
        return self._start.constraint_points

    def boundary_curves(self) -> BoundaryCurves | None:
        """The inner sampled ∂S (sampled once; each pose carries it)."""
        return self.inner.boundary_curves()

    def distance(self, q: np.ndarray) -> np.ndarray:
        """Distance to ∂S at t = 0, (N,), m."""
        return self._start.distance(q)


class Blend(Shape):
    """(1 − β) s_a + β s_b: a continuous morph from target a to target b, 0 ≤ β ≤ 1.

    The field and its gradient are continuous in q and in β; at β = 0 and 1 it is exactly
    a and b. Between, its zero set is wherever the weighted fields cancel (it need not be
    either boundary, and can have parts of its own where the two fields have opposite signs
    far from both). Its distance to ∂S is measured on its own contour.

    Args:
        a, b: the previous and the next target, each at this time.
        beta: the weight of b.
    """

    def __init__(self, a: Shape, b: Shape, beta: float):
        self.a, self.b, self.beta = a, b, float(beta)

    @property
    def pose_frame(self) -> Frame | None:
        """The next target's pose (the one recorded during the blend)."""
        return self.b.motion_frame

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """S (N,) and ∇s (N, 2) of the blend at q (N, 2)."""
        sa, ga = self.a.evaluate(q)
        sb, gb = self.b.evaluate(q)
        w = self.beta
        return (1.0 - w) * sa + w * sb, (1.0 - w) * ga + w * gb

    @property
    def bounds(self) -> Bounds:
        """The box around both targets' boxes, m."""
        a, b = self.a.bounds, self.b.bounds
        return (min(a[0], b[0]), min(a[1], b[1]), max(a[2], b[2]), max(a[3], b[3]))


def at_pose(shape: Shape, pose: tuple[float, float, float, float]) -> Shape:
    """A moving target placed at a recorded pose (a_x, a_y, θ, σ); a static one as it is."""
    if not isinstance(shape, MovingShape):
        return shape
    x, y, angle, scale = pose
    zero = np.zeros(2)
    frame = Frame(shape.path.pivot, np.array([x, y], dtype=float), angle, scale, zero, zero)
    return Posed(shape.inner, frame)


def scale_extremes(shape: Shape, duration: float) -> list[tuple[str, Shape]]:
    """The target at its smallest and its largest scale over `duration` s, each with a label.

    A static or rigidly moving target is itself once, labelled ''; capacity and curvature
    scale with σ (lengths by σ, N_max by about σ), so a growing or shrinking target is
    judged at both ends.
    """
    if not isinstance(shape, MovingShape):
        return [("", shape)]
    frames = [shape.path.frame(float(t)) for t in shape.path.knots(duration)]
    scales = [f.scale for f in frames]
    lo, hi = int(np.argmin(scales)), int(np.argmax(scales))
    if math.isclose(scales[lo], scales[hi], rel_tol=1e-9):
        return [("", shape)]
    times = shape.path.knots(duration)
    return [
        (
            f" (smallest, σ = {scales[lo]:.3g} at t = {times[lo]:.3g} s)",
            Posed(shape.inner, frames[lo]),
        ),
        (
            f" (largest, σ = {scales[hi]:.3g} at t = {times[hi]:.3g} s)",
            Posed(shape.inner, frames[hi]),
        ),
    ]


def lag_of(shape: Shape, q: np.ndarray, distance: np.ndarray) -> float:
    """`tracking_lag` of positions q (M, 2) whose distance to ∂S is `distance` (M,), m.

    0 for a shape that does not move (no field evaluated).
    """
    frame = shape.motion_frame
    if frame is None or not frame.moving:
        return 0.0
    s, grad_s = shape.evaluate(q)
    return tracking_lag(frame, q, s, grad_s, distance)


def smoothstep(x: float) -> float:
    """3x² − 2x³ on [0, 1] (0 below, 1 above): a blend weight with zero rate at both ends."""
    x = min(max(float(x), 0.0), 1.0)
    return x * x * (3.0 - 2.0 * x)
