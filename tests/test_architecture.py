"""DESIGN.md's house rules, enforced by reading the package's source (AST), not by running it.

* only `world.py` imports pymunk;
* the math modules (and the pure loop parts) import neither pymunk, imageio nor matplotlib,
  and import no module of the package that is not itself pure;
* only `cli.py` prints;
* no function over 60 lines and no class over 200 without a `# long: why` comment on or
  just above its `def` / `class`.

Files other engineers are still changing are listed in the TEMPORARY_* allowlists below:
each entry must still violate its rule (a stale entry fails, naming itself), so the lists
only shrink. The integrator empties them after merging.
"""

from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "swarm_pymunk"

HEAVY = ("pymunk", "imageio", "matplotlib")
"""Libraries the math modules never import (DESIGN.md §3)."""

PURE = (
    "laws/__init__.py",
    "robots/__init__.py",
    "run/__init__.py",
    "results/__init__.py",
    "engine/__init__.py",
    "robots/actuation.py",
    "atlas/analysis.py",
    "atlas/design.py",
    "laws/autorange.py",
    "sweep/effects.py",
    "run/clock.py",
    "laws/control.py",
    "robots/diffdrive.py",
    "robots/diffdrive_kernels.py",
    "engine/io_kernels.py",
    "laws/graphs.py",
    "laws/pair_kernels.py",
    "robots/limits.py",
    "run/loop.py",
    "results/metrics.py",
    "laws/obstacle_kernels.py",
    "laws/obstacles.py",
    "laws/pairs.py",
    "results/penetration.py",
    "run/recorder.py",
    "laws/sensing.py",
    "laws/steering.py",
    "laws/steering_kernels.py",
    "run/starts.py",
    "run/state.py",
    "run/timeline.py",
    "shapes/__init__.py",
    "shapes/analytic.py",
    "shapes/base.py",
    "shapes/build.py",
    "shapes/capacity.py",
    "shapes/distance.py",
    "shapes/general.py",
    "shapes/outline.py",
    "shapes/tps.py",
)
"""The math modules and the pure parts of the loop (paths relative to the package)."""

PURE_MAY_IMPORT = ("errors.py", "results/result.py", "schema/", "shapes/diskcache.py")
"""What pure modules may import from the package besides each other (no engine, no heavy
I/O library; `diskcache` stores computed numpy arrays, bit for bit, and changes no result)."""

INPUT_READERS = {
    "shapes/text.py": "font outlines come from matplotlib's TextPath (DESIGN.md §1)",
    "shapes/image.py": "the mask image is read with imageio",
}
"""Shape sources that read a file format through a heavy library, lazily, at build time."""

TEMPORARY_PRINTERS: set[str] = set()
"""Library modules that still print (being moved into cli.py by another change)."""

MAX_FUNCTION_LINES = 60
MAX_CLASS_LINES = 200

TEMPORARY_LONG: set[str] = set()
"""Functions and classes over the limits in files owned by other changes (path::qualname)."""


