"""Room segmentation against ground truth (Chapter 5): labels, feature ROC, datasets, scores.

Ground truth is our adaptation of Section 5.3.1.1: instead of an operator drawing borders on the
map, every node gets the world room polygon that contains its *true* position (from
``node_truth.csv``, written beside the map by the cleaning run); a node in no polygon (a door
gap between two polygons) gets the nearest polygon. Polygons a person would not count as rooms
(below :attr:`RoomTruthParams.min_room_area_m2`, or closets, balconies and pipe shafts) are then
merged into the neighbouring room they share the most map-graph edges with
(:func:`merge_small_rooms`). An edge is a room border when its two nodes' rooms differ; the room
count m is the number of rooms the map's nodes fall into after the merge.

This module may use worlds; :mod:`floorbot.rooms` never imports it.
"""

from __future__ import annotations

import csv
import hashlib
import io
import json
import math
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from matplotlib.figure import Figure
from numpy.typing import NDArray
from shapely import STRtree
from shapely.geometry import LineString, Point
from sklearn.metrics import roc_auc_score, roc_curve

from floorbot.atomic import atomic_savefig, atomic_write_bytes
from floorbot.errors import InputError
from floorbot.mapping import LoadedMap, load_map
from floorbot.rooms.features import EdgeFeatures, compute_edge_features
from floorbot.rooms.graph import RoomGraph
from floorbot.rooms.params import FEATURE_NAMES, FeatureParams
from floorbot.world.model import World
from floorbot.world.plot import plot_world
from floorbot.world.resolve import resolve_world

#: File beside a map holding every node's true pose at creation (written by the cleaning run).
TRUTH_FILE = "node_truth.csv"
#: Name of the map file inside a cleaning run's output directory.
MAP_FILE = "map.sqlite"
#: File beside a map holding the world the run was made in (written by the cleaning run).
WORLD_FILE = "world.yaml"
#: Table 5.3: AUC and Youden's J per feature on the dissertation's maps.
TABLE_5_3: dict[str, tuple[float, float]] = {
    "length": (0.71, 0.35),
    "passage_width": (0.78, 0.56),
    "doorway": (0.87, 0.61),
    "d_c": (0.77, 0.40),
    "d_s": (0.66, 0.29),
}
#: Which way each feature points at a border: +1 larger values, -1 smaller values (L: narrow).
FEATURE_SIGN: dict[str, int] = {
    "length": 1,
    "passage_width": -1,
    "doorway": 1,
    "d_c": 1,
    "d_s": 1,
}
DATASET_FORMAT = "floorbot-rooms-dataset"
DATASET_VERSION = 4
#: :func:`edge_openings` categories: the edge crosses no opening, a door (frame and lintel), a
#: passageway without lintel.
OPENING_NONE, OPENING_DOOR, OPENING_PASSAGE = 0, 1, 2
#: An edge "crosses" an opening when its segment (true node positions) comes this close to the
#: opening's segment (our choice: a wall's half thickness plus a few cm of lane scatter).
OPENING_TOLERANCE_M = 0.07


