"""Tilt estimation from a single panoramic image (Chapter 4, Sections 4.2.1 and 4.2.2).

A tilted robot sees the environment's vertical elements (door frames, furniture edges, room
corners) converge at a vanishing point away from where they meet for an untilted robot. Two
methods turn this into the tilt angle α and tilt direction β:

* the **image-space method** (Section 4.2.1): every edge pixel k gives one linear equation
  ``s_k = A cos φ_k + B sin φ_k`` (Equation (4.19)) in the shift ``(A, B)`` of the approximate
  vanishing point ``p_a`` from its untilted location ``p_c`` (Equation (4.2)); the fit is made
  robust by RANSAC or by the reject-refit heuristic (Section 4.2.1.4) and the shift length
  ``l`` becomes ``α = l / a`` with a learned correction factor ``a`` (Equations (4.30)-(4.31));
* the **vector-consensus method** (Section 4.2.2): every edge pixel gives the normal ``m_k`` of
  the plane through its bearing and the element's 3-D orientation (Equation (4.37)); RANSAC on
  pixel pairs finds the common orientation ``o_C`` of the vertical elements (Equations
  (4.36)-(4.41)).

Conventions
-----------
Tilt ``(α, β)`` follows Equation (4.1): with ``n_R`` the world's up vector (the movement-plane
normal) in robot coordinates, ``α = arccos(n_z,R)`` and ``β = atan2(-n_y,R, -n_x,R)``; β = 0 is a
forward tilt (the robot's nose down, e.g. the caster raised), β = 90° a leftward tilt. Pixels are
``(u, v) = (column, row)`` as in :mod:`floorbot.camera.model`; ``g_x`` and ``g_y`` are the image
derivatives along ``u`` and ``v``. The ``camera`` argument is the *calibrated* model
(:func:`floorbot.camera.calibration.calibrated_robot_camera`), never the simulator's true lens.

No-estimate outcome
-------------------
Images without usable edges, edge sets that the prefilter rejects entirely, and degenerate
geometry (all gradient directions alike, every RANSAC sample degenerate) do not raise: the
estimators return a :class:`TiltEstimate` with ``ok == False``, ``alpha_rad is None`` and
``beta_rad is None``, ``confidence == 0`` and ``reason`` a :class:`TiltFailure` member (a ``str``
enum, so an evaluation can count failures by reason). Estimates are always finite. Malformed
*arguments* (wrong image shape or dtype, bad parameters) raise :class:`floorbot.errors.InputError`
or :class:`floorbot.errors.ImageFormatError`.

Confidence (beyond the dissertation)
------------------------------------
Section 4.6 asks for a confidence measure that detects failures caused by scenes whose vertical
elements are rare or drowned out by near-vertical ones (Figure 4.26). Every estimate carries

``support_fraction``
    the fraction of the prefiltered edge pixels (``F`` or ``E``) whose residual with respect to
    the *final* estimate is below a fixed, method-specific threshold
    (``TiltParams.confidence_threshold_px`` for the image-space residual of Equation (4.33),
    ``TiltParams.confidence_threshold_rad`` for the plane-orientation residual of Equation (4.40));
``sector_coverage``
    the fraction of ``TiltParams.confidence_sectors`` equal azimuth sectors around ``p_c`` that
    hold at least ``TiltParams.confidence_min_sector_pixels`` of these supporting pixels (vertical
    edges seen all around constrain the shift in every direction; a single cluster does not);

and ``confidence = support_fraction * sector_coverage`` in [0, 1]. The threshold is the same for
every variant, so confidences of different variants are comparable.
"""

from __future__ import annotations

import enum
import math
import statistics
from collections.abc import Sequence
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import Any, Literal

import cv2
import numpy as np
from numpy.typing import NDArray
from sklearn.base import BaseEstimator

from floorbot.camera.model import (
    CameraModel,
    ScaramuzzaCamera,
    elevation_mask,
    mask_bounding_box,
    vanishing_point_of_vertical,
)
from floorbot.camera.tilt import normal_in_tilted, tilt_from_normal_in_tilted, world_from_camera
from floorbot.errors import EstimationFailure, ImageFormatError, InputError
from floorbot.geometry import Pose2D
from floorbot.vision import _tilt_kernels as _k
from floorbot.vision.ransac import RansacResult, consensus_probability_stopping, ransac

__all__ = [
    "CosineShiftModel",
    "EdgePixels",
    "SyntheticPanel",
    "SyntheticScene",
    "TiltCorrection",
    "TiltEstimate",
    "TiltFailure",
    "TiltParams",
    "VerticalOrientationModel",
    "estimate_tilt_image_space",
    "estimate_tilt_vector_consensus",
    "extract_edge_pixels",
    "plane_normals",
    "random_synthetic_scene",
    "render_synthetic_scene",
    "tilt_error_rad",
]

ImageSpaceVariant = Literal["reject-refit", "ransac", "lsq"]
IMAGE_SPACE_VARIANTS: tuple[str, ...] = ("reject-refit", "ransac", "lsq")


