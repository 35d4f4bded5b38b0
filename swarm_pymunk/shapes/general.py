"""General shapes (paper §6): thin-plate-spline fields through constraint points.

Sources: `tps` (boundary points as given), `polygon`, `text` (font outlines), `image`
(mask contours), and `union` of disjoint parts (s = min over the parts, each keeping
its own field; one TPS over all parts would couple them and could not hold analytic
parts).

Constraints (Turk & O'Brien; Carr et al.): s = 0 at points sampled evenly along each
outline; ∓dist at those points moved by d along the inward/outward normal (d clipped to
half the local stroke or gap width); −dist / +dist at explicit inside/outside points and
at a `frame` ring of 64 points around the shape (dist: distance to the outline); and the
given value at each of `constraints`. With |∇s| ≈ 1 near ∂S the gains mean what they
mean on a circle.

At build time the zero set is contoured and checked (paper §7): a closed component that
no boundary constraint point is near is spurious, and a local minimum of f = s² off ∂S
is a trap; both are reported as ScenarioWarning.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np

from swarm_pymunk.schema import shapes as spec_types
from swarm_pymunk.shapes.base import Bounds, BuiltShape, Shape
from swarm_pymunk.shapes.outline import (
    Constraints,
    ShapeInputError,
    distance_to_outline,
    fit_box,
    inside_outline,
    orient,
    outline_box,
    outline_constraints,
    polygon_is_simple,
    polyline_length,
)
from swarm_pymunk.shapes.tps import GridField, SingularSystemError, TpsField, fit_tps

__all__ = [
    "AUTO_GRID_MIN_POINTS",
    "FittedShape",
    "UnionOfShapes",
    "build_general",
    "fit_general",
]

AUTO_GRID_MIN_POINTS = 128
"""eval: auto uses the grid from this many constraint points up (benchmarks/bench_tps.py)."""

MAX_CONSTRAINT_POINTS = 6000
"""Above this the dense (m+3)² solve takes too long: refuse and ask for a larger spacing."""

FRAME_POINTS = 64
GRID_PAD = 0.2  # grid and checks cover the constraint points' box padded by this × size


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
        return _contour(self, self.check_box, resolution)[0]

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


# ---------------------------------------------------------------- building


def fit_general(spec: spec_types.GeneralShapeBase, base_dir: Path) -> BuiltShape:
    """Fit the TPS field of a `tps`, `polygon`, `text` or `image` spec (no cache).

    Relative image paths resolve against `base_dir`. The warnings are the paper's §7
    problems of the fitted zero set (`zero_set_problems`), for the caller to emit.

    Raises:
        ShapeInputError: bad input, naming the key inside the spec (e.g. `font`, `inside.0`).
    """
    match spec:
        case spec_types.TpsShape():
            contours = []
            for k, curve in enumerate(spec.boundary):
                if len(curve) < 3:
                    raise ShapeInputError(
                        f"boundary.{k}",
                        f"expected a closed curve of at least 3 points, got {len(curve)}",
                    )
                contours.append(np.asarray(curve, dtype=float))
            gaps = [
                np.linalg.norm(np.diff(np.vstack([c, c[:1]]), axis=0), axis=1) for c in contours
            ]
            spacing = float(np.median(np.concatenate(gaps)))
            return _fit(spec, contours, None, spacing)
        case spec_types.PolygonShape():
            poly = np.asarray(spec.points, dtype=float)
            crossing = polygon_is_simple(poly)
            if crossing is not None:
                i, j = crossing
                raise ShapeInputError(
                    "points", f"edges {i} and {j} cross: expected a simple polygon"
                )
            if abs(_area(poly)) <= 0:
                raise ShapeInputError("points", "the polygon has zero area")
            return _fit(spec, [poly], spec.spacing, None)
        case spec_types.TextShape():
            from swarm_pymunk.shapes.text import text_contours

            contours = fit_box(text_contours(spec.text, spec.font), spec.height, spec.center)
            return _fit(spec, contours, spec.spacing, None)
        case spec_types.ImageShape():
            return _build_image(spec, base_dir)
    raise ShapeInputError("kind", f"not a general shape: {type(spec).__name__}")


def build_general(
    spec: spec_types.GeneralShapeBase, base_dir: str | Path | None = None, *, path: str = "shape"
) -> FittedShape:
    """Fit a general shape and emit its warnings (`fit_general`, bad input as ScenarioError).

    Raises:
        ScenarioError: bad input, naming the key (e.g. `shape.font`, `shape.inside.0`).

    Warns:
        ScenarioWarning: spurious zero-set components or local minima of f (paper §7).
    """
    from swarm_pymunk.errors import ScenarioError, ScenarioWarning

    base = Path(base_dir) if base_dir is not None else Path.cwd()
    try:
        built = fit_general(spec, base)
    except ShapeInputError as exc:
        raise ScenarioError(f"{path}.{exc.key}", exc.message) from None
    for message in built.warnings:
        warnings.warn(f"{path}: {message}", ScenarioWarning, stacklevel=2)
    return built.shape  # type: ignore[return-value]


def _area(poly: np.ndarray) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _build_image(spec: spec_types.ImageShape, base: Path) -> BuiltShape:
    from swarm_pymunk.shapes.image import mask_contours, read_grey

    file = spec.path if os.path.isabs(spec.path) else str(base / spec.path)
    grey = read_grey(file)
    raw, _ = mask_contours(grey, spec.threshold)
    x0, y0, x1, y1 = outline_box(raw)
    scale = spec.height / max(y1 - y0, 1e-12)  # metres per pixel
    spacing = spec.spacing if spec.spacing is not None else _auto_spacing([c * scale for c in raw])
    contours, dropped = mask_contours(grey, spec.threshold, min_length=3.0 * spacing / scale)
    contours = fit_box(contours, spec.height, spec.center)
    built = _fit(spec, contours, spacing, None)
    if not dropped:
        return built
    note = f"dropped {dropped} mask contour(s) shorter than 3 × spacing ({3 * spacing:.3g} m)"
    return BuiltShape(built.shape, (note, *built.warnings))


def _auto_spacing(contours: list[np.ndarray]) -> float:
    x0, y0, x1, y1 = outline_box(contours)
    total = sum(polyline_length(c) for c in contours)
    return max(min(x1 - x0, y1 - y0) / 32.0, total / 640.0)


def _fit(
    spec: spec_types.GeneralShapeBase,
    contours: list[np.ndarray],
    spacing: float | None,
    own_spacing: float | None,
) -> BuiltShape:
    """Constraints from closed `contours` (resampled at `spacing`, or as given), then the TPS."""
    if spacing is None and own_spacing is None:
        spacing = _auto_spacing(contours)
    step = float(spacing if spacing is not None else own_spacing)  # type: ignore[arg-type]
    offset = spec.offset if spec.offset is not None else step
    _check_size(contours, spacing, step, offset)
    cons = outline_constraints(contours, spacing, offset)
    oriented = orient(contours)
    extra_in = np.asarray(spec.inside, dtype=float).reshape(-1, 2)
    extra_out = np.asarray(spec.outside, dtype=float).reshape(-1, 2)
    _check_sides(extra_in, oriented, True, "inside")
    _check_sides(extra_out, oriented, False, "outside")
    if offset <= 0 and not (len(extra_in) or len(extra_out) or any(c[2] for c in spec.constraints)):
        raise ShapeInputError("offset", _DEGENERATE)
    cons = cons.with_points(
        extra_in,
        -distance_to_outline(extra_in, contours),
        extra_out,
        distance_to_outline(extra_out, contours),
    )
    frame = _frame_points(cons.boundary, spec.frame)
    given_values = np.asarray(spec.constraints, dtype=float).reshape(-1, 3)
    n_auto_in, n_auto_out = len(cons.inside) - len(extra_in), len(cons.outside) - len(extra_out)
    given = [(f"boundary.{k}.", c) for k, c in enumerate(contours)]
    _check_duplicates(
        (given if spacing is None else [("a boundary point", cons.boundary)])
        + [
            ("an automatic inside offset", cons.inside[:n_auto_in]),
            ("inside.", cons.inside[n_auto_in:]),
            ("an automatic outside offset", cons.outside[:n_auto_out]),
            ("outside.", cons.outside[n_auto_out:]),
            ("constraints.", given_values[:, :2]),
            ("a frame point", frame),
        ]
    )
    xy, v = given_values[:, :2], given_values[:, 2]
    cons = Constraints(
        boundary=np.concatenate([cons.boundary, xy[v == 0]]),
        inside=np.concatenate([cons.inside, xy[v < 0]]),
        inside_values=np.concatenate([cons.inside_values, v[v < 0]]),
        outside=np.concatenate([cons.outside, xy[v > 0]]),
        outside_values=np.concatenate([cons.outside_values, v[v > 0]]),
    )
    points = np.concatenate([cons.points, frame])
    values = np.concatenate([cons.values, distance_to_outline(frame, contours)])
    from swarm_pymunk.input.budget import check_fit

    check_fit(len(points))  # the dense solve, against the command's memory limit
    try:
        field = fit_tps(points, values)
    except SingularSystemError as exc:
        raise ShapeInputError("boundary" if spacing is None else "spacing", str(exc)) from None
    shape = FittedShape(field, cons, frame, step, offset, spec.eval, spec.grid_resolution)
    return BuiltShape(shape, tuple(zero_set_problems(shape)))


_DEGENERATE = (
    "offset 0 and no inside/outside points: every constraint value is 0 (degenerate TPS); "
    "give a positive offset or at least one inside or outside point"
)


def _check_size(
    contours: list[np.ndarray], spacing: float | None, step: float, offset: float
) -> None:
    """Refuse fits whose dense solve would take too long (MAX_CONSTRAINT_POINTS)."""
    n_est = (
        sum(int(np.ceil(polyline_length(c) / step)) for c in contours)
        if spacing
        else sum(len(c) for c in contours)
    )
    if n_est * (3 if offset > 0 else 1) > MAX_CONSTRAINT_POINTS:
        raise ShapeInputError(
            "spacing",
            f"spacing {step:.3g} m gives about {n_est} boundary points and "
            f"{n_est * 3} constraints (limit {MAX_CONSTRAINT_POINTS}): use a larger spacing",
        )


def _frame_points(boundary: np.ndarray, frame: float) -> np.ndarray:
    if frame <= 0:
        return np.empty((0, 2))
    lo, hi = boundary.min(axis=0), boundary.max(axis=0)
    radius = frame * 0.5 * float(np.linalg.norm(hi - lo))
    t = np.linspace(0.0, 2.0 * np.pi, FRAME_POINTS, endpoint=False)
    return 0.5 * (lo + hi) + radius * np.column_stack([np.cos(t), np.sin(t)])


def _check_sides(pts: np.ndarray, contours: list[np.ndarray], want_inside: bool, key: str) -> None:
    if not len(pts):
        return
    inside = inside_outline(pts, contours)
    bad = np.flatnonzero(inside != want_inside)
    if len(bad):
        i = int(bad[0])
        side = "outside" if want_inside else "inside"
        raise ShapeInputError(
            f"{key}.{i}", f"point ({pts[i, 0]:.6g}, {pts[i, 1]:.6g}) is {side} the boundary"
        )


def _check_duplicates(groups: list[tuple[str, np.ndarray]]) -> None:
    """Coincident constraint points make the system singular: name them by key.

    `groups` are (label, (k, 2) points) in the order they enter the TPS; a label ending
    in "." is a key prefix whose items are numbered (e.g. "inside."), other labels
    describe automatic points.
    """
    from swarm_pymunk.shapes.tps import duplicate_pairs

    points = np.concatenate([g for _, g in groups])
    extent = float(np.max(points.max(axis=0) - points.min(axis=0)))
    pairs = duplicate_pairs(points, 1e-9 * max(extent, 1e-300))
    if not pairs:
        return
    starts = np.cumsum([0] + [len(g) for _, g in groups])

    def label(i: int) -> str:
        k = int(np.searchsorted(starts, i, side="right") - 1)
        name = groups[k][0]
        return f"{name}{i - starts[k]}" if name.endswith(".") else name

    i, j = pairs[0]
    a, b = label(i), label(j)
    key, other = (b, a) if "." in b else (a, b)
    raise ShapeInputError(
        key if "." in key else "boundary",
        f"coincides with {other} at ({points[i, 0]:.6g}, {points[i, 1]:.6g}): "
        "the TPS system is singular",
    )


# ---------------------------------------------------------------- checks (paper §7)


def _contour(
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

    lines, (gx, gy, s), cell = _contour(shape, shape.check_box, resolution)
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
