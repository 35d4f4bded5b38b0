"""The README's examples, run as a reader would run them: its code blocks are read from the
README itself (not copied here), so an example that drifts from the package fails."""

from __future__ import annotations

import re
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml
from conftest import ROOT, SCENARIOS, cli

README = (ROOT / "README.md").read_text()


def block(lang: str, starts: str) -> str:
    """The README's one ```lang block whose first line starts with `starts`."""
    found = [
        m.group(1)
        for m in re.finditer(rf"```{lang}\n(.*?)```", README, re.S)
        if m.group(1).startswith(starts)
    ]
    assert len(found) == 1, f"README: {len(found)} {lang} blocks start with {starts!r}"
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


def test_the_scenario_file_example_checks_and_runs(tmp_path):
    text = block("yaml", "name: my-star")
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
    lines = block("yaml", "shape: {kind: text").splitlines()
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
    """The README's sweep file, its duration cut to 0.3 s, through the command."""
    text = block("yaml", "base: ../paper/fig4e-star-both.yaml")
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
    """The README's test module in a user's project with a ring scenario of their own."""
    (tmp_path / "scenarios").mkdir()
    ring = {
        "name": "ring",
        "duration": 20.0,
        "physics": {"collisions": False},
        "control": {"interactions": [{"kind": "repulsion", "range": 1.5}]},
        "robots": {"count": 12, "radius": 0.3, "start": {"kind": "ring", "radius": 8}},
        "shape": {"kind": "circle", "radius": 5},
    }
    (tmp_path / "scenarios" / "ring.yaml").write_text(yaml.safe_dump(ring))
    (tmp_path / "tests").mkdir()
    code = block("python", "# tests/test_my_formations.py")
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
    golden = user_project / "tests" / "test_my_formations" / "test_ring_golden.yml"
    assert golden.is_file()
    second = pytest_("tests/test_my_formations.py")
    assert second.returncode == 0 and "3 passed" in second.stdout, second.stdout
