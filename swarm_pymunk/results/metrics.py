"""Diagnostics of a formation, as pure functions over arrays (names of docs/design.md).

Positions (N, 2) in metres; per-frame series are (T,) arrays. `frame_series` gives one
recorded frame's values of SERIES, `final_metrics` the run's final scalars.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

# scipy (0.4 s of CPU to import) is imported where a metric is computed: the command imports
# this module for the names, and a command refused on its input never computes one

SERIES = (
    "phi_S",
    "energy",
    "boundary_error_max",
    "boundary_error_mean",
    "min_distance",
    "max_speed",
    "contacts",
    "shape_index",
    "n_alive",
    "max_penetration",
    "shape_x",
    "shape_y",
    "shape_angle",
    "shape_scale",
    "tracking_lag",
    "localisation_error_mean",
    "localisation_error_max",
)
"""Per-frame series of a Result, in this order (`shape_*`: the target's pose a, θ, σ)."""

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
    "coverage",
    "max_penetration",
    "wall_time",
)
"""Final metrics of docs/design.md, in table order."""

HEADLINE_METRICS = (
    "boundary_error_max",
    "on_boundary_fraction",
    "coverage",
    "min_separation",
    "converged_time",
    "contacts",
    "energy_final",
    "wall_time",
)
"""The final metrics a run's summary shows: the command's lines, a notebook's table."""


def nearest_neighbour_distances(q: np.ndarray) -> np.ndarray:
    """(N,) distance from each robot to its nearest neighbour, m (inf for a lone robot)."""
    if len(q) < 2:
        return np.full(len(q), np.inf)
    from scipy.spatial import cKDTree

    d, _ = cKDTree(q, balanced_tree=False, compact_nodes=False).query(q, k=2)  # faster build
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


SHARE = 1.0
"""Each robot on ∂S covers at most SHARE · L / N of it (L: boundary length, N: robots)."""


def coverage(q: np.ndarray, a: np.ndarray, b: np.ndarray, tolerance: float) -> float:
    """Fraction of ∂S's length covered by robots on it, each covering at most its share.

    A robot within `tolerance` of the sampled ∂S covers the stretch of arc of length
    SHARE · L / N centred on its nearest point of ∂S (along its own curve, wrapping round a
    closed one); robots off ∂S cover nothing. So N robots spaced evenly along ∂S cover all
    of it, half of them moved off it cover about half, and N robots bunched at one point
    cover 1/N. Measured along the curve, a robot never covers more than its share (a disc
    round it would also reach the far side of a thin stroke).

    Args:
        q: (N, 2) robot positions, m.
        a: (M, 2) first ends of the chords of the sampled ∂S (`BoundaryCurves.a`), m;
            consecutive chords sharing an end form one curve.
        b: (M, 2) their other ends (`BoundaryCurves.b`), m.
        tolerance: 'on ∂S': distance to the chords, m (`metrics.tolerance`).

    Returns:
        The covered fraction in [0, 1] (0 for no robot or no boundary).
    """
    q = np.asarray(q, dtype=float).reshape(-1, 2)
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    seg = np.hypot(*(b - a).T)
    length = float(seg.sum())
    if len(q) == 0 or length <= 0:
        return 0.0
    chord, arc = _feet_on_curve(q, a, b, seg, tolerance)
    if len(chord) == 0:
        return 0.0
    half = 0.5 * SHARE * length / len(q)
    joint = 1e-9 * max(1.0, float(np.abs(a).max()))  # ends this close are one point, m
    starts = np.flatnonzero(np.r_[True, np.hypot(*(a[1:] - b[:-1]).T) > joint])
    ends = np.r_[starts[1:], len(a)]  # curve k: chords starts[k] .. ends[k] - 1
    cum = np.r_[0.0, np.cumsum(seg)]
    covered = 0.0
    curve_of = np.searchsorted(starts, chord, side="right") - 1
    for k in np.unique(curve_of):
        s0, s1 = cum[starts[k]], cum[ends[k]]
        closed = bool(np.hypot(*(a[starts[k]] - b[ends[k] - 1])) <= joint)
        covered += _union_on_curve(arc[curve_of == k] - s0, half, s1 - s0, closed)
    return min(covered / length, 1.0)


