"""The pytest plugin (swarm_pymunk.testing.plugin), driven through pytester inner sessions."""

from __future__ import annotations

import json
import textwrap
from importlib.metadata import entry_points

import numpy as np
import pytest
import yaml

# pytester restores sys.modules after each test that uses it; some extension modules
# (numpy.fft via scipy, numba's parts) cannot be imported twice in one process. Import the
# engine here, once, so that inner sessions find it already loaded.
import swarm_pymunk.run.sim  # noqa: F401

pytest_plugins = ["pytester"]

PLUGIN = "swarm_pymunk.testing.plugin"


def plugin_args() -> list[str]:
    """Arguments of an inner session: `-p` for the plugin unless its entry point loads it.

    Passing `-p` when the entry point is installed would register the module twice
    (under two names), which pluggy refuses. The hypothesis plugin is left out for speed
    (it re-imports hypothesis, assertion-rewritten, in every in-process session).
    """
    installed = any(ep.value == PLUGIN for ep in entry_points(group="pytest11"))
    extra = ["-p", "no:cacheprovider", "-p", "no:hypothesispytest"]
    extra += ["-W", "ignore::pytest.PytestAssertRewriteWarning"]
    return extra if installed else ["-p", PLUGIN, *extra]


# The inner test builds a Result directly from positions.json (no simulation): 8 robots on
# the circle of radius 5; the metrics are fixed so that only what a test changes differs.
INNER = textwrap.dedent(
    """
    import json
    from pathlib import Path

    import numpy as np
    from swarm_pymunk import Result, load_scenario

    HERE = Path(__file__).parent

    def make_result():
        data = json.loads((HERE / "positions.json").read_text())
        final = np.asarray(data["final"], dtype=float)
        n = len(final)
        th = 2 * np.pi * np.arange(n) / n
        start = 5.0 * np.column_stack([np.cos(th), np.sin(th)])
        scenario = load_scenario({
            "name": "inner",
            "duration": 1.0,
            "robots": {"count": n, "start": {"kind": "positions", "xy": start.tolist()}},
            "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 5.0},
        })
        return Result(
            scenario=scenario,
            times=np.array([0.0, 1.0]),
            positions=np.stack([start, final]),
            velocities=np.zeros((2, n, 2), np.float32),
            forces=np.zeros((2, n, 2), np.float32),
            alive=np.ones((2, n), bool),
            edges=np.zeros((0, 2), np.int64),
            metrics=data["metrics"],
        )

    def test_formation(formation_regression):
        formation_regression.check(make_result())
    """
)

METRICS = {
    "boundary_error_max": 0.001,
    "min_separation": 3.8268343,
    "contacts": 100,
    "converged_time": None,
    "wall_time": 1.5,
}


def circle(n: int = 8, radius: float = 5.0) -> np.ndarray:
    th = 2 * np.pi * np.arange(n) / n
    return radius * np.column_stack([np.cos(th), np.sin(th)]) + 1e-3 * np.arange(n)[:, None]


@pytest.fixture
def inner(pytester: pytest.Pytester):
    """A pytester dir with the inner test; returns (write(final, metrics), run(*args))."""
    pytester.makepyfile(test_form=INNER)

    def write(final: np.ndarray, metrics: dict | None = None) -> None:
        data = {"final": np.asarray(final).tolist(), "metrics": metrics or METRICS}
        (pytester.path / "positions.json").write_text(json.dumps(data))

    def run(*args: str) -> pytest.RunResult:
        return pytester.runpytest(*plugin_args(), *args)

    return write, run


def golden_of(pytester: pytest.Pytester):
    return pytester.path / "test_form" / "test_formation.yml"


# ---------------------------------------------------------------- the golden life cycle


