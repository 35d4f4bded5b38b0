"""`range: auto` for repulsion: δ from the Appendix's walk and N, and a law that spreads."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import SCENARIOS, cli

from swarm_pymunk import load_scenario
from swarm_pymunk.errors import ScenarioWarning
from swarm_pymunk.laws.autorange import FLOOR, SLACK, STEP, auto_law, fitting_spacing
from swarm_pymunk.shapes.analytic import Circle
from swarm_pymunk.shapes.capacity import tangent_circle_count

FIG4C = SCENARIOS / "paper" / "fig4c-star-repulsion.yaml"


def test_fitting_spacing_on_a_circle_is_the_chord_of_n_equal_arcs() -> None:
    """On a circle N circles of radius d fit while 2d <= the chord 2R sin(π/N) (Appendix)."""
    for n in (5, 12, 40):
        delta = fitting_spacing(Circle((0.0, 0.0), 10.0), n)
        assert delta == pytest.approx(20.0 * np.sin(np.pi / n), rel=2e-3)
        t = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
        ring = 10.0 * np.column_stack([np.cos(t), np.sin(t)])
        assert (
            tangent_circle_count(ring, 0.499 * delta)
            >= n
            > tangent_circle_count(ring, 0.51 * delta)
        )


def test_the_auto_law_is_stiff_to_the_hold_step_at_its_floor() -> None:
    law = auto_law(4.0, 4, 0.01)
    assert law["cutoff"] == "smooth" and law["floor"] == pytest.approx(FLOOR * 4.0)
    # ω² = gain k (k + 1) floor^-(k+2), by finite differences of the force gain k r^-(k+1)
    r, h = law["floor"], 1e-6
    force = lambda x: law["gain"] * 4 * x**-5  # noqa: E731
    stiffness = (force(r - h) - force(r + h)) / (2 * h)
    assert np.sqrt(stiffness) * 0.01 == pytest.approx(STEP, rel=1e-6)


def test_auto_is_resolved_on_load_and_warns_about_what_it_replaces() -> None:
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        sc = load_scenario(FIG4C, {"control.interactions.0.range": "auto"})
    rep = sc.control.repulsion
    assert isinstance(rep.range, float) and rep.cutoff == "smooth"
    assert rep.range == pytest.approx(SLACK * 4.354, rel=2e-3)  # L = 176 m, N = 40
    assert sc.sensing_range == rep.range
    assert any("auto sets cutoff" in str(w.message) for w in got)  # fig4c says hard
    capped = load_scenario(FIG4C, {"control.interactions.0.range": "auto", "sensing.range": 3.0})
    assert capped.control.repulsion.range == 3.0


def test_a_bad_auto_value_is_one_line_naming_the_key(tmp_path: Path) -> None:
    r = cli("check", str(FIG4C), "--set", "control.interactions.0.range=automatic")
    assert r.returncode == 2 and "control.interactions.0.range" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


def test_fig4c_with_auto_covers_the_star_within_its_120_s(tmp_path: Path) -> None:
    """The issue's command: coverage >= 0.9 and every robot on ∂S at the end (paper δ: 0.54)."""
    out = tmp_path / "run"
    r = cli(
        "run", str(FIG4C), "--set", "control.interactions.0.range=auto",
        "--out", str(out), "--video", "none", "--quiet",
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["final_time"] == pytest.approx(120.0)
    assert metrics["coverage"] >= 0.9
    assert metrics["on_boundary_fraction"] == 1.0 and metrics["converged_time"] is not None
    resolved = yaml.safe_load((out / "scenario.yaml").read_text())
    assert resolved["control"]["interactions"][0]["range"] == pytest.approx(4.136, abs=2e-3)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ScenarioWarning)
        again = load_scenario(out / "scenario.yaml")  # the resolved file reloads as numbers
    assert again.control.repulsion.range == resolved["control"]["interactions"][0]["range"]
