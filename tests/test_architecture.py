"""The house rules, enforced by reading the package's source (AST), not by running it.

* no import cycle among the package's modules, counting imports inside functions and under
  `TYPE_CHECKING` (a lazy import is for an optional heavy library, never to hide a cycle);
* a pure module (the maths: laws/, robots/, the shapes' maths, results/metrics, the run's
  pure parts) reaches no I/O or engine module (pymunk, imageio, matplotlib, engine/world)
  through any chain of imports, and imports directly only pure modules and a few records;
* a record never imports its presentation: nothing under results/ reaches render/;
* no private name (`_x`, a module or an attribute) is imported or reached across packages
  (each folder is a package: laws/ and robots/ are two);
* only engine/ imports pymunk; only the command (cli/) prints;
* no function over 60 lines, class over 200 or module over 400 without a `# long: why`
  comment (beside the `def` / `class`, or on one of a module's first lines).

The checkers take a mapping {relative path: parsed module}, so the self-tests at the end
run them on small synthetic packages and show each rule failing on a planted violation.

Files other engineers are still changing are listed in the TEMPORARY_* allowlists below:
each entry must still violate its rule (a stale entry fails, naming itself), so the lists
only shrink. The integrator empties them after merging.
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "swarm_pymunk"
ROOT_NAME = "swarm_pymunk"

HEAVY = ("pymunk", "imageio", "matplotlib")
"""Libraries the pure modules never reach."""

ENGINE = ("engine/world.py", "engine/direct.py")
"""The engine adapter and its direct path: pure modules never reach them."""

PURE_PREFIXES = ("laws/", "robots/", "shapes/")
"""Folders whose every module is pure, but for NOT_PURE."""

NOT_PURE = ("shapes/diskcache.py", "shapes/image.py", "shapes/text.py")
"""In a pure folder, not pure: the disk cache of fitted shapes (file I/O) and the two
shape sources that read a file format (INPUT_READERS)."""

PURE = (
    "atlas/analysis.py",
    "atlas/design.py",
    "atlas/fit.py",
    "atlas/localisation.py",
    "atlas/modes.py",
    "atlas/points.py",
    "atlas/records.py",
    "atlas/refine.py",
    "engine/__init__.py",
    "engine/io_kernels.py",
    "engine/direct_kernels.py",
    "engine/bodies.py",
    "engine/protocol.py",
    "results/__init__.py",
    "results/metrics.py",
    "run/__init__.py",
    "run/clock.py",
    "run/loop.py",
    "run/motions.py",
    "run/recorder.py",
    "run/starts.py",
    "run/state.py",
    "run/targets.py",
    "run/timeline.py",
    "sweep/effects.py",
)
"""Pure modules outside PURE_PREFIXES (paths relative to the package)."""

PURE_MAY_IMPORT = ("errors.py", "results/result.py", "schema/", "shapes/diskcache.py")
"""What pure modules may import directly besides each other (records and a cache of
computed numpy arrays, stored bit for bit, that changes no result); what those reach is
checked by the transitive rule like everything else."""

INPUT_READERS = {
    "shapes/text.py": "font outlines come from matplotlib's TextPath",
    "shapes/image.py": "the mask image is read with imageio",
}
"""Shape sources that read a file format through a heavy library, inside the function that
reads it, at build time: a pure module may reach them."""

RECORDS, PRESENTATION = "results/", "render/"
"""A record never reaches its presentation (render reads results, not the reverse)."""

MAX_FUNCTION_LINES = 60
MAX_CLASS_LINES = 200
MAX_MODULE_LINES = 400
MODULE_REASON_LINES = 5
"""A module's `# long:` reason stands on one of its first lines."""

TEMPORARY_CYCLES: set[frozenset[str]] = set()
"""Import cycles (the modules of one strongly connected component) in folders other
changes own."""

TEMPORARY_IMPURE: set[str] = set()
"""'pure module -> forbidden module it reaches', in folders other changes own."""

TEMPORARY_PRIVATE: set[str] = set()
"""'importer: swarm_pymunk.pkg.mod._name', in folders other changes own."""

