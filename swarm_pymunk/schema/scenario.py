"""The scenario file, block by block (DESIGN.md §4). Units: m, s, kg, N.

Every block is a frozen pydantic model that rejects unknown keys; defaults are written
out in each result's resolved `scenario.yaml`.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal

from pydantic import Field, field_serializer, field_validator, model_validator

from swarm_pymunk.schema.common import (
    COORD_MAX,
    LENGTH_MIN,
    Box,
    FiniteFloat,
    Flag,
    Fraction,
    Length,
    Model,
    NonNegativeFloat,
    NonNegativeInt,
    Offset,
    PositiveFloat,
    PositiveInt,
    Probability,
    Vec2,
    check_box,
    check_name,
    integer,
    number,
)
from swarm_pymunk.schema.shapes import ShapeSpec

MAX_ITERATIONS = 1000
"""physics.iterations: Chipmunk's default is 10; far more only costs time (and overflows C int)."""
MAX_SPEED = 1e6
"""physics.max_speed, m/s: its square must stay finite."""
MAX_EXPONENT = 32
"""Largest exponent k1, k2 of eq. 4-5: r^-k stays finite for every clipped r."""
MAX_FPS = 240
MAX_SIDE = 8192
"""Largest render.fps and render.size side, px (an 8192² RGBA frame is 256 MiB)."""

MIN_DT = 1e-6
"""Smallest physics.dt, s: with MAX_DURATION, a run's step count stays an exact integer."""
MAX_DURATION = 1e9
"""Longest duration, s (32 years); the memory guard refuses far shorter runs that record."""

TimeStep = number(ge=MIN_DT, le=1.0)
Duration = number(gt=0, le=MAX_DURATION)
Iterations = integer(gt=0, le=MAX_ITERATIONS)
MaxSpeed = number(gt=0, le=MAX_SPEED)
Exponent = integer(ge=2, le=MAX_EXPONENT)
Fps = integer(gt=0, le=MAX_FPS)
Side = integer(ge=2, le=MAX_SIDE)
VideoSpeed = number(ge=1e-3, le=1e6)
Trails = number(ge=0, le=1e6)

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


# ---------------------------------------------------------------- control


class _PairLaw(Model):
    """What eq. 4 and eq. 5 share: an exponent that must be a positive even integer."""

    @field_validator("exponent", check_fields=False)
    @classmethod
    def _even(cls, k: int) -> int:
        if k % 2:
            raise ValueError(f"expected a positive even integer, got {k}")
        return k


class Repulsion(_PairLaw):
    """Collision avoidance, eq. 4: g = gain · r^-k1 on the sensed graph within δ."""

    kind: Literal["repulsion"]
    range: Length | Literal["auto"] = Field(
        2.0,
        description="δ, m: neighbours closer than this repel. auto: 0.8 × the spacing at "
        "which N robots stand on ∂S every pair that far apart (capped by sensing.range; "
        "refused when they would stand closer than two body diameters), with gain, floor "
        "and a smooth cutoff chosen to spread them without E growing "
        "(swarm_pymunk.laws.autorange); resolved when the scenario is loaded.",
    )
    exponent: Exponent = Field(4, description="k1, a positive even integer (at most 32).")
    cutoff: Literal["hard", "smooth"] = Field(
        "hard",
        description="hard: the paper's cutoff at δ (E jumps when an edge appears); smooth: "
        "value and slope shifted to zero at δ, so E is continuous.",
    )
    gain: PositiveFloat = Field(1.0, description="Multiplier of g (paper: 1).")
    floor: Length | None = Field(
        None,
        description="Distances below this are clipped (counted as clip events), m; default δ/20.",
    )

    @property
    def r_floor(self) -> float:
        """The clipping floor on r, m."""
        if self.floor is not None:
            return self.floor
        if self.range == "auto":
            raise ValueError("range: auto is resolved by load_scenario (laws.autorange)")
        return self.range / 20.0


Graph = Literal["path", "ring", "tree"]


class EdgeList(Model):
    """An explicit proximity graph."""

    edges: list[tuple[NonNegativeInt, NonNegativeInt]] = Field(
        description="Undirected edges [i, j] between robot indices (start order)."
    )


