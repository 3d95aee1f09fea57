"""Cleaning runs: the robot (``floorbot.control``) against the simulator, scored by ground truth.

:func:`run_clean` wires a :class:`~floorbot.sim.robot_io.SimRobotIO` (with the renderer's camera
in min-warping mode) and a relative-pose source to a :class:`~floorbot.control.loop.Robot`,
cycles the main loop until the mission ends (or the time limit), and keeps the simulator for
evaluation. :func:`write_clean` writes the outputs of Section 4 of the cleaning-runs issue into a
directory, each atomically: the map file, ``node_truth.csv`` (every node's true pose and the world,
for evaluation only: the robot never reads it), ``world.yaml`` (the world itself, furnishing
included, for evaluation), ``summary.json``, ``lanes.png`` (Figures
2.26/2.27), ``nodes_vs_distance.png`` (Figure 2.31) and ``coverage.png`` (what was missed).

The map frame is the world frame at the start-up pose: the estimate starts at the world's home
pose (any frame would do; this one makes estimated and true positions directly comparable).
"""

from __future__ import annotations

import csv
import io as _io
import itertools
import math
import os
import time
from collections.abc import Callable
from dataclasses import astuple, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray
from shapely.geometry import Point as ShapelyPoint
from threadpoolctl import threadpool_limits

from floorbot.atomic import atomic_savefig, atomic_write_json, atomic_write_text
from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.camera.unfold import Unfolder, UnfoldParams
from floorbot.control.behavior import Failure, FailureReason
from floorbot.control.estimate import FilterLocalizer
from floorbot.control.localization import LocalizationParams, ParticleFilter
from floorbot.control.loop import Robot
from floorbot.control.odometry import Odometry
from floorbot.control.params import ControlParams
from floorbot.control.planners import MapPlanner
from floorbot.control.relpose_source import MinWarpingSource, RelativePoseSource
from floorbot.errors import InputError
from floorbot.experiments.node_images import AttachReport, attach_node_images
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, MapWriter, ObstacleMap, ObstacleMapParams, TopoMap
from floorbot.planning.edges import EdgeParams
from floorbot.render.robot_camera import RenderedCamera, RobotCameraParams
from floorbot.sim.coverage import (
    ReachableFloor,
    clearance_ceiling,
    missed_by_obstacle_distance,
)
from floorbot.sim.oracle import OracleSource
from floorbot.sim.params import SimParams
from floorbot.sim.relpose_log import LoggedSource
from floorbot.sim.robot_io import SimRobotIO
from floorbot.sim.simulator import Simulator, TiltState
from floorbot.vision.frontend import MinWarpingFrontEnd, TiltCorrectedFrontEnd
from floorbot.vision.minwarp import MinWarping
from floorbot.vision.minwarp_tilt import TiltCorrectedMinWarping, TiltMethod
from floorbot.world.io import save_world
from floorbot.world.model import Opening, Wall, World

VISION_MODES = ("oracle", "minwarping")
IMAGE_MODES = ("none", "nodes")

#: Cycles between two map-file transactions during a run (our choice: one second).
MAP_FLUSH_CYCLES = 10

#: Name of the map file in a run's output directory.
MAP_FILE = "map.sqlite"
#: The world the run was made in, beside the map (evaluation only: the robot never reads it).
WORLD_FILE = "world.yaml"

#: With ``--tilt-correction``, estimated tilts below this are not corrected (our choice, see
#: :class:`floorbot.vision.frontend.TiltCorrectedFrontEnd`: min-warping's error grows rapidly only
#: above about 1°, Section 4.3.1, Figure 4.25).
MIN_CORRECTED_TILT_RAD = math.radians(1.0)

#: Mean node counts of the dissertation's simulated runs (Table 5.8).
TABLE_5_8_NODES = {"sim1": 2806, "sim2": 1988, "sim3": 787, "sim4": 783, "sim5": 1688}