@dataclass(frozen=True)
class RoomTruthParams:
    """How the world's room polygons become the ground truth's rooms (Section 5.3.1.1, adapted).

    The dissertation's operator drew the borders a person would draw and gave "the correct
    number of rooms" (Table 5.8: Real1 3, Real2 4, Real3 2 rooms); the world's polygons also
    outline closets, restrooms, pipe shafts and balconies the robot entered with a few nodes. A
    polygon that is not a room of its own (either rule below) becomes part of the neighbouring
    room it shares the most map-graph edges with (:func:`merge_small_rooms`). Both rules use the
    world, not the robot's coverage, so every map of an environment gets the same rooms (Table 5.8
    gives one count per environment).

    Attributes
    ----------
    min_room_area_m2 : float
        Our choice (the dissertation is silent), 2.0 m²: a polygon with less floor area is not a
        room. This keeps every room of Sim1–Sim5 (the smallest are Sim2's WC and storage room,
        2.2 m², and Sim5's WC, 2.4 m²), so their Table 5.8 counts 9, 9, 5, 5, 7 are unchanged,
        and merges the R2V plans' 1.2–1.7 m² restrooms, small corridors and closets. 0 disables
        the rule.
    minor_labels : tuple of str
        Our choice, ``("closet", "balcony", "pipe_shaft")``: polygons with these labels (the R2V
        plans' labels, :mod:`floorbot.world.r2v`) are not rooms whatever their area — a walk-in
        closet or a balcony is part of the room it opens from, not one of the flat's rooms.
        The same rule chose the R2V stand-ins for Real1–Real3 by their 3, 4 and 2 rooms
        (``docs/rooms.md``, "Maps"), so with it their ground truth has Table 5.8's counts.
        Sim2's ``storage`` room is not minor: Table 5.8 counts it among Sim2's 9.
    door_lines : bool
        Border edges are also the edges that cross a doorway between two ground-truth rooms
        (:func:`door_line_borders`), not only those whose nodes lie in different rooms: the
        operator's "several lines ... to cover the passageway" of doors and deep openings
        (Section 5.3.1.1), here at the opening's two wall faces and its centre line. Default
        True; False labels only the edges between different rooms.
    """

    min_room_area_m2: float = 2.0
    minor_labels: tuple[str, ...] = ("closet", "balcony", "pipe_shaft")
    door_lines: bool = True

    def __post_init__(self) -> None:
        a = self.min_room_area_m2
        if not isinstance(a, (int, float)) or isinstance(a, bool) or not math.isfinite(a) or a < 0:
            raise InputError(
                "RoomTruthParams", f"must be a finite number >= 0, got {a!r}", "min_room_area_m2"
            )
        if not isinstance(self.door_lines, bool):
            raise InputError(
                "RoomTruthParams", f"must be True or False, got {self.door_lines!r}", "door_lines"
            )
        labels = self.minor_labels
        if not isinstance(labels, tuple) or not all(isinstance(x, str) and x for x in labels):
            raise InputError(
                "RoomTruthParams",
                f"must be a tuple of non-empty labels, got {labels!r}",
                "minor_labels",
            )

    def is_minor(self, label: str, area_m2: float) -> bool:
        """Whether a room polygon of this label and floor area is not a room of its own."""
        return area_m2 < self.min_room_area_m2 or label in self.minor_labels


def read_node_truth(path: str | Path) -> NDArray[np.float64]:
    """Read ``node_truth.csv``: the true pose of every node.

    Accepts the columns ``node,x,y,theta`` or ``node,true_x,true_y,true_theta`` (extra columns
    are ignored). Node ids must be 0 .. N-1, each once.

    Returns
    -------
    (N, 3) float64
        True (x, y, theta) in node-id order.
    """
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as exc:
        raise InputError(str(path), f"cannot read: {exc.strerror}") from None
    reader = csv.DictReader(io.StringIO(text))
    fields = set(reader.fieldnames or ())
    for cols in (("x", "y", "theta"), ("true_x", "true_y", "true_theta")):
        if {"node", *cols} <= fields:
            break
    else:
        raise InputError(str(path), "expected columns node,x,y,theta (or true_x,true_y,true_theta)")
    rows: dict[int, tuple[float, float, float]] = {}
    for line, row in enumerate(reader, start=2):
        try:
            rows[int(row["node"])] = (float(row[cols[0]]), float(row[cols[1]]), float(row[cols[2]]))
        except (TypeError, ValueError):
            raise InputError(str(path), f"not a number: {dict(row)}", f"line {line}") from None
    n = len(rows)
    if sorted(rows) != list(range(n)):
        raise InputError(str(path), f"node ids must be 0..{n - 1}, each once")
    return np.array([rows[i] for i in range(n)], dtype=np.float64).reshape(-1, 3)


def node_rooms(world: World, xy: NDArray[np.float64]) -> NDArray[np.int64]:
    """Index into ``world.rooms`` of the room containing each true position (nearest if none).

    Parameters
    ----------
    world : World
        Needs at least one room polygon.
    xy : (N, 2) float64
        True node positions.
    """
    if not world.rooms:
        raise InputError(f"world {world.name}", "has no room polygons for ground truth")
    shapes = [r.shape for r in world.rooms]
    tree = STRtree(shapes)
    out = np.empty(len(xy), np.int64)
    for i, (x, y) in enumerate(np.asarray(xy, np.float64)):
        p = Point(x, y)
        hits = [int(k) for k in tree.query(p, predicate="covered_by")]
        out[i] = min(hits) if hits else int(tree.nearest(p))
    return out


