"""The issue-13 keys: robot models, the obstacle interaction, sensing and actuator limits.

Units, defaults and bounds; `auto` drive limits of point robots; and every key changes the
run (`test_each_key_changes_the_run`: none is silently ignored).
"""

import subprocess
import sys

import numpy as np
import pytest
import yaml

from swarm_pymunk import ScenarioError, load_scenario, simulate
from swarm_pymunk.schema.scenario import DiffDriveModel, PointModel

BASE = {
    "name": "robot-keys",
    "seed": 2,
    "duration": 1.0,
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
    "robots": {"count": 6, "radius": 0.3, "start": {"kind": "ring", "radius": 4.0}},
    "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 3.0},
    "obstacles": [{"kind": "circle", "center": [0.0, 0.0], "radius": 1.0}],
    "arena": {"kind": "walls", "box": [-6.0, -6.0, 6.0, 6.0]},
}
OBSTACLE = {"kind": "obstacle", "range": 1.5, "exponent": 4}
NEAR = {"control.interactions": [{"kind": "repulsion", "range": 2.0}, {**OBSTACLE, "range": 2.5}]}
"""Context in which sensing acts from the start (walls and the central disc within 2.5 m)."""

KEYS = {  # name -> (context, the key's overrides): the key changes the run in that context
    "robots.model": ({}, {"robots.model": {"kind": "diffdrive"}}),
    "robots.model.max_speed": ({}, {"robots.model": {"kind": "point", "max_speed": 0.3}}),
    "robots.model.wheel_friction": (
        {},
        {"robots.model": {"kind": "point", "max_speed": None, "wheel_friction": 0.05}},
    ),
    "control.interactions.obstacle": ({}, NEAR),
    "sensing.delay": (NEAR, {"sensing.delay": 3}),
    "sensing.self_noise_std": ({}, {"sensing.self_noise_std": 0.05}),
    "control.actuator_noise_std": ({}, {"control.actuator_noise_std": 0.2}),
    "control.gain_error": ({}, {"control.gain_error": 0.1}),
}


def quiet_load(overrides=None):
    return load_scenario(BASE, overrides or {})


def test_defaults_are_the_point_model_and_no_limits():
    sc = quiet_load()
    assert sc.robots.model == PointModel() and sc.robots.model.kind == "point"
    assert (sc.sensing.delay, sc.sensing.self_noise_std) == (0, 0.0)
    assert (sc.control.actuator_noise_std, sc.control.gain_error) == (0.0, 0.0)
    assert sc.control.obstacle is None


def test_auto_drive_limits_are_physical_for_bodies_and_ideal_for_points():
    """Colliding robots get a real drive (0.22 m/s, μ = 0.8), ideal points the paper's."""
    assert quiet_load().point_drive == (0.22, 0.8)
    assert quiet_load({"physics.collisions": False}).point_drive == (None, None)
    explicit = {"robots.model": {"kind": "point", "max_speed": None, "wheel_friction": 0.3}}
    assert quiet_load(explicit).point_drive == (None, 0.3)
    assert quiet_load({**explicit, "physics.collisions": False}).point_drive == (None, 0.3)
    assert quiet_load({"robots.model": {"kind": "diffdrive"}}).point_drive == (None, None)


def test_ground_friction_with_diffdrive_is_an_error():
    with pytest.raises(ScenarioError) as err:
        quiet_load({"robots.model": {"kind": "diffdrive"}, "physics.ground_friction": 0.1})
    assert str(err.value).startswith("physics.ground_friction:")


def test_diffdrive_defaults_are_the_turtlebot3_burger():
    model = quiet_load({"robots.model": {"kind": "diffdrive"}}).robots.model
    assert isinstance(model, DiffDriveModel)
    assert model.wheel_base == 0.16 and model.max_wheel_speed == 0.22  # ROBOTIS e-Manual
    assert model.max_wheel_force == pytest.approx(1.4 / 0.033, rel=0.01)  # XL430 stall torque
    assert model.offset == 0.08 and model.wheel_friction == 0.8
    for name, field in DiffDriveModel.model_fields.items():
        if name != "kind":
            assert field.description and "," in field.description, name  # unit and bounds


def test_obstacle_interaction_defaults_and_its_own_range():
    sc = quiet_load({"control.interactions": [{"kind": "repulsion", "range": 2.0}, OBSTACLE]})
    ob = sc.control.obstacle
    assert (ob.range, ob.exponent, ob.gain, ob.cutoff) == (1.5, 4, 1.0, "smooth")
    assert ob.d_floor == pytest.approx(1.5 / 20)
    # robots keep sensing robots within δ: the obstacle range is not a robot-sensing range
    wide = quiet_load({"control.interactions": [{"kind": "obstacle", "range": 5.0}]})
    assert sc.sensing_range == 2.0 and wide.sensing_range == 0.0


def dd(**fields):
    return {"robots.model": {"kind": "diffdrive", **fields}}


