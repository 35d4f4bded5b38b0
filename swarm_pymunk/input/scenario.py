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
import os
import re
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from swarm_pymunk.errors import ScenarioError, ScenarioWarning, did_you_mean
from swarm_pymunk.input.crosschecks import _check_cross, _warn_if_mass_is_scaled_away
from swarm_pymunk.input.dump import dump_data, dump_scenario, resolved_data
from swarm_pymunk.input.yamlio import Lines, dotted, line_of, parse_yaml, read_yaml_file
from swarm_pymunk.schema.scenario import Scenario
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


def _resolve_auto(scenario: Scenario, data: Any, lines: Lines, source: str) -> Scenario:
    """`range: auto` repulsions made numbers (`swarm_pymunk.laws.autorange`)."""
    from swarm_pymunk.laws.autorange import resolve_auto

    raw = (data.get("control") or {}).get("interactions") or []
    given = {i: set(ix) for i, ix in enumerate(raw) if isinstance(ix, dict)}
    try:
        return resolve_auto(scenario, given)
    except ScenarioError as exc:  # a target that cannot be built: under its own key
        at = line_of(lines, tuple(int(k) if k.isdigit() else k for k in exc.path.split(".")))
        raise ScenarioError(exc.path, exc.message, at, source) from None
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
