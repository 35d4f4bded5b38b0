"""Diff-drive robots in pymunk (the engine's world with the robots' wheel plant) against
independent integrations and hand values."""

import math
import warnings

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from swarm_pymunk import ScenarioWarning, load_scenario
from swarm_pymunk.engine.world import World
from swarm_pymunk.robots import diffdrive as drive
from swarm_pymunk.robots.plant import DiffDrivePlant
from swarm_pymunk.robots.twins import make_diffdrive_maths
from swarm_pymunk.run.physical import world_records

IDEAL = {"wheel_friction": 10.0, "max_wheel_force": 1e4, "max_wheel_speed": 100.0}


def make_world(start, model, headings=None, dt=0.01, collisions=False, radius=0.3, **physics):
    start = np.asarray(start, dtype=float)
    n = len(start)
    with warnings.catch_warnings():  # the loop does not use robots.model yet; World does
        warnings.simplefilter("ignore", ScenarioWarning)
        sc = load_scenario(
            {
                "physics": {"dt": dt, "collisions": collisions, **physics},
                "robots": {
                    "count": n,
                    "radius": radius,
                    "start": {"kind": "positions", "xy": start.tolist()},
                    "model": model,
                },
                "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 1.5},
            }
        )
    ones = np.ones(n)
    records = world_records(sc, start, radius * ones, ones, 0.5 * ones, 0 * ones, headings)
    return Wheeled(World(*records), sc, records[0])


class Wheeled:
    """The engine's world with the diff-drive plant the run gives it (read the pose, push)."""

    def __init__(self, world, sc, bodies):
        self.world, self.model = world, sc.robots.model
        if sc.robots.model.kind == "diffdrive":
            self.params = drive.DiffDriveParams.from_spec(sc.robots.model)
            self.inertias = bodies.inertias
            damping = math.exp(-sc.physics.ground_drag * sc.physics.dt)  # as the run's
            self.plant = DiffDrivePlant(
                self.params, bodies.masses, bodies.inertias, sc.physics.dt,
                sc.physics.gravity, damping, make_diffdrive_maths(compiled=True),
            )  # fmt: skip
        self.pose = Pose(world.n)

    def apply_wheels(self, commands):
        """The plant's wrench for wheel commands (N, 2) at the pose now, written."""
        p = self.pose.read(self.world)
        return self.plant.push(self.world, commands, p.v, p.theta, p.omega, self.world.alive)

    def __getattr__(self, name):
        return getattr(self.world, name)


class Pose:
    def __init__(self, n):
        self.q, self.v = np.zeros((n, 2)), np.zeros((n, 2))
        self.theta, self.omega = np.zeros(n), np.zeros(n)

    def read(self, world):
        world.read_pose(self.q, self.v, self.theta, self.omega)
        return self


def circle_law(p, pd):
    """Eq. 3 for a circle of radius 1.5 (k_s = 1, c = 1), written out."""
    r = np.linalg.norm(p, axis=1)
    return -2 * (r - 1.5)[:, None] * p / r[:, None] - pd


START = np.array([[3.0, 0.5], [-2.0, 1.0], [0.5, -4.0]])
HEADINGS = np.array([0.3, 2.0, -1.0])  # none along its first u: every robot turns


def ideal_offset_points(p0, T):
    """scipy's integration of p̈ = u (eq. 1) under `circle_law`, from rest at p0."""

    def rhs(t, y):
        return np.concatenate([y[6:], circle_law(y[:6].reshape(3, 2), y[6:].reshape(3, 2)).ravel()])

    ref = solve_ivp(rhs, (0, T), np.concatenate([p0.ravel(), np.zeros(6)]), rtol=1e-10, atol=1e-12)
    return ref.y[:6, -1].reshape(3, 2)


