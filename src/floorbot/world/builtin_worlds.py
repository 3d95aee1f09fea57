"""Design of the built-in worlds: five apartments after Table 5.8, Lab and Office of Chapter 3.

The dissertation's Blender scenes (Section 5.3.1, reference [45]) are not reproduced here; we
designed apartments with the properties Table 5.8 lists for ``Sim1``-``Sim5`` (floor area, room
count, passageway contrast, lighting) and the features the text mentions: door frames of
0.8 m x 2.0 m (Section 5.2.2.3), fully opened doors modelled as frames only (Section 5.3.1), an
unusual wide passageway without frame or lintel (Section 5.4.1, Figure 5.28), a small table in a
corner with a narrow space behind it and a table with four chairs (Figure 2.28), carpets and door
thresholds of the heights in Table 4.1, and glass, chrome and velvet surfaces that laser ranging
misses (Section 2.3.2.3).

Of ``Sim1``-``Sim5`` only ``Sim1`` has a passageway without lintel (``sim6`` has one too). The
dissertation calls that one unusual ("unlike most passageways, [it] is wider, has no door frame,
and lacks an overhead lintel"), blames the failures it reports on passageways "dissimilar from
those found in the training data", and segments every map of ``Sim2``, ``Sim3`` and ``Sim5``
correctly (Sections 5.3.2, 5.4.1). The wide
openings of ``Sim2``-``Sim5`` (1.2-1.8 m) are therefore wide doorways with a frame and a lintel
at 2.0 m: the floor and what the robot's lasers and bumper meet are those of a passage of the
same width; only the camera sees the difference.

``lab`` and ``office`` are single rooms like those of the image databases of Section 3.2.1, each
with a free area for the 16 x 12 image grid at 0.15 m spacing.

The worlds are shipped as YAML package data (``floorbot/world/builtin/*.yaml``, read by
:mod:`floorbot.world.catalog`); this module is their source. Regenerate the files with::

    python -m floorbot.world.builtin_worlds --write

Conventions of the designs
--------------------------
* Rooms are axis-aligned polygons that tile the apartment. Interior walls (0.10 m) run on the
  shared room borders; exterior walls (0.24 m) stand outside the rooms, so a room's polygon is its
  floor up to the inner face of the exterior walls and the room areas add up to the floor area
  (walls between rooms included, as in a 3D model's floor).
* Passageway contrast (Table 5.8) is the difference between door frames and walls: the
  :func:`~floorbot.world.designer.contrast_score` of a frame against its wall is >= 0.4 for
  ``high`` (other appearance, very different color), in [0.1, 0.4) for ``medium`` and < 0.1 for
  ``low`` (same appearance and color). Passages have no frame: their ``frame`` surface equals the
  walls'.
* Lighting (Table 5.8): lamps always belong to the ``night`` set; windows contribute a ``day``
  light just inside them. In ``interior``-lit worlds the lamps are strong, belong to the day set
  too and the windows are small; in ``exterior``-lit worlds the windows are big and the lamps weak
  (night only); ``mixed`` worlds have medium windows and lamps that burn by day only in windowless
  rooms. :func:`~floorbot.world.designer.day_lamp_share` measures the outcome.
"""

from __future__ import annotations

import argparse
import math
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path

from floorbot.geometry import Pose2D
from floorbot.world import furniture as fb
from floorbot.world.designer import (
    CHROME,
    GLASS,
    HALF_PI,
    VELVET,
    Plan,
    Style,
)
from floorbot.world.io import save_world, validate_world
from floorbot.world.model import (
    Box,
    Furniture,
    Point2,
    Surface,
    World,
)

#: Lower-left corner of the free floor that ``lab`` and ``office`` are designed around, a
#: 2.25 m x 1.65 m area for the image grid of Section 3.2.1 (16 x 12 positions, 0.15 m apart;
#: the grid itself is an experiment definition, :mod:`floorbot.experiments.image_grid`).
FREE_AREA_ORIGINS: dict[str, Point2] = {"lab": (1.5, 1.0), "office": (0.8, 0.75)}


# ---------------------------------------------------------------------- styles
_PAINT = Surface(appearance="paint", color=0.85)


def _style(lighting: str, wall: Surface, frame: Surface, **kw: float | Surface) -> Style:
    """Lighting presets (see the module docstring) with per-world materials."""
    presets: dict[str, dict[str, float | bool]] = {
        "interior": {"lamp_intensity": 3.0, "lamps_by_day": True, "window_intensity_per_m2": 0.5},
        "exterior": {"lamp_intensity": 0.6, "lamps_by_day": False, "window_intensity_per_m2": 2.5},
        "mixed": {"lamp_intensity": 1.5, "lamps_by_day": False, "window_intensity_per_m2": 0.7},
    }
    params: dict = {
        "exterior": wall,
        "ceiling": Surface(appearance="ceiling", color=0.9),
        "floor": Surface(appearance="parquet", color=0.45),
        **presets[lighting],
        **kw,
    }
    return Style(wall=wall, frame=frame, **params)


