"""Parameters of the robot's maps (Section 2.3): one frozen dataclass per component, SI units.

Values the dissertation gives are cited; every other default is our choice and says why (see
also ``docs/mapping.md``). Timestamps are main-loop cycle counts (Section 2.3.2: one cycle is
about 100 ms).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

from floorbot.errors import InputError


def _check_positive(obj: object, names: tuple[str, ...], *, allow_zero: bool = False) -> None:
    for name in names:
        value = getattr(obj, name)
        ok = math.isfinite(value) and (value >= 0 if allow_zero else value > 0)
        if not ok:
            bound = ">= 0" if allow_zero else "> 0"
            raise InputError(type(obj).__name__, f"must be finite and {bound}, got {value!r}", name)


def _check_int(obj: object, names: tuple[str, ...], minimum: int) -> None:
    for name in names:
        value = getattr(obj, name)
        if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
            raise InputError(
                type(obj).__name__, f"must be an int >= {minimum}, got {value!r}", name
            )


@dataclass(frozen=True)
class ObstacleMapParams:
    """The time-indexed obstacle map and its checks (Section 2.3.2, 2.3.2.1).

    Attributes
    ----------
    time_window_cycles : int
        epsilon_tau of Equations (2.1)/(2.2): a point with timestamp tau belongs to O_T if
        ``|t - tau| < time_window_cycles`` for some t in T (strict, as printed).
    join_distance_m : float
        epsilon_d of Equations (2.3)/(2.5): nodes of the same part closer than this (strict)
        join their timestamp sets.
    dedup_gap_cycles : int
        A timestamp of the descending T'_k is dropped if it lies fewer than this many cycles
        below the previous *kept* timestamp (Section 2.3.2; which neighbour is compared is our
        choice, see :func:`floorbot.mapping.obstacles.joined_timestamp_list`).
    max_timestamps : int
        T'_k is truncated to this many most recent timestamps (Section 2.3.2).
    cluster_radius_m : float
        r_o: DBSCAN neighbourhood radius (Section 2.3.2.1).
    min_cluster_weight : float
        w_min: summed weight within r_o that makes a point a cluster core (Section 2.3.2.1).
    fast_check_cycles : int
        The fast check considers points of the last epsilon_tau cycles (Section 2.3.2.1).
    fast_check_margin_m : float
        ... within r_r + this margin of the robot (Section 2.3.2.1).
    fast_check_weight : float
        ... and reports an obstacle when their total weight exceeds this (w_min, 2.3.2.1).
    sweep_ignore_factor : float
        The swept check ignores points within this factor times r_r of the start
        (Section 2.3.2.1, Figure 2.8).
    beam_clear_half_width_m, beam_clear_end_margin_m, beam_clear_window_cycles
        Beam clearing (:meth:`ObstacleMap.clear_beams`, our design; the dissertation relies on
        DBSCAN alone): a laser return proves its beam's path free, so earlier laser points
        within ``beam_clear_half_width_m`` of the stretch from the beam's origin to
        ``beam_clear_end_margin_m`` short of the return are deleted, among the points of the
        last ``beam_clear_window_cycles`` cycles. Our choices: 1.5 cm, a few times the range
        noise at close range, so a beam passing beside a real obstacle's points keeps them;
        5 cm, so a wall point measured short by the range noise (which grows with the range)
        is not deleted by a later return from the same wall; 3 000 cycles (5 minutes), over
        which odometry and the corrections keep the robot's estimate locally consistent with
        its recent points (older points may lie where drift put them).
    """

    time_window_cycles: int = 70  # epsilon_tau, Section 2.3.2, Equation (2.1)
    join_distance_m: float = 0.5  # epsilon_d, Section 2.3.2, Equation (2.3)
    dedup_gap_cycles: int = 10  # Section 2.3.2, after Equation (2.4)
    max_timestamps: int = 50  # Section 2.3.2, after Equation (2.4)
    cluster_radius_m: float = 0.10  # r_o, Section 2.3.2.1
    min_cluster_weight: float = 2.0  # w_min, Section 2.3.2.1
    fast_check_cycles: int = 70  # epsilon_tau, Section 2.3.2.1
    fast_check_margin_m: float = 0.10  # r_r + 10 cm, Section 2.3.2.1
    fast_check_weight: float = 2.0  # w_min, Section 2.3.2.1
    sweep_ignore_factor: float = 0.6  # 0.6 r_r, Section 2.3.2.1, Figure 2.8
    beam_clear_half_width_m: float = 0.015  # our choice (beam clearing)
    beam_clear_end_margin_m: float = 0.05  # our choice (beam clearing)
    beam_clear_window_cycles: int = 3000  # our choice (beam clearing): 5 minutes

    def __post_init__(self) -> None:
        _check_int(
            self,
            (
                "time_window_cycles",
                "max_timestamps",
                "fast_check_cycles",
                "beam_clear_window_cycles",
            ),
            1,
        )
        _check_positive(self, ("beam_clear_half_width_m", "beam_clear_end_margin_m"))
        _check_int(self, ("dedup_gap_cycles",), 0)
        _check_positive(self, ("join_distance_m", "cluster_radius_m", "min_cluster_weight"))
        _check_positive(
            self,
            ("fast_check_margin_m", "fast_check_weight", "sweep_ignore_factor"),
            allow_zero=True,
        )


@dataclass(frozen=True)
class TopoMapParams:
    """The topo-metric map's spatial index and flag bookkeeping (Section 2.3.1, 2.4.2.1).

    The dissertation describes neither; every value is our choice.

    Attributes
    ----------
    grid_cell_m : float
        Cell size of the uniform grid hash behind ``nodes_within`` / ``nearest``. Our choice:
        0.5 m, the join distance epsilon_d and the 50 cm radii of Sections 2.4.2.1 / 2.5.5.1,
        so that the common queries touch 3 x 3 or 4 x 4 cells (measured in ``bench map``).
    no_start_radius_m : float
        A change of the map (a new node, an obstacle point added or deleted) within this
        distance of a border node clears its "no valid starting node" flags (Section 2.4.2.1:
        "changes in the map may render this information out-of-date"). Our choice: 1.0 m,
        which covers everything the flag depends on: the starting nodes lie delta_l = 0.3 m
        from the border node, the check between them is r_r = 0.173 m wide, and the obstacle
        points used come from nodes within epsilon_d = 0.5 m (0.3 + 0.173 + 0.5 < 1.0).
    border_radius_m : float
        Radius of the neighbourhood in which :meth:`TopoMap.border_nodes` looks for the
        surrounding nodes of a node (``extending=False``). Our choice: 0.45 m, 1.5 lane
        spacings, so that the nodes of both adjacent lanes are seen.
    border_gap_rad : float
        A node is a border node of its part (``extending=False``) when the bearings to the
        other nodes of its part within ``border_radius_m`` leave an angular gap wider than
        this. Our choice: 100 deg; an interior meander node has neighbours every 90 deg or
        closer, a node on a part's side or lane end has a gap of about 180 deg.
    """

    grid_cell_m: float = 0.5  # our choice, see above
    no_start_radius_m: float = 1.0  # our choice, see above
    border_radius_m: float = 0.45  # our choice, see above
    border_gap_rad: float = math.radians(100.0)  # our choice, see above

    def __post_init__(self) -> None:
        _check_positive(self, tuple(f.name for f in fields(self)))
        if self.border_gap_rad >= 2.0 * math.pi:
            raise InputError(
                "TopoMapParams", f"must be < 2 pi, got {self.border_gap_rad!r}", "border_gap_rad"
            )
