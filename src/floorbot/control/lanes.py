"""Lane driving (Section 2.5.5): parallel lanes, piercing lanes and the first lane.

:class:`LaneDriver` takes over once the robot stands at the lane's start ``p_m`` facing the
cleaning direction. A PI controller steers towards the point 60 cm ahead on the lane line; a node
is requested at the start, every 10 cm and at the end. The lane ends

* at its planned length ``s``;
* when extending a part, once it passes the first node of the previous (antiparallel) lane,
  unless an obstacle is less than 50 cm ahead (then it is lengthened up to the obstacle or ``s``);
* when the obstacle check ahead (dense TIOM points of the last node plus this cycle's) leaves
  1 cm; within 10 cm the robot slows down, and if 1 cm is not reached within 5 s it must have
  passed the obstacle and continues at normal speed;
* when it reaches a previously cleaned part (not edge lanes, which run beside cleaned floor on
  purpose). The dissertation compares the camera image with the
  border nodes' images (Horst and Möller [69]); in runs without images we use a substitute on the
  estimated positions (our choice): a node of another lane within 10 cm ahead of the robot.

The completed lane's nodes are connected by :func:`connect_lane` (Figure 2.25). Corrections use
the attached border (parallel lanes) or the lane's own nodes (piercing and first lanes).
"""

from __future__ import annotations

import enum
import itertools
import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from floorbot.control.behavior import RUNNING, SUCCEEDED, Context, Status
from floorbot.control.path import correction_nodes
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.robot_io import SensorFrame


class LaneRole(enum.Enum):
    """How the lane relates to the map (decides ending, corrections and edges)."""

    FIRST = "first"  # the very first lane of the run (Section 2.5.5.3)
    EXTEND = "extend"  # a parallel lane extending the current part (Figure 2.25b)
    NEW_PART = "new_part"  # the parallel first lane of a new part (Figure 2.25a)
    PIERCING = "piercing"  # a piercing lane starting a new part (Section 2.5.5.2)
    # our design (floorbot.planning.edges): a lane along an uncleaned strip beside obstacles,
    # planned once no part-lane is left; its own part, driven over cleaned floor on purpose
    EDGE = "edge"


@dataclass(frozen=True)
class LaneTask:
    """What the lane driver needs to drive one lane.

    Attributes
    ----------
    lane : int
        The map's lane id (created by the caller).
    role : LaneRole
    start : Pose2D
        Planned start position ``p_m`` and cleaning direction ``theta`` (estimated frame).
    length_m : float
        Planned length ``s``.
    border_node : int or None
        The border node ``l`` the lane attaches to (None for the first lane).
    previous_lane : int or None
        The lane this one extends (role EXTEND).
    parent_part : int or None
        The parent part (roles NEW_PART and PIERCING).
    """

    lane: int
    role: LaneRole
    start: Pose2D
    length_m: float
    border_node: int | None = None
    previous_lane: int | None = None
    parent_part: int | None = None


class _Phase(enum.Enum):
    DRIVE = "drive"
    FINISH = "finish"


