"""The scenario's output blocks: record, metrics, render."""

from __future__ import annotations

from typing import Literal

from pydantic import Field

from swarm_pymunk.schema.common import (
    Flag,
    Model,
    PositiveFloat,
)
from swarm_pymunk.schema.limits import (
    Fps,
    Side,
    Trails,
    VideoSpeed,
)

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