def merge_small_rooms(
    rooms: NDArray[np.int64],
    edges: NDArray[np.int64],
    areas_m2: NDArray[np.float64],
    minor: NDArray[np.bool_],
) -> NDArray[np.int64]:
    """Merge the rooms that are not rooms of their own into their neighbours.

    Repeatedly, the smallest minor room (by floor area) joins the room it shares the most edges
    with (ties: the larger room, then the lower index); the merged room takes the area sum and
    stays minor only if the room it joined was. This ends when no minor room is left or only
    one room is. A minor room that shares no edge with another room stays a room of its own.

    Parameters
    ----------
    rooms : (N,) int64
        Room index per node (into ``areas_m2`` and ``minor``).
    edges : (E, 2) int64
        The map graph's edges (node indices).
    areas_m2 : (R,) float64
        Floor area of every room index.
    minor : (R,) bool
        Which room indices are not rooms of their own (:meth:`RoomTruthParams.is_minor`).

    Returns
    -------
    (N,) int64
        Room index per node: a merged room's nodes take the index of the room they joined.
    """
    out = np.asarray(rooms, np.int64).copy()
    edges = np.asarray(edges, np.int64).reshape(-1, 2)
    area = {int(r): float(areas_m2[r]) for r in np.unique(out)}
    is_minor = {r: bool(minor[r]) for r in area}
    stuck: set[int] = set()
    while len(area) > 1:
        candidates = [r for r in area if is_minor[r] and r not in stuck]
        if not candidates:
            break
        r = min(candidates, key=lambda k: (area[k], int((out == k).sum()), k))
        a, b = out[edges[:, 0]], out[edges[:, 1]]
        across = (a != b) & ((a == r) | (b == r))
        other = np.where(a[across] == r, b[across], a[across])
        if other.size == 0:
            stuck.add(r)
            continue
        ids, counts = np.unique(other, return_counts=True)
        pairs = [(int(i), int(c)) for i, c in zip(ids, counts, strict=True)]
        target = max(pairs, key=lambda t: (t[1], area[t[0]], -t[0]))[0]
        out[out == r] = target
        area[target] += area.pop(r)
        del is_minor[r]
    return out


def truth_rooms(
    world: World,
    xy: NDArray[np.float64],
    edges: NDArray[np.int64],
    params: RoomTruthParams | None = None,
) -> NDArray[np.int64]:
    """The ground truth's room per node: :func:`node_rooms`, then :func:`merge_small_rooms`
    of the polygons :meth:`RoomTruthParams.is_minor` calls minor.

    Parameters
    ----------
    world : World
    xy : (N, 2) float64
        True node positions.
    edges : (E, 2) int64
        The map graph's edges (after Algorithm 1, :class:`~floorbot.rooms.graph.RoomGraph`).
    params : RoomTruthParams, optional
    """
    params = params or RoomTruthParams()
    areas = np.array([r.shape.area for r in world.rooms], np.float64)
    minor = np.array(
        [params.is_minor(r.label, a) for r, a in zip(world.rooms, areas, strict=True)], bool
    )
    return merge_small_rooms(node_rooms(world, xy), edges, areas, minor)


def edge_openings(
    world: World,
    xy: NDArray[np.float64],
    edges: NDArray[np.int64],
    tolerance_m: float = OPENING_TOLERANCE_M,
) -> NDArray[np.int8]:
    """(E,) int8: the kind of opening each edge crosses, at the nodes' true positions.

    :data:`OPENING_DOOR` when the edge's segment comes within ``tolerance_m`` of a door's
    segment (a frame with a lintel), else :data:`OPENING_PASSAGE` when it comes that close to a
    passageway without lintel, else :data:`OPENING_NONE`. Evaluation only: it tells which room
    borders the doorway feature Ẽ can see (a lintel) and which it cannot.
    """
    edges = np.asarray(edges, np.int64).reshape(-1, 2)
    out = np.full(len(edges), OPENING_NONE, np.int8)
    if len(edges) == 0 or not world.openings:
        return out
    xy = np.asarray(xy, np.float64)
    lines = shapely.linestrings(np.stack([xy[edges[:, 0]], xy[edges[:, 1]]], axis=1))
    # passages first, so that a door near the same edge wins
    for o in sorted(world.openings, key=lambda o: o.has_lintel):
        near = shapely.distance(lines, LineString([o.start, o.end])) <= tolerance_m
        out[near] = OPENING_DOOR if o.has_lintel else OPENING_PASSAGE
    return out