class Proximity(_PairLaw):
    """Proximity maintenance, eq. 5: g = gain · (ε − r)^-k2 on a static graph G_d."""

    kind: Literal["proximity"]
    range: Length = Field(10.0, description="ε, m: the barrier edges must stay below.")
    band: Length | None = Field(
        None, description="ε', m: the force acts for ε − ε' <= r < ε; default ε/2."
    )
    exponent: Exponent = Field(4, description="k2, a positive even integer (at most 32).")
    graph: Graph | EdgeList = Field(
        "path",
        description="G_d: path (i to i+1 in start order), ring (path plus N-1 to 0), tree "
        "(a spanning tree of the initial proximity graph r < ε), or {edges: [[i, j], ...]}.",
    )
    cutoff: Literal["hard", "smooth"] = Field(
        "hard",
        description="At r = ε − ε': hard (the paper's) or smooth (value and slope shifted "
        "to zero, E continuous).",
    )
    gain: PositiveFloat = Field(1.0, description="Multiplier of g (paper: 1).")
    floor: Length | None = Field(
        None,
        description="ε − r is clipped below this (counted as clip events), m; default ε'/50.",
    )

    @model_validator(mode="after")
    def _band_below_range(self) -> Proximity:
        if self.band is not None and self.band >= self.range:
            raise ValueError(f"band: expected ε' < ε = {self.range}, got {self.band}")
        return self

    @property
    def band_width(self) -> float:
        """ε', m."""
        return self.band if self.band is not None else self.range / 2.0

    @property
    def gap_floor(self) -> float:
        """The clipping floor on ε − r, m."""
        return self.floor if self.floor is not None else self.band_width / 50.0


class Steer(Model):
    """Gyroscopic steering: F = gain · σ · w(d) · J v by the nearest sensed surface (F · v = 0)."""

    gain: NonNegativeFloat = Field(
        1.0, description="Turning rate at the surface, 1/s (w = 1 there, 0 at the range); >= 0."
    )
    direction: Literal["cw", "ccw", "local"] = Field(
        "local",
        description="ccw / cw: every robot turns its velocity that way; local: each robot "
        "turns towards the side of the nearest surface point relative to its shape pull.",
    )
    scale: Literal["velocity", "pull"] = Field(
        "velocity",
        description="velocity: F = gain · w · J v (gain in 1/s); pull: F = gain · w · "
        "min(‖k_s ∇f‖, ‖rest of u‖) J v / ‖v‖, the shape pull's size (at most the rest of the "
        "command's) turned across the velocity (gain a number; for robots at a top speed).",
    )
    hysteresis: number(ge=0, le=1) = Field(
        1.0,
        description="local: a robot's side z = pull x (to the surface), in [-1, 1], must pass "
        "-hysteresis before its direction flips; in [0, 1] (1: never, while it senses a surface).",
    )


class ObstacleRepulsion(Model):
    """Sensed obstacles: each obstacle or wall surface within range repels like eq. 4.

    g = gain · d^-k, d the distance from the robot's centre to the nearest point of the surface
    (as a range sensor at the centre measures it, and as eq. 4 measures r centre to centre).
    """

    kind: Literal["obstacle"]
    range: Length = Field(
        1.0, description="m: surfaces nearer than this (centre to surface) repel; bounds > 0."
    )
    exponent: Annotated[int, Field(ge=1, le=16, strict=True)] = Field(
        4, description="k, an integer 1..16 (d is not a norm, so k need not be even)."
    )
    gain: PositiveFloat = Field(1.0, description="Multiplier of g, m^(k+2)/s² per kg; > 0.")
    cutoff: Literal["hard", "smooth"] = Field(
        "smooth",
        description="At d = range: hard (the force jumps to 0) or smooth (value and slope "
        "shifted to 0, the default: obstacles are not in the paper).",
    )
    floor: Length | None = Field(
        None,
        description="d is clipped below this (clip events counted; inside a solid obstacle the "
        "push is the floor's, outward), m; default range/20.",
    )

    steer: Steer | None = Field(
        None, description="Gyroscopic steering along sensed surfaces (does no work); null = off."
    )

    @property
    def d_floor(self) -> float:
        """The clipping floor on d, m."""
        return self.floor if self.floor is not None else self.range / 20.0


Interaction = Annotated[Repulsion | Proximity | ObstacleRepulsion, Field(discriminator="kind")]


