"""What the atlas found: a factor's ladder, a pair at its edges, a grid, the whole study.

Plain records: `study` fills them, `text` and `page` (with `figures`) read them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from swarm_pymunk.atlas.analysis import Break, Level
from swarm_pymunk.atlas.design import Factor, Plan

__all__ = ["AtlasResult", "FactorResult", "Grid", "Pair"]


@dataclass(frozen=True, slots=True)
class FactorResult:
    """A factor's ladder of outcomes (stage 1)."""

    factor: Factor
    levels: list[Level]
    breaks: list[Break]
    no_effect: str | None


@dataclass(frozen=True, slots=True)
class Pair:
    """Stage 2: two factors at their edges, and how much more they fail together."""

    a: Factor
    b: Factor
    edge_a: Any
    edge_b: Any
    rate_both: float
    interaction: float
    margin: float


@dataclass(frozen=True, slots=True)
class Grid:
    """Stage 3: success rate over a × b (rates[j][i]: b level j, a level i)."""

    a: Factor
    b: Factor
    rates: list[list[float]]


@dataclass(slots=True)
class AtlasResult:
    """What the atlas found and wrote."""

    scenario: str
    out: Path
    quick: bool
    plan: Plan
    factors: list[FactorResult] = field(default_factory=list)
    pairs: list[Pair] = field(default_factory=list)
    grids: list[Grid] = field(default_factory=list)
    findings: list[str] = field(default_factory=list)
    best: dict[str, Any] | None = None
    worst: dict[str, Any] | None = None
    videos: dict[str, str] = field(default_factory=dict)
    total: int = 0
    ran: int = 0
    resumed: int = 0
    wall_time: float = 0.0
    html: Path | None = None
    png: Path | None = None
    tolerance: float = 0.1

    def _repr_html_(self) -> str:
        """Jupyter's view: the atlas page (its images are embedded)."""
        return self.html.read_text(encoding="utf-8") if self.html else "<p>(no page yet)</p>"