def test_missing_golden_is_written_and_fails_once_then_passes(pytester, inner):
    write, run = inner
    write(circle())
    first = run()
    first.assert_outcomes(failed=1)
    first.stdout.fnmatch_lines(["*File not found in data directory, created:*"])
    golden = golden_of(pytester)
    assert golden.is_file()
    data = yaml.safe_load(golden.read_text())
    assert data["robots"] == 8 and data["status"] == "completed" and data["removed"] == []
    assert np.allclose(data["positions"], circle(), atol=5e-7)
    assert "wall_time" not in data["metrics"]  # machine-dependent: never stored
    assert data["metrics"]["contacts"] == 100
    assert golden.read_text().startswith("# swarm_pymunk formation golden")
    assert "# Regenerate: pytest test_form.py --force-regen" in golden.read_text()
    run().assert_outcomes(passed=1)


def test_perturbed_formation_fails_naming_displacement_and_robot(pytester, inner):
    write, run = inner
    write(circle())
    run()
    before = golden_of(pytester).read_text()
    moved = circle()
    moved[3] += [0.03, 0.04]
    write(moved)
    res = run()
    res.assert_outcomes(failed=1)
    out = res.stdout.str()
    assert "max displacement 0.05 m > tolerance 1e-06 m" in out
    assert "1 of 8 robots moved" in out
    assert f"robot 3 at ({moved[3, 0]:.6f}, {moved[3, 1]:.6f})" in out
    assert "displacement 0.05 m" in out
    assert "obtained:" in out and "--force-regen" in out
    assert golden_of(pytester).read_text() == before  # a failure never rewrites the golden


def test_small_change_within_tolerance_passes(pytester, inner):
    write, run = inner
    write(circle())
    run()
    write(circle() + 4e-7)  # below the default 1e-6 m
    run().assert_outcomes(passed=1)


def test_relabelled_robots_still_match(pytester, inner):
    write, run = inner
    write(circle())
    run()
    perm = np.random.default_rng(1).permutation(8)
    assert not np.array_equal(perm, np.arange(8))
    write(circle()[perm])
    run().assert_outcomes(passed=1)


def test_metric_change_fails_naming_the_metric(pytester, inner):
    write, run = inner
    write(circle())
    run()
    write(circle(), dict(METRICS, boundary_error_max=0.002, contacts=103, wall_time=99.0))
    res = run()
    res.assert_outcomes(failed=1)
    res.stdout.fnmatch_lines(["*metric boundary_error_max: obtained 0.002, golden 0.001*"])
    out = res.stdout.str()
    assert "contacts" not in out  # 103 vs 100 is within the 5 % relative tolerance
    assert "wall_time" not in out  # never compared


def test_force_regen_rewrites_and_fails_then_passes(pytester, inner):
    write, run = inner
    write(circle())
    run()
    golden = golden_of(pytester)
    same = golden.read_text()
    # a matching golden is left alone and the test passes, as in pytest-regressions
    run("--force-regen").assert_outcomes(passed=1)
    assert golden.read_text() == same
    moved = circle() * 1.01
    write(moved)
    res = run("--force-regen")
    res.assert_outcomes(failed=1)
    res.stdout.fnmatch_lines(["*Files differ and --force-regen set, regenerating file at:*"])
    assert np.allclose(yaml.safe_load(golden.read_text())["positions"], moved, atol=5e-7)
    run().assert_outcomes(passed=1)


@pytest.mark.parametrize(
    "damage, reason",
    [
        ("positions: [[0, 0\n", "damaged golden (not YAML at line"),
        ("- just a list\n", "not a formation golden (a YAML list)"),
        ("format: 1\npositions: [[0, x]]\n", "`positions` is not a list of [x, y] numbers"),
        ("format: 1\nmetrics: 3\npositions: []\n", "`metrics` is not a mapping"),
    ],
    ids=["not-yaml", "not-a-mapping", "bad-positions", "bad-metrics"],
)
def test_damaged_golden_fails_in_one_line_and_regenerates(pytester, inner, damage, reason):
    write, run = inner
    write(circle())
    run()
    golden = golden_of(pytester)
    golden.write_text(damage)
    res = run()
    res.assert_outcomes(failed=1)
    literal = reason.replace("[", "[[]")  # fnmatch: a bracket opens a character class
    res.stdout.fnmatch_lines([f"*test_formation.yml: *{literal}*fix it, or rewrite it with *"])
    assert "During handling" not in res.stdout.str()
    regen = run("--force-regen")
    regen.assert_outcomes(failed=1)
    regen.stdout.fnmatch_lines(["*--force-regen set, regenerated it"])
    run().assert_outcomes(passed=1)


