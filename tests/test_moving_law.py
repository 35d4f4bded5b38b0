"""Eq. 3 on a moving boundary, with and without feed-forward, against independent references.

* Galilean invariance: a translating shape with feed-forward and robots started with the
  frame's velocity is the static run shifted by the offset (contacts are frame-invariant);
* rotation: a star turning at 0.05 rad/s with feed-forward stays converged, measured against
  a dense sampling of the exact turned star (not the code's own distance);
* without feed-forward a robot trails a translating circle by c|V| / (2 k_s)
  (docs/moving.md derives it).
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.run.sim import simulate
from swarm_pymunk.schema.scenario import Scenario

IDEAL = {"kind": "point", "max_speed": None, "wheel_friction": None}


def galilean(velocity):
    """30 ideal point robots with short repulsion crowding a circle too small for them all
    (so that they touch), moving with v."""
    motion = {"motion": {"kind": "linear", "velocity": list(velocity)}} if any(velocity) else {}
    return Scenario.model_validate(
        {
            "name": "galilean",
            "seed": 3,
            "duration": 30.0,
            # Chipmunk solves contacts by iterations in the order its broad phase finds the
            # pairs, which depends on where the bodies are; 100 iterations converge the
            # solve so that the order no longer shows (10: 7e-4 m after 30 s; 100: 1e-8 m)
            "physics": {"collisions": True, "iterations": 100, "ground_friction": 0.0},
            "control": {
                "feedforward": True,
                "interactions": [{"kind": "repulsion", "range": 0.5, "exponent": 4}],
            },
            "robots": {
                "count": 30,
                "radius": 0.3,
                "start": {"kind": "uniform", "box": [-3.0, -3.0, 3.0, 3.0]},
                "model": IDEAL,
                "velocity": list(velocity),
            },
            "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 2.0, **motion},
            "record": {"every": 1.0},
        }
    )


def test_a_translating_shape_with_feedforward_is_the_static_run_shifted():
    v = np.array([0.5, 0.2])
    static, moving = simulate(galilean((0.0, 0.0))), simulate(galilean(tuple(v)))
    assert static.status == moving.status == "completed"
    assert static.metrics["contacts"] > 0  # the robots touched: contacts are in the test
    assert moving.metrics["contacts"] == static.metrics["contacts"]
    shift = moving.times[:, None, None] * v[None, None, :]
    gap = np.abs(moving.positions - shift - static.positions).max()
    assert moving.times[-1] == 30.0 and gap <= 1e-6
    assert np.allclose(moving.series["shape_x"], 0.5 * moving.times)
    assert np.allclose(moving.series["shape_y"], 0.2 * moving.times)


def star(omega, feedforward=True, duration=40.0):
    """16 ideal point robots with contacts and repulsion onto a 5-lobed star of radius 5."""
    motion = {"motion": {"kind": "linear", "angular_velocity": omega}} if omega else {}
    return Scenario.model_validate(
        {
            "name": "turning-star",
            "seed": 2,
            "duration": duration,
            "control": {
                "feedforward": feedforward,
                "interactions": [{"kind": "repulsion", "range": 1.2, "exponent": 4}],
            },
            "robots": {
                "count": 16,
                "radius": 0.2,
                "start": {"kind": "uniform", "box": [-2.0, -2.0, 2.0, 2.0]},
                "model": IDEAL,
            },
            "shape": {"kind": "star", "radius": 5.0, "amplitude": 0.2, "lobes": 5, **motion},
            "record": {"every": 0.5},
            "metrics": {"tolerance": 0.05, "speed_tolerance": 0.02},
        }
    )


def turned_star_distance(q, angle, samples=200_000):
    """Distance from q (N, 2) to R(angle) ∂S of the star, brute force on a dense sampling."""
    phi = np.linspace(0.0, 2 * np.pi, samples, endpoint=False)
    r = 5.0 * (1 + 0.2 * np.cos(5 * phi))
    x, y = r * np.cos(phi + angle), r * np.sin(phi + angle)
    out = np.empty(len(q))
    for i, (a, b) in enumerate(q):
        out[i] = np.sqrt(np.min((x - a) ** 2 + (y - b) ** 2))
    return out


def test_a_turning_star_with_feedforward_stays_converged():
    static = simulate(star(0.0))
    converged = static.metrics["converged_time"]
    assert converged is not None and converged < 25.0
    turning = simulate(star(0.05, duration=converged + 15.0))
    assert turning.status == "completed"
    late = np.flatnonzero(turning.times >= converged + 10.0)
    assert len(late) >= 10
    for k in late:
        d = turned_star_distance(turning.positions[k], 0.05 * turning.times[k])
        assert d.max() < 0.05, (turning.times[k], d.max())
    assert np.allclose(turning.series["shape_angle"], 0.05 * turning.times)


def test_a_turning_star_without_feedforward_lags():
    """The same star without feed-forward: the paper's law leaves robots off the moving ∂S."""
    turning = simulate(star(0.05, feedforward=False, duration=35.0))
    last = turning.positions[-1]
    assert turned_star_distance(last, 0.05 * turning.times[-1]).max() > 0.05
    assert turning.series["tracking_lag"][-1] > 0.0


