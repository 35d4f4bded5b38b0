"""The Euclidean distance from points to a shape's boundary curves ∂S = {s = 0}.

|s| / ‖∇s‖ is only a first-order estimate: wherever ∇s is small (thin-plate-spline letters)
it reports tens of metres for robots a few metres away. `BoundaryCurves` samples ∂S once,
densely, and answers exact distances to that sampling:

* sampling: the shape's own boundary polylines (`Shape.boundary`: exact parametrisations for
  analytic shapes, a contour of s for fitted ones) have every vertex moved onto s = 0 by
  Newton steps along ∇s; then each chord whose midpoint strays more than TOLERANCE (0.1 mm)
  from ∂S, or that is longer than MAX_CHORD (1 m), is split at that midpoint moved onto ∂S,
  until none is (adaptive: dense at corners, sparse where ∂S is flat);
* distance: the nearest chord of the polyline through those vertices, found exactly (point
  to segment) by branch and bound in a hierarchy of boxes over runs of consecutive segments
  (numba), each point starting from its nearest chord of the previous call; then the foot on
  that chord is moved onto ∂S (two Newton steps) and the distance to it is returned.

Error bound: the vertices lie on ∂S, and between two vertices an arc of ∂S departs from its
chord the most near the chord's midpoint (the sagitta h² / (8 ρ) for a chord h on a radius of
curvature ρ), which the refinement keeps below TOLERANCE; so the nearest chord is the right
one up to 1e-4 m (`BoundaryCurves.deviation` holds the measured largest departure), and the
returned distance, to a point of ∂S, is never below the true distance and above it by at
most that, in practice by far less (second order: 2e-7 m near the fig4 star). Checked
against brute-force distances to millions of points of the exact parametrisation in
tests/test_shapes_distance.py. Chords shorter than MIN_CHORD
(0.1 mm) are not split further: only at a corner of a fitted field could the bound be
exceeded, by at most MIN_CHORD / 2.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Protocol

import numpy as np
from numba import njit


class ShapeField(Protocol):
    """What the distance needs of a shape (`shapes.base.Shape` is one): s, ∇s and ∂S.

    A protocol, so that `base` imports this module and not the reverse.
    """

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """s(q) (N,) and ∇s(q) (N, 2) for positions q (N, 2), metres."""

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The zero set as polylines, each (M, 2), metres."""


TOLERANCE = 1e-4
"""How far a chord of the sampled boundary may stray from ∂S (at its midpoint), m."""

MAX_CHORD = 1.0
"""Longest chord, m (short ones keep the hierarchy's boxes tight)."""

MIN_CHORD = 1e-4
"""Chords shorter than this are not split further (corners of a fitted field), m."""

LEAF = 16
"""Consecutive segments per leaf of the hierarchy."""


