"""The tick loop: sense → control → actuate → physics substeps → record.

The controller runs every `control.period` (a multiple of `physics.dt`) and the actuation
stage holds its command in between (zero-order hold); before every physics step it turns
the held command into the step's forces (Chipmunk resets them after each step), with what
depends on the current velocity (a top speed, traction, diff-drive wheels) evaluated then.
After every step the deepest contact overlap is read from Chipmunk (`max_penetration`).
Frames are saved every `record.every`, plus the final state. One
`np.random.default_rng(seed)` feeds every draw, in a fixed order.

`Loop` wires the parts (engine, control law, actuation, timeline, recorder, clock) and owns
nothing else but the current `TickState`, the last step's force and the run's tally.
"""

from __future__ import annotations

import math
from typing import Any, Protocol

import numpy as np

from swarm_pymunk.engine.protocol import Engine
from swarm_pymunk.laws.cells import min_pair_distance
from swarm_pymunk.laws.control import ControlLaw, ControlOutput
from swarm_pymunk.laws.potentials import proximity_energy
from swarm_pymunk.laws.tick_kernels import state_within
from swarm_pymunk.results.metrics import Tally, energy, frame_series
from swarm_pymunk.robots.actuation import Actuation
from swarm_pymunk.robots.localisation import Localiser, belief_series
from swarm_pymunk.run.clock import Clock
from swarm_pymunk.run.recorder import Frame, FrameSink
from swarm_pymunk.run.state import TickState
from swarm_pymunk.run.targets import Targets
from swarm_pymunk.run.timeline import Timeline
from swarm_pymunk.shapes.base import Shape, boundary_distance
from swarm_pymunk.shapes.motion import pose
from swarm_pymunk.shapes.moving import lag_of


class BlowUp(RuntimeError):
    """The state went non-finite or faster than physics.max_speed."""


class Progress(Protocol):
    """Told after every physics step how many are done."""

    def advance(self, steps_done: int) -> None:
        """`steps_done` physics steps of the run are done."""


class StopFlag(Protocol):
    """Asked before every physics step whether to stop (graceful Ctrl-C or SIGTERM)."""

    requested: bool


