"""Cleaning runs end to end: the robot with the real planners and the oracle on small worlds."""

from __future__ import annotations

import csv
import json
import math
import sqlite3

import numpy as np
import pytest

from floorbot.camera.calibration import calibrated_robot_camera
from floorbot.cli.main import main as cli_main
from floorbot.errors import InputError, InvalidPoseError
from floorbot.experiments.cleaning import (
    MAP_FILE,
    CleanConfig,
    clean,
    path_by_activity,
    run_clean,
)
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.mapping import load_map
from floorbot.render.robot_camera import RenderedCamera, RobotCameraParams
from floorbot.vision.frontend import MinWarpingFrontEnd
from floorbot.world import furniture as F
from floorbot.world.catalog import load_builtin
from floorbot.world.model import Room, Wall, World


def small_flat() -> World:
    """A 3.5 x 2.5 m room with a cabinet against the far wall."""
    w, h = 3.5, 2.5
    walls = (
        Wall((0.0, 0.0), (w, 0.0)),
        Wall((w, 0.0), (w, h)),
        Wall((w, h), (0.0, h)),
        Wall((0.0, h), (0.0, 0.0)),
    )
    rooms = (Room("r", "room", ((0, 0), (w, 0), (w, h), (0, h))),)
    furniture = (F.cabinet((3.1, 2.1), size=(0.5, 0.5)),)
    return World("small_flat", walls, home=Pose2D(0.8, 0.6, 0.0), rooms=rooms, furniture=furniture)


@pytest.fixture(scope="module")
def flat_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("clean")
    summary = clean(small_flat(), out, CleanConfig(seed=3, max_minutes=30.0))
    return out, summary


def test_small_flat_is_cleaned_and_the_robot_returns(flat_run):
    out, s = flat_run
    assert s["failure"] is None
    assert s["returned_home"] and s["home_error_m"] < 0.10
    assert s["coverage"] > 0.70
    assert s["path_length_m"] < 2.0 * s["ideal_path_length_m"]
    assert s["nodes"] > 50 and s["lanes"] >= 5
    assert s["pose_error_m"]["median"] < 0.10
    expected = {
        "coverage", "path_length_m", "ideal_path_length_m", "sim_time_s", "wall_time_s",
        "nodes", "lanes", "piercing_lanes", "collisions", "returned_home", "home_error_m",
        "pose_error_m", "failure", "cleaning_rate_m2_per_min", "seed", "vision",
    }  # fmt: skip
    assert expected <= set(s)
    assert json.loads((out / "summary.json").read_text()) == s


def test_outputs(flat_run):
    out, s = flat_run
    for name in ("lanes.png", "nodes_vs_distance.png", "coverage.png"):
        assert (out / name).stat().st_size > 10_000
    rows = list(csv.DictReader((out / "node_truth.csv").open()))
    assert len(rows) == s["nodes"]
    assert rows[0]["world"] == "small_flat"
    err = [np.hypot(float(r["true_x"]) - float(r["est_x"]), float(r["true_y"]) - float(r["est_y"]))
           for r in rows]  # fmt: skip
    assert float(np.median(err)) < 0.10
    loaded = load_map(out / MAP_FILE)
    assert loaded.topo.n_nodes == s["nodes"]
    assert loaded.meta["world"] == "small_flat"


def test_determinism(tmp_path):
    """Same world, seed and mode: the identical summary (but for wall times) and map."""
    world = small_flat()
    runs = []
    for k in range(2):
        out = tmp_path / f"run{k}"
        s = clean(world, out, CleanConfig(seed=5, max_minutes=1.5))
        s.pop("wall_time_s")
        s.pop("timing_s")
        with sqlite3.connect(out / MAP_FILE) as con:
            nodes = con.execute("SELECT * FROM nodes ORDER BY id").fetchall()
        runs.append((s, nodes))
    assert runs[0][0] == runs[1][0]
    assert runs[0][1] == runs[1][1] and len(runs[0][1]) > 10


