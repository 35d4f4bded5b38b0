"""The pure diff-drive maths: feedback linearisation, motor curve, traction (no pymunk)."""

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from swarm_pymunk.robots import diffdrive as drive

RNG = np.random.default_rng(13)
PARAMS = drive.DiffDriveParams(
    wheel_base=0.16, offset=0.08, max_wheel_force=42.0, max_wheel_speed=0.22, wheel_friction=0.8
)


def random_state(n=50):
    theta = RNG.uniform(-np.pi, np.pi, n)
    h, _ = drive.frame(theta)
    s = RNG.uniform(-1, 1, n)
    return theta, s[:, None] * h, RNG.uniform(-3, 3, n), RNG.uniform(-5, 5, (n, 2))


def test_hand_values_of_the_linearisation_and_the_wheel_split():
    # θ = 0: h = (1, 0), n = (0, 1); s = 2, ω = 3, L = 0.5, m = 2, I = 0.1, u = (1, 4)
    forward, torque = drive.linearise(
        np.array([[1.0, 4.0]]), np.zeros(1), np.array([[2.0, 0.0]]), np.array([3.0]), 2.0, 0.1, 0.5
    )
    assert forward[0] == pytest.approx(2.0 * (1.0 + 0.5 * 9.0))  # m (u·h + L ω²) = 11
    assert torque[0] == pytest.approx(0.1 * (4.0 - 2.0 * 3.0) / 0.5)  # I (u·n − s ω) / L = −0.4
    wheels = drive.wheel_split(forward, torque, 0.2)
    assert wheels[0] == pytest.approx([5.5 + 2.0, 5.5 - 2.0])  # F/2 ∓ τ/b
    assert wheels.sum() == pytest.approx(forward[0])
    assert 0.1 * (wheels[0, 1] - wheels[0, 0]) == pytest.approx(torque[0])


def test_linearised_unicycle_moves_its_offset_point_as_a_double_integrator():
    """Integrate the continuous unicycle under the law (scipy): p(t) = p0 + ṗ0 t + u t²/2."""
    m, inertia, L = 1.3, 0.04, 0.1
    u = np.array([0.7, -0.4])

    def rhs(t, y):
        x, yy, th, s, om = y
        theta, v = np.array([th]), np.array([[s * np.cos(th), s * np.sin(th)]])
        forward, torque = drive.linearise(u[None], theta, v, np.array([om]), m, inertia, L)
        return [s * np.cos(th), s * np.sin(th), om, forward[0] / m, torque[0] / inertia]

    y0 = [0.2, -0.1, 2.5, 0.3, -1.0]
    sol = solve_ivp(rhs, (0, 3.0), y0, rtol=1e-11, atol=1e-12, dense_output=True)
    t = np.linspace(0, 3.0, 31)
    x, y, th, s, om = sol.sol(t)
    p = drive.control_point(np.stack([x, y], 1), th, L)
    v = np.stack([s * np.cos(th), s * np.sin(th)], 1)
    pd = drive.control_point_velocity(v, th, om, L)
    p0, pd0 = p[0], pd[0]
    expect = p0 + pd0 * t[:, None] + 0.5 * u * t[:, None] ** 2
    assert np.abs(p - expect).max() < 1e-7
    assert np.abs(pd - (pd0 + u * t[:, None])).max() < 1e-7
    assert np.ptp(th) > 1.0  # the robot really turned on the way


def test_motor_bounds_follow_the_dc_line_and_never_overshoot():
    speeds = np.linspace(-0.5, 0.5, 101)
    lo, hi = drive.motor_bounds(speeds, 42.0, 0.22, 0.5, 1e-9)  # dt → 0: the line itself
    assert np.all(lo <= hi)
    assert hi[50] == pytest.approx(42.0) and lo[50] == pytest.approx(-42.0)
    assert np.interp(0.22, speeds, hi) == pytest.approx(0.0, abs=1e-6)
    assert np.interp(-0.22, speeds, lo) == pytest.approx(0.0, abs=1e-6)
    assert np.all(np.abs(lo) <= 42.0) and np.all(np.abs(hi) <= 42.0)
    # straight line at full power with a stiff motor (time constant 2.6 ms < dt = 10 ms)
    v, m, dt = 0.0, 1.0, 0.01
    history = []
    for _ in range(100):
        _, top = drive.motor_bounds(np.array([v]), 42.0, 0.22, m / 2, dt)
        v = v + dt * 2 * top[0] / m
        history.append(v)
    assert max(history) <= 0.22 + 1e-12
    assert history[-1] == pytest.approx(0.22, rel=1e-9)
    assert np.all(np.diff(history) >= 0)


def test_friction_circle_scales_back_in_the_direction_asked_for():
    lon, lat, over = drive.friction_circle(np.array([3.0, 0.3]), np.array([4.0, 0.4]), 1.0)
    assert lon == pytest.approx([0.6, 0.3]) and lat == pytest.approx([0.8, 0.4])
    assert over.tolist() == [True, False]


def test_lateral_hold_cancels_the_sideways_velocity_after_a_chipmunk_step():
    theta, v, omega, _ = random_state()
    v = v + RNG.uniform(-0.3, 0.3, v.shape)  # some sideways slip to remove
    mass, dt, d = RNG.uniform(0.5, 2.0, len(theta)), 0.01, np.exp(-0.2 * 0.01)
    forward = RNG.uniform(-2, 2, len(theta))
    lateral = drive.lateral_hold(v, theta, omega, forward, mass, dt, d)
    h, n = drive.frame(theta)
    force = forward[:, None] * h + lateral[:, None] * n
    theta_next = theta + omega * dt  # Chipmunk: positions and angles first, old velocities
    v_next = d * v + dt * force / mass[:, None]  # then velocities, with the floor drag
    _, n_next = drive.frame(theta_next)
    assert np.abs(np.einsum("ij,ij->i", v_next, n_next)).max() < 1e-12


