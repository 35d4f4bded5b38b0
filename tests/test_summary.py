"""The run command's summary: units, a sensible precision, both wall times; and the atlas
page's note on the drive a collisions-on ladder uses."""

from __future__ import annotations

import re
from pathlib import Path

import yaml
from conftest import cli

from swarm_pymunk.results.summary import format_value, summary_lines


def test_summary_lines_carry_units_and_four_digits() -> None:
    metrics = {
        "boundary_error_max": 0.12345678901234567,
        "on_boundary_fraction": 0.8666666666666667,
        "coverage": 0.6953125,
        "min_separation": 1.6541234567,
        "converged_time": None,
        "contacts": 3,
        "energy_final": 0.000123456789,
        "wall_time": 13.2456789,
    }
    lines = summary_lines("completed", "x", metrics, Path("out"), now=None)
    text = "\n".join(lines)
    assert "boundary_error_max" in text and "0.1235 m" in text
    assert "0.867 (86.7 %)" in text and "1.654 m" in text and "never" in text
    assert "0.000123 J/kg" in text
    assert re.search(r"wall_time \(simulation\)\s+13\.25 s", text)
    assert re.search(r"wall_time \(whole command\)\s+\d", text)
    assert not re.search(r"\d{7,}", text)  # no 16-digit floats
    assert format_value("contacts", 3) == "3"


def test_the_command_prints_both_wall_times(tmp_path: Path) -> None:
    sc = {
        "name": "tiny", "duration": 0.5,
        "robots": {"count": 4, "start": {"kind": "ring", "center": [0, 0], "radius": 5.0}},
        "shape": {"kind": "circle", "center": [0, 0], "radius": 5.0},
    }  # fmt: skip
    (tmp_path / "s.yaml").write_text(yaml.safe_dump(sc))
    r = cli("run", "s.yaml", "--out", "o", "--video", "none", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    sim = float(re.search(r"wall_time \(simulation\)\s+([\d.]+) s", r.stdout).group(1))
    whole = float(re.search(r"wall_time \(whole command\)\s+([\d.]+) s", r.stdout).group(1))
    assert 0 < sim < whole  # the command also loads, saves and draws


def test_the_atlas_names_the_drive_of_a_collisions_on_ladder() -> None:
    from swarm_pymunk.atlas.page import _drive_note
    from swarm_pymunk.schema.scenario import PHYSICAL_MAX_SPEED

    note = _drive_note({"physics.collisions": True})
    assert "physical drive" in note and f"{PHYSICAL_MAX_SPEED:g} m/s" in note
    assert _drive_note({}) == "" and _drive_note({"robots.nominal_mass": 1.0}) == ""
