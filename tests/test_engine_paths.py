"""The engine's two paths are one behaviour: the direct path (loads and stores at the cpBody
offsets) and `pymunk.batch` give bit-identical runs, and a layout that differs falls back.

Every shipped scenario runs on both paths (the default run is the golden's, shared with
`test_regression_scenarios.py` in one session); then the hazards of writing Chipmunk's
memory directly, each on both paths: removal mid-run with a forced garbage collection,
collision callbacks and the contact-depth read, sleeping bodies (a store wakes none; the
path wakes them as pymunk's setters do); and a self-test that fails (a wrong offset, an
unchecked pymunk version) must fall back with one warning and change no result.
"""

from __future__ import annotations

import gc
import os
import subprocess
import sys
import warnings

import numpy as np
import pytest
from conftest import SCENARIO_FILES, SCENARIOS

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.engine import direct
from swarm_pymunk.engine.bodies import Bodies, Disc, Physics
from swarm_pymunk.engine.world import World

ARRAYS = ("times", "positions", "velocities", "forces", "alive", "headings")


def assert_same_run(a, b) -> None:
    """Two Results with bit-identical frames, series and metrics."""
    assert (a.status, a.reason) == (b.status, b.reason)
    for name in ARRAYS:
        assert same(getattr(a, name), getattr(b, name)), name
    assert a.series.keys() == b.series.keys()
    for key in a.series:
        assert same(a.series[key], b.series[key]), key
    assert a.metrics.keys() == b.metrics.keys()
    for key, value in a.metrics.items():
        assert key == "wall_time" or same(value, b.metrics[key]), key  # the clock's, not the run's


def same(x, y) -> bool:
    """Equal bit for bit as numbers (NaN equal to NaN), or equal as anything else."""
    if x is None or y is None:
        return x is None and y is None
    ax, ay = np.asarray(x), np.asarray(y)
    if ax.dtype.kind in "fc" and ay.dtype.kind in "fc":
        return np.array_equal(ax, ay, equal_nan=True)
    return bool(x == y) if ax.dtype.kind == "O" else np.array_equal(ax, ay)


def default_path() -> str:
    """The path a world takes without being told (the self-test's choice, or the env var)."""
    chosen, _ = direct.choose()
    return "direct" if chosen else "batch"


def other_path() -> str:
    return "batch" if default_path() == "direct" else "direct"


@pytest.fixture(autouse=True)
def _fresh_warnings():
    direct._warn_once.cache_clear()
    yield
    direct._warn_once.cache_clear()


def test_the_self_test_passes_on_the_pinned_pymunk():
    """pyproject pins pymunk to the versions of LAYOUTS_SEEN: there the direct path runs."""
    assert direct._probe(direct._offsets_now(), *_versions()) is None
    assert direct.choose("direct") == (True, None)
    assert direct.choose("batch") == (False, None)


def _versions() -> tuple[str, str]:
    import pymunk

    return pymunk.version, pymunk.chipmunk_version


@pytest.mark.parametrize("rel", sorted(SCENARIO_FILES))
def test_every_scenario_is_bit_identical_on_both_paths(rel, run_scenario, monkeypatch):
    overrides = {"duration": SCENARIO_FILES[rel]} if SCENARIO_FILES[rel] is not None else None
    usual = run_scenario(SCENARIOS / rel, overrides)  # the golden's run, on the default path
    monkeypatch.setenv(direct.ENV, other_path())
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the scenario's own warnings, said by the usual run
        other = simulate(load_scenario(SCENARIOS / rel, overrides))
    assert_same_run(usual, other)


# ---------------------------------------------------------------- the hazards, world level


def crowd(n: int = 12, turns: bool = False, spacing: float = 0.55) -> Bodies:
    """n discs of radius 0.3 m in a row closer than their diameter apart (they collide)."""
    xy = np.stack([np.arange(n) * spacing, 0.01 * np.arange(n) ** 2], axis=1)
    ones = np.ones(n)
    return Bodies(
        positions=xy,
        headings=0.1 * np.arange(n),
        radii=0.3 * ones,
        masses=ones,
        inertias=0.045 * ones if turns else None,
        frictions=0.5 * ones,
        elasticities=0.0 * ones,
    )


