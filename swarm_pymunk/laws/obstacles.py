"""Obstacles and walls as the robots sense them: nearest surface points and an eq.-4-like push.

Pure numpy over (N, 2) robot positions; obstacles are few and robots many, so every query is
vectorised over robots and loops over surfaces (in a fixed order).

Surfaces (`Surfaces.from_scenario`): circles and thick segments (a core segment with a
half-thickness, as pymunk's `Segment`), convex polygons (boxes, and polygons as pymunk takes
them: the convex hull), and the arena's four walls, whose surfaces are the inner faces of the
box (exact for every point inside the arena, where pymunk's thick wall segments end beyond
the corners).

**The distance d.** For robot i and surface k, d_ik is the distance from the robot's centre to
the nearest point c_ik of the surface, signed (negative when the centre is inside a solid
obstacle or beyond a wall), with the unit normal ν_ik = ∇d pointing out of the surface, so
that c = q − d ν. It is centre-to-surface, not the gap d − ρ beyond the robot's radius ρ,
because (1) it is what a range sensor at the robot's centre measures, as eq. 4's r is measured
centre to centre between robots; (2) it needs no knowledge of the robot's own size, so the law
is the same for every robot of a `{mean, spread}` radius; (3) the potential stays finite at
contact (d = ρ) — a barrier at the gap would send the force to the clip floor whenever Chipmunk
lets two shapes overlap by its slop, and the shape term's pull decides how close a robot
stops anyway (gain · k · d^-(k+1) = shape pull, e.g. d ≈ 0.7 m for gain 1, k = 4, a pull of
20 m/s²).

**The law** (`ObstacleLaw`, `obstacle_term`): g = gain · d^-k for d < range (strictly, as
robots sense robots within δ), k = `exponent`, and the push −∇g = gain · k · d^-(k+1) ν (an
acceleration, m/s², as the pair terms of eq. 3; the clipped power law of `power`). `smooth`
shifts value and slope to zero at the range. d is clipped below `floor` (default range/20;
inside an obstacle the push is the floor's, outward) and each clipped (robot, surface) pair
is counted. Every surface within range of a robot
pushes, so a robot in a corner feels both walls.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from swarm_pymunk.laws.power import potential_array, push_array
from swarm_pymunk.schema.scenario import (
    BoxObstacle,
    CircleObstacle,
    ObstacleRepulsion,
    PolygonObstacle,
    SegmentObstacle,
    Walls,
)

_TINY = 1e-300


@dataclass(frozen=True, slots=True)
class Surfaces:
    """Static surfaces, packed for vectorised queries (K = their number, in this order).

    Attributes:
        circles: (C, 3) [cx, cy, radius], m.
        segments: (S, 5) [ax, ay, bx, by, half-thickness], m.
        polygons: convex polygons, each (V, 2) vertices counter-clockwise, m.
        walls: (W, 3) [nx, ny, c]: the free side is n·q ≥ c, so d = n·q − c.
    """

    circles: np.ndarray
    segments: np.ndarray
    polygons: tuple[np.ndarray, ...]
    walls: np.ndarray

    @property
    def count(self) -> int:
        """K, the number of surfaces."""
        return len(self.circles) + len(self.segments) + len(self.polygons) + len(self.walls)

    @classmethod
    def from_scenario(cls, obstacles: list[object], arena: Walls | None) -> Surfaces:
        """Surfaces of a scenario's validated `obstacles` and `arena` blocks."""
        circles, segments, polygons = [], [], []
        for ob in obstacles:
            match ob:
                case CircleObstacle():
                    circles.append([*ob.center, ob.radius])
                case SegmentObstacle():
                    segments.append([*ob.a, *ob.b, ob.radius])
                case BoxObstacle():
                    polygons.append(box_corners(ob.center, ob.size, ob.angle))
                case PolygonObstacle():
                    polygons.append(convex_hull(np.asarray(ob.points, dtype=float)))
                case _:  # pragma: no cover - the schema admits only the above
                    raise ValueError(f"unknown obstacle {ob!r}")
        walls = np.zeros((0, 3))
        if arena is not None:
            x0, y0, x1, y1 = arena.box
            walls = np.array([[1.0, 0, x0], [-1.0, 0, -x1], [0, 1.0, y0], [0, -1.0, -y1]])
        return cls(
            np.array(circles, dtype=float).reshape(-1, 3),
            np.array(segments, dtype=float).reshape(-1, 5),
            tuple(polygons),
            walls,
        )


