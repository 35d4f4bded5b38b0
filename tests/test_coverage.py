"""`coverage`: the covered fraction of ∂S's length, against arcs computed by hand."""

from __future__ import annotations

import numpy as np
import pytest

from swarm_pymunk.results.metrics import COVERAGE_RADIUS, coverage
from swarm_pymunk.shapes.analytic import Circle, Star
from swarm_pymunk.shapes.distance import BoundaryCurves


def _circle(radius: float = 10.0, m: int = 4001) -> tuple[np.ndarray, np.ndarray, float]:
    t = np.linspace(0.0, 2 * np.pi, m)
    p = radius * np.column_stack([np.cos(t), np.sin(t)])
    return p[:-1], p[1:], float(np.hypot(*np.diff(p, axis=0).T).sum())


def test_bunched_robots_cover_the_arc_within_reach() -> None:
    """N robots at one point cover the arc whose chord to it is at most r = 0.75 L / N."""
    a, b, length = _circle()
    for n in (3, 4, 6):
        r = COVERAGE_RADIUS * length / n
        expected = 4 * np.arcsin(r / 20.0) * 10.0 / length  # chord 2R sin(φ/2) = r, arc 2φR
        assert coverage(np.tile([[10.0, 0.0]], (n, 1)), a, b) == pytest.approx(expected, abs=1e-6)


def test_even_spacing_covers_all_and_one_half_about_half() -> None:
    a, b, _ = _circle()
    t = np.linspace(0, 2 * np.pi, 40, endpoint=False)
    even = 10.0 * np.column_stack([np.cos(t), np.sin(t)])
    assert coverage(even, a, b) == pytest.approx(1.0)
    half = 10.0 * np.column_stack([np.cos(t / 2), np.sin(t / 2)])  # 40 robots on 39/80 of it
    # the arc they span, plus 0.75 L/N of arc (nearly: chord ≈ arc) beyond each end
    assert coverage(half, a, b) == pytest.approx(39 / 80 + 2 * 0.75 / 40, abs=2e-3)


def test_far_robots_cover_nothing_and_coverage_matches_dense_sampling_on_a_star() -> None:
    star = Star((0.0, 0.0), 23.0, 0.2, 5, 0.0)
    curves = BoundaryCurves.of(star)
    assert coverage(np.zeros((10, 2)), curves.a, curves.b) == 0.0
    rng = np.random.default_rng(3)
    q = rng.uniform(-28, 28, (25, 2))
    # an independent estimate: 2e5 points along the chords, each covered or not
    length = np.hypot(*(curves.b - curves.a).T)
    s = rng.uniform(0, length.sum(), 200_000)
    seg = np.searchsorted(np.cumsum(length), s)
    frac = (s - np.concatenate([[0], np.cumsum(length)[:-1]])[seg]) / length[seg]
    pts = curves.a[seg] + frac[:, None] * (curves.b[seg] - curves.a[seg])
    r = COVERAGE_RADIUS * length.sum() / len(q)
    d = np.min(np.hypot(pts[:, None, 0] - q[None, :, 0], pts[:, None, 1] - q[None, :, 1]), axis=1)
    assert coverage(q, curves.a, curves.b) == pytest.approx(np.mean(d <= r), abs=5e-3)


def test_a_circle_target_is_measured_on_its_own_sampling() -> None:
    from swarm_pymunk.run.outcome import coverage_of

    t = np.linspace(0, 2 * np.pi, 12, endpoint=False)
    q = 5.0 * np.column_stack([np.cos(t), np.sin(t)])
    assert coverage_of(Circle((0.0, 0.0), 5.0), q) == pytest.approx(1.0)
    assert coverage_of(Circle((0.0, 0.0), 5.0), q[:1]) == pytest.approx(1.0)  # r = 0.75 L
