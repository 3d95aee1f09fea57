"""Import occupancy maps of the ipa room-segmentation benchmark (Bormann et al., ICRA 2016).

For a map ``NAME`` the collection has ``NAME.png`` (occupancy, 0.05 m per pixel, pixels >= 250
free, all others occupied), ``NAME_furnitures.png`` (the same building with furniture drawn in) and
``NAME_gt_segmentation.png`` (dark lines drawn across doorways; thresholded at > 250, every white
region of more than 100 pixels is one ground-truth room). The dissertation evaluates its room
segmentation (Chapter 5) on its own flats; these office buildings are the standard benchmark of
the field and double as scale tests (300-2800 m^2 of free floor).

Conventions (stated once; ``docs/importers.md``): pixel ``(row, col)`` of an ``H``-row image has
its centre at ``x = col * 0.05``, ``y = (H - 1 - row) * 0.05`` (y north/up, so the map is not
mirrored) and covers +-0.025 m around it.

* **Image mode**: 8-bit grayscale, or 8-bit BGR/BGRA whose three colour channels are identical and
  whose alpha is opaque (most files of the collection are stored that way); anything else is a
  :class:`~floorbot.errors.FloorPlanImportError` naming the mode.
* **Walls**: the occupied pixels within ``wall_band_px`` (0.5 m) of a free pixel (occupied pixels
  deeper inside solid regions or outside the building can never be seen or touched, and would
  only cost boxes) are cut into maximal runs per row, and vertically adjacent runs with the same
  column span are merged into rectangles. Each rectangle is a :class:`Wall` along its long axis
  with thickness = its short side (split into strips where both sides exceed the format's 2 m
  thickness limit), so ``World.obstacles`` reproduces that mask exactly (to the pixel).
* **Rooms**: 4-connected components of the thresholded ground truth (the benchmark flood-fills),
  more than ``min_room_px`` pixels, outlined exactly along the pixel edges (union of the
  region's pixel-run rectangles; ``cv2.findContours`` traces pixel centres and 8-connected
  diagonals, which loses or adds up to half a pixel per boundary pixel), simplified with half of
  ``simplify_px`` as tolerance (this only drops collinear and sub-pixel vertices) and cut open
  along 1 mm slits around holes so every room is one simple ring (holes touching the outline
  are filled). All are labelled ``"room"`` (the ground truth has no categories).
* **Doors**: pixels free in ``NAME.png`` but dark in the ground truth are the drawn door lines;
  a thin elongated component whose two ends touch occupied pixels becomes an :class:`Opening` of
  kind ``"door"`` (``"passage"`` above ``passage_min_width_m``, 2 m) spanning exactly the free
  gap; its depth is the line's width, reduced where needed so it cuts no wall box beside it.
* **Home**: the free pixel farthest from any obstacle in the largest room (first in raster order
  on ties), heading 0.
* **Lights**: ceiling lamps on a ``lamp_spacing_m`` grid in every room (at least one per room),
  ``ceiling - 0.1 m`` high, in both lighting sets (the maps have no windows; offices are lit by
  day too). ``lighting`` is ``"interior"``; ``passage_contrast`` is drawn from the seed.
"""

from __future__ import annotations

import dataclasses
import os
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np
import shapely
from shapely.geometry import Point, Polygon

from floorbot.body import RobotGeometry
from floorbot.errors import FloorPlanImportError
from floorbot.geometry import Pose2D
from floorbot.world.model import CONTRASTS, Light, Opening, Room, Wall, World
from floorbot.world.r2v import simple_polygon

_ROUND = 6


