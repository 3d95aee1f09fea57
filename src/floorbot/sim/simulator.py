"""The simulator: state transition of the robot body and its raw sensors, plus ground truth.

:class:`Simulator` is the physics (Gymnasium's line between an environment's transition and the
code that drives it): :meth:`Simulator.step` takes commanded wheel speeds, advances one
main-loop cycle of ``SimParams.cycle_s`` (Section 2.5.1) and returns the raw sensor values of
that cycle (:class:`RawSensors`). The integer cycle count is the timestamp of everything
(Section 2.3.2: the main-loop cycle count is the TIOM timestamp). The robot framework never sees
this class; it talks to :class:`floorbot.sim.robot_io.SimRobotIO`. Evaluation code reads the
ground truth through :attr:`Simulator.truth` (:class:`SimGroundTruth`).

Determinism: every random draw comes from one ``numpy.random.Generator`` seeded by ``seed``, in
fixed-size blocks per cycle, so the same seed and the same commands give the identical
trajectory and sensor stream.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import Point

from floorbot.errors import InputError, InvalidPoseError
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.sim import kernels as B
from floorbot.sim.collision import SegmentIndex, index_obstacles, nearest_obstacle
from floorbot.sim.coverage import (
    CoverageStats,
    GridSpec,
    ReachableFloor,
    coverage_stats,
    floor_heights,
    reachable_floor,
)
from floorbot.sim.kernels import (
    C_ADC,
    C_BIAS,
    C_DRAG,
    C_FALSE,
    C_MAXSHIFT,
    C_NOISE,
    C_SPOT,
    C_VIBP,
    C_VIBS,
    C_VIBV,
    C_VMAX,
    CPARAM_SIZE,
    L_MISS,
    L_MOUNT,
    L_RANGE,
    L_SIG0,
    L_SIGQ,
    L_SPUR,
    LPARAM_SIZE,
    cast_beams,
    contact_sensor,
)
from floorbot.sim.params import SimParams
from floorbot.world.model import World

_BLOCK = 256  # cycles of random numbers drawn at once
_N_NORMAL = 2 + 4 + 8  # encoders, LDRs, beams
_N_UNIFORM = 2 + 3 * 8  # vibration, beams


@dataclass(frozen=True)
class TiltState:
    """Floor heights under the three wheel-contact points (Figure 4.19): ``l``, ``r``, ``c``."""

    left_m: float
    right_m: float
    caster_m: float


@dataclass(frozen=True, eq=False)
class RawSensors:
    """Raw sensor values of one cycle.

    Attributes
    ----------
    cycle : int
        Main-loop cycle count after this step (the timestamp).
    encoder_ticks : (2,) int64
        Left and right encoder ticks since the previous cycle.
    ldr_counts : (4,) float64
        LDR readings (front, left, back, right) in ADC counts.
    laser_points_in_robot : (N, 2) float64
        Obstacle points of this cycle's obstacle-detection image (empty without an image).
    laser_subset : int or None
        Active beam subset (0 or 1) if an image was taken this cycle.
    laser_origins_in_robot : (N, 2) float64
        The origin (mount point) of each laser point's beam.
    """

    cycle: int
    encoder_ticks: NDArray[np.int64]
    ldr_counts: NDArray[np.float64]
    laser_points_in_robot: NDArray[np.float64]
    laser_subset: int | None
    laser_origins_in_robot: NDArray[np.float64] = field(default_factory=lambda: np.zeros((0, 2)))


class Simulator:
    """The simulated robot in a world.

    Parameters
    ----------
    world : World
        The environment; its body-band obstacles ``(0, h_r)`` stop the body, its laser-band
        obstacles (at ``RobotGeometry.laser_height_m``) reflect the beams.
    params : SimParams, optional
        Robot and sensor parameters.
    seed : int
        Seed of the simulator's random generator.
    start : Pose2D, optional
        Start pose (default ``world.home``).

    Raises
    ------
    InvalidPoseError
        If the body at the start pose overlaps an obstacle.
    """

    def __init__(
        self,
        world: World,
        params: SimParams | None = None,
        seed: int = 0,
        start: Pose2D | None = None,
    ) -> None:
        self.world = world
        self.params = params or SimParams()
        self.seed = int(seed)
        p = self.params
        g = p.geometry
        self._rng = np.random.default_rng(self.seed)
        body_obs = world.obstacles(0.0, g.height_m)
        laser_obs = world.obstacles(g.laser_height_m, g.laser_height_m)
        bounds = _bounds(world, [*body_obs, *laser_obs])
        self.body_index: SegmentIndex = index_obstacles(body_obs, bounds, p.grid_cell_m)
        self.laser_index: SegmentIndex = index_obstacles(laser_obs, bounds, p.grid_cell_m)
        self.grid = GridSpec.around(bounds, p.coverage_cell_m)
        self._gmeta = self.grid.meta
        self._heights = floor_heights(world, self.grid)
        self._covered = np.zeros((self.grid.rows, self.grid.cols), np.uint8)
        self._reachable: ReachableFloor | None = None

        # packed parameters
        d, e, c, lz = p.drive, p.encoder, p.contact, p.laser
        bp = np.zeros(B.PARAM_SIZE)
        bp[B.P_R], bp[B.P_RW], bp[B.P_DT] = g.radius_m, g.wheel_offset_m, p.substep_s
        bp[B.P_NSUB], bp[B.P_AMAX], bp[B.P_VMAX] = (
            p.substeps,
            d.max_wheel_accel_mps2,
            (d.max_wheel_speed_mps),
        )
        bp[B.P_SKIN], bp[B.P_SLIDE], bp[B.P_TOL] = (
            d.contact_skin_m,
            d.slide_fraction,
            d.contact_tolerance_m,
        )
        bp[B.P_HALFW], bp[B.P_SPIN] = 0.5 * g.cleaning_width_m, e.blocked_spin_fraction
        bp[B.P_CCAP] = 4.0 * c.max_shift_m
        bp[B.P_TPM] = e.ticks_per_rev / (2.0 * math.pi * g.wheel_radius_m)
        bp[B.P_NOISE], bp[B.P_SLIP], bp[B.P_RC] = (
            e.noise_fraction,
            e.slip_fraction,
            g.caster_offset_m,
        )
        self._bp = bp
        cp = np.zeros(CPARAM_SIZE)
        cp[C_MAXSHIFT], cp[C_BIAS], cp[C_DRAG] = (
            c.max_shift_m,
            c.bias_amplitude_rad,
            (c.drag_coefficient),
        )
        cp[C_SPOT], cp[C_NOISE], cp[C_ADC] = c.spot_width_m, c.noise_counts, c.adc_max_counts
        cp[C_FALSE], cp[C_VIBP], cp[C_VIBS] = (
            float(c.false_triggers),
            c.vibration_prob_per_cycle,
            c.vibration_shift_m,
        )
        cp[C_VIBV], cp[C_VMAX] = c.vibration_min_speed_mps, d.max_wheel_speed_mps
        self._cp = cp
        lp = np.zeros(LPARAM_SIZE)
        lp[L_RANGE], lp[L_SIG0], lp[L_SIGQ] = lz.max_range_m, lz.sigma0_m, lz.sigma_quadratic_per_m
        lp[L_MISS], lp[L_SPUR], lp[L_MOUNT] = lz.miss_prob, lz.spurious_prob, lz.mount_radius_m
        self._lp = lp
        mount = np.radians(np.asarray(lz.mount_deg, dtype=np.float64))
        self.beam_mount_in_robot = lz.mount_radius_m * np.column_stack(
            [np.cos(mount), np.sin(mount)]
        )
        self.beam_direction_rad = mount + np.radians(np.asarray(lz.skew_deg, dtype=np.float64))
        self._subsets = [np.asarray(s, dtype=np.int64) for s in lz.subsets]
        if len(self._subsets) != 2 or any(len(s) > 8 for s in self._subsets):
            raise InputError(
                "SimParams",
                "must be two subsets of at most 8 beams, got sizes "
                f"{[len(s) for s in self._subsets]}",
                "laser.subsets",
            )
        ang = np.radians([0.0, 90.0, 180.0, 270.0])
        self.ldr_positions = c.ldr_radius_m * np.column_stack([np.cos(ang), np.sin(ang)])

        # per-robot sensor imperfections (drawn once, first from the stream)
        self.ldr_gains = c.gain_counts * (1.0 + c.gain_spread_fraction * self._rng.normal(size=4))
        self.ldr_offsets = c.offset_counts + c.offset_spread_counts * self._rng.normal(size=4)

        start_pose = start or world.home
        self._state = np.zeros(B.STATE_SIZE)
        self._out = np.zeros(B.OUT_SIZE)
        self._ldr = np.zeros(4)
        self._disp = np.zeros(2)
        self._pts = np.zeros((8, 4))
        self._nrm = np.empty((0, _N_NORMAL))
        self._uni = np.empty((0, _N_UNIFORM))
        self._row = 0
        self.cycle = 0
        self._images = 0
        self._contacts = 0
        self._traj = np.zeros((1024, 3))
        self.reset_pose(start_pose)
        self.truth = SimGroundTruth(self)

    # ------------------------------------------------------------------ transition
    def reset_pose(self, pose: Pose2D) -> None:
        """Place the robot at rest at ``pose`` (simulator side only: evaluation, calibration).

        Raises
        ------
        InvalidPoseError
            If the body would overlap an obstacle there.
        """
        r = self.params.geometry.radius_m
        ix = self.body_index
        d, _, _ = nearest_obstacle(
            pose.x, pose.y, r, ix.segments, ix.meta, ix.cell_start, ix.cell_items
        )
        if d < r:
            raise InvalidPoseError(
                f"pose ({pose.x:.3f}, {pose.y:.3f}, {pose.theta:.3f})",
                f"the robot body (radius {r} m) overlaps an obstacle of world {self.world.name!r}",
            )
        if bool(self.world.obstacle_union().contains(Point(pose.x, pose.y))):
            raise InvalidPoseError(
                f"pose ({pose.x:.3f}, {pose.y:.3f}, {pose.theta:.3f})",
                f"the robot centre lies inside an obstacle of world {self.world.name!r}",
            )
        s = self._state
        s[:] = 0.0
        s[B.S_X], s[B.S_Y], s[B.S_TH] = pose.x, pose.y, float(wrap_angle(pose.theta))
        self._traj_len = 0
        self._record()

    def _record(self) -> None:
        if self._traj_len >= len(self._traj):
            self._traj = np.concatenate([self._traj, np.zeros_like(self._traj)])
        self._traj[self._traj_len] = self._state[:3]
        self._traj_len += 1

    def _refill(self) -> None:
        self._nrm = self._rng.standard_normal((_BLOCK, _N_NORMAL))
        self._uni = self._rng.random((_BLOCK, _N_UNIFORM))
        self._row = 0

    def step(self, left_mps: float, right_mps: float) -> RawSensors:
        """Advance one main-loop cycle with the commanded wheel speeds; return raw sensors."""
        if self._row >= len(self._nrm):
            self._refill()
        nrm, uni = self._nrm[self._row], self._uni[self._row]
        self._row += 1
        st, out = self._state, self._out
        bi = self.body_index
        B.advance_body(
            st,
            float(left_mps),
            float(right_mps),
            self._bp,
            nrm,
            bi.segments,
            bi.meta,
            bi.cell_start,
            bi.cell_items,
            self._covered,
            self._heights,
            self._gmeta,
            out,
        )
        if out[B.O_NEWCONTACT] > 0.5:
            self._contacts += 1
        contact_sensor(
            st,
            self._cp,
            self.ldr_positions,
            self.ldr_gains,
            self.ldr_offsets,
            nrm[2:6],
            uni[0:2],
            out[B.O_ROUGH] > 0.5,
            out[B.O_V],
            self._ldr,
            self._disp,
        )
        self.cycle += 1
        subset: int | None = None
        if self.cycle % self.params.laser.every_n_cycles == 0:
            subset = self._images % 2
            self._images += 1
            li = self.laser_index
            n = cast_beams(
                st[B.S_X],
                st[B.S_Y],
                st[B.S_TH],
                self._subsets[subset],
                self.beam_mount_in_robot,
                self.beam_direction_rad,
                self._lp,
                nrm[6:],
                uni[2:],
                li.segments,
                li.material,
                li.meta,
                li.cell_start,
                li.cell_items,
                self._pts,
            )
            pts = self._pts[:n, :2].copy()
            origins = self._pts[:n, 2:].copy()
        else:
            pts = origins = _EMPTY_PTS
        self._record()
        return RawSensors(
            self.cycle,
            np.array([out[B.O_TICKS_L], out[B.O_TICKS_R]], dtype=np.int64),
            self._ldr.copy(),
            pts,
            subset,
            origins,
        )

    # ------------------------------------------------------------------ derived
    @property
    def encoder_ticks_per_m(self) -> float:
        """Encoder ticks per metre of wheel travel (nominal wheel radius)."""
        return float(self._bp[B.P_TPM])

    def reachable(self) -> ReachableFloor:
        """The reachable floor from the world's home pose (computed once)."""
        if self._reachable is None:
            self._reachable = reachable_floor(self.world, self.grid, self.params.geometry)
        return self._reachable