@dataclass(frozen=True)
class CleanConfig:
    """One cleaning run's settings."""

    seed: int = 0
    vision: str = "oracle"
    tilt_correction: bool = False
    images: str = "none"
    # joblib processes rendering the node images (--images nodes); None: all cores
    image_workers: int | None = None
    # our choice: 4 simulated hours; Sim1 (125 m²) needs more than 90 minutes at 0.25 m/s lanes
    max_minutes: float = 240.0  # simulated minutes
    # edge lanes (floorbot.planning.edges, our design) after the part-lane plan; False gives
    # the dissertation's behaviour
    edge_lanes: bool = True
    # beam clearing (ObstacleMap.clear_beams, our design); False gives the dissertation's
    # obstacle map, where spurious laser points stay once DBSCAN clusters them
    beam_clearing: bool = True
    # the start (and home) pose (x m, y m, heading rad) in the world frame instead of the
    # world's home pose: Section 5.3.4's maps "with a different location and initial heading"
    start: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        if self.vision not in VISION_MODES:
            raise InputError("--vision", f"must be one of {', '.join(VISION_MODES)}", None)
        if self.images not in IMAGE_MODES:
            raise InputError("--images", f"must be one of {', '.join(IMAGE_MODES)}", None)
        w = self.image_workers
        if w is not None and (isinstance(w, bool) or not isinstance(w, int) or w < 1):
            raise InputError("--workers", f"must be an integer >= 1, got {w!r}")
        if not (math.isfinite(self.max_minutes) and self.max_minutes > 0):
            raise InputError("--max-minutes", f"must be positive, got {self.max_minutes}")
        if self.tilt_correction and self.vision != "minwarping":
            raise InputError("--tilt-correction", "needs --vision minwarping")
        st = self.start
        if st is not None and (len(st) != 3 or not all(math.isfinite(float(v)) for v in st)):
            raise InputError("--start", f"must be three finite numbers, got {st!r}")


