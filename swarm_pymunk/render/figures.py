# long: final.png's layout, layers and legend belong together (marks.py has the robots' marks)
"""Static figures with matplotlib Agg: `final.png` (paper Fig. 4 style) and `metrics.png`.

`final.png` is laid out by hand, its axes sized to the scene's aspect (a word gets a wide
figure), so that a metre is a known number of points: robots are drawn at their true size,
or at `_MIN_ROBOT_PT` where that is larger, and stay visible at any N.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.data import (
    ShapeCache,
    ring_radius,
    robot_headings,
    robot_radii,
    scene_bounds,
    shape_indices,
)
from swarm_pymunk.render.layers import Ranges, stretch
from swarm_pymunk.render.layout import MAX_ASPECT, MIN_ASPECT
from swarm_pymunk.render.marks import (
    COLOR_LABELS,
    HEADING_MIN_PT,
    REMOVED,
    color_values,
    draw_headings,
    draw_removed,
    removed_positions,
)
from swarm_pymunk.render.metrics_figure import metrics_figure, render_metrics
from swarm_pymunk.render.mplfig import new_figure, save_png
from swarm_pymunk.render.static import boundary_lines
from swarm_pymunk.render.style import MAX_TRAILS, Style, trail_subset
from swarm_pymunk.render.view import Box, exact_view, pad_box
from swarm_pymunk.shapes.base import boundary_distance

if TYPE_CHECKING:
    from matplotlib.axes import Axes
    from matplotlib.cm import ScalarMappable
    from matplotlib.figure import Figure

    from swarm_pymunk.results.result import Result
    from swarm_pymunk.schema.scenario import Obstacle, Scenario
    from swarm_pymunk.shapes.base import Shape

__all__ = ["final_figure", "metrics_figure", "render_final", "render_metrics"]

_BLUE = np.asarray(Style().on_boundary) / 255.0
_ORANGE = np.asarray(Style().off_boundary) / 255.0
_TEAL = np.asarray(Style().edge) / 255.0
_RED = np.asarray(Style().edge_stretched) / 255.0
_AXES_AREA = 26.4  # in²: the axes of a fitted final.png (5.5 × 4.8 in for a 8:7 scene)
_MARGIN = (0.72, 0.25, 0.5, 0.62)  # in: left, right, bottom, top (title and subtitle)
_LEGEND_ROW, _LEGEND_COL = 0.2, 1.75  # in
_MIN_ROBOT_PT = (2.0, 3.5)  # pt: smallest drawn robot diameter, in a crowd and otherwise
_MAX_RINGS = 200  # δ circles are drawn for at most this many robots unless asked for
MIN_WIDTH_PX = 1200
"""final.png is at least this many pixels wide (the dpi is raised for a narrow scene)."""
_BAR_IN = 0.95  # in: room right of the axes for the colour bar of `render.color_by`


@dataclass(frozen=True, slots=True)
class _Frame:
    """Figure size and axes placement of final.png."""

    size: tuple[float, float]  # in
    rect: tuple[float, float, float, float]  # axes, figure fractions
    box: Box  # world box of the axes, m (the scene's, widened to the axes' aspect)
    pt_per_m: float
    legend_top: float  # figure fraction where the legend starts
    legend_cols: int


def _layout(scene: Box, n_handles: int, bar: bool = False) -> _Frame:
    """Size the axes to the scene's aspect (clamped), the legend in rows above them.

    `bar`: leave room on the right for a colour bar.
    """
    x0, y0, x1, y1 = scene
    aspect = min(max((x1 - x0) / (y1 - y0), MIN_ASPECT), MAX_ASPECT)
    w, h = math.sqrt(_AXES_AREA * aspect), math.sqrt(_AXES_AREA / aspect)
    k = min(1.0, 11.0 / w, 8.0 / h)
    w, h = w * k, h * k
    left, right, bottom, top = _MARGIN
    right += _BAR_IN if bar else 0.0
    fig_w = left + w + right
    cols = int(min(max((fig_w - left) // _LEGEND_COL, 2), 4))
    legend_h = _LEGEND_ROW * math.ceil(n_handles / cols) + 0.1
    fig_h = bottom + h + top + legend_h
    box = exact_view(scene, int(round(w * 1000)), int(round(h * 1000))).box
    rect = (left / fig_w, bottom / fig_h, w / fig_w, h / fig_h)
    pt_per_m = 72.0 * w / (box[2] - box[0])
    return _Frame((fig_w, fig_h), rect, box, pt_per_m, 1 - top / fig_h, cols)


@dataclass(frozen=True, slots=True)
class _End:
    """What final.png draws of the run's end and of its last target."""

    first: int  # saved frame the trajectories start from (the last switch, else 0)
    last: int  # index of the final target
    ok: np.ndarray  # (N,) robots alive with finite positions at the end
    q: np.ndarray  # (M, 2) their final positions, m
    on: np.ndarray  # (M,) bool, within metrics.tolerance of the final target


