"""What a diff-drive robot's wheel encoders read: the wheels' own spin, slip included.

The plant (`diffdrive.wheel_wrench`) treats each wheel as massless: its motor asks for a
longitudinal force F_m (clipped to the motor's torque-speed line at the wheel's ground
speed) and the floor gives at most μ m g / 2 (the friction circle). An encoder counts the
wheel's rotation, so it reads the rim speed w = ω_w r_w, not the ground speed of the
contact point, v_c = v·h ∓ (b/2) ω (left, right).

* **Rolling** (the wheel inside its circle): the floor supplies whatever the motor asks,
  the contact point does not slide and w = v_c.
* **Slipping** (asked for more than the circle holds, the plant scales the force back to
  F_floor): the motor's torque F_m r_w exceeds the floor's F_floor r_w, and a wheel of
  negligible inertia spins up within the step until the motor's back-EMF lowers its force
  to what the floor takes, F_max (1 − w/v_max) = F_floor forward (F_max (−1 − w/v_max) =
  F_floor in reverse): w = sgn(F_floor) v_max (1 − |F_floor| / F_max), the rim speed on the
  torque-speed line at the floor's force. The slip speed w − v_c has the sign of the force
  (kinetic friction opposes the rim's sliding); it is never taken against it.
* **Sliding sideways** (the lateral force saturates, v·n ≠ 0): the encoders measure only
  the rolling direction; the lateral motion is invisible to them (odometry assumes v·n = 0).

Derivation and limits: docs/localisation.md. Pure numpy, vectorised over robots.
"""

from __future__ import annotations

import numpy as np

from swarm_pymunk.robots.diffdrive import DiffDriveParams, wheel_speeds


def slipping(wheels: np.ndarray, cap: np.ndarray) -> np.ndarray:
    """(N, 2) bool: each wheel [left, right] is on its friction circle (the plant clipped it).

    Args:
        wheels: (N, 2, 2) per wheel the (longitudinal, lateral) force the plant applied, N
            (`Wrench.wheels`).
        cap: (N,) the circle's radius μ m g / 2, N.
    """
    norm = np.hypot(wheels[..., 0], wheels[..., 1])
    return norm >= cap[:, None] * (1.0 - 1e-12)


def rim_speeds(
    v: np.ndarray,
    theta: np.ndarray,
    omega: np.ndarray,
    wheels: np.ndarray,
    slip: np.ndarray,
    params: DiffDriveParams,
) -> np.ndarray:
    """Rim speeds [w_L, w_R] (N, 2), m/s, over one physics step (what the encoders count).

    Args:
        v: (N, 2) centre velocities at the start of the step, m/s.
        theta: (N,) headings, rad.
        omega: (N,) angular velocities, rad/s.
        wheels: (N, 2, 2) the plant's per-wheel (longitudinal, lateral) forces, N.
        slip: (N, 2) bool, the wheels on their friction circle (`slipping`).
        params: the diff-drive model (F_max, v_max, wheel base).
    """
    ground = wheel_speeds(v, theta, omega, params.wheel_base)
    if not slip.any():
        return ground
    floor = wheels[..., 0]
    sign = np.sign(floor)
    spun = sign * params.max_wheel_speed * (1.0 - np.abs(floor) / params.max_wheel_force)
    # never against the force: the rim slides forward of the ground for a forward force
    spun = ground + sign * np.maximum(sign * (spun - ground), 0.0)
    return np.where(slip, spun, ground)
