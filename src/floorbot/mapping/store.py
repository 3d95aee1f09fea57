"""The map file: one SQLite database per run, written as the run goes (``docs/map-format.md``).

:class:`MapWriter` follows a :class:`TopoMap` and an :class:`ObstacleMap`: each
:meth:`MapWriter.flush` (once per main-loop cycle, or per node) reads what changed since the
last flush — the topo map's change journal from the writer's cursor, the obstacle points past
the last one written, the obstacle map's deletion journal — and commits it in one transaction.
A process killed at any moment therefore leaves a file that opens and holds every transaction
committed before the kill.

Durability (our choice, see ``docs/mapping.md``): the file is in WAL mode with
``synchronous=NORMAL`` while it is written. A commit appends to the write-ahead log without an
fsync; it survives the death of the process (the operating system holds the data), and after a
power loss the file is still consistent, missing at most the last transactions. Checkpoints
(copying the log into the database, with an fsync) run in a worker thread on a connection of
its own, so the main loop never waits for them; the same worker encodes the PNG images, which
OpenCV does without holding the GIL. Closing the writer checkpoints everything and switches the
file to rollback-journal mode, leaving one self-contained file.

:func:`load_map` gives back the objects the robot used: a :class:`LoadedMap` with the
``TopoMap`` (images read lazily from the file), the ``ObstacleMap`` and the run's metadata.
"""

from __future__ import annotations

import dataclasses
import json
import os
import sqlite3
import threading
from collections.abc import Iterator
from concurrent.futures import Future, ThreadPoolExecutor
from contextlib import contextmanager
from dataclasses import dataclass, field
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import cv2
import numpy as np
from numpy.typing import NDArray

from floorbot import __version__
from floorbot.errors import FloorbotError, InputError, MapFormatError
from floorbot.geometry import Pose2D
from floorbot.mapping.obstacles import ObstacleMap
from floorbot.mapping.params import ObstacleMapParams, TopoMapParams, _check_int
from floorbot.mapping.topo import (
    FISHEYE_SHAPE,
    UNFOLDED_SHAPE,
    ImageSource,
    LaneKind,
    TopoMap,
)

#: ``PRAGMA user_version`` of the files this module writes and reads.
SCHEMA_VERSION = 1
#: Value of ``meta.format``: marks a SQLite file as a floorbot map.
MAGIC = "floorbot-map"

IMAGE_SHAPES = {"fisheye": FISHEYE_SHAPE, "unfolded": UNFOLDED_SHAPE}

_SCHEMA = """
CREATE TABLE meta (key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE parts (
    id INTEGER PRIMARY KEY, parent INTEGER, piercing INTEGER NOT NULL, depth INTEGER NOT NULL
);
CREATE TABLE lanes (
    id INTEGER PRIMARY KEY, part INTEGER NOT NULL, kind TEXT NOT NULL, completed_order INTEGER
);
CREATE TABLE nodes (
    id INTEGER PRIMARY KEY, lane INTEGER NOT NULL, part INTEGER NOT NULL,
    x REAL NOT NULL, y REAL NOT NULL, theta REAL NOT NULL,
    unusable INTEGER NOT NULL DEFAULT 0,
    no_start_parallel INTEGER NOT NULL DEFAULT 0, no_start_piercing INTEGER NOT NULL DEFAULT 0,
    n_particles INTEGER NOT NULL, particles BLOB NOT NULL
);
CREATE TABLE node_times (
    node INTEGER NOT NULL, cycle INTEGER NOT NULL, PRIMARY KEY (node, cycle)
) WITHOUT ROWID;
CREATE TABLE edges (
    seq INTEGER PRIMARY KEY, a INTEGER NOT NULL, b INTEGER NOT NULL,
    blocked INTEGER NOT NULL DEFAULT 0, UNIQUE (a, b)
);
CREATE TABLE images (
    node INTEGER NOT NULL, kind TEXT NOT NULL, png BLOB NOT NULL, PRIMARY KEY (node, kind)
);
CREATE TABLE obstacle_points (
    id INTEGER PRIMARY KEY, x REAL NOT NULL, y REAL NOT NULL, weight REAL NOT NULL,
    cycle INTEGER NOT NULL, alive INTEGER NOT NULL DEFAULT 1
);
"""


