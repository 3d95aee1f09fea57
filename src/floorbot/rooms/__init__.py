"""Human-like room segmentation of the robot's own map (Chapter 5).

Pipeline (Figure 5.1): preprocess the map graph (:func:`build_room_graph`, Algorithm 1), compute
five features per edge (:func:`compute_edge_features`, Section 5.2.2), classify room-border edges
and divide their weights (:class:`BorderClassifier`, Section 5.2.3), and cluster the graph by
normalised cut (:class:`NormalizedCutClustering`, Section 5.2.4; :func:`segment_features` does
both). The package reads the robot's maps only (``floorbot.mapping``); ground truth enters in
``floorbot.experiments.rooms_eval``. See ``docs/rooms.md``.
"""

from floorbot.rooms.classifier import EDGE_WEIGHTINGS, BorderClassifier
from floorbot.rooms.clustering import (
    EigengapRoomCount,
    NodeCountRoomCount,
    NormalizedCutClustering,
    laplacian_eigen,
)
from floorbot.rooms.doorway import DoorwayDetector, edge_doorway_feature, line_angle_distance
from floorbot.rooms.features import EdgeFeatures, compute_edge_features
from floorbot.rooms.graph import RoomGraph, build_room_graph
from floorbot.rooms.imagedist import compass_distances, signature_distances, signatures
from floorbot.rooms.measures import (
    SegmentationScores,
    contingency,
    impurity,
    purity,
    segmentation_scores,
)
from floorbot.rooms.model import (
    DEFAULT_MODEL_PATH,
    MODEL_FORMAT,
    MODEL_SCHEMA_VERSION,
    RoomModel,
    load_default_model,
    load_model,
    save_model,
)
from floorbot.rooms.params import (
    FEATURE_NAMES,
    FEATURE_SETS,
    IMAGE_FEATURES,
    DoorwayParams,
    FeatureParams,
    GraphParams,
    ImageDistanceParams,
    PassageWidthParams,
)
from floorbot.rooms.passage import dense_mask, node_point_sets, passage_widths
from floorbot.rooms.segment import Segmentation, classified_weights, segment_features

__all__ = [
    "DEFAULT_MODEL_PATH",
    "EDGE_WEIGHTINGS",
    "FEATURE_NAMES",
    "FEATURE_SETS",
    "IMAGE_FEATURES",
    "MODEL_FORMAT",
    "MODEL_SCHEMA_VERSION",
    "BorderClassifier",
    "DoorwayDetector",
    "DoorwayParams",
    "EdgeFeatures",
    "EigengapRoomCount",
    "FeatureParams",
    "GraphParams",
    "ImageDistanceParams",
    "NodeCountRoomCount",
    "NormalizedCutClustering",
    "PassageWidthParams",
    "RoomGraph",
    "RoomModel",
    "Segmentation",
    "SegmentationScores",
    "build_room_graph",
    "classified_weights",
    "compass_distances",
    "compute_edge_features",
    "contingency",
    "dense_mask",
    "edge_doorway_feature",
    "impurity",
    "laplacian_eigen",
    "line_angle_distance",
    "load_default_model",
    "load_model",
    "node_point_sets",
    "passage_widths",
    "purity",
    "save_model",
    "segment_features",
    "segmentation_scores",
    "signature_distances",
    "signatures",
]
