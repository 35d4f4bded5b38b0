"""How many robots fit on a boundary, and the paper's assumptions (§4.1 and the Appendix).

For any Shape, from its sampled zero set (`shape.boundary()`, closed polylines):

* N_max, N_min — the Appendix's tangent circles. Walk each closed curve from a start
  point, placing circle centres on ∂S so that consecutive circles of radius d are
  tangent (consecutive centres 2d apart in straight-line, chord, distance, the next
  centre being the first point along the curve at that distance); stop when the next
  circle would intersect the first (its centre closer than 2d to the first centre, on
  the closing stretch: the last πd of arclength) or the walk passes the start. The
  count, summed over components, is N_max for d = δ (collision avoidance) and N_min for
  d = ε (proximity range). On a circle of radius R this is
  exactly N = ⌊π / asin(d / R)⌋ (centres at angles 2 asin(d/R) apart; a tangent last
  circle counts).
* ρ_min — the smallest radius of curvature of ∂S, from the curvature of the implicit
  curve κ = ∇·(∇s / ‖∇s‖) (central differences of the unit normal at the samples), which
  does not depend on how s is scaled. Assumption 2: ρ_min > δ.
* Narrow passages — assumption 3: points of ∂S closer than δ in the plane but more than
  πρ0/2 apart in arclength both ways round. ρ0 is taken as δ here: ρ0 ≥ δ is
  assumption 2, checked on its own, and with the paper's larger ρ0 on straight parts
  the arclength window would never close, missing strokes thinner than δ. Points on
  different components closer than δ are narrow passages too.

Closed curves: a sampled curve is closed when the gap from its last point back to its first
is no longer than its longest step (so a curve sampled unevenly, like a superellipse at equal
parameter steps, closes); contours cut by the sampled region's edge are open and left out.
The work is bounded whatever the shape's size: at most MAX_SAMPLES points per resampling, and
above MAX_WALKED circles N is L / 2d (chords and arcs agree on a curve that long against d).

Pure numpy (and scipy's KD-tree): no pymunk, no matplotlib. Lengths in metres.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from swarm_pymunk.shapes.base import Shape
from swarm_pymunk.shapes.tangent import (
    MAX_SAMPLES,
    MAX_WALKED,
    circles_on,
    closed_curves,
    curve_length,
    resample,
    tangent_circle_count,
    too_long,
)

__all__ = [
    "MAX_SAMPLES",
    "MAX_WALKED",
    "CapacityReport",
    "NarrowPassage",
    "assess",
    "tangent_circle_count",
]


@dataclass(frozen=True, slots=True)
class NarrowPassage:
    """Two points of ∂S closer than δ that are not neighbours along the curve.

    Attributes:
        a: (x, y) of one point, m.
        b: (x, y) of the other, m.
        distance: ‖a − b‖, m.
    """

    a: tuple[float, float]
    b: tuple[float, float]
    distance: float


@dataclass(frozen=True, slots=True)
class CapacityReport:
    """Capacity of a boundary and the paper's assumptions for given δ, ε and N.

    Attributes:
        delta: δ, collision-avoidance range, m, or None (no repulsion: N_max, ρ_min vs δ
            and narrow passages are not assessed).
        epsilon: ε, proximity range, m, or None (no proximity maintenance).
        n_robots: N, or None if unknown.
        components: number of closed curves of ∂S.
        length: total length of ∂S, m.
        n_max: N_max, tangent circles of radius δ (assumption 1: N < N_max), or None.
        n_min: N_min, tangent circles of radius ε, or None without ε.
        rho_min: smallest radius of curvature of ∂S, m (inf for straight lines).
        rho_min_at: (x, y) where it occurs, m.
        narrow: a few representative narrow passages (assumption 3), tightest first.
        narrow_count: number of boundary samples that lie in a narrow passage.
        open_curves: curves of the zero set that do not close inside the sampled region.
        approximate: N_max or N_min is ⌊L / 2d⌋, not a walk (more than MAX_WALKED circles).
    """

    delta: float | None
    epsilon: float | None
    n_robots: int | None
    components: int
    length: float
    n_max: int | None
    n_min: int | None
    rho_min: float
    rho_min_at: tuple[float, float]
    narrow: tuple[NarrowPassage, ...] = field(default_factory=tuple)
    narrow_count: int = 0
    open_curves: int = 0
    approximate: bool = False

    @property
    def fits(self) -> bool:
        """Assumption 1: N < N_max (True when N or δ is unknown)."""
        return self.n_robots is None or self.n_max is None or self.n_robots < self.n_max

    @property
    def smooth_enough(self) -> bool:
        """Assumption 2: ρ_min > δ (True without δ)."""
        return self.delta is None or self.rho_min > self.delta

    @property
    def no_narrow_passages(self) -> bool:
        """Assumption 3."""
        return self.narrow_count == 0

    def lines(self) -> list[str]:
        """A human-readable report, one line per item."""
        out = [f"boundary: {self.components} closed curve(s), length {self.length:.4g} m"]
        if self.delta is None:
            out.append("N_max: no repulsion (δ), not assessed")
        else:
            verdict = f"; N = {self.n_robots}: {'ok' if self.fits else 'too many'}"
            approx = " ≈ L / 2δ" if self.approximate else ""
            out.append(
                f"N_max = {self.n_max}{approx} (tangent circles of radius δ = {self.delta:g} m)"
                + (verdict if self.n_robots else "")
            )
        if self.n_min is not None:
            enough = self.n_robots is None or self.n_robots >= self.n_min
            out.append(
                f"N_min = {self.n_min} (tangent circles of radius ε = {self.epsilon:g} m)"
                + (
                    f"; N = {self.n_robots}: {'ok' if enough else 'too few'}"
                    if self.n_robots
                    else ""
                )
            )
        x, y = self.rho_min_at
        line = f"smallest radius of curvature ρ_min = {self.rho_min:.3g} m at ({x:.3g}, {y:.3g})"
        if self.delta is not None:
            line += f"; δ = {self.delta:g} m: {'ok' if self.smooth_enough else 'ρ_min <= δ'}"
        out.append(line)
        if self.delta is None:
            pass
        elif self.narrow_count:
            t = self.narrow[0]
            out.append(
                f"narrow passages: {len(self.narrow)} place(s) where ∂S comes back within δ, "
                f"tightest {t.distance:.3g} m between ({t.a[0]:.3g}, {t.a[1]:.3g}) and "
                f"({t.b[0]:.3g}, {t.b[1]:.3g})"
            )
        else:
            out.append("narrow passages: none")
        if self.open_curves:
            out.append(f"{self.open_curves} zero-set curve(s) do not close (left out)")
        return out

    def warnings(self) -> list[str]:
        """The broken assumptions, one sentence each (empty when all hold)."""
        out = []
        if not self.fits:
            out.append(
                f"N = {self.n_robots} robots do not fit on the boundary: N_max = {self.n_max} "
                f"for δ = {self.delta:g} m (assumption 1, N < N_max)"
            )
        if self.n_min is not None and self.n_robots is not None and self.n_robots < self.n_min:
            out.append(
                f"N = {self.n_robots} robots are too few to cover the boundary: N_min = "
                f"{self.n_min} for ε = {self.epsilon:g} m"
            )
        if not self.smooth_enough:
            x, y = self.rho_min_at
            out.append(
                f"the boundary bends tighter than δ: ρ_min = {self.rho_min:.3g} m at "
                f"({x:.3g}, {y:.3g}) <= δ = {self.delta:g} m (assumption 2)"
            )
        if self.narrow_count:
            t = self.narrow[0]
            out.append(
                f"the boundary has narrow passages (assumption 3): it comes back within "
                f"{t.distance:.3g} m < δ = {self.delta:g} m between ({t.a[0]:.3g}, {t.a[1]:.3g}) "
                f"and ({t.b[0]:.3g}, {t.b[1]:.3g})"
            )
        if self.open_curves:
            out.append(f"{self.open_curves} zero-set curve(s) leave the sampled region")
        return out


def assess(
    shape: Shape,
    delta: float | None,
    epsilon: float | None = None,
    n_robots: int | None = None,
    resolution: int = 600,
) -> CapacityReport:
    """Capacity (N_max, N_min) and assumptions 1–3 of §4.1 for `shape`.

    Args:
        shape: any Shape; its zero set is sampled with `shape.boundary(resolution)`.
        delta: δ, m (> 0), or None when there is no repulsion.
        epsilon: ε, m, or None.
        n_robots: N, or None.
        resolution: sampling of the zero set (points or grid cells per side).
    """
    if delta is not None and not delta > 0:
        raise ValueError(f"delta must be positive, got {delta}")
    if epsilon is not None and not epsilon > 0:
        raise ValueError(f"epsilon must be positive, got {epsilon}")
    curves, open_curves = closed_curves(shape.boundary(resolution))
    if not curves:
        raise ValueError(
            f"the sampled zero set of the shape has no closed curve ({open_curves} open)"
        )
    length = sum(curve_length(c) for c in curves)
    n_max = circles_on(curves, delta) if delta is not None else None
    n_min = circles_on(curves, epsilon) if epsilon else None
    approximate = any(too_long(c, d) for c in curves for d in (delta, epsilon) if d is not None)
    x0, y0, x1, y1 = shape.bounds
    size = max(x1 - x0, y1 - y0, 1e-9)
    step = min(delta / 8.0, length / 4000.0) if delta is not None else length / 4000.0
    step = max(step, length / MAX_SAMPLES)
    dense = [resample(c, step) for c in curves]
    pts = np.concatenate(dense + curves)  # the curves' own vertices catch sharp tips
    kappa = np.abs(implicit_curvature(shape, pts, h=min(1e-3 * size, 0.25 * step)))
    k = int(np.argmax(kappa))
    rho_min = 1.0 / kappa[k] if kappa[k] > 0 else math.inf
    narrow, count = ((), 0)
    if delta is not None:  # δ/8 resolves passages narrower than δ; at most 20 000 samples
        coarse = max(delta / 8.0, length / 20000.0)
        narrow, count = _narrow_passages([resample(c, coarse) for c in curves], delta)
    return CapacityReport(
        delta=None if delta is None else float(delta),
        epsilon=float(epsilon) if epsilon else None,
        n_robots=n_robots,
        components=len(curves),
        length=float(length),
        n_max=None if n_max is None else int(n_max),
        n_min=None if n_min is None else int(n_min),
        rho_min=float(rho_min),
        rho_min_at=(float(pts[k, 0]), float(pts[k, 1])),
        narrow=narrow,
        narrow_count=count,
        open_curves=open_curves,
        approximate=approximate,
    )


def implicit_curvature(shape: Shape, q: np.ndarray, h: float) -> np.ndarray:
    """Curvature κ (N,) of the level sets of s at q (N, 2): ∇·(∇s/‖∇s‖), 1/m.

    Positive where the boundary is convex (s < 0 inside); central differences with step h.
    """
    q = np.asarray(q, dtype=float)
    offsets = np.array([[h, 0.0], [-h, 0.0], [0.0, h], [0.0, -h]])
    probe = (q[None, :, :] + offsets[:, None, :]).reshape(-1, 2)
    g = shape.gradient(probe).reshape(4, len(q), 2)
    unit = g / np.maximum(np.linalg.norm(g, axis=2, keepdims=True), 1e-300)
    return (unit[0, :, 0] - unit[1, :, 0] + unit[2, :, 1] - unit[3, :, 1]) / (2.0 * h)


def _narrow_passages(
    curves: list[np.ndarray], delta: float, keep: int = 5
) -> tuple[tuple[NarrowPassage, ...], int]:
    """Representative narrow passages (tightest first, ≥ 2δ apart) and the flagged count."""
    from scipy.spatial import cKDTree

    pts = np.concatenate(curves)
    comp = np.concatenate([np.full(len(c), k) for k, c in enumerate(curves)])
    arcs, lengths = [], []
    for c in curves:
        seg = np.linalg.norm(np.diff(np.vstack([c, c[:1]]), axis=0), axis=1)
        arcs.append(np.concatenate([[0.0], np.cumsum(seg)[:-1]]))
        lengths.append(float(seg.sum()))
    arc = np.concatenate(arcs)
    total = np.array(lengths)[comp]
    pairs = cKDTree(pts).query_pairs(delta, output_type="ndarray")
    if not len(pairs):
        return (), 0
    i, j = pairs[:, 0], pairs[:, 1]
    along = np.abs(arc[i] - arc[j])
    along = np.minimum(along, total[i] - along)
    window = 0.5 * math.pi * delta
    bad = (comp[i] != comp[j]) | (along > window)
    i, j = i[bad], j[bad]
    if not len(i):
        return (), 0
    dist = np.linalg.norm(pts[i] - pts[j], axis=1)
    order = np.argsort(dist)
    kept: list[NarrowPassage] = []
    mids: list[np.ndarray] = []
    for k in order:
        mid = 0.5 * (pts[i[k]] + pts[j[k]])
        if all(np.linalg.norm(mid - m) > 2 * delta for m in mids):
            a, b = pts[i[k]], pts[j[k]]
            kept.append(
                NarrowPassage(
                    (float(a[0]), float(a[1])), (float(b[0]), float(b[1])), float(dist[k])
                )
            )
            mids.append(mid)
            if len(kept) >= keep:
                break
    return tuple(kept), int(len(np.unique(np.concatenate([i, j]))))
