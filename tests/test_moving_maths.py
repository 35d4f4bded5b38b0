"""Moving shapes as maths: the similarity, its gradient, distances and the frame's fields.

Every reference is independent of the code under test: central finite differences of the
moving field in space and of carried points in time, the exact distance to a scaled circle,
and a point driven by the static law in the shape's frame, carried into the world.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarm_pymunk.schema.motion import LinearMotion, WaypointMotion
from swarm_pymunk.shapes import Circle, Star, Superellipse
from swarm_pymunk.shapes.motion import (
    feedforward,
    frame_acceleration,
    frame_velocity,
    to_shape,
    to_world,
)
from swarm_pymunk.shapes.moving import Blend, MovingShape, Posed, smoothstep
from swarm_pymunk.shapes.paths import make_path

WAYPOINTS = WaypointMotion(
    kind="waypoints",
    interpolation="cubic",
    points=[
        {"t": 0.0},
        {"t": 4.0, "offset": [2.0, -1.0], "angle": 0.7, "scale": 1.5},
        {"t": 9.0, "offset": [-1.0, 3.0], "angle": -0.4, "scale": 0.6},
        {"t": 12.0, "offset": [0.5, 0.5], "angle": 0.2, "scale": 1.1},
    ],
)
LINEAR = LinearMotion(
    kind="linear", velocity=[0.3, -0.2], angular_velocity=0.25, scale_rate=0.04, pivot=[1.0, 2.0]
)


def paths():
    """A cubic waypoint path and a linear one, each turning, scaling and translating."""
    return [make_path(WAYPOINTS, np.array([0.5, -0.5])), make_path(LINEAR, np.zeros(2))]


def points(n=40, seed=0):
    """Random points (n, 2) in a 16 m box."""
    return np.random.default_rng(seed).uniform(-8, 8, (n, 2))


@pytest.mark.parametrize("t", [0.0, 1.3, 6.0, 10.5, 20.0])
def test_to_shape_inverts_to_world(t):
    for path in paths():
        frame = path.frame(t)
        q = points()
        assert np.allclose(to_world(frame, to_shape(frame, q)), q, atol=1e-12)


@pytest.mark.parametrize(
    "inner",
    [
        Circle((0.5, 0.0), 3.0),
        Star((0.0, 0.0), 4.0, 0.2, 5, 0.3),
        Superellipse((0.0, 1.0), 3.0, 2.0, 2.5, 0.4),
    ],
)
@pytest.mark.parametrize("t", [0.7, 5.0, 11.0])
def test_moving_gradient_matches_finite_differences_of_the_moving_field(inner, t):
    """∇_q s of the posed shape is the gradient of q -> s₀(T⁻¹ q), by central differences."""
    for path in paths():
        shape = MovingShape(inner, path).at(t)
        q = points(30, seed=1) * 0.6
        _, g = shape.evaluate(q)
        h = 1e-6
        fd = np.empty_like(q)
        for axis in range(2):
            dq = np.zeros(2)
            dq[axis] = h
            fd[:, axis] = (shape.value(q + dq) - shape.value(q - dq)) / (2 * h)
        assert np.allclose(g, fd, rtol=1e-5, atol=1e-7)


def test_moving_field_is_the_inner_field_at_the_carried_point():
    """s(T p) = s₀(p): the zero set is carried with the shape."""
    inner = Star((0.0, 0.0), 4.0, 0.2, 5, 0.3)
    for path in paths():
        frame = path.frame(3.3)
        p = points(50, seed=2) * 0.5
        assert np.allclose(Posed(inner, frame).value(to_world(frame, p)), inner.value(p))


@pytest.mark.parametrize("t", [0.0, 2.0, 8.0])
def test_distance_scales_with_the_scale(t):
    """A circle of radius R carried by T is the circle of centre T c and radius σR."""
    centre, radius = np.array([0.5, -1.0]), 2.5
    for path in paths():
        frame = path.frame(t)
        moved = Posed(Circle(tuple(centre), radius), frame)
        q = points(60, seed=3)
        c = to_world(frame, centre[None, :])[0]
        exact = np.abs(np.hypot(*(q - c).T) - frame.scale * radius)
        assert np.allclose(moved.distance(q), exact, atol=1e-5 * max(frame.scale, 1.0))


@pytest.mark.parametrize("t", [0.9, 5.5, 10.2, 14.0])
def test_frame_velocity_and_acceleration_are_the_time_derivatives_of_a_carried_point(t):
    """V and A at q are d/dt and d²/dt² of T(t) p for the p now at q (central differences)."""
    h = 1e-4
    for path in paths():
        frame = path.frame(t)
        q = points(20, seed=4)
        p = to_shape(frame, q)
        before, now, after = (to_world(path.frame(t + d), p) for d in (-h, 0.0, h))
        assert np.allclose(now, q)
        assert np.allclose(frame_velocity(frame, q), (after - before) / (2 * h), atol=1e-6)
        accel = (after - 2 * now + before) / (h * h)
        assert np.allclose(frame_acceleration(frame, q), accel, atol=2e-4)


def test_waypoints_pass_through_their_poses_and_hold_after_the_last():
    path = make_path(WAYPOINTS, np.array([0.5, -0.5]))
    for point in WAYPOINTS.points:
        frame = path.frame(point.t)
        assert np.allclose(frame.offset, point.offset)
        assert math.isclose(frame.angle, point.angle, abs_tol=1e-12)
        assert math.isclose(frame.scale, point.scale, rel_tol=1e-12)
    late = path.frame(30.0)
    assert np.allclose(late.offset, WAYPOINTS.points[-1].offset)
    assert not late.moving


def test_linear_waypoints_move_at_constant_velocity_between_points():
    spec = WaypointMotion(
        kind="waypoints", points=[{"t": 1.0}, {"t": 3.0, "offset": [4.0, 2.0]}], repeat=True
    )
    path = make_path(spec, np.zeros(2))
    assert np.allclose(path.frame(2.0).offset, [2.0, 1.0])
    assert np.allclose(path.frame(2.0).velocity, [2.0, 1.0])
    assert np.allclose(path.frame(4.0).offset, [2.0, 1.0])  # repeats with the 2 s period
    assert np.allclose(path.frame(0.5).offset, [0.0, 0.0])  # held before the first


@pytest.mark.parametrize("t", [1.0, 6.0])
def test_feedforward_makes_the_frame_loop_the_static_one(t):
    """A point that obeys the static law in the shape's frame, carried into the world, has the
    acceleration the law with feed-forward commands at its world position and velocity."""
    k, c = 1.3, 0.8
    inner = Superellipse((0.0, 0.0), 3.0, 2.0, 2.5, 0.0)
    rng = np.random.default_rng(5)
    p0, pd0 = rng.uniform(-4, 4, (6, 2)), rng.uniform(-1, 1, (6, 2))
    s0, g0 = inner.evaluate(p0)
    pdd0 = -2 * k * s0[:, None] * g0 - c * pd0  # the static closed loop, in the shape frame
    h = 1e-4
    for path in paths():

        def q_at(d, path=path):
            p = p0 + pd0 * d + 0.5 * pdd0 * d * d  # p(t + d) to second order
            return to_world(path.frame(t + d), p)

        before, q, after = q_at(-h), q_at(0.0), q_at(h)
        v, accel = (after - before) / (2 * h), (after - 2 * q + before) / (h * h)
        shape = MovingShape(inner, path).at(t)
        s, g = shape.evaluate(q)
        term = -2 * k * s[:, None] * g
        u = term - c * v + feedforward(shape.motion_frame, q, v, c, term)
        assert np.allclose(u, accel, atol=5e-4)


def test_a_static_target_is_itself_at_every_time():
    shape = Circle((0.0, 0.0), 2.0)
    assert shape.at(123.0) is shape and shape.motion_frame is None


def test_blend_is_the_weighted_field_and_its_ends_are_the_targets():
    a, b = Circle((0.0, 0.0), 2.0), Star((0.0, 0.0), 3.0, 0.2, 4, 0.0)
    q = points(30, seed=6)
    for beta in (0.0, 0.3, 1.0):
        s, g = Blend(a, b, beta).evaluate(q)
        assert np.allclose(s, (1 - beta) * a.value(q) + beta * b.value(q))
        assert np.allclose(g, (1 - beta) * a.gradient(q) + beta * b.gradient(q))
    assert smoothstep(-1) == 0.0 and smoothstep(0.5) == 0.5 and smoothstep(2) == 1.0
