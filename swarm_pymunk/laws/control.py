"""The control law of eq. 3 and the pair potentials of eq. 4 and 5, as pure numpy.

    u_i = -k_s ∇f(q̂_i) - c v_i - Σ_{j ∈ N_i} ∇_i g_ij(q_i - q_j) - Σ_{k sensed} ∇ g_ik,
    f = s², ∇f = 2 s ∇s

Units: positions m, velocities m/s, u m/s² (an acceleration; the drive stage of
`actuation` turns it into forces). The pair sum comes from a `pairs.PairForces`
implementation (numpy or compiled, chosen once per run), the sum over sensed obstacle and
wall surfaces k from `obstacles` (`ObstacleSensing`). q̂_i is robot i's own estimate of its
position (q_i unless `sensing.self_noise_std` > 0); the sensed terms reach u
`sensing.delay` control ticks late. This module holds the laws, their energies and the sum.

Singularities never give inf or NaN: repulsion clips r below `floor` (default δ/20) and
proximity clips the gap ε − r below `floor` (default ε'/50); each clipped pair is counted.
One name per quantity from the scenario file to the kernel: `range` (δ or ε), `band` (ε'),
`exponent` (k1 or k2), `gain`, `floor`; laws are built by keyword.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from swarm_pymunk.laws import obstacle_kernels, obstacles
from swarm_pymunk.laws.obstacles import ObstacleLaw, ObstacleTerm, Surfaces
from swarm_pymunk.laws.pair_kernels import ProximityParams, RepulsionParams, shape_command
from swarm_pymunk.robots.limits import DelayLine, self_estimate
from swarm_pymunk.schema.scenario import Control, Proximity, Repulsion
from swarm_pymunk.shapes.base import Shape

if TYPE_CHECKING:
    from swarm_pymunk.laws.pairs import PairForces, PairTerms


@dataclass(frozen=True, slots=True, kw_only=True)
class RepulsionLaw:
    """Eq. 4: g = gain · r^-exponent on sensed pairs with r < range (δ).

    `smooth` shifts value and slope to 0 at δ; r is clipped below `floor`, m.
    """

    range: float
    exponent: int
    gain: float = 1.0
    smooth: bool = False
    floor: float

    @classmethod
    def from_spec(cls, spec: Repulsion) -> RepulsionLaw:
        """Build from a validated `repulsion` block."""
        return cls(
            range=spec.range,
            exponent=spec.exponent,
            gain=spec.gain,
            smooth=spec.cutoff == "smooth",
            floor=spec.r_floor,
        )

    def params(self) -> RepulsionParams:
        """The same law as the compiled kernel's typed record."""
        return RepulsionParams(
            range=float(self.range),
            exponent=int(self.exponent),
            gain=float(self.gain),
            smooth=bool(self.smooth),
            floor=float(self.floor),
        )

    def magnitude(self, r: np.ndarray) -> tuple[np.ndarray, int]:
        """-dg/dr ≥ 0 (push apart) at distances r (P,), and the number of clipped pairs."""
        clipped = r < self.floor
        rc = np.maximum(r, self.floor)
        mag = self.gain * self.exponent * rc ** (-self.exponent - 1)
        if self.smooth:
            mag = mag - self.gain * self.exponent * self.range ** (-self.exponent - 1)
        return mag, int(np.count_nonzero(clipped))

    def potential(self, r: np.ndarray) -> np.ndarray:
        """g(r) for pairs with r < δ (P,): −dg/dr is `magnitude` (linear below the floor)."""
        k, d = self.exponent, self.range
        rc = np.maximum(r, self.floor)
        g = self.gain * rc ** (-k)
        if self.smooth:
            g = g - self.gain * d ** (-k) + self.gain * k * d ** (-k - 1) * (rc - d)
        # below the floor the force is the floor's, constant: the potential grows linearly
        return g + self.magnitude(np.asarray([self.floor]))[0][0] * np.maximum(self.floor - r, 0.0)


