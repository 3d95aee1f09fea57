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


def test_train_with_platt_edge_weights(runs, tmp_path, capsys) -> None:
    """The Outlook's confidence weights (Section 5.6): calibrated on folds of maps."""
    ds = tmp_path / "ds.npz"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    model = tmp_path / "model.joblib"
    train = ["rooms", "train", "--dataset", str(ds), "--features", "no-camera", "--out", str(model)]
    capsys.readouterr()
    assert main([*train, "--edge-weighting", "platt"]) == 2  # 3 maps for 5 folds
    assert "3 groups for 5 calibration folds" in _one_line_error(capsys)
    assert main([*train, "--edge-weighting", "platt", "--calibration-folds", "3"]) == 0
    clf = load_model(model).classifier
    assert clf.edge_weighting == "platt" and clf.sigmoid_[0] < 0
    out = tmp_path / "seg"
    assert main(["rooms", "segment", str(runs[1]), "--model", str(model), "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())
    assert summary["rooms"] == 3 and summary["model_params"]["edge_weighting"] == "platt"


def test_rooms_from_truth_overrides_the_models_estimate(runs, tmp_path, capsys) -> None:
    ds, model = tmp_path / "ds.npz", tmp_path / "model.joblib"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    train = ["rooms", "train", "--dataset", str(ds), "--features", "no-camera"]
    assert main([*train, "--out", str(model)]) == 0
    world = str(runs[1] / "world.yaml")
    seg = ["rooms", "segment", str(runs[1]), "--model", str(model), "--world", world]
    assert main([*seg, "--out", str(tmp_path / "est")]) == 0
    estimated = json.loads((tmp_path / "est" / "summary.json").read_text())
    assert estimated["rooms_from"] == "model estimate"
    assert main([*seg, "--rooms-from-truth", "--out", str(tmp_path / "gt")]) == 0
    given = json.loads((tmp_path / "gt" / "summary.json").read_text())
    assert given["rooms_from"] == "ground truth" and given["rooms_requested"] == 3
    capsys.readouterr()
    bare = ["rooms", "segment", str(runs[1]), "--uniform", "--rooms-from-truth"]
    assert main([*bare, "--out", str(tmp_path / "x")]) == 2
    assert "--world or --truth" in _one_line_error(capsys)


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
    assert result["interior_sample"] == 1.0
    page = tmp_path / "results" / "search.md"
    args = ["rooms", "search", "--dataset", str(ds), "--grid", "default", "--features"]
    assert main([*args, "no-camera", "--results-page", str(page)]) == 0
    text = page.read_text()
    assert "floorbot rooms search" in text and "| 1 | -3 | -3 | 40 | 60 |" in text
    assert (page.parent / "search" / "search-default.png").is_file()
    capsys.readouterr()
    sampled = tmp_path / "sampled.json"
    assert main([*args, "no-camera", "--interior-sample", "0.5", "--out", str(sampled)]) == 0
    assert "trained on 0.5 of the interior edges" in capsys.readouterr().out
    assert json.loads(sampled.read_text())["interior_sample"] == 0.5
    assert main([*args, "no-camera", "--interior-sample", "0"]) == 2
    assert "--interior-sample" in _one_line_error(capsys)
    model = tmp_path / "m.pkl"
    train = ["rooms", "train", "--dataset", str(ds), "--features", "no-camera", "--out"]
    assert main([*train, str(model), "--interior-sample", "0.5"]) == 0
    assert main([*train, str(model), "--interior-sample", "1.5"]) == 2
    assert "interior_fraction" in _one_line_error(capsys)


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
    assert rows["true borders"]["mean_x100"] < 5.0  # a perfect classifier on rooms with doors
    sens = {(r["recall"], r["false_positive_rate"]): r for r in tables["sensitivity"]}
    assert len(sens) == 15 and sens[1.0, 0.0]["mean_x100"] == rows["true borders"]["mean_x100"]
    assert "Sensitivity of the normalised cut" in text
    assert all(r["default_found"] is None for r in tables["per_map"])  # no images, no default
    assert "Border edges by the opening they cross" in text
    assert tables["table_5_7"]["eigenvalue gap"]["maps"] == 3


def test_eval_rows_in_two_processes_equal_those_in_one(runs, tmp_path) -> None:
    ds = tmp_path / "all.npz"
    assert main(["rooms", "dataset", "--maps", *map(str, runs), "--out", str(ds)]) == 0
    rows = []
    for jobs in ("1", "2"):
        out = tmp_path / f"ev{jobs}"
        assert main(["rooms", "eval", "--dataset", str(ds), "--out", str(out), "--jobs", jobs]) == 0
        table = json.loads((out / "tables.json").read_text())["table_5_10"]
        rows.append([{k: v for k, v in r.items() if k != "seconds"} for r in table])
    assert rows[0] == rows[1] and len(rows[0]) == 7
    assert all(
        "seconds" in r
        for r in json.loads((tmp_path / "ev2" / "tables.json").read_text())["table_5_10"]
        if "unavailable" not in r
    )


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
    assert main([*args, "--segmented-group", "Lonely heading"]) == 2
    assert "give the heading, then directories" in _one_line_error(capsys)
    twice = ["--segmented-group", "G", str(seg), "--segmented-group", "G", str(seg)]
    assert main([*args, *twice]) == 2
    assert "unique" in _one_line_error(capsys)


def test_experiment_runs_every_step_on_the_maps_of_rooms_maps(tmp_path, monkeypatch, capsys):
    import floorbot.cli.rooms as rooms_cli
    from floorbot.experiments.rooms_maps import RoomMapSpec

    rng = np.random.default_rng(7)
    images = rng.integers(0, 255, size=(3, 512, 640), dtype=np.uint8)
    layouts = {"a": (2.0, 2.0), "b": (1.8, 2.2, 1.8), "c": (2.4, 1.8)}
    specs = {
        "train": [RoomMapSpec(f"{e}-s{s}", e, s) for e in ("a", "b") for s in (0, 1)],
        "unseen": [RoomMapSpec("unseen-c-s0", "c", 0), RoomMapSpec("unseen-a-s9", "a", 9)],
        "start": [RoomMapSpec("start-b", "b", 5)],  # the world name is its environment
        "sim6": [RoomMapSpec("c-s3", "c", 3)],
    }
    maps = tmp_path / "maps"
    all_maps = tuple(m for group in specs.values() for m in group)
    for m in all_maps:
        world = rooms_in_a_row(depth_m=1.8, name=m.world, widths_m=layouts[m.world])
        syn = synthetic_map(world, np.random.default_rng(m.seed), images_for_all=images)
        write_run(syn, maps / m.name)
    monkeypatch.setattr(rooms_cli, "MAP_SETS", {"all": all_maps})
    monkeypatch.setattr(rooms_cli, "TABLE_5_8_MAPS", tuple(specs["train"]))
    monkeypatch.setattr(rooms_cli, "UNSEEN_MAPS", tuple(specs["unseen"]))
    monkeypatch.setattr(rooms_cli, "START_MAPS", tuple(specs["start"]))
    monkeypatch.setattr(rooms_cli, "SIM6_MAPS", tuple(specs["sim6"]))
    out, page = tmp_path / "exp", tmp_path / "docs" / "rooms.md"
    args = ["rooms", "experiment", "--maps", str(maps), "--out", str(out), "--jobs", "2"]
    assert main([*args, "--results-page", str(page)]) == 0
    assert (out / "ds-train.npz").is_file() and (out / "default-model.joblib").is_file()
    assert load_model(out / "default-model.joblib").trained_on == tuple(
        m.name for m in specs["train"]
    )
    for v, rooms_from in (("uniform", "ground truth"), ("default", "ground truth")):
        summary = json.loads((out / "seg" / f"unseen-c-s0-{v}" / "summary.json").read_text())
        assert summary["rooms_from"] == rooms_from and summary["rooms_requested"] == 2
    m1 = json.loads((out / "seg" / "unseen-c-s0-default-m1" / "summary.json").read_text())
    assert m1["rooms_from"] == "model estimate"
    # Section 5.3.4: the new start by a classifier trained without its environment's maps
    without_b = load_model(out / "models" / "default-without-b.joblib")
    assert without_b.trained_on == ("a-s0", "a-s1")
    start = json.loads((out / "seg" / "start-b-default" / "summary.json").read_text())
    assert start["rooms_from"] == "ground truth" and "scores" in start
    tables = json.loads((out / "eval" / "tables.json").read_text())
    assert len(tables["segmented"]) == 10 and len(tables["per_map"]) == 4
    groups = [row["group"] for row in tables["segmented"]]
    assert (
        groups
        == [rooms_cli.UNSEEN_HEADING] * 6
        + [rooms_cli.START_HEADING] * 2
        + [rooms_cli.SIM6_HEADING] * 2
    )
    text = page.read_text()
    assert "Table 5.10" in text and "unseen-c-s0" in text
    assert f"## {rooms_cli.START_HEADING}" in text and "start-b" in text
    # best, median and worst by impurity (here two maps: best and worst) and the median's uniform
    assert len(list((page.parent / "rooms").glob("*.png"))) == 3
