"""The independent check of the metric `max_penetration`: how deep bodies overlap, from
positions alone.

A run measures `max_penetration` from Chipmunk's own contacts after every step
(`swarm_pymunk.run.loop`); this recomputes it from the recorded positions and the
geometry, so that tests/test_penetration.py can hold the two against each other and
against hand cases. It is not part of the package.

Robot–robot: r_i + r_j − ‖q_i − q_j‖ over the pairs closer than 2 r_max (a KD-tree);
robot–surface: r_i − d_ik with d the signed centre-to-surface distance of
`swarm_pymunk.laws.obstacles` (so a robot whose centre is inside an obstacle overlaps by more than
its radius). Chipmunk lets touching shapes overlap by `physics.collision_slop` by design and
corrects deeper overlaps over a few steps; what this measures is how far the actuators and the
solver together let the bodies sink into each other.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial import cKDTree

from swarm_pymunk.laws.obstacle_kernels import signed_distances
from swarm_pymunk.laws.obstacles import Surfaces


@dataclass(frozen=True, slots=True)
class Overlap:
    """The deepest overlap of one frame.

    Attributes:
        depth: m, 0 when nothing overlaps.
        robot: index of a robot in it (-1 when nothing overlaps).
        other: the other robot's index, or -1 when it is a surface.
        surface: the surface's index in `Surfaces` order, or -1 when it is a robot.
    """

    depth: float
    robot: int = -1
    other: int = -1
    surface: int = -1


def deepest_overlap(q: np.ndarray, radii: np.ndarray, surfaces: Surfaces | None = None) -> Overlap:
    """The deepest robot–robot or robot–surface overlap at positions q (N, 2), m.

    Args:
        q: (N, 2) positions, m; rows with NaN (removed robots) are ignored.
        radii: (N,) body radii, m.
        surfaces: obstacles and walls, or None.
    """
    live = np.flatnonzero(np.isfinite(q).all(axis=1))
    best = Overlap(0.0)
    if len(live) == 0:
        return best
    ql, rl = q[live], np.asarray(radii, dtype=float)[live]
    tree = cKDTree(ql, balanced_tree=False, compact_nodes=False)  # 4x faster to build here
    pairs = tree.query_pairs(2.0 * float(rl.max()), output_type="ndarray")
    if len(pairs):
        gap = np.linalg.norm(ql[pairs[:, 0]] - ql[pairs[:, 1]], axis=1)
        depth = rl[pairs[:, 0]] + rl[pairs[:, 1]] - gap
        k = int(np.argmax(depth))
        if depth[k] > 0:
            best = Overlap(float(depth[k]), int(live[pairs[k, 0]]), int(live[pairs[k, 1]]))
    if surfaces is not None and surfaces.count:
        d, _ = signed_distances(surfaces, ql, horizon=float(rl.max()))
        depth = rl[:, None] - d
        i, k = np.unravel_index(int(np.argmax(depth)), depth.shape)
        if depth[i, k] > best.depth:
            best = Overlap(float(depth[i, k]), int(live[i]), -1, int(k))
    return best


def max_penetration(q: np.ndarray, radii: np.ndarray, surfaces: Surfaces | None = None) -> float:
    """Deepest overlap between two robots or a robot and an obstacle or wall, m (0: none)."""
    return deepest_overlap(q, radii, surfaces).depth
