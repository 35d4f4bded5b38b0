"""Peak memory of long and large runs through the real command (issue 15).

    python benchmarks/bench_memory.py --n 1000 --duration 3600 --every 0.01 [--render]
    python benchmarks/bench_memory.py --n 100000 --duration 30 --every 0.1

Each run is `swarm-pymunk run` of the bench's scenario (fig4e's law on N robots near a star,
`swarm_pymunk.run.bench.bench_scenario`) in a child process under `/usr/bin/time -v`, which
reports the child's peak resident set size; `--render` then renders the result the same
way. Results are appended to benchmarks/results/memory.json (peak RSS, wall time, frames,
bytes on disk).
"""

from __future__ import annotations

import argparse
import json
import re
import subprocess
import sys
import time
from pathlib import Path

from swarm_pymunk.input.scenario import dump_scenario, load_scenario
from swarm_pymunk.run.bench import bench_scenario

RESULTS = Path(__file__).resolve().parent / "results" / "memory.json"


def timed(args: list[str]) -> dict[str, float]:
    """Run a command under /usr/bin/time -v: its peak RSS (MiB) and wall time (s)."""
    t0 = time.perf_counter()
    p = subprocess.run(["/usr/bin/time", "-v", *args], capture_output=True, text=True)
    wall = time.perf_counter() - t0
    if p.returncode != 0:
        sys.exit(f"failed ({p.returncode}): {' '.join(args)}\n{p.stderr[-2000:]}")
    rss = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", p.stderr).group(1))
    return {"peak_rss_mib": rss / 1024, "wall_s": wall}


def disk_bytes(path: Path) -> int:
    """Bytes of the files under `path`."""
    return sum(p.stat().st_size for p in path.rglob("*") if p.is_file())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1000)
    ap.add_argument("--duration", type=float, default=3600.0)
    ap.add_argument("--every", type=float, default=0.01, help="record.every, s")
    ap.add_argument("--speed", type=float, default=20.0, help="render.speed of the video")
    ap.add_argument("--render", action="store_true", help="render the result too")
    ap.add_argument("--out", default="/tmp/swarm-pymunk-bench-memory")
    a = ap.parse_args()
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    scenario = load_scenario(
        bench_scenario(a.n),
        {"duration": a.duration, "record.every": a.every, "render.speed": a.speed},
    )
    path = out / f"bench-{a.n}.yaml"
    path.write_text(dump_scenario(scenario))
    run_dir = out / f"run-{a.n}"
    cmd = [sys.executable, "-m", "swarm_pymunk", "run", str(path), "--out", str(run_dir)]
    row = {"n": a.n, "duration": a.duration, "record_every": a.every}
    row["run"] = timed([*cmd, "--video", "none", "--quiet", "--memory-limit", "none"])
    manifest = json.loads((run_dir / "manifest.json").read_text())
    row["frames"] = manifest["files"]["trajectory.zarr"]["frames"]
    row["disk_bytes"] = disk_bytes(run_dir)
    row["wall_time_in_run_s"] = manifest["wall_time"]
    if a.render:
        render = [sys.executable, "-m", "swarm_pymunk", "render", str(run_dir), "--quiet"]
        row["render"] = timed(render)
    print(json.dumps(row, indent=2))
    rows = json.loads(RESULTS.read_text()) if RESULTS.is_file() else []
    RESULTS.write_text(json.dumps([*rows, row], indent=2) + "\n")


if __name__ == "__main__":
    main()