@dataclass(frozen=True)
class IpaParams:
    """Parameters of :func:`import_ipa` (the benchmark's conventions as defaults).

    Attributes
    ----------
    resolution_m_per_px : float
        Map resolution (0.05 m per pixel in the benchmark).
    free_min_value : int
        Pixels at least this bright are free.
    gt_room_min_value : int
        Ground-truth pixels brighter than this belong to rooms (the benchmark's > 250).
    min_room_px : int
        Ground-truth regions of at most this many pixels are dropped (the benchmark's 100).
    wall_band_px : int
        Occupied pixels within this chessboard distance of a free pixel become walls.
    max_wall_thickness_m : float
        Largest wall thickness the world format accepts; thicker rectangles are split.
    simplify_px : float
        Douglas-Peucker tolerance of room outlines, in pixels.
    door_max_width_px : int
        Door-line components thicker than this (short side) are not door lines.
    door_min_length_m : float
        Shortest door.
    passage_min_width_m : float
        Door lines wider than this are passageways without lintel (open halls).
    ceiling_height_m : float
        Ceiling and wall height.
    lamp_spacing_m : float
        Grid spacing of ceiling lamps.
    lamp_below_ceiling_m : float
        Lamps hang this far below the ceiling.
    robot_radius_m, home_margin_m : float
        The robot disc (Section 2.2) and extra clearance for the home pose.
    """

    resolution_m_per_px: float = 0.05
    free_min_value: int = 250
    gt_room_min_value: int = 251
    min_room_px: int = 100
    wall_band_px: int = 10
    max_wall_thickness_m: float = 2.0
    simplify_px: float = 1.0
    door_max_width_px: int = 6
    door_min_length_m: float = 0.5
    passage_min_width_m: float = 2.0
    ceiling_height_m: float = 2.5
    lamp_spacing_m: float = 4.0
    lamp_below_ceiling_m: float = 0.1
    robot_radius_m: float = RobotGeometry().radius_m
    home_margin_m: float = 0.05


def import_ipa(
    path: str | os.PathLike[str],
    *,
    furnished: bool = False,
    seed: int = 0,
    params: IpaParams = IpaParams(),
) -> World:
    """Import an ipa occupancy map with its ground-truth rooms as a world.

    Parameters
    ----------
    path : str or PathLike
        The base map ``NAME.png``; ``NAME_gt_segmentation.png`` (and, with ``furnished``,
        ``NAME_furnitures.png``) must lie beside it.
    furnished : bool
        Take the obstacles from ``NAME_furnitures.png`` (furniture drawn in) instead of the base.
    seed : int
        Seed of ``passage_contrast``.
    params : IpaParams
        Import parameters; see the module docstring.

    Raises
    ------
    FloorPlanImportError
        If a file is missing or unreadable, an image has the wrong mode or size, the map has no
        occupied pixels next to free ones (no walls) or no ground-truth room, or no free home.
    """
    base_path = Path(path)
    stem, parent = base_path.stem, base_path.parent
    gt_path = parent / f"{stem}_gt_segmentation.png"
    furn_path = parent / f"{stem}_furnitures.png"
    base = read_gray_png(base_path)
    gt = read_gray_png(gt_path, companion_of=base_path)
    source = read_gray_png(furn_path, companion_of=base_path) if furnished else base
    for p, img in ((gt_path, gt), (furn_path, source)):
        if img.shape != base.shape:
            raise FloorPlanImportError(
                str(p),
                f"image is {img.shape[1]}x{img.shape[0]} px, base map is "
                f"{base.shape[1]}x{base.shape[0]} px",
            )
    res = params.resolution_m_per_px
    h_px = base.shape[0]
    free = source >= params.free_min_value
    occupied = ~free
    band = cv2.dilate(
        free.astype(np.uint8), np.ones((2 * params.wall_band_px + 1,) * 2, np.uint8)
    ).astype(bool)
    wall_mask = occupied & band
    if not wall_mask.any():
        raise FloorPlanImportError(str(base_path), "map has no occupied pixels next to free space")
    max_t_px = max(1, round(params.max_wall_thickness_m / res))
    walls = [
        _rect_wall(r0, r1, c0, c1, h_px, res, params.ceiling_height_m)
        for r0, r1, c0, c1 in wall_rectangles(wall_mask, max_t_px)
    ]

    rooms_mask = gt >= params.gt_room_min_value
    rooms, room_masks = _rooms(rooms_mask, params)
    if not rooms:
        raise FloorPlanImportError(
            str(gt_path), f"ground truth has no white region larger than {params.min_room_px} px"
        )
    door_lines = (base >= params.free_min_value) & ~rooms_mask
    openings = _safe_openings(_doors(door_lines, occupied, h_px, params), walls)
    home = _home(free, room_masks, h_px, params)
    if home is None:
        raise FloorPlanImportError(str(base_path), "no room has space for the robot's home pose")
    lights = _lamps(rooms, params)
    rng = np.random.default_rng(seed)
    name = f"{stem}_furnished" if furnished else stem
    return World(
        name=name,
        walls=tuple(walls),
        home=home,
        openings=tuple(openings),
        lights=tuple(lights),
        rooms=tuple(rooms),
        ceiling_height_m=params.ceiling_height_m,
        passage_contrast=str(CONTRASTS[int(rng.integers(len(CONTRASTS)))]),
        lighting="interior",
        description=(
            f"ipa map {base_path.name}{' (furnished variant)' if furnished else ''}; "
            f"{res} m/px, x = col * res, y = (H - 1 - row) * res"
        ),
    )


