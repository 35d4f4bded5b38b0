"""The atlas: breaking points by hand, the no-effect test, and the command end to end."""

from __future__ import annotations

import json
import math
import re
import sqlite3
from pathlib import Path

import pytest
from conftest import cli

from swarm_pymunk.atlas.analysis import Level, breaking_points, interaction
from swarm_pymunk.atlas.design import Factor, edge_level
from swarm_pymunk.sweep.effects import describe, factor_effect


def _levels(factor: Factor, rates: list[float]) -> list[Level]:
    return [
        Level(v, 2, r, math.nan, math.nan, math.nan)
        for v, r in zip(factor.levels, rates, strict=True)
    ]


MASS = Factor("mass", "true mass (kg)", "robots.mass", (0.5, 1.0, 2.0, 4.0, 8.0), 1.0, log=True)
NOISE = Factor("noise", "noise (m)", "sensing.noise_std", (0.0, 0.1, 0.3, 1.0), 0.0)


def test_breaking_point_interpolates_at_one_half_in_log_or_linear() -> None:
    # rate 1 at 2 kg, 0.25 at 4 kg: p = 0.5 a third of the way in log2 from 2 to 4
    (above,) = breaking_points(MASS, _levels(MASS, [1, 1, 1, 0.25, 0]))
    assert above.side == "above" and (above.last_ok, above.first_bad) == (2.0, 4.0)
    assert above.value == pytest.approx(2 * 2 ** (2 / 3)) and above.position == pytest.approx(
        2 + 2 / 3
    )
    (lin,) = breaking_points(NOISE, _levels(NOISE, [1, 0.75, 0.0, 0.0]))
    assert lin.value == pytest.approx(0.1 + (0.25 / 0.75) * 0.2)  # linear: 0 is a level
    both = breaking_points(MASS, _levels(MASS, [0.0, 1, 0.5, 0.0, 0.0]))
    # p = 0.5 exactly at 2 kg counts as holding: the crossing is at 2 kg itself
    assert [(b.side, b.value) for b in both] == [("above", 2.0), ("below", pytest.approx(0.5**0.5))]
    assert breaking_points(MASS, _levels(MASS, [1, 0.4, 1, 1, 1])) == []  # nominal fails
    assert breaking_points(MASS, _levels(MASS, [1, 1, 1, 1, 1])) == []  # holds


def test_edges_and_the_interaction_contrast() -> None:
    assert edge_level(MASS, [1, 1, 1, 0, 0]) == 2.0
    assert edge_level(MASS, [0, 1, 1, 1, 1]) is None  # the nominal's neighbour already fails
    assert edge_level(MASS, [1, 1, 1, 1, 1]) is None
    ok = [{"success": True, "boundary_error_max": 0.01, "status": "completed"}] * 2
    bad = [{"success": False, "boundary_error_max": 1.0, "status": "completed"}] * 2
    rate, margin = interaction(ok, ok, ok, bad, tolerance=0.1)
    assert rate == 1.0 and margin == pytest.approx(2.0)  # log10(1/0.1) - log10(0.01/0.1)
    assert interaction(ok, bad, ok, bad, tolerance=0.1)[0] == 0.0  # a's failure explains it


def _row(seed: int, friction: float, mass: float, contacts: int, fp: str) -> dict:
    error = 0.01 if mass < 2 else 0.01 * (1 + friction)  # friction acts only where robots touch
    return {
        "seed": seed, "robots.friction": friction, "robots.mass": mass, "contacts": contacts,
        "fingerprint": fp, "success": True, "status": "completed", "boundary_error_max": error,
    }  # fmt: skip


def test_a_factor_that_changes_nothing_is_said_plainly_with_its_reason() -> None:
    rows = [
        _row(s, mu, m, 0 if m < 2 else 5, f"{s}-{m}" if m < 2 else f"{s}-{m}-{mu}")
        for s in (0, 1)
        for m in (1.0, 4.0)
        for mu in (0.0, 0.5, 1.0)
    ]
    effect = factor_effect(rows, "robots.friction", ["robots.mass"])
    assert (effect.groups, effect.identical) == (4, 2) and effect.partial
    text = describe("robots.friction", effect, ["robots.mass"])
    assert "no effect in 2 of 4" in text and "0 contacts in every run where it did nothing" in text
    assert "it acted only where robots.mass = 4" in text
    light = [r for r in rows if r["robots.mass"] == 1.0]
    text = describe("contact friction", factor_effect(light, "robots.friction"))
    assert text == (
        "contact friction had no effect: identical runs at every value (0 contacts in every run)."
    )
    heavy = [r for r in rows if r["robots.mass"] == 4.0]
    assert describe("contact friction", factor_effect(heavy, "robots.friction")) is None


