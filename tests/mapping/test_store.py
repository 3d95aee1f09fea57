from __future__ import annotations

import multiprocessing
import os
import signal
import sqlite3
import time
from pathlib import Path

import numpy as np
import pytest

from floorbot.errors import InputError, MapFormatError
from floorbot.geometry import Pose2D
from floorbot.mapping import (
    LaneKind,
    MapFileParams,
    MapWriter,
    ObstacleMap,
    TopoMap,
    load_map,
)


def assert_maps_equal(a: TopoMap, b: TopoMap, oa: ObstacleMap, ob: ObstacleMap) -> None:
    """Every field of two topo maps and two obstacle maps is equal."""
    assert (a.n_parts, a.n_lanes, a.n_nodes) == (b.n_parts, b.n_lanes, b.n_nodes)
    for pa, pb in zip(a.parts(), b.parts(), strict=True):
        assert (pa.id, pa.parent, pa.piercing, pa.depth, pa.lanes) == (
            pb.id,
            pb.parent,
            pb.piercing,
            pb.depth,
            pb.lanes,
        )
        assert a.last_completed_lane(pa.id) == b.last_completed_lane(pb.id)
    for la, lb in zip(a.lanes(), b.lanes(), strict=True):
        assert (la.id, la.part, la.kind, la.nodes, la.completed) == (
            lb.id,
            lb.part,
            lb.kind,
            lb.nodes,
            lb.completed,
        )
    for na, nb in zip(a.nodes(), b.nodes(), strict=True):
        assert (na.id, na.pose, na.part, na.lane, na.timestamps, na.unusable) == (
            nb.id,
            nb.pose,
            nb.part,
            nb.lane,
            nb.timestamps,
            nb.unusable,
        )
        assert (na.has_image, na.has_unfolded) == (nb.has_image, nb.has_unfolded)
        np.testing.assert_array_equal(na.particles, nb.particles)
        for getter in ("image", "unfolded"):
            ia, ib = getattr(a, getter)(na.id), getattr(b, getter)(nb.id)
            assert (ia is None) == (ib is None)
            if ia is not None:
                np.testing.assert_array_equal(ia, ib)
        assert a.neighbours(na.id) == b.neighbours(nb.id)
        for piercing in (False, True):
            assert a.no_start(na.id, piercing) == b.no_start(nb.id, piercing)
    np.testing.assert_array_equal(a.edges(), b.edges())
    np.testing.assert_array_equal(a.blocked_edges(), b.blocked_edges())
    assert a.last_node == b.last_node
    assert a.params == b.params
    assert oa.params == ob.params
    for name in ("points_world", "weights", "cycles", "alive"):
        np.testing.assert_array_equal(getattr(oa, name), getattr(ob, name))


@pytest.mark.parametrize("background", [False, True])
def test_round_trip_every_field(tmp_path: Path, full_map, background: bool) -> None:
    rng = np.random.default_rng(1)
    topo, obstacles = full_map(rng)
    path = tmp_path / "run.floorbot-map"
    params = MapFileParams(background=background, checkpoint_pages=8)
    with MapWriter(path, topo, obstacles, meta={"world": "lab", "seed": 3}, params=params) as w:
        w.flush()
    assert not Path(f"{path}-wal").exists()  # a clean close leaves one file
    with load_map(path) as loaded:
        assert loaded.meta == {"world": "lab", "seed": 3} and loaded.schema_version == 1
        assert_maps_equal(topo, loaded.topo, obstacles, loaded.obstacles)
        # derived state agrees too
        for i in (0, 9, 30):
            np.testing.assert_array_equal(
                obstacles.joined_timestamps(i, topo),
                loaded.obstacles.joined_timestamps(i, loaded.topo),
            )
    with load_map(path, images="eager") as loaded:
        np.testing.assert_array_equal(loaded.topo.image(33), topo.image(33))


