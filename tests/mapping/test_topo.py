from __future__ import annotations

import pickle

import numpy as np
import pytest

from floorbot.errors import ImageFormatError, InputError, MapIndexError
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, ObstacleMap, TopoMap


def test_hierarchy_ids_and_piercing_depth() -> None:
    topo = TopoMap()
    first = topo.add_part(None, False)
    lane = topo.add_lane(first, LaneKind.FIRST)
    n0 = topo.add_node(Pose2D(0, 0, 0), 5, lane)
    pierce = topo.add_part(first, True)
    pierce2 = topo.add_part(pierce, True)
    plain = topo.add_part(pierce2, False)
    assert [topo.part(p).depth for p in (first, pierce, pierce2, plain)] == [0, 1, 2, 2]
    assert topo.part(plain).parent == pierce2 and topo.part(pierce).piercing
    pl = topo.add_lane(pierce, LaneKind.PIERCING)
    n1 = topo.add_node(Pose2D(1, 0, 0), 9, pl)
    assert (n0, n1) == (0, 1) and topo.node(n1).part == pierce and topo.node(n1).lane == pl
    assert topo.part(pierce).lanes == [pl] and topo.lane(pl).kind is LaneKind.PIERCING
    assert topo.node(n1).timestamps == [9] and topo.last_node == n1
    assert (topo.n_nodes, topo.n_lanes, topo.n_parts) == (2, 2, 4)


def test_lane_kind_rules() -> None:
    topo = TopoMap()
    first = topo.add_part(None, False)
    with pytest.raises(InputError):
        topo.add_lane(first, LaneKind.PIERCING)
    topo.add_lane(first, LaneKind.FIRST)
    with pytest.raises(InputError):
        topo.add_lane(first, LaneKind.FIRST)
    with pytest.raises(InputError):
        topo.add_part(None, False)
    pierce = topo.add_part(first, True)
    with pytest.raises(InputError):
        topo.add_lane(pierce, LaneKind.PARALLEL)
    with pytest.raises(MapIndexError):
        topo.add_lane(7, LaneKind.PARALLEL)


def test_nodes_lanes_visits_and_particles() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    rng = np.random.default_rng(3)
    cloud = rng.normal(size=(50, 3))
    i = topo.add_node(Pose2D(0.5, 0.25, 0.1), 10, lane, particles=cloud)
    j = topo.add_node(Pose2D(0.6, 0.25, 0.1), 12, lane)
    np.testing.assert_array_equal(topo.node(i).particles, cloud.astype(np.float32))
    assert topo.node(i).particles.dtype == np.float64
    assert topo.node(j).particles.shape == (0, 3)
    topo.visit(i, 30)
    topo.visit(i, 30)  # same cycle: ignored
    assert topo.node(i).timestamps == [10, 30] and topo.last_node == i
    with pytest.raises(InputError):
        topo.visit(i, 20)
    topo.complete_lane(lane)
    with pytest.raises(InputError):
        topo.add_node(Pose2D(0, 0, 0), 40, lane)
    with pytest.raises(InputError):
        topo.add_node(Pose2D(0, 0, 0), 40, topo.add_lane(0, LaneKind.PARALLEL), particles=[1, 2])
    assert topo.lane_nodes(lane) == [i, j] and topo.part_nodes(0) == [i, j]
    np.testing.assert_array_equal(topo.positions, [[0.5, 0.25], [0.6, 0.25]])
    with pytest.raises(ValueError):
        topo.positions[0, 0] = 1.0
    with pytest.raises(MapIndexError):
        topo.node(5)


def test_images_are_checked_and_returned() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    img = np.zeros((512, 640), np.uint8)
    unf = np.ones((48, 288), np.uint8)
    i = topo.add_node(Pose2D(0, 0, 0), 0, lane, image=img, unfolded=unf)
    j = topo.add_node(Pose2D(0.1, 0, 0), 3, lane)
    assert topo.image(i) is not None and topo.unfolded(i) is not None
    np.testing.assert_array_equal(topo.unfolded(i), unf)
    assert topo.image(j) is None and topo.unfolded(j) is None
    with pytest.raises(ImageFormatError):
        topo.add_node(Pose2D(0, 0, 0), 6, lane, image=np.zeros((512, 640), np.float32))
    with pytest.raises(ImageFormatError):
        topo.add_node(Pose2D(0, 0, 0), 6, lane, unfolded=np.zeros((48, 280), np.uint8))
    with pytest.raises(InputError):
        topo.release_images([i])  # no source to read them back from


