"""Stages 2 and 3 (pairs, grids) judge their runs by metrics.success's modes, as stage 1 does."""

from __future__ import annotations

import itertools
import json
from types import SimpleNamespace
from typing import Any

from swarm_pymunk.atlas.analysis import Level
from swarm_pymunk.atlas.design import Factor
from swarm_pymunk.atlas.modes import Criterion, combined
from swarm_pymunk.atlas.records import AtlasResult, FactorResult
from swarm_pymunk.atlas.study import _stage2, _stage3

NOISE = Factor("actuator_noise", "σ (N/kg)", "control.actuator_noise_std", (0.0, 0.1, 0.3), 0.0)
FLOOR = Factor("ground_friction", "μ", "physics.ground_friction", (0.0, 0.003, 0.01), 0.0)
MASS = Factor("mass", "kg", "robots.mass", (1.0, 2.0, 3.0), 1.0)
REACHED = Criterion("reached", "reached ∂S", "boundary_error_max", high=0.1)
BAND = Criterion("in_band", "in the band", "band_error_max", high=0.1)
REST = Criterion("at_rest", "at rest", "converged_time", low=0.0)


class _Runs:
    """Every run on ∂S and in the band, never at rest (a noisy swarm): the old sweep test
    (converged_time >= 0) stored success False for all of them. ∂S error grows at the edges
    (× 2 each, × 3 more together) so the pair's margin picks it for a grid."""

    def __init__(self) -> None:
        self.plan = SimpleNamespace(grids=1)

    def expand(self, parameters: dict[str, list[Any]], context: dict[str, Any]) -> list[Any]:
        combos = [
            dict(zip(parameters, vs, strict=True)) for vs in itertools.product(*parameters.values())
        ]
        return [SimpleNamespace(run_id=json.dumps(o), overrides=o) for o in combos]

    def run(self, specs: list[Any]) -> None:
        pass

    def rows(self, specs: list[Any]) -> list[dict[str, Any]]:
        out = []
        for s in specs:
            at_edge = [v not in (0.0, 1.0) for v in s.overrides.values()]
            error = 0.004 * 2 ** sum(at_edge) * (3 if all(at_edge) else 1)
            out.append({
                "run_id": s.run_id, "status": "completed", "success": False,
                "boundary_error_max": error, "band_error_max": error, "converged_time": None,
            })  # fmt: skip
        return out


def _result(*factors: Factor) -> AtlasResult:
    result = AtlasResult("stub", None, False, SimpleNamespace(grids=1), tolerance=0.1)  # type: ignore[arg-type]
    for f in factors:
        levels = [
            Level(v, 3, r, 0.0, 0.0, 0.0) for v, r in zip(f.levels, (1.0, 1.0, 0.0), strict=True)
        ]
        result.factors.append(FactorResult(f, levels, [], None))
    band = {NOISE.name}
    result.criteria = {f.name: [REACHED, BAND if f.name in band else REST] for f in factors}
    return result


def test_a_pair_with_a_noise_factor_is_judged_by_the_band_not_by_the_stored_success() -> None:
    result = _result(NOISE, FLOOR)
    _stage2(_Runs(), result)  # type: ignore[arg-type]
    (pair,) = result.pairs
    assert pair.edge_a == 0.1 and pair.edge_b == 0.003
    assert pair.rate_both == 1.0  # on ∂S and in the band: met, though never at rest
    _stage3(_Runs(), result)  # type: ignore[arg-type]
    (grid,) = result.grids
    assert grid.rates == [[1.0] * 3] * 3


def test_a_pair_of_factors_judged_by_rest_fails_runs_that_never_rest() -> None:
    result = _result(MASS, FLOOR)
    _stage2(_Runs(), result)  # type: ignore[arg-type]
    (pair,) = result.pairs
    assert pair.rate_both == 0.0
    assert [c.mode for c in combined([REACHED, REST], [REACHED, BAND])] == ["reached", "in_band"]


def test_a_moving_boundary_or_a_pose_estimate_is_judged_by_the_band_not_by_rest():
    """A swarm that escorts a moving ∂S, or whose robots estimate their pose, is never still:
    auto judges it by the band; a static scenario's own factors keep the at-rest test."""
    from pathlib import Path

    from swarm_pymunk.atlas.modes import steady_mode
    from swarm_pymunk.input.scenario import load_scenario

    files = Path(__file__).resolve().parents[1] / "scenarios"
    moving = load_scenario(files / "moving/circle-translating.yaml")
    escort = load_scenario(files / "moving/escort.yaml")  # its obstacle moves
    believing = load_scenario(files / "localisation/fig4e-beacons.yaml")
    still = load_scenario(files / "paper/fig4c-star-repulsion.yaml")
    assert steady_mode(moving, None) == steady_mode(moving, "shape.motion.speed") == "in_band"
    assert steady_mode(escort, None) == "in_band"
    assert steady_mode(believing, None) == "in_band"
    assert steady_mode(still, "physics.ground_friction") == "at_rest"
    assert steady_mode(still, "shape.motion.speed") == "in_band"
