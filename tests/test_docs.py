"""The documentation: the site builds strictly, the generated pages are current, the README's
links and commands are true, and no user page speaks of issues."""

from __future__ import annotations

import importlib
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import ROOT

from swarm_pymunk import load_scenario
from swarm_pymunk.cli import build_parser
from swarm_pymunk.input.docgen import scenario_reference
from swarm_pymunk.results.metrics import FINAL_METRICS, SERIES
from swarm_pymunk.schema.scenario import Scenario

DOCS = ROOT / "docs"
DOC = DOCS / "scenarios.md"
README = ROOT / "README.md"


def user_pages() -> list[Path]:
    """The README and every page of the site (what `docs/_incoming/` holds is not a page)."""
    return [README, *sorted(p for p in DOCS.rglob("*.md") if "_incoming" not in p.parts)]


def test_scenario_reference_is_current():
    assert DOC.read_text() == scenario_reference(), (
        "run: swarm-pymunk schema --markdown > docs/scenarios.md"
    )


def test_reference_lists_every_top_level_and_block_key():
    text = DOC.read_text()
    for name in Scenario.model_fields:
        assert f"| `{name}` |" in text
    for key in (
        "dt",
        "ground_drag",
        "collision_slop",
        "damping",
        "shape_gain",
        "max_force",
        "noise_std",
        "dropout",
        "nominal_mass",
        "exponent",
        "cutoff",
        "band",
        "every",
        "tolerance",
        "fps",
    ):
        assert f"| `{key}` |" in text, key


def test_the_site_builds_strictly_without_the_incoming_folder(tmp_path):
    """`mkdocs build --strict` on a copy of the docs, with a broken page planted where other
    branches leave text for the integrator: a broken link, anchor or API name fails, and the
    planted page must not (it is excluded from the site)."""
    shutil.copy(ROOT / "mkdocs.yml", tmp_path)
    shutil.copytree(DOCS, tmp_path / "docs")  # the showcase link becomes the images it names
    (tmp_path / "swarm_pymunk").symlink_to(ROOT / "swarm_pymunk")
    incoming = tmp_path / "docs" / "_incoming"
    incoming.mkdir(exist_ok=True)
    (incoming / "planted.md").write_text("# planted\n\n[nowhere](nowhere.md#none)\n")
    r = subprocess.run(
        [sys.executable, "-m", "mkdocs", "build", "--strict", "-d", str(tmp_path / "site")],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        timeout=600,
        env={**os.environ, "NO_MKDOCS_2_WARNING": "1"},
    )
    assert r.returncode == 0, r.stderr[-3000:]
    site = tmp_path / "site"
    assert not (site / "_incoming").exists()
    api = (site / "api" / "index.html").read_text()
    for name in ("load_scenario", "simulate", "Result", "Scenario", "ScenarioError"):
        assert f'id="swarm_pymunk.{name}"' in api, name
    testing = (site / "api" / "testing" / "index.html").read_text()
    assert 'id="swarm_pymunk.testing.compare_formations"' in testing
    assert 'id="swarm_pymunk.testing.plugin"' in testing  # submodules shown, not listed by hand
    assert (site / "showcase" / "render-fig4e-frame.png").stat().st_size > 0


ISSUE = re.compile(r"\b[Ii]ssues? \d+|(?<![\w&/])#\d+\b|\bthis (?:session|round)\b")


def test_no_user_page_cites_an_issue_or_a_session():
    found = [
        f"{p.relative_to(ROOT)}:{i}: {m.group(0)}"
        for p in user_pages()
        for i, line in enumerate(p.read_text().splitlines(), 1)
        for m in ISSUE.finditer(line)
    ]
    assert not found, found


def test_the_issue_pattern_finds_what_it_must():
    assert ISSUE.search("as issue 12 asked") and ISSUE.search("see #12.")
    assert ISSUE.search("this session's fix")
    assert not ISSUE.search("colour #1f77b4, Fig. 4(e), [x](a.md#the-model)")


def test_the_readme_links_resolve():
    text = README.read_text()
    targets = re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", text)
    local = [t for t in targets if not re.match(r"[a-z]+:", t)]
    assert len(local) >= 10
    missing = [t for t in local if not (ROOT / t).exists()]
    assert not missing, missing


def test_the_readme_commands_are_what_ci_runs():
    """The fresh-machine block: the first line installs and runs the main job, the second
    installs the test extra and runs the suite, as `.ci/run` does."""
    block = re.search(r"```bash\n(python3 -m venv .*?)```", README.read_text(), re.S).group(1)
    main, tests = block.strip().splitlines()
    assert "pip install . &&" in main
    run = re.search(r"swarm-pymunk run (\S+)\s+# writes (\S+)", main)
    name = load_scenario(ROOT / run.group(1)).name  # the result directory is named after it
    assert run.group(2) == f"renders/{name}/video.mp4"
    assert "pip install '.[test]' && python -m pytest" in tests
    ci = (ROOT / ".ci" / "run").read_text()
    assert "\npip install '.[test]'\n" in ci
    assert re.search(r"(?m)^python -m pytest\b", ci)


def test_the_design_page_names_the_contract():
    """docs/design.md lists the names other parts rely on: a metric, series, command or
    top-level key added without it fails here."""
    text = (DOCS / "design.md").read_text()
    commands = build_parser()._subparsers._group_actions[0].choices
    names = [*FINAL_METRICS, *SERIES, *Scenario.model_fields, *commands]
    missing = [n for n in names if f"`{n}`" not in text]
    assert not missing, missing


DOTTED = re.compile(r"\bswarm_pymunk(?:\.[A-Za-z_]\w*)+")
NOT_CODE = {"swarm_pymunk.series"}  # the store's attribute naming its series columns


def resolves(dotted: str) -> bool:
    """`dotted` is a module of the package, or an attribute (at any depth) of one."""
    parts = dotted.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        try:
            for name in parts[i:]:
                obj = getattr(obj, name)
        except AttributeError:
            return False
        return True
    return False


def test_every_dotted_package_path_in_the_docs_exists():
    """Every `swarm_pymunk.x.y` the README and the pages name imports, or is an attribute of
    a module that does: a module renamed or moved without its pages fails here."""
    named = {
        m.group(0).rstrip(".")
        for p in user_pages()
        if p.name != "changelog.md"  # the changelog names what things were called before
        for m in DOTTED.finditer(p.read_text())
    }
    assert len(named) >= 20, sorted(named)
    missing = sorted(n for n in named - NOT_CODE if not resolves(n))
    assert not missing, missing


def test_the_path_check_finds_what_it_must():
    assert resolves("swarm_pymunk.laws.autorange") and resolves("swarm_pymunk.run.sim.wire")
    assert not resolves("swarm_pymunk.results.penetration")
    assert not resolves("swarm_pymunk.laws.potentials.PairLaw")