@dataclass(eq=False)
class CleanResult:
    """A finished run: the simulator (ground truth) and the robot (its map and log)."""

    world: World
    config: CleanConfig
    sim: Simulator
    robot: Robot
    wall_time_s: float
    node_images: AttachReport | None = None

    @property
    def reachable(self) -> ReachableFloor:
        """The reachable floor from home (ground truth)."""
        return self.sim.reachable()

    def true_poses_at(self, cycles: NDArray[np.int64]) -> NDArray[np.float64]:
        """True ``(x, y, theta)`` at the given cycles, (N, 3)."""
        traj = self.sim.truth.trajectory()
        return traj[np.clip(np.asarray(cycles, dtype=np.int64), 0, len(traj) - 1)]

    def summary(self) -> dict[str, Any]:
        """Every field of ``summary.json``."""
        truth = self.sim.truth
        robot = self.robot
        cov = truth.coverage()
        sim_s = robot.cycle * self.sim.params.cycle_s
        cycles = np.asarray(robot.log.cycles, dtype=np.int64)
        est = robot.log.estimates_array()
        if len(cycles):
            true = self.true_poses_at(cycles)
            err = np.hypot(*(est[:, :2] - true[:, :2]).T)
            med, p95 = float(np.median(err)), float(np.percentile(err, 95))
        else:
            med = p95 = 0.0
        home = self.world.home
        final = truth.pose
        home_err = math.hypot(final.x - home.x, final.y - home.y)
        topo = robot.topo
        kinds = [topo.lane(i).kind for i in range(topo.n_lanes)]
        failure: Failure | None = robot.failure
        ideal = cov.reachable_m2 / self.sim.params.geometry.cleaning_width_m
        return {
            "world": self.world.name,
            "seed": self.config.seed,
            "vision": self.config.vision,
            "tilt_correction": self.config.tilt_correction,
            "edge_lanes_enabled": self.config.edge_lanes,
            "beam_clearing": self.config.beam_clearing,
            "start": [round(home.x, 4), round(home.y, 4), round(home.theta, 6)],
            "coverage": round(cov.coverage, 5),
            "covered_m2": round(cov.covered_m2, 4),
            "reachable_m2": round(cov.reachable_m2, 4),
            "path_length_m": round(truth.distance_m, 3),
            "ideal_path_length_m": round(ideal, 3),
            "path_ratio": round(truth.distance_m / ideal, 4) if ideal > 0 else None,
            "sim_time_s": round(sim_s, 1),
            "wall_time_s": round(self.wall_time_s, 2),
            "nodes": topo.n_nodes,
            "edges": len(topo.edges()),
            "lanes": len(kinds),
            "parts": topo.n_parts,
            "piercing_lanes": sum(k is LaneKind.PIERCING for k in kinds),
            "edge_lanes": len(robot.mission.edge_lanes),
            "collisions": robot.collision.collisions,
            "true_contacts": truth.contacts,
            "returned_home": bool(robot.mission.returned_home),
            "home_error_m": round(home_err, 4),
            "pose_error_m": {"median": round(med, 4), "p95": round(p95, 4)},
            "failure": None if failure is None else failure.as_dict(),
            "cleaning_rate_m2_per_min": round(cov.covered_m2 / (sim_s / 60.0), 4)
            if sim_s > 0
            else 0.0,
            "table_5_8_nodes": TABLE_5_8_NODES.get(self.world.name),
            "timing_s": self.timing(),
            "vision_timing": self.vision_timing(),
            "relpose_errors_deg": self.relpose_errors(),
            "node_images": None if self.node_images is None else self.node_images.as_dict(),
            # what limits coverage (evaluation only): the bound of a perfect cleaner keeping 2 or
            # 4 cm more than r_r from obstacles, and the missed floor by obstacle distance
            "coverage_ceiling": {
                f"clearance_{round(100 * c)}cm": round(clearance_ceiling(self.reachable, c), 5)
                for c in (0.02, 0.04)
            },
            "missed_by_obstacle_distance": missed_by_obstacle_distance(
                truth.covered, self.reachable
            ),
            "path_by_activity_m": path_by_activity(truth.trajectory(), robot.mission.activity_log),
        }

    @property
    def relpose_log(self) -> LoggedSource | None:
        """The logged relative-pose source of a min-warping run (None for the oracle)."""
        loc = self.robot.localizer
        src = loc.source if isinstance(loc, FilterLocalizer) else None
        return src if isinstance(src, LoggedSource) else None

    def relpose_errors(self) -> dict[str, Any] | None:
        """In-loop relative-pose errors in Table 3.1's form (degrees), min-warping runs only."""
        log = self.relpose_log
        if log is None:
            return None
        out = log.error_summary()
        return {
            k: (None if isinstance(v, float) and math.isnan(v) else round(v, 4))
            for k, v in out.items()
        }

    def vision_timing(self) -> dict[str, float] | None:
        """Wall time split of a min-warping run's localization (s; None for the oracle):
        ``render`` (the simulator's camera), ``unfold`` (unfolding and min-warping's
        preprocessing, camera and node images), ``minwarping`` (the pair estimates), ``filter``
        (particle-filter prediction and correction), with the counts behind them."""
        log = self.relpose_log
        loc = self.robot.localizer
        if log is None or not isinstance(log.source, MinWarpingSource):
            return None
        assert isinstance(loc, FilterLocalizer), "a relative-pose log implies the filter"
        mw = log.source
        camera = self.robot.io.camera_source if isinstance(self.robot.io, SimRobotIO) else None
        sim_s = self.robot.cycle * self.sim.params.cycle_s
        return {
            "render": round(camera.seconds, 2) if isinstance(camera, TimedCamera) else 0.0,
            "frames_rendered": camera.frames if isinstance(camera, TimedCamera) else 0,
            "dark_frames": camera.camera.dark_frames if isinstance(camera, TimedCamera) else 0,
            "unfold": round(mw.timing_s["prepare"], 2),
            "images_prepared": mw.counts["prepared"],
            "node_images_prepared": mw.counts["prepared_nodes"],
            "minwarping": round(mw.timing_s["estimate"], 2),
            "estimates": mw.counts["estimates"],
            "estimates_per_sim_s": round(mw.counts["estimates"] / sim_s, 3) if sim_s else 0.0,
            "filter": round(loc.timing_s["predict"] + loc.timing_s["correct"], 2),
        }

    def timing(self) -> dict[str, float]:
        """Wall time split of the run (s): the loop's parts, planning and obstacle checks
        inside the automatons."""
        robot = self.robot
        out = {k: round(v, 2) for k, v in robot.timing_s.items()}
        planner = robot.path_planner
        if isinstance(planner, MapPlanner):
            out["lane_planning"] = round(planner.lane_planning_s, 2)
            out["path_planning"] = round(planner.path_planning_s, 2)
            out["edge_planning"] = round(planner.edge_planning_s, 2)
        out["obstacle_checks"] = round(robot.obstacle_check_s, 2)
        return out


