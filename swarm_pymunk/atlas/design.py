# long: the study's factor table, one ladder per factor (the motion factors too)
"""The atlas's designed study, as pure data: which factors, which levels, which runs.

Three stages, each decided from the results of the one before (so a rerun reaches the same
decisions from the store and resumes):

1. one factor at a time: each factor over its ladder, the others at the scenario's nominal
   (main effects and breaking points); the nominal cell is shared by every ladder;
2. screening of pairs: for every two factors that break, the run with both at their last
   level that still succeeds alone (their *edge*): do two tolerable stresses fail together?
3. two-factor grids for the strongest interactions of stage 2 (heat maps).

Ladders reach well past what the paper's scenarios tolerate (decades for noises, ×8 for
mass, ×5 for δ), so that failure is inside the range; a factor that never fails over its
ladder is reported as holding, one whose levels change nothing as having no effect.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from swarm_pymunk.atlas.localisation import localisation_factors
from swarm_pymunk.schema.scenario import Repulsion, Scenario

__all__ = ["Factor", "Plan", "factors_for", "plan_for"]

JITTER = 0.25
"""m: a `positions` start is jittered per seed by this much, so replicates are real runs."""


@dataclass(frozen=True, slots=True)
class Factor:
    """One axis of the study.

    Attributes:
        name: short id (`mass`, `friction`, ...).
        label: axis label with units.
        key: the dotted scenario key the levels set.
        levels: values of `key` in ladder order (numeric ascending, or categories).
        nominal: the level the other stages hold this factor at (in `levels`).
        context: fixed overrides every run of this factor's ladder takes (e.g. collisions on
            for contact factors of a scenario of ideal points); {} for none.
        log: interpolate breaking points in log10 (multiplicative ladders).
        scale: nominal physical value the levels are quoted against (mass: kg), or None.
        names: display names of categorical levels (same order), or ().
        note: one sentence on what the factor is, for the page.
    """

    name: str
    label: str
    key: str
    levels: tuple[Any, ...]
    nominal: Any
    context: dict[str, Any] = field(default_factory=dict)
    log: bool = False
    scale: float | None = None
    names: tuple[str, ...] = ()
    note: str = ""

    @property
    def numeric(self) -> bool:
        """True for an ordered numeric ladder (breaking points interpolate)."""
        return not self.names

    @property
    def nominal_index(self) -> int:
        """Index of the nominal level."""
        return self.levels.index(self.nominal)

    def level_name(self, value: Any) -> str:
        """How a level is written on the page."""
        if self.names:
            return self.names[self.levels.index(value)]
        return _num(value)


def _num(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.3g}"
    return str(v)


def _ladder(nominal: float, values: list[float]) -> tuple[float, ...]:
    """Values with the nominal inserted, sorted, rounded to 6 significant digits."""
    out = {float(f"{v:.6g}") for v in values} | {float(f"{nominal:.6g}")}
    return tuple(sorted(out))


def _scaled(nominal: float, factors: list[float]) -> tuple[float, ...]:
    return _ladder(nominal, [nominal * f for f in factors])


FULL = {
    "mass": [0.25, 0.5, 1.5, 2, 3, 4, 8],
    "friction": [0.0, 0.25, 0.5, 1.0, 2.0, 4.0],
    "ground_friction": [0.0, 0.001, 0.003, 0.01, 0.03, 0.1, 0.3, 1.0],
    "elasticity": [0.0, 0.25, 0.5, 0.75, 1.0],
    "noise": [0.0, 0.01, 0.03, 0.1, 0.3, 1.0],
    "self_noise": [0.0, 0.01, 0.03, 0.1, 0.3],
    "delay": [0, 1, 2, 5, 10, 20, 50],
    "actuator_noise": [0.0, 0.03, 0.1, 0.3, 1.0, 3.0],
    "delta": [0.25, 0.5, 0.75, 1.25, 1.5, 2, 3, 5],
    "steer": [0.0, 1.0, 2.0, 5.0, 10.0, 20.0],
}
"""Ladders of the full atlas (multiples of the nominal for mass and δ)."""

QUICK = {
    "mass": [0.5, 2, 4, 8],
    "friction": [0.0, 0.5, 2.0],
    "ground_friction": [0.0, 0.003, 0.01, 0.03, 0.3],
    "elasticity": [0.0, 0.5, 1.0],
    "noise": [0.0, 0.03, 0.1, 0.3, 1.0],
    "self_noise": [0.0, 0.03, 0.1, 0.3],
    "delay": [0, 2, 10, 50],
    "actuator_noise": [0.0, 0.1, 0.3, 1.0, 3.0],
    "delta": [0.25, 0.5, 1.5, 2, 3, 5],
    "steer": [0.0, 2.0, 5.0, 10.0],
}
"""Ladders of `--quick` (the same ranges, fewer levels)."""


def factors_for(scenario: Scenario, *, quick: bool = False) -> list[Factor]:  # long: a table
    """The factors of the study of `scenario`, each with its ladder and nominal level."""
    lad = QUICK if quick else FULL
    rb, ph, sn, ct = scenario.robots, scenario.physics, scenario.sensing, scenario.control
    mass = _mean(rb.mass)
    nominal_mass = rb.nominal_mass if rb.nominal_mass is not None else mass
    contact = {} if ph.collisions else {"physics.collisions": True}
    on = " (collisions on)" if contact else ""
    out = [
        Factor(
            "mass",
            "true mass (kg)",
            "robots.mass",
            _scaled(mass, lad["mass"]),
            float(f"{mass:.6g}"),
            context={"robots.nominal_mass": nominal_mass},
            log=True,
            scale=nominal_mass,
            note=f"every robot's true mass; the controller still assumes {nominal_mass:g} kg "
            "(F = m_nominal u)",
        ),
        Factor(
            "friction",
            f"contact friction μ{on}",
            "robots.friction",
            _ladder(_mean(rb.friction), lad["friction"]),
            float(f"{_mean(rb.friction):.6g}"),
            context=contact,
            note="robot-robot and robot-obstacle Coulomb friction (pymunk)",
        ),
        Factor(
            "ground_friction",
            "floor friction μ_floor",
            "physics.ground_friction",
            _ladder(ph.ground_friction, lad["ground_friction"]),
            float(f"{ph.ground_friction:.6g}"),
            note="Coulomb friction with the floor, μ m g against the motion",
        ),
        Factor(
            "elasticity",
            f"elasticity e{on}",
            "robots.elasticity",
            _ladder(_mean(rb.elasticity), lad["elasticity"]),
            float(f"{_mean(rb.elasticity):.6g}"),
            context=contact,
            note="restitution of robot-robot and robot-obstacle contacts",
        ),
        Factor(
            "noise",
            "sensing noise σ (m)",
            "sensing.noise_std",
            _ladder(sn.noise_std, lad["noise"]),
            float(f"{sn.noise_std:.6g}"),
            note="Gaussian noise on every sensed relative position, per axis",
        ),
        Factor(
            "self_noise",
            "self-localisation noise σ (m)",
            "sensing.self_noise_std",
            _ladder(sn.self_noise_std, lad["self_noise"]),
            float(f"{sn.self_noise_std:.6g}"),
            note="error of each robot's own position estimate (the shape term)",
        ),
        Factor(
            "delay",
            "sensing delay (control ticks)",
            "sensing.delay",
            tuple(sorted(set(lad["delay"]) | {sn.delay})),
            sn.delay,
            note=f"relative positions are this many ticks old ({scenario.control_period:g} s each)",
        ),
        Factor(
            "actuator_noise",
            "actuator noise σ_F (N)",
            "control.actuator_noise_std",
            _ladder(ct.actuator_noise_std, [v * nominal_mass for v in lad["actuator_noise"]]),
            float(f"{ct.actuator_noise_std:.6g}"),
            note="Gaussian noise on each force component, per control tick",
        ),
        _model_factor(scenario),
    ]
    delta = _delta_factor(scenario, lad["delta"])
    if delta is not None:
        out.append(delta)
    steer = _steer_factor(scenario, lad["steer"])
    if steer is not None:
        out.append(steer)
    out += localisation_factors(scenario, Factor, quick=quick)
    return out + _motion_factors(scenario, quick)


def _mean(v: Any) -> float:
    return float(getattr(v, "mean", v))


def _model_factor(scenario: Scenario) -> Factor:
    """Robot model: the scenario's, an ideal point, a point with a top speed, a diff-drive.

    A level that resolves to the scenario's own model (e.g. `{kind: point}` where the
    scenario's is the default point) is left out: it would be the same runs.
    """
    robots = scenario.robots

    def resolved(level: dict[str, Any]) -> str:  # the robots block validates the model
        block = {**robots.model_dump(mode="json"), "model": level}
        return _key(type(robots).model_validate(block).model.model_dump(mode="json"))

    base = scenario.robots.model.model_dump(mode="json")
    levels: list[dict[str, Any]] = [base]
    names = [f"{base['kind']} (nominal)"]
    seen = {resolved(base)}
    for level, name in (
        ({"kind": "point"}, "point"),
        ({"kind": "point", "max_speed": 0.5}, "point, 0.5 m/s"),
        ({"kind": "diffdrive"}, "diff-drive (TurtleBot3)"),
    ):
        key = resolved(level)
        if key in seen:
            continue
        seen.add(key)
        levels.append(level)
        names.append(name)
    return Factor(
        "model",
        "robot model",
        "robots.model",
        tuple(levels),
        base,
        names=tuple(names),
        note="the drive between the controller's u and the body",
    )


def _key(v: Any) -> str:
    import json

    return json.dumps(v, sort_keys=True, default=str)


def _delta_factor(scenario: Scenario, factors: list[float]) -> Factor | None:
    """δ of the repulsion, as multiples of the scenario's; None without repulsion."""
    for i, ix in enumerate(scenario.control.interactions):
        if isinstance(ix, Repulsion) and isinstance(ix.range, float):
            return Factor(
                "delta",
                "repulsion range δ (m)",
                f"control.interactions.{i}.range",
                _scaled(ix.range, factors),
                float(f"{ix.range:.6g}"),
                log=True,
                scale=ix.range,
                note="collision-avoidance range of eq. 4 (the sensing range follows it "
                "unless the file sets one)",
            )
    return None


