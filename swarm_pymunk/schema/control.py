"""The scenario's control and sensing blocks: the laws of eq. 4-5, obstacles, exploration."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator

from swarm_pymunk.schema.common import (
    Flag,
    Length,
    Model,
    NonNegativeFloat,
    NonNegativeInt,
    PositiveFloat,
    Probability,
    number,
)
from swarm_pymunk.schema.limits import (
    Exponent,
    MaxSpeed,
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
    range: Length | None = Field(
        None,
        description="m: the steering senses surfaces this near (centre to surface; w = 1 to "
        "half of it, 0 from it on), > 0; default the interaction's range.",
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
    feedforward: Flag = Field(
        False,
        description="Add the target's known motion to eq. 3 (the frame's velocity, "
        "acceleration and turning at each robot): in the shape's frame the closed loop is "
        "then the static one. false: the paper's law on the moving s(q, t), which lags.",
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
