"""Malformed scenarios: exit code 2 and one line naming the problem, never a traceback."""

import copy

import pytest
import yaml
from conftest import cli_batch

from swarm_pymunk import ScenarioError, load_scenario

GOOD = {
    "name": "good",
    "duration": 1.0,
    "robots": {"count": 6, "radius": 0.3, "start": {"kind": "ring", "radius": 12}},
    "shape": {"kind": "star", "radius": 14},
    "control": {
        "interactions": [
            {"kind": "repulsion", "range": 2.0},
            {"kind": "proximity", "range": 20.0, "graph": "ring"},
        ]
    },
}


def bad(path, value):
    d = copy.deepcopy(GOOD)
    node = d
    parts = path.split(".")
    for p in parts[:-1]:
        node = node[int(p)] if isinstance(node, list) else node.setdefault(p, {})
    last = parts[-1]
    if value is DELETE:
        del node[last]
    elif isinstance(node, list):
        node[int(last)] = value
    else:
        node[last] = value
    return yaml.safe_dump(d)


DELETE = object()

CASES = {
    # wrong types
    "count-string": (bad("robots.count", "many"), "robots.count"),
    "count-float": (bad("robots.count", 3.5), "robots.count"),
    "count-bool": (bad("robots.count", True), "robots.count"),
    "radius-list": (bad("robots.radius", [1, 2]), "robots.radius"),
    "dt-string": (bad("physics.dt", "fast"), "physics.dt"),
    "center-scalar": (bad("shape.center", 3), "shape.center"),
    "interactions-mapping": (
        bad("control.interactions", {"kind": "repulsion"}),
        "control.interactions",
    ),
    "collisions-string": (bad("physics.collisions", "maybe"), "physics.collisions"),
    # missing required keys
    "no-robots": (bad("robots", DELETE), "robots"),
    "no-shape": (bad("shape", DELETE), "shape"),
    "no-count": (bad("robots.count", DELETE), "robots.count"),
    "no-start": (bad("robots.start", DELETE), "robots.start"),
    "no-star-radius": (bad("shape.radius", DELETE), "shape.radius"),
    "no-shape-kind": (bad("shape.kind", DELETE), "shape"),
    # unknown keys at every level
    "unknown-top": (bad("robot", {"count": 3}), "robot"),
    "unknown-physics": (bad("physics.dtt", 0.01), "physics.dtt"),
    "unknown-robots": (bad("robots.mas", 2.0), "robots.mas"),
    "unknown-start": (bad("robots.start.radus", 3.0), "robots.start.radus"),
    "unknown-shape": (bad("shape.lobe", 5), "shape.lobe"),
    "unknown-interaction": (bad("control.interactions.0.rang", 2.0), "control.interactions.0.rang"),
    "unknown-sensing": (bad("sensing.noise", 0.1), "sensing.noise"),
    "unknown-kind": (bad("shape.kind", "sta"), "shape.kind"),
    "unknown-interaction-kind": (
        bad("control.interactions.0.kind", "attraction"),
        "control.interactions.0.kind",
    ),
    # zero / negative / NaN / inf values
    "count-zero": (bad("robots.count", 0), "robots.count"),
    "count-negative": (bad("robots.count", -3), "robots.count"),
    "mass-negative": (bad("robots.mass", -1.0), "robots.mass"),
    "radius-zero": (bad("robots.radius", 0.0), "robots.radius"),
    "dt-zero": (bad("physics.dt", 0.0), "physics.dt"),
    "dt-negative": (bad("physics.dt", -0.01), "physics.dt"),
    "duration-nan": (bad("duration", float("nan")), "duration"),
    "duration-inf": (bad("duration", float("inf")), "duration"),
    "star-radius-inf": (bad("shape.radius", float("inf")), "shape.radius"),
    "damping-zero": (bad("control.damping", 0.0), "control.damping"),
    "odd-k1": (bad("control.interactions.0.exponent", 3), "control.interactions.0.exponent"),
    "band-above-eps": (bad("control.interactions.1.band", 25.0), "control.interactions.1.band"),
    "period-not-multiple": (bad("control.period", 0.015), "control.period"),
    "elasticity-above-one": (bad("robots.elasticity", 1.5), "robots.elasticity"),
    "dropout-one": (bad("sensing.dropout", 1.0), "sensing.dropout"),
    "amplitude-one": (bad("shape.amplitude", 1.0), "shape.amplitude"),
    # absurd counts / infeasible starts
    "absurd-count": (
        bad("robots.start", {"kind": "uniform", "box": [0, 0, 2, 2]}).replace(
            "count: 6", "count: 100000"
        ),
        "robots.start",
    ),
    "overlapping-start": (
        bad(
            "robots.start",
            {"kind": "positions", "xy": [[0, 0], [0.1, 0], [5, 5], [6, 6], [7, 7], [8, 8]]},
        ),
        "robots.start",
    ),
    "positions-count-mismatch": (
        bad("robots.start", {"kind": "positions", "xy": [[0, 0], [1, 1]]}),
        "robots.start.xy",
    ),
    "edge-beyond-epsilon": (
        bad("control.interactions.1.range", 6.0).replace("band: null", ""),
        "control.interactions.1.graph",
    ),
    "box-inverted": (
        bad("robots.start", {"kind": "uniform", "box": [5, 5, 0, 0]}),
        "robots.start.box",
    ),
    "edge-index-out-of-range": (
        bad("control.interactions.1.graph", {"edges": [[0, 9]]}),
        "control.interactions.1.graph.edges.0",
    ),
    # syntax and shape of the file
    "yaml-syntax": ("robots: {count: 3\nshape: [", "line"),
    "empty-file": ("", "empty"),
    "non-mapping-root": ("- 1\n- 2\n", "mapping"),
    "scalar-root": ("42\n", "mapping"),
    "tabs": ("robots:\n\tcount: 3\n", "tab"),
    "bad-base": ("base: does-not-exist.yaml\n", "not found"),
}


