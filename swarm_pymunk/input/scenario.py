"""Load, compose and validate scenario files; errors name the key path, value and line.

    load_scenario("scenarios/paper/fig4e-star-both.yaml", {"robots.mass": 2.0})

Composition: a file may say `base: other.yaml` (relative to itself); its keys are merged
over the base's (mappings merge, everything else replaces), at most MAX_BASE_DEPTH files
deep. Overrides are dotted keys with list indices (`control.interactions.0.range`), applied
last. Files are read by `yamlio` (size, file type, nesting, aliases and duplicate keys
checked before anything is built).
"""

from __future__ import annotations

import copy
import hashlib
import math
import os
import re
import warnings
from pathlib import Path
from typing import Any

import yaml
from pydantic import ValidationError

from swarm_pymunk.errors import ScenarioError, ScenarioWarning, did_you_mean
from swarm_pymunk.input.yamlio import Lines, dotted, line_of, parse_yaml, read_yaml_file
from swarm_pymunk.schema.scenario import (
    ObstacleRepulsion,
    Proximity,
    RemoveRobots,
    Repulsion,
    Scenario,
)
from swarm_pymunk.schema.walk import alternatives, dict_values, list_items, models_in

__all__ = [
    "MAX_BASE_DEPTH",
    "ScenarioError",
    "ScenarioWarning",
    "apply_overrides",
    "default_name",
    "dump_data",
    "dump_scenario",
    "error_key_path",
    "load_scenario",
    "parse_set",
    "resolved_data",
]

MAX_BASE_DEPTH = 16
"""Longest chain of `base:` files (a file, its base, the base's base, ...)."""


# ---------------------------------------------------------------- composition


def _load_raw(path: Path, seen: tuple[Path, ...] = ()) -> tuple[dict[str, Any], Lines]:
    """A file's data with its `base:` chain merged under it, and the file's own line map."""
    source = str(path)
    try:
        here = path.resolve()
    except (OSError, RuntimeError) as exc:  # RuntimeError: a symlink loop (Python 3.11)
        raise ScenarioError("", f"cannot read: {exc}", None, source) from None
    if here in seen:
        raise ScenarioError("base", f"circular base: {path} is its own base", None, source)
    data, lines = read_yaml_file(path)  # refuses devices, FIFOs, symlink loops, huge files
    if not isinstance(data, dict):
        raise ScenarioError(
            "", f"expected a mapping of keys at the top level, got {type(data).__name__}", 1, source
        )
    if "parameters" in data:  # no scenario has this key; every sweep file does
        raise ScenarioError(
            "parameters",
            "a sweep file's key: this is a sweep, run it with 'swarm-pymunk sweep FILE'",
            lines.get(("parameters",)),
            source,
        )
    _absolute_paths(data, here.parent)
    base = data.pop("base", None)
    if base is None:
        return data, lines
    if not isinstance(base, str):
        raise ScenarioError(
            "base", f"expected a file path, got {base!r}", lines.get(("base",)), source
        )
    if len(seen) + 1 >= MAX_BASE_DEPTH:
        raise ScenarioError(
            "base",
            f"more than {MAX_BASE_DEPTH} files chained by base:",
            lines.get(("base",)),
            source,
        )
    base_path = (path.parent / base) if not os.path.isabs(base) else Path(base)
    try:
        base_data, _ = _load_raw(base_path, seen + (here,))
    except ScenarioError as exc:
        if exc.path or exc.line is not None:
            raise
        # the base file as a whole is unusable: say so from the file that names it
        raise ScenarioError("base", str(exc), lines.get(("base",)), source) from None
    base_data.pop("name", None)  # a derived scenario is named after itself
    return _merge(base_data, data), lines


def _merge(base: Any, over: Any) -> Any:
    if isinstance(base, dict) and isinstance(over, dict):
        out = dict(base)
        for k, v in over.items():
            out[k] = _merge(base[k], v) if k in base else v
        return out
    return copy.deepcopy(over)


