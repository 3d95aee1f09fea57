"""Room segmentation of one map: classify edges, reweight, cluster (Figure 5.1).

:func:`segment_features` takes a map's :class:`~floorbot.rooms.features.EdgeFeatures`, applies a
trained :class:`~floorbot.rooms.classifier.BorderClassifier` (or none: the "uniform" baseline
of Section 5.3.3, weights 1 / l only) and clusters the graph into m rooms with
:class:`~floorbot.rooms.clustering.NormalizedCutClustering`.

Our choices for inputs the dissertation's maps never had (``docs/rooms.md``):

* an edge whose features are incomplete (a node without image) keeps its weight 1 / l, as if
  classified within-room; the count is reported;
* nodes without any kept edge are left out of the clustering and take the label of the nearest
  clustered node (estimated positions);
* a disconnected graph is clustered as it is: with m at least the number of components, every
  component is separated (its eigenvalue is 0); the component count is reported.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.spatial import cKDTree

from floorbot.errors import InputError
from floorbot.rooms.classifier import BorderClassifier
from floorbot.rooms.clustering import NormalizedCutClustering
from floorbot.rooms.features import EdgeFeatures
from floorbot.rooms.graph import RoomGraph


@dataclass(frozen=True, eq=False)
class Segmentation:
    """Result of :func:`segment_features`.

    Attributes
    ----------
    labels : (N,) int64
        Room label per node (0 .. n_rooms - 1).
    n_rooms : int
    graph : RoomGraph
    edge_weights : (E,) float64
        The weights clustered.
    predicted_border : (E,) bool
        Edges the classifier called room borders (all False for the uniform baseline).
    n_unclassified_edges : int
        Edges with incomplete features, kept at 1 / l.
    isolated_nodes : (K,) int64
        Nodes without edges, labelled by their nearest clustered node.
    n_components : int
        Connected components of the graph.
    eigenvalues : (n_rooms,) float64
    """

    labels: NDArray[np.int64]
    n_rooms: int
    graph: RoomGraph
    edge_weights: NDArray[np.float64]
    predicted_border: NDArray[np.bool_]
    n_unclassified_edges: int
    isolated_nodes: NDArray[np.int64]
    n_components: int
    eigenvalues: NDArray[np.float64]


def classified_weights(
    features: EdgeFeatures, classifier: BorderClassifier | None
) -> tuple[NDArray[np.float64], NDArray[np.bool_], int]:
    """Edge weights after classification: (weights, predicted border, unclassified count)."""
    graph = features.graph
    base = graph.base_weights
    border = np.zeros(graph.n_edges, bool)
    if classifier is None or graph.n_edges == 0:
        return base, border, 0
    names = tuple(classifier.features)
    missing = features.missing(names)
    if missing:
        reasons = "; ".join(f"{n}: {features.unavailable[n]}" for n in missing)
        raise InputError(
            "map",
            f"the model needs features this map lacks ({reasons}); use a model trained without "
            "them (e.g. the no-camera feature set) or the uniform baseline",
        )
    ok = features.complete_rows(names)
    weights = base.copy()
    if ok.any():
        border[ok], weights[ok] = classifier.classified_edge_weights(
            features.table(names)[ok], base[ok]
        )
    return weights, border, int((~ok).sum())


def segment_features(
    features: EdgeFeatures,
    n_rooms: int,
    classifier: BorderClassifier | None = None,
    *,
    n_init: int = 100,
    random_state: int | None = 0,
) -> Segmentation:
    """Segment a map into ``n_rooms`` rooms (Sections 5.2.3-5.2.4).

    Parameters
    ----------
    features : EdgeFeatures
    n_rooms : int
        m.
    classifier : BorderClassifier, optional
        Fitted; None for the uniform baseline.
    n_init : int
        k-means restarts (Section 5.2.4: 100).
    random_state : int or None
        k-means seed.

    Returns
    -------
    Segmentation
    """
    graph = features.graph
    weights, border, n_unclassified = classified_weights(features, classifier)
    W = graph.adjacency(weights)
    degree = np.asarray(W.sum(axis=1)).ravel()
    connected = np.flatnonzero(degree > 0)
    isolated = np.flatnonzero(degree <= 0)
    if len(connected) == 0:
        raise InputError("map", f"the map graph has no edges ({graph.n_nodes} nodes)")
    if not 1 <= n_rooms <= len(connected):
        raise InputError(
            "--rooms",
            f"must be in 1..{len(connected)} for this map's connected nodes, got {n_rooms}",
        )
    sub = W[connected][:, connected]
    clustering = NormalizedCutClustering(n_rooms, n_init=n_init, random_state=random_state)
    sub_labels = clustering.fit_predict(sub)
    labels = np.empty(graph.n_nodes, np.int64)
    labels[connected] = sub_labels
    if len(isolated):
        _, k = cKDTree(graph.positions[connected]).query(graph.positions[isolated])
        labels[isolated] = sub_labels[k]
    return Segmentation(
        labels=labels,
        n_rooms=int(n_rooms),
        graph=graph,
        edge_weights=weights,
        predicted_border=border,
        n_unclassified_edges=n_unclassified,
        isolated_nodes=isolated.astype(np.int64),
        n_components=graph.n_components(),
        eigenvalues=clustering.eigenvalues_,
    )
