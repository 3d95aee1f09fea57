"""Tests of the simulated calibration (Section 3.2.3.2)."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.camera.calibration import (
    CalibrationParams,
    calibrated_robot_calibration,
    calibrated_robot_camera,
    estimate_camera_from_robot,
    robot_lens,
    simulate_and_calibrate,
    simulate_checkerboard_views,
    simulate_cylinder_dots,
)
from floorbot.camera.model import EquidistantFisheye, horizon_mask, pixel_grid, rays_in_robot
from floorbot.errors import InputError


def _max_ray_angle_deg(a: EquidistantFisheye, b: object, pixels: np.ndarray) -> float:
    ra = rays_in_robot(a, pixels)
    rb = rays_in_robot(b, pixels)
    return float(np.degrees(np.arccos(np.clip(np.sum(ra * rb, axis=-1), -1, 1))).max())


def test_default_calibration_recovers_the_lens() -> None:
    result = calibrated_robot_calibration(0)
    lens = robot_lens("full")
    assert result.rms_reprojection_px < 0.2
    # 2-D error of sigma = 0.1 px per coordinate has an RMS of ~0.141 px.
    assert result.rms_reprojection_px == pytest.approx(0.1 * np.sqrt(2), rel=0.15)
    assert result.camera.poly[0] == pytest.approx(lens.focal_px_per_rad, rel=0.01)
    np.testing.assert_allclose(result.camera.centre, lens.centre, atol=0.2)
    pixels = pixel_grid(lens)[horizon_mask(lens)][::7]
    assert _max_ray_angle_deg(lens, result.camera, pixels) < 0.1
    # Extrinsic rotation: the optical-axis misalignment of ~0.16 deg is recovered.
    axis_true = lens.camera_from_robot[2]
    axis_fit = result.camera.camera_from_robot[2]
    assert np.degrees(np.arccos(np.clip(axis_true @ axis_fit, -1, 1))) < 0.02


def test_half_resolution_camera_matches_binned_lens() -> None:
    half = calibrated_robot_camera("half", 0)
    lens = robot_lens("half")
    assert (half.width, half.height) == (640, 512)
    pixels = pixel_grid(lens)[horizon_mask(lens)][::3]
    assert _max_ray_angle_deg(lens, half, pixels) < 0.1
    assert calibrated_robot_camera("half", 0) is half  # cached


def test_calibration_is_deterministic_and_handles_other_lenses() -> None:
    lens = EquidistantFisheye(
        centre_px=(646.0, 505.0),
        focal_px_per_rad=290.0,
        camera_from_robot_rotvec=(0.004, 0.0, -0.02),
    )
    params = CalibrationParams(pixel_noise_px=0.2)
    a = simulate_and_calibrate(lens, np.random.default_rng(7), params)
    b = simulate_and_calibrate(lens, np.random.default_rng(7), params)
    assert a == b
    assert a.rms_reprojection_px < 0.2 * np.sqrt(2) * 1.15
    np.testing.assert_allclose(a.camera.centre, lens.centre, atol=0.3)
    pixels = pixel_grid(lens)[horizon_mask(lens)][::11]
    assert _max_ray_angle_deg(lens, a.camera, pixels) < 0.15


def test_simulated_targets_are_inside_the_image() -> None:
    lens = robot_lens("full")
    rng = np.random.default_rng(0)
    views = simulate_checkerboard_views(lens, CalibrationParams().checkerboard, 0.0, rng)
    centre_dist = [np.linalg.norm(v.pixels - lens.centre, axis=1).max() for v in views]
    assert max(centre_dist) <= lens.focal_px_per_rad * np.deg2rad(91.5) + 1e-6
    bearings, pixels = simulate_cylinder_dots(lens, CalibrationParams().cylinder, 0.0, rng)
    assert bearings.shape == (pixels.shape[0], 3)
    # Noise-free dots give the exact extrinsic rotation with the true lens model.
    rotation, rms = estimate_camera_from_robot(lens, bearings, pixels)
    np.testing.assert_allclose(rotation, lens.camera_from_robot, atol=1e-10)
    assert rms < 1e-6


def test_bad_inputs() -> None:
    with pytest.raises(InputError, match="resolution"):
        robot_lens("quarter")
    with pytest.raises(InputError, match="bearings_in_robot"):
        estimate_camera_from_robot(
            calibrated_robot_camera("full"), np.zeros((2, 3)), np.zeros((2, 2))
        )
