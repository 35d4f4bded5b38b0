"""Fitted shapes (paper §6) and the checks of their zero set (paper §7).

`FittedShape` is a TPS field with its constraint points, `UnionOfShapes` a union of
disjoint parts; `general` builds them from a spec. `zero_set_problems` reports what the
build warns of: a closed component that no boundary constraint point is near is spurious,
and a local minimum of f = s² off ∂S is a trap. Positions are (N, 2) float64, metres.
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.shapes.base import Bounds, Shape
from swarm_pymunk.shapes.outline import Constraints, polyline_length
from swarm_pymunk.shapes.tps import GridField, TpsField

__all__ = [
    "AUTO_GRID_MIN_POINTS",
    "GRID_PAD",
    "FittedShape",
    "UnionOfShapes",
    "contour_on_grid",
    "zero_set_problems",
]

AUTO_GRID_MIN_POINTS = 128
"""eval: auto uses the grid from this many constraint points up (benchmarks/bench_tps.py)."""

GRID_PAD = 0.2
"""The grid and the checks cover the constraint points' box padded by this × size."""


class FittedShape(Shape):
    """A TPS field s with its constraint points, evaluated exactly or through a grid.

    Args:
        field: the fitted TPS.
        constraints: the boundary, inside and outside points it was fitted to (metres).
        frame: (k, 2) ring points (also in `field`), metres.
        spacing: distance between neighbouring boundary points, metres.
        offset: the normal offset d, metres (0: none).
        eval_mode: "exact", "grid" or "auto".
        grid_resolution: grid cells along the longer side of `bounds`.
    """

    def __init__(
        self,
        field: TpsField,
        constraints: Constraints,
        frame: np.ndarray,
        spacing: float,
        offset: float,
        eval_mode: str = "auto",
        grid_resolution: int = 160,
    ):
        self.field = field
        self.constraints = constraints
        self.frame = np.asarray(frame, dtype=float).reshape(-1, 2)
        self.spacing = float(spacing)
        self.offset = float(offset)
        lo = constraints.boundary.min(axis=0)
        hi = constraints.boundary.max(axis=0)
        self._bounds: Bounds = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
        if eval_mode == "auto":
            eval_mode = "grid" if field.m >= AUTO_GRID_MIN_POINTS else "exact"
        self.eval_mode = eval_mode
        self.grid: GridField | None = None
        if eval_mode == "grid":
            self.grid = GridField(field, self.check_box, self.size / grid_resolution)

    @property
    def size(self) -> float:
        """The longer side of `bounds`, metres."""
        x0, y0, x1, y1 = self._bounds
        return max(x1 - x0, y1 - y0)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2) for q (N, 2), metres."""
        if self.grid is not None:
            return self.grid.evaluate(q)
        return self.field.evaluate(q)

    def evaluate_exact(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """S (N,) and ∇s (N, 2) by the exact TPS sum, whatever `eval_mode` is."""
        return self.field.evaluate(q)

    @property
    def bounds(self) -> Bounds:
        """Box of the boundary constraint points, metres."""
        return self._bounds

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The zero set over `check_box` as polylines (M, 2), `resolution` cells a side.

        Spurious components near the shape (see `zero_set_problems`) are included.
        """
        return contour_on_grid(self, self.check_box, resolution)[0]

    @property
    def constraint_points(self) -> np.ndarray:
        """All points the TPS went through, (m, 2): boundary, inside, outside, frame."""
        return np.concatenate([self.constraints.points, self.frame])

    @property
    def constraint_box(self) -> Bounds:
        """Box of all constraint points but the frame, metres (contains `bounds`)."""
        c = self.constraints
        pts = np.concatenate([c.boundary, c.inside, c.outside])
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    @property
    def check_box(self) -> Bounds:
        """`constraint_box` padded by GRID_PAD × `size`: the grid's and the checks' region."""
        x0, y0, x1, y1 = self.constraint_box
        pad = GRID_PAD * self.size
        return (x0 - pad, y0 - pad, x1 + pad, y1 + pad)

    @property
    def boundary_points(self) -> np.ndarray:
        """The points with s = 0, (n, 2), metres."""
        return self.constraints.boundary


