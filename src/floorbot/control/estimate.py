"""The pose estimate as the main loop uses it: prediction from encoder ticks, visual correction.

:class:`Localizer` is the main loop's narrow view of localization (Section 2.5.2): predict with
the cycle's wheel-encoder ticks, correct against the nodes the active automaton chose, and give
the pose estimate (the particle mean) and the particle cloud a new node stores.
:class:`DeadReckoning` is the estimate without correction (odometry only), used where no
relative-pose source is given.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from typing import Any, Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.control.localization import ParticleFilter
from floorbot.control.odometry import Odometry
from floorbot.control.relpose_source import CurrentView, NodeView, RelativePoseSource
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.robot_io import SensorFrame


class Localizer(Protocol):
    """Pose estimation as seen by the main loop."""

    @property
    def pose(self) -> Pose2D:
        """The pose estimate."""
        ...

    @property
    def particles(self) -> NDArray[np.float64]:
        """(P, 3) float64 particle cloud (what a new node stores)."""
        ...

    @property
    def current_unfolded(self) -> NDArray[np.uint8] | None:
        """The unfolded image of this cycle's view (what a new node stores), if any."""
        ...

    def predict(self, encoder_ticks: NDArray[np.int64]) -> None:
        """Odometry prediction with the cycle's left/right encoder ticks."""
        ...

    def observe(self, frame: SensorFrame) -> None:
        """The cycle's frame for the relative-pose source (every cycle)."""
        ...

    def correct(self, nodes: Sequence[int], topo: Any) -> None:
        """Visual correction against map nodes (no-op without a relative-pose source)."""
        ...


class DeadReckoning:
    """Odometry only: the differential-drive model on the nominal encoder scale.

    Parameters
    ----------
    start : Pose2D
        The start-up pose (defines the map frame).
    ticks_per_m : float
        Nominal encoder ticks per metre of wheel travel.
    wheel_track_m : float
        Distance between the wheels.
    """

    def __init__(self, start: Pose2D, ticks_per_m: float, wheel_track_m: float) -> None:
        self._x, self._y, self._th = start.x, start.y, start.theta
        self.ticks_per_m = float(ticks_per_m)
        self.wheel_track_m = float(wheel_track_m)

    @property
    def pose(self) -> Pose2D:
        """The dead-reckoned pose."""
        return Pose2D(self._x, self._y, self._th)

    @property
    def particles(self) -> NDArray[np.float64]:
        """A single particle at the estimate, (1, 3)."""
        return np.array([[self._x, self._y, self._th]])

    def predict(self, encoder_ticks: NDArray[np.int64]) -> None:
        """Integrate one cycle of wheel travel (midpoint heading)."""
        dl = float(encoder_ticks[0]) / self.ticks_per_m
        dr = float(encoder_ticks[1]) / self.ticks_per_m
        ds = 0.5 * (dl + dr)
        dth = (dr - dl) / self.wheel_track_m
        mid = self._th + 0.5 * dth
        self._x += ds * math.cos(mid)
        self._y += ds * math.sin(mid)
        self._th = float(wrap_angle(self._th + dth))

    @property
    def current_unfolded(self) -> NDArray[np.uint8] | None:
        """No images."""
        return None

    def observe(self, frame: SensorFrame) -> None:
        """No relative-pose source: nothing to observe."""

    def correct(self, nodes: Sequence[int], topo: Any) -> None:
        """No relative-pose source: nothing to correct."""


class FilterLocalizer:
    """The particle filter of Section 2.5.2 fed by odometry and a relative-pose source.

    Parameters
    ----------
    filter : ParticleFilter
    odometry : Odometry
    source : RelativePoseSource
        The oracle (``floorbot.sim.oracle.OracleSource``) or min-warping
        (:class:`~floorbot.control.relpose_source.MinWarpingSource`).
    """

    def __init__(
        self, filter: ParticleFilter, odometry: Odometry, source: RelativePoseSource
    ) -> None:
        self.filter = filter
        self.odometry = odometry
        self.source = source
        self._current: CurrentView | None = None
        self._last_view: CurrentView | None = None
        self._pose: Pose2D | None = None
        self.corrections = 0
        self.observations = 0
        self.accepted = 0
        self.timing_s = {"predict": 0.0, "observe": 0.0, "estimate": 0.0, "correct": 0.0}

    @property
    def pose(self) -> Pose2D:
        """The particle mean (computed once per change of the cloud)."""
        if self._pose is None:
            self._pose = self.filter.pose
        return self._pose

    @property
    def particles(self) -> NDArray[np.float64]:
        """The particle cloud."""
        return self.filter.particles

    @property
    def current_unfolded(self) -> NDArray[np.uint8] | None:
        """The unfolded image of the most recent camera view (what a new node stores), if any.

        With a camera every n-th cycle, a node created in between stores the latest view (our
        choice: the robot moved at most n - 1 cycles, 2.5 cm at lane speed for n = 2). A deferred
        view is prepared (its image taken) now."""
        return None if self._last_view is None else self._last_view.unfolded

    def predict(self, encoder_ticks: NDArray[np.int64]) -> None:
        """Odometry prediction of every particle."""
        t0 = time.perf_counter()
        self.filter.predict(self.odometry.increment(encoder_ticks))
        self._pose = None
        self.timing_s["predict"] += time.perf_counter() - t0

    def observe(self, frame: SensorFrame) -> None:
        """Give the cycle's frame to the source (every cycle)."""
        t0 = time.perf_counter()
        self._current = self.source.observe(frame)
        if self._current is not None and self._current.has_image:
            self._last_view = self._current
        self.timing_s["observe"] += time.perf_counter() - t0

    def correct(self, nodes: Sequence[int], topo: Any) -> None:
        """Measure the relative pose to each node and correct the cloud with those obtained."""
        current = self._current
        if current is None:
            return
        t0 = time.perf_counter()
        pose = self.filter.pose
        obs = []
        for i in nodes:
            node = topo.node(int(i))
            view = NodeView.predicted(
                int(i),
                int(node.timestamps[0]),
                node.pose,
                node.particles,
                pose,
                topo.unfolded(int(i)),
            )
            measured = self.source.estimate(current, view)
            if measured is not None:
                obs.append(view.observation(measured))
        t1 = time.perf_counter()
        self.timing_s["estimate"] += t1 - t0
        if not obs:
            return
        report = self.filter.correct(obs)
        self._pose = None
        self.timing_s["correct"] += time.perf_counter() - t1
        self.corrections += 1
        self.observations += len(obs)
        self.accepted += sum(report.accepted)
