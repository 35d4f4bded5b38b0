"""The pymunk adapter: the only module that imports pymunk.

Robots are dynamic `Body` + `Circle`; obstacles and arena walls are static shapes. State goes
in and forces go out through compiled loads and stores on Chipmunk's memory (`engine.direct`,
chosen by a self-test at creation), else through `pymunk.batch`, one call per tick, in a
fixed body order (`Space.threads = 1`, bodies added in robot order). Chipmunk integrates
semi-implicitly:
positions (and headings) advance with the old velocity, then velocities take the force (and
the floor drag, applied as `Space.damping` = exp(−γ), i.e. v ← v·exp(−γ dt) exactly).

The adapter knows no robot model: bodies that never turn (point robots, an infinite moment)
take a force at the centre (`write_forces`); bodies that turn (diff-drive robots) take a
force and a torque (`write_wrench`, computed by the robots' plant, `robots.plant`), their
headings and angular velocities read through `pymunk.batch` as well. It is built from plain
records (`engine.bodies`), never from the scenario, and implements `engine.protocol.Engine`.
"""

from __future__ import annotations

import math

import numpy as np
import pymunk
import pymunk.batch as batch

from swarm_pymunk.engine import direct
from swarm_pymunk.engine.bodies import (
    Bodies,
    Disc,
    Physics,
    Polygon,
    Segment,
    Static,
    insertion_order,
)
from swarm_pymunk.engine.io_kernels import unpack_pose

ROBOT, OBSTACLE = 1, 2
_F = batch.BodyFields
_STATE = _F.POSITION | _F.VELOCITY
_FORCE = _F.FORCE
_VELOCITY = _F.VELOCITY
_POSE = _F.ANGLE | _F.POSITION | _F.VELOCITY | _F.ANGULAR_VELOCITY
_WRENCH = _F.FORCE | _F.TORQUE
_ROBOT_GROUP = 1  # shapes in one non-zero group never collide with each other
_CONTACT = (
    batch.ArbiterFields.CONTACT_COUNT
    | batch.ArbiterFields.DISTANCE_1
    | batch.ArbiterFields.DISTANCE_2
)


def _columns(fields: batch.BodyFields) -> tuple[int, dict[batch.BodyFields, slice]]:
    """Float stride and the columns of each field in a batch record (asked, not hard-coded)."""
    layout = batch.get_body_layout(fields)
    cols = {f: slice(o, o + k) for f, (o, k) in layout.fields.items() if f != _F.BODY_ID}
    return layout.float_stride, cols


_POSE_STRIDE, _POSE_COLS = _columns(_POSE)
_STATE_STRIDE, _STATE_COLS = _columns(_STATE)
_POSE_FIRST = np.array(
    [_POSE_COLS[f].start for f in (_F.POSITION, _F.VELOCITY, _F.ANGLE, _F.ANGULAR_VELOCITY)]
)  # first columns for io_kernels.unpack_pose
_STATE_FIRST = np.array([_STATE_COLS[_F.POSITION].start, _STATE_COLS[_F.VELOCITY].start, -1, -1])
_WRENCH_STRIDE, _WRENCH_COLS = _columns(_WRENCH)


def engine_versions() -> dict[str, str]:
    """Versions of the physics engine: {'pymunk': ..., 'chipmunk': ...}."""
    return {"pymunk": pymunk.version, "chipmunk": pymunk.chipmunk_version}


