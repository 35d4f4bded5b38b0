"""`range: auto` for repulsion: δ from the Appendix's walk and N, and a law that spreads."""

from __future__ import annotations

import json
import warnings
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import SCENARIOS, cli, one_error_line

from swarm_pymunk import load_scenario
from swarm_pymunk.errors import ScenarioWarning
from swarm_pymunk.laws.autorange import (
    FLOOR,
    NEIGHBOURS,
    PUSH,
    SLACK,
    auto_law,
    fitting_spacing,
    spacing_capacity,
)
from swarm_pymunk.shapes.analytic import Circle
from swarm_pymunk.shapes.capacity import tangent_circle_count

FIG4C = SCENARIOS / "paper" / "fig4c-star-repulsion.yaml"


def test_fitting_spacing_on_a_circle_is_the_chord_of_n_equal_arcs() -> None:
    """On a circle N robots stand pairwise δ apart while δ <= the chord 2R sin(π/N)."""
    for n in (5, 12, 40):
        delta = fitting_spacing(Circle((0.0, 0.0), 10.0), n)
        assert delta == pytest.approx(20.0 * np.sin(np.pi / n), rel=5e-3)
        t = np.linspace(0, 2 * np.pi, 20000, endpoint=False)
        ring = 10.0 * np.column_stack([np.cos(t), np.sin(t)])
        assert spacing_capacity([ring], 0.99 * delta) >= n > spacing_capacity([ring], 1.02 * delta)


def test_spacing_capacity_counts_the_far_side_of_a_thin_stroke() -> None:
    """A 20 m x 0.3 m bar: robots 2 m apart fit along one side only (11 on a 20 m line, the
    ends within 0.3 m), where the Appendix's walk of consecutive circles counts both sides."""
    x = np.linspace(0.0, 20.0, 2001)
    bottom, top = np.column_stack([x, 0 * x]), np.column_stack([x, 0 * x + 0.3])
    bar = np.vstack([bottom, top[::-1]])
    assert spacing_capacity([bar], 2.0) == 11
    assert tangent_circle_count(bar, 1.0) >= 20


def test_the_auto_law_bounds_its_push_and_its_stiffness() -> None:
    """Force at the floor <= PUSH · 2 k_s δ, and NEIGHBOURS · stiffness · T <= c there; the
    gain is the larger one that keeps both (one of them binds)."""
    for delta, period, damping in ((4.0, 0.01, 1.0), (2.0, 0.01, 1.0), (1.0, 0.2, 0.5)):
        law = auto_law(delta, 4, period, 1.0, damping)
        assert law["cutoff"] == "smooth" and law["floor"] == pytest.approx(FLOOR * delta)
        r, h, gain = law["floor"], 1e-6, law["gain"]

        def force(x: float, gain: float = gain, delta: float = delta) -> float:
            return gain * 4 * (x**-5 - delta**-5)  # the smooth cutoff's force, per kg

        stiffness = (force(r - h) - force(r + h)) / (2 * h)  # by finite differences
        push = force(r) / (PUSH * 2.0 * delta)
        hold = NEIGHBOURS * stiffness * period / damping
        assert push <= 1 + 1e-9 and hold <= 1 + 1e-6
        assert max(push, hold) == pytest.approx(1.0, rel=1e-6)


def _random_word(rng: np.random.Generator, k: int) -> str:
    return "".join(rng.choice(list("ABCDEFGHJKLMNOPRSTUVWXYZ"), k))


