"""The HUD: time, robots, φ_S, ∂S error, on/off counts and target, in a band above the plot.

The band is the frame's top rows, outside the plot area, so the HUD never covers the
scene. Its items are padded to fixed widths and wrapped onto lines once, from the widest
text each can show, so nothing jumps around while a video plays.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swarm_pymunk.render.glyphs import atlas
from swarm_pymunk.render.raster import Canvas, blend_mask
from swarm_pymunk.render.style import Style

_SEP = "   "
_NUMBER = 8  # characters of a number printed with .3g, e.g. 1.23e-05


@dataclass(frozen=True, slots=True)
class HudState:
    """What the HUD reports for one saved frame."""

    t: float  # s
    alive: int  # robots still in the run
    phi: float  # φ_S, m²
    error_max: float  # largest distance to ∂S, m
    error_mean: float  # mean distance to ∂S, m
    on: int  # robots within metrics.tolerance of ∂S
    target: int  # index of the active target (0: `shape`)


class Hud:
    """Lays out and draws the HUD band of one FrameRenderer.

    Args:
        style: colours and the font size.
        width: frame width, px (the band spans it).
        n: robots in the run.
        t_end: last saved time, s (sets the width of the time field).
        removals: some robots leave the run (N is shown as alive/total).
        targets: number of targets (1 + schedule entries); shown when more than one.
        keys: show on/off ∂S counts with colour keys (colouring by state).
    """

    def __init__(
        self,
        style: Style,
        width: int,
        *,
        n: int,
        t_end: float,
        removals: bool,
        targets: int,
        keys: bool,
    ):
        self.style = style
        self.glyphs = atlas(style.font_px)
        self.n, self.removals, self.targets, self.keys = n, removals, targets, keys
        self.pad = max(3, self.glyphs.cell_h // 4)  # above and below the text, px
        self.left = self.glyphs.cell_w  # before and after it, px
        widest = self._items(HudState(t_end, n, 0.0, 0.0, 0.0, n, targets - 1), widest=True)
        self.budgets = [len(item) for item in widest]
        self.lines = self._wrap((width - 2 * self.left) // self.glyphs.cell_w)

    @property
    def band(self) -> int:
        """Height of the band, px: its lines, padding and a 1 px rule below."""
        return len(self.lines) * self.glyphs.cell_h + 2 * self.pad + 1

    def _items(self, st: HudState, widest: bool = False) -> list[str]:
        """The HUD's fields for `st`; with `widest`, numbers at their widest."""

        def num(v: float) -> str:
            return "9" * _NUMBER if widest else f"{v:.3g}"

        d = len(str(self.n))
        items = [
            f"t = {st.t:.2f} s",
            f"N = {st.alive}/{self.n}" if self.removals else f"N = {st.alive}",
            f"φ_S = {num(st.phi)}",
            f"∂S error max {num(st.error_max)} m, mean {num(st.error_mean)} m",
        ]
        if self.keys:  # two blank cells before "on" and "off": the colour key, a gap
            items.append(f"  on ∂S {st.on:<{d}}    off {st.alive - st.on:<{d}}")
        if self.targets > 1:
            items.append(f"target {st.target + 1}/{self.targets}")
        return items

    def _wrap(self, chars: int) -> list[list[int]]:
        """Group the items greedily into lines of at most `chars` characters."""
        lines: list[list[int]] = [[]]
        used = 0
        for i, width in enumerate(self.budgets):
            need = width if not lines[-1] else used + len(_SEP) + width
            if lines[-1] and need > chars:
                lines.append([i])
                used = width
            else:
                lines[-1].append(i)
                used = need
        return lines

    def texts(self, st: HudState) -> list[str]:
        """The band's lines of text for `st`."""
        items = self._items(st)
        return [
            _SEP.join(items[i].ljust(self.budgets[i]) for i in line).rstrip() for line in self.lines
        ]

    def draw(self, canvas: Canvas, background: np.ndarray, st: HudState) -> None:
        """Restore the band from `background` (the frame's first rows) and write `st` on it."""
        s, g = self.style, self.glyphs
        canvas.rgbx[: self.band] = background[: self.band]
        for row, line in enumerate(self.texts(st)):
            blend_mask(canvas, g.render(line), self.left, self.pad + row * g.cell_h, s.hud_text)
        if self.keys:
            self._draw_keys(canvas)

    def _draw_keys(self, canvas: Canvas) -> None:
        """Colour discs in the first of the two blank cells before "on" and "off"."""
        s, g = self.style, self.glyphs
        key = len(self.budgets) - 1 - (self.targets > 1)
        row = next(r for r, line in enumerate(self.lines) if key in line)
        line = self.lines[row]
        col = sum(self.budgets[i] + len(_SEP) for i in line[: line.index(key)])
        on_cell = col  # the item starts with the two blank cells before "on"
        off_cell = col + self._items(HudState(0, self.n, 0, 0, 0, 0, 0))[key].index("off") - 2
        cy = self.pad + (row + 0.55) * g.cell_h
        xs = [self.left + (c + 0.5) * g.cell_w for c in (on_cell, off_cell)]
        centres = np.array([[xs[0], cy], [xs[1], cy]])
        colours = np.array([s.on_boundary, s.off_boundary], dtype=np.float32)
        canvas.draw(canvas.discs(centres, np.full(2, 0.3 * g.cell_h), colours))
