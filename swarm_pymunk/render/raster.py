"""Vectorised anti-aliased rasterising into a numpy RGBX frame.

Discs and rings become *elements*: one (pixel, coverage) pair per pixel near them,
computed for all primitives of a call at once from an exact distance field (coverage =
clip(half_width + 0.5 − distance, 0, 1)); each pixel keeps its most opaque element
(`np.maximum.at` on a packed alpha/element key), so touching discs draw without dark seams.
Lines are splatted (`splat`): samples every pixel along them spread by a tent kernel
and summed.
Each primitive call returns a `Layer` (distinct pixels, colours, opacities) that
`Canvas.draw` blends "over" the frame; a layer can be kept and drawn again. Coordinates
are continuous pixel coordinates (u right, v down; pixel (i, j) covers [j, j+1) × [i, i+1)).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from swarm_pymunk.render.splat import stroke_samples

_ALPHA_LEVELS = 255  # alpha is quantised to 8 bits for the max-key, like the output


@lru_cache(maxsize=64)
def _disc_offsets(radius: float) -> np.ndarray:
    """Integer offsets (K, 2) (du, dv) within `radius` px of the origin, int64."""
    r = int(np.ceil(radius))
    d = np.arange(-r, r + 1)
    du, dv = np.meshgrid(d, d)
    keep = du**2 + dv**2 <= radius * radius
    return np.column_stack([du[keep], dv[keep]]).astype(np.int64)


@lru_cache(maxsize=64)
def _ring_offsets(radius: float, reach: float) -> np.ndarray:
    """Integer offsets (K, 2) whose distance to the origin is within `reach` of `radius`."""
    r = int(np.ceil(radius + reach))
    d = np.arange(-r, r + 1)
    du, dv = np.meshgrid(d, d)
    dist = np.hypot(du, dv)
    keep = np.abs(dist - radius) <= reach
    return np.column_stack([du[keep], dv[keep]]).astype(np.int64)


def pack_rgb(colour: np.ndarray) -> np.ndarray:
    """RGB 0..255, (3,) or (M, 3), as RGBX pixels (uint32, X = 255, little-endian bytes)."""
    c = np.clip(np.rint(np.asarray(colour, dtype=np.float32)), 0, 255).astype(np.uint32)
    return c[..., 0] | (c[..., 1] << 8) | (c[..., 2] << 16) | np.uint32(0xFF000000)


def blend_packed(dst: np.ndarray, src: np.ndarray, alpha: np.ndarray) -> np.ndarray:
    """Blend: dst + (src − dst) · alpha per channel on RGBX uint32 pixels (alpha in 0..1).

    Two channels per multiply (SIMD within a register): R and B, then G and X, sit 16 bits
    apart, so 8-bit × 9-bit products never carry into each other. Alpha is quantised to
    1/256; alpha 1 gives src exactly.
    """
    a = np.rint(np.clip(np.asarray(alpha, dtype=np.float32), 0.0, 1.0) * 256.0).astype(np.uint32)
    if a.ndim == dst.ndim + 1:
        a = a[..., 0]
    b = np.uint32(256) - a
    lo = np.uint32(0x00FF00FF)
    rb = (((dst & lo) * b + (src & lo) * a + np.uint32(0x00800080)) >> 8) & lo
    ga = ((((dst >> 8) & lo) * b + ((src >> 8) & lo) * a + np.uint32(0x00800080)) >> 8) & lo
    return rb | (ga << 8)


def _around(centres: np.ndarray, offsets: np.ndarray) -> tuple[np.ndarray, ...]:
    """Pixels near each centre: columns u, rows v (P, K) int64 and their centres' distance."""
    base = np.floor(centres).astype(np.int64)
    u = base[:, 0:1] + offsets[None, :, 0]
    v = base[:, 1:2] + offsets[None, :, 1]
    du = u + 0.5 - centres[:, 0:1]
    dv = v + 0.5 - centres[:, 1:2]
    return u, v, np.sqrt(du * du + dv * dv)


