"""Many cleaning runs at once: joblib worker processes locally, or a dask.distributed cluster.

:func:`run_one` runs one oracle-mode ``floorbot clean`` into its directory and returns its
``summary.json``; a run that raises becomes a ``crash`` failure with its traceback beside it
(``traceback.txt``), so that a sweep never ends on one bad world. :func:`run_jobs` runs a list of
(world, seed, directory) jobs, in job order. ``floorbot bench clean`` (sweeps over worlds and
seeds) and ``floorbot rooms maps`` (the maps of Table 5.8 with node images) are built on them.
"""

from __future__ import annotations

import dataclasses
import traceback
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from joblib import Parallel, delayed

from floorbot.atomic import atomic_write_text
from floorbot.errors import InputError
from floorbot.experiments.cleaning import CleanConfig, clean
from floorbot.world.model import World
from floorbot.world.resolve import resolve_world

__all__ = ["job_world", "run_jobs", "run_one"]


def job_world(world: str, seed: int, fields: Mapping[str, Any] | None = None) -> World:
    """The world a job cleans: the WORLD argument resolved with the run's seed (which furnishes
    imported plans), with the :class:`World` fields ``fields`` replaced (e.g. Table 5.8's
    passageway contrast for a stand-in flat)."""
    resolved = resolve_world(world, seed=seed)
    return dataclasses.replace(resolved, **fields) if fields else resolved


def run_one(
    world: str,
    seed: int,
    out_dir: str,
    max_minutes: float,
    images: str = "none",
    world_fields: Mapping[str, Any] | None = None,
) -> dict[str, Any]:
    """One oracle run of ``world`` (with ``world_fields`` replaced, :func:`job_world`) with
    ``seed`` into ``out_dir``; an exception, also while the world is resolved, becomes a
    ``crash`` failure with its traceback on disk. With ``images="nodes"`` the node images are
    rendered in this process (one worker: the sweep's processes are the parallelism)."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    try:
        config = CleanConfig(
            seed=seed,
            max_minutes=max_minutes,
            images=images,
            image_workers=1 if images != "none" else None,
        )
        summary = clean(job_world(world, seed, world_fields), out, config)
        summary["spec"] = world
        summary["crashed"] = False
        return summary
    except Exception as exc:  # a crashed run is a result of the sweep, not its end
        text = traceback.format_exc()
        atomic_write_text(out / "traceback.txt", text)
        return {
            "spec": world,
            "world": world,
            "seed": seed,
            "crashed": True,
            "failure": {"reason": "crash", "detail": f"{type(exc).__name__}: {exc}"},
            "traceback": text,
        }


def run_jobs(
    jobs: Sequence[tuple[str, int, str]],
    workers: int = 1,
    scheduler: str | None = None,
    max_minutes: float = 240.0,
    images: str = "none",
    world_fields: Sequence[Mapping[str, Any] | None] | None = None,
) -> list[dict[str, Any]]:
    """Run every ``(world, seed, out_dir)`` job (job i with ``world_fields[i]`` replaced in its
    world, :func:`job_world`); the summaries in job order."""
    fields = list(world_fields) if world_fields is not None else [None] * len(jobs)
    if len(fields) != len(jobs):
        raise InputError("run_jobs", f"{len(jobs)} jobs but {len(fields)} entries", "world_fields")
    if scheduler is not None:
        from distributed import Client

        with Client(scheduler) as client:
            futures = [
                client.submit(run_one, w, s, d, max_minutes, images, f, pure=False)
                for (w, s, d), f in zip(jobs, fields, strict=True)
            ]
            results: list[dict[str, Any]] = client.gather(futures)
        return results
    return list(
        Parallel(n_jobs=workers, backend="loky")(
            delayed(run_one)(w, s, d, max_minutes, images, f)
            for (w, s, d), f in zip(jobs, fields, strict=True)
        )
    )
