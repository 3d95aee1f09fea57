"""The camera on the simulated robot: the frames of :class:`floorbot.sim.SimRobotIO`.

:class:`RenderedCamera` is the ``camera_source`` of the simulator's hardware interface. Each call
renders the world at the robot's true pose, with the camera tilted by the statics model of the
current wheel-contact heights (Equations 4.42/4.43), through the simulator's true lens at half
resolution (640 x 512, 2 x 2 binning, Section 3.2.2.2), so the robot framework receives images
exactly as it would from the real camera: it never sees the pose, the tilt or the true lens.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal, Protocol

import numpy as np
from numpy.typing import NDArray

from floorbot.body import RobotGeometry
from floorbot.camera.calibration import robot_lens
from floorbot.camera.tilt import tilt_from_wheel_heights
from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.render.exposure import NoLightError
from floorbot.render.render import Renderer, RenderParams
from floorbot.world.model import LIGHTING_SETS, World


class WheelHeights(Protocol):
    """Heights of the floor under the three wheel contacts (``floorbot.sim.TiltState``)."""

    left_m: float
    right_m: float
    caster_m: float


@dataclass(frozen=True)
class RobotCameraParams:
    """Settings of the simulated robot camera.

    Parameters
    ----------
    resolution : {"half", "full"}
        The robot uses the half-resolution mode for everything visual (Section 3.2.2.2).
    lighting : {"day", "night"}
        Lighting set of the world (Section 3.2.1).
    quality : {"default", "high"}
        Renderer quality; cleaning runs use the default.
    seed : int
        Base seed of the sensor noise; frame ``cycle`` uses the stream ``[seed, cycle]``.
    """

    resolution: Literal["half", "full"] = "half"
    lighting: str = "day"
    quality: str = "default"
    seed: int = 0

    def __post_init__(self) -> None:
        if self.resolution not in ("half", "full"):
            raise InputError("resolution", f"expected 'half' or 'full', got {self.resolution!r}")
        if self.lighting not in LIGHTING_SETS:
            raise InputError(
                "lighting",
                f"unknown lighting set {self.lighting!r}; expected one of {LIGHTING_SETS}",
            )


class RenderedCamera:
    """Renders camera frames for the simulator's ``camera_source`` hook.

    Parameters
    ----------
    world : World
        The simulated world.
    params : RobotCameraParams, optional
    render_params : RenderParams, optional
    geometry : RobotGeometry, optional
        Wheel layout for the tilt statics model (Figure 4.19).
    """

    def __init__(
        self,
        world: World,
        params: RobotCameraParams | None = None,
        render_params: RenderParams | None = None,
        geometry: RobotGeometry | None = None,
    ) -> None:
        self.params = params or RobotCameraParams()
        self.geometry = geometry or RobotGeometry()
        self.renderer = Renderer(world, robot_lens(self.params.resolution), render_params)
        self.frames_rendered = 0
        self.dark_frames = 0  # frames without any light (black)

    def tilt(self, heights: WheelHeights) -> tuple[float, float]:
        """Camera tilt ``(alpha, beta)`` in radians from the wheel-contact heights."""
        alpha, beta = tilt_from_wheel_heights(
            heights.left_m, heights.right_m, heights.caster_m, self.geometry
        )
        return float(alpha), float(beta)

    def frame(self, pose: Pose2D, tilt: tuple[float, float], seed: int) -> NDArray[np.uint8]:
        """The (H, W) uint8 frame at ``pose`` with camera ``tilt`` and sensor-noise ``seed``.

        Where no light reaches the lens (under a bed whose underside the renderer lights by
        nothing) a camera at its largest exposure delivers a black frame, which the pose front
        end rejects (too few edge columns); it is counted in :attr:`dark_frames`.
        """
        self.frames_rendered += 1
        try:
            return self.renderer.render(
                pose,
                tilt=tilt,
                lighting=self.params.lighting,
                seed=seed,
                quality=self.params.quality,
            ).image
        except NoLightError:
            self.dark_frames += 1
            camera = self.renderer.camera
            return np.zeros((camera.height, camera.width), np.uint8)

    def __call__(self, pose: Pose2D, heights: WheelHeights, cycle: int) -> NDArray[np.uint8]:
        """The (H, W) uint8 frame the camera delivers at main-loop cycle ``cycle``."""
        seed = int(np.random.SeedSequence([self.params.seed, int(cycle)]).generate_state(1)[0])
        return self.frame(pose, self.tilt(heights), seed)
