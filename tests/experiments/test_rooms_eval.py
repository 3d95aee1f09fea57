"""Ground truth, feature ROC and the cached dataset for room segmentation."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.experiments.rooms_eval import (
    OPENING_DOOR,
    OPENING_NONE,
    OPENING_PASSAGE,
    RoomTruthParams,
    border_labels,
    build_dataset,
    door_line_borders,
    edge_openings,
    feature_rocs,
    labelled_map,
    load_dataset,
    merge_small_rooms,
    node_rooms,
    read_node_truth,
    truth_rooms,
    world_of,
)
from floorbot.experiments.rooms_synthetic import rooms_in_a_row, synthetic_map, write_run
from floorbot.mapping import MapWriter, load_map
from floorbot.rooms import build_room_graph
from floorbot.world.io import save_world


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("runs")
    out = []
    for k, kw in enumerate([dict(widths_m=(2.0, 2.0)), dict(widths_m=(1.8, 2.2, 1.8))]):
        syn = synthetic_map(rooms_in_a_row(depth_m=1.8, **kw), np.random.default_rng(k))
        out.append(write_run(syn, base / f"run{k}"))
    return out


def test_read_node_truth_both_column_sets(tmp_path) -> None:
    (tmp_path / "a.csv").write_text("node,x,y,theta\n1,2.0,3.0,0.5\n0,1.0,1.5,0.0\n")
    np.testing.assert_allclose(read_node_truth(tmp_path / "a.csv"), [[1, 1.5, 0], [2, 3, 0.5]])
    (tmp_path / "b.csv").write_text(
        "node,cycle,true_x,true_y,true_theta,est_x\n0,5,1.0,2.0,0.1,9\n"
    )
    np.testing.assert_allclose(read_node_truth(tmp_path / "b.csv"), [[1.0, 2.0, 0.1]])
    (tmp_path / "c.csv").write_text("node,x\n0,1\n")
    with pytest.raises(InputError, match="columns"):
        read_node_truth(tmp_path / "c.csv")
    (tmp_path / "d.csv").write_text("node,x,y,theta\n0,a,1,1\n")
    with pytest.raises(InputError, match="line 2"):
        read_node_truth(tmp_path / "d.csv")
    (tmp_path / "e.csv").write_text("node,x,y,theta\n1,0,0,0\n")
    with pytest.raises(InputError, match=r"0\.\.0"):
        read_node_truth(tmp_path / "e.csv")


def test_node_rooms_uses_polygons_then_nearest() -> None:
    world = rooms_in_a_row((2.0, 2.0), depth_m=2.0)
    rooms = node_rooms(world, np.array([[0.5, 0.5], [3.5, 1.0], [-0.3, 1.0], [4.4, 1.0]]))
    assert rooms.tolist() == [0, 1, 0, 1]


def _chain(sizes: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Rooms of consecutive node blocks along a path graph (one edge between neighbours)."""
    rooms = np.repeat(np.arange(len(sizes)), sizes)
    n = len(rooms)
    return rooms, np.stack([np.arange(n - 1), np.arange(1, n)], axis=1)


def test_a_three_node_closet_joins_the_room_it_shares_most_edges_with() -> None:
    # kitchen (0), bedroom (1), closet (2): the closet's 3 nodes hang off the bedroom by two
    # edges and touch the kitchen by one
    rooms = np.array([0] * 6 + [1] * 6 + [2] * 3)
    edges = np.array(
        [[i, i + 1] for i in range(5)]
        + [[i, i + 1] for i in range(6, 11)]
        + [[5, 6], [12, 13], [13, 14], [10, 12], [11, 13], [0, 14]]
    )
    areas = np.array([8.0, 12.0, 0.4])
    out = merge_small_rooms(rooms, edges, areas, areas < 2.0)
    assert out.tolist() == [0] * 6 + [1] * 9
    # the ground truth's border edges follow: the closet's edges to the bedroom are no border
    assert (out[edges[:, 0]] != out[edges[:, 1]]).sum() == 2  # kitchen-bedroom, kitchen-closet


