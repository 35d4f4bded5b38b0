"""Breaking points per failure mode: screening bracket → refinement → duration check.

For every numeric factor of stage 1 and every mode of `modes` (and 'all', every criterion
at once), the ladder's crossing of 50 % (`analysis.breaking_points`, on that mode's rates)
is refined by `refine` on the atlas's runs, then the cells nearest the estimate are rerun
at DURATION_FACTOR × the duration and refitted (`duration_estimate`): outside the refined
interval, the breaking point depends on the run's length; when every rerun comes out one
way, the crossing is followed at the longer duration (`_follow`). The headline mode of a
factor's side is the one that breaks first (nearest the nominal). `write_json` writes them
all.
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from swarm_pymunk.atlas.analysis import Level, breaking_points
from swarm_pymunk.atlas.design import Factor
from swarm_pymunk.atlas.fit import Fit, fit_logistic
from swarm_pymunk.atlas.modes import Criterion, judge
from swarm_pymunk.atlas.refine import Outcome, Refined, duration_cells, refine, side_rates

__all__ = ["DURATION_FACTOR", "BreakingPoint", "Settings", "find_points", "write_json"]

DURATION_FACTOR = 2.5
"""The duration check reruns the cells beside a breaking point this many times longer."""

JSON_NAME = "breaking_points.json"

FOLLOW_ROUNDS = 4
"""Bisection rounds (4 longer runs each) the duration check may add to follow a crossing that
left the cells it reran (`_follow`)."""

Rows = Callable[[Factor, list[tuple[Any, int]], float], list[dict[str, Any]]]
"""rows(factor, [(value, seed)], duration) -> the runs' rows (run if the store lacks them)."""


@dataclass(frozen=True, slots=True)
class Settings:
    """How far to refine: `precision` (relative half-width), `budget` (runs per point)."""

    precision: float = 0.05
    budget: int = 120
    batch: int = 4
    duration: float = 0.0
    duration_check: bool = True


@dataclass(slots=True)
class BreakingPoint:
    """One refined breaking point of a factor for one mode (see the module docstring).

    Attributes:
        factor, mode, side: which ('above': success is lost as the factor grows).
        fit: the refined fit; None when the runs in the bracket are all one outcome.
        refined: the refinement (its data: every run in the bracket).
        label: the mode's name on the page.
        duration_fit: the fit of the runs at DURATION_FACTOR × the duration, or None.
        duration_rate: fraction of those runs that met the mode (NaN: not checked).
        duration_value: the estimate at the longer duration (`_check_duration`), or None.
        duration_changed: reruns whose outcome differs from the same cell's shorter run.
        duration_interval: the longer runs' interval when the crossing was followed out of
            the rerun cells (`_follow`), else None.
        duration_beyond: the screening level the crossing lies beyond at the longer
            duration (every longer run there had the reruns' outcome too), else None.
        headline: this mode breaks first on this side of this factor.
    """

    factor: Factor
    mode: str
    side: str
    fit: Fit | None
    refined: Refined
    label: str = ""
    duration_fit: Fit | None = None
    duration_rate: float = math.nan
    duration_value: float | None = None
    duration_changed: int = 0
    duration_interval: tuple[float, float] | None = None
    duration_beyond: float | None = None
    headline: bool = False
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def integer(self) -> bool:
        """The factor takes integer values (reported as the integer bracket)."""
        return self.refined.integer is not None

    @property
    def interval(self) -> tuple[float, float]:
        """(low, high) of the 95 % interval (the integer bracket for integer factors)."""
        if self.refined.integer is not None:
            return float(self.refined.integer[0]), float(self.refined.integer[1])
        if self.fit is None:
            return self.refined.bracket
        return self.fit.ci_low, self.fit.ci_high

    @property
    def estimate(self) -> float:
        """The fitted 50 % point (the bracket's middle when the runs are one outcome)."""
        if self.fit is not None:
            return self.fit.estimate
        return 0.5 * sum(self.refined.bracket)

    @property
    def duration_estimate(self) -> float | None:
        """The estimate at the longer duration (None: not checked, or no crossing there)."""
        return self.duration_value

    @property
    def duration_sensitive(self) -> bool | None:
        """The longer runs' estimate lies outside the interval (None: not checked).

        Every rerun with the outcome of its shorter run: not sensitive. Reruns of one
        outcome where the shorter ones had both: the crossing left the cells, sensitive.
        """
        if math.isnan(self.duration_rate):
            return None
        if self.duration_changed == 0:
            return False
        if self.duration_value is None:
            return True
        lo, hi = self.interval
        return not lo <= self.duration_value <= hi

    def record(self) -> dict[str, Any]:
        """The JSON record of breaking_points.json."""
        lo, hi = self.interval
        rates = side_rates(self.refined.data)
        return {
            "factor": self.factor.name,
            "key": self.factor.key,
            "mode": self.mode,
            "side": self.side,
            "estimate": _j(self.estimate),
            "ci_low": _j(lo),
            "ci_high": _j(hi),
            "separated": bool(self.fit is None or self.fit.separated),
            "open": list(self.fit.open) if self.fit is not None else [False, False],
            "bracket": [_j(v) for v in self.refined.bracket],
            "seeds": self.refined.seeds,
            "runs": len(self.refined.data),
            "refinement_runs": self.refined.runs,
            "stop": self.refined.stop,
            "levels": [[_j(x), k, n] for x, (k, n) in sorted(rates.items())],
            "estimation_runs": len(self.refined.estimation),
            "estimation_planned": self.refined.planned,
            "estimation_levels": [
                [_j(x), k, n] for x, (k, n) in sorted(side_rates(self.refined.estimation).items())
            ],
            "duration_sensitive": self.duration_sensitive,
            "duration_estimate": _j(self.duration_estimate),
            "duration_interval": (
                [_j(v) for v in self.duration_interval] if self.duration_interval else None
            ),
            "duration_beyond": _j(self.duration_beyond),
            "headline": self.headline,
            **self.extra,
        }