class Exploration(Model):
    """The paper's random-exploration escape from local minima (§7)."""

    idle_time: PositiveFloat = Field(
        5.0, description="A robot off ∂S and slower than speed_tolerance this long gets a kick, s."
    )
    speed: MaxSpeed = Field(1.0, description="Speed of the random kick, m/s.")


class Control(Model):
    """The controller of eq. 3: u = -k_s ∇f - c v - Σ ∇g."""

    period: PositiveFloat | None = Field(
        None,
        description="Control period, s; a multiple of physics.dt, at most duration; default: dt.",
    )
    damping: PositiveFloat = Field(1.0, description="c > 0, 1/s.")
    shape_gain: PositiveFloat = Field(1.0, description="k_s (paper: 1).")
    max_force: PositiveFloat | None = Field(
        None, description="Actuator limit on ‖F‖, N; null = unlimited."
    )
    actuator_noise_std: NonNegativeFloat = Field(
        0.0,
        description="Std of zero-mean Gaussian noise on each actuator force component (point: "
        "x, y; diffdrive: each wheel), N, drawn per control tick and robot from the seed; >= 0.",
    )
    gain_error: number(ge=0, lt=1) = Field(
        0.0,
        description="Per-robot actuator gain error e: robot i applies (1 + e_i) F, e_i uniform "
        "in [-e, e], drawn once from the seed; a fraction in [0, 1).",
    )
    interactions: list[Interaction] = Field(
        default_factory=list,
        description="Potentials: repulsion and/or proximity (pairs), obstacle (surfaces).",
    )
    exploration: Exploration | None = Field(
        None, description="Random kicks for robots stuck off the boundary; null = off."
    )
    backend: Literal["numba", "numpy"] = Field(
        "numba",
        description="What computes sensing and pair forces, the obstacle push, the drive, the "
        "speed governor and the noise: compiled kernels (numba) or the numpy reference; the "
        "same laws, equal up to rounding.",
    )

    @property
    def repulsion(self) -> Repulsion | None:
        """The eq. 4 interaction, if any (at most one)."""
        return next((ix for ix in self.interactions if isinstance(ix, Repulsion)), None)

    @property
    def proximity(self) -> Proximity | None:
        """The eq. 5 interaction, if any (at most one)."""
        return next((ix for ix in self.interactions if isinstance(ix, Proximity)), None)

    @property
    def obstacle(self) -> ObstacleRepulsion | None:
        """The sensed-obstacle interaction, if any (at most one)."""
        return next((ix for ix in self.interactions if isinstance(ix, ObstacleRepulsion)), None)

    @model_validator(mode="after")
    def _one_of_each(self) -> Control:
        kinds = [ix.kind for ix in self.interactions]
        for kind in ("repulsion", "proximity", "obstacle"):
            if kinds.count(kind) > 1:
                raise ValueError(
                    f"interactions: expected at most one {kind}, got {kinds.count(kind)}"
                )
        return self


# ---------------------------------------------------------------- sensing