def _steer_factor(scenario: Scenario, gains: list[float]) -> Factor | None:
    """The obstacle interaction's steering gain (0: off); None without that interaction."""
    for i, ix in enumerate(scenario.control.interactions):
        if ix.kind == "obstacle":
            nominal = ix.steer.gain if ix.steer is not None else 0.0
            return Factor(
                "steer",
                "obstacle steering gain (1/s)",
                f"control.interactions.{i}.steer.gain",
                _ladder(nominal, gains),
                float(f"{nominal:.6g}"),
                note="turning rate of the gyroscopic steering along sensed surfaces "
                "(0: off; the direction is the file's, else local)",
            )
    return None


MOTION = {  # name: (key under shape.motion, label, multiples of a reference rate)
    "speed": ("speed", "boundary speed ‖v‖ (m/s)", 0.05),
    "angular_velocity": ("angular_velocity", "boundary turning rate ω (rad/s)", 0.02),
    "scale_rate": ("scale_rate", "boundary growth rate r (1/s)", 0.005),
}
"""The motion factors of a target with a `linear` motion, and the unit of each ladder."""


def _motion_factors(scenario: Scenario, quick: bool) -> list[Factor]:
    """How fast the target moves, turns and grows (levels 0 to 16 units), and feed-forward."""
    motion = scenario.shape.motion
    if motion is None or motion.kind != "linear":
        return []
    steps = [0.0, 1.0, 4.0, 16.0] if quick else [0.0, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0]
    out = []
    for name, (key, label, unit) in MOTION.items():
        now = float(
            math.hypot(*motion.resolved_velocity) if key == "speed" else getattr(motion, key)
        )
        out.append(
            Factor(
                name,
                label,
                f"shape.motion.{key}",
                _ladder(now, [unit * k for k in steps]),
                float(f"{now:.6g}"),
                note="the target's motion (docs/moving.md)",
            )
        )
    ff = scenario.control.feedforward
    out.append(
        Factor(
            "feedforward",
            "feed-forward of the motion",
            "control.feedforward",
            (False, True),
            ff,
            names=("off (the paper's law)", "on"),
            note="control.feedforward",
        )
    )
    return out


