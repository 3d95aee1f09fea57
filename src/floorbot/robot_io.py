"""The hardware boundary: what the robot framework may know about its body.

The robot framework talks only to a :class:`RobotIO`: it commands wheel speeds and advances one
main-loop cycle at a time (Section 2.5.1), receiving a :class:`SensorFrame` per cycle. A driver
for the real robot would implement the same interface; :class:`floorbot.sim.SimRobotIO`
implements it on the simulator. This module depends only on the shared basics (``body``,
``geometry``), so the robot's packages (``mapping``, ``planning``, ``control``, ``rooms``) import
it without reaching the simulator; ground truth stays on the simulator side (``sim.truth``) and
is never part of a frame.

Obstacle-point weights (Section 2.3.2.1 asks for a summed weight ``w_min = 2.0`` within 10 cm,
"with typical obstacle weights, this corresponds to clusters of 3 or more obstacle points"):
laser points weigh ``LaserParams.point_weight = 0.7`` (3 points: 2.1); a detected contact gives
``SimParams.contact_points = 3`` points within ``+-3.75 deg`` of the estimated direction on the
cover (Section 2.5.3), each of weight ``SimParams.contact_point_weight = 1.0``.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from floorbot.body import RobotGeometry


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
        ``magnitude_m`` exceeds the body's contact threshold (the simulator's
        ``SimParams.contact_threshold_m``).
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


class DeferredImage:
    """A camera image that is taken when first read, then kept.

    A driver may deliver a frame's camera image as an array or, when producing it is expensive
    and the robot uses only some frames, as a ``DeferredImage``: :meth:`read` calls ``capture``
    once and returns the same array afterwards. It is always the image of the frame's cycle,
    whenever it is read. The simulator uses it to render only the frames the robot reads
    (``floorbot.sim.SimRobotIO(defer_camera=True)``); a triggered camera would too.

    Parameters
    ----------
    capture : callable
        ``() -> (H, W) uint8``, the image of the frame's cycle.
    """

    __slots__ = ("_capture", "_image")

    def __init__(self, capture: Callable[[], NDArray[np.uint8]]) -> None:
        self._capture: Callable[[], NDArray[np.uint8]] | None = capture
        self._image: NDArray[np.uint8] | None = None

    @property
    def taken(self) -> bool:
        """Whether the image has been read (captured) yet."""
        return self._image is not None

    def read(self) -> NDArray[np.uint8]:
        """The image, captured on the first call."""
        if self._image is None:
            assert self._capture is not None, "capture is dropped only after the image is taken"
            self._image = np.asarray(self._capture())
            self._capture = None
        return self._image


def camera_image(camera: NDArray[np.uint8] | DeferredImage) -> NDArray[np.uint8]:
    """The array of a frame's camera image, reading a :class:`DeferredImage` if need be."""
    return camera.read() if isinstance(camera, DeferredImage) else camera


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
    camera : ndarray, DeferredImage or None
        Camera image if one was captured this cycle (a :class:`DeferredImage` is taken when
        first read; :func:`camera_image` gives the array either way).
    laser_origins_in_robot : (N, 2) float64 or None
        The origin of each laser point's beam (its diode's mount point), or None if the
        hardware does not report them (the robot then does no beam clearing).
    """

    cycle: int
    encoder_ticks: NDArray[np.int64]
    contact: ContactReading
    laser_points_in_robot: NDArray[np.float64]
    laser_weights: NDArray[np.float64]
    laser_subset: int | None
    camera: NDArray[np.uint8] | DeferredImage | None = None
    laser_origins_in_robot: NDArray[np.float64] | None = None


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
