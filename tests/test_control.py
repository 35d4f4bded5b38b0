import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.laws.control import ControlLaw
from swarm_pymunk.laws.graphs import build_graph
from swarm_pymunk.laws.pairs import NumpyPairForces
from swarm_pymunk.laws.potentials import PairLaws, ProximityLaw, RepulsionLaw
from swarm_pymunk.laws.sensing import Sensor
from swarm_pymunk.schema.scenario import EdgeList
from swarm_pymunk.shapes import Circle


def control_block(*interactions, damping=1.0, gain=1.0):
    sc = load_scenario(
        {
            "robots": {"count": 2, "start": {"kind": "ring", "radius": 5}},
            "shape": {"kind": "circle", "radius": 5},
            "control": {"damping": damping, "shape_gain": gain, "interactions": list(interactions)},
        }
    )
    return sc.control


def pair_forces(control, edges, n):
    """The numpy reference pair forces of a control block on G_d `edges`."""
    return NumpyPairForces(PairLaws.from_spec(control, edges), Sensor(0.0), n)


def two_robot_u(pairs, qi, qj, sensing_range=20.0):
    """The pair accelerations (2, 2) of two robots that sense each other."""
    q = np.array([qi, qj], dtype=float)
    out = pairs.from_sensed(Sensor(sensing_range).sense(q))
    return out.acceleration, out


def fd_gradient(law, qi, qj, h=1e-6):
    """∇_i g(‖q_i − q_j‖) by central differences of the law's potential."""
    grad = np.zeros(2)
    for axis in range(2):
        e = np.zeros(2)
        e[axis] = h
        gp = law.potential(np.array([np.linalg.norm(qi + e - qj)]))[0]
        gm = law.potential(np.array([np.linalg.norm(qi - e - qj)]))[0]
        grad[axis] = (gp - gm) / (2 * h)
    return grad


@pytest.mark.parametrize("cutoff", ["hard", "smooth"])
@settings(max_examples=30, deadline=None)
@given(r=st.floats(0.3, 1.95), angle=st.floats(0, 6.28))
def test_repulsion_force_is_minus_gradient_of_potential(cutoff, r, angle):
    law = RepulsionLaw(range=2.0, exponent=4, gain=1.0, smooth=cutoff == "smooth", floor=0.1)
    ctl = pair_forces(
        control_block({"kind": "repulsion", "range": 2.0, "cutoff": cutoff}), np.zeros((0, 2)), 2
    )
    qj = np.array([0.3, -0.2])
    qi = qj + r * np.array([np.cos(angle), np.sin(angle)])
    u, _ = two_robot_u(ctl, qi, qj)
    grad = fd_gradient(law, qi, qj)
    scale = max(1.0, float(np.linalg.norm(grad)))
    np.testing.assert_allclose(u[0], -grad, rtol=1e-5, atol=1e-8 * scale)
    np.testing.assert_allclose(u[0], -u[1], rtol=1e-12, atol=1e-12)  # ∇_i g = −∇_j g
    assert np.dot(u[0], qi - qj) > -1e-12  # pushes i away from j


@pytest.mark.parametrize("cutoff", ["hard", "smooth"])
@settings(max_examples=30, deadline=None)
@given(r=st.floats(5.05, 9.9), angle=st.floats(0, 6.28))
def test_proximity_force_is_minus_gradient_of_potential(cutoff, r, angle):
    law = ProximityLaw(
        range=10.0, band=5.0, exponent=4, gain=1.0, smooth=cutoff == "smooth", floor=0.05
    )
    ctl = pair_forces(
        control_block({"kind": "proximity", "range": 10.0, "band": 5.0, "cutoff": cutoff}),
        np.array([[0, 1]]),
        2,
    )
    qj = np.array([1.0, 2.0])
    qi = qj + r * np.array([np.cos(angle), np.sin(angle)])
    u, _ = two_robot_u(ctl, qi, qj)
    grad = fd_gradient(law, qi, qj)
    # central differences of a steep barrier: the error scales with the force, so compare
    # components relative to the force's norm
    scale = max(1.0, float(np.linalg.norm(grad)))
    np.testing.assert_allclose(u[0], -grad, rtol=1e-5, atol=1e-8 * scale)
    assert np.dot(u[0], qj - qi) > 0  # pulls i toward j


