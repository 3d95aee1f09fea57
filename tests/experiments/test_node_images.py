"""Node images rendered from true poses: shapes, the unfolding, determinism across workers."""

from __future__ import annotations

import json

import numpy as np
import pytest

from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.camera.unfold import Unfolder
from floorbot.cli.main import main as cli_main
from floorbot.errors import InputError
from floorbot.experiments.cleaning import MAP_FILE, CleanConfig, clean
from floorbot.experiments.node_images import (
    NodeImageParams,
    attach_node_images,
    node_image_seed,
    render_node_images,
)
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, TopoMap, load_map
from floorbot.mapping.topo import FISHEYE_SHAPE, UNFOLDED_SHAPE
from floorbot.world.catalog import load_builtin

# poses in the built-in 5 x 4 m office; the first and last coincide
POSES = np.array([[3.6, 3.0, 0.0], [2.0, 2.0, 1.0], [3.0, 1.5, -2.0], [3.6, 3.0, 0.0]])


def office():
    return load_builtin("office")


@pytest.fixture(scope="module")
def one_worker():
    """The four poses rendered in this process, one node per chunk."""
    images = render_node_images(
        office(), [0, 1, 2, 3], POSES, seed=7, params=NodeImageParams(chunk_nodes=1), workers=1
    )
    return list(images)


def test_images_have_the_stored_shapes_and_the_front_ends_unfolding(one_worker):
    assert [im.node for im in one_worker] == [0, 1, 2, 3]
    unfolder = Unfolder(calibrated_robot_camera("half"))
    for im in one_worker:
        assert im.fisheye.shape == FISHEYE_SHAPE and im.fisheye.dtype == np.uint8
        assert im.unfolded.shape == UNFOLDED_SHAPE and im.unfolded.dtype == np.uint8
        np.testing.assert_array_equal(im.unfolded, unfolder.unfold(im.fisheye))
        assert im.render_s > 0
        assert 20 < float(im.fisheye.mean()) < 200  # an exposed image, not black or white
    # nodes 0 and 3 stand at the same pose: the scene agrees, the sensor noise differs
    a, b = one_worker[0].fisheye.astype(int), one_worker[3].fisheye.astype(int)
    assert not np.array_equal(a, b)
    assert float(np.mean(np.abs(a - b))) < 4.0
    assert float(np.mean(np.abs(a - one_worker[1].fisheye.astype(int)))) > 8.0


def test_same_seed_same_images_whatever_the_workers(one_worker):
    two = list(
        render_node_images(
            office(),
            [0, 1, 2, 3],
            POSES,
            seed=7,
            params=NodeImageParams(chunk_nodes=1),
            workers=2,
        )
    )
    for a, b in zip(one_worker, two, strict=True):
        assert a.node == b.node
        np.testing.assert_array_equal(a.fisheye, b.fisheye)
        np.testing.assert_array_equal(a.unfolded, b.unfolded)
    # one node alone (other chunking, other order of work): its image does not change
    (again,) = render_node_images(office(), [2], POSES[2:3], seed=7, workers=1)
    np.testing.assert_array_equal(again.fisheye, one_worker[2].fisheye)
    assert node_image_seed(7, 2) != node_image_seed(8, 2) != node_image_seed(7, 3)


def test_attach_fills_in_only_the_missing_images():
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    own = np.full(UNFOLDED_SHAPE, 5, np.uint8)
    topo.add_node(Pose2D(0, 0, 0), 0, lane, unfolded=own)  # a min-warping node
    topo.add_node(Pose2D(0, 0, 0), 3, lane)
    calls = []
    report = attach_node_images(
        topo,
        office(),
        POSES[:2],
        seed=1,
        params=NodeImageParams(chunk_nodes=1),
        workers=1,
        after_chunk=lambda: calls.append(topo.n_nodes),
    )
    assert report.nodes == 2 and len(report.render_s) == 2 and calls == [2, 2]
    assert report.as_dict()["nodes"] == 2
    np.testing.assert_array_equal(topo.unfolded(0), own)
    assert topo.image(0).shape == FISHEYE_SHAPE
    assert topo.image(1).shape == FISHEYE_SHAPE and topo.unfolded(1).shape == UNFOLDED_SHAPE
    again = attach_node_images(topo, office(), POSES[:2], workers=1)
    assert again.nodes == 0 and again.as_dict()["render_median_s"] is None


def test_bad_input():
    world = office()
    with pytest.raises(InputError, match="poses"):
        list(render_node_images(world, [0, 1], POSES[:1]))
    with pytest.raises(InputError, match="heights"):
        list(render_node_images(world, [0], POSES[:1], np.zeros((2, 3))))
    with pytest.raises(InputError, match="workers"):
        list(render_node_images(world, [0], POSES[:1], workers=0))
    with pytest.raises(InputError, match="chunk_nodes"):
        NodeImageParams(chunk_nodes=0)
    with pytest.raises(InputError, match="lighting"):
        NodeImageParams(lighting="dusk")
    with pytest.raises(InputError, match="true poses"):
        attach_node_images(TopoMap(), world, POSES[:1])
    with pytest.raises(InputError, match="--images"):
        CleanConfig(images="bogus")
    with pytest.raises(InputError, match="--workers"):
        CleanConfig(images="nodes", image_workers=0)


def test_cli_bad_images_mode_is_one_line(tmp_path, capsys):
    code = cli_main(["clean", "office", "--images", "bogus", "--out", str(tmp_path / "x")])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["floorbot: error: --images: must be one of none, nodes"]


def test_a_short_run_with_node_images_stores_them_in_the_map(tmp_path):
    out = tmp_path / "run"
    s = clean(office(), out, CleanConfig(seed=2, images="nodes", image_workers=1, max_minutes=0.4))
    assert s["node_images"]["nodes"] == s["nodes"] > 0
    assert json.loads((out / "summary.json").read_text())["node_images"] == s["node_images"]
    with load_map(out / MAP_FILE, images="eager") as loaded:
        topo = loaded.topo
        assert topo.n_nodes == s["nodes"]
        for node in topo.nodes():
            assert topo.image(node.id).shape == FISHEYE_SHAPE
            assert topo.unfolded(node.id).shape == UNFOLDED_SHAPE


@pytest.mark.slow
def test_a_minwarping_run_keeps_its_unfolded_views_and_gets_fisheye_images(tmp_path):
    out = tmp_path / "mw"
    s = clean(
        office(),
        out,
        CleanConfig(seed=4, vision="minwarping", images="nodes", image_workers=2, max_minutes=0.3),
    )
    with load_map(out / MAP_FILE, images="eager") as loaded:
        topo = loaded.topo
        assert topo.n_nodes == s["nodes"] > 0
        assert all(n.has_image and n.has_unfolded for n in topo.nodes())
        # the unfolded images are the robot's own views, not the rendered fisheye unfolded
        unfolder = Unfolder(calibrated_robot_camera("half"))
        same = [
            np.array_equal(topo.unfolded(i), unfolder.unfold(topo.image(i)))
            for i in range(topo.n_nodes)
        ]
        assert not any(same)
    assert s["node_images"]["nodes"] == s["nodes"]


def test_a_node_without_light_gets_a_black_image(dark_room):
    """A node where no light reaches the lens (here a world without lights or windows) gets the
    camera's black frame instead of ending the rendering."""
    dark = dark_room
    (im,) = render_node_images(dark, [0], np.array([[1.5, 1.5, 0.0]]), seed=1, workers=1)
    assert im.fisheye.shape == FISHEYE_SHAPE and not im.fisheye.any()
    assert im.unfolded.shape == UNFOLDED_SHAPE
