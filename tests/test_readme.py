"""The documentation's examples, run as a reader would run them: each code block is read from
the page it is on (the README or a page of docs/), not copied here, so an example that drifts
from the package, or a page that loses it, fails."""

from __future__ import annotations

import re
import shlex
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml
from conftest import ROOT, SCENARIOS, cli


def block(lang: str, starts: str, page: str = "README.md") -> str:
    """The one ```lang block of `page` (relative to the repository) whose first line starts
    with `starts`."""
    text = (ROOT / page).read_text()
    found = [
        m.group(1)
        for m in re.finditer(rf"```{lang}\n(.*?)```", text, re.S)
        if m.group(1).startswith(starts)
    ]
    assert len(found) == 1, f"{page}: {len(found)} {lang} blocks start with {starts!r}"
    return found[0]


def project(tmp: Path) -> Path:
    """A user's directory with the shipped scenarios beside it, as in a clone."""
    (tmp / "scenarios").symlink_to(SCENARIOS)
    return tmp


def test_the_quick_start_python_example_runs_and_saves(tmp_path):
    code = block("python", "from swarm_pymunk import load_scenario, simulate")
    d = project(tmp_path)
    r = subprocess.run(
        [sys.executable, "-c", code], cwd=d, capture_output=True, text=True, timeout=300
    )
    assert r.returncode == 0, r.stderr
    error_max, min_separation = map(float, r.stdout.split())
    assert error_max >= 0 and min_separation > 0
    saved = d / "renders" / "fig4c-heavy"
    assert {"scenario.yaml", "manifest.json", "metrics.json", "trajectory.zarr"} <= {
        p.name for p in saved.iterdir()
    }
    r = cli("render", str(saved), "--fps", "4", "--quiet", cwd=d)
    assert r.returncode == 0, r.stderr
    assert (saved / "final.png").stat().st_size > 0


def test_the_home_pages_python_example_prints_what_its_comments_say(tmp_path):
    code = block(
        "python", "from swarm_pymunk import Result, load_scenario, simulate", "docs/index.md"
    )
    said = [line.split("#", 1)[1].strip() for line in code.splitlines() if "print(" in line]
    assert len(said) == 2
    r = subprocess.run(
        [sys.executable, "-c", code],
        cwd=project(tmp_path),
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.splitlines() == said
    assert (tmp_path / "renders" / "fig4c-10s" / "manifest.json").is_file()


def test_the_readme_command_tour_names_real_commands_options_and_files():
    """Every line of the README's tour: its command exists, each option it uses is in that
    command's --help, each scenario file it names is shipped."""
    lines = block("bash", "swarm-pymunk run scenarios/paper/fig4e-star-both.yaml").splitlines()
    words = [shlex.split(line.split("#", 1)[0]) for line in lines]
    assert {w[1] for w in words} == {
        "run", "check", "render", "shape", "sweep", "atlas", "schema", "bench"
    }  # fmt: skip
    helps = {}
    for w in words:
        assert w[0] == "swarm-pymunk", w
        if w[1] not in helps:
            r = cli(w[1], "--help")
            assert r.returncode == 0, (w, r.stderr)
            helps[w[1]] = r.stdout
        for arg in w[2:]:
            if arg.startswith("--"):
                assert arg.split("=")[0] in helps[w[1]], (w, arg)
            elif arg.startswith("scenarios/"):
                assert (ROOT / arg).is_file(), arg


def test_the_scenario_file_example_checks_and_runs(tmp_path):
    text = block("yaml", "name: my-star", "docs/scenario-files.md")
    (tmp_path / "my-star.yaml").write_text(text)
    r = cli("check", "my-star.yaml", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    r = cli(
        "run", "my-star.yaml", "--set", "duration=2", "--video", "none", "--quiet", cwd=tmp_path
    )
    assert r.returncode == 0, r.stderr
    out = tmp_path / "renders" / "my-star"
    assert yaml.safe_load((out / "scenario.yaml").read_text())["name"] == "my-star"


def test_the_shape_examples_check(tmp_path):
    """Each one-line `shape:` example that needs no file of the reader's own."""
    lines = block("yaml", "shape: {kind: text", "docs/shapes.md").splitlines()
    base = {"name": "shapes", "robots": {"count": 8, "start": {"kind": "ring", "radius": 20}}}
    checked = 0
    for line in lines:
        data = yaml.safe_load(line)
        shape = data.get("shape")
        if not shape or shape["kind"] in ("image", "tps"):  # a mask file; placeholder points
            continue
        (tmp_path / "s.yaml").write_text(yaml.safe_dump({**base, "shape": shape}))
        r = cli("check", "s.yaml", cwd=tmp_path)
        assert r.returncode == 0, (line, r.stderr)
        checked += 1
    assert checked == 3  # text, polygon, union


def test_the_sweep_file_example_runs_shortened(tmp_path):
    """The sweep file of the Sweeps page, its duration cut to 0.3 s, through the command."""
    text = block("yaml", "base: ../paper/fig4e-star-both.yaml", "docs/sweeps.md")
    text = re.sub(r"(?m)^duration: \S+", "duration: 0.3", text)
    project(tmp_path)
    sweeps = tmp_path / "mine"
    sweeps.mkdir()
    (tmp_path / "paper").symlink_to(SCENARIOS / "paper")
    (sweeps / "example.yaml").write_text(text)
    r = cli("sweep", "mine/example.yaml", "--workers", "2", "--quiet", cwd=tmp_path, timeout=600)
    assert r.returncode == 0, r.stderr
    rows = (tmp_path / "renders" / "sweeps" / "example" / "results.csv").read_text().splitlines()
    assert len(rows) == 1 + 5 * 4 * 2  # header, mass × friction × seeds


@pytest.fixture
def user_project(tmp_path: Path) -> Path:
    """The Regression page's test module in a user's project holding the shipped scenario it
    names (`scenarios/paper/fig1-superellipse.yaml`, copied as a user would)."""
    (tmp_path / "scenarios" / "paper").mkdir(parents=True)
    fig1 = "scenarios/paper/fig1-superellipse.yaml"
    shutil.copy(ROOT / fig1, tmp_path / fig1)
    (tmp_path / "tests").mkdir()
    code = block("python", "# tests/test_my_formations.py", "docs/regression.md")
    (tmp_path / "tests" / "test_my_formations.py").write_text(textwrap.dedent(code))
    return tmp_path


def test_the_regression_plugin_example_in_a_users_project(user_project):
    def pytest_(*args: str) -> subprocess.CompletedProcess:
        return subprocess.run(
            [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", *args],
            cwd=user_project,
            capture_output=True,
            text=True,
            timeout=300,
        )

    first = pytest_("tests/test_my_formations.py")  # writes the missing golden, fails once
    assert first.returncode == 1 and "created" in first.stdout, first.stdout
    golden = user_project / "tests" / "test_my_formations" / "test_superellipse_golden.yml"
    assert golden.is_file()
    second = pytest_("tests/test_my_formations.py")
    assert second.returncode == 0 and "3 passed" in second.stdout, second.stdout
