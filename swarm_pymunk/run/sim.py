"""Run a scenario: draw and check the start, wire the loop's parts, return the Result.

    simulate(scenario) -> Result

`setup.prepare` draws everything random before the first step (per-robot parameters, start)
and checks feasibility; `build_loop` wires the parts of `loop.Loop` (the engine, built from
`physical.world_records`; the control law with its pair-force implementation; the actuation
stage; timeline, recorder, clock), choosing numpy references or compiled twins once from
`control.backend`; `simulate` runs them and `outcome` turns the ending into a Result:
completed; interrupted (Ctrl-C or SIGTERM; frames kept); or failed (a blow-up or any other
error inside the run; frames kept, the reason in `Result.reason` and the traceback in the
`failure` entry of `Result.events`).
"""

from __future__ import annotations

import os
import time
import traceback
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from swarm_pymunk.engine.protocol import Engine
from swarm_pymunk.laws.control import ControlLaw, Localisation
from swarm_pymunk.laws.obstacle_forces import make_obstacle_forces
from swarm_pymunk.laws.obstacles import ObstacleLaw, Surfaces
from swarm_pymunk.laws.pairs import make_pair_forces
from swarm_pymunk.laws.potentials import PairLaws
from swarm_pymunk.laws.sensing import Sensor
from swarm_pymunk.laws.steering import SteerParams
from swarm_pymunk.laws.steering_forces import Steering
from swarm_pymunk.results.result import Result
from swarm_pymunk.robots.actuation import make_actuation
from swarm_pymunk.robots.localisation import localisation_tracks, make_localiser, own_noise_std
from swarm_pymunk.run.clock import Clock
from swarm_pymunk.run.interrupts import GracefulStop
from swarm_pymunk.run.loop import BlowUp, Loop
from swarm_pymunk.run.movers import MovingObstacles
from swarm_pymunk.run.outcome import not_started_result, run_result
from swarm_pymunk.run.physical import world_records
from swarm_pymunk.run.recorder import FrameSink, MemoryRecorder, StreamRecorder, scenario_tracks
from swarm_pymunk.run.setup import Run, Setup, prepare
from swarm_pymunk.run.state import TickState, initial_state
from swarm_pymunk.run.targets import Targets
from swarm_pymunk.run.timeline import Timeline
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import boundary_distance
from swarm_pymunk.shapes.build import ShapeCache

WorldFactory = Callable[[Scenario, Setup], Engine]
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


def make_world(scenario: Scenario, setup: Setup) -> Engine:
    """The pymunk world of a prepared run (built from `physical.world_records`)."""
    from swarm_pymunk.engine.world import World

    s = setup
    return World(*world_records(scenario, s.start, s.radii, s.masses, s.frictions, s.elasticities))


def wire(
    scenario: Scenario,
    setup: Setup,
    rng: np.random.Generator,
    world: WorldFactory | None = None,
    recorder: FrameSink | None = None,
) -> Run:
    """The loop's parts for a prepared run, connected (frames kept in memory by default)."""
    for shape in setup.shapes:  # sample each target's ∂S now, not inside the first frame
        shape.boundary_curves()
    targets = Targets.of(scenario, setup.shapes)
    timeline = Timeline(
        scenario.events,
        scenario.schedule,
        scenario.control.exploration,
        scenario.control_period,
        scenario.metrics.tolerance,
        scenario.metrics.speed_tolerance,
        lambda target, q, t: boundary_distance(targets.at(target, t), q),
        rng,
    )
    clock = Clock.of(scenario)
    if recorder is None:
        recorder = memory_recorder(scenario, clock)
    compiled = scenario.control.backend == "numba"  # the one reading: every twin follows it
    actuation = make_actuation(
        scenario,
        setup.masses,
        setup.radii,
        setup.nominal_mass,
        setup.sensing_seed,
        compiled=compiled,
    )
    state = initial_state(setup.start, actuation.width)
    engine, movers, state = _engine(scenario, setup, state, world, compiled)
    localiser = make_localiser(scenario, setup.start, setup.masses, setup.nominal_mass, rng)
    law = control_law(scenario, setup, compiled=compiled, movers=movers)
    _act_on_belief(localiser, law, actuation)
    loop = Loop(
        state,
        clock,
        engine,
        law,
        actuation,
        setup.shapes,
        timeline,
        recorder,
        scenario.physics.max_speed,
        targets,
        localiser,
    )
    loop.movers = movers
    return Run(scenario, setup, loop)