def border_labels(graph: RoomGraph, rooms: NDArray[np.int64]) -> NDArray[np.int64]:
    """(E,) int64: 1 where an edge joins nodes of different rooms."""
    return (rooms[graph.edges[:, 0]] != rooms[graph.edges[:, 1]]).astype(np.int64)


#: How far beyond a wall face :func:`door_line_borders` looks for the room on that side.
DOOR_SIDE_PROBE_M = 0.10


def door_line_borders(
    world: World,
    xy: NDArray[np.float64],
    edges: NDArray[np.int64],
    rooms: NDArray[np.int64],
    polygons: NDArray[np.int64] | None = None,
) -> NDArray[np.bool_]:
    """(E,) bool: edges whose segment (true node positions) crosses one of the operator's lines
    across a doorway between two ground-truth rooms (Section 5.3.1.1: "For doors and similar
    deep openings, several lines can be drawn to cover the passageway").

    Our model of those lines: for every opening (door or passage), its centre line and the two
    lines at its wall faces (offset by half its thickness), each as wide as the opening. An
    opening counts when the room polygons just beyond its two faces (``DOOR_SIDE_PROBE_M``) hold
    nodes of two different ground-truth rooms ``rooms`` (after the merge of minor polygons, so
    the door of a closet merged into its room is not a border). With nodes every 10 cm, a lane
    straight through a doorway then has its two or three edges under the lintel marked, as the
    operator's lines across the passage would, instead of the one between the rooms' polygons.
    ``polygons`` are the nodes' room polygons (:func:`node_rooms`), computed when not given.
    """
    edges = np.asarray(edges, np.int64).reshape(-1, 2)
    out = np.zeros(len(edges), bool)
    if len(edges) == 0 or not world.openings:
        return out
    xy = np.asarray(xy, np.float64)
    polygons = node_rooms(world, xy) if polygons is None else np.asarray(polygons)
    room_of = {int(p): int(rooms[polygons == p][0]) for p in np.unique(polygons)}
    shapes = [r.shape for r in world.rooms]
    lines = shapely.linestrings(np.stack([xy[edges[:, 0]], xy[edges[:, 1]]], axis=1))
    for o in world.openings:
        if o.width_m <= 0.0:
            continue
        a, b = np.asarray(o.start, np.float64), np.asarray(o.end, np.float64)
        n = np.array([a[1] - b[1], b[0] - a[0]]) / o.width_m
        half = o.thickness_m / 2.0
        centre = np.asarray(o.center, np.float64)
        sides = []
        for sign in (1.0, -1.0):
            probe = Point(*(centre + sign * (half + DOOR_SIDE_PROBE_M) * n))
            hit = next((k for k, shape in enumerate(shapes) if shape.contains(probe)), None)
            sides.append(room_of.get(hit) if hit is not None else None)
        if sides[0] is None or sides[1] is None or sides[0] == sides[1]:
            continue
        for offset in (-half, 0.0, half):
            out |= shapely.intersects(lines, LineString([a + offset * n, b + offset * n]))
    return out


@dataclass(frozen=True)
class FeatureROC:
    """ROC summary of one feature used alone as a border detector (Section 5.2.2.5)."""

    feature: str
    n_edges: int
    n_border: int
    auc: float
    youden_j: float
    threshold: float
    table_5_3_auc: float
    table_5_3_j: float


def feature_rocs(features: EdgeFeatures, border: NDArray[np.int64]) -> list[FeatureROC]:
    """Per-feature ROC AUC and Youden's J over the edges that have the feature.

    Each feature is oriented by :data:`FEATURE_SIGN` (small L means border). Features the map
    lacks, or edges sets with one class only, give NaN.
    """
    out = []
    for c, name in enumerate(FEATURE_NAMES):
        v = features.values[:, c]
        ok = np.isfinite(v)
        y = np.asarray(border)[ok]
        auc = j = thr = float("nan")
        if ok.any() and 0 < y.sum() < len(y):
            score = FEATURE_SIGN[name] * v[ok]
            auc = float(roc_auc_score(y, score))
            fpr, tpr, thresholds = roc_curve(y, score)
            k = int(np.argmax(tpr - fpr))
            j, thr = float(tpr[k] - fpr[k]), float(FEATURE_SIGN[name] * thresholds[k])
        ref = TABLE_5_3[name]
        out.append(FeatureROC(name, int(ok.sum()), int(y.sum()), auc, j, thr, ref[0], ref[1]))
    return out


