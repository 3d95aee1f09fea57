"""Tests of the tilt statics (Eqs. 4.42/4.43, Table 4.1), tilt rotations, vanishing points."""

from __future__ import annotations

import numpy as np
import pytest

from floorbot.body import RobotGeometry
from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.camera.model import EquidistantFisheye, project_rays_in_robot
from floorbot.camera.tilt import (
    normal_in_tilted,
    predicted_vanishing_point,
    robot_from_tilted,
    tilt_from_normal_in_tilted,
    tilt_from_wheel_heights,
    vanishing_point,
    world_from_camera,
)
from floorbot.errors import InputError
from floorbot.geometry import Pose2D

# Table 4.1: h (mm), alpha_T main wheel (deg), alpha_T caster (deg); carpets give the range ends.
TABLE_4_1 = [
    (5.0, 1.38, 2.06),
    (10.1, 2.80, 4.15),
    (5.3, 1.47, 2.18),
    (4.4, 1.22, 1.81),
    (7.4, 2.05, 3.04),
]


@pytest.mark.parametrize(("h_mm", "alpha_main_deg", "alpha_caster_deg"), TABLE_4_1)
def test_table_4_1_is_reproduced(
    h_mm: float, alpha_main_deg: float, alpha_caster_deg: float
) -> None:
    h = h_mm / 1000.0
    geometry = RobotGeometry()
    alpha_l, beta_l = tilt_from_wheel_heights(h, 0.0, 0.0, geometry)
    alpha_r, beta_r = tilt_from_wheel_heights(0.0, h, 0.0, geometry)
    alpha_c, beta_c = tilt_from_wheel_heights(0.0, 0.0, h, geometry)
    assert np.degrees(alpha_l) == pytest.approx(alpha_main_deg, abs=0.03)
    assert np.degrees(alpha_r) == pytest.approx(alpha_main_deg, abs=0.03)
    assert np.degrees(alpha_c) == pytest.approx(alpha_caster_deg, abs=0.03)
    assert np.degrees(beta_l) == pytest.approx(-137.0, abs=1.0)  # left wheel: -137 deg
    assert np.degrees(beta_r) == pytest.approx(137.0, abs=1.0)  # right wheel: +137 deg
    assert np.degrees(beta_c) == pytest.approx(0.0, abs=1e-9)  # caster: forward tilt


def test_statics_vectorised_and_invariant_to_common_lift() -> None:
    rng = np.random.default_rng(0)
    heights = rng.uniform(0.0, 0.01, size=(3, 4, 5))
    alpha, beta = tilt_from_wheel_heights(*heights)
    assert alpha.shape == beta.shape == (4, 5)
    alpha2, beta2 = tilt_from_wheel_heights(*(heights + 0.02))
    np.testing.assert_allclose(alpha2, alpha, atol=1e-12)
    np.testing.assert_allclose(beta2, beta, atol=1e-12)
    a0, b0 = tilt_from_wheel_heights(0.003, 0.003, 0.003)
    assert float(a0) == 0.0 and float(b0) == 0.0


def test_statics_agree_with_the_plane_through_the_contact_points() -> None:
    """The floor normal seen from the chassis makes the contact heights n_R . p + const."""
    g = RobotGeometry()
    contacts = np.array(
        [
            [0.0, g.wheel_offset_m, 0.0],
            [0.0, -g.wheel_offset_m, 0.0],
            [-g.caster_offset_m, 0.0, 0.0],
        ]
    )
    rng = np.random.default_rng(1)
    for _ in range(20):
        alpha, beta = rng.uniform(0, 0.1), rng.uniform(-np.pi, np.pi)
        heights = contacts @ normal_in_tilted(alpha, beta)
        a, b = tilt_from_wheel_heights(*heights, geometry=g)
        assert float(a) == pytest.approx(alpha, abs=1e-12)
        assert float(b) == pytest.approx(beta, abs=1e-9)