def run_offset_points(dt, sampled, T=4.0, L=0.08):
    """Error of the offset points against `ideal_offset_points`, max sideways speed, travel."""
    world = make_world(START, {"kind": "diffdrive", "offset": L, **IDEAL}, HEADINGS, dt=dt)
    pose, lateral = Pose(3), 0.0
    for _ in range(round(T / dt)):
        pose.read(world)
        p = drive.control_point(pose.q, pose.theta, L)
        pd = drive.control_point_velocity(pose.v, pose.theta, pose.omega, L)
        u = circle_law(p, pd)
        cmd = drive.wheel_commands(
            u, pose.theta, pose.v, pose.omega, 1.0, world.inertias, world.params,
            period=dt if sampled else None,
        )  # fmt: skip
        assert not world.apply_wheels(cmd).skidding.any()
        world.step()
        _, n = drive.frame(pose.theta)
        lateral = max(lateral, np.abs(np.einsum("ij,ij->i", pose.v, n)).max())
    pose.read(world)
    p0 = drive.control_point(START, HEADINGS, L)
    p_ref = ideal_offset_points(p0, T)
    err = np.abs(drive.control_point(pose.q, pose.theta, L) - p_ref).max()
    return err, lateral, np.linalg.norm(p_ref - p0, axis=1).min()


def point_robot_error(dt, T=4.0):
    """The same law on point robots in pymunk: Chipmunk's own discretisation error."""
    p0 = drive.control_point(START, HEADINGS, 0.08)
    world = make_world(p0, {"kind": "point"}, dt=dt)
    q, v = np.zeros((3, 2)), np.zeros((3, 2))
    for _ in range(round(T / dt)):
        world.read_state(q, v)
        world.write_forces(circle_law(q, v))
        world.step()
    world.read_state(q, v)
    return np.abs(q - ideal_offset_points(p0, T)).max()


def test_with_ample_traction_the_offset_point_is_a_double_integrator():
    """Eq. 3 on the offset points in pymunk vs scipy's p̈ = u, from headings that must turn.

    The sampled law (period = dt) is as close to eq. (1) as point robots are; the continuous
    law converges at first order in dt, with a far larger constant. The wheels never slip.
    """
    point = point_robot_error(0.01)
    sampled, lat_sampled, moved = run_offset_points(0.01, sampled=True)
    assert moved > 0.7  # every robot travelled well beyond the errors
    assert point < 0.02 and sampled < 1.1 * point
    coarse, lat_coarse, _ = run_offset_points(0.004, sampled=False)
    fine, lat_fine, _ = run_offset_points(0.001, sampled=False)
    assert 3.0 < coarse / fine < 5.0  # O(dt)
    assert fine < 0.03 * moved
    assert max(lat_sampled, lat_coarse, lat_fine) < 1e-12  # no sideways slip


def test_asking_more_than_traction_skids_and_the_force_stays_capped():
    """A hard turn at 1 m/s: with μ = 0.3 the robot slides sideways; with μ = 10 it does not."""

    def hard_turn(mu):
        model = {**IDEAL, "kind": "diffdrive", "wheel_friction": mu}
        world = make_world([[0.0, 0.0]], model)
        world.write_velocities(np.array([[1.0, 0.0]]))
        pose, worst, slide, skids = Pose(1), 0.0, 0.0, 0
        for _ in range(100):
            pose.read(world)
            u = np.array([[0.0, 5.0]])  # 5 m/s² sideways: beyond μ g = 2.9 m/s² at μ = 0.3
            cmd = drive.wheel_commands(
                u, pose.theta, pose.v, pose.omega, 1.0, world.inertias, world.params
            )
            w = world.apply_wheels(cmd)
            worst = max(worst, np.hypot(w.wheels[..., 0], w.wheels[..., 1]).max())
            skids += int(w.skidding.sum())
            world.step()
            _, n = drive.frame(pose.theta)
            slide = max(slide, abs(float(pose.v[0] @ n[0])))
        return worst, slide, skids

    cap = 0.5 * 0.3 * 1.0 * 9.81
    worst, slide, skids = hard_turn(0.3)
    assert worst == pytest.approx(cap)  # saturated at μ m g / 2 per wheel, never above
    assert skids > 50
    assert slide > 0.1  # m/s sideways: the robot slides
    _, slide_grip, skids_grip = hard_turn(10.0)
    assert skids_grip == 0 and slide_grip < 1e-12


