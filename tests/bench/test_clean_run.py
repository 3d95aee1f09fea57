"""The single-run benchmark: the split adds up to the loop's timers and is printed."""

from __future__ import annotations

import pytest

from floorbot.bench.clean_run import SPLIT_ROWS, main, split
from floorbot.experiments.cleaning import CleanConfig, run_clean
from floorbot.world.io import save_world

from ..experiments.test_cleaning import small_flat


def test_split_accounts_for_the_loop_timers() -> None:
    result = run_clean(small_flat(), CleanConfig(seed=0, max_minutes=0.2))
    parts = split(result)
    assert tuple(parts) == SPLIT_ROWS
    assert all(v >= 0.0 for v in parts.values())
    loop = sum(result.robot.timing_s.values())
    assert sum(parts.values()) == pytest.approx(loop, abs=0.05)


def test_main_prints_the_split(tmp_path, capsys) -> None:
    path = tmp_path / "small_flat.yaml"
    save_world(small_flat(), path)
    main(repeats=1, argv=["--world", str(path), "--max-minutes", "0.2"])
    out = capsys.readouterr().out
    for row in SPLIT_ROWS:
        assert f"| {row} |" in out
    assert "small_flat seed 0" in out and "run (CPU)" in out