def _j(v: Any) -> Any:
    if v is None:
        return None
    v = float(v)
    return v if math.isfinite(v) else None


def _integer(f: Factor) -> bool:
    return all(isinstance(v, int) and not isinstance(v, bool) for v in f.levels)


def _log_axis(f: Factor, lo: float, hi: float) -> bool:
    """Log10 for multiplicative ladders: the factor's own flag, or a bracket of ratio >= 2.5."""
    if lo <= 0 or _integer(f):
        return False
    return f.log or hi / lo >= 2.5


def _outcomes(rows: list[dict[str, Any]], f: Factor, crit: list[Criterion], mode: str):
    out: list[Outcome] = []
    for r in rows:
        if r.get("status") == "invalid" or r.get(f.key) is None:
            continue
        out.append((float(r[f.key]), int(r["seed"]), judge(r, crit)[mode]))
    return out


def find_points(  # long: per factor, per mode, per side: refine, then check the duration
    f: Factor,
    ladder_rows: list[dict[str, Any]],
    crit: list[Criterion],
    rows: Rows,
    settings: Settings,
) -> list[BreakingPoint]:
    """The factor's refined breaking points, every mode and side (see the module docstring).

    Args:
        f: a numeric factor.
        ladder_rows: stage 1's rows of its ladder (each with f.key set).
        crit: the criteria that apply to its runs (`modes.criteria_for`).
        rows: runs cells of the factor and returns their rows.
        settings: precision, budget, the duration to multiply.
    """
    out: list[BreakingPoint] = []
    # every mode's refinement counts seeds from the same start: cells two modes both ask
    # for (often the first bisection) are one run, found in the store the second time
    first_seed = 1 + max([int(r["seed"]) for r in ladder_rows] + [99])
    for mode in [c.mode for c in crit] + ["all"]:
        base = _outcomes(ladder_rows, f, crit, mode)
        levels = []
        for v in f.levels:
            got = [ok for x, _, ok in base if x == float(v)]
            rate = sum(got) / len(got) if got else math.nan
            levels.append(Level(v, len(got), rate, math.nan, math.nan, math.nan))
        for br in breaking_points(f, levels):
            a, b = float(br.last_ok), float(br.first_bad)
            log = _log_axis(f, min(a, b), max(a, b))
            integer = _integer(f)

            def evaluate(cells, duration=settings.duration, mode=mode, integer=integer):
                got = rows(f, [(int(x) if integer else x, s) for x, s in cells], duration)
                return _outcomes(got, f, crit, mode)

            refined = refine(
                evaluate, bracket=(a, b), data=base, log=log, integer=integer,
                precision=settings.precision, budget=settings.budget, batch=settings.batch,
                first_seed=first_seed,
            )  # fmt: skip
            label = next((c.label for c in crit if c.mode == mode), "every criterion")
            fit = within_bracket(refined.fit, refined.bracket)
            point = BreakingPoint(f, mode, br.side, fit, refined, label)
            point.extra["duration"] = settings.duration
            if settings.duration_check:
                _check_duration(point, evaluate, settings)
            out.append(point)
    _mark_headlines(out)
    return out


def within_bracket(fit: Fit | None, bracket: tuple[float, float]) -> Fit | None:
    """The fit, or None when its 50 % point is not finite or lies outside the bracket.

    The runs lie in the bracket, so a crossing outside it is an extrapolation, not a
    measurement: the point is then reported as its bracket (like runs of one outcome).
    """
    if fit is None:
        return None
    lo, hi = min(bracket), max(bracket)
    return fit if math.isfinite(fit.estimate) and lo <= fit.estimate <= hi else None


