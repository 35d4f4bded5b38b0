"""The clipped power law that eq. 4, eq. 5 and the obstacle push share, written once.

Each law is g = gain · x^-k of a distance x > 0 (eq. 4: x = r; eq. 5: the gap x = ε − r;
obstacles: x = d), acting while x is below an edge (δ; ε'; the obstacle range), with

* x clipped below `floor` (the clipped pairs are counted), so g and the force stay finite;
* `smooth`: value and slope shifted to zero at the edge, g_s(x) = g(x) − g(edge) − g'(edge)
  (x − edge), so the energy is continuous where a pair enters or leaves the law.

The force magnitude is −dg/dx = gain · k · x^-(k+1), minus gain · k · edge^-(k+1) when
smooth. The law is read from its record's fields `exponent` (k), `gain`, `floor`, `smooth`
(`potentials.RepulsionLaw`, `potentials.ProximityLaw`, `obstacles.ObstacleLaw`); the edge is
passed beside it.

Two forms of the one formula: `scalar_law` builds the scalar numba functions a kernel
inlines, `push_array` / `potential_array` are the numpy reference's (powers by the C
library's pow). They agree to rounding. A kernel chooses how x^-n is computed (the one
place the forms differ in rounding), so that each keeps the bits its runs, and the
regression goldens, have always had.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def ipow(x, n):
    """X ** n for a small non-negative integer n, by n multiplications."""
    out = 1.0
    for _ in range(n):
        out *= x
    return out


@njit(cache=True, inline="always")
def reciprocal_power(x, n):
    """X^-n as (1/x)^n by n multiplications: the pair kernel's rounding."""
    return ipow(1.0 / x, n)


@njit(cache=True, inline="always")
def inverse_power(x, n):
    """X^-n as numba's x ** -n (x^n by squaring, then 1/·): the obstacle kernel's rounding."""
    return x**-n


class ScalarLaw(NamedTuple):
    """The scalar law's four functions, inlined into a kernel (`scalar_law`).

    edge_slope(edge, law): what `smooth` subtracts from the force, gain · k · edge^-(k+1)
    (0 without it); edge_value(edge, law): g at the edge, gain · edge^-k (0 without it);
    push(x, law, slope): −dg/dx at one distance x, clipped at the floor, with slope =
    edge_slope; potential(x, edge, law, value, slope): g at one distance x, whose
    −dg/dx is `push` (linear below the floor).
    """

    edge_slope: object
    edge_value: object
    push: object
    potential: object


def scalar_law(power) -> ScalarLaw:
    """The clipped power law on scalars, with x^-n computed by the numba function `power`.

    Each kernel keeps the powers it was written with (`reciprocal_power` for the pairs,
    `inverse_power` for obstacles): the same formula, the bits its runs have always had.
    """

    @njit(inline="always")
    def edge_slope(edge, law):
        if law.smooth:
            return law.gain * law.exponent * power(edge, law.exponent + 1)
        return 0.0

    @njit(inline="always")
    def edge_value(edge, law):
        if law.smooth:
            return law.gain * power(edge, law.exponent)
        return 0.0

    @njit(inline="always")
    def push(x, law, slope):
        xc = max(x, law.floor)
        return law.gain * law.exponent * power(xc, law.exponent + 1) - slope

    @njit(inline="always")
    def potential(x, edge, law, value, slope):
        xc = max(x, law.floor)
        g = law.gain * power(xc, law.exponent)
        if law.smooth:
            g = g - value + slope * (xc - edge)
        if x < law.floor:  # the floor's constant push: a potential linear in the overshoot
            g += (law.gain * law.exponent * power(law.floor, law.exponent + 1) - slope) * (
                law.floor - x
            )
        return g

    return ScalarLaw(edge_slope, edge_value, push, potential)


def push_array(x: np.ndarray, edge: float, law) -> tuple[np.ndarray, int]:
    """−dg/dx at distances x (P,), and how many of them were clipped at the floor."""
    k, gain = law.exponent, law.gain
    clipped = x < law.floor
    xc = np.maximum(x, law.floor)
    mag = gain * k * xc ** (-k - 1)
    if law.smooth:
        mag = mag - gain * k * edge ** (-k - 1)
    return mag, int(np.count_nonzero(clipped))


def potential_array(x: np.ndarray, edge: float, law) -> np.ndarray:
    """The potential g at distances x (P,) whose −dg/dx is `push_array` everywhere.

    Below the floor the push is the floor's, constant, so g grows linearly there (and the
    energy E of eq. 8 stays the integral of the force the robots feel).
    """
    k, gain = law.exponent, law.gain
    xc = np.maximum(x, law.floor)
    g = gain * xc ** (-k)
    slope = gain * k * edge ** (-k - 1) if law.smooth else 0.0
    if law.smooth:
        g = g - gain * edge ** (-k) + slope * (xc - edge)
    below = x < law.floor
    if not np.any(below):
        return g
    push_at_floor = gain * k * float(law.floor) ** (-k - 1) - slope
    return g + push_at_floor * np.where(below, law.floor - x, 0.0)
