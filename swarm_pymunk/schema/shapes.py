"""Scenario blocks describing target shapes (`shape:` and `schedule[].shape`) (docs/design.md)."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator

from swarm_pymunk.schema.common import (
    FiniteFloat,
    Flag,
    Length,
    Model,
    Offset,
    Vec2,
    integer,
    number,
)
from swarm_pymunk.schema.motion import Motion
from swarm_pymunk.schema.polygon import check_simple

SuperExponent = number(ge=2.0, le=32.0)
Amplitude = number(ge=0.0, lt=1.0)
Lobes = integer(ge=1, le=1000)
GridResolution = integer(ge=32, le=2000)
FrameRadius = number(ge=0, le=100)
Threshold = number(gt=0, lt=1)


class ShapeBase(Model):
    """Options every shape accepts."""

    normalize: Flag = Field(
        False,
        description="Rescale s by a constant so that |∇s| ≈ 1 on average along the boundary "
        "(same zero set; gains then mean the same on every shape).",
    )
    motion: Motion | None = Field(
        None,
        description="How the shape moves, turns and grows: {kind: linear, ...}, {kind: "
        "waypoints, ...} or {kind: follow, obstacle: i}; null = static.",
    )


class CircleShape(ShapeBase):
    """s = ‖q − center‖ − radius."""

    kind: Literal["circle"]
    center: Vec2 = Field((0.0, 0.0), description="Centre, m.")
    radius: Length = Field(description="Radius, m.")


class EllipseShape(ShapeBase):
    """s = √(ab)(ρ − 1), ρ² = (x'/a)² + (y'/b)² in the frame rotated by `angle`."""

    kind: Literal["ellipse"]
    center: Vec2 = Field((0.0, 0.0), description="Centre, m.")
    a: Length = Field(description="Semi-axis along x', m.")
    b: Length = Field(description="Semi-axis along y', m.")
    angle: FiniteFloat = Field(0.0, description="Rotation of the axes, rad.")


class SuperellipseShape(ShapeBase):
    """Piet Hein's superellipse s = |x'/a|^p + |y'/b|^p − 1 (paper Fig. 1)."""

    kind: Literal["superellipse"]
    center: Vec2 = Field((0.0, 0.0), description="Centre, m.")
    a: Length = Field(7.0, description="Semi-axis along x', m (Fig. 1: 7).")
    b: Length = Field(7.0, description="Semi-axis along y', m (Fig. 1: 7).")
    exponent: SuperExponent = Field(2.5, description="Exponent p, 2 <= p <= 32 (Fig. 1: 2.5).")
    angle: FiniteFloat = Field(0.0, description="Rotation of the axes, rad.")


class StarShape(ShapeBase):
    """Polar star s = ‖q − center‖ − R(θ), R(θ) = R0 (1 + A cos(kθ + θ0))."""

    kind: Literal["star"]
    center: Vec2 = Field((0.0, 0.0), description="Centre q̂, m.")
    radius: Length = Field(description="Mean radius R0, m.")
    amplitude: Amplitude = Field(0.2, description="Relative lobe amplitude A, 0 <= A < 1.")
    lobes: Lobes = Field(5, description="Number of lobes k (at most 1000).")
    phase: FiniteFloat = Field(0.0, description="Phase θ0, rad.")


