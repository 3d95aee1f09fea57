"""The time-indexed obstacle map, TIOM (Section 2.3.2, Equations 2.1-2.5).

Obstacle points are stored in estimated world coordinates with a weight and the main-loop cycle
of their detection, in the order they were added (cycles never decrease). A timestamp set T
selects the points

    O_T = { o_i | exists t in T: |t - tau_i| < epsilon_tau }            (2.1), (2.2)

which for integer cycles are the points with tau in [t - epsilon_tau + 1, t + epsilon_tau - 1];
because the points are sorted by cycle, each t selects one contiguous index range (two binary
searches), and O_T is the union of the merged ranges.

The local obstacle set of node k is O'_k = O_{T'_k} with the joined timestamp set T'_k of
Equations (2.3)/(2.4): the timestamps of k and of every node k' of the same part with
d(k, k') < epsilon_d, sorted descending, de-duplicated and truncated to the 50 most recent.
T'_k is cached per node, together with O'_k. The T'_k entry of node k is dropped when a node k'
of the same part with d(k, k') < epsilon_d is created or visited (Equation 2.5, whose printed
l' means k'); the map reads those events from the topo-metric map's journal, so nobody has to
tell it. A cached O'_k grows by the new points that fall into T'_k's windows (new points only
ever have the latest cycles) and is rebuilt after a deletion.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.errors import InputError, MapIndexError
from floorbot.mapping import _kernels
from floorbot.mapping.checks import fast_obstacle_check
from floorbot.mapping.params import ObstacleMapParams
from floorbot.mapping.topo import TopoMap

PointsListener = Callable[[NDArray[np.float64]], None]


def joined_timestamp_list(
    timestamps: ArrayLike, dedup_gap_cycles: int, max_timestamps: int
) -> NDArray[np.int64]:
    """Sort, de-duplicate and truncate a joined timestamp set (Equation 2.4).

    The timestamps are sorted descending; walking down the list, a timestamp is dropped when it
    lies fewer than ``dedup_gap_cycles`` below the previous *kept* timestamp; the first
    ``max_timestamps`` kept ones remain. Comparing with the previous kept timestamp (rather than
    the previous one of the sorted list) is our choice, the dissertation's t'_{k,l-1} being
    ambiguous once elements are removed: it guarantees that every dropped timestamp lies within
    ``dedup_gap_cycles`` of a kept one, so its time window is nearly covered, whereas comparing
    with the raw predecessor would drop a whole chain of closely spaced timestamps (e.g. a node
    revisited every 5 cycles) except its first.

    Parameters
    ----------
    timestamps : (L,) array_like of int
        The union of T_k and the T_k' (any order, duplicates allowed).
    dedup_gap_cycles, max_timestamps : int

    Returns
    -------
    (L',) int64
        T'_k, strictly descending, L' <= max_timestamps.
    """
    desc = np.unique(np.asarray(timestamps, dtype=np.int64))[::-1]
    if len(desc) == 0:
        return desc
    if dedup_gap_cycles <= 1:
        return np.ascontiguousarray(desc[:max_timestamps])
    kept = [int(desc[0])]
    last = kept[0]
    for t in desc[1:].tolist():
        if last - t >= dedup_gap_cycles:
            kept.append(t)
            last = t
            if len(kept) == max_timestamps:
                break
    return np.array(kept, dtype=np.int64)


@dataclass(eq=False)
class _CacheEntry:
    times: NDArray[np.int64]  # T'_k
    points: NDArray[np.float64] | None = None
    weights: NDArray[np.float64] | None = None
    n_points: int = 0  # points in the map when O'_k was built
    deletions: int = 0  # deletion count when O'_k was built


def _readonly(a: np.ndarray) -> np.ndarray:
    a.flags.writeable = False
    return a


class ObstacleMap:
    """The time-indexed obstacle map (Section 2.3.2).

    Parameters
    ----------
    params : ObstacleMapParams, optional
    """

    def __init__(self, params: ObstacleMapParams | None = None) -> None:
        self.params = params or ObstacleMapParams()
        self._xy = np.empty((256, 2))
        self._w = np.empty(256)
        self._t = np.empty(256, dtype=np.int64)
        self._alive = np.empty(256, dtype=bool)
        self._n = 0
        self._n_deleted = 0
        self._listeners: list[PointsListener] = []
        self._cache: dict[int, _CacheEntry] = {}
        self._topo: TopoMap | None = None
        self._topo_cursor = 0
        #: Journal of deletions: one (D,) int64 array of point ids per deletion call.
        self.deletions: list[NDArray[np.int64]] = []

    @classmethod
    def from_arrays(
        cls,
        points_world: ArrayLike,
        weights: ArrayLike,
        cycles: ArrayLike,
        alive: ArrayLike,
        params: ObstacleMapParams | None = None,
    ) -> ObstacleMap:
        """Rebuild a map from its stored arrays (point ids = row order), e.g. from a file."""
        obs = cls(params)
        xy = np.asarray(points_world, dtype=np.float64).reshape(-1, 2)
        w = np.asarray(weights, dtype=np.float64)
        t = np.asarray(cycles, dtype=np.int64)
        a = np.asarray(alive, dtype=bool)
        n = len(xy)
        if not (len(w) == len(t) == len(a) == n):
            raise InputError("ObstacleMap.from_arrays", "arrays of different lengths")
        if n > 1 and np.any(np.diff(t) < 0):
            raise InputError("ObstacleMap.from_arrays", "cycles must not decrease", "cycles")
        cap = max(256, n)
        obs._xy = np.empty((cap, 2))
        obs._w, obs._t = np.empty(cap), np.empty(cap, dtype=np.int64)
        obs._alive = np.empty(cap, dtype=bool)
        obs._xy[:n], obs._w[:n], obs._t[:n], obs._alive[:n] = xy, w, t, a
        obs._n = n
        obs._n_deleted = int(n - a.sum())
        return obs

    # ------------------------------------------------------------------ storage
    @property
    def n_points(self) -> int:
        """Number of points ever added (deleted ones included; ids are 0..n_points-1)."""
        return self._n

    @property
    def n_alive(self) -> int:
        """Number of points not deleted."""
        return self._n - self._n_deleted

    @property
    def points_world(self) -> NDArray[np.float64]:
        """(N, 2) float64 positions of all points, deleted ones included (read-only view)."""
        return _readonly(self._xy[: self._n])

    @property
    def weights(self) -> NDArray[np.float64]:
        """(N,) float64 point weights (read-only view)."""
        return _readonly(self._w[: self._n])

    @property
    def cycles(self) -> NDArray[np.int64]:
        """(N,) int64 detection cycles tau, non-decreasing (read-only view)."""
        return _readonly(self._t[: self._n])

    @property
    def alive(self) -> NDArray[np.bool_]:
        """(N,) bool: False for deleted points (read-only view)."""
        return _readonly(self._alive[: self._n])

    @property
    def last_cycle(self) -> int | None:
        """Cycle of the most recent point, None if the map is empty."""
        return int(self._t[self._n - 1]) if self._n else None

    def add_listener(self, listener: PointsListener) -> None:
        """Call ``listener(points_world (K, 2))`` whenever points are added or deleted."""
        self._listeners.append(listener)

    def add_points(self, points_world: ArrayLike, weights: ArrayLike, cycle: int) -> None:
        """Add the obstacle points detected in ``cycle`` (Section 2.5.1).

        Parameters
        ----------
        points_world : (N, 2) array_like
            Estimated world positions (the robot-frame points composed with the estimated
            pose).
        weights : (N,) array_like
            Their weights, as the hardware boundary gives them (``SensorFrame.laser_weights``,
            ``ContactReading.weights``); positive.
        cycle : int
            Main-loop cycle; not earlier than the last cycle added.
        """
        xy = np.asarray(points_world, dtype=np.float64).reshape(-1, 2)
        w = np.asarray(weights, dtype=np.float64).reshape(-1)
        cycle = int(cycle)
        if len(w) != len(xy):
            raise InputError(
                "ObstacleMap.add_points", f"{len(xy)} points but {len(w)} weights", "weights"
            )
        if len(xy) == 0:
            return
        if not (np.all(np.isfinite(xy)) and np.all(np.isfinite(w)) and np.all(w > 0)):
            raise InputError(
                "ObstacleMap.add_points", "points must be finite and weights finite and > 0"
            )
        last = self.last_cycle
        if last is not None and cycle < last:
            raise InputError(
                "ObstacleMap.add_points", f"cycle {cycle} precedes the last cycle {last}", "cycle"
            )
        n, k = self._n, len(xy)
        if n + k > len(self._w):
            self._grow(n + k)
        self._xy[n : n + k] = xy
        self._w[n : n + k] = w
        self._t[n : n + k] = cycle
        self._alive[n : n + k] = True
        self._n = n + k
        for listener in self._listeners:
            listener(xy)

    def _grow(self, need: int) -> None:
        cap = max(need, 2 * len(self._w))
        for name in ("_xy", "_w", "_t", "_alive"):
            old = getattr(self, name)
            new = np.empty((cap, *old.shape[1:]), dtype=old.dtype)
            new[: self._n] = old[: self._n]
            setattr(self, name, new)

    # ------------------------------------------------------------------ Equations 2.1 / 2.2
    def _ranges(self, times: ArrayLike) -> list[tuple[int, int]]:
        """The merged, ascending index ranges [a, b) of the points of O_T (deleted included)."""
        t = np.asarray(times, dtype=np.int64).reshape(-1)
        n = self._n
        if n == 0 or len(t) == 0:
            return []
        reach = self.params.time_window_cycles - 1  # |t - tau| < eps  <=>  |t - tau| <= eps - 1
        cyc = self._t[:n]
        t = np.sort(t)
        lo = np.searchsorted(cyc, t - reach, side="left").tolist()
        hi = np.searchsorted(cyc, t + reach, side="right").tolist()
        # t ascending: lo and hi ascend too, and a window overlaps the union of the earlier
        # ones exactly when it starts before the previous one ends
        ranges: list[tuple[int, int]] = []
        for a, b in zip(lo, hi, strict=True):
            if ranges and a <= ranges[-1][1]:
                ranges[-1] = (ranges[-1][0], b)
            elif b > a:
                ranges.append((a, b))
        return ranges

    def indices_at_times(self, times: ArrayLike) -> NDArray[np.int64]:
        """Ids (ascending) of the live points of O_T (Equations 2.1/2.2).

        Parameters
        ----------
        times : (T,) array_like of int
            The timestamp set T (any order).
        """
        ranges = self._ranges(times)
        if not ranges:
            return np.zeros(0, dtype=np.int64)
        ids = np.concatenate([np.arange(a, b, dtype=np.int64) for a, b in ranges])
        if self._n_deleted:
            ids = ids[self._alive[ids]]
        return ids

    def _gather(
        self, ranges: list[tuple[int, int]]
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        # contiguous slices copy much faster than fancy indexing
        if not ranges:
            return np.zeros((0, 2)), np.zeros(0)
        if len(ranges) == 1:
            a, b = ranges[0]
            xy, w = self._xy[a:b].copy(), self._w[a:b].copy()
        else:
            xy = np.concatenate([self._xy[a:b] for a, b in ranges])
            w = np.concatenate([self._w[a:b] for a, b in ranges])
        if self._n_deleted:
            keep = np.concatenate([self._alive[a:b] for a, b in ranges])
            xy, w = xy[keep], w[keep]
        return xy, w

    def points_at_times(self, times: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """O_T for a timestamp set T (Equation 2.2).

        Returns
        -------
        points : (M, 2) float64
        weights : (M,) float64
        """
        return self._gather(self._ranges(times))

    # ------------------------------------------------------------------ Equations 2.3 - 2.5
    def _sync(self, topo: TopoMap) -> None:
        """Apply Equation (2.5) for the nodes created or visited since the last call."""
        if topo is not self._topo:
            self._topo = topo
            self._cache.clear()
            self._topo_cursor = len(topo.journal)
            return
        journal = topo.journal
        end = len(journal)
        if self._topo_cursor == end:
            return
        if self._cache:
            eps = self.params.join_distance_m
            parts = topo.node_parts
            xy = topo.positions
            for change in journal[self._topo_cursor : end]:
                if change.kind != "node" and change.kind != "visit":
                    continue
                k2 = change.a
                for k in topo.nodes_within(xy[k2], eps, part=int(parts[k2])).tolist():
                    self._cache.pop(k, None)
        self._topo_cursor = end

    def _joined(self, i: int, topo: TopoMap) -> _CacheEntry:
        entry = self._cache.get(i)
        if entry is not None:
            return entry
        p = self.params
        near = topo.nodes_within(
            topo.positions[i], p.join_distance_m, part=int(topo.node_parts[i]), strict=True
        )  # Equation (2.3): same part, d < epsilon_d
        times = joined_timestamp_list(
            topo.timestamps_of(near), p.dedup_gap_cycles, p.max_timestamps
        )
        entry = _CacheEntry(times)
        self._cache[i] = entry
        return entry

    def joined_timestamps(self, i: int, topo: TopoMap) -> NDArray[np.int64]:
        """T'_k of node ``i`` (Equations 2.3/2.4), cached until Equation (2.5) invalidates it.

        Returns
        -------
        (T,) int64
            Strictly descending, at most ``params.max_timestamps`` long.
        """
        if not 0 <= i < topo.n_nodes:
            raise MapIndexError(f"no node {i} (the map has {topo.n_nodes})")
        self._sync(topo)
        return _readonly(self._joined(int(i), topo).times.copy())

    def local_points(
        self, i: int, topo: TopoMap
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """O'_k = O_{T'_k} of node ``i`` (Section 2.3.2), cached.

        Returns
        -------
        points : (M, 2) float64, read-only
        weights : (M,) float64, read-only
        """
        if not 0 <= i < topo.n_nodes:
            raise MapIndexError(f"no node {i} (the map has {topo.n_nodes})")
        self._sync(topo)
        entry = self._joined(int(i), topo)
        if entry.points is None or entry.weights is None or entry.deletions != len(self.deletions):
            entry.points, entry.weights = self._gather(self._ranges(entry.times))
        elif entry.n_points < self._n:
            start = entry.n_points
            new_t = self._t[start : self._n]
            reach = self.params.time_window_cycles
            hit = (np.abs(new_t[:, None] - entry.times[None, :]) < reach).any(axis=1)
            hit &= self._alive[start : self._n]
            if hit.any():
                new = start + np.flatnonzero(hit)
                entry.points = np.concatenate([entry.points, self._xy[new]])
                entry.weights = np.concatenate([entry.weights, self._w[new]])
            else:
                entry.n_points = self._n
                return entry.points, entry.weights
        else:
            return entry.points, entry.weights
        entry.n_points = self._n
        entry.deletions = len(self.deletions)
        _readonly(entry.points)
        _readonly(entry.weights)
        return entry.points, entry.weights

    def reference_timestamps(
        self, nodes: Iterable[int], topo: TopoMap, current_cycle: int | None = None
    ) -> NDArray[np.int64]:
        """T_K of a reference node set K (Section 2.3.2.1): the union of the T'_k, plus the
        current cycle when following a path. Returned descending, without duplicates."""
        self._sync(topo)
        parts = [self._joined(int(self._check_node(k, topo)), topo).times for k in nodes]
        if current_cycle is not None:
            parts.append(np.array([int(current_cycle)], dtype=np.int64))
        if not parts:
            return np.zeros(0, dtype=np.int64)
        return np.unique(np.concatenate(parts))[::-1].copy()

    @staticmethod
    def _check_node(k: int, topo: TopoMap) -> int:
        if not 0 <= k < topo.n_nodes:
            raise MapIndexError(f"no node {k} (the map has {topo.n_nodes})")
        return k

    def reference_points(
        self, nodes: Sequence[int], topo: TopoMap, current_cycle: int | None = None
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """O = O_{T_K} for a reference node set K (Section 2.3.2.1).

        K is the node being approached plus ``current_cycle`` while following a path, or the
        most recently added node while driving a lane; with several nodes T_K is the union of
        their T'_k. A single node without a current cycle returns the cached O'_k.

        Returns
        -------
        points : (M, 2) float64
        weights : (M,) float64
        """
        nodes = list(nodes)
        if len(nodes) == 1 and current_cycle is None:
            return self.local_points(nodes[0], topo)
        return self.points_at_times(self.reference_timestamps(nodes, topo, current_cycle))

    def recent_points(
        self, now_cycle: int, window_cycles: int | None = None
    ) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Live points with ``now_cycle - tau < window_cycles`` (default
        ``params.fast_check_cycles``), e.g. for the fast check and VFH+ (Section 2.5.4.2).

        Returns
        -------
        points : (M, 2) float64
        weights : (M,) float64
        """
        window = self.params.fast_check_cycles if window_cycles is None else int(window_cycles)
        lo = int(np.searchsorted(self._t[: self._n], int(now_cycle) - window + 1, side="left"))
        sl = slice(lo, self._n)
        if self._n_deleted:
            ids = lo + np.flatnonzero(self._alive[sl])
            return self._xy[ids], self._w[ids]
        return self._xy[sl].copy(), self._w[sl].copy()

    def fast_check(self, xy: ArrayLike, now_cycle: int, robot_radius_m: float) -> bool:
        """The fast obstacle heuristic of Section 2.3.2.1: the live points of the last
        ``fast_check_cycles`` cycles within ``robot_radius_m + fast_check_margin_m`` of ``xy``
        weigh more than ``fast_check_weight`` in total."""
        p = self.params
        pts, w = self.recent_points(now_cycle, p.fast_check_cycles)
        return fast_obstacle_check(
            pts, w, xy, robot_radius_m + p.fast_check_margin_m, p.fast_check_weight
        )

    # ------------------------------------------------------------------ deletion
    def delete_points(self, ids: ArrayLike) -> int:
        """Delete points by id (they stay in the arrays with ``alive`` False).

        Returns
        -------
        int
            Number of points newly deleted.
        """
        idx = np.unique(np.asarray(ids, dtype=np.int64).reshape(-1))
        if len(idx) and (idx[0] < 0 or idx[-1] >= self._n):
            raise MapIndexError(f"point ids outside 0..{self._n - 1}")
        idx = idx[self._alive[idx]]
        if len(idx) == 0:
            return 0
        self._alive[idx] = False
        self._n_deleted += len(idx)
        self.deletions.append(idx)
        xy = self._xy[idx]
        for listener in self._listeners:
            listener(xy)
        return len(idx)

    def clear_beams(
        self,
        origins_world: ArrayLike,
        hits_world: ArrayLike,
        now_cycle: int,
        max_weight: float,
        before: int | None = None,
        body_xy: ArrayLike | None = None,
        body_radius_m: float = 0.0,
    ) -> int:
        """Delete the earlier points that laser beams passed through, and those under the
        robot's body (beam and footprint clearing, our design; parameters and rationale in
        :class:`ObstacleMapParams`).

        A beam from ``origins_world[b]`` that returned ``hits_world[b]`` crossed free floor up
        to ``beam_clear_end_margin_m`` short of the return; the live points of the last
        ``beam_clear_window_cycles`` cycles within ``beam_clear_half_width_m`` of that stretch
        are deleted, and so are those within ``body_radius_m`` of ``body_xy`` (where the body
        is, nothing stands at the lasers' height; the caller passes a radius somewhat below
        the robot's, so that points on an obstacle it touches stay). Only points that weigh at
        most ``max_weight`` (the laser points' weight) are deleted: contact points record
        obstacles the lasers may miss, such as glass. Spurious laser returns, which DBSCAN
        keeps once three of them fall within r_o (they gather along the beams of a robot
        driving straight), are the points this removes.

        Parameters
        ----------
        origins_world, hits_world : (B, 2) array_like
            Beam origins and returns (estimated world frame).
        now_cycle : int
        max_weight : float
        before : int, optional
            Beams clear only points with ids below this (default: all; pass the point count
            before this image's points were added, so they do not clear each other).
        body_xy : (2,) array_like, optional
            The robot's estimated position (no footprint clearing without it).
        body_radius_m : float

        Returns
        -------
        int
            Number of points deleted.
        """
        o = np.ascontiguousarray(origins_world, dtype=np.float64).reshape(-1, 2)
        h = np.ascontiguousarray(hits_world, dtype=np.float64).reshape(-1, 2)
        if len(o) != len(h):
            raise InputError(
                "ObstacleMap.clear_beams", f"{len(o)} origins but {len(h)} hits", "hits_world"
            )
        if self._n == 0:
            return 0
        if body_xy is None:
            bx, by, radius = 0.0, 0.0, 0.0
        else:
            q = np.asarray(body_xy, dtype=np.float64).reshape(2)
            bx, by, radius = float(q[0]), float(q[1]), float(body_radius_m)
        if radius <= 0.0 and len(o):
            bx, by = float(o[0, 0]), float(o[0, 1])
        p = self.params
        since = int(now_cycle) - p.beam_clear_window_cycles + 1
        lo = int(np.searchsorted(self._t[: self._n], since, side="left"))
        ids = _kernels.beam_cleared(
            self._xy,
            self._w,
            self._alive,
            lo,
            self._n if before is None else min(int(before), self._n),
            self._n,
            o,
            h,
            p.beam_clear_half_width_m,
            p.beam_clear_end_margin_m,
            float(max_weight),
            bx,
            by,
            radius,
        )
        return self.delete_points(ids) if len(ids) else 0

    def delete_points_near(
        self, xy: ArrayLike, radius_m: float, since_cycle: int | None = None
    ) -> int:
        """Delete the live points within ``radius_m`` of ``xy`` (with ``tau >= since_cycle`` if
        given): the automaton "rebuild the local obstacle map" (Section 2.5.4.2).

        Returns
        -------
        int
            Number of points deleted.
        """
        q = np.asarray(xy, dtype=np.float64).reshape(2)
        lo = 0
        if since_cycle is not None:
            lo = int(np.searchsorted(self._t[: self._n], int(since_cycle), side="left"))
        d2 = ((self._xy[lo : self._n] - q) ** 2).sum(axis=1)
        hit = lo + np.flatnonzero((d2 <= radius_m * radius_m) & self._alive[lo : self._n])
        return self.delete_points(hit)
