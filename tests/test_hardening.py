"""Hostile and damaged input through the real command: every case is one line and exit 2
(bad input) or exit 1 (the run or the environment failed), never a traceback or a hang.

Each class of issue 11 has its cases; all run as subprocesses, four at a time, from one
module fixture (`cli_batch`). A case prepares its own directory and returns the command's
arguments; `EXPECT` says the exit code, a fragment of the one error line, and (optionally)
what must hold on disk afterwards.
"""

from __future__ import annotations

import json
import os
import shutil
import sqlite3
import unicodedata
from collections.abc import Callable
from pathlib import Path

import pytest
import yaml
from conftest import cli, cli_batch, one_error_line

SMALL = {
    "name": "small",
    "duration": 0.5,
    "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "circle", "radius": 10},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


def scenario(d: Path, file: str = "s.yaml", text: str | None = None, **changes) -> str:
    """Write SMALL (with top-level `changes`) or `text` to d/file; return its path."""
    p = d / file
    p.write_text(text if text is not None else yaml.safe_dump({**SMALL, **changes}))
    return str(p)


def run(path: str, *more: str) -> list[str]:
    return ["run", path, "--video", "none", "--quiet", *more]


def bomb(levels: int = 9) -> str:
    """A billion-laughs YAML value: `levels` levels of ten aliases each."""
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    for k in range(1, levels):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]")
    return "\n".join(lines) + "\n"


def flow_bomb(levels: int = 9) -> str:
    """The same bomb on one line (a --set value)."""
    parts = ["&a0 [x, x, x, x, x, x, x, x, x, x]"]
    for k in range(1, levels):
        parts.append(f"&a{k} [" + ", ".join([f"*a{k - 1}"] * 10) + "]")
    return "[" + ", ".join(parts) + "]"


def _glyph_only_elsewhere() -> str:
    """A letter or symbol that matplotlib's bundled STIX font has and DejaVu Sans lacks."""
    from matplotlib import font_manager

    dejavu = font_manager.get_font(font_manager.findfont("DejaVu Sans"))
    stix = font_manager.get_font(font_manager.findfont("STIXGeneral"))
    for code in sorted(stix.get_charmap()):
        if unicodedata.category(chr(code))[0] in "LS" and not dejavu.get_char_index(code):
            return chr(code)
    raise AssertionError("STIXGeneral has no glyph that DejaVu Sans lacks")


# ---------------------------------------------------------------- shared result directories


@pytest.fixture(scope="module")
def results(tmp_path_factory) -> dict[str, Path]:
    """Two real result directories (seeds 0 and 1) and a small sweep store, made once."""
    d = tmp_path_factory.mktemp("made")
    out = {}
    for k in (0, 1):  # two different runs (another start radius: the seed alone changes nothing)
        start = {"kind": "ring", "radius": 12 + k}
        path = scenario(d, f"s{k}.yaml", robots={"count": 6, "start": start})
        r = cli(*run(path, "--out", str(d / f"r{k}")))
        assert r.returncode == 0, r.stderr
        out[f"r{k}"] = d / f"r{k}"
    return out


def copy_result(results: dict[str, Path], d: Path, which: str = "r0") -> Path:
    target = d / "res"
    shutil.copytree(results[which], target)
    return target


def sweep_file(d: Path, **extra) -> str:
    base = scenario(d, "base.yaml")
    spec = {"base": base, "parameters": {"control.damping": [1.0, 2.0]}, **extra}
    (d / "sweep.yaml").write_text(yaml.safe_dump(spec))
    return str(d / "sweep.yaml")


def store_with_rows(path: Path, ids: list[str] | None = None, n: int = 40) -> None:
    """A store holding rows for `ids` (default: n made-up run ids)."""
    from swarm_pymunk.sweep import Store

    with Store(path) as store:
        for i, rid in enumerate(ids or [f"r{i:04d}" for i in range(n)]):
            store.put({"run_id": rid, "seed": i, "status": "completed", "x": "y" * 500})


# ---------------------------------------------------------------- the cases

Case = Callable[[Path], list[str] | tuple[list[str], dict[str, str]]]
Check = Callable[[Path], None] | None
EXPECT: dict[str, tuple[int, str, Check]] = {}
CASES: dict[str, Case] = {}