def _end_state(result: Result, shapes: ShapeCache) -> _End:
    final = np.asarray(result.positions[-1], dtype=float)  # the last frame only (long runs)
    idx = shape_indices(result)
    last = int(idx[-1])
    first = int(np.flatnonzero(idx != last)[-1]) + 1 if np.any(idx != last) else 0
    ok = np.asarray(result.alive[-1], dtype=bool) & np.isfinite(final).all(axis=1)
    q = final[ok]
    tol = result.scenario.metrics.tolerance
    shape = shapes.at_frame(last, result, len(result.times) - 1)  # where ∂S is at the end
    on = boundary_distance(shape, q) <= tol if len(q) else np.zeros(0, bool)
    return _End(first, last, ok, q, on)


def render_final(
    result: Result,
    path: str | os.PathLike[str],
    *,
    dpi: float = 110.0,
    trajectories: bool = True,
) -> Path:
    """Draw the run as in the paper's Fig. 4 (`final_figure`) and save it as PNG.

    Args:
        result: the run (only read).
        path: output .png.
        dpi: resolution.
        trajectories: draw the trajectories.

    Returns:
        The path written.
    """
    return save_png(final_figure(result, dpi=dpi, trajectories=trajectories).canvas, path)


def final_figure(result: Result, *, dpi: float = 110.0, trajectories: bool = True) -> Figure:
    """The run as in the paper's Fig. 4, as a matplotlib Figure on an Agg canvas.

    × start positions (with a schedule: positions at the last target switch, from where
    the trajectories start), trajectories as thin lines (in a crowd, those of 200 evenly
    spaced robots, fainter), final robots as solid circles at their true size or at least
    3.5 pt (blue within `metrics.tolerance` of ∂S, orange otherwise), G_d's edges at the end
    (reddening as they near ε), an empty circle of radius δ around each robot when there is
    a repulsion and at most 200 robots (`sensing` in `render.show`: always, and the sensing
    range when there is no δ), the final target's boundary in black (with a schedule, the
    previous target faint and dashed; earlier ones are not drawn), obstacles and arena in
    grey; equal aspect, the figure's shape fitted to the scene.

    Args:
        result: the run (only read).
        dpi: resolution.
        trajectories: draw the trajectories.
    """
    scenario, shapes = result.scenario, ShapeCache(result.scenario)
    end = _end_state(result, shapes)
    handles = _handles(result, end)
    color_by = getattr(scenario.render, "color_by", None)
    frame = _layout(pad_box(scene_bounds(result, shapes), 0.03), len(handles), color_by is not None)
    fig, _ = new_figure(*frame.size, max(dpi, MIN_WIDTH_PX / frame.size[0]))
    ax = fig.add_axes(frame.rect)
    _draw_targets(ax, shapes, shape_indices(result), end, result)
    _draw_world(ax, scenario, float(result.times[-1]) if len(result.times) else 0.0)
    _draw_paths(ax, result, end, trajectories)
    _draw_graph(ax, result, end)
    _draw_rings(ax, result, end)
    last_shape = shapes.at_frame(end.last, result, len(result.times) - 1)
    mapped = _draw_robots(ax, result, end, frame.pt_per_m, last_shape, color_by)
    draw_removed(ax, removed_positions(result))
    if mapped is not None:
        left, bottom, width, height = frame.rect
        cax = fig.add_axes(
            (left + width + 0.12 / frame.size[0], bottom, 0.14 / frame.size[0], height)
        )
        bar = fig.colorbar(mapped, cax=cax)
        bar.set_label(COLOR_LABELS[color_by], fontsize=8)
        bar.ax.tick_params(labelsize=7)
    x0, y0, x1, y1 = frame.box
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="box")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.tick_params(labelsize=8)
    _titles(fig, result, end, frame)
    fig.legend(
        handles=handles,
        loc="upper left",
        bbox_to_anchor=(frame.rect[0] - 0.01, frame.legend_top),
        fontsize=7,
        ncols=frame.legend_cols,
        frameon=False,
    )
    return fig


