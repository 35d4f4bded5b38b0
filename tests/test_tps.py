"""Thin-plate-spline fields against scipy, finite differences, and the cached grid."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from pydantic import TypeAdapter
from scipy.interpolate import RBFInterpolator

from swarm_pymunk.schema.shapes import ShapeSpec
from swarm_pymunk.shapes.general import AUTO_GRID_MIN_POINTS, build_general
from swarm_pymunk.shapes.tps import GridField, SingularSystemError, fit_tps

SPEC = TypeAdapter(ShapeSpec)


@st.composite
def point_sets(draw):
    """m points on a jittered 8 × 8 lattice (distinct cells: well separated), random values."""
    m = draw(st.integers(4, 40))
    cells = draw(st.lists(st.integers(0, 63), min_size=m, max_size=m, unique=True))
    seed = draw(st.integers(0, 2**32 - 1))
    scale = draw(st.floats(0.05, 200.0))
    offset = np.array([draw(st.floats(-500, 500)), draw(st.floats(-500, 500))])
    rng = np.random.default_rng(seed)
    ij = np.column_stack([np.array(cells) % 8, np.array(cells) // 8]).astype(float)
    pts = (ij + rng.uniform(0.2, 0.8, ij.shape)) * scale / 8 + offset
    values = rng.uniform(-1.0, 1.0, m)
    query = rng.uniform(-0.2, 1.2, (50, 2)) * scale + offset
    return pts, values, query, scale


@settings(max_examples=40, deadline=None)
@given(point_sets())
def test_values_match_scipy_rbf_interpolator(data):
    pts, values, query, _ = data
    if np.linalg.matrix_rank(np.column_stack([np.ones(len(pts)), pts - pts.mean(0)])) < 3:
        return  # collinear: tested separately (both raise)
    field = fit_tps(pts, values)
    oracle = RBFInterpolator(pts, values, kernel="thin_plate_spline", degree=1)
    np.testing.assert_allclose(field.value(query), oracle(query), rtol=0, atol=1e-8)
    np.testing.assert_allclose(field.value(pts), values, rtol=0, atol=1e-8)


@settings(max_examples=40, deadline=None)
@given(point_sets())
def test_gradient_matches_finite_differences(data):
    pts, values, query, scale = data
    if np.linalg.matrix_rank(np.column_stack([np.ones(len(pts)), pts - pts.mean(0)])) < 3:
        return
    field = fit_tps(pts, values)
    # keep away from the centres, where h'' has its log singularity
    near = np.min(np.linalg.norm(query[:, None] - pts[None], axis=2), axis=1)
    q = query[near > 0.02 * scale]
    h = 1e-5 * scale
    s, g = field.evaluate(q)
    fd = np.column_stack(
        [
            (field.value(q + [h, 0]) - field.value(q - [h, 0])) / (2 * h),
            (field.value(q + [0, h]) - field.value(q - [0, h])) / (2 * h),
        ]
    )
    np.testing.assert_allclose(s, field.value(q), rtol=0, atol=1e-12)
    np.testing.assert_allclose(g, fd, rtol=1e-5, atol=1e-5 * np.max(np.abs(fd)) + 1e-9)


def test_gradient_at_a_centre():
    rng = np.random.default_rng(3)
    pts = rng.uniform(0, 10, (12, 2))
    field = fit_tps(pts, rng.normal(size=12))
    s, g = field.evaluate(pts[:1])  # exactly on a centre: ∇h → 0 there, the rest is smooth
    h = 1e-6
    fd = [
        (field.value(pts[:1] + [h, 0]) - field.value(pts[:1] - [h, 0]))[0] / (2 * h),
        (field.value(pts[:1] + [0, h]) - field.value(pts[:1] - [0, h]))[0] / (2 * h),
    ]
    assert np.all(np.isfinite(g))
    np.testing.assert_allclose(g[0], fd, rtol=1e-4, atol=1e-6)


def test_singular_systems_are_refused():
    square = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]])
    with pytest.raises(SingularSystemError, match="coincide"):
        fit_tps(np.vstack([square, square[:1]]), [0, 0, 0, 0, -1])
    with pytest.raises(SingularSystemError, match="straight line"):
        fit_tps([[0, 0], [1, 1], [2, 2], [3, 3]], [0, 1, 0, 1])
    with pytest.raises(SingularSystemError, match="at least 3"):
        fit_tps([[0, 0], [1, 0]], [0, 1])
    with pytest.raises(np.linalg.LinAlgError):  # the oracle agrees
        RBFInterpolator([[0, 0], [1, 1], [2, 2], [3, 3]], [0, 1, 0, 1])


LETTER_P = {"kind": "text", "text": "P", "height": 16.0, "center": [0.0, 0.0]}  # fig3
LUIZ = {"kind": "text", "text": "LUIZ", "height": 14.0, "center": [0.0, 0.0]}  # fig6


@pytest.mark.parametrize("block", [LETTER_P, LUIZ], ids=["P", "LUIZ"])
def test_grid_error_near_the_boundary_is_below_1e3_of_size(block):
    shape = build_general(SPEC.validate_python(block))
    assert shape.eval_mode == "grid"  # auto, m >= AUTO_GRID_MIN_POINTS
    assert shape.field.m >= AUTO_GRID_MIN_POINTS
    rng = np.random.default_rng(0)
    b = shape.boundary_points
    q = b[rng.integers(0, len(b), 20000)] + rng.uniform(-3, 3, (20000, 2)) * shape.spacing
    s_grid, g_grid = shape.evaluate(q)
    s_exact, g_exact = shape.evaluate_exact(q)
    assert np.max(np.abs(s_grid - s_exact)) < 1e-3 * shape.size
    # the gradient drives the robots: small except right at the constraint points, where
    # the TPS has its log-singular curvature (measured: p99 0.005 on P, 0.04 on LUIZ)
    dg = np.linalg.norm(g_grid - g_exact, axis=1)
    assert np.mean(dg) < 0.01 and np.percentile(dg, 99) < 0.05


def test_grid_falls_back_to_exact_outside_its_box():
    rng = np.random.default_rng(1)
    pts = rng.uniform(0, 10, (30, 2))
    field = fit_tps(pts, rng.normal(size=30))
    grid = GridField(field, (0.0, 0.0, 10.0, 10.0), 0.25)
    q = np.array([[-5.0, 3.0], [5.0, 5.0], [12.0, 30.0]])
    s, g = grid.evaluate(q)
    se, ge = field.evaluate(q)
    np.testing.assert_allclose(s[[0, 2]], se[[0, 2]], rtol=1e-12)
    np.testing.assert_allclose(g[[0, 2]], ge[[0, 2]], rtol=1e-12)
    assert abs(s[1] - se[1]) < 1e-3


def test_eval_modes():
    t = np.linspace(0, 2 * np.pi, 24, endpoint=False)
    circle = {"kind": "tps", "boundary": [np.column_stack([4 * np.cos(t), 4 * np.sin(t)]).tolist()]}
    auto = build_general(SPEC.validate_python(circle))
    assert auto.field.m >= AUTO_GRID_MIN_POINTS and auto.eval_mode == "grid"
    exact = build_general(SPEC.validate_python({**circle, "eval": "exact"}))
    assert exact.eval_mode == "exact" and exact.grid is None
    q = np.array([[0.0, 0.0], [3.0, 2.0]])
    np.testing.assert_array_equal(exact.value(q), exact.evaluate_exact(q)[0])
    tri = {"kind": "tps", "boundary": [[[0, 0], [4, 0], [0, 4]]], "frame": 0.0}
    small = build_general(SPEC.validate_python(tri))
    assert small.field.m < AUTO_GRID_MIN_POINTS and small.eval_mode == "exact"
