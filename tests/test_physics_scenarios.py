"""Each shipped scenarios/physics/ file shows the physical effect its comment names.

Every test runs the scenario as the regression suite does (full length; the run is shared
through `run_scenario`'s cache) and a counterpart without the effect — the ideal points, no
floor friction, equal masses, no obstacles, no failures, a grippy floor, no obstacle
sensing, the point model — and asserts that the outcome differs by more than a stated
amount, in the direction the comment says. Each also checks that contact held (deepest
overlap within 2 % of the smallest diameter).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.spatial.distance import directed_hausdorff
from scipy.stats import spearmanr

from swarm_pymunk.results.metrics import nearest_neighbour_distances
from swarm_pymunk.shapes import boundary_distance, build_shape

PHYSICS = Path(__file__).resolve().parents[1] / "scenarios" / "physics"
IDEAL_POINTS = {"physics.collisions": False}


def held(result):
    """Contact held: no overlap deeper than 2 % of the smallest diameter, no warning."""
    limit = 0.04 * float(np.min(result.radii))
    assert result.ok, result.reason
    assert result.metrics["max_penetration"] <= limit, result.metrics["max_penetration"]
    assert not result.warnings, result.warnings
    return result


def final_distance(result):
    """(M,) distances of the final living robots to the final target's ∂S, m."""
    return boundary_distance(build_shape(result.scenario.shape), result.final_positions)


def reach_time(result, fraction, within):
    """First frame time when `fraction` of the robots are within `within` m of ∂S, or inf."""
    shape = build_shape(result.scenario.shape)
    frac = np.array([np.mean(boundary_distance(shape, q) < within) for q in result.positions])
    hit = np.flatnonzero(frac >= fraction)
    return float(result.times[hit[0]]) if len(hit) else float("inf")


def test_bunching_bodies_pile_up_where_ideal_points_overlap(run_scenario):
    bodies = held(run_scenario(PHYSICS / "bunching.yaml"))
    points = run_scenario(PHYSICS / "bunching.yaml", IDEAL_POINTS)
    assert bodies.metrics["min_separation"] > 2 * 0.3 - 0.01  # never deeper than 1 cm
    assert points.metrics["min_separation"] < 0.1  # points sit on top of each other
    assert bodies.metrics["contacts_robot_robot"] > 100
    assert points.metrics["on_boundary_fraction"] == 1.0
    assert bodies.metrics["on_boundary_fraction"] < 0.5  # layers off ∂S


def test_dense_crowd_above_n_max_touches_and_contact_holds(run_scenario):
    bodies = held(run_scenario(PHYSICS / "dense-crowd.yaml"))
    points = run_scenario(PHYSICS / "dense-crowd.yaml", IDEAL_POINTS)
    assert bodies.n_robots == 500 and bodies.metrics["contacts_robot_robot"] > 1000
    assert points.metrics["on_boundary_fraction"] > 0.99
    assert bodies.metrics["on_boundary_fraction"] < 157 / 500  # at most one layer fits ∂S
    assert bodies.metrics["min_separation"] > 0.4 - 0.008


@pytest.mark.parametrize(
    "start,interactions",
    [
        ({"kind": "uniform", "box": [-12.0, -12.0, 12.0, 12.0]}, []),
        (
            {"kind": "uniform", "box": [-12.0, -12.0, 12.0, 12.0]},
            [{"kind": "repulsion", "range": 0.6, "cutoff": "smooth", "gain": 0.001}],
        ),
        (
            {"kind": "cluster", "center": [0.25, 0.15], "spacing": 0.5},
            [{"kind": "repulsion", "range": 2.0}],
        ),
    ],
)
def test_other_dense_500_runs_hold_contact_under_the_defaults(run_scenario, start, interactions):
    """500 robots of r = 0.2 m, N > N_max, no setting but the start and the interactions."""
    result = run_scenario(
        {
            "duration": 40.0,
            "robots": {"count": 500, "radius": 0.2, "start": start},
            "shape": {"kind": "circle", "radius": 10.0},
            "control": {"interactions": interactions},
        }
    )
    held(result)
    if not interactions:
        assert result.metrics["contacts_robot_robot"] > 1000  # they did touch


def test_floor_friction_holds_robots_short_of_the_boundary(run_scenario):
    rough = held(run_scenario(PHYSICS / "floor-friction.yaml"))
    smooth = run_scenario(PHYSICS / "floor-friction.yaml", {"physics.ground_friction": 0.0})
    assert smooth.metrics["on_boundary_fraction"] == 1.0
    assert smooth.metrics["boundary_error_mean"] < 0.01
    assert rough.metrics["on_boundary_fraction"] < 0.75
    assert rough.metrics["boundary_error_mean"] > 0.05
    assert rough.series["max_speed"][-1] < 1e-9  # stuck to the floor, not still arriving


def test_mass_mismatch_under_floor_friction_holds_heavy_robots_further_out(run_scenario):
    mixed = held(run_scenario(PHYSICS / "mass-spread.yaml"))
    equal = run_scenario(PHYSICS / "mass-spread.yaml", {"robots.mass": 1.0})
    assert mixed.scenario.robots.nominal_mass == 1.0
    assert mixed.masses.min() < 0.8 and mixed.masses.max() > 3.0
    rho = spearmanr(final_distance(mixed), mixed.masses)[0]
    assert rho > 0.3, rho  # the heavier, the further from ∂S
    gap = mixed.metrics["boundary_error_mean"] - equal.metrics["boundary_error_mean"]
    assert gap > 0.05, gap


