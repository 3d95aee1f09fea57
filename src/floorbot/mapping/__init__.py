"""The robot's maps (Section 2.3): the topo-metric map, the time-indexed obstacle map (TIOM),
the obstacle checks on it, and the map file.

The package sees only what the robot framework gives it (estimated poses, obstacle points in
estimated world coordinates with their weights, images, cycle timestamps); it never imports the
simulator, the renderer, the worlds or ground truth. See ``docs/mapping.md``.
"""

from floorbot.mapping.checks import (
    corridor_free_length,
    dense_obstacle_mask,
    fast_obstacle_check,
    obstacle_free_length,
    swept_free_length,
)
from floorbot.mapping.obstacles import ObstacleMap, joined_timestamp_list
from floorbot.mapping.params import ObstacleMapParams, TopoMapParams
from floorbot.mapping.store import (
    MAGIC,
    SCHEMA_VERSION,
    LoadedMap,
    MapFileParams,
    MapWriter,
    load_map,
    open_map_file,
)
from floorbot.mapping.topo import (
    FISHEYE_SHAPE,
    UNFOLDED_SHAPE,
    Change,
    Lane,
    LaneKind,
    Node,
    Part,
    TopoMap,
)

__all__ = [
    "FISHEYE_SHAPE",
    "MAGIC",
    "SCHEMA_VERSION",
    "UNFOLDED_SHAPE",
    "Change",
    "Lane",
    "LaneKind",
    "LoadedMap",
    "MapFileParams",
    "MapWriter",
    "Node",
    "ObstacleMap",
    "ObstacleMapParams",
    "Part",
    "TopoMap",
    "TopoMapParams",
    "corridor_free_length",
    "dense_obstacle_mask",
    "fast_obstacle_check",
    "joined_timestamp_list",
    "load_map",
    "obstacle_free_length",
    "open_map_file",
    "swept_free_length",
]