def test_without_feedforward_a_robot_trails_a_translating_circle_by_c_v_over_2k():
    """Steady state: the robot moves with V, so −2 k s ∇s = c V; ∇s is the unit normal of the
    circle's signed distance, so it sits on the trailing side at s = c|V| / (2k)."""
    v, c, k, centre, radius = np.array([0.3, 0.1]), 1.5, 2.0, np.array([1.0, 0.0]), 3.0
    sc = Scenario.model_validate(
        {
            "name": "lag",
            "seed": 1,
            "duration": 150.0,
            "physics": {"collisions": False},
            "control": {"damping": c, "shape_gain": k},
            "robots": {
                "count": 6,
                "radius": 0.2,
                "start": {"kind": "uniform", "box": [-2, -2, 2, 2]},
            },
            "shape": {
                "kind": "circle",
                "center": centre.tolist(),
                "radius": radius,
                "motion": {"kind": "linear", "velocity": v.tolist()},
            },
            "record": {"every": 1.0},
        }
    )
    result = simulate(sc)
    expected = c * np.hypot(*v) / (2 * k)
    rel = result.positions[-1] - (centre + v * result.times[-1])
    behind = np.hypot(*rel.T) - radius
    assert np.all(np.abs(behind - expected) < 0.05 * expected)
    direction = rel / np.hypot(*rel.T)[:, None]
    assert np.allclose(direction, -v / np.hypot(*v), atol=1e-3)  # on the trailing side
    assert abs(result.series["tracking_lag"][-1] - expected) < 0.05 * expected
    assert abs(result.metrics["boundary_error_max"] - expected) < 0.05 * expected


def test_a_moving_run_is_deterministic_and_its_backends_agree():
    """The same moving scenario and seed twice: bit-identical; the numpy reference: equal up
    to rounding (feed-forward, a turning and growing target, a moving sensed obstacle)."""
    spec = star(0.05, duration=6.0).model_dump(mode="json")
    spec["shape"]["motion"]["scale_rate"] = 0.01
    spec["control"]["interactions"].append({"kind": "obstacle", "range": 0.8})
    spec["obstacles"] = [
        {
            "kind": "circle",
            "center": [0.0, 4.0],
            "radius": 0.4,
            "motion": {"kind": "linear", "velocity": [0.1, -0.2]},
        }
    ]
    a, b = (simulate(Scenario.model_validate(spec)) for _ in range(2))
    assert a.status == "completed" and np.array_equal(a.positions, b.positions)
    spec["control"]["backend"] = "numpy"
    c = simulate(Scenario.model_validate(spec))
    assert np.allclose(a.positions, c.positions, atol=1e-9)
