"""Normalised-cut spectral clustering of the map graph (Section 5.2.4) and room-count estimates
(Section 5.2.4.1).

Shi-Malik form: with the weighted adjacency W and degree matrix D, solve the generalised
eigenproblem ``L v = lambda D v`` for ``L = D - W`` (equivalently the random-walk Laplacian
``D^-1 L``), take the eigenvectors of the m smallest eigenvalues as columns of V (rows *not*
normalised) and cluster V's rows by k-means with 100 restarts.

Our choices (``docs/rooms.md``): graphs up to :data:`DENSE_LIMIT` nodes use the dense solver
``scipy.linalg.eigh(L, D)``, larger ones ``scipy.sparse.linalg.eigsh`` in shift-invert mode just
below zero (sigma = -1e-3; L - sigma D is then positive definite even for a disconnected graph).
k-means is scikit-learn's ``KMeans(n_init=100)``, which keeps the restart with the smallest
inertia (summed *squared* distances); Equation (5.25) sums plain distances. Eigenvectors have
an arbitrary sign; k-means does not care. The eigensolver and k-means run with one BLAS/OpenMP
thread (``threadpoolctl``): on a shared machine their thread pools oversubscribe the cores (a
500-node map took 9 s in k-means with the default pools against 0.25 s with one thread).
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
import scipy.sparse
import scipy.sparse.linalg
from numpy.typing import ArrayLike, NDArray
from sklearn.base import BaseEstimator, ClusterMixin, RegressorMixin
from sklearn.cluster import KMeans
from sklearn.linear_model import LogisticRegression
from sklearn.utils.validation import check_is_fitted
from threadpoolctl import threadpool_limits

from floorbot.errors import InputError

#: Largest graph solved with the dense generalised eigensolver.
DENSE_LIMIT = 600
_SHIFT = -1e-3


def _affinity(X: ArrayLike) -> scipy.sparse.csr_matrix:
    W = scipy.sparse.csr_matrix(X, dtype=np.float64)
    if W.shape[0] != W.shape[1]:
        raise InputError("affinity", f"expected a square (N, N) matrix, got {W.shape}")
    if W.nnz and (not np.all(np.isfinite(W.data)) or W.data.min() < 0):
        raise InputError("affinity", "weights must be finite and >= 0")
    if abs(W - W.T).max() > 1e-9 * max(1.0, abs(W).max()):
        raise InputError("affinity", "the weighted adjacency matrix must be symmetric")
    return W


def laplacian_eigen(
    W: scipy.sparse.csr_matrix, k: int
) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The k smallest generalised eigenpairs of ``(D - W) v = lambda D v``.

    Parameters
    ----------
    W : (N, N) sparse, symmetric, non-negative
        Every node needs a positive degree.
    k : int
        1 <= k <= N.

    Returns
    -------
    eigenvalues : (k,) float64, ascending
    eigenvectors : (N, k) float64, D-orthonormal columns
    """
    n = W.shape[0]
    degree = np.asarray(W.sum(axis=1)).ravel()
    if np.any(degree <= 0):
        isolated = np.flatnonzero(degree <= 0)
        raise InputError(
            "map graph",
            f"{len(isolated)} node(s) without edges (first: {isolated[:5].tolist()}); "
            "spectral clustering needs every node connected",
        )
    if not 1 <= k <= n:
        raise InputError("n_clusters", f"must be in 1..{n} for a graph of {n} nodes, got {k}")
    D = scipy.sparse.diags(degree)
    L = (D - W).tocsc()
    if n <= DENSE_LIMIT or k >= n - 1:
        vals, vecs = scipy.linalg.eigh(L.toarray(), np.diag(degree), subset_by_index=[0, k - 1])
    else:
        vals, vecs = scipy.sparse.linalg.eigsh(L, k=k, M=D.tocsc(), sigma=_SHIFT, which="LM")
        order = np.argsort(vals)
        vals, vecs = vals[order], vecs[:, order]
    return np.asarray(vals, np.float64), np.asarray(vecs, np.float64)


class NormalizedCutClustering(ClusterMixin, BaseEstimator):
    """Room segmentation by normalised-cut spectral clustering (Section 5.2.4).

    Parameters
    ----------
    n_clusters : int
        m, the room count (given by the operator, or from :class:`NodeCountRoomCount` /
        :class:`EigengapRoomCount`).
    n_init : int
        k-means restarts (Section 5.2.4: 100).
    random_state : int or None
        Seed of k-means' initial centres.

    Attributes
    ----------
    labels_ : (N,) int64
        Room label per node, 0 .. m - 1.
    eigenvalues_ : (m,) float64
    embedding_ : (N, m) float64
        The matrix V.
    """

    def __init__(
        self, n_clusters: int = 2, n_init: int = 100, random_state: int | None = None
    ) -> None:
        self.n_clusters = n_clusters
        self.n_init = n_init
        self.random_state = random_state

    def fit(self, X: ArrayLike, y: None = None) -> NormalizedCutClustering:
        """Cluster the graph with weighted adjacency matrix X ((N, N), symmetric, >= 0)."""
        m = self.n_clusters
        if isinstance(m, bool) or not isinstance(m, int | np.integer) or m < 1:
            raise InputError("n_clusters", f"must be an int >= 1, got {m!r}")
        if isinstance(self.n_init, bool) or not isinstance(self.n_init, int) or self.n_init < 1:
            raise InputError("n_init", f"must be an int >= 1, got {self.n_init!r}")
        W = _affinity(X)
        with threadpool_limits(limits=1):
            return self._fit(W, int(m))

    def _fit(self, W: scipy.sparse.csr_matrix, m: int) -> NormalizedCutClustering:
        vals, V = laplacian_eigen(W, m)
        self.eigenvalues_ = vals
        self.embedding_ = V
        if m == 1:
            self.labels_ = np.zeros(W.shape[0], np.int64)
            return self
        km = KMeans(n_clusters=m, n_init=self.n_init, random_state=self.random_state)
        self.labels_ = np.asarray(km.fit_predict(V), dtype=np.int64)
        return self

    def fit_predict(self, X: ArrayLike, y: None = None, **kwargs: object) -> NDArray[np.int64]:
        """Fit and return :attr:`labels_`."""
        return self.fit(X).labels_


