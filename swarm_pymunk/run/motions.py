"""Pre-run checks of moving targets: a motion must keep ∂S inside the arena's walls.

Each moving target's ∂S (sampled once) is carried by its pose at the path's knots over the
whole run (`paths.Path.knots`: every waypoint, and at least 64 times between), and every
carried point must lie inside the walls' inner box. The motion's clock starts when the
target does, so a schedule entry is checked over the whole duration too (conservative).
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.errors import ScenarioError
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.base import Shape
from swarm_pymunk.shapes.motion import to_world
from swarm_pymunk.shapes.moving import MovingShape


def target_key(k: int) -> str:
    """The key path of target k: `shape`, or `schedule.{k-1}.shape`."""
    return "shape" if k == 0 else f"schedule.{k - 1}.shape"


def check_motions(scenario: Scenario, shapes: list[Shape]) -> None:
    """Raise ScenarioError when a moving target's ∂S leaves the arena during the run."""
    if scenario.arena is None:
        return
    x0, y0, x1, y1 = scenario.arena.box
    for k, shape in enumerate(shapes):
        if not isinstance(shape, MovingShape):
            continue
        points = np.concatenate(shape.inner.boundary(200))
        for t in shape.path.knots(scenario.duration):
            q = to_world(shape.path.frame(float(t)), points)
            out = (q[:, 0] < x0) | (q[:, 0] > x1) | (q[:, 1] < y0) | (q[:, 1] > y1)
            if out.any():
                x, y = q[np.flatnonzero(out)[0]]
                raise ScenarioError(
                    f"{target_key(k)}.motion",
                    f"carries the boundary out of the arena (box {list(scenario.arena.box)}) "
                    f"at t = {t:.4g} s of its motion: point ({x:.4g}, {y:.4g}) m",
                )
