"""Thin-plate-spline fields (paper §6) and a cached bicubic grid for evaluating them fast.

    s(q) = Σ_k w_k h(‖q − c_k‖) + a0 + a·q,   h(r) = r² log r,

with the weights solved from `[[H, P], [Pᵀ, 0]] [w; a] = [b; 0]` (H_jk = h(‖c_j − c_k‖),
P_k = [1, c_k]), i.e. the interpolant through values b at centres c_k with the side
conditions Σ w = 0, Σ w c = 0. This is the same function as scipy's
`RBFInterpolator(kernel="thin_plate_spline", degree=1)`: same kernel sign and scale
(r² log r, epsilon 1), same degree-1 polynomial. Coordinates are shifted to the centres'
box centre and divided by its half-extent before solving; under the side conditions a TPS
is invariant to that change of variables (Σ w r² is a constant), so only the conditioning
changes, not the function.

Pure numpy/scipy: no pymunk, no matplotlib. Positions are (N, 2) float64 arrays, metres.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

# Rows per block of the O(N·m) sum: 2^15 entries (256 kB per temporary) stay in cache;
# measured 2× faster than 2^18 blocks.
_BLOCK_ENTRIES = 1 << 15
_R2_FLOOR = 1e-300  # r² is clipped here so that log r² is finite; (q − c) = 0 then anyway


class SingularSystemError(ValueError):
    """The TPS system has no unique solution (coincident or collinear constraint points)."""


@dataclass(frozen=True, slots=True)
class TpsField:
    """A fitted thin-plate spline, stored in normalised coordinates q' = (q − shift) / scale.

    Attributes:
        centers: (m, 2) float64, the constraint points c_k in normalised coordinates.
        weights: (m,) float64, w_k.
        affine: (3,) float64, [a0, ax, ay] of the polynomial in normalised coordinates.
        shift: (2,) float64, m.
        scale: float, m (half the larger side of the centres' bounding box).
    """

    centers: np.ndarray
    weights: np.ndarray
    affine: np.ndarray
    shift: np.ndarray
    scale: float

    @property
    def points(self) -> np.ndarray:
        """The constraint points in world coordinates, (m, 2), metres."""
        return self.centers * self.scale + self.shift

    @property
    def m(self) -> int:
        """Number of constraint points."""
        return int(self.centers.shape[0])

    def value(self, q: np.ndarray) -> np.ndarray:
        """Return s(q), (N,), for q of shape (N, 2), metres."""
        return self.evaluate(q, gradient=False)[0]

    def evaluate(self, q: np.ndarray, gradient: bool = True) -> tuple[np.ndarray, np.ndarray]:
        """Return s(q) (N,) and ∇s(q) (N, 2) by the exact O(N·m) sum.

        ∇h(q − c) = (q − c)(2 log r + 1), taken as 0 at r = 0 (its limit).
        With gradient=False the second array is empty, shape (N, 0).
        """
        qn = (np.asarray(q, dtype=float).reshape(-1, 2) - self.shift) / self.scale
        n = qn.shape[0]
        s = np.empty(n)
        g = np.empty((n, 2)) if gradient else np.empty((n, 0))
        cx, cy = self.centers[:, 0], self.centers[:, 1]
        w = self.weights
        # Σ w L, Σ w L cx, Σ w L cy with L = 2 log r + 1; then ∇' = q' Σ w L − Σ w L c.
        # Three matrix-vector products: a (block, m) @ (m, 3) gemm goes through threaded
        # BLAS and was ~50× slower on a shared machine.
        wx, wy = w * cx, w * cy
        block = max(1, _BLOCK_ENTRIES // max(self.m, 1))
        a0, ax, ay = self.affine
        for i0 in range(0, n, block):
            x = qn[i0 : i0 + block, 0]
            y = qn[i0 : i0 + block, 1]
            dx = x[:, None] - cx[None, :]
            dy = y[:, None] - cy[None, :]
            r2 = dx * dx
            r2 += dy * dy
            np.maximum(r2, _R2_FLOOR, out=r2)
            log_r2 = np.log(r2)
            s[i0 : i0 + block] = 0.5 * ((r2 * log_r2) @ w) + a0 + ax * x + ay * y
            if gradient:
                log_r2 += 1.0  # 2 log r + 1
                sw = log_r2 @ w
                g[i0 : i0 + block, 0] = (x * sw - log_r2 @ wx + ax) / self.scale
                g[i0 : i0 + block, 1] = (y * sw - log_r2 @ wy + ay) / self.scale
        return s, g


def fit_tps(points: np.ndarray, values: np.ndarray, duplicate_tol: float = 1e-9) -> TpsField:
    """Solve for the TPS through `values` (m,) at `points` (m, 2), metres.

    Raises:
        SingularSystemError: fewer than 3 points, coincident points (closer than
            `duplicate_tol` × the points' extent; the message names their indices), all
            points on one line, or a numerically singular matrix.
    """
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    b = np.asarray(values, dtype=float).reshape(-1)
    m = pts.shape[0]
    if b.shape[0] != m:
        raise ValueError(f"expected one value per point, got {b.shape[0]} values for {m} points")
    if m < 3:
        raise SingularSystemError(f"a TPS with an affine part needs at least 3 points, got {m}")
    if not (np.all(np.isfinite(pts)) and np.all(np.isfinite(b))):
        raise SingularSystemError("constraint points and values must be finite")
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    shift = 0.5 * (lo + hi)
    scale = 0.5 * float(np.max(hi - lo))
    if scale <= 0:
        raise SingularSystemError("all constraint points coincide")
    c = (pts - shift) / scale
    pairs = duplicate_pairs(c, 2.0 * duplicate_tol)
    if pairs:
        i, j = pairs[0]
        raise SingularSystemError(
            f"constraint points {i} and {j} coincide at ({pts[i, 0]:.6g}, {pts[i, 1]:.6g})"
        )
    poly = np.column_stack([np.ones(m), c])
    if np.linalg.matrix_rank(poly) < 3:
        raise SingularSystemError("all constraint points lie on one straight line")
    from swarm_pymunk.shapes.diskcache import cached_arrays

    # the dense solve takes seconds for a word: kept on disk under a hash of (c, b)
    coeffs = cached_arrays(
        "tps-v1", (c, b), lambda: {"coeffs": _solve_system(c, poly, b)}, ("coeffs",)
    )["coeffs"]
    return TpsField(centers=c, weights=coeffs[:m], affine=coeffs[m:], shift=shift, scale=scale)


def _solve_system(c: np.ndarray, poly: np.ndarray, b: np.ndarray) -> np.ndarray:
    """[w; a] (m + 3,) from [[H, P], [Pᵀ, 0]] [w; a] = [b; 0], normalised centres c (m, 2).

    Raises:
        SingularSystemError: the solution is not finite or does not satisfy the system.
    """
    m = c.shape[0]
    d2 = np.sum((c[:, None, :] - c[None, :, :]) ** 2, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = np.where(d2 > 0, 0.5 * d2 * np.log(d2), 0.0)
    lhs = np.zeros((m + 3, m + 3))
    lhs[:m, :m] = h
    lhs[:m, m:] = poly
    lhs[m:, :m] = poly.T
    rhs = np.concatenate([b, np.zeros(3)])
    coeffs = _solve(lhs, rhs)
    residual = float(np.max(np.abs(lhs @ coeffs - rhs)))
    if not np.all(np.isfinite(coeffs)) or residual > 1e-6 * max(1.0, float(np.max(np.abs(b)))):
        raise SingularSystemError(
            f"the TPS system is numerically singular (residual {residual:.3g})"
        )
    return coeffs


def _solve(lhs: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    import scipy.linalg

    with warnings.catch_warnings():
        warnings.simplefilter("error", scipy.linalg.LinAlgWarning)
        try:
            return scipy.linalg.solve(lhs, rhs, check_finite=False)
        except (np.linalg.LinAlgError, scipy.linalg.LinAlgWarning) as exc:
            raise SingularSystemError(f"the TPS system is singular ({exc})") from None


def duplicate_pairs(points: np.ndarray, tol: float) -> list[tuple[int, int]]:
    """Index pairs (i < j) of points (m, 2) closer than `tol`, sorted."""
    from scipy.spatial import cKDTree

    pairs = cKDTree(points).query_pairs(tol, output_type="ndarray")
    return sorted((int(i), int(j)) for i, j in pairs)


class GridField:
    """s and ∇s from a bicubic spline fitted to a field's values on a regular grid.

    Built once: `evaluate` on the (nx·ny) nodes of the box, then scipy's
    RectBivariateSpline (kx = ky = 3, interpolating). Queries outside the box fall back
    to the exact `field`, so the result is defined everywhere.

    Args:
        field: the exact field (anything with `evaluate(q) -> (s, grad)`).
        box: (x0, y0, x1, y1), metres, the region covered by the grid.
        cell: node spacing, metres (the box is widened to a whole number of cells).
    """

    def __init__(self, field: TpsField, box: tuple[float, float, float, float], cell: float):
        from scipy.interpolate import RectBivariateSpline

        if not cell > 0:
            raise ValueError(f"grid cell must be positive, got {cell}")
        x0, y0, x1, y1 = box
        nx = max(int(np.ceil((x1 - x0) / cell)), 4) + 1
        ny = max(int(np.ceil((y1 - y0) / cell)), 4) + 1
        self.xs = x0 + cell * np.arange(nx)
        self.ys = y0 + cell * np.arange(ny)
        self.field = field
        self.cell = float(cell)
        values = self._node_values(field, nx, ny)
        self.spline = RectBivariateSpline(self.xs, self.ys, values, kx=3, ky=3, s=0)

    def _node_values(self, field: TpsField, nx: int, ny: int) -> np.ndarray:
        """S at the grid's nodes (nx, ny), from the disk cache when this grid was made before."""
        from swarm_pymunk.shapes.diskcache import cached_arrays

        def compute() -> dict[str, np.ndarray]:
            gx, gy = np.meshgrid(self.xs, self.ys, indexing="ij")
            return {"values": field.value(np.column_stack([gx.ravel(), gy.ravel()]))}

        parts = (field.centers, field.weights, field.affine, field.shift, field.scale)
        values = cached_arrays("grid-v1", (*parts, self.xs, self.ys), compute, ("values",))
        return values["values"].reshape(nx, ny)

    @property
    def box(self) -> tuple[float, float, float, float]:
        """The region the grid covers, (x0, y0, x1, y1), metres."""
        return (float(self.xs[0]), float(self.ys[0]), float(self.xs[-1]), float(self.ys[-1]))

    @property
    def nodes(self) -> int:
        """Number of grid nodes."""
        return int(self.xs.size * self.ys.size)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2) for q (N, 2), metres: spline inside, exact outside."""
        q = np.asarray(q, dtype=float).reshape(-1, 2)
        x, y = q[:, 0], q[:, 1]
        inside = (x >= self.xs[0]) & (x <= self.xs[-1]) & (y >= self.ys[0]) & (y <= self.ys[-1])
        if inside.all():
            return self._spline_eval(x, y)
        s = np.empty(q.shape[0])
        g = np.empty((q.shape[0], 2))
        if inside.any():
            s[inside], g[inside] = self._spline_eval(x[inside], y[inside])
        out = ~inside
        s[out], g[out] = self.field.evaluate(q[out])
        return s, g

    def _spline_eval(self, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        sp = self.spline
        s = sp.ev(x, y)
        g = np.column_stack([sp.ev(x, y, dx=1), sp.ev(x, y, dy=1)])
        return s, g
