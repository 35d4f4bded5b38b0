"""General shapes (paper §6): text, image, polygon, tps, union; errors and warnings."""

import os
import warnings
from pathlib import Path

import imageio.v3 as iio
import numpy as np
import pytest
from pydantic import TypeAdapter

from swarm_pymunk import ScenarioError, ScenarioWarning, load_scenario
from swarm_pymunk.schema.shapes import ShapeSpec
from swarm_pymunk.shapes.base import boundary_distance
from swarm_pymunk.shapes.build import ShapeCache, build_shape, scenario_shapes
from swarm_pymunk.shapes.general import zero_set_problems
from swarm_pymunk.shapes.outline import distance_to_outline, fit_box, resample_closed
from swarm_pymunk.shapes.text import text_contours

SPEC = TypeAdapter(ShapeSpec)
ROOT = Path(__file__).resolve().parents[1]
# the same blocks as scenarios/paper/fig3-letter-P.yaml and fig6-LUIZ.yaml (built once)
LETTER_P = {"kind": "text", "text": "P", "height": 16.0, "center": [0.0, 0.0]}
LUIZ = {"kind": "text", "text": "LUIZ", "height": 14.0, "center": [0.0, 0.0]}


def build(block: dict):
    return build_shape(SPEC.validate_python(block))


def scenario_with(shape: dict) -> dict:
    return {
        "robots": {"count": 2, "start": {"kind": "positions", "xy": [[0, 0], [1, 1]]}},
        "shape": shape,
    }


def circle_points(center, radius, n):
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    return (np.asarray(center) + radius * np.column_stack([np.cos(t), np.sin(t)])).tolist()


@pytest.mark.parametrize("block", [LETTER_P, LUIZ], ids=["P", "LUIZ"])
def test_text_zero_set_follows_the_glyph_outlines(block):
    shape = build(block)
    h = block["height"]
    outline = fit_box(text_contours(block["text"]), h, block["center"])
    # the glyph outline lies on the zero set ...
    samples = np.concatenate([resample_closed(c, 0.005 * h) for c in outline])
    assert np.max(boundary_distance(shape, samples)) < 0.02 * h
    # ... and the zero set lies on the glyph outline (no extra pieces)
    zero = np.concatenate(shape.boundary(400))
    assert np.max(distance_to_outline(zero, outline)) < 0.02 * h
    x0, y0, x1, y1 = shape.bounds  # of the boundary samples: within a sample of the glyph box
    assert y1 - y0 == pytest.approx(h, abs=1e-3 * h)
    assert (x0 + x1) / 2 == pytest.approx(0.0, abs=1e-3 * h)
    assert (y0 + y1) / 2 == pytest.approx(0.0, abs=1e-3 * h)


def test_letter_p_has_a_hole_with_its_own_boundary():
    shape = build(LETTER_P)
    assert len(shape.boundary(400)) == 2  # the outer curve and the hole of the bowl
    stem, hole, outside = [-4.0, -4.0], [0.0, 3.5], [4.0, -5.0]
    s = shape.value(np.array([stem, hole, outside]))
    assert s[0] < 0 and s[1] > 0 and s[2] > 0
    # |∇s| ≈ 1 on ∂S: gains mean what they mean on a circle
    g = np.linalg.norm(shape.gradient(shape.boundary_points), axis=1)
    assert 0.9 < np.median(g) < 1.15


def test_fonts_generic_and_unknown():
    serif = build(
        {"kind": "text", "text": "O", "height": 4.0, "font": "DejaVu Serif", "frame": 0.0}
    )
    assert len(serif.boundary(200)) == 2
    scenario = load_scenario(
        scenario_with({"kind": "text", "text": "A", "height": 5, "font": "Nope Sans"})
    )
    with pytest.raises(ScenarioError, match=r"^shape\.font: font 'Nope Sans' not found") as err:
        scenario_shapes(scenario)
    assert err.value.path == "shape.font"
    missing = load_scenario(
        scenario_with({"kind": "text", "text": "A", "height": 5, "font": "/no/f.ttf"})
    )
    with pytest.raises(ScenarioError, match=r"^shape\.font: font file"):
        scenario_shapes(missing)


