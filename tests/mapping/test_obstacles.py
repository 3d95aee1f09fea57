from __future__ import annotations

import numpy as np
import pytest

from floorbot.errors import InputError, MapIndexError
from floorbot.geometry import Pose2D
from floorbot.mapping import LaneKind, ObstacleMap, ObstacleMapParams, TopoMap
from floorbot.mapping.obstacles import joined_timestamp_list


def _one_point_per_cycle(cycles: range, x: float = 0.0) -> ObstacleMap:
    obs = ObstacleMap()
    for c in cycles:
        obs.add_points([[x + 0.001 * c, 1.0]], [0.7], c)
    return obs


def test_equation_2_2_window_is_strict() -> None:
    obs = _one_point_per_cycle(range(300))
    ids = obs.indices_at_times([100])
    np.testing.assert_array_equal(obs.cycles[ids], np.arange(31, 170))  # |100 - tau| < 70
    ids = obs.indices_at_times([250, 10])  # union of two windows, any order
    np.testing.assert_array_equal(
        obs.cycles[ids], np.concatenate([np.arange(0, 80), np.arange(181, 300)])
    )
    ids = obs.indices_at_times([100, 120])  # overlapping windows merge without duplicates
    np.testing.assert_array_equal(obs.cycles[ids], np.arange(31, 190))
    pts, w = obs.points_at_times([5])
    assert pts.shape == (75, 2) and np.all(w == 0.7)
    assert obs.indices_at_times([]).shape == (0,)
    assert ObstacleMap().indices_at_times([3]).shape == (0,)


def test_add_points_validation() -> None:
    obs = ObstacleMap()
    obs.add_points([[0, 0], [1, 1]], [0.7, 1.0], 5)
    with pytest.raises(InputError, match="cycle"):
        obs.add_points([[0, 0]], [0.7], 4)
    with pytest.raises(InputError):
        obs.add_points([[0, 0]], [0.7, 0.7], 6)
    with pytest.raises(InputError):
        obs.add_points([[0, np.nan]], [0.7], 6)
    with pytest.raises(InputError):
        obs.add_points([[0, 0]], [0.0], 6)
    obs.add_points(np.zeros((0, 2)), np.zeros(0), 7)
    assert obs.n_points == 2 and obs.last_cycle == 5


def test_equation_2_4_sorts_deduplicates_against_the_kept_timestamp_and_truncates() -> None:
    # descending 100, 95, 90, 85, 80, 60: 95 and 85 lie < 10 below the kept 100 / 90
    np.testing.assert_array_equal(
        joined_timestamp_list([80, 100, 60, 95, 85, 90, 100], 10, 50), [100, 90, 80, 60]
    )
    # a revisit every 5 cycles keeps every other one instead of only the first
    np.testing.assert_array_equal(
        joined_timestamp_list(range(0, 50, 5), 10, 50), range(45, -1, -10)
    )
    # truncation to the 50 most recent after de-duplication
    times = joined_timestamp_list(np.arange(0, 2000, 12), 10, 50)
    np.testing.assert_array_equal(times, np.arange(1992, 1992 - 50 * 12, -12))
    assert joined_timestamp_list([], 10, 50).shape == (0,)


def _lane_of_nodes(topo: TopoMap, part: int, kind: LaneKind, xs, y, cycles) -> list[int]:
    lane = topo.add_lane(part, kind)
    return [
        topo.add_node(Pose2D(float(x), y, 0.0), int(c), lane)
        for x, c in zip(xs, cycles, strict=True)
    ]


def test_equation_2_3_joins_nodes_of_the_same_part_closer_than_epsilon_d() -> None:
    topo = TopoMap()
    p0 = topo.add_part(None, False)
    # nodes at x = 0, 0.3, 0.49, 0.5 (exactly epsilon_d: excluded), 0.8
    ids = _lane_of_nodes(
        topo, p0, LaneKind.FIRST, [0.0, 0.3, 0.49, 0.5, 0.8], 0.0, [0, 100, 200, 300, 400]
    )
    p1 = topo.add_part(p0, False)
    other = _lane_of_nodes(topo, p1, LaneKind.PARALLEL, [0.05], 0.0, [500])
    obs = ObstacleMap()
    np.testing.assert_array_equal(obs.joined_timestamps(ids[0], topo), [200, 100, 0])
    np.testing.assert_array_equal(obs.joined_timestamps(other[0], topo), [500])
    with pytest.raises(MapIndexError):
        obs.joined_timestamps(99, topo)


