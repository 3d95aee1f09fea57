"""Tests of the unfolded panoramic images (Section 3.2.2.2)."""

from __future__ import annotations

import cv2
import numpy as np
import pytest

from floorbot.camera.calibration import calibrated_robot_camera, robot_lens
from floorbot.camera.model import CameraModel, pixel_grid, rays_in_robot
from floorbot.camera.tilt import robot_from_tilted
from floorbot.camera.unfold import Unfolder, UnfoldParams, box_mean_at, unfolded_rays_in_robot
from floorbot.errors import ImageFormatError, InputError


def _pattern(az: np.ndarray, el: np.ndarray) -> np.ndarray:
    """A smooth analytic grey-level function of direction (azimuth, elevation in robot frame)."""
    return (
        120.0
        + 70.0 * np.sin(5.0 * az + 0.5) * np.cos(1.5 * el)
        + 40.0 * np.cos(3.0 * az) * np.sin(2.0 * el)
    )


def _render(
    camera: CameraModel, heading_rad: float, tilted_from_level: np.ndarray | None = None
) -> np.ndarray:
    """Synthetic fisheye image of the pattern fixed in the world, robot turned by ``heading_rad``.

    A world direction at azimuth psi appears at robot azimuth psi - heading.
    """
    rays = rays_in_robot(camera, pixel_grid(camera))  # in the (possibly tilted) chassis frame
    if tilted_from_level is not None:
        rays = rays @ tilted_from_level  # level = tilted_from_level^T @ tilted
    az = np.arctan2(rays[..., 1], rays[..., 0]) + heading_rad
    el = np.arcsin(np.clip(rays[..., 2], -1, 1))
    return np.clip(np.rint(_pattern(az, el)), 0, 255).astype(np.uint8)


@pytest.fixture(scope="module")
def camera() -> CameraModel:
    return calibrated_robot_camera("half")


def test_convention_columns_rows(camera: CameraModel) -> None:
    params = UnfoldParams()
    assert params.azimuth_step_rad == pytest.approx(np.deg2rad(1.25))
    rays = unfolded_rays_in_robot(params)
    assert rays.shape == (48, 288, 3)
    np.testing.assert_allclose(
        rays[-1, 0], [1.0, 0.0, 0.0], atol=1e-15
    )  # bottom row, col 0: forward horizon
    np.testing.assert_allclose(rays[-1, 72], [0.0, 1.0, 0.0], atol=1e-15)  # col 72: left
    assert np.degrees(np.arcsin(rays[0, 0, 2])) == pytest.approx(75.0)  # top row: 75 deg
    # The image of a pattern that depends only on azimuth, unfolded, is that pattern per column.
    image = _render(camera, 0.0)
    unfolded = Unfolder(camera, UnfoldParams(equalize=False, prefilter_size_px=1)).unfold(image)
    expected = _pattern(params.column_azimuth_rad[None, :], params.row_elevation_rad[:, None])
    assert np.abs(unfolded.astype(float) - expected).mean() < 1.0


@pytest.mark.parametrize("interpolation", ["nearest", "bilinear"])
@pytest.mark.parametrize("k", [1, 7, -30, 144])
def test_heading_change_shifts_columns(camera: CameraModel, k: int, interpolation: str) -> None:
    unfolder = Unfolder(camera, UnfoldParams(equalize=False, interpolation=interpolation))
    base = unfolder.unfold(_render(camera, 0.0)).astype(float)
    turned = unfolder.unfold(_render(camera, k * np.deg2rad(1.25))).astype(float)
    errors = {s: np.abs(turned - np.roll(base, -s, axis=1)).mean() for s in range(k - 2, k + 3)}
    assert min(errors, key=errors.__getitem__) == k
    assert errors[k] < 1.0
    assert np.abs(turned - np.roll(base, -k, axis=1)).max() <= 8
    assert min(errors[k - 1], errors[k + 1]) > 3.0 * errors[k]


def test_equals_full_image_prefilter_and_remap(camera: CameraModel) -> None:
    image = np.random.default_rng(0).integers(0, 256, (camera.height, camera.width), dtype=np.uint8)
    blurred = cv2.blur(image, (7, 7))
    nearest = Unfolder(camera, UnfoldParams(equalize=False))
    map_x, map_y = nearest.maps()
    reference = blurred[np.rint(map_y).astype(int), np.rint(map_x).astype(int)]
    np.testing.assert_array_equal(nearest.unfold(image), reference)
    bilinear = Unfolder(camera, UnfoldParams(equalize=False, interpolation="bilinear"))
    tilt = (np.deg2rad(2.0), np.deg2rad(-137.0))
    map_x, map_y = bilinear.maps(tilt)
    reference = cv2.remap(blurred, map_x, map_y, cv2.INTER_LINEAR)
    np.testing.assert_array_equal(bilinear.unfold(image, tilt), reference)
    # Equalisation is OpenCV's on the unfolded integer image.
    np.testing.assert_array_equal(
        Unfolder(camera).unfold(image), cv2.equalizeHist(nearest.unfold(image))
    )


