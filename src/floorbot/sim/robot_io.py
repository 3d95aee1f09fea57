"""The simulator's side of the hardware boundary: :class:`SimRobotIO`.

:class:`SimRobotIO` implements :class:`floorbot.robot_io.RobotIO` on top of
:class:`floorbot.sim.simulator.Simulator`: it interprets the raw LDR readings as a contact
reading, weights the laser points and attaches camera frames from a ``camera_source``. Ground
truth stays on the simulator side (``sim.truth``) and is never part of a frame.

Obstacle-point weights (Section 2.3.2.1 asks for a summed weight ``w_min = 2.0`` within 10 cm,
"with typical obstacle weights, this corresponds to clusters of 3 or more obstacle points"):
laser points weigh ``LaserParams.point_weight = 0.7`` (3 points: 2.1); a detected contact gives
``SimParams.contact_points = 3`` points within ``+-3.75 deg`` of the estimated direction on the
cover (Section 2.5.3), each of weight ``SimParams.contact_point_weight = 1.0``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable

import numpy as np

from floorbot.body import RobotGeometry
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.robot_io import ContactReading, DeferredImage, RobotIO, SensorFrame
from floorbot.sim.contact import ContactEstimator
from floorbot.sim.simulator import Simulator, TiltState

__all__ = ["CameraSource", "ContactReading", "RobotIO", "SensorFrame", "SimRobotIO"]

#: A camera frame source: ``(true pose, wheel-contact heights, cycle) -> image``.
CameraSource = Callable[[Pose2D, TiltState, int], np.ndarray]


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
    defer_camera : bool
        Deliver each camera image as a :class:`floorbot.robot_io.DeferredImage` that calls
        ``camera_source`` (with that cycle's true pose and tilt) only when the robot reads it:
        the same images, rendered only for the frames the robot uses.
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
        defer_camera: bool = False,
    ) -> None:
        if camera_every_n_cycles < 1:
            raise InputError(
                "SimRobotIO",
                f"must be >= 1, got {camera_every_n_cycles!r}",
                "camera_every_n_cycles",
            )
        self.sim = sim
        self.camera_source = camera_source
        self.camera_every_n_cycles = int(camera_every_n_cycles)
        self.defer_camera = bool(defer_camera)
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
            raise InputError(
                "set_wheel_speeds",
                f"wheel speeds must be finite, got ({left_mps!r}, {right_mps!r})",
                "left_mps" if not math.isfinite(left_mps) else "right_mps",
            )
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
        camera: np.ndarray | DeferredImage | None = None
        if self.camera_source is not None and raw.cycle % self.camera_every_n_cycles == 0:
            truth = self.sim.truth
            if self.defer_camera:
                camera = DeferredImage(
                    functools.partial(self.camera_source, truth.pose, truth.tilt(), raw.cycle)
                )
            else:
                camera = self.camera_source(truth.pose, truth.tilt(), raw.cycle)
        return SensorFrame(
            raw.cycle,
            raw.encoder_ticks,
            contact,
            raw.laser_points_in_robot,
            lw,
            raw.laser_subset,
            camera,
            raw.laser_origins_in_robot,
        )