class World:
    """A pymunk space holding N robots and the static shapes (obstacles, arena walls).

    Args:
        bodies: the robots' discs, in robot order (start poses, radii, masses, moments of
            inertia or none, contact friction and elasticity).
        statics: obstacles and walls, added in this order.
        physics: the step and Chipmunk's settings.
        threads: Chipmunk's threaded solver (`Space(threaded=True)`, `threads`) for
            `benchmarks/bench_threads.py` only: with 2 threads the same run gives different
            trajectories from run to run (README, Performance), so no scenario key sets it.
        engine_path: 'direct', 'batch' or None: how bodies are read and written
            (`engine.direct.choose`; None: `SWARM_PYMUNK_ENGINE`, else the self-test).
    """

    def __init__(
        self,
        bodies: Bodies,
        statics: list[Static],
        physics: Physics,
        *,
        threads: int = 1,
        engine_path: str | None = None,
    ):
        self.dt = physics.dt
        self.space = pymunk.Space(threaded=threads > 1)
        self.space.threads = threads
        self.space.iterations = physics.iterations
        self.space.gravity = (0.0, 0.0)
        self.space.damping = math.exp(-physics.ground_drag)
        self.space.collision_slop = physics.collision_slop
        self.n = len(bodies.positions)
        self._robots_collide = physics.collisions
        robot_filter = pymunk.ShapeFilter(group=0 if physics.collisions else _ROBOT_GROUP)
        self.bodies, shapes = _robots(bodies, robot_filter)
        self._turns = bodies.turns  # bodies that never turn: θ stays the start heading, ω = 0
        self._angles = np.array(bodies.headings, dtype=float)
        self.radii = np.asarray(bodies.radii, dtype=float)
        self.space.add(*self.bodies)  # robot order: the batch records' order
        self.space.add(*[shapes[k] for k in insertion_order(self.n).tolist()])
        self.static_shapes: list[pymunk.Shape] = []
        for static in statics:
            shape = static_shape(static, self.space.static_body)
            shape.collision_type = OBSTACLE
            self.space.add(shape)
            self.static_shapes.append(shape)
        self.contacts = {"robot_robot": 0, "robot_obstacle": 0}
        self.space.on_collision(ROBOT, ROBOT, begin=self._count_rr)
        self.space.on_collision(ROBOT, OBSTACLE, begin=self._count_ro)
        self._ids = {body.id: i for i, body in enumerate(self.bodies)}
        self.alive = np.ones(self.n, dtype=bool)
        self._io = batch.Buffer()
        self._contact_io = batch.Buffer()
        self._theta, self._omega = np.zeros(self.n), np.zeros(self.n)  # read_state's scratch
        self._direct = _direct_io(self, engine_path)  # None: the pymunk.batch path
        self._reindex()

    def _reindex(self) -> None:
        """Map batch records to robots; Chipmunk lists dynamic bodies first, then static ones.

        The setter walks every body, static ones included, so its buffers get a (zero) row
        for each static body too.
        """
        ids = batch.Buffer()
        batch.get_space_bodies(self.space, batch.BodyFields.BODY_ID, ids)
        raw = np.frombuffer(ids.int_buf(), dtype=np.uintp).tolist()
        robots = [self._ids[b] for b in raw if b in self._ids]
        if raw[: len(robots)] != [self.bodies[i].id for i in robots]:  # pragma: no cover
            raise RuntimeError("pymunk did not list dynamic bodies first: batch layout changed")
        self._order = np.array(robots, dtype=np.int64)  # batch record k is robot _order[k]
        self._k = len(robots)
        self._force_rows, self._force_buf = _rows(len(raw), 2)
        self._vel_rows, self._vel_buf = _rows(len(raw), 2)
        self._wrench_rows, self._wrench_buf = _rows(len(raw), _WRENCH_STRIDE)
        self._identity = self._k == self.n and bool(np.all(self._order == np.arange(self.n)))
        if self._direct is not None:
            self._direct.rebuild(self.alive)

    def _count_rr(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self.contacts["robot_robot"] += 1

    def _count_ro(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self.contacts["robot_obstacle"] += 1

    def read_state(self, q: np.ndarray, v: np.ndarray) -> None:
        """Fill q and v (N, 2) with positions (m) and velocities (m/s) of living robots."""
        self.read_pose(q, v, self._theta, self._omega)

    def write_forces(self, force: np.ndarray) -> None:
        """Apply forces (N, 2), N, to living robots for the next step (Chipmunk resets them)."""
        if self._direct is not None:
            return self._direct.write_forces(force)
        self._force_rows[: self._k] = force if self._identity else force[self._order]
        batch.set_space_bodies(self.space, _FORCE, self._force_buf)

    def read_pose(self, q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray):
        """Fill q, v (N, 2) (m, m/s) and θ, ω (N,) (rad, rad/s) of living robots, one batch call.

        θ is Chipmunk's unwrapped body angle (it keeps counting past ±π). Bodies that never
        turn (infinite moment): only positions and velocities are read, θ is their start
        heading and ω = 0, as Chipmunk holds them.
        """
        if self._direct is not None:
            return self._direct.read_pose(q, v, theta, omega)
        self._io.clear()
        fields, stride, first = (
            (_POSE, _POSE_STRIDE, _POSE_FIRST)
            if self._turns
            else (_STATE, _STATE_STRIDE, _STATE_FIRST)
        )
        batch.get_space_bodies(self.space, fields, self._io)
        rows = np.frombuffer(self._io.float_buf(), dtype=np.float64).reshape(-1, stride)
        unpack_pose(rows, self._order, first, self._angles, q, v, theta, omega)

    def write_wrench(self, force: np.ndarray, torque: np.ndarray) -> None:
        """Apply forces (N, 2), N, and torques (N,), N·m, to living robots for the next step."""
        if self._direct is not None:
            return self._direct.write_wrench(force, torque)
        rows = self._wrench_rows[: self._k]
        rows[:, _WRENCH_COLS[_F.FORCE]] = force if self._identity else force[self._order]
        rows[:, _WRENCH_COLS[_F.TORQUE]][:, 0] = torque if self._identity else torque[self._order]
        batch.set_space_bodies(self.space, _WRENCH, self._wrench_buf)

    def contact_depth(self) -> float:
        """Deepest overlap among Chipmunk's contacts of the last step, m (`contact_depth`).

        0 without asking Chipmunk when nothing can touch: robots that do not collide with
        each other (`physics.collisions: false`) and no obstacle or wall make no arbiters.
        """
        if not (self._robots_collide or self.static_shapes):
            return 0.0
        return contact_depth(self.space, self._contact_io)

    def write_velocities(self, v: np.ndarray) -> None:
        """Set velocities (N, 2), m/s, of living robots."""
        if self._direct is not None:
            return self._direct.write_velocities(v)
        self._vel_rows[: self._k] = v if self._identity else v[self._order]
        batch.set_space_bodies(self.space, _VELOCITY, self._vel_buf)

    def step(self) -> None:
        """Advance the space by one fixed dt."""
        self.space.step(self.dt)

    def add_kinematic(self, records: list[Static]) -> None:
        """One kinematic body per record (each in its own frame), moved by `move_kinematic`.

        A kinematic body has infinite mass and moves only as told: the robots it meets are
        pushed by it, it is not pushed back.
        """
        self.kinematic: list[pymunk.Body] = []
        for record in records:
            body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
            shape = static_shape(record, body)
            shape.collision_type = OBSTACLE
            self.space.add(body, shape)
            self.static_shapes.append(shape)
            self.kinematic.append(body)
        self._reindex()

    def move_kinematic(
        self, positions: np.ndarray, angles: np.ndarray, velocities: np.ndarray, rates: np.ndarray
    ) -> None:
        """Set the kinematic bodies' poses (K, 2) m, (K,) rad and rates (K, 2) m/s, (K,) rad/s."""
        for k, body in enumerate(self.kinematic):  # K obstacles, not the robots
            body.position = (float(positions[k, 0]), float(positions[k, 1]))
            body.angle = float(angles[k])
            body.velocity = (float(velocities[k, 0]), float(velocities[k, 1]))
            body.angular_velocity = float(rates[k])

    def remove(self, robots: np.ndarray) -> None:
        """Take robots (indices) out of the world, e.g. failures."""
        for i in np.asarray(robots, dtype=int).tolist():  # event only, not the hot path
            if self.alive[i]:
                body = self.bodies[i]
                self.space.remove(body, *body.shapes)
                self.alive[i] = False
        self._reindex()


def _direct_io(world: World, path: str | None) -> direct.DirectIO | None:
    """The direct path's reader/writer if `direct.choose` picks it, else None (a warning)."""
    chosen, why = direct.choose(path)
    if not chosen:
        if why is not None:
            direct.fall_back(why)
        return None
    return direct.DirectIO(world.bodies, world.space, world._turns, world._angles)


def _robots(
    bodies: Bodies, group: pymunk.ShapeFilter
) -> tuple[list[pymunk.Body], list[pymunk.Circle]]:
    """The robots' pymunk bodies and shapes, in robot order (setup only)."""
    n = len(bodies.positions)
    moments = [math.inf] * n if bodies.inertias is None else bodies.inertias.tolist()
    out_bodies, shapes = [], []
    for m, moment, r, xy, angle, mu, e in zip(
        bodies.masses.tolist(),
        moments,
        bodies.radii.tolist(),
        np.asarray(bodies.positions).tolist(),
        np.asarray(bodies.headings, dtype=float).tolist(),
        bodies.frictions.tolist(),
        bodies.elasticities.tolist(),
        strict=True,
    ):
        body = pymunk.Body(float(m), float(moment))
        body.position = (float(xy[0]), float(xy[1]))
        if angle:
            body.angle = float(angle)
        shape = pymunk.Circle(body, float(r))
        shape.collision_type = ROBOT
        shape.filter = group
        shape.friction = mu
        shape.elasticity = e
        out_bodies.append(body)
        shapes.append(shape)
    return out_bodies, shapes


def _rows(n_records: int, stride: int) -> tuple[np.ndarray, batch.Buffer]:
    """A zeroed (n_records, stride) float array and a batch Buffer over its memory."""
    rows = np.zeros((n_records, stride))
    buf = batch.Buffer()
    buf.set_float_buf(rows.reshape(-1))
    return rows, buf


def contact_depth(space: pymunk.Space, io: batch.Buffer | None = None) -> float:
    """Deepest overlap among a space's current contacts (robots, obstacles, walls), m.

    From the arbiters of the last step (`pymunk.batch.get_space_arbiters`, contact distances,
    negative when shapes overlap); 0 when nothing overlaps. `io`: a Buffer to reuse.
    """
    io = io if io is not None else batch.Buffer()
    io.clear()
    batch.get_space_arbiters(space, _CONTACT, io)
    d = np.frombuffer(io.float_buf(), dtype=np.float64).reshape(-1, 2)
    count = np.frombuffer(io.int_buf(), dtype=np.uintp)
    if len(d) == 0:
        return 0.0
    deepest = np.where(count >= 2, np.minimum(d[:, 0], d[:, 1]), d[:, 0])
    deepest = np.where(count >= 1, deepest, np.inf)
    return float(max(0.0, -deepest.min()))


def static_shape(static: Static, body: pymunk.Body) -> pymunk.Shape:
    """The pymunk shape of one static record, on the space's static body."""
    match static:
        case Disc():
            shape: pymunk.Shape = pymunk.Circle(body, static.radius, offset=static.center)
        case Segment():
            shape = pymunk.Segment(body, static.a, static.b, static.radius)
        case Polygon():
            shape = pymunk.Poly(body, list(static.points))
        case _:  # pragma: no cover - the records admit only the above
            raise ValueError(f"unknown static shape {static!r}")
    shape.friction = static.friction
    shape.elasticity = static.elasticity
    return shape


def overlapping_statics(
    statics: list[Static], positions: np.ndarray, radii: np.ndarray
) -> list[int]:
    """Robots (indices) whose discs (centres (N, 2), m; radii (N,), m) overlap a static shape."""
    space = pymunk.Space()
    for static in statics:
        space.add(static_shape(static, space.static_body))
    bad = []
    for i, (p, r) in enumerate(zip(positions.tolist(), radii.tolist(), strict=True)):  # setup only
        hit = space.point_query_nearest(tuple(p), float(r), pymunk.ShapeFilter())
        if hit is not None and hit.distance < float(r) - 1e-9:
            bad.append(i)
    return bad
