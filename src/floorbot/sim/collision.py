"""Flat obstacle geometry for the simulator: edge segments, a uniform grid index, numba kernels.

Per-step shapely calls are far too slow for a simulator that must run one 100 ms main-loop cycle
in well under a millisecond. The obstacle footprints returned by :meth:`World.obstacles` are
therefore flattened once into arrays of edge segments (exterior and interior rings of every
footprint polygon) with a per-segment material code, and indexed by a uniform grid of square
cells (compressed-sparse-row layout: ``cell_start[c]:cell_start[c + 1]`` are the slots of cell
``c`` in ``cell_items``). The kernels below take these arrays.

Frames: all coordinates here are world-frame metres ``(x, y)``. Grid cells are addressed as
``(ix, iy) = floor((x - x0) / cell), floor((y - y0) / cell)`` and flattened as ``iy * nx + ix``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray

from floorbot.world.model import Obstacle2D

#: Material codes of segments. ``MAT_ORDINARY`` is seen by the lasers, ``MAT_GLASS`` lets the
#: beam pass (it continues to whatever lies behind), ``MAT_ABSORB`` (chrome deflects, velvet
#: absorbs) ends the beam without a reading (Section 2.3.2.3).
MAT_ORDINARY = 0
MAT_GLASS = 1
MAT_ABSORB = 2

_MATERIAL_CODES = {"ordinary": MAT_ORDINARY, "glass": MAT_GLASS, "chrome": MAT_ABSORB}
_MATERIAL_CODES["velvet"] = MAT_ABSORB


@dataclass(frozen=True, eq=False)
class SegmentIndex:
    """Edge segments of a set of obstacle footprints with a uniform grid index.

    Attributes
    ----------
    segments : (M, 4) float64
        ``(x_a, y_a, x_b, y_b)`` of every edge, world frame.
    material : (M,) int64
        Material code per segment (``MAT_*``).
    meta : (5,) float64
        ``(x0, y0, cell_m, nx, ny)`` of the grid.
    cell_start : (nx * ny + 1,) int64
        CSR offsets into ``cell_items``.
    cell_items : (K,) int64
        Segment ids per cell.
    """

    segments: NDArray[np.float64]
    material: NDArray[np.int64]
    meta: NDArray[np.float64]
    cell_start: NDArray[np.int64]
    cell_items: NDArray[np.int64]

    @property
    def n_segments(self) -> int:
        """Number of segments."""
        return int(self.segments.shape[0])


def segments_from_obstacles(obstacles: tuple[Obstacle2D, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Flatten obstacle footprints to edge segments.

    Parameters
    ----------
    obstacles : tuple of Obstacle2D
        Footprints from :meth:`World.obstacles`.

    Returns
    -------
    segments : (M, 4) float64
        Edges ``(x_a, y_a, x_b, y_b)`` of all exterior and interior rings.
    material : (M,) int64
        Material code of each edge (unknown materials count as ordinary).
    """
    segs: list[np.ndarray] = []
    mats: list[np.ndarray] = []
    for ob in obstacles:
        geoms = getattr(ob.polygon, "geoms", [ob.polygon])
        for poly in geoms:
            if poly.is_empty:
                continue
            for ring in (poly.exterior, *poly.interiors):
                c = np.asarray(ring.coords, dtype=np.float64)[:, :2]
                if len(c) < 2:
                    continue
                e = np.hstack([c[:-1], c[1:]])
                keep = np.hypot(e[:, 2] - e[:, 0], e[:, 3] - e[:, 1]) > 1e-12
                segs.append(e[keep])
                mats.append(np.full(int(keep.sum()), _MATERIAL_CODES.get(ob.material, 0)))
    if not segs:
        return np.zeros((0, 4)), np.zeros(0, dtype=np.int64)
    return np.vstack(segs), np.concatenate(mats).astype(np.int64)


