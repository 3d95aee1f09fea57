"""Parameters of the robot's control (Section 2.5): one frozen dataclass per automaton.

Every default is the dissertation's value with its section cited, or marked "our choice" with the
reason; the reasons are collected in ``docs/control.md``. Units are SI (metres, radians, seconds);
durations the main loop counts are converted to cycles through the loop period. Derived values
are properties.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from typing import Any

from floorbot.errors import InputError


def _check_positive(obj: Any) -> None:
    """Every int/float field of ``obj`` must be finite and > 0."""
    for f in fields(obj):
        value = getattr(obj, f.name)
        if isinstance(value, bool) or not isinstance(value, int | float):
            continue
        if not (math.isfinite(value) and value > 0):
            raise InputError(
                type(obj).__name__, f"must be a positive number, got {value!r}", f.name
            )


@dataclass(frozen=True)
class DriveParams:
    """Speeds of the automatons' motions.

    The dissertation gives no speeds for the prototype (our choices, below the simulator's
    0.3 m/s wheel limit): lanes and travel at 0.25 m/s, slow approaches at 0.05 m/s, turns on the
    spot at 0.1 m/s per wheel (0.65 rad/s), slow obstacle-map rebuild turns at 0.04 m/s per wheel.
    """

    speed_mps: float = 0.25  # our choice
    slow_speed_mps: float = 0.05  # our choice
    turn_wheel_speed_mps: float = 0.10  # our choice
    slow_turn_wheel_speed_mps: float = 0.04  # our choice
    heading_gain_per_s: float = 2.0  # our choice: P gain on the heading error of straight moves
    turn_gain_per_s: float = 4.0  # our choice: P gain of turns (limited by the wheel speed)
    turn_tolerance_rad: float = math.radians(2.0)  # our choice: a turn on the spot is done

    def __post_init__(self) -> None:
        _check_positive(self)


@dataclass(frozen=True)
class CollisionParams:
    """Collision handling (Section 2.5.3)."""

    confirm_s: float = 0.2  # Section 2.5.3: confirm by waiting 200 ms
    backoff_m: float = 0.01  # Section 2.5.3: back away by 1 cm
    # "disregards rearward collisions detected during fast forward movements" (Section 2.5.3);
    # the thresholds are our choice: rearward = more than 90 deg off the heading, fast = above
    # 60 % of the drive speed
    rearward_rad: float = math.radians(90.0)
    fast_forward_mps: float = 0.15
    # our choice: side contacts (between these angles) are first turned towards the front so
    # that reversing moves away from the obstacle; the turn on the spot of a circular body never
    # hits anything
    reverse_cone_rad: float = math.radians(60.0)
    rear_clearance_m: float = 0.01  # our choice: free margin behind the cover to reverse
    recent_obstacle_s: float = 7.0  # our choice: "recently-detected" = the TIOM's eps_tau window
    backoff_timeout_s: float = 3.0  # our choice: a back-off that makes no progress gives up

    def __post_init__(self) -> None:
        _check_positive(self)


@dataclass(frozen=True)
class PathParams:
    """Path following (Section 2.5.4) and its off-map approach (Section 2.5.4.1)."""

    turn_on_spot_rad: float = math.radians(40.0)  # Section 2.5.4
    turn_on_spot_near_obstacles_rad: float = math.radians(5.0)  # Section 2.5.4
    fast_check_margin_m: float = 0.10  # Section 2.3.2.1: r_r + 10 cm
    fast_check_weight: float = 2.0  # Section 2.3.2.1: w_min
    fast_check_cycles: int = 70  # Section 2.3.2.1: eps_tau
    correction_nodes: int = 3  # Section 2.5.4: three map nodes from the vicinity
    correction_radius_m: float = 0.6  # our choice: "the robot's vicinity"
    blocked_distance_m: float = 0.10  # Section 2.5.4: obstacle within 10 cm -> avoidance
    precise_radius_m: float = 0.05  # Section 2.5.4.1: slow, stationary turns within 5 cm
    # our choice: the off-map approach checks its straight move with a disc 2 cm smaller than
    # the body (VFH+'s r_v, Section 2.5.4.2). A lane starts at an obstacle by design and the
    # last lane ended 1 cm before it, so the approach runs along the obstacle with ~1 cm
    # clearance, which the obstacle map's noise fills (docs/control.md).
    approach_disc_shrink_m: float = 0.02
    goal_tolerance_m: float = 0.02  # our choice: the lane start is reached within 2 cm
    subgoal_tolerance_m: float = 0.08  # our choice: an intermediate node is passed within 8 cm
    node_tolerance_m: float = 0.05  # our choice: the last node of a path is reached within 5 cm
    shortcut_subgoals: int = 8  # Section 2.5.4.1: N - k <= 8
    shortcut_distance_m: float = 0.80  # Section 2.5.4.1: 80 cm
    subgoal_timeout_s: float = 60.0  # our choice: a subgoal not reached in 60 s is blocked

    def __post_init__(self) -> None:
        _check_positive(self)


@dataclass(frozen=True)
class AvoidanceParams:
    """Obstacle avoidance (Section 2.5.4.2): the obstacle-map rebuild and VFH+."""

    rebuild_radius_m: float = 0.5  # our choice: the TIOM's eps_d around the robot
    rebuild_turn_rad: float = math.radians(90.0)  # Section 2.5.4.2: slow turn of +-90 deg
    bin_rad: float = math.radians(5.0)  # Section 2.5.4.2: 5 deg histogram
    disc_shrink_m: float = 0.02  # Section 2.5.4.2: r_v = r_r - 2 cm
    window_min_m: float = 0.05  # Equation (2.14)
    window_max_m: float = 1.00  # Equation (2.14)
    blocked_weight: float = 2.8  # Section 2.5.4.2: blocked at omega >= 2.8
    open_weight: float = 2.0  # Section 2.5.4.2: open again below 2.0
    wide_valley_bins: int = 5  # Section 2.5.4.2: narrower valleys give only their centre
    recent_s: float = 12.0  # Section 2.5.4.2: obstacles of the last 12 s
    # cost weights of VFH+ (Ulrich and Borenstein [150], mu1 > mu2 + mu3): target, current
    # heading, previous direction
    mu_target: float = 5.0
    mu_heading: float = 2.0
    mu_previous: float = 2.0
    abort_s: float = 30.0  # Section 2.5.4.2: stop VFH after 30 s
    abort_off_edge_m: float = 0.30  # Section 2.5.4.2: or 30 cm from the edge
    off_line_speed_fraction: float = 0.5  # our choice: reduced speed off the direct line
    off_line_rad: float = math.radians(10.0)  # our choice: "not driving directly" beyond 10 deg
    blocked_edge_cost: float = 1.0e6  # Section 2.5.4.2: "greatly increasing its travel cost"

    def __post_init__(self) -> None:
        _check_positive(self)
        if self.open_weight > self.blocked_weight:
            raise InputError(
                "AvoidanceParams", "must not exceed blocked_weight (hysteresis)", "open_weight"
            )
        if self.window_min_m > self.window_max_m:
            raise InputError("AvoidanceParams", "must not exceed window_max_m", "window_min_m")


@dataclass(frozen=True)
class LaneParams:
    """Lane driving (Section 2.5.5)."""

    lookahead_m: float = 0.60  # Section 2.5.5.1: d_l = 60 cm
    kp_per_s: float = 1.5  # our choice: PI gains on the bearing of the look-ahead point
    ki_per_s2: float = 0.1  # our choice
    integral_limit_rad_s: float = 0.5  # our choice: anti wind-up
    node_spacing_m: float = 0.10  # Section 2.5.5.1: a node every 10 cm
    slow_distance_m: float = 0.10  # Section 2.5.5.1: slow approach within 10 cm
    stop_distance_m: float = 0.01  # Section 2.5.5.1: stop at 1 cm
    pass_timeout_s: float = 5.0  # Section 2.5.5.1: continue after 5 s
    lengthen_distance_m: float = 0.50  # Section 2.5.5.1: lengthen if an obstacle < 50 cm ahead
    first_lane_max_m: float = 1.90  # Section 2.5.5.3
    parent_edge_radius_m: float = 0.50  # Figure 2.25a: parent-part nodes within 50 cm
    neighbour_edges: int = 3  # Figure 2.25b: 3 predecessors and 3 successors
    # our choice (runs without images, Section 2.5.5.1): a node of another lane within 10 cm
    # ahead of the robot means a previously cleaned part is reached; 10 cm stays below the
    # closest lane spacing the planner may choose (0.4 x 30 cm)
    cleaned_radius_m: float = 0.10
    correction_radius_m: float = 0.6  # our choice: border nodes for the correction
    correction_nodes: int = 3  # our choice, as in path following
    piercing_turn_rad: float = 2.0 * math.pi  # our choice: a full turn after a piercing lane
    check_ahead_m: float = 0.6  # our choice: length of the obstacle check ahead (>= 50 cm)
    # our choice (edge lanes, floorbot.planning.edges): the check ahead ignores points more than
    # r_r - 2 cm beside the lane line (the planner keeps the line r_r + 2 cm from the points)
    edge_side_margin_m: float = 0.02

    def __post_init__(self) -> None:
        _check_positive(self)


@dataclass(frozen=True)
class ControlParams:
    """All parameters of the control: the main loop period and one set per automaton."""

    cycle_s: float = 0.1  # Section 2.5.1: 10 Hz
    # our choice: a visual correction every 5th cycle; with three nodes per correction, two
    # corrections a second give the "about six estimates per second while extending the map"
    # of the dissertation's robot (Section 3.2.4.2), in both modes (the oracle stands in for
    # min-warping, so it gives as many estimates)
    correction_every_cycles: int = 5
    # our design: each laser return deletes the earlier laser points its beam passed through
    # (ObstacleMap.clear_beams); False gives the dissertation's obstacle map (DBSCAN only)
    beam_clearing: bool = True
    # our choice: with beam clearing, the light points within r_r - 3 cm of the estimated
    # position are deleted at each laser image (ObstacleMap.clear_beams); 3 cm keeps the
    # points on an obstacle the bumper touches through a few centimetres of estimate jitter
    footprint_clear_inset_m: float = 0.03
    drive: DriveParams = field(default_factory=DriveParams)
    collision: CollisionParams = field(default_factory=CollisionParams)
    path: PathParams = field(default_factory=PathParams)
    avoidance: AvoidanceParams = field(default_factory=AvoidanceParams)
    lane: LaneParams = field(default_factory=LaneParams)

    def __post_init__(self) -> None:
        _check_positive(self)

    def cycles(self, seconds: float) -> int:
        """A duration in whole main-loop cycles (at least 1)."""
        return max(1, round(seconds / self.cycle_s))
