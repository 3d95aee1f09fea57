"""Planar geometry helpers shared by all subsystems.

Conventions (stated once, see ``docs/architecture.md``): metres and radians; the world frame has
x to the east and y to the north of the floor plan, z up, floor at z = 0; the robot frame has x
forward, y to the left, z up, origin on the floor below the camera; headings are measured counter-
clockwise from the world x axis. Angles are wrapped to [-pi, pi) by :func:`wrap_angle` only.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.errors import InputError

_TWO_PI = 2.0 * math.pi


def wrap_angle(angle: ArrayLike) -> NDArray[np.float64] | float:
    """Wrap angles (radians) to the interval [-pi, pi).

    Parameters
    ----------
    angle : float or array_like
        Angles in radians, any shape.

    Returns
    -------
    float or ndarray
        Wrapped angles of the same shape (a Python float for scalar input).
    """
    if isinstance(angle, float):
        # a Python (or numpy float64) scalar: the same IEEE operations as numpy's below
        # (Python's float % and numpy's remainder both take fmod and add the divisor when the
        # signs differ), without the array round trip that dominates scalar calls
        return (float(angle) + math.pi) % _TWO_PI - math.pi
    wrapped = (np.asarray(angle, dtype=np.float64) + np.pi) % (2.0 * np.pi) - np.pi
    if wrapped.ndim == 0:
        return float(wrapped)
    return wrapped


def rotation_2d(theta: float) -> NDArray[np.float64]:
    """Return the (2, 2) rotation matrix for a counter-clockwise rotation by ``theta``."""
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s], [s, c]])


@dataclass(frozen=True)
class Pose2D:
    """A planar pose: position in metres, heading in radians.

    As ``world_from_robot`` it maps robot-frame points to world-frame points.
    """

    x: float
    y: float
    theta: float

    def __post_init__(self) -> None:
        for name in ("x", "y", "theta"):
            value = getattr(self, name)
            if not math.isfinite(value):
                raise InputError("Pose2D", f"must be finite, got {value!r}", name)

    @property
    def xy(self) -> NDArray[np.float64]:
        """Position as a (2,) array."""
        return np.array([self.x, self.y])

    def as_array(self) -> NDArray[np.float64]:
        """Return ``(x, y, theta)`` as a (3,) array."""
        return np.array([self.x, self.y, self.theta])

    def compose(self, other: Pose2D) -> Pose2D:
        """Return ``self * other`` (apply ``other`` in the frame of ``self``)."""
        c, s = np.cos(self.theta), np.sin(self.theta)
        return Pose2D(
            self.x + c * other.x - s * other.y,
            self.y + s * other.x + c * other.y,
            float(wrap_angle(self.theta + other.theta)),
        )

    def inverse(self) -> Pose2D:
        """Return the inverse transform."""
        c, s = np.cos(self.theta), np.sin(self.theta)
        return Pose2D(
            -c * self.x - s * self.y, s * self.x - c * self.y, float(wrap_angle(-self.theta))
        )

    def transform_points(self, points_in_robot: ArrayLike) -> NDArray[np.float64]:
        """Map (..., 2) robot-frame points to the world frame."""
        pts = np.asarray(points_in_robot, dtype=np.float64)
        if pts.shape[-1] != 2:
            raise InputError("points_in_robot", f"expected shape (..., 2), got {pts.shape}")
        return pts @ rotation_2d(self.theta).T + self.xy

    def inverse_transform_points(self, points_in_world: ArrayLike) -> NDArray[np.float64]:
        """Map (..., 2) world-frame points to the robot frame."""
        pts = np.asarray(points_in_world, dtype=np.float64)
        if pts.shape[-1] != 2:
            raise InputError("points_in_world", f"expected shape (..., 2), got {pts.shape}")
        return (pts - self.xy) @ rotation_2d(self.theta)

    @classmethod
    def parse(cls, text: str, source: str = "--pose") -> Pose2D:
        """Parse ``"X,Y,THETA"`` (metres, metres, radians)."""
        parts = text.split(",")
        if len(parts) != 3:
            raise InputError(source, f"expected X,Y,THETA, got {text!r}")
        try:
            x, y, theta = (float(p) for p in parts)
        except ValueError as exc:
            raise InputError(source, f"expected three numbers, got {text!r}") from exc
        if not all(np.isfinite(v) for v in (x, y, theta)):
            raise InputError(source, f"values must be finite, got {text!r}")
        return cls(x, y, theta)