def test_small_rooms_merge_smallest_first_and_through_each_other() -> None:
    # hall (0, 10 m²) - restroom (1, 1.2 m²) - closet (2, 0.4 m²) at the end of a path: the
    # closet joins the restroom, the pair (1.6 m²) is still small and joins the hall
    rooms, edges = _chain([10, 4, 3])
    areas = np.array([10.0, 1.2, 0.4])
    assert merge_small_rooms(rooms, edges, areas, areas < 2.0).tolist() == [0] * 17
    # a limit between the two: only the closet merges
    out = merge_small_rooms(rooms, edges, areas, areas < 1.0)
    assert out.tolist() == [0] * 10 + [1] * 7


def test_large_rooms_stay_and_the_last_room_is_kept() -> None:
    rooms, edges = _chain([5, 7, 6])
    areas = np.array([6.0, 9.0, 3.0])
    np.testing.assert_array_equal(merge_small_rooms(rooms, edges, areas, areas < 2.0), rooms)
    # every room minor: they merge into one room, never into none
    out = merge_small_rooms(rooms, edges, areas, np.ones(3, bool))
    assert len(np.unique(out)) == 1
    # a small room without edges to any other room stays a room of its own
    rooms2 = np.array([0, 0, 0, 1, 1])
    edges2 = np.array([[0, 1], [1, 2], [3, 4]])
    out2 = merge_small_rooms(rooms2, edges2, np.array([9.0, 0.5]), np.array([False, True]))
    np.testing.assert_array_equal(out2, rooms2)


@pytest.mark.parametrize("bad", [-0.5, float("nan"), float("inf"), "2", True])
def test_room_truth_params_reject_bad_areas(bad) -> None:
    with pytest.raises(InputError, match="min_room_area_m2"):
        RoomTruthParams(bad)


@pytest.mark.parametrize("bad", [["closet"], ("closet", ""), ("closet", 3), "closet"])
def test_room_truth_params_reject_bad_labels(bad) -> None:
    with pytest.raises(InputError, match="minor_labels"):
        RoomTruthParams(minor_labels=bad)


def test_minor_rooms_are_small_or_closets_balconies_and_shafts() -> None:
    p = RoomTruthParams()
    assert p.is_minor("restroom", 1.2) and p.is_minor("balcony", 2.5) and p.is_minor("closet", 2.1)
    assert p.is_minor("pipe_shaft", 3.0) and not p.is_minor("storage", 2.2)
    assert not p.is_minor("bathroom", 2.5) and not p.is_minor("wc", 2.4)
    none = RoomTruthParams(0.0, ())
    assert not none.is_minor("closet", 0.3)


def test_truth_rooms_merges_a_closet_of_a_synthetic_world() -> None:
    world = rooms_in_a_row((2.0, 2.0, 0.9), depth_m=1.8)  # the last room is 1.62 m²
    syn = synthetic_map(world, np.random.default_rng(3))
    graph = build_room_graph(syn.topo)
    xy = syn.true_poses[:, :2]
    polygons = node_rooms(world, xy)
    assert set(polygons.tolist()) == {0, 1, 2}
    rooms = truth_rooms(world, xy, graph.edges)
    assert set(rooms.tolist()) == {0, 1}
    np.testing.assert_array_equal(rooms[polygons != 2], polygons[polygons != 2])
    unchanged = truth_rooms(world, xy, graph.edges, RoomTruthParams(0.0))
    np.testing.assert_array_equal(unchanged, polygons)
    # a large room labelled as a balcony joins its neighbour too
    rooms_list = list(world.rooms)
    rooms_list[0] = dataclasses.replace(rooms_list[0], label="balcony")
    balcony = dataclasses.replace(world, rooms=tuple(rooms_list))
    merged = truth_rooms(balcony, xy, graph.edges, RoomTruthParams(0.0))
    assert set(merged.tolist()) == {1, 2}
    np.testing.assert_array_equal(merged[polygons != 0], polygons[polygons != 0])


def test_labelled_map_and_rocs(runs) -> None:
    lm = labelled_map(runs[1])
    assert lm.n_rooms == 3 and lm.border.sum() >= 2
    rocs = {r.feature: r for r in feature_rocs(lm.features, lm.border)}
    assert rocs["passage_width"].auc > 0.9 and 0 < rocs["passage_width"].youden_j <= 1
    assert np.isnan(rocs["doorway"].auc) and rocs["doorway"].table_5_3_auc == 0.87


