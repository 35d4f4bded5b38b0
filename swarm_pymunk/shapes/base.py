"""The shape-function interface: a boundary as the zero set of s, with f = s².

Convention: s < 0 inside the shape, s > 0 outside, s = 0 on the boundary ∂S.
Positions are (N, 2) float64 arrays in metres, y up. Robots descend f = s²,
whose gradient is ∇f = 2 s ∇s (paper §4.2.1).
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import TYPE_CHECKING, NamedTuple

import numpy as np

if TYPE_CHECKING:
    from swarm_pymunk.shapes.distance import BoundaryCurves
    from swarm_pymunk.shapes.motion import Frame

Bounds = tuple[float, float, float, float]
"""An axis-aligned box (x0, y0, x1, y1), metres."""


class Shape(ABC):
    """A target boundary given implicitly by a scalar field s(q).

    `motion_frame` is the pose and rates of the shape's motion now (`motion.Frame`), None
    for a shape that does not move; `at(t)` is the shape at motion time t (itself when static).
    """

    motion_frame = None

    def at(self, t: float) -> Shape:
        """The shape at motion time t, s (a static shape is the same at every time)."""
        return self

    @property
    def pose_frame(self) -> Frame | None:
        """The pose recorded for this target (its `motion_frame`; a blend: the next's)."""
        return self.motion_frame

    @abstractmethod
    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s(q) as (N,) and ∇s(q) as (N, 2) for positions q of shape (N, 2)."""

    @property
    @abstractmethod
    def bounds(self) -> Bounds:
        """A box (x0, y0, x1, y1) that contains the whole boundary ∂S, metres."""

    def value(self, q: np.ndarray) -> np.ndarray:
        """Return s(q), shape (N,)."""
        return self.evaluate(q)[0]

    def gradient(self, q: np.ndarray) -> np.ndarray:
        """Return ∇s(q), shape (N, 2)."""
        return self.evaluate(q)[1]

    def f_and_grad(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return the shape function f = s² (N,) and ∇f = 2 s ∇s (N, 2)."""
        s, g = self.evaluate(q)
        return s * s, 2.0 * s[:, None] * g

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """Sample the zero set as closed polylines, each (M, 2), metres.

        The default contours s on a grid of `resolution` cells over the padded bounds;
        analytic shapes override it with their exact parametrisation.
        """
        return contour_zero_set(self, resolution)

    @property
    def constraint_points(self) -> np.ndarray | None:
        """Points the field was fitted to, (m, 2), or None for analytic shapes."""
        return None

    def boundary_curves(self) -> BoundaryCurves | None:
        """∂S densely sampled for `distance` (built on first use, then kept by the shape)."""
        curves = self.__dict__.get("_boundary_curves")
        if curves is None:
            from swarm_pymunk.shapes.distance import BoundaryCurves

            curves = self.__dict__["_boundary_curves"] = BoundaryCurves.of(self)
        return curves

    def distance(self, q: np.ndarray) -> np.ndarray:
        """Euclidean distance from q (N, 2) to ∂S, (N,), m (`shapes.distance` bounds it)."""
        return self.boundary_curves().distance(q)


class BuiltShape(NamedTuple):
    """A shape as built from its spec, with the warnings its build found (paper §7)."""

    shape: Shape
    warnings: tuple[str, ...] = ()


def contour_zero_set(shape: Shape, resolution: int = 400, pad: float = 0.1) -> list[np.ndarray]:
    """Contour s = 0 on a regular grid over `shape.bounds` padded by `pad` of its size.

    Returns the closed (and, at the grid edge, open) polylines of the zero set, each (M, 2).
    """
    import contourpy

    x0, y0, x1, y1 = shape.bounds
    w, h = x1 - x0, y1 - y0
    margin = pad * max(w, h, 1e-9)
    n = max(int(resolution), 8)
    xs = np.linspace(x0 - margin, x1 + margin, n)
    ys = np.linspace(y0 - margin, y1 + margin, max(int(n * (h + 2 * margin) / (w + 2 * margin)), 8))
    gx, gy = np.meshgrid(xs, ys)
    s = shape.value(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
    gen = contourpy.contour_generator(gx, gy, s, line_type=contourpy.LineType.Separate)
    return [np.asarray(line, dtype=float) for line in gen.lines(0.0) if len(line) >= 3]


class Scaled(Shape):
    """A shape whose field is multiplied by a positive constant (same zero set).

    Used for normalisation: scale = 1 / mean |∇s| on the boundary makes |∇s| ≈ 1 there,
    so gains mean the same on every shape.
    """

    def __init__(self, inner: Shape, scale: float):
        if not np.isfinite(scale) or scale <= 0:
            raise ValueError(f"shape scale must be a positive finite number, got {scale}")
        self.inner = inner
        self.scale = float(scale)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return the scaled s (N,) and ∇s (N, 2)."""
        s, g = self.inner.evaluate(q)
        return self.scale * s, self.scale * g

    @property
    def bounds(self) -> Bounds:
        """The inner shape's bounds."""
        return self.inner.bounds

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The inner shape's boundary (scaling keeps the zero set)."""
        return self.inner.boundary(resolution)

    @property
    def constraint_points(self) -> np.ndarray | None:
        """The inner shape's constraint points."""
        return self.inner.constraint_points

    def boundary_curves(self) -> BoundaryCurves | None:
        """The inner shape's (scaling keeps the zero set)."""
        return self.inner.boundary_curves()

    def distance(self, q: np.ndarray) -> np.ndarray:
        """The inner shape's distance to ∂S (the same zero set), (N,), m."""
        return self.inner.distance(q)


def normalized(shape: Shape, samples: int = 2000) -> Scaled:
    """Rescale `shape` so that the mean of |∇s| over its sampled boundary is 1."""
    pts = np.concatenate(shape.boundary(max(samples // 4, 100)))
    grad_norm = np.linalg.norm(shape.gradient(pts), axis=1)
    return Scaled(shape, 1.0 / float(np.mean(grad_norm)))


def first_order_distance(s: np.ndarray, grad_s: np.ndarray, floor: float = 1e-12) -> np.ndarray:
    """|s| / ‖∇s‖ (N,), m, from s (N,) and ∇s (N, 2): the distance to ∂S to first order.

    Exact for a signed-distance field (a circle's); elsewhere it can be far off where ∇s is
    small (it is what a robot can estimate from its own s and ∇s).
    """
    return np.abs(s) / np.maximum(np.hypot(grad_s[:, 0], grad_s[:, 1]), floor)


def boundary_distance(shape: Shape, q: np.ndarray) -> np.ndarray:
    """Euclidean distance from positions q (N, 2) to the boundary ∂S, (N,), metres.

    Exact where s is a signed distance (a circle); elsewhere the distance to ∂S sampled
    densely once per shape, with the error bound of `shapes.distance` (below 1e-5 m on the
    shipped analytic shapes).
    """
    return shape.distance(q)
