"""The sweep runner on the real simulator: store, resume after SIGKILL, executors, failures."""

from __future__ import annotations

import csv
import dataclasses
import multiprocessing
import os
import signal
import sqlite3
import subprocess
import sys
import time
import types
import warnings
from pathlib import Path

import pytest
import yaml

from swarm_pymunk.cli import main
from swarm_pymunk.sweep import (
    RunOptions,
    Store,
    SweepRuntimeError,
    expand,
    is_success,
    load_sweep,
    run_one,
    run_sweep,
)
from swarm_pymunk.sweep import executors as executors_module
from swarm_pymunk.sweep.spec import FINAL_METRICS, Threshold

# Six robots, 2 s: a run takes a few hundredths of a second. Uniform starts, so seeds differ.
TINY = """\
name: tiny
duration: 2.0
physics: {dt: 0.01}
control:
  interactions: [{kind: repulsion, range: 2.0}]
robots:
  count: 6
  radius: 0.3
  start: {kind: uniform, box: [-4, -4, 4, 4]}
shape: {kind: circle, radius: 2.0}
"""

SWEEP = """\
base: tiny.yaml
parameters:
  control.damping: [0.5, 1, 2]
  control.shape_gain: [0.5, 2]
seeds: 2
duration: 15
success: {boundary_error_max: {max: 0.2}}
"""
N_RUNS = 3 * 2 * 2
"""Runs of ~0.2 s each: long enough to kill the sweep half-way."""

VOLATILE = {"wall_time", "task_time"}
"""Columns that legitimately differ between two executions of the same run."""


@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    d = tmp_path_factory.mktemp("sweep")
    (d / "tiny.yaml").write_text(TINY)
    (d / "grid.yaml").write_text(SWEEP)
    return d


@pytest.fixture(scope="module")
def reference(sweep_dir: Path):
    """The uninterrupted sweep on the local process pool (2 workers)."""
    return run_sweep(sweep_dir / "grid.yaml", out=sweep_dir / "ref", workers=2)


def _table(path: Path) -> dict[str, dict[str, str]]:
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh))
    ids = [r["run_id"] for r in rows]
    assert len(ids) == len(set(ids)), "duplicate run_ids in results.csv"
    return {r["run_id"]: {k: v for k, v in r.items() if k not in VOLATILE} for r in rows}


def _stable(rows: list[dict]) -> dict[str, dict]:
    keep = {"traceback", "warnings", "version", *VOLATILE}
    return {r["run_id"]: {k: v for k, v in r.items() if k not in keep} for r in rows}


# ---------------------------------------------------------------- one run


def test_run_one_rows_for_completed_failed_and_raising_runs(tmp_path: Path) -> None:
    (tmp_path / "tiny.yaml").write_text(
        TINY.replace("uniform, box: [-4, -4, 4, 4]", "ring, radius: 3.0")
    )
    spec = {
        "base": str(tmp_path / "tiny.yaml"),
        # 1e6 at dt 0.05 blows up (ideal points: a real drive would saturate)
        "parameters": {"control.shape_gain": [1.0, 1.0e6], "robots.radius": [0.3]},
        "overrides": {"physics.dt": 0.05, "physics.collisions": False},
        "success": {"boundary_error_max": {"max": 5.0}},
    }
    runs = expand(spec)
    # radius 1.6 on a ring of chord 3 overlaps: the expansion refuses it (run.setup.preflight),
    # so a run whose simulate raises is made by hand, from the first run's resolved YAML
    data = yaml.safe_load(runs[0].scenario_yaml)
    data["robots"]["radius"] = 1.6
    raising = dataclasses.replace(
        runs[0],
        run_id="raising",
        overrides={**runs[0].overrides, "robots.radius": 1.6},
        scenario_yaml=yaml.safe_dump(data),
    )
    runs = [runs[0], raising, runs[1]]
    options = RunOptions(success=load_sweep(spec).success)
    rows = {
        (r.overrides["control.shape_gain"], r.overrides["robots.radius"]): run_one(r, options)
        for r in runs
    }
    ok, blow, raised = rows[(1.0, 0.3)], rows[(1.0e6, 0.3)], rows[(1.0, 1.6)]
    assert ok["status"] == "completed" and ok["error"] == "" and ok["success"] is True
    assert set(FINAL_METRICS) <= set(ok)
    assert ok["task_time"] >= ok["wall_time"] > 0
    assert blow["status"] == "failed" and "blow-up" in blow["error"] and blow["success"] is False
    assert raised["status"] == "error" and raised["success"] is False
    assert raised["error"].startswith("ScenarioError: robots.start: robots 0 and 1 overlap")
    assert "\n" not in raised["error"] and "Traceback" in raised["traceback"]
    assert raised["control.shape_gain"] == 1.0 and raised["run_id"] == "raising"


