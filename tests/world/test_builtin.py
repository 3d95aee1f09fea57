"""Built-in worlds: Table 5.8 properties, validity, reachability, YAML round trips."""

from __future__ import annotations

import dataclasses
import functools
import math

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point

from floorbot.body import RobotGeometry
from floorbot.errors import InputError
from floorbot.experiments.ablation_worlds import ABLATION_DESIGNS  # registers their folder
from floorbot.world import builtin_worlds
from floorbot.world.builtin_worlds import TABLE_5_8
from floorbot.world.catalog import (
    builtin_names,
    floor_space_m2,
    load_builtin,
    rooms_area_m2,
)
from floorbot.world.designer import (
    CARPET_HEIGHTS_M,
    THRESHOLD_HEIGHT_M,
    contrast_class,
    contrast_score,
    day_lamp_share,
)
from floorbot.world.io import load_world, save_world, validate_world
from floorbot.world.model import World

DESIGNS = {**builtin_worlds.DESIGNS, **ABLATION_DESIGNS}  # every built-in world's designer
SIMS = sorted(TABLE_5_8)
ALL = sorted(DESIGNS)
R = RobotGeometry().radius_m


@functools.cache
def world(name: str) -> World:
    return load_builtin(name)


def test_names_match_designs():
    assert builtin_names() == ALL
    chapter_3 = {"lab", "office", "lab_large", "office_large"}
    chapter_3 |= {"lab_large_furnished", "office_large_furnished"}
    assert set(SIMS) | {"sim6"} | chapter_3 == set(ALL)


def test_load_is_case_insensitive_and_unknown_names_fail():
    assert load_builtin(" SIM3 ").name == "sim3"
    built_ins = "lab, lab_large, lab_large_furnished, office, office_large, office_large_furnished"
    with pytest.raises(InputError, match=rf"built-ins: {built_ins}, sim1"):
        load_builtin("sim9")


@pytest.mark.parametrize("name", ALL)
def test_loads_and_validates(name):
    w = world(name)
    assert w.name == name
    validate_world(w, name)
    assert w.description


def _mismatches(a: object, b: object, tol: float, path: str = "world") -> list[str]:
    """Field paths where ``a`` and ``b`` differ: floats by more than ``tol``, the rest at all."""
    if dataclasses.is_dataclass(a) and type(a) is type(b):
        return [
            m
            for f in dataclasses.fields(a)
            for m in _mismatches(getattr(a, f.name), getattr(b, f.name), tol, f"{path}.{f.name}")
        ]
    if isinstance(a, tuple) and isinstance(b, tuple) and len(a) == len(b):
        return [m for i, (x, y) in enumerate(zip(a, b, strict=True)) for m in
                _mismatches(x, y, tol, f"{path}[{i}]")]  # fmt: skip
    if isinstance(a, float | int) and isinstance(b, float | int) and not isinstance(a, bool):
        return [] if abs(a - b) <= tol else [f"{path}: {a!r} != {b!r}"]
    return [] if a == b else [f"{path}: {a!r} != {b!r}"]


@pytest.mark.parametrize("name", ALL)
def test_packaged_yaml_matches_design(name):
    """The YAML files are up to date with builtin_worlds (regenerate with --write).

    The packaged files were written with coordinates rounded to 1e-6 (the serializer's former
    precision), so numbers agree to 5e-7; every other field, and the number of elements, exactly.
    They stay as written: rewritten at full precision, the Lab and Office move by < 5e-7 m, which
    changes 1-2 % of the pixels of the rendered pose databases and the ``eval pose --quick``
    summary (measured).
    """
    assert _mismatches(world(name), DESIGNS[name](), tol=5e-7) == []


@pytest.mark.parametrize("name", ALL)
def test_yaml_round_trip(name, tmp_path):
    """The packaged world and its design (computed coordinates, not round numbers) both reload
    as the same World, every field exactly."""
    for tag, w in (("packaged", world(name)), ("design", DESIGNS[name]())):
        path = tmp_path / f"{name}-{tag}.yaml"
        save_world(w, path)
        assert load_world(path) == w, tag


