"""Inputs are read as a viewer shows them: text (tabs, newlines, dollar signs), mask images
(EXIF orientation, CMYK, palette, 16-bit), polygons that cross themselves, a duration between
physics steps and an odd video size (a warning where the run rounds).
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from conftest import cli, cli_batch, one_error_line

SMALL = {
    "name": "small",
    "duration": 0.3,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def scenario(d, **changes) -> str:
    (d / "s.yaml").write_text(yaml.safe_dump({**SMALL, **changes}))
    return str(d / "s.yaml")


def text(value: str) -> dict:
    return {"kind": "text", "text": value, "height": 8.0}


def square_mask(size: int = 64) -> np.ndarray:
    """(size, size) uint8 grey: a black square in the upper-left quarter, white elsewhere."""
    g = np.full((size, size), 255, dtype=np.uint8)
    g[4 : size // 2, 4 : size // 2] = 0
    return g


def save(image, path, **options) -> str:
    image.save(path, **options)
    return path.name


# ---------------------------------------------------------------- through the command

CASES = {
    "text-tab": (lambda d: ["check", scenario(d, shape=text("A\tB"))], 2, "shape.text"),
    "text-control": (lambda d: ["check", scenario(d, shape=text("A\x07B"))], 2, "U+0007"),
    "text-newline": (lambda d: ["check", scenario(d, shape=text("AB\nC"))], 0, ""),
    "text-dollars": (lambda d: ["check", scenario(d, shape=text("$5 or $10"))], 0, ""),
    "polygon-crossing": (
        lambda d: [
            "check",
            scenario(d, shape={"kind": "polygon", "points": [[0, 0], [8, 8], [8, 0], [0, 8]]}),
        ],
        2,
        "shape.points",
    ),
    "cmyk-jpeg": (
        lambda d: [
            "check",
            scenario(
                d,
                shape={"kind": "image", "height": 8.0, "path": save(_cmyk(), d / "m.jpg")},
            ),
        ],
        0,
        "",
    ),
}


def _cmyk():
    from PIL import Image

    return Image.fromarray(square_mask()).convert("CMYK")


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return cli_batch(tmp_path_factory, {k: v[0] for k, v in CASES.items()}, workers=3)


@pytest.mark.parametrize("name", sorted(CASES))
def test_inputs_through_check(runs, name):
    r, _ = runs[name]
    _, code, fragment = CASES[name]
    assert r.returncode == code, (r.stdout, r.stderr)
    if code:
        line = one_error_line(r)
        assert fragment in line, line
    else:
        assert "valid scenario" in r.stdout and "Traceback" not in r.stderr


def test_polygon_crossing_names_the_edges(runs):
    line = one_error_line(runs["polygon-crossing"][0])
    assert "edge 0 ([0, 0] to [8, 8]) meets edge 2 ([8, 0] to [0, 8])" in line, line


def test_a_polygon_folding_back_is_refused(tmp_path):
    shape = {"kind": "polygon", "points": [[0, 0], [8, 0], [4, 0], [4, 6]]}
    r = cli("check", scenario(tmp_path, shape=shape), cwd=tmp_path)
    assert r.returncode == 2 and "edge 0" in one_error_line(r) and "edge 1" in r.stderr


def test_a_duration_between_steps_and_an_odd_size_are_said(tmp_path):
    path = scenario(tmp_path, duration=0.015, render={"size": [333, 201]})
    r = cli("check", path, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "duration = 0.015 s is not a multiple of physics.dt = 0.01 s" in r.stderr
    assert "ends at 0.02 s" in r.stderr
    assert "render.size = 333x201" in r.stderr and "332x200" in r.stderr
    out = tmp_path / "res"
    r = cli("run", scenario(tmp_path), "--out", str(out), "--video", "none", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    r = cli("render", str(out), "--size", "333x201", "--quiet", cwd=tmp_path)
    assert "--size 333x201: an MP4 video needs even sides and is written 332x200" in r.stderr


# ---------------------------------------------------------------- what the reader sees


def _grey(path) -> np.ndarray:
    from swarm_pymunk.shapes.image import read_grey

    return read_grey(str(path))


def test_exif_orientation_is_applied(tmp_path):
    from PIL import Image

    upright = square_mask()
    stored = Image.fromarray(np.rot90(upright, 2).copy())  # stored upside down ...
    exif = Image.Exif()
    exif[0x0112] = 3  # ... and tagged "rotate 180° to view"
    stored.save(tmp_path / "m.jpg", exif=exif.tobytes(), quality=100)
    grey = _grey(tmp_path / "m.jpg")
    assert grey[10, 10] < 0.2 and grey[-10, -10] > 0.8  # the square upper left, as viewed


def test_cmyk_palette_and_16_bit_read_as_grey(tmp_path):
    from PIL import Image

    g = square_mask()
    Image.fromarray(g).convert("CMYK").save(tmp_path / "c.jpg", quality=100)
    Image.fromarray(g).convert("P").save(tmp_path / "p.png")
    Image.fromarray(g.astype(np.uint16) * 257).save(tmp_path / "i16.png")
    Image.fromarray(g.astype(np.int32) * 257, mode="I").save(tmp_path / "i32.tif")
    for name in ("c.jpg", "p.png", "i16.png", "i32.tif"):
        grey = _grey(tmp_path / name)
        assert grey.shape == g.shape, name
        assert grey[10, 10] < 0.2 and grey[-10, -10] > 0.8, (name, grey[10, 10], grey[-10, -10])


def test_text_lines_and_dollars():
    from swarm_pymunk.shapes.text import LINE_SPACING, text_contours

    two = text_contours("I\nI")
    assert len(two) == 2  # no box for the newline
    tops = sorted(c[:, 1].max() for c in two)
    assert tops[1] - tops[0] == pytest.approx(LINE_SPACING, abs=1e-9)
    assert len(text_contours("$5 or $10")) == 2 * len(text_contours("$")) + len(
        text_contours("5 or 10")
    )