TEMPORARY_PRINTERS: set[str] = set()
"""Library modules that still print (being moved into cli/ by another change)."""

TEMPORARY_LONG: set[str] = set()
"""Functions and classes (path::qualname) and modules (path) over the limits in files
owned by other changes."""


# ---------------------------------------------------------------------------------------
# Reading a package: {relative path: ast.Module} -> import graph


def package_files() -> list[str]:
    """Every module of the package, relative POSIX paths, sorted."""
    return sorted(p.relative_to(PACKAGE).as_posix() for p in PACKAGE.rglob("*.py"))


@cache
def parse(rel: str) -> ast.Module:
    return ast.parse((PACKAGE / rel).read_text(), filename=rel)


@cache
def _package() -> dict[str, ast.Module]:
    return {rel: parse(rel) for rel in package_files()}


def the_package() -> dict[str, ast.Module]:
    """The real package, parsed once."""
    return dict(_package())


def synthetic(sources: dict[str, str]) -> dict[str, ast.Module]:
    """A planted package for the self-tests: {relative path: source text}."""
    return {rel: ast.parse(src, filename=rel) for rel, src in sources.items()}


def package_of(rel: str) -> str:
    """The folder a module belongs to ('' for the root): 'laws/sensing.py' -> 'laws'."""
    parent = Path(rel).parent.as_posix()
    return "" if parent == "." else parent


