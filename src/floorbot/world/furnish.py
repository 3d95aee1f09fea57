"""Seeded furniture generator for imported floor plans.

The dissertation's test flats (Section 5.2, Figure 5.9) are furnished homes: beds, sofas, tables
with chairs the robot drives under (Figure 2.28), shelves and cabinets. Imported plans
(:mod:`floorbot.world.r2v`) have only fixtures, so :func:`furnish` adds movable furniture per room
label, drawn from a ``numpy.random.Generator``:

* ``bedroom``: a bed (double if the room has at least ``double_bed_min_area_m2``) with its
  headboard against a wall and a nightstand beside the head (if that does not fit: the bed
  alone, then the bed with its long side against a wall); with ``desk_probability`` a desk with
  a chair; with ``shelf_probability`` a shelf;
* ``living_room``: a sofa against a wall; with ``table_probability`` a table with chairs; with
  ``shelf_probability`` a shelf;
* ``dining_room``: a table with chairs; ``kitchen`` rooms of at least ``kitchen_table_min_area_m2``
  get one with ``table_probability`` (Japanese "LDK" kitchens are often the dining room).

Constraints on every piece (our choices; the dissertation gives none): its footprint lies inside
its room and overlaps neither walls, fixtures nor other furniture (footprints of
``World.obstacles(0, 2.5)``); it keeps out of a ``door_clearance_m`` (0.6 m) zone on both sides of
every opening; the room keeps at least ``1 - max_cover_fraction`` (50 %) of its floor free at
robot height; and every room the robot disc (0.173 m) could reach from home before furnishing
stays reachable. A table group is "open" with ``open_table_probability``: one chair per long side,
leaving the robot room to drive under the table between the chairs (Figure 2.28); otherwise chairs
are packed along the long sides and at the ends. Candidates violating a constraint are redrawn up
to ``tries_per_piece`` times, then the piece is skipped.
"""

from __future__ import annotations

import dataclasses
import itertools
import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.base import BaseGeometry

from floorbot.body import RobotGeometry
from floorbot.world.furniture import bed, cabinet, chair, desk, shelf, sofa, table
from floorbot.world.model import Furniture, Room, World

_Maker = Callable[[tuple[float, float], float], list[Furniture]]


@dataclass(frozen=True)
class FurnishParams:
    """Parameters of :func:`furnish` (our choices; sizes are typical furniture dimensions).

    Attributes
    ----------
    door_clearance_m : float
        Depth of the keep-free zone on each side of every opening.
    wall_gap_m : float
        Gap between a wall face and furniture standing against it.
    max_cover_fraction : float
        Largest share of a room's floor that obstacles at robot height may cover.
    robot_radius_m, robot_height_m : float
        The robot disc (Section 2.2) used for the reachability check.
    home_clearance_m : float
        No furniture (at any height) within this distance of the robot disc at home.
    tries_per_piece : int
        Candidates fully checked per piece before giving up on it.
    scan_step_m : float
        Spacing of the candidate positions along the walls.
    double_bed_min_area_m2 : float
        Bedrooms at least this large get a double bed (2.0 x 1.4 m), others a single (2.0 x 0.9 m).
    desk_probability, shelf_probability, table_probability : float
        Probabilities of the optional pieces.
    kitchen_table_min_area_m2 : float
        Kitchens at least this large may get a dining table.
    open_table_probability : float
        Probability that a table group leaves space to drive under the table (Figure 2.28).
    """

    door_clearance_m: float = 0.6
    wall_gap_m: float = 0.02
    max_cover_fraction: float = 0.5
    robot_radius_m: float = RobotGeometry().radius_m
    robot_height_m: float = RobotGeometry().height_m
    home_clearance_m: float = 0.3
    tries_per_piece: int = 30
    scan_step_m: float = 0.1
    double_bed_min_area_m2: float = 9.0
    desk_probability: float = 0.5
    shelf_probability: float = 0.6
    table_probability: float = 0.7
    kitchen_table_min_area_m2: float = 7.0
    open_table_probability: float = 0.5