def read_gray_png(path: Path, companion_of: Path | None = None) -> np.ndarray:
    """Read an 8-bit grayscale map, (H, W) uint8.

    Accepts 8-bit single-channel images and 8-bit BGR/BGRA images whose colour channels are equal
    and whose alpha channel is opaque (gray stored as colour).

    Raises
    ------
    FloorPlanImportError
        Naming the file and, for a wrong mode, what mode it has.
    """
    src = str(path)
    if not path.is_file():
        what = f"companion file of {companion_of.name} is missing" if companion_of else "missing"
        raise FloorPlanImportError(src, f"file does not exist ({what})")
    img = cv2.imread(src, cv2.IMREAD_UNCHANGED)
    if img is None:
        raise FloorPlanImportError(src, "cannot read the file as an image")
    if img.dtype != np.uint8:
        raise FloorPlanImportError(
            src, f"image has {img.dtype} pixels ({img.dtype.itemsize * 8}-bit); expected 8-bit"
        )
    if img.ndim == 2:
        return img
    if img.ndim == 3 and img.shape[2] in (3, 4):
        colour = img[..., :3]
        if img.shape[2] == 4 and (img[..., 3] != 255).any():
            raise FloorPlanImportError(
                src, "image is 8-bit BGRA with transparent pixels; expected 8-bit grayscale"
            )
        if (colour != colour[..., :1]).any():
            mode = "BGRA" if img.shape[2] == 4 else "BGR"
            raise FloorPlanImportError(
                src, f"image is 8-bit {mode} colour (channels differ); expected 8-bit grayscale"
            )
        return np.ascontiguousarray(colour[..., 0])
    raise FloorPlanImportError(src, f"image has shape {img.shape}; expected 8-bit grayscale (H, W)")


def wall_rectangles(mask: np.ndarray, max_thickness_px: int) -> list[tuple[int, int, int, int]]:
    """Cover a boolean mask exactly by axis-aligned rectangles ``(r0, r1, c0, c1)`` (inclusive).

    Maximal horizontal runs of each row are merged with the runs of the rows above that have the
    same column span; the row-wise and the column-wise (transposed) decomposition are both computed
    and the one with fewer rectangles is returned. Rectangles whose both sides exceed
    ``max_thickness_px`` are split into strips of at most that short side.
    """
    rows = _run_rectangles(mask)
    cols = [(c0, c1, r0, r1) for r0, r1, c0, c1 in _run_rectangles(mask.T)]
    best = rows if len(rows) <= len(cols) else cols
    out = []
    for r0, r1, c0, c1 in best:
        h, w = r1 - r0 + 1, c1 - c0 + 1
        if min(h, w) <= max_thickness_px:
            out.append((r0, r1, c0, c1))
        elif h <= w:
            for a in range(r0, r1 + 1, max_thickness_px):
                out.append((a, min(a + max_thickness_px - 1, r1), c0, c1))
        else:
            for a in range(c0, c1 + 1, max_thickness_px):
                out.append((r0, r1, a, min(a + max_thickness_px - 1, c1)))
    return sorted(out)


def _run_rectangles(mask: np.ndarray) -> list[tuple[int, int, int, int]]:
    padded = np.zeros((mask.shape[0], mask.shape[1] + 2), np.int8)
    padded[:, 1:-1] = mask
    d = np.diff(padded, axis=1)
    starts_r, starts_c = np.nonzero(d == 1)
    _, ends_c = np.nonzero(d == -1)
    by_row: dict[int, list[tuple[int, int]]] = {}
    for r, c0, c1 in zip(starts_r.tolist(), starts_c.tolist(), (ends_c - 1).tolist(), strict=True):
        by_row.setdefault(r, []).append((c0, c1))
    out: list[tuple[int, int, int, int]] = []
    active: dict[tuple[int, int], int] = {}
    for r in range(mask.shape[0] + 1):
        spans = set(by_row.get(r, ()))
        for span in [s for s in active if s not in spans]:
            out.append((active.pop(span), r - 1, span[0], span[1]))
        for span in spans:
            if span not in active:
                active[span] = r
    return out