def _check_room_counts(rooms: ArrayLike) -> NDArray[np.int64]:
    r = np.asarray(rooms)
    if r.ndim != 1 or len(r) == 0 or np.any(r < 1) or not np.all(r == np.round(r)):
        raise InputError("rooms", "expected a non-empty list of room counts >= 1")
    return r.astype(np.int64)


class NodeCountRoomCount(RegressorMixin, BaseEstimator):
    """m̃_1: room count from the node count, ``m = a sqrt(n) + b n + c`` (Eq. 5.26).

    ``fit(X, y)`` takes X = node counts (M,) or (M, 1) and y = room counts (M,); the fit is linear
    least squares. :meth:`predict` rounds to the nearest integer >= 1 (our choice).

    Attributes
    ----------
    coef_ : (3,) float64
        (a, b, c).
    """

    def fit(self, X: ArrayLike, y: ArrayLike) -> NodeCountRoomCount:
        n = np.asarray(X, dtype=np.float64).reshape(-1)
        m = _check_room_counts(y)
        if len(n) != len(m):
            raise InputError("NodeCountRoomCount.fit", f"{len(n)} node counts, {len(m)} rooms")
        A = np.stack([np.sqrt(n), n, np.ones_like(n)], axis=1)
        self.coef_ = np.linalg.lstsq(A, m.astype(np.float64), rcond=None)[0]
        self.n_features_in_ = 1
        return self

    def predict(self, X: ArrayLike) -> NDArray[np.int64]:
        check_is_fitted(self)
        n = np.asarray(X, dtype=np.float64).reshape(-1)
        a, b, c = self.coef_
        return np.maximum(np.rint(a * np.sqrt(n) + b * n + c), 1).astype(np.int64)


class EigengapRoomCount(BaseEstimator):
    """m̃_2: room count from the eigenvalue gaps (Eqs. 5.27-5.29).

    Trained on maps with known room counts m: the gaps ``g_i = |lambda_{i+1} - lambda_i|``,
    i = 1 .. m, are labelled 0 for i < m and 1 for i = m; a logistic regression on g learns where
    the room count's gap is. A new map's estimate is the first i whose gap is classified 1
    (the largest-probability gap when none is, our choice).

    ``fit(X, y)``: X is a list of ascending eigenvalue arrays (one per map, at least m + 1
    values each), y the room counts. ``predict(X)`` takes a list of eigenvalue arrays.

    The gaps are divided by the mean training gap (``scale_``) before the regression: the same
    model as Eq. (5.28) with ``a`` rescaled, but well conditioned. The eigenvalues of a real
    map's ~1 000-node graph are ~1e-4 apart, where the solver stopped at a ≈ 0 (every map
    estimated alike, whatever its gaps).

    Parameters
    ----------
    C : float
        Inverse regularisation of the logistic regression. Our choice: 1e6, practically the
        unregularised fit of Matlab's ``mnrfit``.
    """

    def __init__(self, C: float = 1e6) -> None:
        self.C = C

    @staticmethod
    def gaps(eigenvalues: ArrayLike) -> NDArray[np.float64]:
        lam = np.sort(np.asarray(eigenvalues, dtype=np.float64))
        return np.abs(np.diff(lam))

    def fit(self, X: list[ArrayLike], y: ArrayLike) -> EigengapRoomCount:
        rooms = _check_room_counts(y)
        if len(X) != len(rooms):
            raise InputError("EigengapRoomCount.fit", f"{len(X)} maps, {len(rooms)} room counts")
        g_all, lab = [], []
        for lam, m in zip(X, rooms, strict=True):
            g = self.gaps(lam)
            if len(g) < m:
                raise InputError("EigengapRoomCount.fit", f"need {m + 1} eigenvalues for m = {m}")
            g_all.append(g[:m])
            lab.append((np.arange(1, m + 1) == m).astype(np.int64))
        labels = np.concatenate(lab)
        if len(np.unique(labels)) < 2:
            raise InputError("EigengapRoomCount.fit", "needs maps with more than one room")
        g = np.concatenate(g_all)
        mean = float(g.mean())
        self.scale_ = mean if mean > 0 else 1.0
        self.model_ = LogisticRegression(C=self.C).fit(g[:, None] / self.scale_, labels)
        return self

    def predict(self, X: list[ArrayLike]) -> NDArray[np.int64]:
        check_is_fitted(self)
        out = []
        for lam in X:
            g = self.gaps(lam)
            p = self.model_.predict_proba(g[:, None] / self.scale_)[:, 1]
            hit = np.flatnonzero(p >= 0.5)
            out.append(int(hit[0]) + 1 if len(hit) else int(np.argmax(p)) + 1)
        return np.asarray(out, dtype=np.int64)
