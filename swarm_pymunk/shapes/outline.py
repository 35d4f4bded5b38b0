"""Closed outlines (polygons with holes) and the TPS constraints made from them (paper §6).

An outline is a list of closed polylines, each (M, 2) float64, metres, without the
closing point repeated. Nesting decides inside and outside by the even–odd rule (a
contour inside an odd number of others is a hole), as fonts and masks have it.
Constraint points (Turk & O'Brien 2002; Carr et al. 2001): points sampled evenly on
every contour with value 0, and each offset by d along the inward normal (value −dist)
and the outward normal (value +dist), dist being the offset point's distance to the
outline (= d on straight and gently curved parts, less at corners). d is clipped per
point to half the radius of the largest disc that touches the outline there from that
side, so an offset never crosses to the other side of a thin stroke or a narrow gap;
offsets clipped below a tenth of d are dropped (at sharp corners the normal is
unreliable).

Pure numpy: no matplotlib, no pymunk.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_MIN_OFFSET_FRACTION = 0.1  # offsets clipped below this fraction of d are dropped


class ShapeInputError(ValueError):
    """Bad input for a fitted shape; `key` names the offending field (e.g. "font")."""

    def __init__(self, key: str, message: str):
        self.key, self.message = key, message
        super().__init__(f"{key}: {message}")


@dataclass(frozen=True, slots=True)
class Constraints:
    """TPS constraint points with their values.

    Attributes:
        boundary: (n, 2) points on ∂S (value 0), metres.
        inside: (a, 2) points with negative values, metres.
        inside_values: (a,) values, metres (negative).
        outside: (b, 2) points with positive values, metres.
        outside_values: (b,) values, metres (positive).
    """

    boundary: np.ndarray
    inside: np.ndarray
    inside_values: np.ndarray
    outside: np.ndarray
    outside_values: np.ndarray

    @property
    def points(self) -> np.ndarray:
        """All points, (m, 2): boundary, then inside, then outside."""
        return np.concatenate([self.boundary, self.inside, self.outside])

    @property
    def values(self) -> np.ndarray:
        """All values, (m,), in the order of `points`."""
        return np.concatenate(
            [np.zeros(len(self.boundary)), self.inside_values, self.outside_values]
        )

    def with_points(
        self,
        inside: np.ndarray,
        inside_values: np.ndarray,
        outside: np.ndarray,
        outside_values: np.ndarray,
    ) -> Constraints:
        """Add inside points (k, 2) with values (k,) < 0 and outside points with values > 0."""
        return Constraints(
            boundary=self.boundary,
            inside=np.concatenate([self.inside, np.reshape(inside, (-1, 2))]),
            inside_values=np.concatenate([self.inside_values, np.reshape(inside_values, -1)]),
            outside=np.concatenate([self.outside, np.reshape(outside, (-1, 2))]),
            outside_values=np.concatenate([self.outside_values, np.reshape(outside_values, -1)]),
        )


def polyline_length(curve: np.ndarray, closed: bool = True) -> float:
    """Length of a polyline (M, 2), metres; closed adds the last-to-first segment."""
    pts = np.vstack([curve, curve[:1]]) if closed else curve
    return float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))


def resample_closed(curve: np.ndarray, spacing: float, min_points: int = 8) -> np.ndarray:
    """Points evenly spaced in arclength along a closed polyline (M, 2), about `spacing` apart."""
    pts = np.vstack([curve, curve[:1]])
    seg = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    arc = np.concatenate([[0.0], np.cumsum(seg)])
    total = arc[-1]
    n = max(int(np.ceil(total / spacing)), min_points)
    t = np.arange(n) * (total / n)
    return np.column_stack([np.interp(t, arc, pts[:, 0]), np.interp(t, arc, pts[:, 1])])


def signed_area(curve: np.ndarray) -> float:
    """Signed area of a closed polyline (M, 2), m²: positive when counter-clockwise."""
    x, y = curve[:, 0], curve[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def points_in_polygon(points: np.ndarray, poly: np.ndarray) -> np.ndarray:
    """Even–odd test of points (N, 2) against a closed polygon (M, 2); (N,) bool."""
    x, y = points[:, 0][:, None], points[:, 1][:, None]
    x0, y0 = poly[:, 0][None, :], poly[:, 1][None, :]
    x1, y1 = np.roll(poly[:, 0], -1)[None, :], np.roll(poly[:, 1], -1)[None, :]
    crosses = (y0 > y) != (y1 > y)
    with np.errstate(divide="ignore", invalid="ignore"):
        xi = x0 + (y - y0) * (x1 - x0) / (y1 - y0)
    return (np.sum(crosses & (x < xi), axis=1) % 2).astype(bool)


def inside_outline(points: np.ndarray, contours: list[np.ndarray]) -> np.ndarray:
    """Even–odd inside test of points (N, 2) against all contours together; (N,) bool."""
    parity = np.zeros(len(points), dtype=bool)
    for c in contours:
        parity ^= points_in_polygon(points, c)
    return parity


def orient(contours: list[np.ndarray]) -> list[np.ndarray]:
    """Orient contours so the inside of the outline is on the left of every one.

    Outer contours (nested in an even number of others) become counter-clockwise,
    holes clockwise; then the left normal (−t_y, t_x) points inward everywhere.
    """
    if not contours:
        return []
    # Only contours whose bounding box holds a probe can contain it: testing those alone keeps
    # a long text (thousands of contours) linear instead of quadratic in its contours.
    lo = np.array([c.min(axis=0) for c in contours])
    hi = np.array([c.max(axis=0) for c in contours])
    probe = np.array([c[0] for c in contours])[:, None, :]  # (C, 1, 2)
    holds = np.all((probe >= lo[None]) & (probe <= hi[None]), axis=2)  # (C, C)
    np.fill_diagonal(holds, False)
    out = []
    for i, c in enumerate(contours):
        inside = (points_in_polygon(c[:1], contours[j])[0] for j in np.flatnonzero(holds[i]))
        depth = sum(bool(x) for x in inside)
        want_ccw = depth % 2 == 0
        out.append(c if (signed_area(c) > 0) == want_ccw else c[::-1].copy())
    return out


def inward_normals(curve: np.ndarray) -> np.ndarray:
    """Unit left normals (M, 2) of an oriented closed polyline (central differences)."""
    t = np.roll(curve, -1, axis=0) - np.roll(curve, 1, axis=0)
    t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-300)
    return np.column_stack([-t[:, 1], t[:, 0]])


def touching_disc_radius(points: np.ndarray, normals: np.ndarray, others: np.ndarray) -> np.ndarray:
    """Radius of the largest disc tangent at each point on the side of its normal.

    For point p with unit normal n the disc centred at p + r n passes through another
    sample o when r = ‖o − p‖² / (2 n·(o − p)); the smallest such r over the samples
    `others` with n·(o − p) > 0 bounds the disc (the "shrinking ball" of medial-axis
    estimation). Points (n, 2), normals (n, 2), others (k, 2); returns (n,), metres
    (inf when nothing bounds it, e.g. outward at a convex outline).
    """
    out = np.empty(len(points))
    block = max(1, (1 << 20) // max(len(others), 1))
    for i0 in range(0, len(points), block):
        p = points[i0 : i0 + block]
        n = normals[i0 : i0 + block]
        d = others[None, :, :] - p[:, None, :]
        along = np.einsum("ijk,ik->ij", d, n)
        d2 = np.einsum("ijk,ijk->ij", d, d)
        with np.errstate(divide="ignore", invalid="ignore"):
            r = np.where((along > 1e-12 * np.sqrt(d2)) & (d2 > 0), d2 / (2.0 * along), np.inf)
        out[i0 : i0 + block] = r.min(axis=1)
    return out


def outline_constraints(
    contours: list[np.ndarray], spacing: float | None, offset: float
) -> Constraints:
    """Boundary points every ~`spacing` and normal offsets ±d (d = `offset`, clipped).

    Args:
        contours: closed polylines (M_i, 2), metres, any orientation; nesting by even–odd.
        spacing: target distance between boundary points along each contour, metres;
            None keeps the contours' own vertices as the boundary points.
        offset: d, metres; 0 means no automatic off-boundary points.
    """
    oriented = orient([np.asarray(c, dtype=float) for c in contours])
    samples = oriented if spacing is None else [resample_closed(c, spacing) for c in oriented]
    boundary = np.concatenate(samples)
    empty = np.empty((0, 2))
    if offset <= 0:
        return Constraints(boundary, empty, np.empty(0), empty, np.empty(0))
    normals = np.concatenate([inward_normals(c) for c in samples])
    r_in = touching_disc_radius(boundary, normals, boundary)
    r_out = touching_disc_radius(boundary, -normals, boundary)
    d_in = np.minimum(offset, 0.5 * r_in)
    d_out = np.minimum(offset, 0.5 * r_out)
    keep_in = d_in >= _MIN_OFFSET_FRACTION * offset
    keep_out = d_out >= _MIN_OFFSET_FRACTION * offset
    inside = boundary[keep_in] + d_in[keep_in, None] * normals[keep_in]
    outside = boundary[keep_out] - d_out[keep_out, None] * normals[keep_out]
    # The value is the distance to the outline itself, not d: at a corner an offset along
    # the bisector is nearer to the sides than d, and −d there would bulge the zero set.
    return Constraints(
        boundary,
        inside,
        -distance_to_outline(inside, oriented),
        outside,
        distance_to_outline(outside, oriented),
    )


def outline_box(contours: list[np.ndarray]) -> tuple[float, float, float, float]:
    """Bounding box (x0, y0, x1, y1) of all contours, metres."""
    pts = np.concatenate(contours)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))


def fit_box(
    contours: list[np.ndarray], height: float, center: tuple[float, float]
) -> list[np.ndarray]:
    """Scale contours uniformly so their box is `height` tall, then centre the box on `center`."""
    x0, y0, x1, y1 = outline_box(contours)
    k = height / (y1 - y0)
    mid = np.array([(x0 + x1) / 2, (y0 + y1) / 2])
    c = np.asarray(center, dtype=float)
    return [(pts - mid) * k + c for pts in contours]


def distance_to_outline(points: np.ndarray, contours: list[np.ndarray]) -> np.ndarray:
    """Euclidean distance (N,) from points (N, 2) to the nearest edge of any closed contour."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    a = np.concatenate(contours)
    b = np.concatenate([np.roll(c, -1, axis=0) for c in contours])
    ab = b - a
    len2 = np.maximum(np.sum(ab * ab, axis=1), 1e-300)
    out = np.full(len(pts), np.inf)
    block = max(1, (1 << 20) // max(len(a), 1))
    for i0 in range(0, len(pts), block):
        p = pts[i0 : i0 + block, None, :]
        t = np.clip(np.sum((p - a) * ab, axis=2) / len2, 0.0, 1.0)
        d = p - (a + t[..., None] * ab)
        out[i0 : i0 + block] = np.sqrt(np.min(np.sum(d * d, axis=2), axis=1))
    return out