def test_is_success_default_and_thresholds() -> None:
    m = {"boundary_error_max": 0.05, "min_separation": 0.7, "converged_time": None}
    assert is_success("completed", m, None, tolerance=0.1)
    assert not is_success("completed", m, None, tolerance=0.05)  # strictly below tolerance
    assert not is_success("failed", m, None, tolerance=0.1)
    t = {"boundary_error_max": Threshold(max=0.05), "min_separation": Threshold(min=0.7)}
    assert is_success("completed", m, t, tolerance=0.0)  # bounds are inclusive
    assert not is_success("completed", m, {"min_separation": Threshold(min=0.71)}, tolerance=1)
    assert not is_success("completed", m, {"converged_time": Threshold(max=5)}, tolerance=1)
    assert not is_success("completed", {"boundary_error_max": float("nan")}, None, tolerance=1)


def test_version_mismatch_is_an_error_row(sweep_dir: Path) -> None:
    run = expand(sweep_dir / "grid.yaml")[0]
    row = run_one(type(run)(run.run_id, run.seed, run.overrides, run.scenario_yaml, "0.0.0-other"))
    assert row["status"] == "error" and "install the same version" in row["error"]


# ---------------------------------------------------------------- store


def _write_rows(path: str, start: int, stop: int) -> None:
    with Store(path) as store:
        for i in range(start, stop):
            store.put(
                {
                    "run_id": f"r{i:04d}",
                    "seed": i,
                    "status": "completed",
                    "success": True,
                    "error": "",
                    "wall_time": 0.1 * i,
                }
            )


def test_store_ignores_duplicates_and_survives_two_writers(tmp_path: Path) -> None:
    path = tmp_path / "results.sqlite"
    with Store(path) as store:
        assert store.put({"run_id": "a", "seed": 0, "status": "completed", "x": 1.5})
        assert not store.put({"run_id": "a", "seed": 0, "status": "completed", "x": 9.9})
        assert store.rows(["a"]) == [{"run_id": "a", "seed": 0, "status": "completed", "x": 1.5}]
    ctx = multiprocessing.get_context("spawn")
    procs = [
        ctx.Process(target=_write_rows, args=(str(path), a, b)) for a, b in ((0, 60), (30, 90))
    ]
    for p in procs:
        p.start()
    for p in procs:
        p.join(60)
        assert p.exitcode == 0
    with Store(path) as store:
        assert len(store) == 91
        assert store.done_ids() == {"a"} | {f"r{i:04d}" for i in range(90)}
        assert store.rows(["r0050"])[0]["wall_time"] == pytest.approx(5.0)
    db = sqlite3.connect(path)
    assert db.execute("PRAGMA integrity_check").fetchone() == ("ok",)
    assert db.execute("PRAGMA journal_mode").fetchone() == ("wal",)


# ---------------------------------------------------------------- whole sweeps


