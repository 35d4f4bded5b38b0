"""The pymunk adapter: the only module that imports pymunk.

Robots are dynamic `Body` + `Circle`; obstacles and arena walls are static shapes. State goes
in and forces go out through `pymunk.batch`, one call per tick, in a fixed body order
(`Space.threads = 1`, bodies added in robot order). Chipmunk integrates semi-implicitly:
positions (and headings) advance with the old velocity, then velocities take the force (and
the floor drag, applied as `Space.damping` = exp(−γ), i.e. v ← v·exp(−γ dt) exactly).

Robot models (`robots.model`): `point` robots take a force at the centre (`write_forces`);
`diffdrive` robots take two wheel forces, turned into a force and a torque by the pure
`robots.diffdrive` (motor curve, traction) every physics step (`apply_wheels`), headings and
angular velocities read and torques written through `pymunk.batch` as well.
"""

from __future__ import annotations

import math

import numpy as np
import pymunk
import pymunk.batch as batch

from swarm_pymunk.engine.io_kernels import unpack_pose
from swarm_pymunk.robots.diffdrive import DriveParams, Wrench
from swarm_pymunk.robots.diffdrive_kernels import wheel_wrench
from swarm_pymunk.schema.scenario import (
    BoxObstacle,
    CircleObstacle,
    DiffDriveModel,
    PolygonObstacle,
    Scenario,
    SegmentObstacle,
    Walls,
)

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
    """A pymunk space holding N robots, obstacles and walls.

    Args:
        scenario: the validated scenario (physics, robot model, obstacles, arena).
        positions: (N, 2) start positions, m.
        radii, masses, frictions, elasticities: (N,) per-robot values (m, kg, -, -).
        headings: (N,) start headings, rad (default 0: facing +x); they matter to diffdrive
            robots; point robots never turn (their drive holds the heading: infinite moment).
        threads: Chipmunk's threaded solver (`Space(threaded=True)`, `threads`) for
            `benchmarks/bench_threads.py` only: with 2 threads the same run gives different
            trajectories from run to run (README, Performance), so no scenario key sets it.
    """

    def __init__(
        self,
        scenario: Scenario,
        positions: np.ndarray,
        radii: np.ndarray,
        masses: np.ndarray,
        frictions: np.ndarray,
        elasticities: np.ndarray,
        headings: np.ndarray | None = None,
        *,
        threads: int = 1,
    ):
        phys = scenario.physics
        self.dt = phys.dt
        self.space = pymunk.Space(threaded=threads > 1)
        self.space.threads = threads
        self.space.iterations = phys.iterations
        self.space.gravity = (0.0, 0.0)
        self.space.damping = math.exp(-phys.ground_drag)
        self.space.collision_slop = phys.collision_slop
        self.n = len(positions)
        self._robots_collide = phys.collisions
        robot_filter = (
            pymunk.ShapeFilter(group=_ROBOT_GROUP) if not phys.collisions else pymunk.ShapeFilter()
        )
        angles = np.zeros(self.n) if headings is None else np.asarray(headings, dtype=float)
        diffdrive = isinstance(scenario.robots.model, DiffDriveModel)
        rows = (masses, radii, positions, angles, frictions, elasticities)
        self.bodies, shapes = _robots(rows, robot_filter, diffdrive)
        self._turns = diffdrive  # point robots never turn: θ stays `angles`, ω = 0
        self._angles = angles.copy()
        self.space.add(*self.bodies)  # robot order: the batch records' order
        self.space.add(*[shapes[k] for k in insertion_order(self.n).tolist()])
        self.static_shapes: list[pymunk.Shape] = []
        for ob in scenario.obstacles:
            self._add_static(_obstacle_shapes(ob, self.space.static_body))
        if scenario.arena is not None:
            self._add_static(_wall_shapes(scenario.arena, self.space.static_body))
        self.contacts = {"robot_robot": 0, "robot_obstacle": 0}
        self.space.on_collision(ROBOT, ROBOT, begin=self._count_rr)
        self.space.on_collision(ROBOT, OBSTACLE, begin=self._count_ro)
        self._ids = {body.id: i for i, body in enumerate(self.bodies)}
        self.alive = np.ones(self.n, dtype=bool)
        self.masses = np.asarray(masses, dtype=float)
        self.radii = np.asarray(radii, dtype=float)
        self.inertias = 0.5 * self.masses * self.radii**2  # pymunk.moment_for_circle(m, 0, r)
        self.gravity = phys.gravity
        self.step_damping = math.exp(-phys.ground_drag * phys.dt)
        model = scenario.robots.model
        self.drive = DriveParams.from_spec(model) if isinstance(model, DiffDriveModel) else None
        self._io = batch.Buffer()
        self._contact_io = batch.Buffer()
        n = self.n
        self.theta, self.omega = np.zeros(n), np.zeros(n)
        self._q, self._v = np.zeros((n, 2)), np.zeros((n, 2))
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

    def _add_static(self, shapes: list[pymunk.Shape]) -> None:
        for s in shapes:
            s.collision_type = OBSTACLE
            self.space.add(s)
            self.static_shapes.append(s)

    def _count_rr(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self.contacts["robot_robot"] += 1

    def _count_ro(self, arbiter: pymunk.Arbiter, space: pymunk.Space, data: object) -> None:
        self.contacts["robot_obstacle"] += 1

    def read_state(self, q: np.ndarray, v: np.ndarray) -> None:
        """Fill q and v (N, 2) with positions (m) and velocities (m/s) of living robots."""
        self.read_pose(q, v, self.theta, self.omega)

    def write_forces(self, force: np.ndarray) -> None:
        """Apply forces (N, 2), N, to living robots for the next step (Chipmunk resets them)."""
        self._force_rows[: self._k] = force if self._identity else force[self._order]
        batch.set_space_bodies(self.space, _FORCE, self._force_buf)

    def read_pose(self, q: np.ndarray, v: np.ndarray, theta: np.ndarray, omega: np.ndarray):
        """Fill q, v (N, 2) (m, m/s) and θ, ω (N,) (rad, rad/s) of living robots, one batch call.

        θ is Chipmunk's unwrapped body angle (it keeps counting past ±π). Point robots never
        turn (infinite moment): only positions and velocities are read, θ is their start
        heading and ω = 0, as Chipmunk holds them.
        """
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
        rows = self._wrench_rows[: self._k]
        rows[:, _WRENCH_COLS[_F.FORCE]] = force if self._identity else force[self._order]
        rows[:, _WRENCH_COLS[_F.TORQUE]][:, 0] = torque if self._identity else torque[self._order]
        batch.set_space_bodies(self.space, _WRENCH, self._wrench_buf)

    def apply_wheels(
        self,
        commands: np.ndarray,
        pose: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None,
    ) -> Wrench:
        """Diff-drive robots: turn wheel commands [F_L, F_R] (N, 2), N, into the step's wrench.

        Applies the motor curve and traction of `swarm_pymunk.robots.diffdrive.wheel_wrench` (its
        compiled twin) with the true masses and inertias at the pose (v (N, 2), θ (N,),
        ω (N,)) given, or read now (one batch call) when None, and writes force and torque
        (one batch call). Call once before every physics step; removed robots get 0.
        """
        if self.drive is None:
            raise RuntimeError("apply_wheels needs robots.model of kind diffdrive")
        if pose is None:
            self.read_pose(self._q, self._v, self.theta, self.omega)
            pose = (self._v, self.theta, self.omega)
        v, theta, omega = pose
        w = wheel_wrench(
            commands,
            theta,
            v,
            omega,
            self.masses,
            self.inertias,
            self.drive,
            self.dt,
            self.gravity,
            self.step_damping,
        )
        if not self.alive.all():
            w.force[~self.alive] = 0.0
            w.torque[~self.alive] = 0.0
        self.write_wrench(w.force, w.torque)
        return w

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
        self._vel_rows[: self._k] = v if self._identity else v[self._order]
        batch.set_space_bodies(self.space, _VELOCITY, self._vel_buf)

    def step(self) -> None:
        """Advance the space by one fixed dt."""
        self.space.step(self.dt)

    def remove(self, robots: np.ndarray) -> None:
        """Take robots (indices) out of the world, e.g. failures."""
        for i in np.asarray(robots, dtype=int).tolist():  # event only, not the hot path
            if self.alive[i]:
                body = self.bodies[i]
                self.space.remove(body, *body.shapes)
                self.alive[i] = False
        self._reindex()


SHUFFLED_ABOVE = 10_000
"""Swarms larger than this insert their shapes in a shuffled order (`insertion_order`)."""


def insertion_order(n: int) -> np.ndarray:
    """The order (n,) in which the robots' shapes enter Chipmunk's bounding-box tree.

    Chipmunk builds the tree by incremental insertion; shapes inserted in spatial order (a
    start on a star or a ring, in robot order) make it degenerate: 100,000 robots take 19 s
    to insert and the steps after slow down, shuffled 1 s. The tree's shape sets the order
    of Chipmunk's contacts (hence the solver's rounding), so up to `SHUFFLED_ABOVE` robots
    keep robot order (every scenario file and golden), and larger swarms use one fixed
    pseudo-random permutation (deterministic, seed-independent). Bodies are always added
    in robot order, so batch records stay in robot order.
    """
    if n <= SHUFFLED_ABOVE:
        return np.arange(n)
    return np.random.default_rng(0x5EED).permutation(n)


def _robots(
    rows: tuple[np.ndarray, ...], group: pymunk.ShapeFilter, turns: bool
) -> tuple[list[pymunk.Body], list[pymunk.Circle]]:
    """Bodies and shapes of the robots, in robot order (setup only).

    `rows`: (N,) masses (kg), radii (m), (N, 2) positions (m), (N,) headings (rad),
    frictions and elasticities.
    """
    bodies, shapes = [], []
    masses, radii, positions, angles, frictions, elasticities = rows
    for m, r, xy, angle, mu, e in zip(
        masses.tolist(),
        radii.tolist(),
        positions.tolist(),
        angles.tolist(),
        frictions.tolist(),
        elasticities.tolist(),
        strict=True,
    ):
        body, shape = _robot(m, r, xy, angle, group, turns)
        shape.friction = mu
        shape.elasticity = e
        bodies.append(body)
        shapes.append(shape)
    return bodies, shapes


def _robot(
    mass: float,
    radius: float,
    xy: list[float],
    angle: float,
    group: pymunk.ShapeFilter,
    turns: bool,
) -> tuple[pymunk.Body, pymunk.Circle]:
    """One robot: a dynamic disc body and its circle shape.

    `turns`: inertia m r²/2 (diff-drive robots, turned by their wheels); else an infinite
    moment: a point robot's drive holds its heading, so contact friction slides it rather
    than rolling it along a wall or a neighbour like a free puck.
    """
    m, r = float(mass), float(radius)
    body = pymunk.Body(m, pymunk.moment_for_circle(m, 0.0, r) if turns else math.inf)
    body.position = (float(xy[0]), float(xy[1]))
    if angle:
        body.angle = float(angle)
    shape = pymunk.Circle(body, r)
    shape.collision_type = ROBOT
    shape.filter = group
    return body, shape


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


def _obstacle_shapes(ob: object, body: pymunk.Body) -> list[pymunk.Shape]:
    match ob:
        case BoxObstacle():
            w, h = ob.size
            c, s = math.cos(ob.angle), math.sin(ob.angle)
            corners = [(-w / 2, -h / 2), (w / 2, -h / 2), (w / 2, h / 2), (-w / 2, h / 2)]
            pts = [(ob.center[0] + c * x - s * y, ob.center[1] + s * x + c * y) for x, y in corners]
            shape: pymunk.Shape = pymunk.Poly(body, pts)
        case CircleObstacle():
            shape = pymunk.Circle(body, ob.radius, offset=ob.center)
        case SegmentObstacle():
            shape = pymunk.Segment(body, ob.a, ob.b, ob.radius)
        case PolygonObstacle():
            shape = pymunk.Poly(body, [tuple(p) for p in ob.points])
        case _:  # pragma: no cover - the schema admits only the above
            raise ValueError(f"unknown obstacle {ob!r}")
    shape.friction = ob.friction
    shape.elasticity = ob.elasticity
    return [shape]


def _wall_shapes(walls: Walls, body: pymunk.Body) -> list[pymunk.Shape]:
    x0, y0, x1, y1 = walls.box
    t = walls.thickness / 2
    corners = [(x0 - t, y0 - t), (x1 + t, y0 - t), (x1 + t, y1 + t), (x0 - t, y1 + t)]
    shapes = []
    for a, b in zip(corners, corners[1:] + corners[:1], strict=True):
        seg = pymunk.Segment(body, a, b, t)
        seg.friction = walls.friction
        seg.elasticity = walls.elasticity
        shapes.append(seg)
    return shapes


def overlapping_obstacles(
    scenario: Scenario, positions: np.ndarray, radii: np.ndarray
) -> list[int]:
    """Robots (indices) whose bodies at `positions` overlap an obstacle or a wall."""
    space = pymunk.Space()
    for ob in scenario.obstacles:
        for s in _obstacle_shapes(ob, space.static_body):
            space.add(s)
    if scenario.arena is not None:
        for s in _wall_shapes(scenario.arena, space.static_body):
            space.add(s)
    bad = []
    for i, (p, r) in enumerate(zip(positions.tolist(), radii.tolist(), strict=True)):  # setup only
        hit = space.point_query_nearest(tuple(p), float(r), pymunk.ShapeFilter())
        if hit is not None and hit.distance < float(r) - 1e-9:
            bad.append(i)
    if scenario.arena is not None:
        x0, y0, x1, y1 = scenario.arena.box
        outside = (
            (positions[:, 0] < x0)
            | (positions[:, 0] > x1)
            | (positions[:, 1] < y0)
            | (positions[:, 1] > y1)
        )
        bad = sorted(set(bad) | set(np.flatnonzero(outside).tolist()))
    return bad
