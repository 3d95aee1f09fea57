"""Algorithm 1 (Section 5.2.1) on hand-built and synthetic maps."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, TopoMap
from floorbot.rooms import GraphParams, build_room_graph


def _two_lane_map() -> TopoMap:
    """Lane 0 at y = 0 (x = 0, .1, ..., .4), lane 1 at y = .3 driven back; all cross edges."""
    topo = TopoMap()
    p = topo.add_part(None, False)
    l0 = topo.add_lane(p, LaneKind.FIRST)
    for k in range(5):
        topo.add_node(Pose2D(0.1 * k, 0.0, 0.0), k, l0)
    topo.complete_lane(l0)
    l1 = topo.add_lane(p, LaneKind.PARALLEL)
    for k in range(5):
        topo.add_node(Pose2D(0.4 - 0.1 * k + 0.01, 0.3, np.pi), 10 + k, l1)
    topo.complete_lane(l1)
    for k in range(4):
        topo.add_edge(k, k + 1)
        topo.add_edge(5 + k, 6 + k)
    for a in range(5):
        for b in range(5, 10):
            topo.add_edge(a, b)
    return topo


def test_previous_lane_keeps_only_the_nearest_node() -> None:
    topo = _two_lane_map()
    g = build_room_graph(topo)
    edges = {tuple(e) for e in g.edges.tolist()}
    # lane edges all kept
    assert all((k, k + 1) in edges for k in range(4))
    assert all((5 + k, 6 + k) in edges for k in range(4))
    cross = [e for e in edges if (e[0] < 5) != (e[1] < 5)]
    # one edge per node of lane 1, to its nearest lane-0 node: node 5+k sits above x = .4-.1k
    assert sorted(cross) == sorted((4 - k, 5 + k) for k in range(5))


def _with_part_below(xs: tuple[float, float], linked: range | tuple[int, ...]):
    """The two-lane map and a second part of two nodes at y = -0.3 (x = ``xs``), each linked to
    the first part's lane-0 nodes ``linked``; returns the map and the two new node ids."""
    topo = _two_lane_map()
    lane = topo.add_lane(topo.add_part(0, False), LaneKind.PARALLEL)
    a = topo.add_node(Pose2D(xs[0], -0.3, 0.0), 30, lane)
    b = topo.add_node(Pose2D(xs[1], -0.3, 0.0), 31, lane)
    topo.add_edge(a, b)
    for m in linked:
        topo.add_edge(a, m)
        topo.add_edge(b, m)
    return topo, a, b


def test_the_nearest_neighbour_keeps_its_edge_when_the_nearest_node_is_no_neighbour() -> None:
    """A new part whose nodes have edges only to x = 0 and 0.1 of the old part, while their
    nearest old nodes (x = 0.3, 0.4) are no neighbours: the literal Algorithm 1 cuts the part
    off; our reading keeps each node's shortest edge to the old part."""
    topo, a, b = _with_part_below((0.3, 0.4), (0, 1))
    ours = {tuple(e) for e in build_room_graph(topo).edges.tolist()}
    assert {e for e in ours if a in e or b in e} == {(1, a), (1, b), (a, b)}
    literal = build_room_graph(topo, GraphParams(nearest_of_all=True))
    assert {e for e in map(tuple, literal.edges.tolist()) if a in e or b in e} == {(a, b)}
    assert build_room_graph(topo).n_components() == 1 and literal.n_components() == 2
    # where the nearest node is a neighbour, the two readings agree
    both = _two_lane_map()
    np.testing.assert_array_equal(
        build_room_graph(both).edges, build_room_graph(both, GraphParams(nearest_of_all=True)).edges
    )
    with pytest.raises(InputError, match="nearest_of_all"):
        GraphParams(nearest_of_all="yes")  # type: ignore[arg-type]


def test_other_parts_keep_only_the_nearest_node() -> None:
    topo, a, b = _with_part_below((0.2, 0.3), range(5))
    g = build_room_graph(topo)
    edges = {tuple(e) for e in g.edges.tolist()}
    assert {e for e in edges if a in e or b in e} == {(2, a), (3, b), (a, b)}


def test_weights_are_inverse_lengths_and_flags(synthetic_maps) -> None:
    g = synthetic_maps[0].features.graph
    d = g.positions[g.edges[:, 1]] - g.positions[g.edges[:, 0]]
    np.testing.assert_allclose(g.lengths, np.hypot(*d.T))
    np.testing.assert_allclose(g.base_weights, 1.0 / np.maximum(g.lengths, 0.01))
    assert g.n_edges < synthetic_maps[0].syn.topo.n_edges  # Algorithm 1 removed edges
    assert g.consecutive.sum() > 0 and np.all(g.lane_extent >= 0)
    assert np.all(g.lengths[g.consecutive] < 0.2)
    assert g.n_components() == 1


def test_synthetic_graph_invariants(synthetic_maps) -> None:
    """Every node keeps at most one edge to its part's previous lane (the nearest node)."""
    topo = synthetic_maps[2].syn.topo
    g = synthetic_maps[2].features.graph
    pos = g.positions
    rank = {}
    for part in topo.parts():
        for r, lane in enumerate(part.lanes):
            for i in topo.lane(lane).nodes:
                rank[i] = (part.id, r)
    for i in range(topo.n_nodes):
        p, r = rank[i]
        prev = [
            j for j in g.edges[(g.edges == i).any(1)].ravel() if j != i and rank[j] == (p, r - 1)
        ]
        assert len(prev) <= 1
        if prev:
            lane_nodes = [j for j in range(topo.n_nodes) if rank[j] == (p, r - 1)]
            d = np.hypot(*(pos[lane_nodes] - pos[i]).T)
            assert lane_nodes[int(np.argmin(d))] == prev[0]


def test_params_validate() -> None:
    with pytest.raises(InputError, match="min_length_m"):
        GraphParams(min_length_m=0.0)


def test_empty_map() -> None:
    g = build_room_graph(TopoMap())
    assert g.n_nodes == 0 and g.n_edges == 0
