"""Tilt-corrected min-warping (Sections 3.3.3, 4.4; Figure 4.25).

Min-warping assumes planar motion; a tilted robot breaks that assumption and its pose-estimation
error grows quickly beyond about 1° of tilt (Figure 4.25). Chapter 4 estimates the tilt
``(α, β)`` from the camera image itself; here that estimate is used to unfold the image as an
untilted robot would have seen it (:meth:`floorbot.camera.unfold.Unfolder.unfold` with ``tilt``,
the tilt-corrected unfolding of footnote 6 of Chapter 3) before min-warping.

:class:`TiltCorrectedMinWarping` wraps a :class:`~floorbot.vision.minwarp.MinWarping`:
``prepare(image)`` estimates the tilt of one camera image, unfolds it with the correction and
prepares it; ``estimate(current, snapshot, prediction)`` runs min-warping on two prepared
images exactly like ``MinWarping.estimate``. Snapshots stored at map nodes are prepared the same
way, so both images of a pair are corrected.

A correction is skipped (the image is unfolded untilted) when the estimator gives no estimate,
when its confidence (``TiltEstimate.confidence``, Section 4.6) is below
:attr:`TiltCorrectionParams.min_confidence`, or when the estimated angle exceeds
:attr:`TiltCorrectionParams.max_alpha_rad` (the estimators fail that way, Figure 4.26; a wrong
large correction is worse than none, Section 4.4).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.camera.model import CameraModel
from floorbot.camera.unfold import Unfolder
from floorbot.errors import InputError
from floorbot.vision.minwarp import MinWarping, MinWarpingResult, PreparedImage, RelativePose
from floorbot.vision.tilt import (
    TiltEstimate,
    TiltParams,
    estimate_tilt_image_space,
    estimate_tilt_vector_consensus,
)

__all__ = [
    "TiltCorrectedImage",
    "TiltCorrectedMinWarping",
    "TiltCorrectionParams",
    "TiltEstimator",
    "TiltMethod",
]


class TiltEstimator(Protocol):
    """Anything with the :meth:`TiltMethod.estimate` signature (e.g. a fixed tilt in tests)."""

    def estimate(
        self, image: NDArray[np.uint8], camera: CameraModel, rng: np.random.Generator
    ) -> TiltEstimate: ...


@dataclass(frozen=True)
class TiltMethod:
    """Which tilt estimator to use, with its parameters (Chapter 4).

    The default is the best candidate of Table 4.3, the image-space method with reject-refit
    (``I_min = 200``, ``Q = 0.8``). Set ``params.correction_px_per_rad`` to the learned factor
    ``a`` (e.g. from :class:`floorbot.vision.tilt.TiltCorrection` on the tilt database);
    without it the calibrated ``a_0`` is used (Equation (4.26)).
    """

    method: Literal["image-space", "vector-consensus"] = "image-space"
    variant: Literal["reject-refit", "ransac", "lsq"] = "reject-refit"
    params: TiltParams = field(default_factory=TiltParams)

    def __post_init__(self) -> None:
        if self.method not in ("image-space", "vector-consensus"):
            raise InputError("TiltMethod.method", f"unknown method {self.method!r}")

    def estimate(
        self, image: NDArray[np.uint8], camera: CameraModel, rng: np.random.Generator
    ) -> TiltEstimate:
        """Estimate the tilt of one camera image."""
        if self.method == "image-space":
            return estimate_tilt_image_space(image, camera, self.params, self.variant, rng)
        return estimate_tilt_vector_consensus(image, camera, self.params, rng)


@dataclass(frozen=True)
class TiltCorrectionParams:
    """When to apply a tilt correction.

    Attributes
    ----------
    enabled : bool
        Off: plain min-warping (the estimator is not run).
    min_confidence : float
        Skip corrections of estimates with a lower ``confidence`` (Section 4.6). Our default 0.0
        applies every estimate; ``floorbot eval tilt`` reports how well a threshold separates
        estimates with ε > 2° on the tilt database.
    max_alpha_rad : float
        Skip corrections by more than this angle; 7° is the vector-consensus prefilter's α_max
        (Figures 4.16, 4.17), beyond the tilts a domestic floor causes (Table 4.1).
    seed : int
        Seed of the RANSAC generator (each image is estimated with a fresh generator from it,
        so a result does not depend on the order of calls).
    """

    enabled: bool = True
    min_confidence: float = 0.0
    max_alpha_rad: float = math.radians(7.0)
    seed: int = 0

    def __post_init__(self) -> None:
        if not 0.0 <= self.min_confidence <= 1.0:
            raise InputError("TiltCorrectionParams", "must be in [0, 1]", "min_confidence")
        if not self.max_alpha_rad > 0:
            raise InputError("TiltCorrectionParams", "must be positive", "max_alpha_rad")


@dataclass(frozen=True, eq=False)
class TiltCorrectedImage:
    """A prepared image with the tilt estimate behind it.

    Attributes
    ----------
    prepared : PreparedImage
        Input for :meth:`MinWarping.estimate`.
    unfolded : (48, 288) uint8 ndarray
        The (corrected) unfolded image.
    estimate : TiltEstimate or None
        The tilt estimate (None when correction is disabled).
    applied_tilt : (float, float) or None
        The ``(α, β)`` used for unfolding; None when the correction was skipped.
    """

    prepared: PreparedImage
    unfolded: NDArray[np.uint8]
    estimate: TiltEstimate | None
    applied_tilt: tuple[float, float] | None


class TiltCorrectedMinWarping:
    """Min-warping on tilt-corrected unfolded images.

    Parameters
    ----------
    minwarping : MinWarping
        The pose estimator.
    tilt_method : TiltMethod or TiltEstimator
        The tilt estimator and its parameters.
    camera : CameraModel
        The calibrated camera of the images (for the tilt estimator).
    unfolder : Unfolder
        Unfolds camera images of ``camera`` (Section 3.2.2.2). The dissertation samples tilted
        images bilinearly; pass ``Unfolder(camera, UnfoldParams(interpolation="bilinear"))`` for
        that.
    params : TiltCorrectionParams, optional
    """

    def __init__(
        self,
        minwarping: MinWarping,
        tilt_method: TiltEstimator,
        camera: CameraModel,
        unfolder: Unfolder,
        params: TiltCorrectionParams | None = None,
    ) -> None:
        if unfolder.image_shape != (camera.height, camera.width):
            raise InputError(
                "unfolder",
                f"unfolds {unfolder.image_shape} images, the camera has "
                f"{(camera.height, camera.width)}",
            )
        self.minwarping = minwarping
        self.tilt_method = tilt_method
        self.camera = camera
        self.unfolder = unfolder
        self.params = params or TiltCorrectionParams()

    def estimate_tilt(self, image: NDArray[np.uint8]) -> TiltEstimate:
        """The tilt estimate of one camera image."""
        rng = np.random.default_rng(self.params.seed)
        return self.tilt_method.estimate(image, self.camera, rng)

    def correction(self, estimate: TiltEstimate) -> tuple[float, float] | None:
        """The tilt to correct for, or None if the estimate should not be used."""
        if not estimate.ok or estimate.alpha_rad is None or estimate.beta_rad is None:
            return None
        if estimate.confidence < self.params.min_confidence:
            return None
        if estimate.alpha_rad > self.params.max_alpha_rad:
            return None
        return (float(estimate.alpha_rad), float(estimate.beta_rad))

    def prepare(self, image: NDArray[np.uint8]) -> TiltCorrectedImage:
        """Estimate the tilt of a camera image, unfold it corrected, and prepare it."""
        est = self.estimate_tilt(image) if self.params.enabled else None
        tilt = self.correction(est) if est is not None else None
        unfolded = self.unfolder.unfold(image, tilt)
        return TiltCorrectedImage(self.minwarping.prepare(unfolded), unfolded, est, tilt)

    def estimate(
        self,
        current: TiltCorrectedImage,
        snapshot: TiltCorrectedImage,
        prediction: RelativePose | None = None,
    ) -> MinWarpingResult:
        """Relative pose of ``current`` to ``snapshot`` (as ``MinWarping.estimate``)."""
        return self.minwarping.estimate(current.prepared, snapshot.prepared, prediction)

    def estimate_images(
        self,
        current_image: NDArray[np.uint8],
        snapshot_image: NDArray[np.uint8],
        prediction: RelativePose | None = None,
    ) -> MinWarpingResult:
        """:meth:`prepare` both camera images, then :meth:`estimate`."""
        return self.estimate(self.prepare(current_image), self.prepare(snapshot_image), prediction)
