"""Path following (Section 2.5.4), the off-map approach (2.5.4.1) and obstacle avoidance (2.5.4.2).

:class:`PathFollower` drives a planned node path ``i_0 .. i_N`` node by node on the estimated
pose, turning on the spot when the heading error exceeds 40 deg (5 deg when the fast obstacle
check finds recent obstacles nearby) and turning while driving otherwise, with three nearby
nodes as correction landmarks. Beyond ``i_N`` it may approach an off-map goal (the start of a
lane), slowly and with stationary turns within 5 cm of it, taking the shortcut of Figure 2.22b
when at most 8 subgoals remain, the goal is within 80 cm and the straight way is obstacle-free.

When an obstacle blocks the straight approach within 10 cm, the follower walks its recovery
table (:data:`DEFAULT_RECOVERIES`, data rather than nested conditionals): rebuild the local
obstacle map (delete nearby points, a slow +-90 deg turn) and retry; reach the subgoal by VFH+;
return to ``i_k``, block the edge and replan. If replanning finds no path, the goal node is marked
unusable and the follower fails with ``NO_PATH``.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from floorbot.control.behavior import (
    RUNNING,
    SUCCEEDED,
    Behavior,
    Context,
    FailureReason,
    Status,
    failed,
)
from floorbot.control.motions import TurnBy, TurnTo, turn_command
from floorbot.control.vfh import VFHApproach
from floorbot.geometry import wrap_angle
from floorbot.robot_io import SensorFrame


class Recovery(enum.Enum):
    """Fallbacks of the path follower when the straight approach to a subgoal is blocked."""

    REBUILD_OBSTACLE_MAP = "rebuild_obstacle_map"
    VFH = "vfh"
    BLOCK_EDGE = "block_edge"


#: Section 2.5.4.2: rebuild and retry, then VFH+, then return, block the edge and replan.
DEFAULT_RECOVERIES: tuple[Recovery, ...] = (
    Recovery.REBUILD_OBSTACLE_MAP,
    Recovery.VFH,
    Recovery.BLOCK_EDGE,
)


def correction_nodes(
    ctx: Context, candidates: NDArray[np.int64], count: int, prefer: Sequence[int] = ()
) -> list[int]:
    """Up to ``count`` nodes for the correction, spread over directions around the robot.

    Our choice (Section 2.5.2 asks for "several nodes in different directions"): the preferred
    nodes first, then greedily the candidate whose bearing differs most from those chosen.
    """
    ids = candidates.tolist()
    known = set(ids)
    chosen = [int(i) for i in prefer if i in known][:count]
    rest = [int(i) for i in ids if int(i) not in chosen]
    if not rest or len(chosen) >= count:
        return chosen
    xy = ctx.pose.xy
    pos = ctx.topo.positions
    rel = pos[rest] - xy
    # the bearing gap of every remaining candidate to its nearest chosen one, updated with each
    # newly chosen node (the minimum over the chosen does not depend on their order); a chosen
    # candidate's gap becomes -inf, so the first largest gap is that of the remaining ones
    bearings = np.array([math.atan2(y, x) for x, y in rel.tolist()])
    gaps = np.full(len(rest), np.inf)
    for c in chosen:
        b = math.atan2(*(pos[c] - xy)[::-1])
        gaps = np.minimum(gaps, np.abs(wrap_angle(bearings - b)))
    # the first node is the nearest one when nothing is preferred
    k = int(np.argmax(gaps)) if chosen else int(np.argmin(np.hypot(*rel.T)))
    left = len(rest)
    while True:
        chosen.append(rest[k])
        gaps[k] = -np.inf
        left -= 1
        if left == 0 or len(chosen) >= count:
            return chosen
        gaps = np.minimum(gaps, np.abs(wrap_angle(bearings - bearings[k])))
        k = int(np.argmax(gaps))


class GoTo:
    """Drive to a point on the estimate without obstacle checks (returning along a known way)."""

    def __init__(self, xy: NDArray[np.float64], tolerance_m: float, timeout_cycles: int) -> None:
        self.xy = np.asarray(xy, dtype=np.float64)
        self.tolerance_m = float(tolerance_m)
        self.timeout_cycles = int(timeout_cycles)
        self._cycles = 0

    def tick(self, frame: SensorFrame, ctx: Context) -> Status:
        """Turn towards the point if far off, else drive and steer."""
        self._cycles += 1
        rel = self.xy - ctx.pose.xy
        dist = float(np.hypot(*rel))
        if dist <= self.tolerance_m:
            ctx.stop()
            return SUCCEEDED
        if self._cycles > self.timeout_cycles:
            ctx.stop()
            return failed(FailureReason.SUBGOAL_TIMEOUT, f"cycle {ctx.cycle}: go-to timed out")
        err = float(wrap_angle(math.atan2(rel[1], rel[0]) - ctx.pose.theta))
        d = ctx.params.drive
        if abs(err) > ctx.params.path.turn_on_spot_rad:
            ctx.drive(0.0, turn_command(ctx, err, d.turn_wheel_speed_mps))
        else:
            speed = min(d.speed_mps, max(d.slow_speed_mps, dist))
            ctx.drive(speed, turn_command(ctx, err, d.turn_wheel_speed_mps))
        return RUNNING


class PathFollower:
    """Follow a node path, optionally to an off-map goal pose beyond its last node.

    Parameters
    ----------
    path : sequence of int
        Node ids ``i_0 .. i_N`` (at least one).
    goal_xy : (2,) float64, optional
        Off-map goal beyond ``i_N`` (a lane start), approached precisely.
    goal_heading_rad : float, optional
        Heading to turn to at the goal (the lane direction).
    recoveries : tuple of Recovery
        The recovery table walked when an approach is blocked.
    """

    def __init__(
        self,
        path: Sequence[int],
        goal_xy: NDArray[np.float64] | None = None,
        goal_heading_rad: float | None = None,
        recoveries: tuple[Recovery, ...] = DEFAULT_RECOVERIES,
    ) -> None:
        if len(path) == 0:
            raise ValueError("a path needs at least one node")
        self.path = [int(i) for i in path]
        self.goal_xy = None if goal_xy is None else np.asarray(goal_xy, dtype=np.float64)
        self.goal_heading_rad = goal_heading_rad
        self.recoveries = recoveries
        self.k = 0  # index of the current subgoal
        self._recovery = 0
        self._sub: Behavior | None = None
        self._sub_kind: Recovery | None = None
        self._offmap = False
        self._offmap_scanned = False
        self._final_turn: TurnTo | None = None
        self._subgoal_cycles = 0
        self.blocked_edges: list[tuple[int, int]] = []
        self.recoveries_used: list[Recovery] = []

    # ------------------------------------------------------------------ helpers
    def _subgoal_xy(self, ctx: Context) -> NDArray[np.float64]:
        return np.asarray(ctx.topo.positions[self.path[self.k]], dtype=np.float64)

    def _correct(self, ctx: Context, prefer: Sequence[int]) -> None:
        if not ctx.correction_due:
            return
        p = ctx.params.path
        near = ctx.topo.nodes_within(ctx.pose.xy, p.correction_radius_m)
        ctx.request_correction(correction_nodes(ctx, near, p.correction_nodes, prefer))

    def _steer(self, ctx: Context, target: NDArray[np.float64], dist: float, precise: bool) -> None:
        """Turn on the spot or turn while driving towards ``target``."""
        p, d = ctx.params.path, ctx.params.drive
        rel = target - ctx.pose.xy
        err = float(wrap_angle(math.atan2(rel[1], rel[0]) - ctx.pose.theta))
        threshold = p.turn_on_spot_rad
        if precise or ctx.near_obstacle():
            threshold = p.turn_on_spot_near_obstacles_rad
        if abs(err) > threshold:
            ctx.drive(0.0, turn_command(ctx, err, d.turn_wheel_speed_mps))
            return
        speed = d.slow_speed_mps if precise else d.speed_mps
        speed = min(speed, max(d.slow_speed_mps, 1.5 * dist))
        ctx.drive(speed, turn_command(ctx, err, d.turn_wheel_speed_mps))

    def _blocked(
        self,
        ctx: Context,
        target: NDArray[np.float64],
        nodes: Sequence[int],
        radius_m: float | None = None,
    ) -> bool:
        """An obstacle within 10 cm on the straight approach to ``target`` (a disc of
        ``radius_m``, default r_r)."""
        rel = target - ctx.pose.xy
        dist = float(np.hypot(*rel))
        if dist < 1e-3:
            return False
        heading = math.atan2(rel[1], rel[0])
        free = ctx.free_length(ctx.pose.xy, heading, dist, nodes, radius_m)
        return free < dist - 1e-3 and free < ctx.params.path.blocked_distance_m

    # ------------------------------------------------------------------ recovery
    def _start_recovery(self, ctx: Context) -> Status:
        if self._recovery >= len(self.recoveries):
            return self._give_up(ctx)
        kind = self.recoveries[self._recovery]
        self._recovery += 1
        self.recoveries_used.append(kind)
        self._sub_kind = kind
        if kind is Recovery.REBUILD_OBSTACLE_MAP:
            ctx.delete_obstacles_near(ctx.pose.xy, ctx.params.avoidance.rebuild_radius_m)
            self._sub = _rebuild_turn(ctx)
        elif kind is Recovery.VFH:
            start = ctx.topo.positions[self.path[self.k - 1]] if self.k > 0 else ctx.pose.xy.copy()
            self._sub = VFHApproach(start, self._subgoal_xy(ctx), self._tolerance(ctx))
        else:
            if self.k == 0:
                return self._give_up(ctx)
            back = ctx.topo.positions[self.path[self.k - 1]]
            p = ctx.params.path
            self._sub = GoTo(back, p.node_tolerance_m, ctx.params.cycles(p.subgoal_timeout_s))
        return RUNNING

    def _give_up(self, ctx: Context) -> Status:
        goal = self.path[-1]
        ctx.mark_unusable(goal)
        ctx.stop()
        return failed(FailureReason.NO_PATH, f"cycle {ctx.cycle}: no way to node {goal}")

    def _finish_recovery(self, ctx: Context, status: Status) -> Status:
        kind, self._sub, self._sub_kind = self._sub_kind, None, None
        if kind is Recovery.REBUILD_OBSTACLE_MAP:
            return RUNNING  # retry the straight approach
        if kind is Recovery.VFH:
            if status.succeeded:
                self._reached(ctx)
                return RUNNING
            return self._start_recovery(ctx)
        # BLOCK_EDGE: back at i_k (or not); block the edge and replan from i_k
        a, b = self.path[self.k - 1], self.path[self.k]
        ctx.block_edge(a, b)
        self.blocked_edges.append((a, b))
        new = ctx.plan_path(a, self.path[-1])
        if new is None:
            return self._give_up(ctx)
        self.path = [int(i) for i in new]
        self.k = 0
        self._recovery = 0
        self._subgoal_cycles = 0
        return RUNNING

    def _tolerance(self, ctx: Context) -> float:
        p = ctx.params.path
        last = self.k == len(self.path) - 1
        return p.node_tolerance_m if last else p.subgoal_tolerance_m

    def _reached(self, ctx: Context) -> None:
        ctx.visit(self.path[self.k])
        self.k += 1
        self._recovery = 0
        self._subgoal_cycles = 0

    # ------------------------------------------------------------------ tick
    def tick(self, frame: SensorFrame, ctx: Context) -> Status:
        """One cycle of path following."""
        if self._sub is not None:
            status = self._sub.tick(frame, ctx)
            if status.running:
                self._correct(ctx, ())
                return RUNNING
            return self._finish_recovery(ctx, status)
        if self._final_turn is not None:
            status = self._final_turn.tick(frame, ctx)
            return status
        if self._offmap or self.k >= len(self.path):
            return self._approach_goal(ctx)
        p = ctx.params.path
        # shortcut of Figure 2.22b
        if self.goal_xy is not None and len(self.path) - 1 - self.k <= p.shortcut_subgoals:
            rel = self.goal_xy - ctx.pose.xy
            dist = float(np.hypot(*rel))
            if dist <= p.shortcut_distance_m:
                heading = math.atan2(rel[1], rel[0])
                free = ctx.free_length(ctx.pose.xy, heading, dist, [self.path[-1]])
                if free >= dist - 1e-3:
                    self._offmap = True
                    return self._approach_goal(ctx)
        target = self._subgoal_xy(ctx)
        dist = float(np.hypot(*(target - ctx.pose.xy)))
        if dist <= self._tolerance(ctx):
            self._reached(ctx)
            if self.k >= len(self.path):
                return self._approach_goal(ctx)
            target = self._subgoal_xy(ctx)
            dist = float(np.hypot(*(target - ctx.pose.xy)))
        self._correct(ctx, [self.path[self.k]])
        self._subgoal_cycles += 1
        if self._blocked(ctx, target, [self.path[self.k]]) or (
            self._subgoal_cycles > ctx.params.cycles(p.subgoal_timeout_s)
        ):
            self._subgoal_cycles = 0
            ctx.stop()
            return self._start_recovery(ctx)
        self._steer(ctx, target, dist, precise=False)
        return RUNNING

    def _approach_goal(self, ctx: Context) -> Status:
        """The off-map approach beyond ``i_N`` (Section 2.5.4.1), then the final turn."""
        self._offmap = True
        p = ctx.params.path
        if self.goal_xy is None:
            return self._turn_final(ctx)
        rel = self.goal_xy - ctx.pose.xy
        dist = float(np.hypot(*rel))
        if dist <= p.goal_tolerance_m:
            return self._turn_final(ctx)
        self._correct(ctx, self.path[-1:])
        radius = ctx.geometry.radius_m - p.approach_disc_shrink_m
        if self._blocked(ctx, self.goal_xy, self.path[-1:], radius):
            ctx.stop()
            if not self._offmap_scanned and Recovery.REBUILD_OBSTACLE_MAP in self.recoveries:
                # our choice: before giving the goal up, the slow turn of the rebuild (Section
                # 2.5.4.2) without deleting: the lasers' beams clear the false points they pass
                # through (beam clearing), the points they hit stay
                self._offmap_scanned = True
                self.recoveries_used.append(Recovery.REBUILD_OBSTACLE_MAP)
                self._sub_kind = Recovery.REBUILD_OBSTACLE_MAP
                self._sub = _rebuild_turn(ctx)
                return RUNNING
            return failed(
                FailureReason.LANE_START_UNREACHABLE,
                f"cycle {ctx.cycle}: obstacle before the off-map goal near node {self.path[-1]}",
            )
        self._subgoal_cycles += 1
        if self._subgoal_cycles > ctx.params.cycles(p.subgoal_timeout_s):
            ctx.stop()
            return failed(
                FailureReason.LANE_START_UNREACHABLE, f"cycle {ctx.cycle}: off-map goal timed out"
            )
        self._steer(ctx, self.goal_xy, dist, precise=dist <= p.precise_radius_m)
        return RUNNING

    def _turn_final(self, ctx: Context) -> Status:
        if self.goal_heading_rad is None:
            ctx.stop()
            return SUCCEEDED
        self._final_turn = TurnTo(self.goal_heading_rad)
        return RUNNING


def _rebuild_turn(ctx: Context) -> Behavior:
    """The rebuild's slow stationary turn, +90°, -180°, +90° (Section 2.5.4.2), during which
    the sensors fill the local obstacle map again."""
    a = ctx.params.avoidance
    return _Sequence(
        [
            TurnBy(a.rebuild_turn_rad, slow=True),
            TurnBy(-2.0 * a.rebuild_turn_rad, slow=True),
            TurnBy(a.rebuild_turn_rad, slow=True),
        ]
    )


class _Sequence:
    """Run behaviours one after the other; fail with the first failure."""

    def __init__(self, steps: list[Behavior]) -> None:
        self.steps = steps

    def tick(self, frame: SensorFrame, ctx: Context) -> Status:
        while self.steps:
            status = self.steps[0].tick(frame, ctx)
            if not status.succeeded:
                return status
            self.steps.pop(0)
            return RUNNING if self.steps else SUCCEEDED
        return SUCCEEDED
