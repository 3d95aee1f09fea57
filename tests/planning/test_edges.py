"""Edge lanes (floorbot.planning.edges): gaps beside walls, lanes hugging them, termination."""

import math

import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, ObstacleMap, TopoMap
from floorbot.planning.edges import EdgeParams, EdgePlanner, robot_component

W, H = 2.0, 1.2  # inner faces of the box: x in [0, W], y in [0, H]


def _walls(spacing=0.02):
    xs = np.arange(0.0, W + 1e-9, spacing)
    ys = np.arange(0.0, H + 1e-9, spacing)
    return np.concatenate(
        [
            np.column_stack((xs, np.zeros_like(xs))),
            np.column_stack((xs, np.full_like(xs, H))),
            np.column_stack((np.zeros_like(ys), ys)),
            np.column_stack((np.full_like(ys, W), ys)),
        ]
    )


def _box_map(stray=None):
    """Three lanes at y = 0.3, 0.6, 0.9 from x = 0.2 to 1.8; the trajectory drives them."""
    topo, obs = TopoMap(), ObstacleMap()
    part = topo.add_part(None, False)
    traj = []
    cycle = 0
    for k, y in enumerate((0.6, 0.3, 0.9)):
        lane = topo.add_lane(part, LaneKind.FIRST if k == 0 else LaneKind.PARALLEL)
        xs = np.arange(0.2, 1.8 + 1e-9, 0.1)
        theta = 0.0 if k % 2 == 0 else math.pi
        if k % 2:
            xs = xs[::-1]
        for x in xs:
            topo.add_node(Pose2D(float(x), y, theta), cycle, lane)
            cycle += 4
        for x in np.linspace(xs[0], xs[-1], 65):
            traj.append((float(x), y, theta))
    rng = np.random.default_rng(3)
    for c in range(3):
        pts = _walls() + rng.normal(0.0, 0.004, (len(_walls()), 2))
        obs.add_points(pts, np.ones(len(pts)), c * 10)
    if stray is not None:
        obs.add_points(np.tile(stray, (6, 1)), np.ones(6), 25)
    return topo, obs, np.array(traj)


def _dist_to_walls(xy):
    x, y = xy
    return min(x, W - x, y, H - y)


def test_first_edge_lane_hugs_a_wall_and_covers_a_strip():
    topo, obs, traj = _box_map()
    p = EdgeParams()
    lane = EdgePlanner(topo, obs, p).plan(traj, traj[-1, :2])
    assert lane is not None
    u = np.array([math.cos(lane.start.theta), math.sin(lane.start.theta)])
    end = lane.start.xy + lane.length_m * u
    for q in (lane.start.xy, end):
        d = _dist_to_walls(q)
        # the centre keeps r_r + clearance from the wall (to a grid cell), and no more than
        # 4 cm beyond that: the lane hugs the wall
        assert p.robot_radius_m + p.clearance_m - 0.025 <= d <= p.robot_radius_m + 0.06
    assert lane.gain_m2 > 0.05
    assert lane.length_m >= p.min_length_m
    assert 0 <= lane.attach_node < topo.n_nodes


def test_every_strip_is_proposed_once_and_the_pass_ends():
    topo, obs, traj = _box_map()
    planner = EdgePlanner(topo, obs)
    lanes = []
    for _ in range(40):
        lane = planner.plan(traj, traj[-1, :2])
        if lane is None:
            break
        lanes.append(lane)
    else:
        pytest.fail("the edge pass did not end")
    # the four strips (two along the lanes' ends, two along the long walls) get lanes
    assert len(lanes) >= 4
    sides = set()
    for lane in lanes:
        u = np.array([math.cos(lane.start.theta), math.sin(lane.start.theta)])
        x, y = lane.start.xy + 0.5 * lane.length_m * u  # the lane's middle
        sides.add(int(np.argmin([x, W - x, y, H - y])))
    assert sides == {0, 1, 2, 3}
    starts = np.array([lane.start.xy for lane in lanes])
    assert len(np.unique(np.round(starts, 2), axis=0)) == len(lanes)


def test_a_fully_swept_floor_has_no_edge_lane():
    topo, obs, traj = _box_map()
    # sweep the whole box with lanes 10 cm apart, reaching the walls
    ys = np.arange(0.19, H - 0.19 + 1e-9, 0.1)
    xs = np.arange(0.19, W - 0.19 + 1e-9, 0.02)
    full = [(float(x), float(y), 0.0) for y in ys for x in xs]
    cols = np.arange(0.19, W - 0.19 + 1e-9, 0.1)
    rows = np.arange(0.19, H - 0.19, 0.02)
    full += [(float(x), float(y), math.pi / 2) for x in cols for y in rows]
    assert EdgePlanner(topo, obs).plan(np.array(full), traj[-1, :2]) is None


