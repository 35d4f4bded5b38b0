"""The `motion` of a shape: a similarity T(t) that carries it, s(q, t) = s₀(T(t)⁻¹ q).

T(t) maps a point p of the shape as written to q = c + a(t) + σ(t) R(θ(t)) (p − c): an offset
a (m), a rotation θ (rad, counter-clockwise) and a scale σ > 0 about a pivot c (m; default:
the centre of the shape's box). Time counts from the moment the shape becomes the target (0
for `shape`, the switch for a `schedule` entry). The maths is `shapes.motion`.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, field_validator

from swarm_pymunk.schema.common import (
    FiniteFloat,
    Flag,
    Model,
    NonNegativeFloat,
    PositiveFloat,
    Vec2,
    number,
)

Rate = number(ge=-1e3, le=1e3)


class LinearMotion(Model):
    """Constant rates: a(t) = v t, θ(t) = ω t, σ(t) = exp(r t)."""

    kind: Literal["linear"]
    velocity: Vec2 = Field((0.0, 0.0), description="Velocity v of the offset, [vx, vy] m/s.")
    speed: NonNegativeFloat | None = Field(
        None,
        description="‖v‖, m/s, along `velocity`'s direction (+x when it is zero); null: "
        "`velocity` as written. A study's factor: sweeps and the atlas vary it alone.",
    )
    angular_velocity: Rate = Field(0.0, description="ω, rad/s (counter-clockwise positive).")
    pivot: Vec2 | None = Field(
        None, description="Centre c of the rotation and scaling, m; default: the shape's centre."
    )
    scale_rate: Rate = Field(0.0, description="r, 1/s: the scale is exp(r t).")

    @property
    def resolved_velocity(self) -> tuple[float, float]:
        """V, m/s: `velocity`, rescaled to `speed` when that is given."""
        vx, vy = self.velocity
        if self.speed is None:
            return (vx, vy)
        norm = math.hypot(vx, vy)
        if norm == 0.0:
            return (self.speed, 0.0)
        return (self.speed * vx / norm, self.speed * vy / norm)


class Waypoint(Model):
    """The pose of the shape at one time."""

    t: NonNegativeFloat = Field(description="Time, s (strictly increasing along the list).")
    offset: Vec2 = Field((0.0, 0.0), description="Offset a, [x, y] m.")
    angle: FiniteFloat = Field(0.0, description="Rotation θ about the pivot, rad.")
    scale: PositiveFloat = Field(1.0, description="Scale σ about the pivot (> 0).")


class WaypointMotion(Model):
    """A pose interpolated between timed waypoints (held before the first and after the last)."""

    kind: Literal["waypoints"]
    points: list[Waypoint] = Field(
        min_length=2, max_length=10_000, description="The poses, in strictly increasing time."
    )
    interpolation: Literal["linear", "cubic"] = Field(
        "linear",
        description="linear: constant velocity between waypoints; cubic: a cubic spline "
        "through them (continuous velocity and acceleration); the scale is interpolated in "
        "log σ.",
    )
    repeat: Flag = Field(
        False,
        description="Start again from the first waypoint after the last (a jump unless the "
        "last pose equals the first; then a cubic path is periodic).",
    )
    pivot: Vec2 | None = Field(
        None, description="Centre c of the rotation and scaling, m; default: the shape's centre."
    )

    @field_validator("points")
    @classmethod
    def _in_time_order(cls, points: list[Waypoint]) -> list[Waypoint]:
        for k in range(1, len(points)):
            if not points[k].t > points[k - 1].t:
                raise ValueError(
                    f"{k}.t: expected a time after points.{k - 1}.t = "
                    f"{points[k - 1].t:g} s (waypoints in strictly increasing time), "
                    f"got {points[k].t:g}"
                )
        return points


class FollowMotion(Model):
    """The shape rides on a moving obstacle: its pose is that obstacle's."""

    kind: Literal["follow"]
    obstacle: Annotated[int, Field(ge=0, strict=True)] = Field(
        description="Index of the moving obstacle in `obstacles` (its pose, about its centre)."
    )


Motion = Annotated[
    LinearMotion | WaypointMotion | FollowMotion,
    Field(discriminator="kind"),
]
"""A shape's (or an obstacle's) motion."""

Blend = NonNegativeFloat
"""Seconds over which a schedule entry morphs from the previous target (0: a switch)."""

__all__ = [
    "Blend",
    "FollowMotion",
    "LinearMotion",
    "Motion",
    "Waypoint",
    "WaypointMotion",
]
