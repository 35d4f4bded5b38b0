"""The paper's propositions as tests, on 20-40 ideal point robots (contact off)."""

import numpy as np
from conftest import star_block_start

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.results.metrics import min_pair_distance
from swarm_pymunk.shapes import boundary_distance, build_shape

STAR = {"kind": "star", "radius": 14, "amplitude": 0.2, "lobes": 5}


def scenario(**over):
    base = {
        "duration": 40,
        "physics": {"collisions": False},
        "robots": {
            "count": 30,
            "radius": 0.3,
            "start": {"kind": "ring", "radius": 19, "jitter": 2},
        },
        "shape": STAR,
        "control": {"damping": 2.0},
    }
    base.update(over)
    return load_scenario(base)


def test_prop_5_4_no_interaction_all_robots_reach_the_star():
    r = simulate(scenario())
    assert r.status == "completed"
    d = boundary_distance(build_shape(r.scenario.shape), r.final_positions)
    assert d.max() < 1e-3
    assert r.metrics["converged_time"] is not None
    # φ_S decays to zero
    assert r.series["phi_S"][-1] < 1e-6 * r.series["phi_S"][0]


def test_prop_5_5_repulsion_only_all_on_boundary_and_separated():
    sc = scenario(
        duration=60, control={"damping": 2.0, "interactions": [{"kind": "repulsion", "range": 2.0}]}
    )
    r = simulate(sc)
    assert r.status == "completed"
    d = boundary_distance(build_shape(sc.shape), r.final_positions)
    assert d.max() < sc.metrics.tolerance
    assert r.metrics["min_separation"] > 2 * 0.3
    # repulsion was active during the run (pairs came within δ) and separated them at the end
    assert r.metrics["min_separation"] < 2.0
    assert min_pair_distance(r.final_positions) >= 2.0 - 1e-3


def test_prop_5_6_convex_shape_tree_graph_on_boundary_with_edges_below_epsilon():
    sc = scenario(
        duration=60,
        shape={"kind": "circle", "radius": 8.0},
        robots={
            "count": 30,
            "radius": 0.3,
            "start": {"kind": "cluster", "center": [0.5, 0.3], "spacing": 1.0},
        },
        control={
            "damping": 2.0,
            "interactions": [{"kind": "proximity", "range": 10.0, "graph": "tree"}],
        },
    )
    r = simulate(sc)
    assert r.status == "completed"
    assert len(r.edges) == 29  # a spanning tree of 30 robots
    d = boundary_distance(build_shape(sc.shape), r.final_positions)
    assert d.max() < sc.metrics.tolerance
    assert r.metrics["edges_kept"] == 1.0
    assert r.metrics["max_edge_length"] < 10.0
    lengths = np.linalg.norm(r.positions[:, r.edges[:, 0]] - r.positions[:, r.edges[:, 1]], axis=2)
    assert lengths.max() < 10.0  # never broken at any frame


def energy_run(dt):
    sc = scenario(
        duration=20,
        physics={"collisions": False, "dt": dt},
        robots={
            "count": 30,
            "radius": 0.3,
            "start": {"kind": "positions", "xy": star_block_start(3, 10)},
        },
        control={
            "damping": 1.0,
            "interactions": [
                {"kind": "repulsion", "range": 2.0, "cutoff": "smooth"},
                {"kind": "proximity", "range": 10.0, "graph": "path", "cutoff": "smooth"},
            ],
        },
    )
    return simulate(sc)


def test_prop_5_2_energy_non_increasing_within_integration_error():
    coarse, fine = energy_run(0.01), energy_run(0.0025)
    for r in (coarse, fine):
        assert r.status == "completed"
        e = r.series["energy"]
        assert e[-1] < 0.05 * e[0]  # E decays
    rise_coarse = coarse.metrics["energy_increase_max"]
    rise_fine = fine.metrics["energy_increase_max"]
    e0 = coarse.series["energy"][0]
    # the only rises are Euler's O(dt) error: small, and shrinking at least linearly with dt
    assert rise_coarse < 2e-3 * e0
    assert rise_fine < rise_coarse / 3.5


def test_hard_cutoff_energy_jumps_are_the_cutoff_not_the_integrator():
    # with the paper's hard cutoff E jumps by δ^-k1 when an edge appears; smooth removes it
    hard = scenario(
        duration=10,
        control={"damping": 2.0, "interactions": [{"kind": "repulsion", "range": 2.0}]},
        physics={"collisions": False, "dt": 0.0025},
    )
    smooth = scenario(
        duration=10,
        control={
            "damping": 2.0,
            "interactions": [{"kind": "repulsion", "range": 2.0, "cutoff": "smooth"}],
        },
        physics={"collisions": False, "dt": 0.0025},
    )
    rh, rs = simulate(hard), simulate(smooth)
    jump = 2.0**-4  # g(δ) with δ = 2, k1 = 4: what one new edge adds to E
    assert rh.metrics["energy_increase_max"] > 0.9 * jump
    assert rs.metrics["energy_increase_max"] < 1e-3 * jump