def test_bad_configuration_is_a_typed_error():
    with pytest.raises(InputError):
        CleanConfig(vision="sonar")
    with pytest.raises(InputError):
        CleanConfig(tilt_correction=True)
    with pytest.raises(InputError):
        CleanConfig(max_minutes=0.0)


def test_a_given_start_pose_is_the_home_of_the_run(tmp_path):
    """--start (Section 5.3.4's maps from a different start): the robot starts there, its map
    frame is that pose, and it is the home it returns to and the home of the written world."""
    start = (2.4, 1.6, math.radians(90.0))
    result = run_clean(small_flat(), CleanConfig(seed=1, max_minutes=0.3, start=start))
    assert result.world.home == Pose2D(*start)
    true_first = result.true_poses_at(np.asarray(result.robot.log.cycles[:1]))[0]
    assert np.hypot(true_first[0] - 2.4, true_first[1] - 1.6) < 0.05
    s = result.summary()
    assert s["start"] == [2.4, 1.6, round(start[2], 6)]
    with pytest.raises(InvalidPoseError):  # the robot's body in the cabinet
        run_clean(small_flat(), CleanConfig(seed=1, max_minutes=0.3, start=(3.1, 2.1, 0.0)))
    with pytest.raises(InputError):
        CleanConfig(start=(1.0, math.nan, 0.0))


@pytest.mark.parametrize("text", ["1,2", "a,b,c", "1,2,inf"])
def test_cli_rejects_a_bad_start_in_one_line(text, tmp_path, capsys):
    code = cli_main(["clean", "office", "--start", text, "--out", str(tmp_path / "x")])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--start" in err[0]


def test_cli_reports_bad_input_in_one_line(tmp_path, capsys):
    code = cli_main(["clean", "no_such_world", "--out", str(tmp_path / "x")])
    assert code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("floorbot: error:")


@pytest.mark.apartment
@pytest.mark.parametrize("name", ["sim1", "sim2", "sim3", "sim4", "sim5"])
def test_builtin_apartment(name, tmp_path):
    s = clean(load_builtin(name), tmp_path, CleanConfig(seed=0))
    assert s["failure"] is None
    assert s["returned_home"]
    assert s["coverage"] > 0.75


def test_time_limited_run_reports_the_failure():
    result = run_clean(small_flat(), CleanConfig(seed=1, max_minutes=0.5))
    assert result.robot.failure is not None
    assert result.summary()["failure"]["reason"] == "time_limit"