@dataclass(frozen=True, slots=True, kw_only=True)
class ProximityLaw:
    """Eq. 5: g = gain · (ε − r)^-exponent on edges of G_d with r ≥ ε − ε'.

    `range` is ε and `band` ε' (m); a barrier at r → ε; the gap ε − r is clipped below
    `floor`, m; `smooth` shifts value and slope to 0 at r = ε − ε'.
    """

    range: float
    band: float
    exponent: int
    gain: float = 1.0
    smooth: bool = False
    floor: float

    @classmethod
    def from_spec(cls, spec: Proximity) -> ProximityLaw:
        """Build from a validated `proximity` block."""
        return cls(
            range=spec.range,
            band=spec.band_width,
            exponent=spec.exponent,
            gain=spec.gain,
            smooth=spec.cutoff == "smooth",
            floor=spec.gap_floor,
        )

    def params(self) -> ProximityParams:
        """The same law as the compiled kernel's typed record."""
        return ProximityParams(
            range=float(self.range),
            band=float(self.band),
            exponent=int(self.exponent),
            gain=float(self.gain),
            smooth=bool(self.smooth),
            floor=float(self.floor),
        )

    def magnitude(self, r: np.ndarray) -> tuple[np.ndarray, int]:
        """dg/dr ≥ 0 (pull together) at distances r (P,) in the band, and the clip count."""
        k = self.exponent
        gap = self.range - r
        clipped = gap < self.floor
        gc = np.maximum(gap, self.floor)
        mag = self.gain * k * gc ** (-k - 1)
        if self.smooth:
            mag = mag - self.gain * k * self.band ** (-k - 1)
        return mag, int(np.count_nonzero(clipped))

    def potential(self, r: np.ndarray) -> np.ndarray:
        """g(r) for edges in the band (P,), with the same clipping as the force."""
        k, b = self.exponent, self.band
        gc = np.maximum(self.range - r, self.floor)
        g = self.gain * gc ** (-k)
        if self.smooth:
            # shift value and slope to zero at r0 = ε − ε', where the gap equals ε'
            g = g - self.gain * b ** (-k) - self.gain * k * b ** (-k - 1) * (b - gc)
        return g


@dataclass(frozen=True, slots=True)
class PairLaws:
    """The pair potentials of one run: eq. 4 and/or eq. 5 on the static graph G_d.

    Attributes:
        repulsion: eq. 4, or None.
        proximity: eq. 5, or None (also None when G_d has no edge).
        edges: (E, 2) int64 G_d, i < j, start-order indices.
    """

    repulsion: RepulsionLaw | None
    proximity: ProximityLaw | None
    edges: np.ndarray

    @classmethod
    def from_spec(cls, spec: Control, edges: np.ndarray) -> PairLaws:
        """Build from a validated `control` block and G_d."""
        edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
        rep, prox = spec.repulsion, spec.proximity
        return cls(
            repulsion=RepulsionLaw.from_spec(rep) if rep is not None else None,
            proximity=ProximityLaw.from_spec(prox) if prox is not None and len(edges) else None,
            edges=edges,
        )


def repulsion_energy(q: np.ndarray, alive: np.ndarray, law: RepulsionLaw | None) -> float:
    """Σ of eq. 4's g over undirected pairs of living robots closer than δ (true q (N, 2))."""
    if law is None:
        return 0.0
    from scipy.spatial import cKDTree

    idx = np.flatnonzero(alive)
    if len(idx) < 2:
        return 0.0
    pairs = cKDTree(q[idx]).query_pairs(law.range, output_type="ndarray")
    if len(pairs) == 0:
        return 0.0
    r = np.hypot(*(q[idx[pairs[:, 0]]] - q[idx[pairs[:, 1]]]).T)
    return float(law.potential(r[r < law.range]).sum())


def proximity_energy(
    q: np.ndarray, alive: np.ndarray, law: ProximityLaw | None, edges: np.ndarray
) -> float:
    """Σ of eq. 5's g over the edges (E, 2) of G_d between living robots, in the band."""
    if law is None or len(edges) == 0:
        return 0.0
    e = edges[alive[edges[:, 0]] & alive[edges[:, 1]]]
    r = np.hypot(*(q[e[:, 0]] - q[e[:, 1]]).T)
    return float(law.potential(r[r >= law.range - law.band]).sum())


