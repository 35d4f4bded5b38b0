"""Tick benchmark against bare pymunk (`swarm-pymunk bench`, `benchmarks/bench_tick.py`).

For N robots spread on a star scaled so that their spacing stays that of fig4e (40 robots on
R0 = 14 m), with fig4e's interactions, in one process:

    (a) bare pymunk: the same bodies and dt, forces written through pymunk.batch from a
        precomputed array (the per-step forces of run (b), so the bodies move the same way),
        then Space.step;
    (b) the full tick (sense + control + actuate + physics + record at the default rate) with
        control every physics step;
    (c) the same with control every 4 physics steps;

and a breakdown of (b) by stage. Figures are printed and returned as a dict (JSON-ready).
"""

from __future__ import annotations

import gc
import platform
import time
import tracemalloc
from typing import Any

import numpy as np

from swarm_pymunk.scenario import load_scenario
from swarm_pymunk.schema.scenario import Scenario


def bench_scenario(
    n: int, *, period_steps: int = 1, steps: int = 200, backend: str = "numba"
) -> Scenario:
    """fig4e's law on N robots near a star of mean radius 14·N/40 m (constant spacing)."""
    r0 = 14.0 * n / 40.0
    rng = np.random.default_rng(n)
    theta = np.sort(rng.uniform(0, 2 * np.pi, n)) if n > 1 else np.zeros(1)
    theta = np.linspace(0, 2 * np.pi, n, endpoint=False) + rng.uniform(-0.2, 0.2, n) * (
        2 * np.pi / n
    )
    rad = r0 * (1 + 0.2 * np.cos(5 * theta)) + rng.uniform(-0.3, 0.3, n)
    xy = np.column_stack([rad * np.cos(theta), rad * np.sin(theta)])
    dt = 0.01
    return load_scenario(
        {
            "name": f"bench-{n}",
            "duration": steps * dt,
            "physics": {"dt": dt},
            "robots": {
                "count": n,
                "radius": 0.3,
                "start": {"kind": "positions", "xy": xy.tolist()},
            },
            "shape": {"kind": "star", "radius": r0, "amplitude": 0.2, "lobes": 5},
            "control": {
                "period": period_steps * dt,
                "backend": backend,
                "interactions": [
                    {"kind": "repulsion", "range": 2.0, "exponent": 4},
                    {
                        "kind": "proximity",
                        "range": 10.0,
                        "band": 5.0,
                        "exponent": 4,
                        "graph": "path",
                    },
                ],
            },
        }
    )


def _loop(scenario: Scenario):  # noqa: ANN202 - the simulator's own loop, not yet run
    from swarm_pymunk.sim import build_loop

    return build_loop(scenario)


def time_full(scenario: Scenario) -> tuple[float, float, list[np.ndarray]]:
    """Seconds per step of the real tick loop, its peak traced memory (MB), its per-step forces."""
    warm = _loop(load_scenario(scenario, {"duration": 0.1}))
    warm.run(progress=False)  # compile and warm caches
    loop = _loop(scenario)
    loop.force_log = []
    loop.run(progress=False)
    forces = loop.force_log
    best = float("inf")
    peak = 0.0
    for traced in (True, False, False):
        loop = _loop(scenario)
        gc.collect()
        if traced:
            tracemalloc.start()
        t0 = time.perf_counter()
        loop.run(progress=False)
        elapsed = time.perf_counter() - t0
        if traced:
            peak = tracemalloc.get_traced_memory()[1] / 2**20
            tracemalloc.stop()
        else:  # tracemalloc slows Python a little: time only the untraced runs
            best = min(best, elapsed)
    return best / scenario.n_steps, peak, forces


def time_bare(scenario: Scenario, forces: list[np.ndarray]) -> float:
    """Seconds per step of (a): the same bodies replaying the full run's per-step forces.

    The forces come from the full run, so the bodies move exactly as in (b) and Chipmunk's
    broadphase does the same work: only batch force writes and Space.step are timed.
    """
    best = float("inf")
    for _ in range(3):
        world = _loop(scenario).world
        t0 = time.perf_counter()
        for force in forces:
            world.write_forces(force)
            world.step()
        best = min(best, time.perf_counter() - t0)
    return best / len(forces)