# ---------------------------------------------------------------------- Sim1
def sim1() -> World:
    """Sim1 (Table 5.8): 125 m², 9 rooms, high passageway contrast, interior lighting.

    A corridor links living room, kitchen, bathroom, WC, study and a child's room; the entrance
    hall in the top-right corner opens to the corridor through a wide passageway without frame or
    lintel, with regular doorways to its left and right (Figure 5.28). The child's room has a small
    table in the top-left corner with a narrow space behind it (Figure 2.28a); the living room a
    dining table with four chairs (Figure 2.28b).
    """
    st = _style(
        "interior",
        wall=_PAINT,
        frame=Surface(appearance="wood", color=0.25),
        floor=Surface(appearance="parquet", color=0.4),
    )
    p = Plan("sim1", st, "interior", "high")
    p.room("living", "living room", (0.0, 0.0, 6.2, 4.8))
    p.room("kitchen", "kitchen", (6.2, 0.0, 9.6, 4.8))
    p.room("bedroom", "bedroom", (9.6, 0.0, 14.0, 4.8))
    p.room("corridor", "corridor", (2.6, 4.8, 11.6, 6.2))
    p.room("child", "bedroom", (0.0, 4.8, 2.6, 9.2))
    p.room("bathroom", "bathroom", (2.6, 6.2, 5.4, 9.2))
    p.room("wc", "wc", (5.4, 6.2, 6.8, 9.2))
    p.room("study", "study", (6.8, 6.2, 11.6, 9.2))
    p.room("hall", "hall", (11.6, 4.8, 14.0, 9.2))

    p.door(4.0, 4.8, "x")  # living - corridor
    p.door(6.2, 3.6, "y")  # living - kitchen
    p.door(7.0, 4.8, "x")  # kitchen - corridor
    p.door(12.6, 4.8, "x")  # hall - bedroom
    p.door(2.6, 5.5, "y")  # corridor - child
    p.door(4.6, 6.2, "x", threshold=True)  # corridor - bathroom
    p.door(6.1, 6.2, "x", threshold=True)  # corridor - wc
    p.door(8.0, 6.2, "x")  # corridor - study
    p.door(11.6, 7.0, "y")  # study - hall
    p.passage(11.6, 5.5, "y", 1.3)  # corridor - hall: wide, no frame, no lintel (Figure 5.28)

    for x in (1.5, 4.5):
        p.window(x, 0.0, "x", 1.0)
    p.window(0.0, 2.4, "y", 1.0)
    p.window(7.9, 0.0, "x", 1.0)
    p.window(11.8, 0.0, "x", 1.2)
    p.window(14.0, 3.9, "y", 1.0)
    p.window(0.0, 7.0, "y", 1.0)
    p.window(4.0, 9.2, "x", 0.6, sill_m=1.4)
    p.window(8.0, 9.2, "x", 1.0)
    p.window(10.4, 9.2, "x", 1.0)

    for xy in ((1.6, 2.4), (4.6, 2.4), (7.9, 2.4), (11.8, 2.4), (4.5, 5.5), (9.0, 5.5)):
        p.lamp(*xy)
    for xy in ((1.3, 7.0), (4.0, 7.7), (6.1, 7.7), (9.2, 7.7), (12.8, 7.0)):
        p.lamp(*xy)

    # living room: sofa corner, TV, dining table with four chairs (chrome legs)
    p.add(fb.sofa((1.5, 4.3), (2.2, 0.9), math.pi))
    p.add(
        fb.table(
            (1.5, 3.0), (1.0, 0.6), height_m=0.45, surface=GLASS, legs=CHROME, label="coffee table"
        )
    )
    p.add(fb.cabinet((4.5, 0.28), (1.6, 0.45), height_m=0.5, label="tv cabinet"))
    p.add(fb.shelf((0.18, 0.95), (0.9, 0.35), -HALF_PI))
    p.add(*_dining((4.8, 2.2), (1.4, 0.9), legs=CHROME))
    p.curtains(1.5, 0.0, "x", 1.0)
    p.carpet(0.6, 2.2, 2.4, 3.7, 0.006)
    # kitchen
    p.add(fb.cabinet((9.25, 1.55), (3.0, 0.6), HALF_PI, kind="counter"))
    p.add(fb.cabinet((7.6, 0.35), (2.6, 0.6), kind="counter"))
    p.add(fb.cabinet((9.22, 4.3), (0.6, 0.65), HALF_PI, height_m=1.8, label="fridge"))
    p.add(fb.table((7.6, 2.4), (0.8, 0.6), label="kitchen table"))
    p.add(fb.chair((6.95, 2.4), 0.0), fb.chair((8.25, 2.4), math.pi))
    # bedroom: double bed the robot fits under (0.12 m clearance), wardrobe
    p.add(fb.bed((12.95, 2.2), (2.0, 1.6), math.pi, clearance_m=0.12))
    p.add(fb.cabinet((13.72, 1.1), (0.45, 0.4), height_m=0.5, label="nightstand"))
    p.add(fb.cabinet((13.72, 3.3), (0.45, 0.4), height_m=0.5, label="nightstand"))
    p.add(
        fb.cabinet((9.95, 1.3), (2.0, 0.6), HALF_PI, height_m=2.1, kind="closet", label="wardrobe")
    )
    p.carpet(10.6, 1.2, 11.8, 3.2, 0.0044)
    # child's room: small table in the top-left corner, narrow space behind it (Figure 2.28a)
    p.add(fb.table((0.6, 8.7), (0.7, 0.5), height_m=0.7, label="small table"))
    p.add(fb.chair((0.6, 8.05), HALF_PI))
    p.add(fb.bed((0.5, 6.3), (2.0, 0.9), HALF_PI, clearance_m=0.05, label="single bed"))
    p.add(fb.shelf((2.37, 7.8), (0.9, 0.35), HALF_PI))
    # bathroom: bathtub, glass shower partition, basin
    p.add(fb.cabinet((3.5, 8.775), (1.7, 0.75), height_m=0.55, kind="bathtub"))
    p.add(
        Furniture(
            "box",
            (Box((4.45, 8.575), (1.15, 0.02), HALF_PI, 0.0, 2.0, GLASS),),
            "glass shower partition",
        )
    )
    p.add(fb.cabinet((2.85, 7.0), (0.6, 0.45), HALF_PI, height_m=0.85, kind="basin"))
    # wc
    p.add(fb.cabinet((6.1, 8.82), (0.4, 0.7), height_m=0.4, kind="toilet"))
    p.add(fb.cabinet((5.6, 7.6), (0.4, 0.3), HALF_PI, height_m=0.85, kind="basin"))
    # study
    p.add(fb.desk((9.2, 8.8), (1.6, 0.7)))
    p.add(fb.chair((9.2, 8.1), HALF_PI))
    p.add(
        fb.shelf((11.37, 7.0), (0.9, 0.35), HALF_PI), fb.shelf((11.37, 7.95), (0.9, 0.35), HALF_PI)
    )
    p.add(fb.cabinet((7.3, 8.92), (0.8, 0.45), label="cabinet"))
    p.carpet(8.4, 6.8, 10.0, 7.6, 0.005)
    # hall: coat closet and shoe cabinet
    p.add(
        fb.cabinet(
            (13.65, 8.0), (1.6, 0.6), HALF_PI, height_m=2.1, kind="closet", label="coat closet"
        )
    )
    p.add(fb.cabinet((13.75, 6.0), (0.9, 0.35), HALF_PI, height_m=1.0, label="shoe cabinet"))
    return p.build(
        Pose2D(12.6, 7.0, math.pi),
        "Sim1 after Table 5.8: 9 rooms, high-contrast dark wooden door frames on white walls, "
        "strong ceiling lamps and small windows; wide passageway without lintel between corridor "
        "and entrance hall (Section 5.4.1, Figure 5.28).",
    )