def _check_duration(point: BreakingPoint, evaluate: Any, settings: Settings) -> None:
    """Rerun the cells beside the estimate at DURATION_FACTOR × the duration (same seeds).

    The estimate at the longer duration is the refined estimate moved by the paired shift:
    the fit of the longer runs minus the fit of the same cells' shorter runs (on the fit's
    axis), so the few cells rerun are compared with themselves, not with all the runs.
    """
    cells = [(x, s) for x, seeds in duration_cells(point.refined) for s in seeds]
    if not cells:
        return
    long = evaluate(cells, duration=settings.duration * DURATION_FACTOR)
    if not long:
        return
    short = {(x, s): ok for x, s, ok in point.refined.data}
    point.duration_rate = sum(ok for _, _, ok in long) / len(long)
    point.duration_changed = sum(ok != short.get((x, s), ok) for x, s, ok in long)
    lo, hi = point.refined.bracket
    log = point.fit.log if point.fit is not None else False

    def fit(runs: list[Outcome]) -> Fit | None:
        xs, ys = [x for x, _, _ in runs], [float(ok) for _, _, ok in runs]
        return fit_logistic(xs, ys, log=log, lo=lo, hi=hi)

    point.duration_fit = fit(long)
    before = fit([(x, s, short[(x, s)]) for x, s, _ in long if (x, s) in short])
    if point.duration_changed == 0:
        point.duration_value = point.estimate
    elif point.duration_fit is not None and before is not None:
        u = (lambda v: math.log10(v)) if log else (lambda v: v)
        moved = u(point.estimate) + u(point.duration_fit.estimate) - u(before.estimate)
        point.duration_value = 10**moved if log else moved
    elif point.duration_fit is None and not point.integer:
        _follow(point, long, evaluate, settings)


def _follow(point: BreakingPoint, long: list[Outcome], evaluate: Any, settings: Settings) -> None:
    """Every rerun came out one way: follow the crossing out of the rerun cells (longer runs).

    All met: the crossing moved toward the screening's failing level, so that level is run
    with the rerun seeds; where some fail there, the span between the farthest rerun value
    and it is bisected with the same seeds (at most FOLLOW_ROUNDS rounds, until within the
    precision), and the runs in the last bracket are fitted. All failed: the same toward the
    last passing level. The crossing beyond that level as well: no estimate (None). The
    estimate is of the location kind (its runs chosen as they came), kept with its interval
    (duration_interval) for the finding; the refined interval stays the one to cite.
    """
    duration = settings.duration * DURATION_FACTOR
    met = long[0][2]
    lo, hi = point.refined.bracket
    toward_fail = (point.side == "above") == met  # the crossing lies above the reruns
    xs = [x for x, _, _ in long]
    near, end = (max(xs), hi) if toward_fail else (min(xs), lo)
    seeds = sorted({s for x, s, _ in long if x == near})  # paired: the nearest cell's seeds
    runs = [d for d in long if d[0] == near] + evaluate([(end, s) for s in seeds], duration)
    if all(ok == met for _, _, ok in runs):
        point.duration_beyond = end  # past the screening's level as well
        return
    log = point.fit.log if point.fit is not None else False
    a, b = near, end
    for _ in range(FOLLOW_ROUNDS):
        if abs(b - a) <= settings.precision * abs(a + b):
            break
        m = float(f"{math.sqrt(a * b) if log and a > 0 and b > 0 else 0.5 * (a + b):.6g}")
        got = evaluate([(m, s) for s in seeds], duration)  # m as run: the span's end below
        runs += got
        same = sum(ok == met for _, _, ok in got) >= 0.5 * len(got)  # still the reruns' way
        a, b = (m, b) if same else (a, m)
    inside = [d for d in runs if min(a, b) <= d[0] <= max(a, b)]
    f = fit_logistic([x for x, _, _ in inside], [float(ok) for *_, ok in inside], log=log)
    if f is None:
        f = fit_logistic([x for x, _, _ in runs], [float(ok) for *_, ok in runs], log=log)
    if f is not None:
        point.duration_fit = f
        point.duration_value = f.estimate
        point.duration_interval = (f.ci_low, f.ci_high)


def _mark_headlines(points: list[BreakingPoint]) -> None:
    """Per side, the mode (not 'all') whose estimate is nearest the nominal breaks first."""
    for side in ("above", "below"):
        mine = [p for p in points if p.side == side and p.mode != "all"]
        if not mine:
            continue
        nominal = float(mine[0].factor.nominal)
        first = min(mine, key=lambda p: abs(p.estimate - nominal))
        first.headline = True


def write_json(
    path: Path, scenario: str, points: list[BreakingPoint], meta: dict[str, Any]
) -> Path:
    """Write breaking_points.json: {scenario, ..meta, points: [record, ...]} into `path`."""
    doc = {"scenario": scenario, **meta, "points": [p.record() for p in points]}
    out = path / JSON_NAME
    out.write_text(json.dumps(doc, indent=1, allow_nan=False) + "\n", encoding="utf-8")
    return out