def stage_breakdown(scenario: Scenario) -> dict[str, float]:
    """Milliseconds per step by stage of (b), timing the loop's own calls one by one."""
    from swarm_pymunk.control import actuate

    loop = _loop(scenario)
    w, ctl, sensor = loop.world, loop.ctl, loop.sensor
    stages = dict.fromkeys(("io", "sense+pairs", "shape", "actuate", "step", "record"), 0.0)
    steps = scenario.n_steps
    pc = time.perf_counter
    for k in range(steps):
        t0 = pc()
        w.read_state(loop.q, loop.v)
        t1 = pc()
        s, g = loop.shape.evaluate(loop.q)
        t2 = pc()
        out = ctl.compiled(loop.q, loop.v, loop.alive, sensor, k, loop.shape, k % loop.rec == 0)
        t3 = pc()
        force = actuate(out.u, loop.st.nominal_mass, None)
        w.write_forces(force)
        t4 = pc()
        w.step()
        t5 = pc()
        if k % loop.rec == 0:
            loop.last = out
            loop._record()
        t6 = pc()
        stages["io"] += t1 - t0
        stages["shape"] += t2 - t1
        # ctl.compiled evaluates the shape again: charge that to 'shape', the rest to pairs
        stages["sense+pairs"] += max((t3 - t2) - (t2 - t1), 0.0)
        stages["actuate"] += t4 - t3
        stages["step"] += t5 - t4
        stages["record"] += t6 - t5
        loop.frame = min(loop.frame, len(loop.tms) - 1)
    return {k: 1e3 * v / steps for k, v in stages.items()}


def run_bench(
    sizes: tuple[int, ...] = (100, 1000, 10000), *, quiet: bool = False
) -> dict[str, Any]:
    """Measure (a), (b), (c) and the stage breakdown for each N; print a table."""
    rows = []
    for n in sizes:
        steps = max(100, min(2000, 200_000 // n))
        sb = bench_scenario(n, steps=steps)
        sc = bench_scenario(n, steps=steps, period_steps=4)
        b, mem, forces = time_full(sb)
        a = time_bare(sb, forces)
        c, _, _ = time_full(sc)
        breakdown = stage_breakdown(bench_scenario(n, steps=max(50, steps // 2)))
        row = {
            "n": n,
            "steps": steps,
            "bare_ms": 1e3 * a,
            "full_ms": 1e3 * b,
            "full_every4_ms": 1e3 * c,
            "ratio_b_a": b / a,
            "ratio_c_a": c / a,
            "overhead_us_per_robot": 1e6 * (b - a) / n,
            "robot_steps_per_s": n / b,
            "realtime_factor": 0.01 / b,
            "peak_traced_mb": mem,
            "stages_ms": breakdown,
        }
        rows.append(row)
        if not quiet:
            print(
                f"N={n:>6}  bare {row['bare_ms']:.3f} ms  full {row['full_ms']:.3f} ms "
                f"(b/a {row['ratio_b_a']:.2f})  every-4 {row['full_every4_ms']:.3f} ms "
                f"(c/a {row['ratio_c_a']:.2f})  {row['robot_steps_per_s']:.3g} robot-steps/s  "
                f"RTF {row['realtime_factor']:.1f}x  peak {mem:.1f} MB"
            )
            print(
                "          stages (ms/step): "
                + ", ".join(f"{k} {v:.3f}" for k, v in breakdown.items())
            )
    import pymunk

    return {
        "machine": {
            "python": platform.python_version(),
            "platform": platform.platform(),
            "processor": platform.processor() or platform.machine(),
            "pymunk": pymunk.version,
        },
        "rows": rows,
    }


def memory_run(n: int = 1000, duration: float = 600.0) -> dict[str, float]:
    """Peak resident memory (MB) of a whole N-robot run recording every 0.1 s, in this process."""
    import resource

    from swarm_pymunk.sim import simulate

    before = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    t0 = time.perf_counter()
    result = simulate(load_scenario(bench_scenario(n), {"duration": duration}))
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    arrays = (
        sum(a.nbytes for a in (result.positions, result.velocities, result.forces, result.alive))
        / 2**20
    )
    return {
        "n": n,
        "duration": duration,
        "peak_rss_mb": after,
        "rss_before_mb": before,
        "recorded_arrays_mb": arrays,
        "wall_s": wall,
        "frames": len(result.times),
    }
