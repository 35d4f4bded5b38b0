"""The full tick on each engine path, interleaved in one process: what the direct path saves.

    python benchmarks/bench_paths.py [--sizes 1000,10000] [--models point,diffdrive] [--repeats 5]

On the bench's calm swarm (`swarm_pymunk.run.bench.bench_scenario`, control every physics
step), the same run is built on the `pymunk.batch` path and on the direct path
(`engine.direct`) and timed alternately, `--repeats` times each, best of each kept, so that
a shared machine's load falls on both alike; bare pymunk (a) is timed the same way, through
`pymunk.batch`. Prints one JSON object: ms per step of (a), of each path's tick, their ratios,
and the load average before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import time

from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.run.bench import batch_world, bench_scenario, time_bare, time_full
from swarm_pymunk.run.sim import build_loop, make_world


def tick_ms(scenario, path: str) -> float:
    """ms per step of one full run on `path` ('direct' or 'batch')."""
    factory = batch_world if path == "batch" else make_world
    loop = build_loop(scenario, world=factory).loop
    assert (loop.world._direct is not None) == (path == "direct"), path
    t0 = time.perf_counter()
    loop.run()
    return 1e3 * (time.perf_counter() - t0) / scenario.n_steps


def row(n: int, model: str, repeats: int) -> dict[str, float | int | str]:
    """Best-of-`repeats` ms per step of (a) and of the tick on each path, interleaved."""
    steps = max(100, min(2000, 200_000 // n))
    sc = bench_scenario(n, steps=steps, model=model)
    _, _, log = time_full(sc)  # compiles, warms caches, logs the pushes (a) replays
    best = {"direct": float("inf"), "batch": float("inf")}
    for _ in range(repeats):
        for path in best:
            best[path] = min(best[path], tick_ms(load_scenario(sc), path))
    bare = 1e3 * time_bare(sc, log)
    return {
        "model": model,
        "n": n,
        "steps": steps,
        "bare_ms": bare,
        "batch_ms": best["batch"],
        "direct_ms": best["direct"],
        "batch_over_bare": best["batch"] / bare,
        "direct_over_bare": best["direct"] / bare,
        "direct_over_batch": best["direct"] / best["batch"],
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1000,10000")
    ap.add_argument("--models", default="point,diffdrive")
    ap.add_argument("--repeats", type=int, default=5)
    a = ap.parse_args()
    before = os.getloadavg()
    rows = [
        row(int(n), model, a.repeats) for model in a.models.split(",") for n in a.sizes.split(",")
    ]
    report = {"load_before": before, "load_after": os.getloadavg(), "rows": rows}
    print(json.dumps(report, indent=1))


if __name__ == "__main__":
    main()
