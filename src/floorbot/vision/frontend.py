"""One pose front end: camera image in, prepared view out; two prepared views to a relative pose.

Every consumer of min-warping (the localization's relative-pose source, the tilt experiment)
needs the same two steps: once per camera image, unfold it with the *calibrated* camera
(Section 3.2.2.2, :class:`floorbot.camera.unfold.Unfolder`) and run min-warping's preprocessing
(:meth:`floorbot.vision.minwarp.MinWarping.prepare`); per pair, estimate the relative pose, with
the restricted search around a predicted pose when there is one (Sections 2.5.2 and 3.2.2.1:
one quarter of the bearing and of the orientation range, replacing the compass acceleration).
:class:`PoseFrontEnd` is that interface; :class:`MinWarpingFrontEnd` (plain min-warping) and
:class:`TiltCorrectedFrontEnd` (Chapter 4's tilt-corrected min-warping,
:class:`floorbot.vision.minwarp_tilt.TiltCorrectedMinWarping`) implement it, so a caller switches
between them without composing unfold and prepare by hand.

:class:`Prepared` keeps the unfolded image (what a map node stores) beside the preprocessed one;
:meth:`PoseFrontEnd.prepare_unfolded` prepares a stored unfolded image again (a tilt-corrected
front end's unfolded images are already corrected).

No-estimate outcome: min-warping always finds some hypothesis, but between images without
vertical edges (a blank or saturated frame) every hypothesis matches equally and the result means
nothing. :meth:`PoseFrontEnd.estimate` raises :class:`floorbot.vision.relpose.RelativePoseFailure`
(reason ``too-few-data``, ``n_matches`` = the edge columns found) when either image has fewer
edge columns than :attr:`FrontEndParams.min_edge_columns` (our choice, not in the dissertation).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.camera.model import CameraModel
from floorbot.camera.unfold import Unfolder, UnfoldParams
from floorbot.errors import InputError
from floorbot.vision.minwarp import MinWarping, MinWarpingResult, PreparedImage, RelativePose
from floorbot.vision.minwarp_tilt import TiltCorrectedMinWarping
from floorbot.vision.ransac import RansacFailure
from floorbot.vision.relpose import RelativePoseFailure
from floorbot.vision.tilt import TiltEstimate

__all__ = [
    "FrontEndParams",
    "MinWarpingFrontEnd",
    "PoseFrontEnd",
    "Prepared",
    "TiltCorrectedFrontEnd",
]


@dataclass(frozen=True)
class FrontEndParams:
    """When the front end gives no estimate.

    Attributes
    ----------
    min_edge_columns : int
        Fewest columns with a non-zero vertical edge an image must have (our choice 8 of 288:
        fewer carry too little structure for a column-matching method; rendered and real indoor
        panoramas have edges in nearly every column).
    """

    min_edge_columns: int = 8

    def __post_init__(self) -> None:
        if not isinstance(self.min_edge_columns, int) or self.min_edge_columns < 1:
            raise InputError(
                "FrontEndParams", f"must be an int >= 1, got {self.min_edge_columns!r}",
                field="min_edge_columns",
            )  # fmt: skip


@dataclass(frozen=True, eq=False)
class Prepared:
    """A camera image made ready for relative-pose estimation (once per image).

    Attributes
    ----------
    unfolded : (48, 288) uint8
        The unfolded panorama (tilt-corrected if the front end corrects tilt).
    image : PreparedImage
        Min-warping's preprocessing of ``unfolded``.
    tilt : (float, float) or None
        The ``(α, β)`` the image was corrected for; None when uncorrected.
    tilt_estimate : TiltEstimate or None
        The tilt estimate behind the correction (None without tilt correction).
    """

    unfolded: NDArray[np.uint8]
    image: PreparedImage
    tilt: tuple[float, float] | None = None
    tilt_estimate: TiltEstimate | None = None

    @property
    def edge_columns(self) -> int:
        """Number of columns with a non-zero vertical edge (unmagnified)."""
        return int(np.count_nonzero(self.image.abs_sums[0]))


class PoseFrontEnd(Protocol):
    """Relative-pose estimation from camera images, behind one interface."""

    def prepare(self, camera_image: NDArray[np.uint8]) -> Prepared:
        """Unfold and preprocess one camera image (once per image)."""
        ...

    def prepare_unfolded(self, unfolded: NDArray[np.uint8]) -> Prepared:
        """Preprocess an already unfolded image (e.g. one stored at a map node)."""
        ...

    def estimate(
        self,
        current: Prepared,
        snapshot: Prepared,
        prediction: RelativePose | None = None,
    ) -> RelativePose:
        """Bearing and orientation of ``current`` relative to ``snapshot``.

        With ``prediction`` only a window around it is searched (Section 3.2.2.1). Raises
        :class:`~floorbot.vision.relpose.RelativePoseFailure` when there is no estimate.
        """
        ...


class _MinWarpingEstimates:
    """The estimation half shared by both front ends."""

    minwarping: MinWarping
    params: FrontEndParams

    def match(
        self,
        current: Prepared,
        snapshot: Prepared,
        prediction: RelativePose | None = None,
    ) -> MinWarpingResult:
        """Min-warping's full result (match value included) for a pair of prepared views.

        Raises
        ------
        RelativePoseFailure
            Either image has fewer than ``params.min_edge_columns`` edge columns.
        """
        for name, view in (("current", current), ("snapshot", snapshot)):
            if not isinstance(view, Prepared):
                raise InputError(name, f"expected a Prepared view, got {type(view).__name__}")
        n_edges = min(current.edge_columns, snapshot.edge_columns)
        if n_edges < self.params.min_edge_columns:
            raise RelativePoseFailure(RansacFailure.TOO_FEW_DATA, "min-warping", "", n_edges)
        return self.minwarping.estimate(current.image, snapshot.image, prediction)

    def estimate(
        self,
        current: Prepared,
        snapshot: Prepared,
        prediction: RelativePose | None = None,
    ) -> RelativePose:
        """Bearing and orientation of ``current`` relative to ``snapshot`` (see :meth:`match`)."""
        return self.match(current, snapshot, prediction).relative_pose


class MinWarpingFrontEnd(_MinWarpingEstimates):
    """Plain min-warping on images of the calibrated camera (Section 3.2.2).

    Parameters
    ----------
    camera : CameraModel
        The calibrated camera of the images
        (:func:`floorbot.camera.calibration.calibrated_robot_camera`).
    minwarping : MinWarping, optional
        The estimator (Table A.2's settings by default).
    unfold_params : UnfoldParams, optional
        Unfolding settings (Section 3.2.2.2's by default).
    params : FrontEndParams, optional
    """

    def __init__(
        self,
        camera: CameraModel,
        minwarping: MinWarping | None = None,
        unfold_params: UnfoldParams | None = None,
        params: FrontEndParams | None = None,
    ) -> None:
        self.minwarping = minwarping or MinWarping()
        self.unfolder = Unfolder(camera, unfold_params)
        self.params = params or FrontEndParams()
        mw = self.minwarping.params
        if self.unfolder.shape != (mw.image_height_px, mw.image_width_px):
            raise InputError(
                "unfold_params",
                f"unfolds to {self.unfolder.shape}, min-warping expects "
                f"{(mw.image_height_px, mw.image_width_px)}",
            )

    def prepare(
        self, camera_image: NDArray[np.uint8], tilt: tuple[float, float] | None = None
    ) -> Prepared:
        """Unfold (calibrated camera, Section 3.2.2.2) and preprocess one camera image.

        ``tilt``, a *known* chassis tilt ``(α, β)``, unfolds the image corrected for it (e.g.
        the true tilt, the tilt experiment's reference condition); None unfolds it as taken.
        """
        view = self.prepare_unfolded(self.unfolder.unfold(camera_image, tilt))
        if tilt is None:
            return view
        return Prepared(view.unfolded, view.image, (float(tilt[0]), float(tilt[1])))

    def prepare_unfolded(self, unfolded: NDArray[np.uint8]) -> Prepared:
        """Preprocess an unfolded image."""
        return Prepared(np.asarray(unfolded), self.minwarping.prepare(unfolded))


class TiltCorrectedFrontEnd(_MinWarpingEstimates):
    """Tilt-corrected min-warping (Sections 3.3.3, 4.4): each image is unfolded as an untilted
    robot would have seen it, using the tilt estimated from the image itself.

    Parameters
    ----------
    corrected : TiltCorrectedMinWarping
        The corrected estimator (its camera, unfolder, tilt method and correction policy).
    params : FrontEndParams, optional
    min_tilt_rad : float
        Estimated tilts below this angle are not corrected (the image is unfolded as taken).
        0 corrects every usable estimate (``corrected``'s own policy alone). The robot uses 1°
        (our choice, ``experiments.cleaning.MIN_CORRECTED_TILT_RAD``): min-warping's error grows
        rapidly only above about 1° (Section 4.3.1, Figure 4.25), while the best tilt estimate
        errs by up to 1° on more than 70 % of the images (Figure 4.20), so correcting a level
        robot would add about the error it removes; the dissertation leaves the in-loop policy
        to future work.
    """

    def __init__(
        self,
        corrected: TiltCorrectedMinWarping,
        params: FrontEndParams | None = None,
        min_tilt_rad: float = 0.0,
    ) -> None:
        if not (math.isfinite(min_tilt_rad) and 0.0 <= min_tilt_rad < math.pi / 2):
            raise InputError("min_tilt_rad", f"must be in [0, pi/2), got {min_tilt_rad!r}")
        self.corrected = corrected
        self.minwarping = corrected.minwarping
        self.params = params or FrontEndParams()
        self.min_tilt_rad = float(min_tilt_rad)

    def prepare(self, camera_image: NDArray[np.uint8]) -> Prepared:
        """Estimate the image's tilt, unfold it corrected (if the tilt is large enough),
        preprocess it."""
        c = self.corrected
        if self.min_tilt_rad == 0.0:
            view = c.prepare(camera_image)
            return Prepared(view.unfolded, view.prepared, view.applied_tilt, view.estimate)
        est = c.estimate_tilt(camera_image) if c.params.enabled else None
        tilt = c.correction(est) if est is not None else None
        if tilt is not None and tilt[0] < self.min_tilt_rad:
            tilt = None
        unfolded = c.unfolder.unfold(camera_image, tilt)
        return Prepared(unfolded, self.minwarping.prepare(unfolded), tilt, est)

    def prepare_unfolded(self, unfolded: NDArray[np.uint8]) -> Prepared:
        """Preprocess an unfolded image (already corrected when it came from :meth:`prepare`)."""
        return Prepared(np.asarray(unfolded), self.minwarping.prepare(unfolded))
