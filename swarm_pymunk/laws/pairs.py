"""The pair terms of eq. 3 behind one interface, with a numpy and a compiled implementation.

    pair_terms(q, alive, tick, want_energy) -> PairTerms

Both sense (range, noise and dropout from the counter-based hash of (seed, tick, i, j)) and
sum eq. 4 and eq. 5 over what each robot senses; they differ only by floating-point
rounding (another summation order). `NumpyPairForces` is the reference (KD-tree pairs,
`np.bincount` sums); `CompiledPairForces` visits only what the law uses in one numba pass,
and owns what that needs: the Verlet lists of the repulsion and the CSR arrays of G_d.
`make_pair_forces` chooses one, once per run (the twin pattern of `swarm_pymunk.laws`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from swarm_pymunk.laws.cells import Adjacency, VerletLists
from swarm_pymunk.laws.pair_kernels import SensingParams, pair_sums
from swarm_pymunk.laws.potentials import PairLaws, repulsion_energy
from swarm_pymunk.laws.sensing import Sensed, Sensor
from swarm_pymunk.laws.splitmix import stream_hash


@dataclass(frozen=True, slots=True)
class PairTerms:
    """The pair part of eq. 3 at one control tick.

    Attributes:
        acceleration: (N, 2) −Σ_{j sensed} ∇_i g_ij, m/s² (0 for removed robots).
        repulsion_clips: pairs clipped at the repulsion floor this tick.
        proximity_clips: edges clipped at the proximity floor this tick.
        min_distance: smallest true distance between living robots found this tick, m:
            exact whenever it is below the sensing range (numpy) or the repulsion cell
            (compiled), else inf.
        repulsion_energy: Σ g of eq. 4 over pairs within δ (true positions), when asked for.
    """

    acceleration: np.ndarray
    repulsion_clips: int
    proximity_clips: int
    min_distance: float = math.inf
    repulsion_energy: float | None = None


class PairForces(Protocol):
    """What the loop asks of a pair-force implementation."""

    laws: PairLaws

    def pair_terms(
        self, q: np.ndarray, alive: np.ndarray, tick: int, want_energy: bool = False
    ) -> PairTerms:
        """Pair terms at positions q (N, 2) of the robots `alive` (N,), control tick `tick`."""
        ...


def make_pair_forces(laws: PairLaws, sensor: Sensor, n_robots: int, compiled: bool) -> PairForces:
    """The compiled implementation, or the numpy reference (`control.backend: numpy`)."""
    if compiled:
        return CompiledPairForces(laws, sensor, n_robots)
    return NumpyPairForces(laws, sensor, n_robots)


class NumpyPairForces:
    """The reference: sense with `Sensor` (KD-tree pairs), sum with `np.bincount`.

    Pairs come sorted by (i, j), so each robot sums its own neighbours in a fixed order.
    """

    def __init__(self, laws: PairLaws, sensor: Sensor, n_robots: int):
        self.laws = laws
        self.sensor = sensor
        self.n = int(n_robots)
        e = laws.edges
        both = np.concatenate([e, e[:, ::-1]]) if len(e) else e
        # directed edge keys i·N + j, sorted, for membership tests against the sensed pairs
        self.edge_keys = np.unique(both[:, 0] * self.n + both[:, 1]) if len(both) else both[:, 0]

    def pair_terms(
        self, q: np.ndarray, alive: np.ndarray, tick: int, want_energy: bool = False
    ) -> PairTerms:
        """Sense at this tick, then sum (see `from_sensed`)."""
        terms = self.from_sensed(self.sensor.sense(q, alive, tick))
        if want_energy:
            energy = repulsion_energy(q, alive, self.laws.repulsion)
            terms = PairTerms(
                terms.acceleration,
                terms.repulsion_clips,
                terms.proximity_clips,
                terms.min_distance,
                energy,
            )
        return terms

    def from_sensed(self, sensed: Sensed) -> PairTerms:
        """Eq. 4 over the sensed pairs within δ plus eq. 5 over the sensed edges of G_d."""
        acc = np.zeros((self.n, 2))
        rep_clips = prox_clips = 0
        if len(sensed.src):
            r = np.hypot(sensed.rel[:, 0], sensed.rel[:, 1])
            unit = _unit(sensed.rel, r, sensed.src, sensed.dst)
            rep, prox = self.laws.repulsion, self.laws.proximity
            near = r < rep.range
            if near.any():
                mag, rep_clips = rep.magnitude(r[near])
                acc += _accumulate(sensed.src[near], mag[:, None] * unit[near], self.n)
            if len(self.edge_keys):
                on_edge = _member(sensed.keys, self.edge_keys)
                band = on_edge & (r >= prox.range - prox.band)
                mag, prox_clips = prox.magnitude(r[band])
                acc -= _accumulate(sensed.src[band], mag[:, None] * unit[band], self.n)
        return PairTerms(acc, rep_clips, prox_clips, sensed.min_distance)


class CompiledPairForces:
    """Sense and sum in one numba pass (`pair_kernels.pair_sums`).

    Repulsion visits Verlet lists of the robots within δ (plus six noise standard
    deviations when sensing is noisy) plus a skin; proximity visits each robot's G_d
    neighbours, held here as CSR arrays. An absent law gets empty lists.
    """

    def __init__(self, laws: PairLaws, sensor: Sensor, n_robots: int):
        self.laws = laws
        self.sensor = sensor
        self.n = int(n_robots)
        self.graph = graph_adjacency(laws.edges, self.n)
        rep = laws.repulsion
        self.cell = 0.0
        self.verlet = None
        if rep.range > 0:
            self.cell = min(rep.range + 6.0 * math.sqrt(2.0) * sensor.noise_std, sensor.range)
            self.verlet = VerletLists(self.cell)
        self.no_pairs = Adjacency.empty(self.n)
        noiseless = sensor.noise_std == 0 and sensor.dropout == 0
        self.noiseless = sensing_params(sensor, 0) if noiseless else None  # same every tick

    def pair_terms(
        self, q: np.ndarray, alive: np.ndarray, tick: int, want_energy: bool = False
    ) -> PairTerms:
        """Pair terms of eq. 3 at this tick (see `pair_kernels.pair_sums`)."""
        if self.sensor.range <= 0 or self.n < 2:
            return PairTerms(np.zeros((self.n, 2)), 0, 0, math.inf, 0.0 if want_energy else None)
        near = self.verlet.lists(q, alive) if self.verlet is not None else self.no_pairs
        out = pair_sums(
            q,
            alive,
            self.noiseless or sensing_params(self.sensor, tick),
            self.laws.repulsion,
            self.laws.proximity,
            near,
            self.graph,
            self.cell,
            want_energy,
        )
        return PairTerms(
            out.acceleration,
            out.repulsion_clips,
            out.proximity_clips,
            out.min_distance,
            out.repulsion_energy if want_energy else None,
        )


def graph_adjacency(edges: np.ndarray, n: int) -> Adjacency:
    """G_d's undirected edges (E, 2) as CSR adjacency in both directions, ascending."""
    both = np.concatenate([edges, edges[:, ::-1]]) if len(edges) else edges.reshape(0, 2)
    keys = np.unique(both[:, 0] * n + both[:, 1]) if len(both) else np.zeros(0, np.int64)
    counts = np.bincount(both[:, 0], minlength=n) if len(both) else np.zeros(n, np.int64)
    ptr = np.concatenate([[0], np.cumsum(counts)]).astype(np.int64)
    return Adjacency(ptr, (keys % n).astype(np.int64))


def sensing_params(sensor: Sensor, tick: int) -> SensingParams:
    """The sensor's model and this tick's noise and dropout hashes, for the kernel."""
    if sensor.noise_std == 0 and sensor.dropout == 0:
        hashes = (np.uint64(0), np.uint64(0), np.uint64(0))
    else:
        hashes = tuple(np.uint64(stream_hash(sensor.seed, tick, k)) for k in (1, 2, 3))
    return SensingParams(
        range=sensor.range,
        noise_std=sensor.noise_std,
        dropout=sensor.dropout,
        dropout_hash=hashes[0],
        noise_radius_hash=hashes[1],
        noise_angle_hash=hashes[2],
    )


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
