"""Guards and exit codes through the command: the TPS fit under the memory limit, user
arguments that cannot be written (exit 2, before the work), YAML 1.1 numbers, schedules,
G_d edges and removals that cannot mean what they say, and the Python API's argument type.
"""

from __future__ import annotations

import subprocess
import sys

import pytest
import yaml
from conftest import cli_batch, one_error_line

SMALL = {
    "name": "small",
    "duration": 0.3,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def scenario(d, text: str | None = None, **changes) -> str:
    (d / "s.yaml").write_text(text if text is not None else yaml.safe_dump({**SMALL, **changes}))
    return str(d / "s.yaml")


def _dump(**changes) -> str:
    return yaml.safe_dump({**SMALL, **changes})


CIRCLE = {"kind": "circle", "radius": 5}
PROX = {"kind": "proximity", "range": 30.0}
CASES = {
    "tps-fit-above-the-limit": (
        lambda d: [
            "check",
            scenario(d, shape={"kind": "text", "text": "WWWW", "height": 8, "spacing": 0.14}),
            "--memory-limit",
            "150M",
        ],
        2,
        "shape fit (5,612 constraints)",
    ),
    "bench-json-directory": (
        lambda d: ((d / "out").mkdir(), ["bench", "--sizes", "100", "--json", str(d / "out")])[1],
        2,
        "--json",
    ),
    "shape-out-dev-null": (lambda d: ["shape", scenario(d), "--out", "/dev/null"], 2, "--out"),
    "yaml11-octal": (
        lambda d: ["check", scenario(d, _dump().replace("count: 6", "count: 010"))],
        2,
        "010 is ambiguous: YAML 1.1 reads it as the octal 8, YAML 1.2 as 10",
    ),
    "yaml11-base60": (
        lambda d: ["check", scenario(d, _dump().replace("duration: 0.3", "duration: 1:30"))],
        2,
        "1:30 is ambiguous",
    ),
    "schedule-out-of-order": (
        lambda d: [
            "check",
            scenario(d, schedule=[{"at": 0.2, "shape": CIRCLE}, {"at": 0.1, "shape": CIRCLE}]),
        ],
        2,
        "schedule.1.at",
    ),
    "duplicate-edge": (
        lambda d: [
            "check",
            scenario(
                d,
                control={"interactions": [{**PROX, "graph": {"edges": [[0, 1], [2, 3], [1, 0]]}}]},
            ),
        ],
        2,
        "[1, 0] repeats edge 0",
    ),
    "removals-beyond-the-robots-left": (
        lambda d: [
            "check",
            scenario(
                d,
                events=[
                    {"kind": "remove_robots", "at": 0.1, "count": 3},
                    {"kind": "remove_robots", "at": 0.2, "robots": [0, 1, 2]},
                ],
            ),
        ],
        2,
        "removes 3 robots at 0.2 s, but 3 are left",
    ),
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return cli_batch(tmp_path_factory, {k: v[0] for k, v in CASES.items()}, workers=3)


@pytest.mark.parametrize("name", sorted(CASES))
def test_one_line_and_exit_2(runs, name):
    r, d = runs[name]
    _, code, fragment = CASES[name]
    assert r.returncode == code, (r.stdout[-1000:], r.stderr[-2000:])
    line = one_error_line(r)
    assert fragment in line, line
    assert "graph.edges.2" in line if "edge" in name else True
    assert "events.1.robots" in line if "removals" in name else True
    assert "bench" not in name or not r.stdout.strip()  # refused before the bench ran


def test_schedule_beyond_the_duration_is_a_warning(tmp_path):
    from conftest import cli

    r = cli("check", scenario(tmp_path, schedule=[{"at": 5, "shape": CIRCLE}]), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "warning: schedule.0.at = 5.0 is after the end of the run (0.3 s)" in r.stderr


def test_simulate_checks_its_argument(tmp_path):
    code = "from swarm_pymunk import simulate\nsimulate('x.yaml')\n"
    r = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=tmp_path, timeout=120
    )
    last = r.stderr.strip().splitlines()[-1]
    assert last.startswith("TypeError: simulate() expects a Scenario, got str 'x.yaml'"), last


def test_had_no_effect_names_contacts_only_for_contact_keys():
    from swarm_pymunk.sweep.effects import describe, factor_effect

    def row(seed, value):
        return {
            "seed": seed, "k": value, "contacts": 0, "fingerprint": f"{seed}",
            "success": True, "status": "completed", "boundary_error_max": 0.1,
        }  # fmt: skip

    rows = [row(s, v) for s in (0, 1) for v in (1.0, 2.0)]
    for key in ("robots.friction", "obstacles.0.elasticity", "physics.collisions"):
        text = describe(key, factor_effect(rows, "k"), key=key)
        assert "0 contacts in every run" in text, text
    for key in ("sensing.noise_std", "physics.floor_friction", "robots.model.wheel_friction"):
        text = describe(key, factor_effect(rows, "k"), key=key)
        assert "had no effect" in text and "contacts" not in text, text


FULL_DISK = """
import errno, sys
import swarm_pymunk.results.resultdir as rd
real = open
class Full:
    def __init__(self, f): self.f = f
    def write(self, b): raise OSError(errno.ENOSPC, "No space left on device")
    def __getattr__(self, k): return getattr(self.f, k)
    def __enter__(self): return self
    def __exit__(self, *a): self.f.close()
def full_open(path, mode="r", *a, **k):
    f = real(path, mode, *a, **k)
    return Full(f) if str(path).endswith(".metrics.json.partial") else f
rd.open = full_open  # the disk fills when the run saves its metrics
from swarm_pymunk.cli import main
raise SystemExit(main(sys.argv[1:]))
"""


def test_a_full_disk_names_the_path_and_the_run_ends_failed(tmp_path):
    import json

    out = tmp_path / "res"
    r = subprocess.run(
        [sys.executable, "-c", FULL_DISK, "run", scenario(tmp_path), "--video", "none",
         "--quiet", "--out", str(out)],
        capture_output=True, text=True, cwd=tmp_path, timeout=300,
    )  # fmt: skip
    assert r.returncode == 1, r.stderr
    line = one_error_line(r)
    assert line == f"error: No space left on device: {out / 'metrics.json'}", line
    assert json.loads((out / "manifest.json").read_text())["status"] == "failed"
    assert not list(out.glob(".*.partial"))


def test_the_disk_guard_counts_the_metadata(tmp_path):
    from swarm_pymunk import load_scenario
    from swarm_pymunk.input import budget

    sc = load_scenario(scenario(tmp_path))
    assert budget.metadata_bytes(sc) >= budget.METADATA_BYTES > 0