def path_by_activity(
    trajectory: NDArray[np.float64], activity_log: list[tuple[int, str]]
) -> dict[str, float]:
    """Where the path goes: the true distance driven (m) in each of the mission's activities.

    Parameters
    ----------
    trajectory : (N, 3) float64
        True pose at every cycle (:meth:`SimGroundTruth.trajectory`).
    activity_log : list of (cycle, activity)
        :attr:`CleaningMission.activity_log`: each activity lasts from its cycle to the next
        entry's (the last one to the end); the cycles before the first entry are ``start``.

    Returns
    -------
    dict
        Metres per activity (rounded to cm), largest first. Summed over the cycles' straight
        steps, so the total is a little below ``path_length_m`` (the body's integrated path).
    """
    n = len(trajectory)
    if n < 2:
        return {}
    step = np.hypot(*np.diff(trajectory[:, :2], axis=0).T)
    cum = np.concatenate(([0.0], np.cumsum(step)))
    bounds = [(0, "start")] + [(int(c), a) for c, a in activity_log]
    out: dict[str, float] = {}
    for (c0, name), (c1, _) in zip(bounds, [*bounds[1:], (n - 1, "")], strict=True):
        a, b = min(max(c0, 0), n - 1), min(max(c1, 0), n - 1)
        if b > a:
            out[name] = out.get(name, 0.0) + float(cum[b] - cum[a])
    return {k: round(v, 2) for k, v in sorted(out.items(), key=lambda kv: -kv[1])}


def shut_entrance_doors(world: World, step_m: float = 0.05) -> World:
    """``world`` with every opening to the outside of the plan shut by a wall across it.

    Our choice: a robot cleans a flat with its entrance door closed. Imported R2V plans keep the
    entrance door (from the entrance, corridor or kitchen) as an opening, and the robot left the
    flat through it and cleaned the empty plane outside until the time limit. The opening is
    sampled every ``step_m`` along its width; a sample with the outside of the floor polygon
    15 cm to one side (beyond a wall's half thickness) is outside. The outside stretches get a
    wall of the opening's depth; an opening that is outside over part of its width only (an
    R2V tracing that opens half onto a room and half onto the outside) keeps its inside
    stretch as an opening. Openings between rooms (balcony doors included: balconies are part
    of the plan) stay. Worlds without such openings are returned unchanged.
    """
    floor = world.floor_polygon
    keep: list[Opening] = []
    shut: list[Wall] = []
    for o in world.openings:
        a = np.asarray(o.start, dtype=np.float64)
        b = np.asarray(o.end, dtype=np.float64)
        if o.width_m <= 0.0:
            keep.append(o)
            continue
        u = (b - a) / o.width_m
        n = np.array([-u[1], u[0]])
        k = max(1, math.ceil(o.width_m / step_m))
        ts = (np.arange(k) + 0.5) / k  # the centres of k equal stretches
        inside = [
            all(floor.covers(ShapelyPoint(*(a + t * (b - a) + sgn * 0.15 * n))) for sgn in (1, -1))
            for t in ts
        ]
        if all(inside):
            keep.append(o)
            continue
        edges = np.linspace(0.0, 1.0, k + 1)
        i = 0
        for is_inside, run in itertools.groupby(inside):  # runs of equal samples
            j = i + len(list(run))
            q0, q1 = a + edges[i] * (b - a), a + edges[j] * (b - a)
            p0, p1 = (float(q0[0]), float(q0[1])), (float(q1[0]), float(q1[1]))
            if is_inside:
                keep.append(replace(o, start=p0, end=p1))
            else:
                shut.append(Wall(p0, p1, thickness_m=o.thickness_m))
            i = j
    if not shut:  # every opening not wholly inside has an outside run, hence a wall
        return world
    return replace(world, walls=world.walls + tuple(shut), openings=tuple(keep))


