import numpy as np
import pytest

from floorbot.body import RobotGeometry
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.robot_io import DeferredImage, camera_image
from floorbot.sim import RobotIO, SimParams, SimRobotIO, Simulator, TiltState
from floorbot.world.model import FloorFeature


def test_robot_io_is_abstract():
    with pytest.raises(TypeError):
        RobotIO()


def test_frame_contents_and_shapes(furnished):
    io = SimRobotIO(Simulator(furnished, SimParams(), seed=0), rest_calibration_cycles=5)
    assert isinstance(io.geometry, RobotGeometry) and io.cycle_s == 0.1
    io.set_wheel_speeds(0.2, 0.25)
    frames = [io.step() for _ in range(40)]
    assert [f.cycle for f in frames] == list(range(6, 46))
    for f in frames:
        assert f.encoder_ticks.shape == (2,) and f.encoder_ticks.dtype == np.int64
        assert f.contact.ldr_counts.shape == (4,)
        n = len(f.laser_points_in_robot)
        assert f.laser_points_in_robot.shape == (n, 2) and f.laser_weights.shape == (n,)
        assert np.all(f.laser_weights == SimParams().laser.point_weight)
        assert f.camera is None
    assert sum(len(f.laser_points_in_robot) for f in frames) > 0
    with pytest.raises(InputError, match=r"set_wheel_speeds: left_mps: .*finite") as err:
        io.set_wheel_speeds(float("nan"), 0.0)
    assert err.value.field == "left_mps"
    with pytest.raises(InputError, match="right_mps"):
        io.set_wheel_speeds(0.0, float("inf"))
    with pytest.raises(InputError, match="camera_every_n_cycles: must be >= 1, got 0"):
        SimRobotIO(Simulator(furnished, SimParams(), seed=0), camera_every_n_cycles=0)


def test_camera_source_hook_receives_truth(make_room):
    step = FloorFeature("threshold", ((1.0, 1.0), (1.1, 1.0), (1.1, 3.0), (1.0, 3.0)), 0.005)
    world = make_room(5.0, 4.0, floor_features=(step,), home=Pose2D(1.05, 2.0, 0.0))
    calls = []

    def source(pose, tilt, cycle):
        calls.append((pose, tilt, cycle))
        return np.full((4, 4), cycle, np.uint8)

    sim = Simulator(world, SimParams(), seed=0)
    io = SimRobotIO(sim, camera_source=source, camera_every_n_cycles=3, rest_calibration_cycles=0)
    frames = [io.step() for _ in range(9)]
    assert [c[2] for c in calls] == [3, 6, 9]
    assert all(isinstance(c[0], Pose2D) and isinstance(c[1], TiltState) for c in calls)
    # robot centre on the threshold: both main wheels at (1.05, 2 +- r_w) are on it
    assert calls[0][1].left_m == 0.005 and calls[0][1].right_m == 0.005
    assert calls[0][1].caster_m == 0.0  # caster at x = 1.05 - r_c, off the threshold
    assert frames[2].camera is not None and frames[2].camera[0, 0] == 3
    assert frames[0].camera is None


def test_deferred_camera_renders_only_the_frames_read_with_their_own_pose(make_room):
    world = make_room(5.0, 4.0, home=Pose2D(1.0, 2.0, 0.0))
    calls = []

    def source(pose, tilt, cycle):
        calls.append((pose, cycle))
        return np.full((4, 4), cycle, np.uint8)

    def run(defer: bool) -> list:
        sim = Simulator(world, SimParams(), seed=0)
        io = SimRobotIO(sim, source, camera_every_n_cycles=2, rest_calibration_cycles=0,
                        defer_camera=defer)  # fmt: skip
        io.set_wheel_speeds(0.2, 0.2)
        return [io.step() for _ in range(8)]

    eager = run(False)
    eager_calls = list(calls)
    calls.clear()
    deferred = run(True)
    assert calls == []  # nothing rendered until read
    assert isinstance(deferred[3].camera, DeferredImage) and deferred[2].camera is None
    image = camera_image(deferred[3].camera)  # read after the robot has moved on
    assert calls == [eager_calls[1]]  # the pose and cycle of frame 4, not of the last step
    np.testing.assert_array_equal(image, eager[3].camera)
    assert camera_image(deferred[3].camera) is image and len(calls) == 1
