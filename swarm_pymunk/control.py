"""The control law of eq. 3 and the pair potentials of eq. 4 and 5, as pure numpy.

    u_i = -k_s ∇f(q_i) - c v_i - Σ_{j ∈ N_i} ∇_i g_ij(q_i - q_j),   f = s², ∇f = 2 s ∇s

Units: positions m, velocities m/s, u m/s² (an acceleration; the actuator multiplies by
the nominal mass). Pair forces are accumulated per robot with `np.bincount` over the sensed
pairs, which come sorted by (i, j), so each robot sums its own neighbours in a fixed order.

Singularities never give inf or NaN: repulsion clips r below `floor` (default δ/20) and
proximity clips the gap ε − r below `floor` (default ε'/50); each clipped pair is counted.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from swarm_pymunk.schema.scenario import Control, Proximity, Repulsion
from swarm_pymunk.sensing import Sensed, Sensor, stream_hash
from swarm_pymunk.shapes.base import Shape


@dataclass(frozen=True, slots=True)
class RepulsionLaw:
    """g = gain · r^-k on pairs with r < δ; `smooth` shifts value and slope to 0 at δ."""

    delta: float
    k: int
    gain: float
    smooth: bool
    floor: float

    @classmethod
    def from_spec(cls, spec: Repulsion) -> RepulsionLaw:
        """Build from a validated `repulsion` block."""
        return cls(spec.range, spec.exponent, spec.gain, spec.cutoff == "smooth", spec.r_floor)

    def magnitude(self, r: np.ndarray) -> tuple[np.ndarray, int]:
        """-dg/dr ≥ 0 (push apart) at distances r (P,), and the number of clipped pairs."""
        clipped = r < self.floor
        rc = np.maximum(r, self.floor)
        mag = self.gain * self.k * rc ** (-self.k - 1)
        if self.smooth:
            mag = mag - self.gain * self.k * self.delta ** (-self.k - 1)
        return mag, int(np.count_nonzero(clipped))

    def potential(self, r: np.ndarray) -> np.ndarray:
        """g(r) for pairs with r < δ (P,), with the same clipping as the force."""
        rc = np.maximum(r, self.floor)
        g = self.gain * rc ** (-self.k)
        if self.smooth:
            d = self.delta
            g = g - self.gain * d ** (-self.k) + self.gain * self.k * d ** (-self.k - 1) * (rc - d)
        return g


@dataclass(frozen=True, slots=True)
class ProximityLaw:
    """g = gain · (ε − r)^-k on edges of G_d with r ≥ ε − ε'; a barrier at r → ε."""

    epsilon: float
    band: float
    k: int
    gain: float
    smooth: bool
    floor: float

    @classmethod
    def from_spec(cls, spec: Proximity) -> ProximityLaw:
        """Build from a validated `proximity` block."""
        return cls(
            spec.range,
            spec.band_width,
            spec.exponent,
            spec.gain,
            spec.cutoff == "smooth",
            spec.gap_floor,
        )

    def magnitude(self, r: np.ndarray) -> tuple[np.ndarray, int]:
        """dg/dr ≥ 0 (pull together) at distances r (P,) in the band, and the clip count."""
        gap = self.epsilon - r
        clipped = gap < self.floor
        gc = np.maximum(gap, self.floor)
        mag = self.gain * self.k * gc ** (-self.k - 1)
        if self.smooth:
            mag = mag - self.gain * self.k * self.band ** (-self.k - 1)
        return mag, int(np.count_nonzero(clipped))

    def potential(self, r: np.ndarray) -> np.ndarray:
        """g(r) for edges in the band (P,), with the same clipping as the force."""
        gc = np.maximum(self.epsilon - r, self.floor)
        g = self.gain * gc ** (-self.k)
        if self.smooth:
            b = self.band
            # shift value and slope to zero at r0 = ε − ε', where the gap equals ε'
            g = g - self.gain * b ** (-self.k) - self.gain * self.k * b ** (-self.k - 1) * (b - gc)
        return g


@dataclass(frozen=True, slots=True)
class ControlOutput:
    """One control tick's result.

    Attributes:
        u: (N, 2) commanded accelerations, m/s².
        s: (N,) shape field at the robots.
        grad_s: (N, 2) its gradient.
        repulsion_clips: pairs clipped at the repulsion floor this tick.
        proximity_clips: edges clipped at the proximity floor this tick.
        min_distance: smallest true distance between robots found this tick, m: exact whenever
            it is below the sensing range (numpy) or the repulsion reach (compiled), else inf.
        repulsion_energy: Σ g of eq. 4 over pairs within δ (true positions), when asked for.
    """

    u: np.ndarray
    s: np.ndarray
    grad_s: np.ndarray
    repulsion_clips: int
    proximity_clips: int
    min_distance: float = float("inf")
    repulsion_energy: float | None = None


