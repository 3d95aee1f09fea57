"""The cleaning run's top-level automaton: first lane, then lane after lane, then home.

:class:`CleaningMission` drives the first lane from the start-up pose (at most 190 cm, straight
ahead, Section 2.5.5.3), then repeatedly asks the lane planner (Section 2.4.2) for the next lane,
follows the planned path to its start (Section 2.5.4) and drives it (Section 2.5.5), turning on
the spot after a piercing lane (Section 2.5.5.2). When no lane is left it returns to the first
node (home) and succeeds; if home cannot be reached it fails with ``HOME_UNREACHABLE``, a failure
state of the run (Section 2.5.4.2).

Recoverable failures (a blocked lane start, no path to a border node) mark the border node
("no valid starting node" or unusable) and plan again; the table :data:`ON_TRAVEL_FAILURE` says
which.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass
from typing import Protocol

from floorbot.control.behavior import (
    RUNNING,
    SUCCEEDED,
    Behavior,
    Context,
    FailureReason,
    Status,
    failed,
)
from floorbot.control.lanes import LaneDriver, LaneRole, LaneTask
from floorbot.control.motions import TurnBy
from floorbot.control.path import PathFollower
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind
from floorbot.robot_io import SensorFrame


@dataclass(frozen=True)
class LanePlan:
    """The planner's next lane, as the control uses it (Section 2.4.2).

    Attributes
    ----------
    kind : LaneKind
        ``PARALLEL`` or ``PIERCING``.
    start : Pose2D
        Start position ``p_m`` and cleaning direction (estimated frame).
    length_m : float
        Planned length ``s``.
    border_node : int
        The border node ``l`` the lane attaches to.
    extends_part : int or None
        The part this lane extends, or None when it starts a new part.
    path : list of int
        Node path from the robot's current node to ``l``.
    turn_after_rad : float
        Turn on the spot after the lane (piercing lanes, Section 2.5.5.2); 0 for none.
    edge : bool
        An edge lane (:mod:`floorbot.planning.edges`, our design): a new part driven with
        :attr:`LaneRole.EDGE`.
    """

    kind: LaneKind
    start: Pose2D
    length_m: float
    border_node: int
    extends_part: int | None
    path: list[int]
    turn_after_rad: float = 0.0
    edge: bool = False


class LanePlanner(Protocol):
    """Where the robot cleans next: a :class:`LanePlan` or None for "no lane left"."""

    def next_lane(self, ctx: Context, current_part: int | None) -> LanePlan | None:
        """Plan the next lane from the robot's current place in the map."""
        ...


class _Phase(enum.Enum):
    FIRST_LANE = "first_lane"
    PLAN = "plan"
    TRAVEL = "travel"
    LANE = "lane"
    TURN = "turn"
    HOME = "home"
    DONE = "done"


class TravelFailure(enum.Enum):
    """What the mission does when travelling to a lane start fails."""

    FLAG_NO_START = "flag_no_start"  # the border node yields no usable start for this lane type
    UNUSABLE = "unusable"  # the border node is marked unusable (never a border node again)


#: Recovery table of the mission: a failed travel to a lane start, by reason, for the first
#: failure at a border node and for a repeated one (our choice: the "no valid starting node"
#: flag is cleared by the map whenever obstacle points appear nearby, and the contact points
#: of the failed approach do just that, so a second failure at the same border node or the same
#: start makes the border node unusable, as Section 2.5.4.2 does with unreachable goal nodes).
ON_TRAVEL_FAILURE: dict[FailureReason, tuple[TravelFailure, TravelFailure]] = {
    FailureReason.LANE_START_UNREACHABLE: (TravelFailure.FLAG_NO_START, TravelFailure.UNUSABLE),
    FailureReason.SUBGOAL_TIMEOUT: (TravelFailure.FLAG_NO_START, TravelFailure.UNUSABLE),
    FailureReason.AVOIDANCE_ABORTED: (TravelFailure.FLAG_NO_START, TravelFailure.UNUSABLE),
    FailureReason.NO_PATH: (TravelFailure.UNUSABLE, TravelFailure.UNUSABLE),
}

