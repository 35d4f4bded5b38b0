"""The direct engine path: compiled loads and stores where Chipmunk keeps each robot's state.

    choose(path=None) -> (direct: bool, why_not: str | None)
    DirectIO(bodies, turns, angles) .read_pose .write_forces .write_wrench .write_velocities

A cpBody keeps its position, velocity, force, angle, angular velocity and torque at fixed
byte offsets of its struct (`OFFSETS`, those of the Chipmunk build shipped with the pymunk
versions in `LAYOUTS_SEEN`). `DirectIO` keeps the robots' cpBody addresses in an int64
array (robot order, 0 for a robot removed from the space), rebuilt on every removal, and
reads and writes through `direct_kernels` with no `pymunk.batch` record in between; the
`pymunk.Body` objects stay referenced by the world, so no address is ever freed under it.

The offsets are private to one Chipmunk build, so the path is chosen per process by a
self-test (`probe`): on a scratch body every field is written through pymunk's public API
and read through the offsets, then written through the offsets and read through the API,
and a sleeping body must show through the sleeping-root offset. If pymunk is not a version
whose layout the tests have seen, or any value differs, the world uses `pymunk.batch`
(`engine.world`) and says why in one `EngineWarning`. Both paths give bit-identical runs.

`SWARM_PYMUNK_ENGINE` (internal, for tests and benchmarks) forces a path: `batch`, or
`direct` (an error if the self-test fails); unset, the self-test decides.
"""

from __future__ import annotations

import math
import os
import warnings
from functools import cache

import numpy as np
import pymunk
from pymunk._chipmunk import ffi

from swarm_pymunk.engine import direct_kernels as k
from swarm_pymunk.errors import InputError

ENV = "SWARM_PYMUNK_ENGINE"
"""Environment variable forcing a path: 'batch' or 'direct' (internal)."""

LAYOUTS_SEEN = {"7.4.0": "2.4.1-47e051689dcd747ad0cc329669d0768767279101"}
"""pymunk version -> Chipmunk (Munk2D) build whose cpBody layout the tests have checked."""

OFFSETS = {
    "position": 64,
    "velocity": 80,
    "force": 96,
    "angle": 112,
    "angular_velocity": 120,
    "torque": 128,
    "sleeping_root": 248,
}
"""Byte offsets in a cpBody of the fields the direct path touches (vectors: x then y)."""


MAX_OFFSET = 256
"""The largest offset the self-test will read (the struct is 272 bytes in the build seen)."""

STORED = ("velocity", "force", "torque")
"""The fields the direct path writes (position and angle are only read: pymunk's getters
read them from the body's transform, which Chipmunk derives from them after every step)."""


class EngineWarning(UserWarning):
    """The engine falls back to its slower path (the direct path's self-test failed)."""


def _address(body: pymunk.Body) -> int:
    """The cpBody address of a pymunk body (an int)."""
    return int(ffi.cast("intptr_t", body._body))


def _offsets_now() -> tuple[tuple[str, int], ...]:
    return tuple(sorted(OFFSETS.items()))


@cache
def _probe(offsets: tuple[tuple[str, int], ...], version: str, chipmunk: str) -> str | None:
    """Why the direct path cannot run with these offsets and versions, or None if it can."""
    if LAYOUTS_SEEN.get(version) != chipmunk:
        return f"pymunk {version} (Chipmunk {chipmunk}) is not a version whose layout was checked"
    off = dict(offsets)
    for name, at in off.items():  # never touch memory beyond a cpBody (~270 bytes)
        if not (0 <= at <= MAX_OFFSET and at % 8 == 0):
            return f"cpBody.{name} at byte {at} is outside a cpBody's aligned words"
    space = pymunk.Space()
    space.sleep_time_threshold = 1.0
    body = pymunk.Body(1.25, 3.5)
    space.add(body, pymunk.Circle(body, 0.5))
    vectors = ("position", "velocity", "force")
    scalars = ("angle", "angular_velocity", "torque")
    values = dict(zip(vectors + scalars, (0.5, 1.75, -2.25, 0.625, -3.125, 4.5), strict=True))
    for name in vectors:
        setattr(body, name, (values[name], values[name] + 0.5))
    for name in scalars:
        setattr(body, name, values[name])
    addr = _address(body)
    for name in vectors:  # the API's writes, read through the offsets
        got = (k.load_f64(addr, off[name]), k.load_f64(addr, off[name] + 8))
        if got != (values[name], values[name] + 0.5):
            return f"cpBody.{name} is not at byte {off[name]}"
    for name in scalars:
        if k.load_f64(addr, off[name]) != values[name]:
            return f"cpBody.{name} is not at byte {off[name]}"
    for name in STORED:  # stores through the offsets, read through the API
        k.store_f64(addr, off[name], -7.5)
        got = getattr(body, name)
        if (tuple(got) if name in vectors else (got,))[0] != -7.5:
            return f"a store at byte {off[name]} is not cpBody.{name}"
    body.force, body.torque = (0.0, 0.0), 0.0
    awake = k.asleep(np.array([addr]), off["sleeping_root"])
    body.sleep()
    slept = k.asleep(np.array([addr]), off["sleeping_root"])
    if (awake, slept) != (0, 1):
        return f"cpBody's sleeping root is not at byte {off['sleeping_root']}"
    return None


