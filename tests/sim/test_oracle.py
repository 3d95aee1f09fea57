"""Tests for floorbot.sim.oracle (the oracle relative-pose source) and floorbot.sim.relpose_log."""

from __future__ import annotations

import csv
import math

import numpy as np
import pytest

from floorbot.control.localization import LocalizationParams, ParticleFilter
from floorbot.control.odometry import Odometry
from floorbot.control.relpose_source import CurrentView, NodeView, RelativePoseSource
from floorbot.errors import InputError
from floorbot.experiments.thesis import thesis_table
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.sim import SimRobotIO, Simulator
from floorbot.sim.oracle import AngleNoise, OracleNoiseParams, OracleSource, TruthRecorder
from floorbot.sim.relpose_log import LoggedSource
from floorbot.vision.minwarp import RelativePose
from floorbot.world.model import FloorFeature


def table_3_1_min_warping() -> dict[str, float]:
    t = thesis_table("table_3_1_same_db_full_res")
    return dict(zip(t.columns, t.rows["Min-warping"], strict=True))


# ---------------------------------------------------------------------- the noise model
def test_defaults_are_the_exact_fit_of_table_3_1():
    ref = table_3_1_min_warping()
    defaults = OracleNoiseParams()
    for name, noise in (("orient", defaults.orientation), ("bearing", defaults.bearing)):
        fitted = AngleNoise.fit(
            math.radians(ref[f"{name}_median"]),
            math.radians(ref[f"{name}_p95"]),
            math.radians(ref[f"{name}_mean"]),
        )
        assert fitted.scale_rad == pytest.approx(noise.scale_rad, rel=1e-4)
        assert fitted.dof == pytest.approx(noise.dof, rel=1e-4)
        assert fitted.outlier_fraction == pytest.approx(noise.outlier_fraction, rel=1e-3)
        # the model's own statistics are Table 3.1's
        assert math.degrees(noise.abs_quantile(0.5)) == pytest.approx(
            ref[f"{name}_median"], rel=1e-4
        )
        assert math.degrees(noise.abs_quantile(0.95)) == pytest.approx(ref[f"{name}_p95"], rel=1e-4)
        assert math.degrees(noise.abs_mean_rad) == pytest.approx(ref[f"{name}_mean"], rel=1e-4)


def test_sampled_errors_match_table_3_1():
    """200 000 seeded draws per angle: median and p95 within 2 %, mean within 4 % of Table 3.1
    (measured: orientation 0.540 / 3.514 / 1.902°, bearing 1.729 / 8.263 / 3.012°)."""
    ref = table_3_1_min_warping()
    noise = OracleNoiseParams()
    rng = np.random.default_rng(2013)
    for name, model in (("orient", noise.orientation), ("bearing", noise.bearing)):
        e = np.degrees(np.abs(model.sample(rng, 200_000)))
        assert np.all(e <= 180.0)
        assert np.median(e) == pytest.approx(ref[f"{name}_median"], rel=0.02)
        assert np.percentile(e, 95) == pytest.approx(ref[f"{name}_p95"], rel=0.02)
        assert np.mean(e) == pytest.approx(ref[f"{name}_mean"], rel=0.04)


def test_noise_validation_and_degenerate_cases():
    with pytest.raises(InputError, match="dof"):
        AngleNoise(0.01, 0.0, 0.0)
    with pytest.raises(InputError, match="outlier_fraction"):
        AngleNoise(0.01, 2.0, 1.5)
    with pytest.raises(InputError, match="median"):
        AngleNoise.fit(0.1, 0.05, 0.2)
    exact = AngleNoise(0.0, 2.0, 0.0)
    assert np.all(exact.sample(np.random.default_rng(0), 10) == 0.0)
    wild = AngleNoise(0.0, 2.0, 1.0).sample(np.random.default_rng(0), 50_000)
    assert np.mean(np.abs(wild)) == pytest.approx(math.pi / 2, rel=0.02)


# ---------------------------------------------------------------------- the oracle on the simulator
def drive(io: SimRobotIO, sources: list, commands: list[tuple[float, float, int]]):
    """Step the robot through ``(left, right, cycles)`` commands; every source observes every
    frame; yield (frame, views)."""
    for left, right, n in commands:
        io.set_wheel_speeds(left, right)
        for _ in range(n):
            frame = io.step()
            yield frame, [s.observe(frame) for s in sources]


