"""Every loop that depends on input values has a bound: a hostile value ends it, fast.

The loops whose count a value can drive without a cap of their own are tested here; a
value that would have driven one past its cap gives one line and exit 2 through the
command, or (for loops a scenario reaches only through the simulator's state) a finite
answer from the function in well under the time limit.
"""

from __future__ import annotations

import math
import threading
import time

import numpy as np
import pytest

from swarm_pymunk.atlas.refine import refine
from swarm_pymunk.laws.cells import min_pair_distance

LIMIT = 30.0
"""Seconds within which each bounded loop here ends (each ends in well under one)."""


def _ends(fn, limit: float = LIMIT):
    """fn()'s value, asserting it returns within `limit` s (a spinning loop fails the test)."""
    out: list = []
    worker = threading.Thread(target=lambda: out.append(fn()), daemon=True)
    t0 = time.monotonic()
    worker.start()
    worker.join(limit)
    assert not worker.is_alive(), f"still looping after {limit:g} s"
    assert time.monotonic() - t0 < limit
    return out[0]


@pytest.mark.parametrize("bad", [math.nan, math.inf, -math.inf])
def test_nearest_pair_of_a_non_finite_position_ends(bad):
    """The cell size grew ×4 until a pair was closer than the cell or the cell spanned the
    swarm: with a NaN or infinite position neither ever held, and the run hung on its
    first metrics frame."""
    q = np.random.default_rng(0).uniform(-5, 5, size=(40, 2))
    q[7, 1] = bad
    d, order = _ends(lambda: min_pair_distance(q, 0.5))
    assert math.isnan(d) and len(order) == 40


@pytest.mark.parametrize("guess", [math.nan, math.inf, 0.0, -1.0])
def test_nearest_pair_with_a_hostile_guess_is_exact(guess):
    q = np.random.default_rng(1).uniform(-5, 5, size=(60, 2))
    d, _ = _ends(lambda: min_pair_distance(q, guess))
    brute = min(math.dist(q[i], q[j]) for i in range(len(q)) for j in range(i + 1, len(q)))
    assert d == pytest.approx(brute, rel=1e-12)


def test_refinement_that_gets_no_run_back_stops():
    """A round whose runs all come back empty (every one refused) used to start the same
    round again forever; it stops, as out of budget, with the data it had."""
    calls = []

    def evaluate(cells):
        calls.append(len(cells))
        return []

    data = [(1.0, 0, True), (2.0, 1, False)]
    out = _ends(lambda: refine(evaluate, bracket=(1.0, 2.0), data=data, log=False, budget=60))
    assert out.stop == "budget" and out.runs == 0 and len(calls) == 1
    assert out.data == data


def _crossing_brute(p: np.ndarray) -> tuple[int, int] | None:
    """The first crossing pair in (k, m) order, one pair at a time (the reference)."""
    from swarm_pymunk.schema.polygon import _on, _orient

    n = len(p)
    a, b = p, np.roll(p, -1, axis=0)
    for k in range(n):
        nxt = (k + 1) % n
        if _orient(a[k], b[k], b[nxt]) == 0 and np.dot(b[k] - a[k], b[nxt] - a[nxt]) < 0:
            return (k, nxt) if k < nxt else (nxt, k)
        for m in range(k + 2, n):
            if k == 0 and m == n - 1:
                continue
            o1, o2 = _orient(a[k], b[k], a[m]), _orient(a[k], b[k], b[m])
            o3, o4 = _orient(a[m], b[m], a[k]), _orient(a[m], b[m], b[k])
            if (o1 * o2 < 0 and o3 * o4 < 0) or (
                (o1 == 0 and _on(a[k], b[k], a[m]))
                or (o2 == 0 and _on(a[k], b[k], b[m]))
                or (o3 == 0 and _on(a[m], b[m], a[k]))
                or (o4 == 0 and _on(a[m], b[m], b[k]))
            ):
                return k, m
    return None


@pytest.mark.parametrize("block", [7, 2**20])
def test_crossing_edges_in_blocks_finds_the_first_pair(monkeypatch, block):
    """The blocked search (edge boxes first) names the same first pair as one pair at a
    time, on polygons of integer points (many touch, fold back or are collinear)."""
    from swarm_pymunk.schema import polygon

    monkeypatch.setattr(polygon, "BLOCK_PAIRS", block)
    rng = np.random.default_rng(2)
    crossing = 0
    for t in range(400):
        n = int(rng.integers(3, 12))
        p = rng.integers(-3, 4, size=(n, 2)).astype(float)
        if t % 2:
            p = rng.uniform(-5, 5, size=(n, 2))
        p = p[np.r_[True, np.any(p[1:] != p[:-1], axis=1)]]  # as crossing_edges keeps them
        if len(p) > 1 and np.all(p[0] == p[-1]):
            p = p[:-1]
        if len(p) < 3:
            continue
        want = _crossing_brute(p)
        crossing += want is not None
        assert polygon.crossing_edges(p) == want, p.tolist()
    assert 100 < crossing < 390  # both kinds were tested


def test_a_polygon_at_the_vertex_cap_is_checked(tmp_path):
    """5000 vertices (the cap) on a circle: the self-crossing test was checked one edge at
    a time twice over (schema and shape), ~100 s of CPU; `check` now ends in seconds."""
    import yaml
    from conftest import cli

    from swarm_pymunk.schema.polygon import MAX_POLYGON_POINTS

    n = MAX_POLYGON_POINTS
    t = 2 * np.pi * np.arange(n) / n
    points = np.round(np.c_[10 * np.cos(t), 10 * np.sin(t)], 6).tolist()
    scenario = {
        "name": "many",
        "duration": 0.2,
        "robots": {"count": 6, "start": {"kind": "ring", "radius": 12}},
        "shape": {"kind": "polygon", "points": points},
        "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
    }
    (tmp_path / "p.yaml").write_text(yaml.safe_dump(scenario))
    r = cli("check", "p.yaml", cwd=tmp_path)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "valid scenario 'many'" in r.stdout
