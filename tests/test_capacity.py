"""Capacity (the Appendix's tangent circles) and the assumptions of §4.1."""

import math

import numpy as np
import pytest
from pydantic import TypeAdapter

from swarm_pymunk.schema.shapes import ShapeSpec
from swarm_pymunk.shapes import Circle, Ellipse, Star, build_shape
from swarm_pymunk.shapes.capacity import assess, tangent_circle_count

SPEC = TypeAdapter(ShapeSpec)


@pytest.mark.parametrize(
    ("radius", "d"), [(10.0, 1.0), (10.0, 0.77), (5.0, 2.0), (14.0, 2.0), (3.0, 2.9), (3.0, 0.1)]
)
def test_circle_matches_the_closed_form(radius, d):
    expected = math.floor(math.pi / math.asin(d / radius))
    report = assess(Circle((1.0, -2.0), radius), delta=d, n_robots=expected)
    assert report.n_max == expected
    assert report.components == 1
    assert report.length == pytest.approx(2 * math.pi * radius, rel=1e-3)
    assert report.rho_min == pytest.approx(radius, rel=1e-3)
    assert not report.fits  # N = N_max breaks N < N_max
    assert report.warnings()[0].startswith(f"N = {expected} robots do not fit")


def test_tangent_circles_are_2d_apart_on_a_polyline():
    t = np.linspace(0, 2 * np.pi, 4000, endpoint=False)
    circle = np.column_stack([7 * np.cos(t), 7 * np.sin(t)])
    assert tangent_circle_count(circle, 1.5) == math.floor(math.pi / math.asin(1.5 / 7))
    assert tangent_circle_count(circle, 7.5) == 1  # no second circle fits


def star_arc_length_and_rho(r0=14.0, a=0.2, k=5):
    t = np.linspace(0, 2 * np.pi, 200_001)
    r = r0 * (1 + a * np.cos(k * t))
    dr = -r0 * a * k * np.sin(k * t)
    ddr = -r0 * a * k * k * np.cos(k * t)
    length = np.trapezoid(np.hypot(r, dr), t)
    rho = (r**2 + dr**2) ** 1.5 / np.abs(r**2 + 2 * dr**2 - r * ddr)
    return length, rho.min()


def test_star_gives_sensible_values():
    length, rho = star_arc_length_and_rho()  # R0 = 14, A = 0.2, k = 5: L = 107 m, ρ_min = 2.13 m
    report = assess(Star((0.0, 0.0), 14.0, 0.2, 5), delta=2.0, epsilon=10.0, n_robots=20)
    assert report.length == pytest.approx(length, rel=1e-3)
    assert report.rho_min == pytest.approx(rho, rel=0.02)
    # chords are shorter than arcs: N_max <= L / 2δ, and the star bends gently enough that
    # it loses at most two circles to that
    assert math.floor(length / 4.0) - 2 <= report.n_max <= math.floor(length / 4.0)
    assert report.n_min == pytest.approx(length / 20.0, abs=1.5)
    assert report.fits and report.smooth_enough and report.no_narrow_passages
    assert report.warnings() == []
    lines = "\n".join(report.lines())
    assert f"N_max = {report.n_max}" in lines and "narrow passages: none" in lines
    crowded = assess(Star((0.0, 0.0), 14.0, 0.2, 5), delta=2.0, n_robots=40)
    assert "do not fit" in crowded.warnings()[0]


def test_narrow_passages_and_tight_curvature_are_found():
    thin = assess(Ellipse((0.0, 0.0), 6.0, 0.3), delta=1.0)  # sides 0.6 m apart, ρ = b²/a
    assert thin.narrow_count > 0
    assert thin.narrow[0].distance < 1.0
    assert thin.rho_min == pytest.approx(0.3**2 / 6.0, rel=0.05)
    text = "\n".join(thin.warnings())
    assert "assumption 2" in text and "assumption 3" in text
    two = build_shape(
        SPEC.validate_python(
            {
                "kind": "union",
                "shapes": [
                    {"kind": "circle", "center": [-3.25, 0], "radius": 3},
                    {"kind": "circle", "center": [3.25, 0], "radius": 3},
                ],
            }
        )
    )
    close = assess(two, delta=1.0)
    assert close.components == 2 and close.narrow_count > 0
    assert close.narrow[0].distance == pytest.approx(0.5, abs=0.02)
    assert assess(two, delta=0.4).narrow_count == 0


def test_without_repulsion_only_length_and_curvature():
    report = assess(Circle((0.0, 0.0), 5.0), delta=None, n_robots=100)
    assert report.n_max is None and report.fits
    assert "not assessed" in "\n".join(report.lines())
    assert report.warnings() == []


def test_letter_capacity_matches_its_length():
    p = build_shape(SPEC.validate_python({"kind": "text", "text": "P", "height": 16.0}))
    report = assess(p, delta=1.0, n_robots=30)  # scenarios/paper/fig3-letter-P.yaml
    assert report.components == 2
    assert 0.8 * report.length / 2.0 <= report.n_max <= report.length / 2.0
    assert report.fits and not report.smooth_enough  # glyph corners bend tighter than δ


def _superellipse_polyline(a, b, p, angle, n=400_000):
    """An independent dense sampling of |x/a|^p + |y/b|^p = 1, evenly in the polar angle."""
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    c, s = np.cos(t), np.sin(t)
    r = 1.0 / (np.abs(c / a) ** p + np.abs(s / b) ** p) ** (1.0 / p)
    local = np.column_stack([r * c, r * s])
    rot = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    return local @ rot.T


@pytest.mark.parametrize(
    ("a", "b", "p", "angle"),
    [(7, 7, 2.5, 0.0), (7, 7, 4.0, 0.3), (9, 4, 3.0, 1.0), (6, 6, 8.0, 0.0), (5, 8, 20.0, 2.0)],
)
def test_superellipse_boundary_closes_for_every_exponent(a, b, p, angle):
    """Fig. 1's class: exponents above 2 sample unevenly; the curve must still close."""
    from swarm_pymunk.shapes import Superellipse

    shape = Superellipse((0.5, -1.0), a, b, p, angle)
    report = assess(shape, delta=1.0, n_robots=10)
    assert report.components == 1 and report.open_curves == 0
    ref = _superellipse_polyline(a, b, p, angle)
    length = float(np.sum(np.linalg.norm(np.diff(np.vstack([ref, ref[:1]]), axis=0), axis=1)))
    assert report.length == pytest.approx(length, rel=2e-3)
    assert abs(report.n_max - tangent_circle_count(ref, 1.0)) <= 1
    assert report.lines()[0].startswith("boundary: 1 closed curve(s)")


def test_huge_shapes_are_assessed_in_bounded_time():
    """A boundary 4e9 m long with δ = 2 m: N_max is L / 2δ, not a walk of 1e9 circles."""
    report = assess(Circle((0.0, 0.0), 6.4e8), delta=2.0, n_robots=4)
    assert report.approximate
    assert report.n_max == pytest.approx(2 * math.pi * 6.4e8 / 4.0, rel=1e-3)
    assert "≈ L / 2δ" in "\n".join(report.lines())
