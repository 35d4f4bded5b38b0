"""TPS evaluation: exact O(N·m) sum vs the cached bicubic grid, µs per robot.

    python benchmarks/bench_tps.py

A random closed curve with m ≈ 400 constraint points (boundary points plus their normal
offsets); N robots uniform over the grid box. Also prints the grid's build time and its
largest |Δs| near ∂S relative to the shape size, and the break-even point count for
eval: auto.
"""

from __future__ import annotations

import time

import numpy as np

from swarm_pymunk.shapes.outline import outline_constraints
from swarm_pymunk.shapes.tps import GridField, fit_tps


def blob(n: int, rng: np.random.Generator) -> np.ndarray:
    t = np.linspace(0, 2 * np.pi, n, endpoint=False)
    r = 10 * (1 + 0.25 * np.cos(3 * t + 0.3) + 0.1 * np.sin(5 * t))
    return np.column_stack([r * np.cos(t), r * np.sin(t)])


def per_robot_us(fn, q: np.ndarray, repeat: int = 5) -> float:
    fn(q)
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn(q)
        best = min(best, time.perf_counter() - t0)
    return best / len(q) * 1e6


def main() -> None:
    rng = np.random.default_rng(0)
    curve = blob(2000, rng)
    length = float(np.sum(np.linalg.norm(np.diff(np.vstack([curve, curve[:1]]), axis=0), axis=1)))
    cons = outline_constraints([curve], length / 133, length / 133)
    field = fit_tps(cons.points, cons.values)
    lo, hi = cons.boundary.min(0), cons.boundary.max(0)
    size = float(np.max(hi - lo))
    pad = 0.25 * size
    box = (lo[0] - pad, lo[1] - pad, hi[0] + pad, hi[1] + pad)
    print(f"m = {field.m} constraint points, shape size {size:.1f} m")
    for res in (100, 200, 400):
        t0 = time.perf_counter()
        grid = GridField(field, box, size / res)
        build = time.perf_counter() - t0
        band = cons.boundary[rng.integers(0, len(cons.boundary), 20000)]
        band = band + rng.uniform(-1, 1, band.shape) * 3 * length / 133
        err = np.max(np.abs(grid.evaluate(band)[0] - field.evaluate(band)[0])) / size
        print(
            f"grid {res}: {grid.nodes} nodes, build {build:.2f} s, "
            f"max |Δs| near ∂S = {err:.1e} × size"
        )
    grid = GridField(field, box, size / 200)
    for n in (1000, 10000):
        q = np.column_stack([rng.uniform(box[0], box[2], n), rng.uniform(box[1], box[3], n)])
        exact = per_robot_us(field.evaluate, q)
        gridded = per_robot_us(grid.evaluate, q)
        print(f"N = {n:5d}: exact {exact:7.2f} µs/robot, grid {gridded:5.2f} µs/robot")
    q = np.column_stack([rng.uniform(box[0], box[2], 1000), rng.uniform(box[1], box[3], 1000)])
    gridded = per_robot_us(grid.evaluate, q)
    for m in (16, 32, 64, 128):
        small = fit_tps(cons.points[:: max(1, field.m // m)], cons.values[:: max(1, field.m // m)])
        print(
            f"m = {small.m:4d}: exact {per_robot_us(small.evaluate, q):6.2f} µs/robot "
            f"(grid {gridded:.2f})"
        )


if __name__ == "__main__":
    main()
