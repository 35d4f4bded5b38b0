"""compare_formations and assert_formation (swarm_pymunk.testing.compare)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from swarm_pymunk import Result, load_scenario
from swarm_pymunk.testing import assert_formation, compare_formations

coords = st.floats(-100.0, 100.0, allow_nan=False, allow_infinity=False)
formations = hnp.arrays(np.float64, st.tuples(st.integers(1, 12), st.just(2)), elements=coords)


def generic(seed: int, n: int, scale: float = 5.0) -> np.ndarray:
    """Points in general position (no ties in the optimal assignment, almost surely)."""
    return np.random.default_rng(seed).normal(scale=scale, size=(n, 2))


# ---------------------------------------------------------------- properties


@given(a=formations, seed=st.integers(0, 2**32 - 1))
def test_identical_sets_up_to_relabelling_are_zero_apart(a, seed):
    perm = np.random.default_rng(seed).permutation(len(a))
    d = compare_formations(a, a[perm])
    assert d.count_mismatch == 0
    assert d.max_displacement == 0.0
    assert d.mean_displacement == 0.0
    assert d.hausdorff == 0.0
    assert d.chamfer == 0.0
    assert d.within(0.0)


@given(seed=st.integers(0, 2**32 - 1), n=st.integers(1, 15), m=st.integers(1, 15))
def test_permutation_invariance(seed, n, m):
    rng = np.random.default_rng(seed)
    a, b = generic(seed, n), generic(seed + 1, m)
    pa, pb = rng.permutation(n), rng.permutation(m)
    d0, d1 = compare_formations(a, b), compare_formations(a[pa], b[pb])
    assert d1.count_mismatch == d0.count_mismatch == n - m
    assert d1.max_displacement == pytest.approx(d0.max_displacement, rel=1e-12)
    assert d1.mean_displacement == pytest.approx(d0.mean_displacement, rel=1e-12)
    assert d1.rms_displacement == pytest.approx(d0.rms_displacement, rel=1e-12)
    assert d1.hausdorff == pytest.approx(d0.hausdorff, rel=1e-12)
    assert d1.chamfer == pytest.approx(d0.chamfer, rel=1e-12)
    # the assignment follows the relabelling: the same physical pairs
    pairs0 = {(tuple(a[i]), tuple(b[j])) for i, j in d0.assignment}
    pairs1 = {(tuple(a[pa][i]), tuple(b[pb][j])) for i, j in d1.assignment}
    assert pairs0 == pairs1


@given(a=formations, b=formations)
def test_hausdorff_and_chamfer_are_symmetric(a, b):
    ab, ba = compare_formations(a, b), compare_formations(b, a)
    assert ab.hausdorff == ba.hausdorff
    assert ab.chamfer == pytest.approx(ba.chamfer, rel=1e-12, abs=1e-12)
    assert ab.count_mismatch == -ba.count_mismatch
    if ab.count_mismatch == 0:  # a bijection: every point has a partner within max_displacement
        assert ab.hausdorff <= ab.max_displacement + 1e-9


@given(
    seed=st.integers(0, 2**32 - 1),
    n=st.integers(1, 15),
    t=st.tuples(st.floats(-3, 3), st.floats(-3, 3)),
)
def test_translation_by_t_gives_displacement_norm_t(seed, n, t):
    a = generic(seed, n)
    tv = np.asarray(t)
    d = compare_formations(a, a + tv)
    norm = math.hypot(*t)
    assert d.max_displacement == pytest.approx(norm, abs=1e-9)
    assert d.mean_displacement == pytest.approx(norm, abs=1e-9)
    assert d.rms_displacement == pytest.approx(norm, abs=1e-9)
    assert np.array_equal(d.assignment[:, 0], d.assignment[:, 1])  # the identity


@settings(max_examples=50)
@given(seed=st.integers(0, 2**32 - 1), n=st.integers(2, 10), extra=st.integers(1, 4))
def test_different_counts_assign_the_smaller_set(seed, n, extra):
    a = generic(seed, n)
    b = np.vstack([a, generic(seed + 7, extra, scale=50.0) + 200.0])  # far-away extras
    d = compare_formations(a, b)
    assert (d.n_a, d.n_b, d.count_mismatch) == (n, n + extra, -extra)
    assert d.assignment.shape == (n, 2)
    assert d.max_displacement == 0.0
    assert d.unmatched_b == tuple(range(n, n + extra))
    assert d.unmatched_a == ()
    assert not d.within(1.0)
    assert d.hausdorff > 100.0


# ---------------------------------------------------------------- worst pairs and edges


def test_worst_pairs_name_the_moved_robot():
    a = generic(3, 10)
    b = a.copy()
    b[4] += [0.3, 0.4]
    d = compare_formations(a, b)
    assert d.max_displacement == pytest.approx(0.5)
    assert d.worst_pairs[0].i == 4 and d.worst_pairs[0].j == 4
    assert d.worst_pairs[0].distance == pytest.approx(0.5)
    assert len(d.worst_pairs) == 5
    assert [p.distance for p in d.worst_pairs] == sorted(
        (p.distance for p in d.worst_pairs), reverse=True
    )
    assert "a[4]" in d.summary() and "0.5 m" in d.summary()


def test_empty_formations():
    empty = np.zeros((0, 2))
    d = compare_formations(empty, empty)
    assert d.within(0.0) and d.hausdorff == 0.0
    d = compare_formations(empty, generic(0, 3))
    assert d.count_mismatch == -3 and math.isinf(d.hausdorff) and not d.within(1e9)


def test_bad_input_is_rejected():
    with pytest.raises(ValueError, match=r"\(M, 2\)"):
        compare_formations(np.zeros((3, 3)), np.zeros((3, 2)))
    with pytest.raises(ValueError, match="finite"):
        compare_formations(np.array([[np.nan, 0.0]]), np.zeros((1, 2)))


# ---------------------------------------------------------------- assert_formation


def make_result(final: np.ndarray, *, edges=None, proximity=False, metrics=None) -> Result:
    """A two-frame Result on the circle of radius 5 at the origin (no simulation)."""
    n = len(final)
    interactions = [{"kind": "repulsion", "range": 2.0}]
    if proximity:
        interactions.append({"kind": "proximity", "range": 3.0, "graph": "ring"})
    start = on_circle(n, 5.0)
    scenario = load_scenario(
        {
            "name": "unit",
            "robots": {"count": n, "start": {"kind": "positions", "xy": start.tolist()}},
            "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 5.0},
            "control": {"interactions": interactions},
            "metrics": {"tolerance": 0.1},
        }
    )
    positions = np.stack([start, final]).astype(np.float64)
    return Result(
        scenario=scenario,
        times=np.array([0.0, 1.0]),
        positions=positions,
        velocities=np.zeros((2, n, 2), np.float32),
        forces=np.zeros((2, n, 2), np.float32),
        alive=np.ones((2, n), bool),
        edges=np.asarray(edges if edges is not None else np.zeros((0, 2)), np.int64),
        metrics=dict(metrics or {}),
    )


def on_circle(n: int, radius: float = 5.0) -> np.ndarray:
    th = 2 * np.pi * np.arange(n) / n
    return radius * np.column_stack([np.cos(th), np.sin(th)])


def test_assert_formation_passes_a_good_formation():
    res = make_result(on_circle(12), edges=[[i, (i + 1) % 12] for i in range(12)], proximity=True)
    assert_formation(
        res, boundary_error_max=1e-9, min_separation=2.0, on_boundary_fraction=1.0, edges_kept=1.0
    )


def test_assert_formation_names_the_worst_robots_for_boundary_error():
    final = on_circle(12)
    final[7] *= 1.1  # 0.5 m outside
    final[2] *= 0.96  # 0.2 m inside
    res = make_result(final)
    with pytest.raises(AssertionError) as info:
        assert_formation(res, boundary_error_max=0.1, on_boundary_fraction=1.0)
    msg = str(info.value)
    assert "boundary_error_max: 0.5 m > 0.1 m" in msg
    assert "(2 of 12 robots over)" in msg
    assert msg.index("robot 7 at") < msg.index("robot 2 at")  # worst first
    assert f"({final[7, 0]:.4f}, {final[7, 1]:.4f})" in msg
    assert "distance to ∂S 0.5 m" in msg and "nearest neighbour" in msg
    assert "on_boundary_fraction: 0.8333 < 1" in msg


def test_assert_formation_min_separation_names_the_closest_pair():
    final = on_circle(12)
    final[5] = final[4] + [0.0, 0.3]
    res = make_result(final)
    with pytest.raises(AssertionError) as info:
        assert_formation(res, min_separation=0.6)
    msg = str(info.value)
    assert "min_separation: 0.3 m < 0.6 m" in msg
    assert "robots 4" in msg and "and 5" in msg and "at t = 1 s" in msg
    # the run's metric, when present, is the value checked (it sees unrecorded frames too)
    res = make_result(on_circle(12), metrics={"min_separation": 0.2})
    with pytest.raises(AssertionError, match="min_separation: 0.2 m < 0.6 m"):
        assert_formation(res, min_separation=0.6)


def test_assert_formation_edges_kept_names_the_broken_edge():
    final = on_circle(12)
    edges = [[i, (i + 1) % 12] for i in range(12)]
    final[3] = [0.0, 0.0]  # far from its ring neighbours 2 and 4 (5 m > ε = 3 m)
    res = make_result(final, edges=edges, proximity=True)
    with pytest.raises(AssertionError) as info:
        assert_formation(res, edges_kept=1.0)
    msg = str(info.value)
    assert "edges_kept: 0.8333 < 1 (2 of 12 edges not shorter than ε = 3 m)" in msg
    assert "edge (2, 3): 5 m" in msg and "edge (3, 4): 5 m" in msg
    with pytest.raises(AssertionError, match="no proximity edge"):
        assert_formation(make_result(on_circle(12)), edges_kept=1.0)


def test_assert_formation_fails_when_no_robot_is_left():
    res = make_result(on_circle(4))
    res.alive[-1] = False
    with pytest.raises(AssertionError, match="no robot is alive at the end"):
        assert_formation(res, boundary_error_max=1.0)
