"""main's bench with the frame's exact ∂S distance replaced by 867e1c7's |s|/|∇s| estimate."""
import json, numpy as np
import swarm_pymunk.loop as loop
from swarm_pymunk.bench import bench_row
def estimate(shape, q):
    s, g = shape.evaluate(q)
    return np.abs(s) / np.maximum(np.linalg.norm(g, axis=1), 1e-12)
loop.boundary_distance = estimate
rows = [dict(bench_row(n, "ideal"), model="ideal-estimate") for n in (1000, 10000)]
print(json.dumps([{k: r[k] for k in ("model", "n", "bare_ms", "full_ms", "ratio_b_a", "full_every4_ms", "ratio_c_a")} for r in rows]))
