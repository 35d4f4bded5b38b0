"""Logistic fit of success against a factor, and its 95 % profile-likelihood interval (pure).

Model: P(success | x) = σ(b (u(x) − u50)), u = log10 x on a log axis, u = x otherwise,
σ(z) = 1 / (1 + e^−z). The breaking point is x50 = u⁻¹(u50), where success is 50 %.
Fitted by maximum likelihood (scipy.optimize on the Bernoulli log-likelihood of the
individual runs, one 0/1 outcome each).

Interval: profile likelihood, {u50 : 2 (ℓ̂ − max_b ℓ(u50, b)) ≤ χ²₁(0.95) = 3.841}. Chosen over
a bootstrap over seeds because the refinement puts few runs at each level: resampling a
handful of 0/1 outcomes per level often draws all-pass or all-fail samples whose fit
diverges, and a bootstrap of 10-40 runs is itself a noisy quantile; the profile is exact
for the likelihood we fit, deterministic, and cheap (one 1-D concave maximisation per
trial u50). Where the profile never climbs 3.841 inside the searched range (too little
data on one side), that end is the range's edge and `open` says so.

Separation: when every success lies on one side of a point and every failure on the other
(ties allowed at that point), the likelihood grows without bound as the slope does, so no
MLE exists. Then the honest answer is the bracket between the last passing and the first
failing level: `separated` is True, the interval is that bracket and the estimate its
midpoint on the axis; with a tie (one level has both outcomes, every level below one kind
and every level above the other) the bracket is that level's two neighbours and the
estimate the tied level.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq, minimize, minimize_scalar

__all__ = ["CHI2_95", "Fit", "fit_logistic", "loglik", "separation", "slope_low"]

CHI2_95 = 3.841458820694124
"""χ² quantile of one degree of freedom at 0.95 (scipy.stats.chi2.ppf(0.95, 1))."""


@dataclass(frozen=True, slots=True)
class Fit:
    """A fitted breaking point.

    Attributes:
        estimate: x50, in the factor's units.
        ci_low, ci_high: the 95 % interval, factor units (the bracket when separated).
        slope: b, per axis unit (log10 x or x); inf when separated, 0 for no trend.
        separated: the outcomes are separated: no MLE, the interval is the bracket.
        open: (low, high): that end of the interval is the searched range's edge.
        n: runs fitted.
        log: the axis was log10 x.
    """

    estimate: float
    ci_low: float
    ci_high: float
    slope: float
    separated: bool
    open: tuple[bool, bool]
    n: int
    log: bool

    def halfwidth(self) -> float:
        """Half the interval's width relative to the estimate (0.05: ±5 %); inf if open."""
        if any(self.open) or not self.estimate:
            return math.inf
        return 0.5 * (self.ci_high - self.ci_low) / abs(self.estimate)

    def predict(self, x: np.ndarray) -> np.ndarray:
        """P(success) at x (array, factor units): the fitted curve (a step when separated)."""
        u = _axis(np.asarray(x, dtype=float), self.log)
        u50 = float(_axis(np.array([self.estimate]), self.log)[0])
        if self.separated or not math.isfinite(self.slope):
            sign = -1.0 if self.slope < 0 else 1.0
            return np.where(sign * (u - u50) > 0, 1.0, 0.0)
        return _sigmoid(self.slope * (u - u50))


def _axis(x: np.ndarray, log: bool) -> np.ndarray:
    if log:
        return np.log10(np.maximum(x, 1e-300))
    return x


def _unaxis(u: float, log: bool) -> float:
    if log:
        return 10.0 ** float(u) if u < 308 else math.inf  # an estimate far off the data
    return float(u)


def _sigmoid(z: np.ndarray) -> np.ndarray:
    return 0.5 * (1.0 + np.tanh(0.5 * z))


def loglik(u: np.ndarray, y: np.ndarray, u50: float, b: float) -> float:
    """Bernoulli log-likelihood of outcomes y (n,) 0/1 at axis values u (n,) under (u50, b)."""
    z = b * (u - u50)
    # log σ(z) = −log(1 + e^−z), log(1 − σ(z)) = −log(1 + e^z): stable via logaddexp
    return float(-np.sum(y * np.logaddexp(0.0, -z) + (1 - y) * np.logaddexp(0.0, z)))


def separation(u: np.ndarray, y: np.ndarray) -> tuple[float, float, float] | None:
    """(u_pass, u_fail, sign) when the outcomes are (quasi-)separated, else None.

    sign is −1 when success lies below (success falls as u grows), +1 when above; u_pass is
    the passing value nearest the failures, u_fail the failing value nearest the passes.
    """
    ok, bad = u[y > 0.5], u[y < 0.5]
    if len(ok) == 0 or len(bad) == 0:
        return None
    for sign, below, above in ((-1.0, ok, bad), (1.0, bad, ok)):
        if below.max() <= above.min():
            t, a, c = float(below.max()), float(below.max()), float(above.min())
            if t == c:  # a tie at t (quasi-separation): the bracket is t's two neighbours
                lower, upper = u[u < t], u[u > t]
                a = float(lower.max()) if len(lower) else t
                c = float(upper.min()) if len(upper) else t
            return (a, c, sign) if sign < 0 else (c, a, sign)
    return None


