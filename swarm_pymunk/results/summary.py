"""The run command's closing summary: headline metrics with units and a sensible precision.

`STARTED` is taken when the command imports this module (first thing it does), so the
summary can give the whole command's wall time beside the simulation's own
(`metrics["wall_time"]`: stepping and recording only, without loading, fitting shapes,
saving and rendering).
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

from swarm_pymunk.results.metrics import HEADLINE_METRICS

STARTED = time.perf_counter()
"""perf_counter() when the command started (this module's import), s."""

UNITS = {
    "boundary_error_max": "m",
    "boundary_error_mean": "m",
    "min_separation": "m",
    "converged_time": "s",
    "energy_final": "J/kg",
    "wall_time": "s",
}
"""Units of the headline metrics shown with one (fractions and counts have none)."""

LABELS: dict[str, str] = {}
"""Summary names that differ from the metrics.json key."""


def format_value(key: str, value: Any) -> str:
    """One metric for people: 4 significant digits and its unit; fractions as percentages."""
    if value is None:
        return "never" if key == "converged_time" else "n/a"
    if isinstance(value, bool) or isinstance(value, int):
        return str(value)
    if not isinstance(value, float) or not math.isfinite(value):
        return str(value)
    if key in ("on_boundary_fraction", "coverage", "edges_kept"):
        return f"{value:.3f} ({100 * value:.1f} %)"
    unit = UNITS.get(key)
    text = f"{value:.4g}" if abs(value) >= 1e-3 or value == 0 else f"{value:.3g}"
    return f"{text} {unit}" if unit else text


def summary_lines(
    status: str,
    name: str,
    metrics: Mapping[str, Any],
    out: Path,
    written: Iterable[Path] = (),
    now: float | None = None,
) -> list[str]:
    """The summary the run command prints: status line, headline metrics, files written.

    Args:
        status: the result's status ('completed', 'failed', 'interrupted').
        name: the scenario's name.
        metrics: the final metrics (metrics.json).
        out: the result directory.
        written: files the command wrote besides the data.
        now: perf_counter() at the end of the command (default: now).
    """
    lines = [f"{status}: {name} -> {out}/"]
    shown = [k for k in HEADLINE_METRICS if k != "wall_time"]
    width = max(len(LABELS.get(k, k)) for k in (*shown, "wall_time (whole command)"))
    for key in shown:
        lines.append(f"  {LABELS.get(key, key):<{width}}  {format_value(key, metrics.get(key))}")
    elapsed = (time.perf_counter() if now is None else now) - STARTED
    for label, value in (
        ("wall_time (simulation)", metrics.get("wall_time")),
        ("wall_time (whole command)", float(elapsed)),
    ):
        lines.append(f"  {label:<{width}}  {format_value('wall_time', value)}")
    lines += [f"  wrote {path}" for path in written]
    return lines
