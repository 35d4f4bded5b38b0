"""Closed-form shapes: circle, ellipse, Piet Hein superellipse, polar star (paper §4.2.1).

All fields are negative inside, zero on the boundary, positive outside; positions are
(N, 2) float64 arrays in metres.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from swarm_pymunk.shapes.base import Bounds, Shape

_R_FLOOR = 1e-12  # below this distance from the centre a polar field's gradient is set to 0


@njit(cache=True)
def _star_field(q, cx, cy, r0, amp, lobes, cos_ph, sin_ph):
    """S and ∇s of the polar star, one pass per robot (compiled: the tick's hot path).

    cos(kθ + θ0) and sin(kθ + θ0) come from the k-th power of the unit vector, so there is no
    trigonometry per robot.
    """
    n = q.shape[0]
    s = np.empty(n)
    g = np.zeros((n, 2))
    for i in range(n):
        dx = q[i, 0] - cx
        dy = q[i, 1] - cy
        r = math.sqrt(dx * dx + dy * dy)
        if r <= _R_FLOOR:
            s[i] = -r0 * (1.0 + amp * cos_ph)
            continue
        zx = dx / r
        zy = dy / r
        wx = cos_ph
        wy = sin_ph
        for _ in range(lobes):
            wx, wy = wx * zx - wy * zy, wx * zy + wy * zx
        s[i] = r - r0 * (1.0 + amp * wx)
        d_r = -r0 * amp * lobes * wy  # dR/dθ
        # ∇r = d / r, ∇θ = (−dy, dx) / r²
        g[i, 0] = zx + d_r * dy / (r * r)
        g[i, 1] = zy - d_r * dx / (r * r)
    return s, g


def _to_local(q: np.ndarray, center: np.ndarray, angle: float) -> np.ndarray:
    """Coordinates of q (N, 2) in a frame at `center` rotated by `angle` (rad)."""
    d = np.asarray(q, dtype=float) - center
    c, s = math.cos(angle), math.sin(angle)
    return np.column_stack([c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]])


def _to_world(g_local: np.ndarray, angle: float) -> np.ndarray:
    """Rotate local vectors (N, 2) back to the world frame."""
    c, s = math.cos(angle), math.sin(angle)
    return np.column_stack(
        [c * g_local[:, 0] - s * g_local[:, 1], s * g_local[:, 0] + c * g_local[:, 1]]
    )


def _rotated_box(center: np.ndarray, hx: float, hy: float, angle: float) -> Bounds:
    c, s = abs(math.cos(angle)), abs(math.sin(angle))
    ex, ey = c * hx + s * hy, s * hx + c * hy
    return (center[0] - ex, center[1] - ey, center[0] + ex, center[1] + ey)


class Circle(Shape):
    """s = ‖q − c‖ − R: the signed distance to a circle (paper Prop. 5.4)."""

    def __init__(self, center: tuple[float, float], radius: float):
        self.center = np.asarray(center, dtype=float)
        self.radius = float(radius)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2)."""
        d = np.asarray(q, dtype=float) - self.center
        r = np.hypot(d[:, 0], d[:, 1])
        g = np.where(r[:, None] > _R_FLOOR, d / np.maximum(r, _R_FLOOR)[:, None], 0.0)
        return r - self.radius, g

    @property
    def bounds(self) -> Bounds:
        """The circle's bounding box."""
        c, r = self.center, self.radius
        return (c[0] - r, c[1] - r, c[0] + r, c[1] + r)

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The circle sampled at `resolution` points."""
        t = np.linspace(0.0, 2 * np.pi, resolution, endpoint=False)
        return [self.center + self.radius * np.column_stack([np.cos(t), np.sin(t)])]

    def boundary_curves(self) -> None:
        """None: the distance is exact without a sampling."""
        return None

    def distance(self, q: np.ndarray) -> np.ndarray:
        """| ‖q − c‖ − R |, exact (s is the signed distance), (N,), m."""
        d = np.asarray(q, dtype=float) - self.center
        return np.abs(np.hypot(d[:, 0], d[:, 1]) - self.radius)


class Ellipse(Shape):
    """s = √(ab) (ρ − 1), ρ = √((x'/a)² + (y'/b)²) in the frame rotated by `angle`.

    The factor √(ab) makes a = b = R the signed distance of a circle of radius R.
    """

    def __init__(self, center: tuple[float, float], a: float, b: float, angle: float = 0.0):
        self.center = np.asarray(center, dtype=float)
        self.a, self.b, self.angle = float(a), float(b), float(angle)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2)."""
        p = _to_local(q, self.center, self.angle)
        u, v = p[:, 0] / self.a, p[:, 1] / self.b
        rho = np.hypot(u, v)
        k = math.sqrt(self.a * self.b)
        inv = np.where(rho > _R_FLOOR, 1.0 / np.maximum(rho, _R_FLOOR), 0.0)
        g_local = np.column_stack([k * u * inv / self.a, k * v * inv / self.b])
        return k * (rho - 1.0), _to_world(g_local, self.angle)

    @property
    def bounds(self) -> Bounds:
        """The rotated ellipse's bounding box (conservative)."""
        return _rotated_box(self.center, self.a, self.b, self.angle)

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The ellipse sampled at `resolution` parameter values."""
        t = np.linspace(0.0, 2 * np.pi, resolution, endpoint=False)
        local = np.column_stack([self.a * np.cos(t), self.b * np.sin(t)])
        return [self.center + _to_world(local, self.angle)]


class Superellipse(Shape):
    """Piet Hein's superellipse, s = |x'/a|^p + |y'/b|^p − 1 (paper Fig. 1: a = b = 7, p = 2.5).

    |∇s| ≈ p / a on the boundary, not 1: use `normalize` to rescale.
    """

    def __init__(
        self, center: tuple[float, float], a: float, b: float, exponent: float, angle: float = 0.0
    ):
        if exponent < 2.0:
            raise ValueError(f"superellipse exponent must be >= 2 (smooth), got {exponent}")
        self.center = np.asarray(center, dtype=float)
        self.a, self.b, self.exponent, self.angle = (
            float(a),
            float(b),
            float(exponent),
            float(angle),
        )

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2)."""
        p = _to_local(q, self.center, self.angle)
        n = self.exponent
        u, v = p[:, 0] / self.a, p[:, 1] / self.b
        au, av = np.abs(u), np.abs(v)
        s = au**n + av**n - 1.0
        gx = n * au ** (n - 1.0) * np.sign(u) / self.a
        gy = n * av ** (n - 1.0) * np.sign(v) / self.b
        return s, _to_world(np.column_stack([gx, gy]), self.angle)

    @property
    def bounds(self) -> Bounds:
        """The rotated superellipse's bounding box (conservative)."""
        return _rotated_box(self.center, self.a, self.b, self.angle)

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The curve x = a sgn(cos t)|cos t|^(2/p), y = b sgn(sin t)|sin t|^(2/p)."""
        t = np.linspace(0.0, 2 * np.pi, resolution, endpoint=False)
        e = 2.0 / self.exponent
        c, s = np.cos(t), np.sin(t)
        local = np.column_stack(
            [self.a * np.sign(c) * np.abs(c) ** e, self.b * np.sign(s) * np.abs(s) ** e]
        )
        return [self.center + _to_world(local, self.angle)]


class Star(Shape):
    """Polar star s = ‖q − c‖ − R(θ), R(θ) = R0 (1 + A cos(kθ + θ0)) (paper §4.2.1)."""

    def __init__(
        self,
        center: tuple[float, float],
        radius: float,
        amplitude: float,
        lobes: int,
        phase: float = 0.0,
    ):
        if not 0.0 <= amplitude < 1.0:
            raise ValueError(f"star amplitude must be in [0, 1), got {amplitude}")
        self.center = np.asarray(center, dtype=float)
        self.radius, self.amplitude = float(radius), float(amplitude)
        self.lobes, self.phase = int(lobes), float(phase)

    def polar_radius(self, theta: np.ndarray) -> np.ndarray:
        """R(θ), metres, for angles θ (rad)."""
        return self.radius * (1.0 + self.amplitude * np.cos(self.lobes * theta + self.phase))

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2); ∇s is 0 at the centre, where s is not differentiable."""
        q = np.ascontiguousarray(q, dtype=float)
        return _star_field(
            q,
            self.center[0],
            self.center[1],
            self.radius,
            self.amplitude,
            self.lobes,
            math.cos(self.phase),
            math.sin(self.phase),
        )

    @property
    def bounds(self) -> Bounds:
        """The star's bounding box (conservative: the outer radius R0 (1 + A))."""
        c, r = self.center, self.radius * (1.0 + self.amplitude)
        return (c[0] - r, c[1] - r, c[0] + r, c[1] + r)

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The star sampled at `resolution` polar angles."""
        t = np.linspace(0.0, 2 * np.pi, resolution, endpoint=False)
        r = self.polar_radius(t)
        return [self.center + np.column_stack([r * np.cos(t), r * np.sin(t)])]
