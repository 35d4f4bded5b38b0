"""Static proximity graphs G_d (paper §4.2.3, eq. 5), fixed a priori from the start positions."""

from __future__ import annotations

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components, minimum_spanning_tree
from scipy.spatial import cKDTree

from swarm_pymunk.schema.scenario import EdgeList


def build_graph(graph: str | EdgeList, start: np.ndarray, epsilon: float) -> np.ndarray:
    """Edges (E, 2) int64 of G_d, i < j, sorted.

    Args:
        graph: 'path' (i to i+1 in start order), 'ring' (path plus N-1 to 0), 'tree' (the
            minimum spanning tree of the initial proximity graph r < ε), or explicit edges.
        start: (N, 2) start positions, m.
        epsilon: ε, m.

    Raises:
        ValueError: for 'tree' when the initial proximity graph is disconnected.
    """
    n = len(start)
    if isinstance(graph, EdgeList):
        e = np.asarray(graph.edges, dtype=np.int64).reshape(-1, 2)
    elif graph == "path":
        e = np.column_stack([np.arange(n - 1), np.arange(1, n)])
    elif graph == "ring":
        e = np.column_stack([np.arange(n), (np.arange(n) + 1) % n]) if n > 2 else _path(n)
    elif graph == "tree":
        e = _spanning_tree(start, epsilon)
    else:  # pragma: no cover - the schema admits only the above
        raise ValueError(f"unknown graph {graph!r}")
    e = np.sort(e.astype(np.int64), axis=1)
    return np.unique(e, axis=0) if len(e) else e.reshape(0, 2)


def _path(n: int) -> np.ndarray:
    return np.column_stack([np.arange(n - 1), np.arange(1, n)])


def _spanning_tree(start: np.ndarray, epsilon: float) -> np.ndarray:
    n = len(start)
    pairs = cKDTree(start).query_pairs(epsilon, output_type="ndarray")
    d = np.hypot(*(start[pairs[:, 0]] - start[pairs[:, 1]]).T) if len(pairs) else np.zeros(0)
    keep = d < epsilon
    pairs, d = pairs[keep], d[keep]
    adj = coo_matrix((d + 1e-12, (pairs[:, 0], pairs[:, 1])), shape=(n, n)).tocsr()
    n_comp, labels = connected_components(adj, directed=False)
    if n_comp > 1:
        lonely = np.flatnonzero(labels != labels[0])[:8].tolist()
        raise ValueError(
            f"the initial proximity graph (r < ε = {epsilon}) is disconnected ({n_comp} parts): "
            f"no spanning tree; e.g. robots {lonely} are not connected to robot 0"
        )
    tree = minimum_spanning_tree(adj).tocoo()
    return np.column_stack([tree.row, tree.col])


def infeasible_edges(edges: np.ndarray, start: np.ndarray, epsilon: float) -> np.ndarray:
    """Edges (K, 2) of G_d whose start length is not below ε (the paper's feasibility condition)."""
    if len(edges) == 0:
        return edges
    r = np.hypot(*(start[edges[:, 0]] - start[edges[:, 1]]).T)
    return edges[r >= epsilon]
