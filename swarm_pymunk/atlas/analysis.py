"""Breaking points and interactions from the atlas's runs (rates per level, pure).

These are the screening's: where the ladder brackets a crossing of 50 %, the atlas then
refines it with a fitted curve and a 95 % interval (`points`, `refine`, `fit`), and the
findings quote the refined value.

Breaking point (the definition the page and the README quote): for an ordered factor whose
ladder x_0 < ... < x_m holds the nominal x_n, walk from the nominal outward, once upward and
once downward. The breaking point on a side is where the success rate first falls below
50 %: between the last level x_a with rate p_a >= 0.5 and the next x_b with p_b < 0.5, at
p = 0.5 by linear interpolation, x* = x_a + (p_a − 0.5) / (p_a − p_b) · (x_b − x_a), done in
log10 x for multiplicative ladders (mass, δ) and in x otherwise. No crossing on a side: the
factor holds there over its whole range. A nominal below 50 % has no breaking point (the
scenario fails as given). A categorical factor (robot model) lists the levels below 50 %.

Interaction of two factors a, b (stage 2): with each at its edge (the last level that still
succeeds alone), I = p(a) + p(b) − p(nominal) − p(a, b): how much more the pair fails than
the two alone predict (0 for independent effects; 1 when two tolerable stresses together
always fail). Ties and the sign of nothing are broken by the same contrast on the median of
log10(boundary_error_max / tolerance).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from swarm_pymunk.atlas.design import Factor

__all__ = ["Break", "Level", "breaking_points", "interaction", "level_stats", "margin"]


@dataclass(frozen=True, slots=True)
class Level:
    """Outcome of one level of a factor over its replicate runs.

    Attributes:
        value: the level.
        runs: runs that were simulated.
        rate: fraction that succeeded (NaN when none ran).
        converged: median converged time of the converged runs, s (NaN when none).
        coverage: median coverage (NaN when none has it).
        error: median boundary_error_max, m (NaN when none has it).
        failed_on: why runs failed: threshold metric (or the run's status) -> runs.
    """

    value: Any
    runs: int
    rate: float
    converged: float
    coverage: float
    error: float
    failed_on: dict[str, int] = field(default_factory=dict)


@dataclass(frozen=True, slots=True)
class Break:
    """Where a factor's success rate first falls below 50 %, on one side of the nominal.

    Attributes:
        side: 'above' (the factor grows past it) or 'below'.
        value: the interpolated breaking point, in the factor's units.
        position: the same point as a fractional index into the ladder (for plots).
        last_ok: the last level with rate >= 50 %.
        first_bad: the first level below 50 %.
    """

    side: str
    value: float
    position: float
    last_ok: Any
    first_bad: Any


def _median(values: list[float]) -> float:
    v = [x for x in values if isinstance(x, int | float) and math.isfinite(x)]
    return float(np.median(v)) if v else math.nan


def failures(rows: Sequence[dict[str, Any]], success: dict[str, Any]) -> dict[str, int]:
    """Failed runs by reason: the status of a run that did not complete, else each missed threshold.

    `success`: metric -> {min/max}; a missing converged_time means never at rest on ∂S.
    """
    out: dict[str, int] = {}
    for r in rows:
        if r.get("success"):
            continue
        if r.get("status") != "completed":
            why = [str(r.get("status"))]
        else:
            why = [k for k, t in success.items() if not _passes(r.get(k), t)]
        for w in why:
            out[w] = out.get(w, 0) + 1
    return out


def _passes(value: Any, bounds: dict[str, float]) -> bool:
    """`sweep.spec.Threshold.passes`: a finite number within the inclusive bounds."""
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        return False
    lo, hi = bounds.get("min"), bounds.get("max")
    return (lo is None or value >= lo) and (hi is None or value <= hi)


def level_stats(
    value: Any, rows: Sequence[dict[str, Any]], success: dict[str, Any] | None = None
) -> Level:
    """Success rate and medians of one level's rows (rows that did not run left out)."""
    ran = [r for r in rows if r.get("status") != "invalid"]
    rate = sum(bool(r.get("success")) for r in ran) / len(ran) if ran else math.nan
    return Level(
        value=value,
        runs=len(ran),
        rate=rate,
        converged=_median([r.get("converged_time") for r in ran if r.get("converged_time")]),
        coverage=_median([r.get("coverage") for r in ran]),
        error=_median([r.get("boundary_error_max") for r in ran]),
        failed_on=failures(ran, success) if success else {},
    )


def _cross(factor: Factor, a: int, b: int, pa: float, pb: float) -> tuple[float, float]:
    """(value, fractional index) where the rate crosses 0.5 between levels a and b."""
    t = (pa - 0.5) / (pa - pb) if pa != pb else 0.5
    xa, xb = float(factor.levels[a]), float(factor.levels[b])
    if factor.log and xa > 0 and xb > 0:
        value = 10 ** (math.log10(xa) + t * (math.log10(xb) - math.log10(xa)))
    else:
        value = xa + t * (xb - xa)
    return value, a + t * (b - a)


def breaking_points(factor: Factor, levels: Sequence[Level]) -> list[Break]:
    """The factor's breaking points (see the module docstring); [] for a categorical one."""
    if not factor.numeric:
        return []
    n = factor.nominal_index
    rates = [lv.rate for lv in levels]
    if not rates[n] >= 0.5:
        return []
    out = []
    for step, side in ((1, "above"), (-1, "below")):
        i = n
        while 0 <= i + step < len(rates):
            nxt = rates[i + step]
            if math.isnan(nxt):
                break
            if nxt < 0.5:
                value, pos = _cross(factor, i, i + step, rates[i], nxt)
                out.append(Break(side, value, pos, factor.levels[i], factor.levels[i + step]))
                break
            i += step
    return out


def margin(rows: Sequence[dict[str, Any]], tolerance: float) -> float:
    """Median of log10(boundary_error_max / tolerance) (a missing error counts as 1e6 m)."""
    v = []
    for r in rows:
        e = r.get("boundary_error_max")
        e = e if isinstance(e, int | float) and math.isfinite(e) else 1e6
        v.append(math.log10(max(e, 1e-12) / tolerance))
    return float(np.median(v)) if v else math.nan


def interaction(
    nominal: Sequence[dict[str, Any]],
    a: Sequence[dict[str, Any]],
    b: Sequence[dict[str, Any]],
    both: Sequence[dict[str, Any]],
    tolerance: float,
) -> tuple[float, float]:
    """(I on success rates, the same contrast on `margin`) of a pair at its edges."""
    p = [level_stats(None, rows).rate for rows in (nominal, a, b, both)]
    m = [margin(rows, tolerance) for rows in (nominal, a, b, both)]
    return p[1] + p[2] - p[0] - p[3], m[3] - m[1] - m[2] + m[0]