def test_regen_all_rewrites_and_passes(pytester, inner):
    write, run = inner
    write(circle())
    run()
    moved = circle() + [1.0, 0.0]
    write(moved)
    run("--regen-all").assert_outcomes(passed=1)
    assert np.allclose(yaml.safe_load(golden_of(pytester).read_text())["positions"], moved)


def test_options_work_without_pytest_regressions(pytester, inner):
    """With pytest-regressions disabled, the plugin adds --force-regen itself."""
    write, run = inner
    write(circle())
    run("-p", "no:regressions")
    write(circle() * 1.01)
    res = run("-p", "no:regressions", "--force-regen")
    res.assert_outcomes(failed=1)
    res.stdout.fnmatch_lines(["*Files differ and --force-regen set*"])
    run("-p", "no:regressions").assert_outcomes(passed=1)


def test_basename_and_tolerance_arguments(pytester):
    pytester.makepyfile(
        test_named=INNER.replace(
            "formation_regression.check(make_result())",
            "r = make_result()\n"
            "    formation_regression.check(r, basename='custom', tolerance=0.1)",
        )
    )
    (pytester.path / "positions.json").write_text(
        json.dumps({"final": circle().tolist(), "metrics": METRICS})
    )
    args = [*plugin_args()]
    pytester.runpytest(*args).assert_outcomes(failed=1)
    assert (pytester.path / "test_named" / "custom.yml").is_file()
    (pytester.path / "positions.json").write_text(
        json.dumps({"final": (circle() + 0.05).tolist(), "metrics": METRICS})
    )
    pytester.runpytest(*args).assert_outcomes(passed=1)  # 0.07 m < tolerance 0.1 m


# ---------------------------------------------------------------- compare_golden directly


def record(final, metrics=None, removed=()):
    from swarm_pymunk.testing.golden import FORMAT

    return {
        "format": FORMAT,
        "seed": 0,
        "duration": 1.0,
        "final_time": 1.0,
        "status": "completed",
        "robots": len(final),
        "removed": list(removed),
        "metrics": dict(metrics if metrics is not None else {"converged_time": None}),
        "positions": np.asarray(final).tolist(),
    }


def test_compare_golden_reports_removed_robots_and_counts():
    from swarm_pymunk.testing import compare_golden

    full = circle()
    problems = compare_golden(record(full[:7], removed=[7]), record(full))
    assert "robots: obtained 7, golden 8" in problems
    assert "removed: obtained [7], golden []" in problems
    assert any("7 robots obtained, 8 in the golden" in p for p in problems)


def test_compare_golden_metric_rules():
    from swarm_pymunk.testing import compare_golden

    g = record(circle(), {"converged_time": 12.0, "phi_S": float("nan"), "n_alive": 8})
    same = record(circle(), {"converged_time": 12.05, "phi_S": float("nan"), "n_alive": 8})
    assert compare_golden(same, g, frame=0.1) == []  # within one frame; NaN matches NaN
    late = record(circle(), {"converged_time": 12.5, "phi_S": float("nan"), "n_alive": 8})
    assert any("converged_time" in p for p in compare_golden(late, g, frame=0.1))
    never = record(circle(), {"converged_time": None, "phi_S": float("nan"), "n_alive": 8})
    assert any("converged_time: obtained None" in p for p in compare_golden(never, g))
    extra = record(circle(), {"converged_time": 12.0, "phi_S": float("nan"), "n_alive": 8, "x": 1})
    assert compare_golden(extra, g) == ["metric x: 1 is new (not in the golden)"]
    # per-metric overrides: None skips, a pair replaces (rtol, atol)
    assert compare_golden(extra, g, metric_tolerances={"x": None}) == []
    assert compare_golden(late, g, metric_tolerances={"converged_time": (0.0, 1.0)}) == []


