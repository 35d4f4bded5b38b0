"""Sweep files and their pure expansion into runs (nothing is simulated here)."""

from __future__ import annotations

import hashlib
import math
import pickle
import textwrap
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml

import swarm_pymunk
from swarm_pymunk.input.scenario import ScenarioError
from swarm_pymunk.sweep import RunSpec, SweepError, SweepWarning, expand, load_sweep, run_id_of
from swarm_pymunk.sweep.spec import Linspace, Logspace, Sample
from swarm_pymunk.sweep.values import parameter_values, sample_points

TINY = """\
name: tiny
seed: 7
duration: 2.0
physics: {dt: 0.01}
control:
  interactions: [{kind: repulsion, range: 2.0}]
robots:
  count: 6
  radius: 0.3
  start: {kind: ring, radius: 3.0}
shape: {kind: circle, radius: 2.0}
"""


@pytest.fixture()
def base(tmp_path: Path) -> Path:
    p = tmp_path / "tiny.yaml"
    p.write_text(TINY)
    return p


def _spec(base: Path, **keys: object) -> dict[str, object]:
    return {"base": str(base), **keys}


def _resolved(run: RunSpec) -> dict:
    return yaml.safe_load(run.scenario_yaml)


# ---------------------------------------------------------------- values


def test_linspace_logspace_follow_numpy() -> None:
    assert parameter_values(Linspace(linspace=(0.0, 1.5, 4))) == [0.0, 0.5, 1.0, 1.5]
    assert parameter_values(Logspace(logspace=(-2.0, 0.0, 3))) == [0.01, 0.1, 1.0]
    got = parameter_values(Logspace(logspace=(-1.0, 1.0, 5)))
    assert np.allclose(got, np.logspace(-1, 1, 5), rtol=1e-11)
    # A linspace between integers landing on integers gives ints (robots.count is strict int).
    ints = parameter_values(Linspace(linspace=(2, 8, 4)))
    assert ints == [2, 4, 6, 8] and all(type(v) is int for v in ints)
    assert parameter_values(Linspace(linspace=(0, 1, 1))) == [0]
    assert parameter_values(Linspace(linspace=(0.0, 1.0, 4)))[1] == pytest.approx(1 / 3)


def test_grid_is_the_product_with_seeds_outermost(base: Path) -> None:
    runs = expand(
        _spec(
            base,
            parameters={"robots.mass": [0.5, 2.0], "control.damping": {"linspace": [1, 3, 3]}},
            seeds=2,
        )
    )
    assert len(runs) == 2 * 3 * 2
    combos = [(r.seed, r.overrides["robots.mass"], r.overrides["control.damping"]) for r in runs]
    assert combos[:6] == [(0, m, c) for m in (0.5, 2.0) for c in (1, 2, 3)]
    assert {c[0] for c in combos[6:]} == {1}
    for r in runs:
        data = _resolved(r)
        assert data["seed"] == r.seed
        assert data["robots"]["mass"] == r.overrides["robots.mass"]
        assert data["control"]["damping"] == r.overrides["control.damping"]
    assert len({r.run_id for r in runs}) == len(runs)


def test_seeds_count_list_and_default(base: Path) -> None:
    assert [r.seed for r in expand(_spec(base, seeds=3))] == [0, 1, 2]
    assert [r.seed for r in expand(_spec(base, seeds=[5, 11]))] == [5, 11]
    (only,) = expand(_spec(base))
    assert only.seed == 7 and only.overrides == {}  # the base scenario's own seed


def test_duration_and_fixed_overrides_apply_to_every_run(base: Path) -> None:
    runs = expand(
        _spec(
            base,
            parameters={"robots.mass": [1, 2]},
            duration=0.5,
            overrides={"control.damping": 3.0},
        )
    )
    for r in runs:
        data = _resolved(r)
        assert data["duration"] == 0.5 and data["control"]["damping"] == 3.0
        assert set(r.overrides) == {"robots.mass"}