def test_oracle_returns_the_true_relative_pose_plus_table_3_1_noise(make_room):
    sim = Simulator(make_room(6.0, 5.0), seed=1, start=Pose2D(1.0, 1.0, 0.3))
    io = SimRobotIO(sim)
    oracle: RelativePoseSource = OracleSource(sim.truth, np.random.default_rng(5))
    exact = OracleSource(sim.truth, np.random.default_rng(5), OracleNoiseParams(
        AngleNoise(0.0, 1.0, 0.0), AngleNoise(0.0, 1.0, 0.0)))  # fmt: skip
    poses: dict[int, Pose2D] = {}
    views: list[CurrentView] = []
    for frame, (v, _) in drive(io, [oracle, exact], [(0.2, 0.2, 20), (0.1, 0.2, 20)]):
        poses[frame.cycle] = sim.truth.pose
        views.append(v)
    node_cycle = views[5].cycle
    node = NodeView(0, node_cycle, Pose2D(0, 0, 0), np.zeros((1, 3)))
    for v in views[15:]:
        true = RelativePose.from_poses(poses[node_cycle], poses[v.cycle])
        assert exact.estimate(v, node) == true
    # many draws at one pair: the error distribution is the noise model's
    v = views[-1]
    true = RelativePose.from_poses(poses[node_cycle], poses[v.cycle])
    est = [oracle.estimate(v, node) for _ in range(20_000)]
    eb = np.degrees(np.abs(wrap_angle(np.array([e.bearing_rad for e in est]) - true.bearing_rad)))
    eo = np.degrees(
        np.abs(wrap_angle(np.array([e.orientation_rad for e in est]) - true.orientation_rad))
    )
    ref = table_3_1_min_warping()
    assert np.median(eb) == pytest.approx(ref["bearing_median"], rel=0.05)
    assert np.median(eo) == pytest.approx(ref["orient_median"], rel=0.05)
    assert np.percentile(eb, 95) == pytest.approx(ref["bearing_p95"], rel=0.08)


def test_recorder_refuses_late_frames_and_unknown_cycles(make_room):
    sim = Simulator(make_room(), seed=0)
    io = SimRobotIO(sim, rest_calibration_cycles=0)
    rec = TruthRecorder(sim.truth)
    first = io.step()
    io.step()
    with pytest.raises(InputError, match="right after"):
        rec.record(first)
    with pytest.raises(InputError, match="no true pose"):
        rec.pose_at(first.cycle)
    with pytest.raises(InputError, match="rng"):
        OracleSource(sim.truth, 0)


def test_logged_source_records_every_estimate_beside_its_truth(make_room, tmp_path):
    sim = Simulator(make_room(6.0, 5.0), seed=2, start=Pose2D(1.0, 1.0, 0.0))
    io = SimRobotIO(sim)
    logged = LoggedSource(OracleSource(sim.truth, np.random.default_rng(9)), sim.truth)
    views = [v for _, (v,) in drive(io, [logged], [(0.25, 0.25, 40)])]
    node = NodeView(3, views[0].cycle, Pose2D(0, 0, 0), np.zeros((1, 3)))
    node_pred = NodeView(4, views[0].cycle, Pose2D(0, 0, 0), np.zeros((1, 3)), None,
                         RelativePose(0.1, 0.0))  # fmt: skip
    for _ in range(200):
        for v in views[20:]:
            logged.estimate(v, node)
    logged.estimate(views[-1], node_pred)
    assert len(logged.records) == 200 * 20 + 1
    r = logged.records[0]
    assert r.node_id == 3 and r.node_cycle == views[0].cycle and r.cycle == views[20].cycle
    assert 0.4 < r.distance_m < 0.6 and math.isnan(r.predicted_bearing_rad)
    assert logged.records[-1].predicted_bearing_rad == 0.1
    summary = logged.error_summary(0.25, 1.0)
    assert summary["n"] == len(logged.records) and summary["failures"] == 0
    ref = table_3_1_min_warping()
    assert summary["bearing_median"] == pytest.approx(ref["bearing_median"], rel=0.06)
    assert summary["orient_p95"] == pytest.approx(ref["orient_p95"], rel=0.08)
    assert logged.error_summary(5.0)["n"] == 0 and math.isnan(
        logged.error_summary(5.0)["orient_mean"]
    )
    path = tmp_path / "relpose.csv"
    logged.write_csv(path)
    rows = list(csv.DictReader(path.open()))
    assert len(rows) == len(logged.records) and float(rows[0]["distance_m"]) == r.distance_m


def test_logged_source_records_the_true_tilt_of_both_views(make_room):
    """A threshold under the path: estimates whose current view stood on it carry its tilt, and
    the summary can be restricted to tilted pairs."""
    step = FloorFeature("threshold", ((1.5, 0.0), (1.6, 0.0), (1.6, 5.0), (1.5, 5.0)), 0.01)
    room = make_room(6.0, 5.0, floor_features=(step,))
    sim = Simulator(room, seed=2, start=Pose2D(1.0, 1.0, 0.0))
    io = SimRobotIO(sim)
    logged = LoggedSource(OracleSource(sim.truth, np.random.default_rng(9)), sim.truth)
    views = [v for _, (v,) in drive(io, [logged], [(0.25, 0.25, 40)])]
    node = NodeView(3, views[0].cycle, Pose2D(0, 0, 0), np.zeros((1, 3)))
    for v in views[1:]:
        logged.estimate(v, node)
    tilts = np.array([r.current_tilt_rad for r in logged.records])
    assert all(r.node_tilt_rad == 0.0 for r in logged.records)  # the node stood level
    assert 0 < np.count_nonzero(tilts > math.radians(1.0)) < len(tilts)
    assert tilts.max() < math.radians(7.0)
    tilted = logged.error_summary(min_tilt_rad=math.radians(1.0))
    assert 0 < tilted["n"] == np.count_nonzero(tilts >= math.radians(1.0)) < len(tilts)


