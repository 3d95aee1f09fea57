"""The oracle relative-pose source: true relative poses plus min-warping's errors (Section 2.6).

"Since simulating realistic camera images is both difficult and time-consuming, we do not use
the visual min-warping method for pose estimation. Instead, we provide the robot with
relative-pose estimates by adding noise to the true relative pose between two locations"
(Section 2.6). :class:`OracleSource` does this behind the robot's
:class:`floorbot.control.relpose_source.RelativePoseSource` interface; it is the only place where
ground truth enters the robot's loop, and it lives on the simulator's side.

The noise
---------
The dissertation does not say which noise its simulations added. Ours matches min-warping's
errors in Table 3.1 (also Table 3.2: the same figures at half resolution): orientation error
mean 1.89°, median 0.54°, p95 3.52°; bearing error mean 3.02°, median 1.73°, p95 8.20°. The mean
far above the median and p95 says that a small fraction of the estimates is wild. Each angle's
error is therefore a mixture (:class:`AngleNoise`)::

    e = s · T_ν            with probability 1 - f   (Student's t: a heavy-tailed core)
    e ~ Uniform(-π, π)     with probability f       (a wild estimate)

wrapped to [-π, π). The three parameters (s, ν, f) of each angle are fitted exactly to the three
statistics of |e| (:meth:`AngleNoise.fit`): orientation s = 0.635°, ν = 1.764, f = 0.99 %;
bearing s = 2.187°, ν = 2.459, f = 0.41 %. Orientation and bearing errors are drawn
independently (our choice; Table 3.1 gives no joint statistics).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray
from scipy import optimize, stats

from floorbot.control.relpose_source import CurrentView, NodeView
from floorbot.errors import InputError
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.robot_io import SensorFrame
from floorbot.sim.simulator import SimGroundTruth
from floorbot.vision.minwarp import RelativePose

__all__ = ["AngleNoise", "OracleNoiseParams", "OracleSource", "TruthRecorder"]

_DEG = math.pi / 180.0


@dataclass(frozen=True)
class AngleNoise:
    """Error of one angle: a Student-t core with a uniform fraction of wild values.

    Attributes
    ----------
    scale_rad : float
        s, the scale of the t core.
    dof : float
        ν, its degrees of freedom (smaller: heavier tail).
    outlier_fraction : float
        f, the probability of a uniformly random value on the circle.
    """

    scale_rad: float
    dof: float
    outlier_fraction: float

    def __post_init__(self) -> None:
        src = "AngleNoise"
        if not (math.isfinite(self.scale_rad) and self.scale_rad >= 0.0):
            raise InputError(src, f"must be >= 0, got {self.scale_rad!r}", field="scale_rad")
        if not (math.isfinite(self.dof) and self.dof > 0.0):
            raise InputError(src, f"must be > 0, got {self.dof!r}", field="dof")
        if not 0.0 <= self.outlier_fraction <= 1.0:
            raise InputError(src, "must be in [0, 1]", field="outlier_fraction")

    def sample(self, rng: np.random.Generator, size: int | None = None) -> NDArray[np.float64]:
        """Draw wrapped errors (radians), shape ``size`` (a 0-d array for None)."""
        if size is None:
            # one error per relative pose in the loop: the same three draws on Python floats
            core1 = self.scale_rad * rng.standard_t(self.dof)
            wild1 = rng.uniform(-math.pi, math.pi)
            pick1 = rng.random() < self.outlier_fraction
            return np.asarray(wrap_angle(wild1 if pick1 else core1), dtype=np.float64)
        core = self.scale_rad * rng.standard_t(self.dof, size)
        wild = rng.uniform(-math.pi, math.pi, size)
        pick = rng.random(size) < self.outlier_fraction
        return np.asarray(wrap_angle(np.where(pick, wild, core)), dtype=np.float64)

    def abs_cdf(self, x_rad: float | NDArray[np.float64]) -> NDArray[np.float64]:
        """P(|e| <= x) for x in [0, π] (the t core's wrapped-around tail beyond π neglected:
        below 1e-4 of the mass for the fitted parameters)."""
        x = np.clip(np.asarray(x_rad, dtype=np.float64), 0.0, math.pi)
        if self.scale_rad == 0.0:
            core = np.ones_like(x)
        else:
            core = 2.0 * stats.t.cdf(x / self.scale_rad, self.dof) - 1.0
        return np.asarray(
            (1.0 - self.outlier_fraction) * core + self.outlier_fraction * x / math.pi
        )

    def abs_quantile(self, q: float) -> float:
        """The q-quantile of |e| (radians)."""
        return float(optimize.brentq(lambda x: float(self.abs_cdf(x)) - q, 0.0, math.pi))

    @property
    def abs_mean_rad(self) -> float:
        """E|e| on [0, π] (radians): the integral of ``1 - abs_cdf``."""
        xs = np.linspace(0.0, math.pi, 100_001)
        return float(np.trapezoid(1.0 - self.abs_cdf(xs), xs))

    @classmethod
    def fit(cls, median_rad: float, p95_rad: float, mean_rad: float) -> AngleNoise:
        """The mixture whose |e| has the given median, 95th percentile and mean.

        Solved by least squares on the log ratios in (log s, log ν, logit f); three equations,
        three unknowns, so the fit is exact where a solution exists.
        """
        if not 0.0 < median_rad < p95_rad < math.pi or not median_rad < mean_rad < math.pi:
            raise InputError(
                "AngleNoise.fit",
                f"need 0 < median < p95 < pi and median < mean, got {median_rad}, {p95_rad}, "
                f"{mean_rad}",
            )

        def make(z: NDArray[np.float64]) -> AngleNoise:
            return cls(math.exp(z[0]), math.exp(z[1]), 1.0 / (1.0 + math.exp(-z[2])))

        def residuals(z: NDArray[np.float64]) -> list[float]:
            n = make(z)
            return [
                math.log(n.abs_quantile(0.5) / median_rad),
                math.log(n.abs_quantile(0.95) / p95_rad),
                math.log(n.abs_mean_rad / mean_rad),
            ]

        start = np.array([math.log(median_rad), math.log(3.0), -4.0])
        return make(optimize.least_squares(residuals, start, xtol=1e-12, ftol=1e-12).x)


@dataclass(frozen=True)
class OracleNoiseParams:
    """The oracle's errors: min-warping's of Table 3.1 (fitted with :meth:`AngleNoise.fit`)."""

    # Table 3.1 min-warping orientation: mean 1.89°, median 0.54°, p95 3.52°
    orientation: AngleNoise = field(
        default_factory=lambda: AngleNoise(0.63542 * _DEG, 1.76381, 0.0098621)
    )
    # Table 3.1 min-warping bearing: mean 3.02°, median 1.73°, p95 8.20°
    bearing: AngleNoise = field(
        default_factory=lambda: AngleNoise(2.18652 * _DEG, 2.45930, 0.0041337)
    )


class TruthRecorder:
    """True poses per main-loop cycle, read from the simulator's ground truth (evaluation only).

    Parameters
    ----------
    truth : SimGroundTruth
        ``sim.truth`` of the simulator behind the robot's ``SimRobotIO``.
    """

    def __init__(self, truth: SimGroundTruth) -> None:
        self.truth = truth
        self._poses: dict[int, Pose2D] = {}

    def record(self, frame: SensorFrame) -> Pose2D:
        """Record the true pose of the frame's cycle (call right after ``RobotIO.step``)."""
        if self.truth.cycle != frame.cycle:
            raise InputError(
                "frame",
                f"frame of cycle {frame.cycle} recorded at simulator cycle {self.truth.cycle}: "
                "record each frame right after the step that produced it",
            )
        pose = self.truth.pose
        self._poses[frame.cycle] = pose
        return pose

    def pose_at(self, cycle: int) -> Pose2D:
        """The recorded true pose of ``cycle``."""
        pose = self._poses.get(int(cycle))
        if pose is None:
            raise InputError("cycle", f"no true pose recorded for cycle {cycle}")
        return pose

    def relative_pose(self, node_cycle: int, current_cycle: int) -> RelativePose:
        """The true relative pose of the view at ``current_cycle`` to the one at ``node_cycle``."""
        return RelativePose.from_poses(self.pose_at(node_cycle), self.pose_at(current_cycle))