def _dining(
    center: Point2, size: Point2, legs: Surface | None = None, label: str = "dining table"
) -> list[Furniture]:
    """A table with four chairs, two on each long side (Figure 2.28b)."""
    cx, cy = center
    out = [fb.table(center, size, legs=legs, label=label)]
    dy = size[1] / 2.0 + 0.23
    for dx in (-size[0] / 4.0, size[0] / 4.0):
        out.append(fb.chair((round(cx + dx, 4), round(cy - dy, 4)), HALF_PI))
        out.append(fb.chair((round(cx + dx, 4), round(cy + dy, 4)), -HALF_PI))
    return out


# ---------------------------------------------------------------------- Sim2
def sim2() -> World:
    """Sim2 (Table 5.8): 101 m², 9 rooms, low passageway contrast, mixed lighting.

    An L-shaped hall serves living room, kitchen, two bedrooms, study, bathroom and WC; the
    kitchen opens to the living room through a wide doorway; a storage room is reached from the
    study. Door frames are wallpapered like the walls (low contrast); windowless rooms have lamps
    by day.
    """
    wall = Surface(appearance="wallpaper", color=0.65)
    st = _style(
        "mixed",
        wall=wall,
        frame=wall,
        ceiling_height_m=2.6,
        floor=Surface(appearance="laminate", color=0.5),
    )
    p = Plan("sim2", st, "mixed", "low")
    p.room("living", "living room", (0.0, 0.0, 5.4, 4.4))
    p.room("kitchen", "kitchen", (5.4, 0.0, 8.0, 4.4))
    p.room("bedroom", "bedroom", (8.0, 0.0, 12.0, 4.4))
    p.room("child", "bedroom", (0.0, 4.4, 3.6, 8.6))
    p.room("hall", "hall", (3.6, 4.4, 9.2, 5.8), (3.6, 5.8, 5.0, 8.6))
    p.room("bathroom", "bathroom", (5.0, 5.8, 7.6, 8.6))
    p.room("wc", "wc", (7.6, 5.8, 9.2, 7.2))
    p.room("storage", "storage", (7.6, 7.2, 9.2, 8.6))
    p.room("study", "study", (9.2, 4.4, 12.0, 8.6))

    p.door(5.4, 2.1, "y", 1.8)  # living - kitchen: a wide doorway with frame and lintel
    p.door(4.4, 4.4, "x")  # hall - living
    p.door(6.7, 4.4, "x")  # hall - kitchen
    p.door(8.6, 4.4, "x")  # hall - bedroom
    p.door(3.6, 5.1, "y")  # hall - child
    p.door(5.0, 7.0, "y", threshold=True)  # hall - bathroom
    p.door(8.4, 5.8, "x", threshold=True)  # hall - wc
    p.door(9.2, 5.1, "y")  # hall - study
    p.door(9.2, 7.9, "y")  # study - storage

    p.window(1.4, 0.0, "x", 1.4)
    p.window(3.8, 0.0, "x", 1.4)
    p.window(0.0, 2.2, "y", 1.4)
    p.window(6.7, 0.0, "x", 1.2)
    p.window(10.0, 0.0, "x", 1.6)
    p.window(12.0, 3.7, "y", 1.2)
    p.window(0.0, 6.5, "y", 1.4)
    p.window(1.8, 8.6, "x", 1.4)
    p.window(12.0, 6.5, "y", 1.4)
    p.window(6.3, 8.6, "x", 0.8, sill_m=1.3)

    for xy in ((1.8, 2.2), (4.0, 2.2), (6.7, 2.2), (10.0, 2.2), (1.8, 6.5), (10.6, 6.5)):
        p.lamp(*xy)
    p.lamp(6.3, 7.2)
    for xy in ((4.3, 7.2), (6.4, 5.1), (8.4, 6.5), (8.4, 7.9)):  # windowless: lit by day
        p.lamp(*xy, by_day=True)

    # living room: velvet sofa, coffee table, TV, dining table with four chairs
    p.add(fb.sofa((1.5, 3.9), (2.2, 0.9), math.pi, surface=VELVET, label="velvet sofa"))
    p.add(fb.table((1.5, 2.6), (1.0, 0.6), height_m=0.45, label="coffee table"))
    p.add(fb.cabinet((1.5, 0.28), (1.6, 0.45), height_m=0.5, label="tv cabinet"))
    p.add(*_dining((3.9, 1.6), (1.4, 0.9)))
    p.add(fb.shelf((3.2, 4.17), (0.9, 0.35), math.pi))
    p.carpet(0.6, 1.2, 2.6, 3.2, 0.0074)
    # kitchen
    p.add(fb.cabinet((6.4, 0.35), (1.9, 0.6), kind="counter"))
    p.add(fb.cabinet((7.65, 2.0), (3.0, 0.6), HALF_PI, kind="counter"))
    p.add(fb.cabinet((7.62, 3.85), (0.6, 0.65), HALF_PI, height_m=1.8, label="fridge"))
    # bedroom: bed too low for the robot (0.05 m clearance), wardrobe
    p.add(fb.bed((10.95, 2.2), (2.0, 1.6), math.pi, clearance_m=0.05))
    p.add(fb.cabinet((10.6, 4.05), (2.0, 0.6), height_m=2.1, kind="closet", label="wardrobe"))
    p.add(fb.cabinet((11.72, 1.12), (0.4, 0.45), height_m=0.5, label="nightstand"))
    p.carpet(8.6, 1.0, 9.8, 3.4, 0.0048)
    # child's room: bed the robot fits under, desk, shelf
    p.add(fb.bed((1.1, 8.1), (2.0, 0.9), 0.0, clearance_m=0.12, label="single bed"))
    p.add(fb.desk((0.4, 5.6), (1.2, 0.6), HALF_PI))
    p.add(fb.chair((1.0, 5.6), math.pi))
    p.add(fb.shelf((3.375, 7.2), (0.9, 0.35), HALF_PI))
    # hall
    p.add(
        fb.cabinet(
            (4.65, 8.0), (0.9, 0.6), HALF_PI, height_m=2.1, kind="closet", label="coat closet"
        )
    )
    p.add(fb.cabinet((3.8, 7.0), (0.8, 0.3), HALF_PI, height_m=1.0, label="shoe cabinet"))
    # bathroom: bathtub, glass shower partition, basin
    p.add(fb.cabinet((6.3, 8.175), (1.7, 0.75), height_m=0.55, kind="bathtub"))
    p.add(
        Furniture(
            "box",
            (Box((6.65, 6.35), (1.0, 0.02), HALF_PI, 0.0, 2.0, GLASS),),
            "glass shower partition",
        )
    )
    p.add(fb.cabinet((5.7, 6.08), (0.6, 0.45), height_m=0.85, kind="basin"))
    # wc
    p.add(fb.cabinet((8.4, 6.82), (0.4, 0.65), height_m=0.4, kind="toilet"))
    p.add(fb.cabinet((7.82, 6.2), (0.4, 0.3), HALF_PI, height_m=0.85, kind="basin"))
    # storage: shelves along the west wall
    p.add(fb.shelf((7.83, 7.9), (1.2, 0.35), -HALF_PI, label="storage shelf"))
    # study
    p.add(fb.desk((11.6, 6.5), (1.4, 0.7), -HALF_PI))
    p.add(fb.chair((10.85, 6.5), 0.0))
    p.add(
        fb.shelf((10.6, 8.37), (0.9, 0.35), math.pi), fb.shelf((11.5, 8.37), (0.9, 0.35), math.pi)
    )
    p.carpet(9.8, 5.5, 10.6, 7.5, 0.005)
    return p.build(
        Pose2D(6.5, 5.1, 0.0),
        "Sim2 after Table 5.8: 9 rooms, low-contrast door frames wallpapered like the walls, "
        "mixed window and lamp light; wide doorway between living room and kitchen.",
    )


