"""The counter-based hash behind every seeded draw: splitmix64, written once.

`splitmix64` is one numba function that both sides call: the compiled kernels inline it on
uint64 scalars, and numpy code (the sensing reference, `robots.limits`) calls it on uint64
arrays; the arithmetic wraps modulo 2^64 either way, so both see the same bits.

A draw for the pair (i, j) of stream s at tick t is `uniform(stream_hash(seed, t, s), i, j)`:
it depends on nothing else, so it never changes when other robots move, join or leave.
"""

from __future__ import annotations

import numpy as np
from numba import njit

MASK64 = 0xFFFFFFFFFFFFFFFF
STREAM_SALT = 0x632BE59BD9B4E019
"""Multiplier that spreads stream numbers over the seed's bits."""


@njit(cache=True, inline="always")
def splitmix64(x):
    """The splitmix64 finaliser of x: a uint64 scalar or array (wrapping arithmetic)."""
    x = x + np.uint64(0x9E3779B97F4A7C15)
    x = (x ^ (x >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    x = (x ^ (x >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


@njit(cache=True, inline="always")
def uniform(h, i, j):
    """Uniform numbers in (0, 1) for the pairs (i, j) of the tick-and-stream key h.

    h: uint64 (`stream_hash`); i, j: uint64 scalars or arrays of one shape. The top 53 bits
    of the pair's hash, centred in their interval (never exactly 0 or 1).
    """
    x = splitmix64(h ^ i)
    x = splitmix64(x ^ (j * np.uint64(0xD6E8FEB86659FD93)))
    return ((x >> np.uint64(11)) * 1.0 + 0.5) * (1.0 / 9007199254740992.0)


def stream_hash(seed: int, tick: int, stream: int) -> int:
    """The key that stream `stream`'s pair hashes start from at `tick`, as a uint64 value."""
    h = splitmix64(np.uint64((seed & MASK64) ^ ((stream * STREAM_SALT) & MASK64)))
    return int(splitmix64(np.uint64(h) ^ np.uint64(tick & MASK64)))


def pair_uniforms(
    seed: int, tick: int, src: np.ndarray, dst: np.ndarray, stream: int
) -> np.ndarray:
    """Uniform numbers in (0, 1), one per pair, from a hash of (seed, tick, src, dst, stream).

    src, dst: (P,) int64. Returns (P,) float64; the value of a pair never depends on others.
    """
    h = np.uint64(stream_hash(seed, tick, stream))
    return uniform(h, src.astype(np.uint64), dst.astype(np.uint64))
