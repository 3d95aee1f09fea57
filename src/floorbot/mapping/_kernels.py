"""Compiled kernels of the obstacle checks: the weighted DBSCAN core/border rule on a grid hash.

:func:`dense_mask` decides which points belong to DBSCAN clusters without building the clusters:
a point is in a cluster iff it is a core (the summed weight within ``eps`` reaches the
threshold) or lies within ``eps`` of a core; which cluster does not matter to the obstacle
checks. Neighbours are found through a grid hash of cells a little wider than ``eps`` (points
sorted by cell, three contiguous key ranges per point), and a pair is neighbours when
``dx * dx + dy * dy <= eps * eps``: the squared distance and the inclusive bound scikit-learn's
KD-tree uses for DBSCAN's radius query.
"""

from __future__ import annotations

import math

import numba
import numpy as np
from numpy.typing import NDArray


@numba.njit(cache=True)
def _range_sum(
    keys: NDArray[np.int64],
    order: NDArray[np.int64],
    points: NDArray[np.float64],
    weights: NDArray[np.float64],
    lo: int,
    hi: int,
    x: float,
    y: float,
    eps2: float,
    total: float,
    threshold: float,
) -> float:
    """``total`` plus the weights of the sorted points with keys in ``[lo, hi]`` within ``eps``
    of (x, y), stopping once the sum reaches ``threshold`` (the weights are >= 0, so a sum that
    reached it stays there: the core decision is the same as with the full sum)."""
    a = np.searchsorted(keys, lo, side="left")
    b = np.searchsorted(keys, hi, side="right")
    for s in range(a, b):
        j = order[s]
        dx = points[j, 0] - x
        dy = points[j, 1] - y
        if dx * dx + dy * dy <= eps2:
            total += weights[j]
            if total >= threshold:
                return total
    return total


@numba.njit(cache=True)
def _any_core(
    keys: NDArray[np.int64],
    order: NDArray[np.int64],
    points: NDArray[np.float64],
    core: NDArray[np.bool_],
    lo: int,
    hi: int,
    x: float,
    y: float,
    eps2: float,
) -> bool:
    """Whether a core among the sorted points with keys in ``[lo, hi]`` lies within ``eps``."""
    a = np.searchsorted(keys, lo, side="left")
    b = np.searchsorted(keys, hi, side="right")
    for s in range(a, b):
        j = order[s]
        if core[j]:
            dx = points[j, 0] - x
            dy = points[j, 1] - y
            if dx * dx + dy * dy <= eps2:
                return True
    return False


@numba.njit(cache=True)
def dense_mask(
    points: NDArray[np.float64], weights: NDArray[np.float64], eps: float, threshold: float
) -> NDArray[np.bool_]:
    """DBSCAN cluster membership (core or border point) of every point.

    Parameters
    ----------
    points : (M, 2) float64
    weights : (M,) float64
        Per-point weight (>= 0); the point itself counts (distance 0).
    eps : float
        Neighbourhood radius (inclusive).
    threshold : float
        A point is a core when its neighbours' summed weight is ``>= threshold``.

    Returns
    -------
    (M,) bool
        True for cores and for points within ``eps`` of a core (DBSCAN's ``labels_ != -1``).
    """
    n = points.shape[0]
    out = np.zeros(n, dtype=np.bool_)
    if n == 0:
        return out
    cell = eps * (1.0 + 1e-9)  # a neighbour within eps is never two cells away after rounding
    x0 = points[0, 0]
    y0 = points[0, 1]
    for i in range(n):
        x0 = min(x0, points[i, 0])
        y0 = min(y0, points[i, 1])
    cx = np.empty(n, dtype=np.int64)
    cy = np.empty(n, dtype=np.int64)
    ny = 0
    for i in range(n):
        cx[i] = math.floor((points[i, 0] - x0) / cell)
        cy[i] = math.floor((points[i, 1] - y0) / cell)
        ny = max(ny, cy[i])
    stride = ny + 3  # rows of the key space: cy + 1 in [1, ny + 1], so cy - 1 and cy + 1 fit
    keys = np.empty(n, dtype=np.int64)
    for i in range(n):
        keys[i] = (cx[i] + 1) * stride + cy[i] + 1
    order = np.argsort(keys, kind="mergesort")
    sorted_keys = keys[order]
    eps2 = eps * eps
    core = np.zeros(n, dtype=np.bool_)
    for i in range(n):
        x = points[i, 0]
        y = points[i, 1]
        total = 0.0
        for d in range(-1, 2):
            k = keys[i] + d * stride
            total = _range_sum(
                sorted_keys, order, points, weights, k - 1, k + 1, x, y, eps2, total, threshold
            )
            if total >= threshold:
                break
        core[i] = total >= threshold
    for i in range(n):
        if core[i]:
            out[i] = True
            continue
        x = points[i, 0]
        y = points[i, 1]
        for d in range(-1, 2):
            k = keys[i] + d * stride
            if _any_core(sorted_keys, order, points, core, k - 1, k + 1, x, y, eps2):
                out[i] = True
                break
    return out