def meander_waypoints(lanes: int = 6, x0: float = 1.0, x1: float = 4.0, y0: float = 1.0):
    """Lane ends of a meander: lanes from x0 to x1 and back, 0.3 m apart, starting at y0."""
    pts = []
    for k in range(lanes):
        y = y0 + 0.3 * k
        pts += [(x0, y), (x1, y)] if k % 2 == 0 else [(x1, y), (x0, y)]
    return pts[1:]


def drive_meander(io: SimRobotIO, truth, sources: list, waypoints):
    """A test driver steering on the *true* pose (the robot under test is the filter, not the
    driver): turn on the spot towards the next waypoint above 5° heading error, otherwise drive
    at 0.25 m/s with a proportional heading correction."""
    for wx, wy in waypoints:
        while True:
            pose = truth.pose
            dx, dy = wx - pose.x, wy - pose.y
            if math.hypot(dx, dy) < 0.02:
                break
            err = float(wrap_angle(math.atan2(dy, dx) - pose.theta))
            if abs(err) > math.radians(5.0):
                w = max(-0.8, min(0.8, 2.0 * err))
                io.set_wheel_speeds(-w * 0.1545, w * 0.1545)
            else:
                v = min(0.25, 2.0 * math.hypot(dx, dy))
                io.set_wheel_speeds(v - err * 0.3, v + err * 0.3)
            frame = io.step()
            yield frame, [s.observe(frame) for s in sources]


def test_filter_tracks_the_simulated_robot_with_oracle_observations(make_room):
    """The whole loop on the simulator (encoders over-count by 2 %): odometry prediction every
    cycle, a node every 10 cm, correction every other cycle against up to three nodes 20-60 cm
    away in directions at least 60° apart, with the oracle's Table 3.1 noise. Measured (seeds
    3-6): max position error 7.7-9.2 cm, most of it the first lane's along-track scale error
    (2 % of 3 m), which bearings to the nodes behind cannot observe; odometry alone ends 0.5 m
    off."""
    from dataclasses import replace

    from floorbot.sim import SimParams

    params = SimParams()
    params = replace(params, encoder=replace(params.encoder, slip_fraction=0.02))
    sim = Simulator(make_room(6.0, 5.0), params, seed=3, start=Pose2D(1.0, 1.0, 0.0))
    io = SimRobotIO(sim)
    start = sim.truth.pose
    oracle = OracleSource(sim.truth, np.random.default_rng(11))
    odo = Odometry.from_robot(io)
    pf = ParticleFilter(LocalizationParams(), start, np.random.default_rng(12))
    dead = ParticleFilter(LocalizationParams(n_particles=1, wheel_noise_fraction=0.0,
                                             wheel_noise_floor_m=0.0), start,
                          np.random.default_rng(0))  # fmt: skip
    nodes: list[NodeView] = []
    errors = []
    for frame, (view,) in drive_meander(io, sim.truth, [oracle], meander_waypoints()):
        inc = odo.increment(frame.encoder_ticks)
        pf.predict(inc)
        dead.predict(inc)
        est = pf.pose
        if frame.cycle % 2 == 0 and nodes:
            pos = np.array([n.pose.xy for n in nodes])
            dist = np.hypot(*(pos - est.xy).T)
            chosen: list[tuple[NodeView, float]] = []
            candidates = np.flatnonzero((dist > 0.2) & (dist < 0.6))
            for k in candidates[np.argsort(dist[candidates], kind="stable")]:
                n = nodes[int(k)]
                direction = math.atan2(n.pose.y - est.y, n.pose.x - est.x)
                if all(abs(wrap_angle(direction - d)) > math.radians(60) for _, d in chosen):
                    chosen.append((n, direction))
                if len(chosen) == 3:
                    break
            obs = []
            for n, _ in chosen:
                nv = NodeView.predicted(n.node_id, n.created_cycle, n.pose, n.particles, est)
                measured = oracle.estimate(view, nv)
                obs.append(nv.observation(measured))
            pf.correct(obs)
            est = pf.pose
        if not nodes or math.hypot(est.x - nodes[-1].pose.x, est.y - nodes[-1].pose.y) >= 0.1:
            nodes.append(NodeView(len(nodes), frame.cycle, est, pf.particles))
        errors.append(math.hypot(est.x - sim.truth.pose.x, est.y - sim.truth.pose.y))
    dead_error = math.hypot(dead.pose.x - sim.truth.pose.x, dead.pose.y - sim.truth.pose.y)
    assert len(nodes) > 150
    assert max(errors) < 0.12
    assert dead_error > 3 * max(errors)
