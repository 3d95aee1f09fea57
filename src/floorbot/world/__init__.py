"""World model: floor plans with walls, openings, furniture, floor features, lights and rooms."""

from floorbot.world.io import load_world, save_world, validate_world, world_from_dict, world_to_dict
from floorbot.world.model import (
    Box,
    FloorFeature,
    Furniture,
    Light,
    Obstacle2D,
    Opening,
    Room,
    Surface,
    Wall,
    WallPiece,
    Window,
    World,
)

__all__ = [
    "Box",
    "FloorFeature",
    "Furniture",
    "Light",
    "Obstacle2D",
    "Opening",
    "Room",
    "Surface",
    "Wall",
    "WallPiece",
    "Window",
    "World",
    "load_world",
    "save_world",
    "validate_world",
    "world_from_dict",
    "world_to_dict",
]
