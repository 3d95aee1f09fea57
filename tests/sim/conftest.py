"""Worlds built in code for the simulator tests."""

from __future__ import annotations

import pytest

from floorbot.geometry import Pose2D
from floorbot.world import furniture as F
from floorbot.world.model import FloorFeature, Room, Surface, Wall, World


def box_room(width: float = 5.0, height: float = 4.0, name: str = "room", **kw) -> World:
    """A rectangular room of walls (0.1 m thick, centre lines on the rectangle)."""
    walls = (
        Wall((0.0, 0.0), (width, 0.0)),
        Wall((width, 0.0), (width, height)),
        Wall((width, height), (0.0, height)),
        Wall((0.0, height), (0.0, 0.0)),
    )
    home = kw.pop("home", Pose2D(1.0, height / 2, 0.0))
    rooms = (Room("r", "room", ((0, 0), (width, 0), (width, height), (0, height))),)
    return World(name, walls + tuple(kw.pop("extra_walls", ())), home=home, rooms=rooms, **kw)


def furnished_world() -> World:
    """An 8 m x 6 m room with furniture, a glass partition, chrome legs and a carpet."""
    glass = Surface(material="glass", appearance="glass")
    furn = (
        F.table((2.5, 3.0)),
        F.chair((2.5, 2.3), yaw_rad=1.57),
        F.chair((2.5, 3.7), yaw_rad=-1.57),
        F.cabinet((7.4, 1.0), size=(0.8, 0.45), yaw_rad=1.57),
        F.sofa((5.5, 5.3)),
        F.bed((6.5, 2.5), size=(2.0, 1.4), yaw_rad=0.3),
        F.shelf((0.4, 5.0), yaw_rad=-1.57),
        F.table((5.0, 1.2), size=(0.8, 0.8), legs=F.METAL),
        F.cabinet((4.0, 4.0), size=(0.3, 0.3), height_m=0.02, label="low step"),
    )
    carpet = FloorFeature("carpet", ((1.0, 0.5), (3.5, 0.5), (3.5, 1.8), (1.0, 1.8)), 0.01)
    return box_room(
        8.0,
        6.0,
        name="furnished",
        home=Pose2D(1.0, 1.2, 0.0),
        furniture=furn,
        floor_features=(carpet,),
        extra_walls=(Wall((6.0, 4.0), (7.9, 4.0), surface=glass),),
    )


@pytest.fixture(scope="session")
def room() -> World:
    return box_room()


@pytest.fixture(scope="session")
def furnished() -> World:
    return furnished_world()


@pytest.fixture(scope="session")
def make_room():
    """Factory fixture: ``make_room(width, height, **world_fields)``."""
    return box_room
