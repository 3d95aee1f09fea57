import math
from dataclasses import replace

import numpy as np
import pytest
import shapely
from shapely.geometry import Point

from floorbot.errors import InvalidPoseError
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.sim import EncoderParams, SimParams, Simulator
from floorbot.sim.params import ContactParams, DriveParams, LaserParams

NOISELESS = SimParams(
    encoder=EncoderParams(noise_fraction=0.0, slip_fraction=0.0, blocked_spin_fraction=0.0)
)


def random_commands(rng, n, vmax=0.3):
    """Piecewise-constant random wheel commands (a new pair every 5 cycles)."""
    cmds = rng.uniform(-vmax, vmax, size=(n // 5 + 1, 2))
    return np.repeat(cmds, 5, axis=0)[:n]


def test_start_inside_obstacle_is_rejected(furnished):
    with pytest.raises(InvalidPoseError, match="centre lies inside an obstacle"):
        Simulator(furnished, start=Pose2D(7.4, 1.0, 0.0))  # the middle of the cabinet
    with pytest.raises(InvalidPoseError, match="overlaps an obstacle"):
        Simulator(furnished, start=Pose2D(0.15, 3.0, 0.0))  # against the west wall


def test_acceleration_and_speed_limits(room):
    p = SimParams()
    sim = Simulator(room, p, seed=0)
    a, vmax = p.drive.max_wheel_accel_mps2, p.drive.max_wheel_speed_mps
    prev = np.zeros(2)
    for k in range(30):
        cmd = (1.0, -1.0) if k < 20 else (-1.0, 1.0)
        sim.step(*cmd)
        v = np.array(sim.truth.wheel_speeds_mps)
        assert np.all(np.abs(v - prev) <= a * p.cycle_s + 1e-12)
        assert np.all(np.abs(v) <= vmax + 1e-12)
        prev = v
    sim2 = Simulator(room, p, seed=0)
    sim2.step(0.3, 0.3)
    assert sim2.truth.wheel_speeds_mps == pytest.approx((a * p.cycle_s, a * p.cycle_s))


def test_straight_drive_distance_and_heading(room):
    sim = Simulator(room, NOISELESS, seed=0)
    for _ in range(50):
        sim.step(0.2, 0.2)
    pose = sim.truth.pose
    # accelerates at 0.6 m/s^2 to 0.2 m/s (1/3 s), then cruises: distance = v t - v^2 / (2 a)
    expected = 0.2 * 5.0 - 0.2**2 / (2 * 0.6)
    assert pose.x - 1.0 == pytest.approx(expected, abs=0.002)
    assert pose.y == pytest.approx(2.0, abs=1e-12) and pose.theta == pytest.approx(0.0, abs=1e-12)
    assert sim.truth.distance_m == pytest.approx(pose.x - 1.0, abs=1e-9)


def odometry(ticks, ticks_per_m, track_m, start):
    x, y, th = start
    for tl, tr in ticks:
        dl, dr = tl / ticks_per_m, tr / ticks_per_m
        ds, dth = 0.5 * (dl + dr), (dr - dl) / track_m
        x += ds * math.cos(th + 0.5 * dth)
        y += ds * math.sin(th + 0.5 * dth)
        th += dth
    return x, y, th


def test_noiseless_encoders_reproduce_true_motion(make_room):
    world = make_room(30.0, 30.0, home=Pose2D(15.0, 15.0, 0.0))
    sim = Simulator(world, NOISELESS, seed=0)
    rng = np.random.default_rng(3)
    cmds = random_commands(rng, 600, 0.2) + 0.1
    ticks = [sim.step(*c).encoder_ticks for c in cmds]
    x, y, th = odometry(
        ticks, sim.encoder_ticks_per_m, sim.params.geometry.wheel_track_m, (15.0, 15.0, 0.0)
    )
    true = sim.truth.pose
    assert sim.truth.distance_m > 5.0
    # tick quantisation (0.11 mm/tick) and the arc-vs-chord midpoint rule only
    assert math.hypot(x - true.x, y - true.y) < 0.01
    assert abs(wrap_angle(th - true.theta)) < math.radians(1.0)


def test_encoder_noise_and_slip_are_proportional_to_distance(make_room):
    enc = EncoderParams(noise_fraction=0.05, slip_fraction=0.02, blocked_spin_fraction=0.0)
    sim = Simulator(make_room(60.0, 4.0), SimParams(encoder=enc), seed=5)
    for _ in range(5):
        sim.step(0.2, 0.2)
    ticks = np.array([sim.step(0.2, 0.2).encoder_ticks for _ in range(200)], dtype=float)
    true_ticks = 0.2 * 0.1 * sim.encoder_ticks_per_m
    ratio = ticks / true_ticks
    assert ratio.mean() == pytest.approx(1.02, abs=0.01)
    assert ratio.std() == pytest.approx(0.05, rel=0.25)
    still = [sim.step(0.0, 0.0) for _ in range(20)][-1]
    assert np.all(still.encoder_ticks == 0)


def test_blocked_wheels_spin_only_with_spin_fraction(room):
    for spin, moving in ((0.0, False), (0.5, True)):
        enc = EncoderParams(noise_fraction=0.0, blocked_spin_fraction=spin)
        sim = Simulator(room, SimParams(encoder=enc), seed=0, start=Pose2D(4.7, 2.0, 0.0))
        frames = [sim.step(0.2, 0.2) for _ in range(20)]
        assert sim.truth.in_contact
        assert (frames[-1].encoder_ticks[0] > 0) == moving


def _check_never_inside(world, n_cycles, seed):
    p = SimParams()
    sim = Simulator(world, p, seed=seed)
    union = world.obstacle_union()
    rng = np.random.default_rng(seed)
    cmds = random_commands(rng, n_cycles)
    # bias towards forward driving so that the robot reaches obstacles often
    cmds = cmds + 0.1
    r = p.geometry.radius_m
    for c in cmds:
        sim.step(*c)
        assert sim.truth.clearance_m() >= r
    traj = sim.truth.trajectory()
    d = shapely.distance(union, shapely.points(traj[:, :2]))
    assert d.min() >= r - 1e-9
    assert sim.truth.contacts > 0
    return sim


def test_random_steps_never_inside_obstacles(furnished):
    _check_never_inside(furnished, 10_000, seed=11)


@pytest.mark.slow
def test_1e5_random_steps_never_inside_obstacles(furnished):
    _check_never_inside(furnished, 100_000, seed=12)


def _rollout(world, seed, cmds):
    sim = Simulator(world, SimParams(), seed=seed)
    frames = [sim.step(*c) for c in cmds]
    return sim, frames


def test_determinism_same_seed_same_stream(furnished):
    cmds = random_commands(np.random.default_rng(0), 400) + 0.1
    s1, f1 = _rollout(furnished, 7, cmds)
    s2, f2 = _rollout(furnished, 7, cmds)
    np.testing.assert_array_equal(s1.truth.trajectory(), s2.truth.trajectory())
    for a, b in zip(f1, f2, strict=True):
        assert a.cycle == b.cycle and a.laser_subset == b.laser_subset
        np.testing.assert_array_equal(a.encoder_ticks, b.encoder_ticks)
        np.testing.assert_array_equal(a.ldr_counts, b.ldr_counts)
        np.testing.assert_array_equal(a.laser_points_in_robot, b.laser_points_in_robot)
    np.testing.assert_array_equal(s1.truth.covered, s2.truth.covered)
    _, f3 = _rollout(furnished, 8, cmds)
    assert any(not np.array_equal(a.ldr_counts, b.ldr_counts) for a, b in zip(f1, f3, strict=True))


def test_cycle_count_and_laser_image_rate(room):
    p = replace(SimParams(), laser=replace(LaserParams(), every_n_cycles=3))
    sim = Simulator(room, p, seed=0)
    frames = [sim.step(0.0, 0.0) for _ in range(12)]
    assert [f.cycle for f in frames] == list(range(1, 13))
    subsets = [f.laser_subset for f in frames]
    assert subsets == [None, None, 0, None, None, 1, None, None, 0, None, None, 1]


def test_coverage_of_straight_drive_equals_swept_rectangle(room):
    sim = Simulator(room, NOISELESS, seed=0)
    for _ in range(60):
        sim.step(0.25, 0.25)
    for _ in range(5):
        sim.step(0.0, 0.0)
    length = sim.truth.pose.x - 1.0
    stats = sim.truth.coverage()
    cell = sim.params.coverage_cell_m
    w = sim.params.geometry.cleaning_width_m
    assert stats.swept_m2 == pytest.approx(w * length, abs=2 * (w + length) * cell)
    assert stats.covered_m2 == pytest.approx(stats.swept_m2)
    assert stats.coverage == pytest.approx(stats.covered_m2 / stats.reachable_m2)


def test_false_triggers_switch_does_not_change_motion(furnished):
    cmds = [(0.25, 0.25)] * 30
    on = SimParams()
    off = replace(on, contact=replace(ContactParams(), false_triggers=False))
    s1, _ = _rollout(furnished, 3, cmds)
    s2 = Simulator(furnished, off, seed=3)
    for c in cmds:
        s2.step(*c)
    np.testing.assert_array_equal(s1.truth.trajectory(), s2.truth.trajectory())


def test_no_slide_parameter_stops_on_contact(room):
    p = replace(SimParams(), drive=replace(DriveParams(), slide_fraction=0.0))
    sim = Simulator(room, p, seed=0, start=Pose2D(4.5, 2.0, 0.5))
    for _ in range(40):
        sim.step(0.2, 0.2)
    y_stop = sim.truth.pose.y
    for _ in range(10):
        sim.step(0.2, 0.2)
    assert sim.truth.pose.y == pytest.approx(y_stop, abs=1e-9)
    assert sim.truth.in_contact
    assert Point(sim.truth.pose.x, 0).x <= 4.95 - 0.173
