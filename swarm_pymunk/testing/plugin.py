"""pytest plugin: run scenarios once per session and check final formations against goldens.

Loaded through the `pytest11` entry point `swarm_pymunk` when the package is installed
(or explicitly: `pytest -p swarm_pymunk.testing.plugin` when it is not; not both, since
pluggy refuses one module registered under two names). Fixtures:

* `run_scenario(path_or_dict, overrides=None) -> Result`: simulate, cached for the session
  per identical (scenario, overrides).
* `formation_regression.check(result, basename=None, tolerance=1e-6)`: compare the final
  formation and metrics with `<test module dir>/<test module name>/<basename>.yml`.

Golden conventions follow pytest-regressions: the data directory is named after the test
module; a missing golden is written and the test fails once; `--force-regen` rewrites the
goldens that differ and fails them; `--regen-all` rewrites every golden and passes. When
pytest-regressions is installed its `--force-regen`/`--regen-all` options are shared,
otherwise this plugin adds them.
"""

from __future__ import annotations

import json
import os
import re
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import pytest

from swarm_pymunk.testing.golden import (
    DEFAULT_TOLERANCE,
    GoldenError,
    compare_golden,
    dump_golden,
    formation_record,
    load_golden,
)

if TYPE_CHECKING:
    from swarm_pymunk.results.result import Result

__all__ = ["FormationRegression", "ScenarioRunner"]

GOLDEN_SUFFIX = ".yml"

_OPTIONS = (
    (
        "--force-regen",
        "Regenerate regression data files, failing tests with different data.",
    ),
    (
        "--regen-all",
        "Regenerate all files, letting tests pass (use to regenerate everything in one run).",
    ),
)


@pytest.hookimpl(wrapper=True)
def pytest_load_initial_conftests(
    early_config: pytest.Config, parser: pytest.Parser, args: list[str]
) -> Any:
    """Add --force-regen/--regen-all unless pytest-regressions already did.

    Done after every plugin and the initial conftests are registered (and before the
    command line is fully parsed): adding them in `pytest_addoption` would clash with
    pytest-regressions whenever this plugin happens to be registered first.
    """
    outcome = yield
    group = parser.getgroup("regressions")
    for flag, text in _OPTIONS:
        try:
            group.addoption(flag, action="store_true", default=False, help=text)
        except ValueError:
            pass  # pytest-regressions (same group) owns the option; share it
    return outcome


def _option(config: pytest.Config, name: str) -> bool:
    return bool(config.getoption(name, default=False))


# ---------------------------------------------------------------- run_scenario


def _cache_key(scenario: Any, overrides: Mapping[str, Any] | None) -> str:
    if isinstance(scenario, str | os.PathLike):
        head: Any = ["path", str(Path(scenario).resolve())]
    elif isinstance(scenario, Mapping):
        head = ["dict", scenario]
    else:  # a Scenario model
        head = ["scenario", scenario.model_dump(mode="json")]
    return json.dumps([head, dict(overrides or {})], sort_keys=True, default=repr)


class ScenarioRunner:
    """Run scenarios, keeping each Result for the session (do not mutate what it returns)."""

    def __init__(self, rootpath: Path) -> None:
        self.rootpath = rootpath
        self.cache: dict[str, Result] = {}
        self.runs = 0

    def resolve(self, path: str | os.PathLike[str], test_dir: Path | None) -> Path:
        """An absolute scenario path: as given, or relative to the rootdir, else the test's dir.

        Raises:
            FileNotFoundError: naming every place that was tried.
        """
        p = Path(path)
        if p.is_absolute():
            tried = [p]
        else:
            tried = [self.rootpath / p]
            if test_dir is not None and test_dir.resolve() != self.rootpath.resolve():
                tried.append(test_dir / p)
        for cand in tried:
            if cand.is_file():
                return cand.resolve()
        raise FileNotFoundError(
            f"scenario {str(path)!r} not found; tried " + ", ".join(str(c) for c in tried)
        )

    def run(
        self,
        scenario: Any,
        overrides: Mapping[str, Any] | None = None,
        test_dir: Path | None = None,
    ) -> Result:
        """Load (with dotted-key overrides) and simulate, or return the cached Result."""
        from swarm_pymunk import load_scenario, simulate

        if isinstance(scenario, str | os.PathLike):
            scenario = self.resolve(scenario, test_dir)
        key = _cache_key(scenario, overrides)
        if key not in self.cache:
            loaded = load_scenario(scenario, dict(overrides) if overrides else None)
            self.cache[key] = simulate(loaded)
            self.runs += 1
        return self.cache[key]


@pytest.fixture(scope="session")
def swarm_scenario_runner(pytestconfig: pytest.Config) -> ScenarioRunner:
    """The session's ScenarioRunner and its cache of Results."""
    return ScenarioRunner(Path(pytestconfig.rootpath))