def test_the_swarm_energy_never_grows_on_ideal_points_with_the_auto_law(tmp_path: Path) -> None:
    """E of eq. 8 (smooth cutoff, the floor's linear potential included) never rises above its
    start and falls frame after frame, for random words and starts, without max_force (the
    unbounded law it replaces flung the swarm apart: E rose from about 30 to 28,000).

    The first frame may rise by ½ Σ|u|² dt² per step: pymunk moves bodies with the old
    velocity before adding the new acceleration, and robots at rest have no damping yet.
    """
    from swarm_pymunk import simulate

    rng = np.random.default_rng(2)
    for k in range(2):
        word = _random_word(rng, 2)
        sc = {
            "name": f"e{k}", "seed": int(rng.integers(1000)), "duration": 6.0,
            "physics": {"collisions": False},
            "control": {"interactions": [{"kind": "repulsion", "range": "auto"}]},
            "robots": {
                "count": 24, "radius": 0.2,
                "start": {"kind": "uniform", "box": [-9, -6, 9, 6], "min_spacing": 0.3},
            },
            "shape": {"kind": "text", "text": word, "height": 8.0},
            "record": {"every": 0.1},
        }  # fmt: skip
        (tmp_path / f"e{k}.yaml").write_text(yaml.safe_dump(sc))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", ScenarioWarning)
            result = simulate(load_scenario(tmp_path / f"e{k}.yaml"))
        e = np.asarray(result.series["energy"])
        assert np.all(np.isfinite(e)) and e[0] > 0 and e[-1] < 0.5 * e[0], word
        assert np.max(e) <= 1.01 * e[0], word
        assert np.max(np.diff(e[1:])) <= 0.0, (word, float(np.max(np.diff(e[1:]))))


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


HELD_OUT = {  # a word no shipped file uses, 60 robots from a random start, with max_force
    "name": "held-out", "seed": 1, "duration": 60.0,
    "physics": {"collisions": False},
    "control": {"max_force": 10.0, "interactions": [{"kind": "repulsion", "range": "auto"}]},
    "robots": {
        "count": 60, "radius": 0.25,
        "start": {"kind": "uniform", "box": [-25, -8, 25, 8], "min_spacing": 0.8},
    },
    "shape": {"kind": "text", "text": "SWARM", "height": 10.0, "font": "DejaVu Sans"},
    "metrics": {"tolerance": 0.2},
    "record": {"every": 0.5},
}  # fmt: skip


def _glyph_outlines(text: str, height: float) -> list[np.ndarray]:
    """The glyphs' own outlines (the font's Bézier curves, not the fitted zero set the robots
    are steered to), scaled so that their bounding box is `height` tall, centred on 0."""
    from swarm_pymunk.shapes.text import text_contours

    polys = [np.asarray(p, dtype=float) for p in text_contours(text, "DejaVu Sans")]
    every = np.concatenate(polys)
    lo, hi = every.min(axis=0), every.max(axis=0)
    scale = height / (hi[1] - lo[1])
    return [(p - 0.5 * (lo + hi)) * scale for p in polys]


def _distance_to_polygons(q: np.ndarray, polys: list[np.ndarray]) -> np.ndarray:
    """(N,) distance from each point of q (N, 2) to the nearest edge of the closed polygons."""
    a = np.concatenate(polys)
    b = np.concatenate([np.roll(p, -1, axis=0) for p in polys])
    u = b - a
    t = np.einsum("nmk,mk->nm", q[:, None, :] - a[None], u) / np.einsum("mk,mk->m", u, u)
    foot = a[None] + np.clip(t, 0.0, 1.0)[..., None] * u[None]
    return np.min(np.hypot(*(foot - q[:, None, :]).transpose(2, 0, 1)), axis=1)


