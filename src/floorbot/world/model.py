"""The world model: a 2D floor plan with a 3D interpretation.

A :class:`World` holds walls, openings (doors with a lintel, passageways without), windows,
furniture made of boxes, floor features that tilt the robot (carpets, thresholds), lights in a day
and a night set, ground-truth rooms and the robot's home pose. Everything else is derived from these
fields:

* :meth:`World.wall_pieces` splits each wall into 3D boxes around openings and windows (the single
  decomposition that both the simulator's 2D obstacles and the renderer's meshes use);
* :meth:`World.obstacles` returns the 2D footprints of all solids in a height band (the robot body
  collides with solids below its height ``0.085 m``; the lasers see solids at their beam height);
* :meth:`World.floor_polygon` is the floor (the union of the rooms).

Units are metres and radians, in the world frame (x east, y north, z up, floor at z = 0). See
``docs/world-format.md`` for the YAML form and ``docs/architecture.md`` for the conventions.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon
from shapely.geometry.base import BaseGeometry

from floorbot.errors import InputError
from floorbot.geometry import Pose2D

Point2 = tuple[float, float]
Point3 = tuple[float, float, float]

#: Surface materials. All but ``ordinary`` are missed by laser ranging (Section 2.3.2.3).
MATERIALS: tuple[str, ...] = ("ordinary", "glass", "chrome", "velvet")
LASER_INVISIBLE: frozenset[str] = frozenset({"glass", "chrome", "velvet"})

OPENING_KINDS: tuple[str, ...] = ("door", "passage")
FURNITURE_KINDS: tuple[str, ...] = (
    "box",
    "cabinet",
    "shelf",
    "table",
    "chair",
    "desk",
    "bed",
    "sofa",
    "bathtub",
    "toilet",
    "basin",
    "counter",
    "closet",
    "column",
)
FLOOR_FEATURE_KINDS: tuple[str, ...] = ("carpet", "threshold")
LIGHT_KINDS: tuple[str, ...] = ("lamp", "window")
LIGHTING_SETS: tuple[str, ...] = ("day", "night")
CONTRASTS: tuple[str, ...] = ("high", "medium", "low")
LIGHTING_STYLES: tuple[str, ...] = ("interior", "exterior", "mixed")

PieceRole = Literal["wall", "lintel", "sill", "head", "furniture"]


@dataclass(frozen=True)
class Surface:
    """How a surface looks and whether the lasers see it.

    Parameters
    ----------
    material : str
        One of :data:`MATERIALS`; glass, chrome and velvet are missed by laser ranging.
    appearance : str
        A texture id the renderer maps to a texture (e.g. ``"paint"``, ``"wallpaper"``,
        ``"wood"``, ``"fabric"``); unknown ids get a procedural default.
    color : float
        Mean reflectance (albedo) in [0, 1].
    """

    material: str = "ordinary"
    appearance: str = "paint"
    color: float = 0.7

    @property
    def laser_visible(self) -> bool:
        """Whether laser ranging can detect this surface."""
        return self.material not in LASER_INVISIBLE


DEFAULT_CEILING = Surface(appearance="ceiling", color=0.85)
DEFAULT_FLOOR = Surface(appearance="floor", color=0.4)


@dataclass(frozen=True)
class Wall:
    """A straight wall: centre line from ``start`` to ``end`` with a thickness, floor to ceiling."""

    start: Point2
    end: Point2
    thickness_m: float = 0.10
    height_m: float = 2.5
    surface: Surface = field(default_factory=Surface)

    @property
    def length_m(self) -> float:
        """Length of the centre line."""
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    @property
    def direction_rad(self) -> float:
        """Direction of the centre line from start to end."""
        return math.atan2(self.end[1] - self.start[1], self.end[0] - self.start[0])


@dataclass(frozen=True)
class Opening:
    """An opening in the walls: a door frame with a lintel, or a passageway without.

    The opening is the segment ``start``-``end`` (its width is the segment length); it removes
    every wall it overlaps along that segment, over the depth ``thickness_m``. A door gets a
    lintel box from ``lintel_height_m`` up to the ceiling; a passage has none ("unusual room
    borders", Section 5.4.1). Default door: 0.8 m wide, 2.0 m high (Section 5.2.2.3).
    """

    start: Point2
    end: Point2
    kind: str = "door"
    lintel_height_m: float = 2.0
    thickness_m: float = 0.12
    frame: Surface = field(default_factory=lambda: Surface(appearance="frame", color=0.85))

    @property
    def width_m(self) -> float:
        """Clear width of the opening."""
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])

    @property
    def has_lintel(self) -> bool:
        """Doors have a lintel, passages do not."""
        return self.kind == "door"

    @property
    def center(self) -> Point2:
        """Midpoint of the opening."""
        return ((self.start[0] + self.end[0]) / 2.0, (self.start[1] + self.end[1]) / 2.0)


@dataclass(frozen=True)
class Window:
    """A window in a wall: the segment ``start``-``end`` between sill and head height.

    The wall keeps a sill piece below ``sill_height_m`` and a head piece above ``top_height_m``;
    the hole shows the glass pane (``pane``), which the renderer lights from outside in the day set.
    """

    start: Point2
    end: Point2
    sill_height_m: float = 0.9
    top_height_m: float = 2.1
    pane: Surface = field(default_factory=lambda: Surface(material="glass", appearance="sky"))


@dataclass(frozen=True)
class Box:
    """An oriented 3D box standing upright: footprint rectangle and a height interval.

    Parameters
    ----------
    center : (float, float)
        Footprint centre in the world frame.
    size : (float, float)
        Extent along the box's own x and y axes (length, depth) in metres.
    yaw_rad : float
        Rotation of the box's x axis from the world x axis.
    z_min_m, z_max_m : float
        Bottom and top of the box.
    """

    center: Point2
    size: Point2
    yaw_rad: float = 0.0
    z_min_m: float = 0.0
    z_max_m: float = 0.75
    surface: Surface = field(default_factory=lambda: Surface(appearance="wood", color=0.5))

    def corners(self) -> np.ndarray:
        """Footprint corners, (4, 2) float64, counter-clockwise."""
        hx, hy = self.size[0] / 2.0, self.size[1] / 2.0
        local = np.array([[-hx, -hy], [hx, -hy], [hx, hy], [-hx, hy]])
        c, s = math.cos(self.yaw_rad), math.sin(self.yaw_rad)
        rot = np.array([[c, -s], [s, c]])
        return local @ rot.T + np.asarray(self.center)

    def footprint(self) -> Polygon:
        """Footprint as a shapely polygon."""
        return Polygon(self.corners())


@dataclass(frozen=True)
class Furniture:
    """A piece of furniture: a labelled set of boxes (e.g. a table is four legs and a top)."""

    kind: str
    parts: tuple[Box, ...]
    label: str = ""

    def footprint(self) -> BaseGeometry:
        """Union of the footprints of all parts."""
        return shapely.union_all([p.footprint() for p in self.parts])


@dataclass(frozen=True)
class FloorFeature:
    """A raised floor region that tilts the robot when a wheel rolls onto it (Table 4.1)."""

    kind: str
    polygon: tuple[Point2, ...]
    height_m: float

    @cached_property
    def shape(self) -> Polygon:
        """The region as a shapely polygon."""
        return Polygon(self.polygon)


@dataclass(frozen=True)
class Light:
    """A light source: a ceiling lamp (point-like) or the light entering through a window.

    ``sets`` names the lighting sets the light belongs to (Section 3.2.1: day = window light,
    night = lamps). ``intensity`` is in arbitrary linear radiance units; the camera's exposure
    control normalises brightness.
    """

    kind: str
    position: Point3
    intensity: float = 1.0
    sets: tuple[str, ...] = ("night",)


@dataclass(frozen=True)
class Room:
    """A ground-truth room: a simple polygon with a category label (bedroom, kitchen, ...)."""

    name: str
    label: str
    polygon: tuple[Point2, ...]

    @cached_property
    def shape(self) -> Polygon:
        """The room as a shapely polygon."""
        return Polygon(self.polygon)


@dataclass(frozen=True)
class WallPiece:
    """One solid box produced by splitting walls around openings and windows."""

    box: Box
    role: PieceRole
    source: int  # index into World.walls, World.openings (lintels) or World.furniture


@dataclass(frozen=True)
class Obstacle2D:
    """The footprint of one solid in a height band, as the simulator sees it."""

    polygon: Polygon
    material: str
    role: PieceRole
    source: int


@dataclass(frozen=True)
class World:
    """A furnished floor plan. All fields are immutable; derived geometry is cached.

    Parameters
    ----------
    name : str
        Short identifier.
    walls, openings, windows, furniture, floor_features, lights, rooms : tuple
        The world's elements, see their classes.
    home : Pose2D
        The robot's start pose (its charging station).
    ceiling_height_m : float
        Ceiling height; walls reach it.
    passage_contrast : str
        Visual distinctiveness of door frames relative to the walls (Table 5.8).
    lighting : str
        Whether interior or exterior light sources dominate (Table 5.8).
    ceiling, floor : Surface
        Appearance of ceiling and floor.
    description : str
        Free text.
    """

    name: str
    walls: tuple[Wall, ...]
    home: Pose2D
    openings: tuple[Opening, ...] = ()
    windows: tuple[Window, ...] = ()
    furniture: tuple[Furniture, ...] = ()
    floor_features: tuple[FloorFeature, ...] = ()
    lights: tuple[Light, ...] = ()
    rooms: tuple[Room, ...] = ()
    ceiling_height_m: float = 2.5
    passage_contrast: str = "medium"
    lighting: str = "mixed"
    ceiling: Surface = DEFAULT_CEILING
    floor: Surface = DEFAULT_FLOOR
    description: str = ""

    # ------------------------------------------------------------------ derived geometry
    @cached_property
    def wall_pieces(self) -> tuple[WallPiece, ...]:
        """Walls split into 3D boxes around openings and windows, plus door lintels.

        A wall loses, along every opening or window that runs along it (direction within 15 deg,
        centre-line distance within half the summed thicknesses), the interval the opening covers:
        fully for openings, between sill and head height for windows. Lintels are made from the
        opening segments themselves, so a door drawn in a gap between walls still gets its frame.
        """
        pieces: list[WallPiece] = []
        for wi, wall in enumerate(self.walls):
            length = wall.length_m
            if length <= 1e-9:
                continue
            cuts_full: list[tuple[float, float]] = []
            cuts_window: list[tuple[float, float, Window]] = []
            for op in self.openings:
                iv = _interval_along(wall, op.start, op.end, op.thickness_m)
                if iv is not None:
                    cuts_full.append(iv)
            for win in self.windows:
                iv = _interval_along(wall, win.start, win.end, wall.thickness_m)
                if iv is not None:
                    cuts_window.append((iv[0], iv[1], win))
            solid = _subtract_intervals([(0.0, length)], cuts_full)
            windows_cut = [(a, b) for a, b, _ in cuts_window]
            for a, b in _subtract_intervals(solid, windows_cut):
                pieces.append(WallPiece(_wall_box(wall, a, b, 0.0, wall.height_m), "wall", wi))
            for a0, b0, win in cuts_window:
                for a, b in _intersect_intervals(solid, (a0, b0)):
                    pieces.append(
                        WallPiece(_wall_box(wall, a, b, 0.0, win.sill_height_m), "sill", wi)
                    )
                    pieces.append(
                        WallPiece(
                            _wall_box(wall, a, b, win.top_height_m, wall.height_m), "head", wi
                        )
                    )
        for oi, op in enumerate(self.openings):
            if op.has_lintel and op.width_m > 1e-9:
                seg = Wall(op.start, op.end, op.thickness_m, self.ceiling_height_m, op.frame)
                pieces.append(
                    WallPiece(
                        _wall_box(seg, 0.0, op.width_m, op.lintel_height_m, self.ceiling_height_m),
                        "lintel",
                        oi,
                    )
                )
        return tuple(pieces)

    def solids(self) -> list[WallPiece]:
        """All solid boxes of the world: wall pieces, lintels and furniture parts."""
        out = list(self.wall_pieces)
        for fi, furn in enumerate(self.furniture):
            out.extend(WallPiece(part, "furniture", fi) for part in furn.parts)
        return out

    def obstacles(self, z_min_m: float = 0.0, z_max_m: float = 0.085) -> tuple[Obstacle2D, ...]:
        """Footprints of all solids that intersect the height band ``[z_min_m, z_max_m]``.

        With the defaults these are the obstacles the robot body (height 8.5 cm) collides with;
        a bed or sofa whose bottom is higher than the robot lets it drive underneath.
        """
        return self._obstacles_cached(float(z_min_m), float(z_max_m))

    def _obstacles_cached(self, z_min_m: float, z_max_m: float) -> tuple[Obstacle2D, ...]:
        key = (z_min_m, z_max_m)
        cache = self.__dict__.setdefault("_obstacle_cache", {})
        if key not in cache:
            obs = []
            for piece in self.solids():
                b = piece.box
                if b.z_min_m < z_max_m and b.z_max_m > z_min_m:
                    obs.append(
                        Obstacle2D(b.footprint(), b.surface.material, piece.role, piece.source)
                    )
            cache[key] = tuple(obs)
        result: tuple[Obstacle2D, ...] = cache[key]
        return result

    def obstacle_union(self, z_min_m: float = 0.0, z_max_m: float = 0.085) -> BaseGeometry:
        """Union of :meth:`obstacles` as one shapely geometry."""
        cache = self.__dict__.setdefault("_union_cache", {})
        key = (float(z_min_m), float(z_max_m))
        if key not in cache:
            cache[key] = shapely.union_all([o.polygon for o in self.obstacles(*key)])
        geom: BaseGeometry = cache[key]
        return geom

    @cached_property
    def floor_polygon(self) -> BaseGeometry:
        """The floor: union of the rooms, or the area the walls enclose if there are no rooms."""
        if self.rooms:
            return shapely.union_all([r.shape for r in self.rooms])
        lines = [LineString([w.start, w.end]) for w in self.walls]
        noded = shapely.union_all(lines)  # node crossing walls before polygonizing
        polys = list(shapely.polygonize(getattr(noded, "geoms", [noded])).geoms)
        if not polys:
            return shapely.convex_hull(shapely.union_all(lines))
        return shapely.union_all(polys)

    @cached_property
    def bounds(self) -> tuple[float, float, float, float]:
        """``(x_min, y_min, x_max, y_max)`` of walls and rooms."""
        geoms: list[BaseGeometry] = [LineString([w.start, w.end]) for w in self.walls]
        geoms.extend(r.shape for r in self.rooms)
        b = shapely.union_all(geoms).bounds
        return (float(b[0]), float(b[1]), float(b[2]), float(b[3]))

    def footprint_collides(self, x: float, y: float, radius_m: float = 0.173) -> bool:
        """Whether a disc of ``radius_m`` at ``(x, y)`` overlaps an obstacle below robot height.

        The disc is exact (not a polygon); merely touching an obstacle, as the simulated robot
        does in a collision, does not count (1 um tolerance).
        """
        union = self.obstacle_union()
        shapely.prepare(union)
        return bool(shapely.dwithin(union, Point(x, y), radius_m - 1e-6))

    def floor_height_at(self, points_xy: np.ndarray) -> np.ndarray:
        """Floor-feature height under (N, 2) points, 0 where there is none; (N,) float64."""
        pts = np.atleast_2d(np.asarray(points_xy, dtype=np.float64))
        heights = np.zeros(len(pts))
        for feat in self.floor_features:
            inside = shapely.contains_xy(feat.shape, pts[:, 0], pts[:, 1])
            heights = np.where(inside, np.maximum(heights, feat.height_m), heights)
        return heights

    def lights_in(self, lighting_set: str) -> tuple[Light, ...]:
        """The lights of one lighting set (``"day"`` or ``"night"``)."""
        if lighting_set not in LIGHTING_SETS:
            raise InputError(
                "lighting",
                f"unknown lighting set {lighting_set!r}; expected one of {LIGHTING_SETS}",
            )
        return tuple(light for light in self.lights if lighting_set in light.sets)

    def room_at(self, x: float, y: float) -> Room | None:
        """The ground-truth room containing a point, if any."""
        for room in self.rooms:
            if room.shape.covers(Point(x, y)):
                return room
        return None


# ---------------------------------------------------------------------- helpers
def _interval_along(
    wall: Wall, a: Point2, b: Point2, thickness_m: float
) -> tuple[float, float] | None:
    """The interval ``[s0, s1]`` along ``wall`` that a segment ``a``-``b`` covers, if collinear."""
    length = wall.length_m
    ux, uy = (wall.end[0] - wall.start[0]) / length, (wall.end[1] - wall.start[1]) / length
    seg_len = math.hypot(b[0] - a[0], b[1] - a[1])
    if seg_len <= 1e-9:
        return None
    vx, vy = (b[0] - a[0]) / seg_len, (b[1] - a[1]) / seg_len
    if abs(ux * vx + uy * vy) < math.cos(math.radians(15.0)):
        return None
    tol = 0.5 * (wall.thickness_m + thickness_m) + 1e-6
    s = []
    for p in (a, b):
        dx, dy = p[0] - wall.start[0], p[1] - wall.start[1]
        if abs(-uy * dx + ux * dy) > tol:
            return None
        s.append(ux * dx + uy * dy)
    s0, s1 = max(min(s), 0.0), min(max(s), length)
    if s1 - s0 <= 1e-6:
        return None
    return (s0, s1)


def _subtract_intervals(
    base: list[tuple[float, float]], cuts: list[tuple[float, float]]
) -> list[tuple[float, float]]:
    out = list(base)
    for c0, c1 in cuts:
        nxt: list[tuple[float, float]] = []
        for a, b in out:
            if c1 <= a or c0 >= b:
                nxt.append((a, b))
                continue
            if c0 > a:
                nxt.append((a, c0))
            if c1 < b:
                nxt.append((c1, b))
        out = nxt
    return [(a, b) for a, b in out if b - a > 1e-6]


def _intersect_intervals(
    base: list[tuple[float, float]], iv: tuple[float, float]
) -> list[tuple[float, float]]:
    out = []
    for a, b in base:
        lo, hi = max(a, iv[0]), min(b, iv[1])
        if hi - lo > 1e-6:
            out.append((lo, hi))
    return out


def _wall_box(wall: Wall, s0: float, s1: float, z0: float, z1: float) -> Box:
    length = wall.length_m
    ux, uy = (wall.end[0] - wall.start[0]) / length, (wall.end[1] - wall.start[1]) / length
    mid = (s0 + s1) / 2.0
    center = (wall.start[0] + ux * mid, wall.start[1] + uy * mid)
    return Box(center, (s1 - s0, wall.thickness_m), wall.direction_rad, z0, z1, wall.surface)
