"""Compiled (numba) twins of `swarm_pymunk.laws.obstacles`: one pass over robots, surfaces inside.

The numpy functions in `obstacles` are the reference; these give the same values up to
rounding (tested to 1e-12) at a fraction of the cost: at 10,000 robots and nine surfaces the
numpy push takes about 11 ms, this one well under a millisecond (benchmarks/bench_obstacles.py).
Each robot adds its surfaces in the order of `Surfaces`, so locality holds bit for bit.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numba import njit

from swarm_pymunk.laws.obstacles import ObstacleLaw, ObstacleTerm, Surfaces
from swarm_pymunk.laws.power import inverse_power, scalar_law

edge_slope, edge_value, push, potential = scalar_law(inverse_power)


class PackedSurfaces(NamedTuple):
    """`Surfaces` as flat arrays for the kernels, in `Surfaces` order (m).

    circles (C, 3), segments (S, 5), walls (W, 3) as in `Surfaces`; the polygons' vertices
    (V, 2) one after another, polygon p's from starts[p] to starts[p + 1] (P + 1,); and a
    bounding circle [cx, cy, R] (C + S + P, 3) per non-wall surface, to skip far ones.
    """

    circles: np.ndarray
    segments: np.ndarray
    vertices: np.ndarray
    starts: np.ndarray
    walls: np.ndarray
    bounds: np.ndarray


def pack(surfaces: Surfaces) -> PackedSurfaces:
    """The flat arrays of `surfaces` (built once per run)."""
    polys = surfaces.polygons
    xy = np.concatenate(polys) if polys else np.zeros((0, 2))
    start = np.zeros(len(polys) + 1, dtype=np.int64)
    start[1:] = np.cumsum([len(p) for p in polys])
    bounds = [surfaces.circles]
    seg = surfaces.segments
    mid = 0.5 * (seg[:, 0:2] + seg[:, 2:4])
    half = 0.5 * np.hypot(seg[:, 2] - seg[:, 0], seg[:, 3] - seg[:, 1]) + seg[:, 4]
    bounds.append(np.column_stack([mid, half]))
    for p in polys:
        c = p.mean(axis=0)
        bounds.append(np.array([[*c, np.hypot(*(p - c).T).max()]]))
    bounds_arr = np.ascontiguousarray(np.concatenate(bounds).reshape(-1, 3))
    return PackedSurfaces(
        circles=surfaces.circles,
        segments=seg,
        vertices=np.ascontiguousarray(xy),
        starts=start,
        walls=surfaces.walls,
        bounds=bounds_arr,
    )


@njit(cache=True, inline="always")
def _far(x, y, bounds, k, horizon):
    """Whether surface k's bounding circle lies `horizon` or more from (x, y)."""
    dx, dy = x - bounds[k, 0], y - bounds[k, 1]
    r = bounds[k, 2] + horizon
    return dx * dx + dy * dy >= r * r


@njit(cache=True)
def _radial(x, y, cx, cy, fx, fy):
    dx, dy = x - cx, y - cy
    r = math.sqrt(dx * dx + dy * dy)
    if r > 0.0:
        return r, dx / r, dy / r
    return 0.0, fx, fy


@njit(cache=True)
def _polygon(x, y, xy, lo, hi):
    best, bx, by = math.inf, 1.0, 0.0  # nearest edge point, outside
    top, tx, ty = -math.inf, 1.0, 0.0  # largest edge height, inside
    for v in range(lo, hi):
        w = v + 1 if v + 1 < hi else lo
        ax, ay = xy[v, 0], xy[v, 1]
        ex, ey = xy[w, 0] - ax, xy[w, 1] - ay
        length = math.sqrt(ex * ex + ey * ey)
        ox, oy = ey / length, -ex / length
        rx, ry = x - ax, y - ay
        height = rx * ox + ry * oy
        if height > top:
            top, tx, ty = height, ox, oy
        t = min(max((rx * ex + ry * ey) / (length * length), 0.0), 1.0)
        fx, fy = rx - t * ex, ry - t * ey
        dist = math.sqrt(fx * fx + fy * fy)
        if dist < best:
            best = dist
            bx, by = (fx / dist, fy / dist) if dist > 0.0 else (ox, oy)
    if top <= 0.0:
        return top, tx, ty
    return best, bx, by


