"""Node images rendered after a run from the nodes' true poses (Section 5.3.1).

The dissertation's simulator rendered "a camera image for each node within the simulated maps"
with Blender Cycles (Section 5.3.1), so that Chapter 5's room segmentation could run on maps of
oracle-localized runs. :func:`render_node_images` does the same with floorbot's renderer: each
node's fisheye image through the simulator's true lens at half resolution
(:data:`~floorbot.mapping.topo.FISHEYE_SHAPE`), at the node's true pose and with the chassis tilt
of the floor under its wheels there (the camera of :class:`~floorbot.render.robot_camera.
RenderedCamera`), and the unfolded image (:data:`~floorbot.mapping.topo.UNFOLDED_SHAPE`) made
from it with the *calibrated* camera model exactly as the min-warping front end unfolds the
robot's frames (:class:`~floorbot.vision.frontend.MinWarpingFrontEnd`: nearest-neighbour
sampling, 7 x 7 prefilter, histogram equalisation, no tilt correction).
:func:`attach_node_images` gives them to a topo map (:meth:`~floorbot.mapping.TopoMap.
set_images`), chunk by chunk, so that a :class:`~floorbot.mapping.MapWriter` commits each chunk
in one transaction and a killed run leaves a readable file holding the chunks before the kill.

Rendering runs in joblib processes, in chunks of :attr:`NodeImageParams.chunk_nodes` nodes;
each worker builds the world's renderer once (cached per process). The sensor noise of node
``k`` is drawn from the stream ``[seed, NODE_IMAGE_STREAM, k]``, so the images do not depend
on the number of workers or the chunking.

Only ground truth goes in (true poses, the world): this module belongs to the simulator side and
is called by :mod:`floorbot.experiments.cleaning`; the robot's packages never import it.
"""

from __future__ import annotations

import dataclasses
import hashlib
import os
import pickle
import time
from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass

import numpy as np
from joblib import Parallel, delayed
from numpy.typing import ArrayLike, NDArray
from threadpoolctl import threadpool_limits

from floorbot.benchmarking import limit_threads
from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.camera.unfold import Unfolder
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.mapping import TopoMap
from floorbot.progress import progress_bar
from floorbot.render.robot_camera import RenderedCamera, RobotCameraParams
from floorbot.world.model import LIGHTING_SETS, World

#: Second entry of every node image's noise stream ``[seed, NODE_IMAGE_STREAM, node]``; the
#: run's particle filter draws from ``[seed, 1]`` and the oracle from ``[seed, 2]``.
NODE_IMAGE_STREAM = 3


@dataclass(frozen=True)
class NodeImageParams:
    """How node images are rendered (our choices; ``docs/control.md``).

    Attributes
    ----------
    lighting : str
        Lighting set of the world (Section 3.2.1). Our choice: ``"day"``; the dissertation's
        maps were captured (and rendered) in one lighting each.
    quality : str
        Renderer quality: ``"default"`` (the cleaning runs' camera) or ``"high"``.
    tilt : bool
        Tilt the camera by the statics model of the floor heights under the wheels at the true
        pose (Equations 4.42/4.43), as the robot's camera would be; False renders level.
    chunk_nodes : int
        Nodes per joblib task and per map-file transaction. Our choice: 8 (0.5-1 s of work per
        task at 60-120 ms per image, so that 787 nodes give about 100 tasks to balance over the
        workers, while the per-task overhead stays small).
    """

    lighting: str = "day"
    quality: str = "default"
    tilt: bool = True
    chunk_nodes: int = 8

    def __post_init__(self) -> None:
        if self.lighting not in LIGHTING_SETS:
            raise InputError(
                "NodeImageParams", f"unknown lighting {self.lighting!r}, expected {LIGHTING_SETS}"
            )
        if self.quality not in ("default", "high"):
            raise InputError("NodeImageParams", f"unknown quality {self.quality!r}", "quality")
        if isinstance(self.chunk_nodes, bool) or not (
            isinstance(self.chunk_nodes, int) and self.chunk_nodes >= 1
        ):
            raise InputError(
                "NodeImageParams",
                f"must be an integer >= 1, got {self.chunk_nodes!r}",
                "chunk_nodes",
            )


@dataclass(frozen=True)
class NodeImage:
    """One rendered node: its id, fisheye image (512, 640) uint8 and unfolded image
    (48, 288) uint8, and the render time of the fisheye image (s, in the worker)."""

    node: int
    fisheye: NDArray[np.uint8]
    unfolded: NDArray[np.uint8]
    render_s: float


@dataclass
class _Heights:
    """Wheel-contact floor heights in the form ``RenderedCamera.tilt`` reads."""

    left_m: float
    right_m: float
    caster_m: float


def node_image_seed(seed: int, node: int) -> int:
    """The renderer's noise seed of ``node``'s image in a run with ``seed``."""
    return int(
        np.random.SeedSequence([int(seed), NODE_IMAGE_STREAM, int(node)]).generate_state(1)[0]
    )


