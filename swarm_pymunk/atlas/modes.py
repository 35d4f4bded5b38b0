"""Failure modes kept apart: which success criteria one atlas run met (pure, from its row).

The criteria and their thresholds are the scenario's `metrics.success` keys:

- reached: every robot within metrics.tolerance of ∂S in the last frame
  (boundary_error_max, m);
- no_collision: with repulsion, min_separation >= separation × 2 × the largest radius
  (min_separation, m);
- graph_kept: with proximity, every G_d edge shorter than ε at the end (edges_kept);
- at_rest: at rest on ∂S from some time to the end, speed below metrics.speed_tolerance
  (converged_time, s);
- in_band: every robot within metrics.tolerance of ∂S over the last `window` s, moving or not
  (band_error_max, m).

`steady` picks at_rest or in_band: auto takes in_band for noise factors (a noisy swarm sits on
∂S without ever being still), for motion factors and scenarios whose boundary or obstacles
move (a swarm that escorts a moving ∂S is never at rest), for robots that estimate their
pose, and for scenarios with a schedule or exploration, at_rest otherwise. A run that did
not complete meets none. `band_error_max` is computed in the worker from the recorded
boundary_error_max series (`derived`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from swarm_pymunk.schema.scenario import Scenario

__all__ = [
    "Criterion",
    "NOISE_KEYS",
    "combined",
    "criteria_for",
    "derived",
    "judge",
    "judged",
    "thresholds",
]

NOISE_KEYS = (
    "sensing.noise_std",
    "sensing.self_noise_std",
    "control.actuator_noise_std",
    "robots.localisation.encoder_std",
    "robots.localisation.range_std",
)
"""Factors whose runs never come to rest: `steady: auto` judges them by the band."""


@dataclass(frozen=True, slots=True)
class Criterion:
    """One success criterion: `metric` within [low, high] (None: unbounded).

    Attributes:
        mode: its name (the table in the module docstring).
        label: how the page names it.
        metric: the row value it reads.
        low, high: inclusive bounds, in the metric's units.
    """

    mode: str
    label: str
    metric: str
    low: float | None = None
    high: float | None = None

    def passes(self, row: dict[str, Any]) -> bool:
        """The run completed and its value is a finite number within the bounds."""
        if row.get("status") != "completed":
            return False
        v = row.get(self.metric)
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v):
            return False
        return (self.low is None or v >= self.low) and (self.high is None or v <= self.high)


def steady_mode(scenario: Scenario, key: str | None) -> str:
    """'at_rest' or 'in_band' for runs of the factor setting `key` (None: the nominal)."""
    s = scenario.metrics.success.steady
    if s != "auto":
        return "at_rest" if s == "rest" else "in_band"
    moving = bool(scenario.schedule) or scenario.control.exploration is not None
    moving = moving or scenario.shape.motion is not None
    moving = moving or any(ob.motion is not None for ob in scenario.obstacles)
    estimated = scenario.robots.localisation.kind != "perfect"
    factor_moves = key is not None and (key in NOISE_KEYS or key.startswith("shape.motion"))
    return "in_band" if moving or estimated or factor_moves else "at_rest"


def criteria_for(scenario: Scenario, key: str | None = None) -> list[Criterion]:
    """The criteria that apply to the runs of the factor setting `key` (None: nominal)."""
    m = scenario.metrics
    ok = m.success
    out = []
    if ok.reached:
        out.append(Criterion("reached", "reached ∂S", "boundary_error_max", high=m.tolerance))
    if ok.no_collision and scenario.control.repulsion is not None:
        touch = ok.separation * 2.0 * scenario.robots.max_radius * (1 - 1e-9)
        out.append(Criterion("no_collision", "no collision", "min_separation", low=touch))
    if ok.graph_kept and scenario.control.proximity is not None:
        out.append(Criterion("graph_kept", "G_d kept", "edges_kept", low=1.0))
    if steady_mode(scenario, key) == "at_rest":
        out.append(Criterion("at_rest", "at rest", "converged_time", low=0.0))
    else:
        label = f"in the band over the last {ok.window:g} s"
        out.append(Criterion("in_band", label, "band_error_max", high=m.tolerance))
    return out


def judge(row: dict[str, Any], criteria: list[Criterion]) -> dict[str, bool]:
    """Each mode -> met, for one run's row, and 'all': every criterion met."""
    out = {c.mode: c.passes(row) for c in criteria}
    out["all"] = all(out.values())
    return out


def combined(*criteria: list[Criterion]) -> list[Criterion]:
    """The criteria of runs that set several factors at once (a pair, a grid).

    Every mode of any of the lists, once; when one factor's runs are judged by the band (a
    noise factor), so are the pair's: a swarm that never comes to rest is not judged by rest.
    """
    out: dict[str, Criterion] = {}
    for crit in criteria:
        for c in crit:
            out.setdefault(c.mode, c)
    if "in_band" in out:
        out.pop("at_rest", None)
    return list(out.values())


def judged(rows: list[dict[str, Any]], criteria: list[Criterion]) -> list[dict[str, Any]]:
    """The rows, each with 'success' set to every criterion met (`judge`'s 'all')."""
    return [{**r, "success": judge(r, criteria)["all"]} for r in rows]


def thresholds(criteria: list[Criterion]) -> dict[str, dict[str, float]]:
    """The criteria as sweep success thresholds, metric -> {min, max}: why a run failed."""
    out: dict[str, dict[str, float]] = {}
    for c in criteria:
        bounds = {k: v for k, v in (("min", c.low), ("max", c.high)) if v is not None}
        out[c.metric] = bounds
    return out


def derived(result: Any) -> dict[str, Any]:
    """Row values the criteria read beyond the final metrics, from a finished Result.

    band_error_max: the largest boundary_error_max of the frames in the last
    `metrics.success.window` s (m; None without frames or a finite value).
    """
    times = np.asarray(result.times, dtype=float)
    series = result.series.get("boundary_error_max")
    if series is None or len(times) == 0:
        return {"band_error_max": None}
    window = result.scenario.metrics.success.window
    last = np.asarray(series, dtype=float)[times >= times[-1] - window]
    finite = last[np.isfinite(last)]
    return {"band_error_max": float(finite.max()) if len(finite) == len(last) > 0 else None}
