"""Refinement of a breaking point on a synthetic factor whose threshold is known exactly."""

from __future__ import annotations

import math

import numpy as np
import pytest

from swarm_pymunk.atlas.refine import duration_cells, refine, side_rates

X0, SIGMA = 0.037, 0.15
"""Run `seed` at x succeeds iff ln x < ln X0 + SIGMA z_seed: P(success) = Φ(ln(X0 / x) / SIGMA),
so success is 50 % at exactly X0, with seed-dependent noise."""


def _z(seed: int) -> float:
    return float(np.random.default_rng(seed).standard_normal())


def _evaluate(cells: list[tuple[float, int]]) -> list[tuple[float, int, bool]]:
    return [(x, s, math.log(x) < math.log(X0) + SIGMA * _z(s)) for x, s in cells]


SCREEN = _evaluate([(x, s) for x in (0.01, 0.03, 0.1) for s in (0, 1, 2)])


def test_the_known_threshold_is_inside_the_interval_which_shrinks_with_precision() -> None:
    coarse = refine(_evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.1)
    fine = refine(_evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.02, budget=400)
    for r, p in ((coarse, 0.1), (fine, 0.02)):
        assert r.stop == "precision" and not r.fit.separated
        assert r.fit.ci_low < X0 < r.fit.ci_high
        assert r.fit.halfwidth() <= p
    assert fine.fit.ci_high - fine.fit.ci_low < 0.5 * (coarse.fit.ci_high - coarse.fit.ci_low)
    added = fine.data[len(SCREEN) - 3 :]  # the screening's runs in the bracket come first
    assert fine.runs == len(added) > coarse.runs and len({s for _, s, _ in added}) == len(added)


def test_the_budget_stops_the_refinement() -> None:
    r = refine(_evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.001, budget=20)
    assert r.stop == "budget" and r.runs <= 20 and r.fit.halfwidth() > 0.001


def test_an_integer_factor_ends_on_two_adjacent_integers_with_their_rates() -> None:
    def evaluate(cells):  # succeeds iff x + 2 z < 13.4: 50 % at 13.4, so between 13 and 14
        return [(x, s, x + 2 * _z(s) < 13.4) for x, s in cells]

    screen = evaluate([(x, s) for x in (10.0, 20.0) for s in (0, 1, 2)])
    r = refine(evaluate, bracket=(10, 20), data=screen, log=False, integer=True, budget=200)
    assert r.stop == "adjacent" and r.integer == (13, 14)
    rates = side_rates(r.data)
    assert rates[13.0][1] >= 12 and rates[14.0][1] >= 12


def test_the_duration_check_takes_the_cells_either_side_of_the_estimate() -> None:
    r = refine(_evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.05)
    cells = duration_cells(r, cells=4, seeds=3)
    xs = [x for x, _ in cells]
    assert len(xs) == 4 and sum(x <= r.fit.estimate for x in xs) == 2
    assert all(len(s) <= 3 and (x, s[0]) in {(d[0], d[1]) for d in r.data} for x, s in cells)


def test_separated_screening_is_bisected_on_the_log_axis() -> None:
    seen: list[float] = []

    def evaluate(cells):
        seen.extend(x for x, _ in cells)
        return [(x, s, x < 0.05) for x, s in cells]  # a clean step: no noise at all

    screen = evaluate([(x, s) for x in (0.01, 0.1) for s in (0, 1)])
    r = refine(evaluate, bracket=(0.01, 0.1), data=screen, log=True, budget=40)
    assert seen[4] == pytest.approx(math.sqrt(0.001), rel=1e-5)  # the geometric midpoint
    assert r.fit.separated and r.fit.ci_low < 0.05 <= r.fit.ci_high and r.stop == "budget"
