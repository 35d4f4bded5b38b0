"""Actuator gain error and noise, self-localisation error, sensing delay: seeded and local."""

import numpy as np
import pytest
from scipy import stats

from swarm_pymunk.robots import limits


def test_gain_factors_are_uniform_in_the_band_and_local():
    g = limits.gain_factors(7, 20_000, 0.1)
    assert g.min() >= 0.9 and g.max() <= 1.1
    assert stats.kstest((g - 0.9) / 0.2, "uniform").pvalue > 0.01
    assert np.array_equal(limits.gain_factors(7, 10, 0.1), g[:10])  # independent of N
    assert not np.array_equal(limits.gain_factors(8, 10, 0.1), g[:10])  # the seed matters
    assert np.array_equal(limits.gain_factors(7, 5, 0.0), np.ones(5))


def test_actuator_noise_is_gaussian_fresh_per_tick_and_local():
    a = limits.actuator_noise(3, 12, 20_000, 0.5)
    assert a.shape == (20_000, 2)
    for col in a.T:
        assert stats.kstest(col / 0.5, "norm").pvalue > 0.01
    assert abs(np.corrcoef(a.T)[0, 1]) < 0.03
    assert np.array_equal(limits.actuator_noise(3, 12, 50, 0.5), a[:50])
    assert not np.array_equal(limits.actuator_noise(3, 13, 50, 0.5), a[:50])
    wheels = limits.actuator_noise(3, 12, 50, 0.5, columns=2)
    assert np.array_equal(wheels, a[:50])
    assert not limits.actuator_noise(3, 12, 4, 0.0).any()


def test_self_estimate_errs_per_axis_and_is_independent_of_the_actuator_noise():
    q = np.random.default_rng(0).uniform(-5, 5, (20_000, 2))
    est = limits.self_estimate(q, 3, 12, 0.05)
    err = (est - q) / 0.05
    assert stats.kstest(err[:, 0], "norm").pvalue > 0.01
    assert abs(np.corrcoef(err[:, 0], limits.actuator_noise(3, 12, 20_000, 1.0)[:, 0])[0, 1]) < 0.03
    assert np.array_equal(limits.self_estimate(q[:7], 3, 12, 0.05), est[:7])
    assert limits.self_estimate(q, 3, 12, 0.0) is q


def test_delay_line_returns_what_was_pushed_k_ticks_ago():
    line = limits.DelayLine(3)
    out = [line.push(np.array([float(t)]))[0] for t in range(10)]
    assert out == [0, 0, 0, 0, 1, 2, 3, 4, 5, 6]
    got = line.push(np.array([10.0]))
    got[0] = -1.0  # a copy: the line keeps its own values
    assert line.push(np.array([11.0]))[0] == 8.0
    same = np.array([1.0, 2.0])
    assert limits.DelayLine(0).push(same) is same
    with pytest.raises(ValueError, match="delay"):
        limits.DelayLine(-1)


def test_speed_governor_never_drives_past_the_top_speed():
    rng = np.random.default_rng(1)
    v = rng.uniform(-3, 3, (500, 2))
    force = rng.uniform(-50, 50, (500, 2))
    out = limits.speed_governor(force, v, 2.0, 0.01, 1.0, max_force=20.0, damping=0.99)
    v_next = 0.99 * v + out * 0.01 / 2.0
    speed_before = np.hypot(*(0.99 * v).T)
    speed_after = np.hypot(*v_next.T)
    assert np.all(np.hypot(*out.T) <= 20.0 * (1 + 1e-12))
    slow = speed_before <= 1.0
    assert np.all(speed_after[slow] <= 1.0 + 1e-12)  # never pushed past max_speed
    fast = ~slow  # pushed past it by a contact: braked, never sped up
    assert np.all(speed_after[fast] < speed_before[fast])
    # below the limit the command passes untouched
    gentle = limits.speed_governor(np.array([[1.0, 0.0]]), np.zeros((1, 2)), 1.0, 0.01, 1.0)
    assert gentle == pytest.approx(np.array([[1.0, 0.0]]))
    # at the top speed a push along the motion is cut to what keeps the speed
    held = limits.speed_governor(np.array([[5.0, 0.0]]), np.array([[1.0, 0.0]]), 1.0, 0.01, 1.0)
    assert held == pytest.approx(np.array([[0.0, 0.0]]), abs=1e-12)


def test_compiled_speed_governor_matches_the_reference():
    from swarm_pymunk.robots import diffdrive_kernels as drive_kernels

    rng = np.random.default_rng(5)
    n = 300
    force = rng.normal(scale=20.0, size=(n, 2))
    v = rng.normal(scale=0.6, size=(n, 2))
    mass = rng.uniform(0.5, 3.0, n)
    cap = rng.uniform(2.0, 30.0, n)
    for max_force in (None, 15.0, cap):
        ref = limits.speed_governor(force, v, mass, 0.01, 0.5, max_force, 0.99)
        fast = drive_kernels.speed_governor(force, v, mass, 0.01, 0.5, max_force, 0.99)
        np.testing.assert_allclose(fast, ref, rtol=1e-12, atol=1e-12)
    free = drive_kernels.speed_governor(force, v, mass, 0.01, 0.5, None, 0.99)
    speed = np.hypot(*(0.99 * v + free * 0.01 / mass[:, None]).T)
    assert speed.max() <= 0.5 + 1e-12 and (speed > 0.5 - 1e-9).sum() > 50  # many at the top