def build_index(
    segments: np.ndarray,
    material: np.ndarray,
    bounds: tuple[float, float, float, float],
    cell_m: float = 0.5,
) -> SegmentIndex:
    """Build the uniform grid index of ``segments`` over ``bounds`` (expanded by one cell).

    A segment is listed in every cell its bounding box touches; queries therefore look up the
    cells of their own bounding box and may see a segment more than once (harmless for minima).
    """
    if cell_m <= 0:
        raise ValueError(f"cell_m must be positive, got {cell_m}")
    x0, y0 = bounds[0] - cell_m, bounds[1] - cell_m
    nx = max(1, math.ceil((bounds[2] - bounds[0]) / cell_m) + 2)
    ny = max(1, math.ceil((bounds[3] - bounds[1]) / cell_m) + 2)
    buckets: list[list[int]] = [[] for _ in range(nx * ny)]
    for i, (xa, ya, xb, yb) in enumerate(segments):
        ix0 = min(max(math.floor((min(xa, xb) - x0) / cell_m), 0), nx - 1)
        ix1 = min(max(math.floor((max(xa, xb) - x0) / cell_m), 0), nx - 1)
        iy0 = min(max(math.floor((min(ya, yb) - y0) / cell_m), 0), ny - 1)
        iy1 = min(max(math.floor((max(ya, yb) - y0) / cell_m), 0), ny - 1)
        for iy in range(iy0, iy1 + 1):
            for ix in range(ix0, ix1 + 1):
                buckets[iy * nx + ix].append(i)
    counts = np.array([len(b) for b in buckets], dtype=np.int64)
    cell_start = np.zeros(nx * ny + 1, dtype=np.int64)
    np.cumsum(counts, out=cell_start[1:])
    items = np.array([i for b in buckets for i in b], dtype=np.int64)
    meta = np.array([x0, y0, cell_m, nx, ny], dtype=np.float64)
    return SegmentIndex(
        np.ascontiguousarray(segments, dtype=np.float64),
        np.ascontiguousarray(material, dtype=np.int64),
        meta,
        cell_start,
        items,
    )


def index_obstacles(
    obstacles: tuple[Obstacle2D, ...],
    bounds: tuple[float, float, float, float],
    cell_m: float = 0.5,
) -> SegmentIndex:
    """:func:`segments_from_obstacles` followed by :func:`build_index`."""
    segs, mats = segments_from_obstacles(obstacles)
    return build_index(segs, mats, bounds, cell_m)


# ---------------------------------------------------------------------- numba kernels
@njit(cache=True)
def _cell_range(lo: float, hi: float, origin: float, cell: float, n: int) -> tuple[int, int]:
    i0 = math.floor((lo - origin) / cell)
    i1 = math.floor((hi - origin) / cell)
    i0 = min(max(i0, 0), n - 1)
    i1 = min(max(i1, 0), n - 1)
    return i0, i1


@njit(cache=True)
def _point_segment(
    px: float, py: float, ax: float, ay: float, bx: float, by: float
) -> tuple[float, float, float]:
    """Distance from p to segment ab and the closest point."""
    ex, ey = bx - ax, by - ay
    ll = ex * ex + ey * ey
    t = ((px - ax) * ex + (py - ay) * ey) / ll if ll > 0.0 else 0.0
    t = min(max(t, 0.0), 1.0)
    cx, cy = ax + t * ex, ay + t * ey
    return math.hypot(px - cx, py - cy), cx, cy