def test_the_motor_curve_caps_wheel_speed():
    """Full power forward with stiff motors: speed rises to max_wheel_speed and never passes it."""
    model = {"kind": "diffdrive", "max_wheel_speed": 0.22, "wheel_friction": 10.0}
    world = make_world([[0.0, 0.0], [5.0, 0.0]], model)
    pose, top, spin = Pose(2), 0.0, 0.0
    big = 1e3  # N per wheel asked for: far beyond the motor's 42 N stall force
    cmd = np.array([[big, big], [-big, big]])  # robot 0 straight ahead, robot 1 on the spot
    for _ in range(300):
        world.apply_wheels(cmd)
        world.step()
        pose.read(world)
        top = max(top, np.linalg.norm(pose.v[0]))
        spin = max(spin, abs(pose.omega[1]))
    assert top <= 0.22 * (1 + 1e-9)
    assert np.linalg.norm(pose.v[0]) == pytest.approx(0.22, rel=1e-6)
    assert spin <= 2 * 0.22 / 0.16 * (1 + 1e-9)  # both wheels at v_max in opposite senses
    assert abs(pose.omega[1]) == pytest.approx(2 * 0.22 / 0.16, rel=1e-6)


def test_torque_and_heading_go_through_batch():
    """One step of a known wrench: ω = τ dt / I, v = F dt / m, then θ moves by ω dt."""
    world = make_world([[0.0, 0.0], [3.0, 0.0], [0.0, 3.0]], {"kind": "diffdrive"})
    inertia = 0.5 * 1.0 * 0.3**2
    world.write_wrench(np.array([[1.0, 0.0], [0.0, 2.0], [0.0, 0.0]]), np.array([0.5, -1.0, 0.0]))
    world.step()
    pose = Pose(3).read(world)
    assert pose.omega == pytest.approx(np.array([0.5, -1.0, 0.0]) * 0.01 / inertia)
    assert pose.v == pytest.approx(np.array([[0.01, 0.0], [0.0, 0.02], [0.0, 0.0]]))
    assert pose.theta == pytest.approx(0.0)
    world.step()
    assert Pose(3).read(world).theta == pytest.approx(pose.omega * 0.01)
    assert [b.angular_velocity for b in world.bodies] == pytest.approx(pose.omega)


def test_removed_robots_keep_the_batch_order():
    start = [[0.0, 0.0], [3.0, 0.0], [0.0, 3.0], [3.0, 3.0]]
    world = make_world(start, {"kind": "diffdrive"}, headings=np.array([0.1, 0.2, 0.3, 0.4]))
    world.remove(np.array([1]))
    world.write_wrench(np.zeros((4, 2)), np.array([0.0, 0.0, 0.9, 0.0]))
    world.step()
    pose = Pose(4)
    pose.theta[:] = np.nan
    pose.read(world)
    assert pose.theta[[0, 2, 3]] == pytest.approx([0.1, 0.3, 0.4])
    assert np.isnan(pose.theta[1])
    assert pose.omega[[0, 3]] == pytest.approx(0.0) and pose.omega[2] > 0
    assert pose.q[3] == pytest.approx([3.0, 3.0])


def test_diffdrive_runs_are_deterministic():
    """Eight robots bumping into each other, twice: bit-identical poses."""

    def run():
        rng = np.random.default_rng(5)
        start = np.stack([np.arange(8) * 0.7, 0.1 * rng.standard_normal(8)], 1)
        heads = rng.uniform(-np.pi, np.pi, 8)
        world = make_world(
            start, {"kind": "diffdrive", "wheel_friction": 0.4}, heads, collisions=True
        )
        pose = Pose(8)
        for _ in range(300):
            pose.read(world)
            p = drive.control_point(pose.q, pose.theta, 0.08)
            pd = drive.control_point_velocity(pose.v, pose.theta, pose.omega, 0.08)
            u = -(p - p.mean(axis=0)) - pd  # everybody towards the middle: contacts
            cmd = drive.wheel_commands(
                u, pose.theta, pose.v, pose.omega, 1.0, world.inertias, world.params
            )
            world.apply_wheels(cmd)
            world.step()
        return pose.read(world), sum(world.contacts.values())

    a, contacts = run()
    b, _ = run()
    assert contacts > 0
    for name in ("q", "v", "theta", "omega"):
        assert np.array_equal(getattr(a, name), getattr(b, name))


def test_point_robots_have_no_wheels_and_never_turn():
    world = make_world([[0.0, 0.0]], {"kind": "point"})
    with pytest.raises(ValueError, match="diffdrive"):
        drive.DiffDriveParams.from_spec(world.model)
    world.write_wrench(np.zeros((1, 2)), np.array([5.0]))  # a torque turns no point robot
    world.step()
    body = world.bodies[0]  # Chipmunk's own body, not the pose read (which skips θ, ω)
    assert body.angle == 0.0 and body.angular_velocity == 0.0 and body.moment == float("inf")