def run_clean(
    world: World,
    config: CleanConfig | None = None,
    params: ControlParams | None = None,
    sim_params: SimParams | None = None,
    progress: Callable[[Robot, Simulator], None] | None = None,
    progress_every: int = 50,
    map_path: str | os.PathLike[str] | None = None,
    progress_images: bool = False,
) -> CleanResult:
    """Clean ``world`` from its home pose (or ``config.start``, which then is the home the robot
    returns to and the world written beside the map) until the mission ends or the time limit
    passes.

    BLAS/OpenMP pools are limited to one thread for the run (the per-cycle obstacle clustering
    is small; thread start-up would dominate it, and sweeps run one process per core).
    With ``map_path`` the maps are written as they grow (one SQLite transaction every
    ``MAP_FLUSH_CYCLES``), so a killed run leaves a map file that opens.

    With ``config.images == "nodes"`` every node then gets the images it lacks, rendered from
    its true pose (:func:`render_true_node_images`; ``progress_images``: a progress bar).
    """
    cfg = config or CleanConfig()
    if cfg.start is not None:
        world = replace(world, home=Pose2D(*(float(v) for v in cfg.start)))
    world = shut_entrance_doors(world)
    sim = Simulator(world, sim_params or SimParams(), seed=cfg.seed)
    sim.reachable()  # fail early (typed) if the home pose has no reachable floor
    max_cycles = round(cfg.max_minutes * 60.0 / sim.params.cycle_s)
    with threadpool_limits(1):
        robot = build_robot(world, sim, cfg, params or ControlParams())
        writer = None
        if map_path is not None:
            meta = {"world": world.name, "seed": cfg.seed, "vision": cfg.vision}
            writer = MapWriter(map_path, robot.topo, robot.obstacles, meta, overwrite=True)
        t0 = time.perf_counter()
        try:
            for k in range(max_cycles):
                robot.cycle_once()
                if writer is not None and k % MAP_FLUSH_CYCLES == 0:
                    writer.flush()
                if progress is not None and k % progress_every == 0:
                    progress(robot, sim)
                if robot.finished:
                    break
            else:
                robot.abort(FailureReason.TIME_LIMIT, f"{cfg.max_minutes} simulated minutes")
            wall = time.perf_counter() - t0
            images = None
            if cfg.images == "nodes":
                images = render_true_node_images(robot.topo, sim, cfg, writer, progress_images)
        finally:
            if writer is not None:
                writer.flush()
                writer.close()
    return CleanResult(world, cfg, sim, robot, wall, images)


def true_node_poses(topo: TopoMap, sim: Simulator) -> NDArray[np.float64]:
    """(N, 3) float64 true pose ``(x, y, theta)`` of every node at its creation cycle."""
    cycles = np.array([topo.node(i).timestamps[0] for i in range(topo.n_nodes)], np.int64)
    traj = sim.truth.trajectory()
    if not len(cycles):
        return np.zeros((0, 3))
    return traj[np.clip(cycles, 0, len(traj) - 1)]


