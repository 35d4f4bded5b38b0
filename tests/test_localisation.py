"""Robots that estimate their own pose (`robots.localisation`): the checks against truth.

* the EKF on a robot driven along a known path with beacons is consistent with its
  covariance: the NEES averaged over 200 seeds lies in the χ² 95 % band (scipy's χ²);
* odometry with zero noise and no slip equals the true pose to 1e-9 m over 60 s on a turning
  diff-drive path, through the command (and so does a point robot's commanded motion);
* a wheel forced past its traction circle drifts by the slip the plant applied, computed
  here from the recorded forces with the torque-speed line of docs/localisation.md;
* bad input gives one line and exit 2; the deprecated key still runs, the same run;
* the estimators are local and deterministic; beacons behind an obstacle are not measured.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import cli, one_error_line
from scipy.stats import chi2

from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.results.result import Result
from swarm_pymunk.robots.diffdrive import DiffDriveParams
from swarm_pymunk.robots.localisation import Drive, Localiser
from swarm_pymunk.robots.localisation_beacons import visible
from swarm_pymunk.robots.localisation_ekf import nees, predict_wheels, range_update
from swarm_pymunk.run.state import initial_state
from swarm_pymunk.schema.localisation import BeaconLocalisation
from swarm_pymunk.schema.world import CircleObstacle

ANCHORS = np.array([[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0]])


def test_ekf_error_is_consistent_with_its_covariance_over_200_seeds():
    """Bar-Shalom's NEES test: a robot on a circle (0.2 m/s, 0.1 rad/s), four beacons at 10 Hz."""
    seeds, dt, steps, every, b = 200, 0.01, 6000, 10, 0.16
    s, w, se, sh, sr = 0.2, 0.1, 0.01, 0.005, 0.05
    odo = np.stack([np.random.default_rng(k).standard_normal((steps, 3)) for k in range(seeds)], 1)
    rng_r = [np.random.default_rng(10_000 + k) for k in range(seeds)]
    ranges = np.stack([g.standard_normal((steps // every + 1, 4)) for g in rng_r], 1)
    truth = np.array([1.0, -2.0, 0.0])
    x, p = np.tile(truth, (seeds, 1)), np.zeros((seeds, 3, 3))
    d_l, d_r = (s - b * w / 2) * dt, (s + b * w / 2) * dt
    averaged = []
    for k in range(steps):
        travel = np.array([d_l, d_r]) + se * math.sqrt(dt) * odo[k, :, :2]
        predict_wheels(x, p, travel, sh * math.sqrt(dt) * odo[k, :, 2], b, se**2 * dt, sh**2 * dt)
        d = 0.5 * (d_l + d_r)  # the truth: the same exact discrete motion, noiseless
        truth = truth + [d * math.cos(truth[2]), d * math.sin(truth[2]), (d_r - d_l) / b]
        if (k + 1) % every == 0:
            z = np.hypot(*(truth[:2] - ANCHORS).T)[None] + sr * ranges[(k + 1) // every]
            for a, anchor in enumerate(ANCHORS):
                range_update(x, p, anchor, z[:, a], np.ones(seeds, dtype=bool), sr**2)
            averaged.append(nees(x.copy(), p, np.tile(truth, (seeds, 1))).mean())
    averaged = np.array(averaged)
    lo, hi = chi2.ppf([0.025, 0.975], 3 * seeds) / seeds
    inside = np.mean((averaged > lo) & (averaged < hi))
    assert lo < averaged.mean() < hi, (averaged.mean(), lo, hi)
    assert inside >= 0.9, inside  # 95 % expected of a consistent filter (measured: 94.8 %)
    assert abs(x[:, 0] - truth[0]).max() < 0.2  # and it tracks: odometry alone drifts more


def _run(tmp_path: Path, scenario: dict, name: str = "s") -> Result:
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(scenario))
    r = cli("run", str(path), "--out", str(tmp_path / name), "--quiet", "--video", "none")
    assert r.returncode == 0, r.stderr
    return Result.load(tmp_path / name)


def _single(model: dict, localisation: dict, **extra) -> dict:
    scenario = {
        "name": "one",
        "duration": 60.0,
        "physics": {"dt": 0.01, "collisions": False},
        "control": {"shape_gain": 0.05, "damping": 0.5, "interactions": []},
        "robots": {
            "count": 1,
            "start": {"kind": "positions", "xy": [[3.0, -1.0]]},
            "model": model,
            "localisation": localisation,
        },
        "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 1.0},
        "record": {"every": 0.1},
    }
    scenario.update(extra)
    return scenario


def test_odometry_without_noise_or_slip_is_the_true_pose_over_60_s(tmp_path):
    r = _run(tmp_path, _single({"kind": "diffdrive"}, {"kind": "odometry"}))
    err = np.hypot(*(r.estimates[:, 0] - r.positions[:, 0]).T)
    turned = np.abs(np.diff(np.unwrap(r.headings[:, 0].astype(float)))).sum()
    travelled = np.hypot(*np.diff(r.positions[:, 0], axis=0).T).sum()
    assert r.times[-1] == pytest.approx(60.0)
    assert turned > 3.0 and travelled > 2.0  # a turning path, not a straight one
    assert err.max() <= 1e-9, err.max()
    heading_err = np.remainder(r.estimate_headings[:, 0] - r.headings[:, 0] + np.pi, 2 * np.pi)
    assert np.abs(heading_err - np.pi).max() < 1e-6  # float32 records
    assert r.metrics["localisation_error_max"] <= 1e-9


def test_point_robot_commanded_motion_is_the_true_motion_without_contact(tmp_path):
    scenario = _single({"kind": "point"}, {"kind": "odometry"})
    scenario["robots"]["nominal_mass"] = 1.0
    r = _run(tmp_path, scenario)
    travelled = np.hypot(*np.diff(r.positions[:, 0], axis=0).T).sum()
    assert travelled > 1.5
    assert np.hypot(*(r.estimates[:, 0] - r.positions[:, 0]).T).max() <= 1e-9


def test_a_wheel_past_its_traction_circle_drifts_by_the_slip_the_plant_applied(tmp_path):
    """Straight ahead on ice (μ = 0.01): every wheel at its circle for seconds.

    From the recorded force F (both wheels push F·h / 2 each), a slipping wheel's rim turns
    at w = v_max (1 − |F·h / 2| / F_max) (the motor's torque-speed line at the floor's force),
    so the odometry travels Σ w dt while the body travels x_T − x_0: the estimate's error is
    the difference, to the float32 rounding of the recorded forces.
    """
    model = {"kind": "diffdrive", "wheel_friction": 0.01}
    scenario = _single(model, {"kind": "odometry"}, duration=6.0)
    scenario["robots"]["start"] = {"kind": "positions", "xy": [[-5.0, 0.0]]}
    scenario["control"]["shape_gain"] = 1.0
    scenario["record"] = {"every": 0.01, "forces": True, "velocities": True}
    r = _run(tmp_path, scenario)
    params = DiffDriveParams.from_spec(r.scenario.robots.model)
    cap = 0.5 * params.wheel_friction * 1.0 * 9.81  # μ m g / 2, N
    h = np.stack([np.cos(r.headings[:, 0]), np.sin(r.headings[:, 0])], axis=1).astype(float)
    per_wheel = 0.5 * np.einsum("tj,tj->t", r.forces[:, 0].astype(float), h)
    ground = np.einsum("tj,tj->t", r.velocities[:, 0].astype(float), h)
    slip = np.abs(per_wheel) >= cap * (1 - 1e-6)
    rim = np.where(
        slip, params.max_wheel_speed * (1 - np.abs(per_wheel) / params.max_wheel_force), ground
    )
    dt = 0.01
    odometry = rim[:-1].sum() * dt  # frame k's force acts over the step after it
    truth = r.positions[-1, 0, 0] - r.positions[0, 0, 0]
    drift = r.estimates[-1, 0, 0] - r.positions[-1, 0, 0]
    assert slip[:-1].sum() > 100  # over a second at the circle
    assert abs(r.positions[:, 0, 1]).max() < 1e-9  # straight: no lateral slide
    assert drift > 0.05  # the spinning wheels over-read by centimetres
    assert drift == pytest.approx(odometry - truth, rel=1e-4, abs=1e-6)


def _localiser(n: int, rng: np.random.Generator, **spec) -> Localiser:
    beacons = BeaconLocalisation(kind="beacons", anchors=ANCHORS.tolist(), **spec)
    params = DiffDriveParams(0.16, 0.08, 42.0, 0.22, 0.8)
    drive = Drive(params, np.full(n, 3.924), 1.0, 1.0)
    start = np.column_stack([np.arange(n, dtype=float), np.zeros(n)])
    return Localiser(beacons, start, 0.01, 1, drive, Surfaces.from_scenario([], None), rng)


def test_a_robots_estimate_depends_on_its_own_sensors_only():
    """Move robot 3 elsewhere: robot 0's estimates are the same to the bit (locality)."""
    from swarm_pymunk.robots.diffdrive import Wrench

    runs = []
    for far in (0.0, 40.0):
        loc = _localiser(5, np.random.default_rng(7), encoder_std=0.01, heading_std=0.01)
        state = initial_state(loc.x[:, :2].copy(), 4)
        q = np.array(state.q)
        q[3] += far
        v = np.tile([0.1, 0.0], (5, 1))
        state = state.evolve(q=q, v=v)
        wrench = Wrench(np.zeros((5, 2)), np.zeros(5), np.zeros((5, 2, 2)), np.zeros(5, bool))
        for _ in range(50):
            loc.tick(state)
            loc.step(state, np.zeros((5, 2)), wrench)
        runs.append(loc.belief())
    assert np.array_equal(runs[0].q[0], runs[1].q[0])
    assert np.array_equal(runs[0].trace[0], runs[1].trace[0])
    assert not np.array_equal(runs[0].q[3], runs[1].q[3])


def test_an_obstacle_between_robot_and_beacon_blocks_the_range():
    surfaces = Surfaces.from_scenario(
        [CircleObstacle(kind="circle", center=(0.0, 0.0), radius=1.0)], None
    )
    q = np.array([[-3.0, 0.0], [-3.0, 3.0], [3.0, 0.5]])
    dist, seen = visible(q, np.ones(3, dtype=bool), np.array([[3.0, 0.0]]), 100.0, surfaces)
    assert seen[:, 0].tolist() == [False, True, True]
    assert dist[0, 0] == pytest.approx(6.0)
    _, near = visible(q, np.ones(3, dtype=bool), np.array([[3.0, 0.0]]), 1.0, surfaces)
    assert near[:, 0].tolist() == [False, False, True]  # max_range


BAD = {
    "empty-anchors": ("robots.localisation.anchors=[]", "robots.localisation.anchors"),
    "anchor-not-a-pair": ("robots.localisation.anchors=[[1.0]]", "robots.localisation.anchors"),
    "negative-noise": ("robots.localisation.encoder_std=-0.1", "robots.localisation.encoder_std"),
    "rate-above-control-rate": ("robots.localisation.rate=1000.0", "robots.localisation.rate"),
    "beacon-inside-obstacle": (
        "robots.localisation.anchors=[[0.0, 0.0], [5.0, 5.0]]",
        "robots.localisation.anchors.0",
    ),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_localisation_gives_one_line_and_exit_2(tmp_path, case):
    scenario = _single(
        {"kind": "diffdrive"},
        {"kind": "beacons", "anchors": ANCHORS.tolist(), "rate": 10.0},
        obstacles=[{"kind": "circle", "center": [0.0, 0.0], "radius": 0.5}],
    )
    scenario["control"]["period"] = 0.1  # the control rate: 10 Hz
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(scenario))
    assert cli("check", str(path)).returncode == 0  # the base is valid
    override, key = BAD[case]
    for extra in (["check"], ["run", "--out", str(tmp_path / "o"), "--quiet"]):
        r = cli(extra[0], str(path), "--set", override, *extra[1:])
        assert r.returncode == 2, (extra, r.stderr)
        line = one_error_line(r)
        assert key in line, line


def test_deprecated_self_noise_std_still_runs_the_noisy_kind_with_a_warning(tmp_path):
    base = _single({"kind": "point"}, {"kind": "perfect"}, duration=2.0)
    old = dict(base, sensing={"self_noise_std": 0.05})
    new = _single({"kind": "point"}, {"kind": "noisy", "std": 0.05}, duration=2.0)
    path = tmp_path / "old.yaml"
    path.write_text(yaml.safe_dump(old))
    r = cli("check", str(path))
    assert r.returncode == 0 and "deprecated" in r.stderr, r.stderr
    assert "robots.localisation: noisy, σ = 0.05 m per tick" in r.stdout, r.stdout
    a, b = _run(tmp_path, old, "old"), _run(tmp_path, new, "new")
    assert np.array_equal(a.positions, b.positions)
    c = _run(tmp_path, base, "perfect")
    assert not np.array_equal(a.positions, c.positions)


def test_the_same_scenario_and_seed_give_the_same_estimates_to_the_bit():
    from swarm_pymunk import load_scenario, simulate

    here = Path(__file__).resolve().parents[1] / "scenarios" / "localisation"
    sc = load_scenario(here / "fig4e-beacons.yaml", {"duration": 3.0})
    a, b = simulate(sc), simulate(sc)
    assert np.array_equal(a.estimates, b.estimates)
    assert np.array_equal(a.covariance_traces, b.covariance_traces)
    assert np.array_equal(a.positions, b.positions)
    other = simulate(load_scenario(here / "fig4e-beacons.yaml", {"duration": 3.0, "seed": 1}))
    assert not np.array_equal(a.estimates, other.estimates)
