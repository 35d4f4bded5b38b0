"""The scenario file, block by block (docs/design.md, the contract of names). Units: m, s, kg, N.

Every block is a frozen pydantic model that rejects unknown keys; defaults are written
out in each result's resolved `scenario.yaml`.
"""

from __future__ import annotations

import math

from pydantic import Field, field_validator, model_validator

from swarm_pymunk.schema.common import (
    Flag,
    Model,
    NonNegativeFloat,
    NonNegativeInt,
    PositiveFloat,
    check_name,
)
from swarm_pymunk.schema.control import (
    Control,
    EdgeList,
    Exploration,
    Graph,
    Interaction,
    ObstacleRepulsion,
    Proximity,
    Repulsion,
    Sensing,
    Steer,
    _PairLaw,
)
from swarm_pymunk.schema.limits import (
    MAX_DURATION,
    MAX_EXPONENT,
    MAX_FPS,
    MAX_ITERATIONS,
    MAX_SIDE,
    MAX_SPEED,
    MIN_DT,
    Duration,
    Exponent,
    Fps,
    Iterations,
    MaxSpeed,
    Side,
    TimeStep,
    Trails,
    VideoSpeed,
)
from swarm_pymunk.schema.output import (
    Metrics,
    Record,
    Render,
    Success,
)
from swarm_pymunk.schema.robots import (
    PHYSICAL_MAX_SPEED,
    PHYSICAL_WHEEL_FRICTION,
    ClusterStart,
    DiffDriveModel,
    PerRobot,
    PointModel,
    PositionsStart,
    RingStart,
    RobotModel,
    Robots,
    Spread,
    Start,
    UniformStart,
)
from swarm_pymunk.schema.shapes import ShapeSpec
from swarm_pymunk.schema.world import (
    BoxObstacle,
    CircleObstacle,
    Event,
    Kick,
    Obstacle,
    PolygonObstacle,
    RemoveRobots,
    ScheduleEntry,
    SegmentObstacle,
    Walls,
)

__all__ = [
    "BoxObstacle",
    "CircleObstacle",
    "ClusterStart",
    "Control",
    "DiffDriveModel",
    "Duration",
    "EdgeList",
    "Event",
    "Exploration",
    "Exponent",
    "Fps",
    "Graph",
    "Interaction",
    "Iterations",
    "Kick",
    "MAX_DURATION",
    "MAX_EXPONENT",
    "MAX_FPS",
    "MAX_ITERATIONS",
    "MAX_SIDE",
    "MAX_SPEED",
    "MIN_DT",
    "MaxSpeed",
    "Metrics",
    "Obstacle",
    "ObstacleRepulsion",
    "PHYSICAL_MAX_SPEED",
    "PHYSICAL_WHEEL_FRICTION",
    "PerRobot",
    "Physics",
    "PointModel",
    "PolygonObstacle",
    "PositionsStart",
    "Proximity",
    "Record",
    "RemoveRobots",
    "Render",
    "Repulsion",
    "RingStart",
    "RobotModel",
    "Robots",
    "Scenario",
    "ScheduleEntry",
    "SegmentObstacle",
    "Sensing",
    "Side",
    "Spread",
    "Start",
    "Steer",
    "Success",
    "TimeStep",
    "Trails",
    "UniformStart",
    "VideoSpeed",
    "Walls",
    "_PairLaw",
]


# ---------------------------------------------------------------- physics


