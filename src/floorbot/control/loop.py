"""The robot's 10 Hz main loop (Section 2.5.1).

:class:`Robot` owns the maps, the pose estimate and the automatons, and talks only to a
:class:`~floorbot.robot_io.RobotIO` (and, through its :class:`~floorbot.control.estimate.Localizer`,
to a relative-pose source). Each :meth:`Robot.cycle_once` runs, in the order of Section 2.5.1:

1. the collision check (a new contact stops the robot and makes the collision handler active);
2. the motor commands (the collision handler's, else the active automaton's of the previous
   cycle);
3. the obstacle-map update: contact points (added by the collision handler once confirmed) and
   this cycle's laser points, transformed by the estimated pose into the world frame;
4. the odometry prediction;
5. the visual correction against the nodes the active automaton requested;
6. the active automaton (the collision handler while it is active, else the cleaning mission);
7. the node-creation requests of the cycle, at the end.

:class:`Robot` implements the automatons' :class:`~floorbot.control.behavior.Context`.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.control.behavior import (
    RUNNING,
    Behavior,
    Context,
    Failure,
    FailureReason,
    Status,
    failed,
)
from floorbot.control.collision import CollisionHandler
from floorbot.control.estimate import Localizer
from floorbot.control.mission import CleaningMission, LanePlanner
from floorbot.control.params import ControlParams
from floorbot.geometry import Pose2D
from floorbot.mapping import (
    ObstacleMap,
    ObstacleMapParams,
    TopoMap,
    corridor_free_length,
    dense_obstacle_mask,
    fast_obstacle_check,
    swept_free_length,
)
from floorbot.robot_io import RobotIO, SensorFrame


class PathPlanner(Protocol):
    """Section 2.4.1: a node path from ``start`` to ``goal`` on the map, or None."""

    def plan_path(self, topo: TopoMap, start: int, goal: int) -> list[int] | None:
        """Shortest (obstacle-weighted) path of node ids."""
        ...


@dataclass
class RunLog:
    """What the loop records per cycle and per event, for evaluation and plots.

    The robot records only its own estimates; an experiment pairs them with ground truth by
    cycle.
    """

    cycles: list[int] = field(default_factory=list)
    estimates: list[tuple[float, float, float]] = field(default_factory=list)
    phases: list[str] = field(default_factory=list)
    node_cycles: list[int] = field(default_factory=list)

    def estimates_array(self) -> NDArray[np.float64]:
        """(N, 3) estimated poses, one per cycle."""
        return np.array(self.estimates, dtype=np.float64).reshape(-1, 3)


class Robot:
    """The cleaning robot: maps, pose estimate, automatons and the main loop.

    Parameters
    ----------
    io : RobotIO
        The body.
    localizer : Localizer
        Pose estimation (prediction and correction).
    lane_planner : LanePlanner
        The part-lane planner (Section 2.4.2).
    path_planner : PathPlanner
        The path planner (Section 2.4.1).
    params : ControlParams, optional
    topo, obstacles : TopoMap, ObstacleMap, optional
        The (empty) maps the planners were built on; new ones by default.
    behavior : Behavior, optional
        The top-level automaton; default the :class:`CleaningMission` (others: a single
        behaviour under test, or a task such as returning to a node).
    """

    def __init__(
        self,
        io: RobotIO,
        localizer: Localizer,
        lane_planner: LanePlanner,
        path_planner: PathPlanner,
        params: ControlParams | None = None,
        topo: TopoMap | None = None,
        obstacles: ObstacleMap | None = None,
        behavior: Behavior | None = None,
    ) -> None:
        self.io = io
        self.localizer = localizer
        self.params = params or ControlParams()
        self.geometry = io.geometry
        self.topo_map = topo or TopoMap()
        self.obstacles = obstacles or ObstacleMap(ObstacleMapParams())
        self.topo_map.watch(self.obstacles)
        self.path_planner = path_planner
        self.collision = CollisionHandler()
        self.mission = CleaningMission(lane_planner)
        self.behavior: Behavior = self.mission if behavior is None else behavior
        self.log = RunLog()
        self.failure: Failure | None = None
        self.finished = False
        self._cycle = 0
        self._wheels = (0.0, 0.0)
        self._speed = 0.0
        self._corrections: list[int] = []
        self._node_requests: list[int] = []
        self._dense_cache: dict[tuple[tuple[int, ...], int], NDArray[np.float64]] = {}
        self._reference_cache: dict[
            tuple[tuple[int, ...], int], tuple[NDArray[np.float64], NDArray[np.float64]]
        ] = {}
        self._frame: SensorFrame | None = None
        #: wall time per part of the cycle (s): the body (simulator or driver), the obstacle-map
        #: update, localization (prediction, observation, correction), the automatons (with
        #: their obstacle checks and planning), node creation
        self.obstacle_check_s = 0.0
        self.timing_s = dict.fromkeys(
            ("body", "obstacle_map", "localization", "automatons", "nodes"), 0.0
        )

    # ------------------------------------------------------------------ main loop
    def cycle_once(self) -> Status:
        """Run one main-loop cycle (Section 2.5.1); returns the top-level status."""
        t0 = time.perf_counter()
        frame = self.io.step()
        t1 = time.perf_counter()
        self._frame = frame
        self._cycle = frame.cycle
        self._reference_cache.clear()
        self._dense_cache.clear()
        # 1. collision check
        self.collision.trigger(frame, self)
        # 2. motor commands
        self.io.set_wheel_speeds(*self._wheels)
        # 3. obstacle map (contact points are added by the handler once confirmed)
        if len(frame.laser_points_in_robot):
            pts = self.pose.transform_points(frame.laser_points_in_robot)
            before = self.obstacles.n_points
            self.obstacles.add_points(pts, frame.laser_weights, frame.cycle)
            origins = frame.laser_origins_in_robot
            if self.params.beam_clearing and origins is not None and len(origins) == len(pts):
                self.obstacles.clear_beams(
                    self.pose.transform_points(origins),
                    pts,
                    frame.cycle,
                    float(np.max(frame.laser_weights)),
                    before,
                    self.pose.xy,
                    self.geometry.radius_m - self.params.footprint_clear_inset_m,
                )
        t2 = time.perf_counter()
        # 4. odometry prediction
        self.localizer.predict(frame.encoder_ticks)
        # 5. visual correction against the nodes requested by the automaton
        self.localizer.observe(frame)
        if self._corrections and frame.cycle % self.params.correction_every_cycles == 0:
            self.localizer.correct(self._corrections, self.topo_map)
            self._corrections = []
        t3 = time.perf_counter()
        # 6. the active automaton
        if self.collision.active:
            status = self.collision.tick(frame, self)
            if status.failed:
                self._end(status)
                return status
            status = RUNNING
        else:
            status = self.behavior.tick(frame, self)
            if not status.running:
                self._end(status)
        t4 = time.perf_counter()
        # 7. node-creation requests
        if self._node_requests:
            pose, parts = self.pose, self.localizer.particles
            unfolded = self.localizer.current_unfolded
            for lane in self._node_requests:
                self.topo_map.add_node(pose, frame.cycle, lane, parts, unfolded=unfolded)
                self.log.node_cycles.append(frame.cycle)
            self._node_requests = []
        t5 = time.perf_counter()
        tm = self.timing_s
        tm["body"] += t1 - t0
        tm["obstacle_map"] += t2 - t1
        tm["localization"] += t3 - t2
        tm["automatons"] += t4 - t3
        tm["nodes"] += t5 - t4
        est = self.pose
        self.log.cycles.append(frame.cycle)
        self.log.estimates.append((est.x, est.y, est.theta))
        phase = self.mission.phase_name if self.behavior is self.mission else "behavior"
        self.log.phases.append("collision" if self.collision.active else phase)
        return status

    def _end(self, status: Status) -> None:
        self.finished = True
        self.stop()
        self.io.set_wheel_speeds(0.0, 0.0)
        if status.failed:
            self.failure = status.failure

    def abort(self, reason: FailureReason, detail: str) -> None:
        """End the run from outside (a time limit)."""
        self._end(failed(reason, detail))

    # ------------------------------------------------------------------ Context
    @property
    def cycle(self) -> int:
        """Current main-loop cycle."""
        return self._cycle

    @property
    def pose(self) -> Pose2D:
        """The pose estimate."""
        return self.localizer.pose

    @property
    def topo(self) -> TopoMap:
        """The topo-metric map."""
        return self.topo_map

    def estimated_trajectory(self) -> NDArray[np.float64]:
        """The estimated pose of every cycle so far, (N, 3)."""
        return self.log.estimates_array()

    @property
    def commanded_speed_mps(self) -> float:
        """Forward speed commanded last."""
        return self._speed

    def drive(self, speed_mps: float, turn_rate_rad_s: float) -> None:
        """Command speed and turn rate; wheel speeds are limited to the drive speed."""
        half = 0.5 * self.geometry.wheel_track_m * turn_rate_rad_s
        left, right = speed_mps - half, speed_mps + half
        top = max(abs(left), abs(right))
        limit = self.params.drive.speed_mps + self.params.drive.turn_wheel_speed_mps
        if top > limit:
            left, right = left * limit / top, right * limit / top
        self._wheels = (float(left), float(right))
        self._speed = 0.5 * (left + right)

    def stop(self) -> None:
        """Zero wheel speeds."""
        self._wheels = (0.0, 0.0)
        self._speed = 0.0

    def _reference(self, nodes: Sequence[int]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """O_{T_K} of the reference nodes plus the current cycle (Section 2.3.2.1), cached for
        the cycle."""
        key = (tuple(int(i) for i in nodes), self._cycle)
        cached = self._reference_cache.get(key)
        if cached is None:
            cached = self.obstacles.reference_points(list(key[0]), self.topo_map, self._cycle)
            self._reference_cache[key] = cached
        return cached

    def dense_points(self, nodes: Sequence[int]) -> NDArray[np.float64]:
        """The dense obstacle points (Section 2.3.2.1's O-hat) of the reference nodes plus the
        current cycle, cached until the obstacle map changes."""
        key = (tuple(int(i) for i in nodes), self._cycle)
        cached = self._dense_cache.get(key)
        if cached is None:
            pts, w = self._reference(nodes)
            if len(pts) and float(w.sum()) >= self.obstacles.params.min_cluster_weight:
                op = self.obstacles.params
                pts = pts[dense_obstacle_mask(pts, w, op.cluster_radius_m, op.min_cluster_weight)]
            else:
                pts = pts[:0]
            cached = pts
            self._dense_cache[key] = cached
        return cached

    def free_length(
        self,
        start_xy: NDArray[np.float64],
        heading_rad: float,
        length_m: float,
        nodes: Sequence[int],
        radius_m: float | None = None,
    ) -> float:
        """Obstacle-free length of a straight move (Section 2.3.2.1, Figure 2.8) of a disc of
        ``radius_m`` (default r_r).

        The points of the reference nodes are first restricted to the swept corridor widened by
        twice the DBSCAN radius (the cluster membership of a point in the corridor depends only
        on points within that distance), then the dense clusters among them block the move;
        DBSCAN is skipped when the corridor's points cannot reach ``w_min`` together.
        """
        t0 = time.perf_counter()
        try:
            return self._free_length(start_xy, heading_rad, length_m, nodes, radius_m)
        finally:
            self.obstacle_check_s += time.perf_counter() - t0

    def _free_length(
        self,
        start_xy: NDArray[np.float64],
        heading_rad: float,
        length_m: float,
        nodes: Sequence[int],
        radius_m: float | None,
    ) -> float:
        pts, w = self._reference(nodes)
        return corridor_free_length(
            pts,
            w,
            np.asarray(start_xy, dtype=np.float64),
            heading_rad,
            length_m,
            self.geometry.radius_m if radius_m is None else float(radius_m),
            self.obstacles.params,
        )

    def free_length_among(
        self,
        start_xy: NDArray[np.float64],
        heading_rad: float,
        length_m: float,
        dense_points: NDArray[np.float64],
    ) -> float:
        """The swept free length against already-filtered dense points ``(M, 2)``."""
        if len(dense_points) == 0:
            return float(length_m)
        r = self.geometry.radius_m
        return float(
            swept_free_length(
                np.asarray(start_xy, dtype=np.float64),
                float(heading_rad),
                float(length_m),
                dense_points,
                r,
                self.obstacles.params.sweep_ignore_factor * r,
            )
        )

    def near_obstacle(self) -> bool:
        """Fast check (Section 2.3.2.1): recent points within r_r + 10 cm weigh more than 2."""
        p = self.params.path
        pts, w = self.obstacles.recent_points(self._cycle, p.fast_check_cycles)
        if len(pts) == 0:
            return False
        return bool(
            fast_obstacle_check(
                pts,
                w,
                self.pose.xy,
                self.geometry.radius_m + p.fast_check_margin_m,
                p.fast_check_weight,
            )
        )

    def recent_obstacles(self, seconds: float) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Obstacle points of the last ``seconds``."""
        return self.obstacles.recent_points(self._cycle, self.params.cycles(seconds))

    def delete_obstacles_near(self, xy: NDArray[np.float64], radius_m: float) -> None:
        """Rebuild the local obstacle map: delete the points around ``xy``."""
        self.obstacles.delete_points_near(np.asarray(xy, dtype=np.float64), float(radius_m))
        self._reference_cache.clear()
        self._dense_cache.clear()

    def add_contact_points(
        self, points_in_robot: NDArray[np.float64], weights: NDArray[np.float64]
    ) -> None:
        """Confirmed contact points into the obstacle map (world frame by the estimate)."""
        if len(points_in_robot):
            pts = self.pose.transform_points(points_in_robot)
            self.obstacles.add_points(pts, np.asarray(weights, dtype=np.float64), self._cycle)
            self._reference_cache.clear()
            self._dense_cache.clear()

    @property
    def correction_due(self) -> bool:
        """Whether the next cycle's step 5 corrects (every ``correction_every_cycles``)."""
        return (self._cycle + 1) % self.params.correction_every_cycles == 0

    def request_correction(self, nodes: Sequence[int]) -> None:
        """Correct against these nodes in the next cycle's correction step."""
        self._corrections = [int(i) for i in nodes]

    def request_node(self, lane: int) -> None:
        """Create a node on ``lane`` at the end of this cycle."""
        self._node_requests.append(int(lane))

    def visit(self, node: int) -> None:
        """Record a revisit of ``node``."""
        self.topo_map.visit(int(node), self._cycle)

    def plan_path(self, start: int, goal: int) -> list[int] | None:
        """Path from node ``start`` to node ``goal``."""
        return self.path_planner.plan_path(self.topo_map, int(start), int(goal))

    def block_edge(self, a: int, b: int) -> None:
        """Block an edge of the map graph."""
        self.topo_map.block_edge(int(a), int(b))

    def mark_unusable(self, node: int) -> None:
        """Mark a node unusable."""
        self.topo_map.mark_unusable(int(node))

    # ------------------------------------------------------------------ running
    def run(self, max_cycles: int) -> Failure | None:
        """Cycle until the mission ends or ``max_cycles`` pass (then ``TIME_LIMIT``)."""
        for _ in range(max_cycles):
            self.cycle_once()
            if self.finished:
                return self.failure
        self.abort(FailureReason.TIME_LIMIT, f"{max_cycles} cycles")
        return self.failure

    @property
    def distance_estimate_m(self) -> float:
        """Path length of the estimated trajectory (for logs)."""
        e = self.log.estimates_array()
        if len(e) < 2:
            return 0.0
        return float(np.hypot(*np.diff(e[:, :2], axis=0).T).sum())


def _check_context(robot: Robot) -> Context:
    """Static check that :class:`Robot` implements the automatons' context."""
    return robot