def test_empty_text_names_the_key():
    with pytest.raises(ScenarioError, match=r"^shape\.text: ") as err:
        load_scenario(scenario_with({"kind": "text", "text": "", "height": 5}))
    assert err.value.path == "shape.text"
    blank = load_scenario(scenario_with({"kind": "text", "text": "   ", "height": 5}))
    with pytest.raises(ScenarioError, match=r"^shape\.text: expected visible characters"):
        scenario_shapes(blank)


def disc_mask(path: Path, n: int = 100, center=(52.3, 47.6), radius: float = 35.0) -> Path:
    yy, xx = np.mgrid[0:n, 0:n] + 0.5
    cover = np.clip(radius - np.hypot(xx - center[0], yy - center[1]) + 0.5, 0, 1)
    iio.imwrite(path, np.round(255 * (1 - cover)).astype(np.uint8))
    return path


def test_image_of_a_disc_gives_a_circle_of_the_right_radius(tmp_path):
    mask = disc_mask(tmp_path / "disc.png")
    shape = build({"kind": "image", "path": str(mask), "height": 8.0, "center": [1.0, -2.0]})
    t = np.linspace(0, 2 * np.pi, 500)
    circle = np.column_stack([1 + 4 * np.cos(t), -2 + 4 * np.sin(t)])
    assert np.max(boundary_distance(shape, circle)) < 0.02 * 8.0
    assert shape.value(np.array([[1.0, -2.0]]))[0] < 0  # dark = inside
    assert shape.value(np.array([[1.0, 3.0]]))[0] > 0


def test_image_relative_path_resolves_against_the_scenario_file(tmp_path):
    disc_mask(tmp_path / "m.png")
    (tmp_path / "sc.yaml").write_text(
        "robots: {count: 1, start: {kind: positions, xy: [[0, 0]]}}\n"
        "shape: {kind: image, path: m.png, height: 6.0}\n"
    )
    scenario = load_scenario(tmp_path / "sc.yaml")
    assert Path(scenario.shape.path) == (tmp_path / "m.png").resolve()
    (shape,) = scenario_shapes(scenario)
    x0, y0, x1, y1 = shape.bounds
    assert y1 - y0 == pytest.approx(6.0, rel=1e-3)


def test_bad_images_name_the_key(tmp_path):
    (tmp_path / "junk.png").write_bytes(b"this is not a PNG")
    iio.imwrite(tmp_path / "white.png", np.full((20, 20), 255, dtype=np.uint8))
    os.mkfifo(tmp_path / "fifo.png")
    (tmp_path / "dir.png").mkdir()
    cases = {
        "missing.png": "image .*missing.png: file not found",
        "fifo.png": r"image .*fifo.png: not a regular file \(a device, FIFO or socket\)",
        "dir.png": r"image .*dir.png: not a regular file \(a directory\)",
        "junk.png": "cannot read image",
        "white.png": "no pixel is darker than threshold",
    }
    for name, message in cases.items():
        scenario = load_scenario(
            scenario_with({"kind": "image", "path": str(tmp_path / name), "height": 5})
        )
        with pytest.raises(ScenarioError, match=rf"^shape\.path: {message}"):
            scenario_shapes(scenario)


def test_singular_point_sets_name_the_key():
    tri = [[0, 0], [4, 0], [0, 4]]
    dup = load_scenario(
        scenario_with({"kind": "tps", "boundary": [tri], "constraints": [[4, 0, -1]]})
    )
    with pytest.raises(
        ScenarioError, match=r"^shape\.constraints\.0: coincides with boundary\.0\.1"
    ):
        scenario_shapes(dup)
    line = load_scenario(
        scenario_with(
            {
                "kind": "tps",
                "boundary": [[[0, 0], [1, 0], [2, 0]]],
                "offset": 0.0,
                "constraints": [[3, 0, -1]],
                "frame": 0.0,
            }
        )
    )
    with pytest.raises(ScenarioError, match=r"^shape\.boundary: all constraint points lie on one"):
        scenario_shapes(line)
    flat = load_scenario(scenario_with({"kind": "tps", "boundary": [tri], "offset": 0.0}))
    with pytest.raises(ScenarioError, match=r"^shape\.offset: offset 0 and no inside/outside"):
        scenario_shapes(flat)
    short = load_scenario(scenario_with({"kind": "tps", "boundary": [tri, [[9, 9], [9, 10]]]}))
    with pytest.raises(ScenarioError, match=r"^shape\.boundary\.1: expected a closed curve"):
        scenario_shapes(short)


