"""The page's breaking-point section: each point's fitted curve over its runs, and a table.

Per breaking point, one panel: success fraction of the estimation batch's runs at each of
its values (black dots, area ∝ runs, the count written beside; grey rings: the screening's
and the location stage's runs, which the fit does not read), the fitted logistic curve
(blue; a step when the runs are separated), its 95 % interval (shaded) and estimate (red
line), and the refit of the runs rerun at 2.5× the duration (orange dashed) where the check
ran. x is log where the fit is.
"""

from __future__ import annotations

import html
import math
from typing import TYPE_CHECKING, Any

import numpy as np

from swarm_pymunk.atlas.cite import cite
from swarm_pymunk.atlas.points import DURATION_FACTOR, BreakingPoint
from swarm_pymunk.atlas.refine import side_rates

if TYPE_CHECKING:
    from swarm_pymunk.atlas.records import AtlasResult

__all__ = ["point_panel", "points_html"]


def _view(p: BreakingPoint) -> tuple[float, float]:
    """The x range drawn (factor units), inside the screening bracket.

    The batch, the interval and the longer runs' estimate, padded by a quarter of their
    span (on the log axis where the fit is): the transition, not the whole ladder bracket.
    """
    lo, hi = p.refined.bracket
    xs = [x for x, _, _ in (p.refined.estimation or p.refined.data)] + list(p.interval)
    xs += [v for v in (p.duration_estimate, *(p.duration_interval or ())) if v is not None]
    a, b = min(xs), max(xs)
    if p.fit is not None and p.fit.log and a > 0:
        pad = (b / a) ** 0.25 if b > a else 1.1
        a, b = a / pad, b * pad
    else:
        pad = 0.25 * (b - a) if b > a else 0.05 * abs(a) or 1.0
        a, b = a - pad, b + pad
    return max(lo, a) if a < hi else lo, min(hi, b) if b > lo else hi


def point_panel(ax: Any, p: BreakingPoint) -> None:
    """Draw one breaking point into `ax` (see the module docstring)."""
    fitted = p.refined.estimation or p.refined.data  # what the curve was fitted to
    rates = side_rates(fitted)
    xs = np.array(sorted(rates))
    frac = np.array([rates[x][0] / rates[x][1] for x in xs])
    n = np.array([rates[x][1] for x in xs])
    if p.refined.estimation:  # the screening's and the location's runs, in grey
        before = side_rates(p.refined.data[: len(p.refined.data) - len(p.refined.estimation)])
        bx = np.array(sorted(before))
        bf = np.array([before[x][0] / before[x][1] for x in bx])
        bn = np.array([before[x][1] for x in bx])
        ax.scatter(bx, bf, s=12 + 6 * bn, facecolors="none", edgecolors="0.55", zorder=2)
    log = p.fit.log if p.fit is not None else False
    lo, hi = _view(p)
    if log and hi / lo > 3:
        from matplotlib.ticker import NullFormatter

        ax.set_xscale("log")
        ax.xaxis.set_minor_formatter(NullFormatter())
        grid = np.geomspace(lo, hi, 200)
    else:  # a narrow view: plain numbers on a linear axis (the curve is the same)
        from matplotlib.ticker import MaxNLocator

        ax.xaxis.set_major_locator(MaxNLocator(4))
        grid = np.linspace(lo, hi, 200)
    ax.set_xlim(lo, hi)
    c_lo, c_hi = p.interval
    ax.axvspan(c_lo, c_hi, color="#d62728", alpha=0.15, lw=0)
    ax.axvline(p.estimate, color="#d62728", lw=1.2)
    if p.fit is not None:
        ax.plot(grid, p.fit.predict(grid), color="#1f77b4", lw=1.8)
    if p.duration_fit is not None:
        ax.plot(grid, p.duration_fit.predict(grid), "--", color="#ff7f0e", lw=1.4)
    ax.scatter(xs, frac, s=12 + 6 * n, color="k", zorder=3)
    for x, f, k in zip(xs, frac, n, strict=True):
        ax.annotate(str(k), (x, f), textcoords="offset points", xytext=(3, 4), fontsize=7)
    ax.set_ylim(-0.08, 1.12)
    ax.set_yticks([0, 0.5, 1])
    ax.axhline(0.5, color="0.8", lw=0.8, zorder=0)
    ax.tick_params(labelsize=7)
    v, a, b = cite(p.estimate, c_lo, c_hi)
    ax.set_title(f"{p.label}: {v} ({a}–{b})", fontsize=9)
    ax.grid(alpha=0.25)


def _row(p: BreakingPoint) -> str:
    lo, hi = p.interval
    v, a, b = cite(p.estimate, lo, hi)
    dur = "–"
    if p.duration_sensitive is not None:
        d = p.duration_estimate
        moved = "depends on run length" if p.duration_sensitive else "same"
        dur = f"{cite(d, lo, hi)[0] if d is not None else 'all one outcome'} ({moved})"
    kind = "bracket" if p.fit is None or p.fit.separated or p.integer else "95 % CI"
    cells = [
        p.factor.label, p.label + (" (first)" if p.headline else ""), p.side, v,
        f"{a}–{b} ({kind})", f"{p.refined.bracket[0]:g}–{p.refined.bracket[1]:g}",
        str(len(p.refined.data)), str(p.refined.seeds), p.refined.stop, dur,
    ]  # fmt: skip
    return "<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in cells) + "</tr>"


def points_html(result: AtlasResult) -> str:
    """The section: table, then one figure per factor (images as data URIs)."""
    from swarm_pymunk.atlas.figures import img_tag, png_bytes

    if not result.points:
        return "<p>No breaking point inside the ladders: nothing refined.</p>"
    head = [
        "factor", "mode", "side", "estimate", "interval", "ladder bracket", "runs", "seeds",
        "stopped on", f"at {DURATION_FACTOR:g}× the duration",
    ]  # fmt: skip
    table = (
        "<table><tr>"
        + "".join(f"<th>{html.escape(h)}</th>" for h in head)
        + "</tr>"
        + "".join(_row(p) for p in result.points)
        + "</table>"
    )
    figs = []
    names = list(dict.fromkeys(p.factor.name for p in result.points))
    for name in names:
        mine = [p for p in result.points if p.factor.name == name]
        cols = min(4, len(mine))
        rows = math.ceil(len(mine) / cols)

        def draw(fig: Any, mine: list[BreakingPoint] = mine, cols: int = cols) -> None:
            rows = math.ceil(len(mine) / cols)
            gs = fig.add_gridspec(rows, cols, hspace=0.6, wspace=0.3, bottom=0.18, top=0.82)
            for k, p in enumerate(mine):
                point_panel(fig.add_subplot(gs[k // cols, k % cols]), p)
            fig.suptitle(f"{mine[0].factor.label} ({mine[0].factor.name})", fontsize=10)

        figs.append(
            img_tag(png_bytes(draw, 3.3 * cols, 2.6 * rows + 0.4), f"{name} breaking points")
        )
    note = (
        "<p class='note'>Black dots: success fraction of the estimation batch's runs at each "
        "of its values (the number: runs), the only runs the curve is fitted to; grey rings: "
        "the screening's and the location stage's runs; blue: the fitted logistic curve; red: "
        "estimate and 95 % interval (profile likelihood; the bracket where the runs are "
        f"separated); orange dashed: the refit at {DURATION_FACTOR:g}× the duration. Every "
        "value in <code>breaking_points.json</code>."
        "</p>"
    )
    return table + note + "".join(figs)
