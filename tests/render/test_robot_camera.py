import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.render.robot_camera import RenderedCamera, RobotCameraParams
from floorbot.sim import SimRobotIO, Simulator, TiltState
from floorbot.world import furniture as F
from floorbot.world.model import FloorFeature, Light, Room, Wall, Window, World


@pytest.fixture(scope="module")
def world() -> World:
    w, h = 5.0, 4.0
    walls = (
        Wall((0.0, 0.0), (w, 0.0)),
        Wall((w, 0.0), (w, h)),
        Wall((w, h), (0.0, h)),
        Wall((0.0, h), (0.0, 0.0)),
    )
    carpet = FloorFeature("carpet", ((1.6, 0.5), (3.0, 0.5), (3.0, 3.5), (1.6, 3.5)), 0.006)
    lights = (
        Light("lamp", (2.5, 2.0, 2.4), 1.0, ("night",)),
        Light("window", (2.5, 0.2, 1.5), 3.0, ("day",)),
    )
    return World(
        "cam-room",
        walls,
        Pose2D(1.0, 2.0, 0.0),
        windows=(Window((2.0, 0.0), (3.0, 0.0)),),
        furniture=(F.shelf((4.6, 2.0), yaw_rad=1.57), F.table((3.8, 3.2), size=(0.8, 0.6))),
        floor_features=(carpet,),
        lights=lights,
        rooms=(Room("r", "room", ((0, 0), (w, 0), (w, h), (0, h))),),
    )


def test_frames_arrive_at_the_configured_rate_and_are_deterministic(world):
    def run() -> list[np.ndarray | None]:
        sim = Simulator(world, seed=3)
        io = SimRobotIO(sim, camera_source=RenderedCamera(world), camera_every_n_cycles=4)
        io.set_wheel_speeds(0.2, 0.2)
        return [io.step().camera for _ in range(8)]

    frames = run()
    got = [f is not None for f in frames]
    assert sum(got) == 2
    for f in frames:
        if f is not None:
            assert f.shape == (512, 640) and f.dtype == np.uint8
            assert 60 < f[f > 0].mean() < 200
    again = run()
    for a, b in zip(frames, again, strict=True):
        if a is not None:
            np.testing.assert_array_equal(a, b)


def test_wheel_on_carpet_tilts_the_camera(world):
    cam = RenderedCamera(world)
    alpha, beta = cam.tilt(TiltState(0.0, 0.005, 0.0))
    assert np.degrees(alpha) == pytest.approx(1.38, abs=0.03)  # Table 4.1, main wheel, 5 mm
    assert np.degrees(beta) == pytest.approx(137.0, abs=1.5)  # right wheel raised: +137 deg
    pose = Pose2D(1.0, 2.0, 0.0)
    flat = cam(pose, TiltState(0.0, 0.0, 0.0), 1)
    tilted = cam(pose, TiltState(0.0, 0.005, 0.0), 1)
    assert np.mean(np.abs(flat.astype(int) - tilted.astype(int))) > 2.0


def test_bad_settings():
    with pytest.raises(InputError, match="lighting"):
        RobotCameraParams(lighting="dusk")
    with pytest.raises(InputError, match="resolution"):
        RobotCameraParams(resolution="quarter")


def test_a_frame_without_light_is_black_not_an_error(dark_room):
    """No light reaches the lens (here: a world without lights or windows): the camera at its
    largest exposure delivers a black frame, which the pose front end rejects."""
    dark = dark_room
    camera = RenderedCamera(dark)
    image = camera(dark.home, TiltState(0.0, 0.0, 0.0), 7)
    assert image.dtype == np.uint8 and image.shape == (camera.renderer.camera.height,
                                                       camera.renderer.camera.width)  # fmt: skip
    assert not image.any()
    assert camera.dark_frames == 1 and camera.frames_rendered == 1
