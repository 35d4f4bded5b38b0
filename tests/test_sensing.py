import numpy as np
import pytest

from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.laws.pairs import CompiledPairForces, NumpyPairForces
from swarm_pymunk.laws.potentials import PairLaws, repulsion_energy
from swarm_pymunk.laws.sensing import Sensor


def test_pairs_within_range_sorted_and_exact():
    rng = np.random.default_rng(1)
    q = rng.uniform(0, 20, (200, 2))
    s = Sensor(3.0).sense(q)
    d = np.linalg.norm(q[:, None] - q[None], axis=2)
    expected = {(i, j) for i in range(200) for j in range(200) if i != j and d[i, j] < 3.0}
    assert set(zip(s.src.tolist(), s.dst.tolist(), strict=True)) == expected
    assert np.all(np.diff(s.keys) > 0)
    np.testing.assert_array_equal(s.rel, q[s.src] - q[s.dst])


def test_noise_and_dropout_statistics():
    rng = np.random.default_rng(2)
    q = rng.uniform(0, 30, (400, 2))
    clean = Sensor(4.0).sense(q)
    noisy = Sensor(4.0, noise_std=0.1, seed=5).sense(q, tick=3)
    err = noisy.rel - clean.rel
    assert err.std() == pytest.approx(0.1, rel=0.1)
    assert abs(err.mean()) < 0.01
    dropped = Sensor(4.0, dropout=0.3, seed=5).sense(q, tick=3)
    assert len(dropped.src) / len(clean.src) == pytest.approx(0.7, abs=0.04)
    again = Sensor(4.0, noise_std=0.1, seed=5).sense(q, tick=3)
    np.testing.assert_array_equal(again.rel, noisy.rel)
    other_tick = Sensor(4.0, noise_std=0.1, seed=5).sense(q, tick=4)
    assert not np.array_equal(other_tick.rel, noisy.rel)


@pytest.mark.parametrize("noise,dropout", [(0.0, 0.0), (0.05, 0.2)])
def test_locality_moving_an_unsensed_robot_never_changes_u_i(noise, dropout):
    sc = load_scenario(
        {
            "robots": {"count": 60, "start": {"kind": "ring", "radius": 5}},
            "shape": {"kind": "star", "radius": 14},
            "sensing": {"noise_std": noise, "dropout": dropout},
            "control": {
                "interactions": [
                    {"kind": "repulsion", "range": 2.0},
                    {"kind": "proximity", "range": 6.0, "graph": "ring"},
                ]
            },
        }
    )
    rng = np.random.default_rng(3)
    q = rng.uniform(-15, 15, (60, 2))
    edges = np.column_stack([np.arange(60), (np.arange(60) + 1) % 60])
    sensor = Sensor(6.0, noise, dropout, seed=9)
    ctl = NumpyPairForces(PairLaws.from_spec(sc.control, edges), sensor, 60)
    alive = np.ones(60, dtype=bool)
    u0 = ctl.pair_terms(q, alive, 7).acceleration
    d = np.linalg.norm(q - q[0], axis=1)
    far = np.flatnonzero(d > 6.0)
    assert len(far) > 20
    for k in far[:15]:
        moved = q.copy()
        # move k anywhere that is still out of robot 0's range (and shuffles everyone else's pairs)
        moved[k] = q[0] + (7.0 + rng.uniform(0, 10)) * np.array([np.cos(k), np.sin(k)])
        u1 = ctl.pair_terms(moved, alive, 7).acceleration
        assert u1[0].tobytes() == u0[0].tobytes()
    # and a sensed robot does change u_0
    a, b = q.copy(), q.copy()
    a[far[0]] = q[0] + [1.0, 0.0]
    b[far[0]] = q[0] + [1.1, 0.0]
    assert not np.array_equal(
        ctl.pair_terms(a, alive, 7).acceleration[0], ctl.pair_terms(b, alive, 7).acceleration[0]
    )


def _setup(n=80, noise=0.05, dropout=0.2, seed=0):
    sc = load_scenario(
        {
            "robots": {"count": n, "start": {"kind": "ring", "radius": 5}},
            "shape": {"kind": "star", "radius": 14},
            "control": {
                "interactions": [
                    {"kind": "repulsion", "range": 2.0, "cutoff": "smooth"},
                    {"kind": "proximity", "range": 6.0, "graph": "ring"},
                ]
            },
        }
    )
    rng = np.random.default_rng(seed)
    q = rng.uniform(-15, 15, (n, 2))
    edges = np.column_stack([np.arange(n), (np.arange(n) + 1) % n])
    laws = PairLaws.from_spec(sc.control, edges)
    sensor = Sensor(6.0, noise, dropout, seed=9)
    return NumpyPairForces(laws, sensor, n), CompiledPairForces(laws, sensor, n), q


@pytest.mark.parametrize("seed", range(6))
def test_compiled_kernel_equals_numpy_reference_up_to_rounding(seed):
    numpy, compiled, q = _setup(noise=0.05 * (seed % 2), dropout=0.2 * (seed % 3 == 0), seed=seed)
    q[3] = q[4]  # a coincident pair: clipped and given a fixed direction in both
    alive = np.ones(len(q), dtype=bool)
    alive[7] = False
    ref = numpy.pair_terms(q, alive, 11, want_energy=True)
    fast = compiled.pair_terms(q, alive, 11, want_energy=True)
    np.testing.assert_allclose(
        fast.acceleration[alive], ref.acceleration[alive], rtol=1e-12, atol=1e-9
    )
    assert not fast.acceleration[~alive].any()
    assert (fast.repulsion_clips, fast.proximity_clips) == (
        ref.repulsion_clips,
        ref.proximity_clips,
    )
    assert fast.repulsion_clips >= 2
    assert fast.min_distance == pytest.approx(ref.min_distance, abs=1e-12)
    expected = repulsion_energy(q, alive, numpy.laws.repulsion)
    assert fast.repulsion_energy == pytest.approx(expected, rel=1e-12)
    assert ref.repulsion_energy == expected


def test_compiled_kernel_is_observably_local_bit_for_bit():
    _, compiled, q = _setup()
    alive = np.ones(len(q), dtype=bool)
    u0 = compiled.pair_terms(q, alive, 7).acceleration[0]
    far = np.flatnonzero(np.linalg.norm(q - q[0], axis=1) > 6.0)
    rng = np.random.default_rng(1)
    for k in far[:20]:
        moved = q.copy()
        # far away, or into the cells next to robot 0 but still out of its range
        moved[k] = q[0] + rng.uniform(6.05, 40.0) * np.array([np.cos(k), np.sin(k)])
        assert compiled.pair_terms(moved, alive, 7).acceleration[0].tobytes() == u0.tobytes()
