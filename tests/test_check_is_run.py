"""`check` is `run` without the run: every scenario error case gives both commands the same
exit code and the same error line (the pre-run checks are one function, `run.setup.preflight`,
which sweeps call for each run too).
"""

from __future__ import annotations

import copy

import pytest
import yaml
from conftest import cli, cli_batch, one_error_line
from test_scenario_errors import CASES as SCENARIO_ERRORS
from test_scenario_errors import GOOD

RING = {"kind": "ring", "radius": 12}


def _with(**changes) -> str:
    data = copy.deepcopy(GOOD)
    data.update(changes)
    return yaml.safe_dump(data)


PRE_RUN = {
    # what `run` refused and `check` called valid
    "start-inside-an-obstacle": (
        _with(obstacles=[{"kind": "circle", "center": [12.0, 0.0], "radius": 1.0}]),
        "robots.start",
    ),
    "start-outside-the-walls": (
        _with(arena={"kind": "walls", "box": [-5.0, -5.0, 5.0, 5.0]}),
        "robots.start",
    ),
}
CASES = {**{k: (t, n) for k, (t, n) in SCENARIO_ERRORS.items()}, **PRE_RUN}


@pytest.fixture(scope="module")
def both(tmp_path_factory):
    def case(text: str, command: str):
        def prepare(d):
            (d / "bad.yaml").write_text(text)
            more = ["--video", "none", "--quiet"] if command == "run" else []
            return [command, str(d / "bad.yaml"), *more]

        return prepare

    cases = {
        f"{command}:{name}": case(CASES[name][0], command)
        for name in CASES
        for command in ("run", "check")
    }
    return cli_batch(tmp_path_factory, cases)


@pytest.mark.parametrize("name", sorted(CASES))
def test_check_and_run_give_the_same_answer(both, name):
    run, run_dir = both[f"run:{name}"]
    check, _ = both[f"check:{name}"]
    assert run.returncode == check.returncode == 2, (run.stderr, check.stdout, check.stderr)
    run_line = one_error_line(run).replace(str(run_dir), "DIR")
    check_line = one_error_line(check).replace(str(both[f"check:{name}"][1]), "DIR")
    assert run_line == check_line
    assert CASES[name][1] in check_line, check_line
    assert "valid scenario" not in check.stdout


def test_a_sweep_refuses_an_infeasible_start_before_it_runs(tmp_path):
    (tmp_path / "s.yaml").write_text(PRE_RUN["start-inside-an-obstacle"][0])
    spec = {"base": str(tmp_path / "s.yaml"), "parameters": {"control.damping": [1.0, 2.0]}}
    (tmp_path / "sweep.yaml").write_text(yaml.safe_dump(spec))
    r = cli("sweep", str(tmp_path / "sweep.yaml"), "--out", str(tmp_path / "o"), cwd=tmp_path)
    assert r.returncode == 2, r.stderr[-2000:]
    line = one_error_line(r)
    assert "robots.start" in line and "overlap an obstacle" in line, line
    assert not (tmp_path / "o" / "results.csv").exists()
