"""Time the robots' pose estimators: `Localiser.step` (a physics step) and `tick` (a fix).

    python benchmarks/localisation_cost.py

40 and 1,000 diff-drive robots, odometry and four beacons; five repetitions of 200 steps
and 50 fixes each; prints min, median and max per call, ms.
"""

from __future__ import annotations

import time

import numpy as np

from swarm_pymunk.laws.obstacles import Surfaces
from swarm_pymunk.robots.diffdrive import DiffDriveParams, Wrench
from swarm_pymunk.robots.localisation import Drive, Localiser
from swarm_pymunk.run.state import initial_state
from swarm_pymunk.schema.localisation import BeaconLocalisation, OdometryLocalisation

PARAMS = DiffDriveParams(0.16, 0.08, 42.0, 0.22, 0.8)
SPECS = (
    OdometryLocalisation(kind="odometry", encoder_std=0.002),
    BeaconLocalisation(kind="beacons", anchors=[[0, 0], [1, 1], [2, 0], [0, 2]], encoder_std=0.002),
)


def once(spec: object, n: int) -> tuple[float, float]:
    """(ms per step, ms per fix) of one repetition."""
    rng = np.random.default_rng(0)
    drive = Drive(PARAMS, np.full(n, 3.9), 1.0, 1.0)
    loc = Localiser(spec, rng.random((n, 2)), 0.01, 1, drive, Surfaces.from_scenario([], None), rng)
    state = initial_state(loc.x[:, :2].copy(), 4).evolve(v=0.1 * rng.random((n, 2)))
    wrench = Wrench(np.zeros((n, 2)), np.zeros(n), rng.random((n, 2, 2)), np.zeros(n, bool))
    force = np.zeros((n, 2))
    t = time.perf_counter()
    for _ in range(200):
        loc.step(state, force, wrench)
    step = (time.perf_counter() - t) / 200 * 1e3
    t = time.perf_counter()
    for _ in range(50):
        loc.ticks = 0  # a fix every call
        loc.tick(state)
    return step, (time.perf_counter() - t) / 50 * 1e3


def main() -> None:
    """Print the timings."""
    for n in (40, 1000):
        for spec in SPECS:
            got = np.array([once(spec, n) for _ in range(5)])
            cells = [f"{np.min(c):.2f} {np.median(c):.2f} {np.max(c):.2f}" for c in got.T]
            print(f"{n:5d} {spec.kind:9s} step ms (min median max) {cells[0]}  fix {cells[1]}")


if __name__ == "__main__":
    main()
