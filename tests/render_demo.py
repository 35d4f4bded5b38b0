"""Test fixture: a synthetic Result (no physics) for the renderer's tests and benchmark.

Robots glide from their scenario start onto evenly spaced points of the target boundary
along exponentially damped spirals; series are computed from the shape, so HUD and
metrics plots have real numbers to show.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from swarm_pymunk.input.scenario import Scenario
from swarm_pymunk.results.result import Result


def demo_scenario(count: int = 40, radius: float = 14.0, **extra: Any) -> Scenario:
    """A Fig. 4-like scenario: `count` robots from a ring of radius 5 onto a 5-lobed star."""
    from swarm_pymunk.input.scenario import load_scenario

    spec: dict[str, Any] = {
        "name": "demo-star",
        "duration": 20.0,
        "robots": {"count": count, "radius": 0.3, "start": {"kind": "ring", "radius": 5.0}},
        "shape": {"kind": "star", "radius": radius, "amplitude": 0.2, "lobes": 5},
        "control": {"interactions": [{"kind": "repulsion", "range": 2.0}]},
    }
    spec.update(extra)
    return load_scenario(spec)


def _start_positions(scenario: Scenario, rng: np.random.Generator) -> np.ndarray:
    n = scenario.robots.count
    start = scenario.robots.start
    match start.kind:
        case "positions":
            return np.asarray(start.xy, dtype=float)
        case "ring":
            th = start.phase + 2 * np.pi * np.arange(n) / n
            r = start.radius + rng.uniform(-start.jitter, start.jitter, n)
            return np.asarray(start.center) + np.column_stack([r * np.cos(th), r * np.sin(th)])
        case "uniform":
            x0, y0, x1, y1 = start.box
            return np.column_stack([rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)])
        case _:
            side = int(np.ceil(np.sqrt(n)))
            spacing = start.spacing or 2.5 * scenario.robots.max_radius
            g = np.stack(np.meshgrid(np.arange(side), np.arange(side)), -1).reshape(-1, 2)[:n]
            return np.asarray(start.center) + (g - (side - 1) / 2) * spacing


def demo_result(
    scenario: Scenario | None = None,
    *,
    frames: int | None = None,
    seed: int = 0,
    stragglers: float = 0.1,
) -> Result:
    """Build a Result by interpolation (no simulation).

    Args:
        scenario: what to draw; default `demo_scenario()`.
        frames: saved frames T; default duration / record.every + 1.
        seed: seed of the per-robot time constants.
        stragglers: fraction of robots that are still off the boundary at the end.

    Returns:
        A completed Result with positions (T, N, 2) and the series the renderer reads.
    """
    from swarm_pymunk.render.data import ShapeCache, shape_indices
    from swarm_pymunk.shapes.base import boundary_distance

    scenario = scenario if scenario is not None else demo_scenario()
    rng = np.random.default_rng(seed)
    n = scenario.robots.count
    t_end = scenario.duration
    t_count = frames if frames is not None else int(round(t_end / scenario.record.every)) + 1
    times = np.linspace(0.0, t_end, t_count)
    start = _start_positions(scenario, rng)
    shapes = ShapeCache(scenario)
    shape = shapes[0]
    # Targets: boundary points in the order of the robots' start angles (no crossings).
    line = np.concatenate(shape.boundary(max(4 * n, 400)))
    step = np.hypot(*np.diff(line, axis=0).T)
    arc = np.concatenate([[0.0], np.cumsum(step)])
    centre = np.mean(line, axis=0)
    order = np.argsort(np.arctan2(*(start - centre).T[::-1]))
    slots = np.searchsorted(arc, np.linspace(0.0, arc[-1], n, endpoint=False))
    slots = np.roll(slots, -int(np.argmin(np.arctan2(*(line[slots] - centre).T[::-1]))))
    target = np.empty_like(start)
    target[order] = line[np.clip(slots, 0, len(line) - 1)]
    tau = rng.uniform(0.12, 0.25, n) * t_end
    slow = rng.random(n) < stragglers
    tau[slow] = 2.0 * t_end  # stragglers: still travelling at the end
    swirl = rng.uniform(-1.2, 1.2, n)
    decay = np.exp(-times[:, None] / tau[None, :])  # (T, N)
    d0 = start - target
    ang = swirl[None, :] * (1.0 - decay)
    c, s = np.cos(ang), np.sin(ang)
    rel = (
        np.stack([c * d0[:, 0] - s * d0[:, 1], s * d0[:, 0] + c * d0[:, 1]], axis=-1)
        * decay[..., None]
    )
    positions = target[None] + rel
    velocities = np.gradient(positions, times, axis=0).astype(np.float32)
    alive = np.ones((t_count, n), dtype=bool)
    flat = positions.reshape(-1, 2)
    s_val = shape.value(flat).reshape(t_count, n)
    err = boundary_distance(shape, flat).reshape(t_count, n)
    speed = np.linalg.norm(velocities, axis=-1)
    series = {
        "phi_S": np.sum(s_val**2, axis=1),
        "energy": np.sum(s_val**2, axis=1) + 0.5 * np.sum(speed**2, axis=1),
        "boundary_error_max": err.max(axis=1),
        "boundary_error_mean": err.mean(axis=1),
        "max_speed": speed.max(axis=1).astype(float),
        "min_distance": _min_distance(positions),
    }
    result = Result(
        scenario=scenario,
        times=times,
        positions=positions,
        velocities=velocities,
        forces=np.zeros_like(velocities),
        alive=alive,
        edges=np.zeros((0, 2), dtype=np.int64),
        series=series,
        metrics={"boundary_error_max": float(err[-1].max())},
    )
    result.series["shape_index"] = shape_indices(result).astype(float)
    return result


def _min_distance(positions: np.ndarray) -> np.ndarray:
    from scipy.spatial import cKDTree

    out = np.empty(len(positions))
    for k, p in enumerate(positions):
        d, _ = cKDTree(p).query(p, k=2)
        out[k] = d[:, 1].min()
    return out


def still_result(spec: dict[str, Any], frames: int = 2, edges: list | None = None) -> Result:
    """Robots resting at the explicit start positions of scenario `spec` for `frames` frames."""
    from swarm_pymunk.input.scenario import load_scenario

    scenario = load_scenario(spec)
    xy = np.asarray(scenario.robots.start.xy, dtype=float)
    n = len(xy)
    zeros = np.zeros((frames, n, 2), dtype=np.float32)
    return Result(
        scenario=scenario,
        times=np.arange(frames) * scenario.record.every,
        positions=np.repeat(xy[None], frames, axis=0),
        velocities=zeros,
        forces=zeros,
        alive=np.ones((frames, n), dtype=bool),
        edges=np.asarray(edges if edges is not None else [], dtype=np.int64).reshape(-1, 2),
    )