# --------------------------------------------------------------------------------------------
# Parameters and results
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class TiltParams:
    """Parameters of both tilt-estimation methods (Sections 4.2.1, 4.2.2, Tables 4.2 and 4.3).

    The defaults are the dissertation's values; where Table 4.3 gives the best value of a
    parameter searched in Table 4.2, the default is that best value for the recommended variant
    (image-space reject-refit: ``I_min = 200``, ``Q = 0.8``); :meth:`table_4_3` returns the best
    parameters of every variant.

    Attributes
    ----------
    gradient_threshold : float
        I_min: edge pixels need ``g_x² + g_y² >= I_min²`` (Section 4.2.1.2), in the units of
        OpenCV's 3 x 3 Scharr operator on 8-bit images (a step of 1 grey level gives 16).
    min_elevation_rad, max_elevation_rad : float
        Pixels whose robot-frame bearing lies below the horizon or more than 45° above it are
        ignored (Section 4.2.1.2).
    max_edge_offset_px : float
        s_max: prefilter ``|s_k| <= s_max`` of the image-space method (Section 4.2.1.4).
    ransac_threshold_px : float
        δ_s,max of Equation (4.32) (Table 4.3, image-space RANSAC: 10 px).
    max_trials : int
        N_R, RANSAC iteration limit (both methods).
    stop_probability : float
        q_min of the termination rule ``q_n > q_min`` (Section 4.2.1.4).
    rejection_fraction : float
        Q of the reject-refit scheme, Equations (4.34)-(4.35).
    max_refit_rounds : int
        N_E, limit on reject-refit rounds.
    convergence_px : float
        Reject-refit stops once ``|l_n - l_(n-1)| < 0.1`` (pixels; Equation (4.20)).
    correction_px_per_rad : float or None
        The correction factor ``a`` of Equation (4.30), pixels of (affine-normalised) shift per
        radian of tilt. ``None`` uses the calibrated ``a_0`` (Equation (4.26), uncorrected). Fit
        it with :class:`TiltCorrection`.
    gradient_step_px : float
        Δ of Equation (4.37): ``u_k = P⁻¹(p_k + Δ g_k / |g_k|)``. The dissertation calls Δ "a
        small distance"; we shift by Δ pixels along the *unit* gradient.
    max_tilt_rad : float
        α_max of the vector-consensus prefilter, Equation (4.39) (Figures 4.16, 4.17: 7°).
    orientation_threshold_rad : float
        δ_o,max of Equation (4.40) as an angle: pixel k is in consensus with the orientation
        ``o`` when ``|m_k^T o| < sin(δ_o,max)`` for unit ``m_k`` and ``o`` (Table 4.3,
        uncorrected vector consensus: 5°).
    vector_correction : float or None
        The factor a' of Equation (4.45), ``α' = α / a'``; ``None`` for the uncorrected method.
    offset_model : {"shift", "tilt"}
        How the image-space method relates ``s_k`` to the tilt: ``"shift"`` is Equation (4.19)
        (a tilt shifts the image uniformly; the learned ``a`` absorbs the error); ``"tilt"`` (our
        first-order exact alternative) fits ``s_k = κ_k (A cos φ_k + B sin φ_k)`` with the
        per-pixel gain ``κ_k = (f(ρ_k) - ρ_k f'(ρ_k)) / a_0`` of the calibrated Scaramuzza
        polynomial, so that ``α = l / a_0`` needs no learned factor. Needs a
        :class:`~floorbot.camera.model.ScaramuzzaCamera`.
    plane_normal_mode : {"gradient", "tangent"}
        How the vector-consensus method computes ``m_k``: ``"gradient"`` is Equation (4.37);
        ``"tangent"`` is our exact alternative for non-conformal lenses (:func:`plane_normals`).
    min_edge_pixels : int
        Our choice: fewer prefiltered edge pixels than this give a "no estimate" result.
    confidence_threshold_px, confidence_threshold_rad : float
        Residual thresholds of the support fraction (module docstring; our choice).
    confidence_sectors : int
        Number of azimuth sectors around ``p_c`` for the sector coverage (our choice).
    confidence_min_sector_pixels : int
        Supporting pixels a sector needs to count as covered (our choice).
    """

    gradient_threshold: float = 200.0  # I_min, Table 4.3 (image space, reject-refit)
    min_elevation_rad: float = 0.0  # horizon, Section 4.2.1.2
    max_elevation_rad: float = math.radians(45.0)  # Section 4.2.1.2
    max_edge_offset_px: float = 40.0  # s_max, Section 4.2.1.4
    ransac_threshold_px: float = 10.0  # δ_s,max, Table 4.3 (image space, RANSAC)
    max_trials: int = 1000  # N_R, Section 4.2.1.4
    stop_probability: float = 0.9999  # q_min, Section 4.2.1.4
    rejection_fraction: float = 0.8  # Q, Table 4.3 (image space, reject-refit)
    max_refit_rounds: int = 15  # N_E, Section 4.2.1.4
    convergence_px: float = 0.1  # |l_n - l_(n-1)| < 0.1, Section 4.2.1.4
    correction_px_per_rad: float | None = None  # a, Equation (4.30); None: a_0 (Eq. 4.26)
    gradient_step_px: float = 0.01  # Δ, Section 4.2.2.1
    max_tilt_rad: float = math.radians(7.0)  # α_max, Figures 4.16-4.17
    orientation_threshold_rad: float = math.radians(5.0)  # δ_o,max, Table 4.3 (uncorrected)
    vector_correction: float | None = None  # a', Equation (4.45); None: uncorrected
    plane_normal_mode: Literal["gradient", "tangent"] = "gradient"  # Eq. (4.37); see plane_normals
    offset_model: Literal["shift", "tilt"] = "shift"  # Eq. (4.19); "tilt": per-pixel gain (ours)
    min_edge_pixels: int = 10  # our choice
    confidence_threshold_px: float = 2.0  # our choice
    confidence_threshold_rad: float = math.radians(1.0)  # our choice
    confidence_sectors: int = 12  # our choice
    confidence_min_sector_pixels: int = 5  # our choice

    def __post_init__(self) -> None:
        positive = (
            "gradient_threshold",
            "max_edge_offset_px",
            "ransac_threshold_px",
            "convergence_px",
            "gradient_step_px",
            "max_tilt_rad",
            "orientation_threshold_rad",
            "confidence_threshold_px",
            "confidence_threshold_rad",
        )
        for name in positive:
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0):
                raise InputError("TiltParams", f"must be a positive number, got {value!r}", name)
        for name in ("max_trials", "max_refit_rounds", "confidence_sectors"):
            value = getattr(self, name)
            if int(value) != value or value < 1:
                raise InputError("TiltParams", f"must be a positive integer, got {value!r}", name)
        if self.plane_normal_mode not in ("gradient", "tangent"):
            raise InputError(
                "TiltParams",
                f"expected 'gradient' or 'tangent', got {self.plane_normal_mode!r}",
                "plane_normal_mode",
            )
        if self.offset_model not in ("shift", "tilt"):
            raise InputError(
                "TiltParams",
                f"expected 'shift' or 'tilt', got {self.offset_model!r}",
                "offset_model",
            )
        if self.min_edge_pixels < 2:
            raise InputError("TiltParams", "must be >= 2", "min_edge_pixels")
        if self.confidence_min_sector_pixels < 1:
            raise InputError("TiltParams", "must be >= 1", "confidence_min_sector_pixels")
        if not 0.0 < self.stop_probability < 1.0:
            raise InputError("TiltParams", "must be in (0, 1)", "stop_probability")
        if not 0.0 < self.rejection_fraction < 1.0:
            raise InputError("TiltParams", "must be in (0, 1)", "rejection_fraction")
        if not -math.pi / 2 <= self.min_elevation_rad < self.max_elevation_rad <= math.pi / 2:
            raise InputError(
                "TiltParams",
                "need -pi/2 <= min_elevation_rad < max_elevation_rad <= pi/2",
                "max_elevation_rad",
            )
        for name in ("correction_px_per_rad", "vector_correction"):
            value = getattr(self, name)
            if value is not None and not (math.isfinite(value) and value > 0):
                raise InputError(
                    "TiltParams", f"must be None or a positive number, got {value!r}", name
                )

    @property
    def rejection_z(self) -> float:
        """``Φ⁻¹(1 - Q/2)`` of Equation (4.35)."""
        return statistics.NormalDist().inv_cdf(1.0 - self.rejection_fraction / 2.0)

    @classmethod
    def table_4_3(cls, method: str, variant: str) -> TiltParams:
        """The best parameters of Table 4.3 for one method and variant.

        Parameters
        ----------
        method : {"image-space", "vector-consensus"}
        variant : str
            ``"ransac"`` or ``"reject-refit"`` for the image-space method; ``"uncorrected"`` or
            ``"corrected"`` for the vector-consensus method. The correction factors themselves
            are learned (:class:`TiltCorrection`) and not part of the returned parameters.
        """
        presets: dict[tuple[str, str], dict[str, Any]] = {
            ("image-space", "ransac"): {"gradient_threshold": 150.0, "ransac_threshold_px": 10.0},
            ("image-space", "reject-refit"): {
                "gradient_threshold": 200.0,
                "rejection_fraction": 0.8,
            },
            ("image-space", "lsq"): {"gradient_threshold": 200.0},
            ("vector-consensus", "uncorrected"): {
                "gradient_threshold": 600.0,
                "orientation_threshold_rad": math.radians(5.0),
            },
            ("vector-consensus", "corrected"): {
                "gradient_threshold": 300.0,
                "orientation_threshold_rad": math.radians(2.0),
            },
        }
        try:
            return cls(**presets[(method, variant)])
        except KeyError:
            raise InputError(
                "TiltParams.table_4_3",
                f"no Table 4.3 entry for method {method!r}, variant {variant!r}",
            ) from None


class TiltFailure(enum.StrEnum):
    """Why an estimator produced no tilt estimate (``TiltEstimate.reason``)."""

    NO_EDGE_PIXELS = "no-edge-pixels"
    """Fewer than ``min_edge_pixels`` pixels pass the gradient-intensity threshold."""
    ALL_REJECTED = "all-rejected-by-prefilter"
    """Fewer than ``min_edge_pixels`` edge pixels survive the s_max / α_max prefilter."""
    DEGENERATE = "degenerate-geometry"
    """The remaining edge pixels do not determine the tilt (e.g. all gradients parallel)."""
    NO_RANSAC_MODEL = "no-ransac-model"
    """Every RANSAC sample was degenerate."""


@dataclass(frozen=True)
class EdgePixels:
    """Edge pixels of one image (Section 4.2.1.2).

    Attributes
    ----------
    u_px, v_px : (N,) float64
        Pixel coordinates (column, row).
    gx, gy : (N,) float64
        Scharr derivatives along u and v.
    n_masked : int
        Pixels inside the elevation band (before the gradient-intensity threshold).
    """

    u_px: NDArray[np.float64]
    v_px: NDArray[np.float64]
    gx: NDArray[np.float64]
    gy: NDArray[np.float64]
    n_masked: int

    def __post_init__(self) -> None:
        arrays = {"u_px": self.u_px, "v_px": self.v_px, "gx": self.gx, "gy": self.gy}
        n = np.shape(self.u_px)
        for name, a in arrays.items():
            if (
                not isinstance(a, np.ndarray)
                or a.ndim != 1
                or a.shape != n
                or a.dtype != np.float64
            ):
                raise InputError(
                    "EdgePixels",
                    f"expected (N,) float64 arrays of one length, got {np.shape(a)}",
                    name,
                )

    def __len__(self) -> int:
        return int(self.u_px.shape[0])

    @property
    def pixels(self) -> NDArray[np.float64]:
        """(N, 2) float64 pixel coordinates (u, v)."""
        return np.stack([self.u_px, self.v_px], axis=-1)

    @property
    def gradient_direction_rad(self) -> NDArray[np.float64]:
        """φ_k in [0, π) of Equation (4.16)."""
        flip = (self.gy < 0) | ((self.gy == 0) & (self.gx < 0))
        sign = np.where(flip, -1.0, 1.0)
        return np.arctan2(sign * self.gy, sign * self.gx)


