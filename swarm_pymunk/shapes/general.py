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

At build time the zero set is contoured and checked (paper §7, `fitted.zero_set_problems`):
a closed component that no boundary constraint point is near is spurious, and a local
minimum of f = s² off ∂S is a trap; both are reported as ScenarioWarning.
"""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import numpy as np

from swarm_pymunk.schema import shapes as spec_types
from swarm_pymunk.schema.polygon import crossing_edges
from swarm_pymunk.shapes.base import BuiltShape
from swarm_pymunk.shapes.fitted import (
    AUTO_GRID_MIN_POINTS,
    FittedShape,
    UnionOfShapes,
    zero_set_problems,
)
from swarm_pymunk.shapes.outline import (
    Constraints,
    ShapeInputError,
    distance_to_outline,
    fit_box,
    inside_outline,
    orient,
    outline_box,
    outline_constraints,
    polyline_length,
)
from swarm_pymunk.shapes.tps import SingularSystemError, fit_tps

__all__ = [
    "AUTO_GRID_MIN_POINTS",
    "FittedShape",
    "UnionOfShapes",
    "build_general",
    "fit_general",
    "zero_set_problems",
]

MAX_CONSTRAINT_POINTS = 6000
"""Above this the dense (m+3)² solve takes too long: refuse and ask for a larger spacing."""

FRAME_POINTS = 64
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
            crossing = crossing_edges(poly)  # vectorised: 5000 vertices in ~1 s, not minutes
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
    from swarm_pymunk.shapes.fitlimit import check_fit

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
