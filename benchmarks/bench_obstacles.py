"""Cost of the sensed-obstacle term (numpy reference vs numba) per control tick.

    python benchmarks/bench_obstacles.py [--sizes 1000,10000]

Surfaces of scenarios/physics/obstacles.yaml (three discs, a box, a segment, four walls);
robots uniform over the arena. Prints the best of 20 calls, ms.
"""

import argparse
import time

import numpy as np

from swarm_pymunk import load_scenario
from swarm_pymunk.laws import obstacle_kernels as nb
from swarm_pymunk.laws import obstacles as ref


def best_ms(f, repeat=20):
    f()
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return 1e3 * min(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="1000,10000")
    args = ap.parse_args()
    sc = load_scenario("scenarios/physics/obstacles.yaml")
    surfaces = ref.Surfaces.from_scenario(sc.obstacles, sc.arena)
    law = ref.ObstacleLaw(range=1.0, exponent=4, gain=1.0, smooth=True, floor=0.05)
    print(f"{surfaces.count} surfaces")
    print("| N | numpy push ms | numba push ms | numpy distances ms | numba distances ms |")
    print("|---:|---:|---:|---:|---:|")
    for n in [int(s) for s in args.sizes.split(",")]:
        q = np.random.default_rng(0).uniform(-14, 14, (n, 2))
        row = [
            best_ms(lambda q=q: ref.obstacle_term(law, surfaces, q)),
            best_ms(lambda q=q: nb.obstacle_term(law, surfaces, q)),
            best_ms(lambda q=q: ref.signed_distances(surfaces, q)),
            best_ms(lambda q=q: nb.signed_distances(surfaces, q)),
        ]
        print(f"| {n:,} | " + " | ".join(f"{x:.3f}" for x in row) + " |")


if __name__ == "__main__":
    main()
