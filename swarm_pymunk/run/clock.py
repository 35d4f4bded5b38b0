"""When things happen in a run: physics steps, control ticks, recorded frames, timed actions."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from swarm_pymunk.schema.scenario import Scenario

TIME_EPS = 1e-9
"""An action set for time `at` is due at the first step with t >= at − TIME_EPS, s."""


@dataclass(frozen=True, slots=True)
class Clock:
    """Fixed physics steps; control and recording every so many of them.

    Attributes:
        dt: physics step, s.
        n_steps: physics steps in the run.
        control_every: physics steps per control tick (zero-order hold in between).
        record_every: physics steps between recorded frames.
    """

    dt: float
    n_steps: int
    control_every: int
    record_every: int

    @classmethod
    def of(cls, scenario: Scenario) -> Clock:
        """The clock of a validated scenario."""
        return cls(scenario.physics.dt, scenario.n_steps, scenario.substeps, scenario.record_stride)

    def time(self, step: int) -> float:
        """Simulated time at the start of physics step `step`, s."""
        return step * self.dt

    def control_due(self, step: int) -> bool:
        """A control tick runs before this physics step."""
        return step % self.control_every == 0

    def record_due(self, step: int) -> bool:
        """A frame is recorded before this physics step."""
        return step % self.record_every == 0

    @staticmethod
    def reached(t: float, at: float) -> bool:
        """Time t has reached an action's time `at` (s), up to TIME_EPS."""
        return t >= at - TIME_EPS

    @property
    def n_frames(self) -> int:
        """Frames a whole run records: every `record_every` steps, plus the final state."""
        return -(-self.n_steps // self.record_every) + 1

    @property
    def duration(self) -> float:
        """Simulated time of the whole run, s."""
        return self.n_steps * self.dt