def test_tilt_rotation_convention() -> None:
    alpha = np.deg2rad(3.0)
    # beta = 0: the chassis z axis leans forward (+x), beta = 90 deg: to the left (+y).
    z_fwd = robot_from_tilted(alpha, 0.0) @ np.array([0.0, 0.0, 1.0])
    np.testing.assert_allclose(z_fwd, [np.sin(alpha), 0.0, np.cos(alpha)], atol=1e-15)
    z_left = robot_from_tilted(alpha, np.pi / 2) @ np.array([0.0, 0.0, 1.0])
    np.testing.assert_allclose(z_left, [0.0, np.sin(alpha), np.cos(alpha)], atol=1e-15)
    # Equation (4.1): the floor normal in the tilted frame, and its inverse.
    rot = robot_from_tilted([0.01, 0.05], [1.0, -2.0])
    assert rot.shape == (2, 3, 3)
    n_r = np.einsum("nji,j->ni", rot, [0.0, 0.0, 1.0])  # R_{a,b} n = robot_from_tilted^T n
    np.testing.assert_allclose(n_r, normal_in_tilted([0.01, 0.05], [1.0, -2.0]), atol=1e-15)
    a, b = tilt_from_normal_in_tilted(n_r)
    np.testing.assert_allclose(a, [0.01, 0.05], atol=1e-12)
    np.testing.assert_allclose(b, [1.0, -2.0], atol=1e-9)
    np.testing.assert_allclose(
        rot @ np.swapaxes(rot, -1, -2), np.broadcast_to(np.eye(3), (2, 3, 3)), atol=1e-15
    )
    # Raising the caster (rear) tilts the robot forward: beta = 0.
    _, beta_c = tilt_from_wheel_heights(0.0, 0.0, 0.005)
    assert float(beta_c) == 0.0


def test_world_from_camera() -> None:
    camera = EquidistantFisheye(camera_from_robot_rotvec=(0.0, 0.0, 0.0))
    rot, pos = world_from_camera(Pose2D(1.0, 2.0, np.pi / 2), camera)
    np.testing.assert_allclose(rot @ [1.0, 0.0, 0.0], [0.0, 1.0, 0.0], atol=1e-15)  # x = heading
    np.testing.assert_allclose(pos, [1.0, 2.0, RobotGeometry().camera_height_m])
    rot, pos = world_from_camera(Pose2D(0.0, 0.0, 0.0), camera, np.deg2rad(2.0), 0.0)
    assert pos[0] == pytest.approx(RobotGeometry().camera_height_m * np.sin(np.deg2rad(2.0)))


def test_vertical_lines_meet_at_vanishing_point_and_tilt_shift_follows_eq_4_15() -> None:
    camera = calibrated_robot_camera("half")
    p_c = vanishing_point(camera)
    for alpha_deg, beta_deg in [(0.0, 0.0), (2.06, 0.0), (1.38, -137.0), (4.15, 90.0)]:
        alpha, beta = np.deg2rad(alpha_deg), np.deg2rad(beta_deg)
        p_n = vanishing_point(camera, alpha, beta)
        tilted_from_level = robot_from_tilted(alpha, beta).T
        for azimuth in np.deg2rad(np.arange(0.0, 360.0, 40.0)):
            z = np.geomspace(0.05, 50.0, 60)  # a vertical line 1.2 m away, up to 50 m
            points = np.stack(
                [1.2 * np.cos(azimuth) + 0 * z, 1.2 * np.sin(azimuth) + 0 * z, z], axis=-1
            )
            pixels = project_rays_in_robot(camera, points @ tilted_from_level.T)
            # The curve's extension (its far-end tangent) passes through the vanishing point.
            tangent = pixels[-1] - pixels[-2]
            normal = np.array([-tangent[1], tangent[0]]) / np.linalg.norm(tangent)
            assert abs((p_n - pixels[-1]) @ normal) < 0.01
            if alpha_deg == 0.0:  # untilted: nearly straight lines through p_c (Eq. 4.9)
                chord = pixels[-1] - pixels[0]
                chord_n = np.array([-chord[1], chord[0]]) / np.linalg.norm(chord)
                assert np.abs((pixels - p_c) @ chord_n).max() < 0.5
        # Equation (4.15) predicts the shift of the vanishing point for small tilts.
        shift_true = p_n - p_c
        shift_eq = predicted_vanishing_point(camera, alpha, beta) - camera.centre
        assert np.linalg.norm(shift_true - shift_eq) < 0.01 * max(np.linalg.norm(shift_true), 1.0)
        assert np.linalg.norm(shift_true) == pytest.approx(
            camera.poly[0] * alpha, rel=0.01, abs=1e-9
        )


def test_perfectly_aligned_camera_sees_straight_vertical_lines() -> None:
    camera = EquidistantFisheye(camera_from_robot_rotvec=(0.0, 0.0, 0.3))
    z = np.linspace(-0.05, 3.0, 40)
    points = np.stack([0.7 + 0 * z, -0.4 + 0 * z, z], axis=-1)
    pixels = project_rays_in_robot(camera, points)
    chord = pixels[-1] - pixels[0]
    chord_n = np.array([-chord[1], chord[0]]) / np.linalg.norm(chord)
    assert np.abs((pixels - vanishing_point(camera)) @ chord_n).max() < 1e-9


def test_bad_inputs() -> None:
    with pytest.raises(InputError, match="wheel heights"):
        tilt_from_wheel_heights(0.0, 0.0, 0.5)
    with pytest.raises(InputError, match="normal_in_tilted"):
        tilt_from_normal_in_tilted([0.0, 1.0])