def test_sweep_writes_table_summary_and_figures(reference, sweep_dir: Path) -> None:
    s = reference
    assert s.total == N_RUNS == len(s.rows) and s.complete and s.resumed == 0 and s.ran == N_RUNS
    assert 0 < s.succeeded < N_RUNS and s.failed == 0
    out = sweep_dir / "ref"
    with open(out / "results.csv", newline="") as fh:
        reader = csv.reader(fh)
        header = next(reader)
        body = list(reader)
    assert header[:4] == ["run_id", "seed", "control.damping", "control.shape_gain"]
    assert header[-6:] == ["success", "wall_time", "task_time", "error", "status", "reason"]
    assert set(FINAL_METRICS) <= set(header)
    assert [r[0] for r in body] == [r.run_id for r in expand(sweep_dir / "grid.yaml")]
    by_id = {r["run_id"]: r for r in s.rows}
    for row in csv.DictReader(open(out / "results.csv", newline="")):
        stored = by_id[row["run_id"]]
        assert float(row["boundary_error_max"]) == stored["boundary_error_max"]  # repr round trip
        assert row["success"] == str(stored["success"])
        assert (row["success"] == "True") == (stored["boundary_error_max"] <= 0.2)
    md = (out / "summary.md").read_text()
    assert "## control.damping" in md and "## control.shape_gain" in md
    assert "| 0.5 | 4 |" in md  # control.damping = 0.5: 2 gains × 2 seeds
    assert f"`{s.best['run_id']}`" in md and f"`{s.worst['run_id']}`" in md
    assert s.best["boundary_error_max"] == min(
        r["boundary_error_max"] for r in s.rows if r["success"]
    )
    assert s.worst["boundary_error_max"] == max(r["boundary_error_max"] for r in s.rows)
    for png in (
        "param-control-damping.png",
        "param-control-shape-gain.png",
        "heatmap-control-damping--control-shape-gain.png",
    ):
        assert (out / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", png
        assert f"]({png})" in md


def test_rerun_skips_finished_runs_and_reports_progress(reference, sweep_dir: Path, capsys) -> None:
    again = run_sweep(sweep_dir / "grid.yaml", out=sweep_dir / "ref", workers=2)
    assert again.ran == 0 and again.resumed == N_RUNS
    assert _stable(again.rows) == _stable(reference.rows)
    assert main(["sweep", str(sweep_dir / "grid.yaml"), "--out", str(sweep_dir / "ref")]) == 0
    err = capsys.readouterr().err
    assert f"done={N_RUNS}" in err and "failed=0" in err and "left=0" in err
    assert f"{N_RUNS} runs ({N_RUNS} resumed, 0 run now)" in err


def _rows_in(db: Path) -> int:
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        try:
            return int(con.execute("SELECT COUNT(*) FROM runs").fetchone()[0])
        finally:
            con.close()
    except sqlite3.OperationalError:  # not created yet
        return 0


GATE = """\
import os, time
from swarm_pymunk.sweep import run_one

def task(runspec, options):
    \"\"\"Run the first {n} runs; block the next ones until the gate file exists.\"\"\"
    if runspec.run_id not in {allowed!r}:
        while not os.path.exists({gate!r}):
            time.sleep(0.05)
    return run_one(runspec, options)
"""


def test_kill_and_resume_gives_the_uninterrupted_table(reference, sweep_dir: Path) -> None:
    """SIGKILL once exactly three runs are stored (the fourth waits on a gate that never
    opens), then resume: the table equals the uninterrupted one. No timing assumed."""
    spec = sweep_dir / "grid.yaml"
    out = sweep_dir / "killed"
    first = [r.run_id for r in expand(spec)][:3]
    gate_dir = sweep_dir / "gate"
    gate_dir.mkdir()
    (gate_dir / "gated.py").write_text(
        GATE.format(n=3, allowed=set(first), gate=str(gate_dir / "open"))
    )
    code = (
        f"import sys; sys.path.insert(0, {str(gate_dir)!r}); import gated; "
        "from swarm_pymunk.sweep import run_sweep; "
        f"run_sweep({str(spec)!r}, out={str(out)!r}, workers=1, _task=gated.task)"
    )
    env = {**os.environ, "PYTHONPATH": str(gate_dir)}  # the spawned pool worker imports it
    proc = subprocess.Popen([sys.executable, "-c", code], start_new_session=True, env=env)
    db = out / "results.sqlite"
    guard = time.monotonic() + 600  # only against a hang; nothing waits for a duration
    try:
        while proc.poll() is None and _rows_in(db) < 3 and time.monotonic() < guard:
            time.sleep(0.05)  # the fourth run never finishes: this ends at exactly 3 rows
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)  # the sweep and its pool worker
        proc.wait()
    assert proc.returncode == -signal.SIGKILL, "the sweep ended before it was killed"
    assert _rows_in(db) == 3

    resumed = run_sweep(spec, out=out, workers=1)
    assert resumed.resumed == 3 and resumed.ran == N_RUNS - 3
    assert _table(out / "results.csv") == _table(sweep_dir / "ref" / "results.csv")
    assert _rows_in(db) == N_RUNS


