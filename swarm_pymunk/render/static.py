"""The parts of a frame that do not move, drawn once per target with matplotlib Agg.

Background, shape-function heat map, arena walls, obstacles and the target's zero
isocontour change only on a schedule switch, so they are drawn by matplotlib (good
anti-aliasing for filled polygons) into an RGB array that every frame starts from. The axes
fill the figure exactly, so world-to-pixel is the same map as `View.to_pixel`.
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.style import Style
from swarm_pymunk.render.view import View
from swarm_pymunk.shapes.base import Shape

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from swarm_pymunk.schema.scenario import Obstacle, Scenario

_DPI = 100.0


def close_polyline(line: np.ndarray) -> np.ndarray:
    """Append the first point when a sampled loop stops one step short of it.

    A loop closes when its ends are no farther apart than its longest step (as the distance
    to ∂S decides, `shapes.distance`): a superellipse sampled at equal parameter steps has
    long steps on its flat sides and a closing step as long. Contoured lines that end at
    the grid edge are open and stay so.
    """
    from swarm_pymunk.shapes.distance import is_closed

    line = np.asarray(line, dtype=float)
    if len(line) < 3 or not is_closed(line) or np.all(line[0] == line[-1]):
        return line
    return np.vstack([line, line[:1]])


def boundary_lines(shape: Shape, resolution: int = 720) -> list[np.ndarray]:
    """The zero set of `shape` as polylines (M, 2), metres, loops closed.

    Chords are split (at midpoints moved onto ∂S) until each is within 1e-3 of the shape's
    size of ∂S, so no corner is cut and no stretch is missing at any exponent.
    """
    from swarm_pymunk.shapes.distance import onto_zero_set, refine

    x0, y0, x1, y1 = shape.bounds
    tolerance = 1e-3 * max(x1 - x0, y1 - y0, 1e-9)
    out = []
    for line in shape.boundary(resolution):
        line = close_polyline(line)
        if len(line) >= 3:
            line, _ = refine(shape, onto_zero_set(shape, line), tolerance)
        out.append(line)
    return out


def heat_values(shape: Shape, view: View, step_px: int = 4) -> np.ndarray:
    """The field s on a grid over the view, (rows, cols), every `step_px` px, row 0 on top."""
    cols = max(2, view.width // step_px)
    rows = max(2, view.height // step_px)
    xs = np.linspace(view.x0, view.x1, cols)
    ys = np.linspace(view.y1, view.y0, rows)
    gx, gy = np.meshgrid(xs, ys)
    s = shape.value(np.column_stack([gx.ravel(), gy.ravel()]))
    return np.asarray(s, dtype=float).reshape(rows, cols)


def static_layer(
    view: View,
    scenario: Scenario,
    shape: Shape | None,
    show: frozenset[str],
    style: Style,
) -> np.ndarray:
    """Draw the fixed layers of a plot area for one target.

    Args:
        view: the plot area's framing (its size, not the whole frame's).
        scenario: gives obstacles and arena.
        shape: the active target, or None for no boundary/heat map.
        show: layer names; this draws 'heatmap', 'obstacles' (with the arena walls) and
            'boundary'.
        style: colours and line widths.

    Returns:
        (view.height, view.width, 3) uint8.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(view.width / _DPI, view.height / _DPI), dpi=_DPI)
    fig.patch.set_facecolor(np.asarray(style.background) / 255.0)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes((0.0, 0.0, 1.0, 1.0))
    ax.set_axis_off()
    ax.set_xlim(view.x0, view.x1)
    ax.set_ylim(view.y0, view.y1)
    pt = 72.0 / _DPI  # points per pixel
    if shape is not None and "heatmap" in show:
        _draw_heatmap(ax, shape, view, style)
    if "obstacles" in show:
        _draw_arena(ax, scenario, style)
        for obstacle in scenario.obstacles:
            if obstacle.motion is None:  # a moving one is drawn in each frame
                _draw_obstacle(ax, obstacle, style, view.scale * pt)
    if shape is not None and "boundary" in show:
        colour = np.asarray(style.boundary) / 255.0
        for line in boundary_lines(shape):
            lw = style.boundary_width * pt
            ax.plot(*line.T, color=colour, lw=lw, solid_joinstyle="round", zorder=3)
    canvas.draw()
    rgba = np.asarray(canvas.buffer_rgba())
    if rgba.shape[:2] != (view.height, view.width):  # float figure sizes can round by 1 px
        out = np.empty((view.height, view.width, 3), dtype=np.uint8)
        out[:] = style.background
        h, w = min(rgba.shape[0], view.height), min(rgba.shape[1], view.width)
        out[:h, :w] = rgba[:h, :w, :3]
        return out
    return np.ascontiguousarray(rgba[..., :3])


