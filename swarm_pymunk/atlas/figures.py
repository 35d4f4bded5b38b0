"""The atlas's pictures (matplotlib Agg, no pyplot state): factor panels, heat maps, the page.

Factor panel: success rate per level (blue, left axis 0-1), median coverage (green dotted,
same axis), median convergence time of the converged runs (grey, right axis, s); each
breaking point a red dashed line at its interpolated position, labelled with its value;
the nominal level's tick in bold. Levels are evenly spaced (ladders span decades).
"""

from __future__ import annotations

import base64
import html
import io
import math
import textwrap
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from swarm_pymunk.atlas.records import AtlasResult, FactorResult, Grid

__all__ = ["factor_panel", "figure_page", "heatmap", "png_bytes"]

COLUMNS = 4
"""Factor panels per row of the figure page."""


def _figure(width: float, height: float) -> Any:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width, height))
    FigureCanvasAgg(fig)
    return fig


def _short(text: str, width: int = 18) -> str:
    return "\n".join(textwrap.wrap(text, width)) if len(text) > width else text


def factor_panel(ax: Any, fr: FactorResult) -> None:
    """Draw one factor's ladder into `ax` (see the module docstring)."""
    f = fr.factor
    x = np.arange(len(f.levels))
    rate = [lv.rate for lv in fr.levels]
    cov = [lv.coverage for lv in fr.levels]
    conv = [lv.converged for lv in fr.levels]
    ax.plot(x, rate, "o-", color="#1f77b4", lw=2, label="success rate")
    if any(math.isfinite(c) for c in cov):
        ax.plot(x, cov, ":", marker=".", color="#2ca02c", label="coverage (median)")
    ax.set_ylim(-0.05, 1.1)
    ax.set_yticks([0, 0.5, 1])
    ax.axhline(0.5, color="0.8", lw=0.8, zorder=0)
    twin = ax.twinx()
    twin.plot(x, conv, "s--", color="0.45", ms=4, lw=1, label="converged time (median)")
    finite = [c for c in conv if math.isfinite(c)]
    twin.set_ylim(0, max(finite) * 1.25 if finite else 1)
    twin.tick_params(labelsize=8, colors="0.35")
    for br in fr.breaks:
        ax.axvline(br.position, color="#d62728", ls="--", lw=1.5)
        ax.text(
            br.position + (0.06 if br.side == "above" else -0.06),
            0.8,
            f"{'>' if br.side == 'above' else '<'} {br.value:.3g}",
            color="#d62728",
            ha="left" if br.side == "above" else "right",
            va="center",
            fontsize=9,
            fontweight="bold",
            bbox={"fc": "w", "ec": "none", "alpha": 0.8, "pad": 1},
        )
    labels = [_short(f.level_name(v), 12) for v in f.levels]
    ax.set_xticks(x, labels, fontsize=8, rotation=30 if len(x) > 5 or not f.numeric else 0)
    ax.get_xticklabels()[f.nominal_index].set_fontweight("bold")
    ax.tick_params(axis="y", labelsize=8)
    title = f.label + ("  (no effect)" if fr.no_effect and "no effect:" in fr.no_effect else "")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.25)


def heatmap(ax: Any, grid: Grid) -> Any:
    """Draw a stage-3 grid's success rates into `ax`; returns the image (for a colour bar)."""
    rates = np.array(grid.rates, dtype=float)
    im = ax.imshow(rates, origin="lower", vmin=0, vmax=1, cmap="viridis", aspect="auto")
    for j in range(rates.shape[0]):
        for i in range(rates.shape[1]):
            if np.isfinite(rates[j, i]):
                ax.text(
                    i,
                    j,
                    f"{rates[j, i]:.2f}",
                    ha="center",
                    va="center",
                    fontsize=9,
                    color="w" if rates[j, i] < 0.6 else "k",
                )
    a, b = grid.a, grid.b
    ax.add_patch(_nominal_box(a.nominal_index, b.nominal_index))
    ax.set_xticks(range(len(a.levels)), [_short(a.level_name(v), 10) for v in a.levels], fontsize=8)
    ax.set_yticks(range(len(b.levels)), [_short(b.level_name(v), 14) for v in b.levels], fontsize=8)
    ax.set_xlabel(a.label, fontsize=10)
    ax.set_ylabel(b.label, fontsize=10)
    ax.set_title("success rate (white box: nominal)", fontsize=10)
    return im