@pytest.mark.parametrize("k", [3, 5, 9])
def test_nearest_prefilter_at_the_samples_equals_cv2_blur(camera: CameraModel, k: int) -> None:
    """The prefilter evaluated at the sampled pixels only (integral image) has cv2.blur's
    values, for noise, smooth images and uint8 extremes; float32 images take cv2.blur itself."""
    rng = np.random.default_rng(k)
    noise = rng.integers(0, 256, (camera.height, camera.width), dtype=np.uint8)
    smooth = cv2.GaussianBlur(noise, (0, 0), 2.0)
    extremes = np.where(noise > 127, 255, 0).astype(np.uint8)
    unfolder = Unfolder(camera, UnfoldParams(equalize=False, prefilter_size_px=k))
    map_x, map_y = unfolder.maps()
    rows, cols = np.rint(map_y).astype(int), np.rint(map_x).astype(int)
    for image in (noise, smooth, extremes):
        np.testing.assert_array_equal(unfolder.unfold(image), cv2.blur(image, (k, k))[rows, cols])
        as_float = image.astype(np.float32)
        np.testing.assert_allclose(
            unfolder.unfold_unequalized(as_float), cv2.blur(as_float, (k, k))[rows, cols]
        )


def test_box_mean_at_rounds_like_cv2_blur() -> None:
    rng = np.random.default_rng(5)
    image = rng.integers(0, 256, (40, 50), dtype=np.uint8)
    integral = cv2.integral(image, sdepth=cv2.CV_32S)
    for k in (3, 7):
        h = k // 2
        r = rng.integers(h, 40 - h, 500)
        c = rng.integers(h, 50 - h, 500)
        out = np.empty(500, np.uint8)
        box_mean_at(integral, (r - h) * 51 + (c - h), k, out)
        np.testing.assert_array_equal(out, cv2.blur(image, (k, k))[r, c])


def test_tilt_correction_restores_the_untilted_panorama(camera: CameraModel) -> None:
    alpha, beta = np.deg2rad(3.0), np.deg2rad(40.0)
    tilted_from_level = robot_from_tilted(alpha, beta).T
    level_image = _render(camera, 0.3)
    tilted_image = _render(camera, 0.3, tilted_from_level)
    unfolder = Unfolder(camera, UnfoldParams(equalize=False, interpolation="bilinear"))
    reference = unfolder.unfold(level_image).astype(float)
    corrected = unfolder.unfold(tilted_image, (alpha, beta)).astype(float)
    uncorrected = unfolder.unfold(tilted_image).astype(float)
    assert np.abs(corrected - reference).mean() < 1.0
    wrong_way = unfolder.unfold(tilted_image, (alpha, beta + np.pi)).astype(float)
    assert np.abs(uncorrected - reference).mean() > 5.0 * np.abs(corrected - reference).mean()
    assert np.abs(wrong_way - reference).mean() > np.abs(uncorrected - reference).mean()


def test_mapping_cache(camera: CameraModel) -> None:
    params = UnfoldParams(tilt_cache_size=2)
    a = Unfolder(camera, params)
    b = Unfolder(camera, params)
    assert a._untilted is b._untilted  # one mapping per (camera, params)
    m1 = a._mapping((0.01, 0.2))
    assert a._mapping((0.01 + 1e-7, 0.2)) is m1  # rounded key
    a._mapping((0.02, 0.2))
    a._mapping((0.03, 0.2))
    assert len(a._tilted) == 2 and a._mapping((0.01, 0.2)) is not m1  # bounded LRU evicted it
    assert a._mapping((0.0, 1.0)) is a._untilted


def test_works_with_the_true_lens_at_full_resolution() -> None:
    lens = robot_lens("full")
    out = Unfolder(lens).unfold(_render(lens, 0.0))
    assert out.shape == (48, 288) and out.dtype == np.uint8


def test_bad_images(camera: CameraModel) -> None:
    unfolder = Unfolder(camera)
    with pytest.raises(ImageFormatError, match=r"\(512, 640\) uint8.*shape \(512, 640, 3\)"):
        unfolder.unfold(np.zeros((512, 640, 3), np.uint8))
    with pytest.raises(ImageFormatError, match=r"shape \(1024, 1280\)"):
        unfolder.unfold(np.zeros((1024, 1280), np.uint8))
    with pytest.raises(ImageFormatError, match="dtype float64"):
        unfolder.unfold(np.zeros((512, 640)))
    with pytest.raises(ImageFormatError, match="dtype float32"):
        unfolder.unfold(np.zeros((512, 640), np.float32))  # float only for unfold_unequalized
    assert unfolder.unfold_unequalized(np.ones((512, 640), np.float32)).dtype == np.float32
    with pytest.raises(ImageFormatError, match="list"):
        unfolder.unfold([[0]])
    with pytest.raises(InputError, match="tilt"):
        unfolder.unfold(np.zeros((512, 640), np.uint8), (np.nan, 0.0))
    with pytest.raises(InputError, match="odd"):
        UnfoldParams(prefilter_size_px=6)
