"""The state of a run between physics steps, as an immutable record."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True, slots=True)
class TickState:
    """Where the swarm is at one physics step (arrays are read-only).

    Attributes:
        q: (N, 2) float64 body centres, m, y up (removed robots keep their last values).
        v: (N, 2) float64 velocities of the centres, m/s.
        alive: (N,) bool, robot still in the world.
        held: (N, k) float64, what the actuation stage holds from one control tick to the
            next (zero-order hold; its layout is the stage's, see `actuation`: point robots
            hold a force, N; diff-drive robots the commanded acceleration of their offset
            point, m/s², and the tick's per-wheel force noise, N).
        theta: (N,) float64 body headings, rad (Chipmunk's unwrapped angle).
        omega: (N,) float64 angular velocities, rad/s (counter-clockwise positive).
        t: simulated time, s.
        tick: control ticks done so far (the sensing hash's counter).
        target: index of the current target shape (0: `shape`, k: `schedule[k-1]`).
    """

    q: np.ndarray
    v: np.ndarray
    alive: np.ndarray
    held: np.ndarray
    theta: np.ndarray
    omega: np.ndarray
    t: float = 0.0
    tick: int = 0
    target: int = 0

    def evolve(
        self,
        *,
        q: np.ndarray | None = None,
        v: np.ndarray | None = None,
        alive: np.ndarray | None = None,
        held: np.ndarray | None = None,
        theta: np.ndarray | None = None,
        omega: np.ndarray | None = None,
        t: float | None = None,
        tick: int | None = None,
        target: int | None = None,
    ) -> TickState:
        """A copy with the given fields replaced (new arrays are made read-only).

        Written out rather than `dataclasses.replace`, which costs ~10 µs: this runs twice
        per physics step.
        """
        return TickState(
            self.q if q is None else frozen(q),
            self.v if v is None else frozen(v),
            self.alive if alive is None else frozen(alive),
            self.held if held is None else frozen(held),
            self.theta if theta is None else frozen(theta),
            self.omega if omega is None else frozen(omega),
            self.t if t is None else t,
            self.tick if tick is None else tick,
            self.target if target is None else target,
        )


def frozen(a: np.ndarray) -> np.ndarray:
    """`a` itself, made read-only."""
    a.flags.writeable = False
    return a


def initial_state(start: np.ndarray, held_width: int = 2) -> TickState:
    """All robots at rest at `start` (N, 2), heading 0, nothing held (N, held_width), t = 0."""
    n = len(start)
    return TickState(
        q=frozen(np.array(start, dtype=float)),
        v=frozen(np.zeros((n, 2))),
        alive=frozen(np.ones(n, dtype=bool)),
        held=frozen(np.zeros((n, held_width))),
        theta=frozen(np.zeros(n)),
        omega=frozen(np.zeros(n)),
    )
