"""Tests of the R2V vector floor-plan importer (synthetic plans and the shared collection)."""

from __future__ import annotations

import collections
import multiprocessing
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Point

from floorbot.errors import FloorPlanImportError
from floorbot.world.furnish import furnish
from floorbot.world.io import load_world, save_world, validate_world
from floorbot.world.model import World
from floorbot.world.r2v import (
    R2VParams,
    import_r2v,
    import_r2v_furnished,
    plan_scale_m_per_px,
    simple_polygon,
)

# an 8 m x 6 m flat at 2 cm/px (median door 40 px -> 0.8 m): bedroom with a walled closet on the
# left, living room (top right) and corridor (bottom right) joined by a 2.0 m passage
SYNTHETIC = """\
0\t0\t400\t0\twall\t1\t1
0\t300\t400\t300\twall\t1\t1
0\t0\t0\t300\twall\t1\t1
400\t0\t400\t300\twall\t1\t1
200\t0\t200\t300\twall\t1\t1
200\t200\t398\t200\twall\t1\t1
0\t250\t50\t250\twall\t1\t1
50\t250\t50\t300\twall\t1\t1
200\t100\t200\t140\tdoor\t1\t1
400\t240\t400\t280\tdoor\t1\t1
250\t200\t350\t200\tdoor\t1\t1
50\t100\t150\t200\tbedroom\t1\t1
250\t50\t350\t150\tliving_room\t1\t1
250\t230\t350\t280\tcorridor\t1\t1
10\t260\t40\t290\tcloset\t1\t1
360\t230\t390\t260\twashing_basin\t1\t1
"""


def _floor_area(world: World) -> float:
    """Area the walls and openings of a world enclose (polygonised centre lines)."""
    lines = [LineString([w.start, w.end]) for w in world.walls]
    lines += [LineString([o.start, o.end]) for o in world.openings]
    noded = shapely.union_all(lines)
    polys = shapely.polygonize(shapely.get_parts(noded))
    return float(shapely.union_all(shapely.get_parts(polys)).area)


@pytest.fixture
def synthetic(tmp_path: Path) -> Path:
    p = tmp_path / "flat.txt"
    p.write_text(SYNTHETIC)
    return p


def test_synthetic_plan_rooms_openings_walls(synthetic: Path) -> None:
    w = import_r2v(synthetic, seed=3)
    assert plan_scale_m_per_px(synthetic) == pytest.approx(0.02)
    labels = sorted(r.label for r in w.rooms)
    assert labels == ["bedroom", "closet", "corridor", "living_room"]
    areas = {r.label: r.shape.area for r in w.rooms}
    assert areas["closet"] == pytest.approx(1.0, abs=1e-6)
    assert areas["bedroom"] == pytest.approx(4.0 * 6.0 - 1.0, abs=1e-3)
    assert areas["living_room"] == pytest.approx(4.0 * 4.0, abs=1e-3)
    assert areas["corridor"] == pytest.approx(4.0 * 2.0, abs=1e-3)
    # y points north: pixel row 0 (top of the image) is the largest y
    living = next(r for r in w.rooms if r.label == "living_room")
    assert living.shape.bounds[1] == pytest.approx(2.0)
    assert living.shape.bounds[3] == pytest.approx(6.0)
    kinds = sorted(o.kind for o in w.openings)
    assert kinds == ["door", "door", "passage"]
    for o in w.openings:
        assert o.has_lintel == (o.kind == "door")
    # exterior walls thick, interior walls thin (classified per noded piece)
    for wall in w.walls:
        mid = Point((wall.start[0] + wall.end[0]) / 2.0, (wall.start[1] + wall.end[1]) / 2.0)
        on_outline = shapely.box(0, 0, 8, 6).exterior.distance(mid) < 1e-6
        expected = 0.15 if on_outline else 0.10
        assert wall.thickness_m == pytest.approx(expected), (wall, on_outline)
    # fixtures: the basin is a furniture box clipped to the room side of the walls
    basin = [f for f in w.furniture if f.kind == "basin"]
    assert len(basin) == 1 and basin[0].parts[0].z_max_m == pytest.approx(0.85)
    assert w.obstacle_union(0.0, 2.5).intersection(basin[0].footprint()).area == pytest.approx(
        basin[0].footprint().area
    )
    assert not any(f.kind == "closet" for f in w.furniture)  # the closet is a room here
    # home in the corridor (preferred over the living room), free
    assert w.room_at(w.home.x, w.home.y).label == "corridor"
    validate_world(w)
    # lamps in every room, windows only in bedroom/living room on exterior walls
    assert sum(light.kind == "lamp" for light in w.lights) == len(w.rooms)
    assert len(w.windows) >= 2
    assert sum(light.kind == "window" and light.sets == ("day",) for light in w.lights) == len(
        w.windows
    )
    for win in w.windows:
        c = Point((win.start[0] + win.end[0]) / 2.0, (win.start[1] + win.end[1]) / 2.0)
        assert shapely.box(0, 0, 8, 6).exterior.distance(c) < 1e-6
        assert w.room_at(c.x, c.y).label in ("bedroom", "living_room")
    assert _floor_area(w) == pytest.approx(48.0, rel=1e-3)