@pytest.fixture(scope="module")
def cli_results(tmp_path_factory):
    """Run every case through the real command, four subprocesses at a time."""

    def case(text: str):
        def prepare(d):
            (d / "bad.yaml").write_text(text)
            return ["run", str(d / "bad.yaml"), "--video", "none", "--quiet"]

        return prepare

    return cli_batch(tmp_path_factory, {name: case(CASES[name][0]) for name in CASES})


@pytest.mark.parametrize("case", sorted(CASES))
def test_malformed_scenario_exit_2_one_line(cli_results, case):
    r, workdir = cli_results[case]
    needle = CASES[case][1]
    assert r.returncode == 2, (r.stdout, r.stderr)
    err = [line for line in r.stderr.splitlines() if not line.startswith("warning:")]
    assert len(err) == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert needle in err[0], err[0]
    assert not (workdir / "renders").exists()


def test_there_are_at_least_40_cases():
    assert len(CASES) >= 40


def test_error_messages_name_line_value_and_suggestion(tmp_path):
    p = tmp_path / "s.yaml"
    p.write_text(
        "robots:\n  count: -3\n  start: {kind: ring, radius: 5}\nshape: {kind: circle, radius: 4}\n"
    )
    with pytest.raises(ScenarioError) as e:
        load_scenario(p)
    assert "robots.count (line 2)" in str(e.value) and "-3" in str(e.value)
    p.write_text(
        "robots:\n  count: 3\n  start: {kind: ring, radius: 5}\n  mas: 2\n"
        "shape: {kind: circle, radius: 4}\n"
    )
    with pytest.raises(
        ScenarioError, match=r"robots\.mas \(line 4\): unknown key; did you mean 'mass'\?"
    ):
        load_scenario(p)


@pytest.mark.parametrize(
    "path,value,key",
    [
        ("robots.mass", -1.0, "robots.mass"),
        ("robots.radius", -0.2, "robots.radius"),
        ("control.interactions.0.exponent", 5, "control.interactions.0.exponent"),
        ("control.interactions.1.band", 30.0, "control.interactions.1.band"),
        ("physics.dt", 0.0, "physics.dt"),
        ("control.period", 0.025, "control.period"),
    ],
)
def test_python_api_raises_value_error_naming_the_key(path, value, key):
    with pytest.raises(ValueError, match=key.replace(".", r"\.")):
        load_scenario(GOOD, {path: value})


def test_infeasible_start_raises_value_error_naming_robots():
    from swarm_pymunk import simulate

    sc = load_scenario(
        GOOD,
        {
            "robots.start": {
                "kind": "positions",
                "xy": [[0, 0], [0.2, 0], [5, 5], [6, 6], [7, 7], [8, 8]],
            }
        },
    )
    with pytest.raises(ValueError, match="robots 0 and 1 overlap"):
        simulate(sc)
    sc = load_scenario(GOOD, {"control.interactions.1.range": 5.0})
    with pytest.raises(ValueError, match=r"control\.interactions\.1\.graph.*\[0, 1\]"):
        simulate(sc)