@numba.njit(cache=True, inline="always")
def _along_across(
    points: NDArray[np.float64], i: int, sx: float, sy: float, c: float, s: float
) -> tuple[float, float]:
    """Along-track ``u = dx c + dy s`` and cross-track ``v = dy c - dx s`` of point ``i``
    relative to the start (numpy's ``-dx s + dy c`` is the same sum, so the same bits)."""
    dx = points[i, 0] - sx
    dy = points[i, 1] - sy
    return dx * c + dy * s, dy * c - dx * s


@numba.njit(cache=True)
def corridor_select(
    points: NDArray[np.float64],
    weights: NDArray[np.float64],
    sx: float,
    sy: float,
    c: float,
    s: float,
    half_width: float,
    behind: float,
    ahead: float,
) -> tuple[NDArray[np.int64], float]:
    """Ids of the points in a move's corridor and their summed weight (summed in id order).

    A point (:func:`_along_across`) is in the corridor when ``|v| < half_width`` and
    ``-behind < u < ahead``.
    """
    n = points.shape[0]
    ids = np.empty(n, dtype=np.int64)
    m = 0
    total = 0.0
    for i in range(n):
        u, v = _along_across(points, i, sx, sy, c, s)
        if abs(v) < half_width and u > -behind and u < ahead:
            ids[m] = i
            m += 1
            total += weights[i]
    return ids[:m], total


@numba.njit(cache=True)
def first_contact_min(
    points: NDArray[np.float64],
    mask: NDArray[np.bool_],
    sx: float,
    sy: float,
    c: float,
    sn: float,
    half_width: float,
    ignore_radius: float,
) -> float:
    """The smallest advance at which a disc of radius ``half_width`` sliding from the start
    along ``(c, sn)`` touches one of the points with ``mask`` set (inf: none); points behind
    the start or within ``ignore_radius`` of it never block (Figure 2.8)."""
    r2 = half_width * half_width
    ig2 = ignore_radius * ignore_radius
    best = np.inf
    for i in range(points.shape[0]):
        if not mask[i]:
            continue
        u, v = _along_across(points, i, sx, sy, c, sn)
        v2 = v * v
        if v2 < r2 and u > 0.0 and u * u + v2 > ig2:
            best = min(best, max(u - math.sqrt(r2 - v2), 0.0))
    return best


@numba.njit(cache=True)
def beam_cleared(
    points: NDArray[np.float64],
    weights: NDArray[np.float64],
    alive: NDArray[np.bool_],
    lo: int,
    before: int,
    hi: int,
    origins: NDArray[np.float64],
    hits: NDArray[np.float64],
    half_width: float,
    end_margin: float,
    max_weight: float,
    bx: float,
    by: float,
    body_radius: float,
) -> NDArray[np.int64]:
    """Ids in ``[lo, hi)`` of the live points no heavier than ``max_weight`` that lie within
    ``half_width`` of a beam's free stretch (ids below ``before`` only): from its origin to
    ``end_margin`` short of its hit (``origins``/``hits`` (B, 2), world frame); or within
    ``body_radius`` of (bx, by)."""
    nb = origins.shape[0]
    ux = np.empty(nb)
    uy = np.empty(nb)
    free = np.empty(nb)
    reach = body_radius
    for b in range(nb):
        dx = hits[b, 0] - origins[b, 0]
        dy = hits[b, 1] - origins[b, 1]
        t = math.sqrt(dx * dx + dy * dy)
        free[b] = t - end_margin
        if t > 0.0:
            ux[b], uy[b] = dx / t, dy / t
        else:
            ux[b], uy[b] = 1.0, 0.0
        ox, oy = origins[b, 0] - bx, origins[b, 1] - by
        reach = max(reach, math.sqrt(ox * ox + oy * oy) + t + half_width)
    r2 = body_radius * body_radius
    ids = np.empty(max(hi - lo, 0), dtype=np.int64)
    m = 0
    for i in range(lo, hi):
        if not alive[i] or weights[i] > max_weight:
            continue
        qx = points[i, 0] - bx
        qy = points[i, 1] - by
        if abs(qx) > reach or abs(qy) > reach:
            continue  # beyond every beam and the body
        if qx * qx + qy * qy < r2:
            ids[m] = i
            m += 1
            continue
        if i >= before:
            continue
        for b in range(nb):
            if free[b] <= 0.0:
                continue
            px = points[i, 0] - origins[b, 0]
            py = points[i, 1] - origins[b, 1]
            u = px * ux[b] + py * uy[b]
            if u <= 0.0 or u >= free[b]:
                continue
            if abs(px * uy[b] - py * ux[b]) < half_width:
                ids[m] = i
                m += 1
                break
    return ids[:m]
