"""Run a scenario: draw and check the start, wire the loop's parts, return the Result.

    simulate(scenario) -> Result

`prepare` draws everything random before the first step (per-robot parameters, start) and
checks feasibility; `build_loop` wires the parts of `loop.Loop` (world, control law with its
pair-force implementation, timeline, recorder, clock); `simulate` runs them and turns the
outcome into a Result: completed; interrupted (Ctrl-C or SIGTERM; frames kept); or failed (a
blow-up or any other error inside the run; frames kept, the reason in `Result.reason` and
the traceback in the `failure` entry of `Result.events`).
"""

from __future__ import annotations

import os
import platform
import subprocess
import time
import traceback
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.errors import ScenarioError
from swarm_pymunk.laws.control import ControlLaw, Localisation, ObstacleSensing, PairLaws
from swarm_pymunk.laws.graphs import build_graph, infeasible_edges
from swarm_pymunk.laws.obstacles import ObstacleLaw, Surfaces
from swarm_pymunk.laws.pairs import make_pair_forces
from swarm_pymunk.laws.sensing import Sensor
from swarm_pymunk.results.metrics import coverage, edge_lengths, final_metrics
from swarm_pymunk.results.result import Result
from swarm_pymunk.robots.actuation import make_drive
from swarm_pymunk.run.clock import Clock
from swarm_pymunk.run.interrupts import GracefulStop
from swarm_pymunk.run.loop import BlowUp, Loop
from swarm_pymunk.run.recorder import (
    FrameSink,
    MemoryRecorder,
    Recording,
    StreamRecorder,
    build_result,
    scenario_tracks,
)
from swarm_pymunk.run.starts import draw_per_robot, overlapping_pairs, start_positions
from swarm_pymunk.run.state import initial_state
from swarm_pymunk.run.timeline import Timeline
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import Shape, boundary_distance
from swarm_pymunk.shapes.build import ShapeCache, scenario_shapes


@dataclass(frozen=True, slots=True)
class Setup:
    """Everything drawn or derived before the first step (pure of pymunk).

    Attributes:
        radii, masses, frictions, elasticities: (N,) per-robot values (m, kg, -, -).
        nominal_mass: what the controller assumes, kg.
        start: (N, 2) start positions, m.
        edges: (E, 2) int64 G_d.
        shapes: the targets, `scenario_shapes` order.
        sensing_seed: seed of the sensing noise and dropout hash.
    """

    radii: np.ndarray
    masses: np.ndarray
    frictions: np.ndarray
    elasticities: np.ndarray
    nominal_mass: float
    start: np.ndarray
    edges: np.ndarray
    shapes: list[Shape]
    sensing_seed: int


def prepare(
    scenario: Scenario, rng: np.random.Generator, shape_cache: ShapeCache | None = None
) -> Setup:
    """Draw per-robot parameters and start positions; build targets and G_d; check feasibility.

    Raises:
        ScenarioError: for an infeasible start (overlaps, obstacles, G_d edges not below ε).
    """
    rb = scenario.robots
    n = rb.count
    radii = draw_per_robot(rb.radius, n, rng)
    masses = draw_per_robot(rb.mass, n, rng)
    frictions = draw_per_robot(rb.friction, n, rng)
    elasticities = draw_per_robot(rb.elasticity, n, rng)
    nominal = float(rb.nominal_mass) if rb.nominal_mass is not None else float(masses.mean())
    try:
        start = start_positions(rb, radii, rng)
    except ValueError as exc:
        raise ScenarioError("robots.start", str(exc)) from None
    _check_start(scenario, start, radii)
    edges = _proximity_graph(scenario, start)
    shapes = scenario_shapes(scenario, shape_cache)
    sensing_seed = int(rng.integers(0, 2**63 - 1))
    return Setup(
        radii, masses, frictions, elasticities, nominal, start, edges, shapes, sensing_seed
    )


def preflight(scenario: Scenario, shape_cache: ShapeCache | None = None) -> Setup:
    """Every check a run makes before its first step, without running: the one place.

    `run` and `check`, each run of a sweep's expansion and of an atlas call it, so that what
    `check` calls valid, `run` runs: start positions drawn from the scenario's seed (not
    overlapping each other, an obstacle or outside the walls), G_d feasible at the start
    (every edge below ε), the targets built.

    Raises:
        ScenarioError: the first problem found, as `run` reports it.
    """
    return prepare(scenario, np.random.default_rng(scenario.seed), shape_cache)


