"""BorderClassifier: scikit-learn estimator invariants and behaviour (Section 5.2.3)."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
from sklearn.base import clone
from sklearn.model_selection import GroupKFold, cross_val_score
from sklearn.pipeline import make_pipeline
from sklearn.preprocessing import FunctionTransformer, StandardScaler
from sklearn.svm import SVC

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


def test_platt_weights_follow_the_border_probability(synthetic_maps) -> None:
    """The Outlook's weighting (Section 5.6): factor 1 + (1/rho - 1) p_b with p_b Platt's
    sigmoid of the decision value, calibrated on folds grouped by map."""
    X, y, groups = _data(synthetic_maps)
    clf = BorderClassifier(
        features=NAMES, rho=10.0, edge_weighting="platt", calibration_folds=4
    ).fit(X, y, groups)
    a, b = clf.sigmoid_
    assert a < 0  # a larger decision value is a likelier border
    p = clf.predict_proba(X)
    assert p.shape == (len(y), 2)
    np.testing.assert_allclose(p.sum(axis=1), 1.0)
    f = clf.decision_function(X)
    np.testing.assert_allclose(p[:, 1], 1.0 / (1.0 + np.exp(a * f + b)))
    assert p[y == 1, 1].mean() > 5 * p[y == 0, 1].mean()
    factors = clf.weight_factors(X)
    np.testing.assert_allclose(factors, 1.0 - 0.9 * p[:, 1])
    border, once = clf.classify(X)
    np.testing.assert_array_equal(border, clf.predict(X) == 1)
    np.testing.assert_array_equal(once, factors)
    assert factors.min() >= 0.1 and factors.max() <= 1.0
    np.testing.assert_allclose(clf.edge_weights(X, np.full(len(y), 2.0)), 2.0 * factors)
    # the SVC used for prediction is the one trained on all edges: the binary classifier's
    binary = BorderClassifier(features=NAMES, rho=10.0).fit(X, y)
    np.testing.assert_allclose(f, binary.decision_function(X), rtol=1e-9, atol=1e-9)
    twin = pickle.loads(pickle.dumps(clf))
    np.testing.assert_array_equal(twin.weight_factors(X), factors)
    # without groups: stratified, shuffled folds, the same with the same random_state
    s1 = BorderClassifier(features=NAMES, edge_weighting="platt", random_state=3).fit(X, y)
    s2 = BorderClassifier(features=NAMES, edge_weighting="platt", random_state=3).fit(X, y)
    assert s1.sigmoid_ == s2.sigmoid_


def test_platt_bad_input(synthetic_maps) -> None:
    X, y, groups = _data(synthetic_maps)
    with pytest.raises(InputError, match="edge_weighting"):
        BorderClassifier(features=NAMES, edge_weighting="soft").fit(X, y)
    with pytest.raises(InputError, match="calibration_folds"):
        BorderClassifier(features=NAMES, edge_weighting="platt", calibration_folds=1).fit(X, y)
    with pytest.raises(InputError, match="groups"):
        BorderClassifier(features=NAMES, edge_weighting="platt").fit(X, y, groups[:-1])
    with pytest.raises(InputError, match="groups"):
        BorderClassifier(features=NAMES, edge_weighting="platt").fit(X, y, np.zeros_like(groups))
    with pytest.raises(InputError, match="sigmoid"):
        BorderClassifier(features=NAMES).fit(X, y).predict_proba(X)


def test_classifiers_pickled_before_edge_weighting_load_as_binary(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    clf = BorderClassifier(features=NAMES).fit(X, y)
    state = clf.__getstate__()
    for key in ("edge_weighting", "calibration_folds", "sigmoid_"):
        del state[key]
    old = BorderClassifier.__new__(BorderClassifier)
    old.__setstate__(state)
    assert old.get_params()["edge_weighting"] == "binary" and old.sigmoid_ is None
    np.testing.assert_array_equal(
        old.edge_weights(X, np.ones(len(y))), clf.edge_weights(X, np.ones(len(y)))
    )


def test_interior_sample_trains_on_every_border_edge_and_a_share_of_the_rest(
    synthetic_maps,
) -> None:
    """``interior_fraction``: the SVC is libsvm's on every border edge and the seeded sample of
    the interior edges, with the border weight scaled by the share kept."""
    X, y, _ = _data(synthetic_maps)
    clf = BorderClassifier(features=NAMES, interior_fraction=0.25, random_state=3).fit(X, y)
    keep = (y == 1) | (np.random.default_rng(3).random(len(y)) < 0.25)
    share = keep[y == 0].mean()
    n = (y == 0).sum()
    assert abs(share - 0.25) < 5 * np.sqrt(0.25 * 0.75 / n)  # seeded draw, ~5 std
    ref = make_pipeline(
        StandardScaler(), SVC(C=2**-3, gamma=2**-3, class_weight={0: 1.0, 1: 40.0 * share})
    ).fit(X[keep], y[keep])
    np.testing.assert_allclose(clf.decision_function(X), ref.decision_function(X), atol=1e-9)
    assert (
        clf.pipeline_[-1].support_vectors_.shape[0]
        < (BorderClassifier(features=NAMES).fit(X, y).pipeline_[-1].support_vectors_.shape[0])
    )
    pred = clf.predict(X)
    assert pred[y == 1].mean() > 0.9 and pred[y == 0].mean() < 0.05  # still finds the doors
    again = BorderClassifier(features=NAMES, interior_fraction=0.25, random_state=3).fit(X, y)
    np.testing.assert_array_equal(again.decision_function(X), clf.decision_function(X))
    other = BorderClassifier(features=NAMES, interior_fraction=0.25, random_state=4).fit(X, y)
    assert not np.array_equal(other.decision_function(X), clf.decision_function(X))
    unseeded = BorderClassifier(features=NAMES, interior_fraction=0.25).fit(X, y)
    seeded0 = BorderClassifier(features=NAMES, interior_fraction=0.25, random_state=0).fit(X, y)
    np.testing.assert_array_equal(unseeded.decision_function(X), seeded0.decision_function(X))


def test_interior_sample_bad_input(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    for bad in (0.0, -0.1, 1.5, True, float("nan")):
        with pytest.raises(InputError, match="interior_fraction"):
            BorderClassifier(features=NAMES, interior_fraction=bad).fit(X, y)


def test_classifiers_pickled_before_interior_fraction_train_on_all_edges(synthetic_maps) -> None:
    X, y, _ = _data(synthetic_maps)
    clf = BorderClassifier(features=NAMES).fit(X, y)
    state = clf.__getstate__()
    del state["interior_fraction"]
    old = BorderClassifier.__new__(BorderClassifier)
    old.__setstate__(state)
    assert old.get_params()["interior_fraction"] == 1.0
    np.testing.assert_array_equal(old.predict(X), clf.predict(X))
