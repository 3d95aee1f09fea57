"""Ground truth, feature ROC and the cached dataset for room segmentation."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.experiments.rooms_eval import (
    build_dataset,
    feature_rocs,
    labelled_map,
    load_dataset,
    node_rooms,
    read_node_truth,
    world_of,
)
from floorbot.experiments.rooms_synthetic import rooms_in_a_row, synthetic_map, write_run
from floorbot.mapping import MapWriter, load_map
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
    again, reused = build_dataset(runs, tmp_path / "ds.npz")
    assert reused
    np.testing.assert_array_equal(again.X, ds.X)
    back, key = load_dataset(tmp_path / "ds.npz")
    assert key and back.environments == ds.environments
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