def case(name: str, code: int, fragment: str, check: Check = None):
    """Register a case: its setup function, exit code, error fragment, and check."""

    def register(setup: Case) -> Case:
        CASES[name] = setup
        EXPECT[name] = (code, fragment, check)
        return setup

    return register


# 3. writing outside its place ------------------------------------------------------------


@case("name-dotdot", 2, "name", lambda d: _nothing_escaped(d))
def _(d):
    return run(scenario(d), "--set", "name=../../escaped")


def _nothing_escaped(d: Path) -> None:
    assert not (d.parent / "escaped").exists() and not (d / "renders").exists()


@case("name-absolute", 2, "expected a safe name")
def _(d):
    return run(scenario(d), "--set", f"name={d / 'abs'}")


@case("name-in-file", 2, "name (line")
def _(d):
    return run(scenario(d, name="a b/c"))


@case("out-is-a-file", 2, "is a file")
def _(d):
    (d / "taken.txt").write_text("mine")
    return run(scenario(d), "--out", str(d / "taken.txt"))


def _foreign_untouched(d: Path) -> None:
    assert (d / "theirs" / "notes.txt").read_text() == "keep me"
    assert sorted(p.name for p in (d / "theirs").iterdir()) == ["notes.txt"]


@case("out-foreign-directory", 2, "not a result directory", _foreign_untouched)
def _(d):
    (d / "theirs").mkdir()
    (d / "theirs" / "notes.txt").write_text("keep me")
    return run(scenario(d), "--out", str(d / "theirs"))


def _replaced_whole(d: Path) -> None:
    res = d / "res"
    assert not (res / "video.gif").exists(), "a stale video of the earlier run is left"
    assert (res / "notes.txt").read_text() == "not the run's"
    manifest = json.loads((res / "manifest.json").read_text())
    assert manifest["status"] == "completed" and "video.gif" not in manifest["files"]
    assert {"trajectory.zarr", "trajectory.chunks.jsonl", "final.png", "metrics.png"} <= set(
        manifest["files"]
    )


@case("out-replaces-an-earlier-run", 0, "", _replaced_whole)
def _(d):
    path = scenario(d)
    first = cli("run", path, "--video", "gif", "--quiet", "--out", str(d / "res"))
    assert first.returncode == 0 and (d / "res" / "video.gif").is_file(), first.stderr
    (d / "res" / "notes.txt").write_text("not the run's")
    return run(path, "--out", str(d / "res"), "--set", "seed=3")


@case(
    "default-name-is-a-slug",
    0,
    "",
    lambda d: _exists(d / "renders/my-run-1-9e5b7b76/manifest.json"),
)
def _(d):
    data = {k: v for k, v in SMALL.items() if k != "name"}
    return run(scenario(d, "my run 1.yaml", text=yaml.safe_dump(data)))


def _exists(p: Path) -> None:
    assert p.is_file(), p


@case("shape-out-directory", 0, "", lambda d: _exists(d / "figures" / "shape.png"))
def _(d):
    return ["shape", scenario(d), "--out", str(d / "figures")]


# 4. input that hangs or explodes ---------------------------------------------------------


@case("alias-bomb", 2, "aliases are expanded")
def _(d):
    return run(scenario(d, text=yaml.safe_dump(SMALL) + bomb()))


@case("recursive-alias", 2, "inside its own anchor")
def _(d):
    return run(scenario(d, text=yaml.safe_dump(SMALL) + "loop: &x [1, *x]\n"))


@case("deep-nesting", 2, "nesting deeper than 64 levels")
def _(d):
    return run(scenario(d, text="robots: " + "[" * 200 + "]" * 200 + "\n"))


@case("deeper-nesting", 2, "nesting")
def _(d):
    return run(scenario(d, text="robots: " + "[" * 100_000 + "]" * 100_000 + "\n"))


@case("duplicate-key", 2, "duplicate key 'robots' (lines 1 and 4)")
def _(d):
    text = "robots: {count: 3, start: {kind: ring, radius: 5}}\nshape: {kind: circle, radius: 4}\n"
    return run(scenario(d, text=text + "seed: 1\nrobots: {count: 4}\n"))


