"""Refined breaking points through the command: --only, breaking_points.json, the page."""

from __future__ import annotations

import csv
import json
import re
from pathlib import Path

import pytest
from conftest import cli

from swarm_pymunk.atlas.cite import cite

TWO = """\
name: two-robots
duration: 20.0
physics: {dt: 0.05}
robots:
  count: 2
  radius: 0.2
  start: {kind: positions, xy: [[3.0, 0.0], [-3.0, 0.0]]}
shape: {kind: circle, center: [0.0, 0.0], radius: 1.5}
metrics: {tolerance: 0.1, speed_tolerance: 0.05}
"""
# floor friction stalls the two robots short of ∂S: their final error grows with μ
# (0.03 m at μ = 0.01, 0.07 m at 0.03, 0.19 m at 0.053), so 'reached' breaks between 0.03
# and 0.053, and the dead band's first-order prediction is 2 k_s m_nom |∇s|² tol / (m g)

RECORD = {
    "factor", "key", "mode", "side", "estimate", "ci_low", "ci_high", "separated", "open",
    "bracket", "seeds", "runs", "refinement_runs", "stop", "levels", "duration_sensitive",
    "duration_estimate", "headline", "duration", "estimation_runs", "estimation_planned",
    "estimation_levels", "duration_interval", "duration_beyond",
}  # fmt: skip


@pytest.fixture(scope="module")
def two(tmp_path_factory: pytest.TempPathFactory):
    d = tmp_path_factory.mktemp("points")
    (d / "two.yaml").write_text(TWO)
    args = ("--quick", "--workers", "1", "--no-videos", "--quiet", "--budget", "4")
    r = cli("atlas", str(d / "two.yaml"), "--only", "ground_friction", *args, "--out", str(d / "o"))
    return d, r


def test_only_studies_the_named_factor_and_writes_breaking_points_json(two) -> None:
    d, r = two
    assert r.returncode == 0, r.stderr
    doc = json.loads((d / "o" / "breaking_points.json").read_text())
    assert doc["scenario"] == "two-robots" and doc["duration_check"] == 50.0
    assert list(doc["criteria"]) == ["ground_friction"]  # --only: no other factor ran
    points = doc["points"]
    assert {p["mode"] for p in points} == {"reached", "at_rest", "all"}
    for p in points:
        assert set(p) == RECORD and p["factor"] == "ground_friction" and p["side"] == "above"
        assert p["ci_low"] <= p["estimate"] <= p["ci_high"]
        lo, hi = p["bracket"]
        assert lo <= p["ci_low"] and p["ci_high"] <= hi and (lo, hi) == (0.03, 0.3)
        assert p["runs"] == sum(n for _, _, n in p["levels"]) and p["refinement_runs"] <= 4
        assert p["seeds"] <= p["runs"] and isinstance(p["duration_sensitive"], bool)
    (reached,) = [p for p in points if p["mode"] == "reached"]
    assert reached["headline"] and 0.03 <= reached["ci_low"] < reached["ci_high"] <= 0.3
    # each level's count of 'reached' is the runs whose recorded final error is within 0.1 m
    with open(d / "o" / "results.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    for x, met, n in reached["levels"]:
        mine = {
            r["seed"]: r
            for r in rows  # the duration check's runs (50 s) are rows too: left out
            if float(r["physics.ground_friction"]) == x and float(r["final_time"]) < 25
        }
        assert len(mine) == n and met == sum(
            float(r["boundary_error_max"]) <= 0.1 for r in mine.values()
        )
    (check,) = doc["checks"]
    assert check["predicted"]["median"] == pytest.approx(2 * 1.0 * 0.1 / 9.81, rel=1e-3)
    assert check["measured"]["estimate"] == reached["estimate"]


def test_the_page_shows_each_point_with_its_interval_and_the_findings_cite_it(two) -> None:
    d, r = two
    page = (d / "o" / "atlas.html").read_text()
    assert "<h2>Breaking points</h2>" in page
    assert "<td>floor friction μ_floor</td><td>reached ∂S (first)</td><td>above</td>" in page
    (finding,) = [
        f for f in re.findall(r"<li>(.*?)</li>", page) if f.startswith("floor friction μ")
    ]
    assert "first on reached ∂S" in finding and "runs of" in finding
    assert "<th>at 2.5× the duration</th>" in page
    assert "the same at 50 s" in finding or "depends on run length" in finding


def test_only_with_an_unknown_factor_is_one_line_exit_2(tmp_path: Path) -> None:
    (tmp_path / "two.yaml").write_text(TWO)
    r = cli("atlas", str(tmp_path / "two.yaml"), "--quick", "--only", "ground_friction,nope")
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1
    assert "--only: no factor 'nope'" in r.stderr and "ground_friction" in r.stderr
    r = cli("atlas", str(tmp_path / "two.yaml"), "--quick", "--precision", "2")
    assert r.returncode == 2 and "--precision" in r.stderr


def test_cite_rounds_to_the_leading_digit_of_the_half_width() -> None:
    assert cite(0.02143, 0.0203, 0.0226) == ("0.021", "0.020", "0.023")
    assert cite(0.2, 0.15, 0.31) == ("0.20", "0.15", "0.31")  # ±0.08: hundredths
    assert cite(123.4, 80.0, 170.0) == ("120", "80", "170")  # ±45: tens
    assert cite(2.45, 2.449, 2.451) == ("2.450", "2.449", "2.451")
    assert cite(0.5, 0.5, 0.5) == ("0.5", "0.5", "0.5")  # no width: three figures at most


def test_a_fit_whose_crossing_lies_outside_the_bracket_is_reported_as_the_bracket():
    """A 50 % point extrapolated beyond the runs (a real atlas fitted −2.27 m/s to runs in
    [0.4, 0.8]) is no measurement: the point falls back to its bracket; one inside is kept."""
    from swarm_pymunk.atlas.fit import Fit
    from swarm_pymunk.atlas.points import within_bracket

    def fit(x50):
        return Fit(x50, x50 - 0.1, x50 + 0.1, -3.0, False, (False, False), 40, False)

    assert within_bracket(fit(-2.27), (0.4, 0.8)) is None
    assert within_bracket(fit(0.95), (0.4, 0.8)) is None
    assert within_bracket(fit(float("nan")), (0.4, 0.8)) is None
    assert within_bracket(None, (0.4, 0.8)) is None
    kept = fit(0.55)
    assert within_bracket(kept, (0.4, 0.8)) is kept
    assert within_bracket(kept, (0.8, 0.4)) is kept  # a falling ladder's bracket