def memory_recorder(scenario: Scenario, clock: Clock) -> MemoryRecorder:
    """Frames kept in memory, with the tracks the scenario records."""
    estimates, covariance = localisation_tracks(scenario)
    return MemoryRecorder(
        clock.n_frames,
        scenario.robots.count,
        velocities=scenario.record.velocities,
        forces=scenario.record.forces,
        estimates=estimates,
        covariance=covariance,
    )


def _act_on_belief(localiser: Any, law: ControlLaw, actuation: Any) -> None:
    """The shape term and the drive act on the robots' estimates (no-op when they know)."""
    if localiser is None:
        return
    law.localisation = localiser
    if hasattr(actuation, "belief"):
        actuation.belief = localiser


def _engine(
    scenario: Scenario, setup: Setup, state: TickState, world: WorldFactory | None, compiled: bool
) -> tuple[Any, MovingObstacles | None, TickState]:
    """The run's world with its moving obstacles, and the state with `robots.velocity`."""
    engine = (world or make_world)(scenario, setup)
    movers = MovingObstacles.of(scenario, compiled=compiled)
    if movers is not None:  # kinematic bodies of their own, moved every step
        engine.add_kinematic(movers.bodies)  # type: ignore[attr-defined]
    if any(scenario.robots.velocity):  # every robot starts moving (`robots.velocity`)
        n = len(setup.start)
        state = state.evolve(v=np.tile(np.asarray(scenario.robots.velocity, dtype=float), (n, 1)))
        engine.write_velocities(state.v)
    return engine, movers, state


def control_law(
    scenario: Scenario, setup: Setup, *, compiled: bool, movers: MovingObstacles | None = None
) -> ControlLaw:
    """Eq. 3 of a prepared run: pair forces, sensed obstacles, localisation and delay.

    `compiled`: the numba twins (else the numpy references), read once from
    `control.backend` by `wire`.
    """
    control, sensing, seed = scenario.control, scenario.sensing, setup.sensing_seed
    sensor = Sensor(scenario.sensing_range, sensing.noise_std, sensing.dropout, seed)
    laws = PairLaws.from_spec(control, setup.edges)
    pairs = make_pair_forces(laws, sensor, scenario.robots.count, compiled)
    obstacles = None
    if control.obstacle is not None:
        obstacles = make_obstacle_forces(
            ObstacleLaw.from_spec(control.obstacle),
            Surfaces.from_scenario(still(scenario), scenario.arena),
            compiled,
        )
    std = own_noise_std(scenario)
    own = Localisation(std, seed) if std > 0 else None
    return ControlLaw(
        control.shape_gain,
        control.damping,
        pairs,
        obstacles,
        own,
        sensing.delay,
        steering=steering(scenario, compiled=compiled),
        feedforward=control.feedforward,
        movers=movers,
    )


def still(scenario: Scenario) -> list[object]:
    """The obstacles that do not move (the moving ones are sensed by `run.movers`)."""
    return [ob for ob in scenario.obstacles if ob.motion is None]


def steering(scenario: Scenario, *, compiled: bool) -> Steering | None:
    """The obstacle interaction's gyroscopic steering (`laws.steering`), or None."""
    spec = scenario.control.obstacle
    if spec is None or spec.steer is None:
        return None
    surfaces = Surfaces.from_scenario(still(scenario), scenario.arena)
    return Steering(SteerParams.from_spec(spec), surfaces, compiled, scenario.sensing.delay)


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
            return not_started_result(scenario, setup, reason, time.perf_counter() - wall0)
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
    return run_result(run, status, reason, time.perf_counter() - wall0)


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


def _progress_bar(scenario: Scenario, progress: bool) -> Any:
    if not progress:
        return None
    from swarm_pymunk.run.progress import ProgressBar

    return ProgressBar(scenario.name, scenario.n_steps, scenario.physics.dt)