def test_images_attached_after_the_node() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    i = topo.add_node(Pose2D(0, 0, 0), 0, lane)
    j = topo.add_node(Pose2D(0.1, 0, 0), 3, lane, unfolded=np.ones((48, 288), np.uint8))
    img = np.full((512, 640), 7, np.uint8)
    topo.set_images(i, image=img, unfolded=np.full((48, 288), 9, np.uint8))
    img[:] = 0  # the map holds a copy
    assert topo.node(i).has_image and topo.node(i).has_unfolded
    assert int(topo.image(i)[0, 0]) == 7 and int(topo.unfolded(i)[0, 0]) == 9
    assert topo.journal[-1] == ("images", i, 1, 1)
    topo.set_images(j, image=np.zeros((512, 640), np.uint8))  # only the missing kind
    assert topo.journal[-1] == ("images", j, 1, 0)
    with pytest.raises(InputError, match="kind 'unfolded'"):
        topo.set_images(j, unfolded=np.zeros((48, 288), np.uint8))
    with pytest.raises(InputError, match="kind 'fisheye'"):
        topo.set_images(i, image=np.zeros((512, 640), np.uint8))
    with pytest.raises(InputError, match="no image"):
        topo.set_images(i)
    k = topo.add_node(Pose2D(0.2, 0, 0), 6, lane)
    with pytest.raises(ImageFormatError):
        topo.set_images(k, image=np.zeros((48, 288), np.uint8))
    assert not topo.node(k).has_image  # a rejected image leaves the node unchanged
    with pytest.raises(MapIndexError):
        topo.set_images(99, image=np.zeros((512, 640), np.uint8))


def test_edges_blocked_and_unusable() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    ids = [topo.add_node(Pose2D(0.1 * k, 0, 0), 3 * k, lane) for k in range(4)]
    topo.add_edge(ids[1], ids[0])
    topo.add_edge(ids[0], ids[1])  # already there
    topo.add_edge(ids[1], ids[2])
    np.testing.assert_array_equal(topo.edges(), [[0, 1], [1, 2]])
    assert topo.neighbours(1) == [0, 2] and topo.neighbours(3) == []
    with pytest.raises(InputError):
        topo.add_edge(2, 2)
    with pytest.raises(MapIndexError):
        topo.block_edge(0, 3)
    topo.block_edge(2, 1)
    assert topo.is_blocked(1, 2) and not topo.is_blocked(0, 1)
    np.testing.assert_array_equal(topo.blocked_edges(), [[1, 2]])
    topo.mark_unusable(3)
    assert topo.node(3).unusable


def _random_map(rng: np.random.Generator, n: int) -> TopoMap:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    for k, (x, y) in enumerate(rng.uniform(-20, 20, size=(n, 2))):
        topo.add_node(Pose2D(float(x), float(y), 0.0), k, lane)
    return topo


@pytest.mark.parametrize("n", [50, 2000])
def test_spatial_queries_agree_with_brute_force(n: int) -> None:
    rng = np.random.default_rng(11)
    topo = _random_map(rng, n)
    xy = topo.positions
    for q in rng.uniform(-25, 25, size=(40, 2)):
        for radius in (0.0, 0.5, 1.3, 60.0):
            expect = np.flatnonzero(((xy - q) ** 2).sum(axis=1) <= radius**2)
            np.testing.assert_array_equal(topo.nodes_within(q, radius), expect)
        assert topo.nearest(q) == int(np.argmin(((xy - q) ** 2).sum(axis=1)))
    assert topo.nearest((500.0, -300.0)) == int(np.argmin(((xy - (500, -300)) ** 2).sum(axis=1)))
    with pytest.raises(MapIndexError):
        TopoMap().nearest((0, 0))