def test_run_id_hashes_version_and_resolved_scenario(base: Path) -> None:
    runs = expand(_spec(base, parameters={"robots.mass": [1.0, 2.0]}, seeds=2))
    again = expand(_spec(base, parameters={"robots.mass": [1.0, 2.0]}, seeds=2))
    assert [r.run_id for r in runs] == [r.run_id for r in again]
    for r in runs:
        text = f"swarm_pymunk {swarm_pymunk.__version__}\n{r.scenario_yaml}"
        assert r.run_id == hashlib.sha256(text.encode()).hexdigest()[:16]
        assert r.version == swarm_pymunk.__version__
    assert run_id_of(runs[0].scenario_yaml, "999.0") != runs[0].run_id
    # The resolved text is complete: it loads as the run's scenario on its own.
    sc = swarm_pymunk.load_scenario(_resolved(runs[3]))
    assert sc.seed == 1 and sc.robots.mass == 2.0


def test_runspec_pickles_for_workers(base: Path) -> None:
    (r,) = expand(_spec(base, parameters={"robots.mass": [1.5]}))
    back = pickle.loads(pickle.dumps(r))
    assert back == r and back.overrides == {"robots.mass": 1.5}


# ---------------------------------------------------------------- sampling


def test_random_sampling_is_reproducible_and_in_range() -> None:
    s = Sample(method="random", n=50, ranges={"a": (0.0, 2.0), "b": (-1.0, 1.0)}, seed=3)
    pts = sample_points(s)
    assert pts == sample_points(s)
    assert pts != sample_points(s.model_copy(update={"seed": 4}))
    assert len(pts) == 50
    assert all(0 <= p["a"] <= 2 and -1 <= p["b"] <= 1 for p in pts)


def test_latin_hypercube_has_one_sample_per_stratum() -> None:
    n = 12
    s = Sample(method="latin", n=n, ranges={"a": (0.0, 3.0), "b": (10.0, 20.0)}, seed=0)
    pts = sample_points(s)
    for key, (lo, hi) in s.ranges.items():
        strata = sorted(math.floor((p[key] - lo) / (hi - lo) * n) for p in pts)
        assert strata == list(range(n)), key
    # log sampling stratifies the exponent
    s = Sample(method="latin", n=n, ranges={"c": (1e-3, 1e1)}, log=["c"], seed=1)
    strata = sorted(math.floor((math.log10(p["c"]) + 3) / 4 * n) for p in sample_points(s))
    assert strata == list(range(n))


def test_sample_crosses_grid_and_seeds(base: Path) -> None:
    runs = expand(
        _spec(
            base,
            parameters={"control.damping": [1.0, 2.0]},
            sample={"method": "latin", "n": 4, "ranges": {"robots.mass": [0.5, 4]}, "seed": 9},
            seeds=[0, 1],
        )
    )
    assert len(runs) == 2 * 4 * 2
    masses = sorted({r.overrides["robots.mass"] for r in runs})
    assert len(masses) == 4 and all(0.5 <= m <= 4 for m in masses)
    assert list(runs[0].overrides) == ["control.damping", "robots.mass"]


# ---------------------------------------------------------------- dt × period


def test_substeps_key_sets_period_from_each_dt(base: Path) -> None:
    runs = expand(
        _spec(base, parameters={"physics.dt": [0.005, 0.01], "control.substeps": [1, 2, 4]})
    )
    assert len(runs) == 6
    for r in runs:
        data = _resolved(r)
        k, dt = r.overrides["control.substeps"], r.overrides["physics.dt"]
        assert data["physics"]["dt"] == dt
        assert data["control"]["period"] == pytest.approx(k * dt, rel=1e-12)


