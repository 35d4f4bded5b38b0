"""Sensed obstacles: distances and nearest points by hand and against pymunk, the law by
finite differences, locality, and the compiled twin against the numpy reference."""

import math
import warnings

import numpy as np
import pymunk
import pytest

from swarm_pymunk import ScenarioWarning, load_scenario
from swarm_pymunk.engine.world import static_shape
from swarm_pymunk.laws import obstacle_kernels as nb
from swarm_pymunk.laws import obstacles as ob
from swarm_pymunk.run.physical import obstacle_static, wall_statics

OBSTACLES = [
    {"kind": "circle", "center": [3.0, 2.0], "radius": 1.5},
    {"kind": "segment", "a": [-4.0, -3.0], "b": [-1.0, -4.0], "radius": 0.2},
    {"kind": "box", "center": [-3.0, 3.0], "size": [2.0, 1.0], "angle": 0.6},
    {"kind": "polygon", "points": [[2.0, -2.0], [5.0, -3.0], [4.0, -5.0], [3.5, -3.0]]},
]
ARENA = {"kind": "walls", "box": [-7.0, -7.0, 7.0, 6.0]}


def scenario(obstacles=OBSTACLES, arena=ARENA, interaction=None):
    sc = {
        "robots": {"count": 1, "start": {"kind": "positions", "xy": [[0.0, 0.0]]}},
        "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 2.0},
        "obstacles": obstacles,
        "arena": arena,
        "control": {"interactions": [interaction or {"kind": "obstacle", "range": 1.5}]},
    }
    with warnings.catch_warnings():  # the loop does not use the obstacle interaction yet
        warnings.simplefilter("ignore", ScenarioWarning)
        return load_scenario(sc)


def close(a, b):
    return np.allclose(a, b, rtol=1e-12, atol=1e-12)


def surfaces_of(sc):
    return ob.Surfaces.from_scenario(sc.obstacles, sc.arena)


def free_points(sc, n, seed=0):
    """Random points inside the arena (some inside obstacles: d < 0 there)."""
    x0, y0, x1, y1 = sc.arena.box
    rng = np.random.default_rng(seed)
    return np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)])


def test_hand_values_for_each_geometry():
    q = np.array([[3.0, 0.0], [0.5, 0.0]])
    d, n = ob.circle_distance(q, np.array([0.0, 0.0]), 1.0)
    assert d == pytest.approx([2.0, -0.5]) and close(n, [[1, 0], [1, 0]])
    q = np.array([[1.0, 1.0], [3.0, 0.0], [-1.0, -1.0]])
    d, n = ob.segment_distance(q, np.array([0.0, 0.0]), np.array([2.0, 0.0]), 0.1)
    assert d == pytest.approx([0.9, 0.9, math.sqrt(2) - 0.1])
    assert close(n, [[0, 1], [1, 0], [-math.sqrt(0.5), -math.sqrt(0.5)]])
    box = ob.box_corners((0.0, 0.0), (2.0, 1.0), 0.0)
    q = np.array([[2.0, 0.0], [2.0, 1.5], [0.8, 0.0], [0.0, -0.3]])
    d, n = ob.polygon_distance(q, box)
    assert d == pytest.approx([1.0, math.sqrt(2), -0.2, -0.2])
    assert close(n, [[1, 0], [math.sqrt(0.5), math.sqrt(0.5)], [1, 0], [0, -1]])
    turned = ob.box_corners((0.0, 0.0), (2.0, 1.0), math.pi / 2)  # now 1 wide, 2 tall
    d, n = ob.polygon_distance(np.array([[0.0, 2.0], [1.0, 0.0]]), turned)
    assert d == pytest.approx([1.0, 0.5]) and close(n, [[0, 1], [1, 0]])
    hull = ob.convex_hull(np.array([[0.0, 0.0], [2.0, 0.0], [1.0, 0.2], [1.0, 2.0]]))
    assert len(hull) == 3  # the interior point is dropped, as pymunk's Poly does
    walls = ob.Surfaces.from_scenario([], scenario().arena)
    d, n = ob.signed_distances(walls, np.array([[4.0, 0.0]]))
    assert d[0] == pytest.approx([11.0, 3.0, 7.0, 6.0])  # x0, x1, y0, y1 faces
    assert close(n[0], [[1, 0], [-1, 0], [0, 1], [0, -1]])


