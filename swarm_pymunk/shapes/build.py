"""Turn a validated `shape:` block into a Shape."""

from __future__ import annotations

from pathlib import Path

from swarm_pymunk.schema import shapes as spec_types
from swarm_pymunk.shapes.analytic import Circle, Ellipse, Star, Superellipse
from swarm_pymunk.shapes.base import Shape, normalized


def build_shape(
    spec: spec_types.ShapeBase, base_dir: str | Path | None = None, *, path: str = "shape"
) -> Shape:
    """Build the field described by `spec`; relative file paths resolve against `base_dir`.

    `path` is the spec's key path in the scenario, for error messages (`schedule.2.shape`).
    """
    shape = _build_raw(spec, Path(base_dir) if base_dir is not None else Path.cwd(), path)
    return normalized(shape) if spec.normalize else shape


def _build_raw(spec: spec_types.ShapeBase, base_dir: Path, path: str) -> Shape:
    match spec:
        case spec_types.CircleShape():
            return Circle(spec.center, spec.radius)
        case spec_types.EllipseShape():
            return Ellipse(spec.center, spec.a, spec.b, spec.angle)
        case spec_types.SuperellipseShape():
            return Superellipse(spec.center, spec.a, spec.b, spec.exponent, spec.angle)
        case spec_types.StarShape():
            return Star(spec.center, spec.radius, spec.amplitude, spec.lobes, spec.phase)
    from swarm_pymunk.shapes.general import build_general

    return build_general(spec, base_dir, path=path)


def scenario_shapes(scenario) -> list[Shape]:  # noqa: ANN001 - Scenario, kept import-free
    """The targets of a scenario in order: index 0 is `shape`, k is `schedule[k-1].shape`.

    File paths inside shapes are absolute once the scenario is loaded.
    """
    shapes = [build_shape(scenario.shape)]
    for k, entry in enumerate(scenario.schedule):
        shapes.append(build_shape(entry.shape, path=f"schedule.{k}.shape"))
    return shapes
