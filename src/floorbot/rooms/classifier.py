"""The room-border edge classifier (Section 5.2.3) as a scikit-learn estimator.

A C-SVC with an RBF kernel (Eqs. 5.15-5.20) on z-scored features (Section 5.2.3.1), with the
border class's C raised to ``w C`` (Section 5.2.3.2, Osuna, Freund and Girosi). After training,
edges predicted to cross a room border have their weight divided by rho. Defaults are the
selected parameters of Tables 5.5/5.6: C = gamma = 2^-3, w = 40, rho = 60.

libsvm is scikit-learn's ``SVC`` backend, as in the dissertation. Class labels: 1 = room border,
0 = within a room.

Prediction evaluates the trained SVC's decision function f(x) = sum_i a_i K(x_i, x) + b itself
(:func:`rbf_decision_function`), with the same support vectors, coefficients and intercept as
libsvm, in blocks of edges as matrix products; libsvm's prediction loops over the support
vectors of every edge one kernel value at a time (Sim1's 5 288 edges against the default
model's 16 928 support vectors: 6.9 s for libsvm's decision function and prediction, 0.7-1.3 s
here, ``docs/rooms.md``). The values agree with libsvm's to rounding (2e-11 there), so the
predicted classes are libsvm's.

Edge weighting. ``edge_weighting="binary"`` (default) is Section 5.2.3's: an edge's weight is
divided by rho when the SVC predicts a border, else kept. ``"platt"`` is the dissertation's
Outlook (Section 5.6): the border probability p_b of each edge by Platt scaling [119] of the
SVC's decision value, and the weight multiplied by 1 + (1/rho - 1) p_b. The sigmoid is fitted
by scikit-learn's :class:`~sklearn.calibration.CalibratedClassifierCV` (``method="sigmoid"``,
``ensemble=False``) on decision values predicted out of fold: ``calibration_folds`` folds, grouped
by map when ``fit`` gets ``groups`` (edges of one map are alike; our choice), stratified
otherwise; the SVC used for prediction is trained on all edges, as in the binary case.
"""

from __future__ import annotations

from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray
from sklearn.base import BaseEstimator, ClassifierMixin
from sklearn.calibration import CalibratedClassifierCV
from sklearn.metrics.pairwise import rbf_kernel
from sklearn.model_selection import GroupKFold, StratifiedKFold
from sklearn.pipeline import Pipeline, make_pipeline
from sklearn.preprocessing import StandardScaler
from sklearn.svm import SVC
from sklearn.utils.validation import check_is_fitted, validate_data

from floorbot.errors import InputError
from floorbot.rooms.params import FEATURE_NAMES, check_feature_names

#: Values of ``BorderClassifier.edge_weighting``.
EDGE_WEIGHTINGS = ("binary", "platt")

#: Edges per block of :func:`rbf_decision_function`: a block's kernel matrix is this many rows
#: of support vectors (64 x 17 000 float64 ~ 8.7 MB for the default model; 64 was the fastest
#: of 32-512 on Sim1's edges).
DECISION_BLOCK = 64


def _checked_groups(groups: ArrayLike, n_edges: int) -> NDArray[Any]:
    """``groups`` as an array of one group per edge (``fit``'s calibration folds)."""
    g = np.asarray(groups)
    if g.shape != (n_edges,):
        raise InputError("BorderClassifier.fit", f"{g.shape[0]} groups for {n_edges} edges")
    return g


def rbf_decision_function(
    X: NDArray[np.float64],
    support_vectors: NDArray[np.float64],
    dual_coef: NDArray[np.float64],
    intercept: float,
    gamma: float,
    block: int = DECISION_BLOCK,
) -> NDArray[np.float64]:
    """A binary RBF SVM's decision function, f(x) = sum_i a_i exp(-gamma |x - x_i|^2) + b.

    Per block of rows, scikit-learn's :func:`~sklearn.metrics.pairwise.rbf_kernel` (one
    matrix product for the squared distances, then ``exp``) against the support vectors, and a
    matrix-vector product for the sum; libsvm's own prediction evaluates one kernel value at a
    time.

    Parameters
    ----------
    X : (E, k) float64
        Inputs in the space the SVM was trained in (here: z-scored features).
    support_vectors : (S, k) float64
    dual_coef : (S,) float64
        a_i = y_i alpha_i (scikit-learn's ``SVC.dual_coef_[0]``).
    intercept : float
        b (``SVC.intercept_[0]``).
    gamma : float
    block : int
        Rows of X per block.

    Returns
    -------
    (E,) float64
        Positive for the second class (``SVC.classes_[1]``).
    """
    X = np.asarray(X, dtype=np.float64)
    sv = np.asarray(support_vectors, dtype=np.float64)
    coef = np.asarray(dual_coef, dtype=np.float64).ravel()
    out = np.empty(X.shape[0])
    for start in range(0, X.shape[0], block):
        stop = start + block
        out[start:stop] = rbf_kernel(X[start:stop], sv, gamma=gamma) @ coef
    return out + float(intercept)


