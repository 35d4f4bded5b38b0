"""final.png and metrics.png show the effect: wide enough, headings at any size, colour by a
quantity with a bar, removed robots marked, ∂S over the trajectories, closed outlines."""

from __future__ import annotations

import numpy as np
from matplotlib.collections import LineCollection, PathCollection
from render_demo import demo_result, demo_scenario, still_result

from swarm_pymunk.render.figures import MIN_WIDTH_PX, final_figure
from swarm_pymunk.render.marks import HEADING_MIN_PT, REMOVED, removed_positions
from swarm_pymunk.render.metrics_figure import metrics_figure
from swarm_pymunk.render.static import boundary_lines
from swarm_pymunk.shapes.analytic import Superellipse

LINE = {"count": 3, "radius": 0.05, "start": {"kind": "positions", "xy": [[0, 0], [3, 0], [6, 0]]}}


def _robots(fig) -> PathCollection:
    (robots,) = [c for c in fig.axes[0].collections if type(c) is PathCollection]
    return robots


def test_figures_are_at_least_1200_px_wide_and_legends_sit_off_the_axes() -> None:
    r = demo_result(demo_scenario(count=12), frames=20)
    fig = final_figure(r)
    assert fig.get_size_inches()[0] * fig.dpi >= MIN_WIDTH_PX
    m = metrics_figure(r)
    assert m.get_size_inches()[0] * m.dpi >= MIN_WIDTH_PX
    m.canvas.draw()
    for ax in m.axes:
        legend = ax.get_legend()
        if legend is not None:  # entirely right of its panel: never over a curve
            box = legend.get_window_extent()
            assert box.x0 >= ax.get_window_extent().x1


def test_headings_show_on_robots_far_smaller_than_a_point() -> None:
    spec = {"robots": {**LINE, "model": {"kind": "diffdrive", "wheel_base": 0.1}}}
    spec["shape"] = {"kind": "circle", "center": [3.0, 0.0], "radius": 3.0}
    r = still_result(spec)
    r.headings = np.zeros((len(r.times), 3), dtype=np.float32) + np.float32(0.5)
    fig = final_figure(r, trajectories=False)
    d_pt = np.sqrt(_robots(fig).get_sizes())
    assert d_pt.min() >= HEADING_MIN_PT  # 0.1 m robots drawn large enough to carry a line
    (lines,) = [c for c in fig.axes[0].collections if isinstance(c, LineCollection)]
    seg = np.asarray(lines.get_segments())
    w = fig.get_size_inches()[0] * fig.axes[0].get_position().width * 72.0
    pt_per_m = w / np.diff(fig.axes[0].get_xlim())[0]
    length_pt = np.hypot(*(seg[:, 1] - seg[:, 0]).T) * pt_per_m
    np.testing.assert_allclose(length_pt, d_pt / 2, rtol=1e-4)  # centre to rim (axes rounding)
    assert np.all(lines.get_linewidths() >= d_pt.min() / 6.0 - 1e-9)


def test_color_by_mass_colours_the_robots_and_adds_a_bar() -> None:
    spec = {
        "robots": {**LINE, "mass": {"mean": 2.0, "spread": 1.0}},
        "render": {"color_by": "mass"},
    }
    spec["shape"] = {"kind": "circle", "center": [3.0, 0.0], "radius": 3.0}
    r = still_result(spec)
    r.masses = np.array([1.0, 2.0, 3.0])
    fig = final_figure(r)
    robots = _robots(fig)
    np.testing.assert_allclose(robots.get_array(), [1.0, 2.0, 3.0])
    assert len(fig.axes) == 2 and "mass (kg)" in fig.axes[1].get_ylabel()


def test_removed_robots_are_marked_where_they_were_last_seen() -> None:
    spec = {"robots": LINE, "shape": {"kind": "circle", "center": [3.0, 0.0], "radius": 3.0}}
    r = still_result(spec, frames=4)
    alive = np.ones((4, 3), dtype=bool)
    alive[2:, 1] = False  # robot 1 removed at frame 2
    pos = np.array(r.positions, dtype=float)
    pos[2:, 1] = np.nan
    r.alive, r.positions = alive, pos
    np.testing.assert_allclose(removed_positions(r), [[3.0, 0.0]])
    fig = final_figure(r)
    red = [ln for ln in fig.axes[0].lines if ln.get_color() == REMOVED]
    assert red and all(np.allclose(ln.get_xydata(), [[3.0, 0.0]]) for ln in red)
    assert any("removed" in t.get_text() for t in fig.legends[0].get_texts())


def test_the_outline_lies_over_the_trajectories() -> None:
    fig = final_figure(demo_result(demo_scenario(count=12), frames=20))
    ax = fig.axes[0]
    (paths,) = [c for c in ax.collections if isinstance(c, LineCollection)]
    outline = [ln for ln in ax.lines if ln.get_color() == "black" and ln.get_linewidth() >= 1.0]
    assert outline and min(ln.get_zorder() for ln in outline) > paths.get_zorder()
    assert paths.get_alpha() < 1.0


def test_a_superellipse_outline_is_closed_and_gapless_at_any_exponent() -> None:
    for exponent in (2.0, 8.0, 20.0, 60.0):
        shape = Superellipse((0.0, 0.0), 10.0, 6.0, exponent, 0.0)
        (line,) = boundary_lines(shape)
        assert np.array_equal(line[0], line[-1])  # closed
        assert np.hypot(*np.diff(line, axis=0).T).max() <= 1.0  # no chord longer than 1 m
        assert np.abs(shape.value(line)).max() < 1e-6  # every vertex on ∂S
        mid = 0.5 * (line[1:] + line[:-1])
        assert shape.distance(mid).max() <= 0.02  # chords within 1e-3 of the size of ∂S


def test_video_ticks_show_on_robots_smaller_than_a_pixel() -> None:
    """0.02 m diff-drive robots at 20 px/m (0.4 px) are drawn HEADING_MIN_PX wide, ticked."""
    from render_demo import demo_result as make
    from test_render_headings import darkness

    from swarm_pymunk.render import FrameRenderer
    from swarm_pymunk.render.layers import HEADING_MIN_PX

    robots = {"count": 4, "radius": 0.02, "start": {"kind": "ring", "radius": 5.0}}
    r = make(
        demo_scenario(robots={**robots, "model": {"kind": "diffdrive", "wheel_base": 0.03}}),
        frames=2,
    )
    r.positions = np.zeros_like(r.positions) + np.array([[-5.0, 0], [5.0, 0], [0, 5.0], [0, -5.0]])
    r.headings = np.zeros((len(r.times), 4), dtype=np.float32)
    fr = FrameRenderer(r, size=(400, 400), show=["robots"], bounds=(-10, -10, 10, 10))
    frame = fr.render(1)
    for q in r.positions[1]:
        centre = fr.view.to_pixel(q)
        step = np.array([1.4 * HEADING_MIN_PX, 0.0])  # just past the drawn rim, both ways
        ahead, behind = darkness(frame, centre + step), darkness(frame, centre - step)
        assert ahead > behind + 30  # the tick, not the disc's edge (the same both ways)
