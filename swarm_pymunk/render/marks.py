"""What final.png draws on each robot: colour, heading, and where removed robots were.

Colour by ∂S or by a quantity with a colour bar; heading marks that stay visible at any
drawn size; a mark where each removed (failed) robot was last seen.

Pure helpers for `figures`: values per robot from a Result, and matplotlib artists.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.shapes.base import boundary_distance

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from swarm_pymunk.results.result import Result
    from swarm_pymunk.shapes.base import Shape

HEADING_MIN_PT = 7.0
"""Smallest drawn diameter of a robot whose heading or colour is drawn, pt (it must show)."""

REMOVED = "#d62728"
"""Colour of the mark where a removed (failed) robot last was."""

COLOR_LABELS = {
    "mass": "mass (kg)",
    "speed": "speed at the end (m/s)",
    "error": "distance to ∂S (m)",
    "model": "true mass / mass the controller assumes",
}
"""Colour-bar labels of `render.color_by`."""


def color_values(result: Result, key: str, ok: np.ndarray, shape: Shape) -> np.ndarray:
    """(M,) values of `render.color_by` for the robots `ok` (N,) alive at the end."""
    final = np.asarray(result.positions[-1], dtype=float)[ok]
    n = result.positions.shape[1]
    masses = getattr(result, "masses", None)
    masses = np.asarray(masses, dtype=float).reshape(-1) if masses is not None else None
    if masses is None or masses.shape != (n,):
        spec = result.scenario.robots.mass
        masses = np.full(n, float(spec) if isinstance(spec, int | float) else float(spec.mean))
    if key == "mass":
        return masses[ok]
    if key == "model":
        nominal = result.scenario.robots.nominal_mass
        assumed = float(np.mean(masses)) if nominal in (None, "mean") else float(nominal)
        return masses[ok] / assumed
    if key == "error":
        return boundary_distance(shape, final) if len(final) else np.zeros(0)
    v = getattr(result, "velocities", None)
    if v is not None and len(v) == len(result.times) and len(v):
        last = np.asarray(v[-1], dtype=float)[ok]
        return np.hypot(last[:, 0], last[:, 1])
    if len(result.times) < 2:  # speed from the last two frames when velocities were not kept
        return np.zeros(len(final))
    before = np.asarray(result.positions[-2], dtype=float)[ok]
    dt = float(result.times[-1] - result.times[-2]) or 1.0
    return np.hypot(*((final - before) / dt).T)


def draw_headings(
    ax: Axes, q: np.ndarray, theta: np.ndarray, d_pt: np.ndarray, pt_per_m: float
) -> None:
    """A line from each robot's centre to its rim along θ (M,), white-edged.

    As wide as a sixth of the drawn diameter d_pt (M,), so that it shows at any size.
    """
    import matplotlib.patheffects as pe
    from matplotlib.collections import LineCollection

    ok = np.isfinite(theta)
    reach = (0.5 * d_pt[ok] / pt_per_m)[:, None] * np.column_stack(
        [np.cos(theta[ok]), np.sin(theta[ok])]
    )
    segments = np.stack([q[ok], q[ok] + reach], axis=1)
    widths = np.maximum(d_pt[ok] / 6.0, 0.6)
    lines = LineCollection(segments, colors="black", linewidths=widths, capstyle="butt", zorder=7)
    lines.set_path_effects(
        [pe.withStroke(linewidth=float(np.median(widths)) + 1.0, foreground="white")]
    )
    ax.add_collection(lines)


def removed_positions(result: Result) -> np.ndarray:
    """(K, 2) where each robot removed before the end (failed) last was, m."""
    from swarm_pymunk.results.storeread import take

    alive = np.asarray(result.alive, dtype=bool)
    if not len(alive) or alive[-1].all():
        return np.zeros((0, 2))
    gone = np.flatnonzero(~alive[-1])
    ever = alive[:, gone].any(axis=0)
    gone = gone[ever]
    last = alive.shape[0] - 1 - np.argmax(alive[::-1, gone], axis=0)  # last frame alive
    out = np.full((len(gone), 2), np.nan)
    for f in np.unique(last):
        pick = last == f
        out[pick] = np.asarray(take(result.positions, np.array([f]), gone[pick]), float)[0]
    return out[np.isfinite(out).all(axis=1)]


def draw_removed(ax: Axes, where: np.ndarray) -> None:
    """A red ✕ in a red ring where each removed robot last was."""
    if not len(where):
        return
    ax.plot(*where.T, ls="none", marker="o", ms=9, mfc="none", mec=REMOVED, mew=1.2, zorder=8)
    ax.plot(*where.T, ls="none", marker="x", ms=6, color=REMOVED, mew=1.4, zorder=8)
