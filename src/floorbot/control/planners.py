"""The planners of Section 2.4 (``floorbot.planning``) behind the control's narrow interfaces.

The main loop asks for node paths (:class:`~floorbot.control.loop.PathPlanner`) and the mission
for the next lane (:class:`~floorbot.control.mission.LanePlanner`); :class:`MapPlanner`
translates the planning package's results into what the automatons use.
"""

from __future__ import annotations

import time

from floorbot.control.behavior import Context
from floorbot.control.mission import LanePlan
from floorbot.mapping import LaneKind, ObstacleMap, TopoMap
from floorbot.planning import LanePlanner, NoLaneLeft
from floorbot.planning.edges import EdgeLane, EdgeParams, EdgePlanner
from floorbot.planning.path import Path


class MapPlanner:
    """Path (Section 2.4.1) and part-lane planning (Section 2.4.2) on the robot's maps.

    A path that can only use a blocked edge counts as no path (Section 2.5.4.2: the edge was
    found impassable). Once the part-lane planner finds no lane, the edge planner
    (:mod:`floorbot.planning.edges`, our design) proposes edge lanes along the uncleaned strips
    beside obstacles until none is worth driving; only then is no lane left.
    """

    def __init__(
        self, topo: TopoMap, obstacles: ObstacleMap, edges: EdgeParams | None = None
    ) -> None:
        self.lanes = LanePlanner(topo, obstacles)
        self.paths = self.lanes.paths
        self.edges = EdgePlanner(topo, obstacles, edges or EdgeParams())
        self.lane_plans = 0
        self.edge_lanes = 0
        self.lane_planning_s = 0.0
        self.edge_planning_s = 0.0
        self.path_planning_s = 0.0

    def plan_path(self, topo: TopoMap, start: int, goal: int) -> list[int] | None:
        """Node ids from ``start`` to ``goal`` or None."""
        if start == goal:
            return [int(goal)]
        t0 = time.perf_counter()
        path = self.paths.plan(int(start), int(goal))
        self.path_planning_s += time.perf_counter() - t0
        if path is None or path.uses_blocked_edge:
            return None
        return [int(i) for i in path.nodes]

    def next_lane(self, ctx: Context, current_part: int | None) -> LanePlan | None:
        """The next lane from the robot's estimated position, or None ("no lane left")."""
        t0 = time.perf_counter()
        result = self.lanes.plan(robot_xy=ctx.pose.xy, robot_pose=ctx.pose)
        self.lane_planning_s += time.perf_counter() - t0
        self.lane_plans += 1
        if isinstance(result, NoLaneLeft) or result.border_node is None:
            return self.next_edge_lane(ctx)
        path = [int(i) for i in result.path.nodes] if result.path is not None else []
        if not path:
            path = [int(result.border_node)]
        return LanePlan(
            kind=result.kind,
            start=result.start,
            length_m=float(result.length_m),
            border_node=int(result.border_node),
            extends_part=result.extends_part,
            path=path,
            turn_after_rad=float(result.turn_after_rad),
        )

    def next_edge_lane(self, ctx: Context) -> LanePlan | None:
        """The next edge lane (a new part along an uncleaned strip), or None."""
        t0 = time.perf_counter()
        found: list[Path] = []

        def reachable(lane: EdgeLane) -> bool:
            path = self.paths.plan(ctx.pose.xy, lane.start.xy, goal_node=lane.attach_node)
            if path is None or path.uses_blocked_edge:
                return False  # the strip is remembered: the planner tries the next one
            found.append(path)
            return True

        try:
            lane = self.edges.plan(ctx.estimated_trajectory(), ctx.pose.xy, accept=reachable)
        finally:
            self.edge_planning_s += time.perf_counter() - t0
        if lane is None:
            return None
        path = found[-1]
        self.edge_lanes += 1
        nodes = [int(i) for i in path.nodes] or [lane.attach_node]
        return LanePlan(
            kind=LaneKind.PARALLEL,
            start=lane.start,
            length_m=float(lane.length_m),
            border_node=int(lane.attach_node),
            extends_part=None,
            path=nodes,
            edge=True,
        )