#: Our choice: a failed lane start within this distance of an earlier failed one repeats it.
SAME_START_M = 0.15


class CleaningMission:
    """The top-level automaton of a cleaning run."""

    def __init__(self, planner: LanePlanner) -> None:
        self.planner = planner
        self.phase = _Phase.FIRST_LANE
        self._active: Behavior | None = None
        self._plan: LanePlan | None = None
        self._part: int | None = None
        self.lanes_driven = 0
        self.piercing_lanes = 0
        self.plans_failed = 0
        self.returned_home = False
        self.home_node: int | None = None
        self.lane_starts: list[tuple[int, int]] = []  # (cycle, lane id) of each lane start
        self.lane_ends: list[int] = []  # cycle of each lane end
        self.edge_lanes: list[int] = []  # lane ids of the edge lanes (our design)
        self._failures_at: dict[int, int] = {}  # failed travels per border node
        self._failed_starts: list[tuple[float, float]] = []
        #: (first cycle, activity) at every change of :attr:`activity`; a travel that failed is
        #: renamed ``"<activity>_failed"`` (where the path goes, for the run's evaluation)
        self.activity_log: list[tuple[int, str]] = []

    @property
    def activity(self) -> str:
        """What the robot is doing, finer than the phase: ``lane`` / ``edge_lane`` (cleaning),
        ``travel_extend`` / ``travel_new_part`` / ``travel_edge`` (to the start of the next
        lane of the same part, of a new part, of an edge lane), ``turn``, ``plan``, ``home``,
        ``done``."""
        ph, plan = self.phase, self._plan
        if ph is _Phase.FIRST_LANE:
            return "lane"
        if ph is _Phase.LANE:
            return "edge_lane" if plan is not None and plan.edge else "lane"
        if ph is _Phase.TRAVEL and plan is not None:
            if plan.edge:
                return "travel_edge"
            return "travel_extend" if plan.extends_part is not None else "travel_new_part"
        return ph.value

    @property
    def phase_name(self) -> str:
        """The current phase (for logs and plots)."""
        return self.phase.value

    @property
    def driving_lane(self) -> bool:
        """Whether a lane is being driven now."""
        return self.phase in (_Phase.LANE, _Phase.FIRST_LANE)

    def tick(self, frame: SensorFrame, ctx: Context) -> Status:
        """One cycle of the mission."""
        act = self.activity
        if not self.activity_log or self.activity_log[-1][1] != act:
            self.activity_log.append((ctx.cycle, act))
        if self.phase is _Phase.DONE:
            ctx.stop()
            return SUCCEEDED
        if self._active is None:
            return self._start_phase(ctx)
        status = self._active.tick(frame, ctx)
        if status.running:
            return RUNNING
        self._active = None
        return self._after(status, ctx)

    # ------------------------------------------------------------------ phases
    def _start_phase(self, ctx: Context) -> Status:
        topo = ctx.topo
        if self.phase is _Phase.FIRST_LANE:
            part = topo.add_part(None, False)
            lane = topo.add_lane(part, LaneKind.FIRST)
            self._part = part
            self.home_node = topo.n_nodes  # the first node is created at the start-up pose
            task = LaneTask(lane, LaneRole.FIRST, ctx.pose, ctx.params.lane.first_lane_max_m)
            self._active = LaneDriver(task)
            self.lane_starts.append((ctx.cycle, lane))
            return RUNNING
        if self.phase is _Phase.PLAN:
            plan = self.planner.next_lane(ctx, self._part)
            if plan is None:
                return self._go_home(ctx)
            self._plan = plan
            self.phase = _Phase.TRAVEL
            self._active = PathFollower(plan.path, plan.start.xy, plan.start.theta)
            return RUNNING
        raise RuntimeError(f"mission phase {self.phase} has no behaviour")

    def _go_home(self, ctx: Context) -> Status:
        self.phase = _Phase.HOME
        home = self.home_node if self.home_node is not None else 0
        start = ctx.topo.last_node
        path = ctx.plan_path(start if start is not None else home, home)
        if path is None:
            return self._fail_home(ctx, f"no path from node {start} to the home node {home}")
        first = ctx.topo.node(home).pose
        self._active = PathFollower(path, None, first.theta)
        return RUNNING

    def _fail_home(self, ctx: Context, detail: str) -> Status:
        self.phase = _Phase.DONE
        ctx.stop()
        return failed(FailureReason.HOME_UNREACHABLE, f"cycle {ctx.cycle}: {detail}")

    def _after(self, status: Status, ctx: Context) -> Status:
        """Move to the next phase once a behaviour has finished."""
        ph = self.phase
        if status.failed and status.failure is not None and status.failure.reason.ends_run:
            self.phase = _Phase.DONE
            return status
        if ph in (_Phase.FIRST_LANE, _Phase.LANE):
            self.lanes_driven += 1
            self.lane_ends.append(ctx.cycle)
            plan = self._plan
            if ph is _Phase.LANE and plan is not None and plan.kind is LaneKind.PIERCING:
                self.piercing_lanes += 1
                turn = plan.turn_after_rad or ctx.params.lane.piercing_turn_rad
                self.phase = _Phase.TURN
                self._active = TurnBy(turn)
                return RUNNING
            self.phase = _Phase.PLAN
            return RUNNING
        if ph is _Phase.TURN:
            self.phase = _Phase.PLAN
            return RUNNING
        if ph is _Phase.TRAVEL and self._plan is not None:
            plan = self._plan
            if status.failed and status.failure is not None:
                self._travel_failed(plan, status.failure.reason, ctx)
                cycle, act = self.activity_log[-1]
                self.activity_log[-1] = (cycle, f"{act}_failed")
                self.phase = _Phase.PLAN
                return RUNNING
            return self._start_lane(plan, ctx)
        if ph is _Phase.HOME:
            if status.failed:
                detail = status.failure.detail if status.failure else ""
                return self._fail_home(ctx, detail)
            self.returned_home = True
            self.phase = _Phase.DONE
            return SUCCEEDED
        return status

    def _travel_failed(self, plan: LanePlan, reason: FailureReason, ctx: Context) -> None:
        """Walk :data:`ON_TRAVEL_FAILURE` for a lane start that could not be reached."""
        self.plans_failed += 1
        node = plan.border_node
        x, y = float(plan.start.x), float(plan.start.y)
        repeated = self._failures_at.get(node, 0) > 0 or any(
            (x - fx) ** 2 + (y - fy) ** 2 <= SAME_START_M**2 for fx, fy in self._failed_starts
        )
        self._failures_at[node] = self._failures_at.get(node, 0) + 1
        self._failed_starts.append((x, y))
        first, again = ON_TRAVEL_FAILURE.get(
            reason, (TravelFailure.FLAG_NO_START, TravelFailure.UNUSABLE)
        )
        action = again if repeated else first
        if action is TravelFailure.FLAG_NO_START:
            ctx.topo.set_no_start(node, plan.kind is LaneKind.PIERCING)
        else:
            ctx.mark_unusable(node)

    def _start_lane(self, plan: LanePlan, ctx: Context) -> Status:
        topo = ctx.topo
        border_part = topo.node(plan.border_node).part
        pose = plan.start
        if plan.extends_part is not None:
            part = plan.extends_part
            previous = topo.last_completed_lane(part)
            lane = topo.add_lane(part, LaneKind.PARALLEL)
            task = LaneTask(
                lane, LaneRole.EXTEND, pose, plan.length_m, plan.border_node, previous_lane=previous
            )
        else:
            piercing = plan.kind is LaneKind.PIERCING
            part = topo.add_part(border_part, piercing)
            lane = topo.add_lane(part, plan.kind)
            role = (
                LaneRole.PIERCING
                if piercing
                else (LaneRole.EDGE if plan.edge else LaneRole.NEW_PART)
            )
            task = LaneTask(
                lane, role, pose, plan.length_m, plan.border_node, parent_part=border_part
            )
        self._part = part
        if plan.edge:
            self.edge_lanes.append(lane)
        self.phase = _Phase.LANE
        self._active = LaneDriver(task)
        self.lane_starts.append((ctx.cycle, lane))
        return RUNNING
