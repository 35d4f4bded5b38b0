"""`range: auto` for repulsion: a δ that lets N robots cover ∂S, and a law that gets them there.

With the paper's δ (N well below N_max(δ), assumption 1) robots stop about δ apart near
where they reach ∂S and leave the rest empty (fig4c: 54 % `coverage`). Covering ∂S needs
neighbours to stop about L/N apart, so `auto` designs the repulsion law as a whole:

* δ: the largest spacing at which the N robots still fit on ∂S, from the Appendix's walk of
  tangent circles with radius d = δ/2 (consecutive centres δ apart; N_max(δ/2) = N, summed
  over the boundary's components; for a schedule, the smallest over its targets, so that N
  fit on each), times SLACK = 0.95 so the spread chain need not be compressed to close;
  capped by an explicit `sensing.range`. (This gives up assumption 1, N < N_max(δ): that
  assumption leaves room for twice N, which is why half of ∂S stays empty.)
* floor = FLOOR · δ: r is clipped there, so the push is bounded (the force at 0.6 δ).
* gain: the law's stiffest point (its floor) has ω·T = STEP with ω² = gain·k(k+1)·floor^-(k+2)
  and T the control period: as strong as the zero-order-hold controller integrates stably.
  A strong push is what finishes: near δ the r^-k law is feeble (gain 1, δ = 4.4 m: about
  2e-3 m/s²), and robots arriving on one side of ∂S must travel a quarter of its length.
* cutoff smooth: force and potential go to 0 at δ. With this gain the hard cutoff's jump
  (gain·k·δ^-(k+1), hundreds of m/s²) makes robots chatter at gaps near δ.

Measured on fig4c (40 robots, 120 s; `tests/test_autorange.py` runs the command): coverage
1.0, every robot on ∂S, converged at 35.5 s (the paper's δ = 2: 0.54); five starts jittered by
0.25 m converge by 73 s with coverage >= 0.98. The clipped, strong push spreads the robots
across the plane while they approach ∂S (they start within δ of each other); pushed only
along ∂S, a chain of 20 robots cannot spread a quarter of the star in 120 s with c = 1 before
its compression buckles it off ∂S.

Resolved when the scenario is loaded (the targets are built for it, then cached): the loaded
Scenario, its resolved `scenario.yaml` and `check` show the numbers that run.
"""

from __future__ import annotations

import math
import warnings
from typing import TYPE_CHECKING, Any

import numpy as np

from swarm_pymunk.errors import ScenarioWarning

if TYPE_CHECKING:
    from swarm_pymunk.schema.scenario import Scenario
    from swarm_pymunk.shapes.base import Shape

__all__ = ["FLOOR", "SLACK", "STEP", "auto_law", "fitting_spacing", "resolve_auto"]

SLACK = 0.95
"""δ is this fraction of the largest spacing at which N robots fit on ∂S."""

FLOOR = 0.6
"""The auto law clips r at this fraction of δ."""

STEP = 0.6
"""ω·T of the auto law at its floor (T: control period); the hold is unstable near 2."""

AUTO_KEYS = ("gain", "floor", "cutoff")
"""Repulsion keys that `range: auto` sets (given ones are replaced, with a warning)."""

_cache: Any = None


def fitting_spacing(shape: Shape, n: int, resolution: int = 600) -> float:
    """Largest δ with N_max(δ/2) >= n on `shape` (the Appendix's walk), m.

    Bisection on the walk's count (60 halvings of [L/4n, 1.05 L/n]); a shape with no closed
    curve raises ValueError.
    """
    from swarm_pymunk.shapes.tangent import circles_on as _count
    from swarm_pymunk.shapes.tangent import closed_curves as _closed_curves
    from swarm_pymunk.shapes.tangent import curve_length as _length

    curves, _ = _closed_curves(shape.boundary(resolution))
    if not curves:
        raise ValueError("the sampled boundary has no closed curve")
    length = sum(_length(c) for c in curves)
    lo, hi = length / (4.0 * n), 1.05 * length / n
    if _count(curves, hi / 2.0) >= n:
        return hi
    for _ in range(60):
        mid = 0.5 * (lo + hi)
        if _count(curves, mid / 2.0) >= n:
            lo = mid
        else:
            hi = mid
        if hi - lo < 1e-6 * hi:
            break
    return lo


def auto_law(delta: float, exponent: int, period: float) -> dict[str, Any]:
    """gain, floor (m) and cutoff of the auto law for δ (m), k and the control period T (s)."""
    floor = FLOOR * delta
    stiffness = (STEP / period) ** 2  # 1/s²: ω² at the floor
    gain = stiffness * floor ** (exponent + 2) / (exponent * (exponent + 1))
    return {"gain": float(gain), "floor": float(floor), "cutoff": "smooth"}


def resolve_auto(scenario: Scenario, given: dict[int, set[str]] | None = None) -> Scenario:
    """The scenario with every `range: auto` repulsion replaced by numbers (or itself).

    Args:
        scenario: a validated scenario.
        given: interaction index -> keys the file set explicitly (those of AUTO_KEYS are
            replaced with a ScenarioWarning).

    Raises:
        ValueError: the targets have no closed boundary to spread on.
    """
    from swarm_pymunk.schema.scenario import Repulsion

    auto = [
        i
        for i, ix in enumerate(scenario.control.interactions)
        if isinstance(ix, Repulsion) and ix.range == "auto"
    ]
    if not auto:
        return scenario
    delta = _auto_delta(scenario)
    interactions = list(scenario.control.interactions)
    for i in auto:
        ix = interactions[i]
        law = auto_law(delta, ix.exponent, scenario.control_period)
        replaced = sorted((given or {}).get(i, set()) & set(AUTO_KEYS))
        if replaced:
            warnings.warn(
                f"control.interactions.{i}: range: auto sets {', '.join(replaced)} "
                f"(given {', '.join(f'{k} = {getattr(ix, k)}' for k in replaced)}; "
                f"auto: {', '.join(f'{k} = {_fmt(law[k])}' for k in replaced)})",
                ScenarioWarning,
                stacklevel=3,
            )
        interactions[i] = ix.model_copy(update={"range": delta, **law})
    control = scenario.control.model_copy(update={"interactions": interactions})
    return scenario.model_copy(update={"control": control})


def _fmt(v: Any) -> str:
    return f"{v:.4g}" if isinstance(v, float) else str(v)


def _auto_delta(scenario: Scenario) -> float:
    """SLACK × the smallest fitting spacing over the targets, capped by sensing.range, m."""
    global _cache
    from swarm_pymunk.shapes.build import ShapeCache, scenario_shapes

    if _cache is None:
        _cache = ShapeCache(8)
    n = scenario.robots.count
    with warnings.catch_warnings():  # the run builds the targets again and warns then
        warnings.simplefilter("ignore", ScenarioWarning)
        shapes = scenario_shapes(scenario, _cache)
    delta = SLACK * min(fitting_spacing(s, n) for s in shapes)
    cap = scenario.sensing.range
    if cap is not None and cap < delta:
        warnings.warn(
            f"control.interactions: range: auto is capped by sensing.range = {cap} m "
            f"(N = {n} robots would spread {delta:.4g} m apart): part of ∂S stays uncovered",
            ScenarioWarning,
            stacklevel=3,
        )
        delta = cap
    if not math.isfinite(delta) or delta <= 0:
        raise ValueError(f"range: auto found no spacing for {n} robots on the boundary")
    return float(np.float64(delta))
