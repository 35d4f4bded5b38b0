"""Shared pieces of the scenario schema: the frozen base model and constrained number types."""

from __future__ import annotations

from typing import Annotated

from pydantic import BaseModel, ConfigDict, Field

FiniteFloat = Annotated[float, Field(allow_inf_nan=False)]
PositiveFloat = Annotated[float, Field(gt=0, allow_inf_nan=False)]
NonNegativeFloat = Annotated[float, Field(ge=0, allow_inf_nan=False)]
Probability = Annotated[float, Field(ge=0, lt=1, allow_inf_nan=False)]
PositiveInt = Annotated[int, Field(gt=0, strict=True)]
NonNegativeInt = Annotated[int, Field(ge=0, strict=True)]
Vec2 = tuple[FiniteFloat, FiniteFloat]
Box = tuple[FiniteFloat, FiniteFloat, FiniteFloat, FiniteFloat]


class Model(BaseModel):
    """Base of every scenario block: frozen, and unknown keys are errors."""

    model_config = ConfigDict(extra="forbid", frozen=True)


def check_box(box: Box, path: str) -> Box:
    """Raise ValueError unless box = (x0, y0, x1, y1) has x0 < x1 and y0 < y1."""
    x0, y0, x1, y1 = box
    if not (x0 < x1 and y0 < y1):
        raise ValueError(f"{path}: expected [x0, y0, x1, y1] with x0 < x1 and y0 < y1")
    return box