class _State:
    """Occupancy bookkeeping shared by all placements in one world."""

    def __init__(self, world: World, params: FurnishParams) -> None:
        self.params = params
        self.world = world
        static = [o.polygon for o in world.obstacles(0.0, world.ceiling_height_m)]
        self.static_tree = shapely.STRtree(static)
        self.placed: list[BaseGeometry] = []
        self.rejections: dict[str, int] = {}
        zones = [
            LineString([o.start, o.end]).buffer(params.door_clearance_m, cap_style="flat")
            for o in world.openings
            if o.width_m > 1e-6
        ]
        self.door_zone = shapely.union_all(zones) if zones else Polygon()
        shapely.prepare(self.door_zone)
        self.wall_inset_m = max((w.thickness_m for w in world.walls), default=0.1) / 2.0
        low = world.obstacle_union(0.0, params.robot_height_m)
        floor = world.floor_polygon
        free = floor.difference(low.buffer(params.robot_radius_m, 8))
        self.home = Point(world.home.x, world.home.y)
        # nothing stands over the home pose (the charging station), at any height
        self.home_zone = self.home.buffer(params.robot_radius_m + params.home_clearance_m, 16)
        self.free = self._component(free)
        self.rooms = list(world.rooms)
        self.reached = [self._reaches(self.free, r) for r in self.rooms]
        self.cover = [float(r.shape.intersection(low).area) for r in self.rooms]
        self.room_zone = [r.shape.buffer(1e-6) for r in self.rooms]
        for z in self.room_zone:
            shapely.prepare(z)

    def _component(self, free: BaseGeometry) -> BaseGeometry:
        for part in shapely.get_parts(free):
            if part.covers(self.home):
                return part
        return Polygon()

    @staticmethod
    def _reaches(free: BaseGeometry, room: Room) -> bool:
        return bool(free.intersects(room.shape) and free.intersection(room.shape).area > 1e-3)

    def _reject(self, reason: str) -> bool:
        self.rejections[reason] = self.rejections.get(reason, 0) + 1
        return False

    def try_place(self, room_index: int, group: list[Furniture]) -> bool:
        """Accept ``group`` if it satisfies every constraint; then record it."""
        room = self.rooms[room_index]
        corners = np.concatenate([p.corners() for f in group for p in f.parts])
        full = shapely.convex_hull(shapely.multipoints(corners))
        if not self.room_zone[room_index].contains(full):
            return self._reject("outside room")
        if self.door_zone.intersects(full) or self.home_zone.intersects(full):
            return self._reject("door or home zone")
        if len(self.static_tree.query(full, predicate="intersects")):
            return self._reject("walls or fixtures")
        if any(full.intersects(p) for p in self.placed):
            return self._reject("other furniture")
        low_parts = [
            p.footprint() for f in group for p in f.parts if p.z_min_m < self.params.robot_height_m
        ]
        low = shapely.union_all(low_parts) if low_parts else Polygon()
        cover = self.cover[room_index] + float(low.area)
        if cover > self.params.max_cover_fraction * room.shape.area:
            return self._reject("floor cover")
        if not low.is_empty:
            free = self._component(self.free.difference(low.buffer(self.params.robot_radius_m, 8)))
            if free.is_empty:
                return self._reject("reachability")
            for r, was in zip(self.rooms, self.reached, strict=True):
                if was and not self._reaches(free, r):
                    return self._reject("reachability")
            self.free = free
        self.cover[room_index] = cover
        self.placed.append(full)
        return True


def furnish(
    world: World, rng: np.random.Generator, params: FurnishParams = FurnishParams()
) -> World:
    """A copy of ``world`` with seeded furniture added per room label.

    Parameters
    ----------
    world : World
        A world with labelled rooms, openings and a free home pose (e.g. from
        :func:`~floorbot.world.r2v.import_r2v`).
    rng : numpy.random.Generator
        Source of every random choice (same generator state, same furniture).
    params : FurnishParams
        Probabilities, sizes and constraints; see the module docstring.

    Returns
    -------
    World
        The input world with the new pieces appended to ``furniture``; home, walls and rooms are
        unchanged and the home pose stays free.
    """
    state = _State(world, params)
    new: list[Furniture] = []
    order = sorted(range(len(world.rooms)), key=lambda i: world.rooms[i].name)
    for i in order:
        room = world.rooms[i]
        area = room.shape.area
        label = room.label
        if label == "bedroom":
            new += _bedroom(state, i, area, rng, params)
        elif label == "living_room":
            new += _place_wall_piece(state, i, rng, *_sofa_recipe(rng))
            if rng.random() < params.table_probability:
                new += _place_table(state, i, rng, params)
            if rng.random() < params.shelf_probability:
                new += _place_wall_piece(state, i, rng, *_shelf_recipe(rng))
        elif label == "dining_room" or (
            label == "kitchen"
            and area >= params.kitchen_table_min_area_m2
            and rng.random() < params.table_probability
        ):
            new += _place_table(state, i, rng, params)
    return dataclasses.replace(world, furniture=(*world.furniture, *new))