def test_border_nodes_of_a_meander_part(meander) -> None:
    topo = TopoMap()
    part, _ = meander(topo, n_lanes=5, nodes_per_lane=12)
    last = topo.last_completed_lane(part)
    assert last == 4
    assert topo.border_nodes(part) == sorted(topo.lane_nodes(4))
    topo.mark_unusable(topo.lane_nodes(4)[3])
    assert len(topo.border_nodes(part)) == 11
    outer = set(topo.border_nodes(part, extending=False))
    # first and last lanes and both lane ends are border; the interior is not
    xy = topo.positions
    for i in range(topo.n_nodes):
        on_edge = xy[i, 1] in (0.0, 1.2) or np.isclose(xy[i, 0], 0.0) or np.isclose(xy[i, 0], 1.1)
        if topo.node(i).unusable:
            assert i not in outer
        else:
            assert (i in outer) == on_edge, i
    # a new part beside the last lane surrounds it: those nodes stop being border nodes
    meander(topo, n_lanes=2, nodes_per_lane=12, origin=(0.0, 1.5), parent=part, first_cycle=900)
    outer2 = set(topo.border_nodes(part, extending=False))
    assert not (outer2 & set(topo.lane_nodes(4)[2:-2]))


def test_no_start_flags_are_cleared_by_nearby_changes(meander) -> None:
    topo = TopoMap()
    part, cycle = meander(topo, n_lanes=2, nodes_per_lane=30)
    obstacles = ObstacleMap()
    topo.watch(obstacles)
    near, far = 0, 29  # x = 0.0 and x = 2.9
    for i in (near, far):
        topo.set_no_start(i, piercing=False)
    topo.set_no_start(near, piercing=True)
    assert topo.no_start(near, False) and topo.no_start(near, True) and topo.no_start(far, False)
    assert not topo.no_start(far, True)
    obstacles.add_points([[-0.5, 0.0]], [0.7], cycle)  # within 1 m of node 0 only
    assert not topo.no_start(near, False) and not topo.no_start(near, True)
    assert topo.no_start(far, False)
    lane = topo.add_lane(part, LaneKind.PARALLEL)
    topo.add_node(Pose2D(3.2, 0.6, 0.0), cycle + 1, lane)  # within 1 m of node 29
    assert topo.no_start_nodes(False) == []
    topo.set_no_start(near, piercing=False)
    topo.visit(1, cycle + 5)
    assert not topo.no_start(near, False)
    sets = [c for c in topo.journal if c.kind == "no_start" and c.c == 1]
    clears = [c for c in topo.journal if c.kind == "no_start" and c.c == 0]
    assert len(sets) == 4 and len(clears) == 4


def test_journal_records_every_change_once() -> None:
    topo = TopoMap()
    p = topo.add_part(None, False)
    lane = topo.add_lane(p, LaneKind.FIRST)
    a = topo.add_node(Pose2D(0, 0, 0), 0, lane)
    b = topo.add_node(Pose2D(0.1, 0, 0), 3, lane)
    topo.add_edge(b, a)
    topo.add_edge(a, b)
    topo.visit(a, 9)
    topo.block_edge(a, b)
    topo.mark_unusable(b)
    topo.mark_unusable(b)
    topo.complete_lane(lane)
    assert [tuple(c) for c in topo.journal] == [
        ("part", 0, -1, -1),
        ("lane", 0, -1, -1),
        ("node", 0, -1, -1),
        ("node", 1, -1, -1),
        ("edge", 0, 1, -1),
        ("visit", 0, 9, -1),
        ("block", 0, 1, -1),
        ("unusable", 1, -1, -1),
        ("lane_done", 0, -1, -1),
    ]


def test_topo_map_pickles() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    topo.add_node(Pose2D(0, 0, 0), 0, lane, unfolded=np.full((48, 288), 7, np.uint8))
    back = pickle.loads(pickle.dumps(topo))
    assert back.n_nodes == 1 and back.unfolded(0) is not None and back.nearest((1, 1)) == 0


def test_nodes_within_part_and_strict(meander) -> None:
    topo = TopoMap()
    p0, cycle = meander(topo, n_lanes=2, nodes_per_lane=6)
    meander(topo, n_lanes=1, nodes_per_lane=6, origin=(0.0, 0.6), parent=p0, first_cycle=cycle)
    q = topo.positions[0]
    # node 11 lies exactly 0.3 m away (node 3 at 0.1 * 3 > 0.3 in floating point)
    assert topo.nodes_within(q, 0.3).tolist() == [0, 1, 2, 11]
    assert topo.nodes_within(q, 0.3, strict=True).tolist() == [0, 1, 2]
    assert topo.nodes_within((0.0, 0.6), 0.25, part=1).tolist() == [12, 13, 14]
    assert topo.nodes_within((0.0, 0.6), 0.35, part=0).tolist() == [10, 11]
