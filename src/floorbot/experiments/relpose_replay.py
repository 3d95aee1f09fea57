"""Location-matched replay of a min-warping run's in-loop estimates with other front ends.

Two cleaning runs with different front ends (plain or tilt-corrected min-warping) diverge within
minutes and clean different places, so their in-loop error distributions are not comparable.
:func:`replay_pairs` takes the pairs one run actually estimated (``relpose_log.csv``: cycle, node,
true relative pose, the filter's prediction, the true tilt of both views; ``node_truth.csv``: the
node's true pose), renders both frames again (the same seeded camera, so the images are the
run's own up to the rounding of the poses in ``node_truth.csv``, 10 µm and 1 µrad: a plain replay
reproduced 174 of 175 logged estimates of level pairs and 175 of 175 tilted ones, the rest
near-ties), and estimates each pair with every given front end under the run's prediction: the
same places, the same images, only the front end differs. The current view's true pose is the
node's true pose composed with the true relative pose and distance.

:func:`tilt_comparison` applies it to the pairs with a tilted view (either view's true tilt at
least ``min_tilt_rad``) and to as many level pairs drawn at random, for the plain, the
thresholded and the always-correcting tilt-corrected front end (the question of
``--tilt-correction``, Chapter 4 in the loop).
"""

from __future__ import annotations

import csv
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.camera.unfold import Unfolder, UnfoldParams
from floorbot.errors import InputError
from floorbot.experiments.cleaning import TimedCamera
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.render.robot_camera import RenderedCamera, RobotCameraParams
from floorbot.sim.simulator import Simulator
from floorbot.vision.frontend import MinWarpingFrontEnd, PoseFrontEnd, TiltCorrectedFrontEnd
from floorbot.vision.minwarp import MinWarping, RelativePose
from floorbot.vision.minwarp_tilt import TiltCorrectedMinWarping, TiltMethod
from floorbot.world.model import World

__all__ = ["error_stats", "read_run", "replay_pairs", "tilt_comparison", "tilt_front_ends"]


def read_run(run_dir: str | os.PathLike[str]) -> tuple[list[dict[str, str]], dict[int, Pose2D]]:
    """The rows of a run's ``relpose_log.csv`` and each node's true pose (``node_truth.csv``)."""
    d = Path(run_dir)
    for name in ("relpose_log.csv", "node_truth.csv"):
        if not (d / name).is_file():
            raise InputError(str(d / name), "missing: not a min-warping run directory")
    with (d / "relpose_log.csv").open() as f:
        rows = list(csv.DictReader(f))
    with (d / "node_truth.csv").open() as f:
        nodes = {
            int(r["node"]): Pose2D(float(r["true_x"]), float(r["true_y"]), float(r["true_theta"]))
            for r in csv.DictReader(f)
        }
    return rows, nodes


def replay_pairs(
    world: World,
    rows: Sequence[Mapping[str, str]],
    nodes: Mapping[int, Pose2D],
    fronts: Mapping[str, PoseFrontEnd],
    seed: int = 0,
) -> dict[str, NDArray[np.float64]]:
    """Estimate every logged pair again with each front end under the logged prediction.

    Parameters
    ----------
    world : World
        The run's world.
    rows : sequence of mappings
        Rows of ``relpose_log.csv`` (the pairs to replay).
    nodes : mapping
        Node id -> true pose (``node_truth.csv``).
    fronts : mapping
        Name -> front end.
    seed : int
        The run's seed (the camera's noise stream, ``RobotCameraParams.seed``).

    Returns
    -------
    dict
        Name -> (N, 2) float64 absolute errors ``(orientation, bearing)`` in degrees, and
        ``"logged"`` -> the run's own errors of the same pairs.
    """
    sim = Simulator(world, seed=seed)
    camera = TimedCamera(RenderedCamera(world, RobotCameraParams(seed=seed)))
    frames: dict[int, NDArray[np.uint8]] = {}

    def frame(cycle: int, pose: Pose2D) -> NDArray[np.uint8]:
        if cycle not in frames:
            frames[cycle] = camera(pose, sim.truth.tilt(pose), cycle)
        return frames[cycle]

    def err(a: float, b: float) -> float:
        return abs(math.degrees(float(wrap_angle(a - b))))

    out: dict[str, list[tuple[float, float]]] = {k: [] for k in (*fronts, "logged")}
    for r in rows:
        node = nodes[int(r["node_id"])]
        d = float(r["distance_m"])
        alpha, psi = float(r["true_bearing_rad"]), float(r["true_orientation_rad"])
        current = Pose2D(
            node.x + d * math.cos(node.theta + alpha),
            node.y + d * math.sin(node.theta + alpha),
            float(wrap_angle(node.theta + psi)),
        )
        node_image = frame(int(r["node_cycle"]), node)
        current_image = frame(int(r["cycle"]), current)
        pred = RelativePose(
            float(r["predicted_bearing_rad"]), float(r["predicted_orientation_rad"])
        )
        for name, fe in fronts.items():
            est = fe.estimate(fe.prepare(current_image), fe.prepare(node_image), pred)
            out[name].append((err(est.orientation_rad, psi), err(est.bearing_rad, alpha)))
        out["logged"].append(
            (
                err(float(r["estimated_orientation_rad"]), psi),
                err(float(r["estimated_bearing_rad"]), alpha),
            )
        )
    return {k: np.array(v, dtype=np.float64).reshape(-1, 2) for k, v in out.items()}