def test_wide_door_threshold_and_scale_rule(tmp_path: Path) -> None:
    p = tmp_path / "nodoor.txt"
    p.write_text("0 0 100 0 wall 1 1\n100 0 100 100 wall 1 1\n100 100 0 100 wall 1 1\n")
    assert plan_scale_m_per_px(p) == R2VParams().fallback_scale_m_per_px
    p.write_text("0 0 0 10 door 1 1\n0 0 0 10 door 1 1\n")  # 10 px doors: 8 cm/px, clamped
    assert plan_scale_m_per_px(p) == R2VParams().max_scale_m_per_px
    p.write_text(SYNTHETIC)
    w = import_r2v(p, params=R2VParams(passage_min_width_m=0.5))
    assert all(o.kind == "passage" for o in w.openings)
    # a two-panel sliding door (1.6 m) is a door with a lintel at the default threshold
    p.write_text(SYNTHETIC.replace("250\t200\t350\t200\tdoor", "250\t200\t330\t200\tdoor"))
    w = import_r2v(p)
    assert sorted(o.kind for o in w.openings) == ["door", "door", "door"]
    assert all(o.has_lintel for o in w.openings)


def test_determinism_and_seed_effects(synthetic: Path) -> None:
    a = import_r2v(synthetic, seed=5)
    assert import_r2v(synthetic, seed=5) == a
    others = [import_r2v(synthetic, seed=s) for s in range(6, 12)]
    assert any(o.windows != a.windows for o in others)
    assert len({(o.passage_contrast, o.lighting) for o in others}) > 1


def test_yaml_round_trip(synthetic: Path, tmp_path: Path) -> None:
    w = furnish(import_r2v(synthetic, seed=1), np.random.default_rng(1))
    out = tmp_path / "w.yaml"
    save_world(w, out)
    assert load_world(out) == w


def test_simple_polygon_removes_holes_keeping_area() -> None:
    outer = shapely.box(0, 0, 10, 10)
    poly = outer.difference(shapely.box(2, 2, 4, 4)).difference(shapely.box(6, 5, 8, 9))
    s = simple_polygon(poly)
    assert len(s.interiors) == 0 and s.is_valid
    assert s.area == pytest.approx(poly.area, abs=0.05)
    assert not s.contains(Point(3, 3)) and s.contains(Point(5, 5))
    # a hole touching the outline at a vertex cannot be slit open: it is filled
    notch = shapely.Polygon([(0, 0), (4, 0), (4, 4), (0, 4)], [[(4, 2), (3, 1), (3, 3)]])
    assert notch.is_valid
    assert len(simple_polygon(notch).interiors) == 0


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("", "no wall"),
        ("10 10 50 50 bedroom 1 1\n", "no wall"),
        ("0 0 100 0 wall 1 1\n", "enclose no region"),
        ("0 0 abc 0 wall 1 1\n", "not numbers"),
        ("0 0 100\n", "fields"),
    ],
)
def test_bad_input(tmp_path: Path, text: str, reason: str) -> None:
    p = tmp_path / "bad.txt"
    p.write_text(text)
    with pytest.raises(FloorPlanImportError, match=reason) as exc:
        import_r2v(p)
    assert str(p) in str(exc.value)


