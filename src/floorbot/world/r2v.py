"""Import vector floor plans of the Raster-to-Vector collection (Liu et al., ICCV 2017).

An R2V plan is a text file with one annotation per line, ``x_min y_min x_max y_max category n1
n2`` in pixel units (``docs/importers.md``, ``shared/data/README.md``): wall centre lines, door
segments, fixture rectangles (bathtub, toilet, basin, cooking counter, closet, pipe shaft, stairs)
and room-label rectangles that lie somewhere inside their room. :func:`import_r2v` turns one plan
into a :class:`~floorbot.world.model.World`; the dissertation's own test flats (Section 5.2) are
furnished apartments of this kind, and these plans give the simulator worlds the robot has never
seen.

Pipeline (all choices are ours; the dissertation is silent on imported plans):

1. **Scale** (:func:`plan_scale_m_per_px`): the median of the per-cue estimates: median door
   segment = ``door_width_m`` (0.8 m, the door width of Section 5.2.2.3) and median long side of
   bathtubs / toilets / washing basins = 1.2 / 0.72 / 0.6 m; clamped to 1.2-2.8 cm/px; a plan
   with neither doors nor fixtures uses the collection median 1.8 cm/px. Pixel ``(u, v)`` maps to
   ``x = (u - u_min) s``, ``y = (v_max - v) s`` (y north, so the plan is not mirrored).
2. **Snapping**: wall and door end points closer than ``snap_px`` are merged, and dangling end
   points closer than ``snap_px`` to another segment are moved onto it (annotations have gaps).
3. **Rooms**: the noded wall and door segments are polygonised; every enclosed polygon is a room
   candidate. It takes the label whose rectangle centre it contains (``LABEL_PRIORITY`` decides
   between several), or one inferred from its fixtures (bathtub -> bathroom, ...), else
   ``"unknown"``. Unlabelled polygons narrower than ``sliver_width_m`` are wall interiors and are
   dropped. A closet rectangle covering at least half of its polygon makes that polygon a room
   labelled ``closet``, otherwise it is a wardrobe; a walled pipe shaft is a room labelled
   ``pipe_shaft`` filled by a column to the ceiling. Balconies stay
   rooms labelled ``balcony`` (outside the flat's envelope, but part of the plan); the home pose is
   never on a balcony. Rooms with holes are cut open along a 1 mm slit so every room is one simple
   ring (the world format's room polygons have no holes).
4. **Walls**: the noded wall lines, each classified from the rooms on its two sides: exterior
   (one side outside or balcony) 0.15 m, interior 0.10 m, balcony railing (balcony/outside only)
   0.10 m and 1.1 m high; pieces meeting other walls are extended by half their thickness so
   corners close. The rooms are then polygonised once more from these final walls and the
   openings, so that rooms and walls agree exactly.
5. **Openings**: every door segment is an :class:`Opening`; wider than ``passage_min_width_m``
   (1.9 m) it is a ``"passage"`` without lintel, else a ``"door"`` with a lintel at 2.0 m. The
   collection's opening widths have two modes: swing doors (0.5-0.9 m) and, at 1.2-1.8 m, the
   two-panel sliding doors of the Japanese module (one ken of 1.82 m between posts), which are
   framed and have a lintel; beyond 1.9 m (6 % of the openings) the tail of open passages and
   four-panel fronts starts (``docs/importers.md``). A door
   segment from a living room, bedroom or dining room to the outside of the plan is a window
   (or French window) instead: a :class:`Window` in an exterior wall, so the robot cannot drive
   out of the plan.
6. **Fixtures**: furniture boxes (cabinet builder) clipped to the room side of the walls.
7. **Windows and lights**: R2V has no window category; besides the glazed door segments,
   exterior wall stretches of living rooms and bedrooms get windows (seeded positions and
   widths); each window has a day-set window light 0.4 m inside;
   every room but balconies gets one night-set ceiling lamp at ``ceiling - 0.1 m`` (in a plan
   without any window, a day- and night-set lamp: our choice, the flat's only light).
   ``passage_contrast`` and ``lighting`` are drawn uniformly from the seed (``lighting`` is
   ``"interior"`` without windows).
8. **Home**: the most clear point (pole of inaccessibility of the free room area) of the largest
   entrance, corridor or living room, else of the largest other room, with the robot disc
   (0.173 m) clear of all obstacles below robot height.

The result carries fixtures only; :func:`floorbot.world.furnish.furnish` adds movable furniture.
"""

from __future__ import annotations

import dataclasses
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely
from shapely.geometry import LineString, Point, Polygon, box
from shapely.geometry.base import BaseGeometry
from shapely.ops import polylabel

from floorbot.body import RobotGeometry
from floorbot.errors import FloorPlanImportError
from floorbot.geometry import Pose2D
from floorbot.world.furnish import furnish
from floorbot.world.furniture import cabinet
from floorbot.world.model import (
    CONTRASTS,
    LIGHTING_STYLES,
    Furniture,
    Light,
    Opening,
    Room,
    Surface,
    Wall,
    Window,
    World,
)

