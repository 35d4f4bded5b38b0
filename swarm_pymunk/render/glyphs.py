"""HUD text: a glyph atlas of a monospaced font, rendered once by matplotlib.

A line of text is then a numpy gather of equal-width glyph cells, so per-frame text costs
microseconds instead of a matplotlib draw.
"""

from __future__ import annotations

import string
from functools import lru_cache

import numpy as np

CHARSET = string.printable[:95] + "φ∂δεΔ·×°±≤≥"
FONT = "DejaVu Sans Mono"  # bundled with matplotlib


class GlyphAtlas:
    """Alpha masks of every character of `CHARSET` in equal cells.

    Args:
        size_px: font size, px (the em height).
    """

    def __init__(self, size_px: float):
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.size_px = float(size_px)
        self.cell_w = int(np.ceil(0.61 * size_px))  # DejaVu Sans Mono advance: 0.602 em
        self.cell_h = int(np.ceil(1.22 * size_px))
        descent = 0.26 * size_px
        n = len(CHARSET)
        dpi = 100
        fig = Figure(figsize=(self.cell_w * n / dpi, self.cell_h / dpi), dpi=dpi)
        fig.patch.set_alpha(0.0)
        canvas = FigureCanvasAgg(fig)
        for k, ch in enumerate(CHARSET):
            fig.text(
                (k * self.cell_w) / (self.cell_w * n),
                descent / self.cell_h,
                ch,
                fontfamily=FONT,
                fontsize=size_px * 72.0 / dpi,
                color="black",
                ha="left",
                va="baseline",
            )
        canvas.draw()
        alpha = np.asarray(canvas.buffer_rgba())[..., 3].astype(np.float32) / 255.0
        width = self.cell_w * n
        alpha = alpha[: self.cell_h, :width]
        self.cells = np.ascontiguousarray(
            alpha.reshape(self.cell_h, n, self.cell_w).transpose(1, 0, 2)
        )  # (n, cell_h, cell_w)
        self._index = {ch: k for k, ch in enumerate(CHARSET)}
        self._unknown = self._index["?"]

    def render(self, text: str) -> np.ndarray:
        """The alpha mask (cell_h, cell_w · len(text)) in 0..1 of one line of `text`."""
        codes = np.fromiter((self._index.get(c, self._unknown) for c in text), dtype=np.int64)
        if codes.size == 0:
            return np.zeros((self.cell_h, 0), dtype=np.float32)
        return self.cells[codes].transpose(1, 0, 2).reshape(self.cell_h, -1)


@lru_cache(maxsize=8)
def atlas(size_px: int) -> GlyphAtlas:
    """A cached `GlyphAtlas` for an integer font size in px."""
    return GlyphAtlas(size_px)
