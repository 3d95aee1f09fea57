import math

import numpy as np
import pytest
from shapely.geometry import box

from floorbot.errors import InputError, InvalidPoseError
from floorbot.geometry import Pose2D
from floorbot.sim.coverage import (
    GridSpec,
    clearance_ceiling,
    missed_by_obstacle_distance,
    rasterise,
    reachable_floor,
)
from floorbot.world.model import Wall

R, HALF_W = 0.173, 0.15


def analytic_reachable(a, b):
    """Area of the (a - 2R) x (b - 2R) centre rectangle dilated by the orifice half-width."""
    ca, cb = a - 2 * R, b - 2 * R
    return ca * cb + 2 * HALF_W * (ca + cb) + math.pi * HALF_W**2


def test_rasterise_box_area():
    grid = GridSpec.around((0, 0, 3, 2), 0.01)
    mask = rasterise(box(0.5, 0.5, 2.5, 1.5), grid)
    assert mask.sum() * 1e-4 == pytest.approx(2.0, abs=2 * 6.0 * 0.01)
    row, col = grid.cell_of(1.0, 1.0)
    assert mask[row, col] and not mask[grid.cell_of(0.2, 0.2)]


def test_rasterise_respects_holes():
    grid = GridSpec.around((0, 0, 3, 3), 0.02)
    ring = box(0, 0, 3, 3).difference(box(1, 1, 2, 2))
    assert rasterise(ring, grid).sum() * 4e-4 == pytest.approx(8.0, abs=0.2)


def test_reachable_floor_of_rectangular_room(make_room):
    world = make_room(5.0, 4.0)
    grid = GridSpec.around(world.bounds, 0.02)
    reach = reachable_floor(world, grid)
    a, b = 5.0 - 0.1, 4.0 - 0.1  # inner faces of 0.1 m walls
    assert reach.area_m2 == pytest.approx(analytic_reachable(a, b), rel=0.01)
    assert reach.centres.sum() * 4e-4 == pytest.approx((a - 2 * R) * (b - 2 * R), rel=0.01)


def test_narrow_gap_makes_the_far_side_unreachable(make_room):
    # a wall across the room at x = 2.5 with a 0.30 m gap (< 2 r_r = 0.346 m)
    walls = (Wall((2.5, 0.0), (2.5, 1.85)), Wall((2.5, 2.15), (2.5, 4.0)))
    world = make_room(5.0, 4.0, extra_walls=walls)
    grid = GridSpec.around(world.bounds, 0.02)
    reach = reachable_floor(world, grid)
    xs, _ = grid.centres()
    cols = np.nonzero(reach.floor.any(axis=0))[0]
    # the orifice reaches into the gap (centre <= 2.364 m there) but nothing beyond the wall
    assert xs[cols].max() < 2.364 + HALF_W + 0.02
    assert reach.area_m2 == pytest.approx(analytic_reachable(2.45 - 0.05, 3.9), rel=0.02)
    wide = (Wall((2.5, 0.0), (2.5, 1.7)), Wall((2.5, 2.3), (2.5, 4.0)))  # 0.5 m gap
    reach2 = reachable_floor(make_room(5.0, 4.0, extra_walls=wide), grid)
    assert reach2.area_m2 > 1.8 * reach.area_m2


def test_home_in_obstacle_raises(make_room):
    world = make_room(5.0, 4.0, home=Pose2D(0.05, 2.0, 0.0))
    with pytest.raises(InvalidPoseError, match="no feasible robot position"):
        reachable_floor(world, GridSpec.around(world.bounds, 0.02))


def test_clearance_ceiling_of_a_rectangular_room(make_room):
    """A centre that keeps c more than r_r from the walls sweeps the rectangle shrunk by c."""
    world = make_room(5.0, 4.0)
    reach = reachable_floor(world, GridSpec.around(world.bounds, 0.02))
    a, b = 5.0 - 0.1, 4.0 - 0.1
    assert clearance_ceiling(reach, 0.0) == pytest.approx(1.0, abs=0.005)
    for c in (0.02, 0.04):
        expect = analytic_reachable(a - 2 * c, b - 2 * c) / analytic_reachable(a, b)
        assert clearance_ceiling(reach, c) == pytest.approx(expect, abs=0.004)
    with pytest.raises(InputError, match="clearance_m"):
        clearance_ceiling(reach, -0.01)


def test_missed_floor_by_obstacle_distance(make_room):
    world = make_room(5.0, 4.0)
    reach = reachable_floor(world, GridSpec.around(world.bounds, 0.02))
    grid = reach.grid
    xs = grid.x0 + (np.arange(grid.cols) + 0.5) * grid.cell_m
    # everything covered but a band of the 7 cm next to the left wall's face (x = 0.05)
    covered = (xs[None, :] > 0.12).repeat(grid.rows, axis=0).astype(np.uint8)
    out = missed_by_obstacle_distance(covered, reach)
    assert set(out) == {"0.00-0.05", "0.05-0.10", "0.10-0.15", "0.15-0.20", "0.20-0.30",
                        "0.30-0.50", ">0.50"}  # fmt: skip
    band = reach.floor & (xs[None, :] <= 0.12)
    assert sum(out.values()) == pytest.approx(band.sum() / reach.floor.sum(), abs=1e-4)
    assert out["0.10-0.15"] == 0.0 and out[">0.50"] == 0.0
    assert out["0.00-0.05"] > 0 and out["0.05-0.10"] > 0