PHYSICS = Physics(dt=0.01, iterations=10, ground_drag=0.5, collision_slop=0.001, collisions=True)
WALL = [Disc((3.0, -0.85), 0.6, 0.5, 0.0)]  # the robots near x = 3 press on it


def drive(world: World, steps: int, turns: bool, remove_at: int | None = None):
    """Push the robots toward x = 3 for `steps` steps; the poses, contacts and depths seen."""
    n = world.n
    q, v, theta, omega = np.zeros((n, 2)), np.zeros((n, 2)), np.zeros(n), np.zeros(n)
    trace, depths = [], []
    for step in range(steps):
        world.read_pose(q, v, theta, omega)
        trace.append(np.concatenate([q.ravel(), v.ravel(), theta, omega]))
        force = np.stack([3.0 - q[:, 0], -0.5 * q[:, 1]], axis=1) - 0.2 * v
        if turns:
            world.write_wrench(force, 0.05 * np.sin(theta))
        else:
            world.write_forces(force)
        if step == remove_at:
            world.remove(np.array([1, 4, 7]))
            gc.collect()  # the removed bodies' memory would be reused if anything freed it
        world.step()
        depths.append(world.contact_depth())
    return np.array(trace), dict(world.contacts), np.array(depths)


@pytest.mark.parametrize("turns", [False, True])
def test_removal_contacts_and_depth_are_the_same_on_both_paths(turns):
    runs = {}
    for path in ("direct", "batch"):
        world = World(crowd(turns=turns), WALL, PHYSICS, engine_path=path)
        assert (world._direct is not None) == (path == "direct")
        runs[path] = drive(world, 300, turns, remove_at=120)
    (ta, ca, da), (tb, cb, db) = runs["direct"], runs["batch"]
    assert np.array_equal(ta, tb)
    assert ca == cb and ca["robot_robot"] > 0 and ca["robot_obstacle"] > 0
    assert np.array_equal(da, db) and da.max() > 0
    n = 12
    removed_q = ta[121:, [2, 3]]  # robot 1's x, y after its removal: left as they were
    assert np.all(removed_q == removed_q[0])
    assert not np.all(ta[121:, 0] == ta[121, 0])  # robot 0 still moves
    assert ta.shape == (300, 6 * n)


def test_removal_by_an_event_with_a_garbage_collection_is_the_same_on_both_paths(monkeypatch):
    """failures.yaml removes robots at 60 s; a collection right after changes nothing."""
    remove = World.remove

    def remove_and_collect(self, robots):
        remove(self, robots)
        gc.collect()

    monkeypatch.setattr(World, "remove", remove_and_collect)
    sc = load_scenario(SCENARIOS / "physics/failures.yaml", {"duration": 62.0})
    runs = {}
    for path in ("direct", "batch"):
        monkeypatch.setenv(direct.ENV, path)
        runs[path] = simulate(sc)
    assert not runs["direct"].alive[-1].all()
    assert_same_run(runs["direct"], runs["batch"])


def test_removed_bodies_are_not_written():
    """After removal the address array holds 0 for them: a write reaches only the living."""
    world = World(crowd(), [], PHYSICS, engine_path="direct")
    world.remove(np.array([2, 5]))
    gc.collect()
    assert world._direct.addrs[[2, 5]].tolist() == [0, 0]
    assert np.all(world._direct.addrs[[0, 1, 3, 4]] != 0)
    world.write_forces(np.full((world.n, 2), 7.0))
    assert tuple(world.bodies[2].force) == (0.0, 0.0)
    assert tuple(world.bodies[0].force) == (7.0, 7.0)


def write_through_api(world: World, force: np.ndarray) -> None:
    """The reference write: pymunk's public setter, body by body (it wakes a sleeper)."""
    for body, f in zip(world.bodies, force.tolist(), strict=True):
        body.force = tuple(f)


