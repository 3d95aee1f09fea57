"""Tests of the ipa occupancy-map importer (synthetic maps and the 12 shared maps)."""

from __future__ import annotations

import multiprocessing
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import cv2
import numpy as np
import pytest

from floorbot.errors import FloorPlanImportError
from floorbot.world.io import load_world, save_world, validate_world
from floorbot.world.ipa import IpaParams, import_ipa, read_gray_png, wall_rectangles
from floorbot.world.model import World

RES = 0.05


def _obstacle_mask(world: World, shape: tuple[int, int]) -> np.ndarray:
    """Rasterise the robot-height obstacle footprints (axis-aligned boxes) back to pixels."""
    h_px = shape[0]
    mask = np.zeros(shape, bool)
    for o in world.obstacles():
        x0, y0, x1, y1 = o.polygon.bounds
        assert o.polygon.area == pytest.approx((x1 - x0) * (y1 - y0), rel=1e-6)  # axis-aligned
        c0, c1 = round(x0 / RES + 0.5), round(x1 / RES - 0.5)
        r0, r1 = round(h_px - 1 - (y1 / RES - 0.5)), round(h_px - 1 - (y0 / RES + 0.5))
        mask[r0 : r1 + 1, c0 : c1 + 1] = True
    return mask


def _gt_regions(gt: np.ndarray) -> list[int]:
    _n, _, stats, _ = cv2.connectedComponentsWithStats((gt > 250).astype(np.uint8), connectivity=4)
    return sorted(int(a) for a in stats[1:, 4] if a > 100)


def _write_map(folder: Path, name: str, occ: np.ndarray, gt: np.ndarray) -> Path:
    base = folder / f"{name}.png"
    cv2.imwrite(str(base), occ)
    cv2.imwrite(str(folder / f"{name}_gt_segmentation.png"), gt)
    cv2.imwrite(str(folder / f"{name}_furnitures.png"), occ)
    return base


@pytest.fixture
def two_rooms(tmp_path: Path) -> Path:
    """60 x 100 px: two rooms split by a wall with a 20 px doorway, a door line drawn across."""
    occ = np.full((60, 100), 255, np.uint8)
    occ[:3, :] = occ[-3:, :] = 0
    occ[:, :3] = occ[:, -3:] = 0
    occ[:, 49:52] = 0
    occ[20:40, 49:52] = 255  # the doorway
    occ[5:8, 10:14] = 100  # a small occupied box in the left room (a hole in the room)
    gt = occ.copy()
    gt[20:40, 50] = 0  # the door line
    return _write_map(tmp_path, "two", occ, gt)


def test_synthetic_map(two_rooms: Path) -> None:
    w = import_ipa(two_rooms)
    assert len(w.rooms) == 2
    occ = read_gray_png(two_rooms)
    np.testing.assert_array_equal(_obstacle_mask(w, occ.shape), occ < 250)
    areas = sorted(round(r.shape.area / RES**2) for r in w.rooms)
    gt = read_gray_png(two_rooms.parent / "two_gt_segmentation.png")
    assert areas == _gt_regions(gt)
    assert len(w.openings) == 1
    door = w.openings[0]
    assert door.kind == "door" and door.width_m == pytest.approx(20 * RES)
    assert door.center[0] == pytest.approx(50 * RES)
    # y points up: image row 30 (centre of the doorway) is y = (H - 1 - 30) * res
    assert door.center[1] == pytest.approx((59 - 29.5) * RES)
    validate_world(w)
    assert w.lights and all(light.kind == "lamp" for light in w.lights)
    assert all(w.room_at(light.position[0], light.position[1]) for light in w.lights)


def test_wall_rectangles_cover_mask_exactly() -> None:
    rng = np.random.default_rng(0)
    mask = rng.random((40, 50)) < 0.3
    rects = wall_rectangles(mask, 4)
    cover = np.zeros(mask.shape, int)
    for r0, r1, c0, c1 in rects:
        assert min(r1 - r0, c1 - c0) + 1 <= 4
        cover[r0 : r1 + 1, c0 : c1 + 1] += 1
    np.testing.assert_array_equal(cover, mask.astype(int))
    big = np.ones((100, 100), bool)
    assert all(min(r1 - r0, c1 - c0) + 1 <= 40 for r0, r1, c0, c1 in wall_rectangles(big, 40))


def test_image_mode_errors(tmp_path: Path, two_rooms: Path) -> None:
    occ = read_gray_png(two_rooms)
    colour = np.stack([occ, occ, occ], axis=-1)
    colour[10, 10] = (0, 0, 255)
    p = tmp_path / "colour.png"
    cv2.imwrite(str(p), colour)
    with pytest.raises(FloorPlanImportError, match="BGR colour"):
        read_gray_png(p)
    p16 = tmp_path / "deep.png"
    cv2.imwrite(str(p16), occ.astype(np.uint16) * 257)
    with pytest.raises(FloorPlanImportError, match="16-bit"):
        import_ipa(p16)
    # gray stored as three equal channels is accepted
    cv2.imwrite(str(p), np.stack([occ, occ, occ], axis=-1))
    np.testing.assert_array_equal(read_gray_png(p), occ)
    junk = tmp_path / "junk.png"
    junk.write_bytes(b"not a png at all")
    with pytest.raises(FloorPlanImportError, match="cannot read"):
        import_ipa(junk)


