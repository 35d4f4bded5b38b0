"""Pre-run checks of motions: a moving target's ∂S and a moving obstacle stay in the arena.

Each moving target's ∂S (sampled once) is carried by its pose at the path's knots over the
whole run (`paths.Path.knots`: every waypoint, and at least 64 times between), and every
carried point must lie inside the walls' inner box. The motion's clock starts when the
target does, so a schedule entry is checked over the whole duration too (conservative).
A moving obstacle's outline is carried the same way (a kinematic body would pass through
the walls), and `posed_obstacles` gives every obstacle where it stands at t = 0, so that
the start is checked against the bodies the run will create.
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.errors import ScenarioError
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import Shape
from swarm_pymunk.shapes.build import obstacle_centre
from swarm_pymunk.shapes.motion import Frame, to_world
from swarm_pymunk.shapes.moving import MovingShape
from swarm_pymunk.shapes.paths import make_path


def target_key(k: int) -> str:
    """The key path of target k: `shape`, or `schedule.{k-1}.shape`."""
    return "shape" if k == 0 else f"schedule.{k - 1}.shape"


SCALE_RANGE = (1e-6, 1e6)
"""The scale σ a target's motion may reach during the run: beyond, exp(r t) leaves a float
(an overflow, or 0 and a division by it) long before any shape of the arena's size."""


def check_motions(scenario: Scenario, shapes: list[Shape]) -> None:
    """Raise ScenarioError when a target's scale leaves `SCALE_RANGE` or ∂S the arena."""
    _check_scales(scenario, shapes)
    if scenario.arena is None:
        return
    _check_obstacle_motions(scenario)
    x0, y0, x1, y1 = scenario.arena.box
    for k, shape in enumerate(shapes):
        if not isinstance(shape, MovingShape):
            continue
        points = np.concatenate(shape.inner.boundary(200))
        for t in shape.path.knots(scenario.duration):
            q = to_world(shape.path.frame(float(t)), points)
            out = (q[:, 0] < x0) | (q[:, 0] > x1) | (q[:, 1] < y0) | (q[:, 1] > y1)
            if out.any():
                x, y = q[np.flatnonzero(out)[0]]
                raise ScenarioError(
                    f"{target_key(k)}.motion",
                    f"carries the boundary out of the arena (box {list(scenario.arena.box)}) "
                    f"at t = {t:.4g} s of its motion: point ({x:.4g}, {y:.4g}) m",
                )


def outline(obstacle: object) -> tuple[np.ndarray, float]:
    """Points (K, 2) of an obstacle block as written, m, and the margin around them, m.

    A box's corners, a polygon's vertices, a segment's ends (margin: its half thickness), a
    circle's centre (margin: its radius): the block lies within `margin` of the points' hull.
    """
    if hasattr(obstacle, "size"):
        w, h = obstacle.size
        c, s = np.cos(obstacle.angle), np.sin(obstacle.angle)
        corners = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) / 2
        turned = corners @ np.array([[c, s], [-s, c]])
        return np.asarray(obstacle.center, dtype=float) + turned, 0.0
    if hasattr(obstacle, "radius") and hasattr(obstacle, "center"):
        return np.asarray([obstacle.center], dtype=float), float(obstacle.radius)
    if hasattr(obstacle, "a"):
        return np.asarray([obstacle.a, obstacle.b], dtype=float), float(obstacle.radius)
    return np.asarray(obstacle.points, dtype=float), 0.0


def posed(obstacle: object, frame: Frame) -> object:
    """The obstacle block moved rigidly by `frame` (scale 1), its `motion` dropped."""
    update: dict[str, object] = {"motion": None}
    if hasattr(obstacle, "center"):
        update["center"] = tuple(to_world(frame, np.asarray([obstacle.center], float))[0])
        if hasattr(obstacle, "angle"):
            update["angle"] = float(obstacle.angle + frame.angle)
    elif hasattr(obstacle, "a"):
        a, b = to_world(frame, np.asarray([obstacle.a, obstacle.b], dtype=float))
        update["a"], update["b"] = tuple(a), tuple(b)
    else:
        update["points"] = [tuple(p) for p in to_world(frame, np.asarray(obstacle.points))]
    return obstacle.model_copy(update=update)


def posed_obstacles(scenario: Scenario) -> list[object]:
    """Every obstacle where it stands at t = 0 (a moving one at its path's first pose)."""
    out = []
    for ob in scenario.obstacles:
        if ob.motion is not None:
            ob = posed(ob, make_path(ob.motion, obstacle_centre(ob)).frame(0.0))
        out.append(ob)
    return out


def _check_obstacle_motions(scenario: Scenario) -> None:
    """Raise ScenarioError when a moving obstacle's body leaves the arena during the run."""
    x0, y0, x1, y1 = scenario.arena.box
    for i, ob in enumerate(scenario.obstacles):
        if ob.motion is None:
            continue
        points, margin = outline(ob)
        path = make_path(ob.motion, obstacle_centre(ob))
        for t in path.knots(scenario.duration):
            q = to_world(path.frame(float(t)), points)
            out = (
                (q[:, 0] - margin < x0)
                | (q[:, 0] + margin > x1)
                | (q[:, 1] - margin < y0)
                | (q[:, 1] + margin > y1)
            )
            if out.any():
                x, y = q[np.flatnonzero(out)[0]]
                raise ScenarioError(
                    f"obstacles.{i}.motion",
                    f"carries the obstacle out of the arena (box {list(scenario.arena.box)}) "
                    f"at t = {t:.4g} s: point ({x:.4g}, {y:.4g}) m"
                    + (f" with its {margin:.4g} m radius" if margin else ""),
                )


def _check_scales(scenario: Scenario, shapes: list[Shape]) -> None:
    """Raise ScenarioError when a target's scale leaves `SCALE_RANGE` at a knot of its path."""
    lo, hi = SCALE_RANGE
    for k, shape in enumerate(shapes):
        if not isinstance(shape, MovingShape):
            continue
        rate = getattr(shape.path, "rate", None)
        for t in shape.path.knots(scenario.duration):
            try:
                scale = shape.path.frame(float(t)).scale
            except OverflowError:
                scale = float("inf")
            if lo <= scale <= hi:
                continue
            key, got = (
                (".motion.scale_rate", f"got {rate:g} 1/s")
                if rate is not None
                else (".motion.points", "got a waypoint scale out of that range")
            )
            raise ScenarioError(
                target_key(k) + key,
                f"scales the target to σ = {scale:.3g} at t = {t:.4g} s of its motion "
                f"(duration {scenario.duration:g} s): expected a scale within "
                f"[{lo:g}, {hi:g}] during the run, {got}",
            )
