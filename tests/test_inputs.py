"""The pieces behind the hardening, in-process: the YAML reader, the memory estimate, strict
schema types, the result directory's manifest, and derived defaults that change nothing."""

from __future__ import annotations

import json
import os
import types
import typing

import numpy as np
import pytest
import yaml
from conftest import SCENARIOS

from swarm_pymunk import Result, load_scenario, simulate
from swarm_pymunk.errors import ResultDirError, ScenarioError
from swarm_pymunk.input import budget
from swarm_pymunk.input.scenario import dump_scenario, parse_set
from swarm_pymunk.input.yamlio import MAX_NODES, parse_yaml
from swarm_pymunk.results import resultdir
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.sweep.spec import SweepSpec

SMALL = {
    "duration": 0.5,
    "robots": {"count": 5, "start": {"kind": "ring", "radius": 6}},
    "shape": {"kind": "circle", "radius": 5},
    "control": {
        "interactions": [
            {"kind": "repulsion", "range": 2.0},
            {"kind": "proximity", "range": 12.0, "graph": "ring"},
        ]
    },
}


# ---------------------------------------------------------------- the YAML reader


def test_aliases_are_counted_as_what_they_expand_to():
    # 1 mapping + 3 scalars + a: (1 seq + 3) + b: (1 seq + 2 × 4) = 4 + 4 + 9 = 17 nodes
    text = "a: &x [1, 2, 3]\nb: [*x, *x]\n"
    data, lines = parse_yaml(text, "t")
    assert data == {"a": [1, 2, 3], "b": [[1, 2, 3], [1, 2, 3]]}
    assert lines[("b",)] == 2 and lines[("a", 0)] == 1
    levels = int(np.log(MAX_NODES) / np.log(10)) + 1  # just past the cap
    parts = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    parts += [f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]" for k in range(1, levels)]
    with pytest.raises(ScenarioError, match="aliases are expanded"):
        parse_yaml("\n".join(parts), "t")
    parse_yaml("\n".join(parts[:-1]), "t")  # one level less is within the cap


def test_merge_keys_are_not_duplicates_but_repeated_keys_are():
    data, _ = parse_yaml("base: &b {x: 1, y: 2}\nover: {<<: *b, y: 3}\n", "t")
    assert data["over"] == {"x": 1, "y": 3}
    with pytest.raises(
        ScenarioError, match=r"over\.y \(line 3\): duplicate key 'y' \(lines 2 and 3\)"
    ):
        parse_yaml("over:\n  y: 1\n  y: 2\n", "t")


def test_parse_set_reads_yaml_and_refuses_what_a_file_would():
    assert parse_set("robots.mass=2") == ("robots.mass", 2)
    assert parse_set("name=not: [yaml") == ("name", "not: [yaml")  # not YAML: the text itself
    with pytest.raises(ScenarioError, match="nesting deeper"):
        parse_set("x=" + "[" * 100 + "]" * 100)


# ---------------------------------------------------------------- the memory estimate


@pytest.mark.parametrize("record", [{}, {"velocities": False}, {"forces": True}])
def test_recorder_term_bounds_what_the_recorder_really_holds(record):
    """The estimate against the arrays a run returns: the per-robot part exactly, the
    per-frame series from above (N_SERIES is an upper bound on their number)."""
    sc = load_scenario(dict(SMALL, record=record))
    r = simulate(sc)
    per_robot = sum(a.nbytes for a in (r.positions, r.velocities, r.forces, r.alive))
    per_frame = r.times.nbytes + sum(v.nbytes for v in r.series.values())
    assert len(r.times) == budget.n_frames(sc)
    frames = len(r.times)
    robot_term = frames * sc.robots.count * (17 + 8 * sc.record.velocities + 8 * sc.record.forces)
    assert per_robot == robot_term
    assert per_robot + per_frame <= budget.recorder_bytes(sc) <= per_robot + 4 * per_frame


