"""Read a sweep file into a SweepSpec (`spec` defines the format), or say why not.

Errors are one-line `SweepError`s naming the key path (a swept scenario key such as
`parameters.robots.mass` included) and the file's line.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from pydantic import ValidationError

from swarm_pymunk.errors import did_you_mean
from swarm_pymunk.input.scenario import ScenarioError, error_key_path
from swarm_pymunk.input.yamlio import line_of, read_yaml_file
from swarm_pymunk.schema.walk import alternatives, dict_values, models_in
from swarm_pymunk.sweep.spec import SweepError, SweepSpec, line_of_dotted

__all__ = ["load_sweep"]


def load_sweep(
    path_or_dict: str | os.PathLike[str] | dict[str, Any] | SweepSpec,
    *,
    base_dir: str | os.PathLike[str] | None = None,
) -> SweepSpec:
    """Read and validate a sweep file; `base` becomes an absolute path.

    Args:
        path_or_dict: a YAML file, or its contents as a dict.
        base_dir: directory a relative `base` resolves against (default: the sweep file's
            directory, or the working directory for a dict).

    Raises:
        SweepError (a ScenarioError): one line naming the key path and the file's line.
    """
    if isinstance(path_or_dict, SweepSpec):
        return path_or_dict
    lines: dict[tuple[Any, ...], int] = {}
    source = ""
    if isinstance(path_or_dict, dict):
        data: Any = dict(path_or_dict)
        root = Path(base_dir) if base_dir is not None else Path.cwd()
    else:
        p = Path(path_or_dict)
        source = str(p)
        try:  # the same reader as scenario files (size, file type, aliases, duplicate keys)
            data, lines = read_yaml_file(p, empty="expected a mapping with 'base'")
        except ScenarioError as exc:  # a sweep's error
            raise SweepError(exc.path, exc.message, exc.line, exc.source) from None
        root = Path(base_dir) if base_dir is not None else p.resolve().parent
    if not isinstance(data, dict):
        raise SweepError(
            "", f"expected a mapping at the top level, got {type(data).__name__}", 1, source
        )
    for key in data:
        if key not in SweepSpec.model_fields:
            hint = did_you_mean(key, SweepSpec.model_fields)
            if key in ("robots", "shape", "control", "physics") and "parameters" not in data:
                hint = (
                    "; this is a scenario file: run it with 'swarm-pymunk run', study its "
                    "robustness with 'swarm-pymunk atlas', or sweep it from a sweep file's base:"
                )
            raise SweepError(str(key), f"unknown key{hint}", lines.get((key,)), source)
    if isinstance(data.get("base"), str) and not os.path.isabs(data["base"]):
        data["base"] = str((root / data["base"]).resolve())
    try:
        spec = SweepSpec.model_validate(data)
    except ValidationError as exc:
        raise _convert(exc, data, lines, source) from None
    spec._lines, spec._source = lines, source
    return spec


def _nested_fields(path: list[Any]) -> list[str]:
    """Valid keys of the block holding the last key of `path` (for did-you-mean hints)."""
    alts: list[Any] = [SweepSpec]
    for part in path[:-1]:
        models = models_in(alts)
        if models and part in models[0].model_fields:
            alts = alternatives(models[0].model_fields[part].annotation)
        else:
            alts = dict_values(alts)
    return sorted({f for m in models_in(alts) for f in m.model_fields})


def _convert(
    exc: ValidationError, data: Any, lines: dict[tuple[Any, ...], int], source: str
) -> SweepError:
    """The first pydantic error as a one-line SweepError with the real key path."""
    err = exc.errors()[0]
    path = error_key_path(err, data)
    ctx = err.get("ctx") or {}
    if err["type"] == "sweep":
        message = str(ctx.get("message", err["msg"]))
        sub = str(ctx.get("path", ""))
        dotted = ".".join([str(p) for p in path] + ([sub] if sub else []))
        return SweepError(dotted, message, line_of_dotted(lines, dotted), source)
    if err["type"] == "missing":
        message = "required key is missing"
    elif err["type"] == "extra_forbidden":
        message = "unknown key" + (did_you_mean(path[-1], _nested_fields(path)) if path else "")
    else:
        msg = err["msg"]
        message = (msg[0].lower() + msg[1:]).replace("input should be", "expected")
        if "input" in err:
            text = repr(err["input"])
            message += f", got {text if len(text) <= 60 else text[:57] + '...'}"
    return SweepError(".".join(map(str, path)), message, line_of(lines, tuple(path)), source)