# ---------------------------------------------------------------------- recipes
def _yaw_back_minus_y(normal_rad: float) -> float:
    """Yaw of a piece whose back is its local -y side, facing along ``normal_rad``."""
    return _r(normal_rad - math.pi / 2.0)


def _r(x: float) -> float:
    return round(float(x), 6)


def _pt(p: tuple[float, float]) -> tuple[float, float]:
    return (_r(p[0]), _r(p[1]))


def _sofa_recipe(rng: np.random.Generator) -> tuple[float, float, _Maker]:
    length = float(rng.choice([1.6, 1.8, 2.0]))

    def make(c: tuple[float, float], n: float) -> list[Furniture]:
        return [sofa(_pt(c), (length, 0.9), _yaw_back_minus_y(n))]

    return length, 0.9, make


def _shelf_recipe(rng: np.random.Generator) -> tuple[float, float, _Maker]:
    length = float(rng.choice([0.6, 0.8, 1.0]))

    def make(c: tuple[float, float], n: float) -> list[Furniture]:
        return [shelf(_pt(c), (length, 0.35), _yaw_back_minus_y(n))]

    return length, 0.35, make


def _bedroom(
    state: _State, i: int, area: float, rng: np.random.Generator, params: FurnishParams
) -> list[Furniture]:
    width = 1.4 if area >= params.double_bed_min_area_m2 else 0.9
    out: list[Furniture] = []
    side = 1.0 if rng.random() < 0.5 else -1.0

    def make_bed_alone(c: tuple[float, float], n: float) -> list[Furniture]:
        return [bed(_pt(c), (2.0, width), _r(n))]

    def make_bed(c: tuple[float, float], n: float) -> list[Furniture]:
        # headboard (local -x) against the wall: local +x along the inward normal
        bed_f = bed(_pt(c), (2.0, width), _r(n))
        # nightstand beside the head, against the same wall
        ux, uy = math.cos(n), math.sin(n)
        tx, ty = -uy * side, ux * side
        off_t = width / 2.0 + 0.05 + 0.225
        off_n = -1.0 + 0.2  # the head end of the bed is 1.0 m behind its centre
        ns_c = (c[0] + tx * off_t + ux * off_n, c[1] + ty * off_t + uy * off_n)
        ns = cabinet(_pt(ns_c), (0.45, 0.40), _yaw_back_minus_y(n), 0.55, label="nightstand")
        return [bed_f, ns]

    # the bed's extent along the wall includes the nightstand; depth is the bed's length
    along = width + 2.0 * (0.05 + 0.45)
    placed = _place_wall_piece(state, i, rng, along, 2.0, make_bed)
    if not placed:  # no room for the nightstand: the bed alone
        placed = _place_wall_piece(state, i, rng, width + 0.1, 2.0, make_bed_alone)
    if not placed:  # long side against the wall

        def make_bed_side(c: tuple[float, float], n: float) -> list[Furniture]:
            return [bed(_pt(c), (2.0, width), _yaw_back_minus_y(n))]

        placed = _place_wall_piece(state, i, rng, 2.0, width, make_bed_side)
    out += placed
    if rng.random() < params.desk_probability:

        def make_desk(c: tuple[float, float], n: float) -> list[Furniture]:
            d = desk(_pt(c), (1.2, 0.6), _yaw_back_minus_y(n))
            cc = (c[0] + math.cos(n) * 0.45, c[1] + math.sin(n) * 0.45)
            return [d, chair(_pt(cc), _r(n + math.pi))]

        out += _place_wall_piece(state, i, rng, 1.2, 1.2, make_desk, depth_center=0.3)
    if rng.random() < params.shelf_probability:
        out += _place_wall_piece(state, i, rng, *_shelf_recipe(rng))
    return out


def _room_edges(room: Room, min_len: float) -> list[tuple[np.ndarray, np.ndarray, float]]:
    """Edges (start, unit direction, length) of the room ring with the interior on the left."""
    # merge collinear edges (the ring has a vertex at every wall junction and door end)
    ring = room.shape.simplify(0.005).exterior
    pts = np.asarray(ring.coords)
    if not ring.is_ccw:
        pts = pts[::-1]
    out = []
    for a, b in itertools.pairwise(pts):
        d = b - a
        length = float(np.hypot(*d))
        if length >= min_len:
            out.append((a, d / length, length))
    return out


