"""Checks of a validated scenario that span its blocks.

Timing, graph and event indices, schedules, and the warnings where the run rounds or a value
cannot matter.
"""

from __future__ import annotations

import math
import warnings
from typing import Any

from swarm_pymunk.errors import ScenarioError, ScenarioWarning
from swarm_pymunk.input.yamlio import Lines, dotted, line_of
from swarm_pymunk.schema.scenario import Proximity, RemoveRobots, Repulsion, Scenario


def _warn_if_mass_is_scaled_away(scenario: Scenario) -> None:
    """Say so when an overridden uniform mass cannot change the run.

    With `nominal_mass: mean` the controller commands F = m u for the true m, and every other
    force scales with m as well (traction μ m g, contact impulses between equal masses), so
    a = F/m is the same for every m: the run is the same up to round-off (bit-identical for a
    power of two) unless an absolute force in newtons (max_force, actuator noise, a
    diff-drive motor) breaks the scaling.
    """
    robots, control = scenario.robots, scenario.control
    absolute = (
        control.max_force is not None
        or control.actuator_noise_std > 0
        or robots.model.kind != "point"
    )
    if robots.nominal_mass is None and isinstance(robots.mass, int | float) and not absolute:
        warnings.warn(
            "a uniform robots.mass changes nothing here but round-off: with "
            "robots.nominal_mass: mean "
            "the controller scales its force with the mass (F = m u, a = u); fix the "
            "nominal mass to model a mismatch, e.g. --set robots.nominal_mass=1",
            ScenarioWarning,
            stacklevel=3,
        )


def _check_cross(scenario: Scenario, lines: Lines, source: str) -> None:
    """Checks that span blocks: timing, graph indices, event indices, the paper's assumptions."""

    def fail(path: tuple[Any, ...], message: str) -> None:
        raise ScenarioError(dotted(path), message, line_of(lines, path), source)

    dt = scenario.physics.dt
    if scenario.control.period is not None:
        if scenario.control.period > scenario.duration:
            fail(
                ("control", "period"),
                f"expected at most duration = {scenario.duration} s, got {scenario.control.period}",
            )
        ratio = scenario.control.period / dt
        if abs(ratio - round(ratio)) > 1e-9 * max(1.0, ratio) or round(ratio) < 1:
            fail(
                ("control", "period"),
                f"expected a positive multiple of physics.dt = {dt}, got {scenario.control.period}",
            )
    if scenario.record.every < dt * (1 - 1e-9):
        fail(
            ("record", "every"), f"expected at least physics.dt = {dt}, got {scenario.record.every}"
        )
    n = scenario.robots.count
    for i, ix in enumerate(scenario.control.interactions):
        if isinstance(ix, Proximity) and not isinstance(ix.graph, str):
            for k, (a, b) in enumerate(ix.graph.edges):
                if a >= n or b >= n or a == b:
                    fail(
                        ("control", "interactions", i, "graph", "edges", k),
                        f"expected two different robot indices below robots.count = {n}, "
                        f"got [{a}, {b}]",
                    )
        if isinstance(ix, Repulsion) and scenario.robots.max_radius >= ix.range / 2:
            warnings.warn(
                f"robots.radius = {scenario.robots.max_radius} is not below δ/2 = {ix.range / 2}: "
                "bodies touch before repulsion acts",
                ScenarioWarning,
                stacklevel=3,
            )
    for i, ev in enumerate(scenario.events):
        robots = getattr(ev, "robots", None)
        if isinstance(robots, list):
            bad = [r for r in robots if r >= n]
            if bad:
                fail(("events", i, "robots"), f"expected robot indices below {n}, got {bad}")
        count = getattr(ev, "count", None)
        if count is not None and count >= n:
            fail(("events", i, "count"), f"expected fewer than robots.count = {n}, got {count}")
        if ev.at > scenario.duration:
            warnings.warn(
                f"events.{i}.at = {ev.at} is after the end of the run ({scenario.duration} s)",
                ScenarioWarning,
                stacklevel=3,
            )
    if not math.isfinite(scenario.duration / dt) or scenario.duration / dt > 1e9:
        fail(("duration",), f"expected at most 1e9 physics steps, got {scenario.duration / dt:g}")
    _warn_rounded(scenario)
    _check_sequences(scenario, fail)
    _warn_deprecated(scenario)


def _warn_deprecated(scenario: Scenario) -> None:
    """Say so when a deprecated key is set (it is still read)."""
    if scenario.sensing.self_noise_std > 0:
        warnings.warn(
            "sensing.self_noise_std is deprecated: write robots.localisation: {kind: noisy, "
            f"std: {scenario.sensing.self_noise_std}}} (the same run)",
            ScenarioWarning,
            stacklevel=4,
        )


def _check_sequences(scenario: Scenario, fail: Any) -> None:
    """Duplicate G_d edges, removals beyond the robots left, schedule entries out of order."""
    for i, ix in enumerate(scenario.control.interactions):
        if isinstance(ix, Proximity) and not isinstance(ix.graph, str):
            seen: dict[tuple[int, int], int] = {}
            for k, (a, b) in enumerate(ix.graph.edges):
                first = seen.setdefault((min(a, b), max(a, b)), k)
                if first != k:  # counted twice, the edge's force would double
                    fail(
                        ("control", "interactions", i, "graph", "edges", k),
                        f"[{a}, {b}] repeats edge {first} (G_d is a set of undirected edges)",
                    )
    left = scenario.robots.count
    order = sorted(range(len(scenario.events)), key=lambda k: scenario.events[k].at)
    for k in order:
        ev = scenario.events[k]
        if isinstance(ev, RemoveRobots):
            removed = ev.count if ev.count is not None else len(set(ev.robots or []))
            if removed >= left:
                key = "count" if ev.count is not None else "robots"
                fail(
                    ("events", k, key),
                    f"removes {removed} robots at {ev.at} s, but {left} are left then "
                    "(at least one must remain)",
                )
            left -= removed
    last = 0.0
    for k, entry in enumerate(scenario.schedule):
        if isinstance(entry.at, int | float):
            if entry.at < last:
                fail(
                    ("schedule", k, "at"),
                    f"expected at least {last} s (the previous entry's time), got {entry.at}: "
                    "list the entries in time order",
                )
            if entry.at > scenario.duration:
                warnings.warn(
                    f"schedule.{k}.at = {entry.at} is after the end of the run "
                    f"({scenario.duration} s): that target is never used",
                    ScenarioWarning,
                    stacklevel=4,
                )
            last = float(entry.at)


def _warn_rounded(scenario: Scenario) -> None:
    """Say so where the run rounds a value: a duration between steps, an odd video size."""
    dt, duration = scenario.physics.dt, scenario.duration
    steps = scenario.n_steps
    if abs(steps * dt - duration) > 1e-9 * max(1.0, duration):
        warnings.warn(
            f"duration = {duration} s is not a multiple of physics.dt = {dt} s: the run takes "
            f"{steps:,} steps and ends at {steps * dt:.10g} s",
            ScenarioWarning,
            stacklevel=4,
        )
    size = scenario.render.size
    if size is not None and (size[0] % 2 or size[1] % 2):
        w, h = size
        warnings.warn(
            f"render.size = {w}x{h}: an MP4 video needs even sides and is written "
            f"{max(w - w % 2, 2)}x{max(h - h % 2, 2)} (a GIF keeps {w}x{h})",
            ScenarioWarning,
            stacklevel=4,
        )