class Physics(Model):
    """The physics engine and the floor."""

    dt: TimeStep = Field(0.01, description="Fixed physics step, s (1e-6 to 1).")
    iterations: Iterations = Field(
        10, description=f"Chipmunk solver iterations per step (at most {MAX_ITERATIONS})."
    )
    collisions: Flag = Field(
        True,
        description="Robot-robot contact. false gives the paper's ideal point robots "
        "(obstacles and walls still collide).",
    )
    ground_drag: NonNegativeFloat = Field(
        0.0, description="Linear floor drag γ, 1/s: dv/dt = -γ v (exact exponential per step)."
    )
    ground_friction: NonNegativeFloat = Field(
        0.0, description="Coulomb floor friction coefficient μ (force μ m g against motion)."
    )
    collision_slop: NonNegativeFloat = Field(
        0.005, description="Overlap Chipmunk allows between touching shapes, m."
    )
    gravity: PositiveFloat = Field(9.81, description="g for Coulomb floor friction, m/s².")
    max_speed: MaxSpeed = Field(
        1000.0,
        description="A robot faster than this (m/s) ends the run as failed (blow-up); at most 1e6.",
    )


# ---------------------------------------------------------------- scenario


class Scenario(Model):
    """A whole experiment. Required: robots, shape."""

    name: str = Field(
        "scenario",
        description="Name, a safe slug (letters, digits, '.', '_', '-'); default result dir "
        "renders/<name>/. Default: the file's name.",
    )
    seed: NonNegativeInt = Field(0, description="The one seed of the run.")
    duration: Duration = Field(30.0, description="Simulated time, s (at most 1e9).")
    physics: Physics = Field(default_factory=Physics)
    control: Control = Field(default_factory=Control)
    sensing: Sensing = Field(default_factory=Sensing)
    robots: Robots
    shape: ShapeSpec
    schedule: list[ScheduleEntry] = Field(
        default_factory=list,
        max_length=100,
        description="Target shapes switched to in turn (at most 100; each is built up front).",
    )
    obstacles: list[Obstacle] = Field(default_factory=list)
    arena: Walls | None = Field(None, description="Walls around the world, or none (null).")
    events: list[Event] = Field(default_factory=list)
    record: Record = Field(default_factory=Record)
    metrics: Metrics = Field(default_factory=Metrics)
    render: Render = Field(default_factory=Render)

    @field_validator("name")
    @classmethod
    def _safe_name(cls, name: str) -> str:
        return check_name(name)

    @model_validator(mode="after")
    def _floor_of_diffdrive(self) -> Scenario:
        if self.robots.model.kind == "diffdrive" and self.physics.ground_friction > 0:
            raise ValueError(
                "physics.ground_friction: expected 0 with robots.model diffdrive (the floor "
                "acts on wheels through robots.model.wheel_friction), got "
                f"{self.physics.ground_friction}"
            )
        return self

    @field_validator("arena", mode="before")
    @classmethod
    def _arena_none(cls, value: object) -> object:
        return None if value == "none" else value  # "no arena" is spelt `none`

    @property
    def control_period(self) -> float:
        """Control period, s (default: one physics step)."""
        return self.control.period if self.control.period is not None else self.physics.dt

    @property
    def substeps(self) -> int:
        """Physics steps per control tick."""
        return max(1, round(self.control_period / self.physics.dt))

    @property
    def sensing_range(self) -> float:
        """Sensing radius for robots, m: the explicit value or the largest pair-law range."""
        if self.sensing.range is not None:
            return self.sensing.range
        pairs = (ix.range for ix in self.control.interactions if ix.kind != "obstacle")
        return max(pairs, default=0.0)

    @property
    def record_stride(self) -> int:
        """Physics steps between saved frames (`record.every` beyond the run: first and last)."""
        return max(1, round(min(self.record.every, self.duration) / self.physics.dt))

    @property
    def point_drive(self) -> tuple[float | None, float | None]:
        """(top speed m/s, traction μ) of point robots, `auto` resolved (None: unlimited)."""
        model = self.robots.model
        if model.kind != "point":
            return None, None
        physical = self.physics.collisions
        speed = model.max_speed
        mu = model.wheel_friction
        if speed == "auto":
            speed = PHYSICAL_MAX_SPEED if physical else None
        if mu == "auto":
            mu = PHYSICAL_WHEEL_FRICTION if physical else None
        return speed, mu

    @property
    def n_steps(self) -> int:
        """Physics steps in the run."""
        return int(math.ceil(self.duration / self.physics.dt - 1e-9))