@dataclass(frozen=True)
class MapFileParams:
    """How a :class:`MapWriter` writes the file (all our choices; ``docs/mapping.md``).

    Attributes
    ----------
    png_compression : int
        zlib level of the lossless PNG images (0-9). Our choice: 1, the fastest level that
        compresses (our synthetic camera-like fisheye images with sensor noise shrink to
        40-60 % of their 320 KiB).
    background : bool
        Encode PNGs and checkpoint the WAL in a worker thread (True), or in :meth:`flush`.
    checkpoint_pages : int
        Run a checkpoint once this many pages were appended to the WAL since the last one
        (4096 pages of 4 KiB: 16 MiB, about 60 nodes with images).
    release_images : bool
        Drop a node's fisheye image from memory once it is committed; :meth:`TopoMap.image`
        then reads it back from the file (a 640 x 512 image is 320 KiB; 10 000 nodes would
        hold 3 GiB).
    """

    png_compression: int = 1
    background: bool = True
    checkpoint_pages: int = 4096
    release_images: bool = True

    def __post_init__(self) -> None:
        _check_int(self, ("png_compression",), 0)
        _check_int(self, ("checkpoint_pages",), 1)
        if self.png_compression > 9:
            raise InputError("MapFileParams", "must be 0..9", "png_compression")


def encode_png(image: NDArray[np.uint8], level: int = 1) -> bytes:
    """Encode a grey image as a lossless PNG (OpenCV ``imencode``).

    Level 0 stores the rows unfiltered and uncompressed; other levels use the SUB row filter,
    which compressed our rendered fisheye images as well as libpng's adaptive choice at about
    half its time.
    """
    row_filter = cv2.IMWRITE_PNG_FILTER_NONE if level == 0 else cv2.IMWRITE_PNG_FILTER_SUB
    params = [cv2.IMWRITE_PNG_COMPRESSION, int(level), cv2.IMWRITE_PNG_FILTER, row_filter]
    ok, buf = cv2.imencode(".png", image, params)
    if not ok:
        raise InputError("encode_png", f"OpenCV could not encode a {image.shape} image")
    return buf.tobytes()


def _connect(path: Path, *, create: bool) -> sqlite3.Connection:
    mode = "rwc" if create else "rw"
    uri = f"file:{path.resolve().as_posix()}?mode={mode}"
    try:
        con = sqlite3.connect(uri, uri=True, isolation_level=None, check_same_thread=True)
    except sqlite3.Error:
        if create:
            raise
        # a read-only file: without write access a hot WAL cannot be recovered, but a cleanly
        # closed map (rollback-journal mode) reads fine
        uri = f"file:{path.resolve().as_posix()}?mode=ro"
        con = sqlite3.connect(uri, uri=True, isolation_level=None)
    return con


@contextmanager
def _transaction(con: sqlite3.Connection) -> Iterator[None]:
    con.execute("BEGIN IMMEDIATE")
    try:
        yield
    except BaseException:
        con.execute("ROLLBACK")
        raise
    con.execute("COMMIT")


