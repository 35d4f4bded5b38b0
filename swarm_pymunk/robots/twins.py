"""The robots' parts that exist twice: a numpy reference and its compiled (numba) twin.

    make_diffdrive_maths(compiled) -> DiffDriveMaths    wheel commands, plant, offset points
    make_speed_governor(compiled) -> SpeedGovernor      point robots' top speed

The pattern of `laws`: one Protocol per part, two classes that satisfy it (`Numpy<Part>`,
the reference, whose functions in `diffdrive` and `limits` carry the derivation;
`Compiled<Part>`, the numba twins of `diffdrive_kernels`, equal to 1e-12), and a factory
`make_<part>(compiled)`. A run chooses once: `run/sim.py` reads `control.backend`
(`compiled = backend == "numba"`) and passes it to `make_actuation`, which builds each
part; nothing in the tick asks which form it has. The gain errors and the actuator noise are
drawn per control tick, not per step, and have the numpy form only.
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from swarm_pymunk.robots import diffdrive, diffdrive_kernels, limits
from swarm_pymunk.robots.diffdrive import DiffDriveParams, Wrench


class DiffDriveMaths(Protocol):
    """The diff-drive model's per-step maths (arguments and units: `robots.diffdrive`)."""

    def control_points(
        self, q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray, offset: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Offset points p (N, 2), m, and their velocities ṗ (N, 2), m/s."""
        ...

    def wheel_commands(
        self,
        u: np.ndarray,
        theta: np.ndarray,
        v: np.ndarray,
        omega: np.ndarray,
        mass: np.ndarray | float,
        inertia: np.ndarray | float,
        params: DiffDriveParams,
        period: float | None = None,
        damping: float = 1.0,
    ) -> np.ndarray:
        """The controller's wheel forces [F_L, F_R] (N, 2), N, realising p̈ = u."""
        ...

    def wheel_wrench(
        self,
        commands: np.ndarray,
        theta: np.ndarray,
        v: np.ndarray,
        omega: np.ndarray,
        mass: np.ndarray,
        inertia: np.ndarray,
        params: DiffDriveParams,
        dt: float,
        gravity: float,
        damping: float = 1.0,
    ) -> Wrench:
        """The plant: wheel commands (N, 2), N, through motor curve and traction, one step."""
        ...


class NumpyDiffDriveMaths:
    """The reference (`robots.diffdrive`)."""

    control_points = staticmethod(diffdrive.control_points)
    wheel_commands = staticmethod(diffdrive.wheel_commands)
    wheel_wrench = staticmethod(diffdrive.wheel_wrench)


class CompiledDiffDriveMaths:
    """The compiled twin (`robots.diffdrive_kernels`)."""

    control_points = staticmethod(diffdrive_kernels.control_points)
    wheel_commands = staticmethod(diffdrive_kernels.wheel_commands)
    wheel_wrench = staticmethod(diffdrive_kernels.wheel_wrench)


def make_diffdrive_maths(compiled: bool) -> DiffDriveMaths:
    """The compiled twin, or the numpy reference."""
    return CompiledDiffDriveMaths() if compiled else NumpyDiffDriveMaths()


class SpeedGovernor(Protocol):
    """A point robot's top speed (`limits.speed_governor`: arguments, units, the law)."""

    def govern(
        self,
        force: np.ndarray,
        v: np.ndarray,
        mass: np.ndarray | float,
        dt: float,
        max_speed: float,
        max_force: np.ndarray | float | None = None,
        damping: float = 1.0,
    ) -> np.ndarray:
        """The force (N, 2), N, cut to the top speed and the force cap."""
        ...


class NumpySpeedGovernor:
    """The reference (`limits.speed_governor`)."""

    govern = staticmethod(limits.speed_governor)


class CompiledSpeedGovernor:
    """The compiled twin (`diffdrive_kernels.speed_governor`)."""

    govern = staticmethod(diffdrive_kernels.speed_governor)


def make_speed_governor(compiled: bool) -> SpeedGovernor:
    """The compiled twin, or the numpy reference."""
    return CompiledSpeedGovernor() if compiled else NumpySpeedGovernor()