def _rect_wall(r0: int, r1: int, c0: int, c1: int, h_px: int, res: float, height: float) -> Wall:
    x0, x1 = (c0 - 0.5) * res, (c1 + 0.5) * res
    y0, y1 = (h_px - 1 - r1 - 0.5) * res, (h_px - 1 - r0 + 0.5) * res
    if (c1 - c0) >= (r1 - r0):
        yc = (y0 + y1) / 2.0
        return Wall((_r(x0), _r(yc)), (_r(x1), _r(yc)), _r(y1 - y0), height)
    xc = (x0 + x1) / 2.0
    return Wall((_r(xc), _r(y0)), (_r(xc), _r(y1)), _r(x1 - x0), height)


def _r(v: float) -> float:
    return round(float(v), _ROUND)


def _rooms(
    rooms_mask: np.ndarray, params: IpaParams
) -> tuple[list[Room], list[tuple[np.ndarray, tuple[int, int]]]]:
    """Ground-truth rooms and their pixel masks (cropped mask, (row, col) offset)."""
    res = params.resolution_m_per_px
    h_px = rooms_mask.shape[0]
    n, labels, stats, _ = cv2.connectedComponentsWithStats(
        rooms_mask.astype(np.uint8), connectivity=4
    )
    rooms: list[Room] = []
    masks: list[tuple[np.ndarray, tuple[int, int]]] = []
    for k in range(1, n):
        x, y, w, h, area = (int(v) for v in stats[k])
        if area <= params.min_room_px:
            continue
        m = labels[y : y + h, x : x + w] == k
        polys = [
            shapely.box(
                (x + c0 - 0.5) * res,
                (h_px - 1 - (y + r1) - 0.5) * res,
                (x + c1 + 0.5) * res,
                (h_px - 1 - (y + r0) + 0.5) * res,
            )
            for r0, r1, c0, c1 in _run_rectangles(m)
        ]
        shape = shapely.make_valid(shapely.union_all(polys))
        shape = shape.simplify(params.simplify_px * res * 0.5, preserve_topology=True)
        shape = shapely.make_valid(shapely.set_precision(shape, 10.0**-_ROUND))
        parts = [g for g in shapely.get_parts(shape) if isinstance(g, Polygon)]
        if not parts:
            continue
        poly = simple_polygon(max(parts, key=lambda g: g.area))
        ring = tuple((_r(px), _r(py)) for px, py in np.asarray(poly.exterior.coords)[:-1])
        if len(ring) < 3 or not Polygon(ring).is_valid:
            continue
        rooms.append(Room(f"room_{len(rooms)}", "room", ring))
        masks.append((m, (y, x)))
    return rooms, masks