class BoundaryCurves:
    """∂S of a shape, sampled once, with a fast exact point-to-polyline distance.

    Args:
        lines: polylines (M_k, 2) whose vertices lie on ∂S; a line whose ends are within one
            segment of each other is closed.
        deviation: how far the chords stray from ∂S at most, m (the error bound).
    """

    def __init__(self, lines: list[np.ndarray], deviation: float, shape: ShapeField | None = None):
        self.deviation = float(deviation)
        self.shape = shape
        a, b = [], []
        for line in lines:
            pts = np.asarray(line, dtype=float)
            if len(pts) < 2:
                continue
            if is_closed(pts):
                pts = np.vstack([pts, pts[:1]]) if np.any(pts[0] != pts[-1]) else pts
            a.append(pts[:-1])
            b.append(pts[1:])
        if not a:
            raise ValueError("the shape has no boundary curve to measure distances to")
        self.a = np.ascontiguousarray(np.concatenate(a))
        self.b = np.ascontiguousarray(np.concatenate(b))
        self.boxes = _hierarchy(self.a, self.b)
        self._hint = np.zeros(0, dtype=np.int64)

    @classmethod
    def of(cls, shape: ShapeField, tolerance: float = TOLERANCE) -> BoundaryCurves:
        """Sample `shape`'s boundary until every chord is within `tolerance` of ∂S, m."""
        lines = [np.asarray(x, dtype=float) for x in shape.boundary(400) if len(x) >= 2]
        refined, deviation = [], 0.0
        for line in lines:
            closed = is_closed(line)
            if closed and np.any(line[0] != line[-1]):
                line = np.vstack([line, line[:1]])
            pts, dev = refine(shape, onto_zero_set(shape, line), tolerance)
            refined.append(pts)
            deviation = max(deviation, dev)
        return cls(refined, deviation, shape)

    def carried(self, move: Callable[[np.ndarray], np.ndarray], scale: float) -> BoundaryCurves:
        """The same chords moved by a similarity `move` ((M, 2) -> (M, 2)) of ratio `scale`.

        A similarity maps chords to chords and scales their departure from ∂S by `scale`;
        the copy measures distances to its chords only (no Newton step onto a field).
        """
        curves = object.__new__(BoundaryCurves)
        curves.deviation = self.deviation * float(scale)
        curves.shape = None
        curves.a = np.ascontiguousarray(move(self.a))
        curves.b = np.ascontiguousarray(move(self.b))
        curves.boxes = _hierarchy(curves.a, curves.b)
        curves._hint = np.zeros(0, dtype=np.int64)
        return curves

    def distance(self, q: np.ndarray) -> np.ndarray:
        """Distance from each point of q (N, 2) to the sampled ∂S, (N,), m."""
        q = np.ascontiguousarray(q, dtype=float).reshape(-1, 2)
        hint = self._hint
        if len(hint) != len(q):  # robots move little between frames: start from last nearest
            hint = self._hint = np.zeros(len(q), dtype=np.int64)
        d = np.empty(len(q))
        foot = np.empty_like(q)
        _distances_into(q, self.a, self.b, self.boxes, hint, d, foot)
        if self.shape is None or not len(q):
            return d
        # the foot on the nearest chord, moved onto ∂S: |q − p| is a distance to a point of
        # ∂S (never below the true distance) and exceeds it only to second order
        p = onto_zero_set(self.shape, foot, iterations=2)
        _onto_curve(q, foot, p, d, 2.0 * self.deviation + 1e-12)
        return d


def is_closed(pts: np.ndarray) -> bool:
    """A polyline closes when its ends are no farther apart than its longest segment."""
    if len(pts) < 3:
        return False
    seg = np.hypot(*np.diff(pts, axis=0).T)
    return bool(np.hypot(*(pts[-1] - pts[0])) <= 1.5 * seg.max())


def refine(shape: ShapeField, pts: np.ndarray, tolerance: float) -> tuple[np.ndarray, float]:
    """Split chords (at their midpoint moved onto ∂S) until each is within `tolerance`.

    Chords longer than MAX_CHORD are split too. Returns the points and the largest
    deviation of a chord's midpoint from ∂S, m.
    """
    for _ in range(40):
        dev, chord, on = _chord_deviation(shape, pts)
        split = ((dev > tolerance) | (chord > MAX_CHORD)) & (chord > MIN_CHORD)
        if not split.any():
            break
        out = np.empty((len(pts) + int(split.sum()), 2))
        at = np.arange(len(pts)) + np.concatenate([[0], np.cumsum(split)])
        out[at] = pts
        out[at[:-1][split] + 1] = on[split]
        pts = out
    dev = _chord_deviation(shape, pts)[0]
    return pts, float(dev.max()) if len(dev) else 0.0


def _chord_deviation(shape: ShapeField, pts: np.ndarray) -> tuple[np.ndarray, ...]:
    """Per chord: its midpoint's distance to ∂S along ∇s, its length, the point on ∂S."""
    mid = 0.5 * (pts[:-1] + pts[1:])
    on = onto_zero_set(shape, mid)
    return np.hypot(*(on - mid).T), np.hypot(*np.diff(pts, axis=0).T), on


def onto_zero_set(shape: ShapeField, pts: np.ndarray, iterations: int = 6) -> np.ndarray:
    """Newton steps x ← x − s ∇s / ‖∇s‖² (points where ∇s vanishes stay)."""
    x = pts.copy()
    for _ in range(iterations):
        s, g = shape.evaluate(x)
        _newton_step(x, np.ascontiguousarray(s, dtype=float), np.ascontiguousarray(g, dtype=float))
    return x


