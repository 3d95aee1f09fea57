"""Tests for floorbot.vision.frontend (one pose front end for plain and tilt-corrected
min-warping), on images rendered in the built-in Lab at half resolution."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest

from floorbot.camera.calibration import calibrated_robot_camera, robot_lens
from floorbot.camera.unfold import Unfolder, UnfoldParams
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.render.render import Renderer
from floorbot.vision.frontend import (
    FrontEndParams,
    MinWarpingFrontEnd,
    PoseFrontEnd,
    Prepared,
    TiltCorrectedFrontEnd,
)
from floorbot.vision.minwarp import MinWarping, RelativePose
from floorbot.vision.minwarp_tilt import TiltCorrectedMinWarping
from floorbot.vision.relpose import RelativePoseFailure
from floorbot.vision.tilt import TiltEstimate
from floorbot.world.resolve import resolve_world


@dataclass
class FixedTilt:
    """A tilt 'estimator' that always reports the same tilt."""

    alpha_rad: float
    beta_rad: float

    def estimate(self, image: np.ndarray, camera: object, rng: np.random.Generator) -> TiltEstimate:
        return TiltEstimate(self.alpha_rad, self.beta_rad, 0.9, 100, 90)


# snapshot -> current pairs 25-50 cm apart in the Lab (x 0-6 m, y 0-4.7 m), the distances the
# cleaning robot estimates over (Section 3.2.4.1)
PAIRS = [
    (Pose2D(2.0, 2.0, 0.3), Pose2D(2.3, 2.1, 0.5)),
    (Pose2D(3.5, 1.5, -1.0), Pose2D(3.3, 1.9, -0.7)),
    (Pose2D(1.5, 3.0, 2.5), Pose2D(1.2, 2.8, 2.4)),
    (Pose2D(4.0, 3.2, 1.6), Pose2D(4.45, 3.1, 1.2)),
]


@pytest.fixture(scope="module")
def images() -> list[tuple[np.ndarray, np.ndarray, RelativePose]]:
    renderer = Renderer(resolve_world("lab"), robot_lens("half"))
    out = []
    for k, (snap, cur) in enumerate(PAIRS):
        out.append(
            (
                renderer.render(snap, seed=2 * k).image,
                renderer.render(cur, seed=2 * k + 1).image,
                RelativePose.from_poses(snap, cur),
            )
        )
    return out


@pytest.fixture(scope="module")
def front_end() -> MinWarpingFrontEnd:
    return MinWarpingFrontEnd(calibrated_robot_camera("half"))


def _deg(a: float, b: float) -> float:
    return math.degrees(abs(math.remainder(a - b, 2 * math.pi)))


def test_prepare_once_equals_the_hand_composed_path(front_end, images):
    camera = calibrated_robot_camera("half")
    unfolder, mw = Unfolder(camera), MinWarping()
    for snap_img, _, _ in images:
        prepared = front_end.prepare(snap_img)
        unfolded = unfolder.unfold(snap_img)
        by_hand = mw.prepare(unfolded)
        np.testing.assert_array_equal(prepared.unfolded, unfolded)
        np.testing.assert_array_equal(prepared.image.edges, by_hand.edges)
        np.testing.assert_array_equal(prepared.image.abs_sums, by_hand.abs_sums)
        again = front_end.prepare_unfolded(prepared.unfolded)
        np.testing.assert_array_equal(again.image.edges, by_hand.edges)
        assert prepared.tilt is None and prepared.tilt_estimate is None


def test_prepare_with_a_known_tilt_unfolds_corrected(images):
    camera = calibrated_robot_camera("half")
    params = UnfoldParams(interpolation="bilinear")
    fe = MinWarpingFrontEnd(camera, unfold_params=params)
    tilt = (math.radians(3.0), math.radians(-120.0))
    view = fe.prepare(images[0][1], tilt)
    unfolded = Unfolder(camera, params).unfold(images[0][1], tilt)
    np.testing.assert_array_equal(view.unfolded, unfolded)
    np.testing.assert_array_equal(view.image.edges, MinWarping().prepare(unfolded).edges)
    assert view.tilt == tilt and fe.prepare(images[0][1]).tilt is None


def test_estimate_equals_min_warping_on_the_hand_composed_images(front_end, images):
    camera = calibrated_robot_camera("half")
    unfolder, mw = Unfolder(camera), MinWarping()
    for snap_img, cur_img, truth in images:
        got = front_end.estimate(front_end.prepare(cur_img), front_end.prepare(snap_img))
        ref = mw.estimate(
            mw.prepare(unfolder.unfold(cur_img)), mw.prepare(unfolder.unfold(snap_img))
        )
        assert got == ref.relative_pose
        # and it is a sensible estimate (Table 3.1: medians 0.54 / 1.73 deg)
        assert _deg(got.orientation_rad, truth.orientation_rad) < 5.0
        assert _deg(got.bearing_rad, truth.bearing_rad) < 15.0


def test_restricted_search_around_a_right_prediction_finds_the_full_optimum(front_end, images):
    for snap_img, cur_img, truth in images:
        cur, snap = front_end.prepare(cur_img), front_end.prepare(snap_img)
        full = front_end.match(cur, snap)
        restricted = front_end.match(cur, snap, prediction=truth)
        assert restricted.n_hypotheses == 24 * 24 < full.n_hypotheses
        assert (restricted.alpha_col, restricted.psi_col) == (full.alpha_col, full.psi_col)


def _window_offset(value_rad: float, center_rad: float, n: int = 96) -> int:
    """Grid steps of ``value`` after the first step of the 24-step window centred on
    ``center`` (MinWarping's restricted window: center index - 12 ... center index + 11)."""
    step = 2 * math.pi / n
    c = round(math.remainder(center_rad, 2 * math.pi) / step) % n
    v = round(math.remainder(value_rad, 2 * math.pi) / step) % n
    return (v - c + 12) % n


def test_restricted_search_stays_in_its_window_when_the_prediction_is_wrong(front_end, images):
    for snap_img, cur_img, truth in images:
        cur, snap = front_end.prepare(cur_img), front_end.prepare(snap_img)
        wrong = RelativePose(truth.bearing_rad + math.radians(100.0), truth.orientation_rad - 1.2)
        res = front_end.match(cur, snap, prediction=wrong)
        assert 0 <= _window_offset(res.bearing_rad, wrong.bearing_rad) < 24
        assert 0 <= _window_offset(res.orientation_rad, wrong.orientation_rad) < 24
        # the truth lies outside the window, so the estimate is far from it
        assert _deg(res.bearing_rad, truth.bearing_rad) > 40.0


def test_tilt_corrected_front_end_unfolds_corrected(images):
    camera = calibrated_robot_camera("half")
    unfolder = Unfolder(camera, UnfoldParams(interpolation="bilinear"))
    tilt = (math.radians(2.0), math.radians(90.0))
    corrected = TiltCorrectedMinWarping(MinWarping(), FixedTilt(*tilt), camera, unfolder)
    fe: PoseFrontEnd = TiltCorrectedFrontEnd(corrected)
    snap_img, cur_img, _ = images[0]
    view = fe.prepare(cur_img)
    ref = corrected.prepare(cur_img)
    np.testing.assert_array_equal(view.unfolded, unfolder.unfold(cur_img, tilt))
    np.testing.assert_array_equal(view.image.edges, ref.prepared.edges)
    assert view.tilt == pytest.approx(tilt) and view.tilt_estimate is not None
    snap = fe.prepare(snap_img)
    assert (
        fe.estimate(view, snap)
        == corrected.estimate(ref, corrected.prepare(snap_img)).relative_pose
    )


def test_tilts_below_the_threshold_are_not_corrected(images):
    camera = calibrated_robot_camera("half")
    unfolder = Unfolder(camera, UnfoldParams(interpolation="bilinear"))
    tilt = (math.radians(2.0), math.radians(90.0))
    corrected = TiltCorrectedMinWarping(MinWarping(), FixedTilt(*tilt), camera, unfolder)
    img = images[0][1]
    above = TiltCorrectedFrontEnd(corrected, min_tilt_rad=math.radians(1.0)).prepare(img)
    np.testing.assert_array_equal(above.unfolded, unfolder.unfold(img, tilt))
    assert above.tilt == pytest.approx(tilt)
    below = TiltCorrectedFrontEnd(corrected, min_tilt_rad=math.radians(2.5)).prepare(img)
    np.testing.assert_array_equal(below.unfolded, unfolder.unfold(img, None))
    assert below.tilt is None and below.tilt_estimate is not None
    with pytest.raises(InputError, match="min_tilt_rad"):
        TiltCorrectedFrontEnd(corrected, min_tilt_rad=-0.1)


def test_blank_image_gives_no_estimate(front_end, images):
    camera = calibrated_robot_camera("half")
    blank = front_end.prepare(np.full((camera.height, camera.width), 128, np.uint8))
    assert blank.edge_columns == 0
    good = front_end.prepare(images[0][0])
    with pytest.raises(RelativePoseFailure, match="too-few-data") as info:
        front_end.estimate(good, blank)
    assert info.value.n_matches == 0
    assert good.edge_columns > 250


def test_bad_inputs_are_rejected(front_end, images):
    with pytest.raises(InputError, match="min_edge_columns"):
        FrontEndParams(min_edge_columns=0)
    with pytest.raises(InputError, match="Prepared"):
        front_end.estimate(images[0][0], images[0][1])
    with pytest.raises(InputError, match="unfold_params"):
        MinWarpingFrontEnd(
            calibrated_robot_camera("half"), unfold_params=UnfoldParams(width_px=144)
        )
    assert isinstance(front_end.prepare(images[0][0]), Prepared)
