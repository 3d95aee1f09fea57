"""The cleaning mission and the main loop on a box room (first lane, meander, home)."""

from __future__ import annotations

import itertools
import math

import numpy as np

from floorbot.control.behavior import FailureReason

from .conftest import Meander, NoLanes, box_room, make_robot


def test_no_lane_left_returns_home_after_the_first_lane():
    world = box_room()
    robot, sim = make_robot(world, NoLanes())
    robot.run(2000)
    assert robot.finished and robot.failure is None
    assert robot.mission.returned_home and robot.mission.lanes_driven == 1
    home = world.home
    assert np.hypot(sim.truth.pose.x - home.x, sim.truth.pose.y - home.y) < 0.05
    assert robot.topo.n_lanes == 1 and robot.topo.lane(0).completed
    # the log holds one estimate per cycle, the phases in mission order
    phases = robot.log.phases
    assert len(phases) == len(robot.log.cycles) == robot.log.estimates_array().shape[0]
    order = [p for i, p in enumerate(phases) if i == 0 or phases[i - 1] != p]
    assert order[0] == "first_lane" and order[-1] == "done" and "home" in order


def test_meander_covers_the_room_and_returns():
    world = box_room()
    robot, sim = make_robot(world, Meander(2.75))
    robot.run(6000)
    assert robot.failure is None and robot.mission.returned_home
    assert robot.mission.lanes_driven >= 8
    assert sim.truth.coverage().coverage > 0.45
    lanes = [robot.topo.lane(i) for i in range(robot.topo.n_lanes)]
    assert all(lane.completed for lane in lanes)
    # every parallel lane runs antiparallel to its predecessor, 30 cm beside it
    pos = robot.topo.positions
    for a, b in itertools.pairwise(lanes):
        da = pos[a.nodes[-1]] - pos[a.nodes[0]]
        db = pos[b.nodes[-1]] - pos[b.nodes[0]]
        assert math.cos(math.atan2(da[1], da[0]) - math.atan2(db[1], db[0])) < -0.99
        assert abs(np.mean(pos[b.nodes, 1]) - np.mean(pos[a.nodes, 1]) - 0.30) < 0.03


def test_time_limit_is_a_typed_failure():
    robot, _ = make_robot(box_room(), Meander(2.75))
    failure = robot.run(50)
    assert failure is not None and failure.reason is FailureReason.TIME_LIMIT
    assert robot.finished


class _OnePlan:
    """After the first lane: the one plan ``make(ctx)`` returns, then no lane left."""

    def __init__(self, make) -> None:
        self.make = make
        self.given = False

    def next_lane(self, ctx, current_part):
        if self.given:
            return None
        self.given = True
        return self.make(ctx)


def _edge_lane_along_the_bottom_wall(ctx):
    from floorbot.control.mission import LanePlan
    from floorbot.geometry import Pose2D
    from floorbot.mapping import LaneKind

    first = ctx.topo.lane_nodes(0)
    path = ctx.plan_path(ctx.topo.last_node, first[0])
    start = Pose2D(1.0, 0.05 + 0.173 + 0.06, 0.0)
    return LanePlan(LaneKind.PARALLEL, start, 1.0, first[0], None, path, edge=True)


def _new_part_behind_the_bottom_wall(ctx):
    from floorbot.control.mission import LanePlan
    from floorbot.geometry import Pose2D
    from floorbot.mapping import LaneKind

    first = ctx.topo.lane_nodes(0)
    start = Pose2D(1.0, -0.4, 0.0)
    return LanePlan(LaneKind.PARALLEL, start, 1.0, first[0], None, [first[-1], first[0]])


def test_an_edge_plan_is_driven_as_an_edge_lane_of_a_new_part():
    world = box_room()  # home (1.0, 0.5) facing +x: the first lane runs at y = 0.5
    robot, _sim = make_robot(world, _OnePlan(_edge_lane_along_the_bottom_wall))
    robot.run(8000)
    assert robot.failure is None and robot.mission.returned_home
    assert robot.mission.edge_lanes == [1]
    topo = robot.topo
    assert topo.lane(1).part != topo.lane(0).part
    assert robot.mission.lanes_driven == 2
    # the activity log: what the robot did, in order, each from the cycle it began
    acts = [a for _c, a in robot.mission.activity_log]
    assert acts[0] == "lane" and acts[-1] == "home"
    assert acts.index("travel_edge") < acts.index("edge_lane") < acts.index("home")
    cycles = [c for c, _a in robot.mission.activity_log]
    assert cycles == sorted(cycles)


def test_a_failed_travel_is_logged_as_failed():
    robot, _sim = make_robot(box_room(), _OnePlan(_new_part_behind_the_bottom_wall))
    robot.run(8000)
    assert robot.failure is None and robot.mission.returned_home
    assert robot.mission.plans_failed == 1
    acts = [a for _c, a in robot.mission.activity_log]
    assert "travel_new_part_failed" in acts and "travel_new_part" not in acts
    assert "lane" in acts and acts[-1] == "home"