@dataclass(frozen=True)
class TiltEstimate:
    """Result of a tilt estimator.

    Attributes
    ----------
    alpha_rad, beta_rad : float or None
        Tilt angle and direction (Equation (4.1)); ``None`` when there is no estimate.
    confidence : float
        ``support_fraction * sector_coverage`` in [0, 1] (module docstring); 0 without estimate.
    n_edge : int
        Edge pixels after the gradient-intensity threshold.
    n_inliers : int
        Pixels of the final fit (reject-refit: ``F_n``; RANSAC: the largest consensus set).
    reason : TiltFailure or None
        Why there is no estimate; ``None`` when there is one.
    method : str
        ``"image-space"`` or ``"vector-consensus"``.
    variant : str
        ``"reject-refit"``, ``"ransac"``, ``"lsq"`` (image space) or ``"ransac"`` (vector
        consensus).
    n_prefiltered : int
        |F| (image space) or |E| (vector consensus).
    shift_px : float or None
        Image space: the affine-normalised vanishing-point shift ``l / η`` (Equation (4.24)); the
        tilt angle is ``shift_px / a``. ``None`` for the vector-consensus method.
    alpha_uncorrected_rad : float or None
        The tilt angle before any correction factor (image space: ``shift_px / a_0``, Equation
        (4.26); vector consensus: Equation (4.1) on ``n_R,est``).
    normal_in_robot : tuple of float or None
        The estimated ``n_R,est`` (unit, after correction).
    support_fraction, sector_coverage : float
        The two factors of ``confidence``.
    n_trials : int
        RANSAC trials run (0 for the other variants); reject-refit: rounds run.
    """

    alpha_rad: float | None
    beta_rad: float | None
    confidence: float
    n_edge: int
    n_inliers: int
    reason: TiltFailure | None = None
    method: str = ""
    variant: str = ""
    n_prefiltered: int = 0
    shift_px: float | None = None
    alpha_uncorrected_rad: float | None = None
    normal_in_robot: tuple[float, float, float] | None = None
    support_fraction: float = 0.0
    sector_coverage: float = 0.0
    n_trials: int = 0

    @property
    def ok(self) -> bool:
        """Whether there is an estimate."""
        return self.alpha_rad is not None


def _failure(
    reason: TiltFailure,
    method: str,
    variant: str,
    n_edge: int,
    n_prefiltered: int = 0,
    n_trials: int = 0,
) -> TiltEstimate:
    return TiltEstimate(
        alpha_rad=None,
        beta_rad=None,
        confidence=0.0,
        n_edge=n_edge,
        n_inliers=0,
        reason=reason,
        method=method,
        variant=variant,
        n_prefiltered=n_prefiltered,
        n_trials=n_trials,
    )


# --------------------------------------------------------------------------------------------
# Tilt geometry (Equations (4.1), (4.44))
# --------------------------------------------------------------------------------------------
def _normal(alpha_rad: float, beta_rad: float) -> NDArray[np.float64]:
    """``n_R`` (3,) of a tilt (inverse of Equation (4.1)), via :mod:`floorbot.camera.tilt`."""
    return np.asarray(normal_in_tilted(alpha_rad, beta_rad), dtype=np.float64)


def _tilt(normal_in_robot: NDArray[np.float64]) -> tuple[float, float]:
    """``(α, β)`` of Equation (4.1) as floats; ``β = 0`` for ``α = 0``."""
    alpha, beta = tilt_from_normal_in_tilted(normal_in_robot)
    alpha_f = float(alpha)
    beta_f = float(beta) if math.hypot(normal_in_robot[0], normal_in_robot[1]) > 0 else 0.0
    return alpha_f, beta_f


def tilt_error_rad(
    alpha_true_rad: float, beta_true_rad: float, alpha_rad: float, beta_rad: float
) -> float:
    """The estimation-error angle ε of Equation (4.44) between true and estimated normals."""
    n_true = _normal(alpha_true_rad, beta_true_rad)
    n_est = _normal(alpha_rad, beta_rad)
    return math.acos(min(1.0, max(-1.0, float(n_true @ n_est))))


# --------------------------------------------------------------------------------------------
# Camera-dependent precomputation (Section 4.2.1.1)
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class _CameraGeometry:
    row0: int
    row1: int
    col0: int
    col1: int
    p_c: NDArray[np.float64]  # (2,) Equation (4.2)
    jacobian: NDArray[np.float64]  # (2, 2) d pixel / d (x, y) of the ray (x, y, 1) at the axis
    jacobian_inv: NDArray[np.float64]
    a0: float  # a_0 of Equation (4.26)
    robot_from_camera: NDArray[np.float64]  # R of Section 4.2.1.3
    n_masked: int
    band_index: NDArray[np.intp]  # flat row-major indices of the band pixels inside the box
    gain: NDArray[np.float64] | None  # per-pixel κ of offset_model="tilt" (Scaramuzza only)


@lru_cache(maxsize=16)
def _camera_geometry(
    camera: CameraModel, min_elevation_rad: float, max_elevation_rad: float
) -> _CameraGeometry:
    band = elevation_mask(camera, min_elevation_rad, max_elevation_rad)
    if not band.any():
        raise InputError(
            "camera", "no pixel of the camera lies in the elevation band of TiltParams"
        )
    r0, r1, c0, c1 = mask_bounding_box(band)
    # One pixel of margin so that the 3 x 3 Scharr kernel sees real neighbours at the box border.
    r0, c0 = max(0, r0 - 1), max(0, c0 - 1)
    r1, c1 = min(camera.height, r1 + 1), min(camera.width, c1 + 1)
    p_c = np.asarray(vanishing_point_of_vertical(camera), dtype=np.float64)
    eps = 1e-4
    rays = np.array([[eps, 0.0, 1.0], [-eps, 0.0, 1.0], [0.0, eps, 1.0], [0.0, -eps, 1.0]])
    px = np.asarray(camera.project(rays), dtype=np.float64)
    jac = np.stack([(px[0] - px[1]) / (2 * eps), (px[2] - px[3]) / (2 * eps)], axis=-1)
    if isinstance(camera, ScaramuzzaCamera):
        a0 = float(camera.poly[0])
    else:
        a0 = math.sqrt(abs(float(np.linalg.det(jac))))
    return _CameraGeometry(
        row0=r0,
        row1=r1,
        col0=c0,
        col1=c1,
        p_c=p_c,
        jacobian=jac,
        jacobian_inv=np.linalg.inv(jac),
        a0=a0,
        robot_from_camera=np.asarray(camera.camera_from_robot, dtype=np.float64).T.copy(),
        n_masked=int(np.count_nonzero(band)),
        band_index=np.flatnonzero(band[r0:r1, c0:c1]).astype(np.intp),
        gain=_offset_gain(camera, r0, r1, c0, c1, a0)
        if isinstance(camera, ScaramuzzaCamera)
        else None,
    )


