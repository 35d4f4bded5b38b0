import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swarm_pymunk.shapes import Circle, Ellipse, Star, Superellipse, boundary_distance, normalized

coords = st.floats(-30, 30, allow_nan=False)
points = st.lists(st.tuples(coords, coords), min_size=1, max_size=20).map(np.array)

SHAPES = {
    "circle": Circle((1.0, -2.0), 5.0),
    "ellipse": Ellipse((0.5, 0.5), 7.0, 3.0, 0.4),
    "superellipse": Superellipse((0.0, 0.0), 7.0, 7.0, 2.5),
    "superellipse-rot": Superellipse((1.0, 2.0), 6.0, 4.0, 3.0, 0.7),
    "star": Star((0.0, 0.0), 14.0, 0.2, 5, 0.3),
}


def test_hand_values():
    c = Circle((1.0, -2.0), 5.0)
    s, g = c.evaluate(np.array([[4.0, 2.0], [1.0, -2.0]]))
    assert s[0] == pytest.approx(0.0) and g[0] == pytest.approx([0.6, 0.8])
    assert s[1] == pytest.approx(-5.0) and np.all(g[1] == 0)
    se = Superellipse((0.0, 0.0), 7.0, 7.0, 2.5)  # paper Fig. 1
    s, g = se.evaluate(np.array([[7.0, 0.0], [0.0, 0.0], [3.5, 3.5]]))
    assert s == pytest.approx([0.0, -1.0, 2 * 0.5**2.5 - 1])
    assert g[0] == pytest.approx([2.5 / 7, 0.0])
    star = Star((0.0, 0.0), 14.0, 0.2, 5)
    s = star.value(np.array([[16.8, 0.0], [0.0, 10.0]]))
    # R(0) = 14 (1 + 0.2) = 16.8; R(π/2) = 14 (1 + 0.2 cos(5π/2)) = 14
    assert s == pytest.approx([0.0, -4.0])
    e = Ellipse((0.0, 0.0), 4.0, 1.0, math.pi / 2)
    assert e.value(np.array([[0.0, 4.0], [1.0, 0.0]])) == pytest.approx([0.0, 0.0], abs=1e-12)


@pytest.mark.parametrize("name", SHAPES)
@settings(max_examples=40, deadline=None)
@given(q=points)
def test_gradient_matches_finite_differences(name, q):
    shape = SHAPES[name]
    d = q - shape.center
    q = q[np.hypot(d[:, 0], d[:, 1]) > 0.5]  # polar fields are not differentiable at the centre
    if name.startswith("superellipse"):
        q = q[(np.abs(q - shape.center) > 1e-3).all(axis=1)]
    if len(q) == 0:
        return
    h = 1e-6
    g = shape.gradient(q)
    for axis in range(2):
        e = np.zeros(2)
        e[axis] = h
        fd = (shape.value(q + e) - shape.value(q - e)) / (2 * h)
        np.testing.assert_allclose(g[:, axis], fd, rtol=1e-5, atol=1e-5)


@pytest.mark.parametrize("name", SHAPES)
def test_boundary_samples_are_on_the_zero_set_and_f_is_s_squared(name):
    shape = SHAPES[name]
    pts = shape.boundary(300)[0]
    assert np.max(np.abs(shape.value(pts))) < 1e-9
    q = pts * 1.3 + 0.1
    f, gf = shape.f_and_grad(q)
    s, gs = shape.evaluate(q)
    np.testing.assert_allclose(f, s**2)
    np.testing.assert_allclose(gf, 2 * s[:, None] * gs)
    x0, y0, x1, y1 = shape.bounds
    assert (pts[:, 0] >= x0 - 1e-9).all() and (pts[:, 0] <= x1 + 1e-9).all()
    assert (pts[:, 1] >= y0 - 1e-9).all() and (pts[:, 1] <= y1 + 1e-9).all()


def test_sign_convention_inside_negative():
    for shape in SHAPES.values():
        assert shape.value(np.array([shape.center + 0.3]))[0] < 0
        far = np.array([shape.center + 100.0])
        assert shape.value(far)[0] > 0


def test_normalize_gives_unit_gradient_on_boundary_and_keeps_zero_set():
    se = Superellipse((0.0, 0.0), 7.0, 7.0, 2.5)
    pts = se.boundary(400)[0]
    raw = np.linalg.norm(se.gradient(pts), axis=1)
    assert raw.mean() == pytest.approx(0.36, abs=0.05)  # p/a ≈ 0.36, as DESIGN says
    n = normalized(se)
    norm = np.linalg.norm(n.gradient(pts), axis=1)
    assert norm.mean() == pytest.approx(1.0, rel=1e-6)
    assert np.max(np.abs(n.value(pts))) < 1e-9
    q = np.array([[9.0, 0.0]])
    assert boundary_distance(n, q)[0] == pytest.approx(boundary_distance(se, q)[0])


def test_contour_default_matches_analytic_boundary():
    star = SHAPES["star"]
    from swarm_pymunk.shapes.base import contour_zero_set

    lines = contour_zero_set(star, 400)
    assert len(lines) == 1
    assert np.max(np.abs(star.value(lines[0]))) < 0.05