@dataclass(frozen=True, slots=True)
class Plan:
    """The atlas's settings: seeds, success, and how much of stages 2 and 3 to run.

    Attributes:
        seeds: replicate seeds of every cell.
        duration: simulated time of every run, s (the scenario's).
        success: metric -> {min/max} (sweep `success` syntax).
        grids: how many two-factor grids stage 3 runs.
        fixed: overrides every run takes (the start jitter).
    """

    seeds: tuple[int, ...]
    duration: float
    success: dict[str, dict[str, float]]
    grids: int
    fixed: dict[str, Any]


def plan_for(scenario: Scenario, *, quick: bool = False) -> Plan:
    """Seeds, success thresholds and stage sizes for `scenario` (see the module docstring).

    Success: completed, converged (at rest on ∂S: `converged_time` not null), every robot
    within metrics.tolerance of ∂S at the end; with repulsion, no two bodies ever touched
    (min_separation >= 2 × radius); with proximity, every G_d edge kept.
    """
    success: dict[str, dict[str, float]] = {
        "converged_time": {"min": 0.0},
        "boundary_error_max": {"max": scenario.metrics.tolerance},
    }
    if scenario.control.repulsion is not None:
        success["min_separation"] = {"min": 2.0 * scenario.robots.max_radius * (1 - 1e-9)}
    if scenario.control.proximity is not None:
        success["edges_kept"] = {"min": 1.0}
    fixed: dict[str, Any] = {}
    start = scenario.robots.start
    if start.kind == "positions" and not getattr(start, "jitter", 0.0):
        fixed["robots.start.jitter"] = JITTER
    return Plan(
        seeds=(0, 1) if quick else (0, 1, 2),
        duration=float(scenario.duration),
        success=success,
        grids=1 if quick else 3,
        fixed=fixed,
    )


def edge_level(factor: Factor, rates: list[float]) -> Any | None:
    """The factor's last level that still succeeds (>= 50 %) before its nearest failure.

    Walks out from the nominal both ways; of the two sides, the one whose first failing
    level is fewer steps away. None when no level fails or the nominal itself fails.
    """
    n = factor.nominal_index
    if not rates[n] >= 0.5:
        return None
    best: tuple[int, int] | None = None  # (steps to the failure, edge index)
    for step in (1, -1):
        i = n
        while 0 <= i + step < len(rates) and rates[i + step] >= 0.5:
            i += step
        if 0 <= i + step < len(rates) and not math.isnan(rates[i + step]):
            steps = abs(i + step - n)
            if best is None or steps < best[0]:
                best = (steps, i)
    if best is None or best[1] == n:  # no failure, or the nearest level already fails
        return None
    return factor.levels[best[1]]
