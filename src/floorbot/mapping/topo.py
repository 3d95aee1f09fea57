"""The topo-metric map (Section 2.3.1): nodes, edges and the part-lane-node hierarchy.

The map is an undirected graph of nodes. Every node holds its estimated pose, the timestamps
(main-loop cycles) at which it was created and revisited, the particle cloud at creation
(Section 2.5.2) and, with a camera, the fisheye image captured there and its unfolded form.
Nodes form lanes (straight lines of nodes, in driving order) and lanes form parts (uninterrupted
sets of meandering lanes, Figure 2.2); parts form the part graph (parent, piercing parts,
piercing depth D, Section 2.4.2.2). Planning state lives here too: blocked edges and unusable
nodes (Section 2.5.4.2), and the per-border-node flags "no valid starting node" for parallel and
piercing lanes (Section 2.4.2.1), cleared automatically when the map near them changes.

Node, lane and part ids are 0..N-1 in creation order. Positions are *estimated* world
coordinates (metres); the map never sees ground truth.

Every change is appended to a journal (:attr:`TopoMap.journal`, :class:`Change`); the obstacle
map's cache (Equation 2.5) and the map file writer read it from a cursor of their own, so that
neither has to be told of changes explicitly.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import NamedTuple, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.errors import ImageFormatError, InputError, MapIndexError
from floorbot.geometry import Pose2D
from floorbot.mapping.params import TopoMapParams

#: Shape of the stored fisheye image: half resolution of the 1280 x 1024 camera (Section 5.3.1).
FISHEYE_SHAPE = (512, 640)
#: Shape of the stored unfolded panoramic image (Table A.2's 288 x 48).
UNFOLDED_SHAPE = (48, 288)

ImageSource = Callable[[int, str], "NDArray[np.uint8] | None"]


class LaneKind(enum.Enum):
    """How a lane was driven (Section 2.5.5): the run's first lane, a parallel (meander) lane,
    or a piercing lane that starts a piercing part."""

    FIRST = "first"
    PARALLEL = "parallel"
    PIERCING = "piercing"


@dataclass(eq=False)
class Part:
    """A part: an uninterrupted set of meandering lanes (Section 2.3.1, 2.4.2).

    Attributes
    ----------
    id : int
    parent : int or None
        The part containing the border node this part was attached to; None for the first part.
    piercing : bool
        The part's first lane is a piercing lane (a *piercing part*, Section 2.4.2.2).
    depth : int
        Piercing depth D: the number of piercing parts on the part-graph path from this part
        to the first part, this part included (Section 2.4.2.2).
    lanes : list of int
        Lane ids in creation order.
    """

    id: int
    parent: int | None
    piercing: bool
    depth: int
    lanes: list[int] = field(default_factory=list)


@dataclass(eq=False)
class Lane:
    """A straight line of nodes in one part (Section 2.3.1).

    Attributes
    ----------
    id : int
    part : int
    kind : LaneKind
    nodes : list of int
        Node ids in driving order.
    completed : bool
        The lane-driving automaton finished the lane (:meth:`TopoMap.complete_lane`).
    """

    id: int
    part: int
    kind: LaneKind
    nodes: list[int] = field(default_factory=list)
    completed: bool = False


@dataclass(eq=False)
class Node:
    """A place in the map (Section 2.3.1). Change it only through :class:`TopoMap`'s methods.

    Attributes
    ----------
    id : int
    pose : Pose2D
        Estimated pose at creation (world frame, estimated).
    part, lane : int
    timestamps : list of int
        Cycle of creation first, then every revisit, strictly ascending (T_k, Section 2.3.2).
    particles : (P, 3) float64
        Particle cloud (x, y, theta) at creation (Section 2.5.2), rounded to float32 precision
        so that the map file holds exactly what the robot used.
    unusable : bool
        Marked unusable by path following (Section 2.5.4.2); never a border node.
    has_image, has_unfolded : bool
        Whether the node has a fisheye / unfolded image (runs without a camera have none);
        read them with :meth:`TopoMap.image` / :meth:`TopoMap.unfolded`.
    """

    id: int
    pose: Pose2D
    part: int
    lane: int
    timestamps: list[int]
    particles: NDArray[np.float64]
    unusable: bool = False
    has_image: bool = False
    has_unfolded: bool = False


class Change(NamedTuple):
    """One journal entry of a :class:`TopoMap`.

    ``kind`` is one of ``"part"`` (a = part), ``"lane"`` (a = lane), ``"lane_done"`` (a = lane),
    ``"node"`` (a = node), ``"edge"`` (a < b), ``"visit"`` (a = node, b = cycle), ``"block"``
    (a < b), ``"unusable"`` (a = node), ``"no_start"`` (a = node, b = 1 for piercing lanes / 0
    for parallel lanes, c = 1 set / 0 cleared), ``"images"`` (a = node, b = 1 if a fisheye
    image was attached, c = 1 if an unfolded one was; :meth:`TopoMap.set_images`).
    """

    kind: str
    a: int
    b: int = -1
    c: int = -1


def _check_image(
    image: ArrayLike | None, shape: tuple[int, int], name: str
) -> NDArray[np.uint8] | None:
    if image is None:
        return None
    arr = np.asarray(image)
    if arr.dtype != np.uint8 or arr.shape != shape:
        raise ImageFormatError(
            name, f"expected a {shape[0]} x {shape[1]} uint8 image, got {arr.shape} {arr.dtype}"
        )
    out = np.array(arr, copy=True, order="C")  # the caller may reuse its camera buffer
    out.flags.writeable = False
    return out


def _edge_key(a: int, b: int) -> tuple[int, int]:
    return (a, b) if a < b else (b, a)


class ObstacleListenable(Protocol):
    """What :meth:`TopoMap.watch` needs of an obstacle map (:class:`~floorbot.mapping.
    obstacles.ObstacleMap`): a listener hook called with the (N, 2) points added or deleted."""

    def add_listener(self, listener: Callable[[NDArray[np.float64]], None]) -> None: ...


class TopoMap:
    """The topo-metric map with a uniform-grid spatial index (Section 2.3.1).

    Parameters
    ----------
    params : TopoMapParams, optional
        Spatial index and flag bookkeeping (our choices, see :class:`TopoMapParams`).
    """

    def __init__(self, params: TopoMapParams | None = None) -> None:
        self.params = params or TopoMapParams()
        self._nodes: list[Node] = []
        self._lanes: list[Lane] = []
        self._parts: list[Part] = []
        self._part_nodes: list[list[int]] = []
        self._last_completed: dict[int, int] = {}  # part -> most recently completed lane
        self._xy = np.empty((64, 2))
        self._theta = np.empty(64)
        self._part_of = np.empty(64, dtype=np.int64)
        self._grid: dict[tuple[int, int], list[int]] = {}
        self._adj: list[set[int]] = []
        self._edges: list[tuple[int, int]] = []
        self._blocked: set[tuple[int, int]] = set()
        self._no_start: tuple[set[int], set[int]] = (set(), set())  # parallel, piercing
        self._border_cache: dict[int, bool] = {}
        self._images: dict[int, NDArray[np.uint8]] = {}
        self._unfolded: dict[int, NDArray[np.uint8]] = {}
        self._image_source: ImageSource | None = None
        self._last_node: int | None = None
        self.journal: list[Change] = []

    # ------------------------------------------------------------------ sizes and access
    @property
    def n_nodes(self) -> int:
        return len(self._nodes)

    @property
    def n_lanes(self) -> int:
        return len(self._lanes)

    @property
    def n_parts(self) -> int:
        return len(self._parts)

    @property
    def n_edges(self) -> int:
        return len(self._edges)

    def node(self, i: int) -> Node:
        """Node ``i`` (raises :class:`MapIndexError` if there is none)."""
        return self._nodes[self._node_index(i)]

    def lane(self, lane: int) -> Lane:
        """Lane ``lane``."""
        if not 0 <= lane < len(self._lanes):
            raise MapIndexError(f"no lane {lane} (the map has {len(self._lanes)})")
        return self._lanes[lane]

    def part(self, p: int) -> Part:
        """Part ``p``."""
        if not 0 <= p < len(self._parts):
            raise MapIndexError(f"no part {p} (the map has {len(self._parts)})")
        return self._parts[p]

    def nodes(self) -> Sequence[Node]:
        """All nodes in id order (read-only view; change them through the map's methods)."""
        return tuple(self._nodes)

    def lanes(self) -> Sequence[Lane]:
        """All lanes in id order."""
        return tuple(self._lanes)

    def parts(self) -> Sequence[Part]:
        """All parts in id order."""
        return tuple(self._parts)

    @property
    def positions(self) -> NDArray[np.float64]:
        """(N, 2) float64 estimated positions of all nodes in id order (read-only view)."""
        view = self._xy[: len(self._nodes)]
        view.flags.writeable = False
        return view

    @property
    def headings(self) -> NDArray[np.float64]:
        """(N,) float64 estimated headings (radians) of all nodes in id order (read-only)."""
        view = self._theta[: len(self._nodes)]
        view.flags.writeable = False
        return view

    @property
    def node_parts(self) -> NDArray[np.int64]:
        """(N,) int64 part of every node in id order (read-only view)."""
        view = self._part_of[: len(self._nodes)]
        view.flags.writeable = False
        return view

    @property
    def last_node(self) -> int | None:
        """The node most recently created or visited (Section 2.4.1), None in an empty map."""
        return self._last_node

    def _node_index(self, i: int) -> int:
        if not 0 <= i < len(self._nodes):
            raise MapIndexError(f"no node {i} (the map has {len(self._nodes)})")
        return int(i)

    # ------------------------------------------------------------------ hierarchy
    def add_part(self, parent: int | None, piercing: bool) -> int:
        """Start a new part attached to ``parent`` (None only for the first part).

        Returns
        -------
        int
            The new part's id; its piercing depth is the parent's plus one if ``piercing``.
        """
        if parent is None:
            if self._parts:
                raise InputError("TopoMap.add_part", "only the first part has no parent", "parent")
            depth = int(piercing)
        else:
            depth = self.part(parent).depth + int(piercing)
        p = len(self._parts)
        self._parts.append(Part(p, parent, bool(piercing), depth))
        self._part_nodes.append([])
        self.journal.append(Change("part", p))
        return p

    def add_lane(self, part: int, kind: LaneKind) -> int:
        """Start a new lane in ``part``.

        A piercing part's first lane must be a PIERCING lane and a PIERCING lane must be the
        first lane of a piercing part; a FIRST lane is the first lane of the first part.
        """
        prt = self.part(part)
        kind = LaneKind(kind)
        first_of_part = not prt.lanes
        if kind is LaneKind.PIERCING and not (prt.piercing and first_of_part):
            raise InputError("TopoMap.add_lane", "a piercing lane starts a piercing part", "kind")
        if prt.piercing and first_of_part and kind is not LaneKind.PIERCING:
            raise InputError("TopoMap.add_lane", "a piercing part starts with a piercing lane")
        if kind is LaneKind.FIRST and not (prt.parent is None and first_of_part):
            raise InputError("TopoMap.add_lane", "the first lane starts the first part", "kind")
        lane = len(self._lanes)
        self._lanes.append(Lane(lane, part, kind))
        prt.lanes.append(lane)
        self.journal.append(Change("lane", lane))
        return lane

    def complete_lane(self, lane: int) -> None:
        """Mark ``lane`` completed; it becomes its part's most recently completed lane."""
        ln = self.lane(lane)
        if ln.completed:
            return
        ln.completed = True
        self._last_completed[ln.part] = lane
        self.journal.append(Change("lane_done", lane))

    def last_completed_lane(self, part: int) -> int | None:
        """The most recently completed lane of ``part``, None if none is completed."""
        self.part(part)
        return self._last_completed.get(part)

    # ------------------------------------------------------------------ nodes
    def add_node(
        self,
        pose: Pose2D,
        cycle: int,
        lane: int,
        particles: ArrayLike | None = None,
        image: ArrayLike | None = None,
        unfolded: ArrayLike | None = None,
    ) -> int:
        """Append a node to ``lane`` (Section 2.5.1: created at the end of a main-loop cycle).

        Parameters
        ----------
        pose : Pose2D
            Estimated pose.
        cycle : int
            Main-loop cycle of creation, the node's first timestamp.
        lane : int
            An open (not completed) lane.
        particles : (P, 3) array_like, optional
            Particle cloud at creation; stored rounded to float32 precision. None: (0, 3).
        image : (512, 640) uint8, optional
            Fisheye image at half resolution.
        unfolded : (48, 288) uint8, optional
            Unfolded panoramic image.

        Returns
        -------
        int
            The new node's id.
        """
        ln = self.lane(lane)
        if ln.completed:
            raise InputError("TopoMap.add_node", f"lane {lane} is completed", "lane")
        cloud = np.zeros((0, 3)) if particles is None else np.asarray(particles, dtype=np.float64)
        if cloud.ndim != 2 or cloud.shape[1] != 3 or not np.all(np.isfinite(cloud)):
            raise InputError(
                "TopoMap.add_node",
                f"expected finite (P, 3) particles, got {cloud.shape}",
                "particles",
            )
        cloud = cloud.astype(np.float32).astype(np.float64)
        img = _check_image(image, FISHEYE_SHAPE, "TopoMap.add_node image")
        unf = _check_image(unfolded, UNFOLDED_SHAPE, "TopoMap.add_node unfolded")
        i = len(self._nodes)
        if i == len(self._xy):
            self._grow()
        node = Node(
            i,
            pose,
            ln.part,
            lane,
            [int(cycle)],
            cloud,
            has_image=img is not None,
            has_unfolded=unf is not None,
        )
        self._nodes.append(node)
        self._xy[i] = (pose.x, pose.y)
        self._theta[i] = pose.theta
        self._part_of[i] = ln.part
        self._grid.setdefault(self._cell_of(pose.x, pose.y), []).append(i)
        self._adj.append(set())
        self._part_nodes[ln.part].append(i)
        ln.nodes.append(i)
        if img is not None:
            self._images[i] = img
        if unf is not None:
            self._unfolded[i] = unf
        self._last_node = i
        self.journal.append(Change("node", i))
        xy = self._xy[i]
        if self._border_cache:
            for k in self.nodes_within(xy, self.params.border_radius_m):
                self._border_cache.pop(int(k), None)
        self.invalidate_near(xy, self.params.no_start_radius_m)
        return i

    def _grow(self) -> None:
        cap = 2 * len(self._xy)
        for name in ("_xy", "_theta", "_part_of"):
            old = getattr(self, name)
            new = np.empty((cap, *old.shape[1:]), dtype=old.dtype)
            new[: len(old)] = old
            setattr(self, name, new)

    def visit(self, i: int, cycle: int) -> None:
        """Record a revisit of node ``i`` at ``cycle`` (appended to T_k, Section 2.3.2).

        A second visit in the same cycle is ignored; an earlier cycle than the node's last
        timestamp is an error (timestamps are ascending).
        """
        node = self.node(i)
        cycle = int(cycle)
        last = node.timestamps[-1]
        self._last_node = node.id
        if cycle == last:
            return
        if cycle < last:
            raise InputError(
                "TopoMap.visit", f"cycle {cycle} precedes node {i}'s last timestamp {last}", "cycle"
            )
        node.timestamps.append(cycle)
        self.journal.append(Change("visit", node.id, cycle))
        self.invalidate_near(self._xy[node.id], self.params.no_start_radius_m)

    def mark_unusable(self, i: int) -> None:
        """Mark node ``i`` unusable (Section 2.5.4.2): it is no longer a border node."""
        node = self.node(i)
        if not node.unusable:
            node.unusable = True
            self.journal.append(Change("unusable", node.id))

    def timestamps_of(self, ids: Iterable[int]) -> list[int]:
        """The timestamps of the nodes ``ids``, concatenated (T_k of several nodes)."""
        nodes = self._nodes
        out: list[int] = []
        for i in ids:
            out.extend(nodes[int(i)].timestamps)
        return out

    def part_nodes(self, p: int) -> list[int]:
        """Node ids of part ``p`` in creation order."""
        self.part(p)
        return list(self._part_nodes[p])

    def lane_nodes(self, lane: int) -> list[int]:
        """Node ids of ``lane`` in driving order."""
        return list(self.lane(lane).nodes)

    # ------------------------------------------------------------------ images
    def image(self, i: int) -> NDArray[np.uint8] | None:
        """(512, 640) uint8 fisheye image of node ``i``, None if it has none."""
        node = self.node(i)
        if not node.has_image:
            return None
        img = self._images.get(node.id)
        if img is None and self._image_source is not None:
            img = self._image_source(node.id, "fisheye")
        return img

    def unfolded(self, i: int) -> NDArray[np.uint8] | None:
        """(48, 288) uint8 unfolded image of node ``i``, None if it has none (kept in memory
        once read from a file)."""
        node = self.node(i)
        if not node.has_unfolded:
            return None
        img = self._unfolded.get(node.id)
        if img is None and self._image_source is not None:
            img = self._image_source(node.id, "unfolded")
            if img is not None:
                self._unfolded[node.id] = img
        return img

    def set_images(
        self, i: int, image: ArrayLike | None = None, unfolded: ArrayLike | None = None
    ) -> None:
        """Attach images to the existing node ``i`` (e.g. rendered after the run).

        A node's images are written once: attaching a kind the node already has is an error.

        Parameters
        ----------
        i : int
        image : (512, 640) uint8, optional
            Fisheye image at half resolution.
        unfolded : (48, 288) uint8, optional
            Unfolded panoramic image.

        Raises
        ------
        InputError
            Neither image given, or the node already has an image of a given kind.
        ImageFormatError
            An image of the wrong shape or dtype.
        """
        node = self.node(i)
        if image is None and unfolded is None:
            raise InputError("TopoMap.set_images", f"no image given for node {node.id}")
        for given, has, kind in (
            (image, node.has_image, "fisheye"),
            (unfolded, node.has_unfolded, "unfolded"),
        ):
            if given is not None and has:
                raise InputError(
                    "TopoMap.set_images",
                    f"node {node.id} already has an image of kind {kind!r}",
                    kind,
                )
        img = _check_image(image, FISHEYE_SHAPE, "TopoMap.set_images image")
        unf = _check_image(unfolded, UNFOLDED_SHAPE, "TopoMap.set_images unfolded")
        if img is not None:
            self._images[node.id] = img
            node.has_image = True
        if unf is not None:
            self._unfolded[node.id] = unf
            node.has_unfolded = True
        self.journal.append(Change("images", node.id, int(img is not None), int(unf is not None)))

    def set_image_source(self, source: ImageSource | None) -> None:
        """Where images not held in memory are read from: ``source(node, "fisheye" |
        "unfolded")`` (set by :class:`floorbot.mapping.MapWriter` and
        :func:`floorbot.mapping.load_map`)."""
        self._image_source = source

    def release_images(self, ids: Iterable[int]) -> None:
        """Drop the in-memory fisheye images of ``ids`` (they must be readable from the image
        source, e.g. once a :class:`MapWriter` has committed them)."""
        if self._image_source is None:
            raise InputError("TopoMap.release_images", "no image source to read them back from")
        for i in ids:
            self._images.pop(int(i), None)

    # ------------------------------------------------------------------ edges
    def add_edge(self, a: int, b: int) -> None:
        """Connect nodes ``a`` and ``b`` (undirected; adding an existing edge does nothing)."""
        a, b = self._node_index(a), self._node_index(b)
        if a == b:
            raise InputError("TopoMap.add_edge", f"an edge needs two nodes, got {a} twice")
        if b in self._adj[a]:
            return
        self._adj[a].add(b)
        self._adj[b].add(a)
        key = _edge_key(a, b)
        self._edges.append(key)
        self.journal.append(Change("edge", *key))

    def has_edge(self, a: int, b: int) -> bool:
        a, b = self._node_index(a), self._node_index(b)
        return b in self._adj[a]

    def neighbours(self, i: int) -> list[int]:
        """Ids of the nodes connected to ``i``, ascending."""
        return sorted(self._adj[self._node_index(i)])

    def edges(self) -> NDArray[np.int64]:
        """(E, 2) int64 edges (smaller id first) in the order they were added."""
        if not self._edges:
            return np.zeros((0, 2), dtype=np.int64)
        return np.array(self._edges, dtype=np.int64)

    def block_edge(self, a: int, b: int) -> None:
        """Block the edge (a, b) (Section 2.5.4.2: its travel cost is greatly increased)."""
        if not self.has_edge(a, b):
            raise MapIndexError(f"no edge ({a}, {b}) to block")
        key = _edge_key(int(a), int(b))
        if key not in self._blocked:
            self._blocked.add(key)
            self.journal.append(Change("block", *key))

    def is_blocked(self, a: int, b: int) -> bool:
        return _edge_key(int(a), int(b)) in self._blocked

    def blocked_edges(self) -> NDArray[np.int64]:
        """(B, 2) int64 blocked edges, smaller id first, sorted."""
        if not self._blocked:
            return np.zeros((0, 2), dtype=np.int64)
        return np.array(sorted(self._blocked), dtype=np.int64)

    # ------------------------------------------------------------------ spatial index
    def _cell_of(self, x: float, y: float) -> tuple[int, int]:
        c = self.params.grid_cell_m
        return (math.floor(x / c), math.floor(y / c))

    def nodes_within(
        self, xy: ArrayLike, radius_m: float, part: int | None = None, strict: bool = False
    ) -> NDArray[np.int64]:
        """Ids (ascending) of the nodes whose estimated position is within ``radius_m`` of
        ``xy`` (distance <= radius, or < radius if ``strict``).

        Parameters
        ----------
        xy : (2,) array_like
            Query position, world frame (estimated).
        radius_m : float
        part : int, optional
            Only nodes of this part.
        strict : bool
            Distance < radius (Equation 2.3's test) instead of <=.

        Returns
        -------
        (K,) int64
        """
        q = np.asarray(xy, dtype=np.float64)
        x, y = float(q[0]), float(q[1])
        n = len(self._nodes)
        if n == 0 or radius_m < 0:
            return np.zeros(0, dtype=np.int64)
        c = self.params.grid_cell_m
        i0, i1 = math.floor((x - radius_m) / c), math.floor((x + radius_m) / c)
        j0, j1 = math.floor((y - radius_m) / c), math.floor((y + radius_m) / c)
        if (i1 - i0 + 1) * (j1 - j0 + 1) > max(len(self._grid), 16):
            cand = np.arange(n, dtype=np.int64)
        else:
            ids: list[int] = []
            grid = self._grid
            for i in range(i0, i1 + 1):
                for j in range(j0, j1 + 1):
                    cell = grid.get((i, j))
                    if cell:
                        ids.extend(cell)
            if not ids:
                return np.zeros(0, dtype=np.int64)
            cand = np.array(ids, dtype=np.int64)
        d = self._xy[cand]
        d2 = (d[:, 0] - x) ** 2 + (d[:, 1] - y) ** 2
        keep = d2 < radius_m * radius_m if strict else d2 <= radius_m * radius_m
        if part is not None:
            keep &= self._part_of[cand] == part
        out = cand[keep]
        out.sort()
        return out

    def nearest(self, xy: ArrayLike) -> int:
        """Id of the node nearest to ``xy`` (the smallest id among equally near ones)."""
        n = len(self._nodes)
        if n == 0:
            raise MapIndexError("nearest node of an empty map")
        q = np.asarray(xy, dtype=np.float64)
        x, y = float(q[0]), float(q[1])
        if n > 64:
            # the 3 x 3 cells around the query cover every point within one cell size of it
            c = self.params.grid_cell_m
            cand = self.nodes_within(q, c)
            if len(cand):
                p = self._xy[cand]
                d2 = (p[:, 0] - x) ** 2 + (p[:, 1] - y) ** 2
                return int(cand[int(np.argmin(d2))])
        p = self._xy[:n]
        d2 = (p[:, 0] - x) ** 2 + (p[:, 1] - y) ** 2
        return int(np.argmin(d2))

    # ------------------------------------------------------------------ planning support
    def border_nodes(self, p: int, extending: bool = True) -> list[int]:
        """Border nodes of part ``p`` (Section 2.4.2.1), ascending; unusable nodes excluded.

        Parameters
        ----------
        p : int
        extending : bool
            True (extending the part with a parallel lane): the nodes of the part's most
            recently completed lane, as the dissertation prescribes. False (attaching a new
            part): the part's nodes "not fully surrounded by other nodes". The dissertation
            omits its decision tree; ours (our choice) calls a node surrounded when the
            bearings to the map's other nodes within ``params.border_radius_m`` leave no
            angular gap wider than ``params.border_gap_rad``.
        """
        self.part(p)
        if extending:
            lane = self._last_completed.get(p)
            if lane is None:
                return []
            return sorted(i for i in self._lanes[lane].nodes if not self._nodes[i].unusable)
        out = []
        for i in self._part_nodes[p]:
            if self._nodes[i].unusable:
                continue
            flag = self._border_cache.get(i)
            if flag is None:
                flag = self._is_unsurrounded(i)
                self._border_cache[i] = flag
            if flag:
                out.append(i)
        return sorted(out)

    def _is_unsurrounded(self, i: int) -> bool:
        near = self.nodes_within(self._xy[i], self.params.border_radius_m)
        near = near[near != i]
        if len(near) < 2:
            return True
        d = self._xy[near] - self._xy[i]
        bearings = np.sort(np.arctan2(d[:, 1], d[:, 0]))
        gaps = np.diff(np.concatenate([bearings, bearings[:1] + 2.0 * np.pi]))
        return bool(gaps.max() > self.params.border_gap_rad)

    def no_start(self, i: int, piercing: bool) -> bool:
        """Flag of Section 2.4.2.1: border node ``i`` has no valid starting node for a
        parallel (``piercing=False``) or piercing lane."""
        return self._node_index(i) in self._no_start[int(bool(piercing))]

    def set_no_start(self, i: int, piercing: bool) -> None:
        """Set the "no valid starting node" flag of node ``i`` for one lane type."""
        i = self._node_index(i)
        flags = self._no_start[int(bool(piercing))]
        if i not in flags:
            flags.add(i)
            self.journal.append(Change("no_start", i, int(bool(piercing)), 1))

    def invalidate_near(self, xy: ArrayLike, radius_m: float) -> None:
        """Clear both "no valid starting node" flags of the nodes within ``radius_m`` of each
        position in ``xy`` ((2,) or (M, 2), world frame, estimated)."""
        flagged = self._no_start[0] | self._no_start[1]
        if not flagged:
            return
        pts = np.asarray(xy, dtype=np.float64).reshape(-1, 2)
        if len(pts) > 8:
            # many points (a laser sweep or a deletion): one query around their bounding box,
            # distances only for the flagged nodes among its result
            lo, hi = pts.min(axis=0), pts.max(axis=0)
            centre = 0.5 * (lo + hi)
            near = self.nodes_within(centre, radius_m + 0.5 * float(np.hypot(*(hi - lo))))
            cand = np.array([k for k in near.tolist() if k in flagged], dtype=np.int64)
            if len(cand) == 0:
                return
            d2 = ((self._xy[cand][:, None, :] - pts[None, :, :]) ** 2).sum(axis=2)
            hit = cand[(d2 <= radius_m * radius_m).any(axis=1)]
        else:
            # a few points (contacts, a short laser image): test the flagged nodes directly,
            # with nodes_within's distance test
            cand = np.array(sorted(flagged), dtype=np.int64)
            xy = self._xy[cand]
            r2 = radius_m * radius_m
            keep = np.zeros(len(cand), dtype=bool)
            for px, py in pts.tolist():
                keep |= (xy[:, 0] - px) ** 2 + (xy[:, 1] - py) ** 2 <= r2
            hit = cand[keep]
        for k in hit.tolist():
            for piercing, flags in enumerate(self._no_start):
                if k in flags:
                    flags.discard(k)
                    self.journal.append(Change("no_start", k, piercing, 0))

    def no_start_nodes(self, piercing: bool) -> list[int]:
        """Ids of the nodes flagged "no valid starting node" for one lane type, ascending."""
        return sorted(self._no_start[int(bool(piercing))])

    def watch(self, obstacles: ObstacleListenable) -> None:
        """Clear "no valid starting node" flags near obstacle points that ``obstacles`` adds or
        deletes from now on (within ``params.no_start_radius_m``)."""
        obstacles.add_listener(self._on_obstacles_changed)

    def _on_obstacles_changed(self, points_world: NDArray[np.float64]) -> None:
        self.invalidate_near(points_world, self.params.no_start_radius_m)