# ---------------------------------------------------------------------- maps with ground truth
@dataclass(frozen=True, eq=False)
class LabelledMap:
    """A map with its features and ground truth.

    Attributes
    ----------
    name : str
    environment : str
        The world's name (leave-one-environment-out groups).
    features : EdgeFeatures
    rooms : (N,) int64
        Ground-truth room per node (:func:`truth_rooms`).
    border : (E,) int64
    polygon_rooms : (N,) int64
        The world room polygon of each node before small rooms are merged (:func:`node_rooms`).
    openings : (E,) int8 or None
        The opening each edge crosses (:func:`edge_openings`); None when not computed.
    """

    name: str
    environment: str
    features: EdgeFeatures
    rooms: NDArray[np.int64]
    border: NDArray[np.int64]
    polygon_rooms: NDArray[np.int64]
    openings: NDArray[np.int8] | None = None

    @property
    def n_rooms(self) -> int:
        return len(np.unique(self.rooms))

    @property
    def n_polygon_rooms(self) -> int:
        return len(np.unique(self.polygon_rooms))


def map_path(spec: str | Path) -> Path:
    """A map file, or a cleaning run's directory holding :data:`MAP_FILE`."""
    p = Path(spec)
    return p / MAP_FILE if p.is_dir() else p


def world_of(loaded: LoadedMap, world: str | None) -> World:
    """The world given, else the cleaning run's ``world.yaml`` beside the map (the exact world
    of the run, e.g. an R2V plan furnished with the run's seed), else the one named in the map's
    metadata (``meta["world"]``, a built-in name or a world file)."""
    beside = loaded.path.parent / WORLD_FILE
    spec = world or (str(beside) if beside.is_file() else None) or loaded.meta.get("world")
    if not spec:
        raise InputError(str(loaded.path), "the map names no world; pass --world WORLD")
    return resolve_world(str(spec))


def _truth_borders(
    world: World,
    xy: NDArray[np.float64],
    graph: RoomGraph,
    rooms: NDArray[np.int64],
    polygons: NDArray[np.int64],
    params: RoomTruthParams | None,
) -> NDArray[np.int64]:
    border = border_labels(graph, rooms)
    if (params or RoomTruthParams()).door_lines:
        lines = door_line_borders(world, xy, graph.edges, rooms, polygons)
        border |= lines.astype(np.int64)
    return border


def labelled_map(
    spec: str | Path,
    world: str | World | None = None,
    params: FeatureParams | None = None,
    truth: str | Path | None = None,
    truth_params: RoomTruthParams | None = None,
) -> LabelledMap:
    """Load a map, compute its features and its ground truth from ``node_truth.csv``."""
    path = map_path(spec)
    loaded = load_map(path)
    w = world if isinstance(world, World) else world_of(loaded, world)
    true_poses = read_node_truth(truth or path.parent / TRUTH_FILE)
    if len(true_poses) != loaded.topo.n_nodes:
        raise InputError(
            str(truth or path.parent / TRUTH_FILE),
            f"{len(true_poses)} nodes, the map has {loaded.topo.n_nodes}",
        )
    features = compute_edge_features(loaded.topo, loaded.obstacles, params)
    polygons = node_rooms(w, true_poses[:, :2])
    rooms = truth_rooms(w, true_poses[:, :2], features.graph.edges, truth_params)
    return LabelledMap(
        path.parent.name or path.stem,
        w.name,
        features,
        rooms,
        _truth_borders(w, true_poses[:, :2], features.graph, rooms, polygons, truth_params),
        polygons,
        edge_openings(w, true_poses[:, :2], features.graph.edges),
    )


# ---------------------------------------------------------------------- the feature table
_ARRAYS = ("X", "y", "edge_map", "edges", "node_rooms", "n_nodes", "n_rooms", "n_polygon_rooms")


