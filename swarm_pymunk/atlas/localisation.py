"""The atlas's localisation factors: encoder noise, beacon count, beacon rate, range noise.

Only for a scenario whose robots estimate their pose (`robots.localisation` of kind
odometry: the encoder noise; of kind beacons: all four). Pure data, as `design`.
"""

from __future__ import annotations

from typing import Any

from swarm_pymunk.schema.scenario import Scenario

KEY = "robots.localisation"

FULL = {
    "encoder": [0.0, 0.0005, 0.001, 0.002, 0.005, 0.01, 0.03],
    "rate": [0.1, 0.2, 0.5, 1.0, 2.0, 5.0, 10.0],
    "range": [0.01, 0.03, 0.1, 0.3, 1.0, 3.0],
}
"""Ladders of the full atlas (m/√s, Hz, m); rates above the control rate are left out."""
QUICK = {
    "encoder": [0.0, 0.001, 0.005, 0.03],
    "rate": [0.1, 0.5, 2.0, 10.0],
    "range": [0.01, 0.1, 1.0],
}
"""Ladders of `--quick`."""


def localisation_factors(scenario: Scenario, factor: Any, *, quick: bool = False) -> list[Any]:
    """The localisation factors of `scenario` (none for kinds perfect and noisy).

    Args:
        scenario: the study's scenario.
        factor: the `design.Factor` class (passed in: `design` imports this module).
        quick: the `--quick` ladders.
    """
    spec = scenario.robots.localisation
    if spec.kind not in ("odometry", "beacons"):
        return []
    lad = QUICK if quick else FULL
    out = [
        factor(
            "encoder_noise",
            "encoder noise σ_e (m/√s)",
            f"{KEY}.encoder_std",
            _ladder(spec.encoder_std, lad["encoder"]),
            float(f"{spec.encoder_std:.6g}"),
            note="noise of each wheel's measured travel (point robots: of each axis of the "
            "dead-reckoned displacement)",
        )
    ]
    if spec.kind != "beacons":
        return out
    anchors = [list(a) for a in spec.anchors]
    counts = tuple(anchors[:k] for k in range(1, len(anchors) + 1))
    control_rate = 1.0 / scenario.control_period
    rates = [r for r in lad["rate"] if r <= control_rate * (1 + 1e-9)]
    out += [
        factor(
            "beacon_count",
            "beacons (the scenario's first k)",
            f"{KEY}.anchors",
            counts,
            counts[-1],
            names=tuple(f"{k} beacon{'s' if k > 1 else ''}" for k in range(1, len(anchors) + 1)),
            note="how many of the scenario's beacons exist (the first k of its list)",
        ),
        factor(
            "beacon_rate",
            "beacon rate (Hz)",
            f"{KEY}.rate",
            _ladder(spec.rate, rates),
            float(f"{spec.rate:.6g}"),
            log=True,
            note="range measurements per second to each beacon in range",
        ),
        factor(
            "range_noise",
            "range noise σ_r (m)",
            f"{KEY}.range_std",
            _ladder(spec.range_std, lad["range"]),
            float(f"{spec.range_std:.6g}"),
            log=True,
            note="Gaussian noise of each range measurement",
        ),
    ]
    return out


def _ladder(nominal: float, values: list[float]) -> tuple[float, ...]:
    """Values with the nominal inserted, sorted, rounded to 6 significant digits."""
    return tuple(sorted({float(f"{v:.6g}") for v in values} | {float(f"{nominal:.6g}")}))
