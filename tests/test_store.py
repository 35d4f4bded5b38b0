"""The streamed trajectory store (issue 15): bit-identical to the in-memory run, read lazily,
a plain Zarr store, and every chunk kept by a run killed with SIGKILL (through the command)."""

from __future__ import annotations

import hashlib
import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.errors import ResultDirError
from swarm_pymunk.input import budget
from swarm_pymunk.results import store, storeread
from swarm_pymunk.results.result import Result

SMALL = {
    "name": "small",
    "duration": 6.0,
    "robots": {"count": 12, "start": {"kind": "ring", "radius": 10.0}},
    "shape": {"kind": "circle", "center": [0, 0], "radius": 6.0},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0, "exponent": 4}]},
    "events": [{"at": 2.0, "kind": "remove_robots", "robots": [3, 7]}],
    "record": {"every": 0.05, "forces": True},
}


def _same(a, b) -> None:
    for name in ("positions", "velocities", "forces", "alive", "headings"):
        x, y = np.asarray(getattr(a, name)), np.asarray(getattr(b, name))
        assert x.dtype == y.dtype and x.shape == y.shape, name
        assert np.array_equal(x, y, equal_nan=True), name
    assert np.array_equal(a.times, b.times)
    assert list(a.series) == list(b.series)
    for k in a.series:
        assert np.array_equal(a.series[k], b.series[k], equal_nan=True), k
    for name in ("edges", "radii", "masses"):
        assert np.array_equal(getattr(a, name), getattr(b, name)), name


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The same small run in memory and streamed (with 8-frame chunks: many chunks)."""
    d = tmp_path_factory.mktemp("store")
    scenario = load_scenario(SMALL)
    mp = pytest.MonkeyPatch()
    mp.setattr(store, "CHUNK_BYTES", 12 * 16 * 8)  # C = 8 frames of 12 robots
    try:
        streamed = simulate(scenario, out=d / "run")
        streamed.save(d / "run")
    finally:
        mp.undo()
    return {"memory": simulate(scenario), "streamed": streamed, "dir": d / "run"}


def test_streamed_run_is_the_in_memory_run_bit_for_bit(runs):
    mem, streamed = runs["memory"], runs["streamed"]
    assert isinstance(streamed.positions, storeread.FrameArray) and streamed.store is not None
    assert len(mem.times) == 121 and np.isnan(np.asarray(streamed.positions)[-1, 3]).all()
    _same(mem, streamed)
    _same(mem, Result.load(runs["dir"]))
    strip = {k: v for k, v in mem.metrics.items() if k != "wall_time"}
    assert strip == {k: v for k, v in streamed.metrics.items() if k != "wall_time"}
    digest = hashlib.sha256(mem.positions.tobytes()).hexdigest()
    assert mem.trajectory_digest() == digest == Result.load(runs["dir"]).trajectory_digest()


def test_saving_a_result_elsewhere_round_trips(runs, tmp_path):
    runs["memory"].save(tmp_path / "from-memory")
    Result.load(runs["dir"]).save(tmp_path / "from-store")  # a lazy Result copied chunk-wise
    for name, source in (("from-memory", "memory"), ("from-store", "streamed")):
        loaded = Result.load(tmp_path / name)
        _same(runs["memory"], loaded)
        assert loaded.status == "completed" and loaded.metrics == runs[source].metrics


def test_a_frame_reads_one_chunk_and_a_walk_reads_each_chunk_once(runs, monkeypatch):
    loaded = Result.load(runs["dir"])
    reads: list[tuple[str, int]] = []
    chunk = storeread.StoreReader.chunk
    monkeypatch.setattr(
        storeread.StoreReader, "chunk", lambda self, n, c: reads.append((n, c)) or chunk(self, n, c)
    )
    assert loaded.positions.reader.frames_per_chunk == 8
    q = loaded.positions[50]
    assert reads == [("positions", 6)]
    assert np.array_equal(q, runs["memory"].positions[50], equal_nan=True)
    reads.clear()
    for k in range(len(loaded.times)):  # the renderer's order
        loaded.positions[k]
    assert reads == [("positions", c) for c in range(16)]  # 121 frames: 16 chunks, once each


def test_the_video_reads_each_chunk_a_few_times_not_once_per_frame(runs, monkeypatch, tmp_path):
    from collections import Counter

    from swarm_pymunk.render import render_video

    loaded = Result.load(runs["dir"])
    reads: Counter[tuple[str, int]] = Counter()
    chunk = storeread.StoreReader.chunk
    monkeypatch.setattr(
        storeread.StoreReader,
        "chunk",
        lambda self, n, c: reads.update([(n, c)]) or chunk(self, n, c),
    )
    render_video(loaded, tmp_path / "v.mp4", fps=20, speed=1.0, size=(160, 120), trails=1.0)
    # 121 video frames over 16 chunks of 8 frames: read for the extent, then for the frames
    positions = [n for (name, _), n in reads.items() if name == "positions"]
    assert len(positions) == 16 and max(positions) <= 2
    assert max(n for (name, _), n in reads.items() if name == "alive") <= 2


def test_fancy_indexing_matches_numpy(runs):
    lazy, mem = Result.load(runs["dir"]).positions, runs["memory"].positions
    for key in (-1, slice(3, 90, 7), slice(None, None, -5), [0, 9, 120, 64], (17, [1, 2]), (-3, 0)):
        assert np.array_equal(lazy[key], mem[key], equal_nan=True), key
    with pytest.raises(IndexError):
        lazy[121]


def test_the_store_is_plain_zarr(runs):
    import zarr

    g = zarr.open_group(runs["dir"] / "trajectory.zarr", mode="r")
    mem = runs["memory"]
    assert np.array_equal(g["positions"][:], mem.positions, equal_nan=True)
    assert np.array_equal(g["alive"][:], mem.alive) and np.array_equal(g["times"][:], mem.times)
    names = g.attrs["swarm_pymunk"]["series"]
    assert np.array_equal(g["series"][:, names.index("energy")], mem.series["energy"])
    assert g["positions"].attrs["_ARRAY_DIMENSIONS"] == ["frame", "robot", "xy"]


def test_damaged_chunk_is_refused_when_read(runs, tmp_path):
    import shutil

    d = tmp_path / "copy"
    shutil.copytree(runs["dir"], d)
    path = d / "trajectory.zarr" / "velocities" / "5.0.0"
    data = bytearray(path.read_bytes())
    data[-1] ^= 1
    path.write_bytes(bytes(data))
    loaded = Result.load(d)  # sizes match: the load is cheap
    loaded.velocities[0]  # another chunk reads
    with pytest.raises(ResultDirError, match=r"5\.0\.0: does not match .* \(sha256 differs"):
        loaded.velocities[41]


def test_old_npz_result_directories_still_load(runs, tmp_path):
    from swarm_pymunk.input.scenario import dump_scenario
    from swarm_pymunk.results import resultdir

    mem, d = runs["memory"], tmp_path / "old"
    d.mkdir()
    arrays = {k: getattr(mem, k) for k in ("times", "positions", "velocities", "forces")}
    arrays.update(alive=mem.alive, edges=mem.edges, radii=mem.radii, masses=mem.masses)
    arrays.update(headings=mem.headings)
    arrays.update({f"series_{k}": v for k, v in mem.series.items()})
    files = {
        "scenario.yaml": resultdir.write_atomic(d / "scenario.yaml", dump_scenario(mem.scenario)),
        "metrics.json": resultdir.write_atomic(d / "metrics.json", json.dumps(mem.metrics)),
        "events.json": resultdir.write_atomic(d / "events.json", "[]"),
        "trajectory.npz": resultdir.write_atomic(
            d / "trajectory.npz", lambda fh: np.savez_compressed(fh, **arrays)
        ),
    }
    resultdir.write_manifest(d, {"package": "swarm_pymunk", "status": "completed", "files": files})
    _same(mem, Result.load(d))


def test_the_streamed_buffer_does_not_grow_with_robots_times_duration():
    sc = load_scenario(SMALL, {"robots.count": 1000, "duration": 3600.0, "record.every": 0.01})
    streamed, whole = budget.recorder_bytes(sc, streamed=True), budget.recorder_bytes(sc)
    assert whole > 10 * 2**30 and streamed < 200 * 2**20
    longer = load_scenario(SMALL, {"robots.count": 1000, "duration": 36.0, "record.every": 0.01})
    buffer = budget.recorder_bytes(longer, streamed=True) - 3601 * 8 * (1 + budget.N_SERIES)
    assert buffer == budget.recorder_bytes(sc, streamed=True) - 360_001 * 8 * (1 + budget.N_SERIES)


def test_disk_bound_holds_for_a_real_run(runs):
    sc = load_scenario(SMALL)
    written = sum(
        p.stat().st_size for p in (runs["dir"] / "trajectory.zarr").rglob("*") if p.is_file()
    )
    assert 0 < written <= budget.disk_bytes(sc)


# ---------------------------------------------------------------- killed runs, for real

LONG = {**SMALL, "name": "long", "duration": 3000.0, "events": [], "record": {"every": 0.01}}
LONG["robots"] = {"count": 40, "start": {"kind": "ring", "radius": 16.0}}
LONG["render"] = {"speed": 20.0}


def _start(tmp_path: Path) -> tuple[subprocess.Popen, Path, Path]:
    path = tmp_path / "long.yaml"
    path.write_text(yaml.safe_dump(LONG))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "swarm_pymunk", "run", str(path), "--out", str(out), "--quiet"]
    cmd += ["--video", "none"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return proc, path, out


def _wait_for_chunks(proc: subprocess.Popen, out: Path, n: int, timeout: float = 120) -> None:
    """Until the run's ledger names `n` chunk groups (a condition, not a guess)."""
    ledger = out / "trajectory.chunks.jsonl"
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        assert proc.poll() is None, proc.communicate()
        if ledger.is_file() and ledger.read_bytes().count(b'"chunk"') >= n:
            return
        time.sleep(0.05)
    proc.kill()
    raise AssertionError(f"no {n} chunks within {timeout} s")


