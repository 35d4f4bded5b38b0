"""Turn a validated `shape:` block into a Shape; builds can be kept in a caller's ShapeCache."""

from __future__ import annotations

import json
import os
import warnings
from collections import OrderedDict
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from swarm_pymunk.errors import ScenarioError, ScenarioWarning
from swarm_pymunk.schema import shapes as spec_types
from swarm_pymunk.schema.motion import LinearMotion, WaypointMotion
from swarm_pymunk.shapes.analytic import Circle, Ellipse, Star, Superellipse
from swarm_pymunk.shapes.base import BuiltShape, Shape, normalized
from swarm_pymunk.shapes.general import UnionOfShapes, fit_general
from swarm_pymunk.shapes.moving import MovingShape
from swarm_pymunk.shapes.outline import ShapeInputError
from swarm_pymunk.shapes.paths import Path as Path_
from swarm_pymunk.shapes.paths import make_path

if TYPE_CHECKING:
    from swarm_pymunk.schema.scenario import Scenario


class ShapeCache:
    """Built shapes by spec (and image file modification time), most recent first.

    Owned by whoever builds shapes repeatedly (a sweep worker, a test session, a command that
    checks, runs and renders one scenario): fitting a TPS can take seconds. Cached builds
    re-emit their warnings.

    Args:
        size: how many builds to keep.
    """

    def __init__(self, size: int = 16):
        self.size = int(size)
        self._built: OrderedDict[str, BuiltShape] = OrderedDict()

    def get(self, key: str) -> BuiltShape | None:
        """The build stored under `key`, or None."""
        built = self._built.get(key)
        if built is not None:
            self._built.move_to_end(key)
        return built

    def put(self, key: str, built: BuiltShape) -> None:
        """Keep a build, forgetting the least recent beyond `size`."""
        self._built[key] = built
        while len(self._built) > self.size:
            self._built.popitem(last=False)


def build_shape(
    spec: spec_types.ShapeBase,
    base_dir: str | Path | None = None,
    *,
    path: str = "shape",
    cache: ShapeCache | None = None,
    obstacles: Sequence[Any] = (),
) -> Shape:
    """Build the field described by `spec`; relative file paths resolve against `base_dir`.

    `path` is the spec's key path in the scenario, for messages (`schedule.2.shape`);
    `obstacles` the scenario's, for a `follow` motion.

    Raises:
        ScenarioError: bad input, naming the key (e.g. `shape.font`, `shape.inside.0`).

    Warns:
        ScenarioWarning: spurious zero-set components or local minima of f (paper §7).
    """
    base = Path(base_dir) if base_dir is not None else Path.cwd()
    motion = spec.motion
    if motion is not None:  # the static shape is built (and cached) once, then carried
        spec = spec.model_copy(update={"motion": None})
    key = _cache_key(spec, base) if cache is not None else ""
    built = cache.get(key) if cache is not None else None
    if built is None:
        try:
            built = _build(spec, base)
        except ShapeInputError as exc:
            raise ScenarioError(f"{path}.{exc.key}", exc.message) from None
        if cache is not None:
            cache.put(key, built)
    for message in built.warnings:
        warnings.warn(_under(path, message), ScenarioWarning, stacklevel=2)
    if motion is None:
        return built.shape
    if motion.kind == "follow":
        return MovingShape(built.shape, _follow(motion.obstacle, obstacles, f"{path}.motion"))
    return moving(built.shape, motion, getattr(spec, "center", None))


def _follow(i: int, obstacles: Sequence[Any], path: str) -> Path_:
    """The path of obstacle i (about its centre), for a shape that follows it."""
    if i >= len(obstacles):
        raise ScenarioError(
            f"{path}.obstacle",
            f"expected the index of a moving obstacle, got {i}: the scenario has "
            f"{len(obstacles)} obstacle(s)",
        )
    motion = getattr(obstacles[i], "motion", None)
    if motion is None:
        raise ScenarioError(
            f"{path}.obstacle",
            f"obstacles.{i} does not move: follow needs an obstacle with a motion",
        )
    return make_path(motion, obstacle_centre(obstacles[i]))


def obstacle_at(obstacle: Any, t: float) -> Any:
    """The obstacle block where its motion puts it at run time t, s (a static one as it is)."""
    if obstacle.motion is None:
        return obstacle
    frame = make_path(obstacle.motion, obstacle_centre(obstacle)).frame(float(t))
    c, s = float(np.cos(frame.angle)), float(np.sin(frame.angle))
    pivot, shift = frame.pivot, frame.offset

    def move(p: Any) -> tuple[float, float]:
        x, y = float(p[0]) - pivot[0], float(p[1]) - pivot[1]
        return (pivot[0] + shift[0] + c * x - s * y, pivot[1] + shift[1] + s * x + c * y)

    update: dict[str, Any] = {"motion": None}
    if hasattr(obstacle, "center"):
        update["center"] = move(obstacle.center)
        if hasattr(obstacle, "angle"):
            update["angle"] = obstacle.angle + frame.angle
    elif hasattr(obstacle, "a"):
        update["a"], update["b"] = move(obstacle.a), move(obstacle.b)
    else:
        update["points"] = [move(p) for p in obstacle.points]
    return obstacle.model_copy(update=update)