class Controller:
    """Eq. 3 for every robot, from what each senses. Gains are checked once, at construction.

    Two implementations of the same law: `__call__` (numpy, over the pairs a `Sensor`
    returns; the reference) and `compiled` (one numba pass that senses and sums at once).

    Args:
        spec: the validated `control` block (at most one repulsion and one proximity).
        edges: (E, 2) int, the static proximity graph G_d (start-order indices).
        n_robots: N.
    """

    def __init__(self, spec: Control, edges: np.ndarray, n_robots: int):
        self.shape_gain = float(spec.shape_gain)
        self.damping = float(spec.damping)
        rep = [RepulsionLaw.from_spec(x) for x in spec.interactions if x.kind == "repulsion"]
        prox = [ProximityLaw.from_spec(x) for x in spec.interactions if x.kind == "proximity"]
        if len(rep) > 1 or len(prox) > 1:
            raise ValueError(
                "control.interactions: expected at most one repulsion and one proximity"
            )
        self.repulsion = rep[0] if rep else None
        self.proximity = prox[0] if prox else None
        self.n = int(n_robots)
        edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
        self.edges = edges
        # directed edge keys i·N + j, sorted, for membership tests against the sensed pairs
        both = np.concatenate([edges, edges[:, ::-1]]) if len(edges) else edges
        self.edge_keys = np.unique(both[:, 0] * self.n + both[:, 1]) if len(both) else both[:, 0]
        # the same graph as CSR adjacency (sorted neighbours), for the compiled kernel
        counts = np.bincount(both[:, 0], minlength=self.n) if len(both) else np.zeros(self.n, int)
        self.adj_ptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
        self.adj_idx = (
            (self.edge_keys % self.n).astype(np.int64) if len(both) else np.zeros(0, np.int64)
        )
        self._order: np.ndarray | None = None  # last cell order (a warm start for the sort)
        self._lists: tuple | None = None  # (cell, positions, alive, ptr, idx) of the last build

    def _shape_and_damping(self, q: np.ndarray, v: np.ndarray, shape: Shape):
        s, grad_s = shape.evaluate(q)
        return s, grad_s, (-2.0 * self.shape_gain) * s[:, None] * grad_s - self.damping * v

    def __call__(self, q: np.ndarray, v: np.ndarray, sensed: Sensed, shape: Shape) -> ControlOutput:
        """U for positions q (N, 2), velocities v (N, 2), sensed pairs and the current target."""
        s, grad_s, u = self._shape_and_damping(q, v, shape)
        rep_clips = prox_clips = 0
        if len(sensed.src):
            r = np.hypot(sensed.rel[:, 0], sensed.rel[:, 1])
            unit = _unit(sensed.rel, r, sensed.src, sensed.dst)
            if self.repulsion is not None:
                law = self.repulsion
                near = r < law.delta
                mag, rep_clips = law.magnitude(r[near])
                u += _accumulate(sensed.src[near], mag[:, None] * unit[near], self.n)
            if self.proximity is not None and len(self.edge_keys):
                law = self.proximity
                on_edge = _member(sensed.keys, self.edge_keys)
                band = on_edge & (r >= law.epsilon - law.band)
                mag, prox_clips = law.magnitude(r[band])
                u -= _accumulate(sensed.src[band], mag[:, None] * unit[band], self.n)
        return ControlOutput(u, s, grad_s, rep_clips, prox_clips, sensed.min_distance)

    def compiled(
        self,
        q: np.ndarray,
        v: np.ndarray,
        alive: np.ndarray,
        sensor: Sensor,
        tick: int,
        shape: Shape,
        want_energy: bool = False,
    ) -> ControlOutput:
        """The same law as `__call__`, sensing included, in one compiled pass (numba)."""
        from swarm_pymunk import kernels

        s, grad_s, u = self._shape_and_damping(q, v, shape)
        if sensor.range <= 0 or self.n < 2:
            return ControlOutput(u, s, grad_s, 0, 0, float("inf"), 0.0 if want_energy else None)
        rep, prox = self.repulsion, self.proximity
        if rep is not None:
            cell = min(rep.delta + 6.0 * math.sqrt(2.0) * sensor.noise_std, sensor.range)
            nb_ptr, nb_idx = self._verlet(q, alive, cell)
        else:
            cell, nb_ptr, nb_idx = 1.0, _NO_PTR, _NO_IDX
        acc, rc, pc, dmin, e_rep = kernels.pair_accelerations(
            q,
            alive,
            nb_ptr,
            nb_idx,
            cell,
            sensor.range,
            sensor.noise_std,
            sensor.dropout,
            *_hashes(sensor, tick),
            rep is not None,
            *(_rep_args(rep)),
            prox is not None and len(self.edges) > 0,
            *(_prox_args(prox)),
            self.adj_ptr,
            self.adj_idx,
            want_energy,
        )
        u += acc
        return ControlOutput(u, s, grad_s, rc, pc, dmin, e_rep if want_energy else None)

    def _verlet(
        self, q: np.ndarray, alive: np.ndarray, cell: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """Verlet lists of pairs within cell + skin, rebuilt once a robot has moved skin / 2.

        Any pair closer than `cell` now was closer than cell + skin at the last build, so the
        kernel sees every pair it needs; each list is ascending, so a robot's sum never depends
        on when (or because of whom) the lists were rebuilt.
        """
        from swarm_pymunk import kernels

        skin = 0.5 * cell
        v = self._lists
        if (
            v is None
            or v[0] != cell
            or v[1].shape != q.shape
            or not np.array_equal(v[2], alive)
            or kernels.max_displacement2(q, v[1], alive) > (0.5 * skin) ** 2
        ):
            reach = cell + skin
            if self._order is None or len(self._order) != len(q):
                self._order = np.arange(len(q), dtype=np.int64)
            order, keys = kernels.cell_order(q, alive, reach, self._order)
            self._order = order
            ptr, idx = kernels.verlet_lists(q, alive, order, keys, reach)
            self._lists = v = (cell, q.copy(), alive.copy(), ptr, idx)
        return v[3], v[4]

    def repulsion_energy(self, q: np.ndarray, alive: np.ndarray) -> float:
        """Σ over undirected pairs within δ of g (true positions)."""
        law = self.repulsion
        if law is None:
            return 0.0
        from scipy.spatial import cKDTree

        idx = np.flatnonzero(alive)
        if len(idx) < 2:
            return 0.0
        pairs = cKDTree(q[idx]).query_pairs(law.delta, output_type="ndarray")
        if len(pairs) == 0:
            return 0.0
        r = np.hypot(*(q[idx[pairs[:, 0]]] - q[idx[pairs[:, 1]]]).T)
        return float(law.potential(r[r < law.delta]).sum())

    def proximity_energy(self, q: np.ndarray, alive: np.ndarray) -> float:
        """Σ over the edges of G_d in the band of g (true positions)."""
        law = self.proximity
        if law is None or len(self.edges) == 0:
            return 0.0
        e = self.edges
        ok = alive[e[:, 0]] & alive[e[:, 1]]
        e = e[ok]
        r = np.hypot(*(q[e[:, 0]] - q[e[:, 1]]).T)
        return float(law.potential(r[r >= law.epsilon - law.band]).sum())


def _hashes(sensor: Sensor, tick: int) -> tuple[np.uint64, np.uint64, np.uint64]:
    if sensor.noise_std == 0 and sensor.dropout == 0:
        return _NO_HASH
    return tuple(np.uint64(stream_hash(sensor.seed, tick, k)) for k in (1, 2, 3))


_NO_HASH = (np.uint64(0), np.uint64(0), np.uint64(0))
_NO_PTR = np.zeros(1, dtype=np.int64)
_NO_IDX = np.zeros(0, dtype=np.int64)


def _rep_args(law: RepulsionLaw | None) -> tuple:
    if law is None:
        return (1.0, 4, 0.0, False, 1.0)
    return (law.delta, law.k, law.gain, law.smooth, law.floor)


def _prox_args(law: ProximityLaw | None) -> tuple:
    if law is None:
        return (1.0, 0.5, 4, 0.0, False, 1.0)
    return (law.epsilon, law.band, law.k, law.gain, law.smooth, law.floor)


def _unit(rel: np.ndarray, r: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Rel / r, with a fixed direction (±x by index order) for coincident robots."""
    out = np.empty_like(rel)
    ok = r > 0
    out[ok] = rel[ok] / r[ok, None]
    if not ok.all():
        sign = np.where(src[~ok] < dst[~ok], 1.0, -1.0)
        out[~ok] = np.column_stack([sign, np.zeros_like(sign)])
    return out


def _accumulate(index: np.ndarray, values: np.ndarray, n: int) -> np.ndarray:
    """Sum rows of values (P, 2) into (n, 2) by index (P,), in order of appearance."""
    if len(index) == 0:
        return np.zeros((n, 2))
    fx = np.bincount(index, weights=values[:, 0], minlength=n)
    fy = np.bincount(index, weights=values[:, 1], minlength=n)
    return np.column_stack([fx, fy])


def _member(keys: np.ndarray, sorted_set: np.ndarray) -> np.ndarray:
    """Boolean (P,): keys[p] is in sorted_set."""
    pos = np.searchsorted(sorted_set, keys)
    pos = np.minimum(pos, len(sorted_set) - 1)
    return sorted_set[pos] == keys


def actuate(u: np.ndarray, nominal_mass: float, max_force: float | None) -> np.ndarray:
    """Actuator force F = m_nominal · u, each row clipped to ‖F‖ <= max_force, N. (N, 2)."""
    f = nominal_mass * u
    if max_force is not None:
        norm = np.hypot(f[:, 0], f[:, 1])
        over = norm > max_force
        if over.any():
            f[over] *= (max_force / norm[over])[:, None]
    return f
