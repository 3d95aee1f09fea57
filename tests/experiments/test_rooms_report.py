"""Chapter 5's tables: Table 5.8's environments and room counts."""

from __future__ import annotations

import dataclasses

import numpy as np

from floorbot.experiments.rooms_eval import OPENING_DOOR, OPENING_PASSAGE, Dataset
from floorbot.experiments.rooms_report import (
    _border_openings,
    _openings_markdown,
    _table_5_8,
    table_5_8_name,
)


def test_table_5_8_names() -> None:
    assert table_5_8_name("sim3-s0", "sim3") == "Sim3"
    assert table_5_8_name("real2-072d-s1", "07_2d_073dc2") == "Real2"
    assert table_5_8_name("run0", "sim5") == "Sim5"
    assert table_5_8_name("run0", "ipa_office") == "ipa_office"


def test_table_5_8_rows_give_room_ranges_beside_the_operator() -> None:
    n_maps = 3
    ds = Dataset(
        X=np.zeros((0, 5)),
        y=np.zeros(0, np.int64),
        edge_map=np.zeros(0, np.int64),
        edges=np.zeros((0, 2), np.int64),
        node_rooms=np.zeros(0, np.int64),
        n_nodes=np.array([600, 700, 300]),
        n_rooms=np.array([4, 5, 2]),
        n_polygon_rooms=np.array([8, 7, 3]),
        map_names=["real2-a-s0", "real2-a-s1", "other-s0"],
        environments=["plan_a", "plan_a", "plan_b"],
    )
    assert ds.n_maps == n_maps
    rows = _table_5_8(ds)
    assert [r["environment"] for r in rows] == ["Real2", "plan_b"]
    assert rows[0]["rooms"] == "4-5" and rows[0]["polygon_rooms"] == "7-8"
    assert rows[0]["nodes_mean"] == 650 and rows[0]["thesis_rooms"] == 4
    assert rows[1]["rooms"] == "2" and rows[1]["thesis_rooms"] is None


def test_border_openings_group_the_border_edges_by_what_they_cross() -> None:
    """Door border edges with a strong Ẽ, passage border edges with none: the table shows it."""
    # columns l, L, Ẽ, d_c, d_s; 6 non-border, 2 border at a door, 2 at a passage
    X = np.array(
        [[0.1, 2.0, 1.0, 0, 0]] * 6 + [[0.1, 0.8, 40.0, 0, 0]] * 2 + [[0.1, 1.4, 1.0, 0, 0]] * 2,
        float,
    )
    y = np.array([0] * 6 + [1] * 4)
    ds = Dataset(
        X=X,
        y=y,
        edge_map=np.zeros(10, np.int64),
        edges=np.zeros((10, 2), np.int64),
        node_rooms=np.zeros(2, np.int64),
        n_nodes=np.array([2]),
        n_rooms=np.array([2]),
        n_polygon_rooms=np.array([2]),
        map_names=["sim3-s0"],
        environments=["sim3"],
        edge_opening=np.array([0] * 6 + [OPENING_DOOR] * 2 + [OPENING_PASSAGE] * 2, np.int8),
    )
    rows = {r["group"]: r for r in _border_openings(ds)}
    door, passage = rows["a door with lintel"], rows["a passage without lintel"]
    assert door["edges"] == 2 and passage["edges"] == 2 and rows["all border edges"]["edges"] == 4
    assert door["per_environment"] == {"Sim3": 2} and rows["no opening"]["edges"] == 0
    assert door["auc_doorway"] == 1.0 and passage["auc_doorway"] == 0.5
    assert door["auc_passage_width"] == 1.0 and passage["auc_passage_width"] == 1.0
    assert (
        door["median_doorway"] == 40.0 and rows["non-border edges"]["median_passage_width"] == 2.0
    )
    assert "### Border edges by the opening they cross" in "\n".join(
        _openings_markdown(list(rows.values()))
    )
    assert _border_openings(dataclasses.replace(ds, edge_opening=None)) == []