def forced_path() -> str | None:
    """The path `SWARM_PYMUNK_ENGINE` forces ('direct', 'batch'), or None when it is unset.

    Raises InputError for any other value (checked before a run by `run.setup.preflight`).
    """
    path = os.environ.get(ENV) or None
    if path not in (None, "direct", "batch"):
        raise InputError(f"{ENV} = {path!r}: expected 'direct' or 'batch' (or unset)")
    return path


def choose(path: str | None = None) -> tuple[bool, str | None]:
    """Whether this process runs the direct path, and if not why (None when forced to batch).

    `path`: 'direct', 'batch' or None (then `SWARM_PYMUNK_ENGINE`, else the self-test).
    Raises InputError for another value, RuntimeError when the direct path is forced and its
    self-test fails.
    """
    path = path or forced_path()
    if path == "batch":
        return False, None
    why = _probe(_offsets_now(), pymunk.version, pymunk.chipmunk_version)
    if why is not None and path == "direct":
        raise RuntimeError(f"the direct engine path was asked for but {why}")
    return why is None, why


def fall_back(why: str) -> None:
    """Warn, once per reason, that the world runs on `pymunk.batch` and why."""
    _warn_once(why)


@cache
def _warn_once(why: str) -> None:
    warnings.warn(
        f"the engine runs on pymunk.batch, slower: {why} (the direct path's self-test failed)",
        EngineWarning,
        stacklevel=4,
    )


class DirectIO:
    """The robots' state read and written at their cpBody addresses (robot order).

    Arrays are float64 in robot order, any strides (the plant's wrench comes as views of one
    buffer): the kernels read them in place, no copy.

    Args:
        bodies: the robots' pymunk bodies, in robot order, kept referenced by the caller.
        space: the space they are in (its sleeping setting: a store wakes no body).
        turns: whether the bodies turn (angle and angular velocity are read).
        angles: (N,) start headings, rad, reported for bodies that never turn.
    """

    def __init__(
        self, bodies: list[pymunk.Body], space: pymunk.Space, turns: bool, angles: np.ndarray
    ):
        self.bodies, self.space, self.angles = bodies, space, angles
        self._all = np.array([_address(b) for b in bodies], dtype=np.int64).reshape(-1)
        self.addrs = self._all.copy()
        pose = ("position", "velocity", "angle", "angular_velocity")
        self._pose = np.array([OFFSETS[f] for f in pose], dtype=np.int64)
        if not turns:
            self._pose[2:] = -1
        self._force, self._torque = OFFSETS["force"], OFFSETS["torque"]
        self._velocity = OFFSETS["velocity"]

    def rebuild(self, alive: np.ndarray) -> None:
        """The address array after a removal: 0 for robots no longer in the space (N,)."""
        self.addrs = np.where(alive, self._all, 0).astype(np.int64)

    def read_pose(self, q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray):
        """Fill q, v (N, 2) (m, m/s) and θ, ω (N,) (rad, rad/s) of the living robots."""
        k.read_pose(self.addrs, self._pose, self.angles, q, v, theta, omega)

    def write_forces(self, force: np.ndarray) -> None:
        """Store forces (N, 2), N, of the living robots (waking sleeping ones first)."""
        self._wake()
        k.write_vectors(self.addrs, self._force, force)

    def write_wrench(self, force: np.ndarray, torque: np.ndarray) -> None:
        """Store forces (N, 2), N, and torques (N,), N·m, of the living robots."""
        self._wake()
        k.write_wrench(self.addrs, self._force, self._torque, force, torque)  # views as given

    def write_velocities(self, v: np.ndarray) -> None:
        """Store velocities (N, 2), m/s, of the living robots."""
        self._wake()
        k.write_vectors(self.addrs, self._velocity, v)

    def _wake(self) -> None:
        """Wake sleeping robots as pymunk's setters do (only if the space lets bodies sleep)."""
        if math.isinf(self.space.sleep_time_threshold):
            return
        if k.asleep(self.addrs, OFFSETS["sleeping_root"]):  # rare: a Python pass is fine
            for body, a in zip(self.bodies, self.addrs.tolist(), strict=True):
                if a and body.is_sleeping:
                    body.activate()
