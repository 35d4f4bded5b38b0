"""Vectorised anti-aliased rasterising into a numpy RGB frame.

Every primitive (disc, ring, line segment) becomes a set of *elements*: one (pixel, alpha)
pair per pixel near it, computed for all primitives of a layer at once from an exact
distance field (coverage = clip(half_width + 0.5 - distance, 0, 1)). Within a layer each
pixel keeps its most opaque element (`np.maximum.at` on a packed alpha/element key), which
is then composited "over" the frame. Max rather than sum is what makes overlapping pieces
of one polyline, or touching discs, draw without dark seams. Coordinates are continuous
pixel coordinates (u right, v down; pixel (i, j) covers [j, j+1) × [i, i+1)).
"""

from __future__ import annotations

from collections.abc import Callable
from functools import lru_cache

import numpy as np

_ALPHA_LEVELS = 255  # alpha is quantised to 8 bits for the max-key, like the output
_MAX_PIECE = 4.0  # px: longer segments are split so that every piece fits a small window
_SHORT_PIECE = 1.0  # px: pieces up to this long use a smaller window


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


class Canvas:
    """An RGB frame (height, width, 3) uint8 with anti-aliased compositing.

    Args:
        width: frame width, px.
        height: frame height, px.
    """

    def __init__(self, width: int, height: int):
        self.width, self.height = int(width), int(height)
        self.rgb = np.zeros((self.height, self.width, 3), dtype=np.uint8)
        self._flat = self.rgb.reshape(-1, 3)
        self._key = np.zeros(self.width * self.height, dtype=np.int64)

    def reset(self, background: np.ndarray) -> None:
        """Copy `background` (height, width, 3) uint8 into the frame."""
        np.copyto(self.rgb, background)

    # ------------------------------------------------------------ compositing

    def composite(
        self,
        pixels: np.ndarray,
        alpha: np.ndarray,
        colour_of: Callable[[np.ndarray], np.ndarray],
    ) -> None:
        """Composite one layer: per pixel, its most opaque element, "over" the frame.

        Args:
            pixels: (L,) int64 flat pixel indices (row * width + column), in the frame.
            alpha: (L,) float opacities in (0, 1].
            colour_of: maps winning element indices (M,) into [0, L) to (M, 3) float RGB
                in 0..255; called once, for the winners only.
        """
        if pixels.size == 0:
            return
        q = np.rint(np.clip(alpha, 0.0, 1.0) * _ALPHA_LEVELS).astype(np.int64)
        keep = q > 0
        if not keep.all():
            idx = np.flatnonzero(keep)
            pixels, q = pixels[idx], q[idx]
        else:
            idx = None
        if pixels.size == 0:
            return
        elem = np.arange(pixels.size, dtype=np.int64)
        np.maximum.at(self._key, pixels, (q << 32) | elem)
        touched = np.flatnonzero(self._key)
        key = self._key[touched]
        self._key[touched] = 0
        win = key & 0xFFFFFFFF
        a = ((key >> 32).astype(np.float32) / _ALPHA_LEVELS)[:, None]
        colour = np.asarray(colour_of(win if idx is None else idx[win]), dtype=np.float32)
        dst = self._flat[touched].astype(np.float32)
        self._flat[touched] = (dst + (colour - dst) * a + 0.5).astype(np.uint8)

    # ------------------------------------------------------------ primitives

    def _place(self, base: np.ndarray, offsets: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixels base + offsets for every primitive: (P, K) columns u, rows v (int64)."""
        u = base[:, 0:1] + offsets[None, :, 0]
        v = base[:, 1:2] + offsets[None, :, 1]
        return u, v

    def _flatten(
        self, u: np.ndarray, v: np.ndarray, cov: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Keep in-frame elements with coverage > 0: flat pixels, coverage, element index."""
        ok = (cov > 0.0) & (u >= 0) & (u < self.width) & (v >= 0) & (v < self.height)
        sel = np.flatnonzero(ok.ravel())
        return (v.ravel()[sel] * self.width + u.ravel()[sel]), cov.ravel()[sel], sel

    def discs(
        self,
        centres: np.ndarray,
        radii: np.ndarray,
        fill: np.ndarray,
        outline: np.ndarray | None = None,
        outline_width: float = 0.0,
        alpha: float = 1.0,
    ) -> None:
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
            return
        radii = np.broadcast_to(np.asarray(radii, dtype=np.float64), (len(centres),))
        offsets = _disc_offsets(float(np.ceil(radii.max() * 2) / 2 + 1.5))
        base = np.floor(centres).astype(np.int64)
        u, v = self._place(base, offsets)
        du = u + 0.5 - centres[:, 0:1]
        dv = v + 0.5 - centres[:, 1:2]
        dist = np.sqrt(du * du + dv * dv)
        cov = np.clip(radii[:, None] + 0.5 - dist, 0.0, 1.0)
        pixels, cov, sel = self._flatten(u, v, cov)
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

        self.composite(pixels, cov * alpha, colour_of)

    def rings(
        self,
        centres: np.ndarray,
        radius: float,
        width: float,
        colour: tuple[float, float, float],
        alpha: float = 1.0,
    ) -> None:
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
            return
        half = 0.5 * width
        offsets = _ring_offsets(float(radius), float(np.ceil((half + 1.5) * 2) / 2))
        base = np.floor(centres).astype(np.int64)
        u, v = self._place(base, offsets)
        du = u + 0.5 - centres[:, 0:1]
        dv = v + 0.5 - centres[:, 1:2]
        cov = np.clip(half + 0.5 - np.abs(np.sqrt(du * du + dv * dv) - radius), 0.0, 1.0)
        cov = np.minimum(cov, max(width, 1e-3))  # hairlines thinner than 1 px: fainter
        pixels, cov, _ = self._flatten(u, v, cov)
        rgb = np.asarray(colour, dtype=np.float32)
        self.composite(pixels, cov * alpha, lambda win: np.broadcast_to(rgb, (len(win), 3)))

    def segments(
        self,
        a: np.ndarray,
        b: np.ndarray,
        width: float,
        colour: np.ndarray,
        alpha: np.ndarray | float = 1.0,
    ) -> None:
        """Anti-aliased line segments with round caps; joints of polylines are seamless.

        Args:
            a: (S, 2) start points, continuous pixel coordinates.
            b: (S, 2) end points.
            width: line width, px.
            colour: (S, 3) or (3,) RGB 0..255.
            alpha: (S,) or scalar opacity.
        """
        a = np.asarray(a, dtype=np.float64)
        b = np.asarray(b, dtype=np.float64)
        if len(a) == 0:
            return
        ok = np.isfinite(a).all(axis=1) & np.isfinite(b).all(axis=1)
        ok &= self._segment_visible(a, b, width)
        n = len(a)
        colour = np.broadcast_to(np.asarray(colour, dtype=np.float32), (n, 3))
        alpha_s = np.broadcast_to(np.asarray(alpha, dtype=np.float64), (n,))
        seg = np.flatnonzero(ok)
        if seg.size == 0:
            return
        a, b = a[seg], b[seg]
        # Split into pieces no longer than _MAX_PIECE so each fits a fixed small window.
        length = np.hypot(*(b - a).T)
        n_pieces = np.maximum(np.ceil(length / _MAX_PIECE).astype(np.int64), 1)
        owner = np.repeat(np.arange(seg.size), n_pieces)
        first = np.repeat(np.cumsum(n_pieces) - n_pieces, n_pieces)
        step = np.arange(owner.size) - first
        t0 = (step / n_pieces[owner])[:, None]
        t1 = ((step + 1) / n_pieces[owner])[:, None]
        d = b[owner] - a[owner]
        pa = a[owner] + t0 * d
        pb = a[owner] + t1 * d
        piece_len = length[owner] / n_pieces[owner]
        half = 0.5 * width
        parts_pix, parts_cov, parts_owner = [], [], []
        short = piece_len <= _SHORT_PIECE
        for group, max_len in ((np.flatnonzero(short), _SHORT_PIECE), (np.flatnonzero(~short), _MAX_PIECE)):
            if group.size == 0:
                continue
            pix, cov, who = self._pieces(pa[group], pb[group], half, max_len)
            parts_pix.append(pix)
            parts_cov.append(cov)
            parts_owner.append(seg[owner[group[who]]])
        pixels = np.concatenate(parts_pix)
        cov = np.concatenate(parts_cov)
        who = np.concatenate(parts_owner)
        cov = np.minimum(cov, max(width, 1e-3))  # hairlines thinner than 1 px: fainter
        self.composite(pixels, cov * alpha_s[who], lambda win: colour[who[win]])

    def _segment_visible(self, a: np.ndarray, b: np.ndarray, width: float) -> np.ndarray:
        """(S,) bool: the segment's bounding box meets the frame."""
        m = 0.5 * width + 2.0
        lo = np.minimum(a, b) - m
        hi = np.maximum(a, b) + m
        return (hi[:, 0] >= 0) & (lo[:, 0] <= self.width) & (hi[:, 1] >= 0) & (lo[:, 1] <= self.height)

    def _pieces(
        self, pa: np.ndarray, pb: np.ndarray, half: float, max_len: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Elements of pieces (P, 2)-(P, 2) no longer than `max_len`: pixels, coverage, piece."""
        mid = 0.5 * (pa + pb)
        # A pixel centre within half + 0.5 of the piece is within this of floor(mid).
        reach = 0.5 * max_len + half + 0.5 + np.sqrt(0.5)
        offsets = _disc_offsets(float(np.ceil(reach * 2) / 2))
        base = np.floor(mid).astype(np.int64)
        u, v = self._place(base, offsets)
        pu = u + 0.5 - pa[:, 0:1]
        pv = v + 0.5 - pa[:, 1:2]
        d = pb - pa
        dd = np.maximum((d * d).sum(axis=1), 1e-12)[:, None]
        t = np.clip((pu * d[:, 0:1] + pv * d[:, 1:2]) / dd, 0.0, 1.0)
        eu = pu - t * d[:, 0:1]
        ev = pv - t * d[:, 1:2]
        cov = np.clip(half + 0.5 - np.sqrt(eu * eu + ev * ev), 0.0, 1.0)
        pixels, cov, sel = self._flatten(u, v, cov)
        return pixels, cov, sel // offsets.shape[0]

    # ------------------------------------------------------------ overlays

    def rect(self, x0: int, y0: int, x1: int, y1: int, colour: tuple, alpha: float) -> None:
        """Blend a solid rectangle [x0, x1) × [y0, y1) (pixel indices, clipped)."""
        x0, x1 = max(x0, 0), min(x1, self.width)
        y0, y1 = max(y0, 0), min(y1, self.height)
        if x1 <= x0 or y1 <= y0:
            return
        region = self.rgb[y0:y1, x0:x1].astype(np.float32)
        rgb = np.asarray(colour, dtype=np.float32)
        self.rgb[y0:y1, x0:x1] = (region + (rgb - region) * alpha + 0.5).astype(np.uint8)

    def mask(self, mask: np.ndarray, x: int, y: int, colour: tuple) -> None:
        """Blend `colour` through an alpha mask (h, w) in 0..1 placed with its corner at (x, y)."""
        h, w = mask.shape
        x0, y0 = max(x, 0), max(y, 0)
        x1, y1 = min(x + w, self.width), min(y + h, self.height)
        if x1 <= x0 or y1 <= y0:
            return
        m = mask[y0 - y : y1 - y, x0 - x : x1 - x, None].astype(np.float32)
        region = self.rgb[y0:y1, x0:x1].astype(np.float32)
        rgb = np.asarray(colour, dtype=np.float32)
        self.rgb[y0:y1, x0:x1] = (region + (rgb - region) * m + 0.5).astype(np.uint8)
