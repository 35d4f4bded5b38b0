"""Per-robot passes of a control tick that are not pair sums (numba).

Eq. 3's shape and damping term (`shape_command`) and the loop's check that the state is
still finite and below the blow-up speed (`state_within`).
"""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True)
def shape_command(s, grad_s, v, shape_gain, damping):
    """−2 k_s s ∇s − c v (N, 2) for s (N,), ∇s (N, 2), v (N, 2): eq. 3's shape and damping.

    One pass, the same operations in the same order as the numpy expression
    `(-2 k_s) * s[:, None] * ∇s − c * v` (so the same values bit for bit).
    """
    n = s.shape[0]
    out = np.empty((n, 2))
    a = -2.0 * shape_gain
    for i in range(n):
        f = a * s[i]
        out[i, 0] = f * grad_s[i, 0] - damping * v[i, 0]
        out[i, 1] = f * grad_s[i, 1] - damping * v[i, 1]
    return out


@njit(cache=True)
def state_within(q, v, limit2):
    """True when every robot's speed² ≤ limit2 (m²/s²) and every coordinate is finite.

    q, v: (N, 2) positions (m) and velocities (m/s), removed robots included (they keep
    finite stale values). A NaN speed fails the test (NaN <= x is false).
    """
    for i in range(q.shape[0]):
        s2 = v[i, 0] * v[i, 0] + v[i, 1] * v[i, 1]
        if not s2 <= limit2:
            return False
        if not (np.isfinite(q[i, 0]) and np.isfinite(q[i, 1])):
            return False
    return True