def default_workers() -> int:
    """All cores this process may use (our default for ``--workers``)."""
    return max(
        1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count() or 1
    )


class _NodeCamera:
    """A worker's renderer of one world and its unfolder (built once per process)."""

    def __init__(self, world: World, params: NodeImageParams) -> None:
        self.params = params
        self.camera = RenderedCamera(
            world,
            RobotCameraParams(resolution="half", lighting=params.lighting, quality=params.quality),
        )
        self.unfolder = Unfolder(calibrated_robot_camera("half"))

    def render(self, pose: Pose2D, heights: _Heights, seed: int) -> tuple[NDArray[np.uint8], float]:
        t0 = time.perf_counter()
        tilt = self.camera.tilt(heights) if self.params.tilt else (0.0, 0.0)
        image = self.camera.frame(pose, tilt, seed)  # black where no light reaches the lens
        return image, time.perf_counter() - t0


_Job = tuple[int, tuple[float, float, float], tuple[float, float, float]]

# one entry per worker process: the renderer of the world the last task asked for
_WORKER_CAMERA: dict[tuple[str, NodeImageParams], _NodeCamera] = {}


def _camera_for(key: str, world: World, params: NodeImageParams) -> _NodeCamera:
    cam = _WORKER_CAMERA.get((key, params))
    if cam is None:
        _WORKER_CAMERA.clear()
        limit_threads(1)  # one core per worker process
        cam = _NodeCamera(world, params)
        _WORKER_CAMERA[(key, params)] = cam
    return cam


def _render_chunk(
    key: str,
    world: World,
    params: NodeImageParams,
    seed: int,
    jobs: Sequence[_Job],
) -> list[NodeImage]:
    """One joblib task in a worker process: :func:`_render_jobs` with the process's camera."""
    return _render_jobs(_camera_for(key, world, params), seed, jobs)


def _render_jobs(cam: _NodeCamera, seed: int, jobs: Sequence[_Job]) -> list[NodeImage]:
    """Render and unfold the nodes ``jobs`` = ``(node, pose, heights)``."""
    out = []
    with threadpool_limits(1):
        for node, (x, y, theta), (hl, hr, hc) in jobs:
            image, seconds = cam.render(
                Pose2D(x, y, theta), _Heights(hl, hr, hc), node_image_seed(seed, node)
            )
            unfolded = cam.unfolder.unfold(image)
            out.append(NodeImage(node, image, unfolded, seconds))
    return out


def render_node_images(
    world: World,
    nodes: ArrayLike,
    poses_world: ArrayLike,
    wheel_heights_m: ArrayLike | None = None,
    *,
    seed: int = 0,
    params: NodeImageParams | None = None,
    workers: int | None = None,
    progress: bool = False,
) -> Iterator[NodeImage]:
    """Render the fisheye and unfolded image of each node at its true pose, in parallel.

    Parameters
    ----------
    world : World
    nodes : (N,) int
        Node ids (they choose the noise streams).
    poses_world : (N, 3) float64
        True poses ``(x, y, theta)`` in the world frame (metres, radians).
    wheel_heights_m : (N, 3) float64, optional
        Floor heights under the left wheel, right wheel and caster at each pose
        (``floorbot.sim.SimTruth.tilt``); None: a level floor.
    seed : int
        The run's seed; node ``k``'s noise is drawn from ``[seed, NODE_IMAGE_STREAM, k]``.
    params : NodeImageParams, optional
    workers : int, optional
        joblib processes; None: all cores (:func:`default_workers`); 1 renders in this process.
    progress : bool
        A progress bar over the chunks.

    Returns
    -------
    iterator of NodeImage
        In the order of ``nodes``, chunk by chunk as the workers finish them (rendering starts
        when the iterator is first advanced).

    Raises
    ------
    InputError
        Shapes that do not match, or ``workers < 1`` (at the call, before any rendering).
    """
    p = params or NodeImageParams()
    ids = np.asarray(nodes, dtype=np.int64).reshape(-1)
    poses = np.asarray(poses_world, dtype=np.float64)
    if poses.shape != (len(ids), 3) or not np.all(np.isfinite(poses)):
        raise InputError(
            "render_node_images",
            f"expected finite ({len(ids)}, 3) poses, got {poses.shape}",
            "poses_world",
        )
    heights = (
        np.zeros((len(ids), 3))
        if wheel_heights_m is None
        else np.asarray(wheel_heights_m, np.float64)
    )
    if heights.shape != (len(ids), 3):
        raise InputError(
            "render_node_images",
            f"expected ({len(ids)}, 3) heights, got {heights.shape}",
            "wheel_heights_m",
        )
    n_workers = default_workers() if workers is None else workers
    if isinstance(n_workers, bool) or not isinstance(n_workers, int) or n_workers < 1:
        raise InputError("--workers", f"must be an integer >= 1, got {workers!r}")
    # a fresh copy pickles without the caches (renderer scenes) the run may have left on it
    fresh = dataclasses.replace(world)
    jobs = [
        (int(i), (float(x), float(y), float(t)), (float(a), float(b), float(c)))
        for i, (x, y, t), (a, b, c) in zip(
            ids.tolist(), poses.tolist(), heights.tolist(), strict=True
        )
    ]
    chunks = [jobs[k : k + p.chunk_nodes] for k in range(0, len(jobs), p.chunk_nodes)]
    return _images(fresh, p, int(seed), chunks, n_workers, progress)