def _doors(
    door_lines: np.ndarray, occupied: np.ndarray, h_px: int, params: IpaParams
) -> list[Opening]:
    """Openings across the drawn door lines that span a gap between obstacles.

    The line pixels within 2 px of an obstacle are dropped first (the ground truth's lines are
    thicker than the base map's walls and leave slivers along wall faces); each remaining thin,
    elongated component is then extended along its long axis through free pixels until it meets
    obstacles on both ends (at most ``door_max_width_px`` further), and spans exactly that gap.
    """
    res = params.resolution_m_per_px
    free = ~occupied
    core = door_lines & cv2.erode(free.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(core.astype(np.uint8), connectivity=8)
    out = []
    n_rows, n_cols = occupied.shape
    reach = params.door_max_width_px
    for k in range(1, n):
        x, y, w, h, _area = (int(v) for v in stats[k])
        if min(w, h) > params.door_max_width_px or max(w, h) < 3:
            continue
        m = labels[y : y + h, x : x + w] == k
        horizontal = w >= h
        if horizontal:
            fixed = y + int(np.median(np.nonzero(m)[0]))
            line = free[fixed, :]
            lo, hi = x, x + w - 1
        else:
            fixed = x + int(np.median(np.nonzero(m)[1]))
            line = free[:, fixed]
            lo, hi = y, y + h - 1
        size = n_cols if horizontal else n_rows
        a, b = lo, hi
        while a > 0 and lo - a <= reach and line[a - 1]:
            a -= 1
        while b < size - 1 and b - hi <= reach and line[b + 1]:
            b += 1
        if not (a > 0 and not line[a - 1] and b < size - 1 and not line[b + 1]):
            continue  # the line does not span a gap between obstacles
        if not line[a : b + 1].all() or (b - a + 1) * res < params.door_min_length_m:
            continue
        if horizontal:
            yy = (h_px - 1 - fixed) * res
            start, end = ((a - 0.5) * res, yy), ((b + 0.5) * res, yy)
        else:
            xx = fixed * res
            start, end = (xx, (h_px - 1 - b - 0.5) * res), (xx, (h_px - 1 - a + 0.5) * res)
        width_m = (b - a + 1) * res
        out.append(
            Opening(
                (_r(start[0]), _r(start[1])),
                (_r(end[0]), _r(end[1])),
                "passage" if width_m > params.passage_min_width_m else "door",
                2.0,
                _r(max(0.01, min(w, h) * res)),
            )
        )
    return out


def _safe_openings(openings: list[Opening], walls: list[Wall]) -> list[Opening]:
    """Thin each opening so that it cuts no wall box (World.wall_pieces' overlap rule).

    An opening removes a wall that runs along it (within 15 deg) when both its end points lie
    within half the summed thicknesses of the wall's centre line and it overlaps the wall; here
    every such wall lies beside the door line, so the opening's depth is reduced below
    ``2 d - t_wall`` for each; an opening that would need less than 5 mm is dropped.
    """
    if not openings:
        return []
    ws = np.array([[w.start, w.end] for w in walls])
    wt = np.array([w.thickness_m for w in walls])
    a, d = ws[:, 0], ws[:, 1] - ws[:, 0]
    length = np.hypot(d[:, 0], d[:, 1])
    u = d / length[:, None]
    out = []
    for o in openings:
        seg = np.array([o.start, o.end])
        v = (seg[1] - seg[0]) / o.width_m
        parallel = np.abs(u @ v) >= np.cos(np.radians(15.0))
        rel = seg[None, :, :] - a[:, None, :]
        along = (rel * u[:, None, :]).sum(-1)
        across = np.abs(rel[..., 0] * u[:, None, 1] - rel[..., 1] * u[:, None, 0]).max(1)
        overlap = np.minimum(along.max(1), length) - np.maximum(along.min(1), 0.0)
        risky = parallel & (overlap > 1e-6)
        limit = 2.0 * across[risky] - wt[risky] - 1e-4
        t = o.thickness_m if not limit.size else min(o.thickness_m, float(limit.min()))
        if t >= 0.005:
            out.append(dataclasses.replace(o, thickness_m=_r(t)))
    return out


def _home(
    free: np.ndarray,
    room_masks: list[tuple[np.ndarray, tuple[int, int]]],
    h_px: int,
    params: IpaParams,
) -> Pose2D | None:
    res = params.resolution_m_per_px
    dist = cv2.distanceTransform(free.astype(np.uint8), cv2.DIST_L2, 5)
    need_px = (params.robot_radius_m + params.home_margin_m) / res + 1.0
    order = sorted(range(len(room_masks)), key=lambda i: -int(room_masks[i][0].sum()))
    for i in order:
        m, (r0, c0) = room_masks[i]
        d = np.where(m, dist[r0 : r0 + m.shape[0], c0 : c0 + m.shape[1]], 0.0)
        j = int(np.argmax(d))
        if d.flat[j] < need_px:
            continue
        r, c = divmod(j, m.shape[1])
        return Pose2D(_r((c0 + c) * res), _r((h_px - 1 - (r0 + r)) * res), 0.0)
    return None


def _lamps(rooms: list[Room], params: IpaParams) -> list[Light]:
    z = params.ceiling_height_m - params.lamp_below_ceiling_m
    out = []
    s = params.lamp_spacing_m
    for room in rooms:
        shape = room.shape
        x0, y0, x1, y1 = shape.bounds
        xs = np.arange(x0 + s / 2.0, x1, s)
        ys = np.arange(y0 + s / 2.0, y1, s)
        mesh_x, mesh_y = np.meshgrid(xs, ys)
        gx, gy = mesh_x.ravel(), mesh_y.ravel()
        inside = shapely.contains_xy(shape, gx, gy) if len(gx) else np.zeros(0, bool)
        pts = [(float(a), float(b)) for a, b in zip(gx[inside], gy[inside], strict=True)]
        if not pts:
            p = shape.representative_point()
            pts = [(p.x, p.y)]
        for px, py in pts:
            if shape.contains(Point(px, py)):
                out.append(Light("lamp", (_r(px), _r(py), z), 1.0, ("day", "night")))
    return out
