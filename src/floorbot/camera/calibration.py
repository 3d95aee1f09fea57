"""Simulated camera calibration: Scaramuzza intrinsics and the extrinsic rotation (Section 3.2.3.2).

On the real robot the intrinsic parameters came from Scaramuzza's toolbox (checkerboard images,
reported reprojection error 0.10 px) and the camera-from-robot rotation from the dot-grid
cylinder (Sections 3.2.2.2, 3.2.3.2). We do the same in simulation: the "true" lens
(:class:`~floorbot.camera.model.EquidistantFisheye`) projects checkerboard corners and cylinder
dots with Gaussian pixel noise, and this module fits

1. the intrinsics of a :class:`~floorbot.camera.model.ScaramuzzaCamera` (degree-5 polynomial,
   affine ``c, d, e``, centre) from the checkerboards: the linear least-squares initialisation of
   Scaramuzza, Martinelli and Siegwart's toolbox [132] (cross-product elimination for the board
   poses, then a linear solve for the polynomial), followed by a ``scipy.optimize.least_squares``
   refinement of all intrinsics and board poses minimising the reprojection error;
2. the extrinsic rotation from the cylinder dots: their camera-frame bearings (through the fitted
   intrinsics) are aligned with their known robot-frame bearings. The dissertation used an
   eigensolver [78]; for known correspondences this is Wahba's problem, which we solve in closed
   form by SVD (Kabsch).

All later subsystems use the camera returned by :func:`calibrated_robot_camera`, never the
simulator's true lens, exactly as on the real robot.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache
from typing import Literal

import numpy as np
import scipy.optimize
from numpy.typing import NDArray

from floorbot.body import RobotGeometry
from floorbot.camera.model import (
    CameraModel,
    EquidistantFisheye,
    ScaramuzzaCamera,
    rotation_from_rotvec,
    rotvec_from_rotation,
)
from floorbot.errors import EstimationFailure, InputError


@dataclass(frozen=True)
class CheckerboardParams:
    """Simulated checkerboard views for the intrinsic calibration (our choice of layout)."""

    corners_x: int = 9  # inner corners along the board's x axis
    corners_y: int = 7
    square_m: float = 0.03
    n_views: int = 16
    distance_range_m: tuple[float, float] = (0.25, 0.40)  # camera to board centre
    max_centre_theta_rad: float = float(np.deg2rad(74.0))  # board centres off the optical axis
    max_corner_theta_rad: float = float(np.deg2rad(91.5))  # every corner inside the image disc
    max_board_tilt_rad: float = float(np.deg2rad(30.0))  # board normal vs. line of sight


@dataclass(frozen=True)
class CylinderParams:
    """The dot-grid calibration cylinder around the robot (Section 3.2.2.2; sizes our choice).

    The robot stands aligned at the cylinder's axis; dots sit on rings at heights above the floor
    ``first_row_height_m + i * row_spacing_m`` and every ``azimuth_step_rad``.
    """

    radius_m: float = 0.35
    n_rows: int = 9
    first_row_height_m: float = 0.07
    row_spacing_m: float = 0.04
    azimuth_step_rad: float = float(np.deg2rad(5.0))


@dataclass(frozen=True)
class CalibrationParams:
    """Parameters of :func:`simulate_and_calibrate`."""

    checkerboard: CheckerboardParams = field(default_factory=CheckerboardParams)
    cylinder: CylinderParams = field(default_factory=CylinderParams)
    pixel_noise_px: float = 0.1  # detection noise sigma per coordinate; real toolbox: 0.10 px error
    poly_degree: int = 5  # n in Equation (4.5)
    max_theta_rad: float = float(np.deg2rad(95.0))  # valid range of the fitted model


@dataclass(frozen=True)
class BoardView:
    """One checkerboard image: corner positions on the board (N, 2) m and in the image (N, 2) px."""

    points_in_board: NDArray[np.float64]
    pixels: NDArray[np.float64]


@dataclass(frozen=True)
class CalibrationResult:
    """Outcome of :func:`calibrate`.

    Attributes
    ----------
    camera : ScaramuzzaCamera
        Fitted intrinsics and extrinsic rotation.
    rms_reprojection_px, max_reprojection_px : float
        RMS and maximum of the Euclidean reprojection error of the checkerboard corners after
        refinement. With Gaussian noise of sigma per coordinate the RMS approaches sigma sqrt(2).
    mean_reprojection_px : float
        Mean Euclidean reprojection error (the figure Scaramuzza's toolbox reports).
    extrinsic_rms_rad : float
        RMS angle between the cylinder dots' fitted camera-frame bearings and their known
        robot-frame bearings rotated by the fitted extrinsic rotation.
    n_corners, n_dots : int
        Number of observations used.
    """

    camera: ScaramuzzaCamera
    rms_reprojection_px: float
    max_reprojection_px: float
    mean_reprojection_px: float
    extrinsic_rms_rad: float
    n_corners: int
    n_dots: int


# --- simulation -------------------------------------------------------------------------------
def _board_points(params: CheckerboardParams) -> NDArray[np.float64]:
    ix, iy = np.meshgrid(np.arange(params.corners_x), np.arange(params.corners_y))
    x = (ix.ravel() - (params.corners_x - 1) / 2.0) * params.square_m
    y = (iy.ravel() - (params.corners_y - 1) / 2.0) * params.square_m
    return np.stack([x, y], axis=-1)


def simulate_checkerboard_views(
    lens: EquidistantFisheye,
    params: CheckerboardParams,
    pixel_noise_px: float,
    rng: np.random.Generator,
) -> list[BoardView]:
    """Checkerboard corners seen by ``lens`` from random board poses, with Gaussian pixel noise.

    Board centres are spread from the optical axis to ``max_centre_theta_rad`` (stratified in
    the off-axis angle, random azimuth); each board faces the camera up to
    ``max_board_tilt_rad`` and is rotated at random about its normal. Poses with a corner beyond
    ``max_corner_theta_rad`` are redrawn.
    """
    pts = _board_points(params)
    pts3 = np.concatenate([pts, np.zeros((len(pts), 1))], axis=1)
    views: list[BoardView] = []
    for i in range(params.n_views):
        for _attempt in range(1000):
            theta = params.max_centre_theta_rad * (i + rng.uniform()) / params.n_views
            phi = rng.uniform(0.0, 2.0 * np.pi)
            direction = np.array(
                [np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)]
            )
            dist = rng.uniform(*params.distance_range_m)
            # Board z axis points away from the camera along the line of sight, then tilted.
            z_axis = direction
            helper = np.array([1.0, 0.0, 0.0]) if abs(z_axis[0]) < 0.9 else np.array([0, 1.0, 0])
            x_axis = np.cross(helper, z_axis)
            x_axis /= np.linalg.norm(x_axis)
            y_axis = np.cross(z_axis, x_axis)
            facing = np.stack([x_axis, y_axis, z_axis], axis=1)
            spin = rotation_from_rotvec(np.array([0.0, 0.0, rng.uniform(-np.pi, np.pi)]))
            tilt_axis = rng.normal(size=3)
            tilt_axis[2] = 0.0
            tilt_axis /= np.linalg.norm(tilt_axis)
            tilt = rotation_from_rotvec(tilt_axis * rng.uniform(0, params.max_board_tilt_rad))
            camera_from_board = facing @ tilt @ spin
            points_in_camera = pts3 @ camera_from_board.T + dist * direction
            th = np.arctan2(
                np.hypot(points_in_camera[:, 0], points_in_camera[:, 1]), points_in_camera[:, 2]
            )
            if th.max() <= params.max_corner_theta_rad:
                break
        else:  # pragma: no cover - the default parameters always succeed
            raise EstimationFailure(f"could not place checkerboard view {i} inside the image disc")
        pixels = lens.project(points_in_camera) + rng.normal(0.0, pixel_noise_px, (len(pts), 2))
        views.append(BoardView(points_in_board=pts.copy(), pixels=pixels))
    return views


def cylinder_dot_bearings_in_robot(
    params: CylinderParams, geometry: RobotGeometry | None = None
) -> NDArray[np.float64]:
    """Unit robot-frame bearings (N, 3) of the cylinder's dots, seen from the camera centre."""
    geometry = geometry or RobotGeometry()
    az = np.arange(0.0, 2.0 * np.pi - 1e-9, params.azimuth_step_rad)
    z = params.first_row_height_m + params.row_spacing_m * np.arange(params.n_rows)
    a, zz = np.meshgrid(az, z - geometry.camera_height_m)
    b = np.stack([params.radius_m * np.cos(a), params.radius_m * np.sin(a), zz], axis=-1)
    b = b.reshape(-1, 3)
    return b / np.linalg.norm(b, axis=-1, keepdims=True)


def simulate_cylinder_dots(
    lens: EquidistantFisheye,
    params: CylinderParams,
    pixel_noise_px: float,
    rng: np.random.Generator,
    geometry: RobotGeometry | None = None,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Cylinder dots inside the lens's field of view: robot bearings (N, 3), noisy pixels (N, 2)."""
    geometry = geometry or RobotGeometry()
    bearings = cylinder_dot_bearings_in_robot(params, geometry)
    in_camera = bearings @ lens.camera_from_robot.T
    theta = np.arccos(np.clip(in_camera[:, 2], -1.0, 1.0))
    keep = theta <= lens.max_theta_rad
    bearings = bearings[keep]
    pixels = lens.project(in_camera[keep]) + rng.normal(0.0, pixel_noise_px, (int(keep.sum()), 2))
    return bearings, pixels


# --- intrinsic calibration --------------------------------------------------------------------
def _project_poly(
    poly: NDArray[np.float64],
    affine: NDArray[np.float64],
    centre: NDArray[np.float64],
    points_in_camera: NDArray[np.float64],
) -> NDArray[np.float64]:
    """Scaramuzza projection by Newton's method from an equidistant start (used while fitting)."""
    x, y, z = points_in_camera[..., 0], points_in_camera[..., 1], points_in_camera[..., 2]
    r_xy = np.hypot(x, y)
    theta = np.arctan2(r_xy, z)
    ct, st = np.cos(theta), np.sin(theta)
    dpoly = np.polynomial.polynomial.polyder(poly)
    rho = poly[0] * theta
    for _ in range(8):
        h = rho * ct - np.polynomial.polynomial.polyval(rho, poly) * st
        dh = ct - np.polynomial.polynomial.polyval(rho, dpoly) * st
        rho = rho - h / np.where(np.abs(dh) > 1e-12, dh, 1e-12)
    scale = rho / np.maximum(r_xy, 1e-300)
    uv = np.stack([x * scale, y * scale], axis=-1)
    c, d, e = affine
    return (
        np.stack([c * uv[..., 0] + d * uv[..., 1], e * uv[..., 0] + uv[..., 1]], axis=-1) + centre
    )


def _linear_initialisation(
    views: list[BoardView], centre: NDArray[np.float64], degree: int
) -> tuple[NDArray[np.float64], list[NDArray[np.float64]], list[NDArray[np.float64]]]:
    """Scaramuzza's linear method: board poses (R, t) up to t_3, then polynomial and t_3.

    Returns ``(poly (degree + 1,), rotations [(3, 3)], translations [(3,)])`` with a_1 = 0.
    """
    partial = []  # per view: (r1, r2 as (3,) incl. r3x, t1, t2) for both sign options of r3
    for view in views:
        big_x, big_y = view.points_in_board[:, 0], view.points_in_board[:, 1]
        u, v = (view.pixels - centre).T
        m = np.stack([v * big_x, v * big_y, -u * big_x, -u * big_y, v, -u], axis=1)
        h = np.linalg.svd(m)[2][-1]
        r11, r12, r21, r22, t1, t2 = h
        # Sign: the rays (u, v) and the board points (x_cam, y_cam) must point the same way.
        if np.sum(u * (r11 * big_x + r12 * big_y + t1) + v * (r21 * big_x + r22 * big_y + t2)) < 0:
            r11, r12, r21, r22, t1, t2 = -h
        a_ = r11 * r12 + r21 * r22
        b_ = (r12**2 + r22**2) - (r11**2 + r21**2)
        r31_sq = (b_ + np.sqrt(b_**2 + 4.0 * a_**2)) / 2.0
        if r31_sq > 1e-12:
            r31 = np.sqrt(r31_sq)
            r32 = -a_ / r31
        else:
            r31, r32 = 0.0, np.sqrt(max(-b_, 0.0))
        options = []
        for sgn in (1.0, -1.0):
            r1 = np.array([r11, r21, sgn * r31])
            r2 = np.array([r12, r22, sgn * r32])
            scale = 1.0 / np.linalg.norm(r1)
            options.append((r1 * scale, r2 * scale, t1 * scale, t2 * scale))
        partial.append(options)

    def design(
        view: BoardView,
        option: tuple[NDArray[np.float64], NDArray[np.float64], float, float],
        n_views: int,
        index: int,
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        r1, r2, t1, t2 = option
        big_x, big_y = view.points_in_board[:, 0], view.points_in_board[:, 1]
        u, v = (view.pixels - centre).T
        rho = np.hypot(u, v) / rho_scale
        a = r1[1] * big_x + r2[1] * big_y + t2
        b = v * (r1[2] * big_x + r2[2] * big_y)
        c = r1[0] * big_x + r2[0] * big_y + t1
        d = u * (r1[2] * big_x + r2[2] * big_y)
        powers = [k for k in range(degree + 1) if k != 1]
        rows_a = np.stack([a * rho**k for k in powers], axis=1)
        rows_c = np.stack([c * rho**k for k in powers], axis=1)
        t3_a = np.zeros((len(u), n_views))
        t3_c = np.zeros((len(u), n_views))
        t3_a[:, index] = -v
        t3_c[:, index] = -u
        lhs = np.concatenate([np.hstack([rows_a, t3_a]), np.hstack([rows_c, t3_c])])
        return lhs, np.concatenate([b, d])

    rho_scale = float(np.max([np.abs(v.pixels - centre).max() for v in views]))
    chosen = []
    for view, options in zip(views, partial, strict=True):
        best = None
        for opt in options:
            lhs, rhs = design(view, opt, 1, 0)
            sol, *_ = np.linalg.lstsq(lhs, rhs, rcond=None)
            res = float(np.sum((lhs @ sol - rhs) ** 2))
            if sol[0] > 0 and sol[-1] > 0 and (best is None or res < best[0]):
                best = (res, opt)
        if best is None:
            raise EstimationFailure("linear calibration: no consistent pose for a board view")
        chosen.append(best[1])
    blocks = [
        design(view, opt, len(views), i)
        for i, (view, opt) in enumerate(zip(views, chosen, strict=True))
    ]
    lhs = np.concatenate([b[0] for b in blocks])
    rhs = np.concatenate([b[1] for b in blocks])
    sol, *_ = np.linalg.lstsq(lhs, rhs, rcond=None)
    n_poly = degree
    coeffs_scaled = np.insert(sol[:n_poly], 1, 0.0)
    poly = coeffs_scaled / rho_scale ** np.arange(degree + 1)
    rotations, translations = [], []
    for (r1, r2, t1, t2), t3 in zip(chosen, sol[n_poly:], strict=True):
        r2o = r2 - r1 * (r1 @ r2)  # re-orthonormalise
        r2o /= np.linalg.norm(r2o)
        rotations.append(np.stack([r1, r2o, np.cross(r1, r2o)], axis=1))
        translations.append(np.array([t1, t2, t3]))
    if not poly[0] > 0:
        raise EstimationFailure(f"linear calibration gave a_0 = {poly[0]:.3g} <= 0")
    return poly, rotations, translations


def calibrate_intrinsics(
    views: list[BoardView], width: int, height: int, params: CalibrationParams = CalibrationParams()
) -> tuple[ScaramuzzaCamera, NDArray[np.float64]]:
    """Fit the Scaramuzza intrinsics to checkerboard views.

    Linear initialisation with the centre at the image centre and ``c = 1, d = e = 0``, then a
    ``least_squares`` refinement of a_0, a_2..a_n, c, d, e, the centre and all board poses
    (a_1 stays 0, as in the toolbox). We fit ``d = e``: the antisymmetric part of the affine
    matrix is, to first order, a rotation of the image about the centre, which the board poses
    (and later the extrinsic rotation) absorb, so leaving it free makes the problem singular.

    Returns
    -------
    camera : ScaramuzzaCamera
        With identity extrinsic rotation.
    residuals : ndarray, (N, 2)
        Final reprojection residuals (pixels) of all corners.
    """
    if len(views) < 3:
        raise InputError("views", f"need at least 3 checkerboard views, got {len(views)}")
    degree = params.poly_degree
    centre0 = np.array([(width - 1) / 2.0, (height - 1) / 2.0])
    poly0, rotations, translations = _linear_initialisation(views, centre0, degree)
    rho_scale = 0.5 * float(max(width, height))
    powers = np.array([k for k in range(degree + 1) if k != 1])
    n_intr = len(powers) + 4
    n_views = len(views)
    x0 = np.concatenate(
        [
            poly0[powers] * rho_scale**powers / rho_scale,
            [1.0, 0.0],
            centre0,
            *[
                np.concatenate([rotvec_from_rotation(r), t])
                for r, t in zip(rotations, translations, strict=True)
            ],
        ]
    )
    board3 = np.concatenate(
        [np.concatenate([v.points_in_board, np.zeros((len(v.pixels), 1))], axis=1) for v in views]
    )
    observed = np.concatenate([v.pixels for v in views])
    view_of_point = np.repeat(np.arange(n_views), [len(v.pixels) for v in views])

    def unpack(
        x: NDArray[np.float64],
    ) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
        poly = np.zeros(degree + 1)
        poly[powers] = x[: len(powers)] * rho_scale / rho_scale**powers
        c, d = x[len(powers) : len(powers) + 2]
        return poly, np.array([c, d, d]), x[len(powers) + 2 : n_intr]

    def residuals(x: NDArray[np.float64]) -> NDArray[np.float64]:
        poly, affine, centre = unpack(x)
        poses = x[n_intr:].reshape(n_views, 6)
        rot = rotation_from_rotvec(poses[:, :3])[view_of_point]
        cam_pts = np.einsum("nij,nj->ni", rot, board3) + poses[view_of_point, 3:]
        return (_project_poly(poly, affine, centre, cam_pts) - observed).ravel()

    def jacobian(x: NDArray[np.float64]) -> NDArray[np.float64]:
        # Forward differences; each pose parameter is perturbed in all views at once, since a
        # view's residuals depend only on its own pose (17 evaluations instead of 6 n + 11).
        f0 = residuals(x)
        jac = np.zeros((f0.size, x.size))
        rows_of_view = np.repeat(view_of_point, 2)
        for k in range(n_intr):
            step = 1e-7 * max(1.0, abs(x[k]))
            xk = x.copy()
            xk[k] += step
            jac[:, k] = (residuals(xk) - f0) / step
        for k in range(6):
            cols = n_intr + 6 * np.arange(n_views) + k
            steps = 1e-7 * np.maximum(1.0, np.abs(x[cols]))
            xk = x.copy()
            xk[cols] += steps
            diff = residuals(xk) - f0
            jac[np.arange(f0.size), cols[rows_of_view]] = diff / steps[rows_of_view]
        return jac

    fit = scipy.optimize.least_squares(
        residuals, x0, jac=jacobian, method="lm", x_scale="jac", xtol=1e-9, ftol=1e-10
    )
    if not fit.success:  # pragma: no cover - scipy reports convergence on the simulated data
        raise EstimationFailure(f"intrinsic refinement did not converge: {fit.message}")
    poly, affine, centre = unpack(fit.x)
    camera = ScaramuzzaCamera(
        poly=tuple(float(a) for a in poly),
        affine=(float(affine[0]), float(affine[1]), float(affine[2])),
        centre_px=(float(centre[0]), float(centre[1])),
        width=width,
        height=height,
        max_theta_rad=params.max_theta_rad,
    )
    return camera, fit.fun.reshape(-1, 2)


def estimate_camera_from_robot(
    camera: CameraModel, bearings_in_robot: NDArray[np.float64], pixels: NDArray[np.float64]
) -> tuple[NDArray[np.float64], float]:
    """Extrinsic rotation from dots with known robot-frame bearings (Section 3.2.3.2).

    Solves ``min_C sum |unproject(pixel_k) - C b_k|^2`` over rotations C (Wahba's problem) by
    SVD. Returns ``(camera_from_robot (3, 3), rms angle in radians)``.
    """
    if bearings_in_robot.shape[0] < 3 or bearings_in_robot.shape != (pixels.shape[0], 3):
        raise InputError(
            "bearings_in_robot",
            f"need (N >= 3, 3) bearings matching pixels, got {bearings_in_robot.shape}",
        )
    in_camera = camera.unproject(pixels)
    u, _, vt = np.linalg.svd(bearings_in_robot.T @ in_camera)
    fix = np.diag([1.0, 1.0, np.linalg.det(vt.T @ u.T)])
    camera_from_robot = vt.T @ fix @ u.T
    predicted = bearings_in_robot @ camera_from_robot.T
    angles = np.arccos(np.clip(np.sum(predicted * in_camera, axis=-1), -1.0, 1.0))
    return camera_from_robot, float(np.sqrt(np.mean(angles**2)))


def calibrate(
    views: list[BoardView],
    dot_bearings_in_robot: NDArray[np.float64],
    dot_pixels: NDArray[np.float64],
    width: int,
    height: int,
    params: CalibrationParams = CalibrationParams(),
) -> CalibrationResult:
    """Full calibration: Scaramuzza intrinsics from checkerboards, then the extrinsic rotation.

    Parameters
    ----------
    views : list of BoardView
        Checkerboard observations (board coordinates in metres, pixels).
    dot_bearings_in_robot : ndarray, (N, 3)
        Known robot-frame bearings of the cylinder dots.
    dot_pixels : ndarray, (N, 2)
        Their detected pixel positions.
    width, height : int
        Image size.
    """
    camera, res = calibrate_intrinsics(views, width, height, params)
    camera_from_robot, ext_rms = estimate_camera_from_robot(
        camera, dot_bearings_in_robot, dot_pixels
    )
    rotvec = rotvec_from_rotation(camera_from_robot)
    camera = ScaramuzzaCamera(
        poly=camera.poly,
        affine=camera.affine,
        centre_px=camera.centre_px,
        width=width,
        height=height,
        camera_from_robot_rotvec=(float(rotvec[0]), float(rotvec[1]), float(rotvec[2])),
        max_theta_rad=camera.max_theta_rad,
    )
    err = np.hypot(res[:, 0], res[:, 1])
    return CalibrationResult(
        camera=camera,
        rms_reprojection_px=float(np.sqrt(np.mean(err**2))),
        max_reprojection_px=float(err.max()),
        mean_reprojection_px=float(err.mean()),
        extrinsic_rms_rad=ext_rms,
        n_corners=int(res.shape[0]),
        n_dots=int(dot_pixels.shape[0]),
    )


def simulate_and_calibrate(
    lens: EquidistantFisheye,
    rng: np.random.Generator,
    params: CalibrationParams = CalibrationParams(),
    geometry: RobotGeometry | None = None,
) -> CalibrationResult:
    """Simulate the checkerboard and cylinder images of ``lens`` and calibrate from them."""
    views = simulate_checkerboard_views(lens, params.checkerboard, params.pixel_noise_px, rng)
    bearings, pixels = simulate_cylinder_dots(
        lens, params.cylinder, params.pixel_noise_px, rng, geometry
    )
    return calibrate(views, bearings, pixels, lens.width, lens.height, params)


def robot_lens(resolution: Literal["full", "half"] = "half") -> EquidistantFisheye:
    """The simulator's true lens of the default robot camera at full or half resolution."""
    lens = EquidistantFisheye()
    if resolution == "full":
        return lens
    if resolution == "half":
        return lens.binned()
    raise InputError("resolution", f"expected 'full' or 'half', got {resolution!r}")


@lru_cache(maxsize=8)
def calibrated_robot_calibration(seed: int = 0) -> CalibrationResult:
    """Calibration of the default robot camera at full resolution (cached, deterministic)."""
    return simulate_and_calibrate(robot_lens("full"), np.random.default_rng(seed))


@lru_cache(maxsize=16)
def calibrated_robot_camera(
    resolution: Literal["full", "half"] = "half", seed: int = 0
) -> ScaramuzzaCamera:
    """The calibrated model of the default robot camera: what every later subsystem uses.

    The calibration runs at full resolution (as in Chapter 3); the half-resolution model is its
    exact 2 x 2-binned transform (Chapter 4 uses "the same intrinsic and extrinsic parameters").
    """
    camera = calibrated_robot_calibration(seed).camera
    if resolution == "full":
        return camera
    if resolution == "half":
        return camera.binned()
    raise InputError("resolution", f"expected 'full' or 'half', got {resolution!r}")
