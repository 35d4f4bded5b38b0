"""The diff-drive robots' wheels on the floor: wheel commands → the bodies' wrench, per step.

Before every physics step the plant turns the wheel forces the controller asks for into the
force and torque the bodies get, with the true masses and moments of inertia: the motor's
torque–speed line and the friction circle of each wheel (`diffdrive.wheel_wrench`, the law;
its compiled twin by default), then writes them to the engine (one batch call).
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.engine.protocol import Engine
from swarm_pymunk.robots.diffdrive import DiffDriveParams, Wrench
from swarm_pymunk.robots.twins import DiffDriveMaths


class DiffDrivePlant:
    """The wheels of N diff-drive robots.

    Args:
        params: the diff-drive model.
        masses: (N,) true masses, kg.
        inertias: (N,) true moments of inertia, kg·m² (the engine's bodies' own).
        dt: physics step, s.
        gravity: g, m/s² (the wheels' load m g / 2 each).
        step_damping: the floor-drag factor of one step, exp(−γ dt).
        maths: the numpy reference or the compiled twin (`twins.make_diffdrive_maths`).
    """

    def __init__(
        self,
        params: DiffDriveParams,
        masses: np.ndarray,
        inertias: np.ndarray,
        dt: float,
        gravity: float,
        step_damping: float,
        maths: DiffDriveMaths,
    ):
        self.params = params
        self.masses = np.asarray(masses, dtype=float)
        self.inertias = np.asarray(inertias, dtype=float)
        self.dt = float(dt)
        self.gravity = float(gravity)
        self.step_damping = float(step_damping)
        self.maths = maths

    def push(
        self,
        engine: Engine,
        commands: np.ndarray,
        v: np.ndarray,
        theta: np.ndarray,
        omega: np.ndarray,
        alive: np.ndarray,
    ) -> Wrench:
        """Write the step's wrench for wheel commands [F_L, F_R] (N, 2), N, at the pose given.

        v (N, 2), m/s, θ (N,), rad, ω (N,), rad/s: the pose before the step. Removed robots
        (`alive` (N,) false) get a zero wrench. Call once before every physics step.
        """
        w = self.maths.wheel_wrench(
            commands,
            theta,
            v,
            omega,
            self.masses,
            self.inertias,
            self.params,
            self.dt,
            self.gravity,
            self.step_damping,
        )
        if not alive.all():
            w.force[~alive] = 0.0
            w.torque[~alive] = 0.0
        engine.write_wrench(w.force, w.torque)
        return w
