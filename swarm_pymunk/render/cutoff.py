"""The steps a hard cutoff puts into the energy E, so that plots can take them out.

With the paper's hard cutoff (eq. 4), g = gain · r^-k1 switches on at full height
g(δ) = gain · δ^-k1 the moment a pair comes within δ, and off when it leaves: E steps by
±g(δ) per pair although no force did work. Likewise a proximity edge (eq. 5) adds
gain · ε'^-k2 when it enters the band r ≥ ε − ε'. E minus these steps is the energy of
the same forces with each potential shifted to zero at its cutoff: continuous, and
non-increasing along ideal solutions (Prop. 5.2). Pure numpy and scipy.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result


def cutoff_steps(result: Result) -> np.ndarray | None:
    """Per saved frame, the part of E that is the hard cutoffs' steps.

    Args:
        result: the run (positions, alive, G_d edges and the control block are read).

    Returns:
        (T,) float64: g(δ) · #(pairs closer than δ) + gain · ε'^-k2 · #(G_d edges with
        r ≥ ε − ε'), counted over live robots; None when no interaction has a hard cutoff.
    """
    control = result.scenario.control
    rep, prox = control.repulsion, control.proximity
    rep = rep if rep is not None and rep.cutoff == "hard" else None
    prox = prox if prox is not None and prox.cutoff == "hard" else None
    edges = np.asarray(result.edges, dtype=np.int64).reshape(-1, 2)
    if rep is None and (prox is None or not len(edges)):
        return None
    from swarm_pymunk.results.storeread import frame_blocks

    steps = np.zeros(len(result.positions))
    for k0, block in frame_blocks(result.positions):  # a chunk at a time (long runs)
        pos = np.asarray(block, dtype=float)
        alive = np.asarray(result.alive[k0 : k0 + len(pos)], dtype=bool)
        steps[k0 : k0 + len(pos)] = _steps(
            pos, alive & np.isfinite(pos).all(axis=-1), rep, prox, edges
        )
    return steps


def _steps(
    pos: np.ndarray, alive: np.ndarray, rep: Any, prox: Any, edges: np.ndarray
) -> np.ndarray:
    """The cutoffs' steps of frames pos (F, N, 2) with alive (F, N), (F,)."""
    steps = np.zeros(len(pos))
    if rep is not None:
        step = rep.gain * rep.range ** (-rep.exponent)
        counts = [_pairs_within(p[a], rep.range) for p, a in zip(pos, alive, strict=True)]
        steps += step * np.asarray(counts, dtype=float)
    if prox is not None and len(edges):
        step = prox.gain * prox.band_width ** (-prox.exponent)
        both = alive[:, edges[:, 0]] & alive[:, edges[:, 1]]  # (F, E)
        r = np.linalg.norm(pos[:, edges[:, 0]] - pos[:, edges[:, 1]], axis=-1)
        steps += step * np.sum(both & (r >= prox.range - prox.band_width), axis=1)
    return steps


def _pairs_within(q: np.ndarray, delta: float) -> int:
    """Number of pairs of points q (M, 2) closer than δ."""
    from scipy.spatial import cKDTree

    if len(q) < 2:
        return 0
    pairs = cKDTree(q).query_pairs(delta, output_type="ndarray").reshape(-1, 2)
    if not len(pairs):
        return 0
    r = np.hypot(*(q[pairs[:, 0]] - q[pairs[:, 1]]).T)
    return int(np.count_nonzero(r < delta))
