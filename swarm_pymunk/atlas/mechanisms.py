"""Explanations the atlas tests instead of stating: each a check with its figures.

Floor friction, the dead band: a robot at distance d from ∂S feels the shape force
m_nom · 2 k_s |s| |∇s| ≈ 2 k_s m_nom |∇s|² d (first order, s ≈ |∇s| d), and Coulomb floor
friction holds it still while that is below μ m g. It therefore stalls outside the band
(d > tolerance) once μ > μ* = 2 k_s m_nom |∇s|² tolerance / (m g). μ* is computed over ∂S
(median, min, max of |∇s| on the sampled boundary) and set beside the measured breaking
point of 'reached', and beside the same factor measured on the scenario without its
interactions (`control.interactions: []`): there the dead band is the only mechanism, so
the prediction is tested where it should hold, and the gap on the full scenario is what
the interactions add.

Repulsion range δ: the closest approach of two bodies (min_separation, median per level of
the ladder) against 2 r, the diameter: whether bodies touch, measured, at each δ.
"""

from __future__ import annotations

import dataclasses
import math
from typing import TYPE_CHECKING, Any

import numpy as np

from swarm_pymunk.atlas.points import BreakingPoint, Settings, find_points

if TYPE_CHECKING:
    from swarm_pymunk.atlas.records import AtlasResult, Cells, Runs
    from swarm_pymunk.schema.scenario import Scenario

__all__ = ["dead_band", "explanation_checks"]


def dead_band(scenario: Scenario) -> dict[str, float]:
    """μ* of the dead band over ∂S (module docstring): {median, min, max}, dimensionless."""
    from swarm_pymunk.shapes.build import scenario_shapes

    shape = scenario_shapes(scenario)[0]
    q = np.concatenate(shape.boundary())
    _, grad = shape.evaluate(q)
    g2 = np.einsum("ij,ij->i", grad, grad)
    rb = scenario.robots
    mass = float(np.mean(rb.mass))
    m_nom = float(rb.nominal_mass) if isinstance(rb.nominal_mass, int | float) else mass
    k = 2 * scenario.control.shape_gain * m_nom * scenario.metrics.tolerance
    mu = k * g2 / (mass * scenario.physics.gravity)
    return {
        "median": float(np.median(mu)),
        "min": float(mu.min()),
        "max": float(mu.max()),
    }


def _point(points: list[BreakingPoint], mode: str) -> dict[str, Any] | None:
    p = next((p for p in points if p.mode == mode and p.side == "above"), None)
    if p is None:
        return None
    lo, hi = p.interval
    return {"estimate": p.estimate, "ci_low": lo, "ci_high": hi, "mode": mode}


def _friction(
    runs: Runs, scenario: Scenario, result: AtlasResult, settings: Settings, cells: Cells
) -> dict[str, Any] | None:
    fr = next((fr for fr in result.factors if fr.factor.name == "ground_friction"), None)
    if fr is None:
        return None
    mine = [p for p in result.points if p.factor.name == "ground_friction"]
    check: dict[str, Any] = {
        "check": "floor friction dead band",
        "predicted": dead_band(scenario),
        "measured": _point(mine, "reached"),
        "measured_all": _point(mine, "all"),
        "without_interactions": None,
    }
    if scenario.control.interactions:
        f = dataclasses.replace(
            fr.factor,
            name="ground_friction_alone",
            label=fr.factor.label + ", without interactions",
            context={**fr.factor.context, "control.interactions": []},
        )
        ladder = runs.expand({f.key: list(f.levels)}, f.context)
        runs.run(ladder)
        by_id = {r.run_id: r for r in ladder}
        rows = [{**row, f.key: by_id[row["run_id"]].overrides[f.key]} for row in runs.rows(ladder)]
        cells.specs.update(by_id)
        crit = [c for c in result.criteria[fr.factor.name] if c.mode == "reached"]
        once = dataclasses.replace(settings, duration_check=False)
        alone = find_points(f, rows, crit, cells, once)
        result.points += alone
        check["without_interactions"] = _point(alone, "reached")
    return check


def _delta(scenario: Scenario, result: AtlasResult, runs: Runs) -> dict[str, Any] | None:
    fr = next((fr for fr in result.factors if fr.factor.name == "delta"), None)
    if fr is None:
        return None
    f = fr.factor
    two_r = 2.0 * scenario.robots.max_radius
    ladder = runs.expand({f.key: list(f.levels)}, f.context)
    by_id = {r.run_id: r.overrides[f.key] for r in ladder}
    levels = []
    for v in f.levels:
        sep = [
            row.get("min_separation")
            for row in runs.rows(ladder)
            if by_id[row["run_id"]] == v and row.get("status") == "completed"
        ]
        sep = [s for s in sep if isinstance(s, int | float) and math.isfinite(s)]
        touched = sum(s < two_r * (1 - 1e-9) for s in sep)
        levels.append([v, float(np.median(sep)) if sep else None, touched, len(sep)])
    return {"check": "delta closest approach", "two_r": two_r, "levels": levels}


def explanation_checks(
    runs: Runs, scenario: Scenario, result: AtlasResult, settings: Settings, cells: Cells
) -> list[dict[str, Any]]:
    """The checks that apply to the factors studied (module docstring), JSON-ready."""
    out = [_friction(runs, scenario, result, settings, cells), _delta(scenario, result, runs)]
    return [c for c in out if c is not None]
