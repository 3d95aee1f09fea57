"""Coverage ground truth: the floor swept by the cleaning orifice and the reachable floor.

Grids here index ``(row, col)`` with rows along world y and columns along world x; cell
``(row, col)`` covers ``[x0 + col c, x0 + (col + 1) c) x [y0 + row c, y0 + (row + 1) c)`` and its
centre represents it. Polygons are rasterised by cell centre (accurate to about one cell on
their boundaries).

Reachable floor (what a perfect cleaner could sweep):

1. ``free`` = cells inside :attr:`World.floor_polygon` and outside every obstacle of the body's
   height band ``(0, h_r)``;
2. ``centres`` = free cells whose Euclidean distance transform (distance from the cell centre to
   the nearest non-free cell centre) exceeds the robot radius ``r_r``: the configuration space of
   the circular body;
3. keep the 8-connected component of ``centres`` that contains the home position;
4. ``reachable`` = free cells within half the cleaning width (``0.15 m``, Chapter 1 footnote 1)
   of a reachable centre: since the robot turns on the spot, its orifice sweeps a full disc of
   that radius around every centre it can reach.

Coverage is ``|covered & reachable| / |reachable|``.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass

import cv2
import numpy as np
from numpy.typing import NDArray
from scipy import ndimage
from shapely.geometry.base import BaseGeometry

from floorbot.body import RobotGeometry
from floorbot.errors import InputError, InvalidPoseError
from floorbot.geometry import Pose2D
from floorbot.world.model import World

_SHIFT = 8  # sub-pixel bits for cv2.fillPoly


@dataclass(frozen=True)
class GridSpec:
    """A metric raster: origin ``(x0, y0)`` of cell ``(0, 0)``'s corner, cell size, shape."""

    x0: float
    y0: float
    cell_m: float
    rows: int
    cols: int

    @classmethod
    def around(
        cls, bounds: tuple[float, float, float, float], cell_m: float, margin_m: float = 0.5
    ) -> GridSpec:
        """A grid covering ``bounds`` ``(x_min, y_min, x_max, y_max)`` plus a margin."""
        x0, y0 = bounds[0] - margin_m, bounds[1] - margin_m
        cols = int(np.ceil((bounds[2] - bounds[0] + 2 * margin_m) / cell_m))
        rows = int(np.ceil((bounds[3] - bounds[1] + 2 * margin_m) / cell_m))
        return cls(float(x0), float(y0), float(cell_m), rows, cols)

    @property
    def meta(self) -> NDArray[np.float64]:
        """``(x0, y0, cell_m)`` as a (3,) array for the kernels."""
        return np.array([self.x0, self.y0, self.cell_m])

    @property
    def cell_area_m2(self) -> float:
        """Area of one cell."""
        return self.cell_m * self.cell_m

    def cell_of(self, x: float, y: float) -> tuple[int, int]:
        """``(row, col)`` of the cell containing ``(x, y)``."""
        row = int(np.floor((y - self.y0) / self.cell_m))
        return row, int(np.floor((x - self.x0) / self.cell_m))

    def centres(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Cell-centre coordinates ``(xs (cols,), ys (rows,))``."""
        xs = self.x0 + (np.arange(self.cols, dtype=np.float64) + 0.5) * self.cell_m
        ys = self.y0 + (np.arange(self.rows, dtype=np.float64) + 0.5) * self.cell_m
        return xs, ys

    def extent(self) -> tuple[float, float, float, float]:
        """``(left, right, bottom, top)`` for matplotlib ``imshow(origin="lower")``."""
        return (
            self.x0,
            self.x0 + self.cols * self.cell_m,
            self.y0,
            self.y0 + self.rows * self.cell_m,
        )


def _to_px(coords: np.ndarray, grid: GridSpec) -> np.ndarray:
    px = (np.asarray(coords)[:, :2] - (grid.x0, grid.y0)) / grid.cell_m - 0.5
    return np.round(px * (1 << _SHIFT)).astype(np.int32)


def rasterise(geom: BaseGeometry, grid: GridSpec) -> NDArray[np.bool_]:
    """Cells whose centres lie inside a (multi)polygon (holes respected), ``(rows, cols)`` bool."""
    mask = np.zeros((grid.rows, grid.cols), np.uint8)
    polys = getattr(geom, "geoms", [geom])
    for poly in polys:
        if poly.is_empty or poly.geom_type != "Polygon":
            continue
        cv2.fillPoly(mask, [_to_px(np.asarray(poly.exterior.coords), grid)], 1, cv2.LINE_8, _SHIFT)
        holes = [_to_px(np.asarray(r.coords), grid) for r in poly.interiors]
        if holes:
            cv2.fillPoly(mask, holes, 0, cv2.LINE_8, _SHIFT)
    return mask.astype(bool)


def floor_heights(world: World, grid: GridSpec) -> NDArray[np.float64]:
    """Floor-feature height per cell (max over overlapping features), ``(rows, cols)`` float64."""
    h = np.zeros((grid.rows, grid.cols))
    for feat in world.floor_features:
        inside = rasterise(feat.shape, grid)
        h = np.where(inside, np.maximum(h, feat.height_m), h)
    return h


@dataclass(frozen=True, eq=False)
class ReachableFloor:
    """Reachable configuration space and floor on a grid (see the module docstring)."""

    grid: GridSpec
    free: NDArray[np.bool_]
    centres: NDArray[np.bool_]
    floor: NDArray[np.bool_]

    @property
    def area_m2(self) -> float:
        """Reachable floor area."""
        return float(self.floor.sum()) * self.grid.cell_area_m2


def reachable_floor(
    world: World,
    grid: GridSpec,
    geometry: RobotGeometry | None = None,
    home: Pose2D | None = None,
) -> ReachableFloor:
    """Compute the reachable floor of ``world`` from ``home`` (default ``world.home``).

    Raises
    ------
    InvalidPoseError
        If no feasible robot centre lies within two cells of ``home``.
    """
    geom = geometry or RobotGeometry()
    start = home or world.home
    floor = rasterise(world.floor_polygon, grid)
    blocked = np.zeros_like(floor)
    for ob in world.obstacles(0.0, geom.height_m):
        blocked |= rasterise(ob.polygon, grid)
    free = floor & ~blocked
    dist = ndimage.distance_transform_edt(free) * grid.cell_m
    feasible = dist > geom.radius_m
    labels, _ = ndimage.label(feasible, structure=np.ones((3, 3), dtype=bool))
    row, col = grid.cell_of(start.x, start.y)
    lab = 0
    for rad in range(3):
        r0, r1 = max(row - rad, 0), min(row + rad + 1, grid.rows)
        c0, c1 = max(col - rad, 0), min(col + rad + 1, grid.cols)
        window = labels[r0:r1, c0:c1]
        if (window > 0).any():
            vals, counts = np.unique(window[window > 0], return_counts=True)
            lab = int(vals[np.argmax(counts)])
            break
    if lab == 0:
        raise InvalidPoseError(
            f"home ({start.x:.3f}, {start.y:.3f})",
            f"no feasible robot position (radius {geom.radius_m} m) near the start pose of "
            f"world {world.name!r}",
        )
    centres = labels == lab
    near = ndimage.distance_transform_edt(~centres) * grid.cell_m <= 0.5 * geom.cleaning_width_m
    return ReachableFloor(grid, free, centres, near & free)


@dataclass(frozen=True)
class CoverageStats:
    """Covered and reachable floor areas and their ratio."""

    covered_m2: float
    reachable_m2: float
    swept_m2: float  # everything the orifice swept, including cells outside the reachable floor

    @property
    def coverage(self) -> float:
        """Covered reachable area over reachable area (0 if nothing is reachable)."""
        return self.covered_m2 / self.reachable_m2 if self.reachable_m2 > 0 else 0.0


def coverage_stats(covered: NDArray[np.uint8], reachable: ReachableFloor) -> CoverageStats:
    """Coverage of a swept grid against the reachable floor."""
    cov = covered.astype(bool)
    a = reachable.grid.cell_area_m2
    return CoverageStats(
        covered_m2=float((cov & reachable.floor).sum()) * a,
        reachable_m2=reachable.area_m2,
        swept_m2=float(cov.sum()) * a,
    )


def clearance_ceiling(
    reachable: ReachableFloor, clearance_m: float, geometry: RobotGeometry | None = None
) -> float:
    """Share of the reachable floor a perfect cleaner sweeps if its centre keeps ``clearance_m``
    more than ``r_r`` from every obstacle: the bound a robot that cannot drive touching the
    walls (sensor scatter, pose error) works under.

    Raises
    ------
    InputError
        If ``clearance_m`` is negative or not finite.
    """
    if not (np.isfinite(clearance_m) and clearance_m >= 0):
        raise InputError("clearance_ceiling", f"must be >= 0, got {clearance_m}", "clearance_m")
    geom = geometry or RobotGeometry()
    grid = reachable.grid
    if reachable.area_m2 == 0:
        return 0.0
    dist = ndimage.distance_transform_edt(reachable.free) * grid.cell_m
    centres = reachable.centres & (dist > geom.radius_m + clearance_m)
    near = ndimage.distance_transform_edt(~centres) * grid.cell_m <= 0.5 * geom.cleaning_width_m
    return float((near & reachable.floor).sum()) / float(reachable.floor.sum())


#: Bins (m) of :func:`missed_by_obstacle_distance`.
MISSED_DISTANCE_BINS_M = (0.0, 0.05, 0.10, 0.15, 0.20, 0.30, 0.50, math.inf)


def missed_by_obstacle_distance(
    covered: NDArray[np.uint8], reachable: ReachableFloor
) -> dict[str, float]:
    """The missed reachable floor as shares of the reachable floor, by the distance of each
    missed cell to the nearest obstacle (bins :data:`MISSED_DISTANCE_BINS_M`; keys like
    ``"0.05-0.10"``)."""
    grid = reachable.grid
    total = float(reachable.floor.sum())
    missed = reachable.floor & ~covered.astype(bool)
    dist = ndimage.distance_transform_edt(reachable.free) * grid.cell_m
    hist, _ = np.histogram(dist[missed], np.array(MISSED_DISTANCE_BINS_M))
    out = {}
    for (a, b), n in zip(itertools.pairwise(MISSED_DISTANCE_BINS_M), hist.tolist(), strict=True):
        key = f"{a:.2f}-{b:.2f}" if math.isfinite(b) else f">{a:.2f}"
        out[key] = round(n / total, 5) if total else 0.0
    return out