def test_invalid_combination_policies(base: Path) -> None:
    params = {"physics.dt": [0.01, 0.02], "control.period": [0.01, 0.04]}
    with pytest.raises(SweepError) as err:
        expand(_spec(base, parameters=params))
    msg = str(err.value)
    assert "\n" not in msg and msg.startswith("parameters.control.period")
    assert "physics.dt: 0.02" in msg and "invalid: record" in msg

    runs = expand(_spec(base, parameters=params, invalid="record"))
    bad = [r for r in runs if r.invalid]
    assert len(runs) == 4 and len(bad) == 1
    assert bad[0].overrides == {"physics.dt": 0.02, "control.period": 0.01}
    assert "multiple of physics.dt" in bad[0].error and bad[0].scenario_yaml == ""

    with pytest.warns(SweepWarning, match="1 invalid parameter combination"):
        runs = expand(_spec(base, parameters=params, invalid="skip"))
    assert len(runs) == 3 and not any(r.invalid for r in runs)


def test_scenario_warnings_are_reported_once(base: Path) -> None:
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        expand(_spec(base, parameters={"robots.radius": [1.0, 1.1]}, seeds=3))
    sweep = [w for w in got if issubclass(w.category, SweepWarning)]
    assert sweep and all(
        "of the 6 runs" in str(w.message) or "in every run" in str(w.message) for w in sweep
    )
    assert sum("1.1" in str(w.message) for w in sweep) == 1


# ---------------------------------------------------------------- bad input


BAD = [
    ({"parameters": {"robots.mas": [1.0]}}, "parameters.robots.mas", "did you mean 'mass'"),
    (
        {"parameters": {"control.interactions.3.range": [1.0]}},
        "parameters.control.interactions.3",
        "out of range",
    ),
    (
        {"parameters": {"control.interactions.x.range": [1.0]}},
        "parameters.control.interactions.x",
        "list index",
    ),
    ({"parameters": {"duration.x": [1.0]}}, "parameters.duration.x", "plain value"),
    ({"parameters": {"robots.mass": []}}, "parameters.robots.mass", "non-empty"),
    ({"parameters": {"robots.mass": 2.0}}, "parameters.robots.mass", "expected a list"),
    ({"parameters": {"robots.mass": [1.0, 1.0]}}, "parameters.robots.mass", "duplicate"),
    ({"parameters": {"robots.mass": [1, 1.0]}}, "parameters", "same scenario"),
    (
        {"parameters": {"robots.mass": {"linspace": [0, 1, 0]}}},
        "parameters.robots.mass.linspace",
        "integer n from 1 to 100,000",
    ),
    (
        {"parameters": {"robots.mass": {"logspace": [0, 1]}}},
        "parameters.robots.mass.logspace",
        "[start, stop, n]",
    ),
    (
        {"parameters": {"robots.mass": {"range": [0, 1, 2]}}},
        "parameters.robots.mass",
        "expected a list",
    ),
    ({"parameters": {"robots.mass": [-1.0, 1.0]}}, "parameters.robots.mass", "expected values > 0"),
    ({"parameters": {"seed": [1, 2]}}, "parameters.seed", "seeds:"),
    ({"parameters": {"control.substeps": [0, 1]}}, "parameters.control.substeps", "positive"),
    (
        {"sample": {"method": "latin", "n": 0, "ranges": {"robots.mass": [1, 2]}}},
        "sample.n",
        "greater than 0",
    ),
    (
        {"sample": {"method": "latn", "n": 3, "ranges": {"robots.mass": [1, 2]}}},
        "sample.method",
        "'latin'",
    ),
    (
        {"sample": {"method": "latin", "n": 3, "ranges": {"robots.mass": [2, 1]}}},
        "sample.ranges.robots.mass",
        "low < high",
    ),
    (
        {"sample": {"method": "random", "n": 3, "ranges": {"robots.mss": [1, 2]}}},
        "sample.ranges.robots.mss",
        "did you mean 'mass'",
    ),
    ({"sample": {"method": "random", "n": 3, "ranges": {}}}, "sample.ranges", "at least one"),
    (
        {
            "parameters": {"robots.mass": [1]},
            "sample": {"method": "random", "n": 2, "ranges": {"robots.mass": [1, 2]}},
        },
        "parameters.robots.mass",
        "sample.ranges",
    ),
    ({"seeds": 0}, "seeds", "positive count"),
    ({"seeds": []}, "seeds", "non-empty"),
    ({"seeds": [1, 1]}, "seeds", "duplicate"),
    (
        {"success": {"boundary_eror_max": {"max": 0.1}}},
        "success.boundary_eror_max",
        "did you mean 'boundary_error_max'",
    ),
    (
        {"success": {"min_separation": {"mn": 0.1}}},
        "success.min_separation.mn",
        "did you mean 'min'",
    ),
    ({"success": {"min_separation": {}}}, "success.min_separation", "'min' and/or 'max'"),
    ({"keep": "everything"}, "keep", "'metrics' or 'trajectories'"),
    ({"videos": "some"}, "videos", "expected"),
    ({"paramters": {}}, "paramters", "did you mean 'parameters'"),
    ({"duration": -1}, "duration", "greater than 0"),
    (
        {"overrides": {"robots.mass": 2}, "parameters": {"robots.mass": [1]}},
        "overrides.robots.mass",
        "either fixed or swept",
    ),
]


