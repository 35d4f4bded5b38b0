"""Shared helpers for the test suite: the one list of shipped scenarios, and the CLI runner."""

from __future__ import annotations

import os
import subprocess
import sys
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def pytest_configure(config: pytest.Config) -> None:
    """One fresh disk cache of fitted shapes per test session, shared with the subprocesses.

    Fresh, so that every fit is computed at least once per session; shared, so that the
    commands the tests run do not refit what an earlier test fitted (swarm_pymunk.shapes.diskcache).
    """
    import tempfile

    if "PYTEST_XDIST_WORKER" in os.environ and "SWARM_PYMUNK_CACHE" in os.environ:
        return  # a pytest-xdist worker: its controller made the session's cache
    os.environ["SWARM_PYMUNK_CACHE"] = tempfile.mkdtemp(prefix="swarm-pymunk-cache-")


SLOW_FILES = frozenset(
    {
        "test_regression_scenarios.py",
        "test_scenario_files.py",
        "test_physics_scenarios.py",
        "test_autorange.py",
        "test_scale.py",
        "test_atlas.py",
        "test_sweep_runner.py",
        "test_readme.py",
        "test_hardening.py",
    }
)
"""Test files marked `slow` (whole scenarios, sweeps, atlases through the command): leave
them out with `pytest -m "not slow"` for a quick subset."""


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark every test of SLOW_FILES `slow`."""
    for item in items:
        if item.path.name in SLOW_FILES:
            item.add_marker(pytest.mark.slow)


SCENARIOS = ROOT / "scenarios"
NOT_SCENARIOS = ("sweeps", "scale")
"""Directories of scenarios/ that the scenario tests leave out: sweep specs, and the scale
scenarios (100,000 robots; tests/test_scale.py runs them at a small N)."""

SCENARIO_FILES: dict[str, float | None] = {
    # analytic shapes: past convergence where that comes early, else long enough to spread
    "paper/fig1-superellipse.yaml": 60.0,  # of 120 s; converged at 48.5 s
    "paper/fig4b-star-none.yaml": 60.0,  # of 300 s; converged at 45.6 s
    "paper/fig4c-star-repulsion.yaml": 60.0,  # of 300 s; mean error < tolerance from ~50 s
    "paper/fig4d-star-proximity-path.yaml": 60.0,  # of 300 s; converged at 45.4 s
    "paper/fig4e-star-both.yaml": 60.0,  # of 300 s; never converges (edges pull off ∂S)
    # physical scenarios: full length (tests/test_physics_scenarios.py reuses these runs)
    "physics/bunching.yaml": None,  # 90 s
    "physics/dense-crowd.yaml": None,  # 60 s, 500 robots
    "physics/failures.yaml": None,  # 180 s; the removal is at 60 s
    "physics/fig4c-diffdrive.yaml": None,  # 150 s; converged at 67 s
    "physics/fig4e-diffdrive.yaml": None,  # 150 s; converged at 69 s
    "physics/floor-friction.yaml": None,  # 150 s
    "physics/mass-spread.yaml": None,  # 150 s
    "physics/obstacles.yaml": None,  # 120 s
    "physics/passage.yaml": None,  # 150 s
    "physics/traction.yaml": None,  # 80 s
    "physics/wall.yaml": None,  # 200 s; converged at 166 s
    "physics/wall-in-the-way.yaml": None,  # 200 s; 12 of 12 on ∂S, converged at 129.4 s
    "physics/doorway.yaml": None,  # 200 s; converged at 137.5 s
    "physics/u-trap.yaml": None,  # 200 s; 8 of 12 on ∂S (the U holds the rest)
    # robots that localise (tests/test_localisation_scenarios.py runs them full length)
    "localisation/fig4e-odometry.yaml": 30.0,  # of 150 s; the drift while they move
    "localisation/fig4e-beacons.yaml": 30.0,  # of 150 s
    "localisation/dense-crowd-odometry.yaml": 10.0,  # of 30 s; in contact from ~3 s
    # general shapes: the thin-plate-spline fit costs more than the run; keep runs short
    "paper/fig3-letter-P.yaml": 10.0,  # of 30 s
    "paper/fig6-LUIZ.yaml": 10.0,  # of 40 s
    "paper/fig7-GRASP.yaml": 30.0,  # of 80 s; G -> R -> A (switches at 11.5 s, 26 s)
    "shapes/image-mask.yaml": 10.0,  # of 30 s
    "shapes/your-text.yaml": 10.0,  # of 40 s
    # range: auto showcases (one letter each, 55 robots): the spreading, not the end
    "showcase/grasp-G.yaml": 10.0,  # of 60 s
    "showcase/grasp-R.yaml": 10.0,
    "showcase/grasp-A.yaml": 10.0,
    "showcase/grasp-S.yaml": 10.0,
    "showcase/grasp-P.yaml": 10.0,
    # moving boundaries: long enough to see the boundary move under a formed swarm
    "moving/circle-translating.yaml": 40.0,  # of 80 s
    "moving/circle-translating-diffdrive.yaml": 40.0,  # of 80 s; the atlas's diff-drive input
    "moving/rotating-star.yaml": 40.0,  # of 60 s; on the turning star from ~15 s
    "moving/growing-superellipse.yaml": 30.0,  # of 60 s
    "moving/escort.yaml": 40.0,  # of 150 s; the box starts moving at 20 s
    "moving/morph.yaml": 60.0,  # of 90 s; blends at 25-35 s (circle -> star) and from 55 s
}
"""Every shipped scenario (path relative to scenarios/) -> the duration, s, its regression
golden runs for (None: the file's own). The one list every scenario test is driven from;
`test_scenario_files.py` fails when a file under scenarios/ is missing here, or the reverse.
Budget of the regression file: ~60-90 s on 2 cores."""


def scenario_files_on_disk() -> list[str]:
    """Scenario files found under scenarios/, relative POSIX paths, sorted."""
    found = [
        p.relative_to(SCENARIOS).as_posix()
        for pattern in ("*.yaml", "*.yml")
        for p in SCENARIOS.rglob(pattern)
    ]
    return sorted(f for f in found if f.split("/")[0] not in NOT_SCENARIOS)


def star_block_start(n_cols: int = 4, n_rows: int = 10, x0: float = 17.5, spacing: float = 1.5):
    """A serpentine grid beside the fig4 star (path order keeps neighbours close)."""
    xy = []
    for c in range(n_cols):
        rows = range(n_rows) if c % 2 == 0 else range(n_rows - 1, -1, -1)
        for r in rows:
            xy.append([x0 + spacing * c, -spacing * (n_rows - 1) / 2 + spacing * r])
    return xy


HANG = float(os.environ.get("SWARM_PYMUNK_TEST_HANG", "3600"))
"""Seconds after which a command a test runs counts as hung (killed, its test fails saying
so). A guard against hangs, not a speed limit: the longest command of the suite takes well
under a minute alone, so a loaded laptop stays far from it; set the variable to change it."""


def subprocess_workers(most: int = 4) -> int:
    """Simulator processes a test may run at once: the cores this pytest process was given
    (its CPU affinity shared among the xdist workers), between 1 and `most`."""
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    pytest_workers = int(os.environ.get("PYTEST_XDIST_WORKER_COUNT", "1"))
    return max(1, min(most, (cores or 1) // max(pytest_workers, 1)))


def cli(
    *args: str, cwd: Path | str | None = None, timeout: float = HANG, env: dict | None = None
) -> subprocess.CompletedProcess:
    """Run `python -m swarm_pymunk ARGS` in a subprocess; capture text output.

    A command still running after `timeout` s is killed and returned with returncode -9 and
    a stderr saying it hung, so that only the tests reading it fail, each saying why.
    """
    command = [sys.executable, "-m", "swarm_pymunk", *args]
    try:
        return subprocess.run(
            command,
            capture_output=True,
            text=True,
            cwd=cwd,
            timeout=timeout,
            env=None if env is None else {**os.environ, **env},
        )
    except subprocess.TimeoutExpired as exc:
        out = exc.stdout.decode(errors="replace") if isinstance(exc.stdout, bytes) else ""
        message = f"hang: `swarm-pymunk {' '.join(args)}` did not finish in {timeout:g} s (killed)"
        return subprocess.CompletedProcess(command, -9, out, message)


Case = Callable[[Path], list[str] | tuple[list[str], dict[str, str]]]
"""Prepares a case in its own directory; returns the command's arguments (and extra env)."""


def cli_batch(
    tmp_path_factory: pytest.TempPathFactory, cases: dict[str, Case], workers: int | None = None
) -> dict[str, tuple[subprocess.CompletedProcess, Path]]:
    """Run every case through the real command, `workers` subprocesses at a time (default:
    `subprocess_workers()`, the cores pytest was given); a hung case fails only its tests.

    Returns:
        case name -> (the finished process, the case's working directory).
    """

    # The directories are made here, in this thread: pytest's temp factory is not
    # thread-safe (its first call removes and re-creates the base directory, and two
    # threads racing there fail with FileExistsError).
    dirs = {name: tmp_path_factory.mktemp(name[:40].replace("/", "_")) for name in sorted(cases)}

    def one(name: str) -> tuple[str, tuple[subprocess.CompletedProcess, Path]]:
        d = dirs[name]
        made = cases[name](d)
        args, env = made if isinstance(made, tuple) else (made, None)
        return name, (cli(*args, cwd=d, env=env), d)

    with ThreadPoolExecutor(workers or subprocess_workers()) as pool:
        return dict(pool.map(one, sorted(cases)))


def one_error_line(r: subprocess.CompletedProcess) -> str:
    """The single non-warning stderr line of a failed command (asserts there is one)."""
    assert "Traceback" not in r.stderr, r.stderr
    lines = [line for line in r.stderr.splitlines() if not line.startswith("warning:")]
    assert len(lines) == 1, r.stderr
    return lines[0]


@pytest.fixture
def root() -> Path:
    return ROOT
