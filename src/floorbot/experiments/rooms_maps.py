"""The maps of Chapter 5's experiments, made by the cleaning robot (``floorbot rooms maps``).

Table 5.8's composition: Sim1–Sim5 with three maps each and three real environments with 5, 8
and 3 maps, 31 maps in 8 environments. floorbot has no real apartments; three R2V plans stand in
for them, chosen by their main rooms (≥ 2 m², closets, balconies and pipe shafts not counted)
and areas (``docs/rooms.md``): Real1 ← ``02_8f_66d46d…_0001`` (kitchen, bedroom, bathroom),
Real2 ← ``07_2d_073dc2…_0001`` (kitchen, bedroom, washing room, bathroom), Real3 ←
``05_5c_c19edc…_0002`` (bedroom, kitchen). An R2V plan is furnished with the run's seed, so its
maps are different furniture and different runs in the same walls; every map of a plan has the
plan's stem as its world name, which makes it one environment for ``rooms dataset``. The
stand-ins take Table 5.8's passageway contrast and lighting of the environment they stand in for
(Real1 and Real2 low / exterior, Real3 high / exterior) instead of the R2V importer's draws from
the seed: one environment, one kind of door casing. The contrast only changes how the renderer
draws the door casings (``render.scene``), so the cleaning runs are those of the plain plans.
Ten further R2V apartments (seed 0) take no part in training or search (:data:`UNSEEN_MAPS`);
they keep the importer's draws.

Every map is an oracle ``floorbot clean`` run with ``--images nodes`` (each node's fisheye image
rendered from its true pose, as the dissertation rendered its simulated maps' images, Section
5.3.1) into ``DIR/<name>``; the directory's name is the map's name in the rooms tables. A map whose
``summary.json`` is there already is kept (a killed sweep resumes), unless ``redo``.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from floorbot.errors import InputError
from floorbot.experiments.sweep import job_world, run_jobs
from floorbot.paths import shared_path
from floorbot.world.model import CONTRASTS, LIGHTING_STYLES, World

__all__ = ["MAP_SETS", "TABLE_5_8_MAPS", "UNSEEN_MAPS", "RoomMapSpec", "make_room_maps"]


@dataclass(frozen=True)
class RoomMapSpec:
    """One map: its name (the run directory), the world argument and the run's seed; optionally
    the world's passageway contrast and lighting (Table 5.8), which replace the world's own."""

    name: str
    world: str  # a built-in name, or an R2V plan file name under the shared data directory
    seed: int
    passage_contrast: str | None = None
    lighting: str | None = None

    def __post_init__(self) -> None:
        for field, value, allowed in (
            ("passage_contrast", self.passage_contrast, CONTRASTS),
            ("lighting", self.lighting, LIGHTING_STYLES),
        ):
            if value is not None and value not in allowed:
                raise InputError(f"RoomMapSpec {self.name}", f"must be one of {allowed}", field)

    def world_spec(self) -> str:
        """The ``floorbot clean`` WORLD argument (R2V plans resolved in the shared data)."""
        if self.world.endswith(".txt"):
            return str(shared_path("data", "floorplans", "r2v", self.world))
        return self.world

    def world_fields(self) -> dict[str, str]:
        """The :class:`World` fields this map replaces (the contrast and lighting given)."""
        fields = {"passage_contrast": self.passage_contrast, "lighting": self.lighting}
        return {k: v for k, v in fields.items() if v is not None}

    def make_world(self) -> World:
        """The world the map's run cleans (:func:`~floorbot.experiments.sweep.job_world`)."""
        return job_world(self.world_spec(), self.seed, self.world_fields())


#: The R2V stand-ins for the dissertation's three real environments: (label, plan, maps,
#: Table 5.8's passageway contrast and lighting).
REAL_STAND_INS = (
    ("real1-028f", "02_8f_66d46d5307450e200418b935b868_0001.txt", 5, "low", "exterior"),
    ("real2-072d", "07_2d_073dc2a7f10de6cec5021ea53984_0001.txt", 8, "low", "exterior"),
    ("real3-055c", "05_5c_c19edc2840fa388828cda96bba10_0002.txt", 3, "high", "exterior"),
)

