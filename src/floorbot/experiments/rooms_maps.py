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
they keep the importer's draws. Section 5.3.4's maps take no part either
(:data:`SECTION_5_3_4_MAPS`): one new map of each of Sim1–Sim5 from another start pose ("with a
different location and initial heading"; ours: near the representative point of the living
room, the largest room without the home, heading the home's + 90°, on a 5 cm grid with 5 cm of
clearance around the body), and five maps of the built-in ``sim6``, an apartment made for the
room-segmentation challenges of Figure 5.26.

Every map is an oracle ``floorbot clean`` run with ``--images nodes`` (each node's fisheye image
rendered from its true pose, as the dissertation rendered its simulated maps' images, Section
5.3.1) into ``DIR/<name>``; the directory's name is the map's name in the rooms tables. A map whose
``summary.json`` is there already is kept (a killed sweep resumes), unless ``redo``.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from floorbot.errors import InputError
from floorbot.experiments.sweep import job_world, run_jobs
from floorbot.geometry import Pose2D
from floorbot.paths import shared_path
from floorbot.world.model import CONTRASTS, LIGHTING_STYLES, World

__all__ = [
    "MAP_SETS",
    "SECTION_5_3_4_MAPS",
    "SIM6_MAPS",
    "START_MAPS",
    "TABLE_5_8_MAPS",
    "UNSEEN_MAPS",
    "RoomMapSpec",
    "make_room_maps",
]


@dataclass(frozen=True)
class RoomMapSpec:
    """One map: its name (the run directory), the world argument and the run's seed; optionally
    the world's passageway contrast and lighting (Table 5.8), which replace the world's own, and
    a start pose (x m, y m, heading in degrees, world frame), which replaces the world's home
    (``floorbot clean --start``: the robot starts and returns there)."""

    name: str
    world: str  # a built-in name, or an R2V plan file name under the shared data directory
    seed: int
    passage_contrast: str | None = None
    lighting: str | None = None
    start: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        for field, value, allowed in (
            ("passage_contrast", self.passage_contrast, CONTRASTS),
            ("lighting", self.lighting, LIGHTING_STYLES),
        ):
            if value is not None and value not in allowed:
                raise InputError(f"RoomMapSpec {self.name}", f"must be one of {allowed}", field)
        st = self.start
        if st is not None and not (len(st) == 3 and all(math.isfinite(float(v)) for v in st)):
            raise InputError(
                f"RoomMapSpec {self.name}", f"must be three numbers, got {st!r}", "start"
            )

    def world_spec(self) -> str:
        """The ``floorbot clean`` WORLD argument (R2V plans resolved in the shared data)."""
        if self.world.endswith(".txt"):
            return str(shared_path("data", "floorplans", "r2v", self.world))
        return self.world

    def world_fields(self) -> dict[str, Any]:
        """The :class:`World` fields this map replaces (the contrast, lighting and home given)."""
        fields: dict[str, Any] = {
            "passage_contrast": self.passage_contrast,
            "lighting": self.lighting,
        }
        if self.start is not None:
            x, y, heading_deg = (float(v) for v in self.start)
            fields["home"] = Pose2D(x, y, math.radians(heading_deg))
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

#: Section 5.3.4's first experiment: one map of each of Sim1–Sim5 (seed 0) from another start
#: (x m, y m, heading deg), each to be segmented by a classifier trained without its
#: environment. The starts (``docs/rooms.md``): the living room's representative point, moved
#: onto a 5 cm grid with 5 cm of clearance around the body where furniture is (Sim3, Sim4).
START_MAPS: tuple[RoomMapSpec, ...] = tuple(
    RoomMapSpec(f"start-sim{k}", f"sim{k}", 0, start=start)
    for k, start in (
        (1, (3.10, 2.40, -90.0)),
        (2, (2.70, 2.20, 90.0)),
        (3, (2.00, 1.95, 0.0)),
        (4, (2.55, 2.00, 90.0)),
        (5, (2.50, 2.20, -90.0)),
    )
)
#: Section 5.3.4's second experiment: five maps of a new environment (the built-in ``sim6``),
#: segmented by the classifier trained on all of Table 5.8's maps.
SIM6_MAPS: tuple[RoomMapSpec, ...] = tuple(RoomMapSpec(f"sim6-s{s}", "sim6", s) for s in range(5))
SECTION_5_3_4_MAPS = START_MAPS + SIM6_MAPS

#: ``floorbot rooms maps --set``: which maps to make.
MAP_SETS: dict[str, tuple[RoomMapSpec, ...]] = {
    "table58": TABLE_5_8_MAPS,
    "unseen": UNSEEN_MAPS,
    "section534": SECTION_5_3_4_MAPS,
    "all": TABLE_5_8_MAPS + UNSEEN_MAPS + SECTION_5_3_4_MAPS,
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
