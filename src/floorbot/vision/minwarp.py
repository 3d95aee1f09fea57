"""Min-warping: holistic planar relative-pose estimation from two unfolded panoramas.

Implements Section 3.2.2 (3.2.2.1 the algorithm, 3.2.2.2 the preprocessing) with the settings of
Table A.2, after Möller's min-warping papers [100, 101, 102]; the geometry the dissertation leaves
out follows ``min-warping-notes.md`` and is documented in ``docs/vision-minwarp.md``.

Conventions
-----------
Input images are unfolded panoramas, ``(48, 288) uint8`` (Section 3.2.2.2): column ``j`` looks at
azimuth ``2 pi j / 288`` counter-clockwise from the robot's forward axis (robot frame x forward,
y left); row 0 is the top (elevation 75 deg), the last row the horizon (0 deg), rows equally spaced
in elevation.

For a *snapshot* S (stored at a map node) and a *current view* C the estimate is

* ``orientation_rad`` = psi = theta_C - theta_S: the heading of the current view relative to the
  snapshot's heading, counter-clockwise positive;
* ``bearing_rad`` = alpha: the direction, in the snapshot's robot frame, from the snapshot
  position towards the current position, i.e. ``atan2`` of ``p_C - p_S`` expressed in S's frame.

These are the floor-plane quantities whose errors Section 3.2.4.1 evaluates; the distance is
unknown (scale ambiguity). :meth:`RelativePose.from_poses` computes them from two world poses and
:meth:`RelativePose.inverse` gives the quantities of the exchanged pair.

Pipeline
--------
``prepare`` (once per image; the map stores prepared node images): the vertical edge filter
(difference of vertically adjacent rows, 47 rows remain), then vertical magnification of every
edge column by the factors of the scale-plane stack. ``scale_plane_stack`` ("column distances" of
Table 3.9): distance of every column pair at every scale plane, 8 bit. ``search`` (Table 3.9
"search"): the ``n_alpha x n_psi`` hypothesis grid with compass acceleration, or the restricted
search around a predicted pose used by the cleaning robot (Section 2.5.2 / 3.2.2.1); in both, the
exchanged pair is searched as well and the two match arrays are added (double search).

Settings the dissertation does not list
---------------------------------------
Table A.2 refers to WarpingSIMD [98] (Release Code6, Table A.1) for details. Two of its
behaviours are not in the table, and we follow the implementation: the edge filter comes before
the magnification (its ``WarpingSPSComputation`` magnifies the edge image), and double search is
on (the default of its test drivers, e.g. ``warpingSIMDSmallTest``: "compass acceleration, and
double search"). Table A.2 does switch fine search off, which those drivers turn on. Both
settings are fields of :class:`MinWarpingParams`; ``docs/experiments-pose.md`` measures them.
"""

from __future__ import annotations

import math
import threading
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numpy.typing import NDArray

from floorbot.errors import ImageFormatError, InputError
from floorbot.geometry import Pose2D, wrap_angle
from floorbot.vision import _minwarp_kernels as _k

__all__ = [
    "MinWarping",
    "MinWarpingParams",
    "MinWarpingResult",
    "PreparedImage",
    "RelativePose",
    "ScalePlaneStack",
]


