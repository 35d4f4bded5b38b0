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


class Metrics(Model):
    """Thresholds of the final metrics."""

    tolerance: PositiveFloat = Field(0.1, description="'On the boundary': distance to ∂S, m.")
    speed_tolerance: PositiveFloat = Field(0.05, description="'At rest': speed, m/s.")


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
