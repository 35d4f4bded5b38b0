"""`metrics.png`: φ_S, the energy E, distance to ∂S and minimum separation over time."""

from __future__ import annotations

import os
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.belief import localisation_panels
from swarm_pymunk.render.cutoff import cutoff_steps
from swarm_pymunk.render.data import ShapeCache, robot_radii, shape_indices
from swarm_pymunk.render.mplfig import new_figure, save_png
from swarm_pymunk.shapes.base import boundary_distance

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

    from swarm_pymunk.results.result import Result

_UP, _DOWN = "#d62728", "#1f77b4"  # markers of the cutoff's steps up and down
_SIZE = (13.0, 6.5)  # in: four panels, each with its legend on its right
MIN_WIDTH_PX = 1200
"""metrics.png is at least this many pixels wide."""
_LEGEND = dict(loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False, borderaxespad=0.0)


def render_metrics(result: Result, path: str | os.PathLike[str], *, dpi: float = 100.0) -> Path:
    """Plot φ_S, E, boundary error and minimum separation (`metrics_figure`); save as PNG.

    Args:
        result: the run (only read).
        path: output .png.
        dpi: resolution (raised so that the 13 × 6.5 in figure is MIN_WIDTH_PX wide).

    Returns:
        The path written.
    """
    return save_png(metrics_figure(result, dpi=dpi).canvas, path)


def metrics_figure(result: Result, *, dpi: float = 100.0) -> Figure:
    """φ_S, E, boundary error and minimum separation over time, on an Agg canvas.

    Series come from `result.series` (`phi_S`, `energy`, `boundary_error_max`,
    `boundary_error_mean`, `min_distance`); φ_S and the boundary errors are recomputed from
    positions and the targets when missing. Log scales where the values span decades;
    dashed vertical lines mark target switches, dotted ones events. With a hard cutoff the
    E panel also shows E without the cutoff's steps (`cutoff.cutoff_steps`), the curve
    Prop. 5.2 is about, and marks the steps on E (▲ a pair enters the cutoff, ▼ leaves).

    Args:
        result: the run (only read).
        dpi: resolution (raised so that the 13 × 6.5 in figure is MIN_WIDTH_PX wide).
    """
    scenario = result.scenario
    t = np.asarray(result.times, dtype=float)
    series = dict(result.series or {})
    _fill_missing(result, series)
    localising = result.estimates is not None  # a third column: the localisation error
    size = (_SIZE[0] * 1.5, _SIZE[1]) if localising else _SIZE
    fig, _ = new_figure(*size, max(dpi, MIN_WIDTH_PX / size[0]))
    axes = fig.subplots(2, 3 if localising else 2, sharex=True)
    if localising:
        localisation_panels(axes[0, 2], axes[1, 2], t, result)
    tol = scenario.metrics.tolerance
    r = robot_radii(result)
    contact = 2 * float(np.min(r)) if len(r) else None
    _panel(axes[0, 0], t, series, "shape discrepancy φ_S", "φ_S (m²)", [("phi_S", "φ_S", "C0")])
    _energy_panel(axes[0, 1], t, series.get("energy"), cutoff_steps(result))
    _panel(
        axes[1, 0],
        t,
        series,
        "distance to ∂S",
        "m",
        [("boundary_error_max", "max", "C3"), ("boundary_error_mean", "mean", "C1")],
        (tol, f"tolerance {tol:g} m"),
    )
    _panel(
        axes[1, 1],
        t,
        series,
        "minimum separation",
        "m",
        [("min_distance", "min ‖q_i − q_j‖", "C4")],
        (contact, f"contact 2r = {contact:g} m") if contact else None,
        log=False,
    )
    _mark_changes(axes.ravel(), result, t)
    for ax in axes[1]:
        ax.set_xlabel("t (s)")
    fig.suptitle(f"{scenario.name}: metrics", fontsize=11)
    fig.tight_layout()
    return fig


def _panel(
    ax: Axes,
    t: np.ndarray,
    series: dict[str, np.ndarray],
    title: str,
    ylabel: str,
    lines: list[tuple[str, str, str]],
    ref: tuple[float, str] | None = None,
    log: bool = True,
) -> None:
    """One panel: the series `lines` (key, label, colour) and an optional reference line."""
    ax.set_title(title, fontsize=10)
    ax.set_ylabel(ylabel)
    drawn = []
    for key, label, colour in lines:
        y = series.get(key)
        if y is None or len(y) != len(t):
            continue
        y = np.asarray(y, dtype=float)
        ax.plot(t, y, color=colour, lw=1.3, label=label)
        drawn.append(y)
    if ref is not None:
        ax.axhline(ref[0], color="0.4", lw=0.9, ls=":", label=ref[1])
    if not drawn:
        ax.text(0.5, 0.5, "not recorded", transform=ax.transAxes, ha="center", color="0.5")
        return
    if log and _wants_log(np.concatenate(drawn)):
        ax.set_yscale("log")
    if len(lines) > 1 or ref is not None:
        ax.legend(fontsize=7, **_LEGEND)  # beside the panel, never on the data
    ax.grid(alpha=0.3, which="both")


