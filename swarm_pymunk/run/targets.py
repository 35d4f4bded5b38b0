"""The run's targets at a time: each carried by its motion, blended while a schedule morphs.

    Targets(shapes, blends).at(target, t) -> Shape

A target's motion time counts from the moment it becomes the target (0 for `shape`); a
`schedule` entry with `blend: B` is, for B seconds after its switch, the blend
(1 − β) s_prev + β s_next with β = 3x² − 2x³, x = (time since the switch) / B (`moving.Blend`),
the previous target still moving on its own clock. A static target is the same object at every
time, so a run without motion pays one method call per tick.
"""

from __future__ import annotations

from collections.abc import Sequence

from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import Shape
from swarm_pymunk.shapes.moving import Blend, smoothstep


class Targets:
    """The targets in schedule order, asked for where they are at a time.

    Args:
        shapes: index 0 is `shape`, k is `schedule[k-1].shape` (static or `MovingShape`).
        blends: (len(shapes),) morph time of each target, s (0: a switch; target 0's is 0).
    """

    def __init__(self, shapes: list[Shape], blends: Sequence[float] = ()):
        self.shapes = shapes
        self.blends = list(blends) + [0.0] * (len(shapes) - len(blends))
        self._since: dict[int, float] = {0: 0.0}

    @classmethod
    def of(cls, scenario: Scenario, shapes: list[Shape]) -> Targets:
        """The targets of a scenario (its schedule's `blend` times)."""
        return cls(shapes, [0.0] + [entry.blend for entry in scenario.schedule])

    @classmethod
    def replay(cls, scenario: Scenario, shapes: list[Shape], events: list[dict]) -> Targets:
        """The targets of a finished run, its switch times read from its event log."""
        targets = cls.of(scenario, shapes)
        for event in events:
            if event.get("kind") == "schedule":
                targets.since(int(event["shape_index"]), float(event["t"]))
        return targets

    def since(self, target: int, t: float) -> float:
        """When `target` became the target, s (the first time it is asked for)."""
        return self._since.setdefault(target, t)

    def at(self, target: int, t: float) -> Shape:
        """Target `target` as it is at run time t, s."""
        since = self.since(target, t)
        shape = self.shapes[target].at(t - since)
        blend = self.blends[target]
        if blend > 0.0 and t - since < blend:
            before = target - 1
            prev = self.shapes[before].at(t - self._since.get(before, 0.0))
            return Blend(prev, shape, smoothstep((t - since) / blend))
        return shape