@pytest.fixture
def run_scenario(
    swarm_scenario_runner: ScenarioRunner, request: pytest.FixtureRequest
) -> Callable[..., Result]:
    """Simulate a scenario, once per session for identical (scenario, overrides) calls.

    Call it as `run_scenario(path_or_dict, overrides=None)`. A relative path resolves
    against pytest's rootdir, then against the test module's directory; a dict or Scenario
    is used as is. `overrides` are dotted keys (`{"robots.mass": 2.0}`). The returned
    Result is shared between tests: read it, do not modify it.
    """
    test_dir = Path(request.path).parent

    def run(scenario: Any, overrides: Mapping[str, Any] | None = None) -> Result:
        return swarm_scenario_runner.run(scenario, overrides, test_dir)

    return run


# ---------------------------------------------------------------- formation_regression


class FormationRegression:
    """Check a Result's final formation and metrics against a golden YAML file.

    Attributes:
        datadir: where goldens live: the test module's path without `.py`.
        force_regen: rewrite a differing golden (and fail), as `--force-regen` does.
    """

    def __init__(self, request: pytest.FixtureRequest, obtained_dir: Path) -> None:
        self.request = request
        self.datadir = Path(request.path).with_suffix("")
        self.obtained_dir = obtained_dir
        self.force_regen = False

    def golden_path(self, basename: str | None = None) -> Path:
        """The golden's path, `<datadir>/<basename>.yml`.

        The default basename is the test's name with non-word characters replaced by `_`
        (pytest-regressions' rule).
        """
        if basename is None:
            basename = re.sub(r"\W", "_", self.request.node.name)
        return self.datadir / f"{basename}{GOLDEN_SUFFIX}"

    def _test_file(self) -> str:
        path = Path(self.request.path)
        try:
            return path.relative_to(self.request.config.rootpath).as_posix()
        except ValueError:
            return str(path)

    def _load(self, golden: Path, record: dict[str, Any], test_file: str) -> dict[str, Any]:
        """The golden; a damaged one fails the test in one line (rewritten with --force-regen)."""
        __tracebackhide__ = True
        try:
            return load_golden(golden)
        except GoldenError as exc:
            damaged = str(exc)
        # failed outside the except clause: no chained traceback in the report
        if self.force_regen or _option(self.request.config, "force_regen"):
            dump_golden(golden, record, test_file)
            pytest.fail(f"{golden}: {damaged}; --force-regen set, regenerated it", pytrace=False)
        pytest.fail(f"{golden}: {damaged}: fix it, or rewrite it with --force-regen", pytrace=False)

    def check(
        self,
        result: Result,
        basename: str | None = None,
        tolerance: float = DEFAULT_TOLERANCE,
        metric_tolerances: Mapping[str, tuple[float, float] | None] | None = None,
    ) -> None:
        """Compare `result`'s final formation and metrics with the golden.

        Args:
            result: the run to check.
            basename: golden file name without extension; default the test's name.
            tolerance: largest allowed displacement of any robot from the golden
                formation after optimal assignment, m (robots are interchangeable).
            metric_tolerances: per-metric (rtol, atol) replacing the defaults of
                `swarm_pymunk.testing.golden.METRIC_TOLERANCES`; None skips a metric.

        Raises:
            AssertionError: naming the displacement, the worst robots and each metric off.
        """
        __tracebackhide__ = True
        config = self.request.config
        golden = self.golden_path(basename)
        record = formation_record(result)
        test_file = self._test_file()
        if _option(config, "regen_all"):
            dump_golden(golden, record, test_file)
            return
        if not golden.is_file():
            dump_golden(golden, record, test_file)
            pytest.fail(f"File not found in data directory, created:\n- {golden}", pytrace=False)
        problems = compare_golden(
            formation_record(result, rounded=False),
            self._load(golden, record, test_file),
            tolerance=tolerance,
            frame=float(result.scenario.record.every),
            metric_tolerances=metric_tolerances,
            robot_ids=np.flatnonzero(result.alive[-1]),
        )
        if not problems:
            return
        if self.force_regen or _option(config, "force_regen"):
            dump_golden(golden, record, test_file)
            pytest.fail(
                "Files differ and --force-regen set, regenerating file at:\n- "
                f"{golden}\n" + "\n".join(problems),
                pytrace=False,
            )
        obtained_path = self.obtained_dir / (golden.stem + ".obtained" + GOLDEN_SUFFIX)
        obtained = dump_golden(obtained_path, record)
        raise AssertionError(
            f"formation of {result.scenario.name!r} differs from the golden\n"
            f"- golden:   {golden}\n- obtained: {obtained}\n"
            + "\n".join(problems)
            + "\n(if the change is intended: rerun with --force-regen and review the diff)"
        )


@pytest.fixture
def formation_regression(request: pytest.FixtureRequest, tmp_path: Path) -> FormationRegression:
    """Compare a Result's final formation with a golden beside the test module.

    `formation_regression.check(result, basename=None, tolerance=1e-6)`; see
    `FormationRegression.check`. A missing golden is written and the test fails once.
    """
    return FormationRegression(request, tmp_path)
