"""Limits and bounded number types of the scenario schema."""

from __future__ import annotations

from swarm_pymunk.schema.common import (
    integer,
    number,
)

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