def test_unreadable_files(tmp_path: Path) -> None:
    with pytest.raises(FloorPlanImportError, match="does not exist"):
        import_r2v(tmp_path / "missing.txt")
    p = tmp_path / "binary.txt"
    p.write_bytes(b"\xff\xfe\x00\x81" * 10)
    with pytest.raises(FloorPlanImportError, match="not a text file"):
        import_r2v(p)


# ---------------------------------------------------------------------- the shared collection
def _import_chunk(
    chunk: list[tuple[int, Path]],
) -> list[tuple[str, World | FloorPlanImportError]]:
    out: list[tuple[str, World | FloorPlanImportError]] = []
    for i, p in chunk:
        try:
            out.append((p.name, import_r2v(p, seed=i)))
        except FloorPlanImportError as exc:
            out.append((p.name, exc))
    return out


def _import_all(plans: list[Path], n_jobs: int = 1) -> dict[str, World | FloorPlanImportError]:
    """Each plan imported with its index as seed; ``n_jobs`` > 1 imports chunks in forked
    processes, which inherit this test module (the same worlds, in plan order)."""
    indexed = list(enumerate(plans))
    if n_jobs == 1:
        return dict(_import_chunk(indexed))
    chunks = [indexed[k :: 4 * n_jobs] for k in range(4 * n_jobs)]
    with ProcessPoolExecutor(n_jobs, mp_context=multiprocessing.get_context("fork")) as pool:
        parts = list(pool.map(_import_chunk, chunks))
    found = dict(item for part in parts for item in part)
    return {p.name: found[p.name] for p in plans}


def _summary(results: dict[str, World | FloorPlanImportError]) -> str:
    ok = [w for w in results.values() if isinstance(w, World)]
    reasons = collections.Counter(
        e.reason for e in results.values() if isinstance(e, FloorPlanImportError)
    )
    lines = [f"R2V: imported {len(ok)} of {len(results)} plans ({len(ok) / len(results):.1%})"]
    lines += [f"  failed x{n}: {reason}" for reason, n in reasons.most_common()]
    return "\n".join(lines)


@pytest.fixture(scope="module")
def subset(r2v_plans: list[Path]) -> dict[str, World | FloorPlanImportError]:
    """A seeded 100-plan sample of the collection, imported once."""
    n = len(r2v_plans)
    idx = np.random.default_rng(2024).choice(n, size=min(100, n), replace=False)
    return _import_all([r2v_plans[i] for i in sorted(idx)])


def _check_collection(
    results: dict[str, World | FloorPlanImportError],
    data: Path,
    report: Callable[[str], None],
) -> None:
    report(_summary(results))
    ok = {name: w for name, w in results.items() if isinstance(w, World)}
    assert len(ok) >= 0.95 * len(results), _summary(results)
    cover, problems, doorless = [], [], []
    for name, w in ok.items():
        has_doors = any(
            line.split()[4:5] == ["door"] for line in (data / name).read_text().splitlines()
        )
        if not w.openings:
            if has_doors:
                problems.append(f"{name}: no opening although the plan has doors")
            else:
                doorless.append(name)
        floor = _floor_area(w)
        rooms = float(w.floor_polygon.area)
        cover.append(rooms / floor)
        # within 5 %, or within 0.25 m^2 for tiny plans (dropped slivers narrower than 0.25 m)
        if abs(rooms - floor) > max(0.05 * floor, 0.25):
            problems.append(f"{name}: rooms cover {rooms:.2f} of {floor:.2f} m^2")
        if w.room_at(w.home.x, w.home.y).label == "balcony":
            problems.append(f"{name}: home on the balcony")
        if w.footprint_collides(w.home.x, w.home.y):
            problems.append(f"{name}: home inside an obstacle")
    c = np.asarray(cover)
    report(
        f"  rooms / enclosed floor area: median {np.median(c):.4f}, min {c.min():.4f}, "
        f"share within 1 %: {(np.abs(c - 1) <= 0.01).mean():.1%}, within 5 %: "
        f"{(np.abs(c - 1) <= 0.05).mean():.1%}"
    )
    report(f"  plans without any door annotation (imported without openings): {doorless}")
    assert not problems, "\n".join(problems)


def test_collection_subset(
    subset: dict[str, World | FloorPlanImportError],
    r2v_plans: list[Path],
    suite_report: Callable[[str], None],
) -> None:
    _check_collection(
        subset, r2v_plans[0].parent, lambda text: suite_report("[100-plan sample] " + text)
    )


