"""Tests for the tilt database of Section 4.2.3 (ground truth of Table 4.1, layout, locations)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import shapely

from floorbot.errors import InputError
from floorbot.experiments.tiltdb import (
    COLUMNS,
    ENVIRONMENTS,
    EnvironmentSpec,
    TiltDbParams,
    TiltLocation,
    build_tilt_database,
    choose_locations,
    open_tilt_database,
    tilt_configurations,
    tilt_records,
    wheel_heights,
)
from floorbot.geometry import Pose2D
from floorbot.world.model import Box, Furniture, Room, Wall, World


def _by_config() -> dict[tuple[str, float], dict[str, float]]:
    return {
        (str(c["wheel"]), float(c["spacer_mm"])): {
            k: float(v) for k, v in c.items() if k != "wheel"
        }
        for c in tilt_configurations()
    }


@pytest.mark.parametrize(
    ("wheel", "spacer_mm", "alpha_deg", "beta_deg"),
    [
        ("left", 5.0, 1.38, -137.0),
        ("right", 5.0, 1.38, 137.0),
        ("left", 10.1, 2.80, -137.0),
        ("right", 10.1, 2.80, 137.0),
        ("caster", 5.0, 2.06, 0.0),
        ("caster", 10.1, 4.15, 0.0),
    ],
)
def test_ground_truth_reproduces_table_4_1(
    wheel: str, spacer_mm: float, alpha_deg: float, beta_deg: float
) -> None:
    c = _by_config()[(wheel, spacer_mm)]
    assert math.degrees(c["alpha"]) == pytest.approx(alpha_deg, abs=0.03)
    assert math.degrees(c["beta"]) == pytest.approx(beta_deg, abs=1.0)


def test_configurations_untilted_first_and_seven() -> None:
    configs = tilt_configurations()
    assert len(configs) == TiltDbParams().images_per_location == 7
    assert configs[0]["wheel"] == "none" and configs[0]["alpha"] == 0.0
    assert len({(c["wheel"], c["spacer_mm"]) for c in configs}) == 7


def test_wheel_heights_rejects_unknown_wheel() -> None:
    assert wheel_heights("caster", 0.005) == (0.0, 0.0, 0.005)
    with pytest.raises(InputError, match="wheel"):
        wheel_heights("front", 0.005)


def test_environments_total_43_locations_in_six() -> None:
    assert len(ENVIRONMENTS) == 6
    assert sum(e.n_locations for e in ENVIRONMENTS) == 43
    assert all(4 <= e.n_locations <= 11 for e in ENVIRONMENTS)


def _locations(n: int) -> list[TiltLocation]:
    return [TiltLocation(f"env{i % 3}", "w", "open", 0.1 * i, 0.2, 0.3 * i) for i in range(n)]


def test_records_layout_and_placement_changes() -> None:
    locs = _locations(5)
    rows = tilt_records(locs, np.random.default_rng(0))
    assert len(rows) == 35
    assert [r["location"] for r in rows] == [i for i in range(5) for _ in range(7)]
    for r in rows:
        loc = locs[int(r["location"])]
        moved = math.hypot(float(r["x"]) - loc.x_m, float(r["y"]) - loc.y_m)
        if r["wheel"] == "none":
            assert moved == 0.0
        else:
            assert moved < 0.03  # a few millimetres of placement change
    again = tilt_records(locs, np.random.default_rng(0))
    assert again == rows


def test_build_database_with_synthetic_renderer(tmp_path) -> None:
    calls: list[tuple[str, Pose2D, tuple[float, float], int]] = []

    def render(world: str, pose: Pose2D, tilt: tuple[float, float], seed: int) -> np.ndarray:
        calls.append((world, pose, tilt, seed))
        img = np.zeros((12, 16), np.uint8)
        img[0, 0] = len(calls) % 256
        return img

    db = build_tilt_database(tmp_path / "tilt", locations=_locations(4), render=render, seed=3)
    assert len(db) == 28 and len(calls) == 28
    assert db.meta["kind"] == "tilt" and db.meta["columns"] == COLUMNS
    reopened = open_tilt_database(db.path)
    alpha = reopened.column("alpha")
    assert np.count_nonzero(alpha == 0) == 4
    # the renderer received the ground-truth tilt of each row
    np.testing.assert_allclose([c[2][0] for c in calls], alpha)
    assert reopened.image(5)[0, 0] == 6
    assert set(reopened.column("wheel")) == {"none", "left", "right", "caster"}


def test_full_layout_is_301(tmp_path) -> None:
    locs = [TiltLocation("e", "w", "open", float(i), 0.0, 0.0) for i in range(43)]
    db = build_tilt_database(
        tmp_path / "t", locations=locs, render=lambda *a: np.zeros((4, 4), np.uint8)
    )
    assert len(db) == 301


def test_open_rejects_other_databases(tmp_path) -> None:
    from floorbot.experiments.imagedb import write_database

    write_database(
        tmp_path / "x", {"kind": "pose-grid"}, ["x"], [({"x": 1.0}, np.zeros((2, 2), np.uint8))]
    )
    with pytest.raises(InputError, match="not a tilt database"):
        open_tilt_database(tmp_path / "x")


def _room_world() -> World:
    walls = tuple(
        Wall(a, b)
        for a, b in [((0, 0), (4, 0)), ((4, 0), (4, 3)), ((4, 3), (0, 3)), ((0, 3), (0, 0))]
    )
    legs = tuple(
        Box((cx, cy), (0.05, 0.05), 0.0, 0.0, 0.7) for cx in (1.0, 2.2) for cy in (1.0, 1.8)
    )
    top = Box((1.6, 1.4), (1.3, 0.9), 0.0, 0.7, 0.73)
    shelf = Box((3.5, 1.5), (0.4, 3.0), 0.0, 0.0, 1.8)
    return World(
        "box",
        walls=walls,
        home=Pose2D(0.5, 0.5, 0.0),
        furniture=(Furniture("table", (*legs, top)), Furniture("shelf", (shelf,))),
        rooms=(Room("room", "office", ((0, 0), (4, 0), (4, 3), (0, 3))),),
    )


def test_choose_locations_kinds_are_valid() -> None:
    world = _room_world()
    spec = EnvironmentSpec("e", "box", "room", 6, n_narrow=2, n_under=1)
    locs = choose_locations(world, spec, np.random.default_rng(1))
    assert len(locs) == 6
    kinds = [loc.kind for loc in locs]
    assert kinds.count("under") == 1 and kinds.count("narrow") == 2
    top = shapely.box(0.95, 0.95, 2.25, 1.85)
    for loc in locs:
        assert not world.footprint_collides(loc.x_m, loc.y_m, 0.173)
        if loc.kind == "under":
            assert top.contains(shapely.Point(loc.x_m, loc.y_m))
    pts = np.array([[loc.x_m, loc.y_m] for loc in locs])
    d = np.linalg.norm(pts[:, None] - pts[None], axis=-1) + np.eye(len(pts)) * 9
    assert d.min() > 0.1  # spread out
    again = choose_locations(world, spec, np.random.default_rng(1))
    assert again == locs


def test_choose_locations_unknown_room() -> None:
    with pytest.raises(InputError, match="no room"):
        choose_locations(
            _room_world(), EnvironmentSpec("e", "box", "hall", 3), np.random.default_rng(0)
        )