# ---------------------------------------------------------------- run_scenario


TINY = {
    "name": "tiny",
    "duration": 1.0,
    "robots": {
        "count": 3,
        "start": {"kind": "positions", "xy": [[0.0, 0.0], [2.5, 0.0], [0.0, 2.5]]},
    },
    "shape": {"kind": "circle", "center": [0.0, 0.0], "radius": 3.0},
    "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
}


@pytest.fixture(scope="module")
def tiny_run():
    """TINY simulated in this process.

    Module scope on purpose: pytester drops the modules first imported during a test that
    uses it, and numba's lazily imported parts cannot be imported twice in one process.
    """
    from swarm_pymunk import load_scenario, simulate

    return simulate(load_scenario(TINY))


def test_run_scenario_simulates_once_and_checks_a_real_run(pytester, tiny_run):
    """A real (tiny) simulation through run_scenario, in a subprocess like a user's pytest.

    The golden of `test_golden` is written from this process's run: the subprocess's run
    must reproduce it (same scenario and seed, bit for bit on one machine).
    """
    from swarm_pymunk.testing import dump_golden, formation_record

    (pytester.path / "tiny.yaml").write_text(yaml.safe_dump(TINY))
    dump_golden(pytester.path / "test_real" / "test_golden.yml", formation_record(tiny_run))
    pytester.makepyfile(
        test_real=textwrap.dedent(
            """
            def test_cached(run_scenario, swarm_scenario_runner):
                a = run_scenario("tiny.yaml")
                b = run_scenario("tiny.yaml", None)
                c = run_scenario("tiny.yaml", {"robots.mass": 2.0})
                assert a is b and a is not c
                assert swarm_scenario_runner.runs == 2
                assert a.ok and a.positions.shape[1] == 3

            def test_golden(run_scenario, formation_regression, swarm_scenario_runner):
                formation_regression.check(run_scenario("tiny.yaml"))
                assert swarm_scenario_runner.runs == 2  # reused from test_cached

            def test_new_golden(run_scenario, formation_regression):
                formation_regression.check(run_scenario("tiny.yaml"))

            def test_missing(run_scenario):
                run_scenario("nope.yaml")
            """
        )
    )
    res = pytester.runpytest_subprocess(*plugin_args(), "-v")
    res.assert_outcomes(passed=2, failed=2)
    res.stdout.fnmatch_lines(["*::test_cached PASSED*", "*::test_golden PASSED*"])
    res.stdout.fnmatch_lines(["*File not found in data directory, created:*"])
    res.stdout.fnmatch_lines(["*scenario 'nope.yaml' not found; tried*"])
    written = yaml.safe_load((pytester.path / "test_real" / "test_new_golden.yml").read_text())
    assert written["scenario"] == "tiny" and written["robots"] == 3
    assert written["duration"] == 1.0 and written["final_time"] == pytest.approx(1.0)
    assert written["positions"] == formation_record(tiny_run)["positions"]


def test_the_comparison_rounds_only_the_golden(tiny_run):
    """A robot 2e-13 m from where it was, astride a 1e-6 rounding edge, is not a 1e-6 m move.

    Rounding both sides turns that change into one storage quantum, and a tolerance equal to
    the quantum fails on it (the same run on another machine's LAPACK did). Only the stored
    golden is rounded: the run is compared at full precision.
    """
    import dataclasses

    from swarm_pymunk.testing import compare_golden, formation_record

    def at(x: float):
        positions = np.array(tiny_run.positions, copy=True)
        alive = np.flatnonzero(tiny_run.alive[-1])
        positions[-1, alive[0]] = (x, 0.25)
        return dataclasses.replace(tiny_run, positions=positions)

    edge = 2.0000005  # rounds up on one side of it, down on the other
    golden = formation_record(at(edge + 1e-13))
    moved = at(edge - 1e-13)
    assert formation_record(moved)["positions"][0][0] != golden["positions"][0][0]
    assert not compare_golden(formation_record(moved, rounded=False), golden, tolerance=1e-6)