def test_designs_are_deterministic():
    assert DESIGNS["sim1"]() == DESIGNS["sim1"]()


@pytest.mark.parametrize("name", SIMS)
def test_table_5_8_area_rooms_contrast_lighting(name):
    area, rooms, contrast, lighting = TABLE_5_8[name]
    w = world(name)
    assert len(w.rooms) == rooms
    assert floor_space_m2(w) == pytest.approx(area, rel=0.05)
    assert rooms_area_m2(w) == pytest.approx(area, rel=0.05)
    assert w.passage_contrast == contrast
    assert w.lighting == lighting


@pytest.mark.parametrize("name", ALL)
def test_rooms_tile_the_floor_and_walls_enclose_it(name):
    w = world(name)
    floor = w.floor_polygon
    assert floor.geom_type == "Polygon"
    # rooms do not overlap: the union has the summed area
    assert floor.area == pytest.approx(rooms_area_m2(w), abs=1e-6)
    # the outline is covered by walls (or the sills under windows): nothing leaks outside
    solid = shapely.union_all(
        [p.box.footprint() for p in w.wall_pieces if p.role in ("wall", "sill")]
    ).buffer(1e-6)
    assert floor.exterior.difference(solid).length < 1e-3
    # every furniture part stands on the floor
    for f in w.furniture:
        assert floor.buffer(1e-6).covers(f.footprint()), f.label


@pytest.mark.parametrize("name", ALL)
def test_home_is_free_and_every_room_reachable(name):
    """The robot disc (r = 0.173 m) can drive from home into every room (free configuration
    space = floor eroded by r minus obstacles below robot height dilated by r)."""
    w = world(name)
    home = Point(w.home.x, w.home.y)
    assert not w.footprint_collides(w.home.x, w.home.y)
    assert w.room_at(w.home.x, w.home.y) is not None
    free = w.floor_polygon.buffer(-R).difference(w.obstacle_union().buffer(R))
    parts = list(getattr(free, "geoms", [free]))
    reachable = next(p for p in parts if p.covers(home))
    for room in w.rooms:
        room_free = free.intersection(room.shape).area
        room_reach = reachable.intersection(room.shape).area
        assert room_reach > 0.1, room.name
        assert room_reach >= 0.8 * room_free, room.name


def _wall_surface_at(w: World, xy: tuple[float, float]):
    return min(w.walls, key=lambda wall: LineString([wall.start, wall.end]).distance(Point(xy)))


@pytest.mark.parametrize("name", SIMS)
def test_passage_contrast_is_encoded_in_door_frames(name):
    w = world(name)
    doors = [o for o in w.openings if o.kind == "door"]
    classes = [
        contrast_class(contrast_score(o.frame, _wall_surface_at(w, o.center).surface))
        for o in doors
    ]
    assert classes.count(w.passage_contrast) > len(classes) / 2
    for o in w.openings:
        if o.kind == "passage":  # no frame: looks like the wall
            assert contrast_score(o.frame, _wall_surface_at(w, o.center).surface) == 0.0


@pytest.mark.parametrize("name", SIMS)
def test_lighting_field_matches_day_set(name):
    w = world(name)
    share = day_lamp_share(w)
    expected = {"interior": (0.6, 1.0), "mixed": (0.3, 0.6), "exterior": (0.0, 0.3)}
    lo, hi = expected[w.lighting]
    assert lo <= share <= hi
    # the night set is lamps only, and every room has one
    night = w.lights_in("night")
    assert {li.kind for li in night} == {"lamp"}
    lit = {w.room_at(li.position[0], li.position[1]).name for li in night}
    assert lit == {r.name for r in w.rooms}


@pytest.mark.parametrize("name", ALL)
def test_windows_on_facades_with_day_lights(name):
    w = world(name)
    floor = w.floor_polygon
    day_windows = [li for li in w.lights_in("day") if li.kind == "window"]
    assert w.windows
    for win in w.windows:
        mid = Point((win.start[0] + win.end[0]) / 2, (win.start[1] + win.end[1]) / 2)
        assert not floor.contains(mid)  # in the exterior wall, outside the rooms
        assert floor.exterior.distance(mid) < 0.2
        assert min(math.dist(li.position[:2], (mid.x, mid.y)) for li in day_windows) < 0.6
        assert any(p.role == "sill" for p in w.wall_pieces)


