"""Tests of floorbot.cli.db: the ``db build`` options follow the posedb module."""

from __future__ import annotations

import pytest

from floorbot.cli.main import build_parser, main
from floorbot.experiments.posedb import DEFAULT_ROOMS, ROOM_WORLDS


def test_rooms_option_defaults_to_the_databases_rooms():
    parser = build_parser()
    assert parser.parse_args(["db", "build"]).rooms == DEFAULT_ROOMS
    for rooms in ROOM_WORLDS:
        assert parser.parse_args(["db", "build", "--rooms", rooms]).rooms == rooms


def test_unknown_rooms_are_refused(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["db", "build", "--rooms", "huge"])
    assert exc.value.code == 2
    assert "invalid choice: 'huge'" in capsys.readouterr().err