def test_inside_and_outside_points_must_be_on_their_side():
    square = [[0, 0], [4, 0], [4, 4], [0, 4]]
    ok = build({"kind": "tps", "boundary": [square], "inside": [[2, 2]], "outside": [[6, 2]]})
    assert ok.value(np.array([[2.0, 2.0]]))[0] == pytest.approx(-2.0, abs=1e-9)  # −distance
    assert ok.value(np.array([[6.0, 2.0]]))[0] == pytest.approx(2.0, abs=1e-9)
    bad = load_scenario(
        scenario_with({"kind": "tps", "boundary": [square], "inside": [[2, 2], [5, 5]]})
    )
    with pytest.raises(ScenarioError, match=r"^shape\.inside\.1: point \(5, 5\) is outside"):
        scenario_shapes(bad)


def test_polygon_smoothed_through_a_tps():
    square = [[-3, -3], [3, -3], [3, 3], [-3, 3]]
    shape = build({"kind": "polygon", "points": square})
    edges = np.concatenate(
        [np.linspace(a, b, 50) for a, b in zip(square, square[1:] + square[:1], strict=True)]
    )
    assert np.max(boundary_distance(shape, edges)) < 0.02 * 6
    assert shape.value(np.array([[0.0, 0.0]]))[0] < -1.0  # inside (a TPS, not a distance, there)
    g = np.linalg.norm(shape.gradient(shape.boundary_points), axis=1)
    assert 0.9 < np.median(g) < 1.15
    bowtie = scenario_with({"kind": "polygon", "points": [[0, 0], [2, 2], [2, 0], [0, 2]]})
    with pytest.raises(ScenarioError, match=r"^shape\.points.*edge 0 .* meets edge 2"):
        load_scenario(bowtie)  # refused as the scenario loads, before any fit


def test_union_is_the_min_of_disjoint_parts():
    union = build(
        {
            "kind": "union",
            "shapes": [
                {"kind": "circle", "center": [-6, 0], "radius": 3},
                {"kind": "polygon", "points": [[3, -2], [9, -2], [9, 2], [3, 2]]},
            ],
        }
    )
    q = np.array([[-6.0, 0.0], [6.0, 0.0], [0.0, 0.0], [-6.0, 3.0]])
    s_circle = np.hypot(q[:, 0] + 6, q[:, 1]) - 3
    s_box = union.parts[1].value(q)
    np.testing.assert_allclose(union.value(q), np.minimum(s_circle, s_box))
    assert len(union.boundary(300)) == 2
    overlap = load_scenario(
        scenario_with(
            {
                "kind": "union",
                "shapes": [
                    {"kind": "circle", "center": [0, 0], "radius": 3},
                    {"kind": "circle", "center": [4, 0], "radius": 3},
                ],
            }
        )
    )
    with pytest.raises(ScenarioError, match=r"^shape\.shapes\.0: overlaps shapes\.1"):
        scenario_shapes(overlap)


def trap_block():
    """A circle of radius 4 plus given values making a local minimum of s (≈ 1.2) near (9.9, 0)."""
    ring = [
        [9 + 1.5 * np.cos(a), 1.5 * np.sin(a), 2.2]
        for a in np.linspace(0, 2 * np.pi, 8, endpoint=False)
    ]
    return {
        "kind": "tps",
        "boundary": [circle_points((0, 0), 4, 24)],
        "constraints": ring + [[9, 0, 2.0]],
    }


def test_local_minimum_off_the_boundary_is_warned():
    with pytest.warns(
        ScenarioWarning,
        match=r"^shape: f = s² has 1 local minimum\(s\) off the boundary, e\.g\. \(9\.\d",
    ):
        shape = build(trap_block())
    from scipy.optimize import minimize

    def f(q):
        s, g = shape.evaluate(np.atleast_2d(q))
        return s[0] ** 2, 2 * s[0] * g[0]

    found = minimize(f, [9.0, 0.5], jac=True, method="BFGS")
    assert np.linalg.norm(found.x - [9.9, 0.0]) < 0.3  # descent on f stops here ...
    assert shape.value(found.x[None])[0] > 1.0  # ... off the boundary (s ≈ 1.2)