def test_dataset_is_cached(runs, tmp_path) -> None:
    ds, reused = build_dataset(runs, tmp_path / "ds.npz")
    assert not reused and len(ds.map_names) == 2 and ds.n_rooms.tolist() == [2, 3]
    assert ds.X.shape == (len(ds.y), 5) and set(np.unique(ds.edge_map)) == {0, 1}
    assert ds.n_polygon_rooms.tolist() == [2, 3]
    again, reused = build_dataset(runs, tmp_path / "ds.npz")
    assert reused
    np.testing.assert_array_equal(again.X, ds.X)
    back, key = load_dataset(tmp_path / "ds.npz")
    assert key and back.environments == ds.environments
    # another ground-truth rule is another dataset: every room of these maps is < 4 m²
    merged, reused = build_dataset(runs, tmp_path / "ds.npz", truth_params=RoomTruthParams(4.0))
    assert not reused and merged.n_rooms.tolist() == [1, 1] and merged.y.sum() == 0
    np.testing.assert_array_equal(merged.X, ds.X)
    with pytest.raises(InputError, match="no such map"):
        build_dataset([tmp_path / "nothing"], tmp_path / "x.npz")


def test_world_of_prefers_the_runs_world_file(runs, tmp_path) -> None:
    """A cleaning run names its world (e.g. a furnished R2V plan) by name only; the world.yaml
    beside the map is the exact world of the run."""
    syn = synthetic_map(rooms_in_a_row(depth_m=1.8, widths_m=(2.0, 2.0)), np.random.default_rng(0))
    out = tmp_path / "run"
    out.mkdir()
    with MapWriter(out / "map.sqlite", syn.topo, syn.obstacles, {"world": "apt-17"}) as w:
        w.flush()
    with load_map(out / "map.sqlite") as loaded:
        with pytest.raises(InputError):
            world_of(loaded, None)  # "apt-17" resolves to nothing
        save_world(syn.world, out / "world.yaml")
        assert world_of(loaded, None) == syn.world
        assert len(world_of(loaded, str(runs[1] / "world.yaml")).rooms) == 3  # --world wins


def test_dataset_without_an_environment_keeps_the_other_maps_exactly(runs, tmp_path) -> None:
    ds, _ = build_dataset(runs, tmp_path / "ds.npz")
    ds = dataclasses.replace(ds, environments=["flat-a", "flat-b"])
    rest = ds.without_environments(["flat-a"])
    assert rest.map_names == [ds.map_names[1]] and rest.environments == ["flat-b"]
    np.testing.assert_array_equal(rest.X, ds.X[ds.map_edges(1)])
    np.testing.assert_array_equal(rest.y, ds.y[ds.map_edges(1)])
    np.testing.assert_array_equal(rest.edges, ds.edges[ds.map_edges(1)])
    np.testing.assert_array_equal(rest.node_rooms, ds.map_rooms(1))
    assert set(rest.edge_map.tolist()) == {0} and rest.n_nodes.tolist() == [ds.n_nodes[1]]
    assert rest.n_rooms.tolist() == [3]
    # reordering renumbers the maps and keeps each map's nodes with it
    swapped = ds.subset([1, 0])
    np.testing.assert_array_equal(swapped.map_rooms(1), ds.map_rooms(0))
    np.testing.assert_array_equal(swapped.X[swapped.map_edges(0)], ds.X[ds.map_edges(1)])
    with pytest.raises(InputError, match="no environment 'flat-c'"):
        ds.without_environments(["flat-c"])
    with pytest.raises(InputError, match="leaves no map"):
        ds.without_environments(["flat-a", "flat-b"])


