"""Tilt geometry: the statics model of Equations (4.42)/(4.43) and tilt rotations (Chapter 4).

Convention (Section 4.2, Figure 4.1). A tilt ``(alpha, beta)`` tilts the robot by the angle
``alpha >= 0`` *towards* the direction ``beta``, measured in the robot frame from x (forward)
towards y (left): ``beta = 0`` is a forward tilt (the robot's z axis leans forward, as when the
rear caster is raised), ``beta = pi / 2`` a leftward tilt. Equivalently, it is a rotation by
``+alpha`` about the horizontal axis ``w = (-sin beta, cos beta, 0)`` (Equation (4.27) and (4.29):
``beta = atan2(w_y, w_x) - pi / 2``), orthogonal to the tilt direction.

Two frames are involved:

* ``tilted``: the chassis frame of the tilted robot (the camera is mounted in it);
* ``robot``: the *level* robot frame with the same heading, z along the world's up axis.

:func:`robot_from_tilted` maps tilted-frame vectors to level-frame vectors; its transpose is the
``R_{alpha,beta}`` of Equation (4.1), under which the floor normal ``n = (0, 0, 1)`` appears in the
tilted frame as ``n_R = (-sin a cos b, -sin a sin b, cos a)``.

With the wheel contact points of Figure 4.19 fixed in the chassis frame, Equations (4.42) and (4.43)
are exact (not only small-angle): the world heights of the contact points are ``n_R . p + const``.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.body import RobotGeometry
from floorbot.camera.model import CameraModel, ScaramuzzaCamera, project_rays_in_robot
from floorbot.errors import InputError
from floorbot.geometry import Pose2D


def tilt_from_wheel_heights(
    left_m: ArrayLike,
    right_m: ArrayLike,
    caster_m: ArrayLike,
    geometry: RobotGeometry | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Tilt angle and direction from the heights of the three wheel contacts (Eqs. 4.42, 4.43).

    Parameters
    ----------
    left_m, right_m, caster_m : array_like
        Heights (metres, broadcastable) of the left and right main wheels' and the caster's
        contact points, e.g. the thickness of a spacer under one of them.
    geometry : RobotGeometry, optional
        Contact points at (0, +-r_w) and (-r_c, 0) (Figure 4.19).

    Returns
    -------
    alpha_rad, beta_rad : ndarray
        Tilt angle in [0, pi/2] and direction in [-pi, pi]; ``beta = 0`` where ``alpha = 0``.
        Raising the left/right wheel gives ``beta = -+137 deg``, the caster ``beta = 0``
        (Table 4.1).

    Raises
    ------
    InputError
        Height differences too large for the geometry (sin alpha > 1).
    """
    g = geometry or RobotGeometry()
    left, right, caster = np.broadcast_arrays(
        np.asarray(left_m, dtype=np.float64),
        np.asarray(right_m, dtype=np.float64),
        np.asarray(caster_m, dtype=np.float64),
    )
    h_r = right - left
    h_c = caster - left
    along_x = (2.0 * h_c - h_r) / (2.0 * g.caster_offset_m)  # = -n_x,R
    along_y = h_r / (2.0 * g.wheel_offset_m)  # = -n_y,R
    sin_alpha = np.hypot(along_x, along_y)
    if np.any(sin_alpha > 1.0):
        raise InputError(
            "wheel heights", "height differences exceed the wheel base (sin alpha > 1)"
        )
    alpha = np.arcsin(sin_alpha)
    beta = np.where(sin_alpha > 0, np.arctan2(along_y, along_x), 0.0)
    return alpha, beta


def normal_in_tilted(alpha_rad: ArrayLike, beta_rad: ArrayLike) -> NDArray[np.float64]:
    """The floor normal n_R (..., 3) in the tilted frame: inverse of Equation (4.1)."""
    a = np.asarray(alpha_rad, dtype=np.float64)
    b = np.asarray(beta_rad, dtype=np.float64)
    a, b = np.broadcast_arrays(a, b)
    return np.stack([-np.sin(a) * np.cos(b), -np.sin(a) * np.sin(b), np.cos(a)], axis=-1)