class LaneDriver:
    """The lane-driving automaton (Section 2.5.5)."""

    def __init__(self, task: LaneTask) -> None:
        self.task = task
        self.phase = _Phase.DRIVE
        self._u = np.array([math.cos(task.start.theta), math.sin(task.start.theta)])
        self._origin = task.start.xy
        self._integral = 0.0
        self._last_node_along: float | None = None
        self._slow_cycles = 0
        self._slow_allowed = True
        self._prev_end_along: float | None = None
        self.end_reason = ""

    def along(self, xy: NDArray[np.float64]) -> float:
        """Distance of ``xy`` along the lane from its start."""
        return float((xy - self._origin) @ self._u)

    def _previous_end(self, ctx: Context) -> float | None:
        """Along-lane position of the previous lane's first node (role EXTEND)."""
        t = self.task
        if t.role is not LaneRole.EXTEND or t.previous_lane is None:
            return None
        if self._prev_end_along is None:
            nodes = ctx.topo.lane_nodes(t.previous_lane)
            if not nodes:
                return None
            self._prev_end_along = self.along(ctx.topo.positions[nodes[0]])
        return self._prev_end_along

    def _correction(self, ctx: Context) -> None:
        if not ctx.correction_due:
            return
        p = ctx.params.lane
        t = self.task
        topo = ctx.topo
        near = topo.nodes_within(ctx.pose.xy, p.correction_radius_m)
        if t.role in (LaneRole.FIRST, LaneRole.PIERCING):
            own = set(topo.lane_nodes(t.lane))
            cand = np.array([i for i in near.tolist() if i in own], dtype=np.int64)
        else:
            cand = np.array(
                [i for i in near.tolist() if topo.node(i).lane != t.lane], dtype=np.int64
            )
        if len(cand):
            ctx.request_correction(correction_nodes(ctx, cand, p.correction_nodes))

    def _reached_cleaned(self, ctx: Context) -> bool:
        """Substitute for the image-distance check: a node of another lane just ahead."""
        p = ctx.params.lane
        near = ctx.topo.nodes_within(ctx.pose.xy, p.cleaned_radius_m)
        if len(near) == 0:
            return False
        pos = ctx.topo.positions
        for i in near.tolist():
            if ctx.topo.node(i).lane == self.task.lane:
                continue
            if float((pos[i] - ctx.pose.xy) @ self._u) > 0.0:
                return True
        return False

    def _edge_free_length(self, ctx: Context, ref: list[int]) -> float:
        """The check ahead of an edge lane (our design): an edge lane runs as close beside a
        wall as its planner allows, where the wall's scattered laser points would end the
        ordinary check at once; points more than ``r_r - edge_side_margin_m`` beside the lane
        line are left out (the bumper still stops a real brush)."""
        p = ctx.params.lane
        pose = ctx.pose
        dense = ctx.dense_points(ref)
        if len(dense):
            rel = dense - pose.xy
            v = rel[:, 1] * self._u[0] - rel[:, 0] * self._u[1]
            dense = dense[np.abs(v) <= ctx.geometry.radius_m - p.edge_side_margin_m]
        return ctx.free_length_among(pose.xy, self.task.start.theta, p.check_ahead_m, dense)

    def _end(self, ctx: Context, reason: str) -> Status:
        self.end_reason = reason
        ctx.stop()
        nodes = ctx.topo.lane_nodes(self.task.lane)
        last = ctx.topo.positions[nodes[-1]] if nodes else None
        if last is None or float(np.hypot(*(ctx.pose.xy - last))) > 0.02:
            ctx.request_node(self.task.lane)
        self.phase = _Phase.FINISH
        return RUNNING

    def tick(self, frame: SensorFrame, ctx: Context) -> Status:
        """One cycle of lane driving."""
        t = self.task
        p = ctx.params.lane
        d = ctx.params.drive
        if self.phase is _Phase.FINISH:
            connect_lane(ctx, t)
            ctx.topo.complete_lane(t.lane)
            return SUCCEEDED
        pose = ctx.pose
        along = self.along(pose.xy)
        if self._last_node_along is None:
            ctx.request_node(t.lane)  # the start node m
            self._last_node_along = 0.0
        elif along - self._last_node_along >= p.node_spacing_m:
            # nodes at multiples of the spacing along the lane (10 cm on average)
            ctx.request_node(t.lane)
            self._last_node_along += p.node_spacing_m * math.floor(
                (along - self._last_node_along) / p.node_spacing_m
            )
            if t.role not in (LaneRole.FIRST, LaneRole.EDGE) and self._reached_cleaned(ctx):
                return self._end(ctx, "reached a cleaned part")
        self._correction(ctx)
        nodes = ctx.topo.lane_nodes(t.lane)
        ref = nodes[-1:] if nodes else ([] if t.border_node is None else [t.border_node])
        if t.role is LaneRole.EDGE:
            free = self._edge_free_length(ctx, ref)
        else:
            free = ctx.free_length(pose.xy, t.start.theta, p.check_ahead_m, ref)
        if along >= t.length_m:
            return self._end(ctx, "planned length")
        prev_end = self._previous_end(ctx)
        if prev_end is not None and along >= prev_end and free >= p.lengthen_distance_m:
            return self._end(ctx, "passed the previous lane")
        if free <= p.stop_distance_m:
            return self._end(ctx, "obstacle")
        speed = d.speed_mps
        if free < p.slow_distance_m and self._slow_allowed:
            self._slow_cycles += 1
            if self._slow_cycles > ctx.params.cycles(p.pass_timeout_s):
                self._slow_allowed = False  # passed it: continue at normal speed
            else:
                speed = d.slow_speed_mps
        elif free >= p.slow_distance_m:
            self._slow_cycles = 0
            self._slow_allowed = True
        speed = min(speed, max(d.slow_speed_mps, 2.0 * (t.length_m - along)))
        # PI control towards the point d_l ahead on the lane line
        target = self._origin + (along + p.lookahead_m) * self._u
        rel = target - pose.xy
        err = float(wrap_angle(math.atan2(rel[1], rel[0]) - pose.theta))
        dt = ctx.params.cycle_s
        self._integral = float(
            np.clip(self._integral + err * dt, -p.integral_limit_rad_s, p.integral_limit_rad_s)
        )
        omega = p.kp_per_s * err + p.ki_per_s2 * self._integral
        if abs(err) > ctx.params.path.turn_on_spot_rad:
            speed = 0.0
        ctx.drive(speed, omega)
        return RUNNING


