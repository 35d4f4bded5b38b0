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
    # one seed stream: a 95 % interval misses 1 time in 20, and this stream's does at ±3 %
    # and ±2.5 % (by 0.6 % and 0.06 %); how often over 1000 streams: atlas_coverage.py
    coarse = refine(_evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.1)
    fine = refine(
        _evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.02, budget=1000
    )
    for r, p in ((coarse, 0.1), (fine, 0.02)):
        assert r.stop == "precision" and not r.fit.separated
        assert r.fit.ci_low < X0 < r.fit.ci_high
        assert r.fit.halfwidth() <= p
        assert r.fit.n == len(r.estimation) == r.planned  # fitted to the batch alone
    assert fine.fit.ci_high - fine.fit.ci_low < 0.5 * (coarse.fit.ci_high - coarse.fit.ci_low)
    assert len(fine.estimation) > 4 * len(coarse.estimation)  # n grows as 1 / precision²
    added = fine.data[len(SCREEN) - 3 :]  # the screening's runs in the bracket come first
    assert fine.runs == len(added) > coarse.runs and len({s for _, s, _ in added}) == len(added)


def test_the_estimation_batch_is_fixed_before_it_is_run() -> None:
    # two worlds that agree on every location run and differ on the estimation runs: the
    # batch (its points, its size, its seeds) is the same in both, asked for in one call,
    # and the published fit reads the batch alone
    calls: dict[str, list[list[tuple[float, int]]]] = {"same": [], "flipped": []}

    def world(name: str):
        def evaluate(cells):
            calls[name].append(list(cells))
            got = _evaluate(cells)
            if name == "flipped" and len(calls[name]) == len(calls["same"]):  # the batch
                top = max(x for x, _ in cells)
                return [(x, s, ok or x == top) for x, s, ok in got]  # its highest point passes
            return got

        return evaluate

    same = refine(world("same"), bracket=(0.03, 0.1), data=SCREEN, log=True)
    flipped = refine(world("flipped"), bracket=(0.03, 0.1), data=SCREEN, log=True)
    assert calls["same"] == calls["flipped"] and len(calls["same"]) >= 2
    batch = calls["same"][-1]
    assert [(x, s) for x, s, _ in same.estimation] == batch
    assert len(batch) == same.planned and len({x for x, _ in batch}) == 5
    assert min(s for _, s in batch) > max(s for c in calls["same"][:-1] for _, s in c)
    assert same.located == flipped.located  # the design came from the location runs
    assert same.fit.estimate != flipped.fit.estimate  # ... and the estimate from the batch
    assert same.fit.n == flipped.fit.n == len(batch)


def test_the_budget_stops_the_refinement() -> None:
    r = refine(_evaluate, bracket=(0.03, 0.1), data=SCREEN, log=True, precision=0.001, budget=60)
    assert r.stop == "budget" and r.runs <= 60 and r.planned > 60 - len(r.data) + len(SCREEN)
    assert r.fit.halfwidth() > 0.001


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
    r = refine(evaluate, bracket=(0.01, 0.1), data=screen, log=True)
    assert seen[4] == pytest.approx(math.sqrt(0.001), rel=1e-5)  # the geometric midpoint
    # bisected until the step is inside ±5 %, then an estimation batch spanning twice that
    # bracket: separated again, its interval the batch's two points either side of 0.05
    assert r.located.separated and r.located.halfwidth() <= 0.05
    assert r.fit.separated and r.fit.ci_low < 0.05 <= r.fit.ci_high and r.stop == "precision"
    assert r.fit.n == len(r.estimation) >= 40 and r.fit.ci_high / r.fit.ci_low < 1.1


ONE = """\
name: one-robot
duration: 0.02
physics: {dt: 0.01}
control: {shape_gain: 1.0e-9}
robots:
  count: 1
  radius: 0.2
  start: {kind: positions, xy: [[5.0, 0.0]]}
shape: {kind: circle, center: [0.0, 0.0], radius: 5.0}
metrics: {tolerance: 0.3}
"""
# One robot started at 5 m from the centre, jittered by the atlas's ±0.25 m per seed, for two
# ticks with next to no shape force (it does not move, so 2.5× the duration changes
# nothing). With the circle's radius R as the factor it is on ∂S (within 0.3 m) iff
# |5 + jx − R| <= 0.3 (jx uniform in ±0.25; jy adds < 0.007 m): success is 50 % at R = 5.302
# and at R = 4.702 (the median of |start| is 5.00212 m), noisy from seed to seed.


