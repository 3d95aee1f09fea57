"""The hardware boundary: what the robot framework may know about its body.

The robot framework talks only to a :class:`RobotIO`: it commands wheel speeds and advances one
main-loop cycle at a time (Section 2.5.1), receiving a :class:`SensorFrame` per cycle. A driver
for the real robot would implement the same interface. :class:`SimRobotIO` implements it on top
of :class:`floorbot.sim.simulator.Simulator`; ground truth stays on the simulator side
(``sim.truth``) and is never part of a frame.

Obstacle-point weights (Section 2.3.2.1 asks for a summed weight ``w_min = 2.0`` within 10 cm,
"with typical obstacle weights, this corresponds to clusters of 3 or more obstacle points"):
laser points weigh ``LaserParams.point_weight = 0.7`` (3 points: 2.1); a detected contact gives
``SimParams.contact_points = 3`` points within ``+-3.75 deg`` of the estimated direction on the
cover (Section 2.5.3), each of weight ``SimParams.contact_point_weight = 1.0``.
"""

from __future__ import annotations

import math
from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from floorbot.body import RobotGeometry
from floorbot.geometry import Pose2D
from floorbot.sim.contact import ContactEstimator
from floorbot.sim.simulator import Simulator, TiltState

#: A camera frame source: ``(true pose, wheel-contact heights, cycle) -> image``.
CameraSource = Callable[[Pose2D, TiltState, int], np.ndarray]


@dataclass(frozen=True, eq=False)
class ContactReading:
    """Contact sensor output of one cycle (Section 2.3.2.3).

    Attributes
    ----------
    ldr_counts : (4,) float64
        Raw LDR readings (front, left, back, right), ADC counts.
    direction_rad : float
        Estimated direction to the obstacle in the robot frame (direction-calibrated if a
        calibration is fitted); ``nan`` without displacement.
    raw_direction_rad : float
        The same before direction calibration.
    magnitude_m : float
        Estimated cover displacement.
    detected : bool
        ``magnitude_m`` exceeds ``SimParams.contact_threshold_m``.
    points_in_robot : (K, 2) float64
        Obstacle points on the cover around the estimated direction (empty unless detected).
    weights : (K,) float64
        Their weights.
    """

    ldr_counts: NDArray[np.float64]
    direction_rad: float
    raw_direction_rad: float
    magnitude_m: float
    detected: bool
    points_in_robot: NDArray[np.float64]
    weights: NDArray[np.float64]


@dataclass(frozen=True, eq=False)
class SensorFrame:
    """Everything the robot senses in one main-loop cycle.

    Attributes
    ----------
    cycle : int
        Main-loop cycle count (the timestamp of all data in the frame).
    encoder_ticks : (2,) int64
        Left and right wheel-encoder ticks since the previous cycle.
    contact : ContactReading
        Contact sensor output.
    laser_points_in_robot : (N, 2) float64
        Laser obstacle points of this cycle's obstacle-detection image (empty if none).
    laser_weights : (N,) float64
        Their weights.
    laser_subset : int or None
        Beam subset of the image (0 or 1), None if no image was taken this cycle.
    camera : ndarray or None
        Camera image if one was captured this cycle.
    """

    cycle: int
    encoder_ticks: NDArray[np.int64]
    contact: ContactReading
    laser_points_in_robot: NDArray[np.float64]
    laser_weights: NDArray[np.float64]
    laser_subset: int | None
    camera: np.ndarray | None = None


class RobotIO(ABC):
    """Interface between the robot framework and a robot body (simulated or real)."""

    @property
    @abstractmethod
    def geometry(self) -> RobotGeometry:
        """Physical dimensions of the robot."""

    @property
    @abstractmethod
    def encoder_ticks_per_m(self) -> float:
        """Nominal encoder ticks per metre of wheel travel (for odometry)."""

    @property
    @abstractmethod
    def cycle_s(self) -> float:
        """Nominal main-loop period (s)."""

    @abstractmethod
    def set_wheel_speeds(self, left_mps: float, right_mps: float) -> None:
        """Command wheel speeds for the following cycles (m/s)."""

    @abstractmethod
    def step(self) -> SensorFrame:
        """Advance one main-loop cycle and return what the sensors saw in it."""


