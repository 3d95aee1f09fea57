"""The built-in worlds shipped as YAML package data, and helpers describing them.

``sim1``-``sim5`` are apartments with the properties of Table 5.8; ``lab`` and ``office`` are the
rooms of the image databases (Section 3.2.1). Their design lives in
:mod:`floorbot.world.builtin_worlds`; here they are read back from
``floorbot/world/builtin/<name>.yaml`` through :mod:`importlib.resources`, so they work from an
installed wheel as well as from a checkout.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from importlib import resources

import numpy as np
import shapely
import yaml

from floorbot.body import RobotGeometry
from floorbot.errors import InputError
from floorbot.world.builtin_worlds import (
    IMAGE_GRID_ORIGINS,
    IMAGE_GRID_SHAPE,
    IMAGE_GRID_SPACING_M,
)
from floorbot.world.io import world_from_dict
from floorbot.world.model import Point2, World

_PACKAGE = "floorbot.world"
_DIR = "builtin"


def builtin_names() -> list[str]:
    """Names of the built-in worlds (lower case, sorted)."""
    folder = resources.files(_PACKAGE).joinpath(_DIR)
    return sorted(
        entry.name.removesuffix(".yaml")
        for entry in folder.iterdir()
        if entry.name.endswith(".yaml")
    )


def load_builtin(name: str) -> World:
    """Load a built-in world by name (case-insensitive).

    Raises
    ------
    InputError
        If there is no built-in world of that name.
    """
    key = name.strip().lower()
    names = builtin_names()
    if key not in names:
        raise InputError(name, f"no built-in world of this name; built-ins: {', '.join(names)}")
    resource = resources.files(_PACKAGE).joinpath(_DIR, f"{key}.yaml")
    # libyaml parses the packaged files ~25x faster than pure Python (same safe semantics)
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    data = yaml.load(resource.read_text(encoding="utf-8"), Loader=loader)
    return world_from_dict(data, f"builtin:{key}")


def floor_space_m2(world: World) -> float:
    """Floor area in m²: the rooms minus the wall footprints (furniture-covered floor included).

    This is the *area* of Table 5.8, "the total floor-space, as calculated from the 3D model"
    (Section 5.3.1), which includes space covered by furniture.
    """
    walls = [p.box.footprint() for p in world.wall_pieces if p.role in ("wall", "sill")]
    return float(world.floor_polygon.difference(shapely.union_all(walls)).area)


def rooms_area_m2(world: World) -> float:
    """Sum of the ground-truth room areas in m² (walls between rooms included)."""
    return float(sum(r.shape.area for r in world.rooms))


@dataclass(frozen=True)
class WorldSummary:
    """One row of ``floorbot world list``."""

    name: str
    floor_space_m2: float
    rooms_area_m2: float
    rooms: int
    passage_contrast: str
    lighting: str


def summarize(world: World) -> WorldSummary:
    """Area, room count, contrast and lighting of a world."""
    return WorldSummary(
        world.name,
        floor_space_m2(world),
        rooms_area_m2(world),
        len(world.rooms),
        world.passage_contrast,
        world.lighting,
    )


# ---------------------------------------------------------------------- image-database grid
def image_grid_points(origin: Point2) -> np.ndarray:
    """The 16 x 12 grid positions of Section 3.2.1 from ``origin``, (192, 2) float64.

    Column index ``i`` runs along world x (16 columns, 2.25 m), row index ``j`` along world y
    (12 rows, 1.65 m); point ``k = j * 16 + i`` is ``origin + 0.15 m * (i, j)``.
    """
    cols, rows = IMAGE_GRID_SHAPE
    ii, jj = np.meshgrid(np.arange(cols), np.arange(rows))
    offsets = np.column_stack([ii.ravel(), jj.ravel()]) * IMAGE_GRID_SPACING_M
    return np.asarray(origin, dtype=np.float64) + offsets


def image_grid_extent_m() -> tuple[float, float]:
    """Width and height of the image grid: (2.25, 1.65) m."""
    cols, rows = IMAGE_GRID_SHAPE
    return ((cols - 1) * IMAGE_GRID_SPACING_M, (rows - 1) * IMAGE_GRID_SPACING_M)


def grid_is_free(world: World, origin: Point2, clearance_m: float | None = None) -> bool:
    """Whether the robot disc fits at every grid position from ``origin`` (on the floor, no
    obstacle below robot height within ``clearance_m``, default the robot radius + 2 cm)."""
    r = RobotGeometry().radius_m + 0.02 if clearance_m is None else clearance_m
    w, h = image_grid_extent_m()
    rect = shapely.box(origin[0], origin[1], origin[0] + w, origin[1] + h).buffer(r, 8)
    return bool(world.floor_polygon.covers(rect)) and not bool(
        world.obstacle_union().intersects(rect)
    )


def image_grid_origin(world: World, step_m: float = 0.05) -> Point2:
    """Lower-left point of a free 2.25 m x 1.65 m image grid (Section 3.2.1) in ``world``.

    For ``lab`` and ``office`` this is the designed origin
    (:data:`~floorbot.world.builtin_worlds.IMAGE_GRID_ORIGINS`) if it is free in ``world``;
    otherwise (and for any other world) the free origin on a ``step_m`` lattice closest to the
    floor's centroid, so the result is deterministic.

    Raises
    ------
    InputError
        If no free placement exists.
    """
    designed = IMAGE_GRID_ORIGINS.get(world.name)
    if designed is not None and grid_is_free(world, designed):
        return designed
    w, h = image_grid_extent_m()
    clearance = RobotGeometry().radius_m + 0.02
    # configuration space of the robot centre; a grid fits where its rectangle lies inside it
    free = world.floor_polygon.buffer(-clearance).difference(
        world.obstacle_union().buffer(clearance)
    )
    x0, y0, x1, y1 = world.floor_polygon.bounds
    c = world.floor_polygon.centroid
    xs = np.arange(math.floor(x0 / step_m) * step_m, x1 - w + 1e-9, step_m)
    ys = np.arange(math.floor(y0 / step_m) * step_m, y1 - h + 1e-9, step_m)
    gx, gy = (a.ravel() for a in np.meshgrid(xs, ys))
    boxes = shapely.box(gx, gy, gx + w, gy + h)
    shapely.prepare(free)
    inside = shapely.contains(free, boxes)
    cand = [
        (round(float(x), 6), round(float(y), 6))
        for x, y in zip(gx[inside], gy[inside], strict=False)
    ]
    cand.sort(key=lambda o: (math.hypot(o[0] + w / 2 - c.x, o[1] + h / 2 - c.y), o))
    for origin in cand:  # confirm with the exact disc test (the buffers are polygonal)
        if grid_is_free(world, origin):
            return origin
    raise InputError(world.name, f"no free {w:.2f} m x {h:.2f} m area for the image grid")
