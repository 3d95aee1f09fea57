"""Tick-driven behaviours (the automatons of Section 2.5, Navigation2-style).

Every automaton is an object with ``tick(frame, ctx) -> Status`` that the 10 Hz main loop calls
once per cycle. It holds its own small state and reaches the robot only through the
:class:`Context` (the pose estimate, the motor command, narrow queries of the maps and requests
for nodes and corrections). A tick returns :data:`RUNNING`, :data:`SUCCEEDED` or a
``FAILED`` status carrying a typed :class:`Failure`; a failure the top-level automaton cannot
recover from ends the run, and its reason goes into ``summary.json``.

Recovery is data: a behaviour that can fail in a recoverable way is given a table of fallbacks
(for instance :data:`floorbot.control.path.DEFAULT_RECOVERIES`) that it walks in order, rather
than nested conditionals.
"""

from __future__ import annotations

import enum
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.body import RobotGeometry
from floorbot.control.params import ControlParams
from floorbot.geometry import Pose2D
from floorbot.robot_io import SensorFrame


class StatusKind(enum.Enum):
    """Outcome of one tick."""

    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


class FailureReason(enum.Enum):
    """Why a behaviour failed. The first group is recovered inside the automatons; the second
    group are the failure states that end a run (Sections 2.5.3 and 2.5.4.2)."""

    APPROACH_BLOCKED = "approach_blocked"  # an obstacle within 10 cm of the straight approach
    AVOIDANCE_ABORTED = "avoidance_aborted"  # VFH+ beyond 30 s or 30 cm off the edge
    SUBGOAL_TIMEOUT = "subgoal_timeout"  # a subgoal not reached in time
    NO_PATH = "no_path"  # the planner finds no traversable path to the goal node
    LANE_START_UNREACHABLE = "lane_start_unreachable"  # the off-map approach is blocked
    # failure states (end the run)
    REVERSING_IMPOSSIBLE = "reversing_impossible"  # Section 2.5.3
    HOME_UNREACHABLE = "home_unreachable"  # Section 2.5.4.2
    TIME_LIMIT = "time_limit"  # the run's --max-minutes elapsed

    @property
    def ends_run(self) -> bool:
        """Whether this reason is a failure state of the whole run."""
        return self in _RUN_ENDING


_RUN_ENDING = frozenset(
    {FailureReason.REVERSING_IMPOSSIBLE, FailureReason.HOME_UNREACHABLE, FailureReason.TIME_LIMIT}
)


@dataclass(frozen=True)
class Failure:
    """A typed failure: the reason and a human-readable detail (cycle, node, ...)."""

    reason: FailureReason
    detail: str = ""

    def as_dict(self) -> dict[str, str]:
        """JSON form for ``summary.json``."""
        return {"reason": self.reason.value, "detail": self.detail}


@dataclass(frozen=True)
class Status:
    """Result of a tick: a kind, and the failure when the kind is ``FAILED``."""

    kind: StatusKind
    failure: Failure | None = None

    @property
    def running(self) -> bool:
        """Still working."""
        return self.kind is StatusKind.RUNNING

    @property
    def succeeded(self) -> bool:
        """Finished successfully."""
        return self.kind is StatusKind.SUCCEEDED

    @property
    def failed(self) -> bool:
        """Finished with a failure."""
        return self.kind is StatusKind.FAILED


RUNNING = Status(StatusKind.RUNNING)
SUCCEEDED = Status(StatusKind.SUCCEEDED)


def failed(reason: FailureReason, detail: str = "") -> Status:
    """A ``FAILED`` status with a typed reason."""
    return Status(StatusKind.FAILED, Failure(reason, detail))


class Context(Protocol):
    """What an automaton may use: the main loop implements it (``floorbot.control.loop``).

    Attributes and methods are the narrow interfaces of the robot: the current estimate, the
    motor command, obstacle checks on the TIOM, path planning and map bookkeeping, and requests
    that the main loop serves (a correction against given nodes this cycle, a new node at the end
    of the cycle).
    """

    params: ControlParams
    geometry: RobotGeometry

    @property
    def cycle(self) -> int:
        """Current main-loop cycle (the timestamp)."""
        ...

    @property
    def pose(self) -> Pose2D:
        """Estimated pose (the particle mean)."""
        ...

    @property
    def topo(self) -> Any:
        """The topo-metric map (read queries: positions, neighbours, lanes, parts)."""
        ...

    def estimated_trajectory(self) -> NDArray[np.float64]:
        """The robot's estimated pose of every cycle so far, (N, 3) ``(x, y, theta)``."""
        ...

    def drive(self, speed_mps: float, turn_rate_rad_s: float) -> None:
        """Command a forward speed and turn rate for the next cycle."""
        ...

    def stop(self) -> None:
        """Command zero wheel speeds."""
        ...

    @property
    def commanded_speed_mps(self) -> float:
        """Forward speed commanded in the previous cycle."""
        ...

    def free_length(
        self,
        start_xy: NDArray[np.float64],
        heading_rad: float,
        length_m: float,
        nodes: Sequence[int],
        radius_m: float | None = None,
    ) -> float:
        """Obstacle-free length of a straight move (Section 2.3.2.1), checked against the dense
        obstacle points of ``nodes`` (plus the current cycle's), for a disc of ``radius_m``
        (default r_r)."""
        ...

    def dense_points(self, nodes: Sequence[int]) -> NDArray[np.float64]:
        """Dense obstacle points ``(M, 2)`` of ``nodes`` plus the current cycle's."""
        ...

    def free_length_among(
        self,
        start_xy: NDArray[np.float64],
        heading_rad: float,
        length_m: float,
        dense_points: NDArray[np.float64],
    ) -> float:
        """Obstacle-free length of a straight move among given dense points."""
        ...

    def near_obstacle(self) -> bool:
        """The fast check of Section 2.3.2.1 around the estimated position."""
        ...

    def recent_obstacles(self, seconds: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Obstacle points ``(M, 2)`` world and weights ``(M,)`` detected in the last seconds."""
        ...

    def delete_obstacles_near(self, xy: NDArray[np.float64], radius_m: float) -> None:
        """Remove obstacle points around ``xy`` (rebuilding the local obstacle map)."""
        ...

    def add_contact_points(
        self, points_in_robot: NDArray[np.float64], weights: NDArray[np.float64]
    ) -> None:
        """Add confirmed contact points (robot frame) to the obstacle map."""
        ...

    @property
    def correction_due(self) -> bool:
        """Whether the next cycle runs the correction step, so that a request made now is used
        (an automaton chooses its correction nodes only then: choosing is the costly part)."""
        ...

    def request_correction(self, nodes: Sequence[int]) -> None:
        """Correct the pose against these nodes in the next correction step."""
        ...

    def request_node(self, lane: int) -> None:
        """Create a node on ``lane`` at the end of this cycle."""
        ...

    def visit(self, node: int) -> None:
        """Record a revisit of ``node`` now."""
        ...

    def plan_path(self, start: int, goal: int) -> list[int] | None:
        """Shortest path of node ids from ``start`` to ``goal`` (Section 2.4.1), or None."""
        ...

    def block_edge(self, a: int, b: int) -> None:
        """Block an impassable edge (Section 2.5.4.2)."""
        ...

    def mark_unusable(self, node: int) -> None:
        """Mark a goal node that cannot be reached (Section 2.5.4.2)."""
        ...


class Behavior(Protocol):
    """An automaton: ``tick`` once per main-loop cycle."""

    def tick(self, frame: SensorFrame, ctx: Context) -> Status:
        """Advance one cycle: read the frame and context, command motors, return the status."""
        ...