def _place_wall_piece(
    state: _State,
    i: int,
    rng: np.random.Generator,
    along_m: float,
    depth_m: float,
    make: _Maker,
    depth_center: float | None = None,
) -> list[Furniture]:
    """Place a piece with its back to a wall of room ``i``; ``[]`` if no candidate fits.

    ``make(center, normal_rad)`` builds the pieces for a centre at ``depth_center`` (default half
    the depth) in front of the wall face, ``normal_rad`` pointing into the room; the pieces must
    fit in the ``along_m`` x ``depth_m`` rectangle in front of the wall. Candidate centres every
    ``scan_step_m`` along every long-enough room edge are screened with that rectangle (room,
    openings, home, walls, fixtures, furniture); up to ``tries_per_piece`` of the survivors, in
    random order, get the full check.
    """
    room = state.rooms[i]
    edges = _room_edges(room, along_m + 0.1)
    if not edges:
        return []
    dc = depth_m / 2.0 if depth_center is None else depth_center
    off = state.wall_inset_m + state.params.wall_gap_m
    step = state.params.scan_step_m
    centres, normals, rects = [], [], []
    for a, u, length in edges:
        n = np.array([-u[1], u[0]])
        s_vals = np.arange(along_m / 2.0, length - along_m / 2.0 + 1e-9, step)
        for s_ in s_vals:
            base = a + u * s_
            c = base + n * (off + dc)
            p0 = base + n * off
            p1 = base + n * (off + depth_m)
            h = u * along_m / 2.0
            rects.append([p0 - h, p0 + h, p1 + h, p1 - h])
            centres.append(c)
            normals.append(math.atan2(n[1], n[0]))
    if not rects:
        return []
    polys = shapely.polygons(np.asarray(rects))
    ok = shapely.contains(state.room_zone[i], polys)
    ok &= ~shapely.intersects(state.door_zone, polys) & ~shapely.intersects(state.home_zone, polys)
    hit = state.static_tree.query(polys, predicate="intersects")
    ok[np.unique(hit[0])] = False
    for placed in state.placed:
        ok &= ~shapely.intersects(placed, polys)
    cand = np.nonzero(ok)[0]
    rng.shuffle(cand)
    for k in cand[: state.params.tries_per_piece]:
        group = make((float(centres[k][0]), float(centres[k][1])), normals[k])
        if state.try_place(i, group):
            return group
    return []


def _table_group(
    center: tuple[float, float], yaw: float, length: float, open_: bool
) -> list[Furniture]:
    depth = 0.8
    c, s = math.cos(yaw), math.sin(yaw)

    def at(dx: float, dy: float) -> tuple[float, float]:
        return _pt((center[0] + c * dx - s * dy, center[1] + s * dx + c * dy))

    group = [table(_pt(center), (length, depth), _r(yaw))]
    if open_:
        xs = [length / 2.0 - 0.3]
        seats = [(xs[0], -1.0), (-xs[0], 1.0)]
    else:
        n = max(1, int(length // 0.55))
        xs = [(k - (n - 1) / 2.0) * 0.55 for k in range(n)]
        seats = [(x, sy) for x in xs for sy in (-1.0, 1.0)]
    for x, sy in seats:
        # chair faces the table (local +x towards it), pulled out to 0.1 m under the edge
        pos = at(x, sy * (depth / 2.0 + 0.11))
        group.append(chair(pos, _r(yaw + (math.pi / 2.0 if sy < 0 else -math.pi / 2.0))))
    if not open_:
        for sx in (-1.0, 1.0):
            pos = at(sx * (length / 2.0 + 0.11), 0.0)
            group.append(chair(pos, _r(yaw + (0.0 if sx < 0 else math.pi))))
    return group


def _place_table(
    state: _State, i: int, rng: np.random.Generator, params: FurnishParams
) -> list[Furniture]:
    room = state.rooms[i]
    length = float(rng.choice([1.2, 1.4, 1.6]))
    open_ = bool(rng.random() < params.open_table_probability)
    edges = _room_edges(room, 0.0)
    main = max(edges, key=lambda e: e[2])[1] if edges else np.array([1.0, 0.0])
    yaw0 = math.atan2(main[1], main[0])
    x0, y0, x1, y1 = room.shape.bounds
    for _ in range(params.tries_per_piece):
        cx, cy = rng.uniform(x0, x1), rng.uniform(y0, y1)
        yaw = yaw0 + (math.pi / 2.0 if rng.random() < 0.5 else 0.0)
        group = _table_group((float(cx), float(cy)), yaw, length, open_)
        if state.try_place(i, group):
            return group
    return []