def true_wheel_heights(sim: Simulator, poses_world: NDArray[np.float64]) -> NDArray[np.float64]:
    """(N, 3) float64 floor heights under the left wheel, right wheel and caster at each of the
    (N, 3) true poses (``SimTruth.tilt``)."""
    rows = [astuple(sim.truth.tilt(Pose2D(*map(float, p)))) for p in poses_world]
    return np.array(rows, np.float64).reshape(-1, 3)


def render_true_node_images(
    topo: TopoMap,
    sim: Simulator,
    config: CleanConfig,
    writer: MapWriter | None = None,
    progress: bool = False,
) -> AttachReport:
    """Render and attach the images each node lacks from its true pose at its creation cycle
    (Section 5.3.1; :func:`floorbot.experiments.node_images.attach_node_images`), one map-file
    transaction per chunk of nodes. Oracle runs' nodes get both images; min-warping runs'
    nodes keep the unfolded views the robot stored and get the fisheye image."""
    true = true_node_poses(topo, sim)
    return attach_node_images(
        topo,
        sim.world,
        true,
        true_wheel_heights(sim, true),
        seed=config.seed,
        workers=config.image_workers,
        after_chunk=None if writer is None else writer.flush,
        progress=progress,
    )


@dataclass
class _Heights:
    """The wheel-contact heights as ``camera.robot_camera.WheelHeights`` declares them (settable
    attributes; the simulator's ``TiltState`` is frozen)."""

    left_m: float
    right_m: float
    caster_m: float


class TimedCamera:
    """The simulator's ``camera_source`` for a :class:`RenderedCamera`, timing every render.

    Attributes
    ----------
    frames : int
        Frames rendered.
    seconds : float
        Wall time spent rendering (s).
    """

    def __init__(self, camera: RenderedCamera) -> None:
        self.camera = camera
        self.frames = 0
        self.seconds = 0.0

    def __call__(self, pose: Pose2D, tilt: TiltState, cycle: int) -> NDArray[np.uint8]:
        """Render the frame of ``cycle`` at the true ``pose`` and wheel-contact heights."""
        t0 = time.perf_counter()
        image = self.camera(pose, _Heights(tilt.left_m, tilt.right_m, tilt.caster_m), cycle)
        self.seconds += time.perf_counter() - t0
        self.frames += 1
        return image


def build_robot(world: World, sim: Simulator, config: CleanConfig, params: ControlParams) -> Robot:
    """The robot on the simulator: ``SimRobotIO``, odometry, the particle filter with the
    configured relative-pose source, the maps and planners.

    Seeds: the particle filter draws from ``[seed, 1]``, the oracle's noise from ``[seed, 2]``
    (the simulator from ``seed``), so one seed fixes the whole run.
    """
    source: RelativePoseSource
    if config.vision == "oracle":
        io = SimRobotIO(sim)
        source = OracleSource(sim.truth, np.random.default_rng([config.seed, 2]))
    else:
        # the renderer's camera on the body: a frame every cycle, rendered only when the robot
        # reads it (a correction every ControlParams.correction_every_cycles, a new node)
        camera = TimedCamera(RenderedCamera(world, RobotCameraParams(seed=config.seed)))
        io = SimRobotIO(sim, camera, camera_every_n_cycles=1, defer_camera=True)
        model = calibrated_robot_camera("half")
        front: MinWarpingFrontEnd | TiltCorrectedFrontEnd
        if config.tilt_correction:
            front = TiltCorrectedFrontEnd(
                TiltCorrectedMinWarping(
                    MinWarping(),
                    TiltMethod(),
                    model,
                    Unfolder(model, UnfoldParams(interpolation="bilinear")),
                ),
                min_tilt_rad=MIN_CORRECTED_TILT_RAD,
            )
        else:
            front = MinWarpingFrontEnd(model)
        # every in-loop estimate logged beside its true value (evaluation only)
        source = LoggedSource(MinWarpingSource(front), sim.truth, camera.camera.geometry)
    params = replace(params, beam_clearing=params.beam_clearing and config.beam_clearing)
    odometry = Odometry.from_robot(io)
    pf = ParticleFilter(LocalizationParams(), world.home, np.random.default_rng([config.seed, 1]))
    localizer = FilterLocalizer(pf, odometry, source)
    topo, obstacles = TopoMap(), ObstacleMap(ObstacleMapParams())
    planner = MapPlanner(topo, obstacles, EdgeParams(enabled=config.edge_lanes))
    return Robot(io, localizer, planner, planner, params, topo=topo, obstacles=obstacles)


