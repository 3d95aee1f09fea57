"""Obstacle checks on sets of obstacle points (Section 2.3.2.1).

Pure functions of point arrays, so that planners and automatons can apply them to any obstacle
set they assemble (O'_k, O_{T_K}, the recent points).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.spatial import cKDTree

from floorbot.errors import InputError
from floorbot.mapping import _kernels
from floorbot.mapping.params import ObstacleMapParams


def _points(points: ArrayLike, name: str) -> NDArray[np.float64]:
    pts = np.asarray(points, dtype=np.float64)
    if pts.ndim != 2 or pts.shape[1] != 2:
        if pts.size == 0:
            return pts.reshape(0, 2)
        raise InputError(name, f"expected (M, 2) points, got shape {pts.shape}", "points")
    return pts


def dense_obstacle_mask(
    points: ArrayLike, weights: ArrayLike, radius_m: float = 0.10, min_weight: float = 2.0
) -> NDArray[np.bool_]:
    """Which points belong to dense obstacle clusters (weighted DBSCAN, Section 2.3.2.1).

    A point is a cluster core when the summed weight of the points within ``radius_m`` of it
    (itself included, distance <= radius) reaches ``min_weight`` (w_min = 2.0 within
    r_o = 10 cm); cores and the points within ``radius_m`` of a core form clusters; the rest are
    isolated points that the robot ignores (Figure 2.7). The condition is that of
    scikit-learn's ``DBSCAN(eps=radius_m, min_samples=1).fit(points, sample_weight=weights /
    min_weight)`` (``labels_ != -1``), and, when all points weigh the same w (lasers only), of
    ``DBSCAN(eps=radius_m, min_samples=ceil(min_weight / w))`` without weights (the same
    condition up to rounding at exact ties). It is evaluated by a compiled grid-hash kernel
    (:func:`floorbot.mapping._kernels.dense_mask`) rather than by scikit-learn, whose fixed
    cost of about 1.5 ms per call (validation, tree, joblib dispatch) dominated the robot's
    per-cycle checks on sets of tens to hundreds of points; the tests compare the two.

    Parameters
    ----------
    points : (M, 2) array_like
        Obstacle points, world frame.
    weights : (M,) array_like
        Their weights (> 0).
    radius_m, min_weight : float

    Returns
    -------
    (M,) bool
        True for points in clusters (the set O-hat).
    """
    pts = _points(points, "dense_obstacle_mask")
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    if len(w) != len(pts):
        raise InputError("dense_obstacle_mask", f"{len(pts)} points but {len(w)} weights")
    if not (radius_m > 0 and min_weight > 0):
        raise InputError("dense_obstacle_mask", "radius_m and min_weight must be > 0")
    if len(pts) == 0:
        return np.zeros(0, dtype=bool)
    if not np.all(w >= 0):
        raise InputError("dense_obstacle_mask", "weights must be >= 0", "weights")
    pts = np.ascontiguousarray(pts)
    if np.all(w == w[0]):
        count = max(1, math.ceil(min_weight / float(w[0]) - 1e-12))
        return _kernels.dense_mask(pts, np.ones(len(pts)), float(radius_m), float(count))
    return _kernels.dense_mask(pts, np.ascontiguousarray(w / min_weight), float(radius_m), 1.0)


def swept_free_length(
    start_xy: ArrayLike,
    heading_rad: float,
    length_m: float,
    points: ArrayLike,
    half_width_m: float,
    ignore_radius_m: float,
) -> float:
    """Maximum obstacle-free distance l_min of a straight move (Section 2.3.2.1, Figure 2.8).

    The robot, a disc of radius ``half_width_m`` (r_r), moves from ``start_xy`` along
    ``heading_rad``; the area it covers is the rectangle of width 2 r_r and length l with the
    disc at both ends. A point at distance u along the move and v across it (|v| < r_r) is hit
    once the centre has advanced ``max(u - sqrt(r_r^2 - v^2), 0)``; points behind the centre
    (u <= 0) never block, since the robot moves away from them, and points within
    ``ignore_radius_m`` (0.6 r_r) of the start are ignored, since the robot already stands
    there (a point ahead inside the cover beyond 0.6 r_r gives l_min = 0).

    Parameters
    ----------
    start_xy : (2,) array_like
        Start position (world frame, estimated).
    heading_rad : float
        Direction of the move.
    length_m : float
        Planned length l (>= 0).
    points : (M, 2) array_like
        Obstacle points (usually the dense set O-hat).
    half_width_m : float
        r_r.
    ignore_radius_m : float
        Points at distance <= this from the start are ignored.

    Returns
    -------
    float
        l_min in [0, length_m]; ``length_m`` when the move is free.
    """
    if not (math.isfinite(length_m) and length_m >= 0):
        raise InputError("swept_free_length", f"length must be >= 0, got {length_m!r}", "length_m")
    pts = _points(points, "swept_free_length")
    first = _first_contact(start_xy, heading_rad, pts, half_width_m, ignore_radius_m)
    return min(float(length_m), float(first.min())) if len(first) else float(length_m)


def _first_contact(
    start_xy: ArrayLike,
    heading_rad: float,
    pts: NDArray[np.float64],
    half_width_m: float,
    ignore_radius_m: float,
) -> NDArray[np.float64]:
    """(M,) distance the centre advances before the robot touches each point (inf: never)."""
    s = np.asarray(start_xy, dtype=np.float64).reshape(2)
    rel = pts - s
    c, sn = math.cos(heading_rad), math.sin(heading_rad)
    u = rel[:, 0] * c + rel[:, 1] * sn
    v = -rel[:, 0] * sn + rel[:, 1] * c
    r2 = half_width_m * half_width_m
    v2 = v * v
    hit = (v2 < r2) & (u > 0) & (u * u + v2 > ignore_radius_m * ignore_radius_m)
    first = np.full(len(pts), np.inf)
    first[hit] = np.maximum(u[hit] - np.sqrt(r2 - v2[hit]), 0.0)
    return first


def fast_obstacle_check(
    points: ArrayLike, weights: ArrayLike, xy: ArrayLike, radius_m: float, min_weight: float
) -> bool:
    """The fast heuristic of Section 2.3.2.1: True if the points within ``radius_m`` of ``xy``
    (distance <= radius; r_r + 10 cm on the robot) weigh more than ``min_weight`` in total.

    Parameters
    ----------
    points : (M, 2) array_like
        Usually the points of the last 70 cycles.
    weights : (M,) array_like
    xy : (2,) array_like
        Estimated robot position.
    radius_m, min_weight : float
    """
    pts = _points(points, "fast_obstacle_check")
    if len(pts) == 0:
        return False
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    q = np.asarray(xy, dtype=np.float64).reshape(2)
    d2 = (pts[:, 0] - q[0]) ** 2 + (pts[:, 1] - q[1]) ** 2
    return bool(w[d2 <= radius_m * radius_m].sum() > min_weight)


def obstacle_free_length(
    points: ArrayLike,
    weights: ArrayLike,
    start_xy: ArrayLike,
    heading_rad: float,
    length_m: float,
    robot_radius_m: float,
    params: ObstacleMapParams | None = None,
) -> float:
    """The obstacle check of a straight move on an obstacle set O (Section 2.3.2.1): DBSCAN
    removes isolated points (:func:`dense_obstacle_mask`), then the swept area is checked
    (:func:`swept_free_length`, ignoring points within ``sweep_ignore_factor`` r_r of the start).

    Only the points the robot would touch within ``length_m`` (the candidates) can limit the
    move, and whether a candidate belongs to a cluster depends only on the points within 2 r_o
    of it (it is in a cluster iff a core lies within r_o of it, and whether that core is one
    depends on the points within r_o of the core). So DBSCAN runs on the candidates'
    2 r_o-neighbourhood alone, and not at all when nothing lies in the swept area: the same
    result as DBSCAN on all of O (tested), at a fraction of the cost.

    Parameters
    ----------
    points : (M, 2) array_like
        The obstacle set O (e.g. :meth:`ObstacleMap.reference_points`).
    weights : (M,) array_like
    start_xy : (2,) array_like
    heading_rad, length_m : float
    robot_radius_m : float
        r_r.
    params : ObstacleMapParams, optional
        r_o, w_min and the ignore factor.

    Returns
    -------
    float
        l_min in [0, length_m].
    """
    p = params or ObstacleMapParams()
    pts = _points(points, "obstacle_free_length")
    w = np.asarray(weights, dtype=np.float64).reshape(-1)
    if len(w) != len(pts):
        raise InputError("obstacle_free_length", f"{len(pts)} points but {len(w)} weights")
    if not (math.isfinite(length_m) and length_m >= 0):
        raise InputError(
            "obstacle_free_length", f"length must be >= 0, got {length_m!r}", "length_m"
        )
    first = _first_contact(
        start_xy, heading_rad, pts, robot_radius_m, p.sweep_ignore_factor * robot_radius_m
    )
    cand = np.flatnonzero(first < length_m)
    if len(cand) == 0:
        return float(length_m)
    bound = 2.0 * p.cluster_radius_m * (1.0 + 1e-9)  # inclusive, as DBSCAN's eps
    gap, _ = cKDTree(pts[cand]).query(pts, distance_upper_bound=bound)
    near = np.flatnonzero(np.isfinite(gap))  # contains every candidate (gap 0)
    dense = dense_obstacle_mask(pts[near], w[near], p.cluster_radius_m, p.min_cluster_weight)
    blocking = first[near][dense]
    return min(float(length_m), float(blocking.min())) if len(blocking) else float(length_m)


def corridor_free_length(
    points: NDArray[np.float64],
    weights: NDArray[np.float64],
    start_xy: NDArray[np.float64],
    heading_rad: float,
    length_m: float,
    robot_radius_m: float,
    params: ObstacleMapParams,
) -> float:
    """The robot's check of a straight move on an obstacle set O (Section 2.3.2.1, Figure 2.8):
    the points of O are first restricted to the swept corridor widened by twice the DBSCAN
    radius (``|v| < r_r + 2 r_o``, ``-2 r_o < u < l + r_r + 2 r_o``: the cluster membership of a
    point the robot could touch depends only on points within 2 r_o of it), the move is free
    when the corridor's points cannot reach w_min together, else the dense clusters among them
    (:func:`dense_obstacle_mask`) block it (:func:`swept_free_length`, ignoring points within
    ``sweep_ignore_factor`` r_r of the start).

    The corridor and the sweep run in compiled kernels; the arithmetic is that of the numpy
    formulation (the corridor with ``numpy.cos``/``numpy.sin`` of the heading, the sweep with
    ``math.cos``/``math.sin``), and a corridor weight within 1e-9 of w_min is summed again by
    numpy, so the result is the same to the bit.

    Parameters
    ----------
    points : (M, 2) float64
        The obstacle set O (e.g. :meth:`ObstacleMap.reference_points`).
    weights : (M,) float64
    start_xy : (2,) float64
    heading_rad, length_m : float
    robot_radius_m : float
        r_r.
    params : ObstacleMapParams
        r_o, w_min and the ignore factor.

    Returns
    -------
    float
        l_min in [0, length_m].
    """
    length = float(length_m)
    if len(points) == 0:
        return length
    r_o, w_min = params.cluster_radius_m, params.min_cluster_weight
    margin = robot_radius_m + 2.0 * r_o
    start = np.asarray(start_xy, dtype=np.float64)
    sx, sy = float(start[0]), float(start[1])
    pts = np.ascontiguousarray(points, dtype=np.float64)
    w = np.ascontiguousarray(weights, dtype=np.float64)
    ids, total = _kernels.corridor_select(
        pts,
        w,
        sx,
        sy,
        float(np.cos(heading_rad)),
        float(np.sin(heading_rad)),
        margin,
        2.0 * r_o,
        length + margin,
    )
    if len(ids) == 0:
        return length
    if abs(total - w_min) <= 1e-9 * w_min:
        total = float(w[ids].sum())  # numpy's summation order decides a near tie
    if total < w_min:
        return length
    dense = dense_obstacle_mask(pts[ids], w[ids], r_o, w_min)
    first = _kernels.first_contact_min(
        pts[ids],
        dense,
        sx,
        sy,
        math.cos(heading_rad),
        math.sin(heading_rad),
        robot_radius_m,
        params.sweep_ignore_factor * robot_radius_m,
    )
    return min(length, first)