def _offset_gain(
    camera: ScaramuzzaCamera, r0: int, r1: int, c0: int, c1: int, a0: float
) -> NDArray[np.float64]:
    """Per-pixel gain κ = (f(ρ) - ρ f'(ρ)) / a_0 over the box (``offset_model="tilt"``).

    To first order in α, a tilt moves the image of a vertical element at sensor radius ρ so that
    its tangent passes the image centre at the offset ``s = (f(ρ) - ρ f'(ρ)) α_⊥``, where
    ``α_⊥`` is the tilt component about the axis along the element's azimuth (derivation in
    ``docs/tilt.md``); near the axis this is ``a_0 α_⊥``, Equation (4.14). For an equidistant
    lens ``f - ρ f' = F (θ / sin θ)²``: 1.23 a_0 at 45° and 2.47 a_0 at 90° off-axis, which
    explains why the learned ``a`` of Equation (4.31) exceeds ``a_0`` (Section 4.2.4).
    """
    u, v = np.meshgrid(np.arange(c0, c1, dtype=np.float64), np.arange(r0, r1, dtype=np.float64))
    p = np.stack([u, v], axis=-1) - camera.centre
    sensor = p @ np.linalg.inv(camera.affine_matrix).T
    rho = np.hypot(sensor[..., 0], sensor[..., 1])
    return np.asarray((camera.f(rho) - rho * camera.df(rho)) / a0, dtype=np.float64)


_GEOMETRY_BY_ID: dict[tuple[int, float, float], tuple[CameraModel, _CameraGeometry]] = {}


def _geometry(camera: CameraModel, params: TiltParams) -> _CameraGeometry:
    """Cached :class:`_CameraGeometry`: first by object identity (hashing a camera model costs
    more than a whole tilt estimate), then by value."""
    key = (id(camera), params.min_elevation_rad, params.max_elevation_rad)
    hit = _GEOMETRY_BY_ID.get(key)
    if hit is not None and hit[0] is camera:
        return hit[1]
    try:
        geo = _camera_geometry(camera, params.min_elevation_rad, params.max_elevation_rad)  # type: ignore[arg-type]
    except TypeError:  # an unhashable camera model: cache by identity only
        geo = _camera_geometry.__wrapped__(
            camera, params.min_elevation_rad, params.max_elevation_rad
        )
    if len(_GEOMETRY_BY_ID) >= 16:
        _GEOMETRY_BY_ID.clear()
    _GEOMETRY_BY_ID[key] = (camera, geo)  # holding the camera keeps its id from being reused
    return geo


# --------------------------------------------------------------------------------------------
# Edge pixels (Section 4.2.1.2)
# --------------------------------------------------------------------------------------------
def _check_image(image: Any, camera: CameraModel) -> NDArray[np.uint8]:
    arr = np.asarray(image)
    if arr.dtype != np.uint8:
        raise ImageFormatError("image", f"expected dtype uint8, got {arr.dtype}")
    if arr.shape != (camera.height, camera.width):
        raise ImageFormatError(
            "image",
            f"expected a grey image of shape ({camera.height}, {camera.width}) for this camera, "
            f"got {arr.shape}",
        )
    return arr


def extract_edge_pixels(
    image: NDArray[np.uint8], camera: CameraModel, params: TiltParams = TiltParams()
) -> EdgePixels:
    """Edge pixels of a panoramic image (Section 4.2.1.2).

    OpenCV's Scharr operator (``cv2.Scharr``, 3 x 3) is applied to the bounding box of the pixels
    whose robot-frame bearing lies between ``params.min_elevation_rad`` (the horizon) and
    ``params.max_elevation_rad`` (45°) above the horizon (plus one pixel of margin); pixels
    outside that band and pixels with ``g_x² + g_y² < I_min²`` are discarded.

    Parameters
    ----------
    image : (H, W) uint8 ndarray
        Grey image of the size of ``camera``.
    camera : CameraModel
        The calibrated camera model.
    params : TiltParams
        Uses ``gradient_threshold``, ``min_elevation_rad`` and ``max_elevation_rad``.

    Returns
    -------
    EdgePixels
    """
    img = _check_image(image, camera)
    geo = _geometry(camera, params)
    roi = img[geo.row0 : geo.row1, geo.col0 : geo.col1]
    # 16-bit output is exact for 8-bit input (|g| <= 16 * 255) and faster than float.
    gx = np.asarray(cv2.Scharr(roi, cv2.CV_16S, 1, 0), dtype=np.int16)
    gy = np.asarray(cv2.Scharr(roi, cv2.CV_16S, 0, 1), dtype=np.int16)
    u, v, ex, ey = _k.select_edge_pixels(
        gx, gy, geo.band_index, float(params.gradient_threshold) ** 2, geo.row0, geo.col0
    )
    return EdgePixels(u_px=u, v_px=v, gx=ex, gy=ey, n_masked=geo.n_masked)


def _edges_for(
    image: NDArray[np.uint8] | EdgePixels, camera: CameraModel, params: TiltParams
) -> EdgePixels:
    if isinstance(image, EdgePixels):
        return image
    return extract_edge_pixels(image, camera, params)


# --------------------------------------------------------------------------------------------
# Confidence (Section 4.6, our design)
# --------------------------------------------------------------------------------------------
def _sector_coverage(du: NDArray[np.float64], dv: NDArray[np.float64], params: TiltParams) -> float:
    """Fraction of azimuth sectors around p_c holding enough supporting pixels."""
    if du.size == 0:
        return 0.0
    n = params.confidence_sectors
    az = np.arctan2(dv, du)
    idx = np.minimum(((az + math.pi) * (n / (2 * math.pi))).astype(np.intp), n - 1)
    counts = np.bincount(idx, minlength=n)
    return float(np.count_nonzero(counts >= params.confidence_min_sector_pixels)) / n


# --------------------------------------------------------------------------------------------
# Image-space method (Sections 4.2.1.3-4.2.1.4)
# --------------------------------------------------------------------------------------------
def _fit_cosine(
    c: NDArray[np.float64], s: NDArray[np.float64], y: NDArray[np.float64]
) -> tuple[float, float] | None:
    """Linear least squares of Equation (4.19): ``y = A c + B s``; ``None`` if degenerate.

    Solved through the 2 x 2 normal equations (the dissertation uses Eigen's QR; for two
    unknowns with unit-norm rows ``(cos φ, sin φ)`` both are well conditioned unless all φ_k are
    nearly equal, which we treat as degenerate).
    """
    scc = float(c @ c)
    sss = float(s @ s)
    scs = float(c @ s)
    det = scc * sss - scs * scs
    n = c.shape[0]
    # det / n² is the product of the eigenvalues of the mean scatter matrix; below 1e-6 the
    # gradient directions span less than ~0.1° in effect.
    if n < 2 or not det > 1e-6 * n * n:
        return None
    scy = float(c @ y)
    ssy = float(s @ y)
    return (sss * scy - scs * ssy) / det, (scc * ssy - scs * scy) / det


class CosineShiftModel:
    """RANSAC model of Equation (4.19) for the image-space method (Section 4.2.1.4).

    Data are one (N, 3) array of rows ``(cos φ_k, sin φ_k, s_k)``; a sample of two pixels gives
    ``(A, B)`` exactly, the residual is ``δ_k = A cos φ_k + B sin φ_k - s_k`` (Equations
    (4.32)-(4.33)), one matrix-vector product.
    """

    __slots__ = ("_coef", "a", "b")

    def __init__(self, a: float, b: float) -> None:
        self.a = a
        self.b = b
        self._coef = np.array([a, b, -1.0])

    @classmethod
    def from_estimate(cls, data: tuple[NDArray[np.float64], ...]) -> CosineShiftModel | None:
        """Fit ``(A, B)`` to two or more pixels; ``None`` for (nearly) parallel gradients."""
        rows = data[0]
        if rows.shape[0] == 2:
            (c0, s0, y0), (c1, s1, y1) = rows.tolist()
            det = c0 * s1 - c1 * s0  # sin(φ_j - φ_i)
            if abs(det) < 1e-3:
                return None
            return cls((s1 * y0 - s0 * y1) / det, (c0 * y1 - c1 * y0) / det)
        ab = _fit_cosine(rows[:, 0], rows[:, 1], rows[:, 2])
        return None if ab is None else cls(*ab)

    def residuals(self, data: tuple[NDArray[np.float64], ...]) -> NDArray[np.float64]:
        """δ_k of every pixel."""
        return np.asarray(data[0] @ self._coef, dtype=np.float64)


def _refine_cosine(
    model: CosineShiftModel, data: tuple[NDArray[np.float64], ...]
) -> CosineShiftModel | None:
    return CosineShiftModel.from_estimate(data) if data[0].shape[0] > 2 else None


