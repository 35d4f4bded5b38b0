"""A scenario written out as the run uses it: every default, derived ones included."""

from __future__ import annotations

from typing import Any

import yaml

from swarm_pymunk.schema.scenario import ObstacleRepulsion, Proximity, Repulsion, Scenario


def resolved_data(scenario: Scenario) -> dict[str, Any]:
    """The scenario as plain data with every default written out, derived ones included.

    Derived defaults (`control.period` = dt, `sensing.range` = the largest interaction range,
    each law's `floor` and proximity's `band`, a point robot's `auto` top speed and traction)
    are written as the numbers (or nulls) the run uses, so the file says what ran and
    reloads to a scenario that runs bit for bit the same;
    `robots.nominal_mass` is written `mean` (the mean of the drawn masses). The Scenario
    object keeps them unset, so overriding dt or a range later still moves what derives from
    it. `sensing.range` stays null without interactions (nothing to sense).
    """
    data = scenario.model_dump(mode="json")
    data["control"]["period"] = scenario.control_period
    if scenario.control.interactions:
        data["sensing"]["range"] = scenario.sensing_range
    for spec, out in zip(
        scenario.control.interactions, data["control"]["interactions"], strict=True
    ):
        if isinstance(spec, Repulsion):
            out["floor"] = spec.r_floor
        elif isinstance(spec, Proximity):
            out["band"], out["floor"] = spec.band_width, spec.gap_floor
        elif isinstance(spec, ObstacleRepulsion):
            out["floor"] = spec.d_floor
    if scenario.robots.model.kind == "point":  # `auto` drive limits, as the run resolved them
        model = data["robots"]["model"]
        model["max_speed"], model["wheel_friction"] = scenario.point_drive
    return data


def dump_scenario(scenario: Scenario) -> str:
    """The fully resolved scenario as YAML (every default written out; `resolved_data`)."""
    return dump_data(resolved_data(scenario))


def dump_data(data: dict[str, Any]) -> str:
    """Resolved scenario data as YAML, as `dump_scenario` writes it."""
    # libyaml's dumper when present: about 10x faster (sweeps dump every run), same text
    dumper = getattr(yaml, "CSafeDumper", yaml.SafeDumper)
    return yaml.dump(data, Dumper=dumper, sort_keys=False, default_flow_style=None, width=100)