def test_sigkill_keeps_every_chunk_written(tmp_path):
    proc, path, out = _start(tmp_path)
    try:
        _wait_for_chunks(proc, out, 2)
        with pytest.raises(ResultDirError, match="still running"):
            Result.load(out)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.communicate()
    assert proc.returncode == -signal.SIGKILL
    killed = Result.load(out)
    assert killed.status == "interrupted" and killed.reason.startswith("killed: the run stopped")
    frames = len(killed.times)
    assert frames >= 2048 and frames % 1024 == 0  # whole chunks of 1,024 frames, nothing torn
    # the kept frames are the run's own: the same scenario, stopped there, gives them again
    again = simulate(load_scenario(path, {"duration": float(killed.times[-1])}))
    assert np.array_equal(np.asarray(killed.positions), again.positions[:frames], equal_nan=True)
    assert np.array_equal(killed.series["energy"], again.series["energy"][:frames])
    r = subprocess.run(
        [sys.executable, "-m", "swarm_pymunk", "render", str(out), "--quiet"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr
    assert (out / "video.mp4").stat().st_size > 0


def test_a_torn_ledger_line_and_another_runs_scenario(tmp_path):
    proc, path, out = _start(tmp_path)
    try:
        _wait_for_chunks(proc, out, 1)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.communicate()
    ledger = out / "trajectory.chunks.jsonl"
    frames = len(Result.load(out).times)
    with open(ledger, "ab") as fh:  # a line cut short as a kill mid-write leaves it
        fh.write(b'{"chunk": 99, "frames": [0, 10')
    assert len(Result.load(out).times) == frames
    manifest = json.loads((out / "manifest.json").read_text())
    (out / "scenario.yaml").write_text((out / "scenario.yaml").read_text() + "# edited\n")
    with pytest.raises(ResultDirError, match="scenario.yaml: does not match manifest.json"):
        Result.load(out)
    text = (out / "scenario.yaml").read_text()
    manifest["files"]["scenario.yaml"] = {
        "size": len(text.encode()),
        "sha256": hashlib.sha256(text.encode()).hexdigest(),
    }
    (out / "manifest.json").write_text(json.dumps(manifest))
    with pytest.raises(ResultDirError, match="belongs to another run than scenario.yaml"):
        Result.load(out)
    # a new run into the killed run's directory replaces it whole
    short = subprocess.run(
        [sys.executable, "-m", "swarm_pymunk", "run", str(path), "--out", str(out), "--quiet"]
        + ["--video", "none", "--set", "duration=1.0"],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert short.returncode == 0, short.stderr
    assert Result.load(out).status == "completed" and len(Result.load(out).times) == 101


def test_sigterm_saves_a_finished_store(tmp_path):
    proc, _, out = _start(tmp_path)
    try:
        _wait_for_chunks(proc, out, 1)
    finally:
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=300)
    assert proc.returncode == 1 and "run interrupted" in err
    loaded = Result.load(out)
    assert loaded.status == "interrupted" and loaded.reason.startswith("interrupted by SIGTERM")
    assert loaded.positions.reader.complete and len(loaded.times) > 1024
    assert np.isfinite(np.asarray(loaded.positions[-1])).all()