def test_distances_and_normals_agree_with_pymunk_point_queries():
    """pymunk's own signed distance and gradient for the very shapes world.py builds."""
    sc = scenario()
    surfaces = surfaces_of(sc)
    space = pymunk.Space()
    by_kind = {"circle": [], "segment": [], "poly": []}
    for spec in sc.obstacles:
        shape = static_shape(obstacle_static(spec), space.static_body)
        by_kind["poly" if spec.kind in ("box", "polygon") else spec.kind].append(shape)
    walls = [static_shape(s, space.static_body) for s in wall_statics(sc.arena)]  # y0, x1, y1, x0
    shapes = by_kind["circle"] + by_kind["segment"] + by_kind["poly"]
    shapes += [walls[3], walls[1], walls[0], walls[2]]
    space.add(*shapes)  # Chipmunk caches the shapes' world geometry when they are added
    assert len(shapes) == surfaces.count
    q = free_points(sc, 300)
    d, normal = ob.signed_distances(surfaces, q)
    for k, shape in enumerate(shapes):
        for i in range(len(q)):
            info = shape.point_query(tuple(q[i]))
            assert d[i, k] == pytest.approx(info.distance, abs=1e-9)
            assert normal[i, k] == pytest.approx(tuple(info.gradient), abs=1e-9)
    assert (d < 0).any()  # some points inside obstacles were checked too


def test_nearest_points_lie_on_their_surfaces():
    sc = scenario()
    surfaces = surfaces_of(sc)
    q = free_points(sc, 500, seed=1)
    d, normal = ob.signed_distances(surfaces, q)
    nearest = q[:, None, :] - d[..., None] * normal
    for k in range(surfaces.count):
        dk, _ = ob.signed_distances(surfaces, nearest[:, k])
        assert np.abs(dk[:, k]).max() < 1e-9
    assert np.allclose(np.linalg.norm(normal, axis=2), 1.0)


@pytest.mark.parametrize("cutoff", ["hard", "smooth"])
def test_push_is_minus_gradient_of_the_potential(cutoff):
    law = ob.ObstacleLaw(range=1.5, exponent=4, gain=0.7, smooth=cutoff == "smooth", floor=0.05)
    sc = scenario()
    surfaces = surfaces_of(sc)

    def potential(p):
        d, _ = ob.signed_distances(surfaces, p[None])
        near = d[0] < law.range
        return law.potential(d[0][near]).sum()

    q = free_points(sc, 400, seed=2)
    d, _ = ob.signed_distances(surfaces, q)
    # keep points with a surface in range, none at the cutoff, the floor or a ridge
    near = (d < law.range).any(axis=1)
    safe = near & (np.abs(d - law.range) > 0.02).all(axis=1) & (d > 0.1).all(axis=1)
    q = q[safe][:40]
    assert len(q) >= 20
    term = ob.obstacle_term(law, surfaces, q)
    h = 1e-6
    for i, p in enumerate(q):
        grad = [(potential(p + h * e) - potential(p - h * e)) / (2 * h) for e in np.eye(2)]
        assert term.u[i] == pytest.approx(-np.array(grad), rel=1e-5, abs=1e-6)


def test_smooth_cutoff_vanishes_in_value_and_slope_at_the_range():
    law = ob.ObstacleLaw(range=1.5, exponent=4, gain=1.0, smooth=True, floor=0.05)
    assert law.potential(np.array([1.5]))[0] == pytest.approx(0.0, abs=1e-12)
    assert law.magnitude(np.array([1.5]))[0][0] == pytest.approx(0.0, abs=1e-12)
    hard = ob.ObstacleLaw(range=1.5, exponent=4, gain=1.0, smooth=False, floor=0.05)
    assert hard.magnitude(np.array([0.5]))[0][0] == pytest.approx(4 * 0.5**-5)  # k d^-(k+1)
    assert hard.potential(np.array([0.5]))[0] == pytest.approx(0.5**-4)