def test_spurious_zero_set_component_is_warned():
    block = {
        "kind": "tps",
        "boundary": [circle_points((0, 0), 4, 24)],
        "constraints": [[12.0, 0, -0.5]],
    }
    with pytest.warns(ScenarioWarning, match=r"a component no constraint point made near \(12"):
        shape = build(block)
    assert shape.evaluate_exact(np.array([[12.0, 0.0]]))[0][0] == pytest.approx(-0.5, abs=1e-9)


def test_clean_shapes_build_without_warnings():
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        shapes = [
            build(LETTER_P),
            build(LUIZ),
            build({"kind": "polygon", "points": [[0, 0], [5, 0], [0, 5]]}),
        ]
    assert not [w for w in caught if issubclass(w.category, ScenarioWarning)]
    assert all(zero_set_problems(s) == [] for s in shapes)


def test_builds_are_cached_by_their_owner_and_rewarn():
    cache = ShapeCache()
    spec = SPEC.validate_python(LETTER_P)
    assert build_shape(spec, cache=cache) is build_shape(spec, cache=cache)
    assert build_shape(spec) is not build_shape(spec)  # no cache, no hidden global one
    trap = SPEC.validate_python(trap_block())
    with pytest.warns(ScenarioWarning, match="local minimum") as first:
        once = build_shape(trap, cache=cache)
    with pytest.warns(ScenarioWarning, match="local minimum") as second:
        again = build_shape(trap, cache=cache)
    assert again is once
    assert [str(w.message) for w in first] == [str(w.message) for w in second]


def test_every_scenario_shape_builds(root=ROOT):
    for name in ("paper/fig3-letter-P.yaml", "paper/fig6-LUIZ.yaml", "shapes/image-mask.yaml"):
        scenario = load_scenario(root / "scenarios" / name)
        (shape,) = scenario_shapes(scenario)
        assert shape.value(np.array([[100.0, 100.0]]))[0] > 0  # outside far away
    assert (root / "scenarios/shapes/heart-mask.png").stat().st_size < 20_000


def test_union_parts_warn_under_their_own_key():
    block = {
        "kind": "union",
        "shapes": [{"kind": "circle", "center": [-20, 0], "radius": 3}, trap_block()],
    }
    with pytest.warns(ScenarioWarning, match=r"^shape\.shapes\.1: f = s² has 1 local minimum"):
        union = build(block)
    assert union.value(np.array([[-20.0, 3.0]]))[0] == pytest.approx(0.0, abs=1e-9)


def test_orient_matches_the_all_pairs_nesting_count():
    """`orient` tests only contours whose box holds a probe; the all-pairs count agrees."""
    from swarm_pymunk.shapes.outline import orient, points_in_polygon, signed_area

    contours = text_contours("GRASP @%8ÖB àé Ø")  # holes, nested rings, separate accents
    fast = orient(contours)
    for i, c in enumerate(contours):
        depth = sum(bool(points_in_polygon(c[:1], o)[0]) for j, o in enumerate(contours) if j != i)
        assert (signed_area(fast[i]) > 0) == (depth % 2 == 0)  # outer: ccw, hole: cw
        assert np.array_equal(fast[i], c) or np.array_equal(fast[i], c[::-1])
    assert orient([]) == []


def test_a_long_text_fits_in_linear_time_and_a_longer_one_is_refused():
    """1,000 characters fit (the nesting test was quadratic: 276 s and 10 GB, now ~15 s)."""
    long = load_scenario(scenario_with({"kind": "text", "text": "HI " * 60, "height": 4.0}))
    (shape,) = scenario_shapes(long)
    assert shape.bounds[2] - shape.bounds[0] > 100  # a 180-character line, wide
    with pytest.raises(ScenarioError, match="at most 1000 characters"):
        load_scenario(scenario_with({"kind": "text", "text": "A" * 1001, "height": 4.0}))