# ---------------------------------------------------------------------- Sim3
def sim3() -> World:
    """Sim3 (Table 5.8): 51 m², 5 rooms, low passageway contrast, exterior lighting.

    A compact flat: living room with a wide doorway to the kitchen, bedroom, bathroom and a
    small hall. Big windows, weak lamps, frames painted like the walls.
    """
    wall = Surface(appearance="paint", color=0.8)
    st = _style("exterior", wall=wall, frame=wall, floor=Surface(appearance="tiles", color=0.55))
    p = Plan("sim3", st, "exterior", "low")
    p.room("living", "living room", (0.0, 0.0, 4.2, 4.0))
    p.room("bedroom", "bedroom", (4.2, 0.0, 8.0, 4.0))
    p.room("kitchen", "kitchen", (0.0, 4.0, 3.0, 6.6))
    p.room("hall", "hall", (3.0, 4.0, 5.4, 6.6))
    p.room("bathroom", "bathroom", (5.4, 4.0, 8.0, 6.6))

    p.door(1.4, 4.0, "x", 1.4)  # kitchen - living: a wide doorway with frame and lintel
    p.door(3.6, 4.0, "x")  # hall - living
    p.door(4.8, 4.0, "x")  # hall - bedroom
    p.door(3.0, 5.4, "y")  # hall - kitchen
    p.door(5.4, 5.4, "y", threshold=True)  # hall - bathroom

    p.window(2.1, 0.0, "x", 2.4)
    p.window(0.0, 2.0, "y", 1.6)
    p.window(6.5, 0.0, "x", 1.6)
    p.window(8.0, 3.3, "y", 1.2)
    p.window(1.5, 6.6, "x", 1.6, sill_m=1.05)
    p.window(0.0, 5.3, "y", 1.0)
    p.window(6.7, 6.6, "x", 1.0, sill_m=1.3)

    for xy in ((2.1, 2.0), (6.1, 2.0), (1.5, 5.3), (4.2, 5.3), (6.7, 5.3)):
        p.lamp(*xy)

    # living room
    p.add(fb.sofa((3.7, 1.6), (2.0, 0.9), HALF_PI))
    p.add(
        fb.table(
            (2.5, 1.6),
            (0.6, 1.0),
            height_m=0.45,
            surface=GLASS,
            legs=CHROME,
            label="glass coffee table",
        )
    )
    p.add(fb.cabinet((0.28, 1.0), (1.2, 0.45), -HALF_PI, height_m=0.5, label="tv cabinet"))
    p.add(fb.shelf((2.6, 3.77), (0.9, 0.35), math.pi))
    p.carpet(1.4, 0.8, 3.1, 2.4, 0.0055)
    # kitchen: counter under the window, small table with two chairs
    p.add(fb.cabinet((1.5, 6.25), (2.9, 0.6), kind="counter"))
    p.add(fb.table((0.35, 5.0), (0.8, 0.6), HALF_PI, legs=CHROME, label="kitchen table"))
    p.add(fb.chair((0.95, 5.0), math.pi), fb.chair((0.35, 4.35), HALF_PI))
    # hall
    p.add(fb.cabinet((4.2, 6.3), (1.2, 0.5), height_m=2.0, kind="closet", label="coat closet"))
    # bedroom: bed the robot fits under, wardrobe, desk, velvet curtains
    p.add(fb.bed((6.95, 1.8), (2.0, 1.4), math.pi, clearance_m=0.12))
    p.add(fb.cabinet((6.8, 3.65), (2.0, 0.6), height_m=2.1, kind="closet", label="wardrobe"))
    p.add(fb.desk((4.9, 0.35), (1.0, 0.6)))
    p.add(fb.chair((4.9, 0.95), -HALF_PI))
    p.curtains(6.5, 0.0, "x", 1.6)
    # bathroom
    p.add(fb.cabinet((7.6, 5.3), (1.7, 0.75), HALF_PI, height_m=0.55, kind="bathtub"))
    p.add(fb.cabinet((6.0, 6.25), (0.4, 0.65), height_m=0.4, kind="toilet"))
    p.add(fb.cabinet((6.3, 4.28), (0.6, 0.45), height_m=0.85, kind="basin"))
    return p.build(
        Pose2D(4.2, 5.0, -HALF_PI),
        "Sim3 after Table 5.8: 5 rooms, low-contrast frames painted like the walls, big windows "
        "and weak lamps; wide doorway between kitchen and living room.",
    )