#: Room labels, highest priority first (decides a polygon that contains several label centres).
LABEL_PRIORITY: tuple[str, ...] = (
    "living_room",
    "dining_room",
    "kitchen",
    "bedroom",
    "corridor",
    "washing_room",
    "bathroom",
    "restroom",
    "entrance",
    "closet",
    "storage",
    "balcony",
    "pipe_shaft",
)
#: Label inferred for an unlabelled polygon from the fixtures whose centre it contains.
FIXTURE_ROOM_LABEL: dict[str, str] = {
    "bathtub": "bathroom",
    "toilet": "restroom",
    "cooking_counter": "kitchen",
    "washing_basin": "washing_room",
}
#: Fixture categories: (furniture kind, label, height in metres).
FIXTURES: dict[str, tuple[str, str, float]] = {
    "bathtub": ("bathtub", "bathtub", 0.55),
    "toilet": ("toilet", "toilet", 0.80),
    "washing_basin": ("basin", "basin", 0.85),
    "cooking_counter": ("counter", "counter", 0.90),
    "closet": ("closet", "wardrobe", 2.0),
    "PS": ("column", "pipe shaft", -1.0),  # to the ceiling
    "stairs": ("box", "stairs", 0.20),  # the first step; the robot cannot climb it
}
_IGNORED = frozenset({"special", "point"})
_SLIT_M = 1e-3
_ROUND = 6


@dataclass(frozen=True)
class R2VParams:
    """Parameters of :func:`import_r2v` (our choices; the dissertation imports no plans).

    Attributes
    ----------
    door_width_m : float
        Real width the plan's median door segment is taken to have (Section 5.2.2.3: 0.8 m).
    min_scale_m_per_px, max_scale_m_per_px : float
        Plausible scale range the door rule is clamped to.
    fallback_scale_m_per_px : float
        Scale of a plan without doors and fixtures (collection median door 43-46 px ~ 1.8 cm/px).
    use_fixture_cues : bool
        Also estimate the scale from standard fixture sizes (see :func:`plan_scale_m_per_px`).
    fixture_lengths_m : tuple of (str, float)
        Real long-side length of each fixture category used as a scale cue.
    snap_px : float
        End points closer than this (pixels) to another end point or segment are joined.
    interior_wall_thickness_m, exterior_wall_thickness_m : float
        Thickness of walls between two rooms / between a room and the outside or a balcony.
    railing_height_m : float
        Height of walls that only border balconies and the outside.
    ceiling_height_m : float
        Ceiling height (walls reach it).
    lintel_height_m : float
        Lintel height of doors.
    passage_min_width_m : float
        Openings wider than this are passageways without lintel.
    sliver_width_m : float
        Unlabelled polygons whose mean width ``2 A / P`` is below this are wall interiors.
    min_room_area_m2 : float
        Polygons smaller than this are dropped.
    fixture_room_fraction : float
        A closet or pipe-shaft rectangle covering this share of its polygon makes the polygon a
        closet room (or a ``pipe_shaft`` room) instead of a fixture inside a room.
    closet_room_max_area_m2 : float
        A closet or pipe-shaft rectangle in a polygon at most this large does the same.
    window_labels : tuple of str
        Room labels that get windows on their exterior walls.
    glazed_labels : tuple of str
        Door segments from rooms with these labels to the outside of the plan are windows.
    window_min_stretch_m : float
        Shortest exterior wall stretch that gets a window.
    window_width_m : (float, float)
        Range of window widths drawn uniformly.
    window_light_inset_m : float
        The day-set window light sits this far inside the room.
    lamp_below_ceiling_m : float
        Ceiling lamps hang this far below the ceiling.
    home_labels : tuple of str
        Rooms the home pose is looked for in, in this order.
    robot_radius_m : float
        Robot disc radius for the home pose (Section 2.2).
    home_margin_m : float
        Extra clearance around the robot disc at home.
    """

    door_width_m: float = 0.80
    min_scale_m_per_px: float = 0.012
    max_scale_m_per_px: float = 0.028
    fallback_scale_m_per_px: float = 0.018
    use_fixture_cues: bool = True
    fixture_lengths_m: tuple[tuple[str, float], ...] = (
        ("bathtub", 1.2),
        ("toilet", 0.72),
        ("washing_basin", 0.6),
    )
    snap_px: float = 4.0
    interior_wall_thickness_m: float = 0.10
    exterior_wall_thickness_m: float = 0.15
    railing_height_m: float = 1.1
    ceiling_height_m: float = 2.5
    lintel_height_m: float = 2.0
    passage_min_width_m: float = 1.9
    sliver_width_m: float = 0.25
    min_room_area_m2: float = 0.15
    fixture_room_fraction: float = 0.5
    closet_room_max_area_m2: float = 3.0
    window_labels: tuple[str, ...] = ("living_room", "bedroom")
    glazed_labels: tuple[str, ...] = ("living_room", "bedroom", "dining_room")
    window_min_stretch_m: float = 1.0
    window_width_m: tuple[float, float] = (0.8, 1.8)
    window_light_inset_m: float = 0.4
    lamp_below_ceiling_m: float = 0.1
    home_labels: tuple[str, ...] = ("entrance", "corridor", "living_room")
    robot_radius_m: float = RobotGeometry().radius_m
    home_margin_m: float = 0.02


