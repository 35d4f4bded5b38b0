"""The moving layers of a frame: robots, graph edges and sensing circles, as `Layer`s."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.raster import Canvas, Layer
from swarm_pymunk.render.static import boundary_lines
from swarm_pymunk.render.style import Style
from swarm_pymunk.render.view import View
from swarm_pymunk.shapes.base import Shape

if TYPE_CHECKING:
    from swarm_pymunk.schema.scenario import Control


@dataclass(frozen=True, slots=True)
class Ranges:
    """The interaction ranges a frame shows, m (None: no such interaction).

    Attributes:
        delta: δ, the repulsion range (eq. 4).
        epsilon: ε, the proximity range (eq. 5).
        band: ε', the width of the band below ε where the proximity barrier acts.
    """

    delta: float | None
    epsilon: float | None
    band: float | None

    @classmethod
    def of(cls, control: Control) -> Ranges:
        """From a scenario's `control` block."""
        rep, prox = control.repulsion, control.proximity
        return cls(
            float(rep.range) if rep is not None else None,
            float(prox.range) if prox is not None else None,
            float(prox.band_width) if prox is not None else None,
        )


def robot_layer(
    canvas: Canvas, view: View, style: Style, xy: np.ndarray, radii: np.ndarray, fill: np.ndarray
) -> Layer:
    """Robots as discs: true radius, or `style.min_robot_radius` px where that is larger.

    Args:
        canvas: the frame.
        view: world-to-pixel map.
        style: sizes and outline width.
        xy: (M, 2) positions, m.
        radii: (M,) body radii, m.
        fill: (M, 3) RGB 0..255.
    """
    r_px = np.maximum(radii * view.scale, style.min_robot_radius)
    outlined = bool(r_px.size) and float(np.median(r_px)) >= 2.5
    return canvas.discs(
        view.to_pixel(xy),
        r_px,
        fill,
        outline=fill * 0.55 if outlined else None,
        outline_width=style.outline_width if outlined else 0.0,
    )


def heading_layer(
    canvas: Canvas,
    view: View,
    style: Style,
    xy: np.ndarray,
    radii: np.ndarray,
    theta: np.ndarray,
    fill: np.ndarray,
) -> Layer:
    """A heading tick on each robot, darker than its fill.

    From its centre along its heading to 1.6 × its drawn radius (out past the rim, so that
    it shows on small discs), a third of the drawn radius wide. Drawn only where robots are
    at least 2.5 px in radius (frames draw diff-drive robots at least HEADING_MIN_PX).

    Args:
        canvas: the frame.
        view: world-to-pixel map.
        style: widths.
        xy: (M, 2) positions, m.
        radii: (M,) body radii, m.
        theta: (M,) headings, rad (NaN: no tick).
        fill: (M, 3) the robots' RGB 0..255.
    """
    r_px = np.maximum(radii * view.scale, style.min_robot_radius)
    ok = np.isfinite(theta) & (r_px >= 2.5)
    if not ok.any():
        return Layer.empty()
    length = (HEADING_TICK * r_px[ok] / view.scale)[:, None]  # m: the drawn size, not the true
    reach = length * np.column_stack([np.cos(theta[ok]), np.sin(theta[ok])])
    a, b = view.to_pixel(xy[ok]), view.to_pixel(xy[ok] + reach)
    width = max(1.2, 1.6 * style.outline_width, float(np.median(r_px[ok])) / 3.0)
    return canvas.strokes(a, b, width, np.asarray(fill, np.float32)[ok] * 0.3, 1.0)


HEADING_TICK = 1.6
"""Length of a heading tick in drawn radii."""

HEADING_MIN_PX = 4.0
"""Smallest drawn radius of a robot whose heading tick is drawn in a video, px."""


def edge_layer(
    canvas: Canvas,
    view: View,
    style: Style,
    pos: np.ndarray,
    alive: np.ndarray,
    edges: np.ndarray,
    ranges: Ranges,
) -> Layer:
    """The graph: G_d's edges, else the pairs within δ (the repulsion graph), else nothing.

    G_d's edges are grey, reddening through the band ε − ε' ≤ r < ε where the barrier acts.

    Args:
        canvas: the frame.
        view: world-to-pixel map.
        style: colours and widths.
        pos: (N, 2) positions, m.
        alive: (N,) robots in the run with finite positions.
        edges: (E, 2) int64 edges of G_d (start-order indices); may be empty.
        ranges: δ, ε, ε'.
    """
    grey = np.asarray(style.edge, dtype=np.float32)
    if len(edges):
        e = edges[alive[edges[:, 0]] & alive[edges[:, 1]]]
        a, b = pos[e[:, 0]], pos[e[:, 1]]
        colour = np.broadcast_to(grey, (len(e), 3))
        if ranges.epsilon is not None and len(e):
            colour = colour + (np.asarray(style.edge_stretched, np.float32) - colour) * (
                stretch(np.hypot(*(b - a).T), ranges)[:, None].astype(np.float32)
            )
    elif ranges.delta is not None:
        a, b = delta_pairs(pos, alive, ranges.delta)
        colour = grey
    else:
        return Layer.empty()
    if not len(a):
        return Layer.empty()
    return canvas.strokes(
        view.to_pixel(a), view.to_pixel(b), style.edge_width, colour, style.edge_alpha
    )


def stretch(r: np.ndarray, ranges: Ranges) -> np.ndarray:
    """(E,) in [0, 1]: how far edges of length r (E,) m have entered the band below ε."""
    lo = ranges.epsilon - ranges.band
    return np.clip((r - lo) / ranges.band, 0.0, 1.0)


def delta_pairs(pos: np.ndarray, alive: np.ndarray, delta: float) -> tuple[np.ndarray, np.ndarray]:
    """Endpoints (P, 2), (P, 2) m of the pairs of live robots closer than δ."""
    from scipy.spatial import cKDTree

    ids = np.flatnonzero(alive)
    if ids.size < 2:
        return np.zeros((0, 2)), np.zeros((0, 2))
    pairs = cKDTree(pos[ids]).query_pairs(delta, output_type="ndarray").reshape(-1, 2)
    return pos[ids[pairs[:, 0]]], pos[ids[pairs[:, 1]]]


def sensing_layer(canvas: Canvas, view: View, style: Style, xy: np.ndarray, radius: float) -> Layer:
    """Circles of `radius` m (δ, else the sensing range) around robots at xy (M, 2) m."""
    if radius <= 0:
        return Layer.empty()
    px = view.to_pixel(xy)
    s = style
    return canvas.rings(px, radius * view.scale, s.sensing_width, s.sensing, s.sensing_alpha)


def boundary_layer(canvas: Canvas, view: View, style: Style, shape: Shape) -> Layer:
    """∂S as a thin line to draw over a crowd that would hide the static one.

    Half transparent, so that robots under it stay visible (and in their colour).
    """
    lines = [view.to_pixel(line) for line in boundary_lines(shape)]
    if not lines:
        return Layer.empty()
    a = np.concatenate([line[:-1] for line in lines])
    b = np.concatenate([line[1:] for line in lines])
    width = max(0.6 * style.boundary_width, 1.0)
    return canvas.strokes(a, b, width, np.asarray(style.boundary, np.float32), 0.55)