# ---------------------------------------------------------------------- Sim4
def sim4() -> World:
    """Sim4 (Table 5.8): 46 m², 5 rooms, medium passageway contrast, exterior lighting.

    An L-shaped flat: living/dining room, bedroom, a hall, a small kitchen opening to the hall
    through a wide doorway, and a bathroom. Frames are a lighter paint than the walls.
    """
    wall = Surface(appearance="paint", color=0.7)
    st = _style(
        "exterior",
        wall=wall,
        frame=Surface(appearance="paint", color=0.95),
        floor=Surface(appearance="parquet", color=0.5),
        ceiling_height_m=2.55,
    )
    p = Plan("sim4", st, "exterior", "medium")
    p.room("living", "living room", (0.0, 0.0, 5.2, 3.9))
    p.room("bedroom", "bedroom", (0.0, 3.9, 3.3, 7.4))
    p.room("hall", "hall", (3.3, 3.9, 5.2, 7.4))
    p.room("kitchen", "kitchen", (5.2, 3.9, 7.8, 5.9))
    p.room("bathroom", "bathroom", (5.2, 5.9, 7.8, 7.4))

    p.door(4.25, 3.9, "x")  # hall - living
    p.door(1.4, 3.9, "x")  # living - bedroom
    p.door(3.3, 5.0, "y")  # hall - bedroom
    p.door(5.2, 4.9, "y", 1.6)  # hall - kitchen: a wide doorway with frame and lintel
    p.door(5.2, 6.65, "y", threshold=True)  # hall - bathroom

    p.window(1.6, 0.0, "x", 2.2)
    p.window(4.1, 0.0, "x", 1.6)
    p.window(0.0, 2.0, "y", 1.6)
    p.window(5.2, 2.0, "y", 1.4)
    p.window(6.5, 3.9, "x", 1.4)
    p.window(7.8, 4.9, "y", 1.2, sill_m=1.05)
    p.window(0.0, 6.0, "y", 1.2)
    p.window(6.5, 7.4, "x", 0.8, sill_m=1.3)

    for xy in ((1.6, 1.9), (3.7, 1.9), (1.65, 5.65), (4.25, 5.65), (6.5, 4.9), (6.5, 6.65)):
        p.lamp(*xy)

    # living room: sofa, coffee table, dining table with four chairs on a carpet, shelf
    p.add(fb.sofa((0.5, 1.7), (2.0, 0.9), -HALF_PI))
    p.add(fb.table((1.6, 1.7), (0.6, 1.0), height_m=0.45, label="coffee table"))
    p.add(fb.table((3.7, 1.6), (1.2, 0.8), legs=CHROME, label="dining table"))
    p.add(fb.chair((2.88, 1.6), 0.0), fb.chair((4.52, 1.6), math.pi))
    p.add(fb.chair((3.7, 2.38), -HALF_PI), fb.chair((3.7, 0.82), HALF_PI))
    p.add(fb.shelf((2.7, 3.67), (0.9, 0.35), math.pi))
    p.carpet(2.7, 0.7, 4.7, 2.5, 0.0062)
    # bedroom: bed too low for the robot, wardrobe
    p.add(fb.bed((1.7, 6.35), (2.0, 1.4), -HALF_PI, clearance_m=0.05))
    p.add(
        fb.cabinet((0.35, 4.55), (1.2, 0.6), HALF_PI, height_m=2.1, kind="closet", label="wardrobe")
    )
    p.carpet(0.9, 4.3, 2.5, 5.2, 0.0044)
    p.curtains(0.0, 6.0, "y", 1.2)
    # hall
    p.add(
        fb.cabinet(
            (3.6, 6.6), (1.2, 0.5), HALF_PI, height_m=2.0, kind="closet", label="coat closet"
        )
    )
    # kitchen
    p.add(fb.cabinet((6.75, 5.55), (2.0, 0.6), kind="counter"))
    p.add(fb.cabinet((7.45, 4.6), (1.3, 0.6), HALF_PI, kind="counter"))
    # bathroom: glass shower partition, toilet, basin
    p.add(
        Furniture(
            "box",
            (Box((6.9, 6.975), (0.75, 0.02), HALF_PI, 0.0, 2.0, GLASS),),
            "glass shower partition",
        )
    )
    p.add(fb.cabinet((5.75, 6.28), (0.4, 0.65), height_m=0.4, kind="toilet"))
    p.add(fb.cabinet((6.5, 7.175), (0.6, 0.45), height_m=0.85, kind="basin"))
    return p.build(
        Pose2D(4.25, 4.8, 0.0),
        "Sim4 after Table 5.8: 5 rooms in an L-shaped flat, medium-contrast frames (lighter "
        "paint than the walls), big windows and weak lamps; wide doorway to the kitchen.",
    )