def test_smooth_cutoffs_vanish_in_value_and_slope_at_the_edge():
    rep = RepulsionLaw(range=2.0, exponent=4, smooth=True, floor=0.1)
    assert rep.potential(np.array([2.0]))[0] == pytest.approx(0.0, abs=1e-15)
    assert rep.magnitude(np.array([2.0]))[0][0] == pytest.approx(0.0, abs=1e-15)
    prox = ProximityLaw(range=10.0, band=5.0, exponent=4, smooth=True, floor=0.05)
    assert prox.potential(np.array([5.0]))[0] == pytest.approx(0.0, abs=1e-15)
    assert prox.magnitude(np.array([5.0]))[0][0] == pytest.approx(0.0, abs=1e-15)
    hard = RepulsionLaw(range=2.0, exponent=4, floor=0.1)
    assert hard.potential(np.array([2.0]))[0] == pytest.approx(2.0**-4)  # the jump of eq. 4


def test_hand_value_of_repulsion_and_proximity():
    ctl = pair_forces(control_block({"kind": "repulsion", "range": 2.0}), np.zeros((0, 2)), 2)
    u, _ = two_robot_u(ctl, [1.0, 0.0], [0.0, 0.0])
    assert u[0] == pytest.approx([4.0, 0.0])  # k1 r^(-k1-1) = 4 at r = 1
    ctl = pair_forces(control_block({"kind": "proximity", "range": 10.0}), np.array([[0, 1]]), 2)
    u, _ = two_robot_u(ctl, [8.0, 0.0], [0.0, 0.0])
    assert u[0] == pytest.approx([-4.0 * 2.0**-5, 0.0])  # k2 (ε − r)^(-k2-1) toward j


def test_singularities_are_clipped_and_counted_never_nan():
    pairs = pair_forces(
        control_block({"kind": "repulsion", "range": 2.0}, {"kind": "proximity", "range": 10.0}),
        np.array([[0, 1], [2, 3]]),
        4,
    )
    q = np.array([[0.0, 0.0], [0.0, 0.0], [20.0, 0.0], [29.9999999, 0.0]])
    out = pairs.from_sensed(Sensor(10.5).sense(q))
    acc = out.acceleration
    assert np.isfinite(acc).all()
    assert out.repulsion_clips == 2  # both directions of the coincident pair
    assert out.proximity_clips == 2
    assert acc[0, 0] != 0 and acc[0, 0] == -acc[1, 0]  # a fixed direction for r = 0


def test_damping_and_shape_gain():
    control = control_block(damping=3.0, gain=2.0)
    law = ControlLaw(control.shape_gain, control.damping, pair_forces(control, np.zeros((0, 2)), 1))
    q = np.array([[7.0, 0.0]])
    v = np.array([[1.0, -1.0]])
    out = law.command(q, v, np.ones(1, dtype=bool), 0, Circle((0, 0), 5.0))
    # −k_s · 2 s ∇s − c v with s = 2, ∇s = (1, 0)
    assert out.u[0] == pytest.approx([-2 * 2 * 2 - 3.0, 3.0])


def test_graphs():
    start = np.array([[0.0, 0.0], [3.0, 0.0], [6.0, 0.0], [6.0, 3.0]])
    assert build_graph("path", start, 10.0).tolist() == [[0, 1], [1, 2], [2, 3]]
    assert build_graph("ring", start, 10.0).tolist() == [[0, 1], [0, 3], [1, 2], [2, 3]]
    tree = build_graph("tree", start, 4.0)
    assert len(tree) == 3 and {tuple(e) for e in tree} == {(0, 1), (1, 2), (2, 3)}
    assert build_graph(EdgeList(edges=[(3, 0), (1, 2)]), start, 10.0).tolist() == [[0, 3], [1, 2]]
    with pytest.raises(ValueError, match="disconnected"):
        build_graph("tree", start, 2.0)
