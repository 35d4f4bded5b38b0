"""Video frames from a Result: robots, trails, edges, sensing rings, boundary and HUD.

The fixed layers (background, heat map, obstacles, arena, boundary, the empty HUD band)
come from `static_layer`, once per target; trails are exact sliding-window sums
(`trails.Trails`); everything else that moves is rasterised with numpy (`raster.Canvas`)
into one reused RGBX buffer per renderer. The HUD has its own band above the plot
(`layout`), so it never covers the scene.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.render.belief import Beliefs
from swarm_pymunk.render.data import (
    ShapeCache,
    obstacle_outline,
    ring_radius,
    robot_headings,
    robot_radii,
    scene_bounds,
    shape_indices,
)
from swarm_pymunk.render.hud import Hud, HudState
from swarm_pymunk.render.layers import (
    HEADING_MIN_PX,
    Ranges,
    boundary_layer,
    edge_layer,
    heading_layer,
    robot_layer,
    sensing_layer,
)
from swarm_pymunk.render.layout import FIT_AREA, fitted_plot_size, make_layout
from swarm_pymunk.render.raster import Canvas, Layer
from swarm_pymunk.render.static import static_layer
from swarm_pymunk.render.style import Style, robot_palette, trail_subset
from swarm_pymunk.render.trails import Trails
from swarm_pymunk.render.view import Box, pad_box
from swarm_pymunk.results.storeread import frame_blocks, robots_of
from swarm_pymunk.shapes.base import boundary_distance

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result

LAYERS = ("robots", "trails", "boundary", "edges", "sensing", "heatmap", "hud", "obstacles")
"""Layer names of `render.show`."""

COLOR_BY = ("state", "robot")


def check_layers(show: Iterable[str]) -> frozenset[str]:
    """Validate layer names; raise ValueError naming the unknown ones and the allowed."""
    layers = frozenset(show)
    unknown = sorted(layers - set(LAYERS))
    if unknown:
        raise ValueError(f"show: unknown layer(s) {unknown}; expected any of {list(LAYERS)}")
    return layers


class FrameRenderer:
    """Draws frames of one Result at one size and framing.

    Args:
        result: the run to draw (only read).
        size: (width, height) px of the whole frame (HUD band included); default
            `scenario.render.size`; None there too: fitted to the scene (`layout`).
        show: layer names (`LAYERS`); default `scenario.render.show`.
        trails: trail length, s (0: none); default `scenario.render.trails`.
        bounds: world box (x0, y0, x1, y1), m, to show (widened to the plot's aspect);
            default: fitted to the arena, or to targets, obstacles and robots.
        color_by: 'state' (blue on ∂S within metrics.tolerance, orange off it) or 'robot'
            (a hue per robot, trails too).
        style: colours and widths; default `Style.for_frame` of the frame and N.
        area: plot area of a fitted frame, px².
        even: keep a fitted frame's sides even (for H.264).
    """

    def __init__(
        self,
        result: Result,
        *,
        size: tuple[int, int] | None = None,
        show: Iterable[str] | None = None,
        trails: float | None = None,
        bounds: Box | None = None,
        color_by: str = "state",
        style: Style | None = None,
        area: float = FIT_AREA,
        even: bool = False,
    ):
        scenario = result.scenario
        if color_by not in COLOR_BY:
            raise ValueError(f"color_by: expected one of {list(COLOR_BY)}, got {color_by!r}")
        self.result, self.color_by = result, color_by
        self.show = check_layers(show if show is not None else scenario.render.show)
        self.shapes = ShapeCache(scenario)
        self.times = np.asarray(result.times, dtype=float)
        self.positions = result.positions
        self.alive = result.alive  # (T, N) bool, numpy or read a chunk at a time
        self.n = int(self.positions.shape[1])
        self.radii = robot_radii(result)
        self.headings = robot_headings(result)
        self.shape_index = shape_indices(result)
        self.palette = robot_palette(self.n)
        self.tolerance = float(scenario.metrics.tolerance)
        self.ring_radius = ring_radius(scenario)
        self.ranges = Ranges.of(scenario.control)
        self.edges = np.asarray(result.edges, dtype=np.int64).reshape(-1, 2)
        box = bounds if bounds is not None else pad_box(scene_bounds(result, self.shapes))
        size = size if size is not None else scenario.render.size
        self._frame(box, size, style, area, even)
        self._static: dict[int, np.ndarray] = {}
        self._over: dict[int, Layer] = {}  # ∂S over the robots, in crowds that would hide it
        self._shown: int | None = None  # saved frame now in the canvas
        seconds = float(trails if trails is not None else scenario.render.trails)
        self._trails = self._make_trails(seconds) if "trails" in self.show else None

    def _frame(
        self, box: Box, size: tuple[int, int] | None, style: Style | None, area: float, even: bool
    ) -> None:
        """Style, HUD, layout and canvas: the font sets the band, the band the plot area."""
        first = fitted_plot_size(box, area, even) if size is None else tuple(size)
        self.style = style if style is not None else Style.for_frame(*first, self.n)
        hud = None
        if "hud" in self.show:
            hud = Hud(
                self.style,
                int(first[0]),
                n=self.n,
                t_end=float(self.times[-1]) if self.times.size else 0.0,
                removals=not all(b.all() for _, b in frame_blocks(self.alive)),
                targets=len(self.result.scenario.schedule) + 1,
                keys=self.color_by == "state",
            )
        self.layout = make_layout(box, size, hud.band if hud else 0, area=area, even=even)
        self.hud = hud if self.layout.band else None
        self.view = self.layout.view
        self.canvas = Canvas(*self.layout.size)

    def _make_trails(self, seconds: float) -> Trails | None:
        """Trails of every robot, or of an evenly spaced subset in a crowd, faded with N."""
        if seconds <= 0:
            return None
        ids = trail_subset(self.n, self.style.max_trails)
        s = self.style
        return Trails(
            self.canvas,
            self.view,
            self.times,
            self.positions if ids.size == self.n else robots_of(self.positions, ids),
            seconds,
            s.trail_width,
            s.trail_alpha,
            self.palette[ids] if self.color_by == "robot" else None,
            s.trail,
        )

    # ------------------------------------------------------------ public

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) of the frame, px."""
        return self.layout.size

    def background(self, shape_index: int) -> np.ndarray:
        """The fixed layers for target `shape_index`, (height, width, 3) uint8, cached."""
        k = int(shape_index)
        if k not in self._static:
            s, band = self.style, self.layout.band
            shape = self.shapes.still(k) if {"boundary", "heatmap"} & self.show else None
            rgbx = np.full((*self.size[::-1], 4), 255, dtype=np.uint8)
            rgbx[band:, :, :3] = static_layer(self.view, self.result.scenario, shape, self.show, s)
            if band:
                rgbx[: band - 1, :, :3] = s.hud_panel
                rgbx[band - 1, :, :3] = s.hud_rule
            self._static[k] = rgbx
            crowd = self.n > s.max_trails and "boundary" in self.show and shape is not None
            self._over[k] = (
                boundary_layer(self.canvas, self.view, s, shape) if crowd else Layer.empty()
            )
        return self._static[k][..., :3]

    def render(self, index: int) -> np.ndarray:
        """Draw saved frame `index` of the result.

        Returns:
            (height, width, 3) uint8, y up on screen: a view of a buffer that the next call
            reuses (copy it to keep it; do not write to it).
        """
        k = int(index)
        if self._shown == k:
            # A frame is a function of k alone, and video frames repeat k whenever the
            # video shows saved frames more often than they were saved (default: 3×).
            return self.canvas.rgb
        self._shown = None
        si = int(self.shape_index[k])
        self.background(si)
        self.canvas.reset(self._static[si])
        if self._trails is not None:
            self._trails.draw(k)
        alive, dist = self._draw_moving(k, si)
        self.canvas.draw(self._over[si])
        draw_what_moves(self, k, si)
        if self.hud is not None:  # last: whatever spilt over the plot's top edge goes
            self.hud.draw(self.canvas, self._static[si], self._hud_state(k, si, alive, dist))
        self._shown = k
        return self.canvas.rgb

    def render_rgbx(self, index: int) -> np.ndarray:
        """Like `render`, as the canvas' (height, width, 4) uint8 RGBX buffer (X = 255)."""
        self.render(index)
        return self.canvas.rgbx

    # ------------------------------------------------------------ layers

    def _draw_moving(self, k: int, si: int) -> tuple[np.ndarray, np.ndarray]:
        """Edges, rings and robots of saved frame k; returns alive (N,) and distance to ∂S."""
        pos = np.asarray(self.positions[k], dtype=float)
        alive = np.asarray(self.alive[k], dtype=bool) & np.isfinite(pos).all(axis=1)
        dist = np.full(self.n, np.nan)
        if alive.any():
            dist[alive] = boundary_distance(self.shapes.at_frame(si, self.result, k), pos[alive])
        c, v, s = self.canvas, self.view, self.style
        if "edges" in self.show:
            c.draw(edge_layer(c, v, s, pos, alive, self.edges, self.ranges))
        if "sensing" in self.show:
            c.draw(sensing_layer(c, v, s, pos[alive], self.ring_radius))
        if "robots" in self.show:
            draw_robots(self, k, pos, np.flatnonzero(alive), dist)
        return alive, dist

    def _hud_state(self, k: int, si: int, alive: np.ndarray, dist: np.ndarray) -> HudState:
        """The HUD's numbers for saved frame k: the engine's series, else computed here."""
        series = self.result.series or {}
        d = dist[alive]
        nan = float("nan")

        def pick(name: str, fallback: Callable[[], float]) -> float:
            v = series.get(name)
            return float(v[k]) if v is not None and len(v) > k else fallback()

        q = np.asarray(self.positions[k])[alive]
        return HudState(
            t=float(self.times[k]),
            alive=int(alive.sum()),
            phi=pick("phi_S", lambda: float(np.sum(self.shapes[si].value(q) ** 2))),
            error_max=pick("boundary_error_max", lambda: float(d.max()) if d.size else nan),
            error_mean=pick("boundary_error_mean", lambda: float(d.mean()) if d.size else nan),
            on=int(np.sum(d <= self.tolerance)),
            target=si,
        )


def draw_robots(
    renderer: FrameRenderer, k: int, pos: np.ndarray, ids: np.ndarray, dist: np.ndarray
) -> None:
    """Robots `ids` of saved frame k (positions `pos` (N, 2), m), headings and beliefs."""
    r = renderer
    c, v, s = r.canvas, r.view, r.style
    fill = robot_colours(r, ids, dist[ids])
    radii = r.radii[ids]
    if r.headings is not None:  # large enough to carry a visible tick
        radii = np.maximum(radii, HEADING_MIN_PX / v.scale)
    c.draw(robot_layer(c, v, s, pos[ids], radii, fill))
    if r.headings is not None:
        theta = np.asarray(r.headings[k], dtype=float)[ids]
        c.draw(heading_layer(c, v, s, pos[ids], radii, theta, fill))
    Beliefs.draw(Beliefs.of(r.result), c, v, s, k, ids, pos[ids], radii)  # estimates


def draw_what_moves(renderer: FrameRenderer, k: int, si: int) -> None:
    """A moving target's ∂S where saved frame k's pose puts it, and the moving obstacles."""
    r = renderer
    if "boundary" in r.show and r.shapes.moving(si):
        shape = r.shapes.at_frame(si, r.result, k)
        r.canvas.draw(boundary_layer(r.canvas, r.view, r.style, shape))
    if "obstacles" not in r.show:
        return
    from swarm_pymunk.shapes.build import obstacle_at

    t = float(r.times[k])
    for ob in r.result.scenario.obstacles:
        if ob.motion is not None:
            line = r.view.to_pixel(obstacle_outline(obstacle_at(ob, t)))
            colour = np.asarray(r.style.obstacle_edge, np.float32)
            r.canvas.draw(r.canvas.strokes(line[:-1], line[1:], 2.5, colour, 1.0))


def robot_colours(renderer: FrameRenderer, ids: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """(M, 3) RGB of robots `ids` at distances `dist` (M,) m from ∂S, as `renderer` colours."""
    if renderer.color_by == "robot":
        return renderer.palette[ids]
    on = np.asarray(renderer.style.on_boundary, dtype=np.float32)
    off = np.asarray(renderer.style.off_boundary, dtype=np.float32)
    return np.where((dist <= renderer.tolerance)[:, None], on, off)
