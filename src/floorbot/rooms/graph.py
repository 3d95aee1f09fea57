"""The preprocessed map graph (Section 5.2.1, Algorithm 1).

The robot's topo-metric map connects all adjacent, reachable node pairs; most of its edges are
near-identical diagonals between neighbouring lanes (Figure 5.2). Algorithm 1 keeps, for every
node, only the edge to the nearest node of the previous lane of its part and the edge to the
nearest node of every older part; edges along a lane and to other lanes are untouched. The
kept edges weigh ``1 / l`` (the estimated edge length), which makes cuts parallel and orthogonal
to the lanes cost about the same (Figure 5.4).

"Nearest" is our reading: the nearest of the node's *neighbours* in that lane or part
(:attr:`GraphParams.nearest_of_all` gives the literal one, the nearest of all its nodes, which
deletes every edge to the lane or part when that node is not a neighbour; on our maps that cut
whole parts off the graph).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.sparse
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from floorbot.mapping import TopoMap
from floorbot.rooms.params import GraphParams


@dataclass(frozen=True, eq=False)
class RoomGraph:
    """The map graph that room segmentation works on.

    Attributes
    ----------
    positions : (N, 2) float64
        Estimated node positions (metres, the map's frame).
    headings : (N,) float64
        Estimated node headings (radians).
    edges : (E, 2) int64
        Kept edges, smaller id first, in the topo map's edge order.
    lengths : (E,) float64
        Estimated edge lengths l (metres).
    consecutive : (E,) bool
        The edge joins two successive nodes of one lane.
    lane_extent : (E, 2) float64
        For consecutive-lane edges: how far the lane reaches beyond the edge's first and
        second node, measured along the edge (metres, >= 0); zero for other edges.
    params : GraphParams
    """

    positions: NDArray[np.float64]
    headings: NDArray[np.float64]
    edges: NDArray[np.int64]
    lengths: NDArray[np.float64]
    consecutive: NDArray[np.bool_]
    lane_extent: NDArray[np.float64]
    params: GraphParams

    @property
    def n_nodes(self) -> int:
        return int(self.positions.shape[0])

    @property
    def n_edges(self) -> int:
        return int(self.edges.shape[0])

    @property
    def base_weights(self) -> NDArray[np.float64]:
        """(E,) float64: 1 / l with l raised to ``params.min_length_m`` (Section 5.2.1)."""
        return 1.0 / np.maximum(self.lengths, self.params.min_length_m)

    @property
    def orientations(self) -> NDArray[np.float64]:
        """(E,) float64: beta, the edge direction from its first to its second node (radians)."""
        d = self.positions[self.edges[:, 1]] - self.positions[self.edges[:, 0]]
        return np.arctan2(d[:, 1], d[:, 0])

    def adjacency(self, weights: NDArray[np.float64] | None = None) -> scipy.sparse.csr_matrix:
        """(N, N) symmetric sparse W with ``weights`` (default :attr:`base_weights`)."""
        w = self.base_weights if weights is None else np.asarray(weights, dtype=np.float64)
        n = self.n_nodes
        a, b = self.edges[:, 0], self.edges[:, 1]
        m = scipy.sparse.coo_matrix(
            (np.concatenate([w, w]), (np.concatenate([a, b]), np.concatenate([b, a]))),
            shape=(n, n),
        )
        return m.tocsr()

    def n_components(self) -> int:
        """Number of connected components (isolated nodes count)."""
        n, _ = scipy.sparse.csgraph.connected_components(self.adjacency(), directed=False)
        return int(n)


def _lane_index(topo: TopoMap) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.int64]]:
    """Per node: its lane, its lane's index within its part, its position on the lane."""
    n = topo.n_nodes
    lane_of = np.empty(n, np.int64)
    lane_rank = np.empty(n, np.int64)
    pos_on_lane = np.empty(n, np.int64)
    for part in topo.parts():
        for rank, lane_id in enumerate(part.lanes):
            ids = topo.lane(lane_id).nodes
            lane_of[ids] = lane_id
            lane_rank[ids] = rank
            pos_on_lane[ids] = np.arange(len(ids))
    return lane_of, lane_rank, pos_on_lane


def _nearest_in_previous_lane(topo: TopoMap, positions: NDArray[np.float64]) -> NDArray[np.int64]:
    """Per node: the nearest node of the previous lane of its part (-1 for a part's first lane)."""
    out = np.full(topo.n_nodes, -1, np.int64)
    for part in topo.parts():
        for prev, cur in zip(part.lanes[:-1], part.lanes[1:], strict=True):
            prev_ids = np.asarray(topo.lane(prev).nodes, np.int64)
            cur_ids = np.asarray(topo.lane(cur).nodes, np.int64)
            if len(prev_ids) and len(cur_ids):
                _, k = cKDTree(positions[prev_ids]).query(positions[cur_ids])
                out[cur_ids] = prev_ids[k]
    return out


def _nearest_per_group(group: NDArray[np.int64], length: NDArray[np.float64]) -> NDArray[np.bool_]:
    """(K,) bool: per group id, the first of its shortest entries."""
    keep = np.zeros(len(group), bool)
    if len(group):
        order = np.lexsort((np.arange(len(group)), length, group))
        first = np.ones(len(order), bool)
        first[1:] = group[order[1:]] != group[order[:-1]]
        keep[order[first]] = True
    return keep


def build_room_graph(topo: TopoMap, params: GraphParams | None = None) -> RoomGraph:
    """Algorithm 1: thin the topo map's edges and weight them by 1 / length.

    For an edge between nodes of one part whose lanes are successive (ranks r and r + 1 in the
    part), the edge is kept only if it joins the later node to its nearest neighbour of the
    earlier lane. For an edge between two parts, it is kept only if it joins the node of the newer
    part to its nearest neighbour of the older part. Every other edge (along a lane, between lanes
    further apart) is kept. Distances are the estimated ones. With
    ``GraphParams(nearest_of_all=True)`` "nearest" is over all nodes of that lane or part
    (Algorithm 1 read literally, which can leave a node without any edge to them).

    Parameters
    ----------
    topo : TopoMap
    params : GraphParams, optional

    Returns
    -------
    RoomGraph
    """
    params = params or GraphParams()
    positions = np.array(topo.positions, dtype=np.float64)
    headings = np.array(topo.headings, dtype=np.float64)
    edges = np.array(topo.edges(), dtype=np.int64).reshape(-1, 2)
    parts = np.asarray(topo.node_parts, np.int64)
    lane_of, lane_rank, pos_on_lane = _lane_index(topo)
    keep = np.ones(len(edges), bool)
    d = positions[edges[:, 1]] - positions[edges[:, 0]] if len(edges) else np.zeros((0, 2))
    lengths = np.hypot(d[:, 0], d[:, 1])
    if len(edges):
        a, b = edges[:, 0], edges[:, 1]
        same_part = parts[a] == parts[b]
        d_rank = lane_rank[b] - lane_rank[a]
        later = np.where(d_rank > 0, b, a)
        earlier = np.where(d_rank > 0, a, b)
        successive = np.flatnonzero(same_part & (np.abs(d_rank) == 1))
        cross = np.flatnonzero(~same_part)
        newer = np.where(parts[a[cross]] > parts[b[cross]], a[cross], b[cross])
        older = np.where(parts[a[cross]] > parts[b[cross]], b[cross], a[cross])
        if params.nearest_of_all:
            # Same part, successive lanes: the later node keeps only the edge to the nearest
            # node of the whole previous lane; different parts: the newer node keeps only the
            # edge to the nearest node of the whole older part.
            nearest_prev = _nearest_in_previous_lane(topo, positions)
            keep[successive] = nearest_prev[later[successive]] == earlier[successive]
            older_part = parts[older]
            for p in np.unique(older_part):
                sel = np.flatnonzero(older_part == p)
                ids = np.asarray(topo.part_nodes(int(p)), np.int64)
                _, k = cKDTree(positions[ids]).query(positions[newer[sel]])
                keep[cross[sel]] = ids[k] == older[sel]
        else:
            # The same, with the nearest of the node's neighbours in that lane / part.
            keep[successive] = _nearest_per_group(later[successive], lengths[successive])
            keep[cross] = _nearest_per_group(
                newer * (parts.max() + 1) + parts[older], lengths[cross]
            )
    edges, d, lengths = edges[keep], d[keep], lengths[keep]
    a, b = edges[:, 0], edges[:, 1]
    consecutive = (lane_of[a] == lane_of[b]) & (np.abs(pos_on_lane[a] - pos_on_lane[b]) == 1)
    lane_extent = np.zeros((len(edges), 2))
    for e in np.flatnonzero(consecutive):
        ids = np.asarray(topo.lane(int(lane_of[a[e]])).nodes, np.int64)
        if lengths[e] <= 0:
            continue
        u = d[e] / lengths[e]
        along = (positions[ids] - positions[a[e]]) @ u
        lane_extent[e] = (max(0.0, -float(along.min())), max(0.0, float(along.max()) - lengths[e]))
    return RoomGraph(
        positions=positions,
        headings=headings,
        edges=edges,
        lengths=lengths,
        consecutive=consecutive,
        lane_extent=lane_extent,
        params=params,
    )
