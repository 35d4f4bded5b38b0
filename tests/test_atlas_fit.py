"""The atlas's logistic fit and profile-likelihood interval against independent computations."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import minimize

from swarm_pymunk.atlas.fit import CHI2_95, fit_logistic, loglik, separation


def _data() -> tuple[np.ndarray, np.ndarray]:
    # success falls with x around 0.02 (log axis): a fixed, overlapping set of outcomes
    x = np.repeat([0.01, 0.014, 0.02, 0.028, 0.04], 6)
    y = np.array(
        [1, 1, 1, 1, 1, 1,  1, 1, 1, 1, 0, 1,  1, 0, 1, 0, 1, 0,  0, 1, 0, 0, 0, 0,
         0, 0, 0, 0, 1, 0],
        dtype=float,
    )  # fmt: skip
    return x, y


def test_the_mle_matches_a_generic_optimiser_in_the_usual_parametrisation() -> None:
    x, y = _data()
    fit = fit_logistic(x, y, log=True)
    assert fit is not None and not fit.separated and fit.slope < 0
    u = np.log10(x)

    def nll(p: np.ndarray) -> float:  # P = 1 / (1 + exp(-(a + b u))): intercept and slope
        z = p[0] + p[1] * u
        return float(np.sum(np.log1p(np.exp(-z)) * y + np.log1p(np.exp(z)) * (1 - y)))

    res = minimize(nll, np.zeros(2), method="Powell", options={"xtol": 1e-12, "ftol": 1e-14})
    a, b = res.x
    assert fit.slope == pytest.approx(b, rel=1e-4)
    assert np.log10(fit.estimate) == pytest.approx(-a / b, abs=1e-5)


def test_the_profile_interval_matches_a_brute_force_grid_of_the_likelihood() -> None:
    x, y = _data()
    fit = fit_logistic(x, y, log=True)
    u = np.log10(x)
    u50s = np.linspace(np.log10(0.012), np.log10(0.035), 1501)
    bs = np.linspace(-80, -0.5, 1200)
    z = bs[None, :, None] * (u[None, None, :] - u50s[:, None, None])  # (u50, b, run)
    ll = -np.sum(y * np.logaddexp(0, -z) + (1 - y) * np.logaddexp(0, z), axis=2)
    assert ll[700, 600] == pytest.approx(loglik(u, y, u50s[700], bs[600]))
    prof = ll.max(axis=1)
    inside = u50s[2 * (prof.max() - prof) <= CHI2_95]
    step = u50s[1] - u50s[0]
    assert np.log10(fit.ci_low) == pytest.approx(inside.min(), abs=2 * step)
    assert np.log10(fit.ci_high) == pytest.approx(inside.max(), abs=2 * step)
    assert np.log10(fit.estimate) == pytest.approx(u50s[prof.argmax()], abs=2 * step)
    assert fit.ci_low < fit.estimate < fit.ci_high and fit.open == (False, False)


def test_separated_outcomes_give_the_bracket_not_a_diverging_slope() -> None:
    fit = fit_logistic([1, 1, 2, 2, 4, 4], [1, 1, 1, 1, 0, 0], log=True)
    assert fit.separated and (fit.ci_low, fit.ci_high) == pytest.approx((2.0, 4.0))
    assert fit.estimate == pytest.approx(8**0.5)  # the bracket's midpoint on the log axis
    assert fit.predict(np.array([1.5, 5.0])).tolist() == [1.0, 0.0]
    # a tie at one level (quasi-separation): the interval is that level's two neighbours
    tie = fit_logistic([1, 1, 2, 2, 4, 4], [1, 1, 1, 0, 0, 0], log=False)
    assert tie.separated and (tie.ci_low, tie.ci_high) == (1.0, 4.0)
    # success rising with x (a lower breaking point)
    assert separation(np.array([0.0, 1, 2]), np.array([0.0, 1, 1])) == (1.0, 0.0, 1.0)
    assert fit_logistic([1, 2, 3], [1, 1, 1], log=False) is None


def test_more_data_near_the_transition_narrows_the_interval() -> None:
    x, y = _data()
    wide = fit_logistic(x, y, log=True)
    narrow = fit_logistic(np.tile(x, 4), np.tile(y, 4), log=True)
    assert narrow.estimate == pytest.approx(wide.estimate, rel=1e-6)
    assert narrow.halfwidth() < 0.6 * wide.halfwidth()