#: Table 5.8's 31 maps in 8 environments (training and leave-one-environment-out search).
TABLE_5_8_MAPS: tuple[RoomMapSpec, ...] = tuple(
    [RoomMapSpec(f"sim{k}-s{s}", f"sim{k}", s) for k in range(1, 6) for s in range(3)]
    + [
        RoomMapSpec(f"{label}-s{s}", plan, s, contrast, lighting)
        for label, plan, n, contrast, lighting in REAL_STAND_INS
        for s in range(n)
    ]
)

#: Ten R2V apartments that take no part in training or search (seed 0).
UNSEEN_PLANS = (
    "00_8f_7799db1fe69b0139876db7ea1819_0001.txt",
    "00_e9_f85ba733b3769c159604debc08c6_0001.txt",
    "01_2d_f600bba563e383c204012faa18de_0002.txt",
    "02_29_3b5001ebc61b1351a127520baf9b_0003.txt",
    "03_13_efeabe053162e60d5a5c75f360a4_0002.txt",
    "05_e0_054a0d27b044b5ac87e34164062e_0001.txt",
    "06_f2_15f487fb8bfe7d97f5f5806e32de_0001.txt",
    "08_4c_8c28ff354e460186a54483219616_0001.txt",
    "08_95_0e0165840673d0e6b8091ce6888e_0001.txt",
    "09_10_3909ae51705eea287de417d2ab99_0003.txt",
)
UNSEEN_MAPS: tuple[RoomMapSpec, ...] = tuple(
    RoomMapSpec(f"unseen-{plan[:5]}-s0", plan, 0) for plan in UNSEEN_PLANS
)

#: ``floorbot rooms maps --set``: which maps to make.
MAP_SETS: dict[str, tuple[RoomMapSpec, ...]] = {
    "table58": TABLE_5_8_MAPS,
    "unseen": UNSEEN_MAPS,
    "all": TABLE_5_8_MAPS + UNSEEN_MAPS,
}


def _finished(run: Path) -> dict[str, Any] | None:
    """The summary of a finished run with node images in ``run``, else None."""
    try:
        summary: dict[str, Any] = json.loads((run / "summary.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return summary if summary.get("node_images") and (run / "map.sqlite").is_file() else None


def make_room_maps(
    out_dir: str | Path,
    maps: Sequence[RoomMapSpec],
    workers: int = 1,
    scheduler: str | None = None,
    redo: bool = False,
    max_minutes: float = 240.0,
) -> list[dict[str, Any]]:
    """Make the maps ``maps`` into ``out_dir/<name>`` (finished ones kept unless ``redo``).

    Returns one record per map, in order: ``name``, ``dir``, ``made`` (run now or kept) and the
    run's summary fields ``nodes``, ``coverage``, ``failure`` (a crashed run: its traceback is in
    its directory, the other maps still run).

    Raises
    ------
    InputError
        If two maps share a name, or ``workers`` is not a positive integer.
    """
    if not (isinstance(workers, int) and workers >= 1):
        raise InputError("--workers", f"must be an integer >= 1, got {workers!r}")
    names = [m.name for m in maps]
    if len(set(names)) != len(names):
        raise InputError("maps", f"map names must be unique, got {names}")
    out = Path(out_dir)
    kept = {} if redo else {m.name: _finished(out / m.name) for m in maps}
    todo = [m for m in maps if kept.get(m.name) is None]
    results = run_jobs(
        [(m.world_spec(), m.seed, str(out / m.name)) for m in todo],
        workers,
        scheduler,
        max_minutes,
        images="nodes",
        world_fields=[m.world_fields() for m in todo],
    )
    made = {m.name: r for m, r in zip(todo, results, strict=True)}
    records = []
    for m in maps:
        summary = made.get(m.name) or kept.get(m.name) or {}
        records.append(
            {
                "name": m.name,
                "dir": str(out / m.name),
                "made": m.name in made,
                "nodes": summary.get("nodes"),
                "coverage": summary.get("coverage"),
                "failure": summary.get("failure"),
            }
        )
    return records
