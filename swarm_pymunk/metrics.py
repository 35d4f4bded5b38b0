"""Diagnostics of a formation, as pure functions over arrays (names of DESIGN.md §4).

Positions (N, 2) in metres; per-frame series are (T,) arrays.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

FINAL_METRICS = (
    "boundary_error_mean",
    "boundary_error_max",
    "on_boundary_fraction",
    "min_separation",
    "spacing_cv",
    "max_edge_length",
    "edges_kept",
    "energy_final",
    "energy_increase_max",
    "converged_time",
    "contacts",
    "wall_time",
)
"""Final metrics of DESIGN.md §4, in table order."""


def nearest_neighbour_distances(q: np.ndarray) -> np.ndarray:
    """(N,) distance from each robot to its nearest neighbour, m (inf for a lone robot)."""
    if len(q) < 2:
        return np.full(len(q), np.inf)
    d, _ = cKDTree(q).query(q, k=2)
    return d[:, 1]


def min_pair_distance(q: np.ndarray) -> float:
    """Smallest centre-to-centre distance among positions q (N, 2), m."""
    return float(nearest_neighbour_distances(q).min()) if len(q) > 1 else float("inf")


def spacing_cv(q: np.ndarray) -> float:
    """Coefficient of variation (std / mean) of nearest-neighbour distances."""
    d = nearest_neighbour_distances(q)
    if len(d) < 2 or not np.isfinite(d).all() or d.mean() == 0:
        return float("nan")
    return float(d.std() / d.mean())


def edge_lengths(q: np.ndarray, edges: np.ndarray, alive: np.ndarray) -> np.ndarray:
    """(E',) lengths of the edges (E, 2) whose two robots are alive, m."""
    if len(edges) == 0:
        return np.zeros(0)
    ok = alive[edges[:, 0]] & alive[edges[:, 1]]
    e = edges[ok]
    return np.hypot(*(q[e[:, 0]] - q[e[:, 1]]).T)


def converged_time(
    times: np.ndarray,
    boundary_error_max: np.ndarray,
    max_speed: np.ndarray,
    tolerance: float,
    speed_tolerance: float,
) -> float | None:
    """First time from which boundary error < tolerance and speed < speed_tolerance hold on."""
    ok = (boundary_error_max < tolerance) & (max_speed < speed_tolerance)
    if len(ok) == 0 or not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    first = bad[-1] + 1 if len(bad) else 0
    return float(times[first])


def energy_increase_max(energy: np.ndarray) -> float:
    """Largest rise of E between consecutive frames (0 when E never rises)."""
    finite = energy[np.isfinite(energy)]
    if len(finite) < 2:
        return 0.0
    return float(max(np.max(np.diff(finite)), 0.0))