def _profile(u: np.ndarray, y: np.ndarray, u50: float, b_max: float) -> float:
    """The profile: the largest ℓ(u50, b) over b (concave in b), within |b| <= b_max."""
    res = minimize_scalar(
        lambda b: -loglik(u, y, u50, b), bounds=(-b_max, b_max), method="bounded",
        options={"xatol": 1e-10 * b_max},
    )  # fmt: skip
    return -float(res.fun)


def fit_logistic(  # long: the fit, then the two ends of the interval
    x: Sequence[float],
    y: Sequence[float],
    *,
    log: bool,
    lo: float | None = None,
    hi: float | None = None,
) -> Fit | None:
    """Fit P(success) = σ(b (u − u50)) to runs at x (factor units) with outcomes y (0/1).

    Args:
        x: (n,) the factor's value of each run (> 0 on a log axis).
        y: (n,) 1 for success, 0 for failure.
        log: fit on log10 x.
        lo: low end of the range searched for the interval (default: the lowest x).
        hi: its high end (default: the highest x).

    Returns:
        The fit, or None when the runs are all one outcome (no crossing to estimate).
    """
    u, yy = _axis(np.asarray(x, dtype=float), log), np.asarray(y, dtype=float)
    if len(u) == 0 or yy.min() == yy.max():
        return None
    u_lo = float(_axis(np.array([lo if lo is not None else np.min(x)]), log)[0])
    u_hi = float(_axis(np.array([hi if hi is not None else np.max(x)]), log)[0])
    sep = separation(u, yy)
    if sep is not None:
        a, c = sorted(sep[:2])
        tied = u[(u > a) & (u < c)]  # quasi-separation: the step is at the tied level
        mid = float(tied[0]) if len(tied) else 0.5 * (a + c)
        xs = np.asarray(x, dtype=float)  # the bracket's ends as tried, not through the axis
        return Fit(
            _unaxis(mid, log), float(xs[u == a][0]), float(xs[u == c][0]),
            sep[2] * math.inf, True, (False, False), len(u), log,
        )  # fmt: skip
    span = max(u_hi - u_lo, float(np.ptp(u)), 1e-12)
    scale = 1.0 / span
    centre = 0.5 * (u.min() + u.max())
    t = (u - centre) * scale  # fitted as z = a + b' t (well conditioned), then u50 = −a / b'

    def nll(p: np.ndarray) -> float:
        z = p[0] + p[1] * t
        return float(np.sum(yy * np.logaddexp(0.0, -z) + (1 - yy) * np.logaddexp(0.0, z)))

    def grad(p: np.ndarray) -> np.ndarray:
        r = _sigmoid(p[0] + p[1] * t) - yy
        return np.array([r.sum(), (r * t).sum()])

    res = minimize(nll, np.zeros(2), jac=grad, method="BFGS", options={"gtol": 1e-10})
    a, b1 = float(res.x[0]), float(res.x[1])
    if b1 == 0.0:  # no trend at all: no crossing
        return None
    u50, b = centre - a / b1 * span, b1 * scale
    l_max = -float(res.fun)
    b_max = max(200.0 * abs(b), 1e3 * scale)

    def excess(t: float) -> float:
        return 2.0 * (l_max - _profile(u, yy, t, b_max)) - CHI2_95

    ends, open_ = [], []
    for edge in (min(u_lo, u50) - span, max(u_hi, u50) + span):
        if excess(edge) < 0:
            ends.append(edge)
            open_.append(True)
        else:
            ends.append(brentq(excess, min(u50, edge), max(u50, edge), xtol=1e-9 * span))
            open_.append(False)
    return Fit(
        _unaxis(u50, log), _unaxis(ends[0], log), _unaxis(ends[1], log), b, False,
        (open_[0], open_[1]), len(u), log,
    )  # fmt: skip


def slope_low(fit: Fit, x: Sequence[float], y: Sequence[float], level: float = 1.0) -> float:
    """The smallest |b| whose profile is within `level` / 2 of the best (1.0: about 1 σ).

    The lower end of the slope's profile-likelihood interval, max over u50 of ℓ(u50, b) for
    each b, per axis unit: a slope the data cannot rule out, shallower than the fitted one.
    Few runs near a steep transition make |b̂| too steep more often than not; designs sized
    with this bound are not. `fit` is fit_logistic's of the same runs (not separated).

    Args:
        fit: the fit of x, y.
        x: (n,) factor values (as for fit_logistic).
        y: (n,) outcomes 0/1.
        level: the likelihood-ratio statistic's bound (χ²₁ quantile).
    """
    u, yy = _axis(np.asarray(x, dtype=float), fit.log), np.asarray(y, dtype=float)
    b_hat = abs(fit.slope)
    if not math.isfinite(b_hat) or b_hat == 0:
        return b_hat
    sign = -1.0 if fit.slope < 0 else 1.0
    span = max(float(np.ptp(u)), 1e-12)

    def profile(beta: float) -> float:  # max over u50 within the data's range ± its span
        res = minimize_scalar(
            lambda c: -loglik(u, yy, c, sign * beta),
            bounds=(u.min() - span, u.max() + span), method="bounded",
            options={"xatol": 1e-9 * span},
        )  # fmt: skip
        return -float(res.fun)

    l_max = profile(b_hat)
    floor = 1e-3 * b_hat
    low = 2.0 * (l_max - profile(floor)) - level
    if not low > 0:  # a curve 1000× flatter fits as well (or NaN): no lower bound
        return floor
    return float(brentq(lambda b: 2.0 * (l_max - profile(b)) - level, floor, b_hat,
                        xtol=1e-6 * b_hat))  # fmt: skip
