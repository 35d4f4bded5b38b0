"""Refinement of a breaking point: located adaptively, then estimated on a fixed batch (pure).

    refined = refine(evaluate, bracket=(0.01, 0.03), data=screening, log=True, precision=0.05)

Two stages inside the screening bracket (the last ladder level at >= 50 % and the first
below it):

1. **Location** (adaptive). Each round fits the logistic model of `fit` to every run so far
   in the bracket and puts `batch` fresh seeds where they narrow it most: while the
   outcomes are separated (no MLE), the bracket's midpoint (on the log axis where the
   factor is log), i.e. bisection; once there is a fit, its estimate x50 and the two ends
   of its interval (clamped into the bracket). It ends once a fit with a closed interval
   exists after at least LOCATE_RUNS runs, or once LOCATE_SHARE of the budget is spent with
   a fit. Runs that stay separated are bisected until the bracket is within `precision`
   (then on to the estimation) or the budget is spent (stop 'budget', the interval the
   bisected bracket).
2. **Estimation** (fixed). From the location fit (u50, slope b) the batch's points are fixed
   at u50 + SPREAD / b (success 12 % to 88 % under it; clamped into the bracket), with b the
   lower end of the slope's 1-σ profile interval (`fit.slope_low`: few runs near a steep
   transition make b̂ too steep), and its size n is what that fit's Fisher information
   predicts for a half-width of `precision`, × INFLATE, at least ESTIMATE_MIN, at most what
   the budget leaves. A location that stayed separated (a step sharper than the precision)
   designs the batch as if b = 2 / (the bisected bracket's width): points over twice it.
   The n runs, each a fresh seed, are run in one go, and the published estimate and
   interval are fitted to them alone. Nothing of the batch's outcomes decides its points,
   its size or whether it is published, so its interval has the coverage of a fixed
   design (`benchmarks/atlas_coverage.py` measures it); a rule that stops on the first
   narrow interval does not (it covered 90 % for a nominal 95 %). stop is
   'precision' when the interval came out within the target, 'short' when wider (the
   prediction missed: reported as measured, since topping it up would bring the bias
   back), 'budget' when the budget capped the batch below the predicted size.

Integer factors (delay in ticks) bisect to two adjacent integers (either side of the fitted
x50 once there is a fit, else the tried levels either side of 50 %) and then add seeds on
both sides, until each has `batch` × 3 runs or the budget is spent: they are reported as
that bracket with the success at each side (stop 'adjacent').

`evaluate(cells)` runs each (x, seed) and returns (x, seed, met) per run (the study runs
them through the store, so a repeated run costs nothing). Every refinement run has a seed
of its own: outcomes of one seed at nearby points are strongly correlated (same start, same
noise), and the interval assumes independent runs.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace

import numpy as np

from swarm_pymunk.atlas.fit import CHI2_95, Fit, fit_logistic, slope_low

__all__ = [
    "ESTIMATE_MIN",
    "INFLATE",
    "LOCATE_RUNS",
    "LOCATE_SHARE",
    "LOCATE_WIDTH",
    "Outcome",
    "Refined",
    "SPREAD",
    "duration_cells",
    "estimation_design",
    "refine",
    "side_rates",
]

LOCATE_RUNS = 8
"""Location runs (beyond the screening's) before a closed fit may end the location stage."""

LOCATE_WIDTH = 2.0
"""The location stage ends once its own interval is within this many times the precision:
its slope then sizes the estimation batch well enough."""

LOCATE_SHARE = 0.4
"""Share of the budget the location stage may spend once it has a fit."""

SPREAD = (-2.0, -1.0, 0.0, 1.0, 2.0)
"""The estimation points sit at u50 + SPREAD / b (b the location fit's slope, its 1-σ lower
bound): success 12, 27, 50, 73 and 88 % under it. Wide enough that the batch fixes the
slope (points close together let a flat curve fit almost as well, and the profile interval
does not close); not so wide that the tails, where a real curve departs most from the
logistic, decide the estimate (at ±3 / b a factor whose success is a linear ramp was covered
90 % of the time at ±1 %, at ±2 / b 95 %: benchmarks/atlas_coverage.py)."""

INFLATE = 1.5
"""The estimation batch is this many times the size the location fit predicts: that fit's
slope, from few runs, is often steeper than the truth, which would make the batch short."""

ESTIMATE_MIN = 40
"""The smallest estimation batch (runs): a steep location fit may predict fewer."""

Outcome = tuple[float, int, bool]
"""One run: (factor value, seed, criterion met)."""

Evaluate = Callable[[list[tuple[float, int]]], list[Outcome]]


@dataclass(slots=True)
class Refined:
    """A refined breaking point.

    Attributes:
        fit: the final fit (None: the runs in the bracket are all one outcome).
        bracket: (low, high) of the screening bracket, factor units.
        data: every run in the bracket (screening and refinement).
        runs: runs the refinement added (location and estimation).
        stop: 'precision', 'short', 'budget', 'separated' or 'adjacent' (module docstring).
        integer: (k, k + 1) for an integer factor, else None.
        located: the location stage's fit, from which the estimation batch was designed.
        estimation: the estimation batch's runs, the only ones `fit` is fitted to.
        planned: the batch's size as the location fit predicted it (before the budget cap).
    """

    fit: Fit | None
    bracket: tuple[float, float]
    data: list[Outcome] = field(default_factory=list)
    runs: int = 0
    stop: str = ""
    integer: tuple[int, int] | None = None
    located: Fit | None = None
    estimation: list[Outcome] = field(default_factory=list)
    planned: int = 0

    @property
    def seeds(self) -> int:
        """Distinct seeds among the runs."""
        return len({s for _, s, _ in self.data})


def _mid(a: float, b: float, log: bool) -> float:
    if log and a > 0 and b > 0:
        return math.sqrt(a * b)
    return 0.5 * (a + b)


def _round(x: float) -> float:
    return float(f"{x:.6g}")


def side_rates(data: Sequence[Outcome]) -> dict[float, tuple[int, int]]:
    """Per point x: (runs that met the criterion, runs) of every point in `data`."""
    out: dict[float, tuple[int, int]] = {}
    for x, _, ok in data:
        k, n = out.get(x, (0, 0))
        out[x] = (k + int(ok), n + 1)
    return out


def _integer_bracket(data: Sequence[Outcome], lo: int, hi: int) -> tuple[int, int]:
    """The tightest (pass, fail) pair of tried integers between lo and hi (rates vs 50 %)."""
    rates = {x: k / n for x, (k, n) in side_rates(data).items()}
    passing = lo < hi  # success below the bracket's failure (an 'above' breaking point)
    tried = sorted(x for x in rates if min(lo, hi) <= x <= max(lo, hi))
    p, f = lo, hi
    for x in tried if passing else reversed(tried):
        if rates[x] >= 0.5:
            p = int(x)
        else:
            f = int(x)
            break
    return p, f


def refine(
    evaluate: Evaluate,
    *,
    bracket: tuple[float, float],
    data: Sequence[Outcome],
    log: bool,
    integer: bool = False,
    precision: float = 0.05,
    budget: int = 120,
    batch: int = 4,
    first_seed: int = 100,
) -> Refined:
    """Refine the breaking point inside `bracket` (see the module docstring).

    Args:
        evaluate: runs (x, seed) cells, returns their outcomes.
        bracket: (last level at >= 50 %, first level below), factor units.
        data: runs already made in the bracket (screening), (x, seed, met).
        log: the factor's axis is log10 x.
        integer: the factor takes integer values only.
        precision: target half-width of the interval, relative to the estimate.
        budget: most runs the refinement may add.
        batch: seeds per point per location round.
        first_seed: the first fresh seed (later rounds count on from it).
    """
    lo, hi = min(bracket), max(bracket)
    inside = [d for d in data if lo <= d[0] <= hi]
    out = Refined(None, (lo, hi), list(inside))
    seeds = _Seeds(max([first_seed] + [s + 1 for _, s, _ in inside]))
    if integer:
        return _refine_integer(evaluate, out, bracket, budget, batch, seeds)
    if not _locate(evaluate, out, log, precision, budget, batch, seeds):
        return out
    located = out.located = out.fit
    if located.separated:  # the points span twice the bisected bracket, around its middle
        u = (lambda v: math.log10(v)) if log else (lambda v: v)
        width = abs(u(located.ci_high) - u(located.ci_low))
        sign = -1.0 if located.slope < 0 else 1.0
        located = replace(located, slope=sign * max(SPREAD) / width, separated=False)
        slope = abs(located.slope)
    else:
        slope = slope_low(located, *_xy(out.data))
    points, n = estimation_design(located, lo, hi, precision, slope)
    out.planned = n
    n = min(n, (budget - out.runs) // len(points) * len(points))
    if n < len(points):
        out.stop = "budget"
        return out
    cells = [(x, seeds.take()) for k in range(n // len(points)) for x in points]
    out.estimation = evaluate(cells)
    out.data += out.estimation
    out.runs += len(out.estimation)
    out.fit = fit_logistic(*_xy(out.estimation), log=log, lo=lo, hi=hi)
    within = out.fit is not None and out.fit.halfwidth() <= precision
    out.stop = "precision" if within else ("budget" if n < out.planned else "short")
    return out


class _Seeds:
    """Fresh seeds, counted on from the first."""

    def __init__(self, first: int):
        self.next = first

    def take(self) -> int:
        self.next += 1
        return self.next - 1


def _run(evaluate: Evaluate, out: Refined, points: list[float], per: int, seeds: _Seeds) -> bool:
    """Run `per` fresh seeds at each point into `out`; False when no run came back."""
    cells = [(x, seeds.take()) for x in points for _ in range(per)]
    new = evaluate(cells)
    out.data += new
    out.runs += len(new)
    return bool(new)


def _locate(
    evaluate: Evaluate, out: Refined, log: bool, precision: float, budget: int, batch: int,
    seeds: _Seeds,
) -> bool:  # fmt: skip
    """The location stage (module docstring): True when out.fit can design the estimation."""
    lo, hi = out.bracket
    while True:
        fit = out.fit = fit_logistic(*_xy(out.data), log=log, lo=lo, hi=hi)
        fitted = fit is not None and not fit.separated
        if fitted and out.runs >= LOCATE_RUNS and fit.halfwidth() <= LOCATE_WIDTH * precision:
            return True
        if fitted and out.runs >= LOCATE_SHARE * budget:
            return True
        if not fitted and fit is not None and out.runs >= LOCATE_RUNS:
            if fit.halfwidth() <= precision:  # a step sharper than the precision, so far
                return True
        points = _design(fit, lo, hi, log, {d[0] for d in out.data})
        if out.runs + batch > budget:
            out.stop = "budget"
            return False
        per = max(1, min(batch, (budget - out.runs) // len(points)))
        if not _run(evaluate, out, points, per, seeds):  # every run refused: it would spin
            out.stop = "budget"
            return False


def estimation_design(
    located: Fit, lo: float, hi: float, precision: float, slope: float | None = None
) -> tuple[list[float], int]:
    """The estimation batch (module docstring): its points (factor units) and size (runs).

    Args:
        located: the location stage's fit (not separated).
        lo: low end of the bracket the points are clamped into, factor units.
        hi: its high end.
        precision: the target half-width relative to the estimate.
        slope: |b| to design with (default the fit's): `fit.slope_low` of the location runs.

    Returns:
        The distinct points, and the predicted number of runs (a multiple of their count):
        INFLATE × (1.96 / h)² × var₁(û50), h the target half-width on the fit's axis and
        var₁ the first diagonal entry of the inverse of one run's mean Fisher information
        in (u50, b) at those points, under the location fit.
    """
    log = located.log
    b = abs(located.slope) if slope is None else slope
    sign = -1.0 if located.slope < 0 else 1.0
    a, c = (math.log10(lo), math.log10(hi)) if log else (lo, hi)
    u50 = math.log10(located.estimate) if log and located.estimate > 0 else located.estimate
    u50 = min(max(u50, a), c)  # a location fit may put x50 beyond the bracket: its edge
    u = u50 + np.array(SPREAD) / b
    u = np.unique(np.clip(u, a, c))
    points = sorted({_round(10**v if log else v) for v in u})
    uu = np.log10(points) if log else np.asarray(points)
    p = 1.0 / (1.0 + np.exp(-sign * b * (uu - u50)))
    w = p * (1 - p)
    d = uu - u50  # ∂z/∂u50 = −b, ∂z/∂b = u − u50
    info = np.array(
        [[b * b * w.sum(), -b * (w * d).sum()], [-b * (w * d).sum(), (w * d * d).sum()]]
    )
    info /= len(points)
    det = float(np.linalg.det(info))
    var1 = float(info[1, 1] / det) if det > 1e-12 * max(info[0, 0], 1e-300) else 1.0 / info[0, 0]
    x50 = 10**u50 if log else u50
    h = math.asinh(precision) / math.log(10) if log else precision * abs(x50)
    n = INFLATE * (math.sqrt(CHI2_95) / h) ** 2 * var1
    k = len(points)
    return points, math.ceil(max(n, ESTIMATE_MIN) / k) * k


def _refine_integer(
    evaluate: Evaluate, out: Refined, bracket: tuple[float, float], budget: int, batch: int,
    seeds: _Seeds,
) -> Refined:  # fmt: skip
    """Bisect an integer factor to two adjacent integers, then fill both (module docstring)."""
    lo, hi = out.bracket
    while True:
        out.fit = fit_logistic(*_xy(out.data), log=False, lo=lo, hi=hi)
        p, f = _integer_bracket(out.data, int(bracket[0]), int(bracket[1]))
        if out.fit is not None and not out.fit.separated:  # the fit places it best
            k = min(max(math.floor(out.fit.estimate), int(lo)), int(hi) - 1)
            p, f = (k, k + 1) if bracket[0] < bracket[1] else (k + 1, k)
        out.integer = (min(p, f), max(p, f))
        counts = side_rates(out.data)
        if abs(p - f) <= 1:
            short = [x for x in (p, f) if counts.get(x, (0, 0))[1] < 3 * batch]
            if not short:
                out.stop = "adjacent"
                return out
            points = [float(x) for x in short]
        else:
            points = [float(round(_mid(p, f, False)))]
        if out.runs + batch > budget:
            out.stop = "budget"
            return out
        per = max(1, min(batch, (budget - out.runs) // len(points)))
        if not _run(evaluate, out, points, per, seeds):  # every run refused: it would spin
            out.stop = "budget"
            return out


def _xy(data: Sequence[Outcome]) -> tuple[list[float], list[float]]:
    return [d[0] for d in data], [float(d[2]) for d in data]


def _design(fit: Fit | None, lo: float, hi: float, log: bool, tried: set[float]) -> list[float]:
    """The next round's points (see the module docstring), rounded to 6 digits, in [lo, hi]."""
    if fit is None:
        return [_round(_mid(lo, hi, log))]
    if fit.separated:
        m = _round(_mid(fit.ci_low, fit.ci_high, log))
        if m in tried:  # a tie there (both outcomes): bisect on both sides of it
            return [_round(_mid(fit.ci_low, m, log)), _round(_mid(m, fit.ci_high, log))]
        return [m]
    pts = [fit.estimate, fit.ci_low, fit.ci_high]
    pts = [_round(min(max(p, lo), hi)) for p in pts]
    return sorted(set(pts))


def duration_cells(
    refined: Refined, *, cells: int = 4, seeds: int = 4
) -> list[tuple[float, list[int]]]:
    """The points nearest the estimate, each with its seeds: what the duration check reruns.

    The `cells` distinct points of the refined data closest to the estimate on the axis
    (both sides of it when there are), each with up to `seeds` of the seeds run there.
    """
    if not refined.data:
        return []
    fit = refined.fit
    log = fit.log if fit is not None else False
    centre = fit.estimate if fit is not None else _mid(*refined.bracket, log)

    def dist(x: float) -> float:
        if log and x > 0 and centre > 0:
            return abs(math.log10(x / centre))
        return abs(x - centre)

    by_x: dict[float, list[int]] = {}
    for x, s, _ in refined.data:
        by_x.setdefault(x, []).append(s)
    below = sorted((x for x in by_x if x <= centre), key=dist)
    above = sorted((x for x in by_x if x > centre), key=dist)
    chosen = below[: cells // 2] + above[: cells - cells // 2]
    chosen += [x for x in sorted(by_x, key=dist) if x not in chosen][: cells - len(chosen)]
    return [(x, sorted(set(by_x[x]))[:seeds]) for x in sorted(chosen)]