def _image_space_tilt(
    a_shift: float, b_shift: float, geo: _CameraGeometry, a_factor: float
) -> tuple[float, float, float]:
    """(α, β, l/η) from the vanishing-point shift ``(A, B)`` (Equations (4.20)-(4.30)).

    Equation (4.22) reads ``(A, B) = a_0 M α (-w_y, w_x)`` with the affine matrix ``M`` of
    Equation (4.4); ``J = a_0 M`` is the camera's Jacobian at the axis (computed from the model,
    so any :class:`CameraModel` works). Hence ``t = J⁻¹ (A, B) = α (-w_y, w_x)``, ``l / η =
    a_0 |t|`` (Equation (4.24)) and, replacing a_0 by the correction factor ``a``,
    ``α = (l / η) / a`` (Equation (4.30)). For ``c = 1, d = e = 0`` this is exactly Equations
    (4.26)-(4.27). The tilt axis ``w`` goes to the robot frame by ``R`` (Equation (4.28)) and
    ``β = atan2(-w_R,x, w_R,y)`` (Equation (4.29)).
    """
    t = geo.jacobian_inv @ np.array([a_shift, b_shift])
    t_norm = float(np.hypot(t[0], t[1]))
    shift = geo.a0 * t_norm
    alpha = shift / a_factor
    if t_norm > 0:
        w_cam = np.array([t[1], -t[0], 0.0]) / t_norm  # (w_x, w_y) = (t_y, -t_x)
        w_r = geo.robot_from_camera @ w_cam
        beta = math.atan2(-float(w_r[0]), float(w_r[1]))
    else:
        beta = 0.0
    return alpha, beta, shift


def estimate_tilt_image_space(
    image: NDArray[np.uint8] | EdgePixels,
    camera: CameraModel,
    params: TiltParams = TiltParams(),
    variant: ImageSpaceVariant = "reject-refit",
    rng: np.random.Generator | None = None,
) -> TiltEstimate:
    """Estimate the tilt with the image-space method (Section 4.2.1).

    Steps: edge pixels (Section 4.2.1.2); gradient direction φ_k (Equation (4.16)) and edge
    offset ``s_k = (cos φ_k, sin φ_k) (p_k - p_c)`` (Equation (4.17)) with ``p_c`` of
    Equation (4.2); prefilter ``|s_k| <= s_max`` (the set F); the cosine fit of Equation (4.19)
    by one of three variants; tilt from the shift (Equations (4.20)-(4.30)).

    Variants
    --------
    ``"reject-refit"``
        Alternate least squares on ``F_n`` and rejection of ``|δ_k,n| > σ_δ,n Φ⁻¹(1 - Q/2)``
        (Equations (4.33)-(4.35), no sorting; ``σ_δ,n`` is the root mean square of ``δ_k,n``,
        i.e. the standard deviation for the assumed mean 0) until ``|l_n - l_(n-1)| < 0.1`` or
        N_E fits. Our choice where the text is silent: a rejection step that would leave fewer
        than ``min_edge_pixels`` pixels ends the iteration with the current fit.
    ``"ransac"``
        The shared :func:`floorbot.vision.ransac.ransac` on pixel pairs with threshold
        δ_s,max (Equation (4.32)), N_R trials and the ``q_n > q_min`` termination
        (:func:`~floorbot.vision.ransac.consensus_probability_stopping`, s = 2), then least
        squares on the largest consensus set.
    ``"lsq"``
        Plain least squares on F (Figure 4.11a; no rejection).

    Parameters
    ----------
    image : (H, W) uint8 ndarray or EdgePixels
        The camera image, or its edge pixels from :func:`extract_edge_pixels`.
    camera : CameraModel
        The calibrated camera model.
    params : TiltParams
    variant : {"reject-refit", "ransac", "lsq"}
    rng : numpy.random.Generator, optional
        Required for ``"ransac"``.

    Returns
    -------
    TiltEstimate
        ``ok == False`` with ``reason`` set when there is no estimate.
    """
    if variant not in IMAGE_SPACE_VARIANTS:
        raise InputError("variant", f"expected one of {IMAGE_SPACE_VARIANTS}, got {variant!r}")
    if variant == "ransac" and rng is None:
        raise InputError("rng", "the RANSAC variant needs a numpy.random.Generator")
    method = "image-space"
    edges = _edges_for(image, camera, params)
    geo = _geometry(camera, params)
    n_edge = len(edges)
    if n_edge < params.min_edge_pixels:
        return _failure(TiltFailure.NO_EDGE_PIXELS, method, variant, n_edge)

    # Equations (4.16)-(4.17) and the prefilter |s_k| <= s_max (Section 4.2.1.4).
    if params.offset_model == "tilt":
        if geo.gain is None:
            raise InputError(
                "TiltParams.offset_model", "'tilt' needs a ScaramuzzaCamera (the gain uses f(rho))"
            )
        gain = geo.gain[
            edges.v_px.astype(np.intp) - geo.row0, edges.u_px.astype(np.intp) - geo.col0
        ]
    else:
        gain = np.ones(n_edge)
    c_f, s_f, y_f, du_f, dv_f = _k.edge_offsets(
        edges.u_px,
        edges.v_px,
        edges.gx,
        edges.gy,
        float(geo.p_c[0]),
        float(geo.p_c[1]),
        params.max_edge_offset_px,
        gain,
    )
    n_f = int(c_f.shape[0])
    if n_f < params.min_edge_pixels:
        return _failure(TiltFailure.ALL_REJECTED, method, variant, n_edge, n_f)

    n_trials = 0
    if variant == "lsq":
        ab = _fit_cosine(c_f, s_f, y_f)
        if ab is None:
            return _failure(TiltFailure.DEGENERATE, method, variant, n_edge, n_f)
        n_inliers = n_f
    elif variant == "reject-refit":
        ok, a_fit, b_fit, n_inliers, n_trials = _k.reject_refit(
            c_f,
            s_f,
            y_f,
            params.rejection_z,
            params.max_refit_rounds,
            params.convergence_px,
            params.min_edge_pixels,
        )
        if not ok:
            return _failure(TiltFailure.DEGENERATE, method, variant, n_edge, n_f)
        ab = (float(a_fit), float(b_fit))
    else:
        assert rng is not None
        result: RansacResult = ransac(
            (np.stack([c_f, s_f, y_f], axis=-1),),
            CosineShiftModel,
            2,
            params.ransac_threshold_px,
            max_trials=params.max_trials,
            rng=rng,
            refine=_refine_cosine,
            stopping_rule=consensus_probability_stopping(params.stop_probability, 2),
        )
        n_trials = result.n_trials
        if result.model is None:
            return _failure(TiltFailure.NO_RANSAC_MODEL, method, variant, n_edge, n_f, n_trials)
        ab = (float(result.model.a), float(result.model.b))
        n_inliers = result.n_inliers

    a_factor = params.correction_px_per_rad if params.correction_px_per_rad is not None else geo.a0
    alpha, beta, shift = _image_space_tilt(ab[0], ab[1], geo, a_factor)
    resid = np.abs(ab[0] * c_f + ab[1] * s_f - y_f)
    support = resid < params.confidence_threshold_px
    support_fraction = float(np.count_nonzero(support)) / n_f
    coverage = _sector_coverage(du_f[support], dv_f[support], params)
    return TiltEstimate(
        alpha_rad=alpha,
        beta_rad=beta,
        confidence=support_fraction * coverage,
        n_edge=n_edge,
        n_inliers=int(n_inliers),
        method=method,
        variant=variant,
        n_prefiltered=n_f,
        shift_px=shift,
        alpha_uncorrected_rad=shift / geo.a0,
        normal_in_robot=tuple(float(x) for x in _normal(alpha, beta)),  # type: ignore[arg-type]
        support_fraction=support_fraction,
        sector_coverage=coverage,
        n_trials=n_trials,
    )