def box_corners(center: tuple[float, float], size: tuple[float, float], angle: float):
    """(4, 2) corners of a rotated box, counter-clockwise, m (as world.py builds it)."""
    w, h = size
    c, s = np.cos(angle), np.sin(angle)
    local = np.array([[-w / 2, -h / 2], [w / 2, -h / 2], [w / 2, h / 2], [-w / 2, h / 2]])
    return np.asarray(center, dtype=float) + local @ np.array([[c, s], [-s, c]])


def convex_hull(points: np.ndarray) -> np.ndarray:
    """Counter-clockwise convex hull (H, 2) of points (P, 2) (monotone chain; setup only)."""
    pts = sorted(set(map(tuple, points.tolist())))

    def half(seq: list[tuple[float, float]]) -> list[tuple[float, float]]:
        out: list[tuple[float, float]] = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(pts[::-1])
    return np.array(lower[:-1] + upper[:-1], dtype=float)


def _cross(o: tuple[float, float], a: tuple[float, float], b: tuple[float, float]) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _radial(q: np.ndarray, core: np.ndarray, fallback: np.ndarray):
    """Distance (N,) and unit direction (N, 2) from core points to q; `fallback` where equal."""
    diff = q - core
    r = np.hypot(diff[:, 0], diff[:, 1])
    normal = np.where((r > 0)[:, None], diff / np.maximum(r, _TINY)[:, None], fallback)
    return r, normal


def circle_distance(q: np.ndarray, center: np.ndarray, radius: float):
    """Signed distance (N,) and outward normal (N, 2) of points q (N, 2) to a disc."""
    r, normal = _radial(q, np.broadcast_to(center, q.shape), np.array([1.0, 0.0]))
    return r - radius, normal


def segment_distance(q: np.ndarray, a: np.ndarray, b: np.ndarray, radius: float):
    """Signed distance (N,) and outward normal (N, 2) of points q (N, 2) to a thick segment."""
    e = b - a
    length2 = float(e @ e)
    t = np.clip((q - a) @ e / max(length2, _TINY), 0.0, 1.0)
    side = np.array([-e[1], e[0]]) / np.sqrt(length2) if length2 > 0 else np.array([1.0, 0.0])
    r, normal = _radial(q, a + t[:, None] * e, side)
    return r - radius, normal


def polygon_distance(q: np.ndarray, vertices: np.ndarray):
    """Signed distance (N,) and outward normal (N, 2) of points q (N, 2) to a convex polygon.

    Outside: the distance to the nearest edge (its nearest point may be a vertex). Inside:
    minus the distance to the nearest edge line, the normal that edge's.
    """
    a = vertices
    e = np.roll(vertices, -1, axis=0) - a  # (V, 2) edges, counter-clockwise
    length = np.hypot(e[:, 0], e[:, 1])
    out = np.stack([e[:, 1], -e[:, 0]], axis=1) / length[:, None]  # (V, 2) outward normals
    rel = q[:, None, :] - a[None]  # (N, V, 2)
    height = np.einsum("nvj,vj->nv", rel, out)
    t = np.clip(np.einsum("nvj,vj->nv", rel, e) / (length * length), 0.0, 1.0)
    foot = rel - t[..., None] * e[None]  # from the nearest point of each edge to q
    dist = np.hypot(foot[..., 0], foot[..., 1])
    rows = np.arange(len(q))
    near = np.argmin(dist, axis=1)
    deepest = np.argmax(height, axis=1)
    inside = height[rows, deepest] <= 0.0
    d_out = dist[rows, near]
    n_out = foot[rows, near] / np.maximum(d_out, _TINY)[:, None]
    d = np.where(inside, height[rows, deepest], d_out)
    normal = np.where(inside[:, None], out[deepest], n_out)
    return d, normal