@dataclass(frozen=True, slots=True)
class ControlOutput:
    """One control tick's result.

    Attributes:
        u: (N, 2) commanded accelerations, m/s² (0 for removed robots).
        s: (N,) shape field at the robots' own position estimates.
        grad_s: (N, 2) its gradient.
        pairs: the pair terms of this tick (accelerations, clip counts, nearest pair).
        target: index of the target shape s belongs to.
        obstacle: the sensed-obstacle term of this tick, or None without that interaction.
        exact: s and grad_s are at the true positions (no self-localisation error).
    """

    u: np.ndarray
    s: np.ndarray
    grad_s: np.ndarray
    pairs: PairTerms
    target: int
    obstacle: ObstacleTerm | None = None
    exact: bool = True


class ControlLaw:
    """Eq. 3 for every robot: the shape and damping terms plus what it senses.

    What a robot senses (robots within range, the pair terms; obstacle and wall surfaces
    within range, the obstacle term) reaches u `sensing.delay` control ticks late; the shape
    term uses each robot's own estimate of its position (`sensing.self_noise_std`).

    Args:
        shape_gain: k_s.
        damping: c, 1/s.
        pairs: the pair-force implementation (numpy or compiled), chosen once per run.
        obstacles: the sensed-obstacle term, or None.
        localisation: each robot's estimate of its own position (None: exact).
        delay: k ≥ 0, control ticks between sensing and acting.
    """

    def __init__(
        self,
        shape_gain: float,
        damping: float,
        pairs: PairForces,
        obstacles: ObstacleSensing | None = None,
        localisation: Localisation | None = None,
        delay: int = 0,
    ):
        self.shape_gain = float(shape_gain)
        self.damping = float(damping)
        self.pairs = pairs
        self.obstacles = obstacles
        self.localisation = localisation
        self.delay = DelayLine(delay)

    def shape_and_damping(
        self, q: np.ndarray, v: np.ndarray, shape: Shape
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """S (N,), ∇s (N, 2) and −k_s ∇f − c v (N, 2) at positions q, velocities v."""
        s, grad_s = shape.evaluate(q)
        v = np.asarray(v, dtype=float)
        return s, grad_s, shape_command(s, grad_s, v, self.shape_gain, self.damping)

    def command(
        self,
        q: np.ndarray,
        v: np.ndarray,
        alive: np.ndarray,
        tick: int,
        shape: Shape,
        target: int = 0,
        want_energy: bool = False,
    ) -> ControlOutput:
        """U of eq. 3 at one control tick (`tick` seeds the sensing noise)."""
        own = q if self.localisation is None else self.localisation.estimate(q, tick)
        s, grad_s, u = self.shape_and_damping(own, v, shape)
        terms = self.pairs.pair_terms(q, alive, tick, want_energy)
        sensed = terms.acceleration
        obstacle = None
        if self.obstacles is not None:
            obstacle = self.obstacles.term(q, alive)
            sensed = sensed + obstacle.u
        u += self.delay.push(sensed)
        if not alive.all():
            u[~alive] = 0.0
        return ControlOutput(u, s, grad_s, terms, target, obstacle, own is q)


@dataclass(frozen=True, slots=True)
class Localisation:
    """Each robot's estimate of its own position: q + Gaussian error (`limits.self_estimate`).

    Attributes:
        std: error per axis, m (> 0).
        seed: key of the error hash.
    """

    std: float
    seed: int

    def estimate(self, q: np.ndarray, tick: int) -> np.ndarray:
        """(N, 2) estimates of q (N, 2) at this control tick, m."""
        return self_estimate(q, self.seed, tick, self.std)


class ObstacleSensing:
    """The obstacle term: every surface within range pushes like eq. 4 (`obstacles`).

    Args:
        law: the obstacle law.
        surfaces: obstacles and arena walls.
        compiled: use the numba twin (`obstacle_kernels`) rather than the numpy reference.
    """

    def __init__(self, law: ObstacleLaw, surfaces: Surfaces, compiled: bool = True):
        self.law = law
        self.surfaces = surfaces
        self._term = obstacle_kernels.obstacle_term if compiled else obstacles.obstacle_term

    def term(self, q: np.ndarray, alive: np.ndarray) -> ObstacleTerm:
        """The push (N, 2), m/s², energy and clips for the living robots at q (N, 2)."""
        if alive.all():
            return self._term(self.law, self.surfaces, q)
        inner = self._term(self.law, self.surfaces, q[alive])
        u = np.zeros_like(q)
        u[alive] = inner.u
        return ObstacleTerm(u, inner.energy, inner.clips)
