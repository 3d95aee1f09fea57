"""Benchmark: room segmentation of a 3 000-node map (issue 29's performance targets).

A synthetic map of four rooms in a row (``floorbot.experiments.rooms_synthetic``; meander lanes,
nodes every 10 cm, obstacle points on the walls) with a fisheye image (640 x 512, rendered in
the map's world at 8 poses and given to the nodes in turn) and its unfolded image at every node.
Single-threaded (OpenCV, numba and BLAS on one thread), medians:

* all five edge features of the in-memory map (target <= 10 s), and split: graph, passage
  width, node images (doorway histograms), image distances;
* the same from the map file (``load_map``, PNG decoding of every image included; one repeat);
* segmentation with a trained classifier (classification + normalised cut, m = 4; target <= 2 s).

``--map RUN`` benchmarks a real map instead (a ``floorbot clean --images nodes`` run directory or
map file, e.g. Sim1's ~3 000 nodes): the features of the loaded map (images decoded when loading,
``load_map(images="eager")``, timed once) with the same split, and segmentation with the
shipped default model (``--model FILE`` for another), m = the ground truth's room count when the
run's ``node_truth.csv`` and ``world.yaml`` are beside the map, else ``--rooms``.
"""

from __future__ import annotations

import argparse
import tempfile
import time
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from floorbot.benchmarking import BenchRow, format_table, single_core, time_call
from floorbot.camera.calibration import robot_lens
from floorbot.experiments.rooms_eval import (
    TRUTH_FILE,
    WORLD_FILE,
    border_labels,
    map_path,
    read_node_truth,
    truth_rooms,
)
from floorbot.experiments.rooms_synthetic import rooms_in_a_row, synthetic_map, write_run
from floorbot.geometry import Pose2D
from floorbot.mapping import ObstacleMap, TopoMap, load_map
from floorbot.render import Renderer
from floorbot.rooms import (
    BorderClassifier,
    DoorwayParams,
    PassageWidthParams,
    build_room_graph,
    compute_edge_features,
    load_default_model,
    load_model,
    node_point_sets,
    segment_features,
)
from floorbot.rooms.features import _node_images
from floorbot.world.resolve import resolve_world


def main(repeats: int | None = None, argv: Sequence[str] | None = None) -> None:
    """Print the benchmark table (``repeats`` timed repeats, default 3)."""
    p = argparse.ArgumentParser(prog="floorbot bench rooms")
    p.add_argument("--map", help="a real map (run directory or map file) instead of the synthetic")
    p.add_argument("--model", help="model file for --map (default: the shipped default model)")
    p.add_argument("--rooms", type=int, default=5, help="m for --map without ground truth (5)")
    args = p.parse_args([] if argv is None else list(argv))
    with single_core():
        if args.map:
            _run_map(args.map, args.model, args.rooms, 3 if repeats is None else repeats)
        else:
            _run(3 if repeats is None else repeats)


def _run_map(spec: str, model_file: str | None, rooms: int, repeats: int) -> None:
    path = map_path(spec)
    t0 = time.perf_counter()
    loaded = load_map(path, images="eager")  # decoded once here, not inside the timed features
    load_ms = (time.perf_counter() - t0) * 1000
    topo, obstacles = loaded.topo, loaded.obstacles
    model = load_model(model_file) if model_file else load_default_model()
    features = compute_edge_features(topo, obstacles, model.feature_params)  # warm-up
    truth, world_file = path.parent / TRUTH_FILE, path.parent / WORLD_FILE
    if truth.is_file() and world_file.is_file():
        true_xy = read_node_truth(truth)[:, :2]
        world = resolve_world(str(world_file))
        rooms = len(np.unique(truth_rooms(world, true_xy, features.graph.edges)))
    n = topo.n_nodes
    seg = segment_features(features, rooms, model.classifier)
    rows = [
        BenchRow(
            f"features, {n} nodes, {features.graph.n_edges} edges (loaded map)",
            time_call(
                lambda: compute_edge_features(topo, obstacles, model.feature_params),
                repeats,
                warmup=0,
            ),
            reference_ms=10_000.0,
            reference_label="issue 29 target",
        ),
        *_feature_parts(topo, obstacles, repeats),
        BenchRow(
            f"segmentation, m = {rooms} (default model + normalised cut, "
            f"{int(seg.predicted_border.sum())} border edges)",
            time_call(lambda: segment_features(features, rooms, model.classifier), repeats),
            reference_ms=2_000.0,
            reference_label="issue 29 target",
        ),
    ]
    print(format_table(f"rooms: features and segmentation of {path} (one core)", rows))
    print(f"\nload_map, images eager (PNG decoding of every image, once): {load_ms:.0f} ms")
    print(f"per node (features, loaded map): {rows[0].ours.median_ms / n:.2f} ms")