class _ImageReader:
    """Reads node images from a map file on demand (the topo map's image source); images it
    does not find come from ``fallback`` (the source the map had before, e.g. the file it was
    loaded from)."""

    def __init__(self, path: Path, fallback: ImageSource | None = None) -> None:
        self.path = path
        self.fallback = fallback
        self._con: sqlite3.Connection | None = None

    def __getstate__(self) -> dict[str, object]:
        return {"path": self.path, "fallback": self.fallback, "_con": None}

    def __call__(self, node: int, kind: str) -> NDArray[np.uint8] | None:
        img = self._read(node, kind)
        if img is None and self.fallback is not None:
            return self.fallback(node, kind)
        return img

    def _read(self, node: int, kind: str) -> NDArray[np.uint8] | None:
        if self._con is None:
            self._con = _connect(self.path, create=False)
        try:
            row = self._con.execute(
                "SELECT png FROM images WHERE node = ? AND kind = ?", (node, kind)
            ).fetchone()
        except sqlite3.Error as exc:
            raise MapFormatError(str(self.path), f"cannot read images: {exc}") from None
        if row is None:
            return None
        return decode_png(row[0], self.path, node, kind)

    def close(self) -> None:
        if self._con is not None:
            self._con.close()
            self._con = None


def decode_png(
    data: bytes, path: os.PathLike[str] | str, node: int, kind: str
) -> NDArray[np.uint8]:
    """Decode a stored image; a damaged one is a :class:`MapFormatError` naming it."""
    buf = np.frombuffer(data, dtype=np.uint8)
    img = cv2.imdecode(buf, cv2.IMREAD_UNCHANGED) if len(buf) else None
    where = f"images[node={node}, kind={kind}]"
    if img is None:
        raise MapFormatError(str(path), "image is not a decodable PNG", where)
    shape = IMAGE_SHAPES.get(kind)
    if img.dtype != np.uint8 or (shape is not None and img.shape != shape):
        raise MapFormatError(
            str(path), f"image is {img.shape} {img.dtype}, expected {shape} uint8", where
        )
    out: NDArray[np.uint8] = img.astype(np.uint8, copy=False)
    out.flags.writeable = False
    return out


def _params_json(params: TopoMapParams | ObstacleMapParams) -> str:
    return json.dumps(dataclasses.asdict(params))