@dataclass(frozen=True)
class MinWarpingParams:
    """Min-warping settings; defaults are Table A.2.

    Table A.2 also lists "Pixel scale 2310.72", "Scale-plane precision 8 bit" and "Search precision
    16 bit". The pixel scale is an internal fixed-point factor of the WarpingSIMD implementation
    [98] that the dissertation does not define; NSAD and NSADA are invariant to a common intensity
    scale, so we keep the edge values as exact 8-bit intensity differences (int16) instead. Scale
    planes are stored in 8 bit as in Table A.2; match sums are accumulated in int32 (wider than
    16 bit, which can overflow for w = 288 columns of up to 255 each).
    """

    image_width_px: int = 288  # unfolded image width w (Table A.2)
    image_height_px: int = 48  # unfolded image height (Table A.2)
    elevation_max_rad: float = math.radians(
        75.0
    )  # elevation of row 0; the last row is 0 (Table A.2)
    n_alpha: int = 96  # bearing steps n_alpha (Table A.2)
    n_psi: int = 96  # orientation steps n_psi (Table A.2)
    compass_search_fraction: float = 0.3  # n_psi search fraction (Table A.2); 1.0 = compass off
    # None: the sum compass [102]; q in (0, 1): WarpingSIMD's quantile compass (its default 0.2)
    compass_quantile: float | None = None
    restricted_search_fraction: float = 0.25  # alpha and psi range searched around a prediction
    post_scale: float = 227.552  # column distance in [0, 1] -> uint8 (Table A.2 "Post scale")
    n_scale_planes: int = 9  # Table A.2
    max_scale_factor: float = 2.0  # largest vertical scale factor (Table A.2)
    max_threshold: float = 2.5  # upper threshold of the last scale plane (Table A.2)
    rho_min: float = 0.0  # admissible rho = |SC|/|SL| range; Table A.2: 0-100 (= off)
    rho_max: float = 100.0
    interpolation: bool = False  # linear row interpolation when magnifying (Table A.2: off)
    fine_search: bool = False  # test the columns between coarse grid steps (Table A.2: off)
    double_search: bool = True  # also search the exchanged pair and average (WarpingSIMD default)
    edge_filter_first: bool = True  # edge filter, then magnify (WarpingSIMD's order)

    def __post_init__(self) -> None:
        src = "MinWarpingParams"
        w, h = self.image_width_px, self.image_height_px
        if w < 8 or h < 3:
            raise InputError(src, f"image size must be at least 8 x 3, got {w} x {h}")
        for name in ("n_alpha", "n_psi"):
            n = getattr(self, name)
            if n < 1 or w % n != 0:
                raise InputError(src, f"must divide image_width_px={w}, got {n}", field=name)
        if w % 2 != 0:
            raise InputError(src, f"must be even, got {w}", field="image_width_px")
        if not 0.0 < self.elevation_max_rad < math.pi / 2:
            raise InputError(src, "must be in (0, pi/2)", field="elevation_max_rad")
        for name in ("compass_search_fraction", "restricted_search_fraction"):
            f = getattr(self, name)
            if not 0.0 < f <= 1.0:
                raise InputError(src, f"must be in (0, 1], got {f}", field=name)
        q = self.compass_quantile
        if q is not None and not (isinstance(q, (int, float)) and 0.0 < q < 1.0):
            raise InputError(src, f"must be None or in (0, 1), got {q!r}", field="compass_quantile")
        if self.n_scale_planes < 1 or self.n_scale_planes % 2 != 1:
            raise InputError(
                src, f"must be odd and >= 1, got {self.n_scale_planes}", field="n_scale_planes"
            )
        if self.n_scale_planes > 1 and self.max_scale_factor <= 1.0:
            raise InputError(src, "must be > 1", field="max_scale_factor")
        if self.max_threshold < self.max_scale_factor:
            raise InputError(src, "must be >= max_scale_factor", field="max_threshold")
        if not 0.0 < self.post_scale <= 255.0:
            raise InputError(src, "must be in (0, 255]", field="post_scale")
        if not 0.0 <= self.rho_min < self.rho_max:
            raise InputError(src, "need 0 <= rho_min < rho_max", field="rho_min")
        if self.double_search and (
            self.psi_step_cols % self.alpha_step_cols != 0 or self.n_alpha % 2 != 0
        ):
            raise InputError(
                src,
                "double search needs an even n_alpha and a psi step that is a multiple of the "
                "alpha step",
                field="double_search",
            )
        if (h - 1) * 3 * 255 > np.iinfo(np.uint16).max:
            # per edge row |a - b| + ||a| - |b|| <= 510 + 255 must sum below 2**16
            raise InputError(src, f"at most 86 rows fit the 16-bit accumulator, got {h}")

    @property
    def column_step_rad(self) -> float:
        """Azimuth step of one image column, 2 pi / w."""
        return 2.0 * math.pi / self.image_width_px

    @property
    def alpha_step_cols(self) -> int:
        """Columns per bearing step, w / n_alpha."""
        return self.image_width_px // self.n_alpha

    @property
    def psi_step_cols(self) -> int:
        """Columns per orientation step, w / n_psi."""
        return self.image_width_px // self.n_psi

    @property
    def scale_factors(self) -> NDArray[np.float64]:
        """(K,) vertical scale factors, geometric and symmetric about 1, up to max_scale_factor."""
        half = (self.n_scale_planes - 1) // 2
        if half == 0:
            return np.ones(1)
        return self.max_scale_factor ** (np.arange(-half, half + 1) / half)

    @property
    def thresholds(self) -> NDArray[np.float64]:
        """(K,) upper sigma bounds of the planes: midpoints between factors, then max_threshold."""
        s = self.scale_factors
        return np.append(0.5 * (s[:-1] + s[1:]), self.max_threshold)

    @property
    def magnifications(self) -> NDArray[np.float64]:
        """(K//2 + 1,) magnifications m <= 1 used by ``prepare``: 1, then 1/s_k for s_k > 1."""
        s = self.scale_factors
        return 1.0 / s[(self.n_scale_planes - 1) // 2 :]

    @property
    def row_elevations_rad(self) -> NDArray[np.float64]:
        """(H,) elevation of each image row: elevation_max_rad at row 0, 0 at the last row."""
        h = self.image_height_px
        return self.elevation_max_rad * (h - 1 - np.arange(h)) / (h - 1)


@dataclass(frozen=True)
class RelativePose:
    """Planar relative pose of a current view with respect to a snapshot (scale unknown).

    Attributes
    ----------
    bearing_rad : float
        alpha: direction from the snapshot position to the current position, in the snapshot's
        robot frame (counter-clockwise from its forward axis), in [-pi, pi).
    orientation_rad : float
        psi: heading of the current view minus heading of the snapshot, in [-pi, pi).
    """

    bearing_rad: float
    orientation_rad: float

    def __post_init__(self) -> None:
        for name in ("bearing_rad", "orientation_rad"):
            v = getattr(self, name)
            if not np.isfinite(v):
                raise InputError("RelativePose", f"must be finite, got {v!r}", field=name)

    @classmethod
    def from_poses(cls, snapshot_in_world: Pose2D, current_in_world: Pose2D) -> RelativePose:
        """Ground truth from two world poses: ``alpha = atan2(R_S^T (p_C - p_S))``,
        ``psi = theta_C - theta_S``. The bearing of coincident positions is 0 by convention."""
        d = snapshot_in_world.inverse_transform_points(current_in_world.xy)
        bearing = math.atan2(d[1], d[0]) if np.hypot(d[0], d[1]) > 0 else 0.0
        return cls(
            float(wrap_angle(bearing)),
            float(wrap_angle(current_in_world.theta - snapshot_in_world.theta)),
        )

    def inverse(self) -> RelativePose:
        """The relative pose of the snapshot with respect to the current view (roles exchanged):
        ``alpha' = alpha + pi - psi``, ``psi' = -psi``."""
        return RelativePose(
            float(wrap_angle(self.bearing_rad + math.pi - self.orientation_rad)),
            float(wrap_angle(-self.orientation_rad)),
        )


@dataclass(frozen=True, eq=False)
class PreparedImage:
    """An unfolded image after the min-warping preprocessing (reusable across pairs).

    Attributes
    ----------
    edges : (M, 2 (H - 1), w) uint8
        For each magnification ``m`` of :attr:`MinWarpingParams.magnifications` (first m = 1):
        the vertical edge image ``e[r] = I_m[r + 1] - I_m[r]`` (rows 0 .. H-2, in 8-bit intensity
        units) split into its positive part ``max(e, 0)`` (first H-1 rows) and its negative part
        ``max(-e, 0)`` (last H-1 rows), so that ``e = e+ - e-`` and ``|e| = e+ + e-``.
    abs_sums : (M, w) int32
        Column sums of ``|e|`` (the NSAD / NSADA denominators).
    """

    edges: NDArray[np.uint8]
    abs_sums: NDArray[np.int32]

    @property
    def edge_images(self) -> NDArray[np.int16]:
        """(M, H - 1, w) int16 signed edge images ``e = e+ - e-``."""
        rows = self.edges.shape[1] // 2
        return self.edges[:, :rows].astype(np.int16) - self.edges[:, rows:].astype(np.int16)

    @cached_property
    def column_groups(self) -> NDArray[np.uint8]:
        """(M, G, 18, L, 8) uint8 grouped column layout of the edges, computed once on first use.

        Column j of magnification m holds its H-1 values ``e+``, its H-1 values ``e-`` and its
        H-1 values ``|e|``, then zeros, as 18 words of 8 bytes; ``L`` consecutive columns (8
        where numba targets AVX-512BW, else 4) form a group, in which word c of all L columns is
        contiguous (the layout of the ``vpsadbw`` column-distance kernel; for images of at most
        49 rows; ``G = ceil(w / L)``, padding columns zero).
        """
        m, rows2, w = self.edges.shape
        if not _k.fits_column_groups(rows2 // 2):
            raise ImageFormatError(
                "PreparedImage",
                f"grouped column layout holds at most 49 rows, got {rows2 // 2 + 1}",
            )
        lanes = _k.SAD_LANES
        groups = _k.aligned_empty((m, -(-w // lanes), _k.COLUMN_WORDS, lanes, 8), np.uint8)
        _k.column_groups(self.edges, groups)
        return groups


@dataclass(frozen=True, eq=False)
class ScalePlaneStack:
    """Column distances of one image pair (the "column distances" phase of Table 3.9).

    Attributes
    ----------
    shuffled : (J K, w, step, n_alpha) uint8
        The distances in search layout, ``step = w / n_alpha``: ``shuffled[k, delta, res, q] =
        d_k(i, (i + delta) mod w)`` for snapshot column ``i = res + step q`` (k < K), so that the
        snapshot columns of all bearings of one template column are contiguous; followed by
        window minima over 2, 4, ... 2**(J-1) consecutive deltas (planes ``j K + k``, J = 4
        levels; a search-time speed-up: a run of template entries on one plane costs one or two
        reads).
    swapped_shuffled : ndarray or None
        The same for the exchanged pair (double search only).
    """

    shuffled: NDArray[np.uint8]
    swapped_shuffled: NDArray[np.uint8] | None = None

    def _forget_natural_order(self) -> None:
        """Drop the cached :attr:`distances` / :attr:`swapped` copies (the buffers are about to
        be overwritten by ``MinWarping.scale_plane_stack(..., out=self)``)."""
        self.__dict__.pop("distances", None)
        self.__dict__.pop("swapped", None)

    @cached_property
    def distances(self) -> NDArray[np.uint8]:
        """(K, w, w) uint8 ``distances[k, delta, i] = d_k(i, (i + delta) mod w)``: distance of
        snapshot column ``i`` and current-view column ``(i + delta) mod w`` at relative vertical
        scale ``s_k`` (current view seen ``s_k`` times farther away), post-scaled to 0..255."""
        return _natural_order(self.shuffled)

    @cached_property
    def swapped(self) -> NDArray[np.uint8] | None:
        """(K, w, w) uint8 :attr:`distances` of the exchanged pair (double search only)."""
        return None if self.swapped_shuffled is None else _natural_order(self.swapped_shuffled)


def _natural_order(shuffled: NDArray[np.uint8]) -> NDArray[np.uint8]:
    """(K, w, w) copy of the first K planes of a search-layout stack, columns in natural order."""
    n_k = shuffled.shape[0] // WINDOW_LEVELS
    base = shuffled[:n_k]
    w = base.shape[1]
    return np.ascontiguousarray(base.transpose(0, 1, 3, 2)).reshape(n_k, w, w)


@dataclass(frozen=True)
class MinWarpingResult:
    """Min-warping estimate (see the module docstring for the sign conventions).

    Attributes
    ----------
    orientation_rad : float
        psi, heading of the current view relative to the snapshot, in [-pi, pi).
    bearing_rad : float
        alpha, direction from snapshot to current position in the snapshot frame, in [-pi, pi).
    match_value : float
        Mean over the informative columns of the best column distance at the estimate (average of
        NSAD and NSADA, in [0, 1]); lower is a better match. Usable as an image distance.
    match_raw : float
        The minimal match sum in post-scaled 8-bit units, an integer (for double search the mean
        of both sums, possibly a half-integer).
    alpha_col, psi_col : int
        The estimate as column offsets (bearing = alpha_col * 2 pi / w, likewise psi).
    n_hypotheses : int
        Number of (alpha, psi) hypotheses evaluated on the coarse grid.
    """

    orientation_rad: float
    bearing_rad: float
    match_value: float
    match_raw: float
    alpha_col: int
    psi_col: int
    n_hypotheses: int

    @property
    def relative_pose(self) -> RelativePose:
        """The estimate as a :class:`RelativePose`."""
        return RelativePose(self.bearing_rad, self.orientation_rad)


@dataclass(frozen=True, eq=False)
class _Template:
    """Template entries (for single hypotheses) and their run decomposition (for the search)."""

    start: NDArray[np.int64]
    length: NDArray[np.int64]
    y: NDArray[np.int64]
    k: NDArray[np.int64]
    n_informative: int
    read_start: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, np.int64))
    read_length: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, np.int64))
    read_y: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, np.int64))
    read_plane: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, np.int64))
    read_res: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, np.int64))


