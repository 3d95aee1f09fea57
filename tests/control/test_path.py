"""Path following, the off-map approach, the shortcut and obstacle avoidance (Section 2.5.4)."""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from floorbot.control.behavior import FailureReason
from floorbot.control.params import ControlParams, PathParams
from floorbot.control.path import DEFAULT_RECOVERIES, PathFollower, Recovery
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.mapping import LaneKind
from floorbot.world import furniture as F

from .conftest import NoLanes, add_node_at, box_room, make_robot


def _line_of_nodes(robot, xs, y):
    part = robot.topo.add_part(None, False)
    lane = robot.topo.add_lane(part, LaneKind.FIRST)
    ids = [add_node_at(robot, lane, x, y) for x in xs]
    for a, b in itertools.pairwise(ids):
        robot.topo.add_edge(a, b)
    return ids


def test_follows_nodes_to_an_off_map_goal():
    world = box_room(4.0, 3.0, home=Pose2D(0.6, 1.0, 0.0))
    robot, sim = make_robot(world, NoLanes())
    ids = _line_of_nodes(robot, np.arange(0.6, 2.61, 0.25), 1.0)
    follower = PathFollower(ids, np.array([2.8, 1.6]), math.pi / 2, recoveries=DEFAULT_RECOVERIES)
    robot.behavior = follower
    robot.run(900)
    assert robot.finished and robot.failure is None
    assert np.hypot(*(robot.pose.xy - [2.8, 1.6])) <= 0.02 + 1e-9
    assert abs(float(wrap_angle(robot.pose.theta - math.pi / 2))) <= math.radians(2.5)
    true = sim.truth.pose
    assert np.hypot(true.x - 2.8, true.y - 1.6) < 0.05  # dead reckoning stays close here
    # the shortcut (Figure 2.22b) skipped the last nodes: not every node was visited
    visited = [i for i in ids if len(robot.topo.node(i).timestamps) > 1]
    assert ids[-1] not in visited
    assert follower.recoveries_used == []


def test_blocked_edge_is_avoided_by_the_recovery_table():
    cabinet = F.cabinet((2.0, 1.0), size=(0.1, 0.1), label="box")
    world = box_room(4.0, 3.0, home=Pose2D(0.6, 1.0, 0.0), furniture=(cabinet,))
    robot, sim = make_robot(world, NoLanes())
    ids = _line_of_nodes(robot, [0.6, 3.2], 1.0)  # an edge straight through the cabinet
    follower = PathFollower(ids, None, None)
    robot.behavior = follower
    robot.run(3000)
    assert robot.failure is None, robot.failure
    assert follower.recoveries_used[:2] == [Recovery.REBUILD_OBSTACLE_MAP, Recovery.VFH]
    assert np.hypot(*(robot.pose.xy - [3.2, 1.0])) <= 0.05 + 1e-9  # node tolerance
    assert np.hypot(*(sim.truth.pose.xy - [3.2, 1.0])) < 0.25  # dead reckoning after contacts


def test_unreachable_goal_is_marked_unusable():
    wall = F.cabinet((2.0, 1.5), size=(0.3, 3.2), label="partition")
    world = box_room(4.0, 3.0, home=Pose2D(0.6, 1.0, 0.0), furniture=(wall,))
    robot, _ = make_robot(world, NoLanes())
    ids = _line_of_nodes(robot, [0.6, 3.2], 1.0)
    follower = PathFollower(ids, None, None)
    robot.behavior = follower
    robot.run(4000)
    assert robot.failure is not None
    assert robot.failure.reason.value == "no_path"
    assert robot.topo.node(ids[-1]).unusable
    assert robot.topo.is_blocked(ids[0], ids[1])
    assert follower.recoveries_used == list(DEFAULT_RECOVERIES)


def test_empty_path_is_an_error():
    with pytest.raises(ValueError):
        PathFollower([])


def _approach_along_a_wall(params=None, recoveries=DEFAULT_RECOVERIES):
    """A lane start 30 cm along a wall from a lane end 1 cm before it; the mapped wall points
    lie 1.3 cm inside the true wall (the map's noise), 17.0 cm from the approach line."""
    x = 3.95 - 0.173 - 0.01  # the wall's face is at x = 3.95
    world = box_room(4.0, 3.0, home=Pose2D(x, 1.0, math.pi / 2))
    robot, sim = make_robot(world, NoLanes(), params=params)
    (node,) = _line_of_nodes(robot, [x], 1.0)
    ys = np.arange(0.6, 1.8, 0.01)
    robot.obstacles.add_points(np.c_[np.full(len(ys), x + 0.170), ys], np.ones(len(ys)), 0)
    follower = PathFollower([node], np.array([x, 1.3]), math.pi / 2, recoveries=recoveries)
    robot.behavior = follower
    robot.run(600)
    return robot, sim, x


def test_off_map_approach_runs_along_a_wall_with_map_noise():
    robot, sim, x = _approach_along_a_wall()
    assert robot.finished and robot.failure is None, robot.failure
    assert np.hypot(*(robot.pose.xy - [x, 1.3])) <= 0.02 + 1e-9
    assert sim.truth.pose.x < 3.95 - 0.173  # it did not drive into the wall


def test_off_map_approach_with_the_full_disc_is_blocked_by_the_same_points():
    params = ControlParams(path=PathParams(approach_disc_shrink_m=1e-6))
    robot, _, _ = _approach_along_a_wall(params, recoveries=())  # the check alone, no scan
    assert robot.failure is not None
    assert robot.failure.reason is FailureReason.LANE_START_UNREACHABLE


def _approach_past(furniture=(), recoveries=DEFAULT_RECOVERIES):
    """An off-map goal 50 cm ahead; a dense cluster of mapped laser points (weight 0.7, the
    simulator's) 35 cm ahead."""
    world = box_room(4.0, 3.0, home=Pose2D(1.0, 1.0, 0.0), furniture=furniture)
    robot, _ = make_robot(world, NoLanes())
    (node,) = _line_of_nodes(robot, [1.0], 1.0)
    robot.obstacles.add_points(np.tile([1.35, 1.0], (6, 1)), np.full(6, 0.7), 0)
    follower = PathFollower([node], np.array([1.5, 1.0]), 0.0, recoveries=recoveries)
    robot.behavior = follower
    robot.run(1500)
    return robot, follower


def test_false_points_before_an_off_map_goal_are_cleared_by_a_scan():
    robot, follower = _approach_past()
    assert robot.failure is None, robot.failure
    assert follower.recoveries_used == [Recovery.REBUILD_OBSTACLE_MAP]
    assert np.hypot(*(robot.pose.xy - [1.5, 1.0])) <= 0.02 + 1e-9
    robot, _ = _approach_past(recoveries=())  # no scan: the points stand
    assert robot.failure is not None
    assert robot.failure.reason is FailureReason.LANE_START_UNREACHABLE


def test_a_real_obstacle_before_an_off_map_goal_stays_after_the_scan():
    post = F.cabinet((1.37, 1.0), size=(0.06, 0.06), label="post")
    robot, follower = _approach_past(furniture=(post,))
    assert robot.failure is not None
    assert robot.failure.reason is FailureReason.LANE_START_UNREACHABLE
    assert follower.recoveries_used == [Recovery.REBUILD_OBSTACLE_MAP]
    # the scan deleted nothing: the mapped points at the post are alive
    d = np.hypot(*(robot.obstacles.points_world - [1.35, 1.0]).T)
    assert np.any(robot.obstacles.alive & (d < 0.01))