class GeneralShapeBase(ShapeBase):
    """Options of the fitted (thin-plate-spline) shapes of paper §6.

    Constraint points: points on ∂S (s = 0), each offset by d along the inward (s < 0)
    and outward (s > 0) normals, d clipped where strokes or gaps are thin, valued by their
    distance to ∂S; the explicit `inside`/`outside` points (also valued by distance), the
    `constraints` with their own values, and a `frame` ring of outside points far out.
    """

    eval: Literal["exact", "grid", "auto"] = Field(
        "auto",
        description="How the fitted field is evaluated each tick: the exact TPS sum "
        "(O(m) per robot), a cached bicubic grid (built once), or auto (grid from "
        "128 constraint points up, exact below: the break-even measured by "
        "benchmarks/bench_tps.py).",
    )
    grid_resolution: GridResolution = Field(
        160,
        description="Grid cells per longer side of the shape's box (eval: grid; |Δs| < 1e-3 "
        "× that side near ∂S at 160). The grid covers the constraint points' box padded "
        "by 0.2 × that side; exact evaluation outside.",
    )
    offset: Offset | None = Field(
        None,
        description="Normal offset d of the automatic off-boundary points, m (default: "
        "the spacing of the boundary points); 0 = no automatic offsets.",
    )
    inside: list[Vec2] = Field(
        default_factory=list,
        description="Extra points inside the shape, [x, y] m; s there = −(distance to ∂S).",
    )
    outside: list[Vec2] = Field(
        default_factory=list,
        description="Extra points outside the shape, [x, y] m; s there = +(distance to ∂S).",
    )
    constraints: list[tuple[FiniteFloat, FiniteFloat, FiniteFloat]] = Field(
        default_factory=list,
        description="Extra constraint points [x, y, s] with the value of s given, m (paper "
        "§6: b_i is chosen per point); e.g. to remove a local minimum without moving ∂S.",
    )
    frame: FrameRadius = Field(
        2.0,
        description="Radius of a ring of 64 outside points valued by their distance to ∂S, "
        "as a multiple of half the diagonal of the shape's box; keeps s growing away from "
        "the shape (a bare TPS tilts and turns negative far out). 0 = no ring.",
    )


class _Outlined(GeneralShapeBase):
    """Fitted shapes whose outline is resampled evenly."""

    spacing: Length | None = Field(
        None,
        description="Distance between boundary constraint points along the outline, m "
        "(default: the smaller side of the outline's box / 32, but at least the "
        "outline length / 640).",
    )


class TpsShape(GeneralShapeBase):
    """A thin-plate spline through the given boundary points (s = 0), as in paper §6."""

    kind: Literal["tps"]
    boundary: list[list[Vec2]] = Field(
        min_length=1,
        description="One or more closed curves, each a list of [x, y] points on ∂S in order, "
        "m (at least 3 per curve); used as given, not resampled. Curves nested in an odd "
        "number of others are holes.",
    )


class PolygonShape(_Outlined):
    """A closed simple polygon, resampled and smoothed through a thin-plate spline."""

    kind: Literal["polygon"]
    points: list[Vec2] = Field(
        min_length=3,
        description="Vertices in order around the outline, [x, y] m (3 to 5,000); edges that "
        "cross or fold back are an error naming them.",
    )

    @field_validator("points")
    @classmethod
    def _simple(cls, points: list[Vec2]) -> list[Vec2]:
        return check_simple(points)


MAX_TEXT_CHARACTERS = 1000
"""Longest text shape: 1,000 characters take about 15 s and 200 MB to fit (no swarm draws more)."""


class TextShape(_Outlined):
    """The outline of `text` in `font`, scaled to `height` and centred on `center`."""

    kind: Literal["text"]
    text: str = Field(
        min_length=1,
        max_length=MAX_TEXT_CHARACTERS,
        description=f"The string to draw (at most {MAX_TEXT_CHARACTERS} characters; a newline "
        "starts a second line, a tab is an error, a $ is drawn as itself).",
    )
    height: Length = Field(description="Height of the text's bounding box, m.")
    center: Vec2 = Field((0.0, 0.0), description="Centre of the bounding box, m.")
    font: str = Field(
        "DejaVu Sans",
        description="Font family (matplotlib lookup; an unknown family is an error, not a "
        "fallback), a generic family (sans-serif, serif, monospace), or a .ttf/.otf path "
        "(relative to the scenario file). A character it has no glyph for is an error.",
    )


class ImageShape(_Outlined):
    """The contours of a black-and-white mask image (dark = inside)."""

    kind: Literal["image"]
    path: str = Field(description="Image file (PNG, JPEG, ...), relative to the scenario file.")
    threshold: Threshold = Field(
        0.5, description="Grey level (0..1) separating inside (darker) from outside."
    )
    height: Length = Field(description="Height of the mask's bounding box, m.")
    center: Vec2 = Field((0.0, 0.0), description="Centre of the bounding box, m.")


class UnionShape(ShapeBase):
    """A union of disjoint shapes: s = min over the parts (each part keeps its own field)."""

    kind: Literal["union"]
    shapes: list[ShapeSpec] = Field(
        min_length=2,
        max_length=64,
        description="The parts (2 to 64); their insides must not overlap.",
    )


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
