"""The actuation stage (`robots.actuation`): what each robot model pushes the bodies with."""

import numpy as np
import pytest

from swarm_pymunk.robots import diffdrive_kernels as drive_kernels
from swarm_pymunk.robots import limits
from swarm_pymunk.robots.actuation import Actuator, DiffDriveActuation, PointActuation
from swarm_pymunk.robots.diffdrive import DiffDriveParams, control_point, control_point_velocity
from swarm_pymunk.run.state import initial_state


class Recorder:
    """An engine (and a plant) that keeps what the stage writes (forces, or wheels and poses)."""

    def __init__(self):
        self.forces, self.wheels, self.poses = [], [], []

    def write_forces(self, force):
        self.forces.append(force.copy())

    def push(self, engine, commands, v, theta, omega, alive):
        self.wheels.append(commands.copy())
        self.poses.append((v, theta, omega))

        class W:
            force = np.zeros((len(commands), 2))

        return W()


def actuator(n, nominal=2.0, max_force=None, gain_error=0.0, noise=0.0, seed=4):
    gain = limits.gain_factors(seed, n, gain_error)
    return Actuator(nominal, max_force, gain, noise, seed)


def state_of(q, v=None, theta=None, omega=None, width=2):
    s = initial_state(q, width)
    return s.evolve(
        v=np.zeros_like(q) if v is None else v.copy(),
        theta=np.zeros(len(q)) if theta is None else theta.copy(),
        omega=np.zeros(len(q)) if omega is None else omega.copy(),
    )


def test_ideal_point_drive_holds_nominal_mass_times_u_and_clips_to_max_force():
    u = np.array([[3.0, 4.0], [0.3, 0.4]])
    ideal = PointActuation(actuator(2), np.ones(2), 0.01)
    assert not ideal.every_step
    f = ideal.hold(u.copy(), state_of(np.zeros((2, 2))))
    assert f.tobytes() == (2.0 * u).tobytes()  # bit for bit the paper's F = m u
    clipped = PointActuation(actuator(2, max_force=5.0), np.ones(2), 0.01)
    f = clipped.hold(u.copy(), state_of(np.zeros((2, 2))))
    assert f[0] == pytest.approx([3.0, 4.0])  # |2 u| = 10 clipped to 5 along u
    assert f[1] == pytest.approx([0.6, 0.8])
    world = Recorder()
    assert clipped.apply(world, state_of(np.zeros((2, 2))), f) is f
    assert world.forces[0].tobytes() == f.tobytes()


def test_traction_caps_the_force_at_mu_m_g_of_the_true_mass():
    masses = np.array([1.0, 3.0])
    d = PointActuation(actuator(2, nominal=1.0), masses, 0.01, wheel_friction=0.5, gravity=10.0)
    f = d.hold(np.array([[100.0, 0.0], [0.0, -100.0]]), state_of(np.zeros((2, 2))))
    assert f == pytest.approx(np.array([[5.0, 0.0], [0.0, -15.0]]))
    both = PointActuation(actuator(2, 1.0, 8.0), masses, 0.01, wheel_friction=0.5, gravity=10.0)
    f = both.hold(np.array([[100.0, 0.0], [0.0, -100.0]]), state_of(np.zeros((2, 2))))
    assert np.hypot(*f.T) == pytest.approx([5.0, 8.0])  # the smaller of the two caps


def test_gain_error_and_noise_are_per_robot_and_seeded():
    n = 50
    u = np.tile([[1.0, -2.0]], (n, 1))
    d = PointActuation(actuator(n, nominal=1.0, gain_error=0.2, noise=0.3), np.ones(n), 0.01)
    f = d.hold(u, state_of(np.zeros((n, 2))).evolve(tick=7))
    gain = limits.gain_factors(4, n, 0.2)
    expected = gain[:, None] * u + limits.actuator_noise(4, 7, n, 0.3)
    assert f == pytest.approx(expected, abs=1e-12)
    assert 0.8 <= gain.min() < gain.max() <= 1.2 and np.ptp(gain) > 0.2


def test_a_top_speed_is_enforced_every_step_from_the_current_velocity():
    d = PointActuation(
        actuator(3, nominal=1.0), np.ones(3), 0.01, max_speed=0.5, wheel_friction=0.8
    )
    assert d.every_step
    v = np.array([[0.45, 0.0], [0.0, 0.0], [0.9, 0.0]])  # below, at rest, pushed too fast
    st = state_of(np.zeros((3, 2)), v)
    held = d.hold(np.array([[50.0, 0.0], [50.0, 0.0], [50.0, 0.0]]), st)
    world = Recorder()
    f = d.apply(world, st, held)
    after = v + f * 0.01
    # the first reaches the top speed and no more; the second accelerates at traction
    assert np.hypot(*after.T)[:2] == pytest.approx([0.5, 0.8 * 9.81 * 0.01])
    assert np.hypot(*f.T).max() <= 0.8 * 9.81 + 1e-9  # never beyond traction
    assert f[2, 0] == pytest.approx(-0.8 * 9.81)  # braked as hard as traction allows


def test_floor_friction_is_added_after_the_drive():
    d = PointActuation(
        actuator(1, nominal=1.0), np.ones(1), 0.01, ground_friction=0.5, gravity=10.0
    )
    st = state_of(np.zeros((1, 2)), np.array([[1.0, 0.0]]))
    world = Recorder()
    f = d.apply(world, st, np.array([[2.0, 0.0]]))
    assert f == pytest.approx(np.array([[2.0, 0.0]]))  # the actuator's force, recorded
    # the world gets it with μ m g = 5 N of friction against the motion
    assert world.forces[0] == pytest.approx(np.array([[-3.0, 0.0]]))


def test_diffdrive_controls_the_offset_point_and_linearises_every_step():
    params = DiffDriveParams(0.16, 0.08, 42.0, 0.22, 0.8)
    n = 4
    rng = np.random.default_rng(1)
    q, v = rng.normal(size=(n, 2)), rng.normal(scale=0.1, size=(n, 2))
    theta, omega = rng.uniform(-3, 3, n), rng.normal(size=n)
    radii = np.full(n, 0.3)
    act = actuator(n, nominal=1.5, max_force=3.0, gain_error=0.1, noise=0.2)
    world = Recorder()
    d = DiffDriveActuation(act, params, radii, 0.01, step_damping=0.99, plant=world)
    st = state_of(q, v, theta, omega, width=4).evolve(tick=3)
    p, pd = d.controlled(st)
    assert p == pytest.approx(control_point(q, theta, 0.08))
    assert pd == pytest.approx(control_point_velocity(v, theta, omega, 0.08))
    u = rng.normal(scale=5.0, size=(n, 2))
    held = d.hold(u, st)
    assert np.hypot(*held[:, :2].T).max() <= 2.0 + 1e-12  # m_nominal ‖u‖ ≤ max_force
    assert held[:, 2:] == pytest.approx(limits.actuator_noise(4, 3, n, 0.2))
    d.apply(world, st, held)
    expected = drive_kernels.wheel_commands(
        held[:, :2], theta, v, omega, 1.5, 0.5 * 1.5 * 0.09, params, period=0.01, damping=0.99
    )
    assert world.wheels[0] == pytest.approx(act.gain[:, None] * expected + held[:, 2:])
    assert world.poses[0][1] is st.theta  # the pose the loop read, not a second read