TINY = """\
name: tiny-atlas
duration: 12.0
physics: {dt: 0.02}
control:
  interactions: [{kind: repulsion, range: 1.5, exponent: 4}]
robots:
  count: 6
  radius: 0.3
  friction: 0.5
  start: {kind: ring, center: [0.0, 0.0], radius: 5.0}
shape: {kind: circle, center: [0.0, 0.0], radius: 3.0}
metrics: {tolerance: 0.1, speed_tolerance: 0.05}
render: {size: [200, 150], fps: 10, speed: 4.0}
"""


QUICK = ("--quick", "--workers", "2", "--budget", "0", "--no-duration-check")
"""The ladders and pairs only: refinement is tested in test_atlas_points."""


@pytest.fixture(scope="module")
def atlas(tmp_path_factory: pytest.TempPathFactory):
    d = tmp_path_factory.mktemp("atlas")
    (d / "tiny.yaml").write_text(TINY)
    r = cli("atlas", str(d / "tiny.yaml"), *QUICK, "--out", str(d / "out"))
    return d, r


def test_the_quick_atlas_writes_its_page_with_breaking_points(atlas) -> None:
    d, r = atlas
    assert r.returncode == 0, r.stderr
    page = (d / "out" / "atlas.html").read_text()
    png = (d / "out" / "atlas.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    findings = re.findall(r"<li>(.*?)</li>", page)
    # floor friction stalls robots short of ∂S; heavy robots (F = 1 kg · u) converge too late
    assert any(f.startswith("floor friction μ_floor: fails when &gt;") for f in findings)
    assert any(f.startswith("true mass: fails when &gt;") for f in findings)
    # the six robots end 3.1 m apart, beyond δ = 1.5 m: no neighbour sensed, noise idle
    assert "sensing noise σ (m) had no effect: identical runs at every value" in page
    assert "<b>Breaking point:</b>" in page and 'src="data:image/png;base64,' in page
    assert re.search(r'<video controls muted loop src="runs/[0-9a-f]{16}/video\.mp4">', page)
    for video in re.findall(r'src="(runs/[^"]+\.mp4)"', page):
        assert (d / "out" / video).stat().st_size > 1000
    con = sqlite3.connect(d / "out" / "results.sqlite")
    stored = con.execute("select count(*) from runs").fetchone()[0]
    assert f"{stored} runs (0 resumed, {stored} run now)" in r.stderr


def test_the_atlas_resumes_every_finished_run(atlas) -> None:
    d, first = atlas
    assert first.returncode == 0, first.stderr
    before = (d / "out" / "atlas.html").read_text()
    r = cli("atlas", str(d / "tiny.yaml"), *QUICK, "--out", str(d / "out"))
    assert r.returncode == 0, r.stderr
    m = re.search(r"(\d+) runs \((\d+) resumed, 0 run now\)", r.stderr)
    assert m and m.group(1) == m.group(2)
    strip = lambda t: re.sub(r"\d+ s\. Every row", "", re.sub(r"\(\d+ run now.*?store\)", "", t))  # noqa: E731
    assert strip((d / "out" / "atlas.html").read_text()) == strip(before)


def test_atlas_bad_input_is_one_line_exit_2(tmp_path: Path) -> None:
    (tmp_path / "bad.yaml").write_text(TINY.replace("count: 6", "count: -1"))
    r = cli("atlas", str(tmp_path / "bad.yaml"), "--quick")
    assert r.returncode == 2 and "robots.count" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
    (tmp_path / "f").write_text("")
    (tmp_path / "ok.yaml").write_text(TINY)
    r = cli("atlas", str(tmp_path / "ok.yaml"), "--quick", "--out", str(tmp_path / "f"))
    assert r.returncode == 2 and "is a file" in r.stderr
    assert json.loads("[]") == []
