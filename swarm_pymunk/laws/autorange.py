"""`range: auto` for repulsion: a δ at which N robots fit on ∂S, and a law that gets them there.

With the paper's δ (N well below N_max(δ), assumption 1) robots stop about δ apart near
where they reach ∂S and leave the rest empty. Covering ∂S needs neighbours to stop about
the spacing at which N fit, so `auto` designs the repulsion law as a whole:

* δ: SLACK × the largest spacing at which N robots stand on ∂S with *every pair* δ apart
  (`spacing_capacity`, a greedy walk over all the boundary's curves; for a schedule, the
  smallest over its targets). Every pair, not only consecutive robots: across a letter's
  stroke thinner than δ, or between a hole and its outline, robots repel too, and a count
  of consecutive circles (the Appendix's N_max) lets twice as many in as can stay on ∂S.
  SLACK leaves room for the uneven share each curve gets from where the robots arrive
  (robots cannot walk from one letter to the next along ∂S). `check` reports this count
  (N_fit) for an auto law, the same rule. Refused (the largest N said) when the robots
  would stand closer than BODIES body diameters; capped by an explicit `sensing.range`.
* floor = FLOOR · δ: r is clipped there, so the push is bounded.
* gain: bounded twice (`auto_law`), so that E of eq. 8 cannot grow: the push at the floor
  at most PUSH · 2 k_s δ per kg (what the shape term pulls with δ off ∂S), and the
  stiffness at the floor small enough for the physics step to damp it.
* cutoff smooth: force and potential go to 0 at δ (no jump of E when a pair meets).

Measured (60 robots, random starts in a 50 m x 16 m box, 10 m tall text, `metrics.tolerance`
0.2 m; `tests/test_autorange.py` runs one through the command): SWARM 100 % of robots on ∂S
after 60 s (ideal points, with or without max_force, and bodies with collisions), HELLO and
KUMAR on diff-drive robots 100 % after 120 s, GO HOME 98 %; a drawn mask 100 %. E never rose
after the first frame. A start with every robot on one side of a long outline (fig4c) spreads
slowly: 82 % on ∂S after 120 s (the unbounded law it replaces pushed 1,400 m/s² at the floor
and flung random starts 50 m apart).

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

__all__ = ["FLOOR", "NEIGHBOURS", "PUSH", "SLACK", "auto_law", "fitting_spacing", "resolve_auto"]

SAMPLES = 32
"""Samples per δ of arc in `spacing_capacity`'s walk."""

SLACK = 0.8
"""δ is this fraction of the largest spacing at which N robots fit on ∂S."""

FLOOR = 0.6
"""The auto law clips r at this fraction of δ."""

NEIGHBOURS = 6
"""Robots that may press on one robot at the floor at once (the hold bound's count)."""

BODIES = 2.0
"""`range: auto` refuses a δ under this many body diameters (robots too many to stand apart)."""

PUSH = 1.0
"""The auto law's largest force (at its floor) over 2 k_s δ, the shape term's pull at δ off ∂S."""

AUTO_KEYS = ("gain", "floor", "cutoff")
"""Repulsion keys that `range: auto` sets (given ones are replaced, with a warning)."""

_cache: Any = None


def spacing_capacity(curves: list[np.ndarray], delta: float, need: int | None = None) -> int:
    """Robots that fit on the closed curves (M_k, 2) with every pair at least δ (m) apart.

    A greedy walk: along each curve in turn, a robot goes at the first point (found to
    δ/2^14 by bisection between samples δ/SAMPLES apart) that is δ or more from every robot
    already placed, on any curve. Unlike the Appendix's walk (consecutive robots only), it
    counts the far side of a stroke thinner than δ and a hole's curve near the outer one,
    which repel as well. On a circle of radius R it gives ⌊π / asin(δ / 2R)⌋. Stops at
    `need` when given.
    """
    from swarm_pymunk.shapes.tangent import resample

    cells: dict[tuple[int, int], list[tuple[float, float]]] = {}
    d2 = delta * delta

    def free(x: float, y: float) -> bool:
        cx, cy = math.floor(x / delta), math.floor(y / delta)
        for key in ((cx + i, cy + j) for i in (-1, 0, 1) for j in (-1, 0, 1)):
            for px, py in cells.get(key, ()):
                if (px - x) ** 2 + (py - y) ** 2 < d2:
                    return False
        return True

    count = 0
    for curve in curves:
        pts = resample(curve, delta / SAMPLES, most=4_000_000)
        arc = np.arange(len(pts) + 1) * (_closed_length(curve) / len(pts))
        xs, ys = pts[:, 0].tolist(), pts[:, 1].tolist()
        i, blocked = 0, False
        while i < len(xs):
            if not free(xs[i], ys[i]):
                i, blocked = i + 1, True
                continue
            x, y, at = xs[i], ys[i], arc[i]
            if blocked:  # the first free point between the previous sample and this one
                lo, hi = 0.0, 1.0
                for _ in range(14):
                    mid = 0.5 * (lo + hi)
                    mx = xs[i - 1] + mid * (xs[i] - xs[i - 1])
                    my = ys[i - 1] + mid * (ys[i] - ys[i - 1])
                    lo, hi = (lo, mid) if free(mx, my) else (mid, hi)
                x, y = xs[i - 1] + hi * (xs[i] - xs[i - 1]), ys[i - 1] + hi * (ys[i] - ys[i - 1])
                at = arc[i - 1] + hi * (arc[i] - arc[i - 1])
            cells.setdefault((math.floor(x / delta), math.floor(y / delta)), []).append((x, y))
            count += 1
            if need is not None and count >= need:
                return count
            # points less than δ along the curve are less than δ away: skip to the last one
            i, blocked = max(i + 1, int(np.searchsorted(arc, at + delta)) - 1), False
    return count


