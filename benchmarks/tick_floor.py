"""What a tick cannot avoid at N robots, each part timed alone, on both engine paths.

    python benchmarks/tick_floor.py [--n 1000] [--repeats 2000]

On the bench's calm swarm (`swarm_pymunk.run.bench.bench_scenario`) after a short run, each call
the full tick makes per physics step (control every step) is timed on its own, best of 5
blocks of `--repeats` calls: the Chipmunk step and the batch force write (together: the bare
step (a) of `swarm-pymunk bench`), the pose read and force write on each engine path
(`pymunk.batch`; the direct loads and stores of `engine.direct`), the contact read, the
compiled kernels (pair sum, star field, speed governor), the per-frame distance to ∂S
(amortised over `record.every`), the loop's read with its glue and the actuation stage as
the loop calls them, and the cost of one call into a trivial numba function and one Python
method call (what every stage pays however small its work). `floor_sum` adds what must run
each step on the direct path; `floor_over_bare` is the b/a no tick can beat while these
parts stay as they are.
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np
from numba import njit

from swarm_pymunk.input.scenario import load_scenario
from swarm_pymunk.robots.diffdrive_kernels import speed_governor
from swarm_pymunk.run.bench import batch_world, bench_scenario
from swarm_pymunk.run.sim import build_loop
from swarm_pymunk.shapes.base import boundary_distance


@njit(cache=True)
def _nothing(x):
    return x


class _Empty:
    def call(self) -> None:
        """A method that does nothing."""


def best_us(fn, repeats: int) -> float:
    """Microseconds per call of fn(), best of 5 blocks of `repeats` calls."""
    fn()
    best = float("inf")
    for _ in range(5):
        t0 = time.perf_counter()
        for _ in range(repeats):
            fn()
        best = min(best, (time.perf_counter() - t0) / repeats)
    return 1e6 * best


def parts(n: int, repeats: int) -> dict[str, float]:  # long: one timing per part, in order
    """Microseconds per call of each part of the tick (see the module docstring)."""
    sc = bench_scenario(n, steps=50)
    loop = build_loop(load_scenario(sc, {"duration": 0.5})).loop
    loop.run()  # a swarm in motion, kernels compiled, Verlet lists built
    world, law, drive, shape = loop.world, loop.law, loop.actuation, loop.shapes[0]
    assert world._direct is not None, "the direct path's self-test failed: nothing to time"
    batch = build_loop(load_scenario(sc, {"duration": 0.5}), world=batch_world).loop
    batch.run()
    bw = batch.world
    state = loop.read(loop.t)
    q, v, alive = state.q, state.v, state.alive
    qq, vv = np.empty_like(q), np.empty_like(v)
    th, om = np.empty(n), np.empty(n)
    force = drive.apply(world, state, state.held)
    frames_per_step = sc.physics.dt / sc.record.every
    empty = _Empty()
    out = {
        "chipmunk_step": best_us(world.step, repeats // 10 or 1),
        "batch_force_write": best_us(lambda: bw.write_forces(force), repeats),
        "batch_pose_read": best_us(lambda: bw.read_pose(qq, vv, th, om), repeats),
        "direct_force_write": best_us(lambda: world.write_forces(force), repeats),
        "direct_pose_read": best_us(lambda: world.read_pose(qq, vv, th, om), repeats),
        "contact_read": best_us(world.contact_depth, repeats),
        "pair_kernel": best_us(lambda: law.pairs.pair_terms(q, alive, 1), repeats),
        "star_field": best_us(lambda: shape.evaluate(q), repeats),
        "speed_governor": best_us(
            lambda: speed_governor(
                state.held, v, drive.masses, drive.dt, drive.max_speed, drive.cap, 1.0
            ),
            repeats,
        ),
        "frame_distance_per_step": frames_per_step
        * best_us(lambda: boundary_distance(shape, q), max(1, repeats // 10)),
        "loop_read": best_us(lambda: loop.read(loop.t), repeats),
        "actuation_apply": best_us(lambda: drive.apply(world, state, state.held), repeats),
        "numba_call": best_us(lambda: _nothing(1.0), repeats),
        "python_method_call": best_us(empty.call, repeats),
    }
    out["bare_step"] = out["chipmunk_step"] + out["batch_force_write"]
    must = ("chipmunk_step", "direct_force_write", "direct_pose_read", "contact_read")
    must += ("pair_kernel", "star_field", "speed_governor", "frame_distance_per_step")
    out["floor_sum"] = sum(out[k] for k in must)
    out["floor_over_bare"] = out["floor_sum"] / out["bare_step"]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=2000)
    a = ap.parse_args()
    report = {"n": a.n, "load": os.getloadavg(), "us": parts(a.n, a.repeats)}
    print(json.dumps(report, indent=2))


if __name__ == "__main__":
    main()