# ---------------------------------------------------------------------- outputs
def node_truth_csv(result: CleanResult) -> str:
    """``node_truth.csv``: node id, creation cycle, true and estimated pose, world."""
    topo = result.robot.topo
    n = topo.n_nodes
    true = true_node_poses(topo, result.sim)
    buf = _io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    w.writerow(
        ["node", "cycle", "true_x", "true_y", "true_theta", "est_x", "est_y", "est_theta", "world"]
    )
    for i in range(n):
        pose = topo.node(i).pose
        w.writerow(
            [
                i,
                topo.node(i).timestamps[0],
                f"{true[i, 0]:.5f}",
                f"{true[i, 1]:.5f}",
                f"{true[i, 2]:.6f}",
                f"{pose.x:.5f}",
                f"{pose.y:.5f}",
                f"{pose.theta:.6f}",
                result.world.name,
            ]
        )
    return buf.getvalue()


def _lane_segments(result: CleanResult) -> list[tuple[str, NDArray[np.float64]]]:
    """True trajectory of every lane, from its first to its last node's creation cycle, with
    its colour: piercing green, edge lanes blue, other lanes red."""
    topo = result.robot.topo
    traj = result.sim.truth.trajectory()
    edges = set(result.robot.mission.edge_lanes)
    out = []
    for li in range(topo.n_lanes):
        nodes = topo.lane_nodes(li)
        if len(nodes) < 1:
            continue
        c0 = topo.node(nodes[0]).timestamps[0]
        c1 = topo.node(nodes[-1]).timestamps[0]
        kind = topo.lane(li).kind
        color = (
            "tab:green" if kind is LaneKind.PIERCING else ("tab:blue" if li in edges else "tab:red")
        )
        out.append((color, traj[c0 : c1 + 1, :2]))
    return out


def plot_lanes(result: CleanResult) -> Any:
    """Figure 2.26/2.27 style: lanes red, piercing lanes green, a dot at each lane start, the
    trajectory between lanes black, the true obstacles; edge lanes (our design) blue."""
    from floorbot.world.plot import new_axes, plot_world

    ax = new_axes((11.0, 8.0), dpi=110)
    plot_world(result.world, ax, show_lights=False, show_labels=False, show_legend=False)
    traj = result.sim.truth.trajectory()
    ax.plot(traj[:, 0], traj[:, 1], color="black", lw=0.5, zorder=10)
    for color, seg in _lane_segments(result):
        ax.plot(seg[:, 0], seg[:, 1], color=color, lw=2.2, zorder=11, solid_capstyle="butt")
        ax.plot(seg[0, 0], seg[0, 1], "o", color=color, ms=3.5, zorder=12)
        if len(seg) >= 2:
            d = seg[-1] - seg[-2]
            norm = float(np.hypot(*d))
            if norm > 0:
                ax.annotate(
                    "",
                    xy=tuple(seg[-1] + 0.05 * d / norm),
                    xytext=tuple(seg[-1]),
                    arrowprops={"arrowstyle": "-|>", "color": color, "lw": 1.5},
                    zorder=12,
                )
    s = result.summary()
    fail = s["failure"]["reason"] if s["failure"] else "none"
    ax.set_title(
        f"{s['world']} seed {s['seed']} ({s['vision']}): coverage {100 * s['coverage']:.1f} %, "
        f"{s['lanes']} lanes ({s['piercing_lanes']} piercing, {s['edge_lanes']} edge), "
        f"{s['nodes']} nodes, "
        f"path {s['path_length_m']:.0f} m ({s['path_ratio']}x ideal), home error "
        f"{100 * s['home_error_m']:.1f} cm, failure {fail}",
        fontsize=8,
    )
    return ax.figure