@case("base-is-a-fifo", 2, "not a regular file")
def _(d):
    os.mkfifo(d / "pipe.yaml")
    return run(scenario(d, text="base: pipe.yaml\n"))


@case("base-is-a-device", 2, "not a regular file")
def _(d):
    return run(scenario(d, text="base: /dev/zero\n"))


@case("base-chain-too-long", 2, "more than 16 files chained")
def _(d):
    scenario(d, "b0.yaml")
    for k in range(1, 20):
        (d / f"b{k}.yaml").write_text(f"base: b{k - 1}.yaml\n")
    return run(str(d / "b19.yaml"))


@case("base-symlink-loop", 2, "cannot read")
def _(d):
    (d / "one.yaml").symlink_to(d / "two.yaml")
    (d / "two.yaml").symlink_to(d / "one.yaml")
    return run(scenario(d, text="base: one.yaml\n"))


@case("huge-file", 2, "input files are at most 8 MiB")
def _(d):
    return run(scenario(d, text=yaml.safe_dump(SMALL) + "#" * (9 * 2**20) + "\n"))


@case("set-value-alias-bomb", 2, "aliases are expanded")
def _(d):
    return run(scenario(d), "--set", f"robots.mass={flow_bomb()}")


@case("sweep-duplicate-key", 2, "duplicate key 'seeds'")
def _(d):
    path = sweep_file(d)
    Path(path).write_text(Path(path).read_text() + "seeds: 2\nseeds: 3\n")
    return ["sweep", path, "--quiet"]


@case("sweep-alias-bomb", 2, "aliases are expanded")
def _(d):
    path = sweep_file(d)
    Path(path).write_text(Path(path).read_text() + bomb())
    return ["sweep", path, "--quiet"]


# 5. memory guard and caps ------------------------------------------------------------------


@case("memory-long-run", 2, "record.every")
def _(d):
    return run(scenario(d, duration=1.0e7))


@case("memory-big-swarm", 2, "above the limit")
def _(d):
    # a run streams its frames to disk (issue 15): 1,000 robots × 3,600 s at 0.01 s fits in
    # 4G now; its buffer and read-back series (~100 MB) do not fit in 50M
    start = {"kind": "cluster", "spacing": 1.0}
    path = scenario(d, duration=3600.0, robots={"count": 1000, "start": start})
    return run(path, "--set", "record.every=0.01", "--memory-limit", "50M")


@case("disk-too-small", 2, "free there: record fewer frames (record.every")
def _(d):
    # 100,000 robots × 3,600 s at 0.01 s would write ~1.2 TB: refused before the run
    start = {"kind": "cluster", "spacing": 1.0}
    path = scenario(d, duration=3600.0, robots={"count": 100_000, "start": start})
    return run(path, "--set", "record.every=0.01")


@case("memory-limit-from-env", 2, "SWARM_PYMUNK_MEMORY_LIMIT=SIZE")
def _(d):
    return run(scenario(d)), {"SWARM_PYMUNK_MEMORY_LIMIT": "10K"}


@case("memory-flag-wins-over-env", 0, "")
def _(d):
    return run(scenario(d), "--memory-limit", "1G"), {"SWARM_PYMUNK_MEMORY_LIMIT": "10K"}


@case("coordinates-overflow", 2, "shape.points")
def _(d):
    points = [[0, 0], [1e300, 0], [1e300, 1e300]]
    return run(scenario(d, shape={"kind": "polygon", "points": points}))


@case("coordinates-huge", 2, "less than or equal to 1000000")
def _(d):
    points = [[0, 0], [1e9, 0], [1e9, 1e9], [0, 1e9]]
    return run(scenario(d, shape={"kind": "polygon", "points": points}))


@case("render-speed-tiny", 2, "render.speed")
def _(d):
    return ["run", scenario(d, render={"speed": 1e-6}), "--quiet"]


@case("video-too-long", 2, "at most 100,000")
def _(d):
    return ["run", scenario(d, duration=1.0e4, render={"speed": 0.01}), "--quiet"]


@case("render-size-huge", 2, "render.size")
def _(d):
    return run(scenario(d), "--set", "render.size=[100000, 100000]")


@case("render-fps-inf", 2, "--fps")
def _(d):
    return ["render", str(d), "--fps", "inf"]


