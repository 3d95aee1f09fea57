import itertools
import math

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point

from floorbot.sim.collision import (
    MAT_ABSORB,
    MAT_GLASS,
    MAT_ORDINARY,
    cast_ray,
    index_obstacles,
    move_disc,
    nearest_obstacle,
    segments_from_obstacles,
    sweep_segment_raster,
)


@pytest.fixture(scope="module")
def body_index(furnished):
    obs = furnished.obstacles(0.0, 0.085)
    return obs, index_obstacles(obs, furnished.bounds, 0.5)


def test_segments_cover_every_ring_edge(furnished):
    obs = furnished.obstacles(0.0, 0.085)
    segs, mats = segments_from_obstacles(obs)
    n_edges = sum(len(o.polygon.exterior.coords) - 1 for o in obs)
    assert segs.shape == (n_edges, 4) and mats.shape == (n_edges,)
    assert set(np.unique(mats)) <= {MAT_ORDINARY, MAT_GLASS, MAT_ABSORB}


def test_materials_follow_surfaces(furnished):
    laser = furnished.obstacles(0.03, 0.03)
    _, mats = segments_from_obstacles(laser)
    assert (mats == MAT_GLASS).any()  # glass partition
    assert (mats == MAT_ABSORB).any()  # chrome table legs


def test_nearest_obstacle_matches_shapely(body_index):
    obs, ix = body_index
    union = shapely.union_all([o.polygon.boundary for o in obs])
    rng = np.random.default_rng(0)
    for x, y in rng.uniform([0, 0], [8, 6], size=(300, 2)):
        d, qx, qy = nearest_obstacle(x, y, 0.6, ix.segments, ix.meta, ix.cell_start, ix.cell_items)
        ref = union.distance(Point(x, y))
        if ref < 0.6:
            assert d == pytest.approx(ref, abs=1e-9)
            assert math.hypot(qx - x, qy - y) == pytest.approx(ref, abs=1e-9)
        else:
            assert d == 0.6 and math.isnan(qx)


def test_cast_ray_matches_shapely(body_index):
    obs, ix = body_index
    union = shapely.union_all([o.polygon.boundary for o in obs if o.material != "glass"])
    rng = np.random.default_rng(1)
    for _ in range(200):
        x, y = rng.uniform([0.3, 0.3], [7.7, 5.7])
        a = rng.uniform(-math.pi, math.pi)
        ux, uy = math.cos(a), math.sin(a)
        t, mat = cast_ray(
            x, y, ux, uy, 2.0, ix.segments, ix.material, ix.meta, ix.cell_start, ix.cell_items
        )
        hits = union.intersection(LineString([(x, y), (x + 2 * ux, y + 2 * uy)]))
        if hits.is_empty:
            assert math.isinf(t) and mat == -1
        else:
            ref = Point(x, y).distance(hits)
            assert t == pytest.approx(ref, abs=1e-9)


def test_move_disc_stops_at_wall_and_slides(room):
    ix = index_obstacles(room.obstacles(0, 0.085), room.bounds)
    args = (ix.segments, ix.meta, ix.cell_start, ix.cell_items)
    r = 0.173
    # head-on: stops r (+ skin) from the inner face x = 4.95
    x, y, blocked = move_disc(4.5, 2.0, 0.5, 0.0, r, 1e-5, 1.0, *args)
    assert blocked and x == pytest.approx(4.95 - r - 1e-5, abs=1e-9) and y == 2.0
    # oblique with sliding: the tangential part continues along the wall
    x, y, blocked = move_disc(4.5, 2.0, 0.5, 0.3, r, 1e-5, 1.0, *args)
    assert blocked and x == pytest.approx(4.95 - r - 1e-5, abs=1e-9)
    assert y == pytest.approx(2.3, abs=1e-9)  # full tangential displacement kept
    # without sliding it stops at the contact point
    x2, y2, _ = move_disc(4.5, 2.0, 0.5, 0.3, r, 1e-5, 0.0, *args)
    t = (4.95 - r - 1e-5 - 4.5) / 0.5
    assert x2 == pytest.approx(x, abs=1e-9) and y2 == pytest.approx(2.0 + 0.3 * t, abs=1e-9)


def test_random_disc_moves_never_penetrate(body_index):
    obs, ix = body_index
    args = (ix.segments, ix.meta, ix.cell_start, ix.cell_items)
    union = shapely.union_all([o.polygon for o in obs])
    r = 0.173
    rng = np.random.default_rng(2)
    x, y = 1.0, 1.2
    for _ in range(5000):
        d = rng.normal(scale=0.05, size=2)
        x, y, _ = move_disc(x, y, d[0], d[1], r, 1e-5, 1.0, *args)
        dist, _, _ = nearest_obstacle(x, y, r, *args)
        assert dist >= r
    assert union.distance(Point(x, y)) >= r - 1e-9


def test_sweep_raster_straight_area():
    cell = 0.01
    grid = np.zeros((200, 300), np.uint8)
    # segment of width 0.3 at x from 0.5 to 2.5, y in [0.85, 1.15]
    for x0 in np.arange(0.5, 2.5, 0.003):
        x1 = min(x0 + 0.003, 2.5)
        sweep_segment_raster(grid, x0, 0.85, x0, 1.15, x1, 0.85, x1, 1.15, 0.0, 0.0, cell)
    area = grid.sum() * cell**2
    assert area == pytest.approx(0.3 * 2.0, abs=2 * (0.3 + 2.0) * cell)


def test_sweep_raster_turn_on_spot_is_disc():
    cell = 0.005
    grid = np.zeros((200, 200), np.uint8)
    cx = cy = 0.5
    h = 0.15
    angs = np.linspace(0, math.pi, 200)
    for a0, a1 in itertools.pairwise(angs):
        c0, s0, c1, s1 = math.cos(a0), math.sin(a0), math.cos(a1), math.sin(a1)
        sweep_segment_raster(
            grid,
            cx + s0 * h,
            cy - c0 * h,
            cx - s0 * h,
            cy + c0 * h,
            cx + s1 * h,
            cy - c1 * h,
            cx - s1 * h,
            cy + c1 * h,
            0.0,
            0.0,
            cell,
        )
    assert grid.sum() * cell**2 == pytest.approx(math.pi * h * h, rel=0.05)
