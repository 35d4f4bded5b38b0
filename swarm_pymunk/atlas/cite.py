"""Breaking points as sentences, each number to the precision its interval allows.

    cite(0.02143, 0.0203, 0.0226) == ("0.021", "0.020", "0.023")

`cite` rounds the estimate and both ends to the decimal place of the leading digit of the
interval's half-width (±0.00115 → thousandths): no digit is printed that the data do not
support. The sentences name the mode that breaks first, the interval, the runs behind it,
and the duration check.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Any

from swarm_pymunk.atlas.points import DURATION_FACTOR, BreakingPoint
from swarm_pymunk.atlas.refine import side_rates

if TYPE_CHECKING:
    from swarm_pymunk.atlas.design import Factor

__all__ = ["check_sentence", "cite", "points_sentence"]


def _fmt(v: float, place: int) -> str:
    if place >= 0:
        return f"{round(v / 10**place) * 10**place:.0f}"
    return f"{v:.{-place}f}"


def cite(value: float, low: float, high: float) -> tuple[str, str, str]:
    """(value, low, high) rounded to the leading digit of the half-width (module docstring).

    A zero-width or non-finite interval keeps three significant figures.
    """
    half = 0.5 * (high - low)
    if not (math.isfinite(half) and half > 0):
        return tuple(f"{v:.3g}" for v in (value, low, high))  # type: ignore[return-value]
    place = math.floor(math.log10(half))
    return _fmt(value, place), _fmt(low, place), _fmt(high, place)


def _unit(f: Factor) -> str:
    unit = f.label.rsplit("(", 1)[1].rstrip(")") if "(" in f.label else ""
    return "" if not unit or unit == "collisions on" else f" {unit}"


def _one(p: BreakingPoint) -> str:
    """'> 0.021 (95 % CI 0.020–0.023, fitted to ... 40 runs; ...)' or the integer bracket."""
    f, sign = p.factor, ">" if p.side == "above" else "<"
    if p.refined.integer is not None:
        k, k1 = p.refined.integer
        rates = side_rates(p.refined.data)
        sides = ", ".join(
            f"{rates[float(x)][0]}/{rates[float(x)][1]} succeed at {x}"
            for x in (k, k1)
            if float(x) in rates
        )
        return f"between {k} and {k1}{_unit(f)} ({sides})"
    lo, hi = p.interval
    v, a, b = cite(p.estimate, lo, hi)
    n = f"{len(p.refined.data)} runs of {p.refined.seeds} seeds"
    if p.refined.estimation:
        n = f"fitted to an estimation batch of {len(p.refined.estimation)} runs; {n} in all"
    if p.fit is None or p.fit.separated:
        return (
            f"{sign} {v}{_unit(f)}, between {a} and {b} (every run on one side met it, none on "
            f"the other: no finer estimate; {n})"
        )
    ends = f"{'≤ ' if p.fit.open[0] else ''}{a}–{'≥ ' if p.fit.open[1] else ''}{b}"
    return f"{sign} {v}{_unit(f)} (95 % CI {ends}, {n})"


def _duration(p: BreakingPoint) -> str:
    """The duration check's clause: both figures when the estimate moved."""
    if p.duration_sensitive is None:
        return ""
    t = float(p.extra.get("duration", 0.0))
    at, longer = f"{t:g} s", f"{t * DURATION_FACTOR:g} s"
    if p.duration_estimate is None:
        met = "every one" if p.duration_rate >= 0.5 else "none"
        text = f"; depends on run length: at {longer}, {met} of the runs beside it meets it"
        if p.duration_beyond is not None:
            text += f", nor does the crossing lie before {p.duration_beyond:g}"
        return text
    lo, hi = p.interval
    v, w, _ = cite(p.estimate, lo, hi)[0], cite(p.duration_estimate, lo, hi)[0], None
    if p.duration_sensitive and p.duration_interval is not None:
        a, b = p.duration_interval
        w, a, b = cite(p.duration_estimate, a, b)
        return f"; depends on run length: {v} at {at}, {w} ({a}–{b}, bisected) at {longer}"
    if p.duration_sensitive:
        return f"; depends on run length: {v} at {at}, {w} at {longer}"
    return f"; the same at {longer} ({w})"


def points_sentence(name: str, points: list[BreakingPoint]) -> str | None:
    """One sentence on a factor's refined breaking points, headline mode first; None if none."""
    mine = [p for p in points if p.mode != "all"]
    if not mine:
        return None
    parts = []
    for side in ("above", "below"):
        side_points = [p for p in mine if p.side == side]
        if not side_points:
            continue
        head = next((p for p in side_points if p.headline), side_points[0])
        text = f"fails when {_one(head)}, first on {head.label}{_duration(head)}"
        others = [p for p in side_points if p is not head]
        if others:
            text += "; then " + "; ".join(f"{p.label} {_one(p)}" for p in others)
        parts.append(text)
    return f"{name}: " + " — ".join(parts)


def check_sentence(check: dict[str, Any]) -> str:
    """The sentence of one explanation check (`mechanisms`)."""
    if check["check"] == "floor friction dead band":
        pr = check["predicted"]
        text = (
            f"floor friction, dead band: predicted μ* = {pr['median']:.2g} "
            f"({pr['min']:.2g}–{pr['max']:.2g} over ∂S)"
        )
        named = (("measured", "measured"), ("without_interactions", "without interactions"))
        for key, what in named:
            m = check.get(key)
            if m:
                v, a, b = cite(m["estimate"], m["ci_low"], m["ci_high"])
                text += f"; {what}: {v} ({a}–{b})"
        return text
    two_r = check["two_r"]
    touch = [f"{v:g}: {s:.3g} m ({k}/{n} touch)" for v, s, k, n in check["levels"] if s is not None]
    return f"repulsion range δ, closest approach against 2 r = {two_r:g} m: " + ", ".join(touch)
