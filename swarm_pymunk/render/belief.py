"""Where robots believe they are (`robots.localisation`): rings, beacons, metrics panels.

A hollow ring at each estimate joined to the true body, the beacons as purple dots, and the
localisation panels of `metrics.png`.

Drawn only for results that recorded estimates (kinds odometry and beacons).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from swarm_pymunk.render.raster import Canvas, Layer
from swarm_pymunk.render.style import Style
from swarm_pymunk.render.view import View

if TYPE_CHECKING:
    from matplotlib.axes import Axes

    from swarm_pymunk.results.result import Result

BELIEF = (70.0, 70.0, 70.0)  # dark grey: the believed ring and its link to the body
BEACON = (148.0, 40.0, 160.0)  # purple, unlike any robot's colour
BEACON_PX = 5.0


def anchors_of(result: Result) -> np.ndarray:
    """(A, 2) the beacons of a result's scenario, m (none unless of kind beacons)."""
    spec = result.scenario.robots.localisation
    return np.asarray(getattr(spec, "anchors", []), dtype=float).reshape(-1, 2)


def belief_layers(
    canvas: Canvas,
    view: View,
    style: Style,
    true_xy: np.ndarray,
    believed_xy: np.ndarray,
    radius_px: float,
    anchors: np.ndarray,
) -> list[Layer]:
    """The layers of one frame: links true → believed, rings at the beliefs, beacons.

    Args:
        canvas: the frame.
        view: world-to-pixel map.
        style: widths.
        true_xy: (M, 2) living robots' true centres, m.
        believed_xy: (M, 2) their estimates, m (rows with NaN are skipped).
        radius_px: the rings' radius, px (the robots' drawn radius).
        anchors: (A, 2) beacons, m.
    """
    ok = np.isfinite(believed_xy).all(axis=1)
    layers = []
    if ok.any():
        a, b = view.to_pixel(true_xy[ok]), view.to_pixel(believed_xy[ok])
        width = max(1.0, style.outline_width)
        layers.append(canvas.strokes(a, b, width, np.asarray(BELIEF, np.float32), 0.85))
        ring = max(float(radius_px), 3.0)
        layers.append(canvas.rings(b, ring, max(1.2, 1.5 * style.outline_width), BELIEF, 0.95))
    if len(anchors):
        px = view.to_pixel(anchors)
        fill = np.tile(np.asarray(BEACON, np.float32), (len(anchors), 1))
        layers.append(canvas.discs(px, np.full(len(anchors), BEACON_PX), fill))
    return layers


@dataclass(frozen=True, slots=True)
class Beliefs:
    """A result's recorded estimates and its beacons, as a video draws them.

    Attributes:
        estimates: (T, N, 2) estimates of the robots' centres, m (numpy or a store's array).
        anchors: (A, 2) beacons, m.
    """

    estimates: Any
    anchors: np.ndarray

    @classmethod
    def of(cls, result: Result) -> Beliefs | None:
        """The result's, or None when it recorded no estimates."""
        if result.estimates is None:
            return None
        return cls(result.estimates, anchors_of(result))

    @staticmethod
    def draw(
        beliefs: Beliefs | None,
        canvas: Canvas,
        view: View,
        style: Style,
        k: int,
        ids: np.ndarray,
        xy: np.ndarray,
        radii: np.ndarray,
    ) -> None:
        """Draw frame k's rings, links and beacons (nothing when `beliefs` is None).

        Args:
            beliefs: what to draw, or None.
            canvas: the frame.
            view: world-to-pixel map.
            style: widths.
            k: the saved frame.
            ids: (M,) the living robots drawn.
            xy: (M, 2) their true centres, m.
            radii: (M,) their drawn radii, m.
        """
        if beliefs is None:
            return
        believed = np.asarray(beliefs.estimates[k], dtype=float)[ids]
        ring = float(np.median(radii)) * view.scale if len(ids) else 0.0
        for layer in belief_layers(canvas, view, style, xy, believed, ring, beliefs.anchors):
            canvas.draw(layer)


def localisation_panels(top: Axes, bottom: Axes, t: np.ndarray, result: Result) -> None:
    """`metrics.png`'s third column: the EKF's claimed error (top), the true one (bottom).

    Top: the mean over robots of √trace P (m, the filter's own spread of x, y, θ), or
    nothing without a filter. Bottom: mean and max ‖q̂ − q‖ over robots (the
    `localisation_error` series).
    """
    series = result.series or {}
    bottom.set_title("localisation error ‖q̂ − q‖", fontsize=10)
    bottom.set_ylabel("m")
    for key, label, colour in (
        ("localisation_error_max", "max", "C3"),
        ("localisation_error_mean", "mean", "C1"),
    ):
        y = series.get(key)
        if y is not None and len(y) == len(t):
            bottom.plot(t, np.asarray(y, dtype=float), color=colour, lw=1.3, label=label)
    bottom.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    bottom.grid(alpha=0.3, which="both")
    traces = result.covariance_traces
    if traces is None or len(traces) != len(t):
        top.set_axis_off()
        top.text(0.5, 0.5, "odometry only: no filter", transform=top.transAxes, ha="center")
        return
    spread = np.sqrt(np.nanmean(np.asarray(traces, dtype=float), axis=1))
    top.set_title("EKF's spread √(tr P), mean over robots", fontsize=10)
    top.set_ylabel("m, rad")
    top.plot(t, spread, color="C2", lw=1.3)
    if np.nanmax(spread) > 0 and np.nanmax(spread) > 30 * max(np.nanmin(spread[1:]), 1e-12):
        top.set_yscale("log")
    top.grid(alpha=0.3, which="both")