def test_memory_limit_precedence_and_sizes(monkeypatch):
    assert budget.parse_size("16G") == 16 * 2**30 and budget.parse_size("500m") == 500 * 2**20
    assert budget.parse_size("2GiB") == 2 * 2**30 and budget.parse_size("none") is None
    with pytest.raises(budget.BudgetError, match="expected a size"):
        budget.parse_size("lots")
    monkeypatch.setenv(budget.MEMORY_LIMIT_ENV, "3M")
    assert budget.memory_limit() == 3 * 2**20
    assert budget.memory_limit("1G") == 2**30  # the flag wins
    monkeypatch.delenv(budget.MEMORY_LIMIT_ENV)
    assert 0 < budget.memory_limit() <= budget.DEFAULT_LIMIT
    physical = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    assert budget.memory_limit(machine=True) == physical // 2  # a sweep uses the machine


def test_a_sweep_counts_its_worker_processes():
    per_run = budget.Estimate({"runs": 10 * 2**20})
    local = budget.sweep_estimate(100, per_run, 8)
    remote = budget.sweep_estimate(100, per_run, 8, processes=False)
    assert local.total - remote.total == 8 * budget.PER_PROCESS
    assert "8 worker processes" in local.describe()


def test_the_refusal_says_what_to_change():
    sc = load_scenario(dict(SMALL, duration=1.0e6))
    est = budget.run_estimate(sc)
    with pytest.raises(budget.BudgetError) as e:
        budget.check(est, 2**20)
    msg = str(e.value)
    assert "record.every" in msg and "record.velocities: false" in msg and "\n" not in msg
    assert budget.MEMORY_LIMIT_ENV in msg and "--memory-limit" in msg
    budget.check(est, None)  # no limit


# ---------------------------------------------------------------- strict numbers


def _strict(meta) -> bool:
    """True when pydantic metadata (FieldInfo, Strict) makes a scalar strict."""
    from pydantic.fields import FieldInfo
    from pydantic.types import Strict

    for m in meta:
        if isinstance(m, Strict) and m.strict:
            return True
        if isinstance(m, FieldInfo) and _strict(m.metadata):
            return True
    return False


def _scalars(annotation, meta, where):
    """(where, type, strict) for every float/int/bool reachable in an annotation."""
    from pydantic import BaseModel

    origin = typing.get_origin(annotation)
    if origin is typing.Annotated:
        inner, *more = typing.get_args(annotation)
        yield from _scalars(inner, [*meta, *more], where)
    elif origin in (typing.Union, types.UnionType, list, tuple, dict):
        for arg in typing.get_args(annotation):
            if arg is not Ellipsis:
                yield from _scalars(
                    arg, meta if origin in (typing.Union, types.UnionType) else [], where
                )
    elif isinstance(annotation, type) and issubclass(annotation, BaseModel):
        yield annotation, None, None
    elif annotation in (float, int, bool):
        yield where, annotation, _strict(meta)


def _loose_fields(root):
    seen, todo, loose = set(), [root], []
    while todo:
        model = todo.pop()
        if model in seen:
            continue
        seen.add(model)
        for name, field in model.model_fields.items():
            for where, kind, strict in _scalars(field.annotation, list(field.metadata), name):
                if kind is None:
                    todo.append(where)
                elif not strict:
                    loose.append(f"{model.__name__}.{where} ({kind.__name__})")
    return loose


@pytest.mark.parametrize("root", [Scenario, SweepSpec])
def test_every_number_and_flag_is_strict(root):
    loose = _loose_fields(root)
    assert not loose, f"lax scalar fields (a string or bool would be coerced): {loose}"


# ---------------------------------------------------------------- the result directory