@pytest.mark.parametrize("name", SIMS)
def test_openings_doors_and_wide_passage(name):
    """Doors are 0.8 m frames, each Sim has one wide opening (1.2-1.8 m); only Sim1's is a
    passageway without frame and lintel (Figure 5.28), the others are wide doorways."""
    w = world(name)
    doors = [o for o in w.openings if o.kind == "door"]
    passages = [o for o in w.openings if o.kind == "passage"]
    wide = [o for o in w.openings if o.width_m > 1.0]
    assert doors and all(o.width_m == pytest.approx(0.8) for o in doors if o not in wide)
    assert len(wide) == 1 and 1.2 - 1e-9 <= wide[0].width_m <= 1.8 + 1e-9
    assert all(o.lintel_height_m == pytest.approx(2.0) for o in doors)
    assert len([p for p in w.wall_pieces if p.role == "lintel"]) == len(doors)
    assert passages == (wide if name == "sim1" else [])
    # every opening connects two different rooms
    for o in w.openings:
        cx, cy = o.center
        dx, dy = o.end[0] - o.start[0], o.end[1] - o.start[1]
        n = np.array([-dy, dx]) / math.hypot(dx, dy) * 0.2
        a, b = w.room_at(cx + n[0], cy + n[1]), w.room_at(cx - n[0], cy - n[1])
        assert a is not None and b is not None and a.name != b.name


@pytest.mark.parametrize("name", SIMS)
def test_floor_features_heights(name):
    w = world(name)
    carpets = [f for f in w.floor_features if f.kind == "carpet"]
    thresholds = [f for f in w.floor_features if f.kind == "threshold"]
    assert carpets and thresholds
    lo, hi = CARPET_HEIGHTS_M
    assert all(lo <= c.height_m <= hi for c in carpets)
    assert all(t.height_m == THRESHOLD_HEIGHT_M for t in thresholds)
    c = carpets[0].shape.representative_point()
    assert w.floor_height_at(np.array([[c.x, c.y]]))[0] == carpets[0].height_m


def test_laser_invisible_materials_present():
    materials = {
        part.surface.material for name in SIMS for f in world(name).furniture for part in f.parts
    }
    assert {"glass", "chrome", "velvet"} <= materials
    for name in SIMS:
        assert any(not p.surface.laser_visible for f in world(name).furniture for p in f.parts)


def test_beds_robot_fits_under_one_not_the_other():
    beds = [f for name in SIMS for f in world(name).furniture if f.kind == "bed"]
    clearances = {round(min(p.z_min_m for p in b.parts if p.z_min_m > 0), 3) for b in beds}
    assert {0.12, 0.05} <= clearances
    for name in SIMS:
        w = world(name)
        for b in (f for f in w.furniture if f.kind == "bed"):
            c = b.parts[4].center  # the mattress box
            clearance = b.parts[4].z_min_m
            assert w.footprint_collides(*c) == (clearance < RobotGeometry().height_m)


def test_sim1_small_table_in_corner_and_dining_table_with_four_chairs():
    w = world("sim1")
    small = next(f for f in w.furniture if f.label == "small table")
    room = w.room_at(*small.parts[0].center)
    assert room is not None and room.name == "child"
    x0, _, _, y1 = room.shape.bounds
    fx0, _, _, fy1 = small.footprint().bounds
    # top-left corner, with a space behind it narrower than the robot
    assert 0 < fx0 - x0 < 2 * R and 0 < y1 - fy1 < 2 * R
    dining = next(f for f in w.furniture if f.label == "dining table")
    table_fp = dining.footprint().envelope
    chairs = [
        f for f in w.furniture if f.kind == "chair" and f.footprint().distance(table_fp) < 0.3
    ]
    assert len(chairs) == 4