@pytest.mark.parametrize("scheduler", [[], ["--scheduler", "local"]], ids=["pool", "dask"])
def test_ctrl_c_to_the_process_group_prints_one_line(
    sweep_dir: Path, tmp_path: Path, scheduler: list[str]
) -> None:
    """A terminal's Ctrl-C is SIGINT to the whole foreground process group: the workers get
    it too. Two workers, one run of 2 s and one that cannot finish: once the first is
    stored (its worker now idle, the other mid-run), SIGINT to the group ends the sweep with
    its one line, the finished row kept, exit 1, and nothing from a worker, the pool, dask or
    multiprocessing's resource tracker."""
    spec = tmp_path / "s.yaml"
    spec.write_text(f"base: {sweep_dir / 'tiny.yaml'}\nparameters: {{duration: [2.0, 100000.0]}}\n")
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "swarm_pymunk", "sweep", str(spec), "--out", str(out)]
        + ["--workers", "2", "--quiet", *scheduler],
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,  # its own group, as a shell gives a foreground job
        # as a terminal's job has it, even when these tests run in a background job
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    guard = time.monotonic() + 600  # only against a hang
    try:
        while proc.poll() is None and _rows_in(out / "results.sqlite") < 1:
            assert time.monotonic() < guard
            time.sleep(0.05)
        time.sleep(0.5)  # the idle worker back on its queue
        os.killpg(proc.pid, signal.SIGINT)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert proc.returncode == 1, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("interrupted: finished runs are in"), err
    for noise in ("Traceback", "Process ", "resource_tracker", "leaked", "Exception ignored"):
        assert noise not in err
    rows = _table(out / "results.csv")
    assert len(rows) == 1 and next(iter(rows.values()))["duration"] == "2.0"


def test_local_dask_cluster_gives_the_same_rows(reference, sweep_dir: Path) -> None:
    s = run_sweep(sweep_dir / "grid.yaml", out=sweep_dir / "dask", workers=2, scheduler="local")
    assert s.ran == N_RUNS
    assert _table(sweep_dir / "dask" / "results.csv") == _table(sweep_dir / "ref" / "results.csv")


def test_failing_runs_are_rows_and_the_sweep_completes(tmp_path: Path, capsys) -> None:
    (tmp_path / "ring.yaml").write_text(
        TINY.replace("uniform, box: [-4, -4, 4, 4]", "ring, radius: 3.0")
    )
    (tmp_path / "f.yaml").write_text(
        "base: ring.yaml\n"
        "parameters: {control.shape_gain: [1.0, 1.0e6], robots.radius: [0.3, 1.6]}\n"
        "overrides: {physics.dt: 0.05, physics.collisions: false}\n"  # ideal points blow up
        "invalid: record\n"  # radius 1.6 overlaps at the start: found when expanding
    )
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        assert (
            main(
                [
                    "sweep",
                    str(tmp_path / "f.yaml"),
                    "--out",
                    str(tmp_path / "out"),
                    "--workers",
                    "1",
                    "--quiet",
                ]
            )
            == 0
        )
    rows = _table(tmp_path / "out" / "results.csv")
    by = {(r["control.shape_gain"], r["robots.radius"]): r for r in rows.values()}
    assert len(rows) == 4
    assert by[("1000000.0", "0.3")]["status"] == "failed"
    assert "blow-up" in by[("1000000.0", "0.3")]["error"]
    assert by[("1.0", "1.6")]["status"] == "invalid" and "overlap" in by[("1.0", "1.6")]["error"]
    assert by[("1.0", "0.3")]["status"] == "completed"
    assert all(r["success"] == "False" for r in rows.values())  # default tolerance 0.1 m
    md = (tmp_path / "out" / "summary.md").read_text()
    assert "## Runs that did not complete" in md and md.count("overlap") == 2


def _dies_for_seed_1(runspec, options):
    """A task whose worker process dies (like a segfault) for seed 1, damping 2."""
    if runspec.seed == 1 and runspec.overrides["control.damping"] == 2:
        os._exit(3)
    return run_one(runspec, options)


