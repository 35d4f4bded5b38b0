"""Shared pieces of the scenario schema: the frozen base model and constrained number types.

Numbers are numbers: every float, int and bool of the input files is strict, so
`duration: true`, `duration: "10"` and `collisions: 1` are errors like `seed: "7"` (an int
is accepted where a float is expected). Coordinates and lengths are bounded by COORD_MAX and
lengths from below by LENGTH_MIN, so that no shape, start or obstacle can overflow (1e300² is
inf), underflow (1e-300² is 0) or size a grid or a cell list by it; every other float is
bounded by MAGNITUDE_MAX.
"""

from __future__ import annotations

import re
from typing import Annotated, Any

from pydantic import BaseModel, ConfigDict, Field

COORD_MAX = 1e6
"""Largest |coordinate| and length in a scenario, m (1,000 km)."""
LENGTH_MIN = 1e-6
"""Smallest length (a radius, range, spacing), m: below it squares underflow and cells overflow."""


MAGNITUDE_MAX = 1e12
"""Bound of every float that names no bound of its own on that side (gains, masses, stds):
far beyond any physical value, and far enough below overflow that sums, means and products
of a few such values stay finite."""


def number(**bounds: Any) -> Any:
    """A strict, finite float with pydantic bounds (gt, ge, lt, le).

    A side that has no bound of its own is bounded by MAGNITUDE_MAX.
    """
    if "le" not in bounds and "lt" not in bounds:
        bounds["le"] = MAGNITUDE_MAX
    if "ge" not in bounds and "gt" not in bounds:
        bounds["ge"] = -MAGNITUDE_MAX
    return Annotated[float, Field(strict=True, allow_inf_nan=False, **bounds)]


def integer(**bounds: Any) -> Any:
    """A strict int (no bool, no string, no float) with pydantic bounds."""
    return Annotated[int, Field(strict=True, **bounds)]


FiniteFloat = number()
PositiveFloat = number(gt=0)
NonNegativeFloat = number(ge=0)
Probability = number(ge=0, lt=1)
Fraction = number(ge=0, le=1)
PositiveInt = integer(gt=0)
NonNegativeInt = integer(ge=0)
Flag = Annotated[bool, Field(strict=True)]
Coord = number(ge=-COORD_MAX, le=COORD_MAX)
Length = number(ge=LENGTH_MIN, le=COORD_MAX)
Offset = number(ge=0, le=COORD_MAX)
Vec2 = tuple[Coord, Coord]
Box = tuple[Coord, Coord, Coord, Coord]

NAME_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
"""A safe name: it names a directory (renders/<name>/), so no '/', no '..', no spaces."""


class Model(BaseModel):
    """Base of every scenario block: frozen, and unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", frozen=True)


def check_box(box: Box, path: str) -> Box:
    """Raise ValueError unless box = (x0, y0, x1, y1) has x0 < x1 and y0 < y1."""
    x0, y0, x1, y1 = box
    if not (x0 < x1 and y0 < y1):
        raise ValueError(f"{path}: expected [x0, y0, x1, y1] with x0 < x1 and y0 < y1")
    return box


def check_name(name: str) -> str:
    """Raise ValueError unless `name` is a safe slug (see NAME_RE)."""
    if not NAME_RE.fullmatch(name):
        raise ValueError(
            "expected a safe name: letters, digits, '.', '_' and '-', starting with a letter "
            f"or digit, at most 100 characters (it names renders/<name>/), got {name!r}"
        )
    return name
