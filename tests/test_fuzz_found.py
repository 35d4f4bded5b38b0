"""Defects the command fuzz (benchmarks/fuzz_commands.py, families motion and localisation)
found, each pinned through the command: what once gave a traceback or an "unexpected" exit."""

from __future__ import annotations

import pytest
import yaml
from conftest import cli

BASE = {
    "name": "fuzz-found",
    "duration": 1.0,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def scenario(tmp_path, **overrides):
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({**BASE, **overrides}))
    return str(path)


def test_a_run_whose_last_target_is_a_static_shape_blended_in_draws_its_pictures(tmp_path):
    """A blend into a target that does not move made final.png read a motion it has not."""
    path = scenario(
        tmp_path,
        schedule=[{"at": 0.3, "blend": 0.4, "shape": {"kind": "star", "radius": 6}}],
    )
    done = cli("run", path, "--video", "none", "--quiet", "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "o" / "final.png").stat().st_size > 0


SCALES = {
    "grows-past-a-float": (
        {
            "shape": {
                "kind": "circle",
                "radius": 10,
                "motion": {"kind": "linear", "scale_rate": 1000},
            }
        },
        "shape.motion.scale_rate",
    ),
    "shrinks-to-zero": (
        {
            "shape": {
                "kind": "circle",
                "radius": 10,
                "motion": {"kind": "linear", "scale_rate": -1000},
            }
        },
        "shape.motion.scale_rate",
    ),
    "waypoint-scale-1e-300": (
        {
            "shape": {
                "kind": "circle",
                "radius": 10,
                "motion": {
                    "kind": "waypoints",
                    "points": [{"t": 0, "scale": 1.0}, {"t": 0.5, "scale": 1e-300}],
                },
            }
        },
        "shape.motion.points",
    ),
    "a-schedule-entry-grows-past-a-float": (
        {
            "schedule": [
                {
                    "at": 0.2,
                    "shape": {
                        "kind": "circle",
                        "radius": 5,
                        "motion": {"kind": "linear", "scale_rate": 900},
                    },
                }
            ]
        },
        "schedule.0.shape.motion.scale_rate",
    ),
}


@pytest.mark.parametrize("case", sorted(SCALES))
@pytest.mark.parametrize("command", ["check", "run"])
def test_a_scale_out_of_range_during_the_run_is_one_line_and_exit_2(case, command, tmp_path):
    """exp(r t) past a float (or to 0) was an OverflowError in check and run, a scale of
    1e-300 a blow-up: the scale must stay within [1e-6, 1e6] over the run."""
    overrides, key = SCALES[case]
    path = scenario(tmp_path, **overrides)
    args = [command, path] + (
        ["--video", "none", "--quiet", "--out", "o"] if command == "run" else []
    )
    done = cli(*args, cwd=tmp_path)
    assert done.returncode == 2, (done.stdout, done.stderr)
    lines = [x for x in done.stderr.strip().splitlines() if not x.startswith("warning:")]
    assert len(lines) == 1 and key in lines[0] and "scale" in lines[0], lines
    assert not (tmp_path / "o").exists()


def test_a_scale_inside_the_range_still_runs(tmp_path):
    """The bound refuses only what leaves [1e-6, 1e6]: a shrink to about 4.5e-5 runs."""
    motion = {"kind": "linear", "scale_rate": -10}
    path = scenario(tmp_path, shape={"kind": "circle", "radius": 10, "motion": motion})
    done = cli("run", path, "--video", "none", "--quiet", "--out", "o", cwd=tmp_path)
    assert done.returncode in (0, 1), done.stderr
    assert "unexpected" not in done.stderr and "Traceback" not in done.stderr


def beacon_under(motion):
    """Beacons at (0, 0) and two far corners; a circle obstacle written at (5, 5)."""
    return {
        "robots": {
            **BASE["robots"],
            "localisation": {"kind": "beacons", "anchors": [[0.0, 0.0], [-15, -15], [15, -15]]},
        },
        "obstacles": [{"kind": "circle", "center": [5.0, 5.0], "radius": 1.0, "motion": motion}],
    }


BEACONS = {
    "stands-on-it-at-t0": {
        "kind": "waypoints",
        "points": [{"t": 0, "offset": [-5, -5]}, {"t": 1, "offset": [-5, 0]}],
    },
    "passes-over-it": {"kind": "linear", "velocity": [-10.0, -10.0]},
}


@pytest.mark.parametrize("case", sorted(BEACONS))
@pytest.mark.parametrize("command", ["check", "run"])
def test_a_beacon_a_moving_obstacle_covers_during_the_run_is_refused(case, command, tmp_path):
    """The beacon check read the obstacles where they are written, not where they move: a
    beacon under a moving obstacle (at t = 0, or as it passes) was accepted."""
    path = scenario(tmp_path, **beacon_under(BEACONS[case]))
    args = [command, path] + (
        ["--video", "none", "--quiet", "--out", "o"] if command == "run" else []
    )
    done = cli(*args, cwd=tmp_path)
    assert done.returncode == 2, (done.stdout, done.stderr)
    lines = [x for x in done.stderr.strip().splitlines() if not x.startswith("warning:")]
    assert len(lines) == 1, lines
    assert "robots.localisation.anchors.0" in lines[0] and "obstacles.0" in lines[0], lines


def test_a_beacon_clear_of_a_moving_obstacle_all_run_long_is_accepted(tmp_path):
    """The obstacle written at (5, 5) moves away from the beacon at (0, 0): valid."""
    path = scenario(tmp_path, **beacon_under({"kind": "linear", "velocity": [0.0, 1.0]}))
    done = cli("check", path, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
