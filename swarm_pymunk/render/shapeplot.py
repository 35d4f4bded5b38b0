"""Figures of shape functions (paper Figs. 1, 3, 5) and the `swarm-pymunk shape` command.

The heat map is f = s² on a square-root colour scale (so it reads as |s|, a distance
near ∂S) with level sets of s in grey, the zero isocontour ∂S in white, and the
constraint points of fitted shapes: on ∂S (white dots), inside (blue), outside (red).
matplotlib with the Agg backend, imported inside the functions.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.shapes.base import Shape

__all__ = ["plot_scenario_shapes", "plot_shape", "plot_shapes", "shape_target"]

_PAD = 0.15  # fraction of the larger side added around the shape's bounds


def plot_shape(
    shape: Shape, path: str | os.PathLike[str], *, title: str | None = None, resolution: int = 400
) -> Path:
    """Write a PNG of one shape function to `path` (parent directories are created)."""
    return plot_shapes([shape], path, titles=[title] if title else None, resolution=resolution)


def plot_shapes(
    shapes: list[Shape],
    path: str | os.PathLike[str],
    *,
    titles: list[str] | None = None,
    resolution: int = 400,
) -> Path:
    """Write a PNG with one panel per shape (a schedule's targets, in order) to `path`."""
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt

    n = len(shapes)
    cols = min(n, 3)
    rows = -(-n // cols)
    aspect = [_aspect(s) for s in shapes]
    panel_w = 6.0
    # the axes get the panel width less the colour bar and labels (~1.6 in), and an equal
    # aspect ratio; add room for the title and the x label
    panel_h = (panel_w - 1.6) * min(max(max(aspect), 0.25), 2.5) + 1.1
    fig, axes = plt.subplots(
        rows, cols, figsize=(panel_w * cols, panel_h * rows + 0.4), squeeze=False
    )
    try:
        for k, ax in enumerate(axes.ravel()):
            if k >= n:
                ax.set_visible(False)
                continue
            title = titles[k] if titles and k < len(titles) else None
            _draw(ax, fig, shapes[k], title, resolution)
        fig.tight_layout()
        out = Path(path)
        out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(out, dpi=110)
    finally:
        plt.close(fig)
    return out


def _plot_box(shape: Shape) -> tuple[float, float, float, float]:
    """The shape's bounds, widened to its constraint points (the far frame ring left out)."""
    boxes = [shape.bounds] + [p.constraint_box for p in _fitted_parts(shape)]
    b = np.array(boxes)
    return (b[:, 0].min(), b[:, 1].min(), b[:, 2].max(), b[:, 3].max())


def _aspect(shape: Shape) -> float:
    x0, y0, x1, y1 = _plot_box(shape)
    return (y1 - y0 + 1e-9) / (x1 - x0 + 1e-9)


def _draw(ax: Any, fig: Any, shape: Shape, title: str | None, resolution: int) -> None:
    from matplotlib.colors import PowerNorm

    x0, y0, x1, y1 = _plot_box(shape)
    pad = _PAD * max(x1 - x0, y1 - y0)
    x0, y0, x1, y1 = x0 - pad, y0 - pad, x1 + pad, y1 + pad
    nx = resolution
    ny = max(int(resolution * (y1 - y0) / (x1 - x0)), 16)
    xs, ys = np.linspace(x0, x1, nx), np.linspace(y0, y1, ny)
    gx, gy = np.meshgrid(xs, ys)
    s = shape.value(np.column_stack([gx.ravel(), gy.ravel()])).reshape(gx.shape)
    f = s * s
    im = ax.imshow(
        f,
        origin="lower",
        extent=(x0, x1, y0, y1),
        cmap="magma",
        norm=PowerNorm(gamma=0.5, vmin=0.0, vmax=float(np.percentile(f, 99))),
        interpolation="bilinear",
    )
    span = float(np.max(np.abs(s)))
    levels = np.linspace(-span, span, 17)
    levels = levels[np.abs(levels) > 1e-9 * span]
    ax.contour(gx, gy, s, levels=levels, colors="0.75", linewidths=0.4, alpha=0.6)
    ax.contour(gx, gy, s, levels=[0.0], colors="white", linewidths=1.6)
    _mark_constraints(ax, shape)
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title)
    fig.colorbar(im, ax=ax, fraction=0.046, pad=0.04, label="f = s²  (m²)")


def _mark_constraints(ax: Any, shape: Shape) -> None:
    fitted = _fitted_parts(shape)
    for part in fitted:
        c = part.constraints
        ax.plot(*c.boundary.T, "o", ms=1.6, color="white", mec="none", alpha=0.9)
        ax.plot(*c.inside.T, "o", ms=1.2, color="#4ea8ff", mec="none")
        ax.plot(*c.outside.T, "o", ms=1.2, color="#ff5a4e", mec="none")
    if fitted:
        ax.plot([], [], "o", color="white", label="on ∂S (s = 0)")
        ax.plot([], [], "o", color="#4ea8ff", label="inside (s < 0)")
        ax.plot([], [], "o", color="#ff5a4e", label="outside (s > 0)")
        # "best": the corner clear of the constraint points (upper right covered a wide
        # word's last letter)
        ax.legend(loc="best", fontsize=7, framealpha=0.6)


def _fitted_parts(shape: Shape) -> list[Any]:
    from swarm_pymunk.shapes.base import Scaled
    from swarm_pymunk.shapes.general import FittedShape, UnionOfShapes

    if isinstance(shape, Scaled):
        return _fitted_parts(shape.inner)
    if isinstance(shape, FittedShape):
        return [shape]
    if isinstance(shape, UnionOfShapes):
        return [p for part in shape.parts for p in _fitted_parts(part)]
    return []


def shape_target(out: str | None, name: str) -> Path:
    """Where `swarm-pymunk shape` writes: renders/<name>/shape.png, FILE.png, or DIR/shape.png.

    `out` is a directory (written into) when it exists as one or has no suffix.

    Raises:
        ValueError: `out` names a file that is not a .png.
    """
    if out is None:
        return Path("renders") / name / "shape.png"
    target = Path(out)
    if target.is_dir() or not target.suffix:
        return target / "shape.png"
    if target.suffix.lower() != ".png":
        raise ValueError(f"--out: expected a .png file or a directory, got {out!r}")
    return target


def plot_scenario_shapes(scenario: Any, target: str | os.PathLike[str]) -> Path:
    """Plot every target of a scenario (the `shape`, then each `schedule` entry) in one PNG."""
    from swarm_pymunk.shapes.build import scenario_shapes

    shapes = scenario_shapes(scenario)
    specs = [scenario.shape] + [e.shape for e in scenario.schedule]
    times = ["start"] + [
        f"at {e.at} s" if isinstance(e.at, float | int) else f"at {e.at}" for e in scenario.schedule
    ]
    titles = [f"{_describe(spec)} ({when})" for spec, when in zip(specs, times, strict=True)]
    return plot_shapes(shapes, target, titles=titles)


def _describe(spec: Any) -> str:
    kind = spec.kind
    if kind == "text":
        return f"text {spec.text!r}"
    if kind == "image":
        return f"image {Path(spec.path).name}"
    return kind
