"""The pymunk loop against an independent ideal double-integrator integration of eq. 3-5."""

import subprocess
import sys

import numpy as np
import pytest
from conftest import star_block_start

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.shapes import boundary_distance, build_shape

R0, A, K = 14.0, 0.2, 5
DELTA, K1, EPS, BAND, K2 = 2.0, 4, 10.0, 5.0, 4
DT, C = 0.01, 1.5
IDEAL = {"kind": "point", "max_speed": None, "wheel_friction": None}  # no drive limits


def star_s_grad(q):
    """s = ‖q‖ − R0 (1 + A cos kθ), written out independently of swarm_pymunk.shapes."""
    x, y = q[:, 0], q[:, 1]
    r = np.sqrt(x * x + y * y)
    th = np.arctan2(y, x)
    s = r - R0 * (1 + A * np.cos(K * th))
    dr_dth = -R0 * A * K * np.sin(K * th)
    gx = x / r + dr_dth * y / r**2
    gy = y / r - dr_dth * x / r**2
    return s, np.stack([gx, gy], axis=1)


def ideal_u(q, v, edges):
    """Eq. 3 with repulsion (eq. 4, hard cutoff) and proximity (eq. 5) by dense pair loops."""
    s, g = star_s_grad(q)
    u = -2 * s[:, None] * g - C * v
    n = len(q)
    for i in range(n):
        for j in range(n):
            if i == j:
                continue
            d = q[i] - q[j]
            r = np.sqrt(d @ d)
            if r < DELTA:
                u[i] += K1 * r ** (-K1 - 2) * d
            if (min(i, j), max(i, j)) in edges and EPS - BAND <= r < EPS:
                u[i] -= K2 * (EPS - r) ** (-K2 - 1) * d / r
    return u


def test_pymunk_loop_matches_ideal_integration_to_1e_6_after_10_s():
    start = np.array(star_block_start(3, 8, 17.5, 1.7))
    n = len(start)
    sc = load_scenario(
        {
            "duration": 10.0,
            "physics": {"dt": DT, "collisions": False},
            "robots": {
                "count": n,
                "mass": 1.7,
                "radius": 0.3,
                "start": {"kind": "positions", "xy": start.tolist()},
            },
            "shape": {"kind": "star", "radius": R0, "amplitude": A, "lobes": K},
            "control": {
                "damping": C,
                "interactions": [
                    {"kind": "repulsion", "range": DELTA, "exponent": K1},
                    {
                        "kind": "proximity",
                        "range": EPS,
                        "band": BAND,
                        "exponent": K2,
                        "graph": "path",
                    },
                ],
            },
            "record": {"every": 0.5},
        }
    )
    result = simulate(sc)
    assert result.status == "completed"
    edges = {(i, i + 1) for i in range(n - 1)}
    q, v = start.copy(), np.zeros_like(start)
    frames = {0: q.copy()}
    steps = round(10.0 / DT)
    for k in range(1, steps + 1):
        u = ideal_u(q, v, edges)
        # Chipmunk's order: positions advance with the old velocity, then velocities take the force
        q = q + v * DT
        v = v + u * DT
        if k % 50 == 0:
            frames[k] = q.copy()
    np.testing.assert_allclose(result.times, np.arange(21) * 0.5, atol=1e-12)
    for idx, k in enumerate(sorted(frames)):
        np.testing.assert_allclose(result.positions[idx], frames[k], atol=1e-6, rtol=0)
    # and the run did something: robots travelled metres and repulsion acted
    assert np.max(np.linalg.norm(result.positions[-1] - start, axis=1)) > 2.0
    assert result.metrics["min_separation"] < DELTA


def test_floor_drag_is_exact_exponential_decay():
    sc = load_scenario(
        {
            "duration": 2.0,
            "physics": {"ground_drag": 0.7},
            "robots": {
                "count": 1,
                "model": IDEAL,  # the floor alone: no drive holding the robot back
                "start": {"kind": "positions", "xy": [[20.0, 0.0]]},
            },
            "shape": {"kind": "circle", "radius": 20.0},
            "events": [{"kind": "kick", "at": 0.0, "robots": [0], "speed": 1.0}],
            "control": {"shape_gain": 1e-9, "damping": 1e-9},
        }
    )
    r = simulate(sc)
    speed = np.linalg.norm(r.velocities[:, 0].astype(float), axis=1)
    # frame k·0.1 s: the kick at t = 0 then exp(−γ t) (plus a negligible control term)
    np.testing.assert_allclose(speed[1:], np.exp(-0.7 * r.times[1:]), rtol=1e-5)