# ---------------------------------------------------------------------- Sim5
def sim5() -> World:
    """Sim5 (Table 5.8): 79 m², 7 rooms, high passageway contrast, interior lighting.

    An L-shaped living room (lounge in the south, dining area in the north-west arm behind a glass
    partition and a sideboard) opens to the hall through a wide doorway; kitchen, bedroom,
    bathroom, WC and study lead off the hall through dark lacquered door frames.
    """
    st = _style(
        "interior",
        wall=Surface(appearance="plaster", color=0.8),
        frame=Surface(appearance="lacquer", color=0.2),
        ceiling=Surface(appearance="plaster", color=0.85),
        floor=Surface(appearance="tiles", color=0.6),
        ceiling_height_m=2.45,
    )
    p = Plan("sim5", st, "interior", "high")
    p.room("living", "living room", (0.0, 0.0, 5.0, 4.4), (0.0, 4.4, 2.8, 7.8))
    p.room("kitchen", "kitchen", (5.0, 0.0, 7.4, 4.4))
    p.room("bedroom", "bedroom", (7.4, 0.0, 10.4, 4.4))
    p.room("hall", "hall", (2.8, 4.4, 10.4, 5.8))
    p.room("bathroom", "bathroom", (2.8, 5.8, 5.6, 7.8))
    p.room("wc", "wc", (5.6, 5.8, 6.8, 7.8))
    p.room("study", "study", (6.8, 5.8, 10.4, 7.8))

    p.door(2.8, 5.1, "y", 1.2)  # living - hall: a wide doorway with frame and lintel
    p.door(5.0, 1.4, "y")  # living - kitchen
    p.door(6.0, 4.4, "x")  # hall - kitchen
    p.door(8.8, 4.4, "x")  # hall - bedroom
    p.door(3.8, 5.8, "x", threshold=True)  # hall - bathroom
    p.door(6.2, 5.8, "x", threshold=True)  # hall - wc
    p.door(7.8, 5.8, "x")  # hall - study

    p.window(1.2, 0.0, "x", 1.0)
    p.window(3.6, 0.0, "x", 1.0)
    p.window(0.0, 6.1, "y", 1.0)
    p.window(1.4, 7.8, "x", 0.9)
    p.window(6.2, 0.0, "x", 0.9)
    p.window(8.9, 0.0, "x", 1.0)
    p.window(10.4, 2.2, "y", 1.0)
    p.window(8.6, 7.8, "x", 1.0)
    p.window(10.4, 6.8, "y", 0.8)

    for xy in ((1.6, 1.8), (3.8, 2.6), (1.4, 6.3), (6.2, 2.2), (8.9, 2.2), (4.6, 5.1), (8.6, 5.1)):
        p.lamp(*xy)
    for xy in ((4.2, 6.8), (6.2, 6.8), (8.6, 6.8)):
        p.lamp(*xy)

    # living room, lounge: sofa, coffee table, sideboard dividing lounge from dining
    p.add(fb.sofa((2.4, 0.5), (2.2, 0.9), 0.0))
    p.add(fb.table((2.4, 1.7), (1.0, 0.6), height_m=0.45, label="coffee table"))
    p.add(fb.cabinet((2.4, 3.5), (1.6, 0.45), math.pi, height_m=0.8, label="sideboard"))
    p.add(fb.shelf((0.18, 2.2), (0.9, 0.35), -HALF_PI))
    p.carpet(1.3, 1.1, 3.5, 2.4, 0.0066)
    # living room, dining area: glass partition, table with four chairs (chrome legs), curtains
    p.add(
        Furniture(
            "box", (Box((0.825, 4.6), (1.55, 0.02), 0.0, 0.0, 2.0, GLASS),), "glass partition"
        )
    )
    p.add(fb.table((1.4, 6.3), (1.2, 0.8), HALF_PI, legs=CHROME, label="dining table"))
    for y in (6.0, 6.6):
        p.add(fb.chair((0.58, y), 0.0), fb.chair((2.22, y), math.pi))
    p.curtains(0.0, 6.1, "y", 1.0)
    # kitchen
    p.add(fb.cabinet((7.05, 2.0), (3.6, 0.6), HALF_PI, kind="counter"))
    p.add(fb.cabinet((5.95, 0.35), (1.7, 0.6), kind="counter"))
    p.add(fb.cabinet((5.35, 3.8), (0.6, 0.65), height_m=1.8, label="fridge"))
    # bedroom: bed the robot fits under, wardrobe, nightstands
    p.add(fb.bed((8.45, 2.0), (2.0, 1.6), 0.0, clearance_m=0.12))
    p.add(fb.cabinet((9.8, 4.05), (1.1, 0.6), height_m=2.1, kind="closet", label="wardrobe"))
    p.add(fb.cabinet((7.65, 0.95), (0.4, 0.4), height_m=0.5, label="nightstand"))
    p.add(fb.cabinet((7.65, 3.05), (0.4, 0.4), height_m=0.5, label="nightstand"))
    # hall
    p.add(fb.cabinet((9.9, 5.6), (0.8, 0.3), height_m=1.0, label="shoe cabinet"))
    # bathroom
    p.add(fb.cabinet((4.2, 7.375), (1.7, 0.75), height_m=0.55, kind="bathtub"))
    p.add(fb.cabinet((3.08, 6.4), (0.6, 0.45), HALF_PI, height_m=0.85, kind="basin"))
    p.add(fb.cabinet((5.25, 6.2), (0.6, 0.6), height_m=0.85, label="washing machine"))
    # wc
    p.add(fb.cabinet((6.2, 7.425), (0.4, 0.65), height_m=0.4, kind="toilet"))
    p.add(fb.cabinet((5.8, 6.9), (0.4, 0.3), HALF_PI, height_m=0.85, kind="basin"))
    # study
    p.add(fb.desk((9.3, 7.45), (1.6, 0.7)))
    p.add(fb.chair((9.3, 6.8), HALF_PI))
    p.add(fb.shelf((7.025, 6.9), (0.9, 0.35), -HALF_PI))
    return p.build(
        Pose2D(9.4, 5.0, math.pi),
        "Sim5 after Table 5.8: 7 rooms, high-contrast dark lacquered frames on plaster walls, "
        "strong lamps and small windows; wide doorway between hall and living room; glass "
        "partition and sideboard subdivide the living room.",
    )


