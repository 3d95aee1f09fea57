"""MapPlanner (control.planners): the planning package behind the control's interfaces."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from floorbot.control.planners import MapPlanner
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, ObstacleMap, TopoMap
from floorbot.planning.edges import EdgeParams


@dataclass
class _Ctx:
    topo: TopoMap
    pose: Pose2D
    trajectory: np.ndarray

    def estimated_trajectory(self) -> np.ndarray:
        return self.trajectory


def _room_map():
    """Two lanes along x in a 2 x 1 m room (faces at 0 and 2, 0 and 1), walls seen 3 times."""
    topo, obs = TopoMap(), ObstacleMap()
    part = topo.add_part(None, False)
    traj = []
    cycle = 0
    for k, y in enumerate((0.35, 0.65)):
        lane = topo.add_lane(part, LaneKind.FIRST if k == 0 else LaneKind.PARALLEL)
        xs = np.arange(0.3, 1.71, 0.1)
        theta = 0.0 if k == 0 else math.pi
        if k:
            xs = xs[::-1]
        for x in xs:
            topo.add_node(Pose2D(float(x), y, theta), cycle, lane)
            cycle += 4
            traj.append((float(x), y, theta))
        if k:
            topo.add_edge(topo.lane_nodes(0)[-1], topo.lane_nodes(1)[0])
        for a, b in zip(topo.lane_nodes(lane)[:-1], topo.lane_nodes(lane)[1:], strict=True):
            topo.add_edge(a, b)
        topo.complete_lane(lane)
    s = np.arange(0.0, 2.0001, 0.02)
    t = np.arange(0.0, 1.0001, 0.02)
    walls = np.concatenate([
        np.column_stack((s, 0 * s)), np.column_stack((s, 0 * s + 1.0)),
        np.column_stack((0 * t, t)), np.column_stack((0 * t + 2.0, t)),
    ])  # fmt: skip
    for c in range(3):
        obs.add_points(walls, np.ones(len(walls)), cycle + c)
    return topo, obs, np.array(traj)


def test_edge_lane_plan_is_a_new_part_lane_marked_edge():
    topo, obs, traj = _room_map()
    planner = MapPlanner(topo, obs)
    ctx = _Ctx(topo, Pose2D(*traj[-1]), traj)
    plan = planner.next_edge_lane(ctx)
    assert plan is not None and plan.edge
    assert plan.kind is LaneKind.PARALLEL and plan.extends_part is None
    assert plan.path and plan.path[-1] == plan.border_node
    assert planner.edge_lanes == 1
    # the pass ends: every call proposes a new strip or nothing
    seen = 1
    while planner.next_edge_lane(ctx) is not None:
        seen += 1
        assert seen < 30
    assert planner.edge_lanes == seen


def test_edge_pass_can_be_switched_off():
    topo, obs, traj = _room_map()
    planner = MapPlanner(topo, obs, EdgeParams(enabled=False))
    assert planner.next_edge_lane(_Ctx(topo, Pose2D(*traj[-1]), traj)) is None
