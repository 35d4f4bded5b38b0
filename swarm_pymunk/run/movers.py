"""Moving obstacles: kinematic bodies carried by a rigid motion, sensed like static ones.

    MovingObstacles.of(scenario, compiled) -> MovingObstacles | None
    movers.at(t)            the poses now (once per physics step, before the control law)
    movers.push(world)      write them into the engine's kinematic bodies (before its step)
    movers.term(q, alive)   the sensed push of every moving obstacle (the `obstacle` law)

Each obstacle is described in its own frame, centred on its pivot (its centre); at time t its
body stands at c + a(t) turned by θ(t) and moves with ȧ(t), θ̇(t), so Chipmunk pushes the
robots it meets for real. A robot senses it as it senses a static surface: its position is
carried into the obstacle's frame, the static law's push is evaluated there and turned back.
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.engine.bodies import Static
from swarm_pymunk.laws.obstacle_forces import ObstacleForces, make_obstacle_forces
from swarm_pymunk.laws.obstacles import ObstacleLaw, ObstacleTerm, Surfaces
from swarm_pymunk.run.physical import obstacle_static
from swarm_pymunk.schema.scenario import Scenario
from swarm_pymunk.shapes.build import obstacle_centre
from swarm_pymunk.shapes.motion import Frame, identity_frame
from swarm_pymunk.shapes.paths import Path, make_path


def shifted(obstacle: object, by: np.ndarray) -> object:
    """The obstacle block moved by −`by` (2,), m (its own frame: the pivot at the origin)."""
    dx, dy = float(by[0]), float(by[1])
    if hasattr(obstacle, "center"):
        cx, cy = obstacle.center
        return obstacle.model_copy(update={"center": (cx - dx, cy - dy), "motion": None})
    if hasattr(obstacle, "a"):
        (ax, ay), (bx, by_) = obstacle.a, obstacle.b
        update = {"a": (ax - dx, ay - dy), "b": (bx - dx, by_ - dy), "motion": None}
        return obstacle.model_copy(update=update)
    points = [(x - dx, y - dy) for x, y in obstacle.points]
    return obstacle.model_copy(update={"points": points, "motion": None})


def moving_indices(scenario: Scenario) -> list[int]:
    """Indices of the obstacles that move."""
    return [i for i, ob in enumerate(scenario.obstacles) if ob.motion is not None]


class MovingObstacles:
    """The run's moving obstacles, their poses now and their sensed push.

    Args:
        paths: each obstacle's motion (pivot: its centre).
        bodies: each obstacle's static record in its own frame (pivot at the origin).
        forces: each obstacle's sensed push in its own frame, or None without the law.
    """

    def __init__(
        self, paths: list[Path], bodies: list[Static], forces: list[ObstacleForces] | None
    ):
        self.paths = paths
        self.bodies = bodies
        self.forces = forces
        self.frames: list[Frame] = [identity_frame(p.pivot) for p in paths]

    @classmethod
    def of(cls, scenario: Scenario, *, compiled: bool) -> MovingObstacles | None:
        """The scenario's moving obstacles (None when none moves)."""
        idx = moving_indices(scenario)
        if not idx:
            return None
        obstacles = [scenario.obstacles[i] for i in idx]
        paths = [make_path(ob.motion, obstacle_centre(ob)) for ob in obstacles]
        own = [shifted(ob, p.pivot) for ob, p in zip(obstacles, paths, strict=True)]
        spec = scenario.control.obstacle
        forces = None
        if spec is not None:
            law = ObstacleLaw.from_spec(spec)
            forces = [
                make_obstacle_forces(law, Surfaces.from_scenario([ob], None), compiled)
                for ob in own
            ]
        return cls(paths, [obstacle_static(ob) for ob in own], forces)

    def at(self, t: float) -> None:
        """Take the poses at run time t, s."""
        self.frames = [p.frame(t) for p in self.paths]

    def poses(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Body positions (K, 2) m, angles (K,) rad, velocities (K, 2) m/s, rates (K,) rad/s."""
        f = self.frames
        return (
            np.array([fr.pivot + fr.offset for fr in f]),
            np.array([fr.angle for fr in f]),
            np.array([fr.velocity for fr in f]),
            np.array([fr.omega for fr in f]),
        )

    def push(self, world: object) -> None:
        """Write the poses into the engine's kinematic bodies (`World.move_kinematic`)."""
        world.move_kinematic(*self.poses())  # type: ignore[attr-defined]

    def term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm | None:
        """Σ over moving obstacles of the sensed push (N, 2), m/s², energy and clips."""
        if self.forces is None:
            return None
        u, energy, clips = np.zeros_like(q), 0.0, 0
        for frame, forces in zip(self.frames, self.forces, strict=True):
            c, s = np.cos(frame.angle), np.sin(frame.angle)
            r = q - (frame.pivot + frame.offset)
            local = np.column_stack([c * r[:, 0] + s * r[:, 1], -s * r[:, 0] + c * r[:, 1]])
            part = forces.term(local, alive)
            u += np.column_stack(
                [c * part.u[:, 0] - s * part.u[:, 1], s * part.u[:, 0] + c * part.u[:, 1]]
            )
            energy += part.energy
            clips += part.clips
        return ObstacleTerm(u, energy, clips)
