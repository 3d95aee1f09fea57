"""Parameters of the path planner and the part-lane planner (Section 2.4), SI units.

One frozen dataclass per component. Values the dissertation gives are cited with their section,
equation or figure; every other default says "our choice" and why (``docs/planning.md`` repeats
the reasons).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from floorbot.errors import InputError

_SOURCE = "planning parameters"


def _positive(owner: str, name: str, value: float) -> None:
    if not (math.isfinite(value) and value > 0.0):
        raise InputError(
            _SOURCE, f"must be a positive finite number, got {value!r}", f"{owner}.{name}"
        )


def _non_negative(owner: str, name: str, value: float) -> None:
    if not (math.isfinite(value) and value >= 0.0):
        raise InputError(
            _SOURCE, f"must be a non-negative finite number, got {value!r}", f"{owner}.{name}"
        )


@dataclass(frozen=True)
class PathPlannerParams:
    """Path planning on the topo-metric graph (Section 2.4.1).

    The obstacle-proximity factor of Equation (2.7) is our design (the dissertation only says it
    is 1 without close obstacles and grows as obstacles come closer). For node ``j`` let ``d_j``
    be its *obstacle distance*: the smallest radius within which the obstacle points' weights
    sum to ``proximity_min_weight`` (w_min = 2.0, the density DBSCAN demands of a real obstacle
    in Section 2.3.2.1, so a single false laser point of weight 0.7 does not count). Then

    ``c_j = 1 + proximity_gain * clip((clearance_radius_m - d_j) / (clearance_radius_m -
    robot_radius_m), 0, 1)``:

    1 beyond the clearance radius, rising linearly to ``1 + proximity_gain`` where an obstacle
    touches the robot's cover. A path beside a wall thus costs up to three times its length, so
    a detour of up to that factor through open space is preferred, but a corridor stays usable.
    """

    clearance_radius_m: float = 0.50  # our choice: the lane-proximity radius of Section 2.4.2.1
    robot_radius_m: float = 0.173  # r_r, Section 2.2
    proximity_gain: float = 2.0  # our choice: a node beside a wall costs up to 3x
    proximity_min_weight: float = 2.0  # w_min, Section 2.3.2.1
    # Section 2.5.4.2: a blocked edge "greatly increased" in cost; our choice: an additive
    # 1 km, so that a blocked edge is used only when no unblocked path exists at all.
    blocked_edge_penalty_m: float = 1000.0

    def __post_init__(self) -> None:
        owner = "PathPlannerParams"
        for name in ("clearance_radius_m", "robot_radius_m", "proximity_min_weight"):
            _positive(owner, name, getattr(self, name))
        for name in ("proximity_gain", "blocked_edge_penalty_m"):
            _non_negative(owner, name, getattr(self, name))
        if self.clearance_radius_m <= self.robot_radius_m:
            raise InputError(
                _SOURCE,
                f"must exceed robot_radius_m = {self.robot_radius_m}, "
                f"got {self.clearance_radius_m}",
                f"{owner}.clearance_radius_m",
            )


@dataclass(frozen=True)
class LanePlannerParams:
    """Part-lane planning (Section 2.4.2): candidates, lengths, selection, adjustment."""

    # --- candidates (Section 2.4.2.1, Figure 2.12) ---
    lane_spacing_m: float = 0.30  # delta_l, Section 2.4.2.1
    start_step_m: float = 0.05  # adjacent starting nodes m are 5 cm apart, Figure 2.12a
    # our choice: each border node carries the starting nodes within +-half a node spacing
    # (nodes are 10 cm apart, Section 2.5.5.1) along its border, so the lattice is gapless
    start_reach_m: float = 0.05
    # our choice: at a lane's end the starting nodes run across the lane's end, +-half the lane
    # spacing, so the lattices of adjacent lanes' ends (30 cm apart) meet
    end_start_reach_m: float = 0.15
    robot_radius_m: float = 0.173  # r_r, Section 2.2
    # --- topo-metric length s' (Figure 2.13) ---
    proximity_m: float = 0.50  # every lane point within 50 cm of the parent part's nodes
    # our choice: the dissertation gives no cap for parallel lanes; 12 m exceeds any room
    max_parallel_length_m: float = 12.0
    # --- obstacle check of the swept area (Section 2.3.2.1, Figure 2.14) ---
    obstacle_nodes_radius_m: float = 0.50  # obstacles of all nodes within 50 cm of the lane
    cluster_radius_m: float = 0.10  # r_o, Section 2.3.2.1
    cluster_min_weight: float = 2.0  # w_min, Section 2.3.2.1
    sweep_ignore_factor: float = 0.6  # ignore points within 0.6 r_r of the start, Figure 2.8
    # our choice: obstacle points are merged into 2 cm cells (summing weights) before DBSCAN;
    # the positions move by at most 1.4 cm, the clusters' summed weights are kept
    merge_cell_m: float = 0.02
    # --- minimum lengths (Section 2.4.2.1) ---
    min_length_extend_m: float = 0.20  # a parallel lane extending the current part
    min_length_new_m: float = 0.40  # all other lanes
    # --- piercing lanes (Figure 2.15) ---
    piercing_min_length_m: float = 0.60
    piercing_max_length_m: float = 1.40
    piercing_narrow_length_m: float = 0.60  # the first 60 cm ...
    piercing_narrow_distance_m: float = 0.25  # ... pass within 25 cm of an obstacle point
    # our choice ("various steep angles relative to the map border"): 45..135 deg in 15 deg steps
    piercing_angles_deg: tuple[float, ...] = (45.0, 60.0, 75.0, 90.0, 105.0, 120.0, 135.0)
    # our choice: a piercing lane ignores the nodes within 2 r_r of its start (its own border
    # leaves the swept strip there for angles >= 45 deg) and keeps r_r from every other node
    piercing_node_ignore_factor: float = 2.0
    # our choice: the on-the-spot turn after a piercing lane (Section 2.5.5.2 gives no angle);
    # a full turn shows every bearing to every laser beam whatever their layout
    piercing_scan_turn_rad: float = 2.0 * math.pi
    # --- selection (Section 2.4.2.2) ---
    extend_length_fraction: float = 0.7  # Equation (2.8)
    benefit_length_unit_m: float = 0.10  # Equation (2.11)
    benefit_offset: float = 5.0  # Equation (2.11)
    cost_base: float = 0.1  # Equation (2.12)
    cost_tanh_scale_m: float = 20.0  # Equation (2.12)
    priority_distance_m: float = 2.5  # priority planning, Section 2.4.2.2
    # --- adjustment (Section 2.4.2.3) ---
    spacing_factors: tuple[float, ...] = (0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)  # eta
    # our choice: an extension that fits nowhere at delta_l (a wall closer than delta_l + r_r
    # beside the last lane) is retried at these reduced spacings, largest first, so the strip
    # along the wall gets one more lane of the part (the dissertation varies eta only for a new
    # part's first lane; without this, the strip of up to delta_l along every wall parallel to
    # the lanes stays uncleaned). From 0.5 up: such a lane adds at least half a cleaning width
    # of new floor (a narrower strip is not worth a lane; a 60 cm corridor stays a chain of
    # piercing lanes). In 5 cm steps of eta (1.5 cm of spacing), so the lane fits close to the
    # wall. Empty: no retry.
    extend_spacing_factors: tuple[float, ...] = (
        0.5, 0.55, 0.6, 0.65, 0.7, 0.75, 0.8, 0.85, 0.9, 0.95,
    )  # fmt: skip
    # our choice: a lane "runs close to" a parent-border node beside it (along the lane) at most
    # delta_l plus half the 5 cm lattice step across: at the full spacing a lane is close to
    # every border node beside it, so a reduced spacing wins only by running beside more of
    # them (passing an obstacle, Figure 2.20), never by reaching a second row of nodes
    close_node_radius_m: float = 0.325
    max_start_shift_m: float = 0.50  # Figure 2.21: up to 50 cm backwards
    # our choice: the shifted start keeps this gap to the obstacle behind it
    start_shift_margin_m: float = 0.01
    # --- the very first lane (Section 2.5.5.3) ---
    first_lane_length_m: float = 1.90
    # --- redundancy (Figure 2.16), our choice: a start is "covered" by a lane of the same
    # group if it lies on that lane within half the 5 cm lattice step sideways
    redundant_lateral_tolerance_m: float = 0.025

    def __post_init__(self) -> None:
        owner = "LanePlannerParams"
        for name in (
            "lane_spacing_m",
            "start_step_m",
            "robot_radius_m",
            "proximity_m",
            "max_parallel_length_m",
            "obstacle_nodes_radius_m",
            "cluster_radius_m",
            "cluster_min_weight",
            "merge_cell_m",
            "min_length_extend_m",
            "min_length_new_m",
            "piercing_min_length_m",
            "piercing_max_length_m",
            "piercing_narrow_length_m",
            "piercing_narrow_distance_m",
            "benefit_length_unit_m",
            "benefit_offset",
            "cost_base",
            "cost_tanh_scale_m",
            "priority_distance_m",
            "close_node_radius_m",
            "first_lane_length_m",
            "piercing_node_ignore_factor",
            "extend_length_fraction",
        ):
            _positive(owner, name, getattr(self, name))
        for name in (
            "start_reach_m",
            "end_start_reach_m",
            "sweep_ignore_factor",
            "max_start_shift_m",
            "start_shift_margin_m",
            "piercing_scan_turn_rad",
            "redundant_lateral_tolerance_m",
        ):
            _non_negative(owner, name, getattr(self, name))
        if self.extend_length_fraction > 1.0:
            raise InputError(
                _SOURCE,
                f"must be in (0, 1], got {self.extend_length_fraction}",
                f"{owner}.extend_length_fraction",
            )
        if self.piercing_min_length_m > self.piercing_max_length_m:
            raise InputError(
                _SOURCE,
                f"must not exceed piercing_max_length_m = {self.piercing_max_length_m}",
                f"{owner}.piercing_min_length_m",
            )
        if not self.piercing_angles_deg or any(
            not (0.0 < a < 180.0) for a in self.piercing_angles_deg
        ):
            raise InputError(
                _SOURCE,
                f"needs angles in (0, 180) deg, got {self.piercing_angles_deg}",
                f"{owner}.piercing_angles_deg",
            )
        if any(not (0.0 < e <= 1.0) for e in self.extend_spacing_factors):
            raise InputError(
                _SOURCE,
                f"needs factors in (0, 1], got {self.extend_spacing_factors}",
                f"{owner}.extend_spacing_factors",
            )
        if not self.spacing_factors or any(not (0.0 < e <= 1.0) for e in self.spacing_factors):
            raise InputError(
                _SOURCE,
                f"needs factors in (0, 1], got {self.spacing_factors}",
                f"{owner}.spacing_factors",
            )

    @property
    def sweep_ignore_radius_m(self) -> float:
        """Points this close to a move's start are ignored (0.6 r_r, Figure 2.8)."""
        return self.sweep_ignore_factor * self.robot_radius_m

    @property
    def piercing_node_ignore_radius_m(self) -> float:
        """Nodes this close to a piercing lane's start do not limit its length."""
        return self.piercing_node_ignore_factor * self.robot_radius_m
