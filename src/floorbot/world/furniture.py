"""Builders for furniture as sets of boxes.

Tables, desks and chairs are legs plus a top, so the robot (8.5 cm high) can drive underneath
between the legs (Figure 2.28). Beds and sofas stand on short legs with a clearance that may or may
not admit the robot. Cabinets and shelves are solid boxes. All sizes are metres; ``yaw_rad`` turns
the piece about its centre. Dimensions are typical furniture sizes (the dissertation gives none).
"""

from __future__ import annotations

import math

from floorbot.world.model import Box, Furniture, Point2, Surface

WOOD = Surface(appearance="wood", color=0.45)
FABRIC = Surface(appearance="fabric", color=0.35)
METAL = Surface(material="chrome", appearance="metal", color=0.8)


def _local_to_world(center: Point2, yaw_rad: float, dx: float, dy: float) -> Point2:
    c, s = math.cos(yaw_rad), math.sin(yaw_rad)
    return (center[0] + c * dx - s * dy, center[1] + s * dx + c * dy)


def _legged(
    kind: str,
    center: Point2,
    size: Point2,
    yaw_rad: float,
    height_m: float,
    top_thickness_m: float,
    leg_size_m: float,
    top: Surface,
    legs: Surface,
    label: str,
    extra: tuple[Box, ...] = (),
) -> Furniture:
    hx = size[0] / 2.0 - leg_size_m / 2.0
    hy = size[1] / 2.0 - leg_size_m / 2.0
    parts = [
        Box(
            _local_to_world(center, yaw_rad, sx * hx, sy * hy),
            (leg_size_m, leg_size_m),
            yaw_rad,
            0.0,
            height_m - top_thickness_m,
            legs,
        )
        for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))
    ]
    parts.append(Box(center, size, yaw_rad, height_m - top_thickness_m, height_m, top))
    return Furniture(kind, (*parts, *extra), label)


def table(
    center: Point2,
    size: Point2 = (1.2, 0.8),
    yaw_rad: float = 0.0,
    height_m: float = 0.75,
    leg_size_m: float = 0.05,
    surface: Surface = WOOD,
    legs: Surface | None = None,
    label: str = "table",
) -> Furniture:
    """A table: four legs at the corners and a 3 cm top."""
    return _legged(
        "table", center, size, yaw_rad, height_m, 0.03, leg_size_m, surface, legs or surface, label
    )


def desk(
    center: Point2,
    size: Point2 = (1.4, 0.7),
    yaw_rad: float = 0.0,
    surface: Surface = WOOD,
    label: str = "desk",
) -> Furniture:
    """A desk: a table with a drawer block under one end (the block reaches the floor)."""
    block_w = min(0.45, size[0] * 0.35)
    block_c = _local_to_world(center, yaw_rad, size[0] / 2.0 - block_w / 2.0, 0.0)
    block = Box(block_c, (block_w, size[1] * 0.9), yaw_rad, 0.0, 0.70, surface)
    return _legged(
        "desk", center, size, yaw_rad, 0.74, 0.03, 0.05, surface, surface, label, (block,)
    )


def chair(
    center: Point2,
    yaw_rad: float = 0.0,
    seat_m: float = 0.42,
    surface: Surface = WOOD,
    label: str = "chair",
) -> Furniture:
    """A chair: four 3.5 cm legs, seat at 45 cm, backrest on the local -x side (facing +x)."""
    base = _legged(
        "chair", center, (seat_m, seat_m), yaw_rad, 0.45, 0.04, 0.035, surface, surface, label
    )
    back_c = _local_to_world(center, yaw_rad, -seat_m / 2.0 + 0.02, 0.0)
    back = Box(back_c, (0.04, seat_m), yaw_rad, 0.45, 0.90, surface)
    return Furniture("chair", (*base.parts, back), label)


def bed(
    center: Point2,
    size: Point2 = (2.0, 1.4),
    yaw_rad: float = 0.0,
    clearance_m: float = 0.12,
    surface: Surface = FABRIC,
    frame: Surface = WOOD,
    label: str = "bed",
) -> Furniture:
    """A bed on legs; with ``clearance_m`` > 0.085 m the robot fits underneath."""
    base = _legged(
        "bed", center, size, yaw_rad, clearance_m + 0.35, 0.35, 0.06, surface, frame, label
    )
    head_c = _local_to_world(center, yaw_rad, -size[0] / 2.0 + 0.03, 0.0)
    head = Box(head_c, (0.06, size[1]), yaw_rad, clearance_m, 0.95, frame)
    return Furniture("bed", (*base.parts, head), label)


def sofa(
    center: Point2,
    size: Point2 = (2.0, 0.9),
    yaw_rad: float = 0.0,
    clearance_m: float = 0.06,
    surface: Surface = FABRIC,
    label: str = "sofa",
) -> Furniture:
    """A sofa with seat, backrest (local -y side) and armrests, on short legs."""
    base = _legged(
        "sofa", center, size, yaw_rad, clearance_m + 0.38, 0.38, 0.05, surface, surface, label
    )
    back_c = _local_to_world(center, yaw_rad, 0.0, -size[1] / 2.0 + 0.1)
    back = Box(back_c, (size[0], 0.2), yaw_rad, clearance_m, 0.85, surface)
    arms = tuple(
        Box(
            _local_to_world(center, yaw_rad, sx * (size[0] / 2.0 - 0.1), 0.0),
            (0.2, size[1]),
            yaw_rad,
            clearance_m,
            0.62,
            surface,
        )
        for sx in (-1, 1)
    )
    return Furniture("sofa", (*base.parts, back, *arms), label)


def cabinet(
    center: Point2,
    size: Point2 = (0.8, 0.45),
    yaw_rad: float = 0.0,
    height_m: float = 0.9,
    surface: Surface = WOOD,
    kind: str = "cabinet",
    label: str = "",
) -> Furniture:
    """A solid box standing on the floor (cabinet, wardrobe, counter, fixture)."""
    return Furniture(kind, (Box(center, size, yaw_rad, 0.0, height_m, surface),), label or kind)


def shelf(
    center: Point2,
    size: Point2 = (0.9, 0.35),
    yaw_rad: float = 0.0,
    height_m: float = 1.9,
    boards: int = 5,
    surface: Surface = WOOD,
    label: str = "shelf",
) -> Furniture:
    """An open shelf: two side panels, a back panel and ``boards`` horizontal boards."""
    parts: list[Box] = []
    for sx in (-1, 1):
        c = _local_to_world(center, yaw_rad, sx * (size[0] / 2.0 - 0.01), 0.0)
        parts.append(Box(c, (0.02, size[1]), yaw_rad, 0.0, height_m, surface))
    back_c = _local_to_world(center, yaw_rad, 0.0, -size[1] / 2.0 + 0.005)
    parts.append(Box(back_c, (size[0], 0.01), yaw_rad, 0.0, height_m, surface))
    for i in range(boards):
        z = i * (height_m - 0.02) / max(boards - 1, 1)
        parts.append(Box(center, size, yaw_rad, z, z + 0.02, surface))
    return Furniture("shelf", tuple(parts), label)
