"""Simulated exposure control and sensor noise (Section 5.3.1, footnote 3 of Chapter 3).

The renderer produces linear radiance with unlimited dynamic range. A camera with a linear
response and limited range turns a pixel value ``i`` into ``i' = min(a i, i_max)`` with
``i_max = 255``. Starting from ``a = 1`` the gain is updated as ``a <- a i_max / (2 mean(i'))``
until the metered mean is about ``i_max / 2``, like the robot's exposure-time controller, which
keeps the mean pixel value at 50 % (Sections 3.2.1, 5.3.1).

Metering. Section 5.3.1 meters the *unfolded* image; the real controller excluded "the topmost
15 deg" from the mean because of ceiling lights (footnote 3 of Chapter 3, which says azimuth but
can only mean elevation). The default unfolded image covers 0-75 deg of elevation, so metering an
:class:`~floorbot.camera.unfold.Unfolder` (unequalised output) excludes exactly that zone; a
boolean mask, or a camera model (mask of elevations 0 to 90 - 15 deg, see :func:`metering_mask`)
can be used instead.

Sensor model (our choice; the dissertation gives none): optional vignetting, photon shot noise
(Gaussian approximation of Poisson statistics with ``electrons_per_dn`` electrons per digital
number), Gaussian read noise, saturation at 255 and rounding to 8 bits. Metering uses the
noise-free exposure so the gain is a deterministic function of the radiance; noise is drawn only
when a Generator is passed. The parameters describe one pixel of the full-resolution sensor; a
binned image's pixels average several of them (:meth:`ExposureParams.binned`, which the renderer
applies to its half-resolution images).
"""

from __future__ import annotations

import math
from collections.abc import Hashable
from dataclasses import dataclass, replace
from functools import lru_cache
from typing import cast

import numpy as np
from numpy.typing import NDArray

from floorbot.camera.model import CameraModel, elevation_mask, pixel_grid
from floorbot.camera.unfold import Unfolder
from floorbot.errors import EstimationFailure, ImageFormatError, InputError


class NoLightError(EstimationFailure):
    """The metered region receives no light at all: no gain exposes it."""


@dataclass(frozen=True)
class ExposureParams:
    """Exposure control and sensor noise parameters."""

    max_value_dn: float = 255.0  # i_max, 8-bit monochrome camera (Section 2.2)
    target_fraction: float = 0.5  # mean i' = 50 % of i_max (Section 5.3.1)
    tolerance_dn: float = 1.0  # stop when |mean - target| <= this (our choice)
    max_iterations: int = 50
    excluded_top_elevation_rad: float = float(np.deg2rad(15.0))  # footnote 3 of Chapter 3
    electrons_per_dn: float = 40.0  # shot noise: full well 255 * 40 e- (our choice)
    read_noise_dn: float = 0.7  # Gaussian read noise, sigma in DN (our choice)

    def __post_init__(self) -> None:
        if not 0.0 < self.target_fraction < 1.0:
            raise InputError(
                "ExposureParams", "target_fraction must be in (0, 1)", "target_fraction"
            )
        if self.tolerance_dn <= 0 or self.max_iterations < 1:
            raise InputError("ExposureParams", "need tolerance_dn > 0 and max_iterations >= 1")
        if self.electrons_per_dn <= 0 or self.read_noise_dn < 0:
            raise InputError("ExposureParams", "need electrons_per_dn > 0 and read_noise_dn >= 0")

    def binned(self, sensor_pixels: float) -> ExposureParams:
        """The noise of an image pixel that averages ``sensor_pixels`` sensor pixels (a binned
        read-out such as the camera's 2 x 2 half-resolution mode, Section 3.2.2.2): the averaged
        signal collects ``sensor_pixels`` times the electrons per DN, and the independent read
        noise of the averaged pixels shrinks by ``sqrt(sensor_pixels)``. Values below 1 describe
        pixels smaller than the sensor's."""
        if not math.isfinite(sensor_pixels) or sensor_pixels <= 0:
            raise InputError("sensor_pixels", f"must be finite and > 0, got {sensor_pixels!r}")
        return replace(
            self,
            electrons_per_dn=self.electrons_per_dn * sensor_pixels,
            read_noise_dn=self.read_noise_dn / math.sqrt(sensor_pixels),
        )

    @property
    def target_dn(self) -> float:
        """The metered mean aimed at (127.5 by default)."""
        return self.target_fraction * self.max_value_dn


