"""`coverage`: only robots on ∂S cover, each its share; checked on configurations built to a
known value and against an independent count along the outline."""

from __future__ import annotations

import numpy as np
import pytest

from swarm_pymunk.results.metrics import coverage
from swarm_pymunk.shapes.analytic import Circle

R = 10.0


def _circle(center=(0.0, 0.0), radius: float = R, m: int = 4000) -> tuple[np.ndarray, ...]:
    t = np.linspace(0.0, 2 * np.pi, m + 1)
    p = np.asarray(center) + radius * np.column_stack([np.cos(t), np.sin(t)])
    return p[:-1], p[1:]


def _on_circle(theta: np.ndarray, radius: float = R) -> np.ndarray:
    return radius * np.column_stack([np.cos(theta), np.sin(theta)])


def test_evenly_on_the_outline_covers_all() -> None:
    a, b = _circle()
    for n in (8, 40, 100):
        q = _on_circle(np.linspace(0, 2 * np.pi, n, endpoint=False))
        assert coverage(q, a, b, 0.1) == pytest.approx(1.0, abs=1e-9)


def test_half_of_them_one_metre_off_cover_half() -> None:
    a, b = _circle()
    q = _on_circle(np.linspace(0, 2 * np.pi, 40, endpoint=False))
    q[1::2] *= (R + 1.0) / R  # every other robot 1 m outside ∂S
    assert coverage(q, a, b, 0.1) == pytest.approx(0.5, abs=1e-9)
    q[1::2] *= (R + 0.05) / (R + 1.0)  # 5 cm off: within tolerance again
    assert coverage(q, a, b, 0.1) == pytest.approx(1.0, abs=1e-3)


def test_all_off_cover_nothing_and_bunched_cover_one_share() -> None:
    a, b = _circle()
    assert coverage(np.zeros((10, 2)), a, b, 0.1) == 0.0
    assert coverage(_on_circle(np.zeros(40), R + 2.0), a, b, 0.1) == 0.0  # 2 m off, as in a cloud
    for n in (5, 20, 60):
        q = _on_circle(np.full(n, 0.3))
        assert coverage(q, a, b, 0.1) == pytest.approx(1.0 / n, abs=1e-9)


def test_a_robot_covers_its_own_curve_not_the_far_side_of_a_thin_stroke() -> None:
    # a 0.2 m wide, 20 m long bar: one robot on its top edge covers its share of arc only
    x = np.linspace(0.0, 20.0, 2001)
    top = np.column_stack([x, np.full_like(x, 0.2)])
    bar = np.vstack([np.column_stack([x, np.zeros_like(x)]), top[::-1], [[0.0, 0.0]]])
    a, b = bar[:-1], bar[1:]
    length = 2 * 20.0 + 2 * 0.2
    assert coverage(np.array([[10.0, 0.2]]), a, b, 0.1) == pytest.approx(1.0)  # one robot: all
    q = np.array([[10.0, 0.2], [40.0, 40.0], [41.0, 40.0], [42.0, 40.0]])  # 1 on, 3 far off
    assert coverage(q, a, b, 0.1) == pytest.approx(length / 4 / length, abs=1e-9)


def test_random_robots_against_an_independent_count_on_two_circles() -> None:
    """Two disjoint circles; the count: 2e5 points of the true circles, each covered when a robot
    within tolerance of that circle projects (radially) within half a share of arc of it."""
    rng = np.random.default_rng(7)
    centers, radii = np.array([[0.0, 0.0], [30.0, 0.0]]), np.array([10.0, 5.0])
    a1, b1 = _circle(centers[0], radii[0])
    a2, b2 = _circle(centers[1], radii[1])
    a, b = np.vstack([a1, a2]), np.vstack([b1, b2])
    length = float(2 * np.pi * radii.sum())
    for n in (6, 25, 80):
        k = rng.integers(0, 2, n)
        th = rng.uniform(0, 2 * np.pi, n)
        off = rng.choice([0.0, 0.03, -0.07, 0.5, 2.0], n)
        q = centers[k] + (radii[k] + off)[:, None] * np.column_stack([np.cos(th), np.sin(th)])
        half = 0.5 * length / n
        on = np.abs(off) <= 0.1
        covered = 0.0
        for c in (0, 1):
            s = rng.uniform(0, 2 * np.pi, 100_000)
            mine = th[on & (k == c)]
            gap = np.abs((s[:, None] - mine[None, :] + np.pi) % (2 * np.pi) - np.pi)
            hit = np.any(gap * radii[c] <= half, axis=1) if len(mine) else np.zeros(len(s), bool)
            covered += np.mean(hit) * 2 * np.pi * radii[c]
        assert coverage(q, a, b, 0.1) == pytest.approx(covered / length, abs=5e-3)


def test_a_circle_target_is_measured_on_its_own_sampling() -> None:
    from swarm_pymunk.run.outcome import coverage_of

    q = _on_circle(np.linspace(0, 2 * np.pi, 12, endpoint=False), 5.0)
    assert coverage_of(Circle((0.0, 0.0), 5.0), q, 0.1) == pytest.approx(1.0, abs=1e-3)
    assert coverage_of(Circle((0.0, 0.0), 5.0), q[:1], 0.1) == pytest.approx(1.0)  # share L
    assert coverage_of(Circle((0.0, 0.0), 5.0), 1.2 * q, 0.1) == 0.0