def _check_start(scenario: Scenario, start: np.ndarray, radii: np.ndarray) -> None:
    """Raise ScenarioError when robots overlap each other, an obstacle or the walls."""
    bad = overlapping_pairs(start, radii)
    if len(bad):
        i, j = (int(x) for x in bad[0])
        d = float(np.hypot(*(start[i] - start[j])))
        more = f" (and {len(bad) - 1} more pairs)" if len(bad) > 1 else ""
        raise ScenarioError(
            "robots.start",
            f"robots {i} and {j} overlap: centres {d:.4g} m apart, radii sum "
            f"{radii[i] + radii[j]:.4g} m{more}",
        )
    from swarm_pymunk.engine.world import overlapping_obstacles

    hit = overlapping_obstacles(scenario, start, radii)
    if hit:
        raise ScenarioError(
            "robots.start", f"robots {hit[:10]} overlap an obstacle or lie outside the arena walls"
        )


def _proximity_graph(scenario: Scenario, start: np.ndarray) -> np.ndarray:
    """G_d (E, 2) of the proximity interaction (empty without one), checked against ε."""
    prox = scenario.control.proximity
    if prox is None:
        return np.zeros((0, 2), dtype=np.int64)
    k = scenario.control.interactions.index(prox)
    path = f"control.interactions.{k}.graph"
    try:
        edges = build_graph(prox.graph, start, prox.range)
    except ValueError as exc:
        raise ScenarioError(path, str(exc)) from None
    long = infeasible_edges(edges, start, prox.range)
    if len(long):
        lengths = np.hypot(*(start[long[:, 0]] - start[long[:, 1]]).T)
        pairs = zip(long[:5].tolist(), lengths[:5].tolist(), strict=True)
        shown = ", ".join(f"[{a}, {b}] ({r:.3g} m)" for (a, b), r in pairs)
        raise ScenarioError(
            path,
            f"G_d must be a subgraph of the initial proximity graph: {len(long)} edge(s) "
            f"start at or beyond ε = {prox.range}: {shown}",
        )
    return edges


@dataclass(slots=True)
class Run:
    """A built run: its setup and its wired loop, not yet stepped."""

    scenario: Scenario
    setup: Setup
    loop: Loop
    setup_time: float | None = None  # s from the start of `simulate` to the first step


WorldFactory = Callable[[Scenario, Setup], Any]
"""(scenario, setup) -> the physics world (`world.World` by default)."""


def build_loop(
    scenario: Scenario,
    *,
    world: WorldFactory | None = None,
    shape_cache: ShapeCache | None = None,
) -> Run:
    """Draw, check and wire everything a run needs (see `Loop`), not yet run.

    Args:
        scenario: the validated scenario.
        world: a factory to use instead of `world.World` (e.g. the benchmark's logger).
        shape_cache: built targets to reuse (the caller's), or None.
    """
    rng = np.random.default_rng(scenario.seed)
    setup = prepare(scenario, rng, shape_cache)
    return wire(scenario, setup, rng, world)


def make_world(scenario: Scenario, setup: Setup) -> Any:
    """The pymunk world of a prepared run."""
    from swarm_pymunk.engine.world import World

    s = setup
    return World(scenario, s.start, s.radii, s.masses, s.frictions, s.elasticities)


def wire(
    scenario: Scenario,
    setup: Setup,
    rng: np.random.Generator,
    world: WorldFactory | None = None,
    recorder: FrameSink | None = None,
) -> Run:
    """The loop's parts for a prepared run, connected (frames kept in memory by default)."""
    n = scenario.robots.count
    for shape in setup.shapes:  # sample each target's ∂S now, not inside the first frame
        shape.boundary_curves()
    timeline = Timeline(
        scenario.events,
        scenario.schedule,
        scenario.control.exploration,
        scenario.control_period,
        scenario.metrics.tolerance,
        scenario.metrics.speed_tolerance,
        lambda target, q: boundary_distance(setup.shapes[target], q),
        rng,
    )
    clock = Clock.of(scenario)
    if recorder is None:
        recorder = MemoryRecorder(
            clock.n_frames, n, velocities=scenario.record.velocities, forces=scenario.record.forces
        )
    drive = make_drive(scenario, setup.masses, setup.radii, setup.nominal_mass, setup.sensing_seed)
    loop = Loop(
        initial_state(setup.start, drive.width),
        clock,
        (world or make_world)(scenario, setup),
        control_law(scenario, setup),
        drive,
        setup.shapes,
        timeline,
        recorder,
        scenario.physics.max_speed,
    )
    return Run(scenario, setup, loop)


