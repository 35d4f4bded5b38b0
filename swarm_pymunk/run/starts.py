"""Initial conditions and per-robot parameters, drawn from the run's one generator."""

from __future__ import annotations

import math

import numpy as np
from scipy.spatial import cKDTree

from swarm_pymunk.schema.scenario import (
    ClusterStart,
    PositionsStart,
    RingStart,
    Robots,
    Spread,
    UniformStart,
)


def draw_per_robot(value: float | Spread, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n,) values: a scalar repeated, or uniform in [mean − spread, mean + spread]."""
    if isinstance(value, Spread):
        if value.spread == 0:
            return np.full(n, float(value.mean))
        return rng.uniform(value.mean - value.spread, value.mean + value.spread, n)
    return np.full(n, float(value))


def start_positions(robots: Robots, radii: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """(N, 2) start positions, m, for the `robots.start` block.

    Raises:
        ValueError: when the robots cannot be placed (box too small for the spacing).
    """
    n = robots.count
    spec = robots.start
    rmax = float(radii.max())
    match spec:
        case PositionsStart():
            xy = np.asarray(spec.xy, dtype=float).reshape(n, 2)
            return xy + rng.uniform(-spec.jitter, spec.jitter, (n, 2)) if spec.jitter else xy
        case RingStart():
            t = spec.phase + 2 * np.pi * np.arange(n) / n
            rad = spec.radius + (rng.uniform(-spec.jitter, spec.jitter, n) if spec.jitter else 0.0)
            return np.asarray(spec.center) + np.column_stack([rad * np.cos(t), rad * np.sin(t)])
        case ClusterStart():
            spacing = spec.spacing if spec.spacing is not None else 2.5 * rmax
            return _hex_cluster(n, np.asarray(spec.center, float), spacing, spec.jitter, rmax, rng)
        case UniformStart():
            spacing = spec.min_spacing if spec.min_spacing is not None else 2.2 * rmax
            return _uniform(n, spec.box, spacing, rng)
    raise ValueError(f"unknown start kind {spec.kind!r}")  # pragma: no cover


def _hex_cluster(
    n: int, center: np.ndarray, spacing: float, jitter: float, rmax: float, rng: np.random.Generator
) -> np.ndarray:
    k = int(math.ceil(math.sqrt(n))) + 2
    ii, jj = np.meshgrid(np.arange(-k, k + 1), np.arange(-k, k + 1))
    pts = (
        np.column_stack([(ii + 0.5 * (jj % 2)).ravel(), (jj * math.sqrt(3) / 2).ravel()]) * spacing
    )
    d = np.hypot(pts[:, 0], pts[:, 1])
    order = np.lexsort((np.arctan2(pts[:, 1], pts[:, 0]), np.round(d, 9)))
    pts = pts[order[:n]]
    if jitter > 0:
        gap = max(spacing - 2 * rmax, 0.0) / 2
        pts = pts + rng.uniform(-1, 1, pts.shape) * (jitter * gap / math.sqrt(2))
    return center + pts


def _uniform(n: int, box, spacing: float, rng: np.random.Generator) -> np.ndarray:
    """Greedy rejection sampling (setup only) with a cell hash; deterministic for the rng."""
    x0, y0, x1, y1 = box
    # hexagonal packing of discs of diameter `spacing` bounds what can fit at all
    fit = (x1 - x0 + spacing) * (y1 - y0 + spacing) / (spacing * spacing * math.sqrt(3) / 2)
    if n > fit:
        raise ValueError(
            f"cannot place {n} robots {spacing:g} m apart in box {list(box)}: at most about "
            f"{int(fit)} fit"
        )
    cells: dict[tuple[int, int], list[int]] = {}
    pts: list[tuple[float, float]] = []
    s2 = spacing * spacing
    stalled = 0
    for _ in range(200):
        before = len(pts)
        cand = rng.uniform((x0, y0), (x1, y1), size=(max(4 * (n - len(pts)), 16), 2))
        for cx, cy in cand.tolist():
            key = (int(cx // spacing), int(cy // spacing))
            clear = True
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    for k in cells.get((key[0] + dx, key[1] + dy), ()):
                        px, py = pts[k]
                        if (px - cx) ** 2 + (py - cy) ** 2 < s2:
                            clear = False
                            break
            if clear:
                cells.setdefault(key, []).append(len(pts))
                pts.append((cx, cy))
                if len(pts) == n:
                    return np.asarray(pts)
        stalled = stalled + 1 if len(pts) == before else 0
        if stalled >= 3:
            break
    raise ValueError(
        f"cannot place {n} robots {spacing:g} m apart in box {list(box)} (placed {len(pts)})"
    )


def overlapping_pairs(q: np.ndarray, radii: np.ndarray) -> np.ndarray:
    """Pairs (K, 2) of robots whose bodies overlap at positions q (N, 2)."""
    if len(q) < 2:
        return np.zeros((0, 2), dtype=np.int64)
    pairs = cKDTree(q).query_pairs(2 * float(radii.max()), output_type="ndarray")
    if len(pairs) == 0:
        return pairs
    d = np.hypot(*(q[pairs[:, 0]] - q[pairs[:, 1]]).T)
    return pairs[d < radii[pairs[:, 0]] + radii[pairs[:, 1]] - 1e-12]
