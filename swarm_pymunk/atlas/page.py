"""atlas.html (self-contained: images as data URIs; the two videos beside it) and atlas.png."""

from __future__ import annotations

import html
import math
from typing import TYPE_CHECKING, Any

from swarm_pymunk.atlas import analysis
from swarm_pymunk.atlas.figures import factor_panel, figure_page, heatmap, img_tag, png_bytes
from swarm_pymunk.atlas.text import short

if TYPE_CHECKING:
    from swarm_pymunk.atlas.records import AtlasResult, FactorResult

__all__ = ["write_page"]

_CSS = """
body { font-family: sans-serif; max-width: 1200px; margin: 2em auto; padding: 0 1em;
       color: #222; line-height: 1.45; }
h1 { font-size: 1.6em; } h2 { margin-top: 1.8em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.6em 0 1.2em; font-size: 0.92em; }
td, th { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
th { background: #f3f3f3; } td:first-child, th:first-child { text-align: left; }
tr.nominal td { font-weight: bold; } tr.bad td { color: #b00; }
.findings li { margin: 0.25em 0; } img { max-width: 100%; }
.note { color: #555; font-size: 0.92em; } video { max-width: 49%; }
"""


def _num(v: float, digits: str = ".3g") -> str:
    return "–" if not isinstance(v, int | float) or not math.isfinite(v) else format(v, digits)


def _row(tag: str, *cells: str) -> str:
    return "<tr>" + "".join(f"<{tag}>{html.escape(c)}</{tag}>" for c in cells) + "</tr>"


def _factor_table(fr: FactorResult) -> str:
    f = fr.factor
    head = _row(
        "th",
        "level",
        "runs",
        "success",
        "converged (s, median)",
        "coverage",
        "∂S error max (m, median)",
        "failed on (runs)",
    )
    rows = []
    for k, lv in enumerate(fr.levels):
        cls = "nominal" if k == f.nominal_index else ("bad" if lv.rate < 0.5 else "")
        rows.append(
            f'<tr class="{cls}"><td>{html.escape(f.level_name(lv.value))}'
            f"{' (nominal)' if k == f.nominal_index else ''}</td><td>{lv.runs}</td>"
            f"<td>{_num(lv.rate, '.0%')}</td><td>{_num(lv.converged)}</td>"
            f"<td>{_num(lv.coverage, '.2f')}</td><td>{_num(lv.error)}</td>"
            f"<td>{html.escape(', '.join(f'{k} {n}' for k, n in lv.failed_on.items()))}</td></tr>"
        )
    breaks = "; ".join(
        f"{b.side} the nominal: {b.value:.3g} (between {f.level_name(b.last_ok)} and "
        f"{f.level_name(b.first_bad)})"
        for b in fr.breaks
    )
    note = f"<p class='note'>{html.escape(f.note)}; key <code>{html.escape(f.key)}</code>"
    if f.context:
        note += f"; every run of this ladder also sets {html.escape(str(f.context))}"
    note += _drive_note(f.context) + "</p>"
    extra = f"<p><b>Breaking point:</b> {html.escape(breaks)}</p>" if breaks else ""
    if fr.no_effect:
        extra += f"<p><b>{html.escape(fr.no_effect)}</b></p>"
    return f"<h3>{html.escape(f.label)}</h3>{note}{extra}<table>{head}{''.join(rows)}</table>"


def _pairs_table(result: AtlasResult) -> str:
    if not result.pairs:
        return "<p>No two factors both break inside their ranges: no pair screened.</p>"
    head = _row("th", "pair (each at its edge)", "success together", "interaction I", "Δ margin")
    rows = [
        f"<tr><td>{html.escape(short(p.a))} = {html.escape(p.a.level_name(p.edge_a))}, "
        f"{html.escape(short(p.b))} = {html.escape(p.b.level_name(p.edge_b))}</td>"
        f"<td>{_num(p.rate_both, '.0%')}</td><td>{_num(p.interaction, '+.2f')}</td>"
        f"<td>{_num(p.margin, '+.2f')}</td></tr>"
        for p in result.pairs
    ]
    return f"<table>{head}{''.join(rows)}</table>"


def _videos(result: AtlasResult) -> str:
    out = []
    for what, row in (("best", result.best), ("worst", result.worst)):
        if row is None:
            out.append(f"<p>{what}: no run</p>")
            continue
        video = result.videos.get(row["run_id"], "")
        err = row.get("boundary_error_max")
        line = (
            f"<p><b>{what}</b> run <code>{row['run_id']}</code> (seed {row.get('seed')}): "
            f"∂S error max {_num(err if isinstance(err, float) else math.nan)} m, "
            f"status {html.escape(str(row.get('status')))}</p>"
        )
        if video and not video.startswith("("):
            line += f'<video controls muted loop src="{html.escape(video)}"></video>'
        elif video:
            line += f"<p class='note'>{html.escape(video)}</p>"
        out.append(line)
    return "".join(out)