def signed_distances(surfaces: Surfaces, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Signed distances (N, K), m, and outward normals (N, K, 2) of q (N, 2) to every surface.

    The nearest surface points are q[:, None] − d[..., None] · normal.
    """
    d = np.empty((len(q), surfaces.count))
    normal = np.empty((len(q), surfaces.count, 2))
    for k, (dk, nk) in enumerate(_each_surface(surfaces, q)):
        d[:, k], normal[:, k] = dk, nk
    return d, normal


def _each_surface(surfaces: Surfaces, q: np.ndarray):
    """(d (N,), normal (N, 2)) per surface, in the order of `Surfaces`."""
    for cx, cy, radius in surfaces.circles:
        yield circle_distance(q, np.array([cx, cy]), radius)
    for ax, ay, bx, by, radius in surfaces.segments:
        yield segment_distance(q, np.array([ax, ay]), np.array([bx, by]), radius)
    for vertices in surfaces.polygons:
        yield polygon_distance(q, vertices)
    for nx, ny, c in surfaces.walls:
        yield q @ np.array([nx, ny]) - c, np.broadcast_to(np.array([nx, ny]), q.shape)


class ObstacleLaw(NamedTuple):
    """g = gain · d^-exponent on surfaces with d < range (m); `floor`, `smooth` as eq. 4's.

    The record of the `obstacle` interaction, read by the numpy reference and passed as it
    is to the compiled kernel (`obstacle_kernels`).
    """

    range: float
    exponent: int
    floor: float
    gain: float = 1.0
    smooth: bool = False

    @classmethod
    def from_spec(cls, spec: ObstacleRepulsion) -> ObstacleLaw:
        """Build from a validated `obstacle` interaction."""
        return cls(
            range=float(spec.range),
            exponent=int(spec.exponent),
            floor=float(spec.d_floor),
            gain=float(spec.gain),
            smooth=spec.cutoff == "smooth",
        )

    def magnitude(self, d: np.ndarray) -> tuple[np.ndarray, int]:
        """-dg/dd ≥ 0 (push out) at distances d < range (any shape), and the clip count."""
        return push_array(d, self.range, self)

    def potential(self, d: np.ndarray) -> np.ndarray:
        """g(d) for d < range, with the same clipping as the force."""
        return potential_array(d, self.range, self)


@dataclass(frozen=True, slots=True)
class ObstacleTerm:
    """One tick's obstacle term.

    Attributes:
        u: (N, 2) push, m/s² (added to eq. 3's u).
        energy: Σ g over (robot, surface) pairs within range.
        clips: pairs clipped at the floor.
    """

    u: np.ndarray
    energy: float
    clips: int

    def plus(self, other: ObstacleTerm) -> ObstacleTerm:
        """The sum of two terms (pushes, energies and clips)."""
        return ObstacleTerm(self.u + other.u, self.energy + other.energy, self.clips + other.clips)


def obstacle_term(law: ObstacleLaw, surfaces: Surfaces, q: np.ndarray) -> ObstacleTerm:
    """The sensed-obstacle push on robots at q (N, 2): Σ_k over surfaces within range.

    Local by construction: robot i's row depends only on q_i and on the surfaces with
    d_ik < range, which it adds in the fixed order of `Surfaces` (an out-of-range surface
    adds exactly 0.0, so it changes no bit).
    """
    u = np.zeros((len(q), 2))
    energy, clips = 0.0, 0
    for d, normal in _each_surface(surfaces, q):
        near = d < law.range
        if not near.any():
            continue
        mag, c = law.magnitude(d[near])
        u[near] += mag[:, None] * normal[near]
        energy += float(law.potential(d[near]).sum())
        clips += c
    return ObstacleTerm(u, energy, clips)
