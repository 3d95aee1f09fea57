"""BorderClassifier: scikit-learn estimator invariants and behaviour (Section 5.2.3)."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from sklearn.base import clone
from sklearn.model_selection import GroupKFold, cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer

from floorbot.errors import InputError
from floorbot.rooms import FEATURE_SETS, BorderClassifier
from floorbot.rooms.classifier import rbf_decision_function

NAMES = FEATURE_SETS["no-camera"]


def _data(synthetic_maps):
    X = np.concatenate([lm.features.table(NAMES) for lm in synthetic_maps])
    y = np.concatenate([lm.border for lm in synthetic_maps])
    groups = np.concatenate([np.full(len(lm.border), k) for k, lm in enumerate(synthetic_maps)])
    return X, y, groups


def test_defaults_are_the_dissertations() -> None:
    p = BorderClassifier().get_params()
    assert (p["C"], p["gamma"], p["border_weight"], p["rho"]) == (2**-3, 2**-3, 40.0, 60.0)


def test_estimator_invariants(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    clf = BorderClassifier(features=NAMES, random_state=0)
    assert clf.fit(X, y) is clf
    twin = clone(clf)
    assert not hasattr(twin, "pipeline_") and twin.get_params() == clf.get_params()
    round_trip = pickle.loads(pickle.dumps(clf))
    np.testing.assert_array_equal(round_trip.predict(X), clf.predict(X))
    np.testing.assert_array_equal(twin.fit(X, y).decision_function(X), clf.decision_function(X))


def test_finds_the_door_edges(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    pred = BorderClassifier(features=NAMES).fit(X, y).predict(X)
    assert pred[y == 1].mean() > 0.9  # recall on the border class (w = 40 favours it)
    assert pred[y == 0].mean() < 0.05


def test_cross_validation_and_pipelines(synthetic_maps) -> None:
    X, y, groups = _data(synthetic_maps)
    scores = cross_val_score(
        BorderClassifier(features=NAMES),
        X,
        y,
        groups=groups,
        cv=GroupKFold(4),
        scoring="balanced_accuracy",
    )
    assert scores.shape == (4,) and scores.min() > 0.8
    pipe = make_pipeline(FunctionTransformer(), BorderClassifier(features=NAMES)).fit(X, y)
    assert pipe.predict(X).shape == y.shape


def test_edge_weights_divide_borders_by_rho(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    clf = BorderClassifier(features=NAMES, rho=10.0).fit(X, y)
    base = np.ones(len(y))
    w = clf.edge_weights(X, base)
    np.testing.assert_allclose(w[clf.predict(X) == 1], 0.1)
    np.testing.assert_allclose(w[clf.predict(X) == 0], 1.0)


def test_bad_input(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    with pytest.raises(InputError, match="both classes"):
        BorderClassifier(features=NAMES).fit(X, np.zeros_like(y))
    with pytest.raises(InputError, match="columns"):
        BorderClassifier().fit(X, y)  # 2 columns, 5 feature names
    with pytest.raises(InputError, match="rho"):
        BorderClassifier(features=NAMES, rho=0.0).fit(X, y)
    with pytest.raises(ValueError):
        BorderClassifier(features=NAMES).fit(X, y).predict(np.full_like(X, np.nan))


def test_rbf_decision_function_is_the_formula_across_blocks() -> None:
    rng = np.random.default_rng(4)
    X, sv = rng.normal(size=(11, 3)), rng.normal(size=(7, 3))
    coef, b, gamma = rng.normal(size=7), 0.3, 0.7
    d2 = ((X[:, None, :] - sv[None, :, :]) ** 2).sum(axis=2)
    expected = np.exp(-gamma * d2) @ coef + b
    for block in (1, 4, 11, 100):
        np.testing.assert_allclose(
            rbf_decision_function(X, sv, coef, b, gamma, block=block), expected, rtol=1e-12
        )


def test_predictions_are_libsvms(synthetic_maps) -> None:
    """The blocked decision function gives libsvm's values to rounding and libsvm's classes, on
    the training edges and on edges far from them."""
    X, y, _ = _data(synthetic_maps)
    clf = BorderClassifier(features=NAMES).fit(X, y)
    rng = np.random.default_rng(5)
    probe = np.concatenate([X, X[rng.integers(0, len(X), 500)] * rng.uniform(0.5, 2.0, (500, 1))])
    libsvm = clf.pipeline_.decision_function(probe)
    np.testing.assert_allclose(clf.decision_function(probe), libsvm, rtol=1e-9, atol=1e-9)
    np.testing.assert_array_equal(clf.predict(probe), clf.pipeline_.predict(probe))
    assert 0 < clf.predict(probe).sum() < len(probe)
