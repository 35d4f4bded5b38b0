"""The scenario's `robots.localisation` block: how each robot knows where it is.

`perfect` (the default: the true pose), `noisy` (the true position plus white noise per
control tick), `odometry` (dead reckoning from the robot's own wheel encoders, or for point
robots its commanded motion, from the true start pose) and `beacons` (that odometry fused with
ranges to fixed beacons by an extended Kalman filter on each robot). The model and its
derivation: docs/localisation.md.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from swarm_pymunk.schema.common import Length, Model, NonNegativeFloat, PositiveFloat, Vec2


class PerfectLocalisation(Model):
    """Each robot knows its pose exactly (the paper's assumption)."""

    kind: Literal["perfect"] = "perfect"


class NoisyLocalisation(Model):
    """The true position plus Gaussian white noise, drawn per control tick and robot."""

    kind: Literal["noisy"]
    std: NonNegativeFloat = Field(
        description="Std of the position error per axis, m; >= 0 (what the deprecated "
        "sensing.self_noise_std set)."
    )


_ENCODER = (
    "Wheel-encoder noise, m/√s; >= 0: each wheel's measured travel over a physics step dt "
    "errs by a Gaussian of std encoder_std·√dt (a random walk, independent of dt); for "
    "point robots the same on each axis of the dead-reckoned displacement."
)
_HEADING = (
    "Heading noise, rad/√s; >= 0: a Gaussian of std heading_std·√dt added to each step's "
    "dead-reckoned turn (diff-drive robots; point robots do not steer by heading)."
)


class OdometryLocalisation(Model):
    """Dead reckoning from the robot's own sensors, started from the true pose."""

    kind: Literal["odometry"]
    encoder_std: NonNegativeFloat = Field(0.0, description=_ENCODER)
    heading_std: NonNegativeFloat = Field(0.0, description=_HEADING)


class BeaconLocalisation(Model):
    """Odometry fused with ranges to fixed beacons by an EKF on each robot (x, y, θ)."""

    kind: Literal["beacons"]
    anchors: list[Vec2] = Field(
        min_length=1, max_length=1000, description="Beacon positions [[x, y], ...], m (1 to 1000)."
    )
    range_std: PositiveFloat = Field(
        0.05, description="Std of each range measurement, m; > 0 (UWB: a few cm)."
    )
    rate: PositiveFloat = Field(
        10.0,
        description="Measurements per second to each beacon in range, Hz; at most the control "
        "rate 1 / control.period (it is rounded to a whole number of control ticks).",
    )
    max_range: Length = Field(
        1e6, description="A beacon farther than this (true distance, m) gives no measurement."
    )
    encoder_std: NonNegativeFloat = Field(0.0, description=_ENCODER)
    heading_std: NonNegativeFloat = Field(0.0, description=_HEADING)


LocalisationSpec = Annotated[
    PerfectLocalisation | NoisyLocalisation | OdometryLocalisation | BeaconLocalisation,
    Field(discriminator="kind"),
]
