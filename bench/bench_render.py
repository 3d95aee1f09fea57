"""Benchmark: rendering one exposed 640 x 512 fisheye camera image (issue target <= 60 ms).

The dissertation renders its simulated images offline with Blender Cycles (Section 5.3.1) and
gives no time; the 60 ms reference is this project's target for the simulator's main loop. Run
with ``floorbot bench render``. Everything runs on one core: BLAS and OpenCV thread pools are
limited to one thread, numba kernels are single-threaded and Embree is queried ray by ray.
"""

from __future__ import annotations

import cv2
import numpy as np
from threadpoolctl import threadpool_limits

from floorbot.benchmarking import BenchRow, format_table, time_call
from floorbot.camera.render import Renderer
from floorbot.world.resolve import resolve_world


def main(repeats: int = 7) -> None:
    """Time default- and high-quality renders in built-in worlds and print Markdown tables."""
    threads = cv2.getNumThreads()
    cv2.setNumThreads(1)
    try:
        with threadpool_limits(1):
            _run(repeats)
    finally:
        cv2.setNumThreads(threads)


def _run(repeats: int) -> None:
    rows = []
    stage_rows = []
    for name, lighting in (("sim2", "day"), ("sim3", "night"), ("lab", "day")):
        world = resolve_world(name)
        renderer = Renderer(world)
        pose = world.home
        renderer.render(pose, lighting=lighting)  # build model, grid, ray bundle; JIT load
        results: list[dict[str, float]] = []

        def once(renderer: Renderer = renderer, pose=pose, lighting: str = lighting) -> None:  # type: ignore[no-untyped-def]
            results.append(renderer.render(pose, lighting=lighting, seed=len(results)).timings_ms)

        stats = time_call(once, repeats=repeats, warmup=1)
        rows.append(
            BenchRow(
                f"{name} {lighting}, default quality ({renderer.scene.n_faces} faces, "
                f"{renderer.lighting(lighting).lights.count} lights)",
                stats,
                reference_ms=60.0,
                reference_label="issue target",
            )
        )
        med = {k: float(np.median([r[k] for r in results])) for k in results[0]}
        stage_rows.append(
            f"| {name} {lighting} | "
            + " | ".join(f"{med[k]:.1f}" for k in ("rays", "cast", "shade", "lens", "expose"))
            + " |"
        )
        if name == "sim3":
            renderer.render(pose, lighting=lighting, quality="high")
            high = time_call(
                lambda r=renderer, p=pose, lt=lighting: r.render(p, lighting=lt, quality="high"),
                repeats=max(3, repeats // 2),
                warmup=0,
            )
            rows.append(
                BenchRow(
                    f"{name} {lighting}, high quality (exact shadows, 2x2 rays/pixel)",
                    high,
                    reference_ms=60.0,
                    reference_label="issue target (default only)",
                )
            )
    print(format_table("Rendering a 640x512 fisheye image (Section 5.3.1)", rows))
    print()
    print("Median stage times (ms), default quality:")
    print()
    print("| world | rays | cast | shade | lens | expose |")
    print("|---|---:|---:|---:|---:|---:|")
    print("\n".join(stage_rows))
