"""Model files: round trip, schema version, foreign files."""

from __future__ import annotations

import joblib
import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.rooms import (
    FEATURE_NAMES,
    FEATURE_SETS,
    MODEL_FORMAT,
    BorderClassifier,
    NodeCountRoomCount,
    RoomModel,
    impurity,
    load_default_model,
    load_model,
    save_model,
    segment_features,
)
from floorbot.rooms import model as model_module

NAMES = FEATURE_SETS["no-camera"]


def test_round_trip(synthetic_maps, tmp_path) -> None:
    lm = synthetic_maps[0]
    X = lm.features.table(NAMES)
    clf = BorderClassifier(features=NAMES, rho=50.0).fit(X, lm.border)
    rc = NodeCountRoomCount().fit([500, 900, 1500], [2, 3, 5])
    save_model(RoomModel(clf, room_count=rc, trained_on=("a", "b")), tmp_path / "m.joblib")
    back = load_model(tmp_path / "m.joblib")
    assert back.classifier.get_params() == clf.get_params()
    np.testing.assert_array_equal(back.classifier.predict(X), clf.predict(X))
    assert back.trained_on == ("a", "b") and back.room_count is not None


def test_bad_files(tmp_path) -> None:
    with pytest.raises(InputError, match="no such model file"):
        load_model(tmp_path / "missing.joblib")
    (tmp_path / "junk").write_bytes(b"not a pickle")
    with pytest.raises(InputError, match="not a floorbot rooms model"):
        load_model(tmp_path / "junk")
    joblib.dump({"format": MODEL_FORMAT, "schema_version": 99}, tmp_path / "future")
    with pytest.raises(InputError, match="schema version 99"):
        load_model(tmp_path / "future")
    joblib.dump(
        {"format": MODEL_FORMAT, "schema_version": 1, "classifier": BorderClassifier()},
        tmp_path / "unfitted",
    )
    with pytest.raises(InputError, match="no fitted"):
        load_model(tmp_path / "unfitted")


def test_shipped_default_model_segments_a_map(rendered_map) -> None:
    model = load_default_model()
    clf = model.classifier
    assert (clf.C, clf.gamma, clf.border_weight, clf.rho) == (2.0**-3, 2.0**-3, 40.0, 60.0)
    assert clf.features == FEATURE_NAMES and model.room_count is not None
    # the 31 training maps of docs/rooms.md (Table 5.8), Sim1 and Sim2 seed 2 among them
    assert len(model.trained_on) == 31
    assert {"sim1-s2", "sim2-s2"} <= set(model.trained_on)
    # the three-room synthetic map, images only at the door edges' nodes and 24 others
    seg = segment_features(rendered_map.features, 3, clf)
    assert len(np.unique(seg.labels)) == 3
    assert impurity(seg.labels, rendered_map.rooms) < 0.05
    complete = rendered_map.features.complete_rows(FEATURE_NAMES)
    assert not seg.predicted_border[~complete].any()  # incomplete edges keep 1 / l
    found = seg.predicted_border[complete & (rendered_map.border == 1)]
    assert found.mean() >= 0.5, f"{int(found.sum())} of {len(found)} door edges found"


def test_missing_default_model_is_one_clear_error(tmp_path, monkeypatch) -> None:
    monkeypatch.setattr(model_module, "DEFAULT_MODEL_PATH", tmp_path / "none.joblib")
    with pytest.raises(InputError, match="no default model"):
        model_module.load_default_model()
