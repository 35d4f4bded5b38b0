"""Before the first step: draw the per-robot values and the start, build targets and G_d.

    prepare(scenario, rng) -> Setup      everything random, drawn in a fixed order, checked

`Setup` is pure of pymunk (the start's overlap with obstacles and walls is asked of the
engine through `physical.start_overlaps`); `Run` is a prepared run with its wired loop.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from swarm_pymunk.errors import ScenarioError
from swarm_pymunk.laws.graphs import build_graph, infeasible_edges
from swarm_pymunk.run.localisation_checks import check_localisation
from swarm_pymunk.run.loop import Loop
from swarm_pymunk.run.motions import check_motions, posed_obstacles
from swarm_pymunk.run.physical import start_overlaps
from swarm_pymunk.run.starts import draw_per_robot, overlapping_pairs, start_positions
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import Shape
from swarm_pymunk.shapes.build import ShapeCache, scenario_shapes


@dataclass(frozen=True, slots=True)
class Setup:
    """Everything drawn or derived before the first step (pure of pymunk).

    Attributes:
        radii, masses, frictions, elasticities: (N,) per-robot values (m, kg, -, -).
        nominal_mass: what the controller assumes, kg.
        start: (N, 2) start positions, m.
        edges: (E, 2) int64 G_d.
        shapes: the targets, `scenario_shapes` order.
        sensing_seed: seed of the sensing noise and dropout hash.
    """

    radii: np.ndarray
    masses: np.ndarray
    frictions: np.ndarray
    elasticities: np.ndarray
    nominal_mass: float
    start: np.ndarray
    edges: np.ndarray
    shapes: list[Shape]
    sensing_seed: int


def prepare(
    scenario: Scenario, rng: np.random.Generator, shape_cache: ShapeCache | None = None
) -> Setup:
    """Draw per-robot parameters and start positions; build targets and G_d; check feasibility.

    Raises:
        ScenarioError: for an infeasible start (overlaps, obstacles, G_d edges not below ε).
    """
    rb = scenario.robots
    n = rb.count
    radii = draw_per_robot(rb.radius, n, rng)
    masses = draw_per_robot(rb.mass, n, rng)
    frictions = draw_per_robot(rb.friction, n, rng)
    elasticities = draw_per_robot(rb.elasticity, n, rng)
    nominal = float(rb.nominal_mass) if rb.nominal_mass is not None else float(masses.mean())
    try:
        start = start_positions(rb, radii, rng)
    except ValueError as exc:
        raise ScenarioError("robots.start", str(exc)) from None
    _check_start(scenario, start, radii)
    check_localisation(scenario)
    edges = _proximity_graph(scenario, start)
    shapes = scenario_shapes(scenario, shape_cache)
    check_motions(scenario, shapes)
    sensing_seed = int(rng.integers(0, 2**63 - 1))
    return Setup(
        radii, masses, frictions, elasticities, nominal, start, edges, shapes, sensing_seed
    )


def preflight(scenario: Scenario, shape_cache: ShapeCache | None = None) -> Setup:
    """Every check a run makes before its first step, without running: the one place.

    `run` and `check`, each run of a sweep's expansion and of an atlas call it, so that what
    `check` calls valid, `run` runs: start positions drawn from the scenario's seed (not
    overlapping each other, an obstacle or outside the walls), G_d feasible at the start
    (every edge below ε), the targets built.

    Raises:
        ScenarioError: the first problem found, as `run` reports it.
        InputError: `SWARM_PYMUNK_ENGINE` names no engine path.
    """
    from swarm_pymunk.engine.direct import forced_path  # pymunk: only when a run is near

    forced_path()
    return prepare(scenario, np.random.default_rng(scenario.seed), shape_cache)


def _check_start(scenario: Scenario, start: np.ndarray, radii: np.ndarray) -> None:
    """Raise ScenarioError when robots overlap each other, an obstacle or the walls."""
    bad = overlapping_pairs(start, radii)
    if len(bad):
        i, j = (int(x) for x in bad[0])
        d = float(np.hypot(*(start[i] - start[j])))
        more = f" (and {len(bad) - 1} more pairs)" if len(bad) > 1 else ""
        raise ScenarioError(
            "robots.start",
            f"robots {i} and {j} overlap: centres {d:.4g} m apart, radii sum "
            f"{radii[i] + radii[j]:.4g} m{more}",
        )
    at_start = scenario.model_copy(update={"obstacles": posed_obstacles(scenario)})
    hit = start_overlaps(at_start, start, radii)
    if hit:
        raise ScenarioError(
            "robots.start", f"robots {hit[:10]} overlap an obstacle or lie outside the arena walls"
        )


def _proximity_graph(scenario: Scenario, start: np.ndarray) -> np.ndarray:
    """G_d (E, 2) of the proximity interaction (empty without one), checked against ε."""
    prox = scenario.control.proximity
    if prox is None:
        return np.zeros((0, 2), dtype=np.int64)
    k = scenario.control.interactions.index(prox)
    path = f"control.interactions.{k}.graph"
    try:
        edges = build_graph(prox.graph, start, prox.range)
    except ValueError as exc:
        raise ScenarioError(path, str(exc)) from None
    long = infeasible_edges(edges, start, prox.range)
    if len(long):
        lengths = np.hypot(*(start[long[:, 0]] - start[long[:, 1]]).T)
        pairs = zip(long[:5].tolist(), lengths[:5].tolist(), strict=True)
        shown = ", ".join(f"[{a}, {b}] ({r:.3g} m)" for (a, b), r in pairs)
        raise ScenarioError(
            path,
            f"G_d must be a subgraph of the initial proximity graph: {len(long)} edge(s) "
            f"start at or beyond ε = {prox.range}: {shown}",
        )
    return edges


@dataclass(slots=True)
class Run:
    """A built run: its setup and its wired loop, not yet stepped."""

    scenario: Scenario
    setup: Setup
    loop: Loop
    setup_time: float | None = None  # s from the start of `simulate` to the first step
