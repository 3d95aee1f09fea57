"""Model files: a trained border classifier with its feature parameters and a schema version.

A model file is a joblib pickle of a dict ``{"format": MODEL_FORMAT, "schema_version": ...,
"floorbot_version": ..., "classifier": BorderClassifier, "feature_params": FeatureParams,
"room_count": NodeCountRoomCount | None, "trained_on": [...]}``, written atomically.
:func:`load_model` checks the format and version and turns anything else into one
:class:`~floorbot.errors.InputError` line.
"""

from __future__ import annotations

import io
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import joblib

from floorbot import __version__
from floorbot.atomic import atomic_write_bytes
from floorbot.errors import InputError
from floorbot.rooms.classifier import BorderClassifier
from floorbot.rooms.clustering import NodeCountRoomCount
from floorbot.rooms.params import FeatureParams

MODEL_FORMAT = "floorbot-rooms-model"
#: The default model shipped as package data: Table 5.5's parameters (C = gamma = 2^-3, w = 40,
#: rho = 60) trained on all training maps (``docs/rooms.md``, "Default model", says how it was
#: built and how to rebuild it).
DEFAULT_MODEL_PATH = Path(__file__).resolve().parent / "data" / "default-model.joblib"
#: Bump when the pickled contents change shape; older files are refused with a clear message.
MODEL_SCHEMA_VERSION = 1


@dataclass(frozen=True)
class RoomModel:
    """A trained room-segmentation model.

    Attributes
    ----------
    classifier : BorderClassifier
        Fitted.
    feature_params : FeatureParams
        The feature parameters the classifier was trained with.
    room_count : NodeCountRoomCount or None
        Fitted m̃_1 estimator, if trained.
    trained_on : list of str
        Names of the training maps.
    """

    classifier: BorderClassifier
    feature_params: FeatureParams = field(default_factory=FeatureParams)
    room_count: NodeCountRoomCount | None = None
    trained_on: tuple[str, ...] = ()


def save_model(model: RoomModel, path: str | Path) -> None:
    """Write ``model`` to ``path`` atomically."""
    payload: dict[str, Any] = {
        "format": MODEL_FORMAT,
        "schema_version": MODEL_SCHEMA_VERSION,
        "floorbot_version": __version__,
        "classifier": model.classifier,
        "feature_params": model.feature_params,
        "room_count": model.room_count,
        "trained_on": list(model.trained_on),
    }
    buf = io.BytesIO()
    joblib.dump(payload, buf)
    atomic_write_bytes(Path(path), buf.getvalue())


def load_default_model() -> RoomModel:
    """The shipped default model (:data:`DEFAULT_MODEL_PATH`).

    Raises
    ------
    InputError
        The package holds no default model (e.g. removed from an installation).
    """
    if not DEFAULT_MODEL_PATH.is_file():
        raise InputError(
            str(DEFAULT_MODEL_PATH),
            "no default model in this installation; pass --model FILE (floorbot rooms train)",
        )
    return load_model(DEFAULT_MODEL_PATH)


def load_model(path: str | Path) -> RoomModel:
    """Read a model file written by :func:`save_model`.

    Raises
    ------
    InputError
        Missing, unreadable or foreign file, or another schema version.
    """
    path = Path(path)
    try:
        payload = joblib.load(path)
    except FileNotFoundError:
        raise InputError(str(path), "no such model file") from None
    except Exception as exc:  # a pickle can fail in many ways; all mean "not a model file"
        raise InputError(str(path), f"not a floorbot rooms model ({type(exc).__name__})") from None
    if not isinstance(payload, dict) or payload.get("format") != MODEL_FORMAT:
        raise InputError(str(path), "not a floorbot rooms model")
    version = payload.get("schema_version")
    if version != MODEL_SCHEMA_VERSION:
        raise InputError(
            str(path),
            f"model schema version {version}, this floorbot reads {MODEL_SCHEMA_VERSION}; "
            "retrain it with 'floorbot rooms train'",
            "schema_version",
        )
    clf = payload.get("classifier")
    if not isinstance(clf, BorderClassifier) or not hasattr(clf, "pipeline_"):
        raise InputError(str(path), "the model holds no fitted BorderClassifier", "classifier")
    return RoomModel(
        classifier=clf,
        feature_params=payload.get("feature_params") or FeatureParams(),
        room_count=payload.get("room_count"),
        trained_on=tuple(payload.get("trained_on", ())),
    )
