"""The min-warping cleaning benchmark: a short run's wall-time split, printed beside the target."""

from __future__ import annotations

import json
import re

from floorbot.bench.clean_minwarp import TARGET_WALL_MIN, main, split_table


def test_main_runs_min_warping_and_prints_a_split_that_adds_up(tmp_path, capsys):
    main(argv=["--world", "office", "--max-minutes", "0.2", "--out", str(tmp_path)])
    out = capsys.readouterr().out
    summary = json.loads((tmp_path / "office" / "seed0" / "summary.json").read_text())
    vt = summary["vision_timing"]
    assert vt["frames_rendered"] > 0 and vt["estimates"] > 0
    # rendered: every correction frame and every node's frame, never more than one per cycle
    assert vt["frames_rendered"] <= round(10 * summary["sim_time_s"])
    assert f"| {vt['frames_rendered']} |" in out and f"| {vt['estimates']} |" in out
    assert f"<= {TARGET_WALL_MIN:.0f} min" in out
    table = split_table(summary)
    walls = [float(m) for m in re.findall(r"^\| [^|*]+ \| ([0-9.]+) \|", table, re.M)]
    assert len(walls) == 5  # four parts and the rest
    # each of the five is printed to 0.1 s, so their sum may miss the total by 5 x 0.05 s
    assert abs(sum(walls) - summary["wall_time_s"]) <= 5 * 0.05 + 1e-9