def test_incremental_flushes_are_each_a_consistent_file(tmp_path: Path) -> None:
    rng = np.random.default_rng(2)
    topo, obstacles = TopoMap(), ObstacleMap()
    path = tmp_path / "run.sqlite"
    writer = MapWriter(path, topo, obstacles, params=MapFileParams(background=False))
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    for k in range(6):
        img = rng.integers(0, 256, size=(512, 640), dtype=np.uint8)
        topo.add_node(Pose2D(0.1 * k, 0, 0), 3 * k, lane, image=img)
        obstacles.add_points(rng.normal(size=(2, 2)), [0.7, 0.7], 3 * k)
        writer.flush()
        # a second process opening the file mid-run sees everything flushed so far
        with load_map(path) as loaded:
            assert loaded.topo.n_nodes == k + 1 and loaded.obstacles.n_points == 2 * (k + 1)
            np.testing.assert_array_equal(loaded.topo.image(k), img)
    # images released from memory are read back from the file
    assert topo._images == {} and topo.image(2) is not None
    writer.close()
    with pytest.raises(InputError):
        writer.flush()
    with pytest.raises(InputError, match="exists"):
        MapWriter(path, TopoMap(), ObstacleMap())
    MapWriter(path, TopoMap(), ObstacleMap(), overwrite=True).close()
    assert load_map(path).topo.n_nodes == 0


def test_meta_must_be_json(tmp_path: Path) -> None:
    with pytest.raises(InputError, match="meta"):
        MapWriter(tmp_path / "m.sqlite", TopoMap(), ObstacleMap(), meta={"x": object()})


# ---------------------------------------------------------------------- bad input
@pytest.fixture
def small_map_file(tmp_path: Path, full_map) -> Path:
    topo, obstacles = full_map(np.random.default_rng(4))
    path = tmp_path / "good.sqlite"
    with MapWriter(path, topo, obstacles, params=MapFileParams(background=False)) as w:
        w.flush()
    return path


def _one_line_error(path: Path, match: str, images: str = "lazy") -> MapFormatError:
    with pytest.raises(MapFormatError, match=match) as info:
        load_map(path, images=images).close()
    assert "\n" not in str(info.value) and str(path) in str(info.value)
    return info.value


def test_truncated_file(small_map_file: Path, tmp_path: Path) -> None:
    data = small_map_file.read_bytes()
    for fraction in (0.5, 0.1):
        cut = tmp_path / f"cut{fraction}.sqlite"
        cut.write_bytes(data[: int(len(data) * fraction)])
        _one_line_error(cut, "damaged|not a readable|malformed|cannot open")


def test_random_bytes_and_missing_file(tmp_path: Path) -> None:
    junk = tmp_path / "junk.sqlite"
    junk.write_bytes(np.random.default_rng(0).integers(0, 256, 10_000, dtype=np.uint8).tobytes())
    _one_line_error(junk, "not a readable SQLite")
    _one_line_error(tmp_path / "absent.sqlite", "no such map file")
    empty = tmp_path / "empty.sqlite"
    empty.write_bytes(b"")
    _one_line_error(empty, "not a floorbot map")


def test_other_sqlite_file_and_future_schema(small_map_file: Path, tmp_path: Path) -> None:
    other = tmp_path / "other.sqlite"
    con = sqlite3.connect(other)
    con.execute("CREATE TABLE meta (key TEXT, value TEXT)")
    con.execute("INSERT INTO meta VALUES ('format', 'something-else')")
    con.commit()
    con.close()
    _one_line_error(other, "not a floorbot map")
    con = sqlite3.connect(small_map_file)
    con.execute("PRAGMA user_version=99")
    con.commit()
    con.close()
    _one_line_error(small_map_file, "schema version 99 is newer")


def test_undecodable_image(small_map_file: Path) -> None:
    con = sqlite3.connect(small_map_file)
    (node,) = con.execute("SELECT node FROM images WHERE kind = 'fisheye' LIMIT 1").fetchone()
    con.execute(
        "UPDATE images SET png = ? WHERE node = ? AND kind = 'fisheye'", (b"\x89PNG junk", node)
    )
    con.commit()
    con.close()
    err = _one_line_error(small_map_file, "not a decodable PNG", images="eager")
    assert err.field == f"images[node={node}, kind=fisheye]"
    loaded = load_map(small_map_file)  # lazy: the error comes with the image
    with pytest.raises(MapFormatError, match="not a decodable PNG"):
        loaded.topo.image(node)
    loaded.close()