def parse_set(item: str) -> tuple[str, Any]:
    """Parse a command-line `key=value`; the value is read as YAML (`2`, `true`, `[1, 2]`)."""
    key, sep, raw = item.partition("=")
    key = key.strip()
    if not sep or not key:
        raise ScenarioError("--set", f"expected key=value, got {item!r}")
    if not raw.strip():
        return key, None
    try:
        value, _ = parse_yaml(raw, f"--set {key}")
    except ScenarioError as exc:
        if not exc.message.startswith("YAML syntax error"):
            raise  # an alias bomb or deep nesting in a value is refused like in a file
        value = raw  # not YAML: the text itself
    return key, value


def apply_overrides(data: dict[str, Any], overrides: dict[str, Any]) -> dict[str, Any]:
    """Return a copy of `data` with dotted-key overrides applied (list indices allowed)."""
    out = copy.deepcopy(data)
    for key, value in overrides.items():
        parts = str(key).split(".")
        node: Any = out
        for depth, part in enumerate(parts):
            last = depth == len(parts) - 1
            here = ".".join(parts[: depth + 1])
            if isinstance(node, list):
                if not part.lstrip("-").isdigit():
                    raise ScenarioError(here, f"expected a list index, got {part!r}")
                idx = int(part)
                if not -len(node) <= idx < len(node):
                    raise ScenarioError(
                        here, f"list index out of range (list has {len(node)} items)"
                    )
                if last:
                    node[idx] = copy.deepcopy(value)
                else:
                    node = node[idx]
            elif isinstance(node, dict):
                if last:
                    node[part] = copy.deepcopy(value)
                else:
                    if not isinstance(node.get(part), dict | list):
                        node[part] = {}
                    node = node[part]
            else:
                raise ScenarioError(here, f"cannot set a key inside {type(node).__name__}")
    return out


# ---------------------------------------------------------------- validation


def load_scenario(
    path_or_dict: str | os.PathLike[str] | dict[str, Any] | Scenario,
    overrides: dict[str, object] | None = None,
) -> Scenario:
    """Load and validate a scenario from a YAML file or a dict, with dotted-key overrides.

    Raises:
        ScenarioError (a ValueError): one line naming the key path, the value and what was
            expected, with the file's line where known.
    """
    source, lines = "", {}
    if isinstance(path_or_dict, Scenario):
        data = path_or_dict.model_dump(mode="json")
    elif isinstance(path_or_dict, dict):
        data = copy.deepcopy(path_or_dict)
        data.pop("base", None)
    else:
        p = Path(path_or_dict)
        source = str(p)
        data, lines = _load_raw(p)
        data.setdefault("name", default_name(p))
    if overrides:
        data = apply_overrides(data, overrides)
        lines = {}  # line numbers no longer describe the data
    _check_keys(data, [Scenario], (), lines, source)
    try:
        scenario = Scenario.model_validate(data)
    except ValidationError as exc:
        raise _convert(exc, data, lines, source) from None
    scenario = _resolve_auto(scenario, data, lines, source)
    _check_cross(scenario, lines, source)
    if overrides and "robots.mass" in overrides:
        _warn_if_mass_is_scaled_away(scenario)
    return scenario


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


def _resolve_auto(scenario: Scenario, data: Any, lines: Lines, source: str) -> Scenario:
    """`range: auto` repulsions made numbers (`swarm_pymunk.laws.autorange`)."""
    from swarm_pymunk.laws.autorange import resolve_auto

    raw = (data.get("control") or {}).get("interactions") or []
    given = {i: set(ix) for i, ix in enumerate(raw) if isinstance(ix, dict)}
    try:
        return resolve_auto(scenario, given)
    except ValueError as exc:
        path = ("control", "interactions")
        raise ScenarioError(dotted(path), str(exc), line_of(lines, path), source) from None