@dataclass(frozen=True, eq=False)
class Dataset:
    """The feature table of many maps (``floorbot rooms dataset``), with what a parameter search
    needs to segment them again: each map's graph and ground-truth rooms.

    Attributes
    ----------
    X : (E, 5) float64
        Edge features, columns :data:`FEATURE_NAMES` (NaN where unavailable); column 0 is l.
    y : (E,) int64
        Border labels.
    edge_map : (E,) int64
        Index of each edge's map (edges of a map are contiguous).
    edges : (E, 2) int64
        Each edge's nodes, ids local to its map.
    node_rooms : (sum N,) int64
        Ground-truth room per node, maps concatenated.
    n_nodes, n_rooms : (M,) int64
        Per map (n_rooms after small rooms are merged, :class:`RoomTruthParams`).
    n_polygon_rooms : (M,) int64
        Per map, the world room polygons its nodes fall into (before the merge).
    map_names, environments : list of str
        Per map.
    edge_opening : (E,) int8 or None
        The opening each edge crosses (:func:`edge_openings`; evaluation only), None when the
        maps' worlds were not at hand.
    """

    X: NDArray[np.float64]
    y: NDArray[np.int64]
    edge_map: NDArray[np.int64]
    edges: NDArray[np.int64]
    node_rooms: NDArray[np.int64]
    n_nodes: NDArray[np.int64]
    n_rooms: NDArray[np.int64]
    n_polygon_rooms: NDArray[np.int64]
    map_names: list[str]
    environments: list[str]
    edge_opening: NDArray[np.int8] | None = None

    @property
    def n_maps(self) -> int:
        return len(self.map_names)

    def map_edges(self, k: int) -> NDArray[np.int64]:
        """Row indices of map k's edges."""
        return np.flatnonzero(self.edge_map == k)

    def map_rooms(self, k: int) -> NDArray[np.int64]:
        """Ground-truth rooms of map k's nodes."""
        start = int(self.n_nodes[:k].sum())
        return self.node_rooms[start : start + int(self.n_nodes[k])]

    def subset(self, keep: list[int]) -> Dataset:
        """The dataset of the maps ``keep`` (indices, in that order), maps renumbered."""
        if not keep:
            raise InputError("maps", "the subset keeps no map")
        rows = [self.map_edges(k) for k in keep]
        return Dataset(
            X=np.concatenate([self.X[r] for r in rows]),
            y=np.concatenate([self.y[r] for r in rows]),
            edge_map=np.concatenate([np.full(len(r), i, np.int64) for i, r in enumerate(rows)]),
            edges=np.concatenate([self.edges[r] for r in rows]).reshape(-1, 2),
            node_rooms=np.concatenate([self.map_rooms(k) for k in keep]),
            n_nodes=self.n_nodes[keep].copy(),
            n_rooms=self.n_rooms[keep].copy(),
            n_polygon_rooms=self.n_polygon_rooms[keep].copy(),
            map_names=[self.map_names[k] for k in keep],
            environments=[self.environments[k] for k in keep],
            edge_opening=None
            if self.edge_opening is None
            else np.concatenate([self.edge_opening[r] for r in rows]),
        )

    def without_environments(self, names: list[str]) -> Dataset:
        """The dataset without the maps of the environments ``names`` (Section 5.3.4: a map is
        segmented by a classifier trained without its environment).

        Raises
        ------
        InputError
            If a name is not an environment of the dataset, or nothing would be left.
        """
        known = sorted(set(self.environments))
        for name in names:
            if name not in known:
                raise InputError(
                    "--exclude-env", f"no environment {name!r} in the dataset (has {known})"
                )
        keep = [k for k, env in enumerate(self.environments) if env not in set(names)]
        if not keep:
            raise InputError("--exclude-env", f"excluding {sorted(set(names))} leaves no map")
        return self.subset(keep)

    def save(self, path: str | Path, key: str = "") -> None:
        buf = io.BytesIO()
        meta = {
            "format": DATASET_FORMAT,
            "version": DATASET_VERSION,
            "key": key,
            "map_names": self.map_names,
            "environments": self.environments,
        }
        arrays = {name: getattr(self, name) for name in _ARRAYS}
        if self.edge_opening is not None:
            arrays["edge_opening"] = self.edge_opening
        np.savez_compressed(buf, meta=np.array(json.dumps(meta)), **arrays)
        atomic_write_bytes(Path(path), buf.getvalue())


