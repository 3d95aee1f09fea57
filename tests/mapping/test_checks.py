from __future__ import annotations

import numpy as np
import pytest
from sklearn.cluster import DBSCAN

from floorbot.body import RobotGeometry
from floorbot.errors import InputError
from floorbot.mapping import (
    ObstacleMapParams,
    corridor_free_length,
    dense_obstacle_mask,
    fast_obstacle_check,
    obstacle_free_length,
    swept_free_length,
)

R_R = RobotGeometry().radius_m


def test_two_points_of_0_7_do_not_form_a_cluster_three_do() -> None:
    two = np.array([[1.0, 0.0], [1.05, 0.0]])
    assert not dense_obstacle_mask(two, [0.7, 0.7]).any()
    three = np.array([[1.0, 0.0], [1.05, 0.0], [1.02, 0.04]])
    assert dense_obstacle_mask(three, [0.7, 0.7, 0.7]).all()


def test_cluster_needs_the_points_within_the_radius() -> None:
    # three points of 0.7 on a line 0.11 m apart: no point has 2.0 within 10 cm
    line = np.array([[0.0, 0.0], [0.11, 0.0], [0.22, 0.0]])
    assert not dense_obstacle_mask(line, [0.7] * 3).any()
    # the middle one at 0.09 m from both: it is a core with 2.1, its neighbours join it
    line = np.array([[0.0, 0.0], [0.09, 0.0], [0.18, 0.0]])
    assert dense_obstacle_mask(line, [0.7] * 3).all()


def test_weights_count_not_points() -> None:
    pts = np.array([[0.0, 0.0], [0.02, 0.0]])
    assert dense_obstacle_mask(pts, [1.0, 1.0]).all()  # 2.0 reaches w_min
    assert not dense_obstacle_mask(pts, [1.0, 0.99]).any()
    # an isolated point beside a cluster is rejected, the cluster kept
    pts = np.array([[0.0, 0.0], [0.01, 0.0], [0.02, 0.0], [0.5, 0.5]])
    np.testing.assert_array_equal(dense_obstacle_mask(pts, [0.7] * 4), [1, 1, 1, 0])


def test_dense_mask_empty_and_bad_input() -> None:
    assert dense_obstacle_mask(np.zeros((0, 2)), np.zeros(0)).shape == (0,)
    with pytest.raises(InputError):
        dense_obstacle_mask(np.zeros((3, 2)), np.ones(2))
    with pytest.raises(InputError):
        dense_obstacle_mask(np.zeros((3, 3)), np.ones(3))


def _sweep(points: np.ndarray, length: float = 1.0, heading: float = 0.0) -> float:
    return swept_free_length((0.0, 0.0), heading, length, points, R_R, 0.6 * R_R)


def test_obstacle_at_half_radius_ignored_at_0_7_radius_blocks() -> None:
    assert _sweep(np.array([[0.5 * R_R, 0.0]])) == 1.0
    assert _sweep(np.array([[0.7 * R_R, 0.0]])) == 0.0


def test_free_length_of_a_point_ahead_and_beside() -> None:
    assert _sweep(np.array([[0.8, 0.0]])) == pytest.approx(0.8 - R_R)
    v = 0.1
    assert _sweep(np.array([[0.8, v]])) == pytest.approx(0.8 - np.sqrt(R_R**2 - v**2))
    # outside the swept band, behind the robot, or beyond the move's end: free
    assert _sweep(np.array([[0.5, R_R + 0.001]])) == 1.0
    assert _sweep(np.array([[-0.7 * R_R, 0.0]])) == 1.0
    assert _sweep(np.array([[1.0 + R_R + 0.01, 0.0]])) == 1.0
    # the swept area ends with the robot's disc: a point just inside its leading edge blocks
    assert _sweep(np.array([[1.0 + R_R - 0.01, 0.0]])) == pytest.approx(1.0 - 0.01)


def test_sweep_follows_the_heading_and_takes_the_nearest_obstacle() -> None:
    pts = np.array([[0.0, 0.9], [0.0, 0.6], [0.6, 0.0]])
    assert _sweep(pts, heading=np.pi / 2) == pytest.approx(0.6 - R_R)
    assert _sweep(np.zeros((0, 2))) == 1.0
    with pytest.raises(InputError):
        _sweep(pts, length=-1.0)


def test_fast_check_total_weight_exceeds_threshold() -> None:
    pts = np.array([[0.2, 0.0], [0.0, 0.2], [-0.2, 0.0]])
    radius = R_R + 0.10
    assert fast_obstacle_check(pts, [0.7, 0.7, 0.7], (0.0, 0.0), radius, 2.0)
    assert not fast_obstacle_check(pts, [0.7, 0.7, 0.6], (0.0, 0.0), radius, 2.0)  # 2.0 only
    assert not fast_obstacle_check(pts, [0.7] * 3, (1.0, 1.0), radius, 2.0)
    assert not fast_obstacle_check(np.zeros((0, 2)), np.zeros(0), (0.0, 0.0), radius, 2.0)