def _absolute_paths(data: Any, base: Path) -> None:
    """Make shapes' file paths (image `path`, text `font` files) absolute.

    They are relative to the scenario file; absolute, a resolved scenario runs from anywhere.
    """
    if isinstance(data, dict):
        kind = data.get("kind")
        for key in ("path",) if kind == "image" else ("font",) if kind == "text" else ():
            value = data.get(key)
            is_file = key == "path" or str(value).lower().endswith((".ttf", ".otf", ".ttc"))
            if isinstance(value, str) and is_file and not os.path.isabs(value):
                data[key] = str((base / value).resolve())
        for v in data.values():
            _absolute_paths(v, base)
    elif isinstance(data, list):
        for v in data:
            _absolute_paths(v, base)


def default_name(path: Path) -> str:
    """The name of a scenario file that gives none: its stem made a safe slug.

    A stem the slug changes (spaces, non-ASCII letters) gets the first 8 hex digits of its
    sha256 appended, so two stems never share a default name (nor a default output
    directory): `my run.yaml` -> `my-run-<8 hex>`, `étoile.yaml` -> `toile-<8 hex>`.
    """
    stem = path.stem
    slug = re.sub(r"[^A-Za-z0-9._-]+", "-", stem).lstrip("-.")[:100].rstrip("-")
    if slug == stem:
        return slug
    digest = hashlib.sha256(stem.encode("utf-8", "surrogateescape")).hexdigest()[:8]
    return f"{slug}-{digest}" if slug else f"scenario-{digest}"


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


def _check_keys(
    data: Any, alts: list[Any], path: tuple[Any, ...], lines: Lines, source: str
) -> None:
    """Reject unknown keys at every level, suggesting the nearest valid key."""
    models = models_in(alts, data)
    if isinstance(data, dict) and models:
        fields = models[0].model_fields
        for key, value in data.items():
            here = path + (key,)
            if key not in fields:
                hint = did_you_mean(key, sorted(fields))
                raise ScenarioError(
                    dotted(here), f"unknown key{hint}", line_of(lines, here), source
                )
            _check_keys(value, alternatives(fields[key].annotation), here, lines, source)
    elif isinstance(data, list):
        items = list_items(alts)
        for i, v in enumerate(data):
            _check_keys(v, items, path + (i,), lines, source)
    elif isinstance(data, dict):
        values = dict_values(alts)
        for key, v in data.items():
            _check_keys(v, values, path + (key,), lines, source)


_EXPECTED = {
    "missing": "required key is missing",
    "union_tag_not_found": "missing 'kind'",
}


def error_key_path(err: Any, data: Any) -> list[Any]:
    """The key path in the user's data of one pydantic error (tags of unions left out)."""
    path: list[Any] = []
    node = data
    for part in err["loc"]:
        if isinstance(node, dict) and part in node:
            path.append(part)
            node = node[part]
        elif isinstance(node, list) and isinstance(part, int) and part < len(node):
            path.append(part)
            node = node[part]
        elif err["type"] == "missing" and part == err["loc"][-1]:
            path.append(part)
    return path


def _convert(exc: ValidationError, data: Any, lines: Lines, source: str) -> ScenarioError:
    """The first pydantic error as a one-line ScenarioError with the real key path."""
    err = exc.errors()[0]
    path = error_key_path(err, data)
    kind = err["type"]
    msg = err["msg"]
    from_validator = msg.startswith("Value error, ")
    if from_validator:
        msg = msg[len("Value error, ") :]
        sub, _, rest = msg.partition(": ")
        if rest and " " not in sub:  # "key: message" from a model validator
            path.append(sub)
            msg = rest
    if kind in _EXPECTED:
        message = _EXPECTED[kind]
    elif kind == "union_tag_invalid":
        ctx = err.get("ctx", {})
        tags = ctx.get("expected_tags", "")
        tag = ctx.get("tag", "")
        valid = [t.strip(" '") for t in str(tags).split(",")]
        message = f"unknown kind {tag!r}{did_you_mean(tag, valid, 'kinds')}"
        path.append("kind")
    else:
        message = msg[0].lower() + msg[1:] if msg else kind
        message = message.replace("input should be", "expected")
        if "input" in err and not from_validator:
            message += f", got {_short(err['input'])}"
    return ScenarioError(dotted(tuple(path)), message, line_of(lines, tuple(path)), source)


def _short(value: Any) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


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