def test_stray_points_on_the_trajectory_are_carved_out():
    stray = np.array([1.0, 0.6])  # on the middle lane
    topo, obs, traj = _box_map(stray=stray)
    planner = EdgePlanner(topo, obs)
    assert len(planner.obstacle_points()) > 0
    grid, _gap, centres, _d, _dense = planner.gaps(traj, traj[-1, :2])
    col = int((stray[0] - grid.x0) / grid.cell)
    row = int((stray[1] - grid.y0) / grid.cell)
    assert centres[row, col]


def test_disabled_planner_plans_nothing():
    topo, obs, traj = _box_map()
    assert EdgePlanner(topo, obs, EdgeParams(enabled=False)).plan(traj, traj[-1, :2]) is None


@pytest.mark.parametrize("field", ["cell_m", "cleaning_width_m", "known_radius_m"])
def test_bad_params_are_typed_errors(field):
    with pytest.raises(InputError, match=field):
        EdgeParams(**{field: 0.0})


def test_the_swept_strip_is_the_cleaning_width_wide():
    """The orifice is drawn at its width: a straight pass along x sweeps the cells whose centres
    lie within 15 cm of the line, no wider (a wider model hid the slivers between lanes)."""
    from floorbot.planning.edges import _Grid

    planner = EdgePlanner(TopoMap(), ObstacleMap())
    grid = _Grid(-0.5, -0.5, 0.02, 50, 150)
    xs = np.arange(0.0, 2.0, 0.005)
    traj = np.column_stack([xs, np.zeros_like(xs), np.zeros_like(xs)])
    swept = planner.swept(grid, traj)
    col = int((1.0 - grid.x0) / grid.cell)  # mid-pass, away from the ends
    ys = grid.y0 + (np.flatnonzero(swept[:, col]) + 0.5) * grid.cell
    assert ys.min() >= -0.16 and ys.max() <= 0.16
    assert ys.min() <= -0.13 and ys.max() >= 0.13


def test_a_robot_off_the_feasible_set_belongs_to_the_component_it_came_from():
    labels = np.zeros((40, 40), np.int32)
    labels[5:35, 15:35] = 1  # the floor's component (600 cells)
    labels[20, 10:12] = 2  # a two-cell sliver right beside the robot
    labels[2:4, 2:4] = 3  # a small island
    trail = np.array([[20, 25], [20, 18], [20, 14], [20, 11], [20, 10]])  # drove in from the floor
    assert robot_component(labels, (20, 12), trail, 50) == 1  # not the nearer sliver
    assert robot_component(labels, (20, 20), trail, 50) == 1  # on the floor: its own component
    assert robot_component(labels, (20, 11), trail, 50) == 1  # in the sliver: where it came from
    assert robot_component(labels, (20, 11), trail, 2) == 2  # a sliver big enough counts
    assert robot_component(labels, (20, 12), trail, 2) == 2  # ... and its cells are the latest
    assert robot_component(labels, (20, 12), trail[:0], 50) == 0  # no trail
    assert robot_component(labels, (-50, -50), np.array([[3, 3]]), 50) == 0  # island too small
    assert robot_component(labels, (-50, -50), np.array([[3, 3], [-9, 99]]), 4) == 3


def test_the_edge_pass_goes_on_when_the_robot_ends_beside_a_wall():
    """The last lane ends closer than r_r + clearance to a wall: the edge planner still finds
    the strips of the whole room (not of a sliver beside the robot)."""
    topo, obs, traj = _box_map()
    robot = np.array([W - 0.18, 0.6])  # 18 cm from the right wall: off the feasible centres
    lane = EdgePlanner(topo, obs).plan(traj, robot)
    assert lane is not None and lane.gain_m2 > 0.05


def test_a_lane_turned_down_is_followed_by_the_next_best_one():
    """``accept`` refusing a lane (the path planner cannot get there) gives the lane a new
    request would give once that strip is tried."""
    topo, obs, traj = _box_map()
    refused = []

    def accept(lane):
        if not refused:
            refused.append(lane)
            return False
        return True

    planner = EdgePlanner(topo, obs)
    lane = planner.plan(traj, traj[-1, :2], accept=accept)
    assert lane is not None and len(refused) == 1 and lane != refused[0]
    assert len(planner.tried) == 2
    # a fresh planner that has tried the refused strip plans the same lane
    again = EdgePlanner(topo, obs)
    again.tried = [planner.tried[0]]
    assert again.plan(traj, traj[-1, :2]) == lane