def package_files() -> list[str]:
    """Every module of the package, relative POSIX paths, sorted."""
    return sorted(p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py"))


@cache
def parse(rel: str) -> ast.Module:
    return ast.parse((PACKAGE / rel).read_text(), filename=rel)


def imported_modules(rel: str) -> set[str]:
    """Absolute names of everything `rel` imports, at any depth (lazy imports included)."""
    names = set()
    for node in ast.walk(parse(rel)):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: resolve against the module's package
                base = Path(rel).parent.parts[: len(Path(rel).parent.parts) - node.level + 1]
                module = ".".join(("swarm_pymunk", *base, *([node.module] if node.module else [])))
            else:
                module = node.module or ""
            names.add(module)
            names.update(f"{module}.{alias.name}" for alias in node.names)
    return names


def package_module_file(name: str) -> str | None:
    """`swarm_pymunk.a.b` -> 'a/b.py' or 'a/b/__init__.py' if that file exists, else None."""
    parts = name.split(".")[1:]
    for k in range(len(parts), 0, -1):
        for candidate in ("/".join(parts[:k]) + ".py", "/".join(parts[:k]) + "/__init__.py"):
            if (PACKAGE / candidate).is_file():
                return candidate
    return None


def imports_of(rel: str, library: str) -> bool:
    return any(n == library or n.startswith(library + ".") for n in imported_modules(rel))


def test_the_lists_name_existing_files():
    files = set(package_files())
    for rel in (*PURE, *INPUT_READERS, *TEMPORARY_PRINTERS):
        assert rel in files, f"{rel} is listed in test_architecture.py but does not exist"


def test_only_world_imports_pymunk():
    importers = [f for f in package_files() if imports_of(f, "pymunk")]
    assert importers == ["engine/world.py"], f"only world.py may import pymunk, not {importers}"


@pytest.mark.parametrize("rel", PURE)
def test_pure_modules_import_no_engine_no_io_library(rel):
    for library in HEAVY:
        assert not imports_of(rel, library), f"{rel} imports {library}"
    for name in imported_modules(rel):
        if not name.startswith("swarm_pymunk."):
            continue
        target = package_module_file(name)
        ok = (
            target is None  # a name inside a package's __init__, checked as that file
            or target in PURE
            or target in INPUT_READERS
            or any(target.startswith(p) for p in PURE_MAY_IMPORT)
        )
        assert ok, f"{rel} imports {name} ({target}), which is not a pure module"


def test_input_readers_import_their_library_only_inside_functions():
    for rel, why in INPUT_READERS.items():
        top = [n for n in parse(rel).body if isinstance(n, ast.Import | ast.ImportFrom)]
        names = {a.name for n in top for a in n.names} | {
            n.module for n in top if isinstance(n, ast.ImportFrom) and n.module
        }
        heavy = sorted(x for x in names if x.split(".")[0] in HEAVY)
        assert not heavy, f"{rel} ({why}) imports {heavy} at module level"


def printing_files() -> set[str]:
    out = set()
    for rel in package_files():
        for node in ast.walk(parse(rel)):
            if (
                isinstance(node, ast.Call)
                and isinstance(node.func, ast.Name)
                and node.func.id == "print"
            ):
                out.add(rel)
    return out


def test_only_cli_prints():
    printers = printing_files() - {"cli.py"}
    unexpected = sorted(printers - TEMPORARY_PRINTERS)
    assert not unexpected, f"only cli.py prints; these print too: {unexpected}"
    stale = sorted(TEMPORARY_PRINTERS - printers)
    assert not stale, f"no longer print: remove {stale} from TEMPORARY_PRINTERS"


def long_definitions() -> dict[str, int]:
    """path::qualname -> lines, for functions and classes over the limits with no reason."""
    found = {}
    for rel in package_files():
        lines = (PACKAGE / rel).read_text().splitlines()
        found.update(_long_in(rel, parse(rel), lines, ""))
    return found


def _long_in(rel: str, node: ast.AST, lines: list[str], prefix: str) -> dict[str, int]:
    found = {}
    for child in ast.iter_child_nodes(node):
        if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
            name = f"{prefix}{child.name}"
            size = child.end_lineno - child.lineno + 1
            limit = MAX_CLASS_LINES if isinstance(child, ast.ClassDef) else MAX_FUNCTION_LINES
            if size > limit and not _has_reason(child, lines):
                found[f"{rel}::{name}"] = size
            found.update(_long_in(rel, child, lines, f"{name}."))
    return found


def _has_reason(node: ast.AST, lines: list[str]) -> bool:
    """A `# long:` comment on the def/class line or the line just above it (or its decorators)."""
    first = min([node.lineno, *(d.lineno for d in node.decorator_list)])
    candidates = [lines[node.lineno - 1], lines[first - 2] if first >= 2 else ""]
    return any("# long:" in line for line in candidates)


def test_no_long_function_or_class_without_a_reason():
    found = long_definitions()
    unexpected = {k: v for k, v in found.items() if k not in TEMPORARY_LONG}
    assert not unexpected, (
        f"over {MAX_FUNCTION_LINES} lines (function) or {MAX_CLASS_LINES} (class) without a "
        f"'# long: why' comment: {unexpected}"
    )
    stale = sorted(TEMPORARY_LONG - set(found))
    assert not stale, f"no longer too long: remove {stale} from TEMPORARY_LONG"


def test_the_length_rule_itself_sees_a_long_function_and_its_reason():
    body = "\n".join(f"    x{i} = {i}" for i in range(70))
    bare = f"def f():\n{body}\n"
    reasoned = f"# long: a table of constants\ndef f():\n{body}\n"
    for src, expected in ((bare, {"m.py::f": 71}), (reasoned, {})):
        assert _long_in("m.py", ast.parse(src), src.splitlines(), "") == expected


def test_every_noqa_names_a_rule_the_linter_runs():
    """A noqa comment naming a rule ruff does not select silences nothing and misleads."""
    import re
    import tomllib

    ROOT = PACKAGE.parent
    lint = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["ruff"]["lint"]
    families = tuple(lint["select"])
    stale = []
    globs = ("swarm_pymunk/**/*.py", "tests/**/*.py", "benchmarks/*.py")
    for path in sorted(p for g in globs for p in ROOT.glob(g)):
        for n, line in enumerate(path.read_text().splitlines(), 1):
            for codes in re.findall(r"# noqa: ([A-Z0-9, ]+)", line):
                bad = [c for c in re.split(r"[, ]+", codes.strip()) if not c.startswith(families)]
                if bad:
                    stale.append(f"{path.relative_to(ROOT)}:{n} {bad}")
    assert not stale, stale
