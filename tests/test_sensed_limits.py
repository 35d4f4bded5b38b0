"""Loop-level tests of what robots sense and how they act on it (issue 13, items 2 and 4).

The controller stage as the loop runs it (`sim.control_law` → `ControlLaw.command` on the
drive's controlled points → `Drive.hold`), with sensing delay, self-localisation error,
actuator noise, gain error and sensed obstacles all on:

* locality: moving a robot that robot 0 cannot sense (at any tick) changes no bit of what
  robot 0 holds, tick after tick, for both backends and both robot models;
* the delay: a change robot 0 senses reaches its command exactly `sensing.delay` ticks later;
* self-localisation: the shape term is evaluated at each robot's own noisy estimate;
* sensed obstacles in the loop: the push equals minus the finite-difference gradient of the
  obstacle energy the frames report, and E (with that energy) is non-increasing on a
  contact-free run, within the integrator's error.
"""

from __future__ import annotations

import numpy as np
import pytest

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.robots.actuation import make_actuation
from swarm_pymunk.robots.limits import self_estimate
from swarm_pymunk.run.setup import prepare
from swarm_pymunk.run.sim import control_law
from swarm_pymunk.run.state import initial_state
from swarm_pymunk.shapes import build_shape

N, RANGE, TICKS = 40, 3.0, 6


def limited(backend="numba", model=None, delay=2, **extra):
    """A scenario with every limit on (the positions are the test's, not its start)."""
    robots = {"count": N, "radius": 0.15, "start": {"kind": "ring", "radius": 30.0}}
    if model is not None:
        robots["model"] = model
    return load_scenario(
        {
            "seed": 5,
            "robots": robots,
            "shape": {"kind": "circle", "radius": 10.0},
            "control": {
                "backend": backend,
                "max_force": 50.0,
                "actuator_noise_std": 0.3,
                "gain_error": 0.2,
                "interactions": [
                    {"kind": "repulsion", "range": 2.0, "cutoff": "smooth"},
                    {"kind": "obstacle", "range": 1.5},
                ],
            },
            "sensing": {
                "range": RANGE,
                "noise_std": 0.05,
                "dropout": 0.1,
                "delay": delay,
                "self_noise_std": 0.1,
            },
            "obstacles": [{"kind": "circle", "center": [0.0, 0.0], "radius": 2.0}],
            "arena": {"kind": "walls", "box": [-40.0, -40.0, 40.0, 40.0]},
            **extra,
        }
    )


class Stage:
    """The controller stage of one run, stepped through given states."""

    def __init__(self, scenario):
        setup = prepare(scenario, np.random.default_rng(scenario.seed))
        self.law = control_law(scenario, setup, compiled=scenario.control.backend == "numba")
        self.drive = make_actuation(
            scenario,
            setup.masses,
            setup.radii,
            setup.nominal_mass,
            setup.sensing_seed,
            compiled=scenario.control.backend == "numba",
        )
        self.shape = setup.shapes[0]
        self.state = initial_state(setup.start, self.drive.width)

    def tick(self, q, tick, theta=None):
        """What every robot holds after the control tick at positions q (N, 2)."""
        n = len(q)
        theta = np.linspace(0, 6, n) if theta is None else theta
        state = self.state.evolve(
            q=q.copy(), v=np.full((n, 2), 0.1), theta=theta, omega=np.full(n, 0.2), tick=tick
        )
        qc, vc = self.drive.controlled(state)
        command = self.law.command(qc, vc, state.alive, tick, self.shape)
        return self.drive.hold(command.u, state), command


def walk(seed=3):
    """TICKS positions (N, 2) of a swarm drifting by a few cm per tick, robot 0 kept 4 m off
    the obstacle and 2.5 m from the nearest wall-free point; robot 1 always within range."""
    rng = np.random.default_rng(seed)
    q = rng.uniform(-25, 25, (N, 2))
    q[0] = [8.0, 3.0]
    q[1] = q[0] + [1.2, 0.4]
    steps = rng.normal(scale=0.05, size=(TICKS, N, 2))
    return [q + steps[: t + 1].sum(axis=0) for t in range(TICKS)]


@pytest.mark.parametrize("backend", ["numba", "numpy"])
@pytest.mark.parametrize("model", [None, {"kind": "diffdrive", "wheel_base": 0.2}])
def test_moving_robots_robot_0_cannot_sense_changes_no_bit_of_its_command(backend, model):
    sc = limited(backend, model)
    base_path = walk()
    far = np.flatnonzero(np.linalg.norm(base_path[0] - base_path[0][0], axis=1) > RANGE + 1.0)
    assert len(far) > 20
    rng = np.random.default_rng(7)
    moved_path = [q.copy() for q in base_path]
    for q in moved_path:  # each far robot elsewhere every tick, still out of robot 0's range
        angle = rng.uniform(0, 2 * np.pi, len(far))
        radius = rng.uniform(RANGE + 0.6, 30.0, len(far))
        q[far] = q[0] + radius[:, None] * np.column_stack([np.cos(angle), np.sin(angle)])
    a, b = Stage(sc), Stage(sc)
    for t, (qa, qb) in enumerate(zip(base_path, moved_path, strict=True)):
        ha, ca = a.tick(qa, t)
        hb, cb = b.tick(qb, t)
        assert ha[0].tobytes() == hb[0].tobytes(), f"tick {t}"
        assert ca.u[0].tobytes() == cb.u[0].tobytes()
        assert not np.array_equal(ha[far], hb[far])  # the moved robots' own commands did change


