"""The robots' numpy references and compiled twins: chosen once per run, equal to 1e-12."""

import numpy as np
import pytest

from swarm_pymunk import load_scenario
from swarm_pymunk.robots import diffdrive_kernels, limits
from swarm_pymunk.robots.diffdrive import DiffDriveParams
from swarm_pymunk.robots.twins import (
    CompiledDiffDriveMaths,
    CompiledSpeedGovernor,
    NumpyDiffDriveMaths,
    NumpySpeedGovernor,
    make_diffdrive_maths,
    make_speed_governor,
)
from swarm_pymunk.run.sim import build_loop

RNG = np.random.default_rng(19)
PARAMS = DiffDriveParams(0.16, 0.08, 42.0, 0.22, 0.8)


def pose(n):
    q, v = RNG.normal(size=(n, 2)), RNG.normal(scale=0.3, size=(n, 2))
    return q, v, RNG.uniform(-7, 7, n), RNG.normal(size=n)


def test_the_factory_gives_the_reference_or_the_twin_and_they_agree():
    ref, fast = make_diffdrive_maths(compiled=False), make_diffdrive_maths(compiled=True)
    assert isinstance(ref, NumpyDiffDriveMaths) and isinstance(fast, CompiledDiffDriveMaths)
    n = 300
    q, v, theta, omega = pose(n)
    for a, b in zip(ref.control_points(q, v, theta, omega, 0.08),
                    fast.control_points(q, v, theta, omega, 0.08), strict=True):  # fmt: skip
        np.testing.assert_allclose(b, a, rtol=0, atol=1e-14)
    mass = RNG.uniform(0.5, 2.0, n)
    inertia = 0.5 * mass * 0.3**2
    u = RNG.normal(scale=20.0, size=(n, 2))
    args = (u, theta, v, omega, mass, inertia, PARAMS, 0.01, np.exp(-0.1 * 0.01))
    np.testing.assert_allclose(
        fast.wheel_commands(*args), ref.wheel_commands(*args), rtol=1e-12, atol=1e-9
    )
    cmd = RNG.uniform(-60, 60, (n, 2))
    a = ref.wheel_wrench(cmd, theta, v, omega, mass, inertia, PARAMS, 0.01, 9.81, 0.999)
    b = fast.wheel_wrench(cmd, theta, v, omega, mass, inertia, PARAMS, 0.01, 9.81, 0.999)
    assert a.skidding.any() and not a.skidding.all()
    assert np.array_equal(a.skidding, b.skidding)
    for x, y in ((a.force, b.force), (a.torque, b.torque), (a.wheels, b.wheels)):
        np.testing.assert_allclose(y, x, rtol=1e-12, atol=1e-12)


def test_the_speed_governors_agree_with_a_per_robot_cap():
    ref, fast = make_speed_governor(compiled=False), make_speed_governor(compiled=True)
    assert isinstance(ref, NumpySpeedGovernor) and isinstance(fast, CompiledSpeedGovernor)
    ref, fast = ref.govern, fast.govern
    n = 200
    force = RNG.normal(scale=20.0, size=(n, 2))
    v = RNG.normal(scale=0.6, size=(n, 2))
    mass, cap = RNG.uniform(0.5, 3.0, n), RNG.uniform(2.0, 30.0, n)
    a = ref(force, v, mass, 0.01, 0.5, cap, 0.99)
    np.testing.assert_allclose(fast(force, v, mass, 0.01, 0.5, cap, 0.99), a, rtol=0, atol=1e-12)
    assert (np.hypot(*a.T) > cap - 1e-9).sum() > 10  # the cap binds for some robots


def diffdrive_run(backend, model):
    return load_scenario(
        {
            "duration": 1.0,
            "robots": {"count": 12, "start": {"kind": "ring", "radius": 6}, "model": model},
            "shape": {"kind": "circle", "radius": 3},
            "control": {"backend": backend, "interactions": [{"kind": "repulsion", "range": 1.5}]},
        }
    )


@pytest.mark.parametrize("model", [{"kind": "diffdrive"}, {"kind": "point", "max_speed": 0.5}])
def test_control_backend_chooses_every_twin_once_and_both_runs_agree(model):
    loops = {b: build_loop(diffdrive_run(b, model)).loop for b in ("numpy", "numba")}
    stage = {b: loop.actuation for b, loop in loops.items()}
    if model["kind"] == "diffdrive":
        assert isinstance(stage["numpy"].maths, NumpyDiffDriveMaths)
        assert stage["numpy"].plant.maths is stage["numpy"].maths
        assert isinstance(stage["numba"].plant.maths, CompiledDiffDriveMaths)
    else:
        assert stage["numpy"].governor.govern is limits.speed_governor
        assert stage["numba"].governor.govern is diffdrive_kernels.speed_governor
    for loop in loops.values():
        loop.run()
    a, b = loops["numpy"].state, loops["numba"].state
    moved = np.abs(a.q - build_loop(diffdrive_run("numba", model)).loop.state.q).max()
    assert moved > 0.1  # the robots travelled
    np.testing.assert_allclose(a.q, b.q, rtol=0, atol=1e-9)
    np.testing.assert_allclose(a.theta, b.theta, rtol=0, atol=1e-9)