def tilt_from_normal_in_tilted(
    normal_in_tilted: ArrayLike,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Equation (4.1): ``alpha = arccos(n_z)``, ``beta = atan2(-n_y, -n_x)`` of n_R (..., 3)."""
    n = np.asarray(normal_in_tilted, dtype=np.float64)
    if n.ndim < 1 or n.shape[-1] != 3:
        raise InputError("normal_in_tilted", f"expected shape (..., 3), got {n.shape}")
    n = n / np.linalg.norm(n, axis=-1, keepdims=True)
    return np.arccos(np.clip(n[..., 2], -1.0, 1.0)), np.arctan2(-n[..., 1], -n[..., 0])


def robot_from_tilted(alpha_rad: ArrayLike, beta_rad: ArrayLike) -> NDArray[np.float64]:
    """Rotation (..., 3, 3) from the tilted chassis frame to the level robot frame.

    Rodrigues' rotation by ``alpha`` about ``w = (-sin beta, cos beta, 0)`` (Equation (4.11)).
    Its transpose is ``R_{alpha,beta}`` of Equation (4.1); ``robot_from_tilted @ e_z`` is the
    tilted z axis, ``(sin a cos b, sin a sin b, cos a)``.
    """
    a = np.asarray(alpha_rad, dtype=np.float64)
    b = np.asarray(beta_rad, dtype=np.float64)
    a, b = np.broadcast_arrays(a, b)
    wx, wy = -np.sin(b), np.cos(b)
    c, s = np.cos(a), np.sin(a)
    one_c = 1.0 - c
    out = np.empty((*a.shape, 3, 3))
    out[..., 0, 0] = c + wx * wx * one_c
    out[..., 0, 1] = wx * wy * one_c
    out[..., 0, 2] = wy * s
    out[..., 1, 0] = wy * wx * one_c
    out[..., 1, 1] = c + wy * wy * one_c
    out[..., 1, 2] = -wx * s
    out[..., 2, 0] = -wy * s
    out[..., 2, 1] = wx * s
    out[..., 2, 2] = c
    return out


def world_from_camera(
    pose: Pose2D,
    camera: CameraModel,
    alpha_rad: float = 0.0,
    beta_rad: float = 0.0,
    geometry: RobotGeometry | None = None,
    base_height_m: float = 0.0,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Camera orientation and position in the world for a pose and tilt.

    ``world_from_camera = Rz(theta) @ robot_from_tilted(alpha, beta) @ camera_from_robot.T``;
    the camera centre is at ``camera_height_m`` along the tilted z axis above the chassis origin
    (the floor point below the camera), which lies at ``(x, y, base_height_m)``. For wheel
    heights ``l, r`` the origin lies midway between the main-wheel contacts, so
    ``base_height_m = (l + r) / 2``.

    Returns
    -------
    rotation : ndarray, (3, 3)
        Maps camera-frame vectors to world-frame vectors.
    position : ndarray, (3,)
        Camera centre in the world (metres).
    """
    g = geometry or RobotGeometry()
    c, s = np.cos(pose.theta), np.sin(pose.theta)
    world_from_robot = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    world_from_tilted = world_from_robot @ robot_from_tilted(alpha_rad, beta_rad)
    rotation = world_from_tilted @ camera.camera_from_robot.T
    position = np.array([pose.x, pose.y, base_height_m]) + world_from_tilted @ np.array(
        [0.0, 0.0, g.camera_height_m]
    )
    return rotation, position


def vanishing_point(
    camera: CameraModel, alpha_rad: float = 0.0, beta_rad: float = 0.0
) -> NDArray[np.float64]:
    """Exact image position (2,) of the vertical elements' vanishing point for a tilt.

    ``P(R^-1 n_R)``: Equation (4.2) for a tilted robot (p_n); ``alpha = 0`` gives p_c.
    """
    return project_rays_in_robot(camera, normal_in_tilted(alpha_rad, beta_rad))


def predicted_vanishing_point(
    camera: ScaramuzzaCamera, alpha_rad: float, beta_rad: float
) -> NDArray[np.float64]:
    """Small-tilt prediction (2,) of the vanishing point, Equation (4.15).

    ``(u'_t, v'_t) = a_0 alpha (-c w_y + d w_x, -e w_y + w_x) + (x'_c, y'_c)`` with the tilt axis
    ``w`` expressed in the camera frame. Like the dissertation this ignores the extrinsic
    misalignment of the optical axis (~0.16 deg) in the base point, but it does rotate ``w`` into
    the camera frame.
    """
    w_robot = np.array([-np.sin(beta_rad), np.cos(beta_rad), 0.0])
    wx, wy, _ = camera.camera_from_robot @ w_robot
    c, d, e = camera.affine
    shift = camera.poly[0] * alpha_rad * np.array([-c * wy + d * wx, -e * wy + wx])
    return shift + camera.centre