class OracleSource:
    """True relative poses plus Table 3.1's min-warping errors (Section 2.6).

    Implements :class:`floorbot.control.relpose_source.RelativePoseSource`. Every cycle is usable
    (no camera needed); the node's true pose is the true pose at its creation cycle.

    Parameters
    ----------
    truth : SimGroundTruth
        Ground truth of the simulated robot.
    rng : numpy.random.Generator
        Source of the noise.
    noise : OracleNoiseParams, optional
    """

    def __init__(
        self,
        truth: SimGroundTruth,
        rng: np.random.Generator,
        noise: OracleNoiseParams | None = None,
    ) -> None:
        if not isinstance(rng, np.random.Generator):
            raise InputError("rng", f"expected a numpy.random.Generator, got {type(rng).__name__}")
        self.recorder = TruthRecorder(truth)
        self.noise = noise or OracleNoiseParams()
        self._rng = rng

    def observe(self, frame: SensorFrame) -> CurrentView:
        """Record the cycle's true pose; every cycle can be used."""
        self.recorder.record(frame)
        return CurrentView(frame.cycle)

    def estimate(self, current: CurrentView, node: NodeView) -> RelativePose:
        """The true relative pose plus noise (bearing error first, then orientation error)."""
        true = self.recorder.relative_pose(node.created_cycle, current.cycle)
        eb = float(self.noise.bearing.sample(self._rng))
        eo = float(self.noise.orientation.sample(self._rng))
        return RelativePose(
            float(wrap_angle(true.bearing_rad + eb)), float(wrap_angle(true.orientation_rad + eo))
        )