class MapWriter:
    """Writes a run's maps to one SQLite file as they grow (``docs/map-format.md``).

    Parameters
    ----------
    path : path-like
        The map file; must not exist (one file per run) unless ``overwrite``.
    topo : TopoMap
    obstacles : ObstacleMap
    meta : dict, optional
        JSON-serialisable run metadata (world, seed, ...), returned by :func:`load_map`.
    params : MapFileParams, optional
    overwrite : bool
        Replace an existing file.

    Notes
    -----
    Call :meth:`flush` once per main-loop cycle (or after every node); it costs one SQLite
    transaction. Use the writer as a context manager or call :meth:`close`.
    """

    def __init__(
        self,
        path: str | os.PathLike[str],
        topo: TopoMap,
        obstacles: ObstacleMap,
        meta: dict[str, Any] | None = None,
        params: MapFileParams | None = None,
        overwrite: bool = False,
    ) -> None:
        self.path = Path(path)
        self.topo = topo
        self.obstacles = obstacles
        self.params = params or MapFileParams()
        try:
            meta_json = json.dumps(meta or {})
        except (TypeError, ValueError) as exc:
            raise InputError("MapWriter", f"meta is not JSON-serialisable: {exc}", "meta") from None
        for suffix in ("", "-wal", "-shm", "-journal"):
            side = Path(f"{self.path}{suffix}")
            if side.exists():
                if not overwrite:
                    raise InputError(str(self.path), "exists (one map file per run)")
                side.unlink()
        self.path.parent.mkdir(parents=True, exist_ok=True)
        # the schema is committed in a temporary file that is then renamed, so that a file at
        # ``path`` is always a floorbot map, even if the process dies while creating it
        tmp = self.path.with_name(f".{self.path.name}.creating")
        for suffix in ("", "-journal"):
            Path(f"{tmp}{suffix}").unlink(missing_ok=True)
        con = _connect(tmp, create=True)
        with _transaction(con):
            for statement in _SCHEMA.split(";"):
                if statement.strip():
                    con.execute(statement)
            rows = {
                "format": MAGIC,
                "schema_version": str(SCHEMA_VERSION),
                "floorbot_version": __version__,
                "created_utc": datetime.now(UTC).isoformat(timespec="seconds"),
                "topo_params": _params_json(topo.params),
                "obstacle_params": _params_json(obstacles.params),
                "run": meta_json,
                "last_node": "",
            }
            con.executemany("INSERT INTO meta VALUES (?, ?)", rows.items())
            con.execute(f"PRAGMA user_version={SCHEMA_VERSION}")
        con.close()
        os.replace(tmp, self.path)
        self._con = _connect(self.path, create=False)
        self._con.execute("PRAGMA journal_mode=WAL")
        self._con.execute("PRAGMA synchronous=NORMAL")
        self._con.execute("PRAGMA wal_autocheckpoint=0")  # checkpoints run in the worker
        self._topo_cursor = 0
        self._points_written = 0
        self._deletions_written = 0
        self._completed = 0
        self._last_node: int | None = None
        self._pending: list[tuple[int, str, Future[bytes] | bytes]] = []
        self._queued: set[tuple[int, str]] = set()  # (node, kind) pending or written
        self._pool = ThreadPoolExecutor(1, "floorbot-map") if self.params.background else None
        self._checkpoint: Future[None] | None = None
        self._wal_bytes = 0
        self._local = threading.local()
        self._previous_source = topo._image_source
        self._reader = _ImageReader(self.path, self._previous_source)
        self.closed = False
        topo.set_image_source(self._reader)

    # ------------------------------------------------------------------ writing
    def _encode(self, image: NDArray[np.uint8]) -> Future[bytes] | bytes:
        level = self.params.png_compression
        if self._pool is None:
            return encode_png(image, level)
        return self._pool.submit(encode_png, image, level)

    def flush(self, wait: bool = False) -> None:
        """Commit every change since the last flush in one transaction.

        Parameters
        ----------
        wait : bool
            Wait for the images still being encoded and commit them too (otherwise a later
            flush commits them once they are ready).
        """
        if self.closed:
            raise InputError(str(self.path), "the map writer is closed")
        topo, obs, con = self.topo, self.obstacles, self._con
        journal = topo.journal
        end = len(journal)
        changes = journal[self._topo_cursor : end]
        n_points = obs.n_points
        deletions = obs.deletions[self._deletions_written :]
        ready = [p for p in self._pending if wait or not isinstance(p[2], Future) or p[2].done()]
        last = topo.last_node
        if not (changes or n_points > self._points_written or deletions or ready) and (
            last == self._last_node
        ):
            return
        new_images: list[tuple[int, str, Future[bytes] | bytes]] = []
        fresh: set[tuple[int, str]] = set()  # the keys of new_images
        try:
            with _transaction(con):
                for ch in changes:
                    kind = ch.kind
                    if kind == "node":
                        node = topo.node(ch.a)
                        cloud = node.particles.astype("<f4")
                        con.execute(
                            "INSERT INTO nodes (id, lane, part, x, y, theta, n_particles,"
                            " particles) VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
                            (
                                node.id,
                                node.lane,
                                node.part,
                                node.pose.x,
                                node.pose.y,
                                node.pose.theta,
                                len(cloud),
                                cloud.tobytes(),
                            ),
                        )
                        # every timestamp the node has by now (a map loaded from a file has
                        # revisits without journal entries); visits below may repeat them
                        con.executemany(
                            "INSERT OR IGNORE INTO node_times VALUES (?, ?)",
                            ((node.id, t) for t in node.timestamps),
                        )
                        for img_kind, has in (
                            ("fisheye", node.has_image),
                            ("unfolded", node.has_unfolded),
                        ):
                            self._queue_image(node.id, img_kind, has, new_images, fresh)
                    elif kind == "images":
                        # attached after the node (TopoMap.set_images); a node flushed after
                        # the attachment had them queued with its own row already
                        self._queue_image(ch.a, "fisheye", ch.b == 1, new_images, fresh)
                        self._queue_image(ch.a, "unfolded", ch.c == 1, new_images, fresh)
                    elif kind == "visit":
                        con.execute("INSERT OR IGNORE INTO node_times VALUES (?, ?)", (ch.a, ch.b))
                    elif kind == "edge":
                        con.execute("INSERT INTO edges (a, b) VALUES (?, ?)", (ch.a, ch.b))
                    elif kind == "block":
                        con.execute(
                            "UPDATE edges SET blocked = 1 WHERE a = ? AND b = ?", (ch.a, ch.b)
                        )
                    elif kind == "unusable":
                        con.execute("UPDATE nodes SET unusable = 1 WHERE id = ?", (ch.a,))
                    elif kind == "no_start":
                        column = "no_start_piercing" if ch.b else "no_start_parallel"
                        con.execute(f"UPDATE nodes SET {column} = ? WHERE id = ?", (ch.c, ch.a))
                    elif kind == "part":
                        prt = topo.part(ch.a)
                        con.execute(
                            "INSERT INTO parts VALUES (?, ?, ?, ?)",
                            (prt.id, prt.parent, int(prt.piercing), prt.depth),
                        )
                    elif kind == "lane":
                        ln = topo.lane(ch.a)
                        con.execute(
                            "INSERT INTO lanes (id, part, kind) VALUES (?, ?, ?)",
                            (ln.id, ln.part, ln.kind.value),
                        )
                    elif kind == "lane_done":
                        con.execute(
                            "UPDATE lanes SET completed_order = ? WHERE id = ?",
                            (self._completed, ch.a),
                        )
                        self._completed += 1
                if n_points > self._points_written:
                    sl = slice(self._points_written, n_points)
                    xy, w, t = obs.points_world[sl], obs.weights[sl], obs.cycles[sl]
                    alive = obs.alive[sl]
                    con.executemany(
                        "INSERT INTO obstacle_points VALUES (?, ?, ?, ?, ?, ?)",
                        zip(
                            range(self._points_written, n_points),
                            xy[:, 0].tolist(),
                            xy[:, 1].tolist(),
                            w.tolist(),
                            t.tolist(),
                            alive.astype(int).tolist(),
                            strict=True,
                        ),
                    )
                for ids in deletions:
                    # points deleted before they were first written carry alive = 0 already
                    con.executemany(
                        "UPDATE obstacle_points SET alive = 0 WHERE id = ?",
                        ((i,) for i in ids.tolist()),
                    )
                self._pending.extend(new_images)
                ready = [
                    p for p in self._pending if wait or not isinstance(p[2], Future) or p[2].done()
                ]
                written = 64 * (len(changes) + n_points - self._points_written)
                for node_id, img_kind, data in ready:
                    png = data.result() if isinstance(data, Future) else data
                    con.execute("INSERT INTO images VALUES (?, ?, ?)", (node_id, img_kind, png))
                    written += len(png)
                if last != self._last_node:
                    con.execute(
                        "UPDATE meta SET value = ? WHERE key = 'last_node'",
                        ("" if last is None else str(last),),
                    )
        except sqlite3.Error as exc:
            # nothing of this flush was committed: its images are submitted again next time
            self._pending = self._pending[: len(self._pending) - len(new_images)]
            raise InputError(str(self.path), f"cannot write the map file: {exc}") from None
        self._topo_cursor = end
        self._points_written = n_points
        self._deletions_written += len(deletions)
        self._last_node = last
        self._queued |= fresh
        done = {(p[0], p[1]) for p in ready}
        self._pending = [p for p in self._pending if (p[0], p[1]) not in done]
        if self.params.release_images:
            topo.release_images(n for n, k in done if k == "fisheye")
        self._wal_bytes += written
        self._maybe_checkpoint()

    def _queue_image(
        self,
        node: int,
        kind: str,
        has: bool,
        new_images: list[tuple[int, str, Future[bytes] | bytes]],
        fresh: set[tuple[int, str]],
    ) -> None:
        """Start encoding ``node``'s ``kind`` image for this flush unless it is already on its
        way to the file (written, pending, or queued earlier in this flush)."""
        key = (node, kind)
        if key in self._queued or key in fresh:
            return
        img = self._image_to_write(node, has, kind)
        if img is not None:
            new_images.append((node, kind, self._encode(img)))
            fresh.add(key)

    def _image_to_write(self, node: int, has: bool, kind: str) -> NDArray[np.uint8] | None:
        if not has:
            return None
        held = (self.topo._images if kind == "fisheye" else self.topo._unfolded).get(node)
        if held is None and self._previous_source is not None:
            held = self._previous_source(node, kind)  # e.g. a map loaded lazily from a file
        return held

    def _maybe_checkpoint(self) -> None:
        # an estimate of the bytes appended to the WAL since the last checkpoint
        if self._wal_bytes < 4096 * self.params.checkpoint_pages:
            return
        if self._checkpoint is not None and not self._checkpoint.done():
            return
        self._wal_bytes = 0
        if self._pool is None:
            self._con.execute("PRAGMA wal_checkpoint(PASSIVE)")
        else:
            self._checkpoint = self._pool.submit(self._checkpoint_in_worker)

    def _checkpoint_in_worker(self) -> None:
        con = getattr(self._local, "con", None)
        if con is None:
            con = _connect(self.path, create=False)
            self._local.con = con
        con.execute("PRAGMA wal_checkpoint(PASSIVE)")

    def close(self) -> None:
        """Flush, wait for pending images, checkpoint, and leave one self-contained file."""
        if self.closed:
            return
        self.flush(wait=True)
        if self._pool is not None:
            if self._checkpoint is not None:
                self._checkpoint.result()
            self._pool.submit(self._close_worker).result()
            self._pool.shutdown()
        self._reader.close()
        self._con.execute("PRAGMA wal_checkpoint(TRUNCATE)")
        self._con.execute("PRAGMA journal_mode=DELETE")
        self._con.close()
        self.closed = True

    def _close_worker(self) -> None:
        con = getattr(self._local, "con", None)
        if con is not None:
            con.close()
            self._local.con = None

    def __enter__(self) -> MapWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