@pytest.mark.parametrize("n", [1, 6])
def test_sleeping_bodies_wake_on_a_write_as_with_pymunks_setter(n):
    """Scenarios never let bodies sleep, but a write must wake a sleeper as the setter does.

    With several sleeping bodies, `pymunk.batch` walks Chipmunk's sleeping components, not
    the robot order its records assume, so only one sleeper is compared on that path.
    """
    force = np.tile([2.0, 1.0], (n, 1)) * np.arange(1, n + 1)[:, None]
    runs = {}
    for path in ("direct", "batch", "api") if n == 1 else ("direct", "api"):
        world = World(crowd(n, spacing=1.0), [], PHYSICS, engine_path=path.replace("api", "batch"))
        world.space.sleep_time_threshold = 0.05
        world.write_velocities(np.zeros((n, 2)))
        for _ in range(40):
            world.step()
        assert all(b.is_sleeping for b in world.bodies)
        write_through_api(world, force) if path == "api" else world.write_forces(force)
        awake = [not b.is_sleeping for b in world.bodies]
        world.step()
        q, v = np.zeros((n, 2)), np.zeros((n, 2))
        world.read_state(q, v)
        runs[path] = (awake, q, v)
    for path, (awake, q, v) in runs.items():
        assert awake == [True] * n, path
        assert np.array_equal(q, runs["api"][1]) and np.array_equal(v, runs["api"][2]), path
    assert np.all(runs["direct"][2] > 0)


# ---------------------------------------------------------------- a layout that differs


def test_a_wrong_offset_falls_back_with_one_warning_and_the_same_run(monkeypatch):
    monkeypatch.setitem(direct.OFFSETS, "velocity", 88)
    monkeypatch.delenv(direct.ENV, raising=False)
    sc = load_scenario(SCENARIOS / "physics/failures.yaml", {"duration": 61.0})
    with pytest.warns(direct.EngineWarning, match="cpBody.velocity is not at byte 88") as seen:
        fallen = simulate(sc)
    assert len([w for w in seen if w.category is direct.EngineWarning]) == 1
    with pytest.raises(RuntimeError, match="velocity is not at byte 88"):
        direct.choose("direct")
    monkeypatch.undo()
    monkeypatch.setenv(direct.ENV, "direct")
    assert_same_run(fallen, simulate(sc))
    assert not fallen.alive[-1].all()  # the removal at 60 s happened on both


def test_an_offset_beyond_the_struct_is_never_read(monkeypatch):
    monkeypatch.setitem(direct.OFFSETS, "torque", 4096)
    monkeypatch.delenv(direct.ENV, raising=False)
    with pytest.warns(direct.EngineWarning, match="cpBody.torque at byte 4096 is outside"):
        world = World(crowd(), [], PHYSICS)
    assert world._direct is None


def test_a_bad_engine_variable_is_one_line_naming_it(tmp_path):
    env = {**os.environ, direct.ENV: "fast"}
    args = ["run", str(SCENARIOS / "physics/wall.yaml"), "--set", "duration=1", "--quiet"]
    done = subprocess.run(
        [sys.executable, "-m", "swarm_pymunk", *args, "--video", "none", "--out", str(tmp_path)],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert done.returncode == 2
    assert (
        done.stderr.strip()
        .splitlines()[-1]
        .endswith("SWARM_PYMUNK_ENGINE = 'fast': expected 'direct' or 'batch' (or unset)")
    )
    assert "Traceback" not in done.stderr


def test_an_unchecked_pymunk_version_falls_back(monkeypatch):
    monkeypatch.setattr(direct.pymunk, "version", "7.9.0")
    monkeypatch.delenv(direct.ENV, raising=False)
    with pytest.warns(direct.EngineWarning, match="pymunk 7.9.0 .* not a version"):
        world = World(crowd(), [], PHYSICS)
    assert world._direct is None


def test_the_command_says_the_fallback_in_one_warning_line(tmp_path):
    """Through the command: a wrong offset gives one `warning:` line and a completed run."""
    code = (
        "import sys; from swarm_pymunk.engine import direct; "
        "direct.OFFSETS['force'] = 104; from swarm_pymunk.cli import main; "
        "sys.exit(main(sys.argv[1:]))"
    )
    env = {k: v for k, v in os.environ.items() if k != direct.ENV}
    scenario = str(SCENARIOS / "physics/wall.yaml")
    args = ["run", scenario, "--set", "duration=2", "--video", "none", "--quiet", "--out"]
    done = subprocess.run(
        [sys.executable, "-c", code, *args, str(tmp_path / "out")],
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )
    assert done.returncode == 0, done.stderr
    lines = [line for line in done.stderr.splitlines() if "pymunk.batch" in line]
    assert len(lines) == 1 and lines[0].startswith("warning: ")
    assert "cpBody.force is not at byte 104" in lines[0]
