"""max_penetration by hand and against Chipmunk's own contact distances."""

import numpy as np
import pytest
from overlap import deepest_overlap, max_penetration

from swarm_pymunk import load_scenario
from swarm_pymunk.engine.world import World
from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.run.physical import world_records

NAN = float("nan")


def scenario(xy, obstacles=(), arena=None, radius=0.3, collisions=True):
    return load_scenario(
        {
            "physics": {"collisions": collisions},
            "robots": {
                "count": len(xy),
                "radius": radius,
                "start": {"kind": "positions", "xy": [list(p) for p in xy]},
            },
            "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 3.0},
            "obstacles": list(obstacles),
            "arena": arena,
        }
    )


def test_hand_cases_between_robots():
    r = np.full(3, 0.3)
    assert max_penetration(np.array([[0, 0], [0.5, 0], [5, 5]], float), r) == pytest.approx(0.1)
    assert max_penetration(np.array([[0, 0], [0.6, 0], [5, 5]], float), r) == 0.0
    mixed = np.array([0.3, 0.2, 0.3])
    q = np.array([[0, 0], [0.45, 0], [0.0, 0.5]], float)
    over = deepest_overlap(q, mixed)
    assert over.depth == pytest.approx(0.1) and {over.robot, over.other} == {0, 2}
    q[2] = [NAN, NAN]  # a removed robot does not count
    assert max_penetration(q, mixed) == pytest.approx(0.05)
    assert deepest_overlap(np.full((2, 2), NAN), r[:2]).depth == 0.0


def test_hand_cases_against_walls_and_obstacles():
    sc = scenario(
        [[0, 0]],
        obstacles=[
            {"kind": "circle", "center": [5.0, 5.0], "radius": 1.0},
            {"kind": "box", "center": [-5.0, 5.0], "size": [2.0, 2.0]},
        ],
        arena={"kind": "walls", "box": [-8, -8, 8, 8]},
    )
    surfaces = Surfaces.from_scenario(sc.obstacles, sc.arena)
    r = np.array([0.3])
    assert max_penetration(np.array([[-7.8, 0.0]]), r, surfaces) == pytest.approx(0.1)  # wall
    over = deepest_overlap(np.array([[5.0, 6.2]]), r, surfaces)  # disc, from above
    assert over.depth == pytest.approx(0.1) and over.surface == 0 and over.other == -1
    assert max_penetration(np.array([[-5.0, 5.5]]), r, surfaces) == pytest.approx(0.8)  # inside
    assert max_penetration(np.array([[0.0, 0.0]]), r, surfaces) == 0.0
    both = np.array([[-7.9, 0.0], [2.0, 2.0], [2.3, 2.0]])  # wall: 0.2, the pair: 0.3
    assert deepest_overlap(both, np.full(3, 0.3), surfaces).other == 2


def overlapping_world(collisions=True):
    xy = [[0.0, 0.0], [0.52, 0.0], [0.2, 0.5], [3.0, 3.0], [-7.85, 1.0], [4.1, -4.0]]
    sc = scenario(
        xy,
        obstacles=[{"kind": "segment", "a": [4.0, -6.0], "b": [4.0, -2.0], "radius": 0.2}],
        arena={"kind": "walls", "box": [-8, -8, 8, 8]},
        collisions=collisions,
    )
    n = len(xy)
    ones = np.ones(n)
    start = np.array(xy)
    world = World(*world_records(sc, start, 0.3 * ones, ones, 0.5 * ones, 0 * ones))
    return world, start, Surfaces.from_scenario(sc.obstacles, sc.arena)


def test_agrees_with_chipmunk_contact_distances():
    """One step from rest: Chipmunk collides the very positions the geometry measures."""
    world, start, surfaces = overlapping_world()
    world.step()
    q, v = np.zeros_like(start), np.zeros_like(start)
    world.read_state(q, v)
    assert np.array_equal(q, start)  # positions moved with the old (zero) velocities
    expect = max_penetration(q, world.radii, surfaces)
    assert expect == pytest.approx(0.4)  # the segment: 0.3 + 0.2 − 0.1
    assert world.contact_depth() == pytest.approx(expect, abs=1e-9)
    robots_only = max_penetration(q, world.radii)
    assert robots_only == pytest.approx(0.6 - 0.52)


def test_agrees_with_chipmunk_while_the_solver_pushes_them_apart():
    world, start, surfaces = overlapping_world()
    q, v = np.zeros_like(start), np.zeros_like(start)
    depths = []
    for _ in range(30):
        world.write_forces(-2.0 * start)  # everybody pushed towards the origin
        world.step()
        world.read_state(q, v)
        depths.append(max_penetration(q, world.radii, surfaces))
        assert world.contact_depth() == pytest.approx(depths[-1], abs=1e-9)
    assert depths[-1] < depths[0]  # Chipmunk corrects the overlaps over the steps


def test_without_robot_collisions_chipmunk_sees_only_obstacle_contacts():
    world, start, surfaces = overlapping_world(collisions=False)
    world.step()
    only_surfaces = deepest_overlap(start, world.radii, surfaces)
    assert only_surfaces.surface >= 0
    assert world.contact_depth() == pytest.approx(0.4, abs=1e-9)


def test_robots_that_cannot_touch_anything_make_no_arbiters():
    """Without robot collisions, obstacles or walls, World skips the arbiter read: Chipmunk
    has none to give (checked by asking it anyway), so its answer is the same 0."""
    from swarm_pymunk.engine.world import contact_depth

    xy = [[0.0, 0.0], [0.52, 0.0], [0.2, 0.5]]
    sc = scenario(xy, collisions=False)
    ones = np.ones(len(xy))
    world = World(*world_records(sc, np.array(xy), 0.3 * ones, ones, 0.5 * ones, 0 * ones))
    world.step()
    assert max_penetration(np.array(xy), world.radii) > 0.05  # the bodies do overlap
    assert contact_depth(world.space) == 0.0 and world.contact_depth() == 0.0
    colliding = World(
        *world_records(scenario(xy), np.array(xy), 0.3 * ones, ones, 0.5 * ones, 0 * ones)
    )
    colliding.step()
    assert colliding.contact_depth() > 0.05