class Loop:
    """One run's parts, wired, and its current state.

    Args:
        state: the state before the first step.
        clock: when control, recording and actions are due.
        world: the physics engine.
        law: eq. 3 (shape, damping, the pair-force implementation, sensed obstacles).
        actuation: the robot model's actuation stage (u → forces on the bodies).
        shapes: the targets in schedule order.
        timeline: events, shape switches and exploration kicks.
        recorder: where frames go.
        blow_up_speed: a robot faster than this (m/s) ends the run (`physics.max_speed`).
        targets: where each target is at a time (moving shapes, blends); default: `shapes`
            as they are.
        localiser: the robots' pose estimators (`robots.localisation`), or None (they know
            their pose, or the law draws its white noise itself).
    """

    def __init__(
        self,
        state: TickState,
        clock: Clock,
        world: Engine,
        law: ControlLaw,
        actuation: Actuation,
        shapes: list[Shape],
        timeline: Timeline,
        recorder: FrameSink,
        blow_up_speed: float,
        targets: Targets | None = None,
        localiser: Localiser | None = None,
    ):
        self.state = state
        self.clock = clock
        self.world = world
        self.law = law
        self.actuation = actuation
        self.shapes = shapes
        self.targets = targets if targets is not None else Targets(shapes)
        self.timeline = timeline
        self.recorder = recorder
        self.blow_up_speed = blow_up_speed
        self.localiser = localiser
        self.tally = Tally()
        self.step = 0
        self.command: ControlOutput | None = None
        self.force = np.zeros_like(state.q)  # the actuator force of the last step, N
        self.depth = 0.0  # deepest contact overlap since the last frame, m
        self.removed = not state.alive.all()  # a robot was removed (cache of state.alive)
        self._nearest = math.inf  # the last frame's nearest pair distance, m
        self._cells: np.ndarray | None = None  # the cell order of its search
        self.movers = None  # moving obstacles (`run.movers`), set by the run's wiring

    @property
    def t(self) -> float:
        """Simulated time now, s."""
        return self.clock.time(self.step)

    def run(self, stop: StopFlag | None = None, progress: Progress | None = None) -> None:
        """Every physics step of the run, then the final frame."""
        clock, world, timeline, actuation = self.clock, self.world, self.timeline, self.actuation
        every_step = actuation.every_step
        for step in range(clock.n_steps):
            if stop is not None and stop.requested:
                raise KeyboardInterrupt
            self.step = step
            t = clock.time(step)
            if self.movers is not None:
                self.movers.at(t)
            control, record = clock.control_due(step), clock.record_due(step)
            state = self.state
            if control or record or every_step or timeline.event_due(t):
                state = self.read(t)
                self.state = state = self._sync(state, timeline.fire_events(state))
            command = None
            if control:
                self.state = state = self._advance(state, want_energy=record)
                command = self.command
            self.force = actuation.apply(world, state, state.held)
            if record:
                self.recorder.append(self.frame(state, command))
            if self.movers is not None:
                self.movers.push(world)
            world.step()
            if self.localiser is not None:  # dead reckoning over the step just taken
                self.localiser.step(state, self.force, getattr(actuation, "wrench", None))
            self.depth = max(self.depth, world.contact_depth())
            if progress is not None:
                progress.advance(step + 1)
        self.step = clock.n_steps
        self.record_final()

    def read(self, t: float) -> TickState:
        """The state at time t, read from the world (one batch call)."""
        before = self.state
        q, v = np.empty_like(before.q), np.empty_like(before.v)
        theta, omega = np.empty_like(before.theta), np.empty_like(before.omega)
        self.world.read_pose(q, v, theta, omega)
        if self.removed:  # removed robots keep their last values (finite, never used)
            dead = ~before.alive
            q[dead], v[dead] = before.q[dead], before.v[dead]
            theta[dead], omega[dead] = before.theta[dead], before.omega[dead]
        return before.evolve(q=q, v=v, theta=theta, omega=omega, t=t)

    def _sync(self, before: TickState, after: TickState) -> TickState:
        """Write what a timed action changed (removed robots, velocities) into the world."""
        if after.alive is not before.alive:
            self.world.remove(np.flatnonzero(before.alive & ~after.alive))
            self.removed = not after.alive.all()
        if after.v is not before.v:
            self.world.write_velocities(after.v)
        return after

    def _advance(self, state: TickState, want_energy: bool) -> TickState:
        """One control tick: check, switch on time, sense and command, act on the result.

        The tick's output stays in `self.command` until the next tick.
        """
        check_state(state, self.blow_up_speed)
        state = self.timeline.switch_on_time(state)
        if self.localiser is not None:
            self.localiser.tick(state)
        q, v = self.actuation.controlled(state)
        shape = self.targets.at(state.target, state.t)
        command = self.law.command(q, v, state.alive, state.tick, shape, state.target, want_energy)
        pairs, tally = command.pairs, self.tally
        if q is state.q:  # the pair search ran on the bodies: its nearest pair is theirs
            tally.min_separation = min(tally.min_separation, pairs.min_distance)
        tally.repulsion_clips += pairs.repulsion_clips
        tally.proximity_clips += pairs.proximity_clips
        if command.obstacle is not None:
            tally.obstacle_clips += command.obstacle.clips
        state = self._sync(state, self.timeline.after_control(state, command))
        tally.exploration_kicks = self.timeline.kicks
        self.command = command
        return state.evolve(held=self.actuation.hold(command.u, state), tick=state.tick + 1)

    # long: one frame's bookkeeping (which tick values are current, bodies vs controlled points)
    def frame(self, state: TickState, command: ControlOutput | None) -> Frame:
        """The frame of `state`, reusing this tick's values when they are current.

        Energy and φ_S are of the points eq. 3 acts on (the closed loop's state: bodies, or
        diff-drive offset points); distances to ∂S, separations and overlaps of the bodies.
        """
        alive, law = state.alive, self.law
        qc, vc = self.actuation.controlled(state)
        shape = self.targets.at(state.target, state.t)
        if command is None:  # between ticks: sense again
            pairs = law.pairs.pair_terms(qc, alive, state.tick, want_energy=True)
            obstacle = law.obstacle_term(qc, alive)
        else:
            pairs, obstacle = command.pairs, command.obstacle
        if command is not None and command.target == state.target and command.exact:
            s = command.s
        else:
            s, _ = shape.evaluate(qc)
        q, v = state.q, state.v
        if self.removed:
            s, qa, va, vca = s[alive], q[alive], v[alive], vc[alive]
        else:
            qa, va, vca = q, v, vc
        e = frame_energy(law, s, qc, vca, alive, pairs, obstacle)
        nearest = pairs.min_distance if qc is q else math.inf
        if not math.isfinite(nearest):  # exact only below the reach of the pair search
            guess = 1.5 * self._nearest if math.isfinite(self._nearest) else 1.0
            nearest, self._cells = min_pair_distance(qa, guess, self._cells)
        self._nearest = nearest
        self.tally.min_separation = min(self.tally.min_separation, nearest)
        depth, self.depth = self.depth, 0.0
        distance = boundary_distance(shape, qa)
        self.tally.max_penetration = max(self.tally.max_penetration, depth)
        series = frame_series(
            s=s,
            distance=distance,
            v=va,
            energy=e,
            min_distance=nearest,
            contacts=sum(self.world.contacts.values()),
            target=state.target,
            penetration=depth,
            pose=pose(shape.pose_frame),
            lag=lag_of(shape, qa, distance),
        )
        belief = self.localiser.belief() if self.localiser is not None else None
        series.update(belief_series(q, alive, belief, law.localisation is None))
        return Frame(state.t, q, v, alive, self.force, state.theta, series, belief)

    def record_final(self) -> None:
        """Record the state now as the last frame (end of run or interruption)."""
        self.state = state = self.read(self.t)
        last = self.recorder.last_time
        if last is not None and last == state.t and self.clock.record_due(self.step):
            return
        self.recorder.append(self.frame(state, None))


