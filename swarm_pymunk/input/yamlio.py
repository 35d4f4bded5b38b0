"""Reading YAML input safely, with the line of every key: scenario files, sweep files, --set.

Input is refused, with a one-line `ScenarioError` naming the file and the line, when it
could hang or exhaust memory, or when YAML would silently pick one of two meanings:

* not a regular file (a directory, a device, a FIFO: reading those can block forever), a
  symlink loop, or larger than MAX_FILE_BYTES;
* nesting deeper than MAX_DEPTH, more than MAX_NODES nodes once aliases are expanded (an
  "alias bomb": nine levels of ten aliases are a billion nodes), or an alias inside its own
  anchor (a recursive structure);
* a key given twice in one mapping (YAML would keep the last silently);
* tabs used for indentation.

The limits are checked on the event stream before anything is built, so refusing costs
time proportional to the file, never to what it would expand to. The line map is built
from the composed node graph visiting every node once (an alias is not walked again).
"""

from __future__ import annotations

import os
import re
from pathlib import Path
from typing import Any

import yaml

from swarm_pymunk.errors import ScenarioError
from swarm_pymunk.input.files import InputFileError, read_regular

__all__ = [
    "MAX_DEPTH",
    "MAX_FILE_BYTES",
    "MAX_NODES",
    "Lines",
    "dotted",
    "line_of",
    "parse_yaml",
    "read_text_file",
    "read_yaml_file",
]

MAX_FILE_BYTES = 8 * 2**20
"""Largest input file, bytes (8 MiB: a scenario with 100,000 explicit positions is ~3 MiB)."""

MAX_DEPTH = 64
"""Deepest nesting of mappings and sequences."""

MAX_NODES = 1_000_000
"""Most YAML nodes (scalars, mappings, sequences) once every alias is expanded."""

Lines = dict[tuple[Any, ...], int]
"""Key path (keys and list indices) -> 1-based line in the file."""

_Base: Any = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml when present: faster


class _Loader(_Base):  # type: ignore[misc, valid-type]
    """SafeLoader that also reads `1e-3` and `1.0e6` as floats (YAML 1.2; PyYAML gives str)."""


_Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^[-+]?(?:[0-9][0-9_]*(?:\.[0-9_]*)?|\.[0-9_]+)[eE][-+]?[0-9]+$"),
    list("-+0123456789."),
)

_MERGE = "tag:yaml.org,2002:merge"


def read_text_file(path: str | os.PathLike[str], source: str = "") -> str:
    """The text of a regular file of at most MAX_FILE_BYTES, UTF-8.

    Raises:
        ScenarioError: missing, unreadable, not a regular file, too large, or not UTF-8;
            `source` (default: the path) names the file.
    """
    p = Path(path)
    source = source or str(p)

    def fail(message: str) -> ScenarioError:
        return ScenarioError("", message, None, source)

    try:
        raw = read_regular(p, MAX_FILE_BYTES)
    except InputFileError as exc:
        reason = str(exc)
        if reason.startswith("not a regular file"):
            reason += ": expected a YAML file"
        elif "MiB" in reason:
            reason += f" (input files are at most {MAX_FILE_BYTES // 2**20} MiB)"
        raise fail(reason) from None
    try:
        return raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise fail(f"not UTF-8 text (byte {exc.start})") from None


def read_yaml_file(
    path: str | os.PathLike[str], empty: str = "expected a mapping with robots and shape"
) -> tuple[Any, Lines]:
    """Read and parse one YAML file; see `parse_yaml`. Errors name the file."""
    source = str(path)
    return parse_yaml(read_text_file(path, source), source, empty)


def parse_yaml(
    text: str, source: str, empty: str = "expected a mapping with robots and shape"
) -> tuple[Any, Lines]:
    """Parse YAML text; return the data and a map key-path -> 1-based line.

    Raises:
        ScenarioError: tabs used for indentation, a syntax error (with its line), an empty
            file (`empty` says what was expected instead), or one of the module's limits.
    """
    if "\t" in text:
        for n, line in enumerate(text.splitlines(), 1):
            if "\t" in line[: len(line) - len(line.lstrip())]:
                raise ScenarioError("", "tab used for indentation (use spaces)", n, source)
    try:
        _check_events(text, source)
        loader = _Loader(text)
        try:
            node = loader.get_single_node()
            if node is None:
                raise ScenarioError("", f"the file is empty: {empty}", None, source)
            lines = _collect_lines(node, source)
            data = loader.construct_document(node)
        finally:
            loader.dispose()
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        raise ScenarioError(
            "", f"YAML syntax error: {problem}", mark.line + 1 if mark else None, source
        ) from None
    return data, lines


