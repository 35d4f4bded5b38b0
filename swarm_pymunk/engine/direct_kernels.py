"""Compiled loads and stores of float64 fields at byte offsets of raw addresses (pure numba).

The direct engine path (`engine.direct`) keeps an array of the robots' cpBody addresses
(int64, 0 for a robot no longer in the space; user-space addresses are below 2⁶³) and the
byte offsets of the fields it reads and writes, probed at world creation; these kernels
walk that array once per call, reading or writing each field where Chipmunk keeps it, with
no record buffer in between. Nothing
here knows pymunk or a struct layout: addresses and offsets are arguments.
"""

from __future__ import annotations

from llvmlite import ir
from numba import njit, types
from numba.extending import intrinsic


@intrinsic
def _load(typingctx, addr):
    """The float64 at byte address `addr` (int64)."""

    def codegen(context, builder, signature, args):
        ptr = builder.inttoptr(args[0], ir.DoubleType().as_pointer())
        return builder.load(ptr)

    return types.float64(types.int64), codegen


@intrinsic
def _load_word(typingctx, addr):
    """The 64-bit word (a pointer) at byte address `addr` (int64), as an int64."""

    def codegen(context, builder, signature, args):
        ptr = builder.inttoptr(args[0], ir.IntType(64).as_pointer())
        return builder.load(ptr)

    return types.int64(types.int64), codegen


@intrinsic
def _store(typingctx, addr, value):
    """Write the float64 `value` at byte address `addr` (int64)."""

    def codegen(context, builder, signature, args):
        ptr = builder.inttoptr(args[0], ir.DoubleType().as_pointer())
        builder.store(args[1], ptr)
        return context.get_dummy_value()

    return types.void(types.int64, types.float64), codegen


@njit(cache=True)
def load_f64(addr, offset):
    """The float64 at `addr + offset` bytes (both int64)."""
    return _load(addr + offset)


@njit(cache=True)
def store_f64(addr, offset, value):
    """Write float64 `value` at `addr + offset` bytes."""
    _store(addr + offset, value)


@njit(cache=True)
def read_pose(addrs, offs, angle0, q, v, theta, omega):
    """Fill q, v (N, 2) and θ, ω (N,) of the robots whose address addrs[i] (N,) int64 is not 0.

    offs: (4,) int64 byte offsets of position, velocity, angle and angular velocity (each a
    float64, the vectors two); an angle offset < 0 means the bodies never turn (infinite
    moment): θ = angle0 (N,), ω = 0. Rows of robots with address 0 are left as they are.
    """
    op, ov, oa, ow = offs[0], offs[1], offs[2], offs[3]
    for i in range(addrs.shape[0]):
        a = addrs[i]
        if a == 0:
            continue
        q[i, 0] = _load(a + op)
        q[i, 1] = _load(a + op + 8)
        v[i, 0] = _load(a + ov)
        v[i, 1] = _load(a + ov + 8)
        if oa >= 0:
            theta[i] = _load(a + oa)
            omega[i] = _load(a + ow)
        else:
            theta[i] = angle0[i]
            omega[i] = 0.0


@njit(cache=True)
def write_vectors(addrs, offset, values):
    """Write values (N, 2) at byte `offset` of every non-zero address addrs[i] (N,) int64."""
    for i in range(addrs.shape[0]):
        a = addrs[i]
        if a == 0:
            continue
        _store(a + offset, values[i, 0])
        _store(a + offset + 8, values[i, 1])


@njit(cache=True)
def write_wrench(addrs, f_offset, t_offset, force, torque):
    """Write force (N, 2) and torque (N,) at their byte offsets of every non-zero address."""
    for i in range(addrs.shape[0]):
        a = addrs[i]
        if a == 0:
            continue
        _store(a + f_offset, force[i, 0])
        _store(a + f_offset + 8, force[i, 1])
        _store(a + t_offset, torque[i])


@njit(cache=True)
def asleep(addrs, root_offset):
    """How many non-zero addresses addrs (N,) hold a non-zero pointer at `root_offset`.

    Chipmunk marks a sleeping body by the root of its sleeping component; a store does not
    wake it (pymunk's setters do), so the caller wakes those bodies through pymunk.
    """
    n = 0
    for i in range(addrs.shape[0]):
        a = addrs[i]
        if a != 0 and _load_word(a + root_offset) != 0:
            n += 1
    return n