def test_coulomb_floor_friction_stops_a_kicked_robot_at_the_right_distance():
    mu, g, v0 = 0.2, 9.81, 2.0
    sc = load_scenario(
        {
            "duration": 3.0,
            "physics": {"ground_friction": mu, "dt": 0.001},
            "robots": {
                "count": 1,
                "model": IDEAL,
                "start": {"kind": "positions", "xy": [[20.0, 0.0]]},
            },
            "shape": {"kind": "circle", "radius": 20.0},
            "events": [{"kind": "kick", "at": 0.0, "robots": [0], "speed": v0}],
            "control": {"shape_gain": 1e-9, "damping": 1e-9},
        }
    )
    r = simulate(sc)
    travelled = np.linalg.norm(r.positions[-1, 0] - [20.0, 0.0])
    assert travelled == pytest.approx(v0**2 / (2 * mu * g), rel=0.01)
    assert np.linalg.norm(r.velocities[-1, 0]) == 0.0  # stuck, not jittering


def det_scenario():
    return load_scenario(
        {
            "seed": 7,
            "duration": 4.0,
            "robots": {
                "count": 25,
                "radius": {"mean": 0.3, "spread": 0.05},
                "mass": {"mean": 1.0, "spread": 0.3},
                "start": {"kind": "uniform", "box": [15, -8, 25, 8]},
            },
            "shape": {"kind": "star", "radius": 14},
            "sensing": {"noise_std": 0.02, "dropout": 0.1},
            "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
            "events": [
                {"kind": "kick", "at": 1.0, "speed": 0.5},
                {"kind": "remove_robots", "at": 2.0, "count": 3},
            ],
        }
    )


def test_determinism_same_seed_bit_identical_in_process_and_in_another_process(tmp_path):
    a, b = simulate(det_scenario()), simulate(det_scenario())
    assert a.positions.tobytes() == b.positions.tobytes()
    assert a.velocities.tobytes() == b.velocities.tobytes()
    code = (
        "import sys; sys.path.insert(0, {tests!r});"
        "from test_physics_loop import det_scenario; from swarm_pymunk import simulate;"
        "simulate(det_scenario()).save({out!r})"
    ).format(tests=str(__import__("pathlib").Path(__file__).parent), out=str(tmp_path / "r"))
    subprocess.run([sys.executable, "-c", code], check=True)
    from swarm_pymunk import Result

    c = Result.load(tmp_path / "r")
    assert c.positions.tobytes() == a.positions.tobytes()
    assert c.alive.tolist() == a.alive.tolist()
    other = simulate(load_scenario(det_scenario().model_dump(), {"seed": 8}))
    assert other.positions.tobytes() != a.positions.tobytes()


def test_removed_robots_leave_nan_and_the_rest_carry_on():
    r = simulate(det_scenario())
    removed = [e for e in r.events if e["kind"] == "remove_robots"][0]["robots"]
    assert len(removed) == 3
    after = r.times > 2.0
    assert np.isnan(r.positions[after][:, removed]).all()
    assert not r.alive[after][:, removed].any()
    assert r.metrics["n_alive"] == 22
    assert np.isfinite(r.positions[-1][r.alive[-1]]).all()


def test_mass_mismatch_changes_transient_not_final_formation():
    from scipy.spatial.distance import directed_hausdorff

    from swarm_pymunk.results.metrics import min_pair_distance

    def run(mass):
        return simulate(
            load_scenario(
                {
                    "duration": 60,
                    "robots": {
                        "count": 30,
                        "mass": mass,
                        "nominal_mass": 1.0,
                        # the paper's double integrator: a = (m_nominal / m) u exactly (a real
                        # drive's top speed and traction hide most of the mismatch: see
                        # tests/test_physics_scenarios.py)
                        "model": IDEAL,
                        "start": {"kind": "ring", "radius": 19, "jitter": 2.0},
                    },
                    "shape": {"kind": "star", "radius": 14},
                    "control": {
                        "damping": 2.0,
                        "interactions": [{"kind": "repulsion", "range": 2.0}],
                    },
                }
            )
        )

    a, b = run(1.0), run(2.0)  # true mass = nominal, and twice the nominal
    assert np.abs(a.positions[10] - b.positions[10]).max() > 0.5  # the transient differs
    shape = build_shape(a.scenario.shape)
    for r in (a, b):
        assert boundary_distance(shape, r.final_positions).max() < 1e-3
        assert min_pair_distance(r.final_positions) >= 2.0 - 1e-3  # spread to δ apart
    fa, fb = a.final_positions, b.final_positions
    hausdorff = max(directed_hausdorff(fa, fb)[0], directed_hausdorff(fb, fa)[0])
    assert hausdorff < 1.0  # every robot of one formation has a counterpart within δ/2
