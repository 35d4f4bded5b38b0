"""The task each worker runs: `run_one(runspec) -> row`, never raising.

Top-level and picklable, so it runs the same in-process, in a process pool and on dask
workers. Every exception becomes the row's `error`: a failing run is a row, not a crash.
"""

from __future__ import annotations

import math
import time
import traceback
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from swarm_pymunk.sweep.expand import RunSpec
from swarm_pymunk.sweep.spec import Threshold

__all__ = ["RunOptions", "is_success", "run_one"]

# libyaml's loader when present: the pure-Python one costs ~8 ms per run for the same data.
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@dataclass(frozen=True, slots=True)
class RunOptions:
    """What a worker does besides simulating.

    Attributes:
        success: metric -> Threshold; None for the default (boundary_error_max below the
            scenario's metrics.tolerance).
        keep_dir: save each Result directory under keep_dir/<run_id>/ (a path the workers
            can write: on a cluster, a shared filesystem); None to keep metrics only.
        video_dir: render each run's video to video_dir/<run_id>/video.mp4; None for none.
        derive: a top-level function (pickled by name to the workers) of the finished
            Result returning more row values, judged like the final metrics (the atlas's
            per-criterion values); None for none.
    """

    success: dict[str, Threshold] | None = None
    keep_dir: str | None = None
    video_dir: str | None = None
    derive: Callable[[Any], dict[str, Any]] | None = None


def is_success(
    status: str, metrics: dict[str, Any], success: dict[str, Threshold] | None, tolerance: float
) -> bool:
    """A run succeeds when it completed and every threshold holds.

    Args:
        status: the run's status; anything but 'completed' fails.
        metrics: final metrics of the run.
        success: metric -> Threshold (inclusive bounds); None for the default,
            boundary_error_max < tolerance.
        tolerance: the scenario's metrics.tolerance, m.
    """
    if status != "completed":
        return False
    if success is None:
        value = metrics.get("boundary_error_max")
        return isinstance(value, int | float) and math.isfinite(value) and value < tolerance
    return all(t.passes(metrics.get(name)) for name, t in success.items())


def _one_line(exc: BaseException) -> str:
    text = " ".join(str(exc).split())
    frames = traceback.extract_tb(exc.__traceback__)
    where = f" (at {Path(frames[-1].filename).name}:{frames[-1].lineno})" if frames else ""
    return f"{type(exc).__name__}: {text}{where}"


def run_one(runspec: RunSpec, options: RunOptions | None = None) -> dict[str, Any]:
    """Simulate one run and return its flat row; never raises for a failing run.

    Returns:
        run_id, seed, the swept values, the final metrics, success, wall_time (the
        simulator's, s), task_time (this call, s), error ('' when none), status
        ('completed' | 'interrupted' | 'failed' from the simulator, 'error' when something
        raised, 'invalid' for a combination the scenario rejected), reason, and
        (store-only) traceback, warnings, version, and fingerprint (sha256 of the recorded
        positions: equal for runs that are copies).
    """
    from swarm_pymunk.version import __version__

    options = options or RunOptions()
    t0 = time.perf_counter()
    out = _Outcome()
    try:
        if runspec.invalid:
            out.status, out.error = "invalid", runspec.error
        elif runspec.version != __version__:
            raise RuntimeError(
                f"this worker has swarm_pymunk {__version__}, the sweep was expanded with "
                f"{runspec.version}: install the same version on every worker"
            )
        else:
            _simulate(runspec, options, out)
    except Exception as exc:  # every failure of one run is that run's row
        out = _Outcome(status="error", error=_one_line(exc), traceback=traceback.format_exc())
    elapsed = time.perf_counter() - t0
    row: dict[str, Any] = {"run_id": runspec.run_id, "seed": runspec.seed, **runspec.overrides}
    row.update(out.metrics)
    wall = out.metrics.get("wall_time")
    row.update(
        success=is_success(out.status, out.metrics, options.success, out.tolerance),
        wall_time=wall if isinstance(wall, int | float) else elapsed,
        task_time=elapsed,
        error=out.error,
        status=out.status,
        reason=out.reason,
        traceback=out.traceback,
        warnings=out.messages,
        version=__version__,
        fingerprint=out.fingerprint,
    )
    return row


@dataclass(slots=True)
class _Outcome:
    """What one run gave, before it becomes a row."""

    status: str = "error"
    reason: str = ""
    error: str = ""
    traceback: str = ""
    metrics: dict[str, Any] = field(default_factory=dict)
    messages: list[str] = field(default_factory=list)
    tolerance: float = math.nan
    fingerprint: str = ""


def _simulate(runspec: RunSpec, options: RunOptions, out: _Outcome) -> None:
    """Simulate the run (saving and rendering it if asked) into `out`."""
    from swarm_pymunk import load_scenario, simulate

    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        scenario = load_scenario(yaml.load(runspec.scenario_yaml, Loader=_YAML_LOADER))
        keep = Path(options.keep_dir) / runspec.run_id if options.keep_dir is not None else None
        result = simulate(scenario, out=keep)  # kept runs stream to disk as they run
    out.messages = list(dict.fromkeys(str(w.message) for w in got))
    out.tolerance = scenario.metrics.tolerance
    if result.status == "interrupted":  # Ctrl-C reached this worker: not a finished run
        raise KeyboardInterrupt(result.reason)
    out.metrics = dict(result.metrics)
    if options.derive is not None:
        out.metrics.update(options.derive(result))
    out.status, out.reason = result.status, result.reason
    out.fingerprint = result.trajectory_digest()[:16]
    if out.status != "completed":
        out.error = out.reason or out.status
    if keep is not None:
        result.save(keep)
    if options.video_dir is not None:
        out.messages += _render(result, Path(options.video_dir) / runspec.run_id / "video.mp4")


def _render(result: Any, path: Path) -> list[str]:
    """Render a run's video; a missing or failing renderer is a warning, not a failed run."""
    try:
        from swarm_pymunk.render import render_video
    except ImportError as exc:
        return [f"video not rendered: {exc}"]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        render_video(result, path)
    except Exception as exc:  # a broken video must not fail a finished run
        return [f"video not rendered: {_one_line(exc)}"]
    return []