@case("render-size-flag-huge", 2, "--size: expected 2 to 8192 pixels a side")
def _(d):
    return ["render", str(copy_result(RESULTS, d)), "--size", "100000x100000", "--quiet"]


@case("schedule-too-long", 2, "schedule")
def _(d):
    entry = {"at": 1.0, "shape": {"kind": "circle", "radius": 9}}
    return run(scenario(d, schedule=[entry] * 101))


@case("sweep-linspace-1e9-values", 2, "integer n from 1 to 100,000")
def _(d):
    return ["sweep", sweep_file(d, parameters={"control.damping": {"linspace": [0.1, 1, 10**9]}})]


@case("sweep-too-many-runs", 2, "the sweep would hold")
def _(d):
    grid = {"linspace": [0.5, 2.0, 100_000]}
    parameters = {"control.damping": grid, "control.shape_gain": grid}
    return ["sweep", sweep_file(d, parameters=parameters), "--quiet"]


@case("sweep-workers-beyond-memory", 2, "128 worker processes")
def _(d):
    """Each local worker is a process (about 190 MiB): 2 × 64 of them exceed 4 GiB."""
    seeds = {"seeds": 64}
    return ["sweep", sweep_file(d, **seeds), "--workers", "1000", "--memory-limit", "4G"]


@case("atlas-workers-beyond-memory", 2, "worker processes")
def _(d):
    return ["atlas", scenario(d), "--quick", "--workers", "1000", "--memory-limit", "2G"]


@case("sweep-runs-too-big", 2, "record.every")
def _(d):
    return ["sweep", sweep_file(d, duration=1.0e7), "--workers", "2", "--quiet"]


@case("sweep-out-is-a-file", 2, "is a file")
def _(d):
    (d / "taken").write_text("mine")
    return ["sweep", sweep_file(d), "--out", str(d / "taken"), "--quiet"]


@case("image-too-many-pixels", 2, "pixels")
def _(d):
    from PIL import Image

    img = Image.new("L", (5000, 4000), 255)
    img.paste(0, (1000, 1000, 4000, 3000))
    img.save(d / "big.png")
    shape = {"kind": "image", "path": "big.png", "height": 10.0}
    return ["check", scenario(d, shape=shape)]


# 6. the CLI side of crashes -----------------------------------------------------------------


@case("max-speed-1e308", 2, "physics.max_speed")
def _(d):
    return run(scenario(d), "--set", "physics.max_speed=1e308")


@case("iterations-huge", 2, "physics.iterations")
def _(d):
    return run(scenario(d), "--set", "physics.iterations=100000000000")


@case("exponent-huge", 2, "control.interactions.0.exponent")
def _(d):
    return run(scenario(d), "--set", "control.interactions.0.exponent=1000")


@case("superellipse-exponent-huge", 2, "shape.exponent")
def _(d):
    return run(scenario(d, shape={"kind": "superellipse", "exponent": 1000}))


@case("radius-underflow", 2, "robots.radius: expected values > 1e-06")
def _(d):
    return run(scenario(d), "--set", "robots.radius=1e-300")


@case("kick-speed-huge", 2, "events.0.speed")
def _(d):
    return run(scenario(d, events=[{"kind": "kick", "at": 0.0, "speed": 1e308}]))


@case("start-jitter-overflow", 2, "robots.start.jitter")
def _(d):
    return run(scenario(d), "--set", "robots.start={kind: ring, radius: 12, jitter: 1e300}")


@case("control-period-beyond-the-run", 2, "control.period: expected at most duration")
def _(d):
    return run(scenario(d), "--set", "control.period=1e9")


@case("dt-underflow", 2, "physics.dt")
def _(d):
    return run(scenario(d), "--set", "physics.dt=1e-300")


@case("duration-beyond-the-cap", 2, "duration")
def _(d):
    return run(scenario(d), "--set", "duration=1e300")


def _first_and_last_frame(d: Path) -> None:
    from swarm_pymunk import Result

    result = Result.load(d / "out")
    assert result.status == "completed"
    assert result.times[0] == 0.0 and result.times[-1] == pytest.approx(SMALL["duration"])
    assert len(result.times) == 2


