"""Throughput and overhead of the sweep runner.

    python benchmarks/bench_sweep.py [SWEEP.yaml] [--duration S] [--json out.json]

Runs one sweep file (default scenarios/sweeps/damping-gain.yaml, shortened to --duration
simulated seconds) four ways:

* bare: every run's `simulate(load_scenario(...))` back to back in this process (the floor);
* the runner with 1 and 2 local worker processes;
* the runner through a 2-worker dask LocalCluster on loopback.

and reports runs per minute, the speed-up of 2 workers over 1, and the runner's overhead
against the bare run time: in total (pool start-up, expansion, table and summary included)
and per run once the fixed start-up cost is taken out. Take the numbers on an idle machine;
the load average is printed before and after.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import yaml

from swarm_pymunk import load_scenario, simulate
from swarm_pymunk.sweep import expand, load_sweep, run_sweep


def _shortened(src: Path, duration: float | None, tmp: Path) -> Path:
    spec = load_sweep(src)  # base becomes absolute, so the copy runs from anywhere
    data = spec.model_dump(mode="json", exclude_defaults=True)
    if duration is not None:
        data["duration"] = duration
    data["videos"] = "none"
    data["keep"] = "metrics"
    out = tmp / src.name
    out.write_text(yaml.safe_dump(data, sort_keys=False))
    return out


def _bare(path: Path) -> tuple[float, int]:
    runs = [r for r in expand(path) if not r.invalid]
    t0 = time.perf_counter()
    for r in runs:
        simulate(load_scenario(yaml.safe_load(r.scenario_yaml)))
    return time.perf_counter() - t0, len(runs)


def _warm() -> float:
    """What a fresh worker pays before its first run: importing the simulator."""
    t0 = time.perf_counter()
    import swarm_pymunk.sim  # noqa: F401

    return time.perf_counter() - t0


def _startup() -> float:
    """Seconds for a fresh 1-process pool to start and import the simulator."""
    from swarm_pymunk.sweep.executors import open_executor

    t0 = time.perf_counter()
    handle = open_executor(1)
    handle.executor.submit(_warm).result()
    wall = time.perf_counter() - t0
    handle.close()
    return wall


def _burn(n: int) -> float:
    t0 = time.perf_counter()
    x = 0
    for i in range(n):
        x += i
    return time.perf_counter() - t0


def _machine_parallelism(n: int = 5_000_000) -> float:
    """How many CPUs' worth two busy processes get right now (2.0 on an idle 2-core machine)."""
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor

    with ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("spawn")) as pool:
        list(pool.map(_burn, [1000, 1000]))  # start both workers first
        solo = pool.submit(_burn, n).result()
        t0 = time.perf_counter()
        list(pool.map(_burn, [n, n]))
        both = time.perf_counter() - t0
    return 2 * solo / both


def _timed(path: Path, out: Path, **kw: object) -> tuple[float, list[dict]]:
    t0 = time.perf_counter()
    summary = run_sweep(path, out=out, quiet=True, **kw)
    wall = time.perf_counter() - t0
    assert summary.complete and summary.ran == summary.total, (
        "the benchmark sweep did not run fully"
    )
    return wall, summary.rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("sweep", nargs="?", default="scenarios/sweeps/damping-gain.yaml")
    ap.add_argument(
        "--duration", type=float, default=10.0, help="simulated s per run (0: the file's)"
    )
    ap.add_argument("--json", help="also write the figures to this JSON file")
    args = ap.parse_args(argv)

    load0 = os.getloadavg()
    par0 = _machine_parallelism()
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        path = _shortened(Path(args.sweep), args.duration or None, tmp)
        bare, n = _bare(path)
        w1, rows = _timed(path, tmp / "w1", workers=1)
        t0 = time.perf_counter()
        run_sweep(path, out=tmp / "w1", quiet=True)  # everything done: expansion + table + summary
        fixed_parent = time.perf_counter() - t0
        startup = _startup()
        w2, _ = _timed(path, tmp / "w2", workers=2)
        wl, _ = _timed(path, tmp / "dask", workers=2, scheduler="local")
    load1 = os.getloadavg()
    par1 = _machine_parallelism()

    in_worker = sum(r["task_time"] - r["wall_time"] for r in rows) / n
    # The median leaves out each worker's first run, which also loads the compiled kernels.
    in_worker_median = statistics.median(r["task_time"] - r["wall_time"] for r in rows)
    sim_median = statistics.median(r["wall_time"] for r in rows)
    sim_inside = sum(r["wall_time"] for r in rows)
    per_run = max(w1 - fixed_parent - startup - bare, 0.0) / n
    fig = {
        "sweep": str(args.sweep),
        "duration": args.duration,
        "runs": n,
        "bare_s": bare,
        "bare_runs_per_min": 60 * n / bare,
        "workers1_s": w1,
        "workers1_runs_per_min": 60 * n / w1,
        "workers2_s": w2,
        "workers2_runs_per_min": 60 * n / w2,
        "localcluster2_s": wl,
        "localcluster2_runs_per_min": 60 * n / wl,
        "speedup_2_over_1": w1 / w2,
        "speedup_localcluster_over_1": w1 / wl,
        "overhead_total": w1 / bare - 1,
        "fixed_parent_s": fixed_parent,
        "pool_startup_s": startup,
        "overhead_per_run_s": per_run,
        "overhead_per_run_frac": per_run / (bare / n),
        "in_worker_overhead_per_run_s": in_worker,
        "in_worker_overhead_median_s": in_worker_median,
        "in_worker_overhead_median_frac": in_worker_median / sim_median,
        "simulate_wall_in_workers_s": sim_inside,
        "loadavg_before": load0,
        "loadavg_after": load1,
        "cpus": os.cpu_count(),
        "machine_parallelism_before": par0,
        "machine_parallelism_after": par1,
    }
    print(
        f"{n} runs of {args.duration} s simulated from {args.sweep} ({os.cpu_count()} CPUs; "
        f"load average {load0[0]:.2f} before, {load1[0]:.2f} after)"
    )
    print(f"  bare, in-process    {bare:7.1f} s  {fig['bare_runs_per_min']:7.1f} runs/min")
    print(f"  runner, 1 worker    {w1:7.1f} s  {fig['workers1_runs_per_min']:7.1f} runs/min")
    print(
        f"  runner, 2 workers   {w2:7.1f} s  {fig['workers2_runs_per_min']:7.1f} runs/min"
        f"  ({fig['speedup_2_over_1']:.2f}x of 1 worker)"
    )
    print(
        f"  LocalCluster, 2     {wl:7.1f} s  {fig['localcluster2_runs_per_min']:7.1f} runs/min"
        f"  ({fig['speedup_localcluster_over_1']:.2f}x of 1 worker)"
    )
    print(
        f"  overhead vs bare: {fig['overhead_total']:+.1%} in total (fixed: parent "
        f"{fixed_parent:.2f} s, pool start-up {startup:.2f} s), {per_run * 1000:.0f} ms = "
        f"{fig['overhead_per_run_frac']:.1%} per run beyond that; in the worker "
        f"{in_worker * 1000:.1f} ms per run around simulate"
    )
    if args.json:
        Path(args.json).write_text(json.dumps(fig, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
