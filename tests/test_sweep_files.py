"""Every sweep file in scenarios/sweeps/ loads, expands and runs briefly."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import pytest
import yaml

from swarm_pymunk.sweep import RunOptions, expand, load_sweep, run_one

SWEEPS = Path(__file__).resolve().parent.parent / "scenarios" / "sweeps"
FILES = sorted(SWEEPS.glob("*.yaml"))


def test_the_sweep_files_are_all_here() -> None:
    names = {p.stem for p in FILES}
    assert {"mass-friction", "noise-range", "damping-gain", "dt-period", "crowd-contact"} <= names


def test_in_the_crowd_friction_and_elasticity_both_act() -> None:
    """Two levels of each, one seed, 30 s: each factor changes the metrics in every group."""
    from swarm_pymunk.sweep.summary import effect_notes

    spec = load_sweep(SWEEPS / "crowd-contact.yaml")
    runs = [
        _shortened(r, 30.0)
        for r in expand(spec)
        if r.seed == 0
        and r.overrides["robots.friction"] in (0.0, 2.0)
        and r.overrides["robots.elasticity"] in (0.0, 0.9)
    ]
    rows = [run_one(r, RunOptions(success=spec.success)) for r in runs]
    assert len(rows) == 4 and all(r["contacts"] > 0 for r in rows)  # every crowd touches
    assert effect_notes(rows, spec.swept_keys) == {}  # both acted in every matched group
    by = {(r["robots.friction"], r["robots.elasticity"]): r for r in rows}
    assert by[0.0, 0.0]["contacts"] > 500  # frictionless robots slide past, touching often
    # grip jams the crowd off ∂S (and its robots stay touching: fewer new contacts)
    assert by[2.0, 0.0]["boundary_error_mean"] > 2 * by[0.0, 0.0]["boundary_error_mean"]
    for mu in (0.0, 2.0):  # bouncy robots touch again and again, with or without grip
        assert by[mu, 0.9]["contacts"] > 2 * by[mu, 0.0]["contacts"]


def _shortened(run, duration: float = 0.3):
    data = yaml.safe_load(run.scenario_yaml)
    data["duration"] = duration
    return dataclasses.replace(run, scenario_yaml=yaml.safe_dump(data))


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_sweep_file_expands_and_its_replicates_are_real(path: Path) -> None:
    """The first cell's two seeds, shortened to 0.3 s, are two different runs: the shipped
    sweeps draw their start from the seed, so their replicates are not copies."""
    spec = load_sweep(path)
    runs = expand(spec)
    valid = [r for r in runs if not r.invalid]
    assert 4 <= len(valid) <= 40, "keep the shipped sweeps to minutes on 2 cores"
    assert len(spec.swept_keys) == 2 and len(spec.seed_list) == 2
    first = [r for r in valid if r.overrides == valid[0].overrides]
    assert [r.seed for r in first] == [0, 1]
    rows = [run_one(_shortened(r), RunOptions(success=spec.success)) for r in first]
    for row in rows:
        assert row["status"] == "completed", row["error"]
        assert row["final_time"] == pytest.approx(0.3) and set(spec.swept_keys) <= set(row)
    assert rows[0]["fingerprint"] != rows[1]["fingerprint"]


def test_dt_period_records_the_impossible_cell() -> None:
    runs = expand(SWEEPS / "dt-period.yaml")
    bad = [r for r in runs if r.invalid]
    assert [r.seed for r in bad] == [0, 1]  # one impossible cell, two seeds
    assert all(r.overrides == {"physics.dt": 0.02, "control.period": 0.01} for r in bad)
    row = run_one(bad[0])
    assert row["status"] == "invalid" and "multiple of physics.dt" in row["error"]
    assert row["success"] is False