@njit(cache=True)
def _newton_step(x, s, g):
    """X ← x − s g / ‖g‖² in place where ‖g‖² > 1e-24 (the numpy expression, per point)."""
    for i in range(x.shape[0]):
        g0 = g[i, 0]
        g1 = g[i, 1]
        g2 = g0 * g0 + g1 * g1
        if g2 > 1e-24:
            k = s[i] / g2
            x[i, 0] -= k * g0
            x[i, 1] -= k * g1


@njit(cache=True)
def _onto_curve(q, foot, p, d, slack):
    """Set d to |q − p| where the foot moved at most `slack` onto ∂S (p), in place."""
    for i in range(q.shape[0]):
        if math.hypot(p[i, 0] - foot[i, 0], p[i, 1] - foot[i, 1]) <= slack:
            d[i] = math.hypot(q[i, 0] - p[i, 0], q[i, 1] - p[i, 1])


def _hierarchy(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Nodes (2P − 1, 9) of a complete binary tree over leaves of LEAF segments, heap order.

    Node k has children 2k + 1 and 2k + 2; leaf j (segments j·LEAF ...) is node P − 1 + j.
    Columns 0-3: the node's box [x0, y0, x1, y1]; empty leaves (padding) have an inverted box
    that no point is near. Columns 4-8: its capsule (`_capsules`).
    """
    n_leaves = -(-len(a) // LEAF)
    p = 1 << max(int(math.ceil(math.log2(max(n_leaves, 1)))), 0)
    lo = np.minimum(a, b)
    hi = np.maximum(a, b)
    starts = np.arange(0, len(a), LEAF)
    leaf = np.full((p, 4), [np.inf, np.inf, -np.inf, -np.inf])
    leaf[:n_leaves, :2] = np.minimum.reduceat(lo, starts, axis=0)
    leaf[:n_leaves, 2:] = np.maximum.reduceat(hi, starts, axis=0)
    levels = [leaf]
    while len(levels[-1]) > 1:
        c = levels[-1]
        parent = np.empty((len(c) // 2, 4))
        parent[:, :2] = np.minimum(c[0::2, :2], c[1::2, :2])
        parent[:, 2:] = np.maximum(c[0::2, 2:], c[1::2, 2:])
        levels.append(parent)
    boxes = np.concatenate(levels[::-1])
    return np.ascontiguousarray(np.hstack([boxes, _capsules(a, b, p)]))


@njit(cache=True)
def _capsules(a, b, p):
    """Each node's capsule (2P − 1, 5): [sx, sy, ex, ey, r], r < 0 for an empty node.

    The segment from the start of the node's first chord to the end of its last, and r the
    largest distance of the node's chord ends from it: every chord of the node lies within r
    of that segment (the capsule is convex), so a point's distance to the segment minus r
    bounds its distance to any of the node's chords from below. Far from ∂S this bound is
    far tighter than the box's (a box beside the nearest chord is as near as the chord).
    """
    n_seg = a.shape[0]
    out = np.empty((2 * p - 1, 5))
    for k in range(2 * p - 1):
        depth = 0
        while (1 << (depth + 1)) - 1 <= k:
            depth += 1
        span = (p >> depth) * LEAF
        s0 = (k - ((1 << depth) - 1)) * span
        s1 = min(s0 + span, n_seg)
        if s0 >= s1:
            out[k, :4] = 0.0
            out[k, 4] = -1.0
            continue
        sx, sy, ex, ey = a[s0, 0], a[s0, 1], b[s1 - 1, 0], b[s1 - 1, 1]
        r2 = 0.0
        for s in range(s0, s1):
            r2 = max(r2, _segment_d2(sx, sy, ex, ey, a[s, 0], a[s, 1]))
            r2 = max(r2, _segment_d2(sx, sy, ex, ey, b[s, 0], b[s, 1]))
        out[k, 0] = sx
        out[k, 1] = sy
        out[k, 2] = ex
        out[k, 3] = ey
        out[k, 4] = math.sqrt(r2)
    return out


@njit(cache=True, inline="always")
def _capsule_d2(box, k, x, y):
    """A lower bound of the squared distance from (x, y) to node k's chords (0: none known).

    Less a margin far above rounding (1e-9 of the coordinates' size, at least 1 nm), so that
    it never exceeds a chord's computed `_segment_d2`: pruning on it never skips a chord
    that the boxes alone would have let improve the bound (the same nearest chord, bit for bit).
    """
    r = box[k, 8]
    if r < 0.0:
        return 0.0
    sx, sy, ex, ey = box[k, 4], box[k, 5], box[k, 6], box[k, 7]
    margin = 1e-9 * (1.0 + abs(x) + abs(y) + abs(sx) + abs(sy) + abs(ex) + abs(ey))
    gap = math.sqrt(_segment_d2(sx, sy, ex, ey, x, y)) - r - margin
    if gap <= 0.0:
        return 0.0
    return gap * gap


@njit(cache=True, inline="always")
def _box_d2(box, k, x, y):
    dx = max(box[k, 0] - x, 0.0, x - box[k, 2])
    dy = max(box[k, 1] - y, 0.0, y - box[k, 3])
    return dx * dx + dy * dy


@njit(cache=True, inline="always")
def _segment_d2(ax, ay, bx, by, x, y):
    ux = bx - ax
    uy = by - ay
    L2 = ux * ux + uy * uy
    t = 0.0
    if L2 > 0.0:
        t = min(max(((x - ax) * ux + (y - ay) * uy) / L2, 0.0), 1.0)
    dx = x - (ax + t * ux)
    dy = y - (ay + t * uy)
    return dx * dx + dy * dy


@njit(cache=True, inline="always")
def _nearest(q, a, b, box, hint, i, stack, d, foot):
    """Point i's nearest segment by branch and bound: d[i], foot[i], hint[i] (see below)."""
    first_leaf = box.shape[0] // 2
    n_seg = a.shape[0]
    x = q[i, 0]
    y = q[i, 1]
    h = hint[i] if hint[i] < n_seg else 0
    best = _segment_d2(a[h, 0], a[h, 1], b[h, 0], b[h, 1], x, y)
    nearest = h
    top = 0
    stack[0] = 0
    while top >= 0:
        k = stack[top]
        top -= 1
        if _box_d2(box, k, x, y) >= best or _capsule_d2(box, k, x, y) >= best:
            continue
        if k >= first_leaf:
            s0 = (k - first_leaf) * LEAF
            for s in range(s0, min(s0 + LEAF, n_seg)):
                d2 = _segment_d2(a[s, 0], a[s, 1], b[s, 0], b[s, 1], x, y)
                if d2 < best:
                    best = d2
                    nearest = s
            continue
        left = 2 * k + 1
        right = left + 1
        if _box_d2(box, left, x, y) <= _box_d2(box, right, x, y):
            stack[top + 1] = right
            stack[top + 2] = left
        else:
            stack[top + 1] = left
            stack[top + 2] = right
        top += 2
    d[i] = math.sqrt(best)
    hint[i] = nearest
    ax = a[nearest, 0]
    ay = a[nearest, 1]
    ux = b[nearest, 0] - ax
    uy = b[nearest, 1] - ay
    t = ((x - ax) * ux + (y - ay) * uy) / max(ux * ux + uy * uy, 1e-300)
    t = min(max(t, 0.0), 1.0)
    foot[i, 0] = ax + t * ux
    foot[i, 1] = ay + t * uy


@njit(cache=True)
def _distances_into(q, a, b, box, hint, d, foot):
    """Exact distance d (N,) from each q to the nearest segment (a_i, b_i), by branch and bound.

    hint[i] is a segment to start from (any: it only sets the first bound, so a good one,
    last call's nearest, prunes more); it is updated to point i's nearest segment, and
    foot[i] (N, 2) is set to the nearest point of that segment.
    """
    stack = np.empty(128, dtype=np.int64)
    for i in range(q.shape[0]):
        _nearest(q, a, b, box, hint, i, stack, d, foot)


def _distances(q, a, b, box, hint):
    """Distances (N,) from q (N, 2) to the nearest segments (see `_distances_into`)."""
    d = np.empty(len(q))
    _distances_into(q, a, b, box, hint, d, np.empty_like(q))
    return d