@dataclass(frozen=True)
class ExposureResult:
    """An exposed image.

    Attributes
    ----------
    image : ndarray, (H, W) uint8
        The 8-bit camera image (with noise when a Generator was given).
    gain : float
        The final gain ``a``.
    iterations : int
        Number of metering steps of the gain update.
    metered_mean_dn : float
        Metered mean of the noise-free exposed image at the final gain.
    """

    image: NDArray[np.uint8]
    gain: float
    iterations: int
    metered_mean_dn: float


@lru_cache(maxsize=16)
def _metering_mask_cached(camera: Hashable, max_elevation_rad: float) -> NDArray[np.bool_]:
    mask = elevation_mask(cast(CameraModel, camera), 0.0, max_elevation_rad)
    mask.setflags(write=False)
    return mask


def metering_mask(camera: CameraModel, params: ExposureParams | None = None) -> NDArray[np.bool_]:
    """(H, W) bool: pixels above the horizon except the topmost ``excluded_top_elevation_rad``."""
    p = params or ExposureParams()
    top = float(np.pi / 2 - p.excluded_top_elevation_rad)
    try:
        return _metering_mask_cached(cast(Hashable, camera), top)
    except TypeError:  # unhashable camera model
        return elevation_mask(camera, 0.0, top)


def vignetting_map(camera: CameraModel, strength: float = 0.3) -> NDArray[np.float32]:
    """(H, W) float32 relative illumination ``1 - strength (theta / 90 deg)^2`` (our choice).

    theta is the off-axis angle of each pixel's ray in the camera frame; values are clipped to
    [0, 1].
    """
    if not 0.0 <= strength <= 1.0:
        raise InputError("strength", f"must be in [0, 1], got {strength}")
    rays = camera.unproject(pixel_grid(camera))
    theta = np.arccos(np.clip(rays[..., 2], -1.0, 1.0))
    return np.clip(1.0 - strength * (theta / (np.pi / 2)) ** 2, 0.0, 1.0).astype(np.float32)


