"""The cleaning sweep: joblib workers, a crashed run recorded, a dask LocalCluster."""

from __future__ import annotations

import json

import distributed
import pytest

from floorbot.bench.clean import main, path_split, sweep, table
from floorbot.world.io import save_world

from ..experiments.test_cleaning import small_flat


@pytest.fixture(scope="module")
def flat_yaml(tmp_path_factory):
    path = tmp_path_factory.mktemp("worlds") / "small_flat.yaml"
    save_world(small_flat(), path)
    return str(path)


def test_crash_is_recorded_not_raised(tmp_path, flat_yaml):
    results = sweep([flat_yaml, str(tmp_path / "missing.yaml")], 1, tmp_path, 2, None, 0.2)
    assert [r["crashed"] for r in results] == [False, True]
    assert results[1]["failure"]["reason"] == "crash"
    assert (tmp_path / "missing" / "seed0" / "traceback.txt").read_text().startswith("Traceback")
    assert json.loads((tmp_path / "sweep.json").read_text())[0]["world"] == "small_flat"
    assert (tmp_path / "small_flat" / "seed0" / "summary.json").exists()
    text = table(results)
    assert "small_flat" in text and "crash" in text


def test_dask_local_cluster(tmp_path, flat_yaml):
    with distributed.LocalCluster(
        n_workers=1, threads_per_worker=1, processes=False, protocol="tcp://",
        host="127.0.0.1", dashboard_address=None,
    ) as cluster:  # fmt: skip
        results = sweep([flat_yaml], 2, tmp_path, scheduler=cluster.scheduler_address,
                        max_minutes=0.2)  # fmt: skip
    assert [r["seed"] for r in results] == [0, 1]
    assert not any(r["crashed"] for r in results)


def test_main_prints_the_table(tmp_path, flat_yaml, capsys):
    main(argv=["--worlds", flat_yaml, "--seeds", "1", "--max-minutes", "0.2", "--out",
               str(tmp_path)])  # fmt: skip
    out = capsys.readouterr().out
    assert "| small_flat | 1 |" in out


def test_results_page_has_the_table_the_runs_and_their_plots(tmp_path, flat_yaml, capsys):
    page = tmp_path / "results" / "clean.md"
    out = tmp_path / "sweep"
    main(argv=["--worlds", flat_yaml, "--seeds", "1", "--max-minutes", "0.2", "--out", str(out),
               "--results-page", str(page)])  # fmt: skip
    text = page.read_text()
    assert text.startswith("# Cleaning runs (oracle)")
    assert "| small_flat | 1 |" in text and "## Runs" in text and "| small_flat | 0 |" in text
    figs = sorted(p.name for p in (tmp_path / "results" / "clean").iterdir())
    assert figs == ["small_flat-seed0-coverage.png", "small_flat-seed0-lanes.png"]
    assert "small_flat-seed0-lanes.png" in text


def test_path_split_is_in_units_of_the_ideal_path():
    s = {
        "ideal_path_length_m": 10.0,
        "path_by_activity_m": {
            "lane": 8.0, "travel_extend": 3.0, "travel_new_part_failed": 1.0, "plan": 0.5,
            "travel_edge": 2.0, "edge_lane": 0.5, "travel_edge_failed": 0.5, "home": 1.5,
        },
    }  # fmt: skip
    assert path_split(s) == "0.80 / 0.45 / 0.30 / 0.15"
    assert path_split({"ideal_path_length_m": 10.0}) == "-"