class Sensing(Model):
    """What a robot senses: relative positions of robots within range, nothing else."""

    range: Length | None = Field(
        None, description="Sensing radius, m; default: the largest interaction range."
    )
    noise_std: NonNegativeFloat = Field(
        0.0, description="Std of Gaussian noise on each sensed relative position, m (per axis)."
    )
    dropout: Probability = Field(
        0.0, description="Probability that a neighbour in range is missed at a control tick."
    )
    delay: Annotated[int, Field(ge=0, le=10_000, strict=True)] = Field(
        0,
        description="Robots act on relative positions sensed this many control ticks ago "
        "(0..10000).",
    )
    self_noise_std: NonNegativeFloat = Field(
        0.0,
        description="Std of each robot's error in its own position estimate (used by the shape "
        "term), m per axis, drawn per control tick and robot from the seed; >= 0.",
    )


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
    start: Start = Field(description="Initial positions; robots start at rest.")
    model: RobotModel = Field(
        default_factory=PointModel,
        description="{kind: point} (default, the paper's double integrator) or {kind: "
        "diffdrive, wheel_base, offset, max_wheel_force, max_wheel_speed, wheel_friction}.",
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


# ---------------------------------------------------------------- world


class BoxObstacle(Model):
    """A static axis-aligned (or rotated) box."""

    kind: Literal["box"]
    center: Vec2 = Field(description="Centre, m.")
    size: tuple[Length, Length] = Field(description="Width and height, m.")
    angle: FiniteFloat = Field(0.0, description="Rotation, rad.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


class CircleObstacle(Model):
    """A static disc."""

    kind: Literal["circle"]
    center: Vec2 = Field(description="Centre, m.")
    radius: Length = Field(description="Radius, m.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


class SegmentObstacle(Model):
    """A static thick segment (a wall)."""

    kind: Literal["segment"]
    a: Vec2 = Field(description="First end, m.")
    b: Vec2 = Field(description="Second end, m.")
    radius: NonNegativeFloat = Field(0.05, description="Half thickness, m.")
    friction: NonNegativeFloat = Field(0.5, description="Contact friction.")
    elasticity: Fraction = Field(0.0, description="Elasticity.")


class PolygonObstacle(Model):
    """A static convex polygon (pymunk takes the convex hull of the points)."""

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


# ---------------------------------------------------------------- output


class Record(Model):
    """What is saved."""

    every: PositiveFloat = Field(
        0.1, description="Seconds between saved frames (beyond duration: the first and last)."
    )
    velocities: Flag = Field(
        True,
        description="Save every robot's velocity per frame (float32, m/s); the per-frame "
        "max_speed series is kept either way.",
    )
    forces: Flag = Field(
        False,
        description="Also save the actuator force of every frame (float32, N); off by default "
        "to halve what long runs of large swarms keep in memory.",
    )


class Success(Model):
    """What counts as success in an atlas: each criterion is judged, and reported, apart."""

    reached: Flag = Field(
        True, description="Every robot within metrics.tolerance of ∂S in the last frame."
    )
    no_collision: Flag = Field(
        True,
        description="With repulsion: the closest approach of two bodies (min_separation) stays "
        ">= separation × their diameter.",
    )
    separation: PositiveFloat = Field(
        1.0, description="The no-collision threshold, in diameters (2 × the largest radius)."
    )
    graph_kept: Flag = Field(
        True, description="With proximity: every edge of G_d is shorter than ε at the end."
    )
    steady: Literal["auto", "rest", "band"] = Field(
        "auto",
        description="How 'settled' is judged: rest (at rest on ∂S from some time to the end: "
        "speed below metrics.speed_tolerance), band (every robot within metrics.tolerance of ∂S "
        "over the last `window` s, moving or not) or auto (band for noise factors and scenarios "
        "with a schedule or exploration, rest otherwise).",
    )
    window: PositiveFloat = Field(
        10.0, description="The band criterion's stretch at the end of the run, s."
    )


class Metrics(Model):
    """Thresholds of the final metrics."""

    tolerance: PositiveFloat = Field(0.1, description="'On the boundary': distance to ∂S, m.")
    speed_tolerance: PositiveFloat = Field(0.05, description="'At rest': speed, m/s.")
    success: Success = Field(
        default_factory=Success, description="The atlas's success criteria (each kept apart)."
    )


class Render(Model):
    """How videos and figures look."""

    fps: Fps = Field(30, description="Video frames per second (at most 240).")
    size: tuple[Side, Side] | None = Field(
        None,
        description="Width, height, px (each 2 to 8192); null: fitted to the scene's aspect "
        "(HUD band on top).",
    )
    trails: Trails = Field(3.0, description="Trail length, s (0: none).")
    speed: VideoSpeed = Field(1.0, description="Simulated seconds per video second (1e-3 to 1e6).")
    show: list[
        Literal["robots", "trails", "boundary", "edges", "sensing", "heatmap", "hud", "obstacles"]
    ] = Field(
        ["robots", "trails", "boundary", "edges", "hud", "obstacles"],
        description="Layers drawn in videos.",
    )
    color_by: Literal["mass", "speed", "error", "model"] | None = Field(
        None,
        description="Colour final.png's robots by a quantity, with a colour bar: mass (kg), "
        "speed at the end (m/s), error (distance to ∂S, m), model (true mass over the mass "
        "the controller assumes); null: blue on ∂S, orange off it.",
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
        return None if value == "none" else value  # DESIGN.md spells "no arena" as `none`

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