@pytest.mark.parametrize(("keys", "path", "fragment"), BAD, ids=[b[1] + ":" + b[2] for b in BAD])
def test_bad_specs_are_one_line_errors(base: Path, keys: dict, path: str, fragment: str) -> None:
    with pytest.raises(SweepError) as err:
        expand(_spec(base, **keys))
    msg = str(err.value)
    assert isinstance(err.value, ScenarioError)  # the CLI turns these into exit 2
    assert "\n" not in msg
    assert err.value.path == path, msg
    assert fragment in msg


def test_bad_base_and_missing_base(tmp_path: Path) -> None:
    with pytest.raises(SweepError, match=r"^base: required key is missing$"):
        load_sweep({"parameters": {}})
    missing = r"base: the base scenario is invalid: .*nope\.yaml: file not found"
    with pytest.raises(SweepError, match=missing):
        expand({"base": str(tmp_path / "nope.yaml")})


def test_errors_from_a_file_name_the_line(tmp_path: Path, base: Path) -> None:
    sweep = tmp_path / "s.yaml"
    sweep.write_text(
        textwrap.dedent(
            """\
            base: tiny.yaml
            parameters:
              robots.mass: [0.5, 1.0]
              robots.fricton: [0.1]
            seeds: 2
            """
        )
    )
    with pytest.raises(SweepError) as err:
        expand(sweep)
    assert str(err.value) == (
        f"{sweep}: parameters.robots.fricton (line 4): not a key of the base scenario; "
        "did you mean 'friction'?"
    )
    sweep.write_text(
        "base: tiny.yaml\nseeds: 2\nsample: {method: latin, n: -3, ranges: {robots.mass: [1, 2]}}\n"
    )
    with pytest.raises(SweepError, match=r"sample.n \(line 3\)"):
        load_sweep(sweep)
    sweep.write_text("base: tiny.yaml\nparameters:\n  robots.mass: [1\n")
    with pytest.raises(SweepError, match="YAML syntax error"):
        load_sweep(sweep)


def test_base_is_relative_to_the_sweep_file(tmp_path: Path) -> None:
    (tmp_path / "paper").mkdir()
    (tmp_path / "sweeps").mkdir()
    (tmp_path / "paper" / "tiny.yaml").write_text(TINY)
    sweep = tmp_path / "sweeps" / "s.yaml"
    sweep.write_text("base: ../paper/tiny.yaml\nparameters: {robots.mass: [1, 2]}\n")
    spec = load_sweep(sweep)
    assert Path(spec.base) == (tmp_path / "paper" / "tiny.yaml").resolve()
    assert len(expand(spec)) == 2
