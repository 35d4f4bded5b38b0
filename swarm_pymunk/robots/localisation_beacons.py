"""Ranges to fixed beacons: who measures which beacon, and the line of sight past obstacles.

A robot measures a beacon when the beacon is within `max_range` of its centre (true
distance) and the straight line between them misses every obstacle's body (circles, thick
segments, boxes and polygons as `laws.obstacles.Surfaces` packs them; the arena's walls
surround both and block nothing). Pure numpy: vectorised over robots, a loop over beacons
and obstacles (few).
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.laws.obstacles import Surfaces, signed_distances


def _point_segment(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N,) distance of points p (N, 2) to segments a–b (each (N, 2) or (2,)), m."""
    e = b - a
    ee = np.sum(e * e, axis=-1)
    t = np.clip(np.sum((p - a) * e, axis=-1) / np.maximum(ee, 1e-300), 0.0, 1.0)
    foot = a + t[..., None] * e
    return np.hypot(*(p - foot).T)


def _cross(u: np.ndarray, w: np.ndarray) -> np.ndarray:
    return u[..., 0] * w[..., 1] - u[..., 1] * w[..., 0]


def segment_distance(p0: np.ndarray, p1: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """(N,) distance between the segments p0–p1 (each (N, 2)) and a–b ((2,)), m (0: they cross)."""
    r, s = p1 - p0, b - a
    denom = _cross(r, np.broadcast_to(s, r.shape))
    qp = a - p0
    with np.errstate(divide="ignore", invalid="ignore"):
        t = _cross(qp, np.broadcast_to(s, r.shape)) / denom
        u = _cross(qp, r) / denom
    crosses = (denom != 0) & (t >= 0) & (t <= 1) & (u >= 0) & (u <= 1)
    ends = np.minimum.reduce(
        [
            _point_segment(p0, a, b),
            _point_segment(p1, a, b),
            _point_segment(np.broadcast_to(a, p0.shape), p0, p1),
            _point_segment(np.broadcast_to(b, p0.shape), p0, p1),
        ]
    )
    return np.where(crosses, 0.0, ends)


def blocked(q: np.ndarray, anchor: np.ndarray, surfaces: Surfaces) -> np.ndarray:
    """(N,) bool: an obstacle's body lies across the line from each robot q (N, 2) to `anchor`."""
    out = np.zeros(len(q), dtype=bool)
    target = np.broadcast_to(anchor, q.shape)
    for cx, cy, radius in surfaces.circles:
        out |= _point_segment(np.broadcast_to([cx, cy], q.shape), q, target) < radius
    for ax, ay, bx, by, radius in surfaces.segments:
        out |= segment_distance(q, target, np.array([ax, ay]), np.array([bx, by])) <= radius
    for vertices in surfaces.polygons:
        for k in range(len(vertices)):
            a, b = vertices[k], vertices[(k + 1) % len(vertices)]
            out |= segment_distance(q, target, a, b) == 0.0
    return out


def visible(
    q: np.ndarray, alive: np.ndarray, anchors: np.ndarray, max_range: float, surfaces: Surfaces
) -> tuple[np.ndarray, np.ndarray]:
    """True ranges (N, A), m, and which robot measures which beacon (N, A) bool."""
    rel = q[:, None, :] - anchors[None]
    dist = np.hypot(rel[..., 0], rel[..., 1])
    seen = (dist <= max_range) & alive[:, None]
    if surfaces.count:
        for k, anchor in enumerate(anchors):
            seen[:, k] &= ~blocked(q, anchor, surfaces)
    return dist, seen


def inside_obstacle(point: np.ndarray, surfaces: Surfaces) -> int | None:
    """Index (`Surfaces` order, walls excluded) of an obstacle whose body holds `point`, or None."""
    d, _ = signed_distances(surfaces, np.asarray(point, dtype=float)[None])
    bodies = surfaces.count - len(surfaces.walls)
    hit = np.flatnonzero(d[0, :bodies] <= 0.0)
    return int(hit[0]) if len(hit) else None