def control_law(scenario: Scenario, setup: Setup) -> ControlLaw:
    """Eq. 3 of a prepared run: pair forces, sensed obstacles, localisation and delay."""
    control, sensing, seed = scenario.control, scenario.sensing, setup.sensing_seed
    sensor = Sensor(scenario.sensing_range, sensing.noise_std, sensing.dropout, seed)
    pairs = make_pair_forces(
        control.backend, PairLaws.from_spec(control, setup.edges), sensor, scenario.robots.count
    )
    obstacles = None
    if control.obstacle is not None:
        obstacles = ObstacleSensing(
            ObstacleLaw.from_spec(control.obstacle),
            Surfaces.from_scenario(scenario.obstacles, scenario.arena),
            compiled=control.backend == "numba",
        )
    own = Localisation(sensing.self_noise_std, seed) if sensing.self_noise_std > 0 else None
    return ControlLaw(control.shape_gain, control.damping, pairs, obstacles, own, sensing.delay)


def simulate(
    scenario: Scenario,
    *,
    progress: bool = False,
    shape_cache: ShapeCache | None = None,
    out: str | os.PathLike[str] | None = None,
) -> Result:
    """Run a scenario to its end (or until it fails, or Ctrl-C / SIGTERM) and return the Result.

    Any error inside the run returns a Result with status 'failed', the reason and the frames
    recorded so far; Ctrl-C or SIGTERM returns what was recorded with status 'interrupted'.
    Bad scenarios (an infeasible start) raise ScenarioError before the run.

    Args:
        scenario: the validated scenario.
        progress: show a progress bar.
        shape_cache: built targets to reuse.
        out: a result directory to stream the frames into as the run goes
            (`out/trajectory.zarr`, memory bounded by one chunk; `Result.save(out)` then
            writes only the rest). Without it the frames are kept in memory.
    """
    if not isinstance(scenario, Scenario):  # e.g. a path: the Python API checks its argument
        raise TypeError(
            f"simulate() expects a Scenario, got {type(scenario).__name__} {scenario!r:.80}: "
            "use simulate(load_scenario(path))"
        )
    wall0 = time.perf_counter()
    rng = np.random.default_rng(scenario.seed)
    setup = prepare(scenario, rng, shape_cache)
    recorder = _stream_recorder(scenario, setup, Path(out)) if out is not None else None
    try:
        try:
            run = wire(scenario, setup, rng, recorder=recorder)
        except Exception as exc:  # e.g. the engine refuses a value: a failed run with no frame
            reason = f"{type(exc).__name__}: {exc}"
            return _not_started(scenario, setup, reason, time.perf_counter() - wall0)
        run.setup_time = time.perf_counter() - wall0
        return run_to_result(run, progress=progress, wall0=wall0)
    finally:
        if recorder is not None:
            recorder.writer.abandon()  # a no-op once finished; frees the lock otherwise


def _stream_recorder(scenario: Scenario, setup: Setup, out: Path) -> StreamRecorder:
    """A recorder streaming into `out/trajectory.zarr` (`out` begun as a run if it is not)."""
    import hashlib

    from swarm_pymunk.results.inputs import directory_scenario
    from swarm_pymunk.results.result import begin_run, is_begun
    from swarm_pymunk.results.store import STORE
    from swarm_pymunk.results.storeio import open_writer

    sha = hashlib.sha256(directory_scenario(scenario)[0].encode()).hexdigest()
    if not is_begun(out, sha):
        begin_run(out, scenario)
    tracks, n = scenario_tracks(scenario), scenario.robots.count
    frames = Clock.of(scenario).n_frames
    writer = open_writer(
        out / STORE,
        tracks,
        n,
        frames,
        static={"edges": setup.edges, "radii": setup.radii, "masses": setup.masses},
        bound_to=sha,
    )
    return StreamRecorder(writer, tracks, frames, n)