# ---------------------------------------------------------------------- loading
@dataclass(eq=False)
class LoadedMap:
    """A map read back from its file by :func:`load_map`.

    Attributes
    ----------
    topo : TopoMap
        Images are read from the file when first asked for (``images="lazy"``).
    obstacles : ObstacleMap
    meta : dict
        The run metadata given to the :class:`MapWriter`.
    path : Path
    schema_version : int
    info : dict
        The file's ``meta`` table (format, versions, creation time, parameters).
    """

    topo: TopoMap
    obstacles: ObstacleMap
    meta: dict[str, Any]
    path: Path
    schema_version: int
    info: dict[str, str] = field(default_factory=dict)
    _reader: _ImageReader | None = None

    def close(self) -> None:
        """Close the file connection used for lazily read images."""
        if self._reader is not None:
            self._reader.close()

    def __enter__(self) -> LoadedMap:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _params_from(cls: type, text: str | None, path: Path) -> Any:
    if not text:
        return cls()
    try:
        return cls(**json.loads(text))
    except (TypeError, ValueError, FloorbotError) as exc:
        raise MapFormatError(str(path), f"bad {cls.__name__}: {exc}", "meta") from None


def open_map_file(path: str | os.PathLike[str]) -> tuple[sqlite3.Connection, int, dict[str, str]]:
    """Open a map file and check that it is one this floorbot reads.

    Returns
    -------
    connection, schema_version, meta table
    """
    p = Path(path)
    if not p.is_file():
        raise MapFormatError(str(p), "no such map file")
    try:
        con = _connect(p, create=False)
    except sqlite3.Error as exc:
        raise MapFormatError(str(p), f"cannot open: {exc}") from None
    try:
        version = int(con.execute("PRAGMA user_version").fetchone()[0])
        names = {r[0] for r in con.execute("SELECT name FROM sqlite_master WHERE type='table'")}
        if "meta" not in names:
            raise MapFormatError(str(p), "not a floorbot map (a SQLite file without 'meta')")
        info = dict(con.execute("SELECT key, value FROM meta").fetchall())
    except sqlite3.Error as exc:
        con.close()
        raise MapFormatError(str(p), f"not a readable SQLite map file ({exc})") from None
    except MapFormatError:
        con.close()
        raise
    if info.get("format") != MAGIC:
        con.close()
        raise MapFormatError(str(p), f"not a floorbot map (meta.format is {info.get('format')!r})")
    if version > SCHEMA_VERSION:
        con.close()
        raise MapFormatError(
            str(p), f"schema version {version} is newer than this floorbot reads ({SCHEMA_VERSION})"
        )
    if version < 1:
        con.close()
        raise MapFormatError(str(p), f"unknown schema version {version}")
    return con, version, info


