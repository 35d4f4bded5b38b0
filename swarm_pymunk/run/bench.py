"""Tick benchmark against bare pymunk (`swarm-pymunk bench`, `benchmarks/bench_tick.py`).

For N robots spread on a star scaled so that their spacing stays that of fig4e (40 robots on
R0 = 14 m), with fig4e's interactions, for each robot model (point robots with the default
drive; diff-drive robots), in one process:

    (a) bare pymunk: the same bodies and dt, forces (diff-drive: forces and torques) written
        through pymunk.batch from a precomputed array (the per-step pushes of run (b), so the
        bodies move the same way), then Space.step;
    (b) the full tick (sense + control + actuate + physics + record at the default rate) with
        control every physics step;
    (c) the same with control every 4 physics steps;

and a breakdown of (b) by stage. This swarm is calm (robots start on the star); a second
case, converging (point robots from a uniform box beside the star at 5 m/s, crowding onto
∂S, Verlet lists rebuilt every ~10 steps), is measured the same way up to 10,000 robots.
Figures are returned as a dict (JSON-ready); `bench_lines`
formats them for the command to print. Runs are built through `sim.build_loop`, the force
log of (a) by a world wrapper: nothing in the loop knows it is being measured.
"""

from __future__ import annotations

import gc
import math
import os
import platform
import time
import tracemalloc
from typing import Any

import numpy as np

from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.laws.control import ControlOutput
from swarm_pymunk.run.setup import Setup
from swarm_pymunk.run.sim import build_loop, make_world, simulate
from swarm_pymunk.schema.scenario import Scenario

MODELS = {
    "point": {"kind": "point"},
    "diffdrive": {"kind": "diffdrive"},
    "ideal": {"kind": "point", "max_speed": None, "wheel_friction": None},
}
"""Robot models the benchmark knows: point robots with the default (real) drive, diff-drive
TurtleBot3 Burgers (the model's defaults), and ideal points (the paper's double integrator:
the held force, no per-step state read; the only model before robot models existed, so the
one to compare with older commits)."""

BENCH_MODELS = ("point", "diffdrive")
"""The models `run_bench` measures by default."""


def bench_scenario(
    n: int,
    *,
    period_steps: int = 1,
    steps: int = 200,
    backend: str = "numba",
    model: str = "point",
    case: str = "calm",
) -> Scenario:
    """fig4e's law on N robots, R0 = 14·N/40 m (constant spacing), in one of two `CASES`.

    calm: robots start near the star (±0.3 m). converging: robots start uniform in a square
    box (4 m² per robot) 2 m beyond the tip of the star's right lobe and head for ∂S at a
    drive top speed of 5 m/s (23 times the default), so the swarm crowds onto ∂S and the
    Verlet lists are rebuilt every ~10 steps; G_d is a spanning tree of the start (a path in
    robot order would start with edges beyond ε).
    """
    r0 = 14.0 * n / 40.0
    robots, graph = _bench_robots(n, r0, model, case)
    dt = 0.01
    return load_scenario(
        {
            "name": f"bench-{model}-{n}" if case == "calm" else f"bench-{case}-{model}-{n}",
            "duration": steps * dt,
            "physics": {"dt": dt},
            "robots": robots,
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
                        "graph": graph,
                    },
                ],
            },
        }
    )


CASES = ("calm", "converging")
"""The bench's swarms (`bench_scenario`)."""


def _bench_robots(n: int, r0: float, model: str, case: str) -> tuple[dict[str, Any], str]:
    """The `robots` block of `bench_scenario` and its G_d kind."""
    rng = np.random.default_rng(n)
    robots: dict[str, Any] = {"count": n, "radius": 0.3, "model": MODELS[model]}
    if case == "calm":
        theta = np.linspace(0, 2 * np.pi, n, endpoint=False) + rng.uniform(-0.2, 0.2, n) * (
            2 * np.pi / n
        )
        rad = r0 * (1 + 0.2 * np.cos(5 * theta)) + rng.uniform(-0.3, 0.3, n)
        xy = np.column_stack([rad * np.cos(theta), rad * np.sin(theta)])
        robots["start"] = {"kind": "positions", "xy": xy.tolist()}
        return robots, "path"
    if case == "converging":
        side = 2.0 * math.sqrt(n)
        x0 = 1.2 * r0 + 2.0
        robots["start"] = {"kind": "uniform", "box": [x0, -side / 2, x0 + side, side / 2]}
        fast = {"max_wheel_speed": 5.0} if model == "diffdrive" else {"max_speed": 5.0}
        robots["model"] = {**MODELS[model], **fast}
        return robots, "tree"
    raise ValueError(f"unknown bench case {case!r} (one of {CASES})")


