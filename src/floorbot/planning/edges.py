"""Edge lanes: closing the uncleaned strips along obstacles once no part-lane is left.

The part-lane planner of Section 2.4.2 leaves strips along walls and furniture: lanes end where
the previous lane started (Figure 2.24), the last lane beside a wall parallel to the lanes lies
up to ``delta_l`` from it, and the 30 cm orifice across the robot's centre never reaches the
floor in front of a lane that stops at an obstacle. The dissertation leaves complete coverage
open (Section 2.7); this module is our design, not the dissertation's.

:class:`EdgePlanner` works on what the robot knows: its maps and its own estimated trajectory.

1. Obstacle points (the whole time-indexed obstacle map, merged into 2 cm cells and cleaned by
   the DBSCAN of Section 2.3.2.1) and the map nodes are rasterised on a grid.
2. Feasible robot centres keep ``r_r + clearance`` from every obstacle point and lie within
   ``known_radius_m`` of a node (the explored floor); only the component connected to the
   robot counts (:func:`robot_component`).
3. The floor the robot could clean is every cell within half the cleaning width of a feasible
   centre; the floor it has cleaned is the orifice (a segment of the cleaning width across the
   centre) swept along its estimated trajectory. Their difference, without the strips of edge
   lanes already tried, is the gap.
4. Each gap component of at least ``min_gap_m2`` proposes straight lanes: for the principal axis
   of the component and the map's lane directions (and their normals), every lateral offset in
   1 cm steps and every run of feasible centres along it; a lane's gain is the gap area its
   orifice strip covers.
5. The lane of best ``gain / (travel + length + turn cost)`` is returned if it gains at least
   ``min_gain_m2`` and the ratio is at least ``min_ratio_m2_per_m``; travel is the straight
   distance from the robot to the nearer lane end (the lane is driven from there).

Each returned lane's strip joins the tried strips whether or not the robot then cleans it, so
the edge pass ends: every call either returns a lane with a new strip or nothing.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import cv2
import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy import ndimage
from scipy.sparse import coo_matrix, identity
from scipy.spatial import cKDTree

from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.mapping import ObstacleMap, TopoMap, dense_obstacle_mask
from floorbot.planning import _kernels as K
from floorbot.planning.points import merge_points


@dataclass(frozen=True)
class EdgeParams:
    """Edge-lane planning (our design; see the module docstring)."""

    enabled: bool = True
    cell_m: float = 0.02  # grid of the coverage estimate
    robot_radius_m: float = 0.173  # r_r, Section 2.2
    # centres keep r_r + 2 cm from obstacle points: the laser points of a wall scatter by about
    # a centimetre and the lane controller holds the line to about as much
    clearance_m: float = 0.02
    cleaning_width_m: float = 0.30  # the orifice, Chapter 1 footnote 1
    known_radius_m: float = 0.50  # explored floor: within 50 cm of a node (as Figure 2.13)
    cluster_radius_m: float = 0.10  # r_o, Section 2.3.2.1
    cluster_min_weight: float = 2.0  # w_min, Section 2.3.2.1
    merge_cell_m: float = 0.02
    smooth_radius_m: float = 0.04  # mean shift of the surface points (surface_points)
    smooth_iterations: int = 2
    # carving: obstacle points inside the estimated body (shrunk by 4 cm, which covers the
    # pose error) along every carve_every-th pose are dropped
    carve_margin_m: float = 0.04
    carve_every: int = 2
    min_gap_m2: float = 0.01  # gap components smaller than 100 cm^2 are ignored
    min_length_m: float = 0.10  # shortest edge lane
    min_gain_m2: float = 0.02  # an edge lane must clean at least 200 cm^2 of gap
    # ... and at least this much gap per metre of travel + lane + lane_cost_m: a lane of the
    # meander cleans 0.30 m^2 per metre; an edge lane is worth a thirtieth of that
    min_ratio_m2_per_m: float = 0.01
    lateral_step_m: float = 0.01
    # cost of a lane in metres: travel + length + this per lane (the turns and the approach)
    lane_cost_m: float = 0.5
    # a robot standing off the feasible centres (closer than r_r + clearance to an obstacle)
    # or in a smaller component belongs to the component of the latest pose of its trajectory
    # that lies in a component of at least this area (robot_component): the nearest cells can
    # be a sliver, a pocket behind a chair leg
    min_component_m2: float = 0.25
    # obstacle check of the move from the attach node to the lane start: ignore points within
    # 0.6 r_r of the node (Figure 2.8's rule)
    sweep_ignore_factor: float = 0.6

    def __post_init__(self) -> None:
        for name in (
            "cell_m",
            "robot_radius_m",
            "cleaning_width_m",
            "known_radius_m",
            "cluster_radius_m",
            "merge_cell_m",
            "lateral_step_m",
            "min_component_m2",
        ):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0):
                raise InputError("EdgeParams", f"must be positive, got {v}", f"EdgeParams.{name}")
        for name in (
            "clearance_m",
            "min_gap_m2",
            "min_length_m",
            "min_gain_m2",
            "min_ratio_m2_per_m",
            "lane_cost_m",
        ):
            v = getattr(self, name)
            if not (math.isfinite(v) and v >= 0):
                raise InputError(
                    "EdgeParams", f"must be non-negative, got {v}", f"EdgeParams.{name}"
                )


@dataclass(frozen=True)
class EdgeLane:
    """One planned edge lane: start pose (estimated frame), length, the node it attaches to,
    and the gap area its strip covers."""

    start: Pose2D
    length_m: float
    attach_node: int
    gain_m2: float


_SweptCache = tuple[
    tuple[float, float, float, int, int], int, NDArray[np.float64], NDArray[np.uint8]
]


@dataclass
class _Grid:
    x0: float
    y0: float
    cell: float
    rows: int
    cols: int

    def px(self, xy: NDArray[np.float64]) -> NDArray[np.float64]:
        """Continuous pixel coordinates (col, row) of world points, (N, 2)."""
        return (np.asarray(xy)[:, :2] - (self.x0, self.y0)) / self.cell - 0.5


@dataclass
class EdgePlanner:
    """Plans edge lanes on the robot's maps (module docstring)."""

    topo: TopoMap
    obstacles: ObstacleMap
    params: EdgeParams = field(default_factory=EdgeParams)
    tried: list[tuple[float, float, float, float]] = field(default_factory=list)
    last_gap_m2: float = 0.0
    # (points ever added, points alive) -> (dense points, surface points): both change only
    # with the obstacle map, which only grows or loses points
    _points_cache: tuple[tuple[int, int], NDArray[np.float64], NDArray[np.float64]] | None = field(
        default=None, repr=False
    )
    # (grid key, kept poses drawn, the first and last of them (2, 3), the raster): see swept
    _swept_cache: _SweptCache | None = field(default=None, repr=False)

    # ------------------------------------------------------------------ rasters
    def _grid(self, trajectory: NDArray[np.float64]) -> _Grid:
        p = self.params
        pts = self.topo.positions
        if len(trajectory):
            pts = np.concatenate([pts, trajectory[:, :2]])
        margin = p.known_radius_m + p.cleaning_width_m
        lo = pts.min(axis=0) - margin
        hi = pts.max(axis=0) + margin
        cols = math.ceil((hi[0] - lo[0]) / p.cell_m)
        rows = math.ceil((hi[1] - lo[1]) / p.cell_m)
        return _Grid(float(lo[0]), float(lo[1]), p.cell_m, rows, cols)

    def obstacle_points(self) -> NDArray[np.float64]:
        """The map's alive obstacle points, merged and cleaned by DBSCAN, (N, 2)."""
        p, obs = self.params, self.obstacles
        alive = obs.alive
        points = obs.points_world[alive]
        weights = obs.weights[alive]
        if len(points) == 0:
            return np.zeros((0, 2))
        points, weights = merge_points(
            np.ascontiguousarray(points), np.ascontiguousarray(weights), p.merge_cell_m
        )
        mask = dense_obstacle_mask(points, weights, p.cluster_radius_m, p.cluster_min_weight)
        return np.ascontiguousarray(points[mask])

    def surface_points(self, dense: NDArray[np.float64]) -> NDArray[np.float64]:
        """Obstacle surfaces for the clearance of edge lanes: ``smooth_iterations`` steps of
        averaging over each point's neighbours within ``smooth_radius_m`` (the neighbourhoods of
        the original points, a Laplacian smoothing) pull the scattered points of a wall (laser
        noise and pose error spread them by a few centimetres to both sides) onto its middle;
        the innermost stray points would otherwise keep edge lanes that far from the wall."""
        p = self.params
        if len(dense) == 0 or p.smooth_iterations == 0:
            return dense
        tree = cKDTree(dense)
        adj = tree.sparse_distance_matrix(tree, p.smooth_radius_m, output_type="coo_matrix")
        a = coo_matrix((np.ones(adj.nnz), (adj.row, adj.col)), shape=adj.shape).tocsr()
        a = a + identity(len(dense), format="csr")  # every point is its own neighbour
        rows = np.asarray(a.sum(axis=1)).ravel()
        pts = dense
        for _ in range(p.smooth_iterations):
            pts = (a @ pts) / rows[:, None]
        return np.ascontiguousarray(pts)

    def _points(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """:meth:`obstacle_points` and their :meth:`surface_points`, kept until the obstacle
        map changes."""
        key = (self.obstacles.n_points, self.obstacles.n_alive)
        if self._points_cache is None or self._points_cache[0] != key:
            dense = self.obstacle_points()
            self._points_cache = (key, dense, self.surface_points(dense))
        return self._points_cache[1], self._points_cache[2]

    def swept(self, grid: _Grid, trajectory: NDArray[np.float64]) -> NDArray[np.bool_]:
        """Cells swept by the orifice along ``trajectory`` ((N, 3) estimated poses).

        The estimated trajectory only grows: while the grid stays the same, the raster of the
        previous call is kept and only the poses since then are drawn (the same cells as
        drawing all of them).
        """
        p = self.params
        if len(trajectory) == 0:
            return np.zeros((grid.rows, grid.cols), bool)
        # a pose each time the path grows by 1 cm or the turning by 4 deg (cumulative)
        step = np.hypot(*np.diff(trajectory[:, :2], axis=0).T)
        turn = np.abs(np.remainder(np.diff(trajectory[:, 2]) + math.pi, 2.0 * math.pi) - math.pi)
        dist_k = np.floor(np.concatenate([[0.0], np.cumsum(step)]) / 0.01)
        turn_k = np.floor(np.concatenate([[0.0], np.cumsum(turn)]) / math.radians(4.0))
        keep = np.flatnonzero(
            np.concatenate([[True], (np.diff(dist_k) > 0) | (np.diff(turn_k) > 0)])
        )
        key = (grid.x0, grid.y0, grid.cell, grid.rows, grid.cols)
        c = self._swept_cache
        first = 0
        if (
            c is not None
            and c[0] == key
            and c[1] <= len(keep)
            and np.array_equal(trajectory[keep[[0, c[1] - 1]]], c[2])
        ):
            img = c[3]
            first = c[1] - 1  # the last pose drawn starts the next quad
        else:
            img = np.zeros((grid.rows, grid.cols), np.uint8)
        self._swept_cache = (key, len(keep), trajectory[keep[[0, -1]]].copy(), img)
        poses = trajectory[keep[first:]]
        h = 0.5 * p.cleaning_width_m
        normal = np.column_stack((-np.sin(poses[:, 2]), np.cos(poses[:, 2])))
        a = grid.px(poses[:, :2] + h * normal)
        b = grid.px(poses[:, :2] - h * normal)
        shift = 4
        scale = float(1 << shift)
        ai = np.round(a * scale).astype(np.int32)
        bi = np.round(b * scale).astype(np.int32)
        quads = np.stack([ai[:-1], bi[:-1], bi[1:], ai[1:]], axis=1)
        for k in range(len(poses)):
            cv2.line(img, tuple(ai[k]), tuple(bi[k]), 1, 1, cv2.LINE_8, shift)
        for quad in quads:
            cv2.fillConvexPoly(img, quad, 1, cv2.LINE_8, shift)
        return img.astype(bool)

    def _tried_mask(self, grid: _Grid) -> NDArray[np.bool_]:
        img = np.zeros((grid.rows, grid.cols), np.uint8)
        for strip in self.tried:
            self._draw_strip(img, grid, strip)
        return img.astype(bool)

    def _strip_mask(self, grid: _Grid, lane: EdgeLane) -> NDArray[np.bool_]:
        """The cells of ``lane``'s strip, as :meth:`_tried_mask` draws it once tried."""
        img = np.zeros((grid.rows, grid.cols), np.uint8)
        s = lane.start
        self._draw_strip(img, grid, (float(s.x), float(s.y), float(s.theta), float(lane.length_m)))
        return img.astype(bool)

    def _draw_strip(
        self, img: NDArray[np.uint8], grid: _Grid, strip: tuple[float, float, float, float]
    ) -> None:
        x, y, theta, length = strip
        h = 0.5 * self.params.cleaning_width_m
        u = np.array([math.cos(theta), math.sin(theta)])
        n = np.array([-u[1], u[0]])
        s = np.array([x, y])
        corners = np.array([s + h * n, s - h * n, s + length * u - h * n, s + length * u + h * n])
        px = np.round(grid.px(corners) * 16.0).astype(np.int32)
        cv2.fillPoly(img, [px], 1, cv2.LINE_8, 4)

    # ------------------------------------------------------------------ planning
    def gaps(
        self, trajectory: ArrayLike, robot_xy: ArrayLike
    ) -> tuple[
        _Grid, NDArray[np.bool_], NDArray[np.bool_], NDArray[np.float64], NDArray[np.float64]
    ]:
        """The grid, the gap mask, the feasible-centre mask, the distance of every cell to the
        nearest obstacle point and the obstacle points."""
        p = self.params
        traj = np.asarray(trajectory, dtype=np.float64).reshape(-1, 3)
        grid = self._grid(traj)
        shape = (grid.rows, grid.cols)
        dense, surface = self._points()
        if len(surface) and len(traj):
            # points where the robot's own body has been are not obstacles (stray laser
            # points; the map has no global metric consistency, so a wall seen from far away
            # may also land there): carve the body, shrunk by carve_margin_m, out of the map
            body = np.zeros(shape, np.uint8)
            ij = np.floor(grid.px(traj[:: max(1, p.carve_every)]) + 0.5).astype(np.int64)
            ok = (ij[:, 0] >= 0) & (ij[:, 0] < grid.cols) & (ij[:, 1] >= 0) & (ij[:, 1] < grid.rows)
            body[ij[ok, 1], ij[ok, 0]] = 1
            d_body = ndimage.distance_transform_edt(body == 0) * grid.cell
            sj = np.floor(grid.px(surface) + 0.5).astype(np.int64)
            sj[:, 0] = np.clip(sj[:, 0], 0, grid.cols - 1)
            sj[:, 1] = np.clip(sj[:, 1], 0, grid.rows - 1)
            keep = d_body[sj[:, 1], sj[:, 0]] > p.robot_radius_m - p.carve_margin_m
            surface = surface[keep]
        occ = np.zeros(shape, np.uint8)
        if len(surface):
            ij = np.floor(grid.px(surface) + 0.5).astype(np.int64)
            ok = (ij[:, 0] >= 0) & (ij[:, 0] < grid.cols) & (ij[:, 1] >= 0) & (ij[:, 1] < grid.rows)
            occ[ij[ok, 1], ij[ok, 0]] = 1
        d_obs = ndimage.distance_transform_edt(occ == 0) * grid.cell
        nodes = np.zeros(shape, np.uint8)
        ij = np.floor(grid.px(self.topo.positions) + 0.5).astype(np.int64)
        nodes[ij[:, 1], ij[:, 0]] = 1
        d_node = ndimage.distance_transform_edt(nodes == 0) * grid.cell
        centres = (d_obs >= p.robot_radius_m + p.clearance_m) & (d_node <= p.known_radius_m)
        labels, _ = ndimage.label(centres, structure=np.ones((3, 3)))
        rc = np.floor(grid.px(np.asarray(robot_xy, dtype=np.float64)[None, :2]) + 0.5)[0]
        trail = np.floor(grid.px(traj[:: max(1, p.carve_every)]) + 0.5).astype(np.int64)[:, ::-1]
        min_cells = math.ceil(p.min_component_m2 / (grid.cell * grid.cell))
        lab = robot_component(labels, (int(rc[1]), int(rc[0])), trail, min_cells)
        centres = labels == lab if lab else np.zeros(shape, bool)
        d_centre = ndimage.distance_transform_edt(~centres) * grid.cell
        cleanable = (d_centre <= 0.5 * p.cleaning_width_m) & (occ == 0)
        gap = cleanable & ~self.swept(grid, traj) & ~self._tried_mask(grid)
        return grid, gap, centres, d_obs, dense

    def plan(
        self,
        trajectory: ArrayLike,
        robot_xy: ArrayLike,
        accept: Callable[[EdgeLane], bool] | None = None,
    ) -> EdgeLane | None:
        """The next edge lane from ``robot_xy`` or None (no gap worth a lane).

        Every proposed lane's strip is remembered. A lane with no node to attach to, or one
        that ``accept`` (e.g. the path planner: can the robot get there?) turns down, is
        followed by the next best lane of the same gaps without its strip — what planning
        again would find, since nothing else changed.
        """
        p = self.params
        if not p.enabled or self.topo.n_nodes == 0:
            return None
        robot = np.asarray(robot_xy, dtype=np.float64)[:2]
        grid, gap, centres, d_obs, dense = self.gaps(trajectory, robot)
        dist = ndimage.distance_transform_edt(~_robot_cell_mask(grid, robot), return_distances=True)
        lane_dirs = self._lane_directions()
        while True:
            self.last_gap_m2 = float(gap.sum()) * grid.cell * grid.cell
            lane = self._best_lane(grid, gap, centres, d_obs, dist, lane_dirs, robot)
            if lane is None:
                return None
            self._remember(lane)
            attach = self._attach_node(lane.start.xy, dense)
            if attach is not None:
                out = EdgeLane(lane.start, lane.length_m, attach, lane.gain_m2)
                if accept is None or accept(out):
                    return out
            gap &= ~self._strip_mask(grid, lane)

    def _best_lane(
        self,
        grid: _Grid,
        gap: NDArray[np.bool_],
        centres: NDArray[np.bool_],
        d_obs: NDArray[np.float64],
        dist: NDArray[np.float64],
        lane_dirs: list[float],
        robot: NDArray[np.float64],
    ) -> EdgeLane | None:
        """The lane of the best ratio over the gap's components (``dist``: cells from the
        robot's cell), or None if none reaches the thresholds."""
        p = self.params
        cell_a = grid.cell * grid.cell
        labels, n = ndimage.label(gap, structure=np.ones((3, 3)))
        if n == 0:
            return None
        sizes = np.bincount(labels.ravel(), minlength=n + 1)
        objs = ndimage.find_objects(labels)
        # A component's lanes gain at most its area, and start within `slack` of one of its
        # cells (half the orifice and the lateral step, the 2 cm end margin, half the
        # shortest lane, two cells): `area / (max(0, distance - slack) + lane_cost_m)` bounds
        # their ratio. Components are searched by decreasing bound until it falls below the
        # best ratio found, ties going to the lower label as in a search of all of them.
        slack = (
            0.5 * p.cleaning_width_m
            + p.lateral_step_m
            + 0.02
            + 0.5 * p.min_length_m
            + 2.0 * grid.cell
        )
        # a lane must gain min_gain_m2 of its component's cells
        ks = [
            k
            for k in range(1, n + 1)
            if sizes[k] * cell_a >= max(p.min_gap_m2, p.min_gain_m2) and objs[k - 1] is not None
        ]
        d_mins = ndimage.minimum(dist, labels, ks) if ks else []
        bounds: list[tuple[float, int]] = []
        for k, d_min in zip(ks, d_mins, strict=True):
            ub = float(sizes[k]) * cell_a / (max(0.0, d_min * grid.cell - slack) + p.lane_cost_m)
            if ub >= p.min_ratio_m2_per_m:
                bounds.append((ub, k))
        bounds.sort(key=lambda b: (-b[0], b[1]))
        best: tuple[float, int, EdgeLane] | None = None
        for ub, k in bounds:
            if best is not None and ub < best[0]:
                break
            comp = _component_xy(grid, labels, k, objs[k - 1])
            for cand in self._component_lanes(grid, comp, centres, d_obs, lane_dirs):
                if cand.gain_m2 < p.min_gain_m2:
                    continue
                lane = self.orient_from(cand, robot)
                travel = float(np.hypot(*(lane.start.xy - robot)))
                ratio = lane.gain_m2 / (travel + lane.length_m + p.lane_cost_m)
                if best is None or ratio > best[0] or (ratio == best[0] and k < best[1]):
                    best = (ratio, k, lane)
        if best is None or best[0] < p.min_ratio_m2_per_m:
            return None
        return best[2]

    def _remember(self, lane: EdgeLane) -> None:
        s = lane.start
        self.tried.append((float(s.x), float(s.y), float(s.theta), float(lane.length_m)))

    def _lane_directions(self) -> list[float]:
        """Distinct lane directions of the map modulo pi (5 deg bins)."""
        topo = self.topo
        out: list[float] = []
        for li in range(topo.n_lanes):
            nodes = topo.lane_nodes(li)
            if len(nodes) < 2:
                continue
            d = topo.positions[nodes[-1]] - topo.positions[nodes[0]]
            if float(np.hypot(*d)) < 0.2:
                continue
            a = math.atan2(d[1], d[0]) % math.pi
            if all(abs(math.remainder(a - b, math.pi)) > math.radians(5.0) for b in out):
                out.append(a)
        return out

    def _component_lanes(
        self,
        grid: _Grid,
        comp: NDArray[np.float64],
        centres: NDArray[np.bool_],
        d_obs: NDArray[np.float64],
        lane_dirs: list[float],
    ) -> list[EdgeLane]:
        """The best straight lane per direction for one gap component ((M, 2) cell centres).

        Per direction, the lateral offsets ``c_k`` (1 cm steps) and the positions ``s_j`` along
        the lane (one cell apart) form a lattice; the runs of feasible centres of every offset
        are the candidate lanes, their gains (gap cells under the strip) and mean obstacle
        distances come from prefix sums. Among the runs of at least ``min_length_m`` whose gain
        is within two cells of the best, the one nearest the obstacles wins (the thin strip
        right at a wall is what the lanes missed).
        """
        p = self.params
        h = 0.5 * p.cleaning_width_m
        cell = grid.cell
        mean = comp.mean(axis=0)
        dirs = list(lane_dirs)
        if len(comp) >= 3:
            _w, v = np.linalg.eigh(np.cov((comp - mean).T))
            dirs.append(math.atan2(v[1, -1], v[0, -1]) % math.pi)
        dirs += [(a + 0.5 * math.pi) % math.pi for a in list(dirs)]
        uniq: list[float] = []
        for a in dirs:
            if all(abs(math.remainder(a - b, math.pi)) > math.radians(3.0) for b in uniq):
                uniq.append(a)
        out: list[EdgeLane] = []
        step = p.lateral_step_m
        hk = round(h / step)
        tol = 2.0 * cell * cell
        for theta in uniq:
            u = np.array([math.cos(theta), math.sin(theta)])
            nrm = np.array([-u[1], u[0]])
            s = (comp - mean) @ u
            t = (comp - mean) @ nrm
            s0 = float(s.min()) - h
            t0 = float(t.min()) - h
            n_s = math.floor((float(s.max()) + h - s0) / cell) + 1
            n_k = math.floor((float(t.max()) + h - t0) / step) + 1
            ss = s0 + np.arange(n_s) * cell
            cs = t0 + np.arange(n_k) * step
            # gap cells per (lateral bin, along bin), prefix-summed in both
            ti = np.clip(np.round((t - t0) / step).astype(np.int64), 0, n_k - 1)
            si = np.clip(np.round((s - s0) / cell).astype(np.int64), 0, n_s - 1)
            hist = np.zeros((n_k, n_s), np.float64)
            np.add.at(hist, (ti, si), 1.0)
            pre = np.zeros((n_k + 1, n_s + 1))
            pre[1:, 1:] = hist.cumsum(0).cumsum(1)
            # feasibility and obstacle distance on the lattice
            line = (
                mean[None, None, :]
                + ss[None, :, None] * u[None, None, :]
                + cs[:, None, None] * nrm[None, None, :]
            )
            ij = np.floor(grid.px(line.reshape(-1, 2)) + 0.5).astype(np.int64)
            inside = (
                (ij[:, 0] >= 0) & (ij[:, 0] < grid.cols) & (ij[:, 1] >= 0) & (ij[:, 1] < grid.rows)
            )
            flat = np.zeros(len(ij), bool)
            dob = np.full(len(ij), 1e3)
            flat[inside] = centres[ij[inside, 1], ij[inside, 0]]
            dob[inside] = d_obs[ij[inside, 1], ij[inside, 0]]
            feas = flat.reshape(n_k, n_s)
            dcum = np.zeros((n_k, n_s + 1))
            dcum[:, 1:] = dob.reshape(n_k, n_s).cumsum(1)
            # runs of feasible centres per offset: (k, first j, last j)
            edge = np.diff(np.pad(feas.astype(np.int8), ((0, 0), (1, 1))), axis=1)
            k1, ra = np.nonzero(edge == 1)
            _k2, rb = np.nonzero(edge == -1)
            if len(ra) == 0:
                continue
            rb = rb - 1  # inclusive ends (np.nonzero orders both by row, then column)
            keep = (rb - ra) * cell >= p.min_length_m
            k1, ra, rb = k1[keep], ra[keep], rb[keep]
            if len(ra) == 0:
                continue
            lo_k = np.clip(k1 - hk, 0, n_k)
            hi_k = np.clip(k1 + hk + 1, 0, n_k)
            gain = (
                (pre[hi_k, rb + 1] - pre[lo_k, rb + 1] - pre[hi_k, ra] + pre[lo_k, ra])
                * cell
                * cell
            )
            near = (dcum[k1, rb + 1] - dcum[k1, ra]) / (rb - ra + 1)
            if float(gain.max()) <= 0.0:
                continue
            cand = np.flatnonzero((gain >= float(gain.max()) - tol) & (gain > 0.0))
            pick = int(cand[np.argmin(near[cand])])
            k, ja, jb = int(k1[pick]), int(ra[pick]), int(rb[pick])
            c = float(cs[k])
            lo, hi = float(ss[ja]), float(ss[jb])
            # trim the run to the gap it covers (2 cm beyond it at both ends)
            band = (np.abs(ti - k) <= hk) & (si >= ja) & (si <= jb)  # the cells of the gain
            cov_s = s[band]
            lo2 = max(lo, float(cov_s.min()) - 0.02)
            hi2 = min(hi, float(cov_s.max()) + 0.02)
            if hi2 - lo2 < p.min_length_m:
                mid = 0.5 * (lo2 + hi2)
                lo2 = max(lo, mid - 0.5 * p.min_length_m)
                hi2 = min(hi, lo2 + p.min_length_m)
            a_xy = mean + lo2 * u + c * nrm
            pose = Pose2D(float(a_xy[0]), float(a_xy[1]), float(theta))
            out.append(EdgeLane(pose, hi2 - lo2, -1, float(gain[pick])))
        return out

    def orient_from(self, lane: EdgeLane, robot_xy: ArrayLike) -> EdgeLane:
        """The lane driven from its end nearer to ``robot_xy``."""
        robot = np.asarray(robot_xy, dtype=np.float64)[:2]
        s = lane.start
        end = s.xy + lane.length_m * np.array([math.cos(s.theta), math.sin(s.theta)])
        if float(np.hypot(*(end - robot))) < float(np.hypot(*(s.xy - robot))):
            rev = Pose2D(float(end[0]), float(end[1]), float(s.theta + math.pi))
            return EdgeLane(rev, lane.length_m, lane.attach_node, lane.gain_m2)
        return lane

    def _attach_node(self, start_xy: NDArray[np.float64], dense: NDArray[np.float64]) -> int | None:
        """The nearest node within ``known_radius_m`` of the start whose straight move to the
        start is free of obstacle points."""
        p, topo = self.params, self.topo
        ids = topo.nodes_within(start_xy, p.known_radius_m)
        if len(ids) == 0:
            return None
        pos = topo.positions[ids]
        order = np.argsort(np.hypot(*(pos - start_xy).T), kind="stable")
        ign = p.sweep_ignore_factor * p.robot_radius_m
        for j in order[:8].tolist():
            a = pos[j]
            v = start_xy - a
            dist = float(np.hypot(*v))
            if dist < 1e-6:
                return int(ids[j])
            free = float(
                K.swept_free_lengths(
                    a[None, :].copy(),
                    np.array([math.atan2(v[1], v[0])]),
                    np.array([dist]),
                    dense,
                    p.robot_radius_m,
                    ign,
                )[0]
            )
            if free >= dist - 1e-6:
                return int(ids[j])
        return None


def robot_component(
    labels: NDArray[np.int32],
    robot_rc: tuple[int, int],
    trail_rc: NDArray[np.int64],
    min_cells: int,
) -> int:
    """The label of the robot's feasible-centre component in ``labels`` ((rows, cols), 0 =
    infeasible), or 0 for none.

    The component at the robot's cell ``robot_rc`` (row, col) if it has at least
    ``min_cells`` cells; otherwise (the cell is infeasible or off the grid because the robot
    stands closer than r_r + clearance to obstacles, as in a narrow slot it drove into, or it
    stands in a pocket cut off from the floor by a pinch between two obstacles) the component
    of the latest cell of its trail ``trail_rc`` ((N, 2) rows and columns, oldest first) that
    lies in a component of at least ``min_cells`` cells: the floor it came from is where it can
    go back to.
    """
    rows, cols = labels.shape
    sizes = np.bincount(labels.ravel())
    r, c = robot_rc
    if 0 <= r < rows and 0 <= c < cols and sizes[labels[r, c]] >= min_cells and labels[r, c]:
        return int(labels[r, c])
    t = np.asarray(trail_rc, dtype=np.int64).reshape(-1, 2)
    ok = (t[:, 0] >= 0) & (t[:, 0] < rows) & (t[:, 1] >= 0) & (t[:, 1] < cols)
    t = t[ok]
    if len(t) == 0:
        return 0
    lab = labels[t[:, 0], t[:, 1]]
    big = (lab > 0) & (sizes[lab] >= min_cells)
    hit = np.flatnonzero(big)
    return int(lab[hit[-1]]) if len(hit) else 0


def _robot_cell_mask(grid: _Grid, robot_xy: NDArray[np.float64]) -> NDArray[np.bool_]:
    """A grid mask true at the cell nearest to ``robot_xy`` (clipped onto the grid)."""
    m = np.zeros((grid.rows, grid.cols), bool)
    cr = np.floor(grid.px(np.asarray(robot_xy, dtype=np.float64)[None, :2]) + 0.5)[0]
    m[int(np.clip(cr[1], 0, grid.rows - 1)), int(np.clip(cr[0], 0, grid.cols - 1))] = True
    return m


def _component_xy(
    grid: _Grid, labels: NDArray[np.int32], k: int, sl: tuple[slice, slice]
) -> NDArray[np.float64]:
    sub = labels[sl] == k
    r, c = np.nonzero(sub)
    r = r + sl[0].start
    c = c + sl[1].start
    return np.column_stack((grid.x0 + (c + 0.5) * grid.cell, grid.y0 + (r + 0.5) * grid.cell))