_EMPTY_PTS = np.zeros((0, 2))
_EMPTY_PTS.setflags(write=False)


class SimGroundTruth:
    """Simulator-side ground truth, for evaluation only (the robot framework never reads it)."""

    def __init__(self, sim: Simulator) -> None:
        self._sim = sim

    @property
    def cycle(self) -> int:
        """Current cycle count."""
        return self._sim.cycle

    @property
    def pose(self) -> Pose2D:
        """True pose of the robot."""
        s = self._sim._state
        return Pose2D(float(s[B.S_X]), float(s[B.S_Y]), float(s[B.S_TH]))

    @property
    def wheel_speeds_mps(self) -> tuple[float, float]:
        """Actual (acceleration-limited) left and right wheel speeds."""
        s = self._sim._state
        return float(s[B.S_VL]), float(s[B.S_VR])

    def tilt(self, pose: Pose2D | None = None) -> TiltState:
        """Floor heights under the wheel-contact points (Figure 4.19), from the world model."""
        pz = pose or self.pose
        g = self._sim.params.geometry
        pts = pz.transform_points(
            np.array([[0.0, g.wheel_offset_m], [0.0, -g.wheel_offset_m], [-g.caster_offset_m, 0.0]])
        )
        h = self._sim.world.floor_height_at(pts)
        return TiltState(float(h[0]), float(h[1]), float(h[2]))

    @property
    def in_contact(self) -> bool:
        """Whether the cover touches an obstacle."""
        return bool(self._sim._state[B.S_CONTACT] > 0.5)

    @property
    def contact_direction_rad(self) -> float | None:
        """True direction to the touched obstacle in the robot frame, or None."""
        if not self.in_contact:
            return None
        s = self._sim._state
        return float(wrap_angle(s[B.S_CANG] - s[B.S_TH]))

    @property
    def contact_world(self) -> NDArray[np.float64] | None:
        """World position of the contact point on the cover, or None."""
        if not self.in_contact:
            return None
        s = self._sim._state
        r = self._sim.params.geometry.radius_m
        a = s[B.S_CANG]
        return np.array([s[B.S_X] + r * math.cos(a), s[B.S_Y] + r * math.sin(a)])

    @property
    def marker_displacement_m(self) -> NDArray[np.float64]:
        """True cover/marker displacement of the last cycle, robot frame, (2,)."""
        return self._sim._disp.copy()

    @property
    def contacts(self) -> int:
        """Number of contact events (transitions from free to touching)."""
        return self._sim._contacts

    @property
    def distance_m(self) -> float:
        """Total path length driven by the robot centre."""
        return float(self._sim._state[B.S_DIST])

    def trajectory(self) -> NDArray[np.float64]:
        """True poses ``(x, y, theta)`` at every cycle since the last reset, ``(N, 3)``."""
        return self._sim._traj[: self._sim._traj_len].copy()

    @property
    def covered(self) -> NDArray[np.uint8]:
        """Grid of cells swept by the cleaning orifice (read-only view), ``(rows, cols)``."""
        v = self._sim._covered.view()
        v.setflags(write=False)
        return v

    @property
    def grid(self) -> GridSpec:
        """Geometry of the coverage grid."""
        return self._sim.grid

    def coverage(self) -> CoverageStats:
        """Covered reachable floor over reachable floor (Chapter 1 footnote 1)."""
        return coverage_stats(self._sim._covered, self._sim.reachable())

    def clearance_m(self) -> float:
        """Distance from the robot centre to the nearest body-band obstacle edge (<= 2 m)."""
        s = self._sim._state
        ix = self._sim.body_index
        d, _, _ = nearest_obstacle(
            s[B.S_X], s[B.S_Y], 2.0, ix.segments, ix.meta, ix.cell_start, ix.cell_items
        )
        return float(d)


def _bounds(world: World, obstacles: list[Any]) -> tuple[float, float, float, float]:
    b = list(world.bounds)
    for ob in obstacles:
        ob_b = ob.polygon.bounds
        b = [min(b[0], ob_b[0]), min(b[1], ob_b[1]), max(b[2], ob_b[2]), max(b[3], ob_b[3])]
    return (float(b[0]), float(b[1]), float(b[2]), float(b[3]))
