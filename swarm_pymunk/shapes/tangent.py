"""Tangent circles on closed curves: the Appendix's count, and the curves it walks.

`circles_on(curves, d)` is how many circles of radius d fit tangent on the closed curves
(N_max for d = δ, N_min for d = ε; `shapes.capacity` states the convention and checks the
paper's assumptions with it, `laws.autorange` inverts it for `range: auto`).
`closed_curves` picks the closed polylines of a sampled zero set. The work is bounded
whatever the shape's size: at most MAX_SAMPLES points per resampling, and above MAX_WALKED
circles N is L / 2d (chords and arcs agree on a curve that long against d).

Pure numpy. Lengths in metres; curves are (M, 2) float64 polylines.
"""

from __future__ import annotations

import math

import numpy as np

__all__ = [
    "MAX_SAMPLES",
    "MAX_WALKED",
    "circles_on",
    "closed_curves",
    "curve_length",
    "resample",
    "tangent_circle_count",
    "too_long",
]

MAX_SAMPLES = 200_000
"""Most points of any resampling of ∂S (bounds time and memory on huge or finely cut shapes)."""

MAX_WALKED = 20_000
"""Most tangent circles placed one by one on a curve; above, N = ⌊L / 2d⌋ (approximate)."""

_WALK_STEPS = 16  # resampling steps per circle radius d of the walk


def tangent_circle_count(curve: np.ndarray, d: float) -> int:
    """Tangent circles of radius d with centres on a closed polyline (M, 2) (the Appendix).

    See the module docstring for the convention. "Would intersect the first circle" is
    tested only on the closing stretch, the last πd of arclength before the start (on a
    curve with ρ >= d every chord shorter than 2d spans less arclength than that); a walk
    that merely passes near the start across a stroke goes on. A curve too short for a
    second circle gives 1. The polyline's segments should be short against d (the walk
    interpolates linearly between vertices).
    """
    pts = np.asarray(curve, dtype=float)
    if np.allclose(pts[0], pts[-1]):
        pts = pts[:-1]
    pts = np.vstack([pts, pts[:1]])  # walk ends back at the start
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    total = arc[-1]
    start = pts[0]
    two_d = 2.0 * d
    count = 1
    cur = start
    i = 0  # the walk is on segment [i, i+1]
    while True:
        j = _first_beyond(pts, i + 1, cur, two_d)
        if j < 0:
            return count
        # j: the first vertex at chord >= 2d; the crossing is in [j-1, j]
        a, b = pts[j - 1], pts[j]
        cur, t = _circle_crossing(a, b, cur, two_d)
        i = j - 1
        remaining = total - (arc[i] + t * (arc[j] - arc[i]))
        closing = remaining <= math.pi * d
        if closing and np.linalg.norm(cur - start) < two_d * (1.0 - 1e-9):
            return count
        count += 1


def _first_beyond(pts: np.ndarray, start: int, c: np.ndarray, r: float) -> int:
    """Index of the first vertex from `start` on at distance >= r from c, or -1.

    Searched in windows that double, so a walk costs about its length, not its length
    times the number of circles.
    """
    width = 64
    while start < len(pts):
        stop = min(start + width, len(pts))
        ahead = np.flatnonzero(np.linalg.norm(pts[start:stop] - c, axis=1) >= r)
        if len(ahead):
            return start + int(ahead[0])
        start, width = stop, 2 * width
    return -1


def _circle_crossing(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, r: float
) -> tuple[np.ndarray, float]:
    """The point a + t (b − a) at distance r from c, with |a − c| < r <= |b − c|; and t."""
    ab = b - a
    ac = a - c
    qa = float(ab @ ab)
    qb = 2.0 * float(ab @ ac)
    qc = float(ac @ ac) - r * r
    if qa <= 0:
        return b.copy(), 1.0
    disc = max(qb * qb - 4 * qa * qc, 0.0)
    t = min(max((-qb + math.sqrt(disc)) / (2 * qa), 0.0), 1.0)  # the larger root
    return a + t * ab, t


def circles_on(curves: list[np.ndarray], d: float) -> int:
    """Tangent circles summed over components, each walked on a resampling at d/16.

    A curve that would take more than MAX_WALKED circles counts ⌊length / 2d⌋ instead.
    """
    total = 0
    for c in curves:
        if too_long(c, d):
            total += int(curve_length(c) // (2.0 * d))
        else:
            most = 2 * _WALK_STEPS * (MAX_WALKED + 1)
            total += tangent_circle_count(resample(c, d / _WALK_STEPS, most), d)
    return total


def too_long(curve: np.ndarray, d: float) -> bool:
    """True when the curve takes more than MAX_WALKED circles of radius d."""
    return curve_length(curve) / (2.0 * d) > MAX_WALKED


def closed_curves(lines: list[np.ndarray]) -> tuple[list[np.ndarray], int]:
    """The closed curves among sampled polylines (closing point dropped), and the open count.

    Closed: the gap from the last point back to the first is no longer than the longest
    step along the curve (1.5× for rounding), so an uneven sampling still closes; a contour
    cut by the edge of the sampled region has its ends far apart.
    """
    closed, n_open = [], 0
    for line in lines:
        line = np.asarray(line, dtype=float)
        if len(line) < 3 or not np.isfinite(line).all():
            n_open += len(line) >= 3
            continue
        gap = float(np.linalg.norm(line[0] - line[-1]))
        steps = np.linalg.norm(np.diff(line, axis=0), axis=1)
        if gap == 0.0:
            closed.append(line[:-1])
        elif gap <= 1.5 * float(steps.max()) + 1e-12:
            closed.append(line)
        else:
            n_open += 1
    return closed, n_open


def curve_length(curve: np.ndarray) -> float:
    """Length of the closed polyline (M, 2), its closing segment included, m."""
    pts = np.vstack([curve, curve[:1]])
    return float(np.sum(np.linalg.norm(np.diff(pts, axis=0), axis=1)))


def resample(curve: np.ndarray, step: float, most: int = MAX_SAMPLES) -> np.ndarray:
    """Points evenly spaced along the closed curve, about `step` apart (at most `most`)."""
    pts = np.vstack([curve, curve[:1]])
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(pts, axis=0), axis=1))])
    n = min(max(int(math.ceil(arc[-1] / step)), 8), most)
    t = np.arange(n) * (arc[-1] / n)
    return np.column_stack([np.interp(t, arc, pts[:, 0]), np.interp(t, arc, pts[:, 1])])