def _check_events(text: str, source: str) -> None:
    """Depth, expanded size and recursive aliases, from the event stream (nothing built)."""
    count = 0
    sizes: dict[str, int] = {}  # anchor -> expanded nodes
    stack: list[tuple[str | None, int]] = []  # open collections: (anchor, count at start)
    for ev in yaml.parse(text, Loader=_Loader):
        line = ev.start_mark.line + 1 if ev.start_mark is not None else None
        if isinstance(ev, yaml.CollectionStartEvent):
            count += 1
            stack.append((ev.anchor, count - 1))
            if len(stack) > MAX_DEPTH:
                raise ScenarioError("", f"nesting deeper than {MAX_DEPTH} levels", line, source)
        elif isinstance(ev, yaml.CollectionEndEvent):
            anchor, start = stack.pop()
            if anchor is not None:
                sizes[anchor] = count - start
        elif isinstance(ev, yaml.ScalarEvent):
            count += 1
            if ev.anchor is not None:
                sizes[ev.anchor] = 1
            if not ev.style and ev.tag is None:  # plain (libyaml: "", PyYAML: None)
                _check_yaml12(ev.value, line, source)
        elif isinstance(ev, yaml.AliasEvent):
            if any(anchor == ev.anchor for anchor, _ in stack):
                raise ScenarioError(
                    "", f"alias *{ev.anchor} is inside its own anchor (recursive)", line, source
                )
            count += sizes.get(ev.anchor, 1)
        if count > MAX_NODES:
            raise ScenarioError(
                "",
                f"more than {MAX_NODES:,} YAML nodes once aliases are expanded (an alias bomb?)",
                line,
                source,
            )


_OCTAL_11 = re.compile(r"[-+]?0[0-9_]+")
_BASE60_11 = re.compile(r"[-+]?[1-9][0-9_]*(?::[0-5]?[0-9])+(?:\.[0-9_]*)?")


def _check_yaml12(value: str, line: int | None, source: str) -> None:
    """Refuse a plain number that YAML 1.1 (PyYAML) and YAML 1.2 read differently.

    `010` is 8 in YAML 1.1 (octal) and 10 in YAML 1.2; `1:30` is 90 in YAML 1.1 (base 60)
    and the text "1:30" in YAML 1.2. Either is refused with both readings, never guessed.
    """
    if _OCTAL_11.fullmatch(value):
        digits = value.replace("_", "").lstrip("+-")
        sign = "-" if value.startswith("-") else ""
        octal = f"{sign}{int(digits, 8)}" if set(digits) <= set("01234567") else "an error"
        raise ScenarioError(
            "",
            f"{value} is ambiguous: YAML 1.1 reads it as the octal {octal}, YAML 1.2 as "
            f"{sign}{int(digits)}: write it without the leading zero (or 0o{digits.lstrip('0')} "
            "for octal)",
            line,
            source,
        )
    if _BASE60_11.fullmatch(value):
        raise ScenarioError(
            "",
            f"{value} is ambiguous: YAML 1.1 reads it as a base-60 number "
            f"({yaml.safe_load(value)}), YAML 1.2 as text: write the number (seconds), or "
            "quote it",
            line,
            source,
        )


def _collect_lines(root: yaml.Node, source: str) -> Lines:
    """Key path -> line, visiting each node once; duplicate keys are errors.

    Depth first, in document order (children pushed in reverse), so that an anchor is
    walked under its own path before any alias to it is met.
    """
    lines: Lines = {}
    seen: set[int] = set()
    stack: list[tuple[yaml.Node, tuple[Any, ...]]] = [(root, ())]
    while stack:
        node, path = stack.pop()
        lines.setdefault(path, node.start_mark.line + 1)
        if id(node) in seen:  # an alias: its subtree was walked at its anchor
            continue
        seen.add(id(node))
        children: list[tuple[yaml.Node, tuple[Any, ...]]] = []
        if isinstance(node, yaml.MappingNode):
            first: dict[tuple[str, str], int] = {}
            for k, v in node.value:
                line = k.start_mark.line + 1
                key = k.value if isinstance(k, yaml.ScalarNode) else str(k.start_mark)
                if isinstance(k, yaml.ScalarNode) and k.tag != _MERGE:
                    if (k.tag, k.value) in first:
                        raise ScenarioError(
                            dotted(path + (key,)),
                            f"duplicate key {key!r} (lines {first[(k.tag, k.value)]} and "
                            f"{line}): give it once",
                            line,
                            source,
                        )
                    first[(k.tag, k.value)] = line
                lines[path + (key,)] = line
                children.append((v, path + (key,)))
        elif isinstance(node, yaml.SequenceNode):
            children = [(v, path + (i,)) for i, v in enumerate(node.value)]
        stack.extend(reversed(children))
    return lines


def dotted(path: tuple[Any, ...]) -> str:
    """('robots', 'start', 'xy', 3) -> 'robots.start.xy.3'."""
    return ".".join(str(p) for p in path)


def line_of(lines: Lines, path: tuple[Any, ...]) -> int | None:
    """The file line of the deepest known prefix of `path`."""
    while path:
        if path in lines:
            return lines[path]
        path = path[:-1]
    return None
