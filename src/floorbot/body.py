"""The robot's physical geometry (Section 2.2, Figure 4.19), shared by simulator and camera.

The contact points of the main wheels lie at (0, +-r_w) and the caster's at (-r_c, 0) in the
robot frame (Figure 4.19). The dissertation does not print r_w and r_c; we fitted them so that
the statics model of Equations (4.42)/(4.43) reproduces all ten tilt angles of Table 4.1 to its
two printed decimals (worst error < 0.005 deg); the main-wheel tilt direction then comes out as
beta = -+137.9 deg (the table says -+137 deg; both cannot be matched exactly).
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class RobotGeometry:
    """Dimensions of the prototype (SI units)."""

    radius_m: float = 0.173  # r_r, Section 2.2
    height_m: float = 0.085  # h_r, Section 2.2
    wheel_offset_m: float = 0.1545  # r_w: main-wheel contact points at (0, +-r_w), Figure 4.19
    caster_offset_m: float = 0.1394  # r_c: caster contact point at (-r_c, 0), Figure 4.19
    wheel_radius_m: float = 0.035  # main wheel radius (not given in the dissertation)
    camera_height_m: float = 0.09  # projection centre above the floor, Section 2.2
    laser_height_m: float = 0.03  # height of the laser beams (not given; below the lid)
    cleaning_width_m: float = 0.30  # cleaning orifice, Chapter 1 footnote 1

    @property
    def wheel_track_m(self) -> float:
        """Distance between the main-wheel contact points, 2 r_w."""
        return 2.0 * self.wheel_offset_m
