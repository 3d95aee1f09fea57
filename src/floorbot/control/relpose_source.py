"""Where the localization's relative poses come from (Section 2.5.2, Section 2.6).

A :class:`RelativePoseSource` has two calls per main-loop cycle:

* :meth:`~RelativePoseSource.observe` takes the cycle's :class:`~floorbot.robot_io.SensorFrame`
  and returns a :class:`CurrentView` (the prepared camera image, if the source needs one) or None
  when this cycle cannot be used for a correction (no camera image this cycle);
* :meth:`~RelativePoseSource.estimate` gives the bearing and orientation of the current view
  relative to one map node (a :class:`NodeView`: what the map stores about the node, plus the
  relative pose the filter predicts), or None when there is no estimate.

The active automaton chooses the nodes ("several nodes in different directions", Section 2.5.2);
:meth:`NodeView.observation` turns an estimate into the filter's
:class:`~floorbot.control.localization.NodeObservation`.

Two sources exist: :class:`MinWarpingSource` (here; plain or tilt-corrected through the vision
front end, :mod:`floorbot.vision.frontend`) and the simulator's oracle
(:class:`floorbot.sim.oracle.OracleSource`, the only place where ground truth enters, as in the
dissertation's simulations, Section 2.6).
"""

from __future__ import annotations

import time
from collections import OrderedDict
from collections.abc import Callable
from dataclasses import dataclass
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.control.localization import NodeObservation
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.mapping import TopoMap
from floorbot.robot_io import SensorFrame, camera_image
from floorbot.vision.frontend import PoseFrontEnd, Prepared
from floorbot.vision.minwarp import RelativePose
from floorbot.vision.relpose import RelativePoseFailure

__all__ = ["CurrentView", "MinWarpingSource", "NodeView", "RelativePoseSource"]


class CurrentView:
    """What a source keeps of the current cycle.

    The prepared view is made on first use when ``prepare`` is given: a cycle's camera image
    (a :class:`~floorbot.robot_io.DeferredImage` from the simulator) is then unfolded, and
    rendered, only if a correction or a new node needs it.

    Parameters
    ----------
    cycle : int
        The main-loop cycle of the frame.
    view : Prepared or None
        The prepared camera image (visual sources); None for sources that need no image.
    prepare : callable, optional
        ``() -> Prepared``, called once on the first access of :attr:`view` (instead of
        ``view``).
    """

    __slots__ = ("_prepare", "_view", "cycle")

    def __init__(
        self,
        cycle: int,
        view: Prepared | None = None,
        prepare: Callable[[], Prepared] | None = None,
    ) -> None:
        if view is not None and prepare is not None:
            raise InputError("CurrentView", "give a view or a way to prepare it, not both")
        self.cycle = int(cycle)
        self._view = view
        self._prepare = prepare

    @property
    def has_image(self) -> bool:
        """Whether the view has a camera image (prepared or not yet)."""
        return self._view is not None or self._prepare is not None

    @property
    def view(self) -> Prepared | None:
        """The prepared camera image (prepared now if it was deferred), or None."""
        if self._prepare is not None:
            self._view = self._prepare()
            self._prepare = None
        return self._view

    @property
    def unfolded(self) -> NDArray[np.uint8] | None:
        """The (48, 288) unfolded image a new node stores, or None without an image."""
        view = self.view
        return None if view is None else view.unfolded


@dataclass(frozen=True, eq=False)
class NodeView:
    """What the map stores about a node, and the relative pose the filter predicts to it.

    Attributes
    ----------
    node_id : int
        The node's id in the map.
    created_cycle : int
        Cycle of the node's creation (its first timestamp).
    pose : Pose2D
        The node's estimated pose.
    particles : (S, 3) float64
        The particle cloud stored at creation.
    unfolded : (48, 288) uint8 or None
        The node's unfolded image (None in runs without images).
    prediction : RelativePose or None
        The relative pose of the current estimate seen from the node
        (:meth:`RelativePose.from_poses` ``(pose, current estimate)``), for the restricted search.
    """

    node_id: int
    created_cycle: int
    pose: Pose2D
    particles: NDArray[np.float64]
    unfolded: NDArray[np.uint8] | None = None
    prediction: RelativePose | None = None

    @classmethod
    def predicted(
        cls,
        node_id: int,
        created_cycle: int,
        pose: Pose2D,
        particles: NDArray[np.float64],
        current_pose: Pose2D,
        unfolded: NDArray[np.uint8] | None = None,
    ) -> NodeView:
        """A node view whose prediction is the current pose estimate seen from the node."""
        return cls(
            node_id,
            created_cycle,
            pose,
            particles,
            unfolded,
            RelativePose.from_poses(pose, current_pose),
        )

    @classmethod
    def from_map(cls, topo: TopoMap, node_id: int, current_pose: Pose2D) -> NodeView:
        """The view of map node ``node_id`` (its creation cycle, estimated pose, particle cloud
        and unfolded image) with the prediction from ``current_pose``. A node stored without a
        cloud is represented by its pose as a single particle."""
        node = topo.node(node_id)
        particles = node.particles if len(node.particles) else node.pose.as_array()[None, :]
        return cls.predicted(
            node.id,
            node.timestamps[0],
            node.pose,
            particles,
            current_pose,
            topo.unfolded(node.id),
        )

    def observation(self, measured: RelativePose) -> NodeObservation:
        """The filter's observation of this node with a measured relative pose."""
        return NodeObservation(self.particles, self.pose, measured)


