"""Replaying a min-warping run's in-loop pairs reproduces its own estimates."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.errors import InputError
from floorbot.experiments.cleaning import CleanConfig, clean
from floorbot.experiments.relpose_replay import (
    error_stats,
    read_run,
    replay_pairs,
    tilt_comparison,
)
from floorbot.vision.frontend import MinWarpingFrontEnd
from floorbot.world.catalog import load_builtin


@pytest.mark.slow
def test_replay_reproduces_the_logged_estimates(tmp_path):
    world = load_builtin("office")
    clean(world, tmp_path, CleanConfig(vision="minwarping", max_minutes=0.3, seed=4))
    rows, nodes = read_run(tmp_path)
    assert len(rows) > 20
    plain = {"plain": MinWarpingFrontEnd(calibrated_robot_camera("half"))}
    errs = replay_pairs(world, rows[:15], nodes, plain, seed=4)
    assert errs["plain"].shape == errs["logged"].shape == (15, 2)
    # node_truth.csv rounds the poses (10 µm, 1 µrad): a near-tie of min-warping may flip
    same = np.abs(errs["plain"] - errs["logged"]).max(axis=1) < 1e-6
    assert same.sum() >= 13
    # the office is level: "tilted" means every pair when the threshold is 0
    rng = np.random.default_rng(0)
    out = tilt_comparison(
        world, tmp_path, rng, seed=4, min_tilt_rad=0.0, level_max_tilt_rad=0.01, max_pairs=6
    )
    assert out["reproduced"] >= 0.8
    assert out["tilted"]["plain"]["n"] == out["level"]["logged"]["n"] == 6
    assert set(out["tilted"]) == {"plain", "tilt >= 0.0 deg", "tilt always", "logged"}


def test_error_stats_and_bad_run_dir(tmp_path):
    s = error_stats(np.array([[1.0, 2.0], [3.0, 4.0], [5.0, 9.0]]))
    assert s["n"] == 3 and s["orient_median"] == 3.0 and s["bearing_mean"] == 5.0
    assert error_stats(np.zeros((0, 2))) == {"n": 0}
    with pytest.raises(InputError, match=r"relpose_log\.csv"):
        read_run(tmp_path)
