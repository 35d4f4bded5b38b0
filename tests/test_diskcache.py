"""The disk cache of fitted shapes: hits are bit-for-bit, damage is recomputed, off is off."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from swarm_pymunk.shapes.diskcache import cache_dir, cached_arrays
from swarm_pymunk.shapes.tps import fit_tps


@pytest.fixture
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("SWARM_PYMUNK_CACHE", str(tmp_path / "cache"))
    return tmp_path / "cache"


def _points(seed: int = 0, m: int = 60) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    return rng.uniform(-5, 5, (m, 2)), rng.normal(size=m)


def test_a_hit_returns_exactly_what_was_computed_and_does_not_recompute(cache):
    calls = []

    def compute():
        calls.append(1)
        return {"x": np.arange(5.0) / 3.0}

    first = cached_arrays("demo-v1", (np.ones(3), "a"), compute, ("x",))
    second = cached_arrays("demo-v1", (np.ones(3), "a"), compute, ("x",))
    assert len(calls) == 1
    assert first["x"].tobytes() == second["x"].tobytes()
    other = cached_arrays("demo-v1", (np.ones(3), "b"), compute, ("x",))  # other inputs: a miss
    assert len(calls) == 2 and other["x"].tobytes() == first["x"].tobytes()
    assert len(list((cache / "demo").glob("*.npz"))) == 2


def test_a_cached_tps_fit_is_bit_for_bit_the_fresh_one(cache):
    pts, vals = _points()
    fresh = fit_tps(pts, vals)
    entries = list((cache / "tps").glob("*.npz"))
    assert len(entries) == 1
    cached = fit_tps(pts, vals)
    for name in ("centers", "weights", "affine", "shift"):
        assert getattr(cached, name).tobytes() == getattr(fresh, name).tobytes()
    q = np.random.default_rng(1).uniform(-6, 6, (200, 2))
    assert np.array_equal(cached.evaluate(q)[0], fresh.evaluate(q)[0])


def test_a_damaged_entry_is_recomputed_and_replaced(cache):
    pts, vals = _points(2)
    fresh = fit_tps(pts, vals)
    (entry,) = (cache / "tps").glob("*.npz")
    entry.write_bytes(b"not an npz file")
    again = fit_tps(pts, vals)
    assert again.weights.tobytes() == fresh.weights.tobytes()
    with np.load(entry) as z:  # replaced by a good entry
        assert z["coeffs"].shape == (len(pts) + 3,)


def test_off_means_nothing_is_written(tmp_path, monkeypatch):
    monkeypatch.setenv("SWARM_PYMUNK_CACHE", "off")
    monkeypatch.setenv("HOME", str(tmp_path))
    monkeypatch.delenv("XDG_CACHE_HOME", raising=False)
    assert cache_dir() is None
    fit_tps(*_points(3))
    assert not any(tmp_path.rglob("*.npz"))


def test_an_unwritable_cache_directory_only_costs_time(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("a file where the cache directory would go")
    monkeypatch.setenv("SWARM_PYMUNK_CACHE", str(blocker / "cache"))
    pts, vals = _points(4)
    assert fit_tps(pts, vals).weights.shape == (len(pts),)


def test_the_default_location_follows_xdg(tmp_path, monkeypatch):
    monkeypatch.delenv("SWARM_PYMUNK_CACHE", raising=False)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert cache_dir() == tmp_path / "xdg" / "swarm_pymunk"


def test_a_second_check_of_a_letter_reuses_the_fit(tmp_path, monkeypatch):
    """Through the command: the second `check` writes no new entry and says the same."""
    from conftest import SCENARIOS

    env = dict(__import__("os").environ, SWARM_PYMUNK_CACHE=str(tmp_path / "cache"))
    cmd = [
        sys.executable,
        "-m",
        "swarm_pymunk",
        "check",
        str(SCENARIOS / "paper/fig3-letter-P.yaml"),
    ]
    first = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    entries = sorted(p.name for p in (tmp_path / "cache").rglob("*.npz"))
    second = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    assert first.returncode == second.returncode == 0, first.stderr + second.stderr
    assert entries and sorted(p.name for p in (tmp_path / "cache").rglob("*.npz")) == entries
    assert first.stdout == second.stdout and first.stderr == second.stderr