def _dotted_of(rel: str) -> str:
    """'laws/sensing.py' -> 'swarm_pymunk.laws.sensing'; 'laws/__init__.py' -> '...laws'."""
    parts = list(Path(rel).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join((ROOT_NAME, *parts))


def module_file(modules: dict[str, ast.Module], dotted: str) -> str | None:
    """'swarm_pymunk.a.b' -> 'a/b.py' or 'a/b/__init__.py' if that module exists."""
    if dotted != ROOT_NAME and not dotted.startswith(ROOT_NAME + "."):
        return None
    parts = dotted.split(".")[1:]
    for candidate in ("/".join(parts) + ".py", "/".join([*parts, "__init__.py"])):
        if candidate in modules:
            return candidate
    return None


@dataclass(frozen=True)
class Import:
    """One imported name: `module` (absolute, dotted), `name` (None for `import m`), line."""

    module: str
    name: str | None
    line: int
    alias: str | None


def imports(modules: dict[str, ast.Module], rel: str) -> list[Import]:
    """Everything `rel` imports, at any depth: top level, in functions, under TYPE_CHECKING."""
    found = []
    for node in ast.walk(modules[rel]):
        if isinstance(node, ast.Import):
            found += [Import(a.name, None, node.lineno, a.asname) for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if node.level:  # relative: resolve against the module's own package
                here = _dotted_of(rel).split(".")
                if not rel.endswith("__init__.py"):
                    here = here[:-1]
                base = here[: len(here) - node.level + 1]
                module = ".".join([*base, *([module] if module else [])])
            found += [Import(module, a.name, node.lineno, a.asname) for a in node.names]
    return found


def targets(modules: dict[str, ast.Module], imp: Import) -> list[str]:
    """The package modules an import makes this module depend on (none for a library).

    `from a.b import c` depends on module a/b/c.py if that exists (a submodule), else on
    a/b (the name is an attribute of it). A package's `__init__` that Python runs on the way
    is not counted: it is the package's own face, not a dependency of the importer.
    """
    if imp.name is not None:
        sub = module_file(modules, f"{imp.module}.{imp.name}")
        if sub is not None:
            return [sub]
    own = module_file(modules, imp.module)
    return [own] if own is not None else []


def graph(modules: dict[str, ast.Module]) -> dict[str, set[str]]:
    """module -> the package modules it imports (any depth), itself excluded."""
    return {
        rel: {t for imp in imports(modules, rel) for t in targets(modules, imp)} - {rel}
        for rel in modules
    }


def imports_library(modules: dict[str, ast.Module], rel: str, library: str) -> bool:
    """True when `rel` itself imports `library` (or a submodule of it), at any depth."""
    return any(
        i.module == library or i.module.startswith(library + ".") for i in imports(modules, rel)
    )


# ---------------------------------------------------------------------------------------
# The checkers: each returns its violations as sorted, readable strings


def cycles(modules: dict[str, ast.Module]) -> dict[frozenset[str], str]:
    """Each import cycle: its modules -> one shortest chain through them, 'a -> b -> a'
    (followed by the others when more modules import each other round about)."""
    edges = graph(modules)
    found = {}
    for component in _strongly_connected(edges):
        if len(component) > 1:
            chain = _shortest_cycle(edges, component)
            text = " -> ".join(chain)
            rest = sorted(component - set(chain))
            if rest:
                text += f" (and {len(rest)} more modules in the same cycle: {', '.join(rest)})"
            found[frozenset(component)] = text
    return found


def _strongly_connected(edges: dict[str, set[str]]) -> list[set[str]]:
    """Tarjan's algorithm, iterative (a package is small, but recursion depth is not ours)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out = []
    for start in sorted(edges):
        if start in index:
            continue
        work = [(start, iter(sorted(edges[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(edges[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = set()
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.add(member)
                    if member == node:
                        break
                out.append(component)
    return out


def _shortest_cycle(edges: dict[str, set[str]], component: set[str]) -> list[str]:
    """The shortest a -> ... -> a inside the component (breadth first from each member)."""
    best: list[str] = []
    for start in sorted(component):
        inside = {m: edges[m] & component for m in component}
        back = chain_to(inside, start, {m for m in component if start in inside[m]})
        chain = [*(back or [start]), start]
        if not best or len(chain) < len(best):
            best = chain
    return best


def is_pure(rel: str) -> bool:
    return (rel.startswith(PURE_PREFIXES) and rel not in NOT_PURE) or rel in PURE


def forbidden(modules: dict[str, ast.Module]) -> dict[str, str]:
    """The modules a pure module never reaches -> why (the engine, a heavy library)."""
    out = {rel: "the engine" for rel in ENGINE if rel in modules}
    for rel in modules:
        if rel in INPUT_READERS:
            continue
        for library in HEAVY:
            if imports_library(modules, rel, library):
                out.setdefault(rel, f"imports {library}")
    return out


def chain_to(edges: dict[str, set[str]], start: str, goal: set[str]) -> list[str] | None:
    """The shortest import chain start -> ... -> a module in goal, or None."""
    parents: dict[str, str | None] = {start: None}
    frontier = [start]
    while frontier:
        nxt = []
        for node in frontier:
            for child in sorted(edges[node]):
                if child in parents:
                    continue
                parents[child] = node
                if child in goal:
                    path = [child]
                    while parents[path[-1]] is not None:
                        path.append(parents[path[-1]])
                    return path[::-1]
                nxt.append(child)
        frontier = nxt
    return None


def impure_reaches(modules: dict[str, ast.Module]) -> dict[str, str]:
    """'pure -> forbidden' -> the chain and why, for each pure module that reaches one."""
    edges, bad = graph(modules), forbidden(modules)
    out = {}
    for rel in sorted(modules):
        if not is_pure(rel):
            continue
        if rel in bad:
            out[f"{rel} -> {rel}"] = f"{rel} {bad[rel]}"
            continue
        for goal in sorted(bad):  # one entry per forbidden module it reaches
            chain = chain_to(edges, rel, {goal})
            if chain:
                out[f"{rel} -> {goal}"] = f"{' -> '.join(chain)} ({goal} {bad[goal]})"
    return out


def impure_direct_imports(modules: dict[str, ast.Module]) -> list[str]:
    """Pure modules importing a package module that is neither pure nor a listed record."""
    out: list[str] = []
    for rel in sorted(modules):
        if not is_pure(rel):
            continue
        for imp in imports(modules, rel):
            for target in targets(modules, imp):
                ok = (
                    is_pure(target) or target in INPUT_READERS or target.startswith(PURE_MAY_IMPORT)
                )
                message = f"{rel}:{imp.line} imports {target}, which is not pure"
                if not ok and message not in out:
                    out.append(message)
    return out


def records_reaching_presentation(modules: dict[str, ast.Module]) -> dict[str, str]:
    """Each module under results/ that reaches render/ -> the chain."""
    edges = graph(modules)
    goal = {rel for rel in modules if rel.startswith(PRESENTATION)}
    out = {}
    for rel in sorted(modules):
        if rel.startswith(RECORDS):
            chain = chain_to(edges, rel, goal)
            if chain:
                out[rel] = " -> ".join(chain)
    return out


def _private(name: str) -> bool:
    return name.startswith("_") and not name.startswith("__")


def private_imports(modules: dict[str, ast.Module]) -> dict[str, str]:
    """'importer: swarm_pymunk.x._y' -> where, for each private name taken across packages.

    A private name is a module or an attribute whose name starts with one underscore. It
    crosses packages when the folder that defines it is not the importer's folder. Both
    `from swarm_pymunk.a.b import _x` and `b._x` after `from swarm_pymunk.a import b` count.
    """
    out = {}
    for rel in sorted(modules):
        here = package_of(rel)
        bound: dict[str, str] = {}  # a local name -> the package module it is
        for imp in imports(modules, rel):
            if not (imp.module == ROOT_NAME or imp.module.startswith(ROOT_NAME + ".")):
                continue
            full = imp.module if imp.name is None else f"{imp.module}.{imp.name}"
            defined_in = _defining_package(modules, full)
            if defined_in is not None and defined_in != here:
                out[f"{rel}: {full}"] = f"{rel}:{imp.line} imports {full} from {defined_in}/"
            for t in targets(modules, imp):
                if imp.name is not None and _dotted_of(t) == full:
                    bound[imp.alias or imp.name] = t
                elif imp.name is None and imp.alias:
                    bound[imp.alias] = t
        for node in ast.walk(modules[rel]):
            if (
                isinstance(node, ast.Attribute)
                and isinstance(node.value, ast.Name)
                and node.value.id in bound
                and _private(node.attr)
            ):
                target = bound[node.value.id]
                defined_in = package_of(target)
                if defined_in != here:
                    full = f"{_dotted_of(target)}.{node.attr}"
                    out[f"{rel}: {full}"] = (
                        f"{rel}:{node.lineno} reaches {full} from {defined_in or 'the root'}/"
                    )
    return out


def _defining_package(modules: dict[str, ast.Module], dotted: str) -> str | None:
    """The folder a private name of `dotted` belongs to, or None when nothing is private.

    The first private part decides: in `a.b._x` (b a module) it is a's; in `a._m.y` it is
    a's too (a private module); in `a.b._x` with b a package (b/__init__.py) it is a/b's.
    """
    parts = dotted.split(".")
    for k in range(1, len(parts)):
        if _private(parts[k]):
            owner = module_file(modules, ".".join(parts[:k]))
            if owner is not None and not owner.endswith("__init__.py"):
                return package_of(owner)
            return "/".join(parts[1:k])
    return None


def printers(modules: dict[str, ast.Module]) -> set[str]:
    return {
        rel
        for rel, tree in modules.items()
        for node in ast.walk(tree)
        if isinstance(node, ast.Call)
        and isinstance(node.func, ast.Name)
        and node.func.id == "print"
    }


def long_definitions(modules: dict[str, ast.Module], texts: dict[str, str]) -> dict[str, int]:
    """path::qualname (or path, for a module) -> lines, over the limits with no reason."""
    found = {}
    for rel, tree in modules.items():
        lines = texts[rel].splitlines()
        found.update(_long_in(rel, tree, lines, ""))
        head = lines[:MODULE_REASON_LINES]
        if len(lines) > MAX_MODULE_LINES and not any(x.startswith("# long:") for x in head):
            found[rel] = len(lines)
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


def _against_allowlist(found, allowed, rule: str, listname: str) -> None:
    """Fail on a violation not in the allowlist, and on an allowlist entry that no longer
    violates (so the list only shrinks)."""
    unexpected = sorted(str(v) for k, v in dict(found).items() if k not in allowed)
    assert not unexpected, f"{rule}:\n  " + "\n  ".join(unexpected)
    stale = sorted(map(str, set(allowed) - set(found)))
    assert not stale, f"no longer violate '{rule}': remove {stale} from {listname}"


# ---------------------------------------------------------------------------------------
# The rules, on the real package


def test_the_lists_name_existing_files():
    files = set(package_files())
    for rel in (*PURE, *NOT_PURE, *ENGINE, *INPUT_READERS, *TEMPORARY_PRINTERS):
        assert rel in files, f"{rel} is listed in test_architecture.py but does not exist"


def test_no_import_cycle():
    found = cycles(the_package())
    _against_allowlist(
        found,
        TEMPORARY_CYCLES,
        "import cycles among the package's modules (imports in functions and under "
        "TYPE_CHECKING count)",
        "TEMPORARY_CYCLES",
    )


def test_pure_modules_reach_no_engine_and_no_io_library():
    _against_allowlist(
        impure_reaches(the_package()),
        TEMPORARY_IMPURE,
        "pure modules reaching the engine or an I/O library through their imports",
        "TEMPORARY_IMPURE",
    )


def test_pure_modules_import_only_pure_modules_and_records():
    assert impure_direct_imports(the_package()) == []


def test_a_record_never_imports_its_presentation():
    found = records_reaching_presentation(the_package())
    assert not found, f"results/ reaches render/: {sorted(found.values())}"


def test_no_private_name_crosses_packages():
    _against_allowlist(
        private_imports(the_package()),
        TEMPORARY_PRIVATE,
        "private names (_x) imported across packages",
        "TEMPORARY_PRIVATE",
    )


def test_only_the_engine_imports_pymunk():
    modules = the_package()
    importers = sorted(f for f in modules if imports_library(modules, f, "pymunk"))
    outside = [f for f in importers if not f.startswith("engine/")]
    assert importers and not outside, f"only engine/ may import pymunk, not {outside}"


def test_input_readers_import_their_library_only_inside_functions():
    for rel, why in INPUT_READERS.items():
        top = [n for n in parse(rel).body if isinstance(n, ast.Import | ast.ImportFrom)]
        names = {a.name for n in top for a in n.names} | {
            n.module for n in top if isinstance(n, ast.ImportFrom) and n.module
        }
        heavy = sorted(x for x in names if x.split(".")[0] in HEAVY)
        assert not heavy, f"{rel} ({why}) imports {heavy} at module level"


def test_only_cli_prints():
    found = {rel for rel in printers(the_package()) if not rel.startswith("cli/")}
    _against_allowlist(
        {rel: rel for rel in found}, TEMPORARY_PRINTERS, "only cli/ prints", "TEMPORARY_PRINTERS"
    )


def test_no_long_function_class_or_module_without_a_reason():
    modules = the_package()
    texts = {rel: (PACKAGE / rel).read_text() for rel in modules}
    found = long_definitions(modules, texts)
    _against_allowlist(
        {k: f"{k}: {v} lines" for k, v in found.items()},
        TEMPORARY_LONG,
        f"over {MAX_FUNCTION_LINES} lines (function), {MAX_CLASS_LINES} (class) or "
        f"{MAX_MODULE_LINES} (module) without a '# long: why' comment",
        "TEMPORARY_LONG",
    )


# ---------------------------------------------------------------------------------------
# The checkers themselves, on planted packages


def test_the_cycle_rule_sees_a_cycle_made_only_of_a_function_level_import():
    planted = synthetic(
        {
            "__init__.py": "",
            "a/__init__.py": "",
            "a/x.py": "from swarm_pymunk.a.y import g\n\ndef f():\n    return g()\n",
            "a/y.py": "def g():\n    from swarm_pymunk.a.x import f\n    return f\n",
        }
    )
    assert cycles(planted) == {frozenset({"a/x.py", "a/y.py"}): "a/x.py -> a/y.py -> a/x.py"}
    with pytest.raises(AssertionError, match=r"a/x\.py -> a/y\.py -> a/x\.py"):
        _against_allowlist(cycles(planted), set(), "import cycles", "TEMPORARY_CYCLES")
    del planted["a/y.py"]  # the same package without the lazy import: no cycle
    planted["a/y.py"] = ast.parse("def g():\n    return 1\n")
    assert cycles(planted) == {}


def test_the_cycle_rule_sees_type_checking_imports_and_longer_chains():
    planted = synthetic(
        {
            "p.py": "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n"
            "    from swarm_pymunk.q import Q\n",
            "q.py": "from swarm_pymunk import r\n",
            "r.py": "from . import p\n",
        }
    )
    assert list(cycles(planted).values()) == ["p.py -> q.py -> r.py -> p.py"]


def test_the_private_rule_sees_a_private_name_taken_across_packages():
    planted = synthetic(
        {
            "a/b.py": "def _x():\n    return 1\n",
            "a/c.py": "from swarm_pymunk.a.b import _x\n",  # same package: allowed
            "c/d.py": "from swarm_pymunk.a.b import _x\n",
            "c/e.py": "from swarm_pymunk.a import b\n\nY = b._x\n",
            "a/sub/m.py": "from swarm_pymunk.a.b import _x\n",  # a subpackage is another
            "c/f.py": "from swarm_pymunk.a._impl import y\n",
            "a/_impl.py": "y = 1\n",
        }
    )
    assert sorted(private_imports(planted)) == [
        "a/sub/m.py: swarm_pymunk.a.b._x",
        "c/d.py: swarm_pymunk.a.b._x",
        "c/e.py: swarm_pymunk.a.b._x",
        "c/f.py: swarm_pymunk.a._impl.y",
    ]
    with pytest.raises(AssertionError, match=r"c/d\.py:1 imports swarm_pymunk\.a\.b\._x from a/"):
        _against_allowlist(private_imports(planted), set(), "private names", "TEMPORARY_PRIVATE")


def test_the_purity_rule_sees_through_other_modules():
    planted = synthetic(
        {
            "laws/f.py": "from swarm_pymunk.util import h\n",  # pure (laws/), two steps away
            "util.py": "def h():\n    from swarm_pymunk.engine.world import W\n",
            "engine/world.py": "import pymunk\n",
            "render/r.py": "import matplotlib\n",
            "results/rec.py": "def show():\n    from swarm_pymunk.render.r import x\n",
        }
    )
    assert impure_reaches(planted) == {
        "laws/f.py -> engine/world.py": "laws/f.py -> util.py -> engine/world.py "
        "(engine/world.py the engine)"
    }
    assert records_reaching_presentation(planted) == {
        "results/rec.py": "results/rec.py -> render/r.py"
    }


def test_an_allowlist_entry_that_no_longer_violates_fails():
    with pytest.raises(AssertionError, match=r"remove \['a/x.py'\] from TEMPORARY_LONG"):
        _against_allowlist({}, {"a/x.py"}, "long modules", "TEMPORARY_LONG")
    _against_allowlist({"a/x.py": "a/x.py: 401 lines"}, {"a/x.py"}, "long", "TEMPORARY_LONG")


def test_the_length_rule_itself_sees_a_long_function_and_its_reason():
    body = "\n".join(f"    x{i} = {i}" for i in range(70))
    bare = f"def f():\n{body}\n"
    reasoned = f"# long: a table of constants\ndef f():\n{body}\n"
    for src, expected in ((bare, {"m.py::f": 71}), (reasoned, {})):
        assert _long_in("m.py", ast.parse(src), src.splitlines(), "") == expected


def test_the_length_rule_itself_sees_a_long_module_and_its_reason():
    body = "\n".join(f"x{i} = {i}" for i in range(410))
    texts = {"m.py": f'"""Doc."""\n{body}\n', "n.py": f'"""Doc."""\n# long: a table\n{body}\n'}
    found = long_definitions({k: ast.parse(v) for k, v in texts.items()}, texts)
    assert found == {"m.py": 411}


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