class BorderClassifier(ClassifierMixin, BaseEstimator):
    """Classify map edges as room borders and reweight them (Section 5.2.3).

    Parameters
    ----------
    C : float
        Regularisation C of the C-SVC (Table 5.5: 2^-3).
    gamma : float
        RBF kernel parameter gamma (Eq. 5.20; Table 5.5: 2^-3).
    border_weight : float
        Class weight w: the border class uses C+ = w C (Section 5.2.3.2; Table 5.5: 40).
    rho : float
        Edge-weight factor: predicted border edges' weights are divided by rho (Table 5.5: 60).
    features : tuple of str
        Which columns of :data:`FEATURE_NAMES` the input X holds, in order (the ablations of
        Table 5.9 train on subsets). X always has these columns; see
        :meth:`floorbot.rooms.features.EdgeFeatures.table`.
    edge_weighting : {"binary", "platt"}
        How the classification sets the edge weights (module docstring): Section 5.2.3's fixed
        factor 1 / rho on predicted borders, or the Outlook's 1 + (1/rho - 1) p_b.
    calibration_folds : int
        Folds of the out-of-fold decision values the Platt sigmoid is fitted on (``"platt"``
        only; our choice: 5, libsvm's own count).
    max_iter : int
        libsvm iteration limit (-1: none). Our choice: -1, as libsvm's default.
    interior_fraction : float
        Train on every border edge and this fraction of the interior edges, drawn at random
        (``numpy.random.default_rng(random_state)``, None drawing as 0 so that a fit is
        reproducible); the border class's weight is then ``w`` times the fraction of the
        interior edges kept, so that the classes keep Table 5.5's balance (a kept interior edge
        stands for those left out). 1 (default): all edges, the dissertation's training. Our
        addition: libsvm's training time grows faster than linearly with the edges, and a 5 %
        sample trains in seconds instead of minutes, which makes the grids of Tables 5.4-5.6
        affordable on a few cores (``docs/rooms.md``, "Search").
    random_state : int or None
        Draws the ``interior_fraction`` sample; shuffles the stratified calibration folds
        (``"platt"`` without groups); passed to ``SVC`` for the convention.

    Attributes
    ----------
    pipeline_ : sklearn.pipeline.Pipeline
        StandardScaler then SVC.
    sigmoid_ : tuple of float or None
        Platt's (A, B): p_b = 1 / (1 + exp(A f + B)) for decision value f (``"platt"`` only).
    classes_ : (2,) int64
    n_features_in_ : int
    """

    def __init__(
        self,
        C: float = 2.0**-3,
        gamma: float = 2.0**-3,
        border_weight: float = 40.0,
        rho: float = 60.0,
        features: tuple[str, ...] = FEATURE_NAMES,
        edge_weighting: str = "binary",
        calibration_folds: int = 5,
        max_iter: int = -1,
        interior_fraction: float = 1.0,
        random_state: int | None = None,
    ) -> None:
        self.C = C
        self.gamma = gamma
        self.border_weight = border_weight
        self.rho = rho
        self.features = features
        self.edge_weighting = edge_weighting
        self.calibration_folds = calibration_folds
        self.max_iter = max_iter
        self.interior_fraction = interior_fraction
        self.random_state = random_state

    def __setstate__(self, state: dict) -> None:
        """Model files written before ``edge_weighting`` existed hold binary classifiers."""
        state.setdefault("edge_weighting", "binary")
        state.setdefault("calibration_folds", 5)
        state.setdefault("sigmoid_", None)
        state.setdefault("interior_fraction", 1.0)
        super().__setstate__(state)

    def _check_params(self) -> None:
        for name in ("C", "gamma", "border_weight", "rho"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and np.isfinite(value) and value > 0):
                raise InputError("BorderClassifier", f"must be > 0, got {value!r}", name)
        check_feature_names(self.features, "BorderClassifier.features")
        if self.edge_weighting not in EDGE_WEIGHTINGS:
            raise InputError(
                "BorderClassifier",
                f"must be one of {', '.join(EDGE_WEIGHTINGS)}, got {self.edge_weighting!r}",
                "edge_weighting",
            )
        fraction = self.interior_fraction
        if not (
            isinstance(fraction, int | float)
            and not isinstance(fraction, bool)
            and 0.0 < fraction <= 1.0
        ):
            raise InputError(
                "BorderClassifier", f"must be within (0, 1], got {fraction!r}", "interior_fraction"
            )
        folds = self.calibration_folds
        if not (isinstance(folds, int) and not isinstance(folds, bool) and folds >= 2):
            raise InputError(
                "BorderClassifier", f"must be an integer >= 2, got {folds!r}", "calibration_folds"
            )

    def fit(self, X: ArrayLike, y: ArrayLike, groups: ArrayLike | None = None) -> BorderClassifier:
        """Train on edge features X (E, k) and border labels y (E,) in {0, 1}.

        ``groups`` (E,), e.g. each edge's map, is used only by ``edge_weighting="platt"``: the
        calibration folds then keep each group's edges together.
        """
        self._check_params()
        X, y = validate_data(self, X, y)
        X = np.asarray(X, dtype=np.float64)
        if X.shape[1] != len(self.features):
            raise InputError(
                "BorderClassifier.fit",
                f"X has {X.shape[1]} columns but features names {len(self.features)}",
            )
        labels = np.unique(y)
        if not set(labels.tolist()) <= {0, 1} or len(labels) != 2:
            raise InputError(
                "BorderClassifier.fit",
                f"y must hold both classes 0 (within room) and 1 (border), got {labels.tolist()}",
            )
        y = np.asarray(y, np.int64)
        border_weight = float(self.border_weight)
        if self.interior_fraction < 1.0:
            keep = self._training_sample(y)
            border_weight *= keep[y == 0].sum() / (y == 0).sum()
            X, y = X[keep], y[keep]
            if groups is not None and self.edge_weighting == "platt":
                groups = _checked_groups(groups, len(keep))[keep]
        pipeline = make_pipeline(
            StandardScaler(),
            SVC(
                C=float(self.C),
                kernel="rbf",
                gamma=float(self.gamma),
                class_weight={0: 1.0, 1: border_weight},
                max_iter=self.max_iter,
                random_state=self.random_state,
            ),
        )
        self.sigmoid_: tuple[float, float] | None = None
        if self.edge_weighting == "binary":
            pipeline.fit(X, y)
            self.pipeline_: Pipeline = pipeline
        else:
            self.pipeline_, self.sigmoid_ = self._fit_platt(pipeline, X, y, groups)
        self.classes_ = np.array([0, 1], dtype=np.int64)
        return self

    def _training_sample(self, y: NDArray[np.int64]) -> NDArray[np.bool_]:
        """(E,) bool: every border edge and ``interior_fraction`` of the interior ones (at
        least one of them)."""
        seed = 0 if self.random_state is None else self.random_state
        keep = (y == 1) | (np.random.default_rng(seed).random(len(y)) < self.interior_fraction)
        if not keep[y == 0].any():
            keep[np.flatnonzero(y == 0)[0]] = True
        return keep

    def _fit_platt(
        self,
        pipeline: Pipeline,
        X: NDArray[np.float64],
        y: NDArray[np.int64],
        groups: ArrayLike | None,
    ) -> tuple[Pipeline, tuple[float, float]]:
        folds = int(self.calibration_folds)
        if groups is not None:
            g = _checked_groups(groups, len(y))
            if len(np.unique(g)) < folds:
                raise InputError(
                    "BorderClassifier.fit",
                    f"{len(np.unique(g))} groups for {folds} calibration folds",
                    "groups",
                )
            splits = list(GroupKFold(folds).split(X, y, g))
        else:
            if np.bincount(y).min() < folds:
                raise InputError(
                    "BorderClassifier.fit",
                    f"fewer edges of a class than the {folds} calibration folds",
                    "calibration_folds",
                )
            cv = StratifiedKFold(folds, shuffle=True, random_state=self.random_state)
            splits = list(cv.split(X, y))
        for train, _test in splits:
            if len(np.unique(y[train])) < 2:
                raise InputError(
                    "BorderClassifier.fit",
                    "a calibration fold's training part lacks a class",
                    "groups",
                )
        cal = CalibratedClassifierCV(pipeline, method="sigmoid", cv=splits, ensemble=False)
        cal.fit(X, y)
        fitted = cal.calibrated_classifiers_[0]
        sigmoid = fitted.calibrators[0]
        return fitted.estimator, (float(sigmoid.a_), float(sigmoid.b_))

    def predict(self, X: ArrayLike) -> NDArray[np.int64]:
        """(E,) int64: 1 for edges predicted to cross a room border (decision value > 0)."""
        return (self.decision_function(X) > 0.0).astype(np.int64)

    def decision_function(self, X: ArrayLike) -> NDArray[np.float64]:
        """(E,) float64: the SVC's decision value (positive: border), see
        :func:`rbf_decision_function`."""
        check_is_fitted(self)
        X = validate_data(self, X, reset=False)
        scaler, svc = self.pipeline_[0], self.pipeline_[-1]
        z = np.asarray(scaler.transform(np.asarray(X, dtype=np.float64)), dtype=np.float64)
        return rbf_decision_function(
            z, svc.support_vectors_, svc.dual_coef_[0], float(svc.intercept_[0]), float(self.gamma)
        )

    def predict_proba(self, X: ArrayLike) -> NDArray[np.float64]:
        """(E, 2) float64: Platt's probabilities of (within room, border); needs
        ``edge_weighting="platt"`` (the binary classifier fits no sigmoid)."""
        p = self._border_probability(self.decision_function(X))
        return np.column_stack([1.0 - p, p])

    def _border_probability(self, decision: NDArray[np.float64]) -> NDArray[np.float64]:
        check_is_fitted(self)
        if self.sigmoid_ is None:
            raise InputError(
                "BorderClassifier.predict_proba",
                "fitted with edge_weighting='binary', which fits no Platt sigmoid",
                "edge_weighting",
            )
        a, b = self.sigmoid_
        return 1.0 / (1.0 + np.exp(np.clip(a * decision + b, -700.0, 700.0)))

    def _decide(self, X: ArrayLike) -> tuple[NDArray[np.bool_], NDArray[np.float64] | None]:
        """One decision-function pass: predicted borders and, for ``"platt"``, p_b."""
        decision = self.decision_function(X)
        p = self._border_probability(decision) if self.edge_weighting == "platt" else None
        return decision > 0.0, p

    def _factors(
        self, border: NDArray[np.bool_], p: NDArray[np.float64] | None
    ) -> NDArray[np.float64]:
        inv = 1.0 / float(self.rho)
        return np.where(border, inv, 1.0) if p is None else 1.0 + (inv - 1.0) * p

    def classify(self, X: ArrayLike) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
        """Both results of one decision-function pass: (E,) bool predicted borders and (E,)
        float64 :meth:`weight_factors`."""
        border, p = self._decide(X)
        return border, self._factors(border, p)

    def weight_factors(self, X: ArrayLike) -> NDArray[np.float64]:
        """(E,) float64: the factor each edge's weight is multiplied by (module docstring):
        1 / rho or 1 (binary), 1 + (1/rho - 1) p_b (Platt)."""
        return self.classify(X)[1]

    def edge_weights(self, X: ArrayLike, base_weights: ArrayLike) -> NDArray[np.float64]:
        """Edge weights for clustering: ``base_weights`` times :meth:`weight_factors`.

        Parameters
        ----------
        X : (E, k) float64
        base_weights : (E,) float64
            Usually 1 / l (Section 5.2.1).
        """
        return self.classified_edge_weights(X, base_weights)[1]

    def classified_edge_weights(
        self, X: ArrayLike, base_weights: ArrayLike
    ) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
        """(predicted borders, :meth:`edge_weights`) from one decision-function pass."""
        w = np.asarray(base_weights, dtype=np.float64)
        if w.shape != (np.shape(X)[0],):
            raise InputError("edge_weights", f"{w.shape[0]} weights for {np.shape(X)[0]} edges")
        border, p = self._decide(X)
        if p is None:  # Section 5.2.3's division by rho, as the weights were always computed
            return border, np.where(border, w / float(self.rho), w)
        return border, w * self._factors(border, p)