def _feet_on_curve(
    q: np.ndarray, a: np.ndarray, b: np.ndarray, seg: np.ndarray, tolerance: float
) -> tuple[np.ndarray, np.ndarray]:
    """For the robots within `tolerance` of the chords: nearest chord (K,) and arc position (K,), m.

    The arc position is the length of ∂S from the first chord of the whole sampling to the
    foot of the perpendicular; only chords whose midpoint lies within tolerance + half a
    chord of a robot are tried (the rest are farther than tolerance).
    """
    mid = 0.5 * (a + b)
    from scipy.spatial import cKDTree

    near = cKDTree(mid).query_ball_point(q, tolerance + 0.5 * float(seg.max()))
    counts = np.fromiter((len(x) for x in near), dtype=np.int64, count=len(near))
    if counts.sum() == 0:
        return np.zeros(0, dtype=np.int64), np.zeros(0)
    rj = np.repeat(np.arange(len(q)), counts)
    si = np.concatenate([np.asarray(x, dtype=np.int64) for x in near if x])
    u = b[si] - a[si]
    uu = np.einsum("ij,ij->i", u, u)
    t = np.clip(np.einsum("ij,ij->i", q[rj] - a[si], u) / np.where(uu > 0, uu, 1.0), 0.0, 1.0)
    d = np.hypot(*(a[si] + t[:, None] * u - q[rj]).T)
    order = np.lexsort((d, rj))  # per robot, nearest chord first
    first = order[np.r_[True, rj[order][1:] != rj[order][:-1]]]
    first = first[d[first] <= tolerance]
    cum = np.r_[0.0, np.cumsum(seg)]
    return si[first], cum[si[first]] + t[first] * seg[si[first]]


def _union_on_curve(s: np.ndarray, half: float, length: float, closed: bool) -> float:
    """Length of the union of the arcs [s_i − half, s_i + half] on a curve of `length`, m.

    s: (K,) arc positions in [0, length]; a closed curve wraps round, an open one clips.
    """
    if closed and 2.0 * half >= length:
        return length
    lo, hi = s - half, s + half
    if closed:  # unroll: an arc past either end also appears shifted by one length
        lo, hi = np.r_[lo, lo - length, lo + length], np.r_[hi, hi - length, hi + length]
    lo, hi = np.clip(lo, 0.0, length), np.clip(hi, 0.0, length)
    order = np.argsort(lo, kind="stable")
    lo, hi = lo[order], hi[order]
    reach = np.maximum.accumulate(hi)
    start = np.r_[True, lo[1:] > reach[:-1]]
    g_hi = np.maximum.reduceat(hi, np.flatnonzero(start))
    return float(np.sum(g_hi - lo[start]))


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


def energy(
    phi_s: float,
    shape_gain: float,
    repulsion_energy: float,
    proximity_energy: float,
    v: np.ndarray,
) -> float:
    """E of eq. 8: k_s φ_S + Σ g (pairs within δ) + Σ g (edges of G_d) + ½ Σ ‖v_i‖², v (N, 2)."""
    return shape_gain * phi_s + repulsion_energy + proximity_energy + 0.5 * float(np.sum(v * v))


def frame_series(
    *,
    s: np.ndarray,
    distance: np.ndarray,
    v: np.ndarray,
    energy: float,
    min_distance: float,
    contacts: int,
    target: int,
    penetration: float = 0.0,
    pose: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 1.0),
    lag: float = 0.0,
) -> dict[str, float]:
    """One recorded frame's SERIES values, from the living robots' quantities.

    Args:
        s: (M,) shape field at the living robots.
        distance: (M,) their distance to ∂S, m.
        v: (M, 2) their velocities, m/s.
        energy: E of eq. 8 (`energy`).
        min_distance: smallest distance between two of them, m (inf when none).
        contacts: contact begins so far.
        target: index of the current target shape.
        penetration: deepest contact overlap since the previous frame, m.
        pose: the target's pose now: offset x, y (m), angle (rad), scale (`motion.Frame`).
        lag: `tracking_lag`, m (`motion.tracking_lag`; 0 for a static target).
    """
    n = len(distance)
    return {
        "phi_S": float(np.sum(s * s)),
        "energy": energy,
        "boundary_error_max": float(distance.max()) if n else np.nan,
        "boundary_error_mean": float(distance.mean()) if n else np.nan,
        "min_distance": min_distance if math.isfinite(min_distance) else np.nan,
        "max_speed": float(np.sqrt(np.max(np.einsum("ij,ij->i", v, v)))) if len(v) else 0.0,
        "contacts": contacts,
        "shape_index": target,
        "n_alive": n,
        "max_penetration": penetration,
        "shape_x": pose[0],
        "shape_y": pose[1],
        "shape_angle": pose[2],
        "shape_scale": pose[3],
        "tracking_lag": lag,
    }


