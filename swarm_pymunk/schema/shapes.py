"""Scenario blocks describing target shapes (`shape:` and `schedule[].shape`), DESIGN.md §4."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from swarm_pymunk.schema.common import FiniteFloat, Model, PositiveFloat, Vec2


class ShapeBase(Model):
    """Options every shape accepts."""

    normalize: bool = Field(
        False,
        description="Rescale s by a constant so that |∇s| ≈ 1 on average along the boundary "
        "(same zero set; gains then mean the same on every shape).",
    )


class CircleShape(ShapeBase):
    """s = ‖q − center‖ − radius."""

    kind: Literal["circle"]
    center: Vec2 = Field((0.0, 0.0), description="Centre, m.")
    radius: PositiveFloat = Field(description="Radius, m.")


class EllipseShape(ShapeBase):
    """s = √(ab)(ρ − 1), ρ² = (x'/a)² + (y'/b)² in the frame rotated by `angle`."""

    kind: Literal["ellipse"]
    center: Vec2 = Field((0.0, 0.0), description="Centre, m.")
    a: PositiveFloat = Field(description="Semi-axis along x', m.")
    b: PositiveFloat = Field(description="Semi-axis along y', m.")
    angle: FiniteFloat = Field(0.0, description="Rotation of the axes, rad.")


class SuperellipseShape(ShapeBase):
    """Piet Hein's superellipse s = |x'/a|^p + |y'/b|^p − 1 (paper Fig. 1)."""

    kind: Literal["superellipse"]
    center: Vec2 = Field((0.0, 0.0), description="Centre, m.")
    a: PositiveFloat = Field(7.0, description="Semi-axis along x', m (Fig. 1: 7).")
    b: PositiveFloat = Field(7.0, description="Semi-axis along y', m (Fig. 1: 7).")
    exponent: Annotated[float, Field(ge=2.0, allow_inf_nan=False)] = Field(
        2.5, description="Exponent p >= 2 (Fig. 1: 2.5)."
    )
    angle: FiniteFloat = Field(0.0, description="Rotation of the axes, rad.")


class StarShape(ShapeBase):
    """Polar star s = ‖q − center‖ − R(θ), R(θ) = R0 (1 + A cos(kθ + θ0))."""

    kind: Literal["star"]
    center: Vec2 = Field((0.0, 0.0), description="Centre q̂, m.")
    radius: PositiveFloat = Field(description="Mean radius R0, m.")
    amplitude: Annotated[float, Field(ge=0.0, lt=1.0, allow_inf_nan=False)] = Field(
        0.2, description="Relative lobe amplitude A, 0 <= A < 1."
    )
    lobes: Annotated[int, Field(ge=1, strict=True)] = Field(5, description="Number of lobes k.")
    phase: FiniteFloat = Field(0.0, description="Phase θ0, rad.")


class GeneralShapeBase(ShapeBase):
    """Options of the fitted (thin-plate-spline) shapes of paper §6."""

    eval: Literal["exact", "grid", "auto"] = Field(
        "auto",
        description="How the fitted field is evaluated each tick: exact TPS sum, a cached "
        "bicubic grid, or auto (grid when it is faster).",
    )


class TpsShape(GeneralShapeBase):
    """A thin-plate spline through boundary points (s = 0) and inside/outside points."""

    kind: Literal["tps"]
    boundary: list[list[Vec2]] = Field(
        description="One or more closed curves, each a list of [x, y] points on ∂S, m."
    )
    inside: list[Vec2] = Field(default_factory=list, description="Points with s = -offset.")
    outside: list[Vec2] = Field(default_factory=list, description="Points with s = +offset.")
    offset: PositiveFloat | None = Field(
        None,
        description="Normal offset d of the automatic off-boundary constraints, m "
        "(default: a fraction of the shape's size).",
    )


class PolygonShape(GeneralShapeBase):
    """A closed polygon, smoothed through a thin-plate spline."""

    kind: Literal["polygon"]
    points: list[Vec2] = Field(description="Vertices in order, m (at least 3).")


class TextShape(GeneralShapeBase):
    """The outline of `text` in `font`, scaled to `height` and centred on `center`."""

    kind: Literal["text"]
    text: str = Field(description="The string to draw.")
    height: PositiveFloat = Field(description="Height of the text's bounding box, m.")
    center: Vec2 = Field((0.0, 0.0), description="Centre of the bounding box, m.")
    font: str = Field("DejaVu Sans", description="Font family (matplotlib font lookup).")


class ImageShape(GeneralShapeBase):
    """The contours of a black-and-white mask image."""

    kind: Literal["image"]
    path: str = Field(description="Image file, relative to the scenario file.")
    threshold: Annotated[float, Field(gt=0, lt=1, allow_inf_nan=False)] = Field(
        0.5, description="Grey level (0..1) separating inside (dark) from outside."
    )
    height: PositiveFloat = Field(description="Height of the mask's bounding box, m.")
    center: Vec2 = Field((0.0, 0.0), description="Centre of the bounding box, m.")


class UnionShape(ShapeBase):
    """A union of disjoint shapes: s = min over the parts."""

    kind: Literal["union"]
    shapes: list[ShapeSpec] = Field(description="The parts (at least 2).")


ShapeSpec = Annotated[
    CircleShape
    | EllipseShape
    | SuperellipseShape
    | StarShape
    | TpsShape
    | PolygonShape
    | TextShape
    | ImageShape
    | UnionShape,
    Field(discriminator="kind"),
]

UnionShape.model_rebuild()