# --------------------------------------------------------------------------------------------
# Vector-consensus method (Section 4.2.2)
# --------------------------------------------------------------------------------------------
def _orientation_lstsq(m: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """Least squares of ``m_k^T o = 0`` plus ``(1, 1, 1) o = 1`` by SVD (Section 4.2.2.1)."""
    a = np.vstack([m, np.ones((1, 3))])
    b = np.zeros(a.shape[0])
    b[-1] = 1.0
    sol, _, rank, _ = np.linalg.lstsq(a, b, rcond=None)
    norm = float(np.linalg.norm(sol))
    if rank < 3 or not (math.isfinite(norm) and norm > 0):
        return None
    return np.asarray(sol / norm, dtype=np.float64)


class VerticalOrientationModel:
    """RANSAC model of Equations (4.36) and (4.40) for the vector-consensus method.

    Data are the unit plane normals ``m_k`` (N, 3) in the camera frame. Two pixels give the
    orientation ``o = m_i × m_j`` (Equation (4.36)); more give the least-squares orientation of
    Section 4.2.2.1. The residual is ``m_k^T o`` for unit ``m_k`` and ``o``: the sine of the
    angle between ``o`` and the plane of pixel k.
    """

    __slots__ = ("o",)

    def __init__(self, o: NDArray[np.float64]) -> None:
        self.o = o

    @classmethod
    def from_estimate(
        cls, data: tuple[NDArray[np.float64], ...]
    ) -> VerticalOrientationModel | None:
        """Orientation from two (cross product) or more (least squares) normals."""
        m = data[0]
        if m.shape[0] == 2:
            (x0, y0, z0), (x1, y1, z1) = m.tolist()
            ox, oy, oz = y0 * z1 - z0 * y1, z0 * x1 - x0 * z1, x0 * y1 - y0 * x1
            norm = math.sqrt(ox * ox + oy * oy + oz * oz)
            if not norm > 1e-9:
                return None
            return cls(np.array([ox / norm, oy / norm, oz / norm]))
        o_ls = _orientation_lstsq(m)
        return None if o_ls is None else cls(o_ls)

    def residuals(self, data: tuple[NDArray[np.float64], ...]) -> NDArray[np.float64]:
        """``m_k^T o`` of every pixel."""
        return np.asarray(data[0] @ self.o, dtype=np.float64)


def _refine_orientation(
    model: VerticalOrientationModel, data: tuple[NDArray[np.float64], ...]
) -> VerticalOrientationModel | None:
    return VerticalOrientationModel.from_estimate(data) if data[0].shape[0] > 2 else None


def plane_normals(
    edges: EdgePixels,
    camera: CameraModel,
    gradient_step_px: float = 0.01,
    mode: Literal["gradient", "tangent"] = "gradient",
) -> NDArray[np.float64]:
    """Unit normals ``m_k`` (N, 3), camera frame, of the planes through the camera centre that
    contain each edge pixel's environment element (Section 4.2.2.1).

    ``mode="gradient"`` is Equation (4.37): ``v_k = P⁻¹(p_k)``, ``u_k = P⁻¹(p_k + Δ g_k / |g_k|)``
    and ``m_k ∥ v_k × (u_k × v_k) = u_k - v_k (v_k^T u_k)`` for unit ``v_k``. This assumes that
    ``P⁻¹`` maps the image direction orthogonal to the edge to the sphere direction orthogonal
    to the element, i.e. that the lens is locally *conformal*. A fisheye is not (an equidistant
    lens stretches the tangential direction by ``θ / sin θ`` relative to the radial one), so for
    edges that are not radial -- those of a tilted robot -- ``m_k`` is rotated by an amount that
    grows with the tilt and the tilt angle comes out too large (our explanation of the factor
    ``a' ≈ 1.8`` of Section 4.2.4).

    ``mode="tangent"`` (our alternative) steps along the edge instead: ``t_k = (-g_y, g_x) /
    |g|``, ``u_k = P⁻¹(p_k + Δ t_k)`` and ``m_k ∥ v_k × u_k``. Both ``v_k`` and ``u_k`` are
    bearings of points on the element's image, so the plane is exact for any central camera.
    """
    if mode not in ("gradient", "tangent"):
        raise InputError("mode", f"expected 'gradient' or 'tangent', got {mode!r}")
    if isinstance(camera, ScaramuzzaCamera):  # fused kernel, same formulas as camera.unproject
        minv = np.linalg.inv(camera.affine_matrix)
        return np.asarray(
            _k.scaramuzza_plane_normals(
                edges.u_px,
                edges.v_px,
                edges.gx,
                edges.gy,
                np.asarray(minv, dtype=np.float64),
                np.asarray(camera.centre, dtype=np.float64),
                np.asarray(camera.poly, dtype=np.float64),
                float(gradient_step_px),
                mode == "tangent",
            )
        )
    p = edges.pixels
    g = np.stack([edges.gx, edges.gy], axis=-1)
    g = g / np.linalg.norm(g, axis=-1, keepdims=True)
    v = np.asarray(camera.unproject(p), dtype=np.float64)
    if mode == "gradient":
        u = np.asarray(camera.unproject(p + gradient_step_px * g), dtype=np.float64)
        m = u - v * np.sum(v * u, axis=-1, keepdims=True)
    elif mode == "tangent":
        t = np.stack([-g[:, 1], g[:, 0]], axis=-1)
        u = np.asarray(camera.unproject(p + gradient_step_px * t), dtype=np.float64)
        m = np.cross(v, u)
    norm = np.linalg.norm(m, axis=-1, keepdims=True)
    return np.asarray(m / np.where(norm > 0, norm, 1.0), dtype=np.float64)


def estimate_tilt_vector_consensus(
    image: NDArray[np.uint8] | EdgePixels,
    camera: CameraModel,
    params: TiltParams | None = None,
    rng: np.random.Generator | None = None,
) -> TiltEstimate:
    """Estimate the tilt with the vector-consensus method (Section 4.2.2).

    Steps: edge pixels (Section 4.2.1.2); plane normals ``m_k`` (Equation (4.37)); prefilter
    ``|arcsin(n^T R m_k)| <= α_max`` (Equation (4.39), the set E); RANSAC on pixel pairs with
    ``|m_k^T o| < sin δ_o,max`` (Equations (4.36), (4.40)) using the shared
    :func:`floorbot.vision.ransac.ransac` with the ``q_n > q_min`` termination; least-squares
    orientation with the ``(1, 1, 1)^T o_C = 1`` constraint on the largest consensus set
    (Section 4.2.2.1); ``n_R,est = R o_C / |o_C|`` (Equation (4.41)), flipped if ``α > 90°``;
    ``(α, β)`` by Equation (4.1); ``α' = α / a'`` if ``params.vector_correction`` is set
    (Equation (4.45)).

    Parameters
    ----------
    image : (H, W) uint8 ndarray or EdgePixels
    camera : CameraModel
        The calibrated camera model.
    params : TiltParams, optional
        Defaults to Table 4.3's best uncorrected parameters (I_min = 600, δ_o,max = 5°).
    rng : numpy.random.Generator
        Source of the RANSAC samples (required).

    Returns
    -------
    TiltEstimate
    """
    if rng is None:
        raise InputError("rng", "the vector-consensus method needs a numpy.random.Generator")
    if params is None:
        params = TiltParams.table_4_3("vector-consensus", "uncorrected")
    method, variant = "vector-consensus", "ransac"
    edges = _edges_for(image, camera, params)
    geo = _geometry(camera, params)
    n_edge = len(edges)
    if n_edge < params.min_edge_pixels:
        return _failure(TiltFailure.NO_EDGE_PIXELS, method, variant, n_edge)
    m = plane_normals(edges, camera, params.gradient_step_px, params.plane_normal_mode)
    up_in_camera = geo.robot_from_camera[2]  # n^T R m = (R^T n)^T m
    keep = np.abs(m @ up_in_camera) <= math.sin(params.max_tilt_rad)  # Equation (4.39)
    n_e = int(np.count_nonzero(keep))
    if n_e < params.min_edge_pixels:
        return _failure(TiltFailure.ALL_REJECTED, method, variant, n_edge, n_e)
    m_e = np.ascontiguousarray(m[keep])
    result = ransac(
        (m_e,),
        VerticalOrientationModel,
        2,
        math.sin(params.orientation_threshold_rad),
        max_trials=params.max_trials,
        rng=rng,
        refine=_refine_orientation,
        stopping_rule=consensus_probability_stopping(params.stop_probability, 2),
    )
    if result.model is None:
        return _failure(TiltFailure.NO_RANSAC_MODEL, method, variant, n_edge, n_e, result.n_trials)
    o_c = np.asarray(result.model.o, dtype=np.float64)
    n_est = geo.robot_from_camera @ o_c  # Equation (4.41)
    if n_est[2] < 0:  # α > 90°: the (1, 1, 1) constraint picked the antiparallel solution
        n_est = -n_est
        o_c = -o_c
    alpha_raw, beta = _tilt(n_est)
    alpha = (
        alpha_raw / params.vector_correction if params.vector_correction is not None else alpha_raw
    )
    resid = np.abs(m_e @ o_c)
    support = resid < math.sin(params.confidence_threshold_rad)
    support_fraction = float(np.count_nonzero(support)) / n_e
    du = edges.u_px[keep][support] - geo.p_c[0]
    dv = edges.v_px[keep][support] - geo.p_c[1]
    coverage = _sector_coverage(du, dv, params)
    return TiltEstimate(
        alpha_rad=alpha,
        beta_rad=beta,
        confidence=support_fraction * coverage,
        n_edge=n_edge,
        n_inliers=result.n_inliers,
        method=method,
        variant=variant,
        n_prefiltered=n_e,
        alpha_uncorrected_rad=alpha_raw,
        normal_in_robot=tuple(float(x) for x in _normal(alpha, beta)),  # type: ignore[arg-type]
        support_fraction=support_fraction,
        sector_coverage=coverage,
        n_trials=result.n_trials,
    )


# --------------------------------------------------------------------------------------------
# Learned correction factors (Equations (4.30)-(4.31), (4.45))
# --------------------------------------------------------------------------------------------
class TiltCorrection(BaseEstimator):
    """The learned tilt-angle correction factor, as a scikit-learn style estimator.

    For the image-space method, ``a = mean_i(l_i / α_T,i)`` over tilted training images
    (Equation (4.31); ``l_i`` is ``TiltEstimate.shift_px``) and ``α = l / a``
    (Equation (4.30)). For the vector-consensus method the dissertation fits a' "using the same
    cross-validation scheme" without a formula; we use the analogue ``a' = mean_i(α_i / α_T,i)``
    and ``α' = α / a'`` (Equation (4.45)).

    Parameters
    ----------
    method : {"image-space", "vector-consensus"}
    camera : CameraModel, optional
        Needed only when :meth:`fit` is given images.
    params : TiltParams, optional
        Parameters for estimating from images (default: Table 4.3's best for the method).
    variant : str
        Image-space variant used for images.
    random_state : int
        Seed of the generator used for RANSAC on images.
    min_alpha_rad : float
        Training images with ``α_T <= min_alpha_rad`` are left out (Equation (4.31) needs
        ``α_T > 0``).

    Attributes
    ----------
    factor_ : float
        a (pixels per radian) or a' (unitless).
    n_used_ : int
        Training images that entered the mean.
    """

    def __init__(
        self,
        method: Literal["image-space", "vector-consensus"] = "image-space",
        camera: CameraModel | None = None,
        params: TiltParams | None = None,
        variant: str = "reject-refit",
        random_state: int = 0,
        min_alpha_rad: float = 0.0,
    ) -> None:
        self.method = method
        self.camera = camera
        self.params = params
        self.variant = variant
        self.random_state = random_state
        self.min_alpha_rad = min_alpha_rad

    def _params(self) -> TiltParams:
        if self.params is not None:
            return self.params
        if self.method == "image-space":
            return TiltParams.table_4_3("image-space", self.variant)
        return TiltParams.table_4_3("vector-consensus", "corrected")

    def _estimate_all(self, x: Sequence[Any]) -> list[TiltEstimate]:
        if self.method not in ("image-space", "vector-consensus"):
            raise InputError(
                "TiltCorrection.method",
                f"expected 'image-space' or 'vector-consensus', got {self.method!r}",
            )
        out: list[TiltEstimate] = []
        rng = np.random.default_rng(self.random_state)
        for i, item in enumerate(x):
            if isinstance(item, TiltEstimate):
                if item.method and item.method != self.method:
                    raise InputError(
                        "X",
                        f"estimate of method {item.method!r}, expected {self.method!r}",
                        f"[{i}]",
                    )
                out.append(item)
                continue
            if self.camera is None:
                raise InputError("TiltCorrection.camera", "needed to estimate tilts from images")
            if self.method == "image-space":
                variant: ImageSpaceVariant = self.variant  # type: ignore[assignment]
                out.append(
                    estimate_tilt_image_space(item, self.camera, self._params(), variant, rng)
                )
            else:
                out.append(estimate_tilt_vector_consensus(item, self.camera, self._params(), rng))
        return out

    def fit(self, x: Sequence[Any], y: Any) -> TiltCorrection:
        """Fit the factor from estimates (or images) and true tilt angles.

        Parameters
        ----------
        x : sequence of TiltEstimate or (H, W) uint8 images
        y : (m,) or (m, 2) array_like
            True tilt angles α_T in radians (a second column, β_T, is ignored).

        Returns
        -------
        self

        Raises
        ------
        EstimationFailure
            When no training image is tilted and has an estimate.
        """
        truth = np.asarray(y, dtype=np.float64)
        if truth.ndim == 2:
            truth = truth[:, 0]
        if truth.ndim != 1 or truth.shape[0] != len(x):
            raise InputError("y", f"expected {len(x)} true tilt angles, got shape {np.shape(y)}")
        estimates = self._estimate_all(x)
        ratios = []
        for est, alpha_t in zip(estimates, truth, strict=True):
            if not est.ok or not alpha_t > self.min_alpha_rad:
                continue
            value = est.shift_px if self.method == "image-space" else est.alpha_uncorrected_rad
            if value is None:
                continue
            ratios.append(value / alpha_t)
        if not ratios:
            raise EstimationFailure("TiltCorrection.fit: no tilted training image with an estimate")
        self.factor_ = float(np.mean(ratios))
        self.n_used_ = len(ratios)
        return self

    def correct(self, estimates: Sequence[TiltEstimate]) -> list[TiltEstimate]:
        """Apply the fitted factor to estimates (failed estimates pass through unchanged)."""
        if not hasattr(self, "factor_"):
            raise InputError("TiltCorrection", "call fit() before correct()")
        out = []
        for est in estimates:
            if not est.ok or est.beta_rad is None:
                out.append(est)
                continue
            if self.method == "image-space":
                if est.shift_px is None:
                    raise InputError(
                        "estimates", "image-space correction needs image-space estimates"
                    )
                alpha = est.shift_px / self.factor_
            else:
                assert est.alpha_uncorrected_rad is not None
                alpha = est.alpha_uncorrected_rad / self.factor_
            nx, ny, nz = (float(v) for v in _normal(alpha, est.beta_rad))
            out.append(replace(est, alpha_rad=alpha, normal_in_robot=(nx, ny, nz)))
        return out

    def tilt_params(self, params: TiltParams | None = None) -> TiltParams:
        """``params`` (default: the estimator's) with the fitted factor set, for direct use."""
        if not hasattr(self, "factor_"):
            raise InputError("TiltCorrection", "call fit() before tilt_params()")
        base = params if params is not None else self._params()
        if self.method == "image-space":
            return replace(base, correction_px_per_rad=self.factor_)
        return replace(base, vector_correction=self.factor_)


# --------------------------------------------------------------------------------------------
# Synthetic test images (analytic rendering through a true lens)
# --------------------------------------------------------------------------------------------
@dataclass(frozen=True)
class SyntheticPanel:
    """A panel of uniform brightness seen from the camera centre.

    Its left and right sides lie at world azimuths ``azimuth_left_rad`` and ``azimuth_right_rad``
    (counter-clockwise from the world x axis), shifted by ``slant * (elevation - elevation_mid)``:
    with ``slant = 0`` they are vertical lines (great circles through the zenith), otherwise
    near-vertical distractors. Top and bottom lie at constant elevation (horizontal lines on a
    cylindrical wall around the camera).
    """

    azimuth_left_rad: float
    azimuth_right_rad: float
    elevation_bottom_rad: float
    elevation_top_rad: float
    intensity: float
    slant: float = 0.0


@dataclass(frozen=True)
class SyntheticScene:
    """A room seen by the camera: a background, a ceiling above ``ceiling_elevation_rad`` and
    panels painted in order over it (later panels cover earlier ones)."""

    panels: tuple[SyntheticPanel, ...] = ()
    wall_intensity: float = 90.0
    ceiling_intensity: float = 200.0
    ceiling_elevation_rad: float = math.radians(55.0)
    chassis_intensity: float = 30.0
    noise_std: float = 2.0
    blur_sigma_px: float = 0.8


def random_synthetic_scene(
    rng: np.random.Generator,
    n_vertical: int = 14,
    n_slanted: int = 0,
    max_slant: float = 0.3,
    noise_std: float = 2.0,
    blur_sigma_px: float = 0.8,
) -> SyntheticScene:
    """A random room of door frames, furniture and wall segments (vertical panels) plus
    optional slanted distractor panels (e.g. angled chair legs, Figure 4.18c)."""
    panels = []
    for i in range(n_vertical + n_slanted):
        left = float(rng.uniform(-math.pi, math.pi))
        width = float(rng.uniform(math.radians(4.0), math.radians(35.0)))
        bottom = float(rng.uniform(math.radians(-40.0), math.radians(-5.0)))
        top = float(rng.uniform(math.radians(15.0), math.radians(70.0)))
        intensity = float(rng.uniform(20.0, 235.0))
        slant = float(rng.uniform(-max_slant, max_slant)) if i >= n_vertical else 0.0
        if i >= n_vertical and abs(slant) < 0.1 * max_slant:
            slant = math.copysign(0.1 * max_slant, slant if slant != 0 else 1.0)
        panels.append(SyntheticPanel(left, left + width, bottom, top, intensity, slant))
    order = rng.permutation(len(panels))
    return SyntheticScene(
        panels=tuple(panels[i] for i in order), noise_std=noise_std, blur_sigma_px=blur_sigma_px
    )


def _wrap(x: NDArray[np.float64]) -> NDArray[np.float64]:
    return (x + np.pi) % (2.0 * np.pi) - np.pi


@lru_cache(maxsize=4)
def _lens_rays(lens: CameraModel) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """Robot-frame unit rays (H, W, 3) of every pixel and the lens' exposure mask (H, W)."""
    u, v = np.meshgrid(
        np.arange(lens.width, dtype=np.float64), np.arange(lens.height, dtype=np.float64)
    )
    rays_cam = lens.unproject(np.stack([u, v], axis=-1))
    exposed = np.arccos(np.clip(rays_cam[..., 2], -1.0, 1.0)) <= lens.max_theta_rad
    return rays_cam @ np.asarray(lens.camera_from_robot), exposed


def render_synthetic_scene(
    scene: SyntheticScene,
    lens: CameraModel,
    alpha_rad: float,
    beta_rad: float,
    rng: np.random.Generator,
    yaw_rad: float = 0.0,
) -> NDArray[np.uint8]:
    """Render ``scene`` through ``lens`` (the *true* lens) for a robot tilted by ``(α, β)``.

    Each pixel's ray (``lens.unproject``, then the lens' ``camera_from_robot``, the tilt
    ``R_α,β`` (:func:`floorbot.camera.tilt.world_from_camera`) and the heading ``yaw_rad``) is
    converted to world azimuth and elevation; panel sides are box-filtered analytically (coverage
    ``clip(0.5 + d, 0, 1)`` with ``d`` the signed distance in pixels from the first-order
    gradient of the side's defining angle), the result is blurred by a Gaussian point-spread
    function of ``scene.blur_sigma_px`` and Gaussian noise of ``scene.noise_std`` grey levels is
    added. Pixels whose ray is below the robot's horizon show the chassis; pixels outside the
    lens' field of view are black. Only the ring between 5° below and 65° above the robot's
    horizon is rendered in detail (the tilt estimators use 0°-45°); above it the ceiling is
    uniform.

    Returns
    -------
    (lens.height, lens.width) uint8 ndarray
    """
    h, w = lens.height, lens.width
    try:
        rays_robot, exposed = _lens_rays(lens)  # type: ignore[arg-type]
    except TypeError:
        rays_robot, exposed = _lens_rays.__wrapped__(lens)
    world_from_cam, _ = world_from_camera(Pose2D(0.0, 0.0, yaw_rad), lens, alpha_rad, beta_rad)
    world_from_robot = world_from_cam @ np.asarray(lens.camera_from_robot)
    el_robot = np.arcsin(np.clip(rays_robot[..., 2], -1.0, 1.0))
    ring = exposed & (el_robot > math.radians(-5.0)) & (el_robot < math.radians(65.0))
    rows, cols = np.nonzero(ring)
    r0, r1 = max(int(rows.min()) - 1, 0), min(int(rows.max()) + 2, h)
    c0, c1 = max(int(cols.min()) - 1, 0), min(int(cols.max()) + 2, w)
    rays_world = rays_robot[r0:r1, c0:c1] @ world_from_robot.T
    az = np.arctan2(rays_world[..., 1], rays_world[..., 0])
    el = np.arcsin(np.clip(rays_world[..., 2], -1.0, 1.0))

    def grad(f: NDArray[np.float64], wrap: bool) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        fu = np.zeros_like(f)
        fv = np.zeros_like(f)
        du = f[:, 2:] - f[:, :-2]
        dv = f[2:, :] - f[:-2, :]
        if wrap:
            du, dv = _wrap(du), _wrap(dv)
        fu[:, 1:-1] = du / 2.0
        fv[1:-1, :] = dv / 2.0
        return fu, fv

    sub = ring[r0:r1, c0:c1]
    az_u, az_v = (g[sub] for g in grad(az, True))
    el_u, el_v = (g[sub] for g in grad(el, False))
    az_s, el_s = az[sub], el[sub]
    el_gn = np.maximum(np.hypot(el_u, el_v), 1e-9)

    def cover(dist: NDArray[np.float64], gnorm: NDArray[np.float64]) -> NDArray[np.float64]:
        return np.clip(0.5 + dist / gnorm, 0.0, 1.0)

    ceil = cover(el_s - scene.ceiling_elevation_rad, el_gn)
    vals = scene.wall_intensity * (1 - ceil) + scene.ceiling_intensity * ceil
    for p in scene.panels:
        width = float(_wrap(np.array(p.azimuth_right_rad - p.azimuth_left_rad)))
        width = width if width > 0 else width + 2 * math.pi
        margin = abs(p.slant) * math.radians(75.0) + math.radians(3.0)
        cand = np.nonzero(
            ((az_s - (p.azimuth_left_rad - margin)) % (2 * math.pi) < width + 2 * margin)
            & (el_s > p.elevation_bottom_rad - math.radians(3.0))
            & (el_s < p.elevation_top_rad + math.radians(3.0))
        )[0]
        if cand.size == 0:
            continue
        a, e = az_s[cand], el_s[cand]
        eu, ev, egn = el_u[cand], el_v[cand], el_gn[cand]
        mid = 0.5 * (p.elevation_bottom_rad + p.elevation_top_rad)
        side_gn = np.maximum(np.hypot(az_u[cand] - p.slant * eu, az_v[cand] - p.slant * ev), 1e-9)
        shift = p.slant * (e - mid)
        cov = cover(_wrap(a - p.azimuth_left_rad - shift), side_gn)
        cov *= cover(_wrap(p.azimuth_left_rad + width + shift - a), side_gn)
        cov *= cover(e - p.elevation_bottom_rad, egn)
        cov *= cover(p.elevation_top_rad - e, egn)
        vals[cand] = vals[cand] * (1 - cov) + p.intensity * cov
    img = np.full((h, w), scene.ceiling_intensity)
    img[el_robot <= math.radians(-5.0)] = scene.chassis_intensity
    img[r0:r1, c0:c1][sub] = vals
    img[rays_robot[..., 2] < 0] = scene.chassis_intensity
    img[~exposed] = 0.0
    if scene.blur_sigma_px > 0:
        img = cv2.GaussianBlur(img, (0, 0), scene.blur_sigma_px)
    if scene.noise_std > 0:
        img = img + rng.normal(0.0, scene.noise_std, size=img.shape)
    return np.clip(np.rint(img), 0, 255).astype(np.uint8)
