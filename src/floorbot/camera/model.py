"""Camera models of the robot's upward-facing fisheye camera (Sections 2.2, 3.2.3.2, 4.2.1.3).

Conventions (used by every module of :mod:`floorbot.camera`):

* **Frames.** The camera frame has its z axis along the optical axis (pointing up), x towards the
  robot's forward direction and y towards the robot's left; it equals the robot frame up to the
  small extrinsic rotation ``camera_from_robot`` (``v_in_camera = camera_from_robot @
  v_in_robot``). Section 4.2.1.3 calls the inverse, ``robot_from_camera``, the extrinsic matrix R.
* **Pixels.** Image coordinates are ``(u, v) = (column, row)`` in pixels with integer values at
  pixel *centres* (the OpenCV convention, so ``cv2.remap`` maps are pixel coordinates). ``u``
  grows along camera x and ``v`` along camera y, as for an ordinary pinhole camera looking along
  +z; the upward image is therefore the mirror image of a top-down map view.
* **Binning.** The half-resolution mode (Section 3.2.2.2) averages 2 x 2 blocks: half-resolution
  pixel ``j`` covers full-resolution pixels ``2j`` and ``2j + 1``, so a full-resolution coordinate
  ``p`` becomes ``(p - 0.5) / 2``.
* **Arrays.** ``project`` and ``unproject`` broadcast over leading dimensions: rays ``(..., 3)``
  to pixels ``(..., 2)`` and back. Rays need not be unit vectors; ``unproject`` returns unit rays.

Two models share the :class:`CameraModel` protocol: :class:`EquidistantFisheye`, the true lens
of the simulator (r = f theta, Section 2.2), and :class:`ScaramuzzaCamera`, the polynomial model
of Scaramuzza, Martinelli and Siegwart (Equations (4.3)-(4.5)) that the robot's software uses after
calibration (:mod:`floorbot.camera.calibration`).
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from functools import cached_property
from typing import Protocol, runtime_checkable

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.errors import InputError

FULL_WIDTH_PX = 1280  # uEye UI-1246LE sensor, Section 2.2
FULL_HEIGHT_PX = 1024
# Focal length of the simulated equidistant lens, pixels per radian at full resolution: chosen so
# that the hemisphere above the horizon (90 deg off-axis) is a disc of ~880 px diameter at full
# resolution (Section 3.2.3.1) and ~439 px at half resolution (Section 4.2.3).
FULL_FOCAL_PX_PER_RAD = 280.0
# Default extrinsic misalignment (rotation vector, radians), our choice: the optical axis is off
# the robot's z axis by ~0.16 deg (Section 4.2.1.3), plus a small yaw of the sensor about it.
DEFAULT_CAMERA_FROM_ROBOT_ROTVEC = (0.0019, -0.0021, 0.0040)
_LOOKUP_SIZE = 4096  # entries of the theta -> rho table of ScaramuzzaCamera.project


def rotation_from_rotvec(rotvec: ArrayLike) -> NDArray[np.float64]:
    """Rotation matrices from rotation vectors (Rodrigues' formula), broadcasting.

    Parameters
    ----------
    rotvec : array_like, (..., 3)
        Axis times angle in radians.

    Returns
    -------
    ndarray, (..., 3, 3) float64
    """
    r = np.asarray(rotvec, dtype=np.float64)
    if r.shape[-1:] != (3,):
        raise InputError("rotvec", f"expected shape (..., 3), got {r.shape}")
    angle = np.linalg.norm(r, axis=-1)[..., None, None]
    k = np.zeros((*r.shape[:-1], 3, 3))
    k[..., 0, 1], k[..., 0, 2] = -r[..., 2], r[..., 1]
    k[..., 1, 0], k[..., 1, 2] = r[..., 2], -r[..., 0]
    k[..., 2, 0], k[..., 2, 1] = -r[..., 1], r[..., 0]
    small = angle < 1e-12
    safe = np.where(small, 1.0, angle)
    s = np.where(small, 1.0 - angle**2 / 6.0, np.sin(safe) / safe)
    c = np.where(small, 0.5 - angle**2 / 24.0, (1.0 - np.cos(safe)) / safe**2)
    return np.eye(3) + s * k + c * (k @ k)


def rotvec_from_rotation(matrix: ArrayLike) -> NDArray[np.float64]:
    """Rotation vector (3,) of a rotation matrix (3, 3), inverse of :func:`rotation_from_rotvec`."""
    m = np.asarray(matrix, dtype=np.float64)
    if m.shape != (3, 3):
        raise InputError("matrix", f"expected shape (3, 3), got {m.shape}")
    cos_angle = np.clip((np.trace(m) - 1.0) / 2.0, -1.0, 1.0)
    angle = float(np.arccos(cos_angle))
    axis_sin = np.array([m[2, 1] - m[1, 2], m[0, 2] - m[2, 0], m[1, 0] - m[0, 1]]) / 2.0
    if angle < 1e-6:
        return axis_sin
    if np.pi - angle < 1e-6:
        _, v = np.linalg.eigh((m + m.T) / 2.0)
        return v[:, -1] * angle
    return axis_sin * (angle / np.sin(angle))


def _check_last_dim(array: ArrayLike, n: int, name: str) -> NDArray[np.float64]:
    a = np.asarray(array, dtype=np.float64)
    if a.ndim < 1 or a.shape[-1] != n:
        raise InputError(name, f"expected shape (..., {n}), got {a.shape}")
    return a


def _pixel_grid(width: int, height: int) -> NDArray[np.float64]:
    """(height, width, 2) array of the (u, v) coordinates of every pixel centre."""
    u, v = np.meshgrid(np.arange(width, dtype=np.float64), np.arange(height, dtype=np.float64))
    return np.stack([u, v], axis=-1)


@runtime_checkable
class CameraModel(Protocol):
    """What every camera model provides (see the module docstring for the conventions)."""

    @property
    def width(self) -> int:
        """Image width in pixels."""
        ...

    @property
    def height(self) -> int:
        """Image height in pixels."""
        ...

    @property
    def camera_from_robot(self) -> NDArray[np.float64]:
        """(3, 3) extrinsic rotation: ``v_in_camera = camera_from_robot @ v_in_robot``."""
        ...

    @property
    def max_theta_rad(self) -> float:
        """Largest off-axis angle (from camera +z) for which the model is valid."""
        ...

    def project(self, rays_in_camera: ArrayLike) -> NDArray[np.float64]:
        """Pixels (..., 2) of the rays (..., 3) given in the camera frame."""
        ...

    def unproject(self, pixels: ArrayLike) -> NDArray[np.float64]:
        """Unit rays (..., 3) in the camera frame of the pixels (..., 2)."""
        ...


@dataclass(frozen=True)
class EquidistantFisheye:
    """The simulated "true" lens: equidistant projection r = f theta (Section 2.2).

    The Sunex DSL215 on a uEye UI-1246LE gives a ~185 deg field of view in equidistant projection
    at 1280 x 1024 pixels. The dissertation prints no focal length; we chose
    ``focal_px_per_rad`` so that the hemisphere above the horizon is a disc of ~880 px (full
    resolution, Section 3.2.3.1) or ~439 px (half resolution, Section 4.2.3) diameter.

    Parameters
    ----------
    width, height : int
        Image size in pixels.
    focal_px_per_rad : float
        f in r = f theta (pixels per radian off-axis).
    centre_px : (float, float) or None
        Principal point (u, v); ``None`` for the geometric image centre
        ``((width - 1) / 2, (height - 1) / 2)``.
    fov_rad : float
        Full field of view; pixels beyond ``fov_rad / 2`` off-axis receive no light.
    camera_from_robot_rotvec : (float, float, float)
        Extrinsic rotation as a rotation vector (radians).
    """

    width: int = FULL_WIDTH_PX
    height: int = FULL_HEIGHT_PX
    focal_px_per_rad: float = FULL_FOCAL_PX_PER_RAD
    centre_px: tuple[float, float] | None = None
    fov_rad: float = float(np.deg2rad(185.0))
    camera_from_robot_rotvec: tuple[float, float, float] = DEFAULT_CAMERA_FROM_ROBOT_ROTVEC

    def __post_init__(self) -> None:
        if self.width <= 0 or self.height <= 0:
            raise InputError(
                "EquidistantFisheye", f"size must be positive, got {self.width}x{self.height}"
            )
        if not self.focal_px_per_rad > 0:
            raise InputError(
                "EquidistantFisheye", "focal_px_per_rad must be > 0", "focal_px_per_rad"
            )
        if not 0 < self.fov_rad < 2 * np.pi:
            raise InputError("EquidistantFisheye", "fov_rad must be in (0, 2 pi)", "fov_rad")

    @property
    def centre(self) -> NDArray[np.float64]:
        """Principal point (2,) in pixels."""
        if self.centre_px is None:
            return np.array([(self.width - 1) / 2.0, (self.height - 1) / 2.0])
        return np.array(self.centre_px, dtype=np.float64)

    @property
    def max_theta_rad(self) -> float:
        """Half the field of view."""
        return self.fov_rad / 2.0

    @property
    def camera_from_robot(self) -> NDArray[np.float64]:
        """(3, 3) extrinsic rotation."""
        return rotation_from_rotvec(self.camera_from_robot_rotvec)

    def project(self, rays_in_camera: ArrayLike) -> NDArray[np.float64]:
        """Pixels of camera-frame rays: r = f theta along the ray's azimuth.

        Parameters
        ----------
        rays_in_camera : array_like, (..., 3)
            Ray directions (any length > 0) in the camera frame.

        Returns
        -------
        ndarray, (..., 2) float64
            (u, v) pixels; NaN for zero-length rays. Rays beyond ``max_theta_rad`` are projected
            by the same formula (outside the exposed disc).
        """
        rays = _check_last_dim(rays_in_camera, 3, "rays_in_camera")
        x, y, z = rays[..., 0], rays[..., 1], rays[..., 2]
        r_xy = np.hypot(x, y)
        theta = np.arctan2(r_xy, z)
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = np.where(
                r_xy > 0, self.focal_px_per_rad * theta / np.where(r_xy > 0, r_xy, 1.0), 0.0
            )
        scale = np.where(np.hypot(r_xy, z) > 0, scale, np.nan)
        return np.stack([x * scale, y * scale], axis=-1) + self.centre

    def unproject(self, pixels: ArrayLike) -> NDArray[np.float64]:
        """Unit camera-frame rays of pixels (inverse of :meth:`project`).

        Parameters
        ----------
        pixels : array_like, (..., 2)
            (u, v) pixel coordinates.

        Returns
        -------
        ndarray, (..., 3) float64
            Unit rays; theta = r / f may exceed ``max_theta_rad`` for pixels outside the disc.
        """
        p = _check_last_dim(pixels, 2, "pixels") - self.centre
        r = np.hypot(p[..., 0], p[..., 1])
        theta = r / self.focal_px_per_rad
        with np.errstate(invalid="ignore", divide="ignore"):
            s = np.where(
                r > 0, np.sin(theta) / np.where(r > 0, r, 1.0), 1.0 / self.focal_px_per_rad
            )
        return np.stack([p[..., 0] * s, p[..., 1] * s, np.cos(theta)], axis=-1)

    def binned(self) -> EquidistantFisheye:
        """The same lens in the 2 x 2-binned half-resolution mode (Section 3.2.2.2).

        The centre moves to the centre of its 2 x 2 bin: ``(c - 0.5) / 2``.
        """
        return replace(
            self,
            width=self.width // 2,
            height=self.height // 2,
            focal_px_per_rad=self.focal_px_per_rad / 2.0,
            centre_px=(float(self.centre[0] - 0.5) / 2.0, float(self.centre[1] - 0.5) / 2.0),
        )

    def fov_mask(self) -> NDArray[np.bool_]:
        """(height, width) bool: pixels that the lens exposes (theta <= fov / 2)."""
        return fov_mask(self)


@dataclass(frozen=True)
class ScaramuzzaCamera:
    """The omnidirectional camera model of Scaramuzza et al. (Equations (4.3)-(4.5)).

    A pixel (u', v') maps to the sensor-plane point (u, v) by the inverse of the affine transform
    of Equation (4.4), ``(u', v') = [[c, d], [e, 1]] (u, v) + (x'_c, y'_c)``; its camera-frame ray
    is ``(u, v, f(rho))`` with ``f(rho) = sum_k a_k rho^k`` (Equations (4.3), (4.5)) and
    ``rho = |(u, v)|``. With our frame convention (camera z up, along the optical axis) ``a_0 > 0``
    (Scaramuzza's toolbox uses the opposite sign); ``a_0`` is then the focal length in pixels per
    radian near the axis (Equation (4.26)). Unlike the toolbox, ``centre_px`` is (column, row).

    :meth:`project` inverts the polynomial with a dense precomputed lookup table of
    theta(rho) followed by Newton refinement, which is exact to ~1e-9 px over the valid range.

    Parameters
    ----------
    poly : tuple of float
        (a_0, a_1, ..., a_n); the toolbox and our calibration use n = 5 and a_1 = 0.
    affine : (float, float, float)
        (c, d, e) of Equation (4.4).
    centre_px : (float, float)
        (x'_c, y'_c) = image centre (u, v) in pixels.
    width, height : int
        Image size in pixels.
    camera_from_robot_rotvec : (float, float, float)
        Extrinsic rotation (rotation vector, radians), from the cylinder calibration
        (Section 3.2.3.2).
    max_theta_rad : float
        Largest off-axis angle handled by :meth:`project` (the model is fitted up to ~92.5 deg;
        we allow slight extrapolation to 95 deg).
    """

    poly: tuple[float, ...]
    affine: tuple[float, float, float] = (1.0, 0.0, 0.0)
    centre_px: tuple[float, float] = ((FULL_WIDTH_PX - 1) / 2.0, (FULL_HEIGHT_PX - 1) / 2.0)
    width: int = FULL_WIDTH_PX
    height: int = FULL_HEIGHT_PX
    camera_from_robot_rotvec: tuple[float, float, float] = (0.0, 0.0, 0.0)
    max_theta_rad: float = float(np.deg2rad(95.0))

    def __post_init__(self) -> None:
        if len(self.poly) < 2:
            raise InputError("ScaramuzzaCamera", "need at least a_0 and a_1", "poly")
        if not self.poly[0] > 0:
            raise InputError(
                "ScaramuzzaCamera", f"a_0 must be > 0 (camera z up), got {self.poly[0]}", "poly"
            )
        c, d, e = self.affine
        if abs(c - d * e) < 1e-9:
            raise InputError(
                "ScaramuzzaCamera", "affine matrix [[c, d], [e, 1]] is singular", "affine"
            )
        if not 0 < self.max_theta_rad < np.pi:
            raise InputError(
                "ScaramuzzaCamera", "max_theta_rad must be in (0, pi)", "max_theta_rad"
            )

    # --- derived quantities -----------------------------------------------------------------
    @property
    def camera_from_robot(self) -> NDArray[np.float64]:
        """(3, 3) extrinsic rotation."""
        return rotation_from_rotvec(self.camera_from_robot_rotvec)

    @property
    def centre(self) -> NDArray[np.float64]:
        """(2,) image centre (x'_c, y'_c) in pixels."""
        return np.array(self.centre_px, dtype=np.float64)

    @property
    def affine_matrix(self) -> NDArray[np.float64]:
        """(2, 2) matrix [[c, d], [e, 1]] of Equation (4.4)."""
        c, d, e = self.affine
        return np.array([[c, d], [e, 1.0]])

    def f(self, rho: ArrayLike) -> NDArray[np.float64]:
        """The polynomial f(rho) of Equation (4.5)."""
        return np.asarray(
            np.polynomial.polynomial.polyval(np.asarray(rho, dtype=np.float64), self.poly),
            dtype=np.float64,
        )

    def df(self, rho: ArrayLike) -> NDArray[np.float64]:
        """Derivative f'(rho)."""
        coeffs = np.polynomial.polynomial.polyder(np.asarray(self.poly))
        return np.asarray(
            np.polynomial.polynomial.polyval(np.asarray(rho, dtype=np.float64), coeffs),
            dtype=np.float64,
        )

    @cached_property
    def _inverse_lookup(self) -> tuple[NDArray[np.float64], NDArray[np.float64], float]:
        """Dense table theta -> rho over [0, max_theta_rad], plus rho at max_theta_rad."""
        # Walk rho outward until theta(rho) passes max_theta_rad; theta must increase monotonically.
        rho_guess = 1.2 * self.max_theta_rad * self.poly[0] * 2.0
        rho = np.linspace(0.0, rho_guess, _LOOKUP_SIZE * 2)
        theta = np.arctan2(rho, self.f(rho))
        beyond = np.nonzero(theta >= self.max_theta_rad)[0]
        end = int(beyond[0]) + 1 if beyond.size else rho.size
        rho, theta = rho[:end], theta[:end]
        if np.any(np.diff(theta) <= 0) or theta[-1] < self.max_theta_rad:
            raise InputError(
                "ScaramuzzaCamera",
                "theta(rho) is not monotonic up to max_theta_rad: not a valid lens",
                "poly",
            )
        rho_max = float(np.interp(self.max_theta_rad, theta, rho))
        rho_t = np.linspace(0.0, rho_max, _LOOKUP_SIZE)
        theta_t = np.arctan2(rho_t, self.f(rho_t))
        return theta_t, rho_t, rho_max

    @property
    def max_rho_px(self) -> float:
        """Sensor-plane radius rho at ``max_theta_rad``."""
        return self._inverse_lookup[2]

    def rho_from_theta(self, theta_rad: ArrayLike) -> NDArray[np.float64]:
        """Sensor-plane radius rho of rays at off-axis angle theta (inverse of Equation (4.3)).

        Lookup-table start, then three Newton steps on ``h(rho) = rho cos(theta) - f(rho)
        sin(theta)``. Angles beyond ``max_theta_rad`` are clamped to it.
        """
        theta = np.clip(np.asarray(theta_rad, dtype=np.float64), 0.0, self.max_theta_rad)
        theta_t, rho_t, _ = self._inverse_lookup
        rho = np.interp(theta, theta_t, rho_t)
        ct, st = np.cos(theta), np.sin(theta)
        for _ in range(3):
            h = rho * ct - self.f(rho) * st
            dh = ct - self.df(rho) * st
            rho = rho - h / dh
        return rho

    # --- projection -------------------------------------------------------------------------
    def project(self, rays_in_camera: ArrayLike) -> NDArray[np.float64]:
        """Pixels (..., 2) of camera-frame rays (..., 3), inverting Equations (4.3)-(4.4).

        Rays beyond ``max_theta_rad`` off-axis are projected onto the ``max_theta_rad`` circle
        (the model is not valid there); zero rays give NaN.
        """
        rays = _check_last_dim(rays_in_camera, 3, "rays_in_camera")
        x, y, z = rays[..., 0], rays[..., 1], rays[..., 2]
        r_xy = np.hypot(x, y)
        theta = np.arctan2(r_xy, z)
        rho = self.rho_from_theta(theta)
        with np.errstate(invalid="ignore", divide="ignore"):
            scale = np.where(r_xy > 0, rho / np.where(r_xy > 0, r_xy, 1.0), 0.0)
        scale = np.where(np.hypot(r_xy, z) > 0, scale, np.nan)
        uv = np.stack([x * scale, y * scale], axis=-1)
        return uv @ self.affine_matrix.T + self.centre

    def unproject(self, pixels: ArrayLike) -> NDArray[np.float64]:
        """Unit camera-frame rays (..., 3) of pixels (..., 2), Equations (4.3)-(4.5)."""
        p = _check_last_dim(pixels, 2, "pixels") - self.centre
        uv = p @ np.linalg.inv(self.affine_matrix).T
        rho = np.hypot(uv[..., 0], uv[..., 1])
        ray = np.concatenate([uv, self.f(rho)[..., None]], axis=-1)
        return ray / np.linalg.norm(ray, axis=-1, keepdims=True)

    def binned(self) -> ScaramuzzaCamera:
        """The model for the 2 x 2-binned half-resolution image (Section 3.2.2.2).

        Pixel coordinates become ``(p - 0.5) / 2``; with the affine matrix unchanged the sensor
        plane scales by 1/2, so ``f_half(rho) = f(2 rho) / 2`` and ``a_k -> a_k 2^(k-1)``.
        """
        poly = tuple(float(a * 2.0 ** (k - 1)) for k, a in enumerate(self.poly))
        return replace(
            self,
            poly=poly,
            centre_px=(float(self.centre[0] - 0.5) / 2.0, float(self.centre[1] - 0.5) / 2.0),
            width=self.width // 2,
            height=self.height // 2,
        )

    def fov_mask(self) -> NDArray[np.bool_]:
        """(height, width) bool: pixels whose ray lies within ``max_theta_rad`` of the axis."""
        return fov_mask(self)


# --- frame helpers ----------------------------------------------------------------------------
def rays_in_robot(camera: CameraModel, pixels: ArrayLike) -> NDArray[np.float64]:
    """Unit robot-frame rays (..., 3) of pixels (..., 2): ``robot_from_camera @ unproject``."""
    rays_in_camera = camera.unproject(pixels)
    return rays_in_camera @ camera.camera_from_robot  # (C^T r)^T = r^T C


def project_rays_in_robot(camera: CameraModel, rays_in_robot: ArrayLike) -> NDArray[np.float64]:
    """Pixels (..., 2) of robot-frame rays (..., 3): ``project(camera_from_robot @ rays)``."""
    rays = _check_last_dim(rays_in_robot, 3, "rays_in_robot")
    return camera.project(rays @ camera.camera_from_robot.T)


def elevation_in_robot(camera: CameraModel, pixels: ArrayLike) -> NDArray[np.float64]:
    """Elevation above the robot's horizontal plane (radians, (...,)) of the pixels' rays."""
    rays = rays_in_robot(camera, pixels)
    return np.arcsin(np.clip(rays[..., 2], -1.0, 1.0))


def vanishing_point_of_vertical(camera: CameraModel) -> NDArray[np.float64]:
    """p_c of Equation (4.2): the pixel (2,) of the robot's up axis for an untilted robot."""
    return project_rays_in_robot(camera, np.array([0.0, 0.0, 1.0]))


def fov_mask(camera: CameraModel) -> NDArray[np.bool_]:
    """(height, width) bool: pixels within ``camera.max_theta_rad`` of the optical axis."""
    rays = camera.unproject(_pixel_grid(camera.width, camera.height))
    theta = np.arccos(np.clip(rays[..., 2], -1.0, 1.0))
    return theta <= camera.max_theta_rad


def elevation_mask(
    camera: CameraModel, min_elevation_rad: float = 0.0, max_elevation_rad: float = np.pi / 2
) -> NDArray[np.bool_]:
    """(height, width) bool: pixels whose robot-frame ray has elevation in the closed interval.

    With the defaults this is the usable disc above the horizon (theta <= 90 deg in the robot
    frame), the area the feature methods and tilt estimation use (Sections 3.2.3.1, 4.2.1.2).
    """
    if min_elevation_rad > max_elevation_rad:
        raise InputError("elevation_mask", "min_elevation_rad must be <= max_elevation_rad")
    el = elevation_in_robot(camera, _pixel_grid(camera.width, camera.height))
    return (el >= min_elevation_rad) & (el <= max_elevation_rad) & fov_mask(camera)


def horizon_mask(camera: CameraModel) -> NDArray[np.bool_]:
    """(height, width) bool: pixels above the robot's horizon (elevation >= 0)."""
    return elevation_mask(camera, 0.0, np.pi / 2)


def usable_disc_diameter_px(camera: CameraModel) -> float:
    """Diameter (pixels) of the disc of equal area to :func:`horizon_mask` (~439 px at half res)."""
    return float(2.0 * np.sqrt(horizon_mask(camera).sum() / np.pi))


def mask_bounding_box(mask: NDArray[np.bool_]) -> tuple[int, int, int, int]:
    """Bounding box ``(row0, row1, col0, col1)`` (half-open) of the True pixels of a 2-D mask."""
    rows = np.nonzero(mask.any(axis=1))[0]
    cols = np.nonzero(mask.any(axis=0))[0]
    if rows.size == 0:
        raise InputError("mask", "mask has no True pixels")
    return int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1


def pixel_grid(camera: CameraModel) -> NDArray[np.float64]:
    """(height, width, 2) (u, v) coordinates of every pixel centre of the camera's image."""
    return _pixel_grid(camera.width, camera.height)