def test_a_sensed_change_reaches_the_command_exactly_delay_ticks_later():
    delay = 3
    sc = limited(delay=delay, **{"sensing": {"range": RANGE, "delay": delay}})
    base_path = walk()
    nudged = [q.copy() for q in base_path]
    nudged[1][1] += [0.3, 0.0]  # robot 1 (sensed by robot 0) moves at tick 1 only
    a, b = Stage(sc), Stage(sc)
    differs = []
    for t in range(TICKS):
        ha, _ = a.tick(base_path[t], t)
        hb, _ = b.tick(nudged[t], t)
        differs.append(ha[0].tobytes() != hb[0].tobytes())
    assert differs == [t == 1 + delay for t in range(TICKS)]
    undelayed = limited(delay=0, **{"sensing": {"range": RANGE}})
    a, b = Stage(undelayed), Stage(undelayed)
    now = [a.tick(base_path[t], t)[0][0].tobytes() != b.tick(nudged[t], t)[0][0].tobytes()
           for t in range(TICKS)]  # fmt: skip
    assert now == [t == 1 for t in range(TICKS)]


def test_the_shape_term_uses_each_robots_noisy_estimate_of_itself():
    sc = limited(delay=0)
    stage = Stage(sc)
    q = walk()[0]
    _, command = stage.tick(q, 4)
    own = self_estimate(q, stage.law.localisation.seed, 4, 0.1)
    s, _ = stage.shape.evaluate(own)
    assert not command.exact and np.array_equal(command.s, s)
    err = own - q
    assert 0.07 < err.std() < 0.13 and np.abs(err).max() < 0.6  # σ = 0.1 m per axis


def obstacle_only(q, compiled=True):
    """The obstacle term the loop adds, at positions q (N, 2): (push (N, 2), energy)."""
    sc = limited("numba" if compiled else "numpy", delay=0)
    law = Stage(sc).law
    term = law.obstacles.term(q, np.ones(len(q), dtype=bool))
    return term.u, term.energy


@pytest.mark.parametrize("compiled", [True, False])
def test_obstacle_push_in_the_loop_is_minus_the_gradient_of_its_energy(compiled):
    rng = np.random.default_rng(11)
    # robots near the disc (radius 2) and near a wall (x = 40), within the 1.5 m range
    angle = rng.uniform(0, 2 * np.pi, 12)
    near_disc = (2.0 + rng.uniform(0.2, 1.3, 12))[:, None] * np.column_stack(
        [np.cos(angle), np.sin(angle)]
    )
    near_wall = np.column_stack([40.0 - rng.uniform(0.2, 1.3, 6), rng.uniform(-30, 30, 6)])
    q = np.concatenate([near_disc, near_wall])
    u, _ = obstacle_only(q, compiled)
    h = 1e-6
    for i in range(len(q)):
        for axis in range(2):
            plus, minus = q.copy(), q.copy()
            plus[i, axis] += h
            minus[i, axis] -= h
            grad = (obstacle_only(plus, compiled)[1] - obstacle_only(minus, compiled)[1]) / (2 * h)
            assert u[i, axis] == pytest.approx(-grad, rel=1e-5, abs=1e-6)
    assert np.all(np.linalg.norm(u, axis=1) > 0)  # every robot was pushed


def obstacle_energy_run(dt):
    """Robots sliding past (or held behind) a sensed disc, pulled onto a circle; ideal points."""
    return simulate(
        load_scenario(
            {
                "duration": 40.0,
                "physics": {"dt": dt, "collisions": False},
                "robots": {
                    "count": 8,
                    "radius": 0.2,
                    "start": {"kind": "positions", "xy": [[-9.0, y] for y in range(-4, 4)]},
                },
                "shape": {"kind": "circle", "center": [6.0, 0.0], "radius": 3.0},
                "control": {  # a gentle pull: about 1 m/s at most, as a real robot's
                    "damping": 1.5,
                    "shape_gain": 0.1,
                    "interactions": [{"kind": "obstacle", "range": 2.0, "cutoff": "smooth"}],
                },
                "obstacles": [{"kind": "circle", "center": [-1.0, 0.5], "radius": 1.5}],
            }
        )
    )


def test_energy_with_sensed_obstacles_is_non_increasing_within_integration_error():
    coarse, fine = obstacle_energy_run(0.01), obstacle_energy_run(0.0025)
    for r in (coarse, fine):
        assert r.ok and r.metrics["contacts"] == 0  # the push kept every robot off the disc
        e = r.series["energy"]
        assert e[-1] < 0.01 * e[0]
    # the obstacle did act: E with its term differs from E without it during the run
    shape = build_shape(coarse.scenario.shape)
    s, _ = shape.evaluate(coarse.positions[50])
    kinetic = 0.5 * np.sum(coarse.velocities[50].astype(float) ** 2)
    assert coarse.series["energy"][50] - (0.1 * np.sum(s * s) + kinetic) > 1e-3
    rise_coarse = coarse.metrics["energy_increase_max"]
    rise_fine = fine.metrics["energy_increase_max"]
    assert rise_coarse < 2e-3 * coarse.series["energy"][0]
    assert rise_fine < rise_coarse / 3.5
