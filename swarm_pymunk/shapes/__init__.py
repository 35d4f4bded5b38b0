"""Shape functions s(q) whose zero set is the target boundary (paper §4.2.1 and §6)."""

import importlib
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from swarm_pymunk.shapes.analytic import Circle, Ellipse, Star, Superellipse
    from swarm_pymunk.shapes.base import (
        Scaled,
        Shape,
        boundary_distance,
        first_order_distance,
        normalized,
    )
    from swarm_pymunk.shapes.build import ShapeCache, build_shape

__all__ = [
    "Circle",
    "Ellipse",
    "Scaled",
    "Shape",
    "ShapeCache",
    "Star",
    "Superellipse",
    "boundary_distance",
    "build_shape",
    "first_order_distance",
    "normalized",
]

_HOME = {
    **dict.fromkeys(["Circle", "Ellipse", "Star", "Superellipse"], "analytic"),
    **dict.fromkeys(
        ["Scaled", "Shape", "boundary_distance", "first_order_distance", "normalized"], "base"
    ),
    **dict.fromkeys(["ShapeCache", "build_shape"], "build"),
}


def __getattr__(name: str) -> Any:
    # imported on first use: a command refused on its input reads `shapes.fitlimit` only,
    # and the shapes' kernels pull in numba (~0.3 s of CPU)
    if name in _HOME:
        return getattr(importlib.import_module(f"swarm_pymunk.shapes.{_HOME[name]}"), name)
    raise AttributeError(f"module 'swarm_pymunk.shapes' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted([*globals(), *_HOME])