def plot_nodes_vs_distance(result: CleanResult) -> Any:
    """Figure 2.31 style: nodes in the map against the distance travelled, with the bound of one
    node per 10 cm."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    traj = result.sim.truth.trajectory()
    dist = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(traj[:, :2], axis=0).T))])
    cycles = np.array(result.robot.log.node_cycles, dtype=np.int64)
    fig = Figure(figsize=(6.0, 4.0), dpi=110)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    d_nodes = dist[np.clip(cycles, 0, len(dist) - 1)] if len(cycles) else np.zeros(0)
    ax.plot(d_nodes, np.arange(1, len(d_nodes) + 1), color="tab:red", label=result.world.name)
    top = float(dist[-1]) if len(dist) else 1.0
    ax.plot([0.0, top], [0.0, top / 0.10], "k--", lw=1.0, label="one node per 10 cm")
    ax.set_xlabel("distance travelled (m)")
    ax.set_ylabel("nodes")
    ax.set_ylim(0, max(10.0, 1.1 * len(d_nodes)))
    ax.legend(loc="upper left", fontsize=8)
    ax.grid(alpha=0.3)
    return fig


def plot_coverage(result: CleanResult) -> Any:
    """The reachable floor: covered (green) and missed (red), with the plan."""
    from floorbot.world.plot import new_axes, plot_world

    reach = result.reachable
    covered = result.sim.truth.covered.astype(bool)
    img = np.zeros((*reach.floor.shape, 4))
    img[reach.floor & covered] = (0.2, 0.7, 0.2, 0.55)
    img[reach.floor & ~covered] = (0.9, 0.1, 0.1, 0.85)
    ax = new_axes((11.0, 8.0), dpi=110)
    plot_world(result.world, ax, show_lights=False, show_labels=False, show_legend=False)
    ax.imshow(img, origin="lower", extent=reach.grid.extent(), interpolation="nearest", zorder=9)
    s = result.summary()
    missed = s["reachable_m2"] - s["covered_m2"]
    ax.set_title(
        f"{s['world']}: covered {s['covered_m2']:.1f} of {s['reachable_m2']:.1f} m² reachable "
        f"({100 * s['coverage']:.1f} %); missed (red) {missed:.2f} m²",
        fontsize=9,
    )
    return ax.figure


def write_clean(result: CleanResult, out_dir: str | os.PathLike[str]) -> dict[str, Any]:
    """Write the evaluation outputs of a run into ``out_dir``; returns the summary.

    The map file is written during the run (``run_clean(map_path=...)``); :func:`clean` does
    both.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    summary = result.summary()
    atomic_write_text(out / "node_truth.csv", node_truth_csv(result))
    save_world(result.world, out / WORLD_FILE)
    log = result.relpose_log
    if log is not None:
        log.write_csv(out / "relpose_log.csv")
    atomic_savefig(plot_lanes(result), out / "lanes.png", bbox_inches="tight")
    atomic_savefig(
        plot_nodes_vs_distance(result), out / "nodes_vs_distance.png", bbox_inches="tight"
    )
    atomic_savefig(plot_coverage(result), out / "coverage.png", bbox_inches="tight")
    atomic_write_json(out / "summary.json", summary)
    return summary


def clean(
    world: World,
    out_dir: str | os.PathLike[str],
    config: CleanConfig | None = None,
    params: ControlParams | None = None,
    progress: Callable[[Robot, Simulator], None] | None = None,
    progress_images: bool = False,
) -> dict[str, Any]:
    """Run and write everything into ``out_dir`` (the map file ``map.sqlite`` included)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    result = run_clean(
        world,
        config,
        params,
        progress=progress,
        map_path=out / MAP_FILE,
        progress_images=progress_images,
    )
    return write_clean(result, out)