def _feature_parts(topo: TopoMap, obstacles: ObstacleMap, repeats: int) -> list[BenchRow]:
    """The rows of the features' parts: graph, cleaned obstacle points, node images."""
    return [
        BenchRow("  graph (Algorithm 1)", time_call(lambda: build_room_graph(topo), repeats)),
        BenchRow(
            "  cleaned obstacle points (DBSCAN, O'_k)",
            time_call(lambda: node_point_sets(topo, obstacles, PassageWidthParams()), repeats),
        ),
        BenchRow(
            "  node images (doorway histograms, unfolded copies)",
            time_call(lambda: _node_images(topo, None, DoorwayParams(), False), repeats),
        ),
    ]


def _run(repeats: int) -> None:
    world = rooms_in_a_row((5.6, 4.6, 5.0, 5.6), depth_m=5.0, door_y_m=[1.0, 3.0, 2.0])
    renderer = Renderer(world, robot_lens("half"))
    centres = [room.shape.centroid for room in world.rooms]
    poses = [
        Pose2D(c.x + dx, c.y + dy, 0.4 * k)
        for k, (c, (dx, dy)) in enumerate(
            (c, d) for c in centres for d in ((-0.8, -0.6), (0.9, 0.7))
        )
    ]
    images = np.stack([renderer.render(p).image for p in poses])
    syn = synthetic_map(world, np.random.default_rng(0), images_for_all=images)
    topo, obstacles = syn.topo, syn.obstacles
    n = topo.n_nodes
    features = compute_edge_features(topo, obstacles)  # warm-up (numba compilation)
    rooms = truth_rooms(world, syn.true_poses[:, :2], features.graph.edges)
    border = border_labels(features.graph, rooms)
    clf = BorderClassifier().fit(features.values, border)
    n_border = int(clf.predict(features.values).sum())
    rows = [
        BenchRow(
            f"features, {n} nodes, {features.graph.n_edges} edges (in memory)",
            time_call(lambda: compute_edge_features(topo, obstacles), repeats, warmup=0),
            reference_ms=10_000.0,
            reference_label="issue 29 target",
        ),
        *_feature_parts(topo, obstacles, repeats),
        BenchRow(
            f"segmentation, m = 4 (classifier + normalised cut, {n_border} border edges)",
            time_call(lambda: segment_features(features, 4, clf), repeats),
            reference_ms=2_000.0,
            reference_label="issue 29 target",
        ),
    ]
    with tempfile.TemporaryDirectory() as tmp:
        run = write_run(syn, Path(tmp) / "run")
        t0 = time.perf_counter()
        loaded = load_map(run / "map.sqlite")
        compute_edge_features(loaded.topo, loaded.obstacles)
        from_file = (time.perf_counter() - t0) * 1000
    print(format_table("rooms: features and segmentation (one core)", rows))
    print(f"\nfrom the map file (load_map + features, PNG decoding included): {from_file:.0f} ms")
    print(f"per node (in memory): {rows[0].ours.median_ms / n:.2f} ms")


if __name__ == "__main__":
    main()