def test_edge_openings_tell_doors_from_passages() -> None:
    """Each edge by the opening it crosses: a door (lintel) wins over a passage, 7 cm tolerance."""
    import dataclasses as dc

    world = rooms_in_a_row(widths_m=(2.0, 2.0, 2.0), depth_m=2.0)  # doors at x = 2 and x = 4
    doors = list(world.openings)
    world = dc.replace(world, openings=(doors[0], dc.replace(doors[1], kind="passage")))
    xy = np.array(
        [
            [1.8, 1.0],
            [2.2, 1.0],
            [3.8, 1.0],
            [4.2, 1.0],
            [1.0, 1.0],
            [1.0, 1.5],
            [1.935, 1.0],
            [1.8, 1.4],
            [2.2, 1.4],
        ]
    )
    edges = np.array([[0, 1], [2, 3], [4, 5], [4, 6], [7, 8]])
    kinds = edge_openings(world, xy, edges)
    # door crossed; passage crossed; interior; ends 6.5 cm before the door line; crosses the wall
    # 0.4 m above the door's centre, inside the 0.8 m door segment (|0.4| == half width)
    assert kinds.tolist() == [
        OPENING_DOOR,
        OPENING_PASSAGE,
        OPENING_NONE,
        OPENING_DOOR,
        OPENING_DOOR,
    ]
    assert edge_openings(world, xy, edges, tolerance_m=0.05)[3] == OPENING_NONE
    assert edge_openings(world, xy, np.zeros((0, 2), np.int64)).shape == (0,)


def test_door_lines_mark_every_lane_edge_under_a_doorway() -> None:
    """Section 5.3.1.1's lines across a deep opening: at both wall faces and the centre."""
    world = rooms_in_a_row(widths_m=(2.0, 2.0, 0.9), depth_m=2.0)  # doors at x = 2 and x = 4
    thickness = world.openings[0].thickness_m
    assert thickness > 0.05
    # a lane straight through the first door, a node every 10 cm, one node in the wall gap
    lane = np.array([[x, 1.0] for x in (1.8, 1.9, 2.0, 2.1, 2.2)])
    # an edge beside the door, inside the wall's line but above the opening; an edge through
    # the second door, into the 1.8 m² room (minor: merged into its neighbour)
    other = np.array([[1.95, 1.6], [2.05, 1.6], [3.9, 1.0], [4.1, 1.0]])
    xy = np.vstack([lane, other])
    edges = np.array([[0, 1], [1, 2], [2, 3], [3, 4], [5, 6], [7, 8]])
    polygons = node_rooms(world, xy)
    rooms = truth_rooms(world, xy, edges)
    assert polygons[8] == 2 and rooms[8] == rooms[7]  # the small room merged
    plain = border_labels(type("G", (), {"edges": edges})(), rooms)
    marked = door_line_borders(world, xy, edges, rooms)
    # the node in the wall gap (x = 2.0) takes the nearest polygon, so only one lane edge joins
    # different rooms; the face lines at x = 2 -/+ thickness / 2 mark both edges beside it
    assert plain[:4].sum() == 1
    assert marked.tolist() == [False, True, True, False, False, False]
    # an opening between two rooms that are one after the merge is no border
    assert not marked[5] and plain[5] == 0
    assert door_line_borders(world, xy, np.zeros((0, 2), np.int64), rooms).shape == (0,)


def test_labelled_map_marks_door_lines_unless_turned_off(runs) -> None:
    lines = labelled_map(runs[0])
    plain = labelled_map(runs[0], truth_params=RoomTruthParams(door_lines=False))
    np.testing.assert_array_equal(plain.rooms, lines.rooms)  # node labels do not change
    assert (lines.border >= plain.border).all() and lines.border.sum() > plain.border.sum()
    with pytest.raises(InputError, match="door_lines"):
        RoomTruthParams(door_lines=1)


def test_dataset_keeps_the_edge_openings(runs, tmp_path) -> None:
    ds, _ = build_dataset(runs, tmp_path / "ds.npz")
    assert ds.edge_opening is not None and len(ds.edge_opening) == len(ds.y)
    # every border edge of the synthetic rooms crosses one of their doors
    assert set(ds.edge_opening[ds.y == 1].tolist()) == {OPENING_DOOR}
    back, _ = load_dataset(tmp_path / "ds.npz")
    np.testing.assert_array_equal(back.edge_opening, ds.edge_opening)
    np.testing.assert_array_equal(ds.subset([1]).edge_opening, ds.edge_opening[ds.map_edges(1)])
