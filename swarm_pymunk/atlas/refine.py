"""Refinement of a breaking point: a sequential design inside the screening bracket (pure).

    refined = refine(evaluate, bracket=(0.01, 0.03), data=screening, log=True, precision=0.05)

Given the bracket where a mode's success crosses 50 % on the ladder (the last level at
>= 50 % and the first below), each round fits the logistic model of `fit` to every run in
the bracket and puts `batch` fresh seeds at the points that narrow the interval most:

- outcomes still separated (no MLE): the bracket's midpoint (on the log axis where the
  factor is log), i.e. bisection of the pass/fail bracket;
- a fit: its estimate x50 and the two ends of its interval (clamped into the bracket), so
  the seeds go where success is between about 15 % and 85 %.

It stops when the interval's half-width is within `precision` of the estimate (0.05: ±5 %)
after at least MIN_RUNS × batch refinement runs, or when `budget` runs are spent. Integer
factors (delay in ticks) bisect to two adjacent integers (either side of the fitted x50
once there is a fit, else the tried levels either side of 50 %) and then add seeds on both
sides, until each has `batch` × 3 runs or the budget is spent: they are reported as that
bracket with the success at each side.

`evaluate(cells)` runs each (x, seed) and returns (x, seed, met) per run (the study runs
them through the store, so a repeated run costs nothing). Every refinement run has a seed
of its own: outcomes of one seed at nearby points are strongly correlated (same start, same
noise), and the interval assumes independent runs.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

from swarm_pymunk.atlas.fit import Fit, fit_logistic

__all__ = ["MIN_RUNS", "Outcome", "Refined", "duration_cells", "refine", "side_rates"]

MIN_RUNS = 4
"""Rounds' worth (× batch) of refinement runs before the precision may stop it: an interval
that is narrow by chance after one or two rounds would otherwise end the refinement early,
and stopping on the first narrow interval lowers its coverage below 95 %."""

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
        runs: runs the refinement added.
        stop: 'precision', 'budget' or 'adjacent' (integer bracket reached and filled).
        integer: (k, k + 1) for an integer factor, else None.
    """

    fit: Fit | None
    bracket: tuple[float, float]
    data: list[Outcome] = field(default_factory=list)
    runs: int = 0
    stop: str = ""
    integer: tuple[int, int] | None = None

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


def refine(  # long: one loop, three designs (integer, separated, fitted)
    evaluate: Evaluate,
    *,
    bracket: tuple[float, float],
    data: Sequence[Outcome],
    log: bool,
    integer: bool = False,
    precision: float = 0.05,
    budget: int = 60,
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
        batch: seeds per point per round.
        first_seed: the first fresh seed (later rounds count on from it).
    """
    lo, hi = min(bracket), max(bracket)
    inside = [d for d in data if lo <= d[0] <= hi]
    out = Refined(None, (lo, hi), list(inside))
    seed = max([first_seed] + [s + 1 for _, s, _ in inside])
    while True:
        out.fit = fit_logistic(*_xy(out.data), log=log, lo=lo, hi=hi)
        if integer:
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
        elif (
            out.fit is not None
            and not out.fit.separated
            and out.fit.halfwidth() <= precision
            and out.runs >= MIN_RUNS * batch
        ):
            out.stop = "precision"
            return out
        else:
            points = _design(out.fit, lo, hi, log, {d[0] for d in out.data})
        if out.runs + batch > budget:
            out.stop = "budget"
            return out
        per = max(1, min(batch, (budget - out.runs) // len(points)))
        cells = [(x, seed + k) for k, x in enumerate(p for p in points for _ in range(per))]
        seed += len(cells)
        new = evaluate(cells)
        if not new:  # nothing came back (every run refused): another round would spin
            out.stop = "budget"
            return out
        out.data += new
        out.runs += len(new)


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