def _nominal_box(i: int, j: int) -> Any:
    from matplotlib.patches import Rectangle

    return Rectangle((i - 0.5, j - 0.5), 1, 1, fill=False, ec="w", lw=2.5)


def _legend(fig: Any, y: float) -> None:
    from matplotlib.lines import Line2D

    handles = [
        Line2D([], [], marker="o", color="#1f77b4", lw=2, label="success rate"),
        Line2D([], [], marker=".", ls=":", color="#2ca02c", label="coverage (median)"),
        Line2D([], [], marker="s", ls="--", color="0.45", label="converged time, s (right axis)"),
        Line2D([], [], ls="--", color="#d62728", label="breaking point (50 % success)"),
    ]
    fig.legend(
        handles=handles,
        loc="upper center",
        bbox_to_anchor=(0.5, y),
        ncol=4,
        fontsize=10,
        frameon=False,
    )


def figure_page(result: AtlasResult, path: Path, *, text: bool = True) -> Path:
    """The PNG figure page: findings, every factor's panel, the interaction heat maps.

    Laid out in inches from the top: title, findings, legend, factor rows, heat maps.
    """
    factors, grids = result.factors, result.grids
    rows = math.ceil(len(factors) / COLUMNS)
    lines = _wrapped(result.findings) if text else []
    head = 0.55 + 0.2 * len(lines)
    row_h, grid_h = 2.75, (4.4 if grids else 0.0)
    height = head + 0.55 + row_h * rows + grid_h + 0.2
    fig = _figure(4.2 * COLUMNS, height)
    inch = 1.0 / height  # one inch in figure coordinates, vertically
    fig.text(0.01, 1 - 0.15 * inch, _title(result), fontsize=15, fontweight="bold", va="top")
    if lines:
        fig.text(0.01, 1 - 0.55 * inch, "\n".join(lines), fontsize=10, va="top")
    _legend(fig, 1 - (head + 0.05) * inch)
    top = 1 - (head + 0.85) * inch
    bottom = (grid_h + 0.2 + 0.55) * inch
    gs = fig.add_gridspec(
        rows, COLUMNS, left=0.04, right=0.96, top=top, bottom=bottom, hspace=0.75, wspace=0.42
    )
    for k, fr in enumerate(factors):
        factor_panel(fig.add_subplot(gs[k // COLUMNS, k % COLUMNS]), fr)
    if grids:
        gg = fig.add_gridspec(
            1, 3, left=0.07, right=0.97, top=(grid_h - 0.3) * inch, bottom=0.9 * inch, wspace=0.6
        )
        for k, grid in enumerate(grids[:3]):
            ax = fig.add_subplot(gg[0, k])
            fig.colorbar(heatmap(ax, grid), ax=ax, fraction=0.05)
    fig.savefig(path, dpi=100)
    return path


def _title(result: AtlasResult) -> str:
    kind = "quick atlas" if result.quick else "robustness atlas"
    return (
        f"{result.scenario}: {kind} ({result.total} runs, {len(result.plan.seeds)} seeds per cell)"
    )


def _wrapped(findings: list[str], width: int = 150) -> list[str]:
    out: list[str] = []
    for f in findings:
        wrapped = textwrap.wrap(f, width)
        out += ["• " + wrapped[0]] + ["   " + w for w in wrapped[1:]]
    return out


def png_bytes(draw: Any, width: float, height: float, dpi: int = 100) -> bytes:
    """A PNG of a figure drawn by `draw(fig)`, as bytes (for the page's data URIs)."""
    fig = _figure(width, height)
    draw(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def img_tag(data: bytes, alt: str) -> str:
    """An HTML <img> holding PNG `data` inline (base64), with `alt` text."""
    b64 = base64.b64encode(data).decode()
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{b64}">'
