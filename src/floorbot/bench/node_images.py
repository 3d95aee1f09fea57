"""``floorbot bench node_images``: rendering a cleaning run's node images (Section 5.3.1).

``floorbot bench node_images [--worlds W ...] [--workers N] [--seed S]`` cleans each world in
oracle mode without images (seed ``S``, as ``floorbot clean``), then renders the fisheye and
unfolded image of every node from its true pose as ``floorbot clean --images nodes`` does
(:func:`floorbot.experiments.node_images.render_node_images`): first ``repeats`` nodes (default
15, spread over the run) in this process, one core, for the time per image (render and unfold),
then all nodes in ``N`` joblib processes (default 2) for the wall time, beside ``N_nodes x
median / N`` (perfect scaling, no start-up). The dissertation rendered its maps offline with
Blender Cycles and gives no time; the reference per image is the renderer's 60 ms target
(``floorbot bench render``). On a shared machine the wall times grow with the other load.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence

import numpy as np

from floorbot.benchmarking import BenchRow, TimingStats, format_table, single_core
from floorbot.experiments.cleaning import (
    CleanConfig,
    run_clean,
    true_node_poses,
    true_wheel_heights,
)
from floorbot.experiments.node_images import NodeImageParams, render_node_images
from floorbot.world.resolve import resolve_world

#: The renderer's target per 640 x 512 image (``floorbot.bench.render``).
RENDER_TARGET_MS = 60.0


def _stats(samples_s: Sequence[float]) -> TimingStats:
    ms = 1e3 * np.asarray(samples_s, dtype=np.float64)
    return TimingStats(
        median_ms=float(np.median(ms)),
        p95_ms=float(np.percentile(ms, 95)),
        min_ms=float(ms.min()),
        repeats=len(ms),
    )


def bench_world(spec: str, seed: int, sample: int, workers: int) -> tuple[list[BenchRow], str]:
    """Clean ``spec``, then time its node images: rows for the table and a summary line."""
    world = resolve_world(spec, seed=seed)
    t0 = time.perf_counter()
    result = run_clean(world, CleanConfig(seed=seed))
    run_s = time.perf_counter() - t0
    topo, sim = result.robot.topo, result.sim
    true = true_node_poses(topo, sim)
    heights = true_wheel_heights(sim, true)
    n = topo.n_nodes
    ids = np.arange(n)
    pick = np.unique(np.linspace(0, n - 1, min(sample, n)).round().astype(np.int64))
    # one node per chunk in this process; the first image builds the renderer (warm-up)
    order = np.concatenate([pick[:1], pick])
    one: list[float] = []
    with single_core():
        images = render_node_images(
            world,
            ids[order],
            true[order],
            heights[order],
            seed=seed,
            params=NodeImageParams(chunk_nodes=1),
            workers=1,
        )
        t = time.perf_counter()
        for k, _ in enumerate(images):
            now = time.perf_counter()
            if k:
                one.append(now - t)
            t = now
    t = time.perf_counter()
    rendered = [
        im.render_s
        for im in render_node_images(world, ids, true, heights, seed=seed, workers=workers)
    ]
    wall = time.perf_counter() - t
    per = _stats(one)
    rows = [
        BenchRow(
            f"{world.name}: one node image, render + unfold (1 core)",
            per,
            RENDER_TARGET_MS,
            "renderer target (bench render)",
        ),
        BenchRow(
            f"{world.name}: render only, inside {workers} workers",
            _stats(rendered),
            RENDER_TARGET_MS,
            "renderer target (bench render)",
        ),
    ]
    ideal = n * per.median_ms / 1e3 / workers
    line = (
        f"{world.name} seed {seed}: {n} nodes (run {run_s:.0f} s wall); all node images with "
        f"{workers} workers {wall:.1f} s wall ({1e3 * wall / max(n, 1):.0f} ms per node), "
        f"perfect scaling of the 1-core median {ideal:.1f} s"
    )
    return rows, line


def main(repeats: int | None = None, argv: Sequence[str] | None = None) -> None:
    """Time node-image rendering for each world and print a Markdown table."""
    p = argparse.ArgumentParser(prog="floorbot bench node_images")
    p.add_argument("--worlds", nargs="+", default=["office", "sim3"])
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(list(argv or []))
    sample = 15 if repeats is None else repeats
    rows: list[BenchRow] = []
    lines = []
    for spec in args.worlds:
        r, line = bench_world(spec, args.seed, sample, args.workers)
        rows.extend(r)
        lines.append(line)
        print(line, flush=True)
    print(format_table("Node images rendered from true poses (Section 5.3.1)", rows))
    print("\n".join(lines))


if __name__ == "__main__":
    import sys

    main(argv=sys.argv[1:])