def test_a_known_threshold_of_a_real_scenario_is_inside_the_interval(tmp_path) -> None:
    from swarm_pymunk.atlas.design import Factor, plan_for
    from swarm_pymunk.atlas.modes import criteria_for
    from swarm_pymunk.atlas.points import Settings, find_points
    from swarm_pymunk.atlas.stage import _Cells
    from swarm_pymunk.atlas.study import _Runs
    from swarm_pymunk.input.scenario import load_scenario
    from swarm_pymunk.sweep.store import Store

    (tmp_path / "one.yaml").write_text(ONE)
    scenario = load_scenario(tmp_path / "one.yaml")
    plan = plan_for(scenario)
    assert plan.fixed == {"robots.start.jitter": 0.25}
    f = Factor("radius", "circle radius (m)", "shape.radius", (4.0, 4.5, 5.0, 5.5, 6.0), 5.0)
    crit = [c for c in criteria_for(scenario, f.key) if c.mode == "reached"]
    execute = {"workers": 1, "scheduler": None, "progress": None, "memory_limit": None}
    widths, fits = [], []
    with Store(tmp_path / "results.sqlite") as store:
        runs = _Runs(tmp_path / "one.yaml", plan, store, {**execute, "parallel": 1})
        ladder = runs.expand({f.key: list(f.levels)}, {})
        runs.run(ladder)
        pairs = zip(runs.rows(ladder), ladder, strict=True)
        rows = [{**r, f.key: s.overrides[f.key]} for r, s in pairs]
        for precision in (0.05, 0.01):
            settings = Settings(precision, budget=400, duration=plan.duration)
            points = find_points(f, rows, crit, _Cells(runs), settings)
            got = {p.side: p for p in points if p.mode == "reached"}
            assert set(got) == {"above", "below"}
            for p in got.values():
                assert p.refined.stop == "precision" and p.fit.halfwidth() <= precision
                assert p.fit.n == len(p.refined.estimation)  # the batch alone
                assert p.duration_sensitive is False  # two ticks or five: the same runs
            widths.append({s: p.fit.ci_high - p.fit.ci_low for s, p in got.items()})
            fits.append({s: p.fit for s, p in got.items()})
    # the truth: the median distance of the jittered start, 5.00212 m (jy adds jy² / 10),
    # ± the tolerance. At ±5 % (40 runs a side, the smallest batch) both intervals hold it;
    # at ±1 % (about 200 and 340 runs) 'below' does (4.692-4.755) and 'above' misses by
    # 0.002 m (5.304-5.359): the two sides draw the same seeds, whose jitter sample's median
    # is 0.025 m high, so both estimates sit high together. How often such an interval
    # holds the truth: benchmarks/atlas_coverage.py (95 % over 1000 streams).
    above, below = 5.0 + 0.00212 + 0.3, 5.0 + 0.00212 - 0.3
    assert fits[0]["above"].ci_low < above < fits[0]["above"].ci_high
    assert fits[0]["below"].ci_low < below < fits[0]["below"].ci_high
    assert fits[1]["below"].ci_low < below < fits[1]["below"].ci_high
    assert abs(fits[1]["above"].estimate - above) < 0.01 * above
    assert all(widths[1][s] < 0.6 * widths[0][s] for s in ("above", "below"))


def test_the_interval_covers_the_truth_in_about_95_percent_of_replications() -> None:
    # the one-robot scenario's step as a pure model (success iff x >= 4.7 + jx, jx uniform
    # in ±0.25), replicated with 100 independent seed streams: the estimation batch's
    # interval holds 4.7 in 94 of them (over 1000: benchmarks/atlas_coverage.py); the
    # earlier rule, stopping on the first narrow interval, held it in 90
    # (a binomial count of 100 at 95 % falls below 91 about 3 % of the time)
    def replicate(rep: int) -> bool:
        def u(seed: int) -> float:
            return float(np.random.default_rng([rep, seed]).random())

        def evaluate(cells):
            return [(x, s, x >= 4.7 + 0.5 * (u(s) - 0.5)) for x, s in cells]

        screen = evaluate([(x, s) for x in (4.5, 5.0) for s in (0, 1, 2)])
        r = refine(evaluate, bracket=(5.0, 4.5), data=screen, log=False, precision=0.05)
        return r.fit.ci_low < 4.7 < r.fit.ci_high

    coverage = np.mean([replicate(k) for k in range(100)])
    assert 0.91 <= coverage <= 1.0


def test_a_breaking_point_that_moves_with_the_run_length_is_followed_and_flagged() -> None:
    # success iff ln x < ln(X0 · g(duration)) + SIGMA z_seed: the 50 % point is X0 at 120 s
    # and 2 X0 at 300 s, beyond every cell the duration check reruns beside X0
    from swarm_pymunk.atlas.design import Factor
    from swarm_pymunk.atlas.modes import Criterion
    from swarm_pymunk.atlas.points import Settings, find_points

    f = Factor("ground_friction", "μ", "physics.ground_friction", (0.0, 0.01, 0.03, 0.1), 0.0)

    def rows(_f, cells, duration):
        x50 = X0 * (2.0 if duration > 200 else 1.0)
        met = [x == 0 or math.log(x) < math.log(x50) + SIGMA * _z(s) for x, s in cells]
        return [
            {"status": "completed", "seed": s, f.key: x, "boundary_error_max": 0.05 if ok else 0.5}
            for (x, s), ok in zip(cells, met, strict=True)
        ]

    ladder = rows(f, [(x, s) for x in f.levels for s in (0, 1, 2)], 120.0)
    crit = [Criterion("reached", "reached ∂S", "boundary_error_max", high=0.1)]
    (p, _all) = find_points(f, ladder, crit, rows, Settings(duration=120.0))
    assert p.fit.ci_low < X0 < p.fit.ci_high and p.refined.bracket == (0.03, 0.1)
    assert p.duration_changed > 0 and p.duration_fit is not None
    assert p.duration_interval is not None and p.duration_sensitive is True
    lo, hi = p.duration_interval  # bisected on one cell's four seeds: their crossing, which
    assert p.fit.ci_high < lo < hi  # lies within a sample median's spread of the truth's
    assert abs(math.log(p.duration_value / (2 * X0))) < SIGMA  # (0.067 for 0.074 here)
    assert p.record()["duration_estimate"] == p.duration_value > p.fit.ci_high
    assert p.record()["duration_interval"] == [lo, hi]
