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
    renderer_fn,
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


# ------------------------------------------------------------------------------ area sampling
def test_pixel_samples_validated() -> None:
    assert TiltDbParams().pixel_samples == 4
    with pytest.raises(InputError, match="pixel_samples"):
        TiltDbParams(pixel_samples=0)
    with pytest.raises(InputError, match="pixel_samples"):
        renderer_fn(pixel_samples=0)
    with pytest.raises(InputError, match="resolution"):
        renderer_fn(resolution="quarter")


def _edge_direction_errors_deg(image: np.ndarray, theta: float) -> np.ndarray:
    import cv2

    gx = cv2.Scharr(image, cv2.CV_64F, 1, 0)
    gy = cv2.Scharr(image, cv2.CV_64F, 0, 1)
    sel = np.hypot(gx, gy) > 600
    sel[:4] = sel[-4:] = False
    sel[:, :4] = sel[:, -4:] = False
    d = np.arctan2(gy[sel], gx[sel]) - theta
    return np.degrees((d + math.pi / 2) % math.pi - math.pi / 2)


def test_area_sampling_gives_accurate_edge_gradients() -> None:
    """Point-sampled sharp edges give Scharr directions many degrees off (the reason for
    ``pixel_samples``); the mean of 4 x 4 samples per pixel is within ~1-2 degrees."""
    import cv2

    n = 40
    errors: dict[int, list[np.ndarray]] = {1: [], 4: []}
    for theta in np.linspace(0.05, math.pi / 2 - 0.05, 12):
        for k in errors:
            yy, xx = (np.mgrid[0 : n * k, 0 : n * k] + 0.5) / k
            step = ((xx - n / 2) * math.cos(theta) + (yy - n / 2) * math.sin(theta) + 0.3) > 0
            fine = cv2.GaussianBlur(50.0 + 100.0 * step, (0, 0), 0.5 * k)  # 0.5 px lens blur
            img = np.round(fine.reshape(n, k, n, k).mean(axis=(1, 3))).astype(np.uint8)
            errors[k].append(_edge_direction_errors_deg(img, theta))
    rms = {k: float(np.sqrt(np.mean(np.concatenate(e) ** 2))) for k, e in errors.items()}
    assert rms[1] > 5.0
    assert rms[4] < 2.0


@pytest.mark.slow
def test_area_sampled_render_has_radial_vertical_edges() -> None:
    """On a rendered untilted view, the gradients of strong edges lie closer to the exact
    direction of a vertical element through the pixel with area sampling than without."""
    from floorbot.camera.calibration import calibrated_robot_camera
    from floorbot.vision.tilt import TiltParams, extract_edge_pixels

    cam = calibrated_robot_camera("half")
    loc = TiltLocation("lab1", "lab", "open", 3.0, 3.0, 0.4)
    params = TiltParams(gradient_threshold=600.0)
    share = {}
    for k in (1, 4):
        img = renderer_fn(pixel_samples=k)(loc.world, loc.pose, (0.0, 0.0), 0)
        assert img.shape == (cam.height, cam.width) and img.dtype == np.uint8
        edges = extract_edge_pixels(img, cam, params)
        p_c = np.asarray(cam.project(cam.camera_from_robot @ np.array([0.0, 0.0, 1.0])))
        r = edges.pixels - p_c
        g = np.stack([edges.gx, edges.gy], axis=-1)
        # untilted: a vertical element is radial from p_c, its gradient orthogonal to r
        sin_off = np.abs(np.sum(r * g, axis=1)) / (
            np.linalg.norm(r, axis=1) * np.linalg.norm(g, axis=1)
        )
        near_radial = sin_off < math.sin(math.radians(10.0))
        share[k] = float(np.mean(sin_off[near_radial] < math.sin(math.radians(1.0))))
    assert share[4] > share[1] + 0.05