@njit(cache=True)
def _row(x, y, surfaces, horizon, d, normal):
    """Distances d (K,) and normals (K, 2) of the point (x, y), in the order of `Surfaces`.

    surfaces: `PackedSurfaces`; d = inf for a surface whose bounding circle lies `horizon`
    or more away.
    """
    circles, segments, xy = surfaces.circles, surfaces.segments, surfaces.vertices
    start, walls, bounds = surfaces.starts, surfaces.walls, surfaces.bounds
    k = 0
    for c in range(circles.shape[0]):
        if _far(x, y, bounds, k, horizon):
            d[k] = math.inf
        else:
            r, nx, ny = _radial(x, y, circles[c, 0], circles[c, 1], 1.0, 0.0)
            d[k], normal[k, 0], normal[k, 1] = r - circles[c, 2], nx, ny
        k += 1
    for s in range(segments.shape[0]):
        if _far(x, y, bounds, k, horizon):
            d[k] = math.inf
            k += 1
            continue
        ax, ay = segments[s, 0], segments[s, 1]
        ex, ey = segments[s, 2] - ax, segments[s, 3] - ay
        length2 = ex * ex + ey * ey
        t = min(max(((x - ax) * ex + (y - ay) * ey) / max(length2, 1e-300), 0.0), 1.0)
        sx, sy = 1.0, 0.0
        if length2 > 0:
            sx, sy = -ey / math.sqrt(length2), ex / math.sqrt(length2)
        r, nx, ny = _radial(x, y, ax + t * ex, ay + t * ey, sx, sy)
        d[k], normal[k, 0], normal[k, 1] = r - segments[s, 4], nx, ny
        k += 1
    for p in range(start.shape[0] - 1):
        if _far(x, y, bounds, k, horizon):
            d[k] = math.inf
        else:
            dist, nx, ny = _polygon(x, y, xy, start[p], start[p + 1])
            d[k], normal[k, 0], normal[k, 1] = dist, nx, ny
        k += 1
    for w in range(walls.shape[0]):
        nx, ny = walls[w, 0], walls[w, 1]
        d[k], normal[k, 0], normal[k, 1] = x * nx + y * ny - walls[w, 2], nx, ny
        k += 1


@njit(cache=True)
def surface_distances(q, surfaces, horizon, d, normal):
    """Fill d (N, K) and normal (N, K, 2) as `obstacles.signed_distances` does.

    surfaces: `PackedSurfaces`; inf where a bounding circle is `horizon` or more away
    (horizon = inf computes all).
    """
    for i in range(q.shape[0]):
        _row(q[i, 0], q[i, 1], surfaces, horizon, d[i], normal[i])


@njit(cache=True)
def push_all(q, surfaces, law, u):
    """The push of every robot at q (N, 2) into u (N, 2), m/s²; returns (energy, clips).

    surfaces: `PackedSurfaces`; law: an `ObstacleLaw`. Each robot adds its surfaces within
    range in the order of `Surfaces` (the clipped power law of `power`).
    """
    energy, clips = 0.0, 0
    slope, value = edge_slope(law.range, law), edge_value(law.range, law)
    n_surf = surfaces.circles.shape[0] + surfaces.segments.shape[0]
    n_surf += surfaces.starts.shape[0] - 1 + surfaces.walls.shape[0]
    d = np.empty(n_surf)
    normal = np.empty((n_surf, 2))
    for i in range(q.shape[0]):
        _row(q[i, 0], q[i, 1], surfaces, law.range, d, normal)
        ux, uy = 0.0, 0.0
        for j in range(n_surf):
            dij = d[j]
            if not dij < law.range:
                continue
            if dij < law.floor:
                clips += 1
            mag = push(dij, law, slope)
            ux += mag * normal[j, 0]
            uy += mag * normal[j, 1]
            energy += potential(dij, law.range, law, value, slope)
        u[i, 0], u[i, 1] = ux, uy
    return energy, clips


def signed_distances(
    surfaces: Surfaces, q: np.ndarray, horizon: float = math.inf
) -> tuple[np.ndarray, np.ndarray]:
    """Compiled `obstacles.signed_distances`: (N, K) distances, m, and (N, K, 2) normals.

    With a finite `horizon` (m), surfaces whose bounding circle is that far from a robot or
    more get d = inf there (their true distance is at least `horizon`).
    """
    d = np.empty((len(q), surfaces.count))
    normal = np.zeros((len(q), surfaces.count, 2))
    q = np.ascontiguousarray(q, dtype=np.float64)
    surface_distances(q, pack(surfaces), float(horizon), d, normal)
    return d, normal


def obstacle_term(law: ObstacleLaw, surfaces: Surfaces, q: np.ndarray) -> ObstacleTerm:
    """Compiled `obstacles.obstacle_term` (the same law; equal up to rounding)."""
    return packed_term(law, pack(surfaces), q)


def packed_term(law: ObstacleLaw, surfaces: PackedSurfaces, q: np.ndarray) -> ObstacleTerm:
    """`obstacle_term` on surfaces packed beforehand (`pack`), for robots at q (N, 2)."""
    u = np.zeros((len(q), 2))
    q = np.ascontiguousarray(q, dtype=np.float64)
    energy, clips = push_all(q, surfaces, law, u)
    return ObstacleTerm(u, float(energy), int(clips))