def _in_frame(
    u: np.ndarray, v: np.ndarray, cov: np.ndarray, width: int, height: int
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Keep in-frame elements with coverage > 0: flat pixels, coverage, element index."""
    ok = (cov > 0.0) & (u >= 0) & (u < width) & (v >= 0) & (v < height)
    sel = np.flatnonzero(ok.ravel())
    return (v.ravel()[sel] * width + u.ravel()[sel]), cov.ravel()[sel], sel


@dataclass(frozen=True, slots=True)
class Layer:
    """Rasterised primitives ready to blend: distinct flat pixels, colours and opacities.

    Attributes:
        pixels: (M,) int64 flat pixel indices (row · width + column), distinct.
        colour: (M,) or () uint32 RGBX colours (`pack_rgb`).
        alpha: (M,) float32 opacities in (0, 1].
    """

    pixels: np.ndarray
    colour: np.ndarray
    alpha: np.ndarray

    @classmethod
    def empty(cls) -> Layer:
        """A layer that draws nothing."""
        return cls(np.zeros(0, np.int64), np.zeros(0, np.uint32), np.zeros(0, np.float32))


class Canvas:
    """An RGB frame (height, width, 3) uint8 with anti-aliased compositing; width, height in px."""

    def __init__(self, width: int, height: int):
        self.width, self.height = int(width), int(height)
        # RGBX: four bytes a pixel, so that a pixel is one uint32 for gathers and scatters
        # (3-byte rows are slow to fancy-index) and ffmpeg takes it as-is (pix_fmt rgb0).
        self.rgbx = np.full((self.height, self.width, 4), 255, dtype=np.uint8)
        self._flat = self.rgbx.view(np.uint32).reshape(-1)
        self._key = np.zeros(self.width * self.height, dtype=np.int64)

    @property
    def rgb(self) -> np.ndarray:
        """The frame (height, width, 3) uint8, a view into the canvas."""
        return self.rgbx[..., :3]

    def reset(self, background: np.ndarray) -> None:
        """Copy `background`, (height, width, 3) or (height, width, 4) uint8, into the frame."""
        if background.shape[-1] == 4:
            np.copyto(self.rgbx, background)
        else:
            self.rgbx[..., :3] = background

    def draw(self, layer: Layer) -> None:
        """Blend `layer` over the frame."""
        if layer.pixels.size:
            p = layer.pixels
            self._flat[p] = blend_packed(self._flat[p], layer.colour, layer.alpha)

    def blend(self, pixels: np.ndarray, colour: np.ndarray, alpha: np.ndarray) -> None:
        """Blend RGB colour (M, 3) or (3,) 0..255 with opacity (M,) over distinct `pixels`."""
        self.draw(Layer(pixels, pack_rgb(colour), np.asarray(alpha, dtype=np.float32)))

    # ------------------------------------------------------------ compositing

    def composite(
        self,
        pixels: np.ndarray,
        alpha: np.ndarray,
        colour_of: Callable[[np.ndarray], np.ndarray],
    ) -> Layer:
        """Resolve elements to a layer: per pixel, its most opaque element.

        Args:
            pixels: (L,) int64 flat pixel indices (row * width + column), in the frame.
            alpha: (L,) float opacities in (0, 1].
            colour_of: maps winning element indices (M,) into [0, L) to (M, 3) float RGB
                in 0..255; called once, for the winners only.
        """
        if pixels.size == 0:
            return Layer.empty()
        q = np.rint(np.clip(alpha, 0.0, 1.0) * _ALPHA_LEVELS).astype(np.int64)
        keep = q > 0
        if not keep.all():
            idx = np.flatnonzero(keep)
            pixels, q = pixels[idx], q[idx]
        else:
            idx = None
        if pixels.size == 0:
            return Layer.empty()
        packed = (q << 32) | np.arange(pixels.size, dtype=np.int64)
        np.maximum.at(self._key, pixels, packed)
        # Each pixel's winner is the one element whose packed key survived: no frame scan.
        won = self._key[pixels] == packed
        self._key[pixels] = 0
        touched = pixels[won]
        win = np.flatnonzero(won)
        a = q[win].astype(np.float32) / _ALPHA_LEVELS
        colour = pack_rgb(colour_of(win if idx is None else idx[win]))
        return Layer(touched, colour, a)

    # ------------------------------------------------------------ primitives

    def discs(
        self,
        centres: np.ndarray,
        radii: np.ndarray,
        fill: np.ndarray,
        outline: np.ndarray | None = None,
        outline_width: float = 0.0,
        alpha: float = 1.0,
    ) -> Layer:
        """Filled anti-aliased discs, optionally with an outline drawn inside the edge.

        Args:
            centres: (N, 2) continuous pixel coordinates (u, v).
            radii: (N,) radii, px.
            fill: (N, 3) RGB 0..255.
            outline: (N, 3) RGB of the outline, or None.
            outline_width: outline width, px (inside the radius).
            alpha: opacity of the whole layer.
        """
        centres = np.asarray(centres, dtype=np.float64)
        if len(centres) == 0:
            return Layer.empty()
        radii = np.broadcast_to(np.asarray(radii, dtype=np.float64), (len(centres),))
        # Pixel centres within r + 0.5 of a centre matter; they lie within r + 0.5 + √½ of
        # the pixel holding the centre (rounded up to a half pixel, for the offsets' cache).
        offsets = _disc_offsets(float(np.ceil((radii.max() + 1.21) * 2) / 2))
        u, v, dist = _around(centres, offsets)
        cov = np.clip(radii[:, None] + 0.5 - dist, 0.0, 1.0)
        pixels, cov, sel = _in_frame(u, v, cov, self.width, self.height)
        k = offsets.shape[0]
        fill = np.asarray(fill, dtype=np.float32)

        def colour_of(win: np.ndarray) -> np.ndarray:
            owner = sel[win] // k
            if outline is None or outline_width <= 0.0:
                return fill[owner]
            inner = np.clip(
                radii[owner] - outline_width + 0.5 - dist.ravel()[sel[win]], 0.0, 1.0
            ).astype(np.float32)[:, None]
            edge = np.asarray(outline, dtype=np.float32)[owner]
            return edge + (fill[owner] - edge) * inner

        return self.composite(pixels, cov * alpha, colour_of)

    def rings(
        self,
        centres: np.ndarray,
        radius: float,
        width: float,
        colour: tuple[float, float, float],
        alpha: float = 1.0,
    ) -> Layer:
        """Anti-aliased circles (outlines only) of one radius around each centre.

        Args:
            centres: (N, 2) continuous pixel coordinates.
            radius: circle radius, px.
            width: line width, px.
            colour: RGB 0..255.
            alpha: opacity.
        """
        centres = np.asarray(centres, dtype=np.float64)
        if len(centres) == 0 or radius <= 0:
            return Layer.empty()
        half = 0.5 * width
        offsets = _ring_offsets(float(radius), float(np.ceil((half + 1.5) * 2) / 2))
        u, v, dist = _around(centres, offsets)
        cov = np.clip(half + 0.5 - np.abs(dist - radius), 0.0, 1.0)
        cov = np.minimum(cov, max(width, 1e-3))  # hairlines thinner than 1 px: fainter
        pixels, cov, _ = _in_frame(u, v, cov, self.width, self.height)
        rgb = np.asarray(colour, dtype=np.float32)
        return self.composite(pixels, cov * alpha, lambda win: np.broadcast_to(rgb, (len(win), 3)))

    def strokes(
        self,
        a: np.ndarray,
        b: np.ndarray,
        width: float,
        colour: np.ndarray,
        alpha: np.ndarray | float = 1.0,
        spacing: float | None = None,
    ) -> Layer:
        """Thin anti-aliased lines by splatting (`splat.stroke_samples`): for graph edges.

        Overlaps add up (clipped at opaque), as ink would; colours mix by weight.

        Args:
            a: (S, 2) start points, continuous pixel coordinates.
            b: (S, 2) end points.
            width: line width, px.
            colour: (S, 3) or (3,) RGB 0..255.
            alpha: (S,) or scalar opacity.
            spacing: sample spacing along the line, px (see `splat.stroke_samples`).
        """
        pix, w, who = stroke_samples(a, b, width, (self.width, self.height), alpha, spacing)
        if pix.size == 0:
            return Layer.empty()
        touched, first = self._unique_pixels(pix)
        cover = np.zeros(touched.size)
        slot = self._key[pix] - 1  # each element's index into `touched`
        np.add.at(cover, slot, w)
        colour = np.asarray(colour, dtype=np.float64)
        if colour.ndim == 2:
            sums = np.zeros((touched.size, 3))
            np.add.at(sums, slot, w[:, None] * colour[who])
            rgb = sums / np.maximum(cover, 1e-12)[:, None]
        else:
            rgb = colour
        self._key[pix] = 0
        keep = cover > 0.5 / _ALPHA_LEVELS
        rgb = rgb[keep] if colour.ndim == 2 else rgb
        return Layer(touched[keep], pack_rgb(rgb), np.minimum(cover[keep], 1.0).astype(np.float32))

    def _unique_pixels(self, pix: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distinct pixels of `pix` (L,) without a sort or a frame scan.

        Returns the distinct pixels (M,) and, per distinct pixel, one element index; leaves
        `_key[p]` = 1 + (index of p in the distinct pixels) for the caller to read and clear.
        """
        order = np.arange(1, pix.size + 1, dtype=np.int64)
        np.maximum.at(self._key, pix, order)
        first = np.flatnonzero(self._key[pix] == order)
        touched = pix[first]
        self._key[touched] = np.arange(1, touched.size + 1)
        return touched, first


# ---------------------------------------------------------------- overlays


def blend_mask(canvas: Canvas, mask: np.ndarray, x: int, y: int, colour: tuple) -> None:
    """Blend `colour` through an alpha mask (h, w) in 0..1 with its corner at pixel (x, y)."""
    h, w = mask.shape
    x0, y0 = max(x, 0), max(y, 0)
    x1, y1 = min(x + w, canvas.width), min(y + h, canvas.height)
    if x1 <= x0 or y1 <= y0:
        return
    m = mask[y0 - y : y1 - y, x0 - x : x1 - x]
    region = canvas.rgbx.view(np.uint32)[y0:y1, x0:x1, 0]
    region[...] = blend_packed(region, pack_rgb(colour), m)