def load_map(path: str | os.PathLike[str], images: str = "lazy") -> LoadedMap:
    """Read a map file back into the objects the robot used.

    Parameters
    ----------
    path : path-like
    images : {"lazy", "eager", "none"}
        "lazy": the topo map reads images from the file when asked (the file must stay);
        "eager": decode every image now (and fail here on a damaged one); "none": no images.

    Returns
    -------
    LoadedMap

    Raises
    ------
    MapFormatError
        Not a floorbot map, another schema version, a damaged file, or an undecodable image.
    """
    if images not in ("lazy", "eager", "none"):
        raise InputError("load_map", f"images must be lazy, eager or none, got {images!r}")
    p = Path(path)
    con, version, info = open_map_file(p)
    try:
        loaded = _read(con, p, version, info, images)
    except sqlite3.Error as exc:
        raise MapFormatError(str(p), f"damaged map file ({exc})") from None
    finally:
        con.close()
    return loaded


def _read(
    con: sqlite3.Connection, path: Path, version: int, info: dict[str, str], images: str
) -> LoadedMap:
    topo = TopoMap(_params_from(TopoMapParams, info.get("topo_params"), path))
    obstacle_params = _params_from(ObstacleMapParams, info.get("obstacle_params"), path)
    try:
        meta = json.loads(info.get("run") or "{}")
    except ValueError:
        raise MapFormatError(str(path), "meta.run is not JSON", "meta") from None
    parts = con.execute("SELECT id, parent, piercing, depth FROM parts ORDER BY id").fetchall()
    lanes = con.execute("SELECT id, part, kind, completed_order FROM lanes ORDER BY id").fetchall()
    nodes = con.execute(
        "SELECT id, lane, part, x, y, theta, unusable, no_start_parallel, no_start_piercing,"
        " n_particles, particles FROM nodes ORDER BY id"
    ).fetchall()
    times = con.execute("SELECT node, cycle FROM node_times ORDER BY node, cycle").fetchall()
    edges = con.execute("SELECT a, b, blocked FROM edges ORDER BY seq").fetchall()
    stored = con.execute("SELECT node, kind FROM images").fetchall()
    pts = con.execute(
        "SELECT id, x, y, weight, cycle, alive FROM obstacle_points ORDER BY id"
    ).fetchall()
    try:
        _replay(topo, parts, lanes, nodes, times, edges, stored)
        last = info.get("last_node") or ""
        topo._last_node = int(last) if last else None
        arr = np.array(pts, dtype=np.float64).reshape(-1, 6)
        if len(arr) and not np.array_equal(arr[:, 0], np.arange(len(arr))):
            raise MapFormatError(str(path), "obstacle point ids are not 0..N-1", "obstacle_points")
        obstacles = ObstacleMap.from_arrays(
            arr[:, 1:3], arr[:, 3], arr[:, 4].astype(np.int64), arr[:, 5] != 0, obstacle_params
        )
    except (InputError, LookupError, ValueError) as exc:
        if isinstance(exc, MapFormatError):
            raise
        raise MapFormatError(str(path), f"inconsistent map: {exc}") from None
    reader = None
    if images != "none":
        reader = _ImageReader(path)
        topo.set_image_source(reader)
        if images == "eager":
            for row in con.execute("SELECT node, kind, png FROM images ORDER BY node, kind"):
                img = decode_png(row[2], path, row[0], row[1])
                (topo._images if row[1] == "fisheye" else topo._unfolded)[row[0]] = img
            reader.close()
    else:
        for node in topo._nodes:
            node.has_image = node.has_unfolded = False
    return LoadedMap(topo, obstacles, meta, path, version, info, reader)