def connect_lane(ctx: Context, task: LaneTask) -> list[tuple[int, int]]:
    """Edges of a completed lane (Figure 2.25); returns the edges added.

    Each node is connected to its successor on the lane and the start node to the border node.
    A new part's first lane (and a piercing lane) connects each node to the parent part's nodes
    within 50 cm; a lane extending a part connects each node to its nearest node on the previous
    lane and up to 3 predecessors and 3 successors of it. Edges to other lanes are kept only if
    the straight move between the nodes is free of obstacles (our choice of the dissertation's
    "several checks"). An edge lane (our design) connects each node to its nearest node of
    another lane within 50 cm.
    """
    topo = ctx.topo
    p = ctx.params.lane
    nodes = topo.lane_nodes(task.lane)
    added: list[tuple[int, int]] = []
    pos = topo.positions
    # one dense obstacle set for all candidate edges: the lane's nodes' and the nodes it may
    # connect to (their joined timestamps cover every point near the edges)
    dense = ctx.dense_points(nodes[:: max(1, len(nodes) // 8)] if nodes else [])

    def add(a: int, b: int, check: bool) -> None:
        if a == b or topo.has_edge(a, b):
            return
        if check:
            rel = pos[b] - pos[a]
            dist = float(np.hypot(*rel))
            if dist > 1e-6:
                free = ctx.free_length_among(pos[a], math.atan2(rel[1], rel[0]), dist, dense)
                if free < dist - 1e-3:
                    return
        topo.add_edge(a, b)
        added.append((a, b))

    for a, b in itertools.pairwise(nodes):
        add(a, b, check=False)
    if not nodes:
        return added
    if task.border_node is not None:
        add(nodes[0], task.border_node, check=False)
    if task.role in (LaneRole.NEW_PART, LaneRole.PIERCING) and task.parent_part is not None:
        parent = set(topo.part_nodes(task.parent_part))
        for n in nodes:
            for m in topo.nodes_within(pos[n], p.parent_edge_radius_m).tolist():
                if m in parent:
                    add(n, m, check=True)
    elif task.role is LaneRole.EDGE:
        # each node to its nearest node of another lane within 50 cm (checked)
        own = set(nodes)
        for n in nodes:
            near = [m for m in topo.nodes_within(pos[n], p.parent_edge_radius_m).tolist()
                    if m not in own]  # fmt: skip
            if near:
                d = np.hypot(*(pos[near] - pos[n]).T)
                add(n, near[int(np.argmin(d))], check=True)
    elif task.role is LaneRole.EXTEND and task.previous_lane is not None:
        prev = topo.lane_nodes(task.previous_lane)
        if prev:
            pp = pos[prev]
            k = p.neighbour_edges
            for n in nodes:
                j = int(np.argmin(np.hypot(*(pp - pos[n]).T)))
                for m in prev[max(0, j - k) : j + k + 1]:
                    add(n, m, check=True)
    return added