class SimRobotIO(RobotIO):
    """:class:`RobotIO` on a :class:`Simulator`.

    Parameters
    ----------
    sim : Simulator
        The simulated robot.
    camera_source : callable, optional
        ``(true pose, wheel-contact heights, cycle) -> image``; called on every
        ``camera_every_n_cycles``-th cycle, its result goes to :attr:`SensorFrame.camera`.
    camera_every_n_cycles : int
        Camera rate in cycles.
    rest_calibration_cycles : int
        Stationary cycles (wheels stopped) averaged for the contact sensor's resting calibration
        at construction, "before each cleaning run" (Section 2.3.2.3); the robot must be clear of
        obstacles. These cycles advance the cycle count. With 0, the first frame's readings are
        taken as the rest.
    estimator : ContactEstimator, optional
        Contact interpretation (default: nominal slope of ``sim.params.contact``).
    """

    def __init__(
        self,
        sim: Simulator,
        camera_source: CameraSource | None = None,
        camera_every_n_cycles: int = 1,
        rest_calibration_cycles: int = 10,
        estimator: ContactEstimator | None = None,
    ) -> None:
        if camera_every_n_cycles < 1:
            raise ValueError(f"camera_every_n_cycles must be >= 1, got {camera_every_n_cycles}")
        self.sim = sim
        self.camera_source = camera_source
        self.camera_every_n_cycles = int(camera_every_n_cycles)
        self.estimator = estimator or ContactEstimator(
            sim.params.contact.nominal_slope_counts_per_m
        )
        self._cmd = (0.0, 0.0)
        p = sim.params
        self._threshold = p.contact_threshold_m
        k = p.contact_points
        self._offsets = (
            np.linspace(-p.contact_spread_rad, p.contact_spread_rad, k) if k > 1 else np.zeros(1)
        )
        self._contact_w = np.full(k, p.contact_point_weight)
        self._laser_w = p.laser.point_weight
        self._empty2 = np.zeros((0, 2))
        self._empty1 = np.zeros(0)
        if rest_calibration_cycles > 0:
            readings = [sim.step(0.0, 0.0).ldr_counts for _ in range(rest_calibration_cycles)]
            self.estimator.fit_rest(np.array(readings))

    @property
    def geometry(self) -> RobotGeometry:
        """Physical dimensions of the simulated robot."""
        return self.sim.params.geometry

    @property
    def encoder_ticks_per_m(self) -> float:
        """Encoder ticks per metre of wheel travel."""
        return self.sim.encoder_ticks_per_m

    @property
    def cycle_s(self) -> float:
        """Main-loop period."""
        return self.sim.params.cycle_s

    def set_wheel_speeds(self, left_mps: float, right_mps: float) -> None:
        """Command wheel speeds (clipped to the drive's maximum by the motors)."""
        if not (math.isfinite(left_mps) and math.isfinite(right_mps)):
            raise ValueError(f"wheel speeds must be finite, got ({left_mps}, {right_mps})")
        self._cmd = (float(left_mps), float(right_mps))

    def step(self) -> SensorFrame:
        """Advance one cycle of the simulator and interpret its raw sensors."""
        raw = self.sim.step(*self._cmd)
        est = self.estimator
        if est.rest_ is None:
            est.fit_rest(raw.ldr_counts[None, :])
        mx, my = est.displacement_xy(raw.ldr_counts)
        mag = math.hypot(mx, my)
        if mag > 0.0:
            raw_dir = math.atan2(-my, -mx)
            direction = est.calibrate(raw_dir)
        else:
            raw_dir = direction = math.nan
        detected = mag > self._threshold
        if detected:
            a = direction + self._offsets
            rr = self.sim.params.geometry.radius_m
            pts = np.column_stack([rr * np.cos(a), rr * np.sin(a)])
            w = self._contact_w.copy()
        else:
            pts, w = self._empty2, self._empty1
        contact = ContactReading(raw.ldr_counts, direction, raw_dir, mag, detected, pts, w)
        n = len(raw.laser_points_in_robot)
        lw = np.full(n, self._laser_w) if n else self._empty1
        camera = None
        if self.camera_source is not None and raw.cycle % self.camera_every_n_cycles == 0:
            truth = self.sim.truth
            camera = self.camera_source(truth.pose, truth.tilt(), raw.cycle)
        return SensorFrame(
            raw.cycle,
            raw.encoder_ticks,
            contact,
            raw.laser_points_in_robot,
            lw,
            raw.laser_subset,
            camera,
        )