def _draw_heatmap(ax: Axes, shape: Shape, view: View, style: Style) -> None:
    """The field s, diverging about s = 0 (the boundary is the white seam)."""
    values = heat_values(shape, view)
    # Inside and outside each scaled by their own spread: s is usually much larger outside.
    scaled = np.zeros_like(values)
    for side in (values > 0, values < 0):
        if side.any():
            top = float(np.percentile(np.abs(values[side]), 98)) or 1.0
            scaled[side] = np.sign(values[side]) * np.sqrt(
                np.clip(np.abs(values[side]) / top, 0.0, 1.0)
            )
    ax.imshow(
        scaled,
        extent=(view.x0, view.x1, view.y0, view.y1),
        origin="upper",
        cmap=style.heatmap_cmap,
        vmin=-1.0,
        vmax=1.0,
        alpha=style.heatmap_alpha,
        interpolation="bilinear",
        aspect="auto",
        zorder=0,
    )


def _draw_arena(ax: Axes, scenario: Scenario, style: Style) -> None:
    from matplotlib.patches import Rectangle

    arena = scenario.arena
    if arena is None:
        return
    x0, y0, x1, y1 = arena.box
    t = arena.thickness
    face = np.asarray(style.wall) / 255.0
    for rx, ry, rw, rh in (
        (x0 - t, y0 - t, x1 - x0 + 2 * t, t),
        (x0 - t, y1, x1 - x0 + 2 * t, t),
        (x0 - t, y0, t, y1 - y0),
        (x1, y0, t, y1 - y0),
    ):
        ax.add_patch(Rectangle((rx, ry), rw, rh, facecolor=face, edgecolor="none", zorder=2))


def _draw_obstacle(ax: Axes, obstacle: Obstacle, style: Style, pt_per_m: float) -> None:
    from matplotlib.patches import Circle, Polygon

    face = np.asarray(style.obstacle) / 255.0
    edge = np.asarray(style.obstacle_edge) / 255.0
    kw = dict(facecolor=face, edgecolor=edge, lw=1.0, zorder=2)
    match obstacle.kind:
        case "box":
            cx, cy = obstacle.center
            w, h = obstacle.size
            c, s = math.cos(obstacle.angle), math.sin(obstacle.angle)
            corners = np.array([[-w, -h], [w, -h], [w, h], [-w, h]]) * 0.5
            rot = corners @ np.array([[c, s], [-s, c]])
            ax.add_patch(Polygon(rot + (cx, cy), closed=True, **kw))
        case "circle":
            ax.add_patch(Circle(obstacle.center, obstacle.radius, **kw))
        case "segment":
            (ax_, ay), (bx, by) = obstacle.a, obstacle.b
            ax.plot(
                [ax_, bx],
                [ay, by],
                color=face,
                lw=max(2.0 * obstacle.radius * pt_per_m, 0.75),
                solid_capstyle="round",
                zorder=2,
            )
        case _:
            from scipy.spatial import ConvexHull

            pts = np.asarray(obstacle.points, dtype=float)
            hull = pts[ConvexHull(pts).vertices]  # pymunk uses the convex hull too
            ax.add_patch(Polygon(hull, closed=True, **kw))
