"""main's bench with the frame's exact ∂S distance swapped for 867e1c7's |s|/‖∇s‖ estimate.

Issue 12's like-for-like comparison (README, Performance): the work 867e1c7's tick did, on the
rebuilt loop. The patch is for this measurement only.

    python benchmarks/issue12_same_work.py
"""

import json

import numpy as np

import swarm_pymunk.run.loop as loop
from swarm_pymunk.run.bench import bench_row


def estimate(shape, q):
    """|s| / ‖∇s‖ (N,), m: what 867e1c7 recorded as the distance to ∂S."""
    s, g = shape.evaluate(q)
    return np.abs(s) / np.maximum(np.linalg.norm(g, axis=1), 1e-12)


if __name__ == "__main__":
    loop.boundary_distance = estimate
    rows = [dict(bench_row(n, "ideal"), model="ideal-estimate") for n in (1000, 10000)]
    keys = ("model", "n", "bare_ms", "full_ms", "ratio_b_a", "full_every4_ms", "ratio_c_a")
    print(json.dumps([{k: r[k] for k in keys} for r in rows]))
