"""Defects the command fuzz (benchmarks/fuzz_commands.py, families motion and localisation)
found, each pinned through the command: what once gave a traceback or an "unexpected" exit."""

from __future__ import annotations

import yaml
from conftest import cli

BASE = {
    "name": "fuzz-found",
    "duration": 1.0,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def scenario(tmp_path, **overrides):
    path = tmp_path / "s.yaml"
    path.write_text(yaml.safe_dump({**BASE, **overrides}))
    return str(path)


def test_a_run_whose_last_target_is_a_static_shape_blended_in_draws_its_pictures(tmp_path):
    """A blend into a target that does not move made final.png read a motion it has not."""
    path = scenario(
        tmp_path,
        schedule=[{"at": 0.3, "blend": 0.4, "shape": {"kind": "star", "radius": 6}}],
    )
    done = cli("run", path, "--video", "none", "--quiet", "--out", "o", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "o" / "final.png").stat().st_size > 0
