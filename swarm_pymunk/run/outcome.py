"""How a run's outcome becomes its Result: metrics, the contact warning, the provenance.

`run_result` is the Result of a run that stepped (its frames kept, whatever its ending);
`not_started_result` that of a run whose parts could not be built (no frame).
"""

from __future__ import annotations

import platform
import subprocess
import traceback
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.results.metrics import belief_metrics, coverage, edge_lengths, final_metrics
from swarm_pymunk.results.result import Result
from swarm_pymunk.run.recorder import MemoryRecorder, Recording, StreamRecorder, build_result
from swarm_pymunk.run.setup import Run, Setup
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import Shape, boundary_distance


def not_started_result(scenario: Scenario, setup: Setup, reason: str, wall: float) -> Result:
    """A failed Result for a run whose parts could not be built (no frame)."""
    empty = MemoryRecorder(0, scenario.robots.count, velocities=True, forces=True).finish()
    return build_result(
        scenario,
        empty,
        edges=setup.edges,
        radii=setup.radii,
        masses=setup.masses,
        metrics={"wall_time": wall},
        status="failed",
        reason=reason,
        events=[
            {"t": 0.0, "kind": "failure", "reason": reason, "traceback": traceback.format_exc()}
        ],
        manifest=provenance(scenario, wall),
    )


def run_result(run: Run, status: str, reason: str, wall: float) -> Result:
    """The Result of a run that ended with `status`."""
    recorder = run.loop.recorder
    recording = recorder.finish()
    store = recorder.writer.root if isinstance(recorder, StreamRecorder) else None
    metrics = run_metrics(run, recording)
    metrics["wall_time"] = float(wall)
    setup = run.setup
    warning = contact_warning(recording.times, recording.series, setup.radii)
    if warning is not None:
        run.loop.timeline.log.append(warning)
    return build_result(
        run.scenario,
        recording,
        edges=setup.edges,
        radii=setup.radii,
        masses=setup.masses,
        metrics=metrics,
        status=status,
        reason=reason,
        events=run.loop.timeline.log,
        manifest=provenance(run.scenario, wall, run.setup_time),
        store=store,
    )


PENETRATION_LIMIT = 0.02
"""Contact holds while no overlap exceeds this fraction of the smallest robot diameter."""


def contact_warning(
    times: np.ndarray, series: dict[str, np.ndarray], radii: np.ndarray
) -> dict[str, Any] | None:
    """A 'warning' event when `max_penetration` exceeded 2 % of the smallest diameter, or None.

    Args:
        times: (T,) frame times, s.
        series: the per-frame series (`max_penetration`, m, each (T,)).
        radii: (N,) body radii, m.
    """
    depth = series.get("max_penetration")
    if depth is None or len(depth) == 0 or len(radii) == 0:
        return None
    limit = PENETRATION_LIMIT * 2.0 * float(np.min(radii))
    over = np.flatnonzero(depth > limit)
    if len(over) == 0:
        return None
    worst = int(np.nanargmax(depth))
    return {
        "t": float(times[over[0]]),
        "kind": "warning",
        "reason": (
            f"contact did not hold: bodies overlapped by up to {1e3 * depth[worst]:.1f} mm "
            f"(at t = {times[worst]:.2f} s; first above {1e3 * limit:.1f} mm, 2 % of the "
            f"smallest diameter, at t = {times[over[0]]:.2f} s): limit the drive "
            "(robots.model.max_speed, control.max_force) or shorten physics.dt"
        ),
        "max_penetration": float(depth[worst]),
        "limit": limit,
    }


def run_metrics(run: Run, recording: Recording) -> dict[str, Any]:
    """Final metrics from the recording (none without a frame)."""
    if len(recording.times) == 0:
        return {}
    scenario, setup, loop = run.scenario, run.setup, run.loop
    alive = recording.alive[-1]
    final = recording.positions[-1]
    target = int(recording.series["shape_index"][-1])
    shape = loop.targets.at(target, float(recording.times[-1]))  # where ∂S is at the end
    prox = scenario.control.proximity
    metrics = final_metrics(
        times=recording.times,
        series=recording.series,
        final_positions=final[alive],
        final_distance=boundary_distance(shape, final[alive]),
        edge_lengths=edge_lengths(final, setup.edges, alive) if len(setup.edges) else None,
        epsilon=prox.range if prox is not None else None,
        tolerance=scenario.metrics.tolerance,
        speed_tolerance=scenario.metrics.speed_tolerance,
        tally=loop.tally,
        contacts=loop.world.contacts,
    )
    metrics["coverage"] = coverage_of(shape, final[alive], run.scenario.metrics.tolerance)
    estimates = recording.arrays.get("estimates")
    if estimates is not None and len(estimates):  # the same, where the robots believe they are
        believed = boundary_distance(shape, np.asarray(estimates[-1])[alive])
        metrics.update(belief_metrics(believed, recording.series))
    return metrics


def coverage_of(shape: Shape, q: np.ndarray, tolerance: float) -> float:
    """`metrics.coverage` of positions q (N, 2) on the sampled ∂S of `shape`; tolerance, m."""
    from swarm_pymunk.shapes.distance import BoundaryCurves

    curves = shape.boundary_curves() or BoundaryCurves.of(shape)
    return coverage(q, curves.a, curves.b, tolerance)


def provenance(scenario: Scenario, wall: float, setup: float | None = None) -> dict[str, Any]:
    """The run's provenance; `setup`: seconds of draws, checks and wiring before the first step."""
    import datetime

    from swarm_pymunk.engine.world import engine_versions
    from swarm_pymunk.version import __version__

    return {
        "package": "swarm_pymunk",
        "version": __version__,
        **engine_versions(),
        "numpy": np.__version__,
        "python": platform.python_version(),
        "seed": scenario.seed,
        "name": scenario.name,
        "wall_time": wall,
        **({"setup_time": setup} if setup is not None else {}),
        "created": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
        "git": _git_describe(),
    }


def _git_describe() -> str | None:
    here = Path(__file__).resolve().parent
    try:
        out = subprocess.run(
            ["git", "describe", "--always", "--dirty", "--tags"],
            cwd=here,
            capture_output=True,
            text=True,
            timeout=5,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return out.stdout.strip() or None if out.returncode == 0 else None
