"""The scenario's robots block: count, bodies, starts and drive models."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_serializer, field_validator, model_validator

from swarm_pymunk.schema.common import (
    COORD_MAX,
    LENGTH_MIN,
    Box,
    FiniteFloat,
    Fraction,
    Length,
    Model,
    NonNegativeFloat,
    Offset,
    PositiveFloat,
    Vec2,
    check_box,
    number,
)
from swarm_pymunk.schema.localisation import LocalisationSpec, PerfectLocalisation

# ---------------------------------------------------------------- robots


class Spread(Model):
    """A per-robot value drawn uniformly from [mean - spread, mean + spread] with the seed."""

    mean: FiniteFloat
    spread: NonNegativeFloat = 0.0


PerRobot = FiniteFloat | Spread


class PositionsStart(Model):
    """Explicit start positions, optionally jittered from the seed."""

    kind: Literal["positions"]
    xy: list[Vec2] = Field(description="One [x, y] per robot, m.")
    jitter: Offset = Field(
        0.0,
        description="Uniform jitter of each coordinate, ±m, drawn from the seed (so that "
        "replicates of a sweep start apart); 0: exactly `xy`.",
    )


class UniformStart(Model):
    """Uniform in a box, with a minimum spacing (rejection sampling from the seed)."""

    kind: Literal["uniform"]
    box: Box = Field(description="[x0, y0, x1, y1], m.")
    min_spacing: Length | None = Field(
        None, description="Minimum centre distance, m; default: 2.2 × the largest radius."
    )

    @field_validator("box")
    @classmethod
    def _box(cls, box: Box) -> Box:
        return check_box(box, "box")


class ClusterStart(Model):
    """A compact hexagonal cluster around `center`, jittered from the seed."""

    kind: Literal["cluster"]
    center: Vec2 = Field((0.0, 0.0), description="Cluster centre, m.")
    spacing: Length | None = Field(
        None, description="Lattice spacing, m; default: 2.5 × the largest radius."
    )
    jitter: Fraction = Field(
        0.0, description="Uniform jitter as a fraction of the free gap (0..1)."
    )


class RingStart(Model):
    """Evenly spaced on a circle."""

    kind: Literal["ring"]
    center: Vec2 = Field((0.0, 0.0), description="Ring centre, m.")
    radius: Length = Field(description="Ring radius, m.")
    phase: FiniteFloat = Field(0.0, description="Angle of robot 0, rad.")
    jitter: Offset = Field(0.0, description="Uniform radial jitter, m.")


Start = Annotated[
    PositionsStart | UniformStart | ClusterStart | RingStart, Field(discriminator="kind")
]


PHYSICAL_MAX_SPEED = 0.22
"""m/s: `max_speed: auto` of point robots that collide (a TurtleBot3 Burger's top speed, as
the diffdrive model's `max_wheel_speed`; at dt = 10 ms contact then holds for bodies of
r ≥ 0.11 m, since 2 v dt ≤ 2 % of the diameter)."""

PHYSICAL_WHEEL_FRICTION = 0.8
"""`wheel_friction: auto` of point robots that collide (rubber on a hard floor, as diffdrive)."""


class PointModel(Model):
    """A force-driven disc: F = m_nominal u at the centre, optionally through a real drive.

    With `max_speed` and `wheel_friction` both null it is the paper's double integrator.
    Their default `auto` is the real drive when robots collide (`physics.collisions`, the
    default: bodies that touch need a finite drive for contact to hold) and the paper's ideal
    point robot when they do not (`Scenario.point_drive`).
    """

    kind: Literal["point"] = "point"
    max_speed: PositiveFloat | Literal["auto"] | None = Field(
        "auto",
        description="Drive top speed, m/s; > 0, null (unlimited, the paper's) or auto (0.22, "
        "a TurtleBot3 Burger's, when physics.collisions is true, else null): the drive never "
        "pushes a robot faster and brakes a faster one with at most its force cap.",
    )
    wheel_friction: number(gt=0, le=10) | Literal["auto"] | None = Field(
        "auto",
        description="Traction μ: the drive force is at most μ m g (true mass m); (0, 10], "
        "null (unlimited, the paper's) or auto (0.8 when physics.collisions is true, else null).",
    )


class DiffDriveModel(Model):
    """A disc with a heading and two wheels; u drives a point `offset` ahead of the axle.

    Defaults: ROBOTIS TurtleBot3 Burger (1 kg, wheel base 0.160 m, wheel radius 0.033 m, top
    speed 0.22 m/s; XL430-W250 motors, stall torque 1.4 N·m at 11.1 V). Its footprint is
    0.105 m in radius; the paper scenarios' robots are 0.3 m.
    """

    kind: Literal["diffdrive"]
    wheel_base: number(gt=0, le=10) = Field(
        0.16, description="Distance between the wheels, m; (0, 10], at most 2 × robots.radius."
    )
    offset: number(gt=0, le=10) = Field(
        0.08,
        description="Distance of the controlled point ahead of the axle, m; (0, 10] (smaller "
        "asks more torque for the same sideways acceleration).",
    )
    max_wheel_force: number(gt=0, le=1e4) = Field(
        42.0,
        description="Stall force of one wheel's motor at the floor, N; (0, 1e4] (Burger: "
        "1.4 N·m / 0.033 m).",
    )
    max_wheel_speed: number(gt=0, le=100) = Field(
        0.22,
        description="No-load speed of a wheel over the floor, m/s; (0, 100]; the motor's force "
        "falls linearly to 0 at this speed.",
    )
    wheel_friction: number(gt=0, le=10) = Field(
        0.8,
        description="Tyre-floor Coulomb coefficient μ: each wheel's force, longitudinal and "
        "lateral together, is at most μ m g / 2; (0, 10] (rubber on a hard floor ≈ 0.6-1).",
    )


RobotModel = Annotated[PointModel | DiffDriveModel, Field(discriminator="kind")]


class Robots(Model):
    """The swarm: pymunk circular bodies."""

    count: Annotated[int, Field(gt=0, le=1_000_000, strict=True)] = Field(
        description="Number of robots N (at most 1,000,000)."
    )
    radius: PerRobot = Field(0.3, description="Body radius, m.")
    mass: PerRobot = Field(1.0, description="True mass, kg.")
    nominal_mass: PositiveFloat | Literal["mean"] | None = Field(
        "mean",
        validate_default=True,
        description="Mass the controller assumes (F = m_nominal u), kg; `mean`: the mean of "
        "the drawn masses.",
    )
    friction: PerRobot = Field(0.5, description="Contact friction coefficient (pymunk).")
    elasticity: PerRobot = Field(0.0, description="Contact elasticity, 0..1 (pymunk).")
    start: Start = Field(description="Initial positions.")
    velocity: Vec2 = Field(
        (0.0, 0.0),
        description="Initial velocity of every robot, [vx, vy] m/s (default: at rest; a "
        "diff-drive robot keeps only the part along its heading).",
    )
    model: RobotModel = Field(
        default_factory=PointModel,
        description="{kind: point} (default, the paper's double integrator) or {kind: "
        "diffdrive, wheel_base, offset, max_wheel_force, max_wheel_speed, wheel_friction}.",
    )
    localisation: LocalisationSpec = Field(
        default_factory=PerfectLocalisation,
        description="How each robot knows its own pose: {kind: perfect} (default), {kind: "
        "noisy, std}, {kind: odometry, encoder_std, heading_std} or {kind: beacons, anchors, "
        "range_std, rate, max_range, encoder_std, heading_std} (docs/localisation.md).",
    )

    @field_validator("nominal_mass", mode="before")
    @classmethod
    def _mean_is_unset(cls, value: object) -> object:
        return None if value == "mean" else value  # stored unset: derived from the draw

    @field_serializer("nominal_mass")
    def _unset_is_mean(self, value: float | None) -> float | str:
        return "mean" if value is None else value

    @model_validator(mode="after")
    def _ranges(self) -> Robots:
        for key, low, high in (
            ("radius", LENGTH_MIN, COORD_MAX),
            ("mass", 0.0, None),
            ("friction", None, None),
            ("elasticity", None, 1.0),
        ):
            v = getattr(self, key)
            lo, hi = (
                (v, v) if isinstance(v, float | int) else (v.mean - v.spread, v.mean + v.spread)
            )
            if low is not None and not lo > low:
                raise ValueError(f"{key}: expected values > {low:g}, got {_show(v)}")
            if key == "radius" and hi > high:
                raise ValueError(f"{key}: expected values <= {high:g} m, got {_show(v)}")
            if key == "friction" and lo < 0:
                raise ValueError(f"{key}: expected values >= 0, got {_show(v)}")
            if key == "elasticity" and (lo < 0 or hi > high):
                raise ValueError(f"{key}: expected values in [0, 1], got {_show(v)}")
        r_min = (
            self.radius
            if isinstance(self.radius, float | int)
            else (self.radius.mean - self.radius.spread)
        )
        if isinstance(self.model, DiffDriveModel) and self.model.wheel_base > 2 * r_min:
            raise ValueError(
                f"model.wheel_base: expected at most 2 × the smallest radius = {2 * r_min:g} m "
                f"(the wheels sit inside the body), got {self.model.wheel_base}"
            )
        if self.start.kind == "positions" and len(self.start.xy) != self.count:
            raise ValueError(
                f"start.xy: expected {self.count} positions (robots.count), "
                f"got {len(self.start.xy)}"
            )
        return self

    @property
    def max_radius(self) -> float:
        """Largest possible body radius, m."""
        r = self.radius
        return float(r) if isinstance(r, float | int) else r.mean + r.spread


def _show(v: object) -> str:
    return repr(v.model_dump()) if isinstance(v, Model) else repr(v)