class UnionOfShapes(Shape):
    """s = min_i s_i over disjoint parts; ∇s is the gradient of the minimising part."""

    def __init__(self, parts: list[Shape]):
        self.parts = list(parts)

    def evaluate(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Return s (N,) and ∇s (N, 2) for q (N, 2), metres."""
        results = [p.evaluate(q) for p in self.parts]
        values = np.stack([s for s, _ in results])
        which = np.argmin(values, axis=0)
        rows = np.arange(values.shape[1])
        grads = np.stack([g for _, g in results])
        return values[which, rows], grads[which, rows]

    @property
    def bounds(self) -> Bounds:
        """The box around all parts' boxes, metres."""
        boxes = np.array([p.bounds for p in self.parts])
        return (
            float(boxes[:, 0].min()),
            float(boxes[:, 1].min()),
            float(boxes[:, 2].max()),
            float(boxes[:, 3].max()),
        )

    def boundary(self, resolution: int = 400) -> list[np.ndarray]:
        """The parts' boundaries together."""
        return [line for p in self.parts for line in p.boundary(resolution)]

    @property
    def constraint_points(self) -> np.ndarray | None:
        """The parts' constraint points together, or None if no part has any."""
        pts = [p.constraint_points for p in self.parts if p.constraint_points is not None]
        return np.concatenate(pts) if pts else None


# ---------------------------------------------------------------- checks (paper §7)


def contour_on_grid(
    shape: Shape, box: Bounds, resolution: int
) -> tuple[list[np.ndarray], tuple[np.ndarray, np.ndarray, np.ndarray], float]:
    """Zero-set polylines of `shape` on a grid over `box`; also the grid (x, y, s) and cell."""
    import contourpy

    x0, y0, x1, y1 = box
    cell = max(x1 - x0, y1 - y0) / resolution
    xs = np.linspace(x0, x1, max(int(round((x1 - x0) / cell)), 8) + 1)
    ys = np.linspace(y0, y1, max(int(round((y1 - y0) / cell)), 8) + 1)
    gx, gy = np.meshgrid(xs, ys)
    s = shape.value(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
    gen = contourpy.contour_generator(gx, gy, s, line_type=contourpy.LineType.Separate)
    lines = [np.asarray(line, dtype=float) for line in gen.lines(0.0) if len(line) >= 2]
    return lines, (gx, gy, s), cell


def zero_set_problems(shape: FittedShape, resolution: int = 240) -> list[str]:
    """Spurious zero-set components and traps of f = s² near a fitted shape.

    Contours s = 0 over `shape.check_box` (the constraint points' box, frame left out,
    padded by GRID_PAD of the shape's longer side):
    a closed component whose every vertex is farther than 3 spacings from all boundary
    constraint points was made by no constraint point; a component that touches the
    region's edge means s < 0 there. Strict local minima of f on the same grid (3 × 3
    neighbourhoods) with |s| above 4 cells are places where a robot can stop off ∂S.

    Returns:
        Human-readable problems, empty when none was found.
    """
    from scipy.spatial import cKDTree

    lines, (gx, gy, s), cell = contour_on_grid(shape, shape.check_box, resolution)
    tree = cKDTree(shape.boundary_points)
    tol = 3.0 * shape.spacing + cell
    problems = []
    for line in lines:
        dist = tree.query(line)[0]
        closed = np.allclose(line[0], line[-1])
        where = f"near ({line[:, 0].mean():.3g}, {line[:, 1].mean():.3g})"
        if dist.min() > tol:
            problems.append(
                f"the zero set has a component no constraint point made {where} "
                f"(length {polyline_length(line, closed=False):.3g} m): robots can gather on it; "
                "add inside/outside points there"
            )
        elif not closed:
            problems.append(
                f"the zero set reaches the edge of the checked region {where}: s < 0 far from "
                "the shape"
            )
        elif dist.max() > tol:
            k = int(np.argmax(dist))
            problems.append(
                f"the zero set strays {dist.max():.3g} m from the constraint points near "
                f"({line[k, 0]:.3g}, {line[k, 1]:.3g}); use a smaller spacing there"
            )
    f = s * s
    inner = f[1:-1, 1:-1]
    is_min = np.ones(inner.shape, dtype=bool)
    for di in (-1, 0, 1):
        for dj in (-1, 0, 1):
            if di or dj:
                is_min &= inner < f[1 + di : f.shape[0] - 1 + di, 1 + dj : f.shape[1] - 1 + dj]
    # Next to ∂S every node is a minimum of f along the valley of zeros; |∇s| <= ~2 there,
    # so |s| > 4 cells keeps those out, and at a real trap s is bounded away from 0.
    traps = np.argwhere(is_min & (np.abs(s[1:-1, 1:-1]) > 4.0 * cell))
    if len(traps):
        pts = [(gx[1 + i, 1 + j], gy[1 + i, 1 + j], s[1 + i, 1 + j]) for i, j in traps[:3]]
        shown = ", ".join(f"({x:.3g}, {y:.3g}) with s = {v:.3g}" for x, y, v in pts)
        problems.append(
            f"f = s² has {len(traps)} local minimum(s) off the boundary, e.g. {shown}: robots "
            "can stop there (add constraint points, or set control.exploration)"
        )
    return problems