# window minima over 1, 2, 4 consecutive parallaxes: 5 346 reads per orientation. A fourth level
# (windows of 8, 3 916 reads) costs more in writing the larger stack than it saves in reads
# (homing medians 3-4 % higher, docs/vision-minwarp.md)
WINDOW_LEVELS = 3


def _window_reads(y_lo: int, n: int, k: int, n_planes: int) -> list[tuple[int, int]]:
    """Cover parallaxes y_lo .. y_lo + n - 1 of plane k by windows of 2**j (j < WINDOW_LEVELS).

    Returns (first parallax, plane index j K + k) pairs; windows may overlap (min is idempotent).
    """
    top = WINDOW_LEVELS - 1
    if n >= 1 << top:
        size, j = 1 << top, top
    else:
        j = n.bit_length() - 1
        size = 1 << j
    offsets = list(range(0, n - size + 1, size))
    if offsets[-1] != n - size:
        offsets.append(n - size)
    return [(y_lo + o, j * n_planes + k) for o in offsets]


def _build_template(p: MinWarpingParams) -> _Template:
    """Admissible (parallax y, scale plane k) pairs per relative column x (min-warping-notes.md).

    For ``x in (0, w/2)`` the parallax runs y = 0, 1, 2, ... columns (``x + y < pi``), for
    ``x in (w/2, w)`` y = 0, -1, -2, ...; each step has ``sigma = sin x / sin(x + y)`` (relative
    scale ``|CL| / |SL|``) and ``rho = sin y / sin(x + y)``; entries with rho outside
    ``[rho_min, rho_max]`` are skipped, and the column ends at the first sigma above the last
    threshold. sigma maps to the first plane whose threshold is >= sigma. x = 0 and x = w/2 carry no
    information and stay empty.
    """
    w = p.image_width_px
    dth = p.column_step_rad
    thr = p.thresholds
    starts: list[int] = []
    lengths: list[int] = []
    ys: list[int] = []
    ks: list[int] = []
    for x in range(w):
        starts.append(len(ys))
        if x == 0 or 2 * x == w:
            lengths.append(0)
            continue
        direction = 1 if 2 * x < w else -1
        height = (abs(2 * x - w) + 1) // 2
        n = 0
        for j in range(height):
            iy = direction * j
            s = math.sin((x + iy) * dth)
            sigma = math.sin(x * dth) / s
            rho = math.sin(iy * dth) / s
            if not p.rho_min <= rho <= p.rho_max:
                continue
            if sigma > thr[-1]:
                break
            ys.append(iy)
            ks.append(int(np.searchsorted(thr, sigma, side="left")))
            n += 1
        lengths.append(n)
    length = np.asarray(lengths, np.int64)
    # runs of entries with one plane and consecutive parallaxes -> window reads
    r_start: list[int] = []
    r_len: list[int] = []
    reads: list[tuple[int, int]] = []
    for x in range(w):
        r_start.append(len(reads))
        e0, e1 = starts[x], starts[x] + lengths[x]
        e = e0
        while e < e1:
            f = e + 1
            while f < e1 and ks[f] == ks[e] and abs(ys[f] - ys[f - 1]) == 1:
                f += 1
            reads += _window_reads(min(ys[e], ys[f - 1]), f - e, ks[e], p.n_scale_planes)
            e = f
        r_len.append(len(reads) - r_start[-1])
    return _Template(
        start=np.asarray(starts, np.int64),
        length=length,
        y=np.asarray(ys, np.int64),
        k=np.asarray(ks, np.int64),
        n_informative=int(np.count_nonzero(length)),
        read_start=np.asarray(r_start, np.int64),
        read_length=np.asarray(r_len, np.int64),
        read_y=np.asarray([r[0] for r in reads], np.int64),
        read_plane=np.asarray([r[1] for r in reads], np.int64),
        read_res=np.repeat(np.arange(w) % p.alpha_step_cols, r_len).astype(np.int64),
    )


