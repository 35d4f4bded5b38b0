"""World-to-pixel framing: a world box (metres, y up) mapped onto a frame (pixels, y down).

Pixel (row i, column j) covers the continuous pixel coordinates [j, j+1) × [i, i+1); its
centre is (j + 0.5, i + 0.5). This is also matplotlib Agg's convention for an axes that
fills the whole figure, so the static layers drawn by matplotlib line up with the
numpy-rasterised ones.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

Box = tuple[float, float, float, float]
"""(x0, y0, x1, y1), metres."""


@dataclass(frozen=True, slots=True)
class View:
    """A world box mapped onto a width × height plot area with the same aspect ratio.

    Attributes:
        x0, y0, x1, y1: the world box shown, metres; (x1 - x0) / (y1 - y0) = width / height.
        width, height: size of the plot area, px.
        top: the plot area's first row in the frame, px (rows above it hold the HUD band).
    """

    x0: float
    y0: float
    x1: float
    y1: float
    width: int
    height: int
    top: int = 0

    @property
    def scale(self) -> float:
        """Pixels per metre."""
        return self.width / (self.x1 - self.x0)

    @property
    def box(self) -> Box:
        """The world box shown, (x0, y0, x1, y1), metres."""
        return (self.x0, self.y0, self.x1, self.y1)

    def to_pixel(self, xy: np.ndarray) -> np.ndarray:
        """Continuous pixel coordinates (u right, v down) of world points.

        Args:
            xy: (..., 2) world positions, metres, y up.

        Returns:
            (..., 2) float64: u = column coordinate, v = row coordinate, px.
        """
        xy = np.asarray(xy, dtype=float)
        s = self.scale
        out = np.empty_like(xy)
        out[..., 0] = (xy[..., 0] - self.x0) * s
        out[..., 1] = (self.y1 - xy[..., 1]) * s + self.top
        return out


def exact_view(box: Box, width: int, height: int, top: int = 0) -> View:
    """Map `box` onto a plot area, widening it (about its centre) to the area's aspect ratio.

    The scene is letterboxed, never squeezed: the extra width or height shows background.
    """
    x0, y0, x1, y1 = (float(v) for v in box)
    if not (x1 > x0 and y1 > y0):
        raise ValueError(f"bounds: expected x0 < x1 and y0 < y1, got {box}")
    w, h = x1 - x0, y1 - y0
    aspect = width / height
    if w / h < aspect:
        w = h * aspect
    else:
        h = w / aspect
    cx, cy = 0.5 * (x0 + x1), 0.5 * (y0 + y1)
    return View(cx - w / 2, cy - h / 2, cx + w / 2, cy + h / 2, int(width), int(height), int(top))


def pad_box(box: Box, margin: float = 0.04) -> Box:
    """`box` grown by `margin` × its larger side on every side."""
    x0, y0, x1, y1 = (float(v) for v in box)
    pad = margin * max(x1 - x0, y1 - y0, 1e-6)
    return (x0 - pad, y0 - pad, x1 + pad, y1 + pad)


def union(boxes: list[Box]) -> Box:
    """The smallest box containing all `boxes`."""
    arr = np.asarray(boxes, dtype=float)
    return (arr[:, 0].min(), arr[:, 1].min(), arr[:, 2].max(), arr[:, 3].max())