def obstacle_centre(obstacle: Any) -> np.ndarray:
    """The centre of an obstacle block (2,), m (a segment's middle, a polygon's vertex mean)."""
    if hasattr(obstacle, "center"):
        return np.asarray(obstacle.center, dtype=float)
    if hasattr(obstacle, "a"):
        return (np.asarray(obstacle.a, dtype=float) + np.asarray(obstacle.b, dtype=float)) / 2
    return np.asarray(obstacle.points, dtype=float).mean(axis=0)


def moving(
    shape: Shape, motion: LinearMotion | WaypointMotion, center: tuple[float, float] | None
) -> MovingShape:
    """`shape` carried by `motion`; the default pivot is `center`, else the box's centre."""
    if center is None:
        x0, y0, x1, y1 = shape.bounds
        center = ((x0 + x1) / 2, (y0 + y1) / 2)
    return MovingShape(shape, make_path(motion, np.asarray(center, dtype=float)))


def scenario_shapes(scenario: Scenario, cache: ShapeCache | None = None) -> list[Shape]:
    """The targets of a scenario in order: index 0 is `shape`, k is `schedule[k-1].shape`.

    File paths inside shapes are absolute once the scenario is loaded.
    """
    obstacles = scenario.obstacles
    shapes = [build_shape(scenario.shape, cache=cache, obstacles=obstacles)]
    for k, entry in enumerate(scenario.schedule):
        path = f"schedule.{k}.shape"
        shapes.append(build_shape(entry.shape, path=path, cache=cache, obstacles=obstacles))
    return shapes


def _build(spec: spec_types.ShapeBase, base: Path) -> BuiltShape:
    """The shape of any spec (normalised if it asks), with its warnings."""
    match spec:
        case spec_types.CircleShape():
            built = BuiltShape(Circle(spec.center, spec.radius))
        case spec_types.EllipseShape():
            built = BuiltShape(Ellipse(spec.center, spec.a, spec.b, spec.angle))
        case spec_types.SuperellipseShape():
            built = BuiltShape(Superellipse(spec.center, spec.a, spec.b, spec.exponent, spec.angle))
        case spec_types.StarShape():
            built = BuiltShape(
                Star(spec.center, spec.radius, spec.amplitude, spec.lobes, spec.phase)
            )
        case spec_types.UnionShape():
            built = _build_union(spec, base)
        case _:
            built = fit_general(spec, base)
    if spec.normalize:
        return BuiltShape(normalized(built.shape), built.warnings)
    return built


def _build_union(spec: spec_types.UnionShape, base: Path) -> BuiltShape:
    """S = min over disjoint parts; each part's warnings under its key `shapes.i`."""
    parts: list[Shape] = []
    notes: list[str] = []
    for i, part in enumerate(spec.shapes):
        if part.motion is not None:
            raise ShapeInputError(
                f"shapes.{i}.motion", "a part of a union cannot move alone: give the union a motion"
            )
        try:
            built = _build(part, base)
        except ShapeInputError as exc:
            raise ShapeInputError(f"shapes.{i}.{exc.key}", exc.message) from None
        parts.append(built.shape)
        notes += [_under(f"shapes.{i}", m) for m in built.warnings]
    for i, a in enumerate(parts):
        pts = np.concatenate(a.boundary(200))
        for j, b in enumerate(parts):
            if i != j and np.any(b.value(pts) < 0):
                raise ShapeInputError(
                    f"shapes.{i}", f"overlaps shapes.{j}: the parts of a union must be disjoint"
                )
    return BuiltShape(UnionOfShapes(parts), tuple(notes))


def _under(key: str, message: str) -> str:
    """A message under a key path: 'key: ...', or 'key.shapes.0: ...' for a part's own."""
    return f"{key}.{message}" if message.startswith("shapes.") else f"{key}: {message}"


def _cache_key(spec: spec_types.ShapeBase, base: Path) -> str:
    data = spec.model_dump(mode="json")
    stamps = []
    for image in _image_paths(data):
        p = Path(image) if os.path.isabs(image) else base / image
        stamps.append(os.stat(p).st_mtime_ns if p.is_file() else None)
    return json.dumps([data, str(base), stamps], sort_keys=True)


def _image_paths(data: object) -> list[str]:
    if isinstance(data, dict):
        own = [data["path"]] if data.get("kind") == "image" else []
        return own + [p for v in data.values() for p in _image_paths(v)]
    if isinstance(data, list):
        return [p for v in data for p in _image_paths(v)]
    return []