class MinWarping:
    """Min-warping relative-pose estimator (Section 3.2.2).

    Parameters
    ----------
    params : MinWarpingParams
        Settings, Table A.2 by default.

    Examples
    --------
    >>> mw = MinWarping()
    >>> node = mw.prepare(snapshot_image)          # doctest: +SKIP
    >>> res = mw.estimate(mw.prepare(current_image), node)  # doctest: +SKIP
    >>> res.orientation_rad, res.bearing_rad       # doctest: +SKIP
    """

    def __init__(self, params: MinWarpingParams | None = None) -> None:
        self.params = params if params is not None else MinWarpingParams()
        p = self.params
        self._template = _build_template(p)
        half = (p.n_scale_planes - 1) // 2
        ks = np.arange(p.n_scale_planes)
        # plane k < half: snapshot magnified by s_k = 1 / s_{2 half - k} (index half - k);
        # plane k > half: current view magnified by 1 / s_k (index k - half).
        self._plane_s = np.where(ks < half, half - ks, 0).astype(np.int64)
        self._plane_c = np.where(ks > half, ks - half, 0).astype(np.int64)
        self._row_tables = [self._source_rows(m) for m in p.magnifications]
        # (M, R) nearest source rows of the magnified images, in the edge image (R = H - 1) or,
        # with edge_filter_first=False, in the intensity image (R = H)
        self._source_row_table = np.stack([lo for lo, _, _ in self._row_tables])
        # (M, H - 1) rows of a stack of M magnified edge images, one after the other
        self._edge_rows = np.arange(len(self._row_tables) * (p.image_height_px - 1)).reshape(
            len(self._row_tables), p.image_height_px - 1
        )
        # compass kernel's rank: -1 for the sum compass, else WarpingSIMD's quantile element
        # int(q (w - 1)) of the w zero-parallax column minima
        q = p.compass_quantile
        self._compass_rank = -1 if q is None else int(q * (p.image_width_px - 1))
        # per-thread scale-plane stack reused by estimate() (no page faults per call)
        self._scratch = threading.local()
        # the vpsadbw kernel where it compiles and a column fits the grouped layout (bit-identical)
        self._sad_kernel = _k.sad_kernel_available() and _k.fits_column_groups(
            p.image_height_px - 1
        )

    def __getstate__(self) -> dict[str, object]:
        state = self.__dict__.copy()
        del state["_scratch"]  # a thread-local buffer; not picklable, rebuilt on unpickling
        return state

    def __setstate__(self, state: dict[str, object]) -> None:
        self.__dict__.update(state)
        self._scratch = threading.local()

    # ------------------------------------------------------------------ preprocessing
    def _source_rows(
        self, m: float
    ) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.float32]]:
        """Source row (floor, ceil, fraction) of each target row for magnification m <= 1.

        A target row at elevation gamma takes the value at elevation ``atan(m tan gamma)``, which
        is never above gamma, so every source lies inside the image. The rows are those of the
        unfolded image, or with ``edge_filter_first`` those of its edge image: edge row ``r``
        (``I[r + 1] - I[r]``) lies at the elevation of image row ``r + 1`` (WarpingSIMD lowers the
        horizon index by one after filtering), so the horizon stays the last row.
        """
        p = self.params
        h = p.image_height_px
        first = 1 if p.edge_filter_first else 0
        n = h - first
        gamma = p.row_elevations_rad[first:]
        src_gamma = np.arctan(m * np.tan(gamma))
        pos = (h - 1) * (1.0 - src_gamma / p.elevation_max_rad) - first
        pos = np.clip(pos, 0.0, n - 1)
        if not p.interpolation:
            nearest = np.rint(pos).astype(np.int64)
            return nearest, nearest, np.zeros(n, np.float32)
        lo = np.floor(pos).astype(np.int64)
        hi = np.minimum(lo + 1, n - 1)
        return lo, hi, (pos - lo).astype(np.float32)

    def prepare(self, unfolded_image: NDArray[np.uint8]) -> PreparedImage:
        """Edge-filter and magnify an unfolded image (Section 3.2.2.2).

        Parameters
        ----------
        unfolded_image : (H, w) uint8
            Histogram-equalized unfolded panorama (Section 3.2.2.2).

        Returns
        -------
        PreparedImage
            Edge images for all magnifications ``m`` (first the original, m = 1). The image is
            filtered with the vertical edge filter ``e[r] = I[r + 1] - I[r]`` and the edge image
            is magnified about the horizon in ``tan(elevation)`` (nearest source row, or linear
            interpolation if ``params.interpolation``), in WarpingSIMD's order [98]. With
            ``params.edge_filter_first=False`` the intensity image is magnified first and then
            filtered, so that an intensity step stays one edge row in every magnification.
        """
        p = self.params
        img = np.asarray(unfolded_image)
        shape = (p.image_height_px, p.image_width_px)
        if img.dtype != np.uint8:
            raise ImageFormatError("unfolded_image", f"dtype must be uint8, got {img.dtype}")
        if img.shape != shape:
            raise ImageFormatError("unfolded_image", f"shape must be {shape}, got {img.shape}")
        rows = p.image_height_px - 1
        n_mag = len(self._row_tables)
        edges = np.empty((n_mag, 2 * rows, p.image_width_px), np.uint8)
        abs_sums = np.empty((n_mag, p.image_width_px), np.int32)
        table = self._source_row_table
        # the rows to magnify: the edge image's (H - 1, w), or the intensities' (H, w)
        intensities = img.astype(np.int16)
        src = np.diff(intensities, axis=0) if p.edge_filter_first else intensities
        if p.edge_filter_first and not p.interpolation:
            # the default: the kernel reads the magnified rows of the edge image directly
            _k.magnified_edges(src, table, edges, abs_sums)
            return PreparedImage(edges=edges, abs_sums=abs_sums)
        if p.interpolation:
            mags = np.empty((n_mag, table.shape[1], p.image_width_px), np.int16)
            for m_idx, (lo, hi, frac) in enumerate(self._row_tables):
                f = frac[:, None]
                mags[m_idx] = np.rint(src[lo] * (1.0 - f) + src[hi] * f)
        else:
            mags = src[table]  # (M, H, w) magnified intensity images
        if not p.edge_filter_first:
            mags = np.diff(mags, axis=1)  # the edge filter of each magnified image
        flat = np.ascontiguousarray(mags).reshape(n_mag * rows, p.image_width_px)
        _k.magnified_edges(flat, self._edge_rows, edges, abs_sums)
        return PreparedImage(edges=edges, abs_sums=abs_sums)

    def _check_prepared(self, image: PreparedImage, name: str) -> None:
        p = self.params
        shape = (len(self._row_tables), 2 * (p.image_height_px - 1), p.image_width_px)
        if not isinstance(image, PreparedImage):
            raise InputError(name, f"expected a PreparedImage, got {type(image).__name__}")
        if image.edges.shape != shape or image.edges.dtype != np.uint8:
            raise ImageFormatError(
                name, f"prepared with other parameters: edges {image.edges.shape}, need {shape}"
            )

    # ------------------------------------------------------------------ column distances
    def scale_plane_stack(
        self,
        current: PreparedImage,
        snapshot: PreparedImage,
        out: ScalePlaneStack | None = None,
    ) -> ScalePlaneStack:
        """Distances of all column pairs at all scale planes (Section 3.2.2.1, Table 3.9).

        The column distance of edge columns a (snapshot) and b (current view), after magnifying
        one of them for plane k, is the mean of

        * NSAD  = sum_r |a_r - b_r| / (sum_r |a_r| + sum_r |b_r|)  and
        * NSADA = sum_r ||a_r| - |b_r|| / (sum_r |a_r| + sum_r |b_r|),

        both in [0, 1] (0 when both columns are edge-free), stored as
        ``min(255, round(post_scale * d))`` in 8 bit. For s_k > 1 the current view's column is
        magnified by 1/s_k, for s_k < 1 the snapshot's by s_k (only magnification, m <= 1).

        ``out``, a stack returned by an earlier call of this estimator, is overwritten and
        returned instead of allocating a new one (WarpingSIMD allocates its stacks once, too):
        fresh 2.2 MB arrays cost page faults on every call. The earlier stack's values are gone.
        """
        self._check_prepared(current, "current")
        self._check_prepared(snapshot, "snapshot")
        p = self.params
        w = p.image_width_px
        n_k, step, n_a = p.n_scale_planes, p.alpha_step_cols, p.n_alpha
        shape = (WINDOW_LEVELS * n_k, w, step, n_a)
        if out is None:
            shuffled = _k.aligned_empty(shape, np.uint8)
            swapped = _k.aligned_empty(shape, np.uint8) if p.double_search else None
        else:
            if not isinstance(out, ScalePlaneStack):
                raise InputError("out", f"expected a ScalePlaneStack, got {type(out).__name__}")
            if out.shuffled.shape != shape or (out.swapped_shuffled is None) == p.double_search:
                raise InputError("out", "stack of an estimator with other parameters")
            shuffled, swapped = out.shuffled, out.swapped_shuffled
            out._forget_natural_order()
        self._distances(current, snapshot, shuffled, swapped)
        return out if out is not None else ScalePlaneStack(shuffled, swapped)

    def _distances(
        self,
        current: PreparedImage,
        snapshot: PreparedImage,
        out: NDArray[np.uint8],
        swapped: NDArray[np.uint8] | None = None,
    ) -> None:
        """Fill the stack ``out`` (J K, w, step, n_alpha) in search layout, window minima
        included, and ``swapped`` (same shape), if given, with the exchanged pair's stack.

        The ``vpsadbw`` kernel writes everything in one pass; after the portable kernel,
        ``window_minima`` and ``swap_stack`` complete the stacks.
        """
        p = self.params
        w, step, n_a, n_k = p.image_width_px, p.alpha_step_cols, p.n_alpha, p.n_scale_planes
        post_scale = np.float32(p.post_scale)
        s_sums = snapshot.abs_sums.astype(np.float32)
        c_sums = current.abs_sums.astype(np.float32)
        if self._sad_kernel:
            _k.column_distances_sad(
                snapshot.column_groups,
                s_sums,
                current.column_groups,
                c_sums,
                self._plane_s,
                self._plane_c,
                post_scale,
                out,
                out[:0] if swapped is None else swapped,  # empty: no exchanged pair's stack
            )
            return
        sps = np.empty((n_k, w, w), np.uint8)
        _k.column_distances(
            snapshot.edges,
            s_sums,
            np.concatenate([current.edges, current.edges], axis=2),
            np.concatenate([c_sums, c_sums], axis=1),
            self._plane_s,
            self._plane_c,
            post_scale,
            sps,
        )
        out[:n_k] = sps.reshape(n_k, w, n_a, step).transpose(0, 1, 3, 2)
        _k.window_minima(out, n_k)
        if swapped is not None:
            _k.swap_stack(out[:n_k], swapped[:n_k])
            _k.window_minima(swapped, n_k)

    # ------------------------------------------------------------------ search
    def _window(self, center_rad: float, n: int, step_rad: float) -> tuple[int, int]:
        """(start index, count) of the restricted window of n grid steps centred on an angle."""
        count = max(1, round(self.params.restricted_search_fraction * n))
        center = round(float(wrap_angle(center_rad)) / step_rad) % n
        return (center - count // 2) % n, count

    def _grid_search(
        self,
        shuf: NDArray[np.uint8],
        psi_cols: NDArray[np.int64],
        alpha_start: int | NDArray[np.int64],
        n_a: int,
    ) -> NDArray[np.int32]:
        """Match values (len(psi_cols), n_a) of the bearings ``alpha_start + a`` (mod n_alpha),
        ``alpha_start`` one start for all orientations or one per orientation."""
        t = self._template
        if np.ndim(alpha_start) == 0:
            starts = np.full(psi_cols.shape, alpha_start, np.int64)
        else:  # a writable contiguous int64 copy: one numba specialization for every caller
            starts = np.array(alpha_start, np.int64)
            assert starts.shape == psi_cols.shape, "one bearing window start per orientation"
        out = np.empty((len(psi_cols), n_a), np.int32)
        _k.search(
            shuf,
            t.read_start,
            t.read_length,
            t.read_y,
            t.read_plane,
            t.read_res,
            psi_cols,
            starts,
            n_a,
            out,
        )
        return out

    def search(
        self, stack: ScalePlaneStack, prediction: RelativePose | None = None
    ) -> MinWarpingResult:
        """Find the hypothesis (alpha, psi) with the lowest match value (Section 3.2.2.1).

        ``match(alpha, psi) = sum_i min_{(y, k) in T[i - alpha]} d_k(i, i + y - psi)`` over snapshot
        columns i (column units, modulo w).

        Without ``prediction`` all ``n_alpha`` bearings are searched for the fraction
        ``compass_search_fraction`` of the ``n_psi`` orientations with the lowest visual-compass
        value ``sum_i min_k d_k(i, i - psi)`` (compass acceleration; orientations tied with the
        last one kept are searched too; ``compass_quantile`` q replaces the sum by the
        ``int(q (w - 1))``-th smallest column minimum). With ``prediction`` (the
        expected relative pose, from the particle filter) the compass is not used and only
        ``restricted_search_fraction`` of the bearing and of the orientation range, centred on the
        prediction, is searched (Section 3.2.2.1, the cleaning robot's variant).

        Double search (``params.double_search``) adds the match of the exchanged pair at the
        corresponding hypothesis ``(alpha + pi - psi, -psi)``; fine search (``params.fine_search``)
        then tests every column offset between the coarse grid points around the optimum.
        Ties go to the first hypothesis in (psi, alpha) order, so results are deterministic.
        """
        p = self.params
        t = self._template
        w = p.image_width_px
        sa, sp = p.alpha_step_cols, p.psi_step_cols
        if prediction is None:
            alpha_start, n_a = 0, p.n_alpha
            psi_idx = np.arange(p.n_psi, dtype=np.int64)
            n_keep = math.ceil(p.compass_search_fraction * p.n_psi - 1e-9)
            if n_keep < p.n_psi:
                comp = np.empty(p.n_psi, np.int32)
                _k.compass(stack.shuffled, p.n_scale_planes, psi_idx * sp, self._compass_rank, comp)
                # WarpingSIMD's getCompassIndices: every orientation whose compass value is at
                # most the n_keep-th smallest, so ties at the cut are all searched
                cut = np.partition(comp, n_keep - 1)[n_keep - 1]
                psi_idx = np.flatnonzero(comp <= cut).astype(np.int64, copy=False)
        else:
            if not isinstance(prediction, RelativePose):
                raise InputError(
                    "prediction", f"expected a RelativePose, got {type(prediction).__name__}"
                )
            alpha_start, n_a = self._window(
                prediction.bearing_rad, p.n_alpha, sa * p.column_step_rad
            )
            p0, n_p = self._window(prediction.orientation_rad, p.n_psi, sp * p.column_step_rad)
            psi_idx = (p0 + np.arange(n_p, dtype=np.int64)) % p.n_psi
        psi_cols = psi_idx * sp
        match = self._grid_search(stack.shuffled, psi_cols, alpha_start, n_a).astype(np.int64)
        alpha_idx = (alpha_start + np.arange(n_a)) % p.n_alpha
        if p.double_search:
            assert stack.swapped_shuffled is not None, "stack computed without double search"
            # hypothesis (a, psi) <-> exchanged (a + n_alpha/2 - psi/sa, -psi): per psi, the
            # exchanged pair's bearings are the window from alpha_start + n_alpha/2 - psi/sa
            starts2 = (alpha_start + p.n_alpha // 2 - psi_cols // sa) % p.n_alpha
            m2 = self._grid_search(stack.swapped_shuffled, (-psi_cols) % w, starts2, n_a)
            match = match + m2
        flat = int(np.argmin(match))
        pi_, ai = divmod(flat, n_a)
        best = int(match[pi_, ai])
        j_alpha = int(alpha_idx[ai]) * sa
        j_psi = int(psi_cols[pi_])
        if p.fine_search:
            j_alpha, j_psi, best = self._fine_search(stack, j_alpha, j_psi, best)
        n_sums = 2 if p.double_search else 1
        return MinWarpingResult(
            orientation_rad=float(wrap_angle(j_psi * p.column_step_rad)),
            bearing_rad=float(wrap_angle(j_alpha * p.column_step_rad)),
            match_value=best / (n_sums * p.post_scale * t.n_informative),
            match_raw=best / n_sums,
            alpha_col=j_alpha % w,
            psi_col=j_psi % w,
            n_hypotheses=int(match.size),
        )

    def match_at(self, stack: ScalePlaneStack, alpha_col: int, psi_col: int) -> float:
        """Match value of one hypothesis given as column offsets, in the units of
        :attr:`MinWarpingResult.match_raw` (double search: mean of both sums)."""
        n_sums = 2 if self.params.double_search else 1
        return self._match_sum(stack, alpha_col, psi_col) / n_sums

    def _match_sum(self, stack: ScalePlaneStack, alpha_col: int, psi_col: int) -> int:
        """Match sum at full column resolution (double search: sum of both sums)."""
        t = self._template
        w = self.params.image_width_px
        total = int(
            _k.match_at(stack.shuffled, t.start, t.length, t.y, t.k, alpha_col % w, psi_col % w)
        )
        if self.params.double_search:
            swapped = stack.swapped_shuffled
            assert swapped is not None, "stack computed without double search"
            a2 = (alpha_col + w // 2 - psi_col) % w
            total += int(_k.match_at(swapped, t.start, t.length, t.y, t.k, a2, (-psi_col) % w))
        return total

    def _fine_search(
        self, stack: ScalePlaneStack, j_alpha: int, j_psi: int, best: int
    ) -> tuple[int, int, int]:
        p = self.params
        w = p.image_width_px
        ra, rp = p.alpha_step_cols - 1, p.psi_step_cols - 1
        best_a, best_p = j_alpha, j_psi
        for dp in range(-rp, rp + 1):
            for da in range(-ra, ra + 1):
                if da == 0 and dp == 0:
                    continue
                v = self._match_sum(stack, j_alpha + da, j_psi + dp)
                if v < best:
                    best, best_a, best_p = v, j_alpha + da, j_psi + dp
        return best_a % w, best_p % w, best

    # ------------------------------------------------------------------ all together
    def estimate(
        self,
        current: PreparedImage,
        snapshot: PreparedImage,
        prediction: RelativePose | None = None,
    ) -> MinWarpingResult:
        """Estimate the relative pose of ``current`` with respect to ``snapshot``.

        Parameters
        ----------
        current, snapshot : PreparedImage
            Outputs of :meth:`prepare`.
        prediction : RelativePose, optional
            Expected relative pose (e.g. from the particle filter, Section 2.5.2); enables the
            restricted search instead of compass acceleration.

        Returns
        -------
        MinWarpingResult
            ``orientation_rad`` = theta_current - theta_snapshot, ``bearing_rad`` = direction from
            the snapshot to the current position in the snapshot's frame.

        The stack is computed into a per-thread buffer that later calls reuse
        (:meth:`scale_plane_stack` with ``out``); call :meth:`scale_plane_stack` to keep it.
        """
        scratch = getattr(self._scratch, "stack", None)
        stack = self.scale_plane_stack(current, snapshot, out=scratch)
        self._scratch.stack = stack
        return self.search(stack, prediction)