def test_full_check_two_points_do_not_block_three_do() -> None:
    start, heading = (0.0, 0.0), 0.0
    two = np.array([[0.6, 0.0], [0.62, 0.03]])
    assert obstacle_free_length(two, [0.7, 0.7], start, heading, 1.0, R_R) == 1.0
    three = np.vstack([two, [[0.61, -0.03]]])
    assert obstacle_free_length(three, [0.7] * 3, start, heading, 1.0, R_R) == pytest.approx(
        0.6 - R_R
    )


def test_full_check_on_the_candidates_gives_dbscan_on_everything() -> None:
    rng = np.random.default_rng(5)
    outcomes = set()
    for trial in range(60):
        n = int(rng.integers(20, 400))
        pts = rng.uniform(-1.5, 1.5, size=(n, 2))
        w = rng.choice([0.7, 1.0], size=n) if trial % 2 else np.full(n, 0.7)
        heading = float(rng.uniform(-np.pi, np.pi))
        full = swept_free_length(
            (0.0, 0.0), heading, 1.2, pts[dense_obstacle_mask(pts, w)], R_R, 0.6 * R_R
        )
        assert obstacle_free_length(pts, w, (0.0, 0.0), heading, 1.2, R_R) == full
        raw = swept_free_length((0.0, 0.0), heading, 1.2, pts, R_R, 0.6 * R_R)
        outcomes.add((full == 1.2, full == raw))
    # free moves, moves limited by the first raw point, and moves where DBSCAN removed it
    assert outcomes >= {(True, False), (False, True), (False, False)}


def test_uniform_weights_take_the_counting_path_with_the_same_result() -> None:
    rng = np.random.default_rng(9)
    for weight in (0.7, 1.0, 0.5, 0.3):
        pts = rng.uniform(0, 2.0, size=(300, 2))
        w = np.full(300, weight)
        fast = dense_obstacle_mask(pts, w)
        # the same points with one weight nudged by 1e-9 take the weighted path
        w2 = w.copy()
        w2[0] += 1e-9
        np.testing.assert_array_equal(fast, dense_obstacle_mask(pts, w2))
        assert 0 < fast.sum() < 300


@pytest.mark.parametrize("weighted", [False, True])
def test_dense_mask_is_scikit_learns_dbscan(weighted: bool) -> None:
    # the compiled grid-hash kernel against scikit-learn's DBSCAN (labels != -1), on sets from
    # a few points to hundreds, compact and spread, far from the origin, and snapped to a 2 cm
    # lattice (many pairs within rounding of the 10 cm radius)
    rng = np.random.default_rng(11)
    for trial in range(150):
        n = int(rng.integers(1, 300))
        scale = float(rng.choice([0.15, 0.6, 4.0]))
        pts = rng.uniform(-scale, scale, size=(n, 2)) + rng.uniform(-30.0, 30.0, size=2)
        if trial % 3 == 0:
            pts = np.round(pts / 0.02) * 0.02
        if weighted:
            w = rng.choice([0.35, 0.7, 1.0, 1.4, 2.1], size=n)
            ref = DBSCAN(eps=0.1, min_samples=1).fit(pts, sample_weight=w / 2.0).labels_ != -1
        else:
            w = np.full(n, 0.7)
            ref = DBSCAN(eps=0.1, min_samples=3).fit(pts).labels_ != -1
        np.testing.assert_array_equal(dense_obstacle_mask(pts, w, 0.1, 2.0), ref)


def test_corridor_check_gives_dbscan_on_everything_then_the_sweep() -> None:
    params = ObstacleMapParams()
    rng = np.random.default_rng(6)
    outcomes = set()
    for trial in range(300):
        n = int(rng.integers(0, 300))
        centre = rng.uniform(-20.0, 20.0, size=2)
        pts = rng.uniform(-1.5, 1.5, size=(n, 2)) + centre
        w = rng.choice([0.7, 1.0], size=n) if trial % 2 else np.full(n, 0.7)
        start = centre + rng.uniform(-0.3, 0.3, size=2)
        heading, length = float(rng.uniform(-4.0, 4.0)), float(rng.uniform(0.0, 1.5))
        dense = pts[dense_obstacle_mask(pts, w)] if n else pts
        full = swept_free_length(start, heading, length, dense, R_R, 0.6 * R_R)
        assert corridor_free_length(pts, w, start, heading, length, R_R, params) == full
        outcomes.add((full == length, full == 0.0))
    assert outcomes == {(True, False), (False, True), (False, False)}