def expose(
    radiance: NDArray[np.floating],
    metering: Unfolder | CameraModel | NDArray[np.bool_],
    params: ExposureParams | None = None,
    rng: np.random.Generator | None = None,
    vignetting: NDArray[np.floating] | None = None,
    noise_region: NDArray[np.bool_] | None = None,
) -> ExposureResult:
    """Choose the gain for a linear radiance image and produce the 8-bit camera image.

    Parameters
    ----------
    radiance : ndarray, (H, W) float32 or float64
        Linear, non-negative radiance (any scale), e.g. the renderer's output.
    metering : Unfolder, CameraModel or ndarray (H, W) bool
        Where the mean is measured: the unequalised unfolded image (Section 5.3.1), the
        :func:`metering_mask` of a camera, or an explicit mask.
    params : ExposureParams, optional
    rng : numpy.random.Generator, optional
        Draws shot and read noise; without it the image is the noise-free quantised exposure.
    vignetting : ndarray, (H, W), optional
        Relative illumination multiplied onto the radiance (see :func:`vignetting_map`).
    noise_region : ndarray, (H, W) bool, optional
        Pixels that get sensor noise (default all); the renderer passes the lens's image
        circle, outside which the image stays exactly 0.

    Returns
    -------
    ExposureResult

    Raises
    ------
    ImageFormatError
        Radiance not a 2-D float image of the metering's size.
    InputError
        Negative or non-finite radiance; a mask of the wrong shape or without pixels.
    NoLightError
        The metered region is black (no light); an :class:`EstimationFailure`.
    EstimationFailure
        The gain update did not converge.
    """
    p = params or ExposureParams()
    if not isinstance(radiance, np.ndarray) or radiance.ndim != 2 or radiance.dtype.kind != "f":
        desc = (
            f"shape {radiance.shape} dtype {radiance.dtype}"
            if isinstance(radiance, np.ndarray)
            else type(radiance).__name__
        )
        raise ImageFormatError("radiance", f"expected a (H, W) float32 image, got {desc}")
    linear = radiance.astype(np.float32, copy=True)
    if vignetting is not None:
        if vignetting.shape != linear.shape:
            raise ImageFormatError(
                "vignetting", f"expected shape {linear.shape}, got {vignetting.shape}"
            )
        linear *= vignetting.astype(np.float32)
    if not np.all(np.isfinite(linear)) or linear.min() < 0:
        raise InputError("radiance", "values must be finite and non-negative")

    if isinstance(metering, Unfolder):
        unfolder = metering
        if linear.shape != unfolder.image_shape:
            raise ImageFormatError(
                "radiance",
                f"expected shape {unfolder.image_shape} for the unfolder, got {linear.shape}",
            )

        def meter(gain: float) -> float:
            exposed = np.minimum(gain * linear, np.float32(p.max_value_dn))
            return float(np.asarray(unfolder.unfold_unequalized(exposed), dtype=np.float64).mean())

    else:
        if isinstance(metering, np.ndarray):
            mask = metering
            if mask.dtype != np.bool_ or mask.shape != linear.shape:
                raise InputError(
                    "metering",
                    f"expected a {linear.shape} bool mask, "
                    f"got shape {mask.shape} dtype {mask.dtype}",
                )
        else:
            if linear.shape != (metering.height, metering.width):
                raise ImageFormatError(
                    "radiance",
                    f"expected shape {(metering.height, metering.width)} for the camera, "
                    f"got {linear.shape}",
                )
            mask = metering_mask(metering, p)
        if not mask.any():
            raise InputError("metering", "the metering mask selects no pixels")
        metered = linear[mask]

        def meter(gain: float) -> float:
            exposed = np.minimum(gain * metered, np.float32(p.max_value_dn))
            return float(np.mean(exposed, dtype=np.float64))

    gain = 1.0
    iterations = 0
    for _ in range(p.max_iterations):
        iterations += 1
        mean = meter(gain)
        if not mean > 0.0:
            raise NoLightError("exposure: the metered image region is black (no light)")
        if abs(mean - p.target_dn) <= p.tolerance_dn:
            break
        gain = 0.5 * gain * p.max_value_dn / mean * (2.0 * p.target_fraction)
    else:
        raise EstimationFailure(
            f"exposure: gain did not converge in {p.max_iterations} iterations "
            f"(metered mean {mean:.1f}, target {p.target_dn:.1f})"
        )

    signal_dn = np.float32(gain) * linear.astype(np.float32, copy=False)
    if rng is not None:
        # shot noise (Poisson, Gaussian approximation) and read noise are independent, so one
        # normal draw with the summed variance s / e_per_dn + read^2 (in DN^2) gives both
        if noise_region is not None and noise_region.shape != signal_dn.shape:
            raise InputError(
                "noise_region", f"expected shape {signal_dn.shape}, got {noise_region.shape}"
            )
        region = signal_dn if noise_region is None else signal_dn[noise_region]
        variance = region * np.float32(1.0 / p.electrons_per_dn)
        variance += np.float32(p.read_noise_dn**2)
        noise = rng.standard_normal(region.shape, dtype=np.float32)
        noise *= np.sqrt(variance)
        if noise_region is None:
            signal_dn = signal_dn + noise
        else:
            signal_dn = signal_dn.copy()
            signal_dn[noise_region] += noise
    image = np.clip(np.rint(signal_dn), 0.0, p.max_value_dn).astype(np.uint8)
    return ExposureResult(
        image=image, gain=float(gain), iterations=iterations, metered_mean_dn=mean
    )