@case("record-every-beyond-the-run", 0, "", _first_and_last_frame)
def _(d):
    """A frame interval longer than the run keeps the first and the last frame."""
    return run(scenario(d), "--set", "record.every=1e9", "--out", str(d / "out"))


@case("mass-beyond-the-magnitude-cap", 2, "robots.mass")
def _(d):
    return run(scenario(d), "--set", "robots.mass=1e308")


@case("damping-beyond-the-magnitude-cap", 2, "control.damping")
def _(d):
    return run(scenario(d), "--set", "control.damping=1e308")


@case("self-noise-beyond-the-magnitude-cap", 2, "sensing.self_noise_std")
def _(d):
    return run(scenario(d), "--set", "sensing.self_noise_std=1e308")


@case("radius-beyond-the-coordinate-cap", 2, "robots.radius")
def _(d):
    return run(scenario(d), "--set", "robots.radius={mean: 1e7, spread: 0}")


def _failed_with_reason(d: Path) -> None:
    manifest = json.loads((d / "out" / "manifest.json").read_text())
    assert manifest["status"] == "failed" and "blow-up" in manifest["reason"]


@case("finite-but-unstable-damping-fails-in-one-line", 1, "blow-up", _failed_with_reason)
def _(d):
    """c dt = 1e10: the explicit damping term explodes; numpy's overflow warnings stay quiet."""
    ideal = ("--set", "physics.collisions=false")  # no actuator limit absorbs it
    return run(scenario(d), *ideal, "--set", "control.damping=1e12", "--out", str(d / "out"))


@case("environment-error-one-line", 1, "error:")
def _(d):
    return run(scenario(d), "--out", "/proc/swarm-pymunk-test/out")


@case("bad-flag", 2, "unrecognized arguments: --frobnicate")
def _(d):
    return run(scenario(d), "--frobnicate")


@case("sweep-workers-zero", 2, "--workers: expected a positive integer")
def _(d):
    return ["sweep", sweep_file(d), "--workers", "0"]


@case("sweep-scheduler-without-port", 2, "--scheduler: expected 'local' or a scheduler address")
def _(d):
    return ["sweep", sweep_file(d), "--scheduler", "bogus"]


@case("atlas-scheduler-bad-port", 2, "--scheduler: expected 'local' or a scheduler address")
def _(d):
    return ["atlas", scenario(d), "--quick", "--scheduler", "tcp://127.0.0.1:99999"]


@case("atlas-given-a-sweep-file", 2, "this is a sweep, run it with 'swarm-pymunk sweep")
def _(d):
    return ["atlas", sweep_file(d), "--quick"]


@case("sweep-given-a-scenario", 2, "this is a scenario file: run it with 'swarm-pymunk run'")
def _(d):
    return ["sweep", scenario(d)]


# 8. damaged inputs to render and sweeps ----------------------------------------------------


def _chunk(r: Path) -> Path:
    return r / "trajectory.zarr" / "positions" / "0.0.0"