class RelativePoseSource(Protocol):
    """A source of relative poses between the current view and map nodes."""

    def observe(self, frame: SensorFrame) -> CurrentView | None:
        """Take the cycle's frame; None when this cycle cannot be used for a correction."""
        ...

    def estimate(self, current: CurrentView, node: NodeView) -> RelativePose | None:
        """Bearing and orientation of the current view relative to ``node``, or None."""
        ...


class MinWarpingSource:
    """Relative poses from the camera: min-warping through a pose front end (Section 2.5.2).

    Parameters
    ----------
    front_end : PoseFrontEnd
        :class:`floorbot.vision.MinWarpingFrontEnd` or, with ``--tilt-correction``,
        :class:`floorbot.vision.TiltCorrectedFrontEnd`.
    use_prediction : bool
        Restrict the search to a window around the node's prediction (Section 3.2.2.1: a quarter
        of each range, 1/16 of the hypotheses), as the robot does; off searches everything with
        the compass acceleration.
    node_cache_size : int
        Prepared node images kept (least recently used first out; our choice 128, about 0.35 MB
        each with the search layout: a correction uses nodes near the robot, which recur from
        cycle to cycle).

    Attributes
    ----------
    failures : int
        Estimates the front end could not give.
    timing_s : dict
        Wall time (s) in the front end: ``prepare`` (unfolding and min-warping's preprocessing
        of camera and node images) and ``estimate`` (min-warping of the pairs).
    counts : dict
        ``prepared`` camera images, ``prepared_nodes`` node images (cache misses),
        ``estimates`` pairs estimated.
    """

    def __init__(
        self, front_end: PoseFrontEnd, use_prediction: bool = True, node_cache_size: int = 128
    ) -> None:
        if node_cache_size < 1:
            raise InputError("node_cache_size", f"must be >= 1, got {node_cache_size}")
        self.front_end = front_end
        self.use_prediction = bool(use_prediction)
        self.node_cache_size = int(node_cache_size)
        self._nodes: OrderedDict[int, Prepared] = OrderedDict()
        self.failures = 0
        self.timing_s = {"prepare": 0.0, "estimate": 0.0}
        self.counts = {"prepared": 0, "prepared_nodes": 0, "estimates": 0}

    def observe(self, frame: SensorFrame) -> CurrentView | None:
        """The frame's camera image, unfolded and prepared on first use; None in cycles without
        one. A deferred image is taken (rendered) only then."""
        camera = frame.camera
        if camera is None:
            return None

        def prepare() -> Prepared:
            image = camera_image(camera)
            t0 = time.perf_counter()
            view = self.front_end.prepare(image)
            self.timing_s["prepare"] += time.perf_counter() - t0
            self.counts["prepared"] += 1
            return view

        return CurrentView(frame.cycle, prepare=prepare)

    def _node_view(self, node: NodeView) -> Prepared | None:
        if node.unfolded is None:
            return None
        view = self._nodes.get(node.node_id)
        if view is None:
            t0 = time.perf_counter()
            view = self.front_end.prepare_unfolded(node.unfolded)
            self.timing_s["prepare"] += time.perf_counter() - t0
            self.counts["prepared_nodes"] += 1
            self._nodes[node.node_id] = view
            if len(self._nodes) > self.node_cache_size:
                self._nodes.popitem(last=False)
        else:
            self._nodes.move_to_end(node.node_id)
        return view

    def estimate(self, current: CurrentView, node: NodeView) -> RelativePose | None:
        """Min-warping of the current view against the node's stored image.

        None when either image is missing or the front end gives no estimate
        (:class:`~floorbot.vision.relpose.RelativePoseFailure`, counted in :attr:`failures`).
        """
        snapshot = self._node_view(node)
        view = current.view
        if view is None or snapshot is None:
            return None
        prediction = node.prediction if self.use_prediction else None
        t0 = time.perf_counter()
        try:
            return self.front_end.estimate(view, snapshot, prediction)
        except RelativePoseFailure:
            self.failures += 1
            return None
        finally:
            self.timing_s["estimate"] += time.perf_counter() - t0
            self.counts["estimates"] += 1
