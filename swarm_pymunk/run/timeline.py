"""Timed actions of a run: events, shape switches (at a time or once converged), kicks.

Each action maps a `TickState` to a new one (and appends to the run's log); what it changes
in the world (removed bodies, new velocities) the loop writes back. Draws come from the
run's one generator, in the order the actions fire.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from swarm_pymunk.laws.control import ControlOutput
from swarm_pymunk.run.clock import Clock
from swarm_pymunk.run.state import TickState
from swarm_pymunk.schema.scenario import Exploration, Kick, RemoveRobots, ScheduleEntry
from swarm_pymunk.shapes.base import first_order_distance

Distance = Callable[[int, np.ndarray, float], np.ndarray]
"""distance(target, q, t) -> (M,) distance of positions q (M, 2) to that target's ∂S at time
t (s), m."""


class Timeline:
    """What is due when, besides the control law.

    Args:
        events: the scenario's `events` (fired in time order, ties in file order).
        schedule: the scenario's `schedule` (a queue: only its head can fire).
        exploration: the `control.exploration` block, or None.
        control_period: s, how much idle time one control tick adds.
        tolerance, speed_tolerance: 'on ∂S' (m) and 'at rest' (m/s), for convergence and idling.
        distance: the true distance to a target's ∂S (for `at: converged`).
        rng: the run's generator.
    """

    def __init__(
        self,
        events: list[RemoveRobots | Kick],
        schedule: list[ScheduleEntry],
        exploration: Exploration | None,
        control_period: float,
        tolerance: float,
        speed_tolerance: float,
        distance: Distance,
        rng: np.random.Generator,
    ):
        self.events = sorted(events, key=lambda e: e.at)
        self.schedule = list(schedule)
        self.exploration = exploration
        self.control_period = control_period
        self.tolerance = tolerance
        self.speed_tolerance = speed_tolerance
        self.distance = distance
        self.rng = rng
        self.log: list[dict[str, Any]] = []
        self.kicks = 0
        self._next_event = 0
        self._idle: np.ndarray | None = None  # s each robot has idled off ∂S

    def event_due(self, t: float) -> bool:
        """An event is due at time t."""
        return self._next_event < len(self.events) and Clock.reached(
            t, self.events[self._next_event].at
        )

    def fire_events(self, state: TickState) -> TickState:
        """Apply every event due at state.t, in order."""
        while self.event_due(state.t):
            event = self.events[self._next_event]
            self._next_event += 1
            if isinstance(event, RemoveRobots):
                state = self._remove(state, event)
            else:
                state = self._kick(state, event)
        return state

    def switch_on_time(self, state: TickState) -> TickState:
        """At a control tick: the next target, if the schedule's head is timed and due."""
        head = self.schedule[0] if self.schedule else None
        if head is not None and head.at != "converged" and Clock.reached(state.t, head.at):
            return self._switch(state)
        return state

    def after_control(self, state: TickState, command: ControlOutput) -> TickState:
        """At a control tick, after the law: exploration kicks, then `at: converged`."""
        converged_due = bool(self.schedule) and self.schedule[0].at == "converged"
        if self.exploration is None and not converged_due:
            return state
        v, alive = state.v, state.alive
        speed2 = v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1]
        if self.exploration is not None:
            state = self._explore(state, first_order_distance(command.s, command.grad_s), speed2)
        if converged_due:
            dist = self.distance(state.target, state.q[alive], state.t)
            if np.all(dist < self.tolerance) and np.all(speed2[alive] < self.speed_tolerance**2):
                state = self._switch(state)
        return state

    def _switch(self, state: TickState) -> TickState:
        self.schedule.pop(0)
        target = state.target + 1
        self.log.append({"t": state.t, "kind": "schedule", "shape_index": target})
        return state.evolve(target=target)

    def _explore(self, state: TickState, dist: np.ndarray, speed2: np.ndarray) -> TickState:
        """The paper's §7 escape: a robot idle off ∂S for `idle_time` gets a random kick.

        `dist` is each robot's own estimate |s| / |∇s| (what a robot can know locally).
        """
        ex = self.exploration
        idle = state.alive & (dist > self.tolerance) & (speed2 < self.speed_tolerance**2)
        before = self._idle if self._idle is not None else np.zeros(len(idle))
        self._idle = np.where(idle, before + self.control_period, 0.0)
        due = np.flatnonzero(self._idle >= ex.idle_time)
        if not len(due):
            return state
        angle = self.rng.uniform(0.0, 2 * np.pi, len(due))
        v = state.v.copy()
        v[due] += ex.speed * np.column_stack([np.cos(angle), np.sin(angle)])
        self._idle[due] = 0.0
        self.kicks += len(due)
        self.log.append({"t": state.t, "kind": "exploration_kick", "robots": due.tolist()})
        return state.evolve(v=v)

    def _remove(self, state: TickState, event: RemoveRobots) -> TickState:
        living = np.flatnonzero(state.alive)
        if event.robots is not None:
            who = np.array(sorted(set(event.robots) & set(living.tolist())), dtype=np.int64)
        else:
            size = min(event.count, len(living))
            who = np.sort(self.rng.choice(living, size=size, replace=False))
        alive, held = state.alive.copy(), state.held.copy()
        alive[who] = False
        held[who] = 0.0
        self.log.append({"t": state.t, "kind": "remove_robots", "robots": who.tolist()})
        return state.evolve(alive=alive, held=held)

    def _kick(self, state: TickState, event: Kick) -> TickState:
        alive = state.alive
        if event.robots == "all":
            who = np.flatnonzero(alive)
        else:
            who = np.array([r for r in event.robots if alive[r]], dtype=np.int64)
        angle = self.rng.uniform(0.0, 2 * np.pi, len(who))
        v = state.v.copy()
        v[who] += event.speed * np.column_stack([np.cos(angle), np.sin(angle)])
        self.log.append({"t": state.t, "kind": "kick", "robots": who.tolist()})
        return state.evolve(v=v)
