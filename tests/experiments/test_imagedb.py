import json

import numpy as np
import pytest

from floorbot.errors import ImageFormatError, InputError
from floorbot.experiments.imagedb import (
    ImageDatabase,
    PoseGridParams,
    build_pose_database,
    pose_grid,
    write_database,
)
from floorbot.geometry import Pose2D


def _render(pose: Pose2D, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = rng.integers(0, 255, (6, 8), dtype=np.uint8)
    img[0, 0] = int(pose.x * 100) % 256
    return img


def test_pose_grid_layout_matches_section_3_2_1():
    params = PoseGridParams()
    poses = pose_grid((1.0, 2.0), params, np.random.default_rng(0))
    assert len(poses) == 16 * 12 * 4 == 768
    assert params.extent_m == pytest.approx((2.25, 1.65))
    xs = np.array([p["x"] for p in poses])
    ys = np.array([p["y"] for p in poses])
    assert xs.min() == pytest.approx(1.0, abs=0.05) and xs.max() == pytest.approx(3.25, abs=0.05)
    assert ys.min() == pytest.approx(2.0, abs=0.05) and ys.max() == pytest.approx(3.65, abs=0.05)
    gi = np.array([p["grid_i"] for p in poses])
    nominal = 1.0 + 0.15 * gi
    assert np.std(xs - nominal) == pytest.approx(0.01, rel=0.2)  # placement error sigma


def test_build_and_read_round_trip(tmp_path):
    params = PoseGridParams(n_x=3, n_y=2, headings_deg=(0.0, 180.0))
    db = build_pose_database(tmp_path / "db", _render, (0.5, 0.5), params=params, seed=4)
    again = ImageDatabase(tmp_path / "db")
    assert len(again) == 12 == len(db)
    assert again.shape == (6, 8)
    rec = again.records[5]
    np.testing.assert_array_equal(again.image(5), _render(rec.pose(), 4 * 100_003 + 5))
    assert again.meta["grid"]["n_x"] == 3 and again.meta["kind"] == "pose-grid"
    assert isinstance(rec.values["grid_i"], int)
    # same seed, same database
    db2 = build_pose_database(tmp_path / "db2", _render, (0.5, 0.5), params=params, seed=4)
    np.testing.assert_array_equal(db2.column("x"), again.column("x"))


def test_interrupted_build_leaves_nothing(tmp_path):
    def failing(pose: Pose2D, seed: int) -> np.ndarray:
        if seed % 100_003 == 3:
            raise RuntimeError("renderer crashed")
        return _render(pose, seed)

    params = PoseGridParams(n_x=2, n_y=2, headings_deg=(0.0,))
    with pytest.raises(RuntimeError):
        build_pose_database(tmp_path / "db", failing, (0, 0), params=params)
    assert list(tmp_path.iterdir()) == []


def test_refuses_existing_and_bad_images(tmp_path):
    (tmp_path / "x").mkdir()
    with pytest.raises(InputError, match="already exists"):
        write_database(tmp_path / "x", {}, ["a"], [({"a": 1.0}, np.zeros((2, 2), np.uint8))])
    with pytest.raises(ImageFormatError, match="uint8"):
        write_database(tmp_path / "y", {}, ["a"], [({"a": 1.0}, np.zeros((2, 2), np.float32))])
    assert not (tmp_path / "y").exists()


def test_open_rejects_malformed(tmp_path):
    with pytest.raises(InputError, match=r"no meta\.json"):
        ImageDatabase(tmp_path)
    write_database(tmp_path / "d", {}, ["a"], [({"a": 1.5}, np.zeros((2, 2), np.uint8))])
    meta = json.loads((tmp_path / "d" / "meta.json").read_text())
    meta["count"] = 7
    (tmp_path / "d" / "meta.json").write_text(json.dumps(meta))
    with pytest.raises(InputError, match=r"meta\.json says 7"):
        ImageDatabase(tmp_path / "d")
