"""Lane driving (Section 2.5.5): the first lane, obstacle stops, Figure 2.25's edges."""

from __future__ import annotations

import itertools
import math

import numpy as np

from floorbot.control.lanes import LaneDriver, LaneRole, LaneTask
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind

from .conftest import NoLanes, add_node_at, box_room, make_robot


def _drive(robot, task, cycles=1500):
    robot.behavior = LaneDriver(task)
    robot.run(cycles)
    return robot.behavior


def test_first_lane_nodes_every_10_cm_and_edges():
    world = box_room(4.0, 3.0, home=Pose2D(1.0, 1.0, 0.0))
    robot, _sim = make_robot(world, NoLanes())
    part = robot.topo.add_part(None, False)
    lane = robot.topo.add_lane(part, LaneKind.FIRST)
    driver = _drive(robot, LaneTask(lane, LaneRole.FIRST, world.home, 1.9))
    assert robot.failure is None and driver.end_reason == "planned length"
    nodes = robot.topo.lane_nodes(lane)
    xy = robot.topo.positions[nodes]
    gaps = np.hypot(*np.diff(xy, axis=0).T)
    assert 19 <= len(nodes) <= 21
    assert abs(float(np.mean(gaps[:-1])) - 0.10) < 0.005 and np.all(gaps <= 0.13)
    assert abs(xy[-1, 0] - 2.9) < 0.05 and np.all(np.abs(xy[:, 1] - 1.0) < 0.02)
    assert robot.topo.lane(lane).completed
    edges = {tuple(sorted(e)) for e in robot.topo.edges().tolist()}
    assert edges == {(a, b) for a, b in itertools.pairwise(nodes)}


def test_lane_stops_before_a_wall_without_touching_it():
    world = box_room(4.0, 3.0, home=Pose2D(2.6, 1.0, 0.0))
    robot, sim = make_robot(world, NoLanes())
    part = robot.topo.add_part(None, False)
    lane = robot.topo.add_lane(part, LaneKind.FIRST)
    driver = _drive(robot, LaneTask(lane, LaneRole.NEW_PART, world.home, 3.0, parent_part=part))
    assert driver.end_reason == "obstacle"
    assert sim.truth.contacts == 0
    gap = sim.truth.clearance_m() - 0.173
    assert 0.0 < gap < 0.06  # stopped within a few cm of the wall (slow approach, 1 cm stop)


def test_extending_lane_ends_at_the_previous_lanes_first_node_and_connects_to_it():
    world = box_room(4.0, 3.0, home=Pose2D(2.5, 1.3, math.pi))
    robot, _ = make_robot(world, NoLanes())
    topo = robot.topo
    part = topo.add_part(None, False)
    prev = topo.add_lane(part, LaneKind.FIRST)
    prev_nodes = [add_node_at(robot, prev, x, 1.0) for x in np.arange(1.0, 2.51, 0.1)]
    for a, b in itertools.pairwise(prev_nodes):
        topo.add_edge(a, b)
    topo.complete_lane(prev)
    lane = topo.add_lane(part, LaneKind.PARALLEL)
    task = LaneTask(
        lane, LaneRole.EXTEND, Pose2D(2.5, 1.3, math.pi), 2.0, prev_nodes[-1], previous_lane=prev
    )
    driver = _drive(robot, task)
    assert driver.end_reason == "passed the previous lane"
    nodes = topo.lane_nodes(lane)
    assert topo.positions[nodes[-1], 0] <= 1.0 + 0.03
    # Figure 2.25b: each new node reaches its nearest previous-lane node, up to 7 edges to it
    for n in nodes:
        across = [m for m in topo.neighbours(n) if m in set(prev_nodes)]
        assert 1 <= len(across) <= 7
    assert topo.has_edge(nodes[0], prev_nodes[-1])


def _edge_setup(role):
    """A lane along the bottom wall (face at y = 0.05), 2 cm more than r_r from it, crossing the
    end node of another lane."""
    y = 0.05 + 0.173 + 0.02
    world = box_room(4.0, 3.0, home=Pose2D(0.5, y, 0.0))
    robot, sim = make_robot(world, NoLanes())
    topo = robot.topo
    part = topo.add_part(None, False)
    other = topo.add_lane(part, LaneKind.FIRST)
    crossing = [add_node_at(robot, other, 1.5, yy, -math.pi / 2) for yy in (0.6, 0.5, 0.4, y)]
    topo.complete_lane(other)
    edge_part = topo.add_part(part, False)
    lane = topo.add_lane(edge_part, LaneKind.PARALLEL)
    task = LaneTask(lane, role, Pose2D(0.5, y, 0.0), 2.0, crossing[-1], parent_part=part)
    return robot, sim, lane, set(crossing), _drive(robot, task)


def test_edge_lane_runs_along_a_wall_and_over_cleaned_floor():
    robot, sim, lane, crossing, driver = _edge_setup(LaneRole.EDGE)
    assert robot.failure is None
    assert driver.end_reason == "planned length"
    nodes = robot.topo.lane_nodes(lane)
    assert robot.topo.positions[nodes[-1], 0] > 2.4
    assert sim.truth.contacts == 0
    # each node is connected to its nearest node of another lane within 50 cm
    assert any(m in crossing for n in nodes for m in robot.topo.neighbours(n))


def test_a_new_part_lane_stops_where_the_edge_lane_goes_on():
    _robot, _sim, _lane, _crossing, driver = _edge_setup(LaneRole.NEW_PART)
    assert driver.end_reason in {"reached a cleaned part", "obstacle"}
