"""Tests for floorbot.control.relpose_source (the narrow interface the automatons use).

The min-warping source on rendered camera frames is tested with the simulator in
``tests/sim/test_minwarping_source.py``; here a recording front end checks the source's own
logic, and a synthetic panorama the real front end's estimate through it.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.control.relpose_source import (
    CurrentView,
    MinWarpingSource,
    NodeView,
    RelativePoseSource,
)
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, TopoMap
from floorbot.robot_io import ContactReading, DeferredImage, SensorFrame
from floorbot.vision.frontend import MinWarpingFrontEnd, Prepared
from floorbot.vision.minwarp import MinWarping, RelativePose
from floorbot.vision.ransac import RansacFailure
from floorbot.vision.relpose import RelativePoseFailure


def frame(cycle: int, camera: np.ndarray | None) -> SensorFrame:
    contact = ContactReading(
        np.zeros(4), math.nan, math.nan, 0.0, False, np.zeros((0, 2)), np.zeros(0)
    )
    return SensorFrame(
        cycle, np.zeros(2, np.int64), contact, np.zeros((0, 2)), np.zeros(0), None, camera
    )


def panorama(seed: int) -> np.ndarray:
    """A (48, 288) panorama of random vertical structure (smooth columns, distinct edges)."""
    rng = np.random.default_rng(seed)
    cols = rng.integers(0, 256, (6, 288)).astype(np.float64)
    rows = np.linspace(0, 5, 48)
    img = np.array([np.interp(rows, np.arange(6), cols[:, j]) for j in range(288)]).T
    return np.clip(img, 0, 255).astype(np.uint8)


class RecordingFrontEnd:
    """A PoseFrontEnd that records its calls and answers with a fixed pose."""

    def __init__(self) -> None:
        self.mw = MinWarping()
        self.prepared_unfolded = 0
        self.predictions: list[RelativePose | None] = []
        self.fail = False

    def prepare(self, camera_image: np.ndarray) -> Prepared:
        return self.prepare_unfolded(camera_image[:48, :288])

    def prepare_unfolded(self, unfolded: np.ndarray) -> Prepared:
        self.prepared_unfolded += 1
        return Prepared(unfolded, self.mw.prepare(unfolded))

    def estimate(self, current, snapshot, prediction=None) -> RelativePose:
        self.predictions.append(prediction)
        if self.fail:
            raise RelativePoseFailure(RansacFailure.TOO_FEW_DATA, "min-warping", "", 0)
        return RelativePose(0.25, -0.5)


def node(i: int, unfolded: np.ndarray | None, prediction: RelativePose | None = None) -> NodeView:
    return NodeView(i, 10 * i, Pose2D(0.1 * i, 0.0, 0.0), np.zeros((3, 3)), unfolded, prediction)


def test_no_camera_no_view_and_a_view_keeps_the_unfolded_image():
    fe = RecordingFrontEnd()
    source: RelativePoseSource = MinWarpingSource(fe)
    assert source.observe(frame(1, None)) is None
    img = np.tile(panorama(0), (2, 3))
    view = source.observe(frame(2, img))
    assert view is not None and view.cycle == 2
    np.testing.assert_array_equal(view.unfolded, img[:48, :288])
    assert CurrentView(3).unfolded is None


def test_prediction_is_passed_only_with_the_restricted_search():
    img = panorama(1)
    pred = RelativePose(0.1, 0.2)
    fe = RecordingFrontEnd()
    cur = MinWarpingSource(fe).observe(frame(5, img))
    assert MinWarpingSource(fe).estimate(cur, node(0, img, pred)) == RelativePose(0.25, -0.5)
    assert MinWarpingSource(fe, use_prediction=False).estimate(cur, node(0, img, pred))
    assert fe.predictions == [pred, None]


def test_a_deferred_camera_image_is_taken_only_when_the_view_is_used():
    fe = RecordingFrontEnd()
    source = MinWarpingSource(fe)
    taken: list[int] = []

    def capture() -> np.ndarray:
        taken.append(1)
        return panorama(7)

    unused = source.observe(frame(4, DeferredImage(capture)))
    assert unused is not None and unused.has_image and taken == [] and fe.prepared_unfolded == 0
    deferred = DeferredImage(capture)
    cur = source.observe(frame(5, deferred))
    assert cur is not None and source.estimate(cur, node(0, panorama(8))) is not None
    assert taken == [1] and deferred.taken
    np.testing.assert_array_equal(cur.unfolded, panorama(7))
    source.estimate(cur, node(1, panorama(9)))
    assert taken == [1] and source.counts == {"prepared": 1, "prepared_nodes": 2, "estimates": 2}
    with pytest.raises(InputError, match="not both"):
        CurrentView(1, cur.view, prepare=lambda: cur.view)


def test_node_images_are_prepared_once_and_cached_lru():
    fe = RecordingFrontEnd()
    source = MinWarpingSource(fe, node_cache_size=2)
    cur = source.observe(frame(5, panorama(2)))
    assert cur is not None and cur.view is not None  # the current view is prepared on first use
    fe.prepared_unfolded = 0
    images = [panorama(10 + i) for i in range(3)]
    for i in (0, 1, 0, 1, 0):
        source.estimate(cur, node(i, images[i]))
    assert fe.prepared_unfolded == 2
    source.estimate(cur, node(2, images[2]))  # evicts node 1, the least recently used
    source.estimate(cur, node(0, images[0]))
    assert fe.prepared_unfolded == 3
    source.estimate(cur, node(1, images[1]))
    assert fe.prepared_unfolded == 4


def test_missing_images_and_failures_give_none():
    fe = RecordingFrontEnd()
    source = MinWarpingSource(fe)
    cur = source.observe(frame(5, panorama(3)))
    assert source.estimate(cur, node(0, None)) is None
    assert source.estimate(CurrentView(6), node(1, panorama(4))) is None
    fe.fail = True
    assert source.estimate(cur, node(2, panorama(5))) is None
    assert source.failures == 1
    with pytest.raises(InputError, match="node_cache_size"):
        MinWarpingSource(fe, node_cache_size=0)


def test_node_view_prediction_and_observation():
    cloud = np.array([[1.0, 1.0, 0.5], [1.1, 1.0, 0.5]])
    nv = NodeView.predicted(7, 70, Pose2D(1.0, 1.0, 0.5), cloud, Pose2D(1.0, 2.0, 1.0))
    assert nv.prediction == RelativePose.from_poses(Pose2D(1.0, 1.0, 0.5), Pose2D(1.0, 2.0, 1.0))
    obs = nv.observation(RelativePose(0.3, 0.4))
    assert obs.node_pose == nv.pose and obs.measured == RelativePose(0.3, 0.4)
    np.testing.assert_array_equal(obs.node_particles, cloud)


def test_the_real_front_end_through_the_source_on_a_rotated_panorama():
    """A pure rotation of the robot shifts the panorama's columns; min-warping recovers it
    through the source from a stored unfolded node image (no renderer needed)."""
    fe = MinWarpingFrontEnd(calibrated_robot_camera("half"))
    source = MinWarpingSource(fe)
    stored = panorama(6)
    turned = np.roll(stored, -12, axis=1)  # turned 12 columns = 15° counter-clockwise
    cur = CurrentView(9, fe.prepare_unfolded(turned))
    est = source.estimate(cur, node(0, stored, RelativePose(0.0, math.radians(10.0))))
    assert est is not None
    assert math.degrees(est.orientation_rad) == pytest.approx(15.0, abs=1e-9)


def test_node_view_from_the_map():
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    cloud = np.array([[0.5, 0.25, 0.125], [0.75, 0.25, 0.125]])
    img = panorama(7)
    a = topo.add_node(Pose2D(0.625, 0.25, 0.125), 40, lane, cloud, unfolded=img)
    b = topo.add_node(Pose2D(1.0, 0.25, 0.0), 45, lane)
    current = Pose2D(1.0, 1.0, 1.0)
    va = NodeView.from_map(topo, a, current)
    assert (va.node_id, va.created_cycle, va.pose) == (a, 40, Pose2D(0.625, 0.25, 0.125))
    np.testing.assert_array_equal(va.particles, cloud)
    np.testing.assert_array_equal(va.unfolded, img)
    assert va.prediction == RelativePose.from_poses(va.pose, current)
    vb = NodeView.from_map(topo, b, current)
    assert vb.unfolded is None
    np.testing.assert_array_equal(vb.particles, [[1.0, 0.25, 0.0]])
    vb.observation(RelativePose(0.0, 0.0))  # a valid observation for the filter
