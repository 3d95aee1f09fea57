"""Robot-side interpretation of the contact sensor's four LDR readings (Section 2.3.2.3).

This code needs only the readings, so it would run unchanged on the real robot:

* resting calibration: average stationary readings taken clear of obstacles
  (:meth:`ContactEstimator.fit_rest`);
* estimation: the calibrated readings ``delta_i`` of the LDRs at directions ``u_i`` (front, left,
  back, right) give the marker displacement ``m = sum_i delta_i u_i / (2 k)`` with the nominal
  slope ``k`` (counts per metre) of one LDR; the cover is pushed away from the obstacle, so the
  contact direction is that of ``-m`` and the magnitude is ``|m|``;
* optional direction calibration: collide at predetermined angles, store real and measured
  directions, and map measured to real directions by (periodic) linear interpolation
  (:meth:`ContactEstimator.fit_direction`, :func:`calibrate_contact_directions`).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.errors import EstimationFailure, InputError
from floorbot.geometry import Pose2D, wrap_angle

if TYPE_CHECKING:
    from floorbot.sim.params import SimParams


class ContactEstimator:
    """Collision direction and magnitude from LDR readings.

    Parameters
    ----------
    counts_per_m : float
        Nominal change of one LDR reading per metre of marker displacement towards it.
    """

    def __init__(self, counts_per_m: float) -> None:
        if not counts_per_m > 0:
            raise InputError("counts_per_m", f"must be positive, got {counts_per_m}")
        self.counts_per_m = float(counts_per_m)
        self.rest_: NDArray[np.float64] | None = None
        self.measured_table_: NDArray[np.float64] | None = None
        self.real_table_: NDArray[np.float64] | None = None

    def fit_rest(self, readings: ArrayLike) -> ContactEstimator:
        """Resting calibration from stationary readings clear of obstacles, ``(N, 4)``."""
        r = np.atleast_2d(np.asarray(readings, dtype=np.float64))
        if r.ndim != 2 or r.shape[1] != 4 or len(r) == 0:
            raise InputError("readings", f"expected shape (N, 4) with N >= 1, got {r.shape}")
        self.rest_ = r.mean(axis=0)
        return self

    def fit_direction(self, real_rad: ArrayLike, measured_rad: ArrayLike) -> ContactEstimator:
        """Direction calibration from collisions at predetermined angles (robot frame).

        Stores the pairs sorted by measured angle; :meth:`calibrate` interpolates linearly and
        periodically between them.
        """
        real = np.asarray(real_rad, dtype=np.float64).ravel()
        meas = np.asarray(measured_rad, dtype=np.float64).ravel()
        if real.shape != meas.shape or len(real) < 2:
            raise InputError(
                "direction calibration", f"need >= 2 matching pairs, got {real.shape}/{meas.shape}"
            )
        if not (np.isfinite(real).all() and np.isfinite(meas).all()):
            raise InputError("direction calibration", "angles must be finite")
        meas_w = np.asarray(wrap_angle(meas))
        order = np.argsort(meas_w)
        self.measured_table_ = meas_w[order]
        # real angles unwrapped relative to their measured counterparts (small corrections)
        self.real_table_ = meas_w[order] + np.asarray(wrap_angle(real[order] - meas_w[order]))
        return self

    def calibrate(self, measured_rad: float) -> float:
        """Map a measured direction to the calibrated one (identity without a table)."""
        if self.measured_table_ is None or self.real_table_ is None:
            return float(wrap_angle(measured_rad))
        m = self.measured_table_
        corr = self.real_table_ - m
        val = float(np.interp(float(wrap_angle(measured_rad)), m, corr, period=2 * math.pi))
        return float(wrap_angle(measured_rad + val))

    def displacement(self, ldr_counts: ArrayLike) -> NDArray[np.float64]:
        """Estimated marker displacement (robot frame, m), (2,)."""
        raw = np.asarray(ldr_counts, dtype=np.float64)
        if raw.shape != (4,):
            raise InputError("ldr_counts", f"expected shape (4,), got {raw.shape}")
        return np.array(self.displacement_xy(raw))

    def displacement_xy(self, ldr_counts: NDArray[np.float64]) -> tuple[float, float]:
        """:meth:`displacement` as two floats, for (4,) float64 input (no checks; fast path)."""
        f, left, b, right = ldr_counts.tolist()
        if self.rest_ is not None:
            r0, r1, r2, r3 = self.rest_.tolist()
            f, left, b, right = f - r0, left - r1, b - r2, right - r3
        else:
            f = left = b = right = 0.0
        k2 = 2.0 * self.counts_per_m
        return (f - b) / k2, (left - right) / k2

    def estimate(self, ldr_counts: ArrayLike) -> tuple[float, float]:
        """Contact direction (robot frame, rad, calibrated if a table is fitted) and magnitude (m).

        The direction is ``nan`` when the displacement is exactly zero.
        """
        m = self.displacement(ldr_counts)
        mag = float(math.hypot(m[0], m[1]))
        if mag == 0.0:
            return math.nan, 0.0
        return self.calibrate(math.atan2(-m[1], -m[0])), mag


def calibrate_contact_directions(
    params: SimParams | None = None,
    seed: int = 0,
    angles_rad: Sequence[float] | None = None,
    approach_m: float = 0.05,
    push_cycles: int = 6,
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Run the optional direction calibration in the simulator (Section 2.3.2.3).

    In an empty 4 m x 4 m room the robot is placed ``approach_m`` from the east wall, turned so
    that the wall lies at the predetermined robot-frame angle ``phi``, and driven straight
    (forwards if ``|phi| < 90 deg``, backwards otherwise) into it for ``push_cycles`` cycles of
    contact. The measured direction is the circular mean over the pushing cycles of the
    rest-calibrated (uncalibrated-direction) estimate.

    Returns
    -------
    real, measured : (K,) float64
        Real and measured contact directions, robot frame.

    Raises
    ------
    EstimationFailure
        If some angle never produced a contact (e.g. one within 1 deg of +-90 deg).
    """
    from floorbot.sim.params import SimParams
    from floorbot.sim.robot_io import SimRobotIO
    from floorbot.sim.simulator import Simulator
    from floorbot.world.model import Wall, World

    p = params or SimParams()
    angles = (
        np.radians(
            [
                *(0, 20, 40, 60, 75, 85, 95, 105, 120, 140, 160, 180),
                *(-160, -140, -120, -105, -95, -85, -75, -60, -40, -20),
            ]
        )
        if angles_rad is None
        else np.asarray(angles_rad, dtype=np.float64)
    )
    walls = (
        Wall((0.0, 0.0), (4.0, 0.0)),
        Wall((4.0, 0.0), (4.0, 4.0)),
        Wall((4.0, 4.0), (0.0, 4.0)),
        Wall((0.0, 4.0), (0.0, 0.0)),
    )
    world = World("contact-calibration", walls, home=Pose2D(2.0, 2.0, 0.0))
    sim = Simulator(world, p, seed=seed)
    io = SimRobotIO(sim, rest_calibration_cycles=10)
    r = p.geometry.radius_m
    wall_x = 4.0 - 0.05  # inner face of the east wall
    speed = 0.5 * p.drive.max_wheel_speed_mps
    real, meas = [], []
    for phi in angles:
        phi = float(wrap_angle(phi))
        cos_phi = math.cos(phi)
        if abs(cos_phi) < math.sin(math.radians(1.0)):
            raise EstimationFailure(
                f"contact calibration angle {math.degrees(phi):.1f} deg is tangent to the wall"
            )
        # gap along the drive direction so that the normal gap is approach_m
        sim.reset_pose(Pose2D(wall_x - r - approach_m, 2.0, -phi))
        v = speed if cos_phi > 0 else -speed
        samples: list[float] = []
        for _ in range(int(approach_m / abs(cos_phi) / (speed * p.cycle_s)) + 40):
            io.set_wheel_speeds(v, v)
            frame = io.step()
            if frame.contact.detected and sim.truth.in_contact:
                samples.append(frame.contact.raw_direction_rad)
                if len(samples) >= push_cycles:
                    break
        io.set_wheel_speeds(0.0, 0.0)
        io.step()
        if not samples:
            raise EstimationFailure(
                f"contact calibration: no contact at {math.degrees(phi):.1f} deg"
            )
        real.append(phi)
        meas.append(float(np.angle(np.mean(np.exp(1j * np.asarray(samples))))))
    return np.asarray(real), np.asarray(meas)