def frame_energy(
    law: ControlLaw,
    s: np.ndarray,
    qc: np.ndarray,
    vc: np.ndarray,
    alive: np.ndarray,
    pairs: Any,
    obstacle: Any,
) -> float:
    """E of eq. 8 (J/kg): shape, pair and obstacle potentials of the living robots' points.

    `s`, `vc`: the living robots' s (M,) and velocities (M, 2); `qc` (N, 2), `alive` (N,).
    """
    laws = law.pairs.laws
    e = energy(
        float(np.sum(s * s)),
        law.shape_gain,
        pairs.repulsion_energy,
        proximity_energy(qc, alive, laws.proximity, laws.edges),
        vc,
    )
    if obstacle is not None:
        e += obstacle.energy
    return e


def check_state(state: TickState, max_speed: float) -> None:
    """Raise BlowUp when a robot is faster than max_speed (m/s) or its state is not finite."""
    q, v = state.q, state.v
    limit2 = max_speed * max_speed  # a float product: inf for a huge limit, never OverflowError
    if state_within(q, v, limit2):  # one compiled pass; the diagnosis below only on failure
        return
    speed2 = v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1]  # removed robots keep finite stale values
    bad = state.alive & ~(np.isfinite(speed2) & np.isfinite(q).all(axis=1) & (speed2 <= limit2))
    i = int(np.flatnonzero(bad)[0]) if bad.any() else -1
    sp = math.sqrt(speed2[i]) if np.isfinite(speed2[i]) else float("nan")
    raise BlowUp(
        f"blow-up at t = {state.t:.4g} s: robot {i} has speed {sp:.4g} m/s "
        f"(physics.max_speed = {max_speed}) or a non-finite state"
    )