def load_dataset(path: str | Path) -> tuple[Dataset, str]:
    """Read a dataset file; returns the dataset and its cache key."""
    path = Path(path)
    try:
        with np.load(path, allow_pickle=False) as z:
            meta: dict[str, Any] = json.loads(str(z["meta"]))
            if meta.get("format") != DATASET_FORMAT or meta.get("version") != DATASET_VERSION:
                raise InputError(str(path), f"not a version-{DATASET_VERSION} rooms dataset")
            arrays = {name: np.asarray(z[name]) for name in _ARRAYS}
            if "edge_opening" in z.files:
                arrays["edge_opening"] = np.asarray(z["edge_opening"])
            ds = Dataset(
                **arrays, map_names=list(meta["map_names"]), environments=list(meta["environments"])
            )
    except FileNotFoundError:
        raise InputError(str(path), "no such dataset file") from None
    except (OSError, ValueError, KeyError, TypeError) as exc:
        raise InputError(str(path), f"not a rooms dataset ({type(exc).__name__})") from None
    return ds, str(meta.get("key", ""))


def dataset_from_maps(maps: list[LabelledMap]) -> Dataset:
    """Stack labelled maps into one :class:`Dataset`."""
    if not maps:
        raise InputError("maps", "need at least one map")
    return Dataset(
        X=np.concatenate([m.features.values for m in maps]),
        y=np.concatenate([m.border for m in maps]),
        edge_map=np.concatenate([np.full(len(m.border), k, np.int64) for k, m in enumerate(maps)]),
        edges=np.concatenate([m.features.graph.edges for m in maps]).reshape(-1, 2),
        node_rooms=np.concatenate([m.rooms for m in maps]),
        n_nodes=np.array([m.features.graph.n_nodes for m in maps], np.int64),
        n_rooms=np.array([m.n_rooms for m in maps], np.int64),
        n_polygon_rooms=np.array([m.n_polygon_rooms for m in maps], np.int64),
        map_names=[m.name for m in maps],
        environments=[m.environment for m in maps],
        edge_opening=None
        if any(m.openings is None for m in maps)
        else np.concatenate([np.asarray(m.openings, np.int8) for m in maps]),
    )


def dataset_key(
    paths: list[Path], params: FeatureParams, truth_params: RoomTruthParams | None = None
) -> str:
    """Cache key: the map files' names, sizes and modification times, and the parameters."""
    h = hashlib.sha256((repr(params) + repr(truth_params or RoomTruthParams())).encode())
    for p in paths:
        st = p.stat()
        h.update(f"{p.resolve()}|{st.st_size}|{st.st_mtime_ns}".encode())
    return h.hexdigest()


def build_dataset(
    specs: list[str | Path],
    out: str | Path,
    params: FeatureParams | None = None,
    world: str | None = None,
    truth_params: RoomTruthParams | None = None,
) -> tuple[Dataset, bool]:
    """Compute (or reuse) the feature table of the maps ``specs`` and write it to ``out``.

    Returns the dataset and whether the cached file was reused (same maps, same feature and
    ground-truth parameters).
    """
    params = params or FeatureParams()
    truth_params = truth_params or RoomTruthParams()
    paths = [map_path(s) for s in specs]
    for p in paths:
        if not p.exists():
            raise InputError(str(p), "no such map file")
    key = dataset_key(paths, params, truth_params)
    out = Path(out)
    if out.exists():
        try:
            ds, old_key = load_dataset(out)
            if old_key == key:
                return ds, True
        except InputError:
            pass
    ds = dataset_from_maps(
        [labelled_map(p, world, params, truth_params=truth_params) for p in paths]
    )
    ds.save(out, key)
    return ds, False


def rocs_as_dicts(rocs: list[FeatureROC]) -> list[dict[str, Any]]:
    return [asdict(r) for r in rocs]


def plot_segmentation(
    positions: NDArray[np.float64],
    labels: NDArray[np.int64],
    path: str | Path,
    world: World | None = None,
    title: str = "",
) -> None:
    """Nodes coloured by room (Figures 5.20-5.27), over the world's walls when given."""
    fig = Figure(figsize=(8, 6), dpi=120)
    ax = fig.add_subplot(1, 1, 1)
    if world is not None:
        plot_world(
            world,
            ax,
            show_labels=False,
            show_lights=False,
            show_home=False,
            show_legend=False,
            show_furniture=True,
        )
    ax.scatter(positions[:, 0], positions[:, 1], c=labels, cmap="tab10", s=6, zorder=5)
    ax.set_aspect("equal")
    ax.set_title(title)
    atomic_savefig(fig, path)
