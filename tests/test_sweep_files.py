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
    assert {"mass-friction", "noise-range", "damping-gain", "dt-period"} <= names


@pytest.mark.parametrize("path", FILES, ids=[p.stem for p in FILES])
def test_sweep_file_expands_and_its_first_run_runs(path: Path) -> None:
    spec = load_sweep(path)
    runs = expand(spec)
    valid = [r for r in runs if not r.invalid]
    assert 4 <= len(valid) <= 40, "keep the shipped sweeps to minutes on 2 cores"
    assert len(spec.swept_keys) == 2
    # The first run, shortened to 0.3 s simulated.
    data = yaml.safe_load(valid[0].scenario_yaml)
    data["duration"] = 0.3
    short = dataclasses.replace(valid[0], scenario_yaml=yaml.safe_dump(data))
    row = run_one(short, RunOptions(success=spec.success))
    assert row["status"] == "completed", row["error"]
    assert row["final_time"] == pytest.approx(0.3) and set(spec.swept_keys) <= set(row)


def test_dt_period_records_the_impossible_cell() -> None:
    runs = expand(SWEEPS / "dt-period.yaml")
    (bad,) = [r for r in runs if r.invalid]
    assert bad.overrides == {"physics.dt": 0.02, "control.period": 0.01}
    row = run_one(bad)
    assert row["status"] == "invalid" and "multiple of physics.dt" in row["error"]
    assert row["success"] is False
