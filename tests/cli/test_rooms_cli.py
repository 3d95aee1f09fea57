"""``floorbot rooms features/dataset/train/segment``: outputs, exit codes, one-line errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from floorbot.cli.main import main
from floorbot.experiments.rooms_synthetic import rooms_in_a_row, synthetic_map, write_run
from floorbot.rooms import load_model


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("runs")
    layouts = [dict(widths_m=(2.0, 2.0)), dict(widths_m=(1.8, 2.2, 1.8)), dict(widths_m=(2.4, 1.8))]
    return [
        write_run(
            synthetic_map(
                rooms_in_a_row(depth_m=1.8, name=f"env{k}", **kw), np.random.default_rng(k)
            ),
            base / f"run{k}",
        )
        for k, kw in enumerate(layouts)
    ]


def _one_line_error(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("floorbot: error: ")
    return err


def test_features(runs, capsys) -> None:
    assert main(["rooms", "features", str(runs[1])]) == 0
    out = capsys.readouterr().out
    assert "passage_width" in out and "0.78 / 0.56" in out and "unavailable" in out


def test_dataset_train_segment(runs, tmp_path, capsys) -> None:
    ds = tmp_path / "ds.npz"
    model = tmp_path / "model.joblib"
    assert main(["rooms", "dataset", "--maps", str(runs[0]), str(runs[2]), "--out", str(ds)]) == 0
    assert (
        main(
            ["rooms", "train", "--dataset", str(ds), "--out", str(model), "--features", "no-camera"]
        )
        == 0
    )
    out = tmp_path / "seg"
    assert (
        main(
            [
                "rooms",
                "segment",
                str(runs[1]),
                "--rooms",
                "3",
                "--model",
                str(model),
                "--world",
                str(runs[1] / "world.yaml"),
                "--out",
                str(out),
            ]
        )
        == 0
    )
    summary = json.loads((out / "summary.json").read_text())
    assert summary["rooms"] == 3 and summary["scores"]["impurity"] < 0.05
    assert summary["unavailable_features"].keys() == {"doorway", "d_c", "d_s"}
    assert (out / "rooms.png").stat().st_size > 0
    lines = (out / "node_rooms.csv").read_text().splitlines()
    assert lines[0] == "node,room" and len(lines) == summary["nodes"] + 1
    # the default model (all five features) on a map without images: one line, exit 2
    full = tmp_path / "full.joblib"
    capsys.readouterr()
    assert main(["rooms", "train", "--dataset", str(ds), "--out", str(full)]) == 2
    assert "no edge has all features" in _one_line_error(capsys)


def test_train_without_an_environment(runs, tmp_path, capsys) -> None:
    """Section 5.3.4: a classifier trained on the training maps minus one environment's."""
    ds = tmp_path / "ds.npz"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    model = tmp_path / "model.joblib"
    train = ["rooms", "train", "--dataset", str(ds), "--features", "no-camera"]
    capsys.readouterr()
    assert main([*train, "--exclude-env", "env1", "--out", str(model)]) == 0
    assert "of 2 maps" in capsys.readouterr().out
    assert load_model(model).trained_on == ("run0", "run2")
    two = ["--exclude-env", "env1", "--exclude-env", "env2"]
    assert main([*train, *two, "--out", str(model)]) == 0
    assert load_model(model).trained_on == ("run0",)
    capsys.readouterr()
    assert main([*train, "--exclude-env", "sim9", "--out", str(model)]) == 2
    assert "no environment 'sim9'" in _one_line_error(capsys)


