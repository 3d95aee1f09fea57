"""Many cleaning runs at once: joblib worker processes locally, or a dask.distributed cluster.

:func:`run_one` runs one oracle-mode ``floorbot clean`` into its directory and returns its
``summary.json``; a run that raises becomes a ``crash`` failure with its traceback beside it
(``traceback.txt``), so that a sweep never ends on one bad world. :func:`run_jobs` runs a list of
(world, seed, directory) jobs, in job order. ``floorbot bench clean`` (sweeps over worlds and
seeds) and ``floorbot rooms maps`` (the maps of Table 5.8 with node images) are built on them.
"""

from __future__ import annotations

import traceback
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from joblib import Parallel, delayed

from floorbot.atomic import atomic_write_text
from floorbot.experiments.cleaning import CleanConfig, clean
from floorbot.world.model import World
from floorbot.world.resolve import resolve_world

__all__ = ["run_jobs", "run_one"]


def run_one(
    world: str | World, seed: int, out_dir: str, max_minutes: float, images: str = "none"
) -> dict[str, Any]:
    """One oracle run of ``world`` (a WORLD argument, or a world itself) with ``seed`` into
    ``out_dir``; an exception becomes a ``crash`` failure with its traceback on disk. With
    ``images="nodes"`` the node images are rendered in this process (one worker: the sweep's
    processes are the parallelism)."""
    spec = world.name if isinstance(world, World) else world
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    try:
        config = CleanConfig(
            seed=seed,
            max_minutes=max_minutes,
            images=images,
            image_workers=1 if images != "none" else None,
        )
        resolved = world if isinstance(world, World) else resolve_world(world, seed=seed)
        summary = clean(resolved, out, config)
        summary["spec"] = spec
        summary["crashed"] = False
        return summary
    except Exception as exc:  # a crashed run is a result of the sweep, not its end
        text = traceback.format_exc()
        atomic_write_text(out / "traceback.txt", text)
        return {
            "spec": spec,
            "world": spec,
            "seed": seed,
            "crashed": True,
            "failure": {"reason": "crash", "detail": f"{type(exc).__name__}: {exc}"},
            "traceback": text,
        }


def run_jobs(
    jobs: Sequence[tuple[str | World, int, str]],
    workers: int = 1,
    scheduler: str | None = None,
    max_minutes: float = 240.0,
    images: str = "none",
) -> list[dict[str, Any]]:
    """Run every ``(world, seed, out_dir)`` job; the summaries in job order."""
    if scheduler is not None:
        from distributed import Client

        with Client(scheduler) as client:
            futures = [
                client.submit(run_one, w, s, d, max_minutes, images, pure=False) for w, s, d in jobs
            ]
            results: list[dict[str, Any]] = client.gather(futures)
        return results
    return list(
        Parallel(n_jobs=workers, backend="loky")(
            delayed(run_one)(w, s, d, max_minutes, images) for w, s, d in jobs
        )
    )
