"""Evaluation-side log of every in-loop relative-pose estimate beside its true value.

:class:`LoggedSource` wraps any :class:`floorbot.control.relpose_source.RelativePoseSource`
(the oracle, min-warping, tilt-corrected min-warping) and records, for every estimate the robot
asks for, the true relative pose from the simulator's ground truth, so that a cleaning run can
report its error distribution beside Table 3.1 (issue "cleaning runs", acceptance). The robot
sees only the wrapped source's answers; the truth stays here.
"""

from __future__ import annotations

import csv
import io
import math
import os
from dataclasses import astuple, dataclass, fields
from typing import Any

import numpy as np

from floorbot.atomic import atomic_write_text
from floorbot.body import RobotGeometry
from floorbot.camera.tilt import tilt_from_wheel_heights
from floorbot.control.relpose_source import CurrentView, NodeView, RelativePoseSource
from floorbot.geometry import wrap_angle
from floorbot.robot_io import SensorFrame
from floorbot.sim.oracle import TruthRecorder
from floorbot.sim.simulator import SimGroundTruth
from floorbot.vision.minwarp import RelativePose

__all__ = ["LoggedSource", "RelativePoseRecord"]


@dataclass(frozen=True)
class RelativePoseRecord:
    """One in-loop estimate and its truth (angles in radians; NaN where absent).

    Attributes
    ----------
    cycle, node_id, node_cycle : int
        When, against which node, and the node's creation cycle.
    distance_m : float
        True distance between the node's and the current position.
    true_bearing_rad, true_orientation_rad : float
    estimated_bearing_rad, estimated_orientation_rad : float
        NaN when the source gave no estimate.
    predicted_bearing_rad, predicted_orientation_rad : float
        The prediction handed to the source (NaN without one).
    current_tilt_rad, node_tilt_rad : float
        True camera tilt angle α of the current view and of the node's view (the statics model
        of the wheel-contact heights, Equations 4.42/4.43).
    """

    cycle: int
    node_id: int
    node_cycle: int
    distance_m: float
    true_bearing_rad: float
    true_orientation_rad: float
    estimated_bearing_rad: float
    estimated_orientation_rad: float
    predicted_bearing_rad: float
    predicted_orientation_rad: float
    current_tilt_rad: float
    node_tilt_rad: float

    @property
    def bearing_error_rad(self) -> float:
        """|estimated - true| bearing on the circle (NaN without an estimate)."""
        return abs(float(wrap_angle(self.estimated_bearing_rad - self.true_bearing_rad)))

    @property
    def orientation_error_rad(self) -> float:
        """|estimated - true| orientation on the circle (NaN without an estimate)."""
        return abs(float(wrap_angle(self.estimated_orientation_rad - self.true_orientation_rad)))


class LoggedSource:
    """A relative-pose source that records every estimate with its true value.

    Parameters
    ----------
    source : RelativePoseSource
        The source the robot uses.
    truth : SimGroundTruth
        Ground truth of the simulated robot.
    geometry : RobotGeometry, optional
        Wheel layout of the tilt statics model (the rendered camera's, by default the body's).
    """

    def __init__(
        self,
        source: RelativePoseSource,
        truth: SimGroundTruth,
        geometry: RobotGeometry | None = None,
    ) -> None:
        self.source = source
        self.recorder = TruthRecorder(truth)
        self.geometry = geometry or RobotGeometry()
        self.records: list[RelativePoseRecord] = []
        self._tilts: dict[int, float] = {}

    def observe(self, frame: SensorFrame) -> CurrentView | None:
        """Record the cycle's true pose and tilt, then let the wrapped source observe."""
        self.recorder.record(frame)
        h = self.recorder.truth.tilt()
        alpha, _ = tilt_from_wheel_heights(h.left_m, h.right_m, h.caster_m, self.geometry)
        self._tilts[frame.cycle] = float(alpha)
        return self.source.observe(frame)

    def estimate(self, current: CurrentView, node: NodeView) -> RelativePose | None:
        """The wrapped source's estimate, logged beside the truth."""
        est = self.source.estimate(current, node)
        a = self.recorder.pose_at(node.created_cycle)
        b = self.recorder.pose_at(current.cycle)
        true = RelativePose.from_poses(a, b)
        nan = math.nan
        pred = node.prediction
        self.records.append(
            RelativePoseRecord(
                current.cycle,
                node.node_id,
                node.created_cycle,
                math.hypot(b.x - a.x, b.y - a.y),
                true.bearing_rad,
                true.orientation_rad,
                nan if est is None else est.bearing_rad,
                nan if est is None else est.orientation_rad,
                nan if pred is None else pred.bearing_rad,
                nan if pred is None else pred.orientation_rad,
                self._tilts.get(current.cycle, nan),
                self._tilts.get(node.created_cycle, nan),
            )
        )
        return est

    def error_summary(
        self,
        min_distance_m: float = 0.0,
        max_distance_m: float = math.inf,
        min_tilt_rad: float = 0.0,
    ) -> dict[str, Any]:
        """Error statistics in degrees, in Table 3.1's form, over estimates whose true distance
        lies in ``[min_distance_m, max_distance_m]`` and where either view's true tilt is at
        least ``min_tilt_rad`` (0: all).

        Returns
        -------
        dict
            ``n`` (estimates asked for), ``failures`` (no estimate), and ``orient_mean``,
            ``orient_median``, ``orient_p95``, ``bearing_mean``, ``bearing_median``,
            ``bearing_p95`` (degrees; NaN when there are no estimates).
        """
        rows = [
            r
            for r in self.records
            if min_distance_m <= r.distance_m <= max_distance_m
            and (min_tilt_rad <= 0.0 or max(r.current_tilt_rad, r.node_tilt_rad) >= min_tilt_rad)
        ]
        ok = [r for r in rows if not math.isnan(r.estimated_bearing_rad)]
        out: dict[str, Any] = {"n": len(rows), "failures": len(rows) - len(ok)}
        for name, values in (
            ("orient", [r.orientation_error_rad for r in ok]),
            ("bearing", [r.bearing_error_rad for r in ok]),
        ):
            deg = np.degrees(np.asarray(values, dtype=np.float64))
            empty = deg.size == 0
            out[f"{name}_mean"] = math.nan if empty else float(np.mean(deg))
            out[f"{name}_median"] = math.nan if empty else float(np.median(deg))
            out[f"{name}_p95"] = math.nan if empty else float(np.percentile(deg, 95))
        return out

    def write_csv(self, path: str | os.PathLike[str]) -> None:
        """Write every record as one CSV row (atomically)."""
        buf = io.StringIO()
        writer = csv.writer(buf)
        writer.writerow([f.name for f in fields(RelativePoseRecord)])
        for r in self.records:
            writer.writerow(astuple(r))
        atomic_write_text(path, buf.getvalue())
