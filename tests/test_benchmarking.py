import time

import pytest

from floorbot.benchmarking import BenchRow, format_table, time_call


def test_time_call_measures_sleep():
    stats = time_call(lambda: time.sleep(0.002), repeats=5, warmup=0)
    assert stats.repeats == 5
    assert stats.min_ms >= 1.9
    assert stats.min_ms <= stats.median_ms <= stats.p95_ms


def test_time_call_rejects_zero_repeats():
    with pytest.raises(ValueError, match="repeats"):
        time_call(lambda: None, repeats=0)


def test_format_table_ratio():
    stats = time_call(lambda: None, repeats=3)
    table = format_table("T", [BenchRow("x", stats, reference_ms=2.0, reference_label="ref")])
    assert "| x |" in table and "ref" in table
    ratio = float(table.splitlines()[-1].split("|")[-2])
    assert ratio == pytest.approx(stats.median_ms / 2.0, abs=0.01)