def _draw_targets(ax: Axes, shapes: ShapeCache, idx: np.ndarray, end: _End, result: Result) -> None:
    """The final target in black; with a schedule, the one before it faint and dashed.

    ∂S lies over the trajectories with a white edge, so that no number of paths hides it; in
    a crowd (more than 200 robots) it is drawn over the robots too, thinner. A moving target
    is drawn where it is at the end, where it was at its start (faint, dotted) and the path
    its pivot travelled (dash-dotted).
    """
    import matplotlib.patheffects as pe

    if end.first > 0:
        before = int(idx[end.first - 1])
        for line in boundary_lines(shapes.at_frame(before, result, end.first - 1)):
            ax.plot(*line.T, color="0.72", lw=0.9, ls="--", zorder=1)
    if shapes.moving(end.last) and hasattr(shapes[end.last], "path"):  # not a static blend
        _draw_motion(ax, shapes, end, result)
    crowd = len(end.ok) > MAX_TRAILS
    lw = 0.8 if crowd else 1.6
    halo = [pe.withStroke(linewidth=lw + 1.6, foreground="white")]
    for line in boundary_lines(shapes.at_frame(end.last, result, len(result.times) - 1)):
        ax.plot(*line.T, color="black", lw=lw, zorder=7 if crowd else 4.5, path_effects=halo)


def _draw_motion(ax: Axes, shapes: ShapeCache, end: _End, result: Result) -> None:
    """A moving final target: ∂S at its first frame (dotted) and its pivot's path."""
    from swarm_pymunk.render.data import frame_pose

    for line in boundary_lines(shapes.at_frame(end.last, result, end.first)):
        ax.plot(*line.T, color="0.55", lw=0.9, ls=":", zorder=1)
    pivot = shapes[end.last].path.pivot
    frames = range(end.first, len(result.times))
    path = np.array([frame_pose(result, i)[:2] for i in frames]) + pivot
    ax.plot(*path.T, color="0.3", lw=1.0, ls="-.", zorder=2)
    ax.plot(*path[-1], ">", color="0.3", ms=5, zorder=2)


