"""Compare final formations and assert on them, with messages that name the robots.

    diff = compare_formations(result_a, result_b)      # permutation-invariant
    assert diff.within(1e-3), diff.summary()
    assert_formation(result, boundary_error_max=0.05, min_separation=0.6)

Robots are interchangeable, so two formations are compared through an optimal assignment
between their points, not index by index. Positions are metres, y up.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from scipy.optimize import linear_sum_assignment
from scipy.spatial import cKDTree
from scipy.spatial.distance import directed_hausdorff

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result
    from swarm_pymunk.shapes.base import Shape

__all__ = [
    "FormationDiff",
    "Pair",
    "assert_formation",
    "compare_formations",
    "final_boundary_distance",
    "formation_points",
]

WORST = 5
"""How many worst pairs / robots a diff or an assertion message lists."""


@dataclass(frozen=True, slots=True)
class Pair:
    """One assigned pair: point `i` of the first formation, `j` of the second, `distance` m."""

    i: int
    j: int
    distance: float
    a: tuple[float, float]
    b: tuple[float, float]

    def __str__(self) -> str:
        return (
            f"a[{self.i}] ({self.a[0]:.6g}, {self.a[1]:.6g}) -> "
            f"b[{self.j}] ({self.b[0]:.6g}, {self.b[1]:.6g}): {self.distance:.3g} m"
        )


@dataclass(frozen=True, slots=True)
class FormationDiff:
    """How far two point formations are apart, up to relabelling of the robots.

    Attributes:
        n_a: points in the first formation.
        n_b: points in the second formation.
        count_mismatch: n_a - n_b (0 when the counts agree).
        assignment: (k, 2) int64, k = min(n_a, n_b): rows (i, j) pair a[i] with b[j]; it
            minimises the sum of squared distances.
        displacements: (k,) float64, m: the distance of each assigned pair, in row order.
        max_displacement: largest assigned distance, m (0 when k = 0).
        mean_displacement: mean assigned distance, m (0 when k = 0).
        rms_displacement: root mean square of the assigned distances, m; the optimal
            value itself, so it is exactly invariant under relabelling.
        hausdorff: symmetric Hausdorff distance, m (inf when exactly one set is empty).
        chamfer: ½ (mean over a of the distance to the nearest b + the same from b), m.
        worst_pairs: the `WORST` assigned pairs with the largest distance, largest first.
        unmatched_a: indices of a left without a partner (when n_a > n_b).
        unmatched_b: indices of b left without a partner (when n_b > n_a).
    """

    n_a: int
    n_b: int
    count_mismatch: int
    assignment: np.ndarray
    displacements: np.ndarray
    max_displacement: float
    mean_displacement: float
    rms_displacement: float
    hausdorff: float
    chamfer: float
    worst_pairs: tuple[Pair, ...]
    unmatched_a: tuple[int, ...]
    unmatched_b: tuple[int, ...]

    def within(self, tolerance: float) -> bool:
        """True when the counts agree and no assigned pair is farther apart than `tolerance` m."""
        return self.count_mismatch == 0 and self.max_displacement <= tolerance

    def summary(self, labels: tuple[str, str] = ("a", "b")) -> str:
        """A few lines for an assertion message: counts, distances and the worst pairs."""
        la, lb = labels
        lines = [
            f"{la}: {self.n_a} robots, {lb}: {self.n_b} robots"
            + (f" (count mismatch {self.count_mismatch:+d})" if self.count_mismatch else ""),
            f"max displacement {self.max_displacement:.3g} m, mean {self.mean_displacement:.3g} m, "
            f"rms {self.rms_displacement:.3g} m, Hausdorff {self.hausdorff:.3g} m, "
            f"Chamfer {self.chamfer:.3g} m",
        ]
        if self.worst_pairs:
            lines.append("worst pairs:")
            lines += [
                "  " + str(p).replace("a[", f"{la}[").replace("b[", f"{lb}[")
                for p in self.worst_pairs
            ]
        if self.unmatched_a:
            lines.append(f"unmatched in {la}: {list(self.unmatched_a)}")
        if self.unmatched_b:
            lines.append(f"unmatched in {lb}: {list(self.unmatched_b)}")
        return "\n".join(lines)


def formation_points(x: Result | np.ndarray | Sequence[Sequence[float]]) -> np.ndarray:
    """The (M, 2) float64 points of a formation: a Result's alive final positions, or an array."""
    pts = x.final_positions if hasattr(x, "final_positions") else x
    arr = np.asarray(pts, dtype=np.float64)
    if arr.size == 0:
        return arr.reshape(0, 2)
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise ValueError(f"expected an (M, 2) array of positions, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ValueError("formation positions must be finite (drop removed robots first)")
    return arr


def compare_formations(
    a: Result | np.ndarray | Sequence[Sequence[float]],
    b: Result | np.ndarray | Sequence[Sequence[float]],
) -> FormationDiff:
    """Compare two formations up to relabelling of the robots.

    The assignment minimises the sum of *squared* distances (`linear_sum_assignment`): for a
    translated copy b = a + t that optimum is unique (the identity), so the displacement is
    exactly |t|, where a sum of plain distances can tie with crossed pairs. With different
    counts, the min(n_a, n_b) points are assigned and the rest are listed as unmatched.

    Args:
        a: a Result (its alive robots in the last frame) or an (n_a, 2) array, m.
        b: the same for the second formation, (n_b, 2).

    Returns:
        The FormationDiff; displacements in metres.
    """
    pa, pb = formation_points(a), formation_points(b)
    na, nb = len(pa), len(pb)
    rows, cols, disp = _assign(pa, pb)
    order = np.argsort(-disp, kind="stable")[:WORST]
    worst = tuple(
        Pair(
            int(rows[t]),
            int(cols[t]),
            float(disp[t]),
            (float(pa[rows[t], 0]), float(pa[rows[t], 1])),
            (float(pb[cols[t], 0]), float(pb[cols[t], 1])),
        )
        for t in order
    )
    hausdorff, chamfer = _set_distances(pa, pb)
    k = len(disp)
    return FormationDiff(
        n_a=na,
        n_b=nb,
        count_mismatch=na - nb,
        assignment=np.column_stack([rows, cols]).astype(np.int64).reshape(-1, 2),
        displacements=disp,
        max_displacement=float(disp.max()) if k else 0.0,
        mean_displacement=float(disp.mean()) if k else 0.0,
        rms_displacement=math.sqrt(float(np.sum(disp * disp)) / k) if k else 0.0,
        hausdorff=hausdorff,
        chamfer=chamfer,
        worst_pairs=worst,
        unmatched_a=tuple(sorted(set(range(na)) - {int(r) for r in rows})),
        unmatched_b=tuple(sorted(set(range(nb)) - {int(c) for c in cols})),
    )


def _assign(pa: np.ndarray, pb: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Optimal pairs (rows, cols) minimising the sum of squared distances, and their distances."""
    if not min(len(pa), len(pb)):
        empty = np.zeros(0, dtype=np.int64)
        return empty, empty, np.zeros(0)
    d = np.linalg.norm(pa[:, None, :] - pb[None, :, :], axis=2)
    rows, cols = linear_sum_assignment(d * d)
    return rows, cols, d[rows, cols]


def _set_distances(pa: np.ndarray, pb: np.ndarray) -> tuple[float, float]:
    """Hausdorff and Chamfer distances of two point sets (0 for two empty sets, inf for one)."""
    if not min(len(pa), len(pb)):
        return (0.0, 0.0) if len(pa) == len(pb) else (math.inf, math.inf)
    hausdorff = max(directed_hausdorff(pa, pb)[0], directed_hausdorff(pb, pa)[0])
    chamfer = 0.5 * (
        float(np.mean(cKDTree(pb).query(pa)[0])) + float(np.mean(cKDTree(pa).query(pb)[0]))
    )
    return float(hausdorff), float(chamfer)


# ---------------------------------------------------------------- assertions on one run


def active_shape(result: Result) -> Shape:
    """The target at the end of the run (the schedule's last active entry), where it is then."""
    from swarm_pymunk.run.targets import Targets
    from swarm_pymunk.shapes.build import scenario_shapes

    shapes = scenario_shapes(result.scenario)
    idx = result.series.get("shape_index")
    k = int(np.asarray(idx)[-1]) if idx is not None and len(idx) else 0
    k = min(max(k, 0), len(shapes) - 1)
    end = float(result.times[-1]) if len(result.times) else 0.0
    return Targets.replay(result.scenario, shapes, result.events).at(k, end)


def final_boundary_distance(result: Result) -> tuple[np.ndarray, np.ndarray]:
    """Robot indices (M,) alive at the end and their first-order distance to ∂S (M,), m."""
    from swarm_pymunk.shapes.base import boundary_distance

    ids = np.flatnonzero(result.alive[-1])
    q = result.positions[-1][ids]
    if len(ids) == 0:
        return ids, np.zeros(0)
    return ids, boundary_distance(active_shape(result), q)


def _nearest(q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Nearest-neighbour distance (M,) and index (M,) within q; inf / -1 for a lone robot."""
    if len(q) < 2:
        return np.full(len(q), np.inf), np.full(len(q), -1)
    dist, idx = cKDTree(q).query(q, k=2)
    return dist[:, 1], idx[:, 1]


def _robot_line(rid: int, q: np.ndarray, dist: float, nn: float, nn_id: int) -> str:
    who = f"robot {nn_id}" if nn_id >= 0 else "none"
    return (
        f"  robot {rid} at ({q[0]:.4f}, {q[1]:.4f}): distance to ∂S {dist:.4g} m, "
        f"nearest neighbour {nn:.4g} m ({who})"
    )


def _min_separation_over_run(result: Result) -> tuple[float, float, int, int, np.ndarray]:
    """Smallest centre distance over the recorded frames: value, time, i, j, frame positions."""
    best = (math.inf, math.nan, -1, -1, np.zeros((0, 2)))
    for t in range(len(result.times)):
        ids = np.flatnonzero(result.alive[t])
        if len(ids) < 2:
            continue
        q = result.positions[t][ids]
        nn, nn_idx = _nearest(q)
        m = int(np.argmin(nn))
        if nn[m] < best[0]:
            best = (float(nn[m]), float(result.times[t]), int(ids[m]), int(ids[nn_idx[m]]), q)
    return best


def assert_formation(
    result: Result,
    *,
    boundary_error_max: float | None = None,
    min_separation: float | None = None,
    on_boundary_fraction: float | None = None,
    edges_kept: float | None = None,
) -> None:
    """Assert thresholds on a run's final formation; the message lists every violation.

    Each threshold is checked only when given:

    * boundary_error_max (m): every alive robot's |s|/‖∇s‖ at the end is <= this.
    * min_separation (m): the smallest centre-to-centre distance over the run is >= this
      (the `min_separation` metric when the result has it, which also sees the frames that
      were not recorded; else the recorded frames).
    * on_boundary_fraction: the fraction of alive robots closer than `metrics.tolerance` to ∂S
      at the end is >= this.
    * edges_kept: the fraction of proximity edges (G_d) between alive robots that are
      shorter than ε at the end is >= this.

    Raises:
        AssertionError: naming each violated threshold with its value and the worst robots
            (index, position, distance to ∂S and to the nearest neighbour).
    """
    __tracebackhide__ = True
    f = _Final(result)
    problems: list[str] = [] if len(f.ids) else ["no robot is alive at the end"]
    if boundary_error_max is not None and len(f.ids):
        problems += f.boundary_problems(boundary_error_max)
    if on_boundary_fraction is not None:
        problems += f.on_boundary_problems(on_boundary_fraction)
    if min_separation is not None:
        problems += f.separation_problems(min_separation)
    if edges_kept is not None:
        problems += _edges_problems(result, edges_kept)
    if problems:
        raise AssertionError(
            f"formation of {result.scenario.name!r} at t = {float(result.times[-1]):g} s "
            "violates:\n" + "\n".join(problems)
        )


class _Final:
    """A run's last frame: the alive robots, their distance to ∂S and nearest neighbours."""

    def __init__(self, result: Result):
        self.result = result
        self.ids, self.dist = final_boundary_distance(result)
        self.q = result.positions[-1][self.ids]
        self.nn, local = _nearest(self.q)
        self.nn_ids = np.where(local >= 0, self.ids[np.maximum(local, 0)], -1)

    def robots(self, local: np.ndarray) -> list[str]:
        """One line per robot (local indices into the alive ones)."""
        return [
            _robot_line(int(self.ids[m]), self.q[m], self.dist[m], self.nn[m], int(self.nn_ids[m]))
            for m in local
        ]

    def boundary_problems(self, limit: float) -> list[str]:
        worst = float(self.dist.max())
        if worst <= limit:
            return []
        bad = np.flatnonzero(self.dist > limit)
        lines = [
            f"boundary_error_max: {worst:.4g} m > {limit:.4g} m "
            f"({len(bad)} of {len(self.ids)} robots over); worst robots:"
        ]
        return lines + self.robots(_worst_first(bad, self.dist))

    def on_boundary_problems(self, fraction: float) -> list[str]:
        tol = self.result.scenario.metrics.tolerance
        frac = float(np.mean(self.dist < tol)) if len(self.ids) else 0.0
        if frac >= fraction:
            return []
        off = np.flatnonzero(~(self.dist < tol))
        lines = [
            f"on_boundary_fraction: {frac:.4g} < {fraction:.4g} ({len(off)} of {len(self.ids)} "
            f"robots farther than {tol:g} m from ∂S); worst robots:"
        ]
        return lines + self.robots(_worst_first(off, self.dist))

    def separation_problems(self, limit: float) -> list[str]:
        result = self.result
        run_min, t_min, i, j, _ = _min_separation_over_run(result)
        value = result.metrics.get("min_separation")
        value = float(value) if value is not None else run_min
        if value >= limit:
            return []
        lines = [f"min_separation: {value:.4g} m < {limit:.4g} m over the run"]
        if i >= 0:
            frame = int(np.searchsorted(result.times, t_min))
            pi, pj = result.positions[frame][i], result.positions[frame][j]
            lines.append(
                f"  closest recorded pair: robots {i} ({pi[0]:.4f}, {pi[1]:.4f}) and "
                f"{j} ({pj[0]:.4f}, {pj[1]:.4f}), {run_min:.4g} m apart at t = {t_min:g} s"
            )
        close = np.flatnonzero(self.nn < limit)
        if len(close):
            lines.append("  closest robots at the end:")
            lines += self.robots(close[np.argsort(self.nn[close], kind="stable")][:WORST])
        return lines


def _edges_problems(result: Result, threshold: float) -> list[str]:
    prox = result.scenario.control.proximity
    eps = prox.range if prox is not None else None
    edges = np.asarray(result.edges, dtype=np.int64).reshape(-1, 2)
    q = result.positions[-1]
    alive = result.alive[-1]
    if len(edges):
        edges = edges[alive[edges[:, 0]] & alive[edges[:, 1]]]
    if eps is None or len(edges) == 0:
        return [f"edges_kept: no proximity edge between alive robots to check (>= {threshold:g})"]
    length = np.linalg.norm(q[edges[:, 0]] - q[edges[:, 1]], axis=1)
    kept = float(np.mean(length < eps))
    if kept >= threshold:
        return []
    lost = np.flatnonzero(~(length < eps))
    lines = [
        f"edges_kept: {kept:.4g} < {threshold:.4g} ({len(lost)} of {len(edges)} edges "
        f"not shorter than ε = {eps:g} m); longest:"
    ]
    for e in lost[np.argsort(-length[lost], kind="stable")][:WORST]:
        i, j = (int(v) for v in edges[e])
        lines.append(
            f"  edge ({i}, {j}): {length[e]:.4g} m, robots at ({q[i, 0]:.4f}, {q[i, 1]:.4f}) "
            f"and ({q[j, 0]:.4f}, {q[j, 1]:.4f})"
        )
    return lines


def _worst_first(indices: np.ndarray, dist: np.ndarray) -> np.ndarray:
    """The (at most WORST) indices with the largest distance to ∂S, worst first."""
    return indices[np.argsort(-dist[indices], kind="stable")][:WORST]
