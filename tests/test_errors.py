"""Tests of floorbot.errors: the typed exceptions survive pickling (joblib workers)."""

from __future__ import annotations

import pickle

import pytest
from joblib import Parallel, delayed

from floorbot.errors import (
    FloorPlanImportError,
    ImageFormatError,
    InputError,
    InvalidPoseError,
    WorldFormatError,
)


@pytest.mark.parametrize(
    "cls", [InputError, WorldFormatError, FloorPlanImportError, InvalidPoseError, ImageFormatError]
)
@pytest.mark.parametrize("field", [None, "home"])
def test_input_errors_pickle_with_their_fields(cls: type[InputError], field: str | None) -> None:
    e = cls("w.yaml", "puts the robot inside an obstacle", field)
    back = pickle.loads(pickle.dumps(e))
    assert type(back) is cls
    assert (back.source, back.reason, back.field) == ("w.yaml", e.reason, field)
    assert str(back) == str(e)


def _raise_world_error(i: int) -> int:
    if i == 1:
        raise WorldFormatError("w.yaml", "home pose puts the robot inside an obstacle", "home")
    return i


def test_an_error_in_a_joblib_worker_reaches_the_caller_as_itself() -> None:
    with pytest.raises(WorldFormatError, match=r"w\.yaml: home: home pose"):
        Parallel(n_jobs=2)(delayed(_raise_world_error)(i) for i in range(2))
