"""Colours (RGB 0..255) and line widths (px) of frames, scaled with the frame height."""

from __future__ import annotations

import colorsys
from dataclasses import dataclass

import numpy as np

RGB = tuple[int, int, int]


@dataclass(frozen=True, slots=True)
class Style:
    """How frames look. Widths in px; they scale with the frame height (720 px = 1)."""

    background: RGB = (252, 252, 250)
    boundary: RGB = (0, 0, 0)
    on_boundary: RGB = (31, 119, 180)  # blue: within metrics.tolerance of ∂S
    off_boundary: RGB = (230, 120, 20)  # orange: still travelling
    trail: RGB = (95, 110, 135)
    edge: RGB = (120, 120, 120)
    edge_stretched: RGB = (214, 39, 40)  # G_d edges nearing the barrier ε
    sensing: RGB = (150, 150, 150)
    obstacle: RGB = (125, 125, 125)
    obstacle_edge: RGB = (60, 60, 60)
    wall: RGB = (90, 90, 90)
    hud_text: RGB = (20, 20, 20)
    hud_panel: RGB = (255, 255, 255)
    heatmap_cmap: str = "PRGn"  # diverging: purple inside, green outside, white on ∂S
    heatmap_alpha: float = 0.5
    boundary_width: float = 2.0
    trail_width: float = 1.4
    trail_alpha: float = 0.75
    edge_width: float = 1.0
    edge_alpha: float = 0.65
    sensing_width: float = 1.0
    sensing_alpha: float = 0.45
    outline_width: float = 1.0
    min_robot_radius: float = 0.8  # px: robots smaller than a pixel stay visible
    font_px: int = 14

    @classmethod
    def for_frame(cls, height: int, n_robots: int = 0) -> Style:
        """The default style with widths and font scaled for a frame `height` px tall.

        Crowds (more than 250 robots) get 1 px trails: less clutter, and the fast
        bilinear path of `Canvas.strokes`.
        """
        k = max(height / 720.0, 0.35)
        trail = 1.4 if n_robots <= 250 else 1.0
        return cls(
            boundary_width=max(2.0 * k, 1.2),
            trail_width=max(trail * k, 1.0),
            edge_width=max(1.0 * k, 0.8),
            sensing_width=max(1.0 * k, 0.8),
            outline_width=max(1.0 * k, 0.8),
            font_px=int(max(round(14 * k), 9)),
        )


def robot_palette(n: int) -> np.ndarray:
    """(n, 3) float32 RGB 0..255: distinct hues by the golden angle, for colouring by robot."""
    hues = (np.arange(n) * 0.618033988749895) % 1.0
    rgb = [colorsys.hsv_to_rgb(h, 0.7, 0.85) for h in hues]
    return (np.asarray(rgb, dtype=np.float32).reshape(n, 3)) * 255.0