def _flip_byte(path: Path) -> None:
    data = bytearray(path.read_bytes())
    data[len(data) // 2] ^= 0xFF
    path.write_bytes(bytes(data))


def _swap_store(src: Path, r: Path) -> None:
    shutil.rmtree(r / "trajectory.zarr")
    shutil.copytree(src / "trajectory.zarr", r / "trajectory.zarr")
    shutil.copy(src / "trajectory.chunks.jsonl", r / "trajectory.chunks.jsonl")


def _killed_early(r: Path) -> None:
    """A run killed after mark_running, before its store had a chunk (nor a ledger)."""
    shutil.rmtree(r / "trajectory.zarr")
    (r / "trajectory.chunks.jsonl").unlink()
    manifest = json.loads((r / "manifest.json").read_text())
    (r / "manifest.json").write_text(json.dumps({**manifest, "status": "running"}))


def _damaged(name: str, fragment: str, damage: Callable[[Path], None]) -> None:
    def setup(d: Path) -> list[str]:
        res = copy_result(RESULTS, d)
        damage(res)
        return ["render", str(res), "--quiet"]

    case(name, 2, fragment)(setup)


_damaged("render-without-metrics", "metrics.json: missing", lambda r: (r / "metrics.json").unlink())
_damaged(
    "render-truncated-trajectory",
    "positions/0.0.0: does not match trajectory.chunks.jsonl (size",
    lambda r: os.truncate(_chunk(r), _chunk(r).stat().st_size // 2),
)
_damaged(
    "render-chunk-damaged",
    "positions/0.0.0: does not match trajectory.chunks.jsonl (sha256 differs",
    lambda r: _flip_byte(_chunk(r)),
)
_damaged(
    "render-chunk-from-another-run",
    "positions/0.0.0: does not match trajectory.chunks.jsonl",
    lambda r: shutil.copy(_chunk(RESULTS["r1"]), _chunk(r)),
)
_damaged(
    "render-two-runs-mixed",
    "trajectory.chunks.jsonl: does not match manifest.json",
    lambda r: _swap_store(RESULTS["r1"], r),
)
_damaged(
    "render-killed-before-first-chunk",
    "the run did not finish (status 'running')",
    lambda r: _killed_early(r),
)


def _fifo_instead_of(path: Path) -> None:
    """Replace a file by a FIFO: opening it for reading would wait for a writer forever."""
    path.unlink()
    os.mkfifo(path)


_damaged(
    "render-manifest-is-a-fifo",
    "manifest.json: cannot read: not a regular file",
    lambda r: _fifo_instead_of(r / "manifest.json"),
)
_damaged(
    "render-scenario-is-a-fifo",
    "scenario.yaml: not a regular file",
    lambda r: _fifo_instead_of(r / "scenario.yaml"),
)
_damaged(
    "render-ledger-is-a-fifo",
    "trajectory.chunks.jsonl: not a regular file",
    lambda r: _fifo_instead_of(r / "trajectory.chunks.jsonl"),
)
_damaged(
    "render-chunk-is-a-fifo",
    "positions/0.0.0: does not match trajectory.chunks.jsonl (size 0",
    lambda r: _fifo_instead_of(_chunk(r)),
)


@case("run-into-a-directory-whose-manifest-is-a-fifo", 2, "not a result directory")
def _(d):
    (d / "out").mkdir()
    os.mkfifo(d / "out" / "manifest.json")
    return run(scenario(d), "--out", str(d / "out"))


_damaged(
    "render-manifest-of-0.1",
    "lists no files",
    lambda r: (r / "manifest.json").write_text(
        json.dumps({"package": "swarm_pymunk", "status": "completed"})
    ),
)


@case("render-not-a-result-directory", 2, "not a result directory (no manifest.json)")
def _(d):
    (d / "empty").mkdir()
    return ["render", str(d / "empty")]


def _store_untouched(d: Path) -> None:
    assert (d / "out" / "results.sqlite").read_bytes() == (d / "original.sqlite").read_bytes()


@case("sweep-garbage-store", 2, "results.sqlite: not a readable results store", _store_untouched)
def _(d):
    (d / "out").mkdir()
    (d / "out" / "results.sqlite").write_bytes(b"this is not sqlite " * 500)
    shutil.copy(d / "out" / "results.sqlite", d / "original.sqlite")
    return ["sweep", sweep_file(d), "--out", str(d / "out"), "--quiet"]


@case("sweep-truncated-store", 2, "results.sqlite", _store_untouched)
def _(d):
    (d / "out").mkdir()
    store_with_rows(d / "out" / "results.sqlite")
    path = d / "out" / "results.sqlite"
    os.truncate(path, path.stat().st_size // 2)
    shutil.copy(path, d / "original.sqlite")
    return ["sweep", sweep_file(d), "--out", str(d / "out"), "--quiet"]


@case("sweep-row-broken-json", 2, "is not JSON")
def _(d):
    from swarm_pymunk.sweep import expand

    (d / "out").mkdir()
    path = sweep_file(d)
    ids = [r.run_id for r in expand(path)]  # the rows this sweep reads back
    store_with_rows(d / "out" / "results.sqlite", ids)
    db = sqlite3.connect(d / "out" / "results.sqlite")
    db.execute("UPDATE runs SET row = '{broken' WHERE run_id = ?", (ids[1],))
    db.commit()
    db.close()
    return ["sweep", path, "--out", str(d / "out"), "--quiet"]


# 9. silent substitutions -------------------------------------------------------------------


@case("glyph-missing-everywhere", 2, "has no glyph for '字' (U+5B57)")
def _(d):
    return ["check", scenario(d, shape={"kind": "text", "text": "A字", "height": 8.0})]


GLYPH = _glyph_only_elsewhere()


def _suggestion_works(d: Path) -> None:
    r = RUNS["glyph-suggests-a-font"][0]
    font = one_error_line(r).split("use shape.font: ")[1].split(" (or")[0].strip("'")
    shape = {"kind": "text", "text": GLYPH, "height": 8.0, "font": font}
    again = cli("check", scenario(d, "again.yaml", shape=shape))
    assert again.returncode == 0, again.stderr


@case("glyph-suggests-a-font", 2, "use shape.font:", _suggestion_works)
def _(d):
    return ["check", scenario(d, shape={"kind": "text", "text": GLYPH, "height": 8.0})]


@case("font-file-garbage", 2, "shape.font: cannot read font file")
def _(d):
    (d / "junk.ttf").write_bytes(bytes(range(256)) * 20)
    return [
        "check",
        scenario(d, shape={"kind": "text", "text": "A", "height": 8, "font": "junk.ttf"}),
    ]


@case("font-file-is-a-fifo", 2, "shape.font: font file")
def _(d):
    os.mkfifo(d / "font.ttf")  # opening it would wait for a writer forever
    shape = {"kind": "text", "text": "A", "height": 8, "font": "font.ttf"}
    return ["check", scenario(d, shape=shape)]


@case("image-is-a-fifo", 2, "shape.path: image")
def _(d):
    os.mkfifo(d / "mask.png")
    return ["check", scenario(d, shape={"kind": "image", "path": "mask.png", "height": 8})]


@case("image-is-a-device", 2, "not a regular file (a device, FIFO or socket)")
def _(d):
    return run(scenario(d, shape={"kind": "image", "path": "/dev/zero", "height": 8}))


@case("image-is-a-directory", 2, "not a regular file (a directory)")
def _(d):
    (d / "mask.png").mkdir()
    return run(scenario(d, shape={"kind": "image", "path": "mask.png", "height": 8}))


@case("text-too-long", 2, "should have at most 1000 characters")
def _(d):
    return ["check", scenario(d, shape={"kind": "text", "text": "W" * 5000, "height": 8})]


@case("duration-true", 2, "duration (line")
def _(d):
    return run(scenario(d, duration=True))


@case("duration-string", 2, "duration (line")
def _(d):
    return run(scenario(d, duration="10"))


@case("collisions-one", 2, "physics.collisions")
def _(d):
    return run(scenario(d, physics={"collisions": 1}))


@case("seed-string", 2, "seed (line")
def _(d):
    return run(scenario(d, seed="7"))


# ---------------------------------------------------------------- running them

RESULTS: dict[str, Path] = {}
RUNS: dict[str, tuple] = {}


@pytest.fixture(scope="module")
def runs(results, tmp_path_factory):
    RESULTS.update(results)
    RUNS.update(cli_batch(tmp_path_factory, CASES))
    return RUNS


@pytest.mark.parametrize("name", sorted(CASES))
def test_hostile_input_gets_one_clear_answer(runs, name):
    r, d = runs[name]
    code, fragment, check = EXPECT[name]
    assert r.returncode == code, (r.returncode, r.stdout, r.stderr)
    if code:
        line = one_error_line(r)
        assert line.startswith("error: "), line
        assert fragment in line, line
    else:
        assert "Traceback" not in r.stderr, r.stderr
    if check is not None:
        check(d)


def test_debug_shows_the_traceback(tmp_path):
    r = cli(*run(scenario(tmp_path), "--out", "/proc/swarm-pymunk-test/out", "--debug"))
    assert r.returncode == 1
    assert "Traceback" in r.stderr and r.stderr.rstrip().splitlines()[-1].startswith("error: ")


def test_there_are_at_least_30_cases():
    assert len(CASES) >= 30


def test_every_warning_is_one_line(capsys):
    """Warnings from numpy or a library inside a command print as one `warning:` line."""
    import warnings

    from swarm_pymunk.cli import _one_line_warnings

    with _one_line_warnings():
        warnings.warn("overflow\nencountered", RuntimeWarning, stacklevel=1)
    lines = capsys.readouterr().err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("warning: overflow encountered (RuntimeWarning")
