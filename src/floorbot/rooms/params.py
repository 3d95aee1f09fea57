"""Parameters of the room segmentation (Chapter 5): one frozen dataclass per component, SI units.

Values the dissertation gives are cited; every other default is marked "our choice" with the
reason (``docs/rooms.md`` collects them). The learned components' hyper-parameters (classifier,
clustering) are the estimators' constructor arguments, as scikit-learn wants them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from floorbot.errors import InputError

#: Names of the five edge features of Section 5.2.2, in the column order of every feature table.
FEATURE_NAMES: tuple[str, ...] = ("length", "passage_width", "doorway", "d_c", "d_s")
#: Features computed from camera images (unavailable for a map without images).
IMAGE_FEATURES: tuple[str, ...] = ("doorway", "d_c", "d_s")
#: The feature sets of the edge-feature experiments (Section 5.3.3, Tables 5.9/5.10).
FEATURE_SETS: dict[str, tuple[str, ...]] = {
    "default": FEATURE_NAMES,
    "no-camera": ("length", "passage_width"),
    "no-pano": ("length", "passage_width", "doorway"),
    "no-ceiling": ("length", "passage_width", "d_c", "d_s"),
    "no-obst": ("length", "doorway", "d_c", "d_s"),
}


def _positive(obj: object, *names: str, allow_zero: bool = False) -> None:
    for name in names:
        value = getattr(obj, name)
        ok = isinstance(value, int | float) and math.isfinite(value)
        ok = ok and (value >= 0 if allow_zero else value > 0)
        if not ok:
            bound = ">= 0" if allow_zero else "> 0"
            raise InputError(type(obj).__name__, f"must be finite and {bound}, got {value!r}", name)


def _int_at_least(obj: object, name: str, minimum: int) -> None:
    value = getattr(obj, name)
    if isinstance(value, bool) or not isinstance(value, int) or value < minimum:
        raise InputError(type(obj).__name__, f"must be an int >= {minimum}, got {value!r}", name)


def check_feature_names(names: tuple[str, ...] | list[str], source: str) -> tuple[str, ...]:
    """Validate a feature subset (names from :data:`FEATURE_NAMES`, no repeats, not empty)."""
    names = tuple(names)
    unknown = [n for n in names if n not in FEATURE_NAMES]
    if unknown or not names or len(set(names)) != len(names):
        raise InputError(
            source,
            f"expected a non-empty subset of {list(FEATURE_NAMES)} without repeats, got {names}",
        )
    return names


@dataclass(frozen=True)
class GraphParams:
    """Map preprocessing (Section 5.2.1).

    Attributes
    ----------
    min_length_m : float
        Edge weights are 1 / l (Section 5.2.1); lengths below this are raised to it so that two
        nodes at (almost) the same estimated position do not get an unbounded weight. Our choice:
        1 cm, a tenth of the node spacing.
    nearest_of_all : bool
        Algorithm 1 read literally: a node's edges to the previous lane (to an older part) are
        all deleted but the one to the nearest node of *all* that lane's (part's) nodes, so that
        none is left when that node is not a neighbour. False (our default): the nearest of the
        node's *neighbours* in that lane (part) keeps its edge. Both agree whenever the nearest
        node is a neighbour, as in the dissertation's maps ("each node will have at most one edge
        connecting it to the previous lane, and at most one edge to each of the previously
        created parts", Section 5.2.1); on ours the literal reading disconnects parts (8 of the
        31 experiment maps, up to 563 nodes cut off), and a cut-off part takes a room's cluster.
    """

    min_length_m: float = 0.01
    nearest_of_all: bool = False

    def __post_init__(self) -> None:
        _positive(self, "min_length_m")
        if not isinstance(self.nearest_of_all, bool):
            raise InputError(
                "GraphParams",
                f"must be true or false, got {self.nearest_of_all!r}",
                "nearest_of_all",
            )


@dataclass(frozen=True)
class PassageWidthParams:
    """Passage width L from the obstacle map (Section 5.2.2.2, Figure 5.5).

    Attributes
    ----------
    dbscan_radius_m : float
        Obstacle points are cleaned by DBSCAN with this radius (Section 5.2.2.2: 10 cm).
    dbscan_min_points : int
        ... and clusters of fewer than this many points are dropped (Section 5.2.2.2: 3).
    strip_extension_m : float
        The search strip along the edge is l plus this on either side (Section 5.2.2.2: 12 cm).
    short_extension_m : float
        Short consecutive lane edges extend each side by up to this much more, never beyond the
        lane's first or last node (Section 5.2.2.2: 5 cm).
    short_edge_m : float
        "Short" means l below this (Section 5.2.2.2: 20 cm).
    max_offset_m : float
        How far across the edge the strip reaches on each side. The dissertation is silent; our
        choice: 2.5 m, half the 5 m fallback, so that every measured L stays below the fallback.
    missing_width_m : float
        L when one side of the strip holds no obstacle point (Section 5.2.2.2: 5 m; "too few
        points" is our reading: no point on one side or both).
    """

    dbscan_radius_m: float = 0.10
    dbscan_min_points: int = 3
    strip_extension_m: float = 0.12
    short_extension_m: float = 0.05
    short_edge_m: float = 0.20
    max_offset_m: float = 2.5
    missing_width_m: float = 5.0

    def __post_init__(self) -> None:
        _positive(self, "dbscan_radius_m", "short_edge_m", "max_offset_m", "missing_width_m")
        _positive(self, "strip_extension_m", "short_extension_m", allow_zero=True)
        _int_at_least(self, "dbscan_min_points", 1)


@dataclass(frozen=True)
class DoorwayParams:
    """Visual doorway (overhead-lintel) detection on the fisheye image (Section 5.2.2.3).

    Attributes
    ----------
    min_gradient : float
        I_min: pixels with a Scharr gradient magnitude below this are discarded (Table 5.2: 200,
        on OpenCV's unscaled Scharr of the 8-bit image).
    search_cone_rad : float
        phi: opening angle of the edge-search cone above the camera,
        ``2 atan(65 cm / 190 cm)`` ~ 38 deg (Section 5.2.2.3, Figure 5.7a).
    max_offset_px : float
        s_max: only pixels with ``|s| < s_max`` enter the histogram (Section 5.2.2.3: 23 px for the
        omega ~ 18 deg cone on the half-resolution image).
    n_theta_bins : int
        N_theta (Table 5.2: 36); Delta_theta = pi / N_theta.
    n_offset_bins : int
        N_s (Table 5.2: 33); Delta_s = 2 s_max / N_s (our reading of "derived from the number of
        bins": the bins tile (-s_max, s_max)).
    max_angle_rad : float
        epsilon: only bins whose gradient orientation lies within this of the edge orientation
        (as lines, modulo pi) count (Table 5.2: 60 deg).
    """

    min_gradient: float = 200.0
    search_cone_rad: float = 2.0 * math.atan(0.65 / 1.90)
    max_offset_px: float = 23.0
    n_theta_bins: int = 36
    n_offset_bins: int = 33
    max_angle_rad: float = math.radians(60.0)

    def __post_init__(self) -> None:
        _positive(self, "min_gradient", allow_zero=True)
        _positive(self, "search_cone_rad", "max_offset_px", "max_angle_rad")
        _int_at_least(self, "n_theta_bins", 1)
        _int_at_least(self, "n_offset_bins", 1)
        if self.search_cone_rad >= math.pi:
            raise InputError("DoorwayParams", "must be < pi", "search_cone_rad")

    @property
    def theta_bin_rad(self) -> float:
        """Delta_theta."""
        return math.pi / self.n_theta_bins

    @property
    def offset_bin_px(self) -> float:
        """Delta_s."""
        return 2.0 * self.max_offset_px / self.n_offset_bins


@dataclass(frozen=True)
class ImageDistanceParams:
    """Image distances d_c and d_s on the unfolded images (Section 5.2.2.4).

    Attributes
    ----------
    n_bands : int
        d_s splits the 48-row image into this many bands of equal height (Section 5.2.2.4: 8).
    n_coefficients : int
        ... and keeps the magnitudes of the first this many Fourier coefficients of each band's
        mean row (Section 5.2.2.4: 12). Our choice: the first twelve include the DC term (the
        band's mean brightness, also rotation invariant); coefficients are normalised by the
        row width, so the DC term is the band's mean intensity.
    """

    n_bands: int = 8
    n_coefficients: int = 12

    def __post_init__(self) -> None:
        _int_at_least(self, "n_bands", 1)
        _int_at_least(self, "n_coefficients", 1)


@dataclass(frozen=True)
class FeatureParams:
    """All edge-feature parameters (Section 5.2.2)."""

    graph: GraphParams = field(default_factory=GraphParams)
    passage: PassageWidthParams = field(default_factory=PassageWidthParams)
    doorway: DoorwayParams = field(default_factory=DoorwayParams)
    image_distance: ImageDistanceParams = field(default_factory=ImageDistanceParams)
