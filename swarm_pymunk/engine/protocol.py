"""What the run and the robots ask of the physics engine: one Protocol (`world.World`).

The loop reads poses, writes velocities after timed actions, removes robots, steps and asks
for contacts; the actuation stage writes each step's forces (point robots) or forces and
torques (diff-drive robots). Arrays are in robot order and cover all N robots; the engine
reads or writes only the living ones (removed robots' rows are left as they are).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np


class Engine(Protocol):
    """The physics world of one run (see `world.World` for the pymunk adapter)."""

    contacts: dict[str, int]
    """Contacts begun so far: {'robot_robot': ..., 'robot_obstacle': ...}."""

    def read_pose(self, q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray) -> None:
        """Fill q, v (N, 2) (m, m/s) and θ, ω (N,) (rad, rad/s) of the living robots."""
        ...

    def write_forces(self, force: np.ndarray) -> None:
        """Apply forces (N, 2), N, at the centres for the next step."""
        ...

    def write_wrench(self, force: np.ndarray, torque: np.ndarray) -> None:
        """Apply forces (N, 2), N, and torques (N,), N·m, for the next step."""
        ...

    def write_velocities(self, v: np.ndarray) -> None:
        """Set velocities (N, 2), m/s."""
        ...

    def remove(self, robots: np.ndarray) -> None:
        """Take robots (indices) out of the world."""
        ...

    def step(self) -> None:
        """Advance one fixed physics step."""
        ...

    def contact_depth(self) -> float:
        """Deepest overlap among the contacts of the last step, m (`max_penetration`)."""
        ...