@pytest.mark.slow
def test_killed_run_leaves_a_map_that_opens(tmp_path):
    """SIGKILL in the middle of a run: the map file written so far opens."""
    import os
    import signal
    import subprocess
    import sys
    import time

    from floorbot.world.io import save_world

    world_path = tmp_path / "flat.yaml"
    save_world(small_flat(), world_path)
    out = tmp_path / "run"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(sys.path)}
    proc = subprocess.Popen(
        [sys.executable, "-m", "floorbot.cli.main", "clean", str(world_path), "--out", str(out)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    try:
        deadline = time.monotonic() + 300.0
        while time.monotonic() < deadline:
            if (out / MAP_FILE).exists() and (out / MAP_FILE).stat().st_size > 20_000:
                break
            time.sleep(0.5)
        time.sleep(2.0)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.wait()
    loaded = load_map(out / MAP_FILE)
    assert loaded.topo.n_nodes > 0
    assert loaded.meta["world"] == "small_flat"


@pytest.mark.slow
@pytest.mark.parametrize(
    "fault",
    [
        "spurious_lasers_x10",
        "wheel_slip_5_percent",
        "boxed_start",
        "glass_partition",
        "unreachable_area",
    ],
)
def test_faults_end_cleanly(fault, tmp_path):
    """The robot copes or ends in a reported failure state; never an exception."""
    from dataclasses import replace

    from floorbot.sim.params import EncoderParams, LaserParams, SimParams
    from floorbot.world.model import Surface

    world = small_flat()
    sim_params = SimParams()
    if fault == "spurious_lasers_x10":
        sim_params = replace(sim_params, laser=replace(LaserParams(), spurious_prob=0.2))
    elif fault == "wheel_slip_5_percent":
        sim_params = replace(sim_params, encoder=replace(EncoderParams(), slip_fraction=0.05))
    elif fault == "boxed_start":
        box = tuple(
            F.cabinet(c, size=s)
            for c, s in (((0.8, 0.25), (0.6, 0.1)), ((0.8, 0.95), (0.6, 0.1)),
                         ((0.45, 0.6), (0.1, 0.6)), ((1.15, 0.6), (0.1, 0.6)))
        )  # fmt: skip
        world = World(world.name, world.walls, home=world.home, rooms=world.rooms,
                      furniture=world.furniture + box)  # fmt: skip
    elif fault == "unreachable_area":
        # a closed 0.8 x 0.8 m enclosure in the room: floor the robot can never reach
        x0, y0, x1, y1 = 2.2, 0.4, 3.0, 1.2
        pen = (Wall((x0, y0), (x1, y0)), Wall((x1, y0), (x1, y1)), Wall((x1, y1), (x0, y1)),
               Wall((x0, y1), (x0, y0)))  # fmt: skip
        world = World(world.name, world.walls + pen, home=world.home, rooms=world.rooms,
                      furniture=world.furniture)  # fmt: skip
    else:
        glass = Surface(material="glass", appearance="glass")
        world = World(world.name, (*world.walls, Wall((1.8, 0.0), (1.8, 1.6), surface=glass)),
                      home=world.home, rooms=world.rooms, furniture=world.furniture)  # fmt: skip
    result = run_clean(world, CleanConfig(seed=2, max_minutes=20.0), sim_params=sim_params)
    s = result.summary()
    assert s["failure"] is None or s["failure"]["reason"] in {
        "reversing_impossible", "home_unreachable", "time_limit",
    }  # fmt: skip
    assert s["nodes"] >= 1
    if fault == "unreachable_area":
        # coverage counts only the reachable floor: the enclosure's inside is not in it
        inside = result.reachable.grid.cell_of(2.6, 0.8)
        assert not result.reachable.floor[inside]
        assert s["coverage"] > 0.6


@pytest.mark.slow
def test_minwarping_run_logs_every_estimate(tmp_path):
    """Min-warping mode: the rendered camera feeds the filter; every in-loop estimate is logged
    beside its true value (Table 3.1's form in summary.json, rows in relpose_log.csv)."""
    s = clean(load_builtin("office"), tmp_path, CleanConfig(vision="minwarping", max_minutes=0.4))
    errors = s["relpose_errors_deg"]
    assert errors["n"] > 20
    assert errors["bearing_median"] < 10.0 and errors["orient_median"] < 5.0
    rows = (tmp_path / "relpose_log.csv").read_text().splitlines()
    assert len(rows) == errors["n"] + 1
    assert s["pose_error_m"]["median"] < 0.10


def test_path_by_activity_splits_the_true_path_at_the_logged_cycles():
    # 1 m per cycle along x: cycles 0-2 before the mission, 2-5 lane, 5-6 travel, 6-9 lane
    traj = np.column_stack((np.arange(10.0), np.zeros(10), np.zeros(10)))
    log = [(2, "lane"), (5, "travel_extend"), (6, "lane")]
    assert path_by_activity(traj, log) == {"lane": 6.0, "start": 2.0, "travel_extend": 1.0}
    assert path_by_activity(traj[:1], log) == {}


def test_the_path_is_split_by_activity_and_adds_up(flat_run):
    """Lanes, travel to them and the way home; the split sums to the run's path within 1 %
    (straight steps per cycle against the body's integrated path)."""
    _out, s = flat_run
    split = s["path_by_activity_m"]
    assert split["lane"] > 0.3 * s["path_length_m"]
    assert split["home"] > 0.0 and split["travel_extend"] > 0.0
    assert sum(split.values()) == pytest.approx(s["path_length_m"], rel=0.01)
    assert list(split.values()) == sorted(split.values(), reverse=True)


def test_edge_lanes_add_coverage_after_the_part_lane_plan(flat_run):
    """The edge pass runs only once no part-lane is left: the run without it is the same run
    up to there, then goes home."""
    _out, with_edges = flat_run
    s = run_clean(small_flat(), CleanConfig(seed=3, max_minutes=30.0, edge_lanes=False)).summary()
    assert s["edge_lanes"] == 0 and not s["edge_lanes_enabled"]
    assert with_edges["edge_lanes"] > 0
    assert with_edges["coverage"] > s["coverage"]
    assert s["failure"] is None and s["returned_home"]


def test_beam_clearing_removes_phantom_clusters_of_spurious_laser_points():
    """With spurious returns at ten times the normal rate, the DBSCAN-clustered points in free
    floor (more than 12 cm from every wall and the cabinet) are what blocks lanes; clearing
    along the beams and under the body removes most of them. Pooled over three seeds (one
    seed's ratio varies from 0.2 to 0.5): measured 316 against 957 points after 3 simulated
    minutes, mean coverage 49 % against 16 %."""
    from dataclasses import replace

    from floorbot.mapping.checks import dense_obstacle_mask
    from floorbot.sim.params import LaserParams, SimParams

    sim_params = replace(SimParams(), laser=replace(LaserParams(), spurious_prob=0.2))
    clustered, coverage = {True: 0, False: 0}, {True: 0.0, False: 0.0}
    for seed in (2, 3, 4):
        for clearing in (True, False):
            config = CleanConfig(seed=seed, max_minutes=3.0, beam_clearing=clearing)
            result = run_clean(small_flat(), config, sim_params=sim_params)
            obs = result.robot.obstacles
            xy, w = obs.points_world[obs.alive], obs.weights[obs.alive]
            x, y = xy[:, 0], xy[:, 1]
            free = (x > 0.12) & (x < 3.38) & (y > 0.12) & (y < 2.38) & ~((x > 2.75) & (y > 1.75))
            clustered[clearing] += int((free & dense_obstacle_mask(xy, w, 0.10, 2.0)).sum())
            coverage[clearing] += result.summary()["coverage"] / 3.0
            assert result.summary()["beam_clearing"] is clearing
    assert clustered[True] < 0.5 * clustered[False]
    assert coverage[True] > coverage[False] + 0.2


@pytest.mark.slow
def test_minwarping_nodes_store_the_robots_own_image_of_their_cycle():
    """A node's stored image is the robot camera's frame of the node's creation cycle (rendered
    at the true pose of that cycle), unfolded with the calibrated camera; only the frames the
    robot read were rendered, a correction at most every ``correction_every_cycles``."""
    world = load_builtin("office")
    result = run_clean(world, CleanConfig(vision="minwarping", max_minutes=0.3))
    topo = result.robot.topo
    assert topo.n_nodes > 5
    camera = RenderedCamera(world, RobotCameraParams(seed=0))
    front = MinWarpingFrontEnd(calibrated_robot_camera("half"))
    for i in (1, topo.n_nodes // 2, topo.n_nodes - 1):
        cycle = topo.node(i).timestamps[0]
        pose = Pose2D(*result.true_poses_at(np.array([cycle]))[0])
        tilt = result.sim.truth.tilt(pose)
        image = camera(pose, tilt, cycle)
        np.testing.assert_array_equal(topo.unfolded(i), front.prepare(image).unfolded)
    # every in-loop estimate used the restricted search: inside a quarter of each range
    # (±45°, plus one grid step) around the filter's prediction
    log = result.relpose_log
    assert log is not None and len(log.records) > 20
    for r in log.records:
        for est, pred in (
            (r.estimated_bearing_rad, r.predicted_bearing_rad),
            (r.estimated_orientation_rad, r.predicted_orientation_rad),
        ):
            assert abs(float(wrap_angle(est - pred))) <= math.radians(45.0 + 2.5)
    vt = result.summary()["vision_timing"]
    cycles = result.robot.cycle
    assert vt["frames_rendered"] < 0.6 * cycles
    assert result.robot.localizer.corrections <= cycles // 5 + 1


def test_openings_to_the_outside_are_shut_and_doors_between_rooms_stay():
    from floorbot.experiments.cleaning import shut_entrance_doors
    from floorbot.world.model import Opening

    w, h = 4.0, 2.0
    walls = (
        Wall((0.0, 0.0), (w, 0.0)), Wall((w, 0.0), (w, h)), Wall((w, h), (0.0, h)),
        Wall((0.0, h), (0.0, 0.0)), Wall((2.0, 0.0), (2.0, h)),
    )  # fmt: skip
    rooms = (
        Room("a", "room", ((0, 0), (2, 0), (2, h), (0, h))),
        Room("b", "room", ((2, 0), (w, 0), (w, h), (2, h))),
    )
    inner = Opening((2.0, 0.6), (2.0, 1.4))
    entrance = Opening((w, 0.6), (w, 1.4))  # in the outer wall
    world = World("two", walls, openings=(inner, entrance), home=Pose2D(1.0, 1.0, 0.0),
                  rooms=rooms)  # fmt: skip
    shut = shut_entrance_doors(world)
    assert shut.openings == (inner,)
    assert len(shut.walls) == len(walls) + 1 and shut.walls[-1].start == entrance.start
    assert shut_entrance_doors(shut) is shut
    # the cleaning run uses the shut world (what node_truth.csv and world.yaml record)
    assert run_clean(world, CleanConfig(seed=0, max_minutes=0.05)).world.openings == (inner,)


def test_an_opening_half_onto_the_outside_is_shut_over_that_half():
    from floorbot.experiments.cleaning import shut_entrance_doors
    from floorbot.world.model import Opening

    # a corridor (y 0..1) and a room above its left half (x 0..2, y 1..2); the passage along
    # y = 1 from x = 1 to 3 opens onto the room over x < 2 and onto the outside over x > 2
    walls = (
        Wall((0.0, 0.0), (4.0, 0.0)), Wall((4.0, 0.0), (4.0, 1.0)), Wall((4.0, 1.0), (0.0, 1.0)),
        Wall((0.0, 1.0), (0.0, 0.0)), Wall((0.0, 1.0), (0.0, 2.0)), Wall((0.0, 2.0), (2.0, 2.0)),
        Wall((2.0, 2.0), (2.0, 1.0)),
    )  # fmt: skip
    rooms = (
        Room("corridor", "corridor", ((0, 0), (4, 0), (4, 1), (0, 1))),
        Room("room", "room", ((0, 1), (2, 1), (2, 2), (0, 2))),
    )
    passage = Opening((1.0, 1.0), (3.0, 1.0), kind="passage")
    world = World("half", walls, openings=(passage,), home=Pose2D(0.5, 0.5, 0.0), rooms=rooms)
    shut = shut_entrance_doors(world)
    (kept,) = shut.openings
    assert kept.kind == "passage"
    assert np.allclose([kept.start, kept.end], [(1.0, 1.0), (2.0, 1.0)])
    assert len(shut.walls) == len(walls) + 1
    assert np.allclose([shut.walls[-1].start, shut.walls[-1].end], [(2.0, 1.0), (3.0, 1.0)])
    assert shut_entrance_doors(shut) is shut