def test_wheel_wrench_respects_the_friction_circle_and_adds_up():
    theta, v, omega, u = random_state(200)
    mass = RNG.uniform(0.5, 2.0, 200)
    inertia = 0.5 * mass * 0.3**2
    cmd = drive.wheel_commands(100 * u, theta, v, omega, mass, inertia, PARAMS)
    w = drive.wheel_wrench(cmd, theta, v, omega, mass, inertia, PARAMS, 0.01, 9.81)
    cap = 0.5 * PARAMS.wheel_friction * mass * 9.81
    norms = np.hypot(w.wheels[..., 0], w.wheels[..., 1])
    assert np.all(norms <= cap[:, None] * (1 + 1e-12))
    assert w.skidding.any() and not w.skidding.all()
    assert np.allclose(norms[w.skidding].max(axis=1), cap[w.skidding])
    h, n = drive.frame(theta)
    lon, lat = w.wheels[..., 0], w.wheels[..., 1]
    assert np.allclose(w.force, lon.sum(1)[:, None] * h + lat.sum(1)[:, None] * n)
    assert np.allclose(w.torque, 0.08 * (lon[:, 1] - lon[:, 0]))


def test_at_rest_with_no_command_nothing_moves():
    n = 5
    w = drive.wheel_wrench(
        np.zeros((n, 2)), np.zeros(n), np.zeros((n, 2)), np.zeros(n), np.ones(n), np.ones(n),
        PARAMS, 0.01, 9.81,
    )  # fmt: skip
    assert not w.force.any() and not w.torque.any() and not w.skidding.any()


def test_wheel_mass_is_the_stiffer_mode():
    # straight: a wheel speed changes by 2F/m; spinning in place: by 2βF = b² F / (2 I)
    assert drive.wheel_mass(1.0, 0.045, 0.16) == pytest.approx(0.5)
    assert drive.wheel_mass(1.0, 0.005, 0.16) == pytest.approx(2 * 0.005 / 0.16**2)


def test_sampled_law_lands_the_offset_point_velocity_exactly_after_one_step():
    """Chipmunk's step order by hand: turn by ω dt, then v ← d v + F dt / m (lateral hold)."""
    theta, v, omega, u = random_state()
    mass, inertia, L, dt, d = 1.4, 0.06, 0.08, 0.01, np.exp(-0.3 * 0.01)
    forward, torque = drive.linearise(u, theta, v, omega, mass, inertia, L, period=dt, damping=d)
    lateral = drive.lateral_hold(v, theta, omega, forward, mass, dt, d)
    h, n = drive.frame(theta)
    theta1 = theta + omega * dt
    v1 = d * v + dt / mass * (forward[:, None] * h + lateral[:, None] * n)
    omega1 = d * omega + dt * torque / inertia
    pd0 = drive.control_point_velocity(v, theta, omega, L)
    pd1 = drive.control_point_velocity(v1, theta1, omega1, L)
    assert np.abs(pd1 - (pd0 + u * dt)).max() < 1e-12
    # the continuous law misses by O(dt²) per step
    f_c, t_c = drive.linearise(u, theta, v, omega, mass, inertia, L)
    lat_c = drive.lateral_hold(v, theta, omega, f_c, mass, dt, 1.0)
    v1c = v + dt / mass * (f_c[:, None] * h + lat_c[:, None] * n)
    pd1c = drive.control_point_velocity(v1c, theta1, omega + dt * t_c / inertia, L)
    miss = np.abs(pd1c - (pd0 + u * dt)).max()
    assert 1e-6 < miss < 50 * dt**2


def test_compiled_twins_match_the_reference():
    from swarm_pymunk.robots import diffdrive_kernels as nb

    n = 400
    theta, v, omega, u = random_state(n)
    v = v + RNG.uniform(-0.2, 0.2, v.shape)
    mass = RNG.uniform(0.5, 2.0, n)
    inertia = 0.5 * mass * 0.3**2
    for period, d in ((None, 1.0), (0.01, np.exp(-0.1 * 0.01))):
        ref = drive.wheel_commands(30 * u, theta, v, omega, mass, inertia, PARAMS, period, d)
        fast = nb.wheel_commands(30 * u, theta, v, omega, mass, inertia, PARAMS, period, d)
        assert np.allclose(fast, ref, rtol=1e-12, atol=1e-9)
    cmd = RNG.uniform(-60, 60, (n, 2))
    a = drive.wheel_wrench(cmd, theta, v, omega, mass, inertia, PARAMS, 0.01, 9.81, 0.999)
    b = nb.wheel_wrench(cmd, theta, v, omega, mass, inertia, PARAMS, 0.01, 9.81, 0.999)
    assert np.array_equal(a.skidding, b.skidding) and a.skidding.any() and not a.skidding.all()
    for x, y in ((a.force, b.force), (a.torque, b.torque), (a.wheels, b.wheels)):
        assert np.allclose(x, y, rtol=1e-12, atol=1e-12)


def test_compiled_control_points_match_the_reference():
    from swarm_pymunk.robots import diffdrive_kernels as drive_kernels

    q, v, theta, omega = (RNG.normal(size=(40, 2)), RNG.normal(size=(40, 2)),
                          RNG.uniform(-7, 7, 40), RNG.normal(size=40))  # fmt: skip
    p, pd = drive_kernels.control_points(q, v, theta, omega, 0.08)
    np.testing.assert_allclose(p, drive.control_point(q, theta, 0.08), rtol=0, atol=1e-14)
    np.testing.assert_allclose(
        pd, drive.control_point_velocity(v, theta, omega, 0.08), rtol=0, atol=1e-14
    )
