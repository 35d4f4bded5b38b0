"""What the atlas found: a factor's ladder, a pair at its edges, a grid, the whole study.

Plain records: `study` fills them, `text` and `page` (with `figures`) read them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Protocol

from swarm_pymunk.atlas.analysis import Break, Level
from swarm_pymunk.atlas.design import Factor, Plan
from swarm_pymunk.atlas.modes import Criterion
from swarm_pymunk.atlas.points import BreakingPoint

__all__ = ["AtlasResult", "Cells", "FactorResult", "Grid", "Pair", "Runs"]


class Runs(Protocol):
    """The study's runs on its store, as the refinement stages use them (`study` has one)."""

    store: Any
    execute: dict[str, Any]
    ran: int

    def expand(
        self,
        parameters: dict[str, list[Any]],
        context: dict[str, Any],
        seeds: list[int] | None = None,
        duration: float | None = None,
    ) -> list[Any]:
        """The run specs of `parameters` over the seeds (default the plan's) and duration."""

    def run(self, specs: list[Any]) -> None:
        """Run whichever of `specs` the store does not hold yet."""

    def rows(self, specs: list[Any]) -> list[dict[str, Any]]:
        """The stored rows of `specs`, in their order."""

    def options(self) -> Any:
        """The worker options every run of the study gets."""


class Cells(Protocol):
    """Rows of (value, seed) cells of a factor at a duration (`stage` has one)."""

    specs: dict[str, Any]

    def __call__(
        self, f: Factor, cells: list[tuple[Any, int]], duration: float
    ) -> list[dict[str, Any]]:
        """Run the missing cells and return every cell's row."""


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
    """Stage 3: success rate over a × b (`rates[j][i]`: b level j, a level i)."""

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
    points: list[BreakingPoint] = field(default_factory=list)
    criteria: dict[str, list[Criterion]] = field(default_factory=dict)
    checks: list[dict[str, Any]] = field(default_factory=list)
    json: Path | None = None

    def _repr_html_(self) -> str:
        """Jupyter's view: the atlas page (its images are embedded)."""
        return self.html.read_text(encoding="utf-8") if self.html else "<p>(no page yet)</p>"
