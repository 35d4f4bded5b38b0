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
    target = union([s.bounds for s in shapes.all()])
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
