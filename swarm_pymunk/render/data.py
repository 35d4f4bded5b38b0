"""What the renderer reads from a Result: radii, active targets, framing, frame times.

Nothing here touches pymunk; shapes are rebuilt from the scenario (pure maths).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.belief import anchors_of
from swarm_pymunk.render.view import Box, union
from swarm_pymunk.shapes.base import Shape

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result
    from swarm_pymunk.schema.scenario import Obstacle, Scenario


def robot_radii(result: Result) -> np.ndarray:
    """Per-robot body radii (N,) float64, m.

    `result.radii` when the engine stored it; otherwise from the scenario, where a
    `{mean, spread}` radius falls back to its mean (the per-robot draws are the engine's).
    """
    n = result.positions.shape[1]
    radii = getattr(result, "radii", None)
    if radii is not None:
        radii = np.asarray(radii, dtype=float).reshape(-1)
        if radii.shape == (n,):
            return radii
    spec = result.scenario.robots.radius
    value = float(spec) if isinstance(spec, int | float) else float(spec.mean)
    return np.full(n, value)


def robot_headings(result: Result) -> np.ndarray | None:
    """(T, N) headings, rad, worth drawing: diff-drive robots' (their heading matters).

    None for point robots (their drive holds the heading) and for results saved before
    headings were recorded.
    """
    headings = getattr(result, "headings", None)
    if headings is None or not len(headings) or result.scenario.robots.model.kind != "diffdrive":
        return None
    return headings


def shape_indices(result: Result) -> np.ndarray:
    """Index of the active target per saved frame, (T,) int64: 0 = `shape`, k = schedule[k-1].

    From the `shape_index` series when present; otherwise from the schedule's numeric
    switch times (a switch `at: converged` cannot be placed without the series and is
    ignored, as are later entries).
    """
    t = np.asarray(result.times, dtype=float)
    series = result.series.get("shape_index") if result.series else None
    if series is not None and len(series) == len(t):
        idx = np.nan_to_num(np.asarray(series, dtype=float), nan=0.0)
        return idx.astype(np.int64)
    out = np.zeros(len(t), dtype=np.int64)
    for k, entry in enumerate(result.scenario.schedule, start=1):
        if not isinstance(entry.at, int | float):
            break
        out[t >= float(entry.at) - 1e-9] = k
    return out


class ShapeCache:
    """The scenario's targets, built on first use (`scenario_shapes` order)."""

    def __init__(self, scenario: Scenario):
        self._scenario = scenario
        self._shapes: list[Shape] | None = None

    def all(self) -> list[Shape]:
        """Every target: index 0 is `shape`, k is `schedule[k-1].shape`."""
        if self._shapes is None:
            from swarm_pymunk.shapes.build import scenario_shapes

            self._shapes = scenario_shapes(self._scenario)
        return self._shapes

    def __getitem__(self, k: int) -> Shape:
        shapes = self.all()
        return shapes[min(max(int(k), 0), len(shapes) - 1)]

    def moving(self, k: int) -> bool:
        """Target k moves or morphs in (its ∂S is drawn where it is in each frame)."""
        from swarm_pymunk.shapes.moving import MovingShape

        k = min(max(int(k), 0), len(self.all()) - 1)
        blend = self._scenario.schedule[k - 1].blend if k > 0 else 0.0
        return isinstance(self[k], MovingShape) or blend > 0

    def still(self, k: int) -> Shape | None:
        """Target k if it does not move (drawn once, in the background), else None."""
        return None if self.moving(k) else self[k]

    def at_frame(self, k: int, result: Result, index: int) -> Shape:
        """Target k as it was at saved frame `index` of `result` (static: as it is).

        A moving target at the frame's recorded pose; during a blend, the blend of the two
        targets at that time (each on its own motion clock, from the run's switch times).
        """
        from swarm_pymunk.run.targets import Targets
        from swarm_pymunk.shapes.moving import Blend, at_pose

        if not self.moving(k):
            return self[k]
        t = float(result.times[index])
        targets = Targets.replay(self._scenario, self.all(), result.events)
        shape = targets.at(min(max(int(k), 0), len(self.all()) - 1), t)
        if isinstance(shape, Blend) or not frame_pose_recorded(result, index):
            return shape  # a blend, or a result without recorded poses: from the paths
        return at_pose(self[k], frame_pose(result, index))

    def swept_bounds(self, result: Result) -> list[Box]:
        """Each target's box, and for a moving one its box at 40 of its saved frames, m."""
        boxes = [s.bounds for s in self.all()]
        idx = shape_indices(result)
        for k in range(len(self.all())):
            frames = np.flatnonzero(idx == k) if self.moving(k) else ()
            for i in frames[:: max(1, len(frames) // 40)] if len(frames) else ():
                boxes.append(self.at_frame(k, result, int(i)).bounds)
            if len(frames):
                boxes.append(self.at_frame(k, result, int(frames[-1])).bounds)
        return boxes


def obstacle_outline(obstacle: Obstacle) -> np.ndarray:
    """A closed outline (M, 2) of an obstacle block, m (a segment: its two ends)."""
    match obstacle.kind:
        case "box":
            w, h = obstacle.size
            c, s = math.cos(obstacle.angle), math.sin(obstacle.angle)
            corners = np.array([[-w, -h], [w, -h], [w, h], [-w, h], [-w, -h]]) * 0.5
            return corners @ np.array([[c, s], [-s, c]]) + np.asarray(obstacle.center)
        case "circle":
            phi = np.linspace(0.0, 2 * math.pi, 49)
            r = obstacle.radius
            return np.asarray(obstacle.center) + r * np.column_stack([np.cos(phi), np.sin(phi)])
        case "segment":
            return np.array([obstacle.a, obstacle.b], dtype=float)
        case _:
            pts = np.asarray(obstacle.points, dtype=float)
            return np.vstack([pts, pts[:1]])


def frame_pose_recorded(result: Result, index: int) -> bool:
    """The result recorded the target's pose at saved frame `index`."""
    series = result.series or {}
    return "shape_x" in series and len(series["shape_x"]) > index


def frame_pose(result: Result, index: int) -> tuple[float, float, float, float]:
    """The target's recorded pose (a_x, a_y, θ, σ) at saved frame `index` (static: identity)."""
    series = result.series or {}
    names = ("shape_x", "shape_y", "shape_angle", "shape_scale")
    if not all(name in series and len(series[name]) > index for name in names):
        return (0.0, 0.0, 0.0, 1.0)
    return tuple(float(series[name][index]) for name in names)  # type: ignore[return-value]


def ring_radius(scenario: Scenario) -> float:
    """Radius of the circles drawn around robots (the `sensing` layer), m.

    δ (the repulsion range) as in the paper's Fig. 4, else the sensing range; 0 when there
    is neither.
    """
    rep = scenario.control.repulsion
    return float(rep.range) if rep is not None else float(scenario.sensing_range)


def obstacle_bounds(obstacle: Obstacle) -> Box:
    """Axis-aligned bounds of a box, circle, segment or polygon obstacle, m."""
    match obstacle.kind:
        case "box":
            cx, cy = obstacle.center
            w, h = obstacle.size
            c, s = abs(math.cos(obstacle.angle)), abs(math.sin(obstacle.angle))
            ex, ey = 0.5 * (c * w + s * h), 0.5 * (s * w + c * h)
            return (cx - ex, cy - ey, cx + ex, cy + ey)
        case "circle":
            cx, cy = obstacle.center
            r = obstacle.radius
            return (cx - r, cy - r, cx + r, cy + r)
        case "segment":
            (ax, ay), (bx, by), r = obstacle.a, obstacle.b, obstacle.radius
            return (min(ax, bx) - r, min(ay, by) - r, max(ax, bx) + r, max(ay, by) + r)
        case _:
            pts = np.asarray(obstacle.points, dtype=float)
            return (pts[:, 0].min(), pts[:, 1].min(), pts[:, 0].max(), pts[:, 1].max())


def scene_bounds(result: Result, shapes: ShapeCache) -> Box:
    """The world box worth showing, m: arena (with walls) or targets, obstacles and robots.

    Robots' extent over the whole run is included, but clamped to three times the size of
    the targets' box around it, so that one robot flung far away does not shrink the swarm
    to a dot.
    """
    scenario = result.scenario
    target = union(shapes.swept_bounds(result))
    boxes = [target]
    if scenario.arena is not None:
        x0, y0, x1, y1 = scenario.arena.box
        t = scenario.arena.thickness
        return union([(x0 - t, y0 - t, x1 + t, y1 + t), target])
    boxes += [obstacle_bounds(o) for o in scenario.obstacles]
    boxes += [(x, y, x, y) for x, y in anchors_of(result)]  # beacons, if any
    extent = _extent(result.positions)  # a chunk at a time: a long run is not read whole
    if extent is not None:
        r = float(np.max(robot_radii(result)))
        robots = (extent[0] - r, extent[1] - r, extent[2] + r, extent[3] + r)
        tx0, ty0, tx1, ty1 = target
        span = max(tx1 - tx0, ty1 - ty0)
        lim = (tx0 - span, ty0 - span, tx1 + span, ty1 + span)
        boxes.append(
            (
                max(robots[0], lim[0]),
                max(robots[1], lim[1]),
                min(robots[2], lim[2]),
                min(robots[3], lim[3]),
            )
        )
    return union(boxes)


def _extent(positions: object) -> tuple[float, float, float, float] | None:
    """(x0, y0, x1, y1) of every finite position of a (T, N, 2) array, or None."""
    from swarm_pymunk.results.storeread import frame_blocks

    lo, hi = np.full(2, np.inf), np.full(2, -np.inf)
    for _, block in frame_blocks(positions):
        pts = np.asarray(block, dtype=float).reshape(-1, 2)
        pts = pts[np.isfinite(pts).all(axis=1)]
        if len(pts):
            lo, hi = np.minimum(lo, pts.min(axis=0)), np.maximum(hi, pts.max(axis=0))
    return None if not np.isfinite(lo).all() else (lo[0], lo[1], hi[0], hi[1])


def frame_indices(times: np.ndarray, fps: float, speed: float) -> np.ndarray:
    """Saved-frame index shown in each video frame, (F,) int64, nearest in time.

    Video frame k shows simulated time t0 + k · speed / fps (speed: simulated seconds per
    video second), up to the last saved time.
    """
    times = np.asarray(times, dtype=float)
    if times.size == 0:
        return np.zeros(0, dtype=np.int64)
    t0, t1 = float(times[0]), float(times[-1])
    step = float(speed) / float(fps)
    n = int(math.floor((t1 - t0) / step + 1e-9)) + 1
    wanted = t0 + step * np.arange(n)
    right = np.clip(np.searchsorted(times, wanted), 1, max(times.size - 1, 1))
    left = right - 1
    if times.size == 1:
        return np.zeros(n, dtype=np.int64)
    pick_left = np.abs(wanted - times[left]) <= np.abs(times[right] - wanted)
    return np.where(pick_left, left, right).astype(np.int64)