def test_failures_leave_survivors_spread_wider(run_scenario):
    failed = held(run_scenario(PHYSICS / "failures.yaml"))
    intact = run_scenario(PHYSICS / "failures.yaml", {"events": []})
    assert failed.metrics["n_alive"] == 20 and intact.metrics["n_alive"] == 30
    wide = nearest_neighbour_distances(failed.final_positions).mean()
    narrow = nearest_neighbour_distances(intact.final_positions).mean()
    assert wide - narrow > 0.5, (wide, narrow)


def test_unsensed_obstacles_are_hit_and_pin_robots(run_scenario):
    with_obstacles = held(run_scenario(PHYSICS / "obstacles.yaml"))
    without = run_scenario(PHYSICS / "obstacles.yaml", {"obstacles": []})
    assert without.metrics["on_boundary_fraction"] == 1.0
    assert with_obstacles.metrics["contacts_robot_obstacle"] >= 20
    assert with_obstacles.metrics["on_boundary_fraction"] < 0.95
    assert with_obstacles.metrics["boundary_error_max"] > 1.0  # someone is held well off ∂S


def test_a_narrow_passage_delays_the_swarm(run_scenario):
    door = held(run_scenario(PHYSICS / "passage.yaml"))
    open_floor = run_scenario(PHYSICS / "passage.yaml", {"obstacles": []})
    late, early = reach_time(door, 0.9, 0.5), reach_time(open_floor, 0.9, 0.5)
    assert np.isfinite(late) and late - early > 10.0, (late, early)


def lateral_speed(result):
    """(T, N) sideways speed |v · n(θ)| of the bodies, m/s."""
    v = result.velocities.astype(float)
    th = result.headings.astype(float)
    return np.abs(-v[..., 0] * np.sin(th) + v[..., 1] * np.cos(th))


def test_diffdrive_robots_skid_on_a_slippery_floor(run_scenario):
    slippery = held(run_scenario(PHYSICS / "traction.yaml"))
    grippy = run_scenario(PHYSICS / "traction.yaml", {"robots.model.wheel_friction": 0.8})
    assert np.nanmax(lateral_speed(slippery)) > 0.2  # sliding sideways
    assert np.nanmax(lateral_speed(grippy)) < 0.05  # the wheels hold
    for r in (slippery, grippy):
        assert r.metrics["on_boundary_fraction"] == 1.0  # both get there in the end
    assert slippery.metrics["converged_time"] - grippy.metrics["converged_time"] > 10.0


def test_sensed_wall_is_slid_around_where_an_unsensed_one_pins(run_scenario):
    sensed = held(run_scenario(PHYSICS / "wall.yaml"))
    blind = run_scenario(
        PHYSICS / "wall.yaml",
        {"control.interactions": [{"kind": "repulsion", "range": 0.7, "cutoff": "smooth"}]},
    )
    assert sensed.metrics["on_boundary_fraction"] >= 0.95
    assert sensed.metrics["contacts_robot_obstacle"] == 0  # the push kept them off the wall
    assert blind.metrics["on_boundary_fraction"] <= 0.25
    assert blind.metrics["contacts_robot_obstacle"] > 0
    shape = build_shape(blind.scenario.shape)
    pinned = boundary_distance(shape, blind.final_positions) > 1.0
    stuck_since = np.flatnonzero(np.abs(blind.times - 100.0) < 1e-9)[0]  # half the run
    moved = np.linalg.norm(blind.positions[-1] - blind.positions[stuck_since], axis=1)
    assert pinned.sum() >= 15 and np.all(moved[pinned] < 0.05)  # held, not slowly arriving


@pytest.mark.parametrize("fig", ["fig4c-star-repulsion", "fig4e-star-both"])
def test_diffdrive_robots_reproduce_the_point_model_formation(run_scenario, fig):
    """Done-when of issue 13: diff-drive robots form fig4c's and fig4e's formations."""
    kind = fig.split("-")[0]
    dd = held(run_scenario(PHYSICS / f"{kind}-diffdrive.yaml"))
    point = run_scenario(PHYSICS.parent / "paper" / f"{fig}.yaml", {"duration": dd.times[-1]})
    tol = dd.scenario.metrics.tolerance
    offset = dd.scenario.robots.model.offset
    for r in (dd, point):
        assert r.metrics["on_boundary_fraction"] == 1.0
        assert r.metrics["boundary_error_max"] < tol
    # the offset point is on ∂S; the body centre sits up to the offset behind it
    assert dd.metrics["boundary_error_max"] <= offset + 1e-3
    delta = dd.scenario.control.repulsion.range
    nn_dd = nearest_neighbour_distances(dd.final_positions)
    nn_pt = nearest_neighbour_distances(point.final_positions)
    assert nn_pt.min() > delta - 1e-2 and nn_dd.min() > delta - 2 * offset - 1e-2
    assert nn_dd.mean() == pytest.approx(nn_pt.mean(), rel=0.05)
    fa, fb = dd.final_positions, point.final_positions
    hausdorff = max(directed_hausdorff(fa, fb)[0], directed_hausdorff(fb, fa)[0])
    assert hausdorff < 1.5 * delta  # the same stretch of ∂S, spread the same way
    # slower robots: formed later (top speed 0.22 m/s against metres per second)
    assert dd.metrics["converged_time"] - point.metrics["converged_time"] > 10.0
    assert dd.metrics["contacts_robot_robot"] == 0
    if dd.scenario.control.proximity is not None:  # fig4e: no G_d edge ever reached ε
        eps = dd.scenario.control.proximity.range
        e = np.asarray(dd.edges)
        lengths = np.linalg.norm(dd.positions[:, e[:, 0]] - dd.positions[:, e[:, 1]], axis=2)
        assert lengths.max() < eps and dd.metrics["edges_kept"] == 1.0