def test_collection_subset_furnished_worlds_validate(
    subset: dict[str, World | FloorPlanImportError],
) -> None:
    worlds = [w for w in subset.values() if isinstance(w, World)][:15]
    n_new = 0
    for i, w in enumerate(worlds):
        f = furnish(w, np.random.default_rng(i))
        validate_world(f, w.name)
        n_new += len(f.furniture) - len(w.furniture)
    assert n_new >= len(worlds)  # beds, sofas, tables ... on average more than one per plan


def test_collection_determinism(r2v_plans: list[Path]) -> None:
    for p in r2v_plans[:3]:
        a = furnish(import_r2v(p, seed=7), np.random.default_rng(7))
        b = furnish(import_r2v(p, seed=7), np.random.default_rng(7))
        assert a == b


def test_collection_yaml_round_trips_exactly(
    subset: dict[str, World | FloorPlanImportError], r2v_plans: list[Path], tmp_path: Path
) -> None:
    """Real plans, bare and furnished, reload as the same World (every field, full precision).

    The furnished worlds hold rotated furniture whose coordinates are not round numbers; the
    file keeps them exactly.
    """
    names = [name for name, w in subset.items() if isinstance(w, World)][:12]
    by_name = {p.name: p for p in r2v_plans}
    for i, name in enumerate(names):
        bare = subset[name]
        furnished = import_r2v_furnished(by_name[name], seed=i)
        for tag, w in (("bare", bare), ("furnished", furnished)):
            out = tmp_path / f"{tag}-{name}.yaml"
            save_world(w, out)
            assert load_world(out) == w, f"{name} ({tag})"
    assert len(names) == 12


@pytest.mark.slow
def test_whole_collection(r2v_plans: list[Path], suite_report: Callable[[str], None]) -> None:
    _check_collection(
        _import_all(r2v_plans, n_jobs=2),
        r2v_plans[0].parent,
        lambda text: suite_report("[whole collection] " + text),
    )


def test_exterior_door_of_a_bedroom_is_a_window(tmp_path: Path) -> None:
    # a door segment in a gap of the bedroom's outer wall (x = 0, y_px 100..140) is glazing
    text = SYNTHETIC.replace("0\t0\t0\t300\twall\t1\t1\n", "0\t0\t0\t100\twall\t1\t1\n")
    text += "0\t140\t0\t300\twall\t1\t1\n0\t100\t0\t140\tdoor\t1\t1\n"
    p = tmp_path / "glazed.txt"
    p.write_text(text)
    w = import_r2v(p)
    assert len(w.openings) == 3  # the three doors of SYNTHETIC, not the glazed one
    glazed = [win for win in w.windows if win.start[0] == 0.0 and win.end[0] == 0.0]
    assert plan_scale_m_per_px(p) == pytest.approx(0.02)
    assert any(abs(abs(win.end[1] - win.start[1]) - 0.8) < 1e-6 for win in glazed)
    # the robot cannot leave the flat there: the gap is walled below the sill
    gap = LineString([(0.0, 3.2), (0.0, 4.0)])
    assert w.obstacle_union().buffer(1e-6).contains(gap)
    bedroom = next(r for r in w.rooms if r.label == "bedroom")
    assert bedroom.shape.area == pytest.approx(23.0, abs=1e-3)


def test_a_flat_without_windows_is_lit_by_its_lamps_by_day(tmp_path: Path) -> None:
    """No room of the plan gets windows (no living room or bedroom): the lamps light it by day
    as well as by night, and its lighting style is interior."""
    text = SYNTHETIC.replace("bedroom", "bathroom").replace("living_room", "bathroom")
    p = tmp_path / "dark.txt"
    p.write_text(text)
    w = import_r2v(p)
    assert not w.windows
    lamps = [light for light in w.lights if light.kind == "lamp"]
    assert lamps and all(set(light.sets) == {"day", "night"} for light in lamps)
    assert w.lighting == "interior"


def test_lamps_of_a_flat_with_windows_are_night_lamps(synthetic: Path) -> None:
    w = import_r2v(synthetic)
    assert w.windows
    assert all(light.sets == ("night",) for light in w.lights if light.kind == "lamp")