def run_to_result(run: Run, *, progress: bool = False, wall0: float | None = None) -> Result:
    """Step a built run to its end (or failure, or interruption) and return its Result.

    `wall0`: the `time.perf_counter()` the wall time counts from (default: now).
    """
    wall0 = time.perf_counter() if wall0 is None else wall0
    status, reason = _step_to_the_end(run, progress)
    return _result(run, status, reason, time.perf_counter() - wall0)


def _step_to_the_end(run: Run, progress: bool) -> tuple[str, str]:
    """Run the loop; (status, reason) of how it ended. Failures are logged in the timeline."""
    loop, log = run.loop, run.loop.timeline.log
    stop = GracefulStop()
    bar = _progress_bar(run.scenario, progress)
    try:
        # The loop checks every tick that the state is finite (BlowUp, with the reason);
        # numpy's overflow warnings on the way there would only repeat it, less clearly.
        with np.errstate(over="ignore", invalid="ignore"):
            loop.run(stop, bar)
    except BlowUp as exc:
        log.append({"t": loop.t, "kind": "blow_up", "reason": str(exc)})
        return "failed", str(exc)
    except KeyboardInterrupt:
        reason = f"interrupted by {stop.signal_name or 'SIGINT'} at t = {loop.t:.3f} s"
        loop.record_final()
        return "interrupted", reason
    except Exception as exc:  # any failure inside a run ends it as a failed Result
        reason = f"{type(exc).__name__}: {exc}"
        log.append(
            {"t": loop.t, "kind": "failure", "reason": reason, "traceback": traceback.format_exc()}
        )
        return "failed", reason
    finally:
        stop.restore()
        if bar is not None:
            bar.close()
    return "completed", ""


def _not_started(scenario: Scenario, setup: Setup, reason: str, wall: float) -> Result:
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
        manifest=_manifest(scenario, wall),
    )


def _result(run: Run, status: str, reason: str, wall: float) -> Result:
    """The Result of a run that ended with `status`."""
    recorder = run.loop.recorder
    recording = recorder.finish()
    store = recorder.writer.root if isinstance(recorder, StreamRecorder) else None
    metrics = _metrics(run, recording)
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
        manifest=_manifest(run.scenario, wall, run.setup_time),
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


def _metrics(run: Run, recording: Recording) -> dict[str, Any]:
    """Final metrics from the recording (none without a frame)."""
    if len(recording.times) == 0:
        return {}
    scenario, setup, loop = run.scenario, run.setup, run.loop
    alive = recording.alive[-1]
    final = recording.positions[-1]
    target = int(recording.series["shape_index"][-1])
    prox = scenario.control.proximity
    metrics = final_metrics(
        times=recording.times,
        series=recording.series,
        final_positions=final[alive],
        final_distance=boundary_distance(setup.shapes[target], final[alive]),
        edge_lengths=edge_lengths(final, setup.edges, alive) if len(setup.edges) else None,
        epsilon=prox.range if prox is not None else None,
        tolerance=scenario.metrics.tolerance,
        speed_tolerance=scenario.metrics.speed_tolerance,
        tally=loop.tally,
        contacts=loop.world.contacts,
    )
    metrics["coverage"] = coverage_of(setup.shapes[target], final[alive])
    return metrics


def coverage_of(shape: Shape, q: np.ndarray) -> float:
    """`metrics.coverage` of positions q (N, 2) on the sampled ∂S of `shape`."""
    from swarm_pymunk.shapes.distance import BoundaryCurves

    curves = shape.boundary_curves() or BoundaryCurves.of(shape)
    return coverage(q, curves.a, curves.b)


def _progress_bar(scenario: Scenario, progress: bool) -> Any:
    if not progress:
        return None
    from swarm_pymunk.run.progress import ProgressBar

    return ProgressBar(scenario.name, scenario.n_steps, scenario.physics.dt)


def _manifest(scenario: Scenario, wall: float, setup: float | None = None) -> dict[str, Any]:
    """The run's provenance; `setup`: seconds of draws, checks and wiring before the first step."""
    import datetime

    from swarm_pymunk import __version__
    from swarm_pymunk.engine.world import engine_versions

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