def _replay(
    topo: TopoMap,
    parts: list[tuple[Any, ...]],
    lanes: list[tuple[Any, ...]],
    nodes: list[tuple[Any, ...]],
    times: list[tuple[Any, ...]],
    edges: list[tuple[Any, ...]],
    stored: list[tuple[Any, ...]],
) -> None:
    """Rebuild a topo map through its own methods, so that every invariant is re-checked."""
    for i, (pid, parent, piercing, depth) in enumerate(parts):
        if pid != i:
            raise ValueError(f"part ids are not 0..N-1 (found {pid} at {i})")
        topo.add_part(parent, bool(piercing))
        if topo.part(pid).depth != depth:
            raise ValueError(
                f"part {pid} has depth {depth}, its parents give {topo.part(pid).depth}"
            )
    for i, (lid, part, kind, _) in enumerate(lanes):
        if lid != i:
            raise ValueError(f"lane ids are not 0..N-1 (found {lid} at {i})")
        topo.add_lane(part, LaneKind(kind))
    first: dict[int, int] = {}
    later: list[tuple[int, int]] = []
    for node, cycle in times:
        if node in first:
            later.append((node, cycle))
        else:
            first[node] = cycle
    with_image = {(n, k) for n, k in stored}
    no_start: list[tuple[int, bool]] = []
    for i, row in enumerate(nodes):
        nid, lane, part, x, y, theta, unusable, ns_par, ns_pierce, n_particles, blob = row
        if nid != i:
            raise ValueError(f"node ids are not 0..N-1 (found {nid} at {i})")
        cloud = np.frombuffer(blob, dtype="<f4")
        if cloud.size != 3 * n_particles:
            raise ValueError(
                f"node {nid}: {cloud.size} particle values for {n_particles} particles"
            )
        topo.add_node(
            Pose2D(x, y, theta), first[nid], lane, particles=cloud.reshape(n_particles, 3)
        )
        if topo.node(nid).part != part:
            raise ValueError(f"node {nid}: part {part} but its lane is in {topo.node(nid).part}")
        node = topo.node(nid)
        node.has_image = (nid, "fisheye") in with_image
        node.has_unfolded = (nid, "unfolded") in with_image
        if unusable:
            topo.mark_unusable(nid)
        if ns_par:
            no_start.append((nid, False))
        if ns_pierce:
            no_start.append((nid, True))
    for node, cycle in later:
        topo.node(node).timestamps.append(int(cycle))
    order = sorted((c, lid) for lid, _, _, c in lanes if c is not None)
    for _, lid in order:
        topo.complete_lane(lid)
    for a, b, blocked in edges:
        topo.add_edge(a, b)
        if blocked:
            topo.block_edge(a, b)
    for nid, piercing in no_start:
        topo.set_no_start(nid, piercing)