def _images(
    world: World,
    p: NodeImageParams,
    seed: int,
    chunks: list[list[_Job]],
    n_workers: int,
    progress: bool,
) -> Iterator[NodeImage]:
    """The images of ``chunks``, in order, in this process or in ``n_workers`` processes."""
    if not chunks:
        return
    parts: Iterable[list[NodeImage]]
    if min(n_workers, len(chunks)) == 1:
        # in this process, with a renderer that lives as long as this generator
        cam = _NodeCamera(world, p)
        parts = (_render_jobs(cam, seed, c) for c in chunks)
    else:
        key = hashlib.sha256(pickle.dumps(world)).hexdigest()  # the workers' cache key
        parts = Parallel(n_jobs=min(n_workers, len(chunks)), return_as="generator")(
            delayed(_render_chunk)(key, world, p, seed, c) for c in chunks
        )
    desc = f"render {sum(map(len, chunks))} node images"
    for part in progress_bar(parts, total=len(chunks), desc=desc, progress=progress):
        yield from part


@dataclass(frozen=True)
class AttachReport:
    """What :func:`attach_node_images` did: nodes rendered, the per-image render times in the
    workers (s) and the wall time of the whole (s)."""

    nodes: int
    render_s: tuple[float, ...]
    wall_s: float

    def as_dict(self) -> dict[str, float | int | None]:
        """The report as ``summary.json`` holds it."""
        times = np.asarray(self.render_s)
        return {
            "nodes": self.nodes,
            "render_median_s": round(float(np.median(times)), 4) if len(times) else None,
            "wall_s": round(self.wall_s, 2),
        }


def attach_node_images(
    topo: TopoMap,
    world: World,
    poses_world: ArrayLike,
    wheel_heights_m: ArrayLike | None = None,
    *,
    seed: int = 0,
    params: NodeImageParams | None = None,
    workers: int | None = None,
    after_chunk: Callable[[], None] | None = None,
    progress: bool = False,
) -> AttachReport:
    """Render the images every node of ``topo`` lacks and attach them (Section 5.3.1).

    A node without a fisheye image gets the rendered one; a node without an unfolded image gets
    the rendered image unfolded. Images a node already has (e.g. the unfolded views stored by a
    min-warping run) stay as they are.

    Parameters
    ----------
    topo : TopoMap
    world : World
    poses_world : (N, 3) float64
        True pose of every node of ``topo`` (N = ``topo.n_nodes``), e.g. at its creation cycle.
    wheel_heights_m : (N, 3) float64, optional
        See :func:`render_node_images`.
    seed, params, workers, progress
        See :func:`render_node_images`.
    after_chunk : callable, optional
        Called after each chunk of nodes was attached, e.g. ``MapWriter.flush`` (one transaction
        per chunk).
    """
    t0 = time.perf_counter()
    poses = np.asarray(poses_world, dtype=np.float64)
    n = topo.n_nodes
    if poses.shape != (n, 3):
        raise InputError(
            "attach_node_images", f"expected ({n}, 3) true poses, got {poses.shape}", "poses_world"
        )
    heights = None if wheel_heights_m is None else np.asarray(wheel_heights_m, np.float64)
    todo = np.array(
        [i for i in range(n) if not (topo.node(i).has_image and topo.node(i).has_unfolded)],
        np.int64,
    )
    chunk = (params or NodeImageParams()).chunk_nodes
    times: list[float] = []
    images = render_node_images(
        world,
        todo,
        poses[todo],
        None if heights is None else heights[todo],
        seed=seed,
        params=params,
        workers=workers,
        progress=progress,
    )
    for k, img in enumerate(images, start=1):
        node = topo.node(img.node)
        topo.set_images(
            img.node,
            image=None if node.has_image else img.fisheye,
            unfolded=None if node.has_unfolded else img.unfolded,
        )
        times.append(img.render_s)
        if after_chunk is not None and (k % chunk == 0 or k == len(todo)):
            after_chunk()
    return AttachReport(len(todo), tuple(times), time.perf_counter() - t0)


__all__ = [
    "NODE_IMAGE_STREAM",
    "AttachReport",
    "NodeImage",
    "NodeImageParams",
    "attach_node_images",
    "default_workers",
    "node_image_seed",
    "render_node_images",
]