def test_manifest_vouches_for_every_file_and_no_partial_is_left(tmp_path):
    r = simulate(load_scenario(SMALL))
    out = r.save(tmp_path / "run")
    manifest = json.loads((out / "manifest.json").read_text())
    assert set(manifest["files"]) == {*resultdir.DATA_FILES, resultdir.STORE, resultdir.LEDGER}
    for name, entry in manifest["files"].items():
        if name == resultdir.STORE:  # a directory: its ledger (listed too) names each chunk
            assert entry["kind"] == "zarr" and entry["frames"] == len(r.times)
            continue
        assert resultdir.file_record(out / name) == entry
    assert not list(out.glob(".*.partial"))
    assert Result.load(out).positions.tobytes() == r.positions.tobytes()


def test_a_save_that_fails_never_leaves_a_loadable_mix(tmp_path):
    """An earlier run in the directory, then a save that fails half-way (metrics that are
    not JSON): the directory is refused, never read as the old data with new files."""
    good = simulate(load_scenario(SMALL))
    out = good.save(tmp_path / "run")
    broken = simulate(load_scenario(dict(SMALL, seed=1)))
    broken.metrics["bad"] = object()
    with pytest.raises(TypeError, match="not JSON serialisable"):
        broken.save(out)
    with pytest.raises(ResultDirError):
        Result.load(out)


def test_claim_removes_only_the_files_a_manifest_lists_as_plain_names(tmp_path):
    d = tmp_path / "run"
    d.mkdir()
    (tmp_path / "outside.txt").write_text("never touched")
    (d / "video.gif").write_text("old run")
    (d / "mine.txt").write_text("user's")
    hostile = {"package": "swarm_pymunk", "status": "completed"}
    hostile["files"] = {"video.gif": {}, "../outside.txt": {}, "/etc/hostname": {}}
    (d / "manifest.json").write_text(json.dumps(hostile))
    assert resultdir.claim(d) is None
    assert sorted(p.name for p in d.iterdir()) == ["manifest.json", "mine.txt"]
    assert (tmp_path / "outside.txt").read_text() == "never touched"


# ---------------------------------------------------------------- derived defaults


def test_derived_defaults_are_written_and_change_no_trajectory():
    sc = load_scenario(dict(SMALL, robots=dict(SMALL["robots"], mass={"mean": 1.0, "spread": 0.3})))
    data = yaml.safe_load(dump_scenario(sc))
    assert data["control"]["period"] == sc.physics.dt
    assert data["sensing"]["range"] == 12.0
    rep, prox = data["control"]["interactions"]
    assert rep["floor"] == 0.1 and prox["band"] == 6.0 and prox["floor"] == 6.0 / 50
    assert data["robots"]["nominal_mass"] == "mean"
    again = load_scenario(data)
    a, b = simulate(sc), simulate(again)
    assert a.positions.tobytes() == b.positions.tobytes()
    # the object keeps them unset: overriding dt still moves the period with it
    assert load_scenario(sc, {"physics.dt": 0.02}).control_period == 0.02


def test_a_shipped_resolved_file_reruns_bit_for_bit():
    sc = load_scenario(SCENARIOS / "paper/fig4e-star-both.yaml", {"duration": 1.0})
    again = load_scenario(yaml.safe_load(dump_scenario(sc)))
    assert simulate(sc).positions.tobytes() == simulate(again).positions.tobytes()


def test_claim_locks_until_the_final_manifest_and_not_when_refused(tmp_path):
    import fcntl

    def locked_elsewhere(d) -> bool:  # another open file description, as another process has
        fd = os.open(d, os.O_RDONLY)
        try:
            fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            return True
        finally:
            os.close(fd)
        return False

    out = tmp_path / "out"
    resultdir.claim(out)
    assert locked_elsewhere(out)
    resultdir.write_manifest(out, {"package": "swarm_pymunk", "status": "running"})
    assert locked_elsewhere(out)  # still running
    resultdir.write_manifest(out, {"package": "swarm_pymunk", "status": "completed"})
    assert not locked_elsewhere(out)
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "notes.txt").write_text("mine")
    with pytest.raises(resultdir.ResultDirError, match="not a result directory"):
        resultdir.claim(foreign)
    assert not locked_elsewhere(foreign)  # a refused claim holds nothing
