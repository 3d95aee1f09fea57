"""Chapter 5's tables: Table 5.8's environments and room counts."""

from __future__ import annotations

import numpy as np

from floorbot.experiments.rooms_eval import Dataset
from floorbot.experiments.rooms_report import _table_5_8, table_5_8_name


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