def test_equation_2_5_invalidates_the_cache_of_nearby_same_part_nodes() -> None:
    topo = TopoMap()
    p0 = topo.add_part(None, False)
    lane = topo.add_lane(p0, LaneKind.FIRST)
    a = topo.add_node(Pose2D(0.0, 0.0, 0.0), 0, lane)
    b = topo.add_node(Pose2D(2.0, 0.0, 0.0), 20, lane)
    obs = ObstacleMap()
    np.testing.assert_array_equal(obs.joined_timestamps(a, topo), [0])
    np.testing.assert_array_equal(obs.joined_timestamps(b, topo), [20])
    entry_b = obs._cache[b]
    # a node created near a (same part): T'_a is rebuilt, T'_b's cache entry survives
    c = topo.add_node(Pose2D(0.3, 0.0, 0.0), 40, lane)
    np.testing.assert_array_equal(obs.joined_timestamps(a, topo), [40, 0])
    assert obs._cache[b] is entry_b
    # a revisit of c changes T'_a again; a visit of a node far away does not touch it
    topo.visit(c, 90)
    np.testing.assert_array_equal(obs.joined_timestamps(a, topo), [90, 40, 0])
    entry_a = obs._cache[a]
    topo.visit(b, 95)
    obs.joined_timestamps(a, topo)
    assert obs._cache[a] is entry_a
    # a node of another part next to a leaves the cache alone (Equation 2.5 asks for the part)
    p1 = topo.add_part(p0, False)
    topo.add_node(Pose2D(0.1, 0.0, 0.0), 120, topo.add_lane(p1, LaneKind.PARALLEL))
    np.testing.assert_array_equal(obs.joined_timestamps(a, topo), [90, 40, 0])
    assert obs._cache[a] is entry_a


def test_local_points_cache_follows_new_and_deleted_points() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    a = topo.add_node(Pose2D(0.0, 0.0, 0.0), 100, lane)
    obs = _one_point_per_cycle(range(150))
    pts, w = obs.local_points(a, topo)
    np.testing.assert_array_equal(obs.cycles[obs.indices_at_times([100])], np.arange(31, 150))
    assert len(pts) == 119 and np.all(w == 0.7)
    again, _ = obs.local_points(a, topo)
    assert again is pts  # cached
    for c in range(150, 200):  # 150..169 fall into the window, 170.. do not
        obs.add_points([[5.0, 5.0]], [1.0], c)
    pts2, w2 = obs.local_points(a, topo)
    assert len(pts2) == 119 + 20 and w2[-1] == 1.0
    ref, _ = obs.points_at_times(obs.joined_timestamps(a, topo))
    np.testing.assert_array_equal(pts2, ref)
    with pytest.raises(ValueError):
        pts2[0, 0] = 3.0
    removed = obs.delete_points_near((5.0, 5.0), 0.01, since_cycle=160)
    assert removed == 40 and obs.n_alive == 200 - 40
    pts3, _ = obs.local_points(a, topo)
    assert len(pts3) == 119 + 10
    np.testing.assert_array_equal(pts3, obs.points_at_times([100])[0])


def test_reference_points_and_recent_points() -> None:
    topo = TopoMap()
    lane = topo.add_lane(topo.add_part(None, False), LaneKind.FIRST)
    a = topo.add_node(Pose2D(0.0, 0.0, 0.0), 0, lane)
    b = topo.add_node(Pose2D(5.0, 0.0, 0.0), 300, lane)
    obs = _one_point_per_cycle(range(600))
    np.testing.assert_array_equal(obs.reference_timestamps([a, b], topo, 500), [500, 300, 0])
    pts, _ = obs.reference_points([b], topo, current_cycle=500)
    assert len(pts) == 139 + 139
    pts_a, _ = obs.reference_points([a], topo)
    assert pts_a is obs.local_points(a, topo)[0]
    pts, w = obs.recent_points(599, 70)
    assert len(pts) == 70 and len(w) == 70
    obs.delete_points(np.arange(590, 600))
    assert len(obs.recent_points(599, 70)[0]) == 60
    with pytest.raises(MapIndexError):
        obs.delete_points([600])