def ob(**fields):
    return {"control.interactions": [{**OBSTACLE, **fields}]}


MODEL, FIRST = "robots.model", "control.interactions.0"


@pytest.mark.parametrize(
    "overrides,key",
    [
        (dd(wheel_base=-0.1), f"{MODEL}.wheel_base"),
        (dd(wheel_base=0.7), f"{MODEL}.wheel_base"),  # wider than the body (2 × 0.3 m)
        (dd(offset=0.0), f"{MODEL}.offset"),
        (dd(wheel_friction=0), f"{MODEL}.wheel_friction"),
        (dd(max_wheel_speed=-1), f"{MODEL}.max_wheel_speed"),
        (dd(max_wheel_force=1e9), f"{MODEL}.max_wheel_force"),
        (dd(wheels=2), f"{MODEL}.wheels"),
        ({MODEL: {"kind": "tracked"}}, f"{MODEL}.kind"),
        ({MODEL: {"kind": "point", "max_speed": 0}}, f"{MODEL}.max_speed"),
        ({MODEL: {"kind": "point", "max_speed": "fast"}}, f"{MODEL}.max_speed"),
        ({MODEL: {"kind": "point", "wheel_friction": 0}}, f"{MODEL}.wheel_friction"),
        (ob(exponent=0), f"{FIRST}.exponent"),
        (ob(range=-1), f"{FIRST}.range"),
        ({"control.interactions": [OBSTACLE, OBSTACLE]}, "control.interactions"),
        ({"sensing.delay": -1}, "sensing.delay"),
        ({"sensing.delay": 1.5}, "sensing.delay"),
        ({"sensing.self_noise_std": -0.1}, "sensing.self_noise_std"),
        ({"control.actuator_noise_std": -1.0}, "control.actuator_noise_std"),
        ({"control.gain_error": 1.0}, "control.gain_error"),
    ],
)
def test_bad_values_name_the_key(overrides, key):
    with pytest.raises(ScenarioError) as err:
        quiet_load(overrides)
    assert str(err.value).startswith(key + ":"), str(err.value)


def test_bad_model_on_the_command_line_is_one_line_exit_2(tmp_path):
    p = tmp_path / "bad.yaml"
    p.write_text(
        "robots:\n  count: 3\n  start: {kind: ring, radius: 5}\n"
        "  model: {kind: diffdrive, wheel_base: 0.9}\nshape: {kind: circle, radius: 4}\n"
    )
    r = subprocess.run(
        [sys.executable, "-m", "swarm_pymunk", "check", str(p)],
        capture_output=True, text=True, cwd=tmp_path, timeout=120,
    )  # fmt: skip
    assert r.returncode == 2 and "Traceback" not in r.stderr
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and "robots.model.wheel_base" in lines[0] and "0.9" in lines[0]


def test_explicit_point_model_is_bit_identical_to_the_default():
    a = simulate(quiet_load())
    b = simulate(quiet_load({"robots.model": {"kind": "point"}}))
    assert a.status == b.status == "completed"
    assert np.array_equal(a.positions, b.positions)
    assert np.array_equal(a.velocities, b.velocities)


@pytest.mark.parametrize("key", sorted(KEYS))
def test_each_key_changes_the_run(key):
    context, overrides = KEYS[key]
    base, with_key = simulate(quiet_load(context)), simulate(quiet_load({**context, **overrides}))
    assert base.ok and with_key.ok, with_key.reason
    assert not np.array_equal(base.positions, with_key.positions), key


def test_check_reports_the_drive_and_the_sensed_obstacles():
    from swarm_pymunk.input.checks import assumption_report

    lines, _ = assumption_report(quiet_load(NEAR))
    assert "obstacles sensed within 2.5 m: k = 4, gain 1.0, cutoff smooth" in lines
    assert "robots.model: point, top speed 0.22 m/s, traction μ = 0.8" in lines
    lines, _ = assumption_report(quiet_load({"robots.model": {"kind": "diffdrive"}}))
    assert any(x.startswith("robots.model: diffdrive, wheel base 0.16 m") for x in lines)
    lines, _ = assumption_report(quiet_load({"physics.collisions": False}))
    assert "robots.model: point, the paper's double integrator (no drive limits)" in lines


def test_the_resolved_scenario_writes_the_auto_drive_as_it_ran():
    from swarm_pymunk.input.scenario import dump_scenario, resolved_data

    for overrides, expected in (({}, (0.22, 0.8)), ({"physics.collisions": False}, (None, None))):
        sc = quiet_load({**overrides, "duration": 0.5})
        model = resolved_data(sc)["robots"]["model"]
        assert (model["max_speed"], model["wheel_friction"]) == expected
        again = load_scenario(yaml.safe_load(dump_scenario(sc)))
        assert again.point_drive == sc.point_drive
        a, b = simulate(sc), simulate(again)
        assert a.positions.tobytes() == b.positions.tobytes()
