"""The files a run read, kept in its result directory: a result directory is self-contained.

A scenario's mask images (`image` shapes' `path`) and fonts named by file (`text` shapes'
`font` ending .ttf/.otf/.ttc) are copied into the result directory as
`input-<16 hex of their sha256><suffix>`, and the directory's `scenario.yaml` names the
copies (relative: resolved against the directory when it is read). So `render` draws around
the very mask the run used (a later edit of the original changes nothing), and
`swarm-pymunk run DIR/scenario.yaml` reruns it from the directory alone. YAML bases need no
copy: scenario.yaml is the resolved scenario, bases merged. The copies are listed in the
manifest like every other file (checked on load, removed with the run).
"""

from __future__ import annotations

import hashlib
import re
from pathlib import Path
from typing import Any

from swarm_pymunk.results import resultdir
from swarm_pymunk.schema.scenario import Scenario

FONT_SUFFIXES = (".ttf", ".otf", ".ttc")
PREFIX = "input-"


def _refs(data: Any) -> list[tuple[dict[str, Any], str]]:
    """(mapping, key) of every input file named in resolved scenario data."""
    out: list[tuple[dict[str, Any], str]] = []
    if isinstance(data, dict):
        kind = data.get("kind")
        if kind == "image" and isinstance(data.get("path"), str):
            out.append((data, "path"))
        font = data.get("font")
        if kind == "text" and isinstance(font, str) and font.lower().endswith(FONT_SUFFIXES):
            out.append((data, "font"))
        for v in data.values():
            out += _refs(v)
    elif isinstance(data, list):
        for v in data:
            out += _refs(v)
    return out


def _copy_name(path: Path) -> str:
    digest = hashlib.sha256(path.read_bytes()).hexdigest()[:16]
    suffix = path.suffix.lower() if re.fullmatch(r"\.[a-z0-9]{1,8}", path.suffix.lower()) else ""
    return f"{PREFIX}{digest}{suffix}"


def directory_scenario(scenario: Scenario) -> tuple[str, dict[str, Path]]:
    """The text of a result directory's scenario.yaml, and the copies it names.

    Returns:
        (YAML text naming each input file by its copy, copy name -> the original file).
    """
    from swarm_pymunk.input.scenario import dump_data, resolved_data

    data = resolved_data(scenario)
    copies: dict[str, Path] = {}
    for node, key in _refs(data):
        src = Path(node[key])
        if not src.is_file():  # a run cannot have read it: left as it is
            continue
        name = _copy_name(src)
        copies[name] = src
        node[key] = name
    return dump_data(data), copies


def copy_inputs(directory: Path, copies: dict[str, Path]) -> dict[str, Any]:
    """Write the copies into `directory` (atomically); their manifest records by name."""
    records = {}
    for name, src in copies.items():
        target = directory / name
        if target.is_file() and resultdir.file_record(target) == resultdir.file_record(src):
            records[name] = resultdir.file_record(target)
            continue
        records[name] = resultdir.write_atomic(target, src.read_bytes())
    return records


def input_names(files: dict[str, Any]) -> list[str]:
    """The input copies a manifest's `files` lists."""
    return [n for n in files if n.startswith(PREFIX)]