def _closed_length(curve: np.ndarray) -> float:
    return float(np.sum(np.hypot(*np.diff(np.vstack([curve, curve[:1]]), axis=0).T)))


def fitting_spacing(shape: Shape, n: int, resolution: int = 600) -> float:
    """Largest δ at which N robots fit on ∂S every pair δ apart (`spacing_capacity`), m.

    Bisection (to 1e-4 relative) on [L / 8N, 1.05 L / N]; a shape with no closed curve raises
    ValueError.
    """
    from swarm_pymunk.shapes.tangent import closed_curves

    curves, _ = closed_curves(shape.boundary(resolution))
    if not curves:
        raise ValueError("the sampled boundary has no closed curve")
    length = sum(_closed_length(c) for c in curves)
    lo, hi = length / (8.0 * n), 1.05 * length / n
    if spacing_capacity(curves, hi, n) >= n:
        return hi
    while hi - lo > 1e-4 * hi:
        mid = 0.5 * (lo + hi)
        if spacing_capacity(curves, mid, n) >= n:
            lo = mid
        else:
            hi = mid
    return lo


def auto_law(
    delta: float, exponent: int, period: float, shape_gain: float = 1.0, damping: float = 1.0
) -> dict[str, Any]:
    """gain, floor (m), cutoff of the auto law for δ (m), k, control period T (s), k_s, c (1/s).

    The gain is the smaller of two bounds, both of which keep E of eq. 8 from growing:

    * push: the force at the floor (the law's largest, per kg) is PUSH · 2 k_s δ, what the
      shape term pulls a robot δ off ∂S with. A pair started (or passing) closer than the
      floor holds at most the potential of that force over the floor's distance, so the
      swarm cannot be flung apart (an unbounded stiff law turns it into speeds of tens of m/s).
    * hold: at the floor, NEIGHBOURS · ω² · T <= c with ω² = gain·k(k+1)·floor^-(k+2) (the
      stiffness of the law there) and c the damping: the physics step moves a body with
      its old velocity before adding the held acceleration (forward Euler), which damps a
      spring of stiffness ω² only while ω² T < c, so a robot pressed by NEIGHBOURS others at
      the floor still loses energy.
    """
    floor = FLOOR * delta
    k = exponent
    smooth_slope = k * delta ** (-k - 1)  # the smooth cutoff's shift of the force, per gain
    push = PUSH * 2.0 * shape_gain * delta / (k * floor ** (-k - 1) - smooth_slope)
    stiffness = damping / (period * NEIGHBOURS)  # 1/s²: the largest ω² at the floor
    hold = stiffness * floor ** (k + 2) / (k * (k + 1))
    return {"gain": float(min(push, hold)), "floor": float(floor), "cutoff": "smooth"}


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
        c = scenario.control
        law = auto_law(delta, ix.exponent, scenario.control_period, c.shape_gain, c.damping)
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


def largest_count(shape: Shape, closest: float) -> int:
    """Most robots `range: auto` serves on `shape` when they must stand `closest` m apart."""
    from swarm_pymunk.shapes.tangent import closed_curves

    curves, _ = closed_curves(shape.boundary(600))
    return spacing_capacity(curves, closest / SLACK) if curves else 0


def is_auto_law(rep: Any, scenario: Scenario) -> bool:
    """True when a resolved repulsion block is the auto law for its δ.

    So it is when its file said auto, or is a resolved scenario.yaml of one that did.
    """
    if rep.cutoff != "smooth" or rep.floor is None or isinstance(rep.range, str):
        return False
    c = scenario.control
    law = auto_law(rep.range, rep.exponent, scenario.control_period, c.shape_gain, c.damping)
    return rep.floor == law["floor"] and rep.gain == law["gain"]


def spacing_line(shape: Shape, delta: float, n: int) -> tuple[str, str | None]:
    """`check`'s capacity line for the auto law (the rule auto sizes by), and its warning."""
    from swarm_pymunk.shapes.tangent import closed_curves

    curves, _ = closed_curves(shape.boundary(600))
    fit = spacing_capacity(curves, delta) if curves else 0
    line = (
        f"N_fit = {fit} robots every pair δ = {delta:.4g} m apart (the rule range: auto "
        f"sizes by: δ = {SLACK:g} × the spacing at which N fit); N = {n}: "
        + ("ok" if n <= fit else "too many")
    )
    warn = None if n <= fit else f"N = {n} robots do not fit {delta:.4g} m apart: N_fit = {fit}"
    return line, warn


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
    closest = BODIES * 2.0 * scenario.robots.max_radius
    if delta < closest:
        most = min(largest_count(s, closest) for s in shapes)
        raise ValueError(
            f"range: auto cannot spread N = {n} robots on ∂S: they would stand "
            f"{delta:.3g} m apart, under {BODIES:g} body diameters ({closest:.3g} m); at most "
            f"N = {most} robots of radius {scenario.robots.max_radius:g} m fit (or use "
            "smaller robots, or a larger shape)"
        )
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
