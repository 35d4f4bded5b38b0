"""Generate the scenario reference (docs/scenarios.md) from the schema, so it cannot drift.

swarm-pymunk schema --markdown > docs/scenarios.md     # a test checks the file is current
"""

from __future__ import annotations

import types
import typing
from typing import Any

from pydantic import BaseModel
from pydantic_core import PydanticUndefined

from swarm_pymunk.schema import walk
from swarm_pymunk.schema.scenario import Scenario

HEADER = """# Scenario reference

Every key of a scenario file, generated from the schema (`swarm-pymunk schema --markdown`).
Units: metres, seconds, kilograms, newtons, radians. Required keys have no default.
A block that can take several `kind`s is documented once per kind, where it first appears
(`schedule[].shape` and `shape.shapes[]` take the same kinds as `shape`).
Get the JSON Schema with `swarm-pymunk schema`.
"""


def _type_name(annotation: Any) -> str:
    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        return _type_name(typing.get_args(annotation)[0])
    if origin in (typing.Union, types.UnionType):
        return " \\| ".join(_type_name(a) for a in typing.get_args(annotation))
    if origin is typing.Literal:
        return " \\| ".join(f"`{a}`" for a in typing.get_args(annotation))
    if origin is list:
        return f"list of {_type_name(typing.get_args(annotation)[0])}"
    if origin is tuple:
        args = typing.get_args(annotation)
        return f"[{', '.join(_type_name(a) for a in args)}]"
    if annotation is type(None):
        return "null"
    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        kind = annotation.model_fields.get("kind")
        if kind is not None:
            return f"{{kind: {typing.get_args(kind.annotation)[0]}}}"
        return annotation.__name__
    return getattr(annotation, "__name__", str(annotation))


def _default(field: Any) -> str:
    if field.is_required():
        return "**required**"
    if field.default_factory is not None:
        value = field.default_factory()
        return "`[]`" if value == [] else "(block defaults)"
    if field.default is PydanticUndefined:
        return ""
    value = field.default
    if isinstance(value, tuple):
        value = list(value)
    if value is None:
        return "`null`"
    if isinstance(value, bool):
        return f"`{str(value).lower()}`"
    return f"`{value}`"


def _section(
    model: type[BaseModel],
    path: str,
    out: list[str],
    seen: set[tuple[str, str]],
    ancestors: tuple[type[BaseModel], ...] = (),
) -> None:
    key = (model.__module__, model.__qualname__)
    if key in seen or model in ancestors:  # each block once, where it first appears
        return
    seen.add(key)
    title = path or "top level"
    kind = walk.kind_of(model)
    if kind is not None:
        title += f" — kind: {kind}"
    doc = (model.__doc__ or "").strip().splitlines()[0] if model.__doc__ else ""
    out += [f"## `{title}`", "", doc, "", "| key | type | default | meaning |", "|---|---|---|---|"]
    children: list[tuple[str, type[BaseModel]]] = []
    for name, field in model.model_fields.items():
        desc = (field.description or "").replace("|", "\\|").replace("\n", " ")
        out.append(f"| `{name}` | {_type_name(field.annotation)} | {_default(field)} | {desc} |")
        is_list = walk.is_list(field.annotation)
        for sub in walk.sub_models(field.annotation):
            sub_path = f"{path}.{name}" if path else name
            children.append((sub_path + ("[]" if is_list else ""), sub))
    out.append("")
    for sub_path, sub in children:
        _section(sub, sub_path, out, seen, ancestors + (model,))


def scenario_reference() -> str:
    """The whole reference as markdown."""
    out = [HEADER]
    _section(Scenario, "", out, set())
    return "\n".join(out).rstrip() + "\n"