def _energy_panel(
    ax: Axes, t: np.ndarray, energy: np.ndarray | None, steps: np.ndarray | None
) -> None:
    """E (eq. 8); with a hard cutoff, E minus the cutoff's steps, and the steps as a rug."""
    if energy is None or len(energy) != len(t) or steps is None:
        _panel(ax, t, {"energy": energy}, "energy E (eq. 8)", "E", [("energy", "E", "C2")])
        return
    e = np.asarray(energy, dtype=float)
    smooth = e - steps
    ax.set_title("energy E (eq. 8), hard cutoff", fontsize=10)
    ax.set_ylabel("E")
    ax.plot(t, e, color="C2", lw=0.8, alpha=0.45, label="E, with steps where\npairs cross a cutoff")
    ax.plot(
        t, smooth, color="C2", lw=1.4, label="E − steps: continuous\n(Prop. 5.2: non-increasing)"
    )
    jump = np.diff(steps)
    rug = ax.get_xaxis_transform()  # x in data, y in axes fractions: ticks along the bottom
    for sign, colour, word in ((1, _UP, "enters"), (-1, _DOWN, "leaves")):
        at = t[1:][sign * jump > 0]
        if at.size:
            label = f"a pair {word} the cutoff ({at.size}×)"
            y = 0.02 if sign > 0 else 0.06
            style = dict(ls="none", marker="|", ms=6, mew=0.8, color=colour, transform=rug)
            ax.plot(at, np.full(at.size, y), label=label, **style)
    if _wants_log(np.concatenate([e, smooth])):
        ax.set_yscale("log")
    ax.legend(fontsize=7, **_LEGEND)
    ax.grid(alpha=0.3, which="both")


def _wants_log(y: np.ndarray) -> bool:
    """True when the positive, finite values span more than a decade (and are most of them).

    Zeros and negatives (a few at most) are left out of a log axis rather than forcing a
    linear one that flattens the rest.
    """
    y = y[np.isfinite(y)]
    pos = y[y > 0]
    if pos.size < 2 or pos.size < 0.9 * y.size:
        return False
    return float(pos.max() / pos.min()) > 10.0


def _fill_missing(result: Result, series: dict[str, np.ndarray]) -> None:
    """Recompute φ_S and the boundary errors from positions when the engine did not save them."""
    need = [k for k in ("phi_S", "boundary_error_max", "boundary_error_mean") if k not in series]
    if not need:
        return
    shapes = ShapeCache(result.scenario)
    idx = shape_indices(result)
    pos = np.asarray(result.positions, dtype=float)
    phi, emax, emean = (np.full(len(pos), np.nan) for _ in range(3))
    for k in np.unique(idx):
        frames = np.flatnonzero(idx == k)
        q = pos[frames].reshape(-1, 2)
        ok = np.isfinite(q).all(axis=1)
        s = np.full(len(q), np.nan)
        e = np.full(len(q), np.nan)
        s[ok] = shapes[k].value(q[ok])
        e[ok] = boundary_distance(shapes[k], q[ok])
        s, e = s.reshape(len(frames), -1), e.reshape(len(frames), -1)
        phi[frames] = np.nansum(s**2, axis=1)
        emax[frames] = np.nanmax(e, axis=1)
        emean[frames] = np.nanmean(e, axis=1)
    for key, value in (
        ("phi_S", phi),
        ("boundary_error_max", emax),
        ("boundary_error_mean", emean),
    ):
        series.setdefault(key, value)


def _mark_changes(axes: np.ndarray, result: Result, t: np.ndarray) -> None:
    """Dashed lines at target switches, dotted ones at events (named on the first panel)."""
    idx = shape_indices(result)
    switches = t[1:][np.diff(idx) != 0]
    events = [(float(e.at), e.kind.replace("_", " ")) for e in result.scenario.events]
    for n, ax in enumerate(axes):
        for x in switches:
            ax.axvline(x, color="0.3", lw=0.8, ls="--")
        for x, kind in events:
            ax.axvline(x, color="0.5", lw=0.8, ls=":")
            if n == 0:
                ax.annotate(
                    kind,
                    (x, 1.0),
                    xycoords=("data", "axes fraction"),
                    xytext=(2, -2),
                    textcoords="offset points",
                    va="top",
                    fontsize=7,
                    color="0.35",
                )
