"""The scale scenario (scenarios/scale/fig4e-100k.yaml) through the real command, at a small N.

The file is the 100,000-robot run of the README's Performance section; here the same file runs
with 400 robots (`--set`, the sizes the file's comment gives), with its video, end to end.
"""

from __future__ import annotations

import json
import math
import warnings

from conftest import SCENARIOS, cli

from swarm_pymunk.input.scenario import load_scenario

SCALE = SCENARIOS / "scale" / "fig4e-100k.yaml"


def test_the_scale_file_is_fig4e_law_on_100k_robots_at_the_bench_spacing():
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # 100,000 robots exceed ∂S's N_max, as in the bench
        sc = load_scenario(SCALE)
    assert sc.robots.count == 100_000
    assert sc.shape.radius == 14.0 * sc.robots.count / 40  # the bench's R0 = 14 N / 40
    gap = 2 * math.pi * sc.robots.start.radius / sc.robots.count
    repulsion, proximity = sc.control.repulsion, sc.control.proximity
    assert repulsion.range < gap < proximity.range  # no pair in contact, every path edge < ε
    assert sc.physics.collisions and sc.duration == 30.0


def test_the_scale_file_runs_end_to_end_with_video_at_400_robots(tmp_path):
    n, radius = 400, 0.35 * 400
    out = tmp_path / "run"
    p = cli(
        "run",
        str(SCALE),
        "--out",
        str(out),
        "--quiet",
        "--set",
        f"robots.count={n}",
        "--set",
        f"shape.radius={radius}",
        "--set",
        f"robots.start.radius={radius}",
        "--set",
        "duration=1.0",
    )
    assert p.returncode == 0, p.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["status"] == "completed"
    assert 0 < manifest["setup_time"] < manifest["wall_time"]  # draws, checks, wiring: before
    assert manifest["files"]["trajectory.zarr"]["frames"] == 11  # t = 0, 0.1, ..., 1.0 s
    assert (out / "video.mp4").stat().st_size > 1000
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["min_separation"] > 0.6  # bodies of r = 0.3 never overlapped