# ---------------------------------------------------------------------- Figure 5.26
def sim6() -> World:
    """The additional test apartment of Section 5.3.4 (Figure 5.26), not part of Table 5.8.

    Designed, like the dissertation's, to collect room-segmentation challenges: a wide,
    non-standard passageway (2.0 m, no lintel) connects the top-left library to the living
    room; very small, tightly connected rooms in the top right (vestibule, WC, storage reached
    through the bathroom); furniture (an open shelf and a sideboard) subdividing the large living
    room on the left. Area, contrast and lighting are our choice (the dissertation gives none).
    """
    wall = Surface(appearance="paint", color=0.75)
    st = _style(
        "mixed",
        wall=wall,
        frame=Surface(appearance="paint", color=0.5),
        floor=Surface(appearance="parquet", color=0.42),
    )
    p = Plan("sim6", st, "mixed", "medium")
    p.room("living", "living room", (0.0, 0.0, 5.6, 4.2))
    p.room("library", "study", (0.0, 4.2, 4.0, 7.6))
    p.room("hall", "hall", (4.0, 4.2, 8.6, 5.4), (4.0, 5.4, 6.6, 7.6))
    p.room("kitchen", "kitchen", (5.6, 0.0, 7.6, 4.2))
    p.room("bedroom", "bedroom", (7.6, 0.0, 11.0, 4.2))
    p.room("vestibule", "hall", (6.6, 5.4, 8.6, 7.6))
    p.room("bathroom", "bathroom", (8.6, 4.2, 11.0, 5.8))
    p.room("wc", "wc", (8.6, 5.8, 9.8, 7.6))
    p.room("storage", "storage", (9.8, 5.8, 11.0, 7.6))

    p.passage(1.8, 4.2, "x", 2.0)  # living - library: wide, no lintel
    p.door(4.8, 4.2, "x")  # living - hall
    p.door(5.6, 3.0, "y")  # living - kitchen
    p.door(6.6, 4.2, "x")  # hall - kitchen
    p.door(8.1, 4.2, "x")  # hall - bedroom
    p.door(7.6, 5.4, "x")  # hall - vestibule
    p.door(8.6, 4.8, "y", threshold=True)  # hall - bathroom
    p.door(8.6, 6.7, "y", threshold=True)  # vestibule - wc
    p.door(10.4, 5.8, "x")  # bathroom - storage

    p.window(1.3, 0.0, "x", 1.6)
    p.window(4.2, 0.0, "x", 1.6)
    p.window(0.0, 2.4, "y", 1.2)
    p.window(1.2, 7.6, "x", 1.2)
    p.window(3.0, 7.6, "x", 1.0)
    p.window(6.6, 0.0, "x", 1.0)
    p.window(9.3, 0.0, "x", 1.6)
    p.window(11.0, 3.5, "y", 1.0)
    p.window(11.0, 5.0, "y", 0.6, sill_m=1.4)
    p.window(9.2, 7.6, "x", 0.5, sill_m=1.5)

    for xy in ((1.4, 2.2), (4.2, 2.2), (2.0, 5.9), (6.6, 2.1), (9.3, 2.1), (9.8, 5.0), (9.2, 6.7)):
        p.lamp(*xy)
    for xy in ((5.3, 4.8), (5.3, 6.5), (7.6, 6.5), (10.4, 6.7)):  # windowless: lit by day
        p.lamp(*xy, by_day=True)

    # living room, subdivided by an open shelf and a sideboard into lounge and dining area
    p.add(fb.shelf((2.8, 1.0), (1.8, 0.35), HALF_PI, label="room divider shelf"))
    p.add(fb.cabinet((2.8, 3.0), (1.0, 0.45), HALF_PI, height_m=0.8, label="sideboard"))
    p.add(fb.sofa((1.3, 0.5), (2.0, 0.9), 0.0))
    p.add(fb.table((1.3, 1.65), (1.0, 0.6), height_m=0.45, label="coffee table"))
    p.add(fb.cabinet((0.28, 3.3), (1.2, 0.45), -HALF_PI, height_m=0.5, label="tv cabinet"))
    p.add(*_dining((4.2, 2.0), (1.4, 0.9), legs=CHROME))
    p.curtains(0.0, 2.4, "y", 1.2)
    p.carpet(0.5, 1.1, 2.2, 2.4, 0.0052)
    # library
    for y in (5.0, 5.95, 6.9):
        p.add(fb.shelf((0.18, y), (0.9, 0.35), -HALF_PI))
    p.add(fb.desk((3.6, 6.0), (1.4, 0.7), -HALF_PI))
    p.add(fb.chair((2.9, 6.0), 0.0))
    p.carpet(1.0, 5.0, 2.4, 6.8, 0.0058)
    # kitchen
    p.add(fb.cabinet((7.25, 1.9), (3.4, 0.6), HALF_PI, kind="counter"))
    p.add(fb.cabinet((5.95, 0.38), (0.6, 0.65), height_m=1.8, label="fridge"))
    # bedroom
    p.add(fb.bed((9.95, 2.0), (2.0, 1.6), math.pi, clearance_m=0.12))
    p.add(
        fb.cabinet((7.95, 1.4), (2.0, 0.6), HALF_PI, height_m=2.1, kind="closet", label="wardrobe")
    )
    p.add(fb.cabinet((10.72, 3.1), (0.45, 0.4), height_m=0.5, label="nightstand"))
    # hall and vestibule
    p.add(
        fb.cabinet(
            (6.3, 7.0), (0.9, 0.5), HALF_PI, height_m=2.0, kind="closet", label="coat closet"
        )
    )
    p.add(fb.cabinet((7.6, 7.35), (0.8, 0.4), height_m=0.9, label="cabinet"))
    # bathroom, wc, storage
    p.add(fb.cabinet((10.1, 4.625), (1.7, 0.75), height_m=0.55, kind="bathtub"))
    p.add(fb.cabinet((10.8, 5.5), (0.4, 0.3), HALF_PI, height_m=0.85, kind="basin"))
    p.add(fb.cabinet((9.2, 7.25), (0.4, 0.65), height_m=0.4, kind="toilet"))
    p.add(fb.shelf((10.8, 6.9), (1.2, 0.35), HALF_PI, label="storage shelf"))
    return p.build(
        Pose2D(5.0, 4.8, 0.0),
        "Additional test apartment after Section 5.3.4 and Figure 5.26 (not in Table 5.8): wide "
        "passageway to the top-left library, small tightly connected rooms top right, furniture "
        "subdividing the living room.",
    )


# ---------------------------------------------------------------------- Chapter 3 rooms
def design_lab(
    name: str, scale: float, free_area_origin: Point2, interior: Sequence[Furniture] = ()
) -> World:
    """The Lab named ``name``, its floor ``scale`` times 6.0 m x 4.6 m (windows and lamps spread
    in proportion, the furniture against the walls), with ``interior`` furniture added; see
    :func:`lab`. ``free_area_origin`` is the free image-grid area's corner, for the description.
    The experiments' ablation rooms are its variants (:mod:`floorbot.experiments.ablation_worlds`).
    """
    s = scale
    w, h = 6.0 * s, 4.6 * s
    wall = Surface(appearance="paint", color=0.8)
    st = _style(
        "exterior",
        wall=wall,
        frame=wall,
        ceiling_height_m=3.0,
        floor=Surface(appearance="linoleum", color=0.35),
        ceiling=Surface(appearance="ceiling_tiles", color=0.85),
    )
    p = Plan(name, st, "exterior", "low")
    p.room("lab", "lab", (0.0, 0.0, round(w, 4), round(h, 4)))
    for x in (1.2, 3.0, 4.8):
        p.window(round(x * s, 4), 0.0, "x", 1.4, sill_m=0.9, top_m=2.4)
    for x in (1.5, 3.0, 4.5):
        for y in (1.5, 3.1):
            p.lamp(round(x * s, 4), round(y * s, 4), scale=2.0, by_day=False)
    for x in (1.1, 3.1):
        bench = (round(x * s, 4), round(h - 0.45, 4))
        p.add(fb.table(bench, (1.8, 0.8), height_m=0.9, legs=CHROME, label="lab bench"))
        p.add(fb.chair((bench[0], round(h - 1.1, 4)), HALF_PI))
    for y in (1.3, 2.3, 3.3):
        p.add(fb.shelf((round(w - 0.22, 4), round(y * s, 4)), (0.9, 0.35), HALF_PI))
    p.add(fb.desk((round(w - 1.0, 4), round(h - 0.4, 4)), (1.2, 0.7), math.pi))
    p.add(
        fb.cabinet((0.28, round(2.2 * s, 4)), (1.0, 0.45), -HALF_PI, height_m=1.0, label="cabinet")
    )
    p.add(*interior)
    o = free_area_origin
    size = "" if s == 1.0 else f" ({w:.1f} m x {h:.1f} m, {s:g} x the Lab's floor)"
    size += ", furnished" if interior else ""
    return p.build(
        Pose2D(0.6, 0.9, 0.0),
        f"Lab room of the image databases (Section 3.2.1){size}: windows along the south wall "
        f"(day set), two rows of ceiling lamps (night set); image grid 16 x 12 at 0.15 m from "
        f"({o[0]}, {o[1]}).",
    )