@dataclass(slots=True)
class Tally:
    """What a run counts as it goes (for the final metrics)."""

    min_separation: float = math.inf
    repulsion_clips: int = 0
    proximity_clips: int = 0
    exploration_kicks: int = 0
    obstacle_clips: int = 0
    max_penetration: float = 0.0


def final_metrics(
    *,
    times: np.ndarray,
    series: Mapping[str, np.ndarray],
    final_positions: np.ndarray,
    final_distance: np.ndarray,
    edge_lengths: np.ndarray | None,
    epsilon: float | None,
    tolerance: float,
    speed_tolerance: float,
    tally: Tally,
    contacts: Mapping[str, int],
) -> dict[str, Any]:
    """The final metrics of docs/design.md (and a few more), JSON-ready; `wall_time` aside.

    Args:
        times: (T,) frame times, s.
        series: the per-frame SERIES, each (T,).
        final_positions: (M, 2) living robots in the last frame, m.
        final_distance: (M,) their distance to the last target's ∂S, m.
        edge_lengths: (E',) last-frame lengths of G_d's living edges, m, or None (no G_d).
        epsilon: ε of the proximity law (with edge_lengths).
        tolerance: `metrics.tolerance`, m ('on the boundary').
        speed_tolerance: `metrics.speed_tolerance`, m/s ('at rest').
        tally: the run's counters.
        contacts: contact begins by kind ('robot_robot', 'robot_obstacle').
    """
    d = final_distance
    m: dict[str, Any] = {
        "boundary_error_mean": _num(d.mean()) if len(d) else None,
        "boundary_error_max": _num(d.max()) if len(d) else None,
        "on_boundary_fraction": _num(np.mean(d < tolerance)) if len(d) else None,
        "min_separation": _num(tally.min_separation),
        "spacing_cv": _num(spacing_cv(final_positions)),
        "max_edge_length": None,
        "edges_kept": None,
    }
    if edge_lengths is not None and len(edge_lengths):
        m["max_edge_length"] = _num(edge_lengths.max())
        m["edges_kept"] = _num(np.mean(edge_lengths < epsilon))
    m["energy_final"] = _num(series["energy"][-1])
    m["energy_increase_max"] = _num(energy_increase_max(series["energy"]))
    m["converged_time"] = converged_time(
        times, series["boundary_error_max"], series["max_speed"], tolerance, speed_tolerance
    )
    m["contacts"] = int(sum(contacts.values()))
    m["contacts_robot_robot"] = int(contacts["robot_robot"])
    m["contacts_robot_obstacle"] = int(contacts["robot_obstacle"])
    m["phi_S"] = _num(series["phi_S"][-1])
    m["n_alive"] = len(final_positions)
    m["repulsion_clips"] = int(tally.repulsion_clips)
    m["proximity_clips"] = int(tally.proximity_clips)
    m["exploration_kicks"] = int(tally.exploration_kicks)
    m["obstacle_clips"] = int(tally.obstacle_clips)
    m["max_penetration"] = float(tally.max_penetration)
    m["final_time"] = float(times[-1])
    return m


def belief_metrics(believed_distance: np.ndarray, series: Mapping[str, np.ndarray]) -> dict:
    """Final metrics of robots that estimate their pose (`robots.localisation`).

    Args:
        believed_distance: (M,) distance to ∂S of where the living robots believe they are, m.
        series: the per-frame SERIES (the last frame's localisation error).
    """
    d = believed_distance
    return {
        "boundary_error_mean_belief": _num(d.mean()) if len(d) else None,
        "boundary_error_max_belief": _num(d.max()) if len(d) else None,
        "localisation_error_mean": _num(series["localisation_error_mean"][-1]),
        "localisation_error_max": _num(series["localisation_error_max"][-1]),
    }


def _num(x: float) -> float | None:
    """A finite float, or None (JSON has no inf or NaN)."""
    x = float(x)
    return x if math.isfinite(x) else None
