"""Normalised-cut spectral clustering (Section 5.2.4) and room-count estimates (5.2.4.1)."""

from __future__ import annotations

import pickle

import numpy as np
import pytest
import scipy.linalg
import scipy.sparse
from sklearn.base import clone

from floorbot.errors import InputError
from floorbot.rooms import (
    EigengapRoomCount,
    NodeCountRoomCount,
    NormalizedCutClustering,
    impurity,
    laplacian_eigen,
)


def _grid_rooms(
    sizes: list[int], bridge: float = 0.01
) -> tuple[scipy.sparse.csr_matrix, np.ndarray]:
    """Square 4-neighbour grids (one per room) in a chain, joined by one weak edge each."""
    rows, cols, vals, truth = [], [], [], []
    start = 0
    for k, s in enumerate(sizes):
        idx = start + np.arange(s * s).reshape(s, s)
        for a, b in [(idx[:, :-1], idx[:, 1:]), (idx[:-1], idx[1:])]:
            rows += a.ravel().tolist()
            cols += b.ravel().tolist()
            vals += [1.0] * a.size
        if k:
            rows.append(start - 1)
            cols.append(start)
            vals.append(bridge)
        truth += [k] * (s * s)
        start += s * s
    W = scipy.sparse.coo_matrix((vals, (rows, cols)), shape=(start, start))
    return (W + W.T).tocsr(), np.asarray(truth)


def test_recovers_rooms_up_to_permutation() -> None:
    W, truth = _grid_rooms([8, 6, 7])
    labels = NormalizedCutClustering(3, random_state=0).fit_predict(W)
    assert impurity(labels, truth) == 0.0
    assert len(np.unique(labels)) == 3


def test_estimator_invariants() -> None:
    W, _ = _grid_rooms([6, 6])
    est = NormalizedCutClustering(2, n_init=10, random_state=3)
    assert est.fit(W) is est
    assert clone(est).get_params() == est.get_params()
    again = pickle.loads(pickle.dumps(est))
    np.testing.assert_array_equal(again.labels_, est.labels_)
    np.testing.assert_array_equal(
        NormalizedCutClustering(2, n_init=10, random_state=3).fit_predict(W), est.labels_
    )
    assert est.eigenvalues_[0] == pytest.approx(0.0, abs=1e-9)
    assert est.embedding_.shape == (72, 2)


def test_sparse_solver_matches_dense() -> None:
    W, _ = _grid_rooms([18, 18, 15])  # 873 nodes: the sparse path
    vals_sparse, _ = laplacian_eigen(W, 4)
    degree = np.asarray(W.sum(1)).ravel()
    dense = scipy.linalg.eigh(
        (scipy.sparse.diags(degree) - W).toarray(), np.diag(degree), eigvals_only=True
    )[:4]
    np.testing.assert_allclose(vals_sparse, dense, atol=1e-9)


def test_one_room_and_disconnected_parts() -> None:
    W, _ = _grid_rooms([5])
    assert np.all(NormalizedCutClustering(1).fit_predict(W) == 0)
    W2, truth = _grid_rooms([5, 6], bridge=0.0)  # no edge between the two parts
    W2.eliminate_zeros()
    est = NormalizedCutClustering(2, random_state=0).fit(W2)
    assert impurity(est.labels_, truth) == 0.0
    np.testing.assert_allclose(est.eigenvalues_, 0.0, atol=1e-9)


def test_bad_input() -> None:
    W, _ = _grid_rooms([4])
    with pytest.raises(InputError, match="n_clusters"):
        NormalizedCutClustering(0).fit(W)
    with pytest.raises(InputError, match="n_clusters"):
        NormalizedCutClustering(17).fit(W)
    with pytest.raises(InputError, match="square"):
        NormalizedCutClustering(2).fit(np.ones((3, 4)))
    with pytest.raises(InputError, match="symmetric"):
        NormalizedCutClustering(2).fit(np.triu(np.ones((4, 4)), 1))
    isolated = scipy.sparse.block_diag([W, scipy.sparse.csr_matrix((1, 1))]).tocsr()
    with pytest.raises(InputError, match="without edges"):
        NormalizedCutClustering(2).fit(isolated)


def test_node_count_regression() -> None:
    n = np.array([500, 800, 1200, 2000, 2800])
    m = np.array([2, 3, 4, 7, 9])
    est = NodeCountRoomCount().fit(n, m)
    assert est.coef_.shape == (3,)
    assert np.abs(est.predict(n) - m).max() <= 1
    assert est.predict([0])[0] >= 1


def test_eigengap_room_count() -> None:
    lams, rooms = [], []
    for sizes in ([6, 6], [6, 5, 7], [5, 5, 5, 6], [7, 6]):
        W, _ = _grid_rooms(sizes)
        lams.append(laplacian_eigen(W, len(sizes) + 1)[0])
        rooms.append(len(sizes))
    est = EigengapRoomCount().fit(lams, rooms)
    np.testing.assert_array_equal(est.predict(lams), rooms)
    # the eigenvalues of large real maps are ~1e-4 apart: the estimate must not depend on scale;
    # the first gap classified 1 counts, not the largest (Eq. 5.29)
    gaps = [[1, 1, 6, 1], [1, 7, 1], [1, 1, 1, 5, 2], [1, 6, 1]]
    train = [np.concatenate([[0.0], np.cumsum(g)]) for g in gaps]
    new = [np.concatenate([[0.0], np.cumsum(g)]) for g in ([1, 6, 9], [1, 1, 7, 12])]
    for scale in (1.0, 1e-4):
        est = EigengapRoomCount().fit([scale * t for t in train], [3, 2, 4, 2])
        np.testing.assert_array_equal(est.predict([scale * t for t in new]), [2, 3])
    with pytest.raises(InputError):
        EigengapRoomCount().fit([lams[0]], [1])
