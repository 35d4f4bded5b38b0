"""Coverage of the atlas's refined 95 % interval on synthetic factors with a known threshold.

    python benchmarks/atlas_coverage.py [--reps 400] [--precision 0.05] [--json out.json]

Each replication runs `swarm_pymunk.atlas.refine.refine` (the atlas's own refinement, with
its defaults: budget 120, batch 4) from a screening of three seeds at the bracket's two
ends, on a factor whose success is a known function of the factor and of the seed, with an
independent seed stream per replication:

* ramp: the one-robot scenario of tests/test_atlas_refine.py as a pure model: success iff
  x >= 4.7 + jx, jx uniform in ±0.25 per seed, so P(success) rises linearly from 0 at 4.45
  to 1 at 4.95 (not a logistic: the fitted model is misspecified) and is 50 % at exactly
  4.7; linear axis, bracket 4.5-5.0, a breaking point below the nominal;
* probit: success iff ln x < ln 0.037 + 0.15 z, z standard normal per seed: 50 % at 0.037,
  log axis, bracket 0.03-0.1, a breaking point above the nominal.

It prints, per factor, the coverage (the fraction of replications whose interval holds the
truth) with its Clopper-Pearson 95 % interval, how the refinements stopped, the median
number of runs and the median relative half-width. The interval is the estimation batch's
(`refine`'s module docstring); the budget is raised with --budget.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import sys
import time
from collections import Counter

import numpy as np
from scipy.stats import beta

from swarm_pymunk.atlas.refine import refine


def clopper_pearson(k: int, n: int, level: float = 0.95) -> tuple[float, float]:
    """The exact binomial interval of k successes in n trials."""
    a = (1 - level) / 2
    low = float(beta.ppf(a, k, n - k + 1)) if k > 0 else 0.0
    high = float(beta.ppf(1 - a, k + 1, n - k)) if k < n else 1.0
    return low, high


def _ramp(rep: int):
    def evaluate(cells):
        return [
            (x, s, x >= 4.7 + 0.5 * (float(np.random.default_rng([rep, s]).random()) - 0.5))
            for x, s in cells
        ]

    return evaluate, (5.0, 4.5), (4.5, 5.0), False, 4.7


def _probit(rep: int):
    def evaluate(cells):
        z = {s: float(np.random.default_rng([rep, s, 7]).standard_normal()) for _, s in cells}
        return [(x, s, math.log(x) < math.log(0.037) + 0.15 * z[s]) for x, s in cells]

    return evaluate, (0.03, 0.1), (0.01, 0.03, 0.1), True, 0.037


FACTORS = {"ramp": _ramp, "probit": _probit}


def replicate(name: str, rep: int, precision: float, budget: int) -> dict:
    evaluate, bracket, ladder, log, truth = FACTORS[name](rep)
    screen = evaluate([(x, s) for x in ladder for s in (0, 1, 2)])
    r = refine(evaluate, bracket=bracket, data=screen, log=log, precision=precision, budget=budget)
    lo, hi = (r.fit.ci_low, r.fit.ci_high) if r.fit is not None else (min(bracket), max(bracket))
    return {
        "covered": bool(lo <= truth <= hi),
        "stop": r.stop,
        "runs": r.runs,
        "halfwidth": r.fit.halfwidth() if r.fit is not None else math.inf,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=400)
    ap.add_argument("--precision", type=float, default=0.05)
    ap.add_argument("--budget", type=int, default=120)
    ap.add_argument("--factor", choices=sorted(FACTORS), action="append")
    ap.add_argument("--json", help="write the figures to this file")
    args = ap.parse_args(argv)
    report = {"reps": args.reps, "precision": args.precision, "budget": args.budget}
    for name in args.factor or list(FACTORS):
        t0 = time.perf_counter()
        got = [replicate(name, k, args.precision, args.budget) for k in range(args.reps)]
        k = sum(g["covered"] for g in got)
        low, high = clopper_pearson(k, len(got))
        stops = Counter(g["stop"] for g in got)
        runs = statistics.median(g["runs"] for g in got)
        hw = statistics.median(g["halfwidth"] for g in got)
        within = sum(g["halfwidth"] <= args.precision for g in got)
        print(
            f"{name}: coverage {k}/{len(got)} = {k / len(got):.3f} "
            f"(95 % CI {low:.3f}-{high:.3f}); stops {dict(stops)}; "
            f"within ±{args.precision:g}: {within}; median runs {runs:g}, "
            f"median half-width {hw:.4f}; {time.perf_counter() - t0:.0f} s"
        )
        report[name] = {
            "covered": k, "coverage": k / len(got), "ci": [low, high], "stops": dict(stops),
            "within": within, "median_runs": runs, "median_halfwidth": hw,
        }  # fmt: skip
    if args.json:
        with open(args.json, "w", encoding="utf-8") as fh:
            json.dump(report, fh, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