class ForceLog:
    """A world that also keeps a copy of every push written to it (for the replay (a)).

    Point robots: forces (N, 2); diff-drive robots: forces and torques (the plant's wrench).
    """

    def __init__(self, world: Any):
        self.world = world
        self.forces: list[np.ndarray] = []
        self.torques: list[np.ndarray] = []

    def write_forces(self, force: np.ndarray) -> None:
        """Keep a copy, then write."""
        self.forces.append(force.copy())
        self.world.write_forces(force)

    def write_wrench(self, force: np.ndarray, torque: np.ndarray) -> None:
        """Keep a copy of the plant's wrench, then write."""
        self.forces.append(force.copy())
        self.torques.append(torque.copy())
        self.world.write_wrench(force, torque)

    def __getattr__(self, name: str) -> Any:
        return getattr(self.world, name)


def time_full(scenario: Scenario) -> tuple[float, float, ForceLog]:
    """Seconds per step of the real tick loop, its peak traced memory (MB), its pushes."""
    build_loop(load_scenario(scenario, {"duration": 0.1})).loop.run()  # compile, warm caches
    logged: list[ForceLog] = []

    def logging_world(sc: Scenario, setup: Setup) -> ForceLog:
        logged.append(ForceLog(make_world(sc, setup)))
        return logged[-1]

    build_loop(scenario, world=logging_world).loop.run()
    best = float("inf")
    peak = 0.0
    for traced in (True, False, False):
        loop = build_loop(scenario).loop
        gc.collect()
        if traced:
            tracemalloc.start()
        t0 = time.perf_counter()
        loop.run()
        elapsed = time.perf_counter() - t0
        if traced:
            peak = tracemalloc.get_traced_memory()[1] / 2**20
            tracemalloc.stop()
        else:  # tracemalloc slows Python a little: time only the untraced runs
            best = min(best, elapsed)
    return best / scenario.n_steps, peak, logged[0]


def time_bare(scenario: Scenario, log: ForceLog) -> float:
    """Seconds per step of (a): the same bodies replaying the full run's per-step pushes.

    The pushes come from the full run, so the bodies move exactly as in (b) and Chipmunk's
    broadphase does the same work: only batch writes (forces, or forces and torques) and
    Space.step are timed. The world is pymunk's own way in (`pymunk.batch`) whichever path
    the run takes, so (a) is the same baseline on both.
    """
    best = float("inf")
    for _ in range(3):
        world = build_loop(scenario, world=batch_world).loop.world
        t0 = time.perf_counter()
        if log.torques:
            for force, torque in zip(log.forces, log.torques, strict=True):
                world.write_wrench(force, torque)
                world.step()
        else:
            for force in log.forces:
                world.write_forces(force)
                world.step()
        best = min(best, time.perf_counter() - t0)
    return best / len(log.forces)


def batch_world(scenario: Scenario, setup: Setup) -> Any:
    """The run's world on the `pymunk.batch` path (bare pymunk's writes)."""
    from swarm_pymunk.engine.world import World
    from swarm_pymunk.run.physical import world_records

    s = setup
    records = world_records(scenario, s.start, s.radii, s.masses, s.frictions, s.elasticities)
    return World(*records, engine_path="batch")


