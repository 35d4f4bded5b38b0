"""Chipmunk's threaded solver against one thread (issue 15, item 3).

    python benchmarks/bench_threads.py [--sizes 10000,100000] [--crowd 10000] [--repeats 3]

For each size, the bench's calm swarm (`swarm_pymunk.run.bench.bench_scenario`): the full run's
per-step forces replayed on bare worlds (`time_bare`), 1 thread (`Space(threaded=False)`)
against 2 (`Space(threaded=True)`, `threads = 2`), interleaved, best of `--repeats`. Then a
packed crowd (N robots in a hexagonal cluster 0.61 m apart, pulled into a 5 m circle, no
interactions: thousands of contacts in every step), run `--repeats` times with each thread
count: the final positions and velocities hashed (sha256 of the bytes) and the wall time of
the run. A deterministic configuration gives one hash per thread count.
Results are appended to benchmarks/results/threads.json.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import time
from pathlib import Path

import numpy as np

from swarm_pymunk.engine.world import World
from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.run.bench import ForceLog, bench_scenario
from swarm_pymunk.run.physical import world_records
from swarm_pymunk.run.sim import build_loop

RESULTS = Path(__file__).resolve().parent / "results" / "threads.json"


def world_with(threads: int):
    """A world factory: `world.World` with Chipmunk's solver on `threads` threads."""

    def make(sc, s):
        records = world_records(sc, s.start, s.radii, s.masses, s.frictions, s.elasticities)
        return World(*records, threads=threads)

    return make


def replay(scenario, forces: list[np.ndarray], threads: int) -> float:
    """Seconds per step: the forces written and stepped on a fresh world."""
    world = build_loop(scenario, world=world_with(threads)).loop.world
    t0 = time.perf_counter()
    for force in forces:
        world.write_forces(force)
        world.step()
    return (time.perf_counter() - t0) / len(forces)


def bare_steps(n: int, repeats: int) -> dict[str, float]:
    """Ms per bare step of the calm swarm with 1 and 2 threads (interleaved, best of)."""
    steps = max(50, min(400, 200_000 // n))
    sc = bench_scenario(n, steps=steps)
    logged: list[ForceLog] = []

    def logging(sc_, s):
        logged.append(ForceLog(world_with(1)(sc_, s)))
        return logged[-1]

    build_loop(sc, world=logging).loop.run()
    best = {1: float("inf"), 2: float("inf")}
    for _ in range(repeats):
        for threads in (1, 2):
            best[threads] = min(best[threads], replay(sc, logged[0].forces, threads))
    return {"n": n, "steps": steps, "one_ms": 1e3 * best[1], "two_ms": 1e3 * best[2]}


def crowd(n: int, steps: int = 200):
    """The packed crowd: N robots 0.61 m apart pulled into a 5 m circle, no interactions."""
    return load_scenario(
        {
            "name": f"crowd-{n}",
            "duration": steps * 0.01,
            "physics": {"dt": 0.01},
            "robots": {
                "count": n,
                "radius": 0.3,
                "start": {"kind": "cluster", "spacing": 0.61},
            },
            "shape": {"kind": "circle", "radius": 5.0},
            "control": {"interactions": []},
        }
    )


def crowd_runs(n: int, repeats: int) -> dict[str, object]:
    """Hashes of the final state and wall times of the crowd, per thread count."""
    sc = crowd(n)
    out: dict[str, object] = {"n": n, "steps": sc.n_steps}
    for threads in (1, 2):
        hashes, walls = [], []
        for _ in range(repeats):
            loop = build_loop(sc, world=world_with(threads)).loop
            t0 = time.perf_counter()
            loop.run()
            walls.append(time.perf_counter() - t0)
            q, v = np.empty((n, 2)), np.empty((n, 2))
            loop.world.read_state(q, v)
            hashes.append(hashlib.sha256(q.tobytes() + v.tobytes()).hexdigest()[:16])
        out[f"threads_{threads}"] = {"hashes": hashes, "wall_s": walls}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="10000,100000")
    ap.add_argument("--crowd", type=int, default=10000)
    ap.add_argument("--repeats", type=int, default=3)
    a = ap.parse_args()
    report = {
        "load_before": os.getloadavg(),
        "bare": [bare_steps(int(n), a.repeats) for n in a.sizes.split(",")],
        "crowd": crowd_runs(a.crowd, a.repeats),
        "load_after": os.getloadavg(),
    }
    print(json.dumps(report, indent=2))
    rows = json.loads(RESULTS.read_text()) if RESULTS.is_file() else []
    RESULTS.write_text(json.dumps([*rows, report], indent=2) + "\n")


if __name__ == "__main__":
    main()