def _method(result: AtlasResult) -> str:
    plan = result.plan
    modes: dict[str, Any] = {}
    for crit in result.criteria.values():
        for c in crit:
            modes.setdefault(c.mode, c)
    success = ", ".join(
        f"{c.label} ({c.metric} "
        f"{'>= ' + format(c.low, '.4g') if c.low is not None else ''}"
        f"{'<= ' + format(c.high, '.4g') if c.high is not None else ''})"
        for c in modes.values()
    )
    quick = (
        " <b>Quick atlas</b>: the same ranges with fewer levels, two seeds per cell and one "
        "interaction grid (<code>swarm_pymunk.atlas.design.QUICK</code>)."
        if result.quick
        else ""
    )
    return (
        f"<p>{len(plan.seeds)} seeds per cell, {plan.duration:g} s simulated per run; fixed "
        f"overrides {html.escape(str(plan.fixed) if plan.fixed else 'none')}.{quick} A run "
        f"<b>succeeds</b> when it completed and met every criterion of the scenario's "
        f"<code>metrics.success</code> that applies to it: {html.escape(success)}; with "
        "steady: auto the noise factors' runs are judged by the band instead of rest, and so "
        "are a pair's or a grid's runs when one of its factors is.</p>"
        f"<p class='note'>{html.escape(_definitions())}</p>"
        f"<p class='note'>{result.total} runs ({result.ran} run now, {result.resumed} found in "
        f"the store), {result.wall_time:.0f} s. Every row: <code>results.csv</code>.</p>"
    )


def _definitions() -> str:
    """The breaking point and interaction definitions (analysis's docstring, less its title)."""
    return " ".join((analysis.__doc__ or "").split("\n", 1)[-1].split())


def _drive_note(context: dict[str, Any]) -> str:
    """Which drive a ladder's runs used, when its context switches collisions on."""
    if context.get("physics.collisions") is not True:
        return ""
    from swarm_pymunk.schema.scenario import PHYSICAL_MAX_SPEED, PHYSICAL_WHEEL_FRICTION

    return html.escape(
        f". Drive: with collisions on, point robots whose robots.model max_speed and "
        f"wheel_friction are auto get the physical drive (top speed {PHYSICAL_MAX_SPEED:g} m/s, "
        f"traction μ = {PHYSICAL_WHEEL_FRICTION:g}), not the ideal double integrator of the "
        "other ladders, so this ladder's nominal level converges later than theirs"
    )


def write_page(result: AtlasResult) -> None:
    """Write atlas.png (the figure page) and atlas.html into result.out."""
    out = result.out
    result.png = figure_page(result, out / "atlas.png")
    panels = png_bytes(
        lambda fig: _panels(fig, result), 13.0, 3.2 * math.ceil(len(result.factors) / 3)
    )
    parts = [
        f"<h1>{html.escape(result.scenario)}: robustness atlas</h1>",
        "<h2>Findings</h2><ul class='findings'>",
        *(f"<li>{html.escape(s)}</li>" for s in result.findings),
        "</ul>",
        "<h2>Breaking points</h2>",
        _points(result),
        "<h2>Factors one at a time</h2>",
        img_tag(panels, "success rate per factor"),
        *(_factor_table(fr) for fr in result.factors),
        "<h2>Interactions</h2>",
        "<p class='note'>Stage 2: each pair of factors that break, both at their edge (the last "
        "level that still succeeds alone). I = p(a) + p(b) − p(nominal) − p(a, b).</p>",
        _pairs_table(result),
        *(
            img_tag(png_bytes(lambda fig, g=g: _one_heatmap(fig, g), 8, 6, dpi=110), "heat map")
            for g in result.grids
        ),
        "<h2>Best and worst runs</h2>",
        _videos(result),
        "<h2>Method</h2>",
        _method(result),
    ]
    doc = (
        "<!DOCTYPE html><html><head><meta charset='utf-8'>"
        f"<title>{html.escape(result.scenario)} atlas</title><style>{_CSS}</style></head><body>"
        + "\n".join(parts)
        + "</body></html>\n"
    )
    result.html = out / "atlas.html"
    result.html.write_text(doc, encoding="utf-8")


def _points(result: AtlasResult) -> str:
    """The refined breaking points: table and fitted curves (`curves`)."""
    from swarm_pymunk.atlas.curves import points_html

    return points_html(result)


def _panels(fig: Any, result: AtlasResult) -> None:
    rows = math.ceil(len(result.factors) / 3)
    gs = fig.add_gridspec(
        rows, 3, left=0.05, right=0.95, top=0.96, bottom=0.07, hspace=0.8, wspace=0.42
    )
    for k, fr in enumerate(result.factors):
        factor_panel(fig.add_subplot(gs[k // 3, k % 3]), fr)


def _one_heatmap(fig: Any, grid: Any) -> None:
    ax = fig.add_subplot()
    fig.colorbar(heatmap(ax, grid), ax=ax)
    fig.subplots_adjust(left=0.2, bottom=0.15, right=0.97, top=0.92)
