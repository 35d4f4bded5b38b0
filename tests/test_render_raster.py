"""Rasteriser primitives: anti-aliased coverage adds up to the geometry's area."""

from __future__ import annotations

import numpy as np

from swarm_pymunk.render.glyphs import atlas
from swarm_pymunk.render.raster import Canvas
from swarm_pymunk.render.view import exact_view, pad_box


def _ink(canvas: Canvas) -> float:
    """Coverage summed over the frame, px², for black drawn on white."""
    return float((255.0 - canvas.rgb[..., 0].astype(float)).sum() / 255.0)


def _white(w: int = 64, h: int = 64) -> Canvas:
    c = Canvas(w, h)
    c.reset(np.full((h, w, 3), 255, dtype=np.uint8))
    return c


def test_disc_coverage_is_its_area():
    for centre, r in (((20.3, 30.7), 5.0), ((40.0, 25.5), 9.4), ((10.5, 10.5), 1.2)):
        c = _white()
        c.draw(c.discs(np.array([centre]), np.array([r]), np.zeros((1, 3))))
        assert abs(_ink(c) - np.pi * r * r) < 0.01 * np.pi * r * r + 0.5


def test_touching_discs_do_not_darken_their_seam():
    c = _white()
    c.draw(c.discs(np.array([[20.0, 32.0], [30.0, 32.0]]), np.array([5.0, 5.0]), np.zeros((2, 3))))
    assert abs(_ink(c) - 2 * np.pi * 25) < 0.02 * 2 * np.pi * 25
    assert c.rgb.min() == 0 and c.rgb.max() == 255


def test_outline_is_inside_the_disc():
    c = _white()
    fill = np.array([[255.0, 0.0, 0.0]])
    c.draw(
        c.discs(
            np.array([[32.0, 32.0]]),
            np.array([10.0]),
            fill,
            outline=np.zeros((1, 3)),
            outline_width=1.5,
        )
    )
    assert tuple(c.rgb[32, 32]) == (255, 0, 0)
    assert c.rgb[32, 41].max() < 80  # 9.5 px from the centre: on the dark rim
    assert tuple(c.rgb[32, 44]) == (255, 255, 255)


def test_polyline_ink_is_length_times_width_without_seams():
    c = _white(200, 40)
    xs = np.linspace(10.0, 190.0, 37)  # a straight polyline of 36 segments, 180 px
    pts = np.column_stack([xs, np.full_like(xs, 20.3)])
    c.draw(c.strokes(pts[:-1], pts[1:], 1.0, np.zeros(3)))
    assert abs(_ink(c) - 180.0) < 0.03 * 180.0
    column = (255.0 - c.rgb[:, 100, 0].astype(float)) / 255.0
    assert abs(column.sum() - 1.0) < 0.05  # uniform along the line: no dark joints
    wide = _white(200, 40)
    wide.draw(wide.strokes(pts[:-1], pts[1:], 2.5, np.zeros(3)))
    assert abs(_ink(wide) - 2.5 * 180.0) < 0.06 * 2.5 * 180.0


def test_diagonal_stroke_ink_scales_with_length():
    c = _white(100, 100)
    c.draw(c.strokes(np.array([[10.0, 10.0]]), np.array([[90.0, 90.0]]), 1.0, np.zeros(3)))
    assert abs(_ink(c) - 80.0 * np.sqrt(2.0)) < 0.05 * 80.0 * np.sqrt(2.0)


def test_ring_ink_is_circumference_times_width():
    c = _white(100, 100)
    c.draw(c.rings(np.array([[50.2, 49.6]]), 30.0, 1.0, (0, 0, 0)))
    assert abs(_ink(c) - 2 * np.pi * 30.0) < 0.03 * 2 * np.pi * 30.0


def test_a_layer_can_be_kept_and_drawn_again():
    c = _white()
    layer = c.discs(np.array([[20.3, 30.7]]), np.array([5.0]), np.zeros((1, 3)), alpha=0.5)
    c.draw(layer)
    once = _ink(c)
    c.reset(np.full((64, 64, 3), 255, dtype=np.uint8))
    c.draw(layer)
    assert _ink(c) == once
    c.draw(layer)  # half-transparent twice over: 1 - (1 - 0.5)^2 = 0.75 of the area
    assert abs(_ink(c) - 1.5 * once) < 0.05 * once  # 8-bit rounding at the soft edge


def test_primitives_clip_at_the_frame_edge():
    c = _white(32, 32)
    c.draw(c.discs(np.array([[-3.0, 16.0], [40.0, 40.0]]), np.array([6.0, 6.0]), np.zeros((2, 3))))
    c.draw(c.strokes(np.array([[-50.0, 5.0]]), np.array([[80.0, 5.0]]), 1.0, np.zeros(3)))
    assert 0 < _ink(c) < 32 * 32


def test_views_keep_aspect_and_map_y_up():
    v = exact_view((0.0, 0.0, 10.0, 10.0), 200, 100)  # widened to 20 × 10 m
    assert v.box == (-5.0, 0.0, 15.0, 10.0)
    assert v.to_pixel(np.array([[-5.0, 10.0], [15.0, 0.0]])).tolist() == [
        [0.0, 0.0],
        [200.0, 100.0],
    ]
    f = exact_view(pad_box((0.0, 0.0, 10.0, 10.0), margin=0.1), 100, 100)
    assert f.box == (-1.0, -1.0, 11.0, 11.0)


def test_glyph_atlas_renders_text_ink():
    glyphs = atlas(12)
    mask = glyphs.render("φ_S = 1.0")
    assert mask.shape == (glyphs.cell_h, 9 * glyphs.cell_w)
    assert mask.max() > 0.9 and glyphs.render(" ").max() == 0.0