def test_missing_and_broken_inputs(tmp_path: Path, two_rooms: Path) -> None:
    with pytest.raises(FloorPlanImportError, match="does not exist"):
        import_ipa(tmp_path / "nothing.png")
    (tmp_path / "two_furnitures.png").unlink()
    import_ipa(two_rooms)  # the base variant does not need it
    with pytest.raises(FloorPlanImportError, match="companion") as exc:
        import_ipa(two_rooms, furnished=True)
    assert "two_furnitures.png" in str(exc.value)
    free = np.full((30, 30), 255, np.uint8)
    with pytest.raises(FloorPlanImportError, match="no occupied pixels"):
        import_ipa(_write_map(tmp_path, "free", free, free))
    occ = read_gray_png(two_rooms)
    with pytest.raises(FloorPlanImportError, match="no white region"):
        import_ipa(_write_map(tmp_path, "dark", occ, np.zeros_like(occ)))
    with pytest.raises(FloorPlanImportError, match="px, base map is"):
        import_ipa(_write_map(tmp_path, "size", occ, occ[:, :50].copy()))


def test_yaml_round_trip(two_rooms: Path, tmp_path: Path) -> None:
    for furnished in (False, True):
        w = import_ipa(two_rooms, seed=2, furnished=furnished)
        save_world(w, tmp_path / "w.yaml")
        assert load_world(tmp_path / "w.yaml") == w


def test_determinism(two_rooms: Path) -> None:
    assert import_ipa(two_rooms, seed=4) == import_ipa(two_rooms, seed=4)
    contrasts = {import_ipa(two_rooms, seed=s).passage_contrast for s in range(8)}
    assert len(contrasts) > 1


# ---------------------------------------------------------------------- the shared maps
@pytest.fixture(scope="module")
def imported(ipa_maps: list[Path]) -> dict[tuple[str, bool], World]:
    return {(p.stem, f): import_ipa(p, furnished=f) for p in ipa_maps for f in (False, True)}


@pytest.mark.parametrize("furnished", [False, True])
def test_shared_maps(
    imported: dict[tuple[str, bool], World], ipa_maps: list[Path], furnished: bool
) -> None:
    params = IpaParams()
    worst = 0.0
    data = ipa_maps[0].parent
    for p in ipa_maps:
        w = imported[(p.stem, furnished)]
        gt = read_gray_png(data / f"{p.stem}_gt_segmentation.png")
        regions = _gt_regions(gt)
        areas = sorted(r.shape.area / RES**2 for r in w.rooms)
        assert len(areas) == len(regions), p.stem
        for a, b in zip(areas, regions, strict=True):
            worst = max(worst, abs(a - b) / b)
            assert a == pytest.approx(b, rel=0.02), p.stem
        source = read_gray_png(data / (f"{p.stem}_furnitures.png" if furnished else p.name))
        occupied = source < params.free_min_value
        mask = _obstacle_mask(w, source.shape)
        # every free pixel stays free, every occupied pixel next to free space is an obstacle
        assert not (mask & ~occupied).any(), p.stem
        band = cv2.dilate((~occupied).astype(np.uint8), np.ones((21, 21), np.uint8)) > 0
        np.testing.assert_array_equal(mask, occupied & band)
        assert not w.footprint_collides(w.home.x, w.home.y)
        assert w.room_at(w.home.x, w.home.y) is not None
    print(f"ipa ({'furnished' if furnished else 'base'}): worst room area error {worst:.4%}")


def test_shared_maps_have_doors(imported: dict[tuple[str, bool], World]) -> None:
    counts = {stem: len(w.openings) for (stem, f), w in imported.items() if not f}
    print("ipa doors per map:", counts)
    assert sum(c > 0 for c in counts.values()) >= 10
    for w in imported.values():
        for o in w.openings:
            assert o.width_m >= 0.5
            assert (o.kind == "passage") == (o.width_m > IpaParams().passage_min_width_m)


#: Two of the smaller maps for the default run (saving and loading all 24 worlds takes ~50 s).
ROUND_TRIP_MAPS = ("Freiburg52_scan", "lab_b_scan")


def _reloads_equal(w: World, out: Path) -> bool:
    save_world(w, out)
    return load_world(out) == w


def _round_trips(worlds: dict[tuple[str, bool], World], tmp_path: Path, n_jobs: int = 1) -> None:
    """Each world saved and reloaded (``n_jobs`` > 1: in forked processes) equals itself."""
    keys = list(worlds)
    args = [worlds[k] for k in keys], [tmp_path / f"{k[0]}-{k[1]}.yaml" for k in keys]
    if n_jobs == 1:
        equal = list(map(_reloads_equal, *args))
    else:
        # fork: the workers inherit this test module (joblib's loky workers cannot import it)
        with ProcessPoolExecutor(n_jobs, mp_context=multiprocessing.get_context("fork")) as pool:
            equal = list(pool.map(_reloads_equal, *args))
    assert [k for k, ok in zip(keys, equal, strict=True) if not ok] == []


def test_shared_maps_yaml_round_trip_exactly(
    imported: dict[tuple[str, bool], World], tmp_path: Path
) -> None:
    """Real ipa worlds (bare and furnished) reload as the same World, every field exactly."""
    chosen = {k: w for k, w in imported.items() if k[0] in ROUND_TRIP_MAPS}
    assert len(chosen) == 4
    _round_trips(chosen, tmp_path)


@pytest.mark.slow
def test_all_shared_maps_yaml_round_trip_exactly(
    imported: dict[tuple[str, bool], World], tmp_path: Path
) -> None:
    """All 24 ipa worlds."""
    assert len(imported) == 24
    _round_trips(imported, tmp_path, n_jobs=2)