def test_inconsistent_rows(small_map_file: Path) -> None:
    con = sqlite3.connect(small_map_file)
    con.execute("DELETE FROM nodes WHERE id = 3")
    con.commit()
    con.close()
    _one_line_error(small_map_file, "inconsistent map: node ids")


# ---------------------------------------------------------------------- kill test
def _write_forever(path: str, seed: int, ready) -> None:
    """Child process: grow a map and flush it every node until killed."""
    rng = np.random.default_rng(seed)
    topo, obstacles = TopoMap(), ObstacleMap()
    writer = MapWriter(path, topo, obstacles, params=MapFileParams(checkpoint_pages=64))
    ready.set()
    part = topo.add_part(None, False)
    lane = topo.add_lane(part, LaneKind.FIRST)
    cycle = 0
    base = rng.integers(0, 256, size=(512, 640), dtype=np.uint8)
    while True:
        k = topo.n_nodes
        if k and k % 20 == 0:
            topo.complete_lane(lane)
            lane = topo.add_lane(part, LaneKind.PARALLEL)
        img = np.roll(base, k, axis=1)
        i = topo.add_node(
            Pose2D(0.1 * (k % 20), 0.3 * (k // 20), 0.0),
            cycle,
            lane,
            particles=rng.normal(size=(50, 3)),
            image=img,
            unfolded=img[:48, :288],
        )
        if topo.lane_nodes(lane)[0] != i:
            topo.add_edge(i - 1, i)
        if k > 3 and k % 7 == 0:
            topo.visit(k - 3, cycle + 1)
            if topo.has_edge(k - 2, k - 1):
                topo.block_edge(k - 2, k - 1)
        obstacles.add_points(rng.normal(size=(3, 2)), [0.7, 0.7, 0.7], cycle)
        if k % 11 == 5:
            obstacles.delete_points_near((0.0, 0.0), 0.2)
        writer.flush()
        cycle += 3


def _check_killed_file(path: Path) -> int:
    con = sqlite3.connect(path)
    assert con.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
    con.close()
    with load_map(path, images="eager") as loaded:
        topo = loaded.topo
        for lane in topo.lanes()[:-1]:
            assert lane.completed
        return topo.n_nodes


def _kill_runs(tmp_path: Path, n: int, seed: int) -> list[int]:
    """Kill ``n`` writers: every fourth at a random moment after its start (possibly while it
    creates the file), the others at a random moment after the file exists."""
    ctx = multiprocessing.get_context("fork")
    rng = np.random.default_rng(seed)
    counts = []
    for run in range(n):
        path = tmp_path / f"killed{run}.sqlite"
        ready = ctx.Event()
        child = ctx.Process(target=_write_forever, args=(str(path), run, ready))
        child.start()
        if run % 4:
            assert ready.wait(timeout=60)
        time.sleep(float(rng.uniform(0.0, 0.25)))
        assert child.pid is not None
        os.kill(child.pid, signal.SIGKILL)
        child.join()
        assert child.exitcode == -signal.SIGKILL
        if path.exists():  # killed before the file was created: nothing to check
            counts.append(_check_killed_file(path))
        else:
            assert run % 4 == 0
    return counts


def test_sigkill_at_random_moments_leaves_loadable_files(tmp_path: Path, suite_report) -> None:
    counts = _kill_runs(tmp_path, 20, seed=26)
    assert len(counts) >= 15 and max(counts) > 0  # at most the 5 early kills leave no file
    suite_report(
        f"mapping kill test: 20 SIGKILLs, {len(counts)} files, all intact; nodes per file "
        f"{min(counts)}..{max(counts)}"
    )


@pytest.mark.slow
def test_sigkill_many_times(tmp_path: Path) -> None:
    counts = _kill_runs(tmp_path, 120, seed=2026)
    assert len(counts) >= 90


def test_a_loaded_map_written_to_a_new_file_keeps_its_images(
    small_map_file: Path, tmp_path: Path
) -> None:
    with load_map(small_map_file) as loaded:
        copy = tmp_path / "copy.sqlite"
        with MapWriter(
            copy, loaded.topo, loaded.obstacles, params=MapFileParams(background=False)
        ) as w:
            w.flush()
        with load_map(copy) as again:
            assert_maps_equal(loaded.topo, again.topo, loaded.obstacles, again.obstacles)


# ---------------------------------------------------------------------- images attached later
def _imageless_map(n: int) -> tuple[TopoMap, ObstacleMap]:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    for k in range(n):
        topo.add_node(Pose2D(0.1 * k, 0.0, 0.0), 3 * k, lane)
    return topo, ObstacleMap()


def _images_of(k: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(k)
    return (
        rng.integers(0, 256, size=(512, 640), dtype=np.uint8),
        rng.integers(0, 256, size=(48, 288), dtype=np.uint8),
    )


def _stored_images(path: Path) -> set[tuple[int, str]]:
    con = sqlite3.connect(path)
    try:
        return {(int(n), str(k)) for n, k in con.execute("SELECT node, kind FROM images")}
    finally:
        con.close()


@pytest.mark.parametrize("background", [False, True])
def test_images_attached_after_the_nodes_are_written(tmp_path: Path, background: bool) -> None:
    topo, obstacles = _imageless_map(6)
    path = tmp_path / "map.sqlite"
    writer = MapWriter(path, topo, obstacles, params=MapFileParams(background=background))
    writer.flush()
    for k in range(3):
        topo.set_images(k, *_images_of(k))
    writer.flush(wait=True)  # one transaction with the three nodes' images
    assert _stored_images(path) == {(k, kind) for k in range(3) for kind in ("fisheye", "unfolded")}
    # committed fisheye images leave memory and are read back from the file
    assert not set(topo._images) & {0, 1, 2}
    np.testing.assert_array_equal(topo.image(1), _images_of(1)[0])
    i = topo.add_node(Pose2D(1.0, 0.0, 0.0), 30, topo.node(0).lane)
    topo.set_images(i, *_images_of(i))  # node and images in one flush: written once
    topo.set_images(4, unfolded=_images_of(4)[1])
    writer.close()
    assert _stored_images(path) >= {(i, "fisheye"), (i, "unfolded"), (4, "unfolded")}
    with load_map(path, images="eager") as loaded:
        for k in (0, 1, 2, i):
            assert loaded.topo.node(k).has_image and loaded.topo.node(k).has_unfolded
            np.testing.assert_array_equal(loaded.topo.image(k), _images_of(k)[0])
            np.testing.assert_array_equal(loaded.topo.unfolded(k), _images_of(k)[1])
        assert not loaded.topo.node(4).has_image and loaded.topo.node(4).has_unfolded
        assert loaded.topo.image(5) is None and loaded.topo.unfolded(5) is None


def _attach_forever(path: str, ready) -> None:
    """Child process: write an image-less map, then attach images two nodes per flush until
    killed."""
    topo, obstacles = _imageless_map(400)
    writer = MapWriter(path, topo, obstacles)
    writer.flush()
    ready.set()
    for k in range(topo.n_nodes):
        topo.set_images(k, *_images_of(k % 3))
        if k % 2:
            writer.flush()
    writer.close()


def test_sigkill_while_attaching_images_leaves_a_loadable_file(tmp_path: Path) -> None:
    ctx = multiprocessing.get_context("fork")
    rng = np.random.default_rng(29)
    with_images = []
    for run in range(4):
        path = tmp_path / f"attach{run}.sqlite"
        ready = ctx.Event()
        child = ctx.Process(target=_attach_forever, args=(str(path), ready))
        child.start()
        assert ready.wait(timeout=60)
        time.sleep(float(rng.uniform(0.05, 0.4)))
        assert child.pid is not None
        os.kill(child.pid, signal.SIGKILL)
        child.join()
        with load_map(path, images="eager") as loaded:
            assert loaded.topo.n_nodes == 400
            nodes = [n.id for n in loaded.topo.nodes() if n.has_image]
            for k in nodes:
                np.testing.assert_array_equal(loaded.topo.image(k), _images_of(k % 3)[0])
            with_images.append(len(nodes))
    assert max(with_images) > 0