def test_hand_value_of_the_push_near_a_wall_and_in_a_corner():
    law = ob.ObstacleLaw(range=1.0, exponent=2, gain=1.0, smooth=False, floor=0.05)
    walls = ob.Surfaces.from_scenario([], load_scenario(
        {"robots": {"count": 1, "start": {"kind": "positions", "xy": [[0, 0]]}},
         "shape": {"kind": "circle", "center": [0, 0], "radius": 1},
         "arena": {"kind": "walls", "box": [0, 0, 10, 10]}}).arena)  # fmt: skip
    q = np.array([[0.5, 5.0], [0.5, 0.25], [5.0, 5.0]])
    term = ob.obstacle_term(law, walls, q)
    assert term.u[0] == pytest.approx([2 * 0.5**-3, 0.0])  # k d^-(k+1) away from x = 0
    assert term.u[1] == pytest.approx([2 * 0.5**-3, 2 * 0.25**-3])  # both walls push
    assert term.u[2] == pytest.approx([0.0, 0.0])  # nothing within 1 m
    assert term.energy == pytest.approx(0.5**-2 * 2 + 0.25**-2)


def test_a_robot_inside_an_obstacle_is_pushed_out_at_the_floor_and_counted():
    law = ob.ObstacleLaw(range=1.0, exponent=4, gain=1.0, smooth=False, floor=0.05)
    surfaces = surfaces_of(scenario(arena=None))
    q = np.array([[3.2, 2.0], [-3.0, 3.0]])  # inside the disc, inside the box
    for impl in (ob, nb):
        term = impl.obstacle_term(law, surfaces, q)
        assert np.isfinite(term.u).all() and term.clips == 2
        assert term.u[0] == pytest.approx([4 * 0.05**-5, 0.0])  # out through the nearest side
        assert np.linalg.norm(term.u[1]) == pytest.approx(4 * 0.05**-5)


def test_locality_an_obstacle_out_of_range_changes_no_bit():
    sc = scenario()
    law = ob.ObstacleLaw.from_spec(sc.control.obstacle)
    q = free_points(sc, 2000, seed=3)
    extra = {"kind": "circle", "center": [0.0, 0.0], "radius": 0.5}
    more = surfaces_of(scenario(obstacles=[*OBSTACLES, extra]))
    reach = ob.signed_distances(more, q)[0][:, 1] < law.range  # the new disc is surface 1
    assert 10 < reach.sum() < len(q) - 10
    for impl in (ob, nb):
        base = impl.obstacle_term(law, surfaces_of(sc), q).u
        with_extra = impl.obstacle_term(law, more, q).u
        assert np.array_equal(base[~reach], with_extra[~reach])
        assert not np.allclose(base[reach], with_extra[reach])
        perm = np.random.default_rng(4).permutation(len(q))  # others never matter
        assert np.array_equal(impl.obstacle_term(law, surfaces_of(sc), q[perm]).u, base[perm])


def test_compiled_twin_matches_the_reference():
    for interaction in (
        {"kind": "obstacle", "range": 1.5, "exponent": 3, "cutoff": "hard"},
        {"kind": "obstacle", "range": 2.5, "exponent": 4, "gain": 0.3},
    ):
        sc = scenario(interaction=interaction)
        surfaces = surfaces_of(sc)
        law = ob.ObstacleLaw.from_spec(sc.control.obstacle)
        q = free_points(sc, 3000, seed=5)
        d_ref, n_ref = ob.signed_distances(surfaces, q)
        d_nb, n_nb = nb.signed_distances(surfaces, q)
        assert np.allclose(d_nb, d_ref, rtol=0, atol=1e-12)
        assert np.allclose(n_nb, n_ref, rtol=0, atol=1e-12)
        culled, _ = nb.signed_distances(surfaces, q, horizon=law.range)
        close = d_ref < law.range
        assert np.allclose(culled[close], d_ref[close], rtol=0, atol=1e-12)
        same = np.isclose(culled, d_ref, rtol=0, atol=1e-12)
        assert np.all(same | (np.isinf(culled) & (d_ref >= law.range)))
        ref, fast = ob.obstacle_term(law, surfaces, q), nb.obstacle_term(law, surfaces, q)
        assert np.allclose(fast.u, ref.u, rtol=1e-12, atol=1e-9)
        assert fast.energy == pytest.approx(ref.energy, rel=1e-12)
        assert fast.clips == ref.clips > 0


def test_no_surfaces_no_push():
    empty = ob.Surfaces.from_scenario([], None)
    q = np.zeros((3, 2))
    assert empty.count == 0
    for impl in (ob, nb):
        term = impl.obstacle_term(
            ob.ObstacleLaw(range=1.0, exponent=4, gain=1.0, smooth=True, floor=0.05), empty, q
        )
        assert not term.u.any() and term.energy == 0.0