@njit(cache=True)
def nearest_obstacle(
    px: float,
    py: float,
    search_m: float,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> tuple[float, float, float]:
    """Distance from a point to the nearest segment within ``search_m``, and its closest point.

    Returns ``(search_m, nan, nan)`` if no segment lies within ``search_m`` (a lower bound).
    """
    x0, y0, cell = meta[0], meta[1], meta[2]
    nx, ny = int(meta[3]), int(meta[4])
    ix0, ix1 = _cell_range(px - search_m, px + search_m, x0, cell, nx)
    iy0, iy1 = _cell_range(py - search_m, py + search_m, y0, cell, ny)
    best, bx, by = search_m, math.nan, math.nan
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * nx + ix
            for k in range(cell_start[c], cell_start[c + 1]):
                s = cell_items[k]
                d, cx, cy = _point_segment(px, py, segs[s, 0], segs[s, 1], segs[s, 2], segs[s, 3])
                if d < best:
                    best, bx, by = d, cx, cy
    return best, bx, by


@njit(cache=True)
def _circle_entry(px: float, py: float, dx: float, dy: float, cx: float, cy: float, r: float):
    """Smallest t >= 0 at which p + t d enters the disc (c, r); inf if never."""
    fx, fy = px - cx, py - cy
    a = dx * dx + dy * dy
    b = fx * dx + fy * dy
    c = fx * fx + fy * fy - r * r
    if b >= 0.0 or a == 0.0:
        return math.inf
    disc = b * b - a * c
    if disc < 0.0:
        return math.inf
    t = (-b - math.sqrt(disc)) / a
    return max(t, 0.0)


@njit(cache=True)
def _capsule_entry(
    px: float,
    py: float,
    dx: float,
    dy: float,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    r: float,
) -> float:
    """Smallest t in [0, inf) at which the disc centre p + t d comes within r of segment ab.

    Only approaching motion counts: a disc already within r that moves away (or parallel) is
    not blocked; one that moves closer is blocked at t = 0.
    """
    d0, qx, qy = _point_segment(px, py, ax, ay, bx, by)
    if d0 < r:
        # Already inside the inflated segment (only by floating-point drift): block approach.
        if d0 <= 0.0:
            return 0.0
        if (px - qx) * dx + (py - qy) * dy < -1e-9 * d0 * math.hypot(dx, dy):
            return 0.0
        return math.inf
    ex, ey = bx - ax, by - ay
    length = math.hypot(ex, ey)
    best = math.inf
    if length > 0.0:
        mx, my = -ey / length, ex / length
        s0 = (px - ax) * mx + (py - ay) * my
        ds = dx * mx + dy * my
        if s0 < 0.0:
            s0, ds = -s0, -ds
        if ds < 0.0:
            # s0 < r here only by rounding (d0 >= r) or beyond the segment's ends (u check)
            t = max(s0 - r, 0.0) / (-ds)
            hx, hy = px + t * dx - ax, py + t * dy - ay
            u = (hx * ex + hy * ey) / length
            if 0.0 <= u <= length:
                best = t
    ta = _circle_entry(px, py, dx, dy, ax, ay, r)
    tb = _circle_entry(px, py, dx, dy, bx, by, r)
    return min(best, ta, tb)


@njit(cache=True)
def sweep_circle(
    px: float,
    py: float,
    dx: float,
    dy: float,
    r: float,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> float:
    """Fraction ``t`` in [0, 1] of the displacement ``d`` a disc of radius r can travel freely."""
    length = math.hypot(dx, dy)
    if length == 0.0:
        return 1.0
    x0, y0, cell = meta[0], meta[1], meta[2]
    nx, ny = int(meta[3]), int(meta[4])
    ix0, ix1 = _cell_range(min(px, px + dx) - r, max(px, px + dx) + r, x0, cell, nx)
    iy0, iy1 = _cell_range(min(py, py + dy) - r, max(py, py + dy) + r, y0, cell, ny)
    tmin = 1.0
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * nx + ix
            for k in range(cell_start[c], cell_start[c + 1]):
                s = cell_items[k]
                t = _capsule_entry(
                    px, py, dx, dy, segs[s, 0], segs[s, 1], segs[s, 2], segs[s, 3], r
                )
                if t < tmin:
                    tmin = t
    return tmin


@njit(cache=True)
def move_disc(
    px: float,
    py: float,
    dx: float,
    dy: float,
    r: float,
    skin: float,
    slide: float,
    segs: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> tuple[float, float, bool]:
    """Move a disc by ``d`` until contact, then slide along the obstacle.

    The disc (radius ``r``) moves along ``d`` until it comes within ``r + skin`` of a segment;
    the remaining displacement's tangential part, scaled by ``slide`` in [0, 1], is then tried
    once more. A final check guarantees that the disc never ends closer than ``r`` to any
    segment: if it would (floating-point corner cases), it stays where it was.

    Returns
    -------
    (x, y, blocked)
        New centre and whether any part of the motion was blocked.
    """
    rc = r + skin
    length = math.hypot(dx, dy)
    if length == 0.0:
        return px, py, False
    t = sweep_circle(px, py, dx, dy, rc, segs, meta, cell_start, cell_items)
    if t >= 1.0:
        nx_, ny_ = px + dx, py + dy
        blocked = False
    else:
        blocked = True
        nx_, ny_ = px + t * dx, py + t * dy
        rem_x, rem_y = (1.0 - t) * dx * slide, (1.0 - t) * dy * slide
        d, qx, qy = nearest_obstacle(nx_, ny_, rc + 1e-3, segs, meta, cell_start, cell_items)
        if slide > 0.0 and not math.isnan(qx) and d > 0.0:
            nnx, nny = (nx_ - qx) / d, (ny_ - qy) / d
            dot = rem_x * nnx + rem_y * nny
            if dot < 0.0:
                rem_x -= dot * nnx
                rem_y -= dot * nny
            t2 = sweep_circle(nx_, ny_, rem_x, rem_y, rc, segs, meta, cell_start, cell_items)
            nx_, ny_ = nx_ + t2 * rem_x, ny_ + t2 * rem_y
    dfin, _, _ = nearest_obstacle(nx_, ny_, r, segs, meta, cell_start, cell_items)
    if dfin < r:
        return px, py, True
    return nx_, ny_, blocked


@njit(cache=True)
def cast_ray(
    ox: float,
    oy: float,
    ux: float,
    uy: float,
    max_len: float,
    segs: np.ndarray,
    material: np.ndarray,
    meta: np.ndarray,
    cell_start: np.ndarray,
    cell_items: np.ndarray,
) -> tuple[float, int]:
    """First hit of the ray ``o + t u`` (unit ``u``, ``0 < t <= max_len``) on a non-glass segment.

    Glass segments are transparent (skipped). Returns ``(t, material)``; ``(inf, -1)`` if nothing
    is hit within ``max_len``.
    """
    x0, y0, cell = meta[0], meta[1], meta[2]
    nx, ny = int(meta[3]), int(meta[4])
    ex_, ey_ = ox + ux * max_len, oy + uy * max_len
    ix0, ix1 = _cell_range(min(ox, ex_), max(ox, ex_), x0, cell, nx)
    iy0, iy1 = _cell_range(min(oy, ey_), max(oy, ey_), y0, cell, ny)
    best, best_mat = math.inf, -1
    for iy in range(iy0, iy1 + 1):
        for ix in range(ix0, ix1 + 1):
            c = iy * nx + ix
            for k in range(cell_start[c], cell_start[c + 1]):
                s = cell_items[k]
                if material[s] == MAT_GLASS:
                    continue
                ax, ay = segs[s, 0], segs[s, 1]
                sx, sy = segs[s, 2] - ax, segs[s, 3] - ay
                den = ux * sy - uy * sx
                if den == 0.0:
                    continue
                wx, wy = ax - ox, ay - oy
                t = (wx * sy - wy * sx) / den
                v = (wx * uy - wy * ux) / den
                if 0.0 < t <= max_len and 0.0 <= v <= 1.0 and t < best:
                    best, best_mat = t, material[s]
    return best, best_mat


# ---------------------------------------------------------------------- rasterisation
@njit(cache=True)
def _fill_triangle(
    grid: np.ndarray,
    ax: float,
    ay: float,
    bx: float,
    by: float,
    cx: float,
    cy: float,
    gx0: float,
    gy0: float,
    cell: float,
) -> None:
    """Set every grid cell whose centre lies in triangle abc (edges inclusive) to 1."""
    nrow, ncol = grid.shape
    area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    if area == 0.0:
        return
    if area < 0.0:
        bx, by, cx, cy = cx, cy, bx, by
        area = -area
    eps = -1e-9 * area
    c0 = max(math.floor((min(ax, bx, cx) - gx0) / cell - 0.5), 0)
    c1 = min(math.ceil((max(ax, bx, cx) - gx0) / cell - 0.5), ncol - 1)
    r0 = max(math.floor((min(ay, by, cy) - gy0) / cell - 0.5), 0)
    r1 = min(math.ceil((max(ay, by, cy) - gy0) / cell - 0.5), nrow - 1)
    for row in range(r0, r1 + 1):
        py = gy0 + (row + 0.5) * cell
        for col in range(c0, c1 + 1):
            px = gx0 + (col + 0.5) * cell
            w0 = (bx - ax) * (py - ay) - (by - ay) * (px - ax)
            w1 = (cx - bx) * (py - by) - (cy - by) * (px - bx)
            w2 = (ax - cx) * (py - cy) - (ay - cy) * (px - cx)
            if w0 >= eps and w1 >= eps and w2 >= eps:
                grid[row, col] = 1


@njit(cache=True)
def sweep_segment_raster(
    grid: np.ndarray,
    ax0: float,
    ay0: float,
    bx0: float,
    by0: float,
    ax1: float,
    ay1: float,
    bx1: float,
    by1: float,
    gx0: float,
    gy0: float,
    cell: float,
) -> None:
    """Mark the cells swept by a line segment moving from ``a0 b0`` to ``a1 b1``.

    The swept region is the quadrilateral ``a0 b0 b1 a1`` (two triangles) unless the two
    segment positions cross (a turn on the spot), in which case it is the two triangles that
    meet at the crossing point. Grid rows index y, columns index x; cell ``(row, col)`` has its
    centre at ``(gx0 + (col + 0.5) cell, gy0 + (row + 0.5) cell)``.
    """
    ex0, ey0 = bx0 - ax0, by0 - ay0
    ex1, ey1 = bx1 - ax1, by1 - ay1
    den = ex0 * ey1 - ey0 * ex1
    if den != 0.0:
        wx, wy = ax1 - ax0, ay1 - ay0
        s = (wx * ey1 - wy * ex1) / den
        u = (wx * ey0 - wy * ex0) / den
        if 0.0 < s < 1.0 and 0.0 < u < 1.0:
            xx, xy = ax0 + s * ex0, ay0 + s * ey0
            _fill_triangle(grid, xx, xy, bx0, by0, bx1, by1, gx0, gy0, cell)
            _fill_triangle(grid, xx, xy, ax0, ay0, ax1, ay1, gx0, gy0, cell)
            return
    _fill_triangle(grid, ax0, ay0, bx0, by0, bx1, by1, gx0, gy0, cell)
    _fill_triangle(grid, ax0, ay0, bx1, by1, ax1, ay1, gx0, gy0, cell)