def test_a_dying_worker_is_an_error_row_and_the_rest_run(sweep_dir: Path, tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text(
        f"base: {sweep_dir / 'tiny.yaml'}\nparameters: {{control.damping: [1, 2]}}\nseeds: 2\n"
    )
    s = run_sweep(spec, out=tmp_path / "out", workers=1, _task=_dies_for_seed_1)
    assert s.complete and len(s.rows) == 4
    (died,) = [r for r in s.rows if r["status"] == "error"]
    assert died["seed"] == 1 and died["control.damping"] == 2
    assert "worker process died" in died["error"]
    fine = {r["run_id"]: r for r in s.rows if r["status"] == "completed"}
    assert len(fine) == 3
    expected = _stable([run_one(r) for r in expand(spec) if r.run_id in fine])
    assert _stable(list(fine.values())) == expected


def test_keep_trajectories_and_best_worst_videos(
    sweep_dir: Path, tmp_path: Path, monkeypatch
) -> None:
    from swarm_pymunk.results.result import Result

    rendered: list[Path] = []

    def render_video(result: Result, path: Path, **kwargs: object) -> Path:
        assert isinstance(result, Result) and result.positions.shape[1] == 6
        Path(path).write_bytes(b"video")
        rendered.append(Path(path))
        return Path(path)

    monkeypatch.setitem(
        sys.modules, "swarm_pymunk.render", types.SimpleNamespace(render_video=render_video)
    )
    spec = tmp_path / "s.yaml"
    spec.write_text(
        f"base: {sweep_dir / 'tiny.yaml'}\nparameters: {{control.shape_gain: [0.5, 2]}}\nseeds: 2\n"
        "keep: trajectories\nvideos: worst\nsuccess: {boundary_error_max: {max: 10}}\n"
    )
    s = run_sweep(spec, out=tmp_path / "out", workers=1)
    for row in s.rows:
        res = Result.load(tmp_path / "out" / "runs" / row["run_id"])
        assert res.scenario.seed == row["seed"] and res.metrics["contacts"] == row["contacts"]
    assert rendered == [tmp_path / "out" / "runs" / s.worst["run_id"] / "video.mp4"]
    md = (tmp_path / "out" / "summary.md").read_text()
    assert f"[video](runs/{s.worst['run_id']}/video.mp4)" in md


def test_command_exit_codes(sweep_dir: Path, tmp_path: Path, capsys, monkeypatch) -> None:
    bad = tmp_path / "bad.yaml"
    bad.write_text(f"base: {sweep_dir / 'tiny.yaml'}\nparameters:\n  robots.mass: []\n")
    assert main(["sweep", str(bad), "--out", str(tmp_path / "o1"), "--quiet"]) == 2
    err = capsys.readouterr().err
    assert (
        err.count("\n") == 1 and "parameters.robots.mass (line 3): expected a non-empty list" in err
    )
    assert not (tmp_path / "o1").exists()  # nothing ran, nothing written

    good = tmp_path / "good.yaml"
    good.write_text(f"base: {sweep_dir / 'tiny.yaml'}\n")
    monkeypatch.setattr(executors_module, "CONNECT_TIMEOUT", 1.0)
    args = ["sweep", str(good), "--out", str(tmp_path / "o2"), "--quiet"]
    assert main([*args, "--scheduler", "tcp://127.0.0.1:9"]) == 1
    assert "cannot connect to the dask scheduler at tcp://127.0.0.1:9" in capsys.readouterr().err

    monkeypatch.setitem(sys.modules, "distributed", None)  # as if the extra were not installed
    with pytest.raises(SweepRuntimeError, match=r"pip install 'swarm_pymunk\[cluster\]'"):
        run_sweep(good, out=tmp_path / "o3", scheduler="local")


@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGINT])
def test_sigterm_or_ctrl_c_writes_the_finished_runs_and_exits_1(
    sweep_dir: Path, tmp_path: Path, sig: int
) -> None:
    """The first run takes 2 s simulated, the second 100,000 s (it cannot finish before the
    signal, whenever that comes): once the first is stored, the signal stops the sweep with
    the finished run in results.csv and a one-line message."""
    spec = tmp_path / "s.yaml"
    spec.write_text(f"base: {sweep_dir / 'tiny.yaml'}\nparameters: {{duration: [2.0, 100000.0]}}\n")
    out = tmp_path / "out"
    proc = subprocess.Popen(
        [sys.executable, "-m", "swarm_pymunk", "sweep", str(spec), "--out", str(out)]
        + ["--workers", "1", "--quiet"],
        stderr=subprocess.PIPE,
        text=True,
        start_new_session=True,
        # a shell's background job starts with SIGINT ignored, and children inherit that
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    guard = time.monotonic() + 600  # only against a hang
    try:
        while proc.poll() is None and _rows_in(out / "results.sqlite") < 1:
            assert time.monotonic() < guard
            time.sleep(0.05)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert proc.returncode == 1, err
    assert err.strip().splitlines()[-1].startswith("interrupted: finished runs are in")
    assert "Traceback" not in err
    rows = _table(out / "results.csv")
    assert len(rows) == 1 and next(iter(rows.values()))["duration"] == "2.0"
