"""The values a swept key takes: a list, a linspace, a logspace, or sampled points."""

from __future__ import annotations

from typing import Any

import numpy as np

from swarm_pymunk.sweep.spec import Linspace, Logspace, Sample

__all__ = ["clean_float", "parameter_values", "sample_points"]


def clean_float(x: float) -> float:
    """Round away float noise (0.30000000000000004 -> 0.3): 12 significant digits."""
    return float(f"{x:.12g}")


def parameter_values(values: list[Any] | Linspace | Logspace) -> list[Any]:
    """The concrete values of one gridded key.

    linspace and logspace follow numpy (logspace is in decades: 10**a .. 10**b). A linspace
    between integers whose points are all integers yields ints (`[2, 8, 4]` -> 2, 4, 6, 8).
    """
    if isinstance(values, Linspace):
        a, b, n = values.linspace
        pts = [clean_float(v) for v in np.linspace(a, b, n)]
        if float(a).is_integer() and float(b).is_integer() and all(p.is_integer() for p in pts):
            return [int(p) for p in pts]
        return pts
    if isinstance(values, Logspace):
        a, b, n = values.logspace
        return [clean_float(v) for v in np.logspace(a, b, n)]
    return list(values)


def sample_points(sample: Sample) -> list[dict[str, float]]:
    """`sample.n` points in `sample.ranges`, reproducible from `sample.seed`.

    latin: for each key independently, the unit interval is cut into n strata and each
    stratum holds exactly one point (a random permutation pairs the strata across keys).
    """
    rng = np.random.default_rng(sample.seed)
    n = sample.n
    columns: dict[str, np.ndarray] = {}
    for key, (lo, hi) in sample.ranges.items():
        if sample.method == "latin":
            u = (rng.permutation(n) + rng.random(n)) / n
        else:
            u = rng.random(n)
        if key in sample.log:
            a, b = np.log10(lo), np.log10(hi)
            columns[key] = 10.0 ** (a + u * (b - a))
        else:
            columns[key] = lo + u * (hi - lo)
    return [{k: clean_float(float(c[i])) for k, c in columns.items()} for i in range(n)]


# ---------------------------------------------------------------- keys