def tilt_front_ends(min_tilt_rad: float) -> dict[str, PoseFrontEnd]:
    """Plain min-warping, tilt correction above ``min_tilt_rad``, and tilt correction always."""
    model = calibrated_robot_camera("half")

    def corrected() -> TiltCorrectedMinWarping:
        bilinear = Unfolder(model, UnfoldParams(interpolation="bilinear"))
        return TiltCorrectedMinWarping(MinWarping(), TiltMethod(), model, bilinear)

    return {
        "plain": MinWarpingFrontEnd(model),
        f"tilt >= {math.degrees(min_tilt_rad):.1f} deg": TiltCorrectedFrontEnd(
            corrected(), min_tilt_rad=min_tilt_rad
        ),
        "tilt always": TiltCorrectedFrontEnd(corrected()),
    }


def error_stats(errors: NDArray[np.float64]) -> dict[str, float]:
    """Median, p95 and mean of (N, 2) ``(orientation, bearing)`` errors (degrees)."""
    if len(errors) == 0:
        return {"n": 0}
    out: dict[str, float] = {"n": len(errors)}
    for j, name in enumerate(("orient", "bearing")):
        col = errors[:, j]
        out[f"{name}_median"] = float(np.median(col))
        out[f"{name}_p95"] = float(np.percentile(col, 95))
        out[f"{name}_mean"] = float(np.mean(col))
    return out


def tilt_comparison(
    world: World,
    run_dir: str | os.PathLike[str],
    rng: np.random.Generator,
    seed: int = 0,
    min_tilt_rad: float = math.radians(1.0),
    level_max_tilt_rad: float = math.radians(0.5),
    max_pairs: int | None = None,
) -> dict[str, Any]:
    """Replay a run's tilted pairs and as many random level pairs with :func:`tilt_front_ends`.

    Returns ``{"tilted": {front: stats}, "level": {front: stats}}`` (:func:`error_stats`; the
    front ``"logged"`` is the run's own estimate, which ``"plain"`` reproduces for a plain run)
    and ``"reproduced"``: the fraction of pairs whose plain replay equals the logged estimate.
    """
    rows, nodes = read_run(run_dir)
    tilt = np.array(
        [max(float(r["current_tilt_rad"]), float(r["node_tilt_rad"])) for r in rows], np.float64
    )
    tilted = np.flatnonzero(tilt >= min_tilt_rad)
    if max_pairs is not None and len(tilted) > max_pairs:
        tilted = np.sort(rng.choice(tilted, size=max_pairs, replace=False))
    level_all = np.flatnonzero(tilt < level_max_tilt_rad)
    level = np.sort(rng.choice(level_all, size=min(len(tilted), len(level_all)), replace=False))
    fronts = tilt_front_ends(min_tilt_rad)
    out: dict[str, Any] = {}
    same = total = 0
    for name, idx in (("tilted", tilted), ("level", level)):
        errs = replay_pairs(world, [rows[i] for i in idx], nodes, fronts, seed)
        out[name] = {k: error_stats(v) for k, v in errs.items()}
        if len(idx):
            same += int(np.count_nonzero(np.abs(errs["plain"] - errs["logged"]).max(axis=1) < 1e-6))
            total += len(idx)
    out["reproduced"] = same / total if total else math.nan
    return out