def _draw_paths(ax: Axes, result: Result, end: _End, trajectories: bool) -> None:
    """× where the drawn robots start (or were at the last switch) and their paths."""
    from matplotlib.collections import LineCollection

    from swarm_pymunk.results.storeread import take

    n = int(result.positions.shape[1])
    ids = trail_subset(n, MAX_TRAILS)
    alpha = 0.55 * (1.0 if ids.size <= 60 else math.sqrt(60.0 / ids.size))
    final = np.asarray(result.positions[-1], dtype=float)
    if trajectories:
        frames = len(result.positions) - end.first
        stride = max(1, frames // 5000)  # coarser sampling would alias oscillations
        seg = take(result.positions, np.arange(end.first, end.first + frames, stride), ids)
        paths = []
        for j, i in enumerate(ids):
            p = np.asarray(seg[:, j], dtype=float)
            p = p[np.isfinite(p).all(axis=1)]
            paths.append(np.vstack([p, final[i][None]]) if end.ok[i] else p)
        lw = 0.7 if n <= MAX_TRAILS else 0.5
        lines = LineCollection([p for p in paths if len(p) > 1], colors="0.45", linewidths=lw)
        lines.set_alpha(alpha)
        lines.set_zorder(3)
        ax.add_collection(lines)
    start = np.asarray(result.positions[end.first], dtype=float)[ids]
    start = start[np.isfinite(start).all(axis=1)]
    ms = 5.0 if ids.size <= 100 else 3.0
    ax.plot(*start.T, "x", color="black", ms=ms, mew=0.9 if ms > 3 else 0.6, zorder=4)


def _draw_graph(ax: Axes, result: Result, end: _End) -> None:
    """G_d's edges between the final positions, grey reddening through the band below ε."""
    from matplotlib.collections import LineCollection

    edges = _final_edges(result, end)
    if not len(edges):
        return
    pos = np.asarray(result.positions[-1], dtype=float)
    a, b = pos[edges[:, 0]], pos[edges[:, 1]]
    ranges = Ranges.of(result.scenario.control)
    w = stretch(np.hypot(*(b - a).T), ranges) if ranges.epsilon else np.zeros(len(a))
    colours = _TEAL + (_RED - _TEAL) * w[:, None]
    segs = np.stack([a, b], axis=1)
    ax.add_collection(LineCollection(segs, colors=colours, linewidths=1.2, zorder=5))


def _final_edges(result: Result, end: _End) -> np.ndarray:
    """(E, 2) G_d edges between robots alive at the end, if the `edges` layer is shown."""
    if "edges" not in result.scenario.render.show:
        return np.zeros((0, 2), np.int64)
    e = np.asarray(result.edges, dtype=np.int64).reshape(-1, 2)
    return e[end.ok[e[:, 0]] & end.ok[e[:, 1]]]


def _ring_radius(result: Result) -> float:
    """Radius of final.png's empty circles, m: δ (≤ 200 robots), any N with `sensing`."""
    scenario = result.scenario
    if "sensing" in scenario.render.show:
        return ring_radius(scenario)
    rep = scenario.control.repulsion
    return float(rep.range) if rep is not None and result.n_robots <= _MAX_RINGS else 0.0


def _draw_rings(ax: Axes, result: Result, end: _End) -> None:
    from matplotlib.collections import EllipseCollection

    r = _ring_radius(result)
    if r <= 0 or not len(end.q):
        return
    d = np.full(len(end.q), 2 * r)
    rings = EllipseCollection(
        d, d, np.zeros(len(d)), units="xy", offsets=end.q, offset_transform=ax.transData
    )
    rings.set(facecolors="none", edgecolors="0.55", linewidths=0.5, zorder=5)
    ax.add_collection(rings)


def _min_robot_pt(n: int) -> float:
    """Smallest drawn robot diameter, pt: 3.5, down to 2 in a crowd of n.

    0.6 × the mean spacing of n robots spread over the axes, so that a crowd keeps gaps.
    """
    lo, hi = _MIN_ROBOT_PT
    spacing = math.sqrt(_AXES_AREA * 72.0**2 / max(n, 1))
    return min(max(0.6 * spacing, lo), hi)


def _draw_robots(
    ax: Axes, result: Result, end: _End, pt_per_m: float, shape: Shape, color_by: str | None
) -> ScalarMappable | None:
    """Final robots; returns the colour mapping for the bar, if any.

    True diameter in points, at least `_min_robot_pt` (HEADING_MIN_PT when headings or
    colours are drawn); blue on ∂S and orange off it, or coloured by `color_by` (off ∂S
    then ringed in orange).
    """
    if not len(end.q):
        return None
    headings = robot_headings(result)
    least = _min_robot_pt(len(end.q))
    if headings is not None or color_by is not None:  # a line or a colour to read on it
        least = max(least, HEADING_MIN_PT)
    d_pt = np.maximum(2 * robot_radii(result)[end.ok] * pt_per_m, least)
    edge = 0.4 if float(np.median(d_pt)) >= 6.0 else 0.0
    mapped = None
    if color_by is None:
        colours = np.where(end.on[:, None], _BLUE, _ORANGE)
        ax.scatter(*end.q.T, s=d_pt**2, c=colours, edgecolors="black", linewidths=edge, zorder=6)
    else:
        values = color_values(result, color_by, end.ok, shape)
        edges = np.where(end.on[:, None], np.zeros(3), _ORANGE)
        widths = np.where(end.on, edge, 1.0)
        mapped = ax.scatter(
            *end.q.T, s=d_pt**2, c=values, cmap="viridis", edgecolors=edges, linewidths=widths,
            zorder=6,
        )  # fmt: skip
    if headings is not None:
        theta = np.asarray(headings[-1], dtype=float)[end.ok]
        draw_headings(ax, end.q, theta, d_pt, pt_per_m)
    return mapped


def _handles(result: Result, end: _End) -> list:
    """Legend entries for what final.png draws."""
    from matplotlib.lines import Line2D

    n, m = result.n_robots, trail_subset(result.n_robots, MAX_TRAILS).size
    of = "" if m == n else f" ({m} of {n} robots)"
    at = "start" if end.first == 0 else f"at switch, t = {result.times[end.first]:.3g} s"
    handles = [
        Line2D([], [], ls="none", marker="x", color="black", label=at + of),
        Line2D([], [], color="0.45", lw=0.8, alpha=0.6, label="trajectory" + of),
    ]
    if getattr(result.scenario.render, "color_by", None) is None:
        handles += [
            Line2D([], [], ls="none", marker="o", mfc=_BLUE, mec="black", label="on ∂S"),
            Line2D([], [], ls="none", marker="o", mfc=_ORANGE, mec="black", label="off ∂S"),
        ]
    else:
        handles.append(
            Line2D([], [], ls="none", marker="o", mfc="white", mec=_ORANGE, mew=1.3, label="off ∂S")
        )
    handles.append(Line2D([], [], color="black", lw=1.6, label="∂S"))
    if robot_headings(result) is not None:
        handles.append(Line2D([], [], color="black", lw=1.5, label="heading (centre to rim)"))
    if not np.asarray(result.alive[-1], dtype=bool).all():
        handles.append(
            Line2D(
                [], [], ls="none", marker="x", color=REMOVED, mew=1.4, label="removed (last seen)"
            )
        )
    if end.first > 0:
        handles.append(Line2D([], [], color="0.72", lw=0.9, ls="--", label="previous target"))
    r = _ring_radius(result)
    if r > 0:
        rep = result.scenario.control.repulsion
        label = f"δ = {r:g} m" if rep is not None else f"sensing {r:g} m"
        ring = Line2D([], [], ls="none", marker="o", mfc="none", mec="0.55", ms=10, label=label)
        handles.append(ring)
    if len(_final_edges(result, end)):
        eps = Ranges.of(result.scenario.control).epsilon
        near = f" (red: near ε = {eps:g} m)" if eps else ""
        handles.append(Line2D([], [], color=_TEAL, lw=1.2, label="G_d edge" + near))
    return handles


def _titles(fig: Figure, result: Result, end: _End, frame: _Frame) -> None:
    """The scenario's name and a line of the end state."""
    x = frame.rect[0]
    err = result.metrics.get("boundary_error_max")
    if err is None and len(end.q):
        err = float(boundary_distance(ShapeCache(result.scenario)[end.last], end.q).max())
    sub = f"t = {result.times[-1]:.1f} s   on ∂S {int(end.on.sum())}/{len(end.q)}"
    if err is not None:
        sub += f"   max ∂S error {err:.3g} m"
    if result.status != "completed":
        sub += f"   [{result.status}]"
    fig_h = frame.size[1]
    fig.text(x, 1 - 0.1 / fig_h, result.scenario.name, fontsize=11, weight="bold", va="top")
    fig.text(x, 1 - 0.36 / fig_h, sub, fontsize=8.5, color="0.25", va="top")


def _draw_world(ax: Axes, scenario: Scenario, end: float = 0.0) -> None:
    """Obstacles and arena walls in grey."""
    import matplotlib.patches as mpatches

    if scenario.arena is not None:
        x0, y0, x1, y1 = scenario.arena.box
        th = scenario.arena.thickness
        for pad in (0.0, th):
            ax.add_patch(
                mpatches.Rectangle(
                    (x0 - pad, y0 - pad),
                    x1 - x0 + 2 * pad,
                    y1 - y0 + 2 * pad,
                    fill=False,
                    ec="0.35",
                    lw=1.5,
                    zorder=1,
                )
            )
    from swarm_pymunk.shapes.build import obstacle_at

    for ob in scenario.obstacles:
        _draw_obstacle(ax, obstacle_at(ob, end))  # a moving one where it is at the end


def _draw_obstacle(ax: Axes, ob: Obstacle) -> None:
    import matplotlib.patches as mpatches

    kw = dict(fc="0.6", ec="0.3", lw=0.8, zorder=1)
    match ob.kind:
        case "box":
            w, h = ob.size
            c, s = np.cos(ob.angle), np.sin(ob.angle)
            corners = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) * 0.5
            pts = corners @ np.array([[c, s], [-s, c]]) + np.asarray(ob.center)
            ax.add_patch(mpatches.Polygon(pts, closed=True, **kw))
        case "circle":
            ax.add_patch(mpatches.Circle(ob.center, ob.radius, **kw))
        case "segment":
            (ax_, ay), (bx, by) = ob.a, ob.b
            ax.plot([ax_, bx], [ay, by], color="0.45", lw=2.0, solid_capstyle="round", zorder=1)
        case _:
            from scipy.spatial import ConvexHull

            pts = np.asarray(ob.points, dtype=float)
            ax.add_patch(mpatches.Polygon(pts[ConvexHull(pts).vertices], closed=True, **kw))
