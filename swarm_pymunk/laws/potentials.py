"""The pair potentials of eq. 4 and eq. 5, one record per law from the scenario to the kernel.

Each law is a `typing.NamedTuple` whose fields carry the scenario file's names (`range`,
`band`, `exponent`, `gain`, `floor`, and `smooth` for `cutoff: smooth`); it is built by
keyword from the validated block in one place (`from_spec`), and the same record is what
the numpy reference reads and what the compiled kernel receives (numba takes named tuples
as they are). An absent law is the record `absent()`, whose range is empty: it acts on
nothing, and nothing asks whether it is there.

Units: distances m; g and the forces it gives are accelerations per eq. 3 (m/s² for the
force, m²/s² for g). Singularities never give inf or NaN: repulsion clips r below `floor`
(default δ/20) and proximity clips the gap ε − r below `floor` (default ε'/50); each clipped
pair is counted (`power`).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from swarm_pymunk.laws.power import potential_array, push_array
from swarm_pymunk.schema.scenario import Control, Proximity, Repulsion


class RepulsionLaw(NamedTuple):
    """Eq. 4: g = gain · r^-exponent on sensed pairs with r < range (δ, m).

    r is clipped below `floor`, m; `smooth` shifts value and slope to 0 at δ.
    """

    range: float
    exponent: int
    floor: float
    gain: float = 1.0
    smooth: bool = False

    @classmethod
    def from_spec(cls, spec: Repulsion) -> RepulsionLaw:
        """Build from a validated `repulsion` block."""
        return cls(
            range=float(spec.range),
            exponent=int(spec.exponent),
            floor=float(spec.r_floor),
            gain=float(spec.gain),
            smooth=spec.cutoff == "smooth",
        )

    @classmethod
    def absent(cls) -> RepulsionLaw:
        """No repulsion: no distance is below a range of 0."""
        return cls(range=0.0, exponent=2, floor=0.0, gain=0.0, smooth=False)

    def magnitude(self, r: np.ndarray) -> tuple[np.ndarray, int]:
        """-dg/dr ≥ 0 (push apart) at distances r (P,), and the number of clipped pairs."""
        return push_array(r, self.range, self)

    def potential(self, r: np.ndarray) -> np.ndarray:
        """g(r) for pairs with r < δ (P,), with the same clipping as the force."""
        return potential_array(r, self.range, self)


class ProximityLaw(NamedTuple):
    """Eq. 5: g = gain · (ε − r)^-exponent on edges of G_d with ε − ε' ≤ r < ε.

    `range` is ε and `band` ε' (m); a barrier at r → ε; the gap ε − r is clipped below
    `floor`, m; `smooth` shifts value and slope to 0 at r = ε − ε'.
    """

    range: float
    band: float
    exponent: int
    floor: float
    gain: float = 1.0
    smooth: bool = False

    @classmethod
    def from_spec(cls, spec: Proximity) -> ProximityLaw:
        """Build from a validated `proximity` block."""
        return cls(
            range=float(spec.range),
            band=float(spec.band_width),
            exponent=int(spec.exponent),
            floor=float(spec.gap_floor),
            gain=float(spec.gain),
            smooth=spec.cutoff == "smooth",
        )

    @classmethod
    def absent(cls) -> ProximityLaw:
        """No proximity maintenance: an empty band (and no edge to apply it to)."""
        return cls(range=0.0, band=0.0, exponent=2, floor=0.0, gain=0.0, smooth=False)

    def magnitude(self, r: np.ndarray) -> tuple[np.ndarray, int]:
        """dg/dr ≥ 0 (pull together) at distances r (P,) in the band, and the clip count."""
        return push_array(self.range - r, self.band, self)

    def potential(self, r: np.ndarray) -> np.ndarray:
        """g(r) for edges in the band (P,), with the same clipping as the force."""
        return potential_array(self.range - r, self.band, self)


@dataclass(frozen=True, slots=True)
class PairLaws:
    """The pair potentials of one run: eq. 4 and eq. 5 on the static graph G_d.

    Attributes:
        repulsion: eq. 4 (`RepulsionLaw.absent()` without it).
        proximity: eq. 5 (`ProximityLaw.absent()` without it, or when G_d has no edge).
        edges: (E, 2) int64 G_d, i < j, start-order indices; (0, 2) without proximity.
    """

    repulsion: RepulsionLaw
    proximity: ProximityLaw
    edges: np.ndarray

    @classmethod
    def from_spec(cls, spec: Control, edges: np.ndarray) -> PairLaws:
        """Build from a validated `control` block and G_d."""
        edges = np.asarray(edges, dtype=np.int64).reshape(-1, 2)
        rep, prox = spec.repulsion, spec.proximity
        if prox is None or len(edges) == 0:
            return cls(
                repulsion=RepulsionLaw.from_spec(rep) if rep is not None else RepulsionLaw.absent(),
                proximity=ProximityLaw.absent(),
                edges=np.zeros((0, 2), dtype=np.int64),
            )
        return cls(
            repulsion=RepulsionLaw.from_spec(rep) if rep is not None else RepulsionLaw.absent(),
            proximity=ProximityLaw.from_spec(prox),
            edges=edges,
        )


def repulsion_energy(q: np.ndarray, alive: np.ndarray, law: RepulsionLaw) -> float:
    """Σ of eq. 4's g over undirected pairs of living robots closer than δ (true q (N, 2))."""
    if law.range <= 0:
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
    q: np.ndarray, alive: np.ndarray, law: ProximityLaw, edges: np.ndarray
) -> float:
    """Σ of eq. 5's g over the edges (E, 2) of G_d between living robots, in the band."""
    if len(edges) == 0:
        return 0.0
    e = edges[alive[edges[:, 0]] & alive[edges[:, 1]]]
    r = np.hypot(*(q[e[:, 0]] - q[e[:, 1]]).T)
    return float(law.potential(r[r >= law.range - law.band]).sum())
