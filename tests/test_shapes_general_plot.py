"""The shape figure and `swarm-pymunk shape`."""

from pathlib import Path

import numpy as np
from matplotlib.image import imread

from swarm_pymunk.cli import main
from swarm_pymunk.render.shapeplot import plot_shape
from swarm_pymunk.shapes import Circle

ROOT = Path(__file__).resolve().parents[1]


def crosses_contour(png: Path) -> bool:
    """The middle row of the (first) panel meets the white ∂S and the dark f ≈ 0 band."""
    img = imread(png)[..., :3]
    h, w = img.shape[:2]
    row = img[h // 2, : int(w * 0.8)]
    return bool(np.all(row > 0.97, axis=1).any() and np.all(row < 0.25, axis=1).any())


def test_plot_shape_draws_the_field_and_the_white_zero_isocontour(tmp_path):
    out = plot_shape(Circle((0.0, 0.0), 5.0), tmp_path / "sub" / "c.png", title="circle")
    img = imread(out)
    assert img.shape[0] > 200 and img.shape[1] > 200
    assert crosses_contour(out)


def test_shape_command_writes_one_png_with_a_panel_per_target(tmp_path, capsys):
    scenario = tmp_path / "two.yaml"
    scenario.write_text(
        "name: two\n"
        "robots: {count: 1, start: {kind: positions, xy: [[0, 0]]}}\n"
        "shape: {kind: circle, radius: 3}\n"
        "schedule:\n"
        "  - {at: 5.0, shape: {kind: polygon, points: [[0, 0], [4, 0], [0, 4]]}}\n"
    )
    one = tmp_path / "one.png"
    assert main(["shape", str(ROOT / "scenarios/shapes/image-mask.yaml"), "--out", str(one)]) == 0
    into = tmp_path / "figures"  # --out DIR writes DIR/shape.png
    assert main(["shape", str(scenario), "--out", str(into)]) == 0
    two = into / "shape.png"
    printed = capsys.readouterr().out.split()
    assert printed == [str(one), str(two)]
    assert imread(two).shape[1] > 1.5 * imread(one).shape[1]  # two panels side by side
    assert crosses_contour(one)
    assert main(["shape", str(scenario), "--out", str(tmp_path / "x.jpg")]) == 2
    assert "expected a .png file or a directory" in capsys.readouterr().err
