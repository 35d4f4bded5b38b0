"""Moving obstacles and bad motion input, through the command where a user meets them.

* bad `motion` input is one line naming the key and exit code 2, from `check` and `run`;
* a moving obstacle is a kinematic body: it pushes the robots it meets;
* a robot senses a moving obstacle as it senses the same obstacle standing where it is;
* a shape that follows an obstacle rides on it.
"""

from __future__ import annotations

import numpy as np
import pytest
import yaml
from conftest import cli

from swarm_pymunk.laws.obstacles import ObstacleLaw, Surfaces, obstacle_term
from swarm_pymunk.run.movers import MovingObstacles
from swarm_pymunk.run.sim import simulate
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.build import obstacle_at

BASE = {
    "name": "bad",
    "duration": 5.0,
    "robots": {"count": 4, "radius": 0.2, "start": {"kind": "uniform", "box": [-1, -1, 1, 1]}},
    "shape": {"kind": "circle", "radius": 3.0},
    "arena": {"kind": "walls", "box": [-10, -10, 10, 10]},
}
WAYPOINTS = {"kind": "waypoints", "points": [{"t": 0.0}, {"t": 5.0, "offset": [1.0, 0.0]}]}

BAD = {
    "zero-scale": (
        {
            "shape": {
                "kind": "circle",
                "radius": 3.0,
                "motion": {**WAYPOINTS, "points": [{"t": 0}, {"t": 5, "scale": 0}]},
            }
        },
        "shape.motion.points.1.scale",
    ),
    "negative-scale": (
        {
            "shape": {
                "kind": "circle",
                "radius": 3.0,
                "motion": {**WAYPOINTS, "points": [{"t": 0}, {"t": 5, "scale": -2}]},
            }
        },
        "shape.motion.points.1.scale",
    ),
    "out-of-order": (
        {
            "shape": {
                "kind": "circle",
                "radius": 3.0,
                "motion": {**WAYPOINTS, "points": [{"t": 4}, {"t": 2}]},
            }
        },
        "shape.motion.points.1.t",
    ),
    "follow-missing": (
        {"shape": {"kind": "circle", "radius": 3.0, "motion": {"kind": "follow", "obstacle": 1}}},
        "shape.motion.obstacle",
    ),
    "follow-static": (
        {
            "obstacles": [{"kind": "circle", "center": [6.0, 6.0], "radius": 0.5}],
            "shape": {"kind": "circle", "radius": 3.0, "motion": {"kind": "follow", "obstacle": 0}},
        },
        "shape.motion.obstacle",
    ),
    "leaves-the-arena": (
        {
            "shape": {
                "kind": "circle",
                "radius": 3.0,
                "motion": {"kind": "linear", "velocity": [2.0, 0.0]},
            }
        },
        "shape.motion",
    ),
    "schedule-leaves-the-arena": (
        {
            "schedule": [
                {
                    "at": 1.0,
                    "shape": {
                        "kind": "circle",
                        "radius": 3.0,
                        "motion": {"kind": "linear", "scale_rate": 0.5},
                    },
                }
            ]
        },
        "schedule.0.shape.motion",
    ),
    "union-part-moves": (
        {
            "shape": {
                "kind": "union",
                "shapes": [
                    {
                        "kind": "circle",
                        "radius": 1.0,
                        "motion": {"kind": "linear", "velocity": [0.1, 0]},
                    },
                    {"kind": "circle", "center": [5.0, 0.0], "radius": 1.0},
                ],
            }
        },
        "shape.shapes.0.motion",
    ),
    "obstacle-leaves-the-arena": (
        {
            "obstacles": [
                {
                    "kind": "box",
                    "center": [6.0, 6.0],
                    "size": [1.0, 1.0],
                    "motion": {"kind": "linear", "velocity": [1.0, 0.0]},
                }
            ]
        },
        "obstacles.0.motion",
    ),
    "start-inside-the-obstacle-at-t0": (
        {
            "robots": {"count": 1, "radius": 0.2, "start": {"kind": "positions", "xy": [[0, 0]]}},
            "obstacles": [
                {
                    "kind": "circle",
                    "center": [6.0, 6.0],
                    "radius": 0.5,
                    "motion": {
                        "kind": "waypoints",
                        "points": [{"t": 0, "offset": [-6.0, -6.0]}, {"t": 5, "offset": [0, 0]}],
                    },
                }
            ],
        },
        "robots.start",
    ),
    "obstacle-scales": (
        {
            "obstacles": [
                {
                    "kind": "circle",
                    "center": [6.0, 6.0],
                    "radius": 0.5,
                    "motion": {"kind": "linear", "scale_rate": 0.1},
                }
            ]
        },
        "obstacles.0.motion",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
@pytest.mark.parametrize("command", ["check", "run"])
def test_bad_motion_is_one_line_naming_the_key_and_exit_2(case, command, tmp_path):
    overrides, key = BAD[case]
    path = tmp_path / f"{case}.yaml"
    path.write_text(yaml.safe_dump({**BASE, **overrides}))
    args = [command, str(path)] + (
        ["--out", str(tmp_path / "out"), "--quiet"] if command == "run" else []
    )
    done = cli(*args, cwd=tmp_path)
    assert done.returncode == 2, (done.stdout, done.stderr)
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and key in lines[0] and "Traceback" not in done.stderr, lines


def pushed(velocity):
    """One robot at rest at the origin, a 1 m box coming at it with `velocity`, no control."""
    return Scenario.model_validate(
        {
            "name": "pushed",
            "duration": 8.0,
            "control": {"shape_gain": 1e-9},
            "robots": {
                "count": 1,
                "radius": 0.2,
                "start": {"kind": "positions", "xy": [[0.0, 0.0]]},
            },
            "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 50.0},
            "obstacles": [
                {
                    "kind": "box",
                    "center": [-2.0, 0.0],
                    "size": [1.0, 1.0],
                    "motion": {"kind": "linear", "velocity": list(velocity)},
                }
            ],
            "record": {"every": 0.5},
        }
    )


def test_a_moving_obstacle_pushes_the_robot_it_meets():
    """The box's front face reaches the robot's edge at t = (2 − 0.5 − 0.2) / 0.5 = 2.6 s;
    from then on the robot is carried ahead of it (a kinematic body is not pushed back)."""
    result = simulate(pushed((0.5, 0.0)))
    assert result.status == "completed"
    assert result.metrics["contacts_robot_obstacle"] >= 1
    x = result.positions[:, 0, 0]
    before = result.times < 2.5
    assert np.allclose(x[before], 0.0, atol=1e-9)  # untouched before the box arrives
    box_front = -2.0 + 0.5 * result.times[-1] + 0.5
    assert x[-1] >= box_front + 0.2 - 0.02  # ahead of the box's face, in contact
    assert result.positions[-1, 0, 1] == pytest.approx(0.0, abs=1e-6)


def test_a_moving_obstacle_is_sensed_like_the_same_obstacle_standing_where_it_is():
    spec = {
        **BASE,
        "control": {"interactions": [{"kind": "obstacle", "range": 1.5}]},
        "obstacles": [
            {
                "kind": "box",
                "center": [1.0, 2.0],
                "size": [2.0, 0.6],
                "angle": 0.3,
                "motion": {"kind": "linear", "velocity": [0.2, -0.1], "angular_velocity": 0.4},
            }
        ],
    }
    scenario = Scenario.model_validate(spec)
    law = ObstacleLaw.from_spec(scenario.control.obstacle)
    rng = np.random.default_rng(1)
    for compiled in (False, True):
        movers = MovingObstacles.of(scenario, compiled=compiled)
        for t in (0.0, 1.7, 4.2):
            movers.at(t)
            here = obstacle_at(scenario.obstacles[0], t)
            q = np.asarray(here.center) + rng.uniform(-2.0, 2.0, (200, 2))
            moving = movers.term(q, np.ones(len(q), dtype=bool))
            standing = obstacle_term(law, Surfaces.from_scenario([here], None), q)
            assert np.count_nonzero(np.hypot(*standing.u.T)) > 20  # many robots in range
            assert np.allclose(moving.u, standing.u, atol=1e-9)
            assert moving.energy == pytest.approx(standing.energy)


def test_a_shape_that_follows_an_obstacle_rides_on_it():
    spec = {
        **BASE,
        "duration": 6.0,
        "arena": None,
        "obstacles": [
            {
                "kind": "circle",
                "center": [0.0, 0.0],
                "radius": 0.5,
                "motion": {"kind": "linear", "velocity": [0.3, 0.1]},
            }
        ],
        "robots": {**BASE["robots"], "start": {"kind": "ring", "radius": 1.5}},
        "shape": {"kind": "circle", "radius": 2.0, "motion": {"kind": "follow", "obstacle": 0}},
    }
    result = simulate(Scenario.model_validate(spec))
    assert result.status == "completed"
    assert np.allclose(result.series["shape_x"], 0.3 * result.times)
    assert np.allclose(result.series["shape_y"], 0.1 * result.times)


def test_the_pictures_place_each_target_where_the_run_recorded_it():
    """`render.data.ShapeCache.at_frame`: a translating circle at each frame's recorded
    offset; during a blend the weighted field of the two targets at that time."""
    from swarm_pymunk.render.data import ShapeCache
    from swarm_pymunk.shapes.moving import Blend

    spec = {
        **BASE,
        "duration": 4.0,
        "arena": None,
        "record": {"every": 0.5},
        "shape": {
            "kind": "circle",
            "radius": 2.0,
            "motion": {"kind": "linear", "velocity": [0.5, 0.0]},
        },
        "schedule": [{"at": 2.0, "blend": 1.0, "shape": {"kind": "circle", "radius": 3.0}}],
    }
    result = simulate(Scenario.model_validate(spec))
    shapes = ShapeCache(result.scenario)
    idx = np.asarray(result.series["shape_index"], dtype=int)
    for k, t in enumerate(result.times):
        shape = shapes.at_frame(int(idx[k]), result, k)
        if t < 2.0:  # the moving circle, centred at the offset 0.5 t
            far = np.array([[0.5 * t + 2.0, 0.0], [0.5 * t, -2.0]])
            assert np.allclose(shape.distance(far), 0.0, atol=1e-6)
        elif t < 3.0:  # the blend: (1 − β) s_moving + β s_static
            assert isinstance(shape, Blend)
            x = (t - 2.0) / 1.0
            assert shape.beta == pytest.approx(x * x * (3 - 2 * x))
            q = np.array([[0.3, 0.4]])
            moved = np.hypot(0.3 - 0.5 * t, 0.4) - 2.0
            expected = (1 - shape.beta) * moved + shape.beta * (np.hypot(0.3, 0.4) - 3.0)
            assert shape.value(q)[0] == pytest.approx(expected)
        else:  # the static circle of radius 3
            assert shape.distance(np.array([[3.0, 0.0]]))[0] == pytest.approx(0.0, abs=1e-9)
