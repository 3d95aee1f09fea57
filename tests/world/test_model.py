"""The world model: wall pieces around openings and windows, height bands, collisions, lights."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from floorbot.errors import FloorbotError
from floorbot.geometry import Pose2D
from floorbot.world import furniture as fb
from floorbot.world.model import (
    Box,
    FloorFeature,
    Light,
    Opening,
    Room,
    Surface,
    Wall,
    Window,
    World,
)


def _box_world(**kw) -> World:
    """A 4 m x 3 m room with walls on the outline (0.1 m thick)."""
    pts = [(0.0, 0.0), (4.0, 0.0), (4.0, 3.0), (0.0, 3.0)]
    walls = tuple(Wall(a, b) for a, b in zip(pts, pts[1:] + pts[:1], strict=True))
    defaults = {
        "name": "box",
        "walls": walls,
        "home": Pose2D(1.0, 1.5, 0.0),
        "rooms": (Room("room", "living room", tuple(pts)),),
    }
    defaults.update(kw)
    return World(**defaults)


def _pieces(world: World, role: str):
    return [p for p in world.wall_pieces if p.role == role]


def _x_extent(piece) -> tuple[float, float]:
    xs = piece.box.corners()[:, 0]
    return (round(float(xs.min()), 6), round(float(xs.max()), 6))


# ---------------------------------------------------------------------- wall pieces
def test_plain_walls_are_one_piece_each():
    w = _box_world()
    walls = _pieces(w, "wall")
    assert len(walls) == 4
    assert all(p.box.z_min_m == 0.0 and p.box.z_max_m == 2.5 for p in walls)
    assert sorted(p.source for p in walls) == [0, 1, 2, 3]


def test_door_splits_wall_and_adds_lintel():
    door = Opening((1.0, 0.0), (1.8, 0.0))
    w = _box_world(openings=(door,))
    south = [p for p in _pieces(w, "wall") if p.source == 0]
    assert sorted(_x_extent(p) for p in south) == [(0.0, 1.0), (1.8, 4.0)]
    (lintel,) = _pieces(w, "lintel")
    assert lintel.source == 0
    assert (lintel.box.z_min_m, lintel.box.z_max_m) == (2.0, 2.5)
    assert _x_extent(lintel) == (1.0, 1.8)
    assert lintel.box.size[1] == pytest.approx(door.thickness_m)
    assert lintel.box.surface == door.frame


def test_passage_has_no_lintel():
    w = _box_world(openings=(Opening((1.0, 0.0), (2.6, 0.0), kind="passage"),))
    assert not _pieces(w, "lintel")
    south = [p for p in _pieces(w, "wall") if p.source == 0]
    assert sorted(_x_extent(p) for p in south) == [(0.0, 1.0), (2.6, 4.0)]


def test_opening_in_a_gap_between_walls_still_gets_a_lintel():
    walls = (Wall((0.0, 0.0), (1.0, 0.0)), Wall((1.8, 0.0), (3.0, 0.0)))
    w = World("gap", walls, Pose2D(0.5, 1.0, 0.0), openings=(Opening((1.0, 0.0), (1.8, 0.0)),))
    assert len(_pieces(w, "lintel")) == 1
    assert len(_pieces(w, "wall")) == 2


def test_window_leaves_sill_and_head():
    win = Window((1.0, 3.0), (2.5, 3.0), sill_height_m=0.8, top_height_m=2.0)
    w = _box_world(windows=(win,))
    north = [p for p in w.wall_pieces if p.source == 2 and p.role != "lintel"]
    roles = sorted(p.role for p in north)
    assert roles == ["head", "sill", "wall", "wall"]
    sill = next(p for p in north if p.role == "sill")
    head = next(p for p in north if p.role == "head")
    assert (sill.box.z_min_m, sill.box.z_max_m) == (0.0, 0.8)
    assert (head.box.z_min_m, head.box.z_max_m) == (2.0, 2.5)
    assert _x_extent(sill) == _x_extent(head) == (1.0, 2.5)


def test_perpendicular_or_distant_openings_do_not_cut():
    across = Opening((2.0, -0.5), (2.0, 0.5))  # perpendicular to the south wall
    inside = Opening((1.0, 1.5), (1.8, 1.5))  # parallel, 1.5 m away
    w = _box_world(openings=(across, inside))
    assert len(_pieces(w, "wall")) == 4


def test_opening_longer_than_wall_is_clipped():
    w = _box_world(openings=(Opening((-1.0, 0.0), (1.0, 0.0), kind="passage"),))
    south = [p for p in _pieces(w, "wall") if p.source == 0]
    assert [_x_extent(p) for p in south] == [(1.0, 4.0)]


def test_window_inside_door_span_is_not_solid():
    door = Opening((1.0, 0.0), (2.0, 0.0))
    win = Window((1.5, 0.0), (2.5, 0.0))
    w = _box_world(openings=(door,), windows=(win,))
    sills = [p for p in w.wall_pieces if p.role == "sill"]
    assert [_x_extent(p) for p in sills] == [(2.0, 2.5)]


# ---------------------------------------------------------------------- height bands
def _bed_world(clearance: float) -> World:
    bed = fb.bed((2.0, 1.5), (2.0, 1.4), clearance_m=clearance)
    return _box_world(furniture=(bed,), home=Pose2D(0.5, 0.5, 0.0))


def test_bed_with_high_clearance_lets_the_robot_under():
    w = _bed_world(0.12)
    bed_obstacles = [o for o in w.obstacles() if o.role == "furniture"]
    assert len(bed_obstacles) == 4  # only the legs
    assert not w.footprint_collides(2.0, 1.5)  # under the mattress
    leg = w.furniture[0].parts[0]
    assert w.footprint_collides(*leg.center)
    # the lasers at 3 cm see the legs only; a band at 0.2-0.3 m sees the mattress
    assert any(o.polygon.area > 2.0 for o in w.obstacles(0.2, 0.3))


def test_bed_with_low_clearance_blocks_the_robot():
    w = _bed_world(0.05)
    assert w.footprint_collides(2.0, 1.5)
    assert any(o.polygon.area > 2.0 for o in w.obstacles() if o.role == "furniture")


def test_table_top_is_above_the_robot():
    w = _box_world(furniture=(fb.table((2.0, 1.5), (1.2, 0.8)),))
    assert not w.footprint_collides(2.0, 1.5)
    assert w.footprint_collides(2.0 + 0.575, 1.5 + 0.375)  # a leg
    (top,) = [o for o in w.obstacles(0.73, 0.75) if o.role == "furniture"]
    assert top.polygon.area == pytest.approx(1.2 * 0.8)


def test_obstacle_band_selects_by_height():
    shelf_box = Box((2.0, 1.5), (0.5, 0.5), 0.0, 1.0, 1.5)
    w = _box_world(furniture=(fb.Furniture("box", (shelf_box,)),))
    assert not [o for o in w.obstacles() if o.role == "furniture"]
    assert [o for o in w.obstacles(1.2, 1.3) if o.role == "furniture"]
    assert w.obstacles() is w.obstacles(0.0, 0.085)  # cached


def test_footprint_collides_with_walls_and_radius():
    w = _box_world()
    assert not w.footprint_collides(2.0, 1.5)
    assert w.footprint_collides(0.2, 1.5)  # wall face at x = 0.05, disc reaches 0.027
    assert not w.footprint_collides(0.25, 1.5)  # 0.25 - 0.173 = 0.077 > 0.05
    assert w.footprint_collides(0.25, 1.5, radius_m=0.21)


def test_material_travels_to_obstacles():
    glass = Box((2.0, 1.5), (1.0, 0.02), 0.0, 0.0, 2.0, Surface(material="glass"))
    w = _box_world(furniture=(fb.Furniture("box", (glass,)),))
    (o,) = [o for o in w.obstacles() if o.role == "furniture"]
    assert o.material == "glass"
    assert not glass.surface.laser_visible


# ---------------------------------------------------------------------- floor, lights, rooms
def test_floor_height_at_takes_the_highest_feature():
    carpet = FloorFeature("carpet", ((1, 1), (3, 1), (3, 2), (1, 2)), 0.006)
    mat = FloorFeature("carpet", ((2, 1), (2.5, 1), (2.5, 1.5), (2, 1.5)), 0.0074)
    w = _box_world(floor_features=(carpet, mat))
    h = w.floor_height_at(np.array([[0.5, 0.5], [1.5, 1.5], [2.2, 1.2]]))
    assert h.shape == (3,)
    np.testing.assert_allclose(h, [0.0, 0.006, 0.0074])
    assert w.floor_height_at(np.array([1.5, 1.5])).shape == (1,)


def test_lights_in_sets():
    lamp = Light("lamp", (2.0, 1.5, 2.45), 2.0, ("night",))
    both = Light("lamp", (1.0, 1.5, 2.45), 2.0, ("day", "night"))
    sun = Light("window", (2.0, 2.6, 1.5), 3.0, ("day",))
    w = _box_world(lights=(lamp, both, sun))
    assert w.lights_in("night") == (lamp, both)
    assert w.lights_in("day") == (both, sun)
    with pytest.raises(ValueError, match="unknown lighting set"):
        w.lights_in("dusk")


def test_lights_in_unknown_set_is_a_floorbot_error():
    with pytest.raises(FloorbotError):
        _box_world().lights_in("dusk")


def test_room_at_and_floor_polygon():
    left = Room("a", "kitchen", ((0, 0), (2, 0), (2, 3), (0, 3)))
    right = Room("b", "bedroom", ((2, 0), (4, 0), (4, 3), (2, 3)))
    w = _box_world(rooms=(left, right))
    assert w.room_at(1.0, 1.0) is left
    assert w.room_at(3.0, 1.0) is right
    assert w.room_at(5.0, 1.0) is None
    assert w.floor_polygon.area == pytest.approx(12.0)
    assert w.bounds == pytest.approx((0.0, 0.0, 4.0, 3.0))


def test_floor_polygon_without_rooms_from_exactly_meeting_walls():
    w = _box_world(rooms=())
    assert w.floor_polygon.area == pytest.approx(12.0)


def test_floor_polygon_without_rooms_from_overlapping_corner_walls():
    pts = [(0, 0), (4, 0), (4, 2), (2, 2), (2, 4), (0, 4)]
    walls = []
    for a, b in zip(pts, pts[1:] + pts[:1], strict=True):
        n = math.dist(a, b)
        ux, uy = (b[0] - a[0]) / n, (b[1] - a[1]) / n
        walls.append(
            Wall((a[0] - 0.05 * ux, a[1] - 0.05 * uy), (b[0] + 0.05 * ux, b[1] + 0.05 * uy))
        )
    w = World("L", tuple(walls), Pose2D(1.0, 1.0, 0.0))
    assert w.floor_polygon.area == pytest.approx(12.0)


def test_box_corners_rotate_about_centre():
    b = Box((1.0, 2.0), (2.0, 1.0), math.pi / 2)
    c = b.corners()
    assert c.shape == (4, 2)
    np.testing.assert_allclose(c.min(axis=0), [0.5, 1.0], atol=1e-12)
    np.testing.assert_allclose(c.max(axis=0), [1.5, 3.0], atol=1e-12)
    assert b.footprint().area == pytest.approx(2.0)
    assert shapely.Polygon(c).exterior.is_ccw


def test_opening_properties():
    d = Opening((0.0, 0.0), (0.0, 0.8))
    assert d.width_m == pytest.approx(0.8) and d.has_lintel and d.center == (0.0, 0.4)
    assert not Opening((0, 0), (1, 0), kind="passage").has_lintel
    wall = Wall((0.0, 0.0), (0.0, 2.0))
    assert wall.length_m == 2.0 and wall.direction_rad == pytest.approx(math.pi / 2)


def test_footprint_touching_a_wall_is_not_a_collision():
    from floorbot.geometry import Pose2D
    from floorbot.world.model import Wall, World

    wall = Wall((0.0, 0.0), (4.0, 0.0), thickness_m=0.1)  # face at y = 0.05
    w = World("touch", (wall,), Pose2D(2.0, 1.0, 0.0))
    r = 0.173
    assert not w.footprint_collides(2.0, 0.05 + r, r)
    assert w.footprint_collides(2.0, 0.05 + r - 0.001, r)
    assert not w.footprint_collides(2.0, 0.05 + r + 0.001, r)
