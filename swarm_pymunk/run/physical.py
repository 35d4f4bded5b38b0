"""A scenario's physical world as the engine's records: bodies, static shapes, physics.

    world_records(scenario, start, radii, masses, ...) -> (Bodies, statics, Physics)
    start_overlaps(scenario, start, radii) -> robots that start inside an obstacle or a wall

The engine (`engine.world.World`) is built from these records only; this module is where
the scenario's obstacles (boxes, discs, segments, polygons) and arena walls become static
discs, segments and polygons, and where a robot model decides whether bodies turn.
"""

from __future__ import annotations

import math

import numpy as np

from swarm_pymunk.engine.bodies import Bodies, Disc, Physics, Polygon, Segment, Static
from swarm_pymunk.robots.diffdrive import disc_inertia
from swarm_pymunk.schema.scenario import (
    BoxObstacle,
    CircleObstacle,
    PolygonObstacle,
    Scenario,
    SegmentObstacle,
    Walls,
)


def world_records(
    scenario: Scenario,
    start: np.ndarray,
    radii: np.ndarray,
    masses: np.ndarray,
    frictions: np.ndarray,
    elasticities: np.ndarray,
    headings: np.ndarray | None = None,
) -> tuple[Bodies, list[Static], Physics]:
    """What `World` is built from, for robots at `start` (N, 2), m, with (N,) values.

    `headings`: (N,) start headings, rad (default 0: facing +x). Diff-drive robots' bodies
    turn, with the inertia of a uniform disc (`diffdrive.disc_inertia`, the plant's own);
    point robots' never do.
    """
    masses = np.asarray(masses, dtype=float)
    radii = np.asarray(radii, dtype=float)
    turns = scenario.robots.model.kind == "diffdrive"
    bodies = Bodies(
        positions=np.asarray(start, dtype=float),
        headings=np.zeros(len(start)) if headings is None else np.asarray(headings, dtype=float),
        radii=radii,
        masses=masses,
        inertias=disc_inertia(masses, radii) if turns else None,
        frictions=np.asarray(frictions, dtype=float),
        elasticities=np.asarray(elasticities, dtype=float),
    )
    phys = scenario.physics
    physics = Physics(
        dt=phys.dt,
        iterations=phys.iterations,
        ground_drag=phys.ground_drag,
        collision_slop=phys.collision_slop,
        collisions=phys.collisions,
    )
    return bodies, statics_of(scenario, moving=False), physics


def statics_of(scenario: Scenario, *, moving: bool = True) -> list[Static]:
    """The scenario's obstacles, in file order, then its arena walls (if any).

    `moving`: include the obstacles that move, where they are written (the start's overlap
    check); the world makes those kinematic bodies of their own (`run.movers`).
    """
    obstacles = [ob for ob in scenario.obstacles if moving or ob.motion is None]
    statics = [obstacle_static(ob) for ob in obstacles]
    if scenario.arena is not None:
        statics += wall_statics(scenario.arena)
    return statics


def obstacle_static(ob: object) -> Static:
    """The static record of one validated obstacle (a box becomes its rotated polygon)."""
    match ob:
        case BoxObstacle():
            w, h = ob.size
            c, s = math.cos(ob.angle), math.sin(ob.angle)
            corners = [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2)]
            pts = [(ob.center[0] + c * x - s * y, ob.center[1] + s * x + c * y) for x, y in corners]
            return Polygon(tuple(pts), ob.friction, ob.elasticity)
        case CircleObstacle():
            return Disc(tuple(ob.center), ob.radius, ob.friction, ob.elasticity)
        case SegmentObstacle():
            return Segment(tuple(ob.a), tuple(ob.b), ob.radius, ob.friction, ob.elasticity)
        case PolygonObstacle():
            return Polygon(tuple(tuple(p) for p in ob.points), ob.friction, ob.elasticity)
        case _:  # pragma: no cover - the schema admits only the above
            raise ValueError(f"unknown obstacle {ob!r}")


def wall_statics(walls: Walls) -> list[Static]:
    """Four thick segments whose inner edges are the arena's box."""
    x0, y0, x1, y1 = walls.box
    t = walls.thickness / 2
    corners = [(x0 - t, y0 - t), (x1 + t, y0 - t), (x1 + t, y1 + t), (x0 - t, y1 + t)]
    pairs = zip(corners, corners[1:] + corners[:1], strict=True)
    return [Segment(a, b, t, walls.friction, walls.elasticity) for a, b in pairs]


def start_overlaps(scenario: Scenario, start: np.ndarray, radii: np.ndarray) -> list[int]:
    """Robots (indices) that overlap an obstacle or a wall, or lie outside the arena's box.

    `start`: (N, 2) centres, m; `radii`: (N,) m.
    """
    statics = statics_of(scenario)
    bad: list[int] = []
    if statics:
        from swarm_pymunk.engine.world import overlapping_statics

        bad = overlapping_statics(statics, start, radii)
    if scenario.arena is not None:
        x0, y0, x1, y1 = scenario.arena.box
        outside = (start[:, 0] < x0) | (start[:, 0] > x1) | (start[:, 1] < y0) | (start[:, 1] > y1)
        bad = sorted(set(bad) | set(np.flatnonzero(outside).tolist()))
    return bad
