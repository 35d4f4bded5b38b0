"""Every shipped scenario validates, passes `check` and a short `run` through the real
command, and is listed in conftest.SCENARIO_FILES (none left out, none stale)."""

import json
import warnings

import numpy as np
import pytest
import yaml
from conftest import SCENARIO_FILES, SCENARIOS, cli_batch, scenario_files_on_disk

from swarm_pymunk import Result, ScenarioWarning, load_scenario, simulate
from swarm_pymunk.input.scenario import dump_scenario

FILES = sorted(SCENARIO_FILES)
SHORT = 0.5
"""Simulated seconds of the short run of every scenario through the command."""


def test_every_scenario_file_is_listed():
    on_disk = scenario_files_on_disk()
    assert on_disk, f"no scenario files under {SCENARIOS}"
    missing = sorted(set(on_disk) - set(SCENARIO_FILES))
    stale = sorted(set(SCENARIO_FILES) - set(on_disk))
    assert not missing, f"scenario files missing from conftest.SCENARIO_FILES: {missing}"
    assert not stale, f"conftest.SCENARIO_FILES names files that do not exist: {stale}"


@pytest.mark.parametrize("rel", FILES)
def test_scenario_validates_and_its_resolved_file_is_a_fixed_point(rel):
    with warnings.catch_warnings():
        warnings.simplefilter("error", ScenarioWarning)  # shipped scenarios break no assumption
        sc = load_scenario(SCENARIOS / rel)
    assert sc.name == rel.split("/")[-1].removesuffix(".yaml")
    text = dump_scenario(sc)
    again = load_scenario(yaml.safe_load(text))
    assert dump_scenario(again) == text  # reloads to the same resolved scenario


@pytest.fixture(scope="module")
def command_runs(tmp_path_factory):
    """`check` and a short `run` of every shipped scenario, four subprocesses at a time."""

    def check(rel):
        return lambda d: ["check", str(SCENARIOS / rel)]

    def run(rel):
        return lambda d: [
            "run",
            str(SCENARIOS / rel),
            "--set",
            f"duration={SHORT}",
            "--out",
            str(d / "out"),
            "--video",
            "none",
            "--quiet",
        ]

    cases = {f"check:{rel}": check(rel) for rel in FILES}
    cases |= {f"run:{rel}": run(rel) for rel in FILES}
    return cli_batch(tmp_path_factory, cases)


@pytest.mark.parametrize("rel", FILES)
def test_check_passes_through_the_command(command_runs, rel):
    r, _ = command_runs[f"check:{rel}"]
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    assert f"valid scenario '{rel.split('/')[-1].removesuffix('.yaml')}'" in r.stdout
    assert "boundary:" in r.stdout and "closed curve(s)" in r.stdout


@pytest.mark.parametrize("rel", FILES)
def test_short_run_through_the_command_completes(command_runs, rel):
    r, d = command_runs[f"run:{rel}"]
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr
    manifest = json.loads((d / "out" / "manifest.json").read_text())
    assert manifest["status"] == "completed", manifest
    res = Result.load(d / "out")
    assert res.times[-1] == pytest.approx(SHORT)
    assert np.isfinite(res.positions[-1][res.alive[-1]]).all()


def test_fig4_variants_share_their_start_and_differ_in_interactions():
    files = [
        "fig4b-star-none",
        "fig4c-star-repulsion",
        "fig4d-star-proximity-path",
        "fig4e-star-both",
    ]
    scs = [load_scenario(SCENARIOS / "paper" / f"{f}.yaml") for f in files]
    for sc in scs[1:]:
        assert (
            sc.robots == scs[0].robots
            and sc.shape == scs[0].shape
            and sc.duration == scs[0].duration
        )
    kinds = [[ix.kind for ix in sc.control.interactions] for sc in scs]
    assert kinds == [[], ["repulsion"], ["proximity"], ["repulsion", "proximity"]]
    assert (
        scs[3].control.interactions[0].range == 2.0 and scs[3].control.interactions[1].range == 10.0
    )
    assert scs[3].control.interactions[0].exponent == scs[3].control.interactions[1].exponent == 4
    assert scs[0].robots.count == 40


def test_set_and_base_resolve_as_documented(tmp_path):
    base = tmp_path / "base.yaml"
    base.write_text(
        "name: base\nrobots: {count: 4, mass: 2.0, start: {kind: ring, radius: 5}}\n"
        "shape: {kind: circle, radius: 4}\n"
        "control: {interactions: [{kind: repulsion, range: 2.0}]}\n"
    )
    sub = tmp_path / "sub" / "child.yaml"
    sub.parent.mkdir()
    sub.write_text("base: ../base.yaml\nrobots: {count: 6}\ncontrol: {damping: 3.0}\n")
    sc = load_scenario(sub, {"control.interactions.0.range": 3.0, "robots.start.radius": 7})
    assert sc.name == "child"  # named after itself, not its base
    assert sc.robots.count == 6 and sc.robots.mass == 2.0  # merged over the base
    assert sc.control.damping == 3.0 and sc.control.interactions[0].range == 3.0
    assert sc.robots.start.radius == 7
    from swarm_pymunk.input.scenario import ScenarioError, parse_set

    assert parse_set("robots.mass=2") == ("robots.mass", 2)
    assert parse_set("physics.collisions=false") == ("physics.collisions", False)
    assert parse_set("robots.start={kind: ring, radius: 3}") == (
        "robots.start",
        {"kind": "ring", "radius": 3},
    )
    with pytest.raises(ScenarioError, match="control.interactions.5"):
        load_scenario(sub, {"control.interactions.5.range": 3.0})
    with pytest.raises(ScenarioError, match=r"--set: expected key=value"):
        parse_set("robots.mass")


def test_arena_none_spelled_as_in_the_design():
    data = {
        "robots": {"count": 2, "start": {"kind": "ring", "radius": 5}},
        "shape": {"kind": "circle", "radius": 4},
    }
    assert load_scenario(dict(data, arena="none")).arena is None
    walls = load_scenario(dict(data, arena={"kind": "walls", "box": [-9, -9, 9, 9]})).arena
    assert walls.box == (-9.0, -9.0, 9.0, 9.0)


def test_simulate_reports_exactly_the_metrics_the_sweep_table_knows():
    from swarm_pymunk.results.metrics import FINAL_METRICS
    from swarm_pymunk.sweep.spec import EXTRA_METRICS

    data = {
        "duration": 0.2,
        "robots": {"count": 3, "start": {"kind": "ring", "radius": 5}},
        "shape": {"kind": "circle", "radius": 4},
    }
    metrics = simulate(load_scenario(data)).metrics
    assert set(metrics) == set(FINAL_METRICS) | set(EXTRA_METRICS)