def test_fast_check_uses_recent_close_points_only() -> None:
    obs = ObstacleMap(ObstacleMapParams())
    obs.add_points([[0.2, 0.0], [0.0, 0.2], [-0.2, 0.0]], [0.7, 0.7, 0.7], 10)
    assert obs.fast_check((0.0, 0.0), now_cycle=20, robot_radius_m=0.173)
    assert not obs.fast_check((0.0, 0.0), now_cycle=80, robot_radius_m=0.173)  # 70 cycles old
    assert not obs.fast_check((1.0, 0.0), now_cycle=20, robot_radius_m=0.173)


def test_from_arrays_round_trip() -> None:
    obs = _one_point_per_cycle(range(20))
    obs.delete_points([3, 4])
    back = ObstacleMap.from_arrays(obs.points_world, obs.weights, obs.cycles, obs.alive)
    np.testing.assert_array_equal(back.indices_at_times([10]), obs.indices_at_times([10]))
    assert back.n_alive == 18
    with pytest.raises(InputError):
        ObstacleMap.from_arrays(np.zeros((2, 2)), [1, 1], [5, 4], [True, True])


def test_clear_beams_deletes_light_points_on_the_free_stretch_only() -> None:
    p = ObstacleMapParams()
    obs = ObstacleMap(p)
    pts = [
        (0.30, 0.0),  # on the beam, well before the hit: cleared
        (0.30, 0.012),  # 1.2 cm beside the beam: cleared (half width 1.5 cm)
        (0.30, 0.02),  # 2 cm beside: kept
        (0.97, 0.0),  # within the 5 cm end margin before the hit: kept
        (1.10, 0.0),  # beyond the hit: kept
        (-0.05, 0.0),  # behind the origin: kept
    ]
    obs.add_points(pts, np.full(len(pts), 0.7), 10)
    obs.add_points([(0.5, 0.0)], [1.0], 11)  # a contact point on the beam: kept
    before = obs.n_points
    obs.add_points([(1.0, 0.0)], [0.7], 12)  # the return itself
    n = obs.clear_beams([(0.0, 0.0)], [(1.0, 0.0)], 12, 0.7, before)
    assert n == 2
    np.testing.assert_array_equal(obs.alive, [False, False, True, True, True, True, True, True])
    assert len(obs.deletions) == 1


def test_clear_beams_keeps_points_older_than_the_window() -> None:
    p = ObstacleMapParams(beam_clear_window_cycles=100)
    obs = ObstacleMap(p)
    obs.add_points([(0.3, 0.0)], [0.7], 0)
    obs.add_points([(0.4, 0.0)], [0.7], 150)
    assert obs.clear_beams([(0.0, 0.0)], [(1.0, 0.0)], 200, 0.7) == 1
    np.testing.assert_array_equal(obs.alive, [True, False])
    with pytest.raises(InputError, match="hits_world"):
        obs.clear_beams([(0.0, 0.0)], [(1.0, 0.0), (2.0, 0.0)], 200, 0.7)
    # a return closer than the end margin clears nothing
    assert obs.clear_beams([(0.0, 0.0)], [(0.04, 0.0)], 200, 0.7) == 0


def test_clear_beams_clears_the_footprint_including_this_images_points() -> None:
    obs = ObstacleMap()
    obs.add_points([(1.0, 1.0), (1.1, 1.0), (1.2, 1.0)], [0.7, 0.7, 1.0], 5)
    before = obs.n_points
    obs.add_points([(1.05, 1.0)], [0.7], 6)  # a spurious return under the body
    # no beams: only the footprint (radius 0.15) clears, light points only
    n = obs.clear_beams(np.zeros((0, 2)), np.zeros((0, 2)), 6, 0.7, before, (1.0, 1.0), 0.15)
    assert n == 3
    np.testing.assert_array_equal(obs.alive, [False, False, True, False])