@dataclass(frozen=True)
class _Annotation:
    x0: float
    y0: float
    x1: float
    y1: float
    category: str


# ---------------------------------------------------------------------- public API
def import_r2v(
    path: str | os.PathLike[str], *, seed: int = 0, params: R2VParams = R2VParams()
) -> World:
    """Import an R2V vector floor plan as a world (walls, openings, fixtures, rooms, lights).

    Parameters
    ----------
    path : str or PathLike
        The plan's text file.
    seed : int
        Seed of the draws (window positions and widths, ``passage_contrast``, ``lighting``).
    params : R2VParams
        Import parameters; see the module docstring for the pipeline and the scale rule.

    Returns
    -------
    World
        Named after the file stem, unfurnished except for the plan's fixtures.

    Raises
    ------
    FloorPlanImportError
        If the file cannot be read, a line is malformed, the plan has no walls, or walls and doors
        enclose no room, or no free home pose exists.
    """
    src = str(path)
    anns = _parse(Path(path))
    walls_px = [a for a in anns if a.category == "wall"]
    if not walls_px:
        raise FloorPlanImportError(src, "plan has no wall segments")
    doors_px = [a for a in anns if a.category == "door"]
    scale = plan_scale_m_per_px(anns, params)
    u_min = min(min(a.x0, a.x1) for a in walls_px)
    v_max = max(max(a.y0, a.y1) for a in walls_px)

    def to_m(u: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return (u - u_min) * scale, (v_max - v) * scale

    # segments (N, 2, 2) in metres, walls first, then doors
    seg_px = _orient_segments(walls_px + doors_px)
    xs, ys = to_m(seg_px[..., 0], seg_px[..., 1])
    segs = _snap(np.stack([xs, ys], axis=-1), params.snap_px * scale)
    n_walls = len(walls_px)
    wall_lines = [LineString(s) for s in segs[:n_walls] if _seg_len(s) > 1e-9]
    door_segs = [s for s in segs[n_walls:] if _seg_len(s) > 1e-9]
    if not wall_lines:
        raise FloorPlanImportError(src, "all wall segments have zero length")
    noded = shapely.union_all(wall_lines + [LineString(s) for s in door_segs])
    polys = [p for p in shapely.get_parts(shapely.polygonize(shapely.get_parts(noded)))]
    polys = [p for p in polys if p.area > 1e-9]
    if not polys:
        raise FloorPlanImportError(
            src, "walls and doors enclose no region (no closed room); the plan is broken"
        )

    rects = []
    for a in anns:
        if a.category in ("wall", "door") or a.category in _IGNORED:
            continue
        (x0, x1), (y1, y0) = to_m(np.array([a.x0, a.x1]), np.array([a.y0, a.y1]))
        r = box(min(x0, x1), min(y0, y1), max(x0, x1), max(y0, y1))
        rects.append((a.category, r))

    rooms, fixture_rects = _label_rooms(polys, rects, params)
    if not rooms:
        raise FloorPlanImportError(src, "no enclosed region is large enough to be a room")
    rng = np.random.default_rng(seed)
    walls = _make_walls(wall_lines, rooms, params)
    openings = _make_openings(door_segs, walls, params)
    openings, glazed, extra_walls = _glaze_exterior_openings(openings, walls, rooms, params)
    walls += extra_walls
    # the rooms are the regions the final walls (closed at the corners) and doors enclose
    final_lines = [LineString([w.start, w.end]) for w in walls]
    final_lines += [LineString([o.start, o.end]) for o in openings]
    polys = shapely.get_parts(
        shapely.polygonize(shapely.get_parts(shapely.union_all(final_lines)))
    ).tolist()
    rooms, fixture_rects = _label_rooms([p for p in polys if p.area > 1e-9], rects, params)
    if not rooms:
        raise FloorPlanImportError(src, "no enclosed region is large enough to be a room")
    wall_area = shapely.union_all(
        [LineString([w.start, w.end]).buffer(w.thickness_m / 2.0, cap_style="flat") for w in walls]
    )
    furniture = _make_fixtures(fixture_rects, wall_area, params)
    windows, window_lights = _make_windows(walls, openings, glazed, rooms, rng, params)
    # a flat without any window is lit by its lamps by day too (our choice: otherwise its day
    # images are black and no view-based localization is possible)
    lamp_sets = ("night",) if windows else ("day", "night")
    lamps = [
        Light(
            "lamp",
            (*_inside_point(shape), params.ceiling_height_m - params.lamp_below_ceiling_m),
            1.0,
            lamp_sets,
        )
        for _, label, shape in rooms
        if label not in ("balcony", "pipe_shaft")
    ]
    room_objs = tuple(
        Room(name, label, _ring(shape))  # one simple ring each
        for name, label, shape in rooms
    )
    contrast = str(CONTRASTS[int(rng.integers(len(CONTRASTS)))])
    lighting = str(LIGHTING_STYLES[int(rng.integers(len(LIGHTING_STYLES)))])
    world = World(
        name=Path(path).stem,
        walls=tuple(walls),
        home=Pose2D(0.0, 0.0, 0.0),
        openings=tuple(openings),
        windows=tuple(windows),
        furniture=tuple(furniture),
        lights=(*lamps, *window_lights),
        rooms=room_objs,
        ceiling_height_m=params.ceiling_height_m,
        passage_contrast=contrast,
        lighting=lighting if windows else "interior",
        description=(
            f"R2V plan {Path(path).name}; scale {scale * 100:.3f} cm/px (median door = "
            f"{params.door_width_m} m, clamped)"
        ),
    )
    home = find_home(world, params.home_labels, params.robot_radius_m + params.home_margin_m)
    if home is None:
        raise FloorPlanImportError(src, "no room has space for the robot's home pose")
    return _with_home(world, home)


def plan_scale_m_per_px(
    annotations: list[_Annotation] | str | os.PathLike[str], params: R2VParams = R2VParams()
) -> float:
    """The plan's scale in metres per pixel, from its doors and standard fixtures.

    Each cue gives one estimate: the median door-segment length maps to ``door_width_m``
    (0.8 m); if ``use_fixture_cues``, the median long side of the bathtubs, toilets and washing
    basins maps to ``fixture_lengths_m`` (1.2 m, 0.72 m, 0.6 m: a Japanese unit bath, a toilet
    with cistern, a basin; over the collection their median ratios to the door rule are 1.47,
    0.91 and 0.74). The scale is the median of the available estimates, clamped to
    ``[min_scale_m_per_px, max_scale_m_per_px]``; ``fallback_scale_m_per_px`` when the plan has
    neither doors nor fixtures. Accepts parsed annotations or a plan path.
    """
    anns = annotations if isinstance(annotations, list) else _parse(Path(annotations))
    estimates = []
    doors = [
        math.hypot(a.x1 - a.x0, a.y1 - a.y0)
        for a in anns
        if a.category == "door" and (a.x1 != a.x0 or a.y1 != a.y0)
    ]
    if doors:
        estimates.append(params.door_width_m / float(np.median(doors)))
    if params.use_fixture_cues:
        for cat, size_m in params.fixture_lengths_m:
            sides = [
                max(abs(a.x1 - a.x0), abs(a.y1 - a.y0))
                for a in anns
                if a.category == cat and max(abs(a.x1 - a.x0), abs(a.y1 - a.y0)) > 0
            ]
            if sides:
                estimates.append(size_m / float(np.median(sides)))
    if not estimates:
        return params.fallback_scale_m_per_px
    s = float(np.median(estimates))
    return float(np.clip(s, params.min_scale_m_per_px, params.max_scale_m_per_px))


def find_home(
    world: World, labels: tuple[str, ...], clearance_m: float, z_max_m: float = 0.085
) -> Pose2D | None:
    """A deterministic free pose: the most clear point of a preferred room.

    Rooms labelled ``labels[0]``, then ``labels[1]``, ... (largest first), then all other rooms
    except balconies (largest first) are tried; in each, the pole of inaccessibility of the room
    minus the obstacles (below ``z_max_m``) grown by ``clearance_m`` is taken. Heading 0.

    Returns
    -------
    Pose2D or None
        None if no room has a point with the clearance.
    """
    obstacles = world.obstacle_union(0.0, z_max_m)
    grown = obstacles.buffer(clearance_m, 8)
    rooms = sorted(world.rooms, key=lambda r: -r.shape.area)
    order = [r for lab in labels for r in rooms if r.label == lab]
    order += [r for r in rooms if r not in order and r.label != "balcony"]
    for room in order:
        free = room.shape.difference(grown)
        if free.is_empty:
            continue
        part = max(shapely.get_parts(free), key=lambda g: g.area)
        if part.area < 1e-6:
            continue
        pt = polylabel(part, tolerance=0.01)
        if not part.contains(pt):
            pt = part.representative_point()
        x, y = round(pt.x, 4), round(pt.y, 4)
        if room.shape.covers(Point(x, y)) and not obstacles.intersects(
            Point(x, y).buffer(clearance_m, 32)
        ):
            return Pose2D(x, y, 0.0)
    return None


def simple_polygon(poly: Polygon, slit_m: float = _SLIT_M) -> Polygon:
    """Cut a polygon with holes open into one simple ring along thin slits.

    Each hole is joined to the nearest boundary by a straight slit ``slit_m`` wide, from its
    leftmost (rightmost, lowest, highest) vertex towards the left (right, down, up); a slit
    between two different boundary components does not disconnect the polygon. A hole that no
    slit opens without disconnecting (a hole touching the outer ring) is filled instead. The area
    changes by the slits' area and the area of filled holes only.
    """
    poly = shapely.make_valid(poly)
    if not isinstance(poly, Polygon):
        poly = max(shapely.get_parts(poly), key=lambda g: g.area)
    while len(poly.interiors) > 0:
        nxt = None
        for direction in range(4):
            cand = _slit(poly, direction, slit_m)
            if cand is not None and len(cand.interiors) < len(poly.interiors):
                nxt = cand
                break
        if nxt is None:  # fill the hole
            nxt = Polygon(poly.exterior, poly.interiors[1:])
        poly = nxt
    return poly


def _slit(poly: Polygon, direction: int, slit_m: float) -> Polygon | None:
    """``poly`` with its first hole slit open towards ``direction`` (0 -x, 1 +x, 2 -y, 3 +y)."""
    hole = np.asarray(poly.interiors[0].coords)
    axis, sign = (
        (0, -1.0)
        if direction == 0
        else (0, 1.0)
        if direction == 1
        else ((1, -1.0) if direction == 2 else (1, 1.0))
    )
    i = int(np.argmin(sign * -hole[:, axis]))  # extreme vertex in the slit direction
    hp = hole[i]
    far = hp.copy()
    b = poly.bounds
    far[axis] = (b[axis] - 1.0) if sign < 0 else (b[axis + 2] + 1.0)
    ray = LineString([tuple(hp), tuple(far)])
    hits = np.asarray(shapely.get_coordinates(ray.intersection(poly.boundary)))
    d = sign * (hits[:, axis] - hp[axis]) if len(hits) else np.zeros(0)
    d = d[d > 1e-12]
    stop = float(d.min()) if len(d) else float(abs(far[axis] - hp[axis]))
    lo, hi = -slit_m, stop + slit_m
    if axis == 0:
        x0, x1 = sorted((hp[0] + sign * lo, hp[0] + sign * hi))
        cut = box(x0, hp[1] - slit_m / 2.0, x1, hp[1] + slit_m / 2.0)
    else:
        y0, y1 = sorted((hp[1] + sign * lo, hp[1] + sign * hi))
        cut = box(hp[0] - slit_m / 2.0, y0, hp[0] + slit_m / 2.0, y1)
    parts = [g for g in shapely.get_parts(poly.difference(cut)) if isinstance(g, Polygon)]
    if not parts:
        return None
    best = max(parts, key=lambda g: g.area)
    if best.area < poly.area - cut.area - 1e-9 * max(poly.area, 1.0):
        return None  # the slit disconnected the polygon
    return best


# ---------------------------------------------------------------------- parsing
def _parse(path: Path) -> list[_Annotation]:
    src = str(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError as exc:
        raise FloorPlanImportError(src, "file does not exist") from exc
    except UnicodeDecodeError as exc:
        raise FloorPlanImportError(src, "not a text file (not UTF-8)") from exc
    except OSError as exc:
        raise FloorPlanImportError(src, f"cannot read file ({exc.strerror})") from exc
    out = []
    for i, line in enumerate(text.splitlines(), start=1):
        fields = line.split()
        if not fields:
            continue
        if len(fields) < 5:
            raise FloorPlanImportError(
                src,
                f"expected 'x_min y_min x_max y_max category ...', got {len(fields)} fields",
                f"line {i}",
            )
        try:
            x0, y0, x1, y1 = (float(v) for v in fields[:4])
        except ValueError as exc:
            raise FloorPlanImportError(
                src, f"coordinates are not numbers: {' '.join(fields[:4])!r}", f"line {i}"
            ) from exc
        if not all(math.isfinite(v) for v in (x0, y0, x1, y1)):
            raise FloorPlanImportError(src, "coordinates are not finite", f"line {i}")
        out.append(_Annotation(x0, y0, x1, y1, fields[4]))
    return out


def _orient_segments(anns: list[_Annotation]) -> np.ndarray:
    """Segments (N, 2, 2) in pixels; a diagonal box picks the diagonal closer to other ends."""
    segs = np.array([[[a.x0, a.y0], [a.x1, a.y1]] for a in anns], dtype=np.float64)
    diag = [i for i, a in enumerate(anns) if a.x0 != a.x1 and a.y0 != a.y1]
    if diag:
        straight = np.array([i for i in range(len(anns)) if i not in set(diag)], dtype=int)
        ends = segs[straight].reshape(-1, 2) if len(straight) else segs.reshape(-1, 2)
        for i in diag:
            a = anns[i]
            alt = np.array([[a.x0, a.y1], [a.x1, a.y0]])

            def cost(s: np.ndarray) -> float:
                d = np.linalg.norm(ends[None, :, :] - s[:, None, :], axis=-1)
                return float(d.min(axis=1).sum())

            if cost(alt) < cost(segs[i]):
                segs[i] = alt
    return segs


def _seg_len(s: np.ndarray) -> float:
    return float(math.hypot(s[1, 0] - s[0, 0], s[1, 1] - s[0, 1]))


def _snap(segs: np.ndarray, tol: float) -> np.ndarray:
    """Move dangling end points within ``tol`` of another segment onto it.

    An end point is dangling if it lies on no other segment. It moves to its projection onto the
    nearest other segment (which is that segment's end point when the gap is collinear). End points
    that already touch another segment never move, so snapping cannot break a junction.
    """
    segs = segs.copy()
    n_seg = len(segs)
    for k in range(2 * n_seg):
        i, e = divmod(k, 2)
        a, b = segs[:, 0, :], segs[:, 1, :]
        ab = b - a
        len2 = np.maximum((ab**2).sum(axis=1), 1e-18)
        p = segs[i, e]
        t = np.clip(((p - a) * ab).sum(axis=1) / len2, 0.0, 1.0)
        proj = a + t[:, None] * ab
        dist = np.linalg.norm(proj - p, axis=1)
        dist[i] = np.inf
        j = int(np.argmin(dist))
        if 1e-9 < dist[j] < tol:
            segs[i, e] = proj[j]
    return segs


# ---------------------------------------------------------------------- rooms
def _label_rooms(
    polys: list[Polygon], rects: list[tuple[str, Polygon]], params: R2VParams
) -> tuple[list[tuple[str, str, Polygon]], list[tuple[str, Polygon]]]:
    """Label polygons; returns rooms ``(name, label, polygon)`` and fixture rectangles."""
    tree = shapely.STRtree(polys)
    labels: list[list[str]] = [[] for _ in polys]
    fixture_hint: list[list[str]] = [[] for _ in polys]
    fixtures: list[tuple[str, Polygon]] = []

    def host(r: Polygon) -> int | None:
        c = r.centroid
        idx = tree.query(c, predicate="covered_by")
        if len(idx):
            return int(min(idx, key=lambda i: polys[i].area))
        idx = tree.query(r, predicate="intersects")
        if not len(idx):
            return None
        return int(max(idx, key=lambda i: polys[i].intersection(r).area))

    for cat, r in rects:
        h = host(r)
        if cat in FIXTURES:
            big = (
                h is not None
                and cat in ("closet", "PS")
                and (
                    r.intersection(polys[h]).area >= params.fixture_room_fraction * polys[h].area
                    or polys[h].area <= params.closet_room_max_area_m2
                )
            )
            if big and h is not None:
                if cat == "closet":
                    labels[h].append("closet")
                else:  # a walled pipe shaft: a room of its own, filled by the shaft's column
                    labels[h].append("pipe_shaft")
                    fixtures.append((cat, r))
            else:
                fixtures.append((cat, r))
                if h is not None and cat in FIXTURE_ROOM_LABEL:
                    fixture_hint[h].append(FIXTURE_ROOM_LABEL[cat])
        elif h is not None:
            if cat == "entrance" and r.intersection(polys[h]).area < 0.1 * polys[h].area:
                continue  # a tiny entrance marker, not the entrance hall
            labels[h].append(cat)

    rank = {lab: i for i, lab in enumerate(LABEL_PRIORITY)}
    rooms: list[tuple[str, str, Polygon]] = []
    for i, p in enumerate(polys):
        if p.area < params.min_room_area_m2:
            continue
        cand = labels[i] or fixture_hint[i]
        if cand:
            label = min(cand, key=lambda lab: (rank.get(lab, len(rank)), lab))
        else:
            if 2.0 * p.area / p.length < params.sliver_width_m:
                continue
            label = "unknown"
        shape = simple_polygon(_round_poly(p))
        rooms.append((f"{label}_{len(rooms)}", label, shape))
    return rooms, fixtures


def _round_poly(p: Polygon) -> Polygon:
    return shapely.make_valid(shapely.set_precision(p, 10.0**-_ROUND))


def _ring(shape: Polygon) -> tuple[tuple[float, float], ...]:
    coords = np.asarray(shape.exterior.coords)[:-1]
    return tuple((round(float(x), _ROUND), round(float(y), _ROUND)) for x, y in coords)


def _inside_point(shape: BaseGeometry) -> tuple[float, float]:
    pt = polylabel(shape, tolerance=0.05) if isinstance(shape, Polygon) else shape.centroid
    if not shape.contains(pt):
        pt = shape.representative_point()
    return (round(float(pt.x), 4), round(float(pt.y), 4))


# ---------------------------------------------------------------------- walls and openings
def _make_walls(
    wall_lines: list[LineString], rooms: list[tuple[str, str, Polygon]], params: R2VParams
) -> list[Wall]:
    noded = shapely.line_merge(shapely.union_all(wall_lines))
    pieces: list[np.ndarray] = []
    for g in shapely.get_parts(noded):
        c = np.asarray(g.coords)
        pieces.extend(c[i : i + 2] for i in range(len(c) - 1))
    pieces = [p for p in pieces if _seg_len(p) > 1e-6]
    shapes = [s for _, _, s in rooms]
    labels = [lab for _, lab, _ in rooms]
    tree = shapely.STRtree(shapes)
    ends = np.concatenate([p for p in pieces]) if pieces else np.zeros((0, 2))
    out = []
    for p in pieces:
        d = p[1] - p[0]
        length = float(np.hypot(*d))
        u = d / length
        n = np.array([-u[1], u[0]])
        mid = p.mean(axis=0)
        sides = []
        for sgn in (1.0, -1.0):
            q = Point(*(mid + sgn * 0.06 * n))
            idx = tree.query(q, predicate="covered_by")
            sides.append(labels[int(idx[0])] if len(idx) else None)
        inside = [s for s in sides if s is not None and s != "balcony"]
        height = params.ceiling_height_m
        if len(inside) == 2:
            t = params.interior_wall_thickness_m
        elif len(inside) == 1:
            t = params.exterior_wall_thickness_m
        elif "balcony" in sides:
            t, height = params.interior_wall_thickness_m, params.railing_height_m
        else:
            t = params.interior_wall_thickness_m
        start, end = p[0].copy(), p[1].copy()
        # close corners: extend ends that meet another piece by half the thickness
        for k, sgn in ((0, -1.0), (1, 1.0)):
            deg = int((np.linalg.norm(ends - p[k], axis=1) < 1e-6).sum())
            if deg >= 2:
                if k == 0:
                    start = start + sgn * u * t / 2.0
                else:
                    end = end + sgn * u * t / 2.0
        out.append(
            Wall(
                (round(float(start[0]), _ROUND), round(float(start[1]), _ROUND)),
                (round(float(end[0]), _ROUND), round(float(end[1]), _ROUND)),
                t,
                height,
            )
        )
    return out


def _make_openings(
    door_segs: list[np.ndarray], walls: list[Wall], params: R2VParams
) -> list[Opening]:
    """Openings from door segments; depth = thickness of the wall they lie on + 2 cm."""
    ws = np.array([[w.start, w.end] for w in walls])
    wt = np.array([w.thickness_m for w in walls])
    wa, wd = ws[:, 0], ws[:, 1] - ws[:, 0]
    wlen = np.hypot(wd[:, 0], wd[:, 1])
    wu = wd / wlen[:, None]
    out: list[Opening] = []
    for s in door_segs:
        width = _seg_len(s)
        if width < 0.05:
            continue
        # walls along the door: both door ends within 1 cm of the wall line, overlapping it
        rel = s[None, :, :] - wa[:, None, :]  # (W, 2, 2)
        along = (rel * wu[:, None, :]).sum(-1)
        across = np.abs(rel[..., 0] * wu[:, None, 1] - rel[..., 1] * wu[:, None, 0])
        overlap = np.minimum(along.max(1), wlen) - np.maximum(along.min(1), 0.0)
        on = (across.max(1) < 0.01) & (overlap > 0.02)
        t = float(max(params.interior_wall_thickness_m, wt[on].max() if on.any() else 0.0))
        kind = "passage" if width > params.passage_min_width_m else "door"
        out.append(
            Opening(
                (round(float(s[0, 0]), _ROUND), round(float(s[0, 1]), _ROUND)),
                (round(float(s[1, 0]), _ROUND), round(float(s[1, 1]), _ROUND)),
                kind,
                params.lintel_height_m,
                round(t + 0.02, 6),
            )
        )
    return out


def _make_fixtures(
    rects: list[tuple[str, Polygon]], wall_area: BaseGeometry, params: R2VParams
) -> list[Furniture]:
    out = []
    for cat, r in rects:
        kind, label, height = FIXTURES[cat]
        clipped = r.difference(wall_area)
        if clipped.is_empty:
            continue
        part = max(shapely.get_parts(clipped), key=lambda g: g.area)
        x0, y0, x1, y1 = part.bounds
        if (x1 - x0) < 0.05 or (y1 - y0) < 0.05:
            continue
        h = params.ceiling_height_m if height < 0 else height
        surf = Surface(appearance="ceramic" if kind in ("bathtub", "toilet", "basin") else "wood")
        out.append(
            cabinet(
                (round((x0 + x1) / 2.0, _ROUND), round((y0 + y1) / 2.0, _ROUND)),
                (round(x1 - x0, _ROUND), round(y1 - y0, _ROUND)),
                0.0,
                h,
                surf,
                kind,
                label,
            )
        )
    return out


def _glaze_exterior_openings(
    openings: list[Opening],
    walls: list[Wall],
    rooms: list[tuple[str, str, Polygon]],
    params: R2VParams,
) -> tuple[list[Opening], list[Window], list[Wall]]:
    """Turn door segments from a habitable room to the outside into windows in a wall.

    A door segment with the outside of the plan on one side (no room within 0.1 m) and a room
    labelled one of ``glazed_labels`` on the other is a window or a French window (the flat is
    entered through its entrance, corridor or kitchen): it becomes a :class:`Window` in an
    exterior wall (added where no wall runs along it), so the robot cannot leave the plan there.
    """
    shapes = [sh for _, _, sh in rooms]
    labels = [lab for _, lab, _ in rooms]
    tree = shapely.STRtree(shapes)
    wall_lines = [LineString([w.start, w.end]) for w in walls]
    kept: list[Opening] = []
    glazed: list[Window] = []
    extra: list[Wall] = []
    for o in openings:
        a, b = np.asarray(o.start), np.asarray(o.end)
        u = (b - a) / o.width_m
        n = np.array([-u[1], u[0]])
        mid = (a + b) / 2.0
        sides = []
        for sgn in (1.0, -1.0):
            idx = tree.query(Point(*(mid + sgn * 0.1 * n)), predicate="covered_by")
            sides.append(labels[int(idx[0])] if len(idx) else None)
        if None not in sides or not any(sd in params.glazed_labels for sd in sides):
            kept.append(o)
            continue
        glazed.append(Window(o.start, o.end))
        seg = LineString([o.start, o.end])
        covered = sum(
            wl.intersection(seg.buffer(0.01, cap_style="flat")).length for wl in wall_lines
        )
        if covered < 0.95 * o.width_m:
            extra.append(Wall(o.start, o.end, params.exterior_wall_thickness_m))
    return kept, glazed, extra


def _make_windows(
    walls: list[Wall],
    openings: list[Opening],
    glazed: list[Window],
    rooms: list[tuple[str, str, Polygon]],
    rng: np.random.Generator,
    params: R2VParams,
) -> tuple[list[Window], list[Light]]:
    windows: list[Window] = []
    lights: list[Light] = []
    shapes = [sh for _, _, sh in rooms]
    for win in glazed:
        a, b = np.asarray(win.start), np.asarray(win.end)
        u = (b - a) / max(float(np.hypot(*(b - a))), 1e-9)
        n = np.array([-u[1], u[0]])
        mid = (a + b) / 2.0
        inset = params.window_light_inset_m + params.exterior_wall_thickness_m / 2.0
        q = mid + inset * n
        if not any(sh.contains(Point(*q)) for sh in shapes):
            q = mid - inset * n
        windows.append(win)
        z = (win.sill_height_m + win.top_height_m) / 2.0
        lights.append(
            Light("window", (round(float(q[0]), 4), round(float(q[1]), 4), z), 2.0, ("day",))
        )
    door_lines = [LineString([o.start, o.end]).buffer(0.05) for o in openings]
    door_lines += [LineString([w.start, w.end]).buffer(0.05) for w in glazed]
    ext = [w for w in walls if w.thickness_m == params.exterior_wall_thickness_m]
    ext_lines = [LineString([w.start, w.end]) for w in ext]
    tree = shapely.STRtree(ext_lines)
    for _, label, shape in rooms:
        if label not in params.window_labels:
            continue
        for k in sorted(tree.query(shape.buffer(0.05))):
            w, wl = ext[int(k)], ext_lines[int(k)]
            on_room = wl.intersection(shape.boundary.buffer(0.02))
            if on_room.length < params.window_min_stretch_m:
                continue
            free = on_room
            for dl in door_lines:
                if free.intersects(dl):
                    free = free.difference(dl.buffer(0.1))
            stretches = [
                g for g in shapely.get_parts(free) if g.length >= params.window_min_stretch_m
            ]
            for g in stretches:
                L = g.length
                width = float(rng.uniform(*params.window_width_m))
                width = min(width, L - 0.3)
                if width < 0.5:
                    continue
                lo = width / 2.0 + 0.15
                c = float(rng.uniform(lo, max(lo, L - width / 2.0 - 0.15)))
                p0 = g.interpolate(c - width / 2.0)
                p1 = g.interpolate(c + width / 2.0)
                mid = g.interpolate(c)
                u = np.array([p1.x - p0.x, p1.y - p0.y]) / width
                n = np.array([-u[1], u[0]])
                inset = params.window_light_inset_m + w.thickness_m / 2.0
                q = np.array([mid.x, mid.y]) + inset * n
                if not shape.contains(Point(*q)):
                    q = np.array([mid.x, mid.y]) - inset * n
                win = Window(
                    (round(p0.x, _ROUND), round(p0.y, _ROUND)),
                    (round(p1.x, _ROUND), round(p1.y, _ROUND)),
                )
                windows.append(win)
                lights.append(
                    Light(
                        "window",
                        (
                            round(float(q[0]), 4),
                            round(float(q[1]), 4),
                            round((win.sill_height_m + win.top_height_m) / 2.0, 4),
                        ),
                        2.0,
                        ("day",),
                    )
                )
    return windows, lights


def _with_home(world: World, home: Pose2D) -> World:
    new = dataclasses.replace(world, home=home)
    # carry over the geometry caches (they do not depend on the home pose)
    for key in ("wall_pieces", "_obstacle_cache", "_union_cache"):
        if key in world.__dict__:
            new.__dict__[key] = world.__dict__[key]
    return new


def import_r2v_furnished(
    path: str | os.PathLike[str], *, seed: int = 0, params: R2VParams = R2VParams()
) -> World:
    """Import an R2V plan and add seeded furniture per room label (:func:`furnish`).

    This is what ``floorbot`` commands use for a WORLD given as an R2V ``.txt`` file. The
    furniture generator draws from its own stream ``default_rng([seed, 1])``, independent of
    the importer's.
    """
    return furnish(import_r2v(path, seed=seed, params=params), np.random.default_rng([seed, 1]))