def test_uniform_baseline_and_errors(runs, tmp_path, capsys) -> None:
    out = tmp_path / "uni"
    seg = ["rooms", "segment", "--uniform"]
    assert main([*seg, str(runs[0]), "--rooms", "2", "--out", str(out)]) == 0
    assert json.loads((out / "summary.json").read_text())["classifier"].startswith("uniform")
    capsys.readouterr()
    assert main([*seg, str(runs[0]), "--out", str(out)]) == 2
    assert "--rooms" in _one_line_error(capsys)
    # with ground truth and neither --rooms nor a model: the ground truth's room count
    world = str(runs[2] / "world.yaml")
    assert main([*seg, str(runs[2]), "--world", world, "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["rooms_from"] == "ground truth"
    assert summary["rooms_requested"] == summary["scores"]["n_rooms"] == 2
    assert summary["min_room_area_m2"] == 2.0
    # a minimum room area above every room's: the ground truth is one room
    big = ["--min-room-area", "100", "--rooms", "2"]
    assert main([*seg, str(runs[2]), "--world", world, *big, "--out", str(out)]) == 0
    assert json.loads((out / "summary.json").read_text())["scores"]["n_rooms"] == 1
    capsys.readouterr()
    bad = ["--min-room-area", "-1", "--rooms", "2"]
    assert main([*seg, str(runs[2]), "--world", world, *bad, "--out", str(out)]) == 2
    assert "min_room_area_m2" in _one_line_error(capsys)
    assert (
        main(["rooms", "segment", str(tmp_path / "nope"), "--rooms", "2", "--out", str(out)]) == 2
    )
    _one_line_error(capsys)
    (tmp_path / "bad.joblib").write_text("x")
    assert (
        main(
            [
                "rooms",
                "segment",
                str(runs[0]),
                "--rooms",
                "2",
                "--model",
                str(tmp_path / "bad.joblib"),
                "--out",
                str(out),
            ]
        )
        == 2
    )
    assert "not a floorbot rooms model" in _one_line_error(capsys)


def test_search(runs, tmp_path, capsys) -> None:
    ds = tmp_path / "all.npz"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    out = tmp_path / "search.json"
    assert (
        main(
            [
                "rooms",
                "search",
                "--dataset",
                str(ds),
                "--grid",
                "default",
                "--features",
                "no-camera",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "uniform" in text and "Table 5.10" in text
    result = json.loads(out.read_text())
    assert len(result["results"]) == 1 and len(result["results"][0]["impurities"]) == 3


def test_eval(runs, tmp_path, capsys) -> None:
    ds = tmp_path / "all.npz"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    assert main(["rooms", "eval", "--dataset", str(ds), "--out", str(tmp_path / "ev")]) == 0
    text = (tmp_path / "ev" / "tables.md").read_text()
    for table in ("Table 5.1", "Table 5.3", "Table 5.7", "Table 5.10"):
        assert table in text
    tables = json.loads((tmp_path / "ev" / "tables.json").read_text())
    rows = {r["experiment"]: r for r in tables["table_5_10"]}
    assert rows["no-camera"]["mean_x100"] < 5.0 and "unavailable" in rows["default"]
    assert tables["table_5_7"]["eigenvalue gap"]["maps"] == 3


def test_eval_results_page(runs, tmp_path, capsys) -> None:
    ds = tmp_path / "all.npz"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    seg = tmp_path / "seg-run1"
    world = str(runs[1] / "world.yaml")
    assert (
        main(["rooms", "segment", str(runs[1]), "--uniform", "--world", world, "--out", str(seg)])
        == 0
    )
    page = tmp_path / "docs" / "rooms.md"
    args = ["rooms", "eval", "--dataset", str(ds), "--out", str(tmp_path / "ev")]
    extra = ["--segmented", str(seg), "--figures", str(seg), "--results-page", str(page)]
    assert main([*args, *extra]) == 0
    text = page.read_text()
    assert text.startswith("# Room segmentation") and "Table 5.10" in text
    assert "per map" in text and "| run1 | uniform |" in text
    assert (tmp_path / "docs" / "rooms" / "seg-run1.png").stat().st_size > 0
    assert "](rooms/seg-run1.png)" in text
    tables = json.loads((tmp_path / "ev" / "tables.json").read_text())
    assert [r["map"] for r in tables["per_map"]] == ["run0", "run1", "run2"]
    assert tables["segmented"][0]["classifier"] == "uniform"
    capsys.readouterr()
    assert main([*args, "--figures", str(tmp_path / "nope")]) == 2
    assert "no such plot" in _one_line_error(capsys)
