"""Compiled copies between `pymunk.batch` records and the robots' arrays (pure numba).

numpy's strided copies out of a batch record (`q[:] = rows[:, 1:3]`, one per field) cost
1.6 ms at 100,000 robots; one compiled pass costs 0.4 ms. Records are rows of a float
buffer, record k holding robot order[k]; the columns of each field are asked of pymunk
(`batch.get_body_layout`) by `world.py`, never hard-coded here.
"""

from __future__ import annotations

from numba import njit


@njit(cache=True)
def unpack_pose(rows, order, cols, angle0, q, v, theta, omega):
    """Fill q, v (N, 2) and θ, ω (N,) of robots order[k] from records rows (K, stride).

    cols: (4,) int64 first columns of position, velocity, angle and angular velocity; an
    angle column < 0 means the bodies never turn (infinite moment): θ = angle0 (N,), ω = 0.
    """
    cp, cv, ca, cw = cols[0], cols[1], cols[2], cols[3]
    for k in range(order.shape[0]):
        i = order[k]
        q[i, 0] = rows[k, cp]
        q[i, 1] = rows[k, cp + 1]
        v[i, 0] = rows[k, cv]
        v[i, 1] = rows[k, cv + 1]
        if ca >= 0:
            theta[i] = rows[k, ca]
            omega[i] = rows[k, cw]
        else:
            theta[i] = angle0[i]
            omega[i] = 0.0
