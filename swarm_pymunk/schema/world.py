"""The scenario's world and time-varying blocks: obstacles, walls, schedule, events."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from swarm_pymunk.schema.common import (
    Box,
    FiniteFloat,
    Fraction,
    Length,
    Model,
    NonNegativeFloat,
    NonNegativeInt,
    PositiveInt,
    Vec2,
    check_box,
)
from swarm_pymunk.schema.limits import (
    MaxSpeed,
)
from swarm_pymunk.schema.motion import LinearMotion, WaypointMotion
from swarm_pymunk.schema.shapes import ShapeSpec

# ---------------------------------------------------------------- world

RigidMotion = Annotated[LinearMotion | WaypointMotion, Field(discriminator="kind")]


class _Movable(Model):
    """An obstacle that may move: a kinematic body carried by a rigid motion."""

    motion: RigidMotion | None = Field(
        None,
        description="How the obstacle moves and turns (linear or waypoints, about its centre; "
        "no scaling): a kinematic body that pushes the robots it meets; null = static.",
    )

    @field_validator("motion")
    @classmethod
    def _rigid(cls, motion: LinearMotion | WaypointMotion | None) -> object:
        if isinstance(motion, LinearMotion) and motion.scale_rate != 0.0:
            raise ValueError(
                f"scale_rate: expected 0 (an obstacle is rigid), got {motion.scale_rate}"
            )
        if isinstance(motion, WaypointMotion):
            for k, point in enumerate(motion.points):
                if point.scale != 1.0:
                    raise ValueError(
                        f"points.{k}.scale: expected 1 (an obstacle is rigid), got {point.scale}"
                    )
        return motion


class BoxObstacle(_Movable):
    """An axis-aligned (or rotated) box."""

    kind: Literal["box"]
    center: Vec2 = Field(description="Centre, m.")
    size: tuple[Length, Length] = Field(description="Width and height, m.")
    angle: FiniteFloat = Field(0.0, description="Rotation, rad.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


class CircleObstacle(_Movable):
    """A disc."""

    kind: Literal["circle"]
    center: Vec2 = Field(description="Centre, m.")
    radius: Length = Field(description="Radius, m.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


class SegmentObstacle(_Movable):
    """A thick segment (a wall)."""

    kind: Literal["segment"]
    a: Vec2 = Field(description="First end, m.")
    b: Vec2 = Field(description="Second end, m.")
    radius: NonNegativeFloat = Field(0.05, description="Half thickness, m.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


class PolygonObstacle(_Movable):
    """A convex polygon (pymunk takes the convex hull of the points)."""

    kind: Literal["polygon"]
    points: list[Vec2] = Field(min_length=3, description="Vertices, m.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


Obstacle = Annotated[
    BoxObstacle | CircleObstacle | SegmentObstacle | PolygonObstacle, Field(discriminator="kind")
]


class Walls(Model):
    """Four static walls around a box."""

    kind: Literal["walls"]
    box: Box = Field(description="Inner edges [x0, y0, x1, y1], m.")
    thickness: Length = Field(0.2, description="Wall thickness, m.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")

    @field_validator("box")
    @classmethod
    def _box(cls, box: Box) -> Box:
        return check_box(box, "box")


# ---------------------------------------------------------------- time-varying


class ScheduleEntry(Model):
    """Switch the target shape at a time or once the formation has converged."""

    at: NonNegativeFloat | Literal["converged"] = Field(
        description="Time of the switch, s, or 'converged' (after the previous target converged)."
    )
    shape: ShapeSpec
    blend: NonNegativeFloat = Field(
        0.0,
        description="Morph from the previous target to this one over this many seconds "
        "after the switch (0: switch at once).",
    )


class RemoveRobots(Model):
    """Robot failures: remove robots from the world."""

    kind: Literal["remove_robots"]
    at: NonNegativeFloat = Field(description="Time, s.")
    robots: list[NonNegativeInt] | None = Field(None, description="Indices to remove.")
    count: PositiveInt | None = Field(None, description="Or: this many, drawn from the seed.")

    @model_validator(mode="after")
    def _one(self) -> RemoveRobots:
        if (self.robots is None) == (self.count is None):
            raise ValueError("expected exactly one of 'robots' or 'count'")
        return self


class Kick(Model):
    """Give robots a velocity in a random direction (a disturbance)."""

    kind: Literal["kick"]
    at: NonNegativeFloat = Field(description="Time, s.")
    robots: Literal["all"] | list[NonNegativeInt] = Field("all", description="Whom to kick.")
    speed: MaxSpeed = Field(1.0, description="Added speed, m/s (at most 1e6).")


Event = Annotated[RemoveRobots | Kick, Field(discriminator="kind")]
