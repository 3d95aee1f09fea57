"""Tests of the camera models (round trips, binning, masks, frames)."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.camera.model import (
    CameraModel,
    EquidistantFisheye,
    ScaramuzzaCamera,
    elevation_in_robot,
    fov_mask,
    horizon_mask,
    pixel_grid,
    project_rays_in_robot,
    rays_in_robot,
    rotation_from_rotvec,
    rotvec_from_rotation,
    usable_disc_diameter_px,
    vanishing_point_of_vertical,
)
from floorbot.errors import InputError


def _equidistant_like_scaramuzza(focal: float = 280.0, **kwargs: object) -> ScaramuzzaCamera:
    """A Scaramuzza model fitted (in closed form) to an equidistant lens."""
    theta = np.linspace(0.0, np.deg2rad(96.0), 500)
    target = np.where(theta > 0, theta / np.tan(np.maximum(theta, 1e-12)), 1.0)
    design = np.stack([theta**k for k in (0, 2, 3, 4, 5)], axis=1)
    b = np.linalg.lstsq(design, target, rcond=None)[0]
    poly = (
        b[0] * focal,
        0.0,
        *(b[i] / focal ** (k - 1) for i, k in zip(range(1, 5), (2, 3, 4, 5), strict=True)),
    )
    return ScaramuzzaCamera(poly=tuple(float(a) for a in poly), **kwargs)


CAMERAS = {
    "equidistant_full": EquidistantFisheye(),
    "equidistant_half": EquidistantFisheye().binned(),
    "equidistant_offcentre": EquidistantFisheye(centre_px=(645.3, 503.9)),
    "scaramuzza": _equidistant_like_scaramuzza(
        affine=(1.002, 0.0007, 0.0007),
        centre_px=(641.2, 509.8),
        camera_from_robot_rotvec=(0.002, -0.001, 0.01),
    ),
}


@pytest.mark.parametrize("name", list(CAMERAS))
def test_round_trip_over_whole_image_circle(name: str) -> None:
    camera = CAMERAS[name]
    assert isinstance(camera, CameraModel)
    pixels = pixel_grid(camera)[fov_mask(camera)]
    assert pixels.shape[0] > 0.9 * np.pi * (0.5 * camera.height * 0.88) ** 2
    back = camera.project(camera.unproject(pixels))
    assert np.abs(back - pixels).max() < 0.01


@pytest.mark.parametrize("name", list(CAMERAS))
def test_ray_round_trip_beyond_90_degrees(name: str) -> None:
    camera = CAMERAS[name]
    rng = np.random.default_rng(1)
    theta = rng.uniform(0.0, np.deg2rad(92.5), 2000)
    phi = rng.uniform(-np.pi, np.pi, 2000)
    rays = np.stack(
        [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=-1
    )
    back = camera.unproject(camera.project(rays * 3.0))
    np.testing.assert_allclose(back, rays, atol=1e-9)


def test_broadcast_over_leading_dims() -> None:
    camera = CAMERAS["scaramuzza"]
    rays = np.random.default_rng(2).normal(size=(4, 5, 3))
    rays[..., 2] = np.abs(rays[..., 2])
    pixels = camera.project(rays)
    assert pixels.shape == (4, 5, 2)
    np.testing.assert_allclose(pixels[2, 3], camera.project(rays[2, 3]))
    assert camera.unproject(pixels).shape == (4, 5, 3)


def test_equidistant_projection_is_r_equals_f_theta() -> None:
    camera = EquidistantFisheye(centre_px=(600.0, 500.0))
    theta = np.deg2rad(90.0)
    ray = np.array([np.sin(theta) * np.cos(0.3), np.sin(theta) * np.sin(0.3), np.cos(theta)])
    u, v = camera.project(ray)
    assert np.hypot(u - 600.0, v - 500.0) == pytest.approx(camera.focal_px_per_rad * theta)
    # u grows along camera x, v along camera y.
    assert camera.project(np.array([1.0, 0.0, 1.0]))[0] > 600.0
    assert camera.project(np.array([0.0, 1.0, 1.0]))[1] > 500.0


@pytest.mark.parametrize(
    "camera", [EquidistantFisheye(centre_px=(641.0, 509.0)), CAMERAS["scaramuzza"]]
)
def test_binning_keeps_rays_and_moves_centre_to_bin_centre(camera: CameraModel) -> None:
    half = camera.binned()
    assert (half.width, half.height) == (camera.width // 2, camera.height // 2)
    pixels_full = np.random.default_rng(3).uniform([300, 200], [980, 820], size=(100, 2))
    np.testing.assert_allclose(
        half.unproject((pixels_full - 0.5) / 2.0), camera.unproject(pixels_full), atol=1e-12
    )
    # A 2 x 2 bin of full-resolution pixels 0, 1 has its centre at full-resolution 0.5 -> 0.
    np.testing.assert_allclose(half.centre, (camera.centre - 0.5) / 2.0)


def test_default_lens_disc_sizes() -> None:
    full = EquidistantFisheye()
    # Sections 3.2.3.1 / 4.2.3: ~880 px at full and ~439 px at half resolution.
    assert usable_disc_diameter_px(full) == pytest.approx(880.0, abs=4.0)
    assert usable_disc_diameter_px(full.binned()) == pytest.approx(439.0, abs=2.0)
    # 185 deg field of view fits inside the image height.
    assert 2 * full.focal_px_per_rad * full.max_theta_rad < full.height


def test_extrinsic_rotation_and_frame_helpers() -> None:
    camera = EquidistantFisheye()
    misalignment = np.degrees(np.arccos(camera.camera_from_robot[2, 2]))
    assert misalignment == pytest.approx(0.16, abs=0.01)  # Section 4.2.1.3
    rays = np.random.default_rng(4).normal(size=(50, 3))
    rays /= np.linalg.norm(rays, axis=-1, keepdims=True)
    rays[:, 2] = np.abs(rays[:, 2])
    pixels = project_rays_in_robot(camera, rays)
    np.testing.assert_allclose(rays_in_robot(camera, pixels), rays, atol=1e-12)
    np.testing.assert_allclose(
        elevation_in_robot(camera, pixels), np.arcsin(rays[:, 2]), atol=1e-12
    )
    p_c = vanishing_point_of_vertical(camera)
    assert np.linalg.norm(p_c - camera.centre) == pytest.approx(
        camera.focal_px_per_rad * np.deg2rad(misalignment), rel=1e-3
    )


def test_horizon_mask_is_elevation_non_negative() -> None:
    camera = CAMERAS["scaramuzza"].binned()
    mask = horizon_mask(camera)
    el = elevation_in_robot(camera, pixel_grid(camera))
    assert np.all(el[mask] >= 0)
    assert np.all((el < 0) | ~fov_mask(camera) | mask)


def test_rotvec_round_trip() -> None:
    rv = np.random.default_rng(5).normal(size=(20, 3))
    mats = rotation_from_rotvec(rv)
    np.testing.assert_allclose(
        mats @ np.swapaxes(mats, -1, -2), np.broadcast_to(np.eye(3), mats.shape), atol=1e-12
    )
    for r, m in zip(rv, mats, strict=True):
        angle = np.linalg.norm(r)
        expected = r * (1 - 2 * np.pi / angle * np.round(angle / (2 * np.pi)))
        np.testing.assert_allclose(rotation_from_rotvec(rotvec_from_rotation(m)), m, atol=1e-10)
        if angle < np.pi:
            np.testing.assert_allclose(rotvec_from_rotation(m), expected, atol=1e-10)


def test_invalid_inputs() -> None:
    with pytest.raises(InputError, match="rays_in_camera"):
        EquidistantFisheye().project(np.zeros((3, 2)))
    with pytest.raises(InputError, match="pixels"):
        CAMERAS["scaramuzza"].unproject(np.zeros(3))
    with pytest.raises(InputError, match="a_0"):
        ScaramuzzaCamera(poly=(-100.0, 0.0, 0.001))
    with pytest.raises(InputError, match="monotonic"):
        _ = ScaramuzzaCamera(poly=(100.0, 0.0, 0.01)).max_rho_px