def lab() -> World:
    """The ``Lab`` of the image databases (Section 3.2.1): one room with windows on one side.

    Lab benches and a desk along the walls, shelves, windows along the south facade (LabD: window
    light only) and two rows of overhead fluorescent lamps (LabN). The 2.25 m x 1.65 m image grid
    fits free floor at :data:`FREE_AREA_ORIGINS` ``["lab"]``.
    """
    return design_lab("lab", 1.0, FREE_AREA_ORIGINS["lab"])


def design_office(
    name: str, scale: float, free_area_origin: Point2, interior: Sequence[Furniture] = ()
) -> World:
    """The Office named ``name``, its floor ``scale`` times 5.0 m x 4.0 m, with ``interior``
    furniture added; see :func:`office` and :func:`design_lab`."""
    s = scale
    w, h = 5.0 * s, 4.0 * s
    wall = Surface(appearance="paint", color=0.85)
    st = _style(
        "exterior",
        wall=wall,
        frame=wall,
        ceiling_height_m=2.7,
        floor=Surface(appearance="carpet_tiles", color=0.3),
    )
    p = Plan(name, st, "exterior", "low")
    p.room("office", "office", (0.0, 0.0, round(w, 4), round(h, 4)))
    p.window(round(1.4 * s, 4), round(h, 4), "x", 1.4)
    p.window(round(3.5 * s, 4), round(h, 4), "x", 1.4)
    for x in (1.5, 3.5):
        p.lamp(round(x * s, 4), round(2.0 * s, 4), scale=2.5, by_day=False)
    p.add(fb.desk((round(1.3 * s, 4), round(h - 0.45, 4)), (1.6, 0.8), math.pi))
    p.add(fb.chair((round(1.3 * s, 4), round(h - 1.15, 4)), HALF_PI))
    p.add(fb.desk((round(w - 0.45, 4), round(1.6 * s, 4)), (1.6, 0.8), HALF_PI))
    p.add(fb.chair((round(w - 1.0, 4), round(1.6 * s, 4)), 0.0))
    p.add(
        fb.shelf((0.18, round(1.0 * s, 4)), (0.9, 0.35), -HALF_PI),
        fb.shelf((0.18, round(1.95 * s, 4)), (0.9, 0.35), -HALF_PI),
    )
    p.add(fb.cabinet((round(2.9 * s, 4), 0.28), (0.8, 0.45), height_m=0.9, label="cabinet"))
    p.add(
        fb.shelf(
            (round(w - 0.4, 4), round(h - 0.25, 4)), (0.7, 0.35), math.pi, height_m=1.2, boards=3
        )
    )
    p.add(*interior)
    o = free_area_origin
    size = "" if s == 1.0 else f" ({w:.1f} m x {h:.1f} m, {s:g} x the Office's floor)"
    size += ", furnished" if interior else ""
    return p.build(
        Pose2D(round(3.6 * s, 4), round(3.0 * s, 4), -HALF_PI),
        f"Office room of the image databases (Section 3.2.1){size}: windows along the north "
        f"wall (day set), two ceiling lamps (night set); image grid 16 x 12 at 0.15 m from "
        f"({o[0]}, {o[1]}).",
    )


def office() -> World:
    """The ``Office`` of the image databases (Section 3.2.1): desks, shelves, north windows.

    The 2.25 m x 1.65 m image grid fits free floor at :data:`FREE_AREA_ORIGINS` ``["office"]``.
    """
    return design_office("office", 1.0, FREE_AREA_ORIGINS["office"])


#: The designers of the built-in worlds of this package, by name (the experiments' ablation
#: rooms are in :data:`floorbot.experiments.ablation_worlds.ABLATION_DESIGNS`).
DESIGNS: dict[str, Callable[[], World]] = {
    "sim1": sim1,
    "sim2": sim2,
    "sim3": sim3,
    "sim4": sim4,
    "sim5": sim5,
    "sim6": sim6,
    "lab": lab,
    "office": office,
}

#: Table 5.8's figures for the simulated apartments: (area m², rooms, contrast, lighting).
TABLE_5_8: dict[str, tuple[float, int, str, str]] = {
    "sim1": (125.0, 9, "high", "interior"),
    "sim2": (101.0, 9, "low", "mixed"),
    "sim3": (51.0, 5, "low", "exterior"),
    "sim4": (46.0, 5, "medium", "exterior"),
    "sim5": (79.0, 7, "high", "interior"),
}


def builtin_dir() -> Path:
    """The source directory of the packaged YAML files."""
    return Path(__file__).resolve().parent / "builtin"


def write_all(
    directory: Path | None = None, designs: Mapping[str, Callable[[], World]] | None = None
) -> list[Path]:
    """Design every world of ``designs`` (default :data:`DESIGNS`), validate it and write
    ``<name>.yaml`` atomically into ``directory`` (default :func:`builtin_dir`)."""
    out_dir = directory or builtin_dir()
    paths = []
    for name, design in (DESIGNS if designs is None else designs).items():
        world = design()
        validate_world(world, name)
        path = out_dir / f"{name}.yaml"
        save_world(world, path)
        paths.append(path)
    return paths


def main(
    argv: Sequence[str] | None = None,
    *,
    designs: Mapping[str, Callable[[], World]] | None = None,
    directory: Path | None = None,
) -> int:
    """``python -m floorbot.world.builtin_worlds [--write] [--dir DIR]``: list the designs or
    write their YAML files (``designs``, ``directory``: see :func:`write_all`)."""
    designs = DESIGNS if designs is None else designs
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="write the YAML files")
    parser.add_argument("--dir", type=Path, default=directory, help="output directory")
    args = parser.parse_args(argv)
    if not args.write:
        for name, design in designs.items():
            w = design()
            area = sum(r.shape.area for r in w.rooms)
            print(f"{name}: {area:.1f} m², {len(w.rooms)} rooms")
        return 0
    for path in write_all(args.dir, designs):
        print(path)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