def stage_breakdown(scenario: Scenario) -> dict[str, float]:
    """Milliseconds per step by stage of (b), calling the loop's parts one by one."""
    loop = build_loop(scenario).loop
    world, law, shape, clock = loop.world, loop.law, loop.shapes[0], loop.clock
    actuation = loop.actuation
    stages = dict.fromkeys(
        ("io", "sense+pairs", "shape", "actuate", "step", "contacts", "record"), 0.0
    )
    pc = time.perf_counter
    for k in range(clock.n_steps):
        record = clock.record_due(k)
        t0 = pc()
        state = loop.read(clock.time(k))
        t1 = pc()
        q, v = actuation.controlled(state)
        s, grad_s, u = law.shape_and_damping(q, v, shape)
        t2 = pc()
        pairs = law.pairs.pair_terms(q, state.alive, k, record)
        t3 = pc()
        u += pairs.acceleration
        state = state.evolve(held=actuation.hold(u, state), tick=k + 1)
        loop.force = actuation.apply(world, state, state.held)
        t4 = pc()
        world.step()
        t5 = pc()
        loop.depth = max(loop.depth, world.contact_depth())
        t6 = pc()
        loop.state = state
        if record:
            command = ControlOutput(u, s, grad_s, pairs, state.target)
            loop.recorder.append(loop.frame(state, command))
        t7 = pc()
        times = (t1 - t0, t3 - t2, t2 - t1, t4 - t3, t5 - t4, t6 - t5, t7 - t6)
        for name, dt in zip(stages, times, strict=True):
            stages[name] += dt
    return {k: 1e3 * v / clock.n_steps for k, v in stages.items()}


CONVERGING_UP_TO = 10_000
"""The converging case runs for sizes up to this (point robots; its start alone is 40 s at
100,000)."""


def run_bench(
    sizes: tuple[int, ...] = (100, 1000, 10000), models: tuple[str, ...] = BENCH_MODELS
) -> dict[str, Any]:
    """Measure (a), (b), (c) and the stage breakdown: each robot model and N, calm.

    Then the converging case with point robots, for sizes up to `CONVERGING_UP_TO`.
    """
    rows = []
    for model in models:
        for n in sizes:
            rows.append(bench_row(n, model))
    for n in sizes:
        if n <= CONVERGING_UP_TO:
            rows.append(bench_row(n, "point", case="converging"))
    from swarm_pymunk.engine.world import engine_versions

    machine = {
        "python": platform.python_version(),
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "load_average": os.getloadavg(),
        **engine_versions(),
    }
    return {"machine": machine, "rows": rows}


def bench_row(n: int, model: str = "point", case: str = "calm") -> dict[str, Any]:
    """One row of `run_bench`: N robots of one model in one case."""
    import resource

    steps = max(100, min(2000, 200_000 // n))
    sb = bench_scenario(n, steps=steps, model=model, case=case)
    sc = bench_scenario(n, steps=steps, period_steps=4, model=model, case=case)
    b, mem, log = time_full(sb)
    a = time_bare(sb, log)
    c, _, _ = time_full(sc)
    stages = stage_breakdown(bench_scenario(n, steps=max(50, steps // 2), model=model, case=case))
    return {
        "model": model,
        "case": case,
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
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "stages_ms": stages,
    }


def bench_lines(report: dict[str, Any]) -> list[str]:
    """The report of `run_bench` as table lines (two per model and N)."""
    lines = []
    for row in report["rows"]:
        lines.append(
            f"{row.get('case', 'calm'):>10} {row.get('model', 'point'):>9} N={row['n']:>6}  "
            f"bare {row['bare_ms']:.3f} ms  "
            f"full {row['full_ms']:.3f} ms (b/a {row['ratio_b_a']:.2f})  every-4 "
            f"{row['full_every4_ms']:.3f} ms (c/a {row['ratio_c_a']:.2f})  "
            f"{row['robot_steps_per_s']:.3g} robot-steps/s  "
            f"RTF {row['realtime_factor']:.2g}x  peak {row['peak_traced_mb']:.1f} MB traced, "
            f"{row.get('peak_rss_mb', 0.0):.0f} MB RSS"
        )
        stages = row["stages_ms"]
        lines.append(
            "          stages (ms/step): " + ", ".join(f"{k} {v:.3f}" for k, v in stages.items())
        )
    return lines


def memory_run(n: int = 1000, duration: float = 600.0) -> dict[str, float]:
    """Peak resident memory (MB) of a whole N-robot run recording every 0.1 s, in this process."""
    import resource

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