def _coverage_by_sampling(q: np.ndarray, outlines: list[np.ndarray], tol: float) -> float:
    """Coverage counted on 1 cm samples of the outlines.

    A sample is covered when a robot within `tol` of the outlines (its nearest sample) has
    that sample on the same outline within half a share (L / 2N) of arc of it: the metric's
    definition, computed another way (samples, not a union of intervals).
    """
    dense, arcs, owner, lengths = [], [], [], []
    for k, p in enumerate(outlines):
        closed = np.vstack([p, p[:1]])
        seg = np.hypot(*np.diff(closed, axis=0).T)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        t = np.arange(0.0, s[-1], 0.01)
        dense.append(
            np.column_stack([np.interp(t, s, closed[:, 0]), np.interp(t, s, closed[:, 1])])
        )
        arcs.append(t)
        owner.append(np.full(len(t), k))
        lengths.append(s[-1])
    pts, arc, own = np.concatenate(dense), np.concatenate(arcs), np.concatenate(owner)
    lengths = np.asarray(lengths)
    half = 0.5 * lengths.sum() / len(q)
    covered = np.zeros(len(pts), dtype=bool)
    for x in q:
        d = np.hypot(*(pts - x).T)
        j = int(np.argmin(d))
        if d[j] > tol:
            continue
        mine = own == own[j]
        gap = np.abs(arc[mine] - arc[j])
        gap = np.minimum(gap, lengths[own[j]] - gap)
        covered[np.flatnonzero(mine)[gap <= half]] = True
    return float(covered.mean())


def test_auto_on_a_held_out_word_puts_the_robots_on_its_outline(tmp_path: Path) -> None:
    """Through the command: >= 90 % of the robots end on ∂S, and `coverage` agrees with one
    counted on the glyphs' own outlines."""
    (tmp_path / "w.yaml").write_text(yaml.safe_dump(HELD_OUT, sort_keys=False))
    r = cli("run", "w.yaml", "--out", "run", "--video", "none", "--quiet", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    metrics = json.loads((tmp_path / "run" / "metrics.json").read_text())
    assert metrics["on_boundary_fraction"] >= 0.9
    assert metrics["energy_increase_max"] == 0.0  # with max_force too, E never rose
    from swarm_pymunk.results.result import Result

    q = Result.load(tmp_path / "run").positions[-1]
    outlines = _glyph_outlines("SWARM", 10.0)
    d = _distance_to_polygons(q, outlines)
    assert np.mean(d <= 0.25) >= 0.9  # on the glyphs' own outline too (fit error < 5 cm)
    independent = _coverage_by_sampling(q, outlines, 0.25)
    assert metrics["coverage"] == pytest.approx(independent, abs=0.01)


def test_check_sizes_auto_by_the_rule_auto_uses(tmp_path: Path) -> None:
    """`check` of an auto law reports N_fit of the pairwise rule and says ok for the N auto
    sized for (it used to say 'too many' by circles of radius δ); too many robots to stand
    two body diameters apart are refused up front, with the largest N that fits."""
    (tmp_path / "w.yaml").write_text(yaml.safe_dump(HELD_OUT, sort_keys=False))
    r = cli("check", "w.yaml", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "N_fit = " in r.stdout and "N = 60: ok" in r.stdout
    assert "do not fit" not in r.stderr and "too many" not in r.stdout
    big = cli("check", "w.yaml", "--set", "robots.count=400", cwd=tmp_path)
    assert big.returncode == 2
    line = one_error_line(big)
    assert "control.interactions" in line and "N = 400" in line
    most = int(line.split("at most N = ")[1].split()[0])
    assert 60 < most < 400
    assert cli("check", "w.yaml", "--set", f"robots.count={most}", cwd=tmp_path).returncode == 0


def test_a_glyph_error_under_auto_names_the_shape_key_and_a_fitting_font(tmp_path: Path) -> None:
    for text, font in (("HI \U0001f916", "Noto Emoji"), ("HI \u0905", "Devanagari")):
        sc = {**HELD_OUT, "shape": {**HELD_OUT["shape"], "text": text}}
        (tmp_path / "g.yaml").write_text(yaml.safe_dump(sc, allow_unicode=True))
        r = cli("check", "g.yaml", cwd=tmp_path)
        assert r.returncode == 2
        line = one_error_line(r)
        assert "shape.text" in line and "control.interactions" not in line
        if "no installed font has them" in line:
            assert font in line and "CJK" not in line
