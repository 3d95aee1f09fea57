"""The maps of Chapter 5's experiments (floorbot.experiments.rooms_maps): the sets, a resumed
sweep, bad input."""

from __future__ import annotations

import json
import math

import pytest

from floorbot.cli.main import main
from floorbot.errors import InputError
from floorbot.experiments.rooms_maps import (
    MAP_SETS,
    SIM6_MAPS,
    START_MAPS,
    TABLE_5_8_MAPS,
    UNSEEN_MAPS,
    RoomMapSpec,
    make_room_maps,
)
from floorbot.geometry import Pose2D
from floorbot.paths import shared_path
from floorbot.world.io import load_world, save_world
from floorbot.world.resolve import resolve_world

from .test_cleaning import small_flat


def test_the_sets_have_table_5_8s_composition_and_existing_plans():
    envs: dict[str, int] = {}
    for m in TABLE_5_8_MAPS:
        envs[m.world] = envs.get(m.world, 0) + 1
    assert len(TABLE_5_8_MAPS) == 31 and len(envs) == 8
    assert sorted(envs.values()) == [3, 3, 3, 3, 3, 3, 5, 8]
    assert len(UNSEEN_MAPS) == 10 and not {m.world for m in UNSEEN_MAPS} & set(envs)
    names = [m.name for m in MAP_SETS["all"]]
    assert len(set(names)) == len(names) == 51
    # Section 5.3.4: Sim1-Sim5 from another start (one environment each, to leave out), Sim6
    assert [m.world for m in START_MAPS] == [f"sim{k}" for k in range(1, 6)]
    assert {m.world for m in START_MAPS} <= set(envs) and "sim6" not in envs
    assert [(m.world, m.seed) for m in SIM6_MAPS] == [("sim6", s) for s in range(5)]
    for m in START_MAPS:
        world = m.make_world()
        x, y, heading = m.start
        assert world.home == Pose2D(x, y, math.radians(heading)) != resolve_world(m.world).home
        assert not world.footprint_collides(x, y)  # the body fits at the start
    r2v = shared_path("data", "floorplans", "r2v")
    for m in MAP_SETS["all"]:
        if m.world.endswith(".txt"):
            assert (r2v / m.world).is_file(), m.world
            assert m.world_spec() == str(r2v / m.world)
        else:
            assert m.world_spec() == m.world
    # the stand-ins have Table 5.8's passageway contrast and lighting; the unseen flats the draws
    table58 = {
        "real1": ("low", "exterior"),
        "real2": ("low", "exterior"),
        "real3": ("high", "exterior"),
    }
    for m in TABLE_5_8_MAPS:
        expected = table58.get(m.name.split("-")[0], (None, None))
        assert (m.passage_contrast, m.lighting) == expected, m.name
    assert all(m.passage_contrast is None and m.lighting is None for m in UNSEEN_MAPS)
    real2 = next(m for m in TABLE_5_8_MAPS if m.name == "real2-072d-s2")
    plain = resolve_world(real2.world_spec(), seed=2)
    assert plain.passage_contrast == "low"  # this seed draws low; s0 draws medium
    made = real2.make_world()
    assert (made.passage_contrast, made.lighting) == ("low", "exterior")
    assert made.walls == plain.walls and made.furniture == plain.furniture
    assert made.openings == plain.openings and made.lights == plain.lights
    s0 = next(m for m in TABLE_5_8_MAPS if m.name == "real2-072d-s0")
    assert resolve_world(s0.world_spec(), seed=0).passage_contrast == "medium"
    assert s0.make_world().passage_contrast == "low"


def test_maps_are_made_with_node_images_and_kept_when_finished(tmp_path):
    world = tmp_path / "small_flat.yaml"
    save_world(small_flat(), world)
    maps = [RoomMapSpec("flat-s0", str(world), 0), RoomMapSpec("flat-s1", str(world), 1)]
    low = RoomMapSpec("flat-low", str(world), 0, passage_contrast="low", lighting="exterior")
    turned = RoomMapSpec("flat-turned", str(world), 0, start=(0.8, 0.6, 90.0))
    records = make_room_maps(tmp_path / "maps", [*maps, low, turned], max_minutes=0.3)
    assert [r["made"] for r in records] == [True, True, True, True]
    # the start pose reaches the run: it starts (and ends) there
    start = json.loads((tmp_path / "maps" / "flat-turned" / "summary.json").read_text())["start"]
    assert start == [0.8, 0.6, round(math.pi / 2, 6)]
    # the contrast reaches the run's world file; it changes the renders, not the run
    made = load_world(tmp_path / "maps" / "flat-low" / "world.yaml")
    assert (made.passage_contrast, made.lighting) == ("low", "exterior")
    assert small_flat().passage_contrast != "low"
    a, b = (
        json.loads((tmp_path / "maps" / n / "summary.json").read_text())
        for n in ("flat-s0", "flat-low")
    )
    assert (a["nodes"], a["path_length_m"], a["coverage"]) == (
        b["nodes"],
        b["path_length_m"],
        b["coverage"],
    )
    records = records[:2]
    for r in records:
        summary = json.loads((tmp_path / "maps" / r["name"] / "summary.json").read_text())
        assert summary["node_images"]["nodes"] == summary["nodes"] == r["nodes"] > 0
        assert r["failure"]["reason"] == "time_limit"  # cut short: not a crash
    # a resumed sweep keeps both; --redo runs one again
    assert [r["made"] for r in make_room_maps(tmp_path / "maps", maps)] == [False, False]
    again = make_room_maps(tmp_path / "maps", maps[:1], redo=True, max_minutes=0.3)
    assert again[0]["made"] and again[0]["nodes"] == records[0]["nodes"]


def test_bad_input_is_an_input_error(tmp_path, capsys):
    twice = [RoomMapSpec("a", "sim1", 0), RoomMapSpec("a", "sim2", 0)]
    with pytest.raises(InputError, match="unique"):
        make_room_maps(tmp_path, twice)
    with pytest.raises(InputError, match="--workers"):
        make_room_maps(tmp_path, twice[:1], workers=0)
    with pytest.raises(InputError, match="passage_contrast"):
        RoomMapSpec("a", "sim1", 0, passage_contrast="dim")
    with pytest.raises(InputError, match="lighting"):
        RoomMapSpec("a", "sim1", 0, lighting="dark")
    for start in ((1.0, 2.0), (1.0, float("nan"), 0.0)):
        with pytest.raises(InputError, match="start"):
            RoomMapSpec("a", "sim1", 0, start=start)
    assert main(["rooms", "maps", "--out", str(tmp_path), "--only", "sim9-s0"]) == 2
    assert "no map 'sim9-s0'" in capsys.readouterr().err
    assert main(["rooms", "experiment", "--maps", str(tmp_path), "--out", str(tmp_path / "x")]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "51 maps missing" in err and "rooms maps" in err
