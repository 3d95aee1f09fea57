"""The relative-pose comparison of Chapter 3 (``floorbot eval pose``; Sections 3.2.4 and 3.3).

Protocol
--------
* **Pairs** (Section 3.2.1): per database ``n_pairs`` random ordered image pairs (snapshot,
  current), and per day-night database pair (``LabD``-``LabN``, ``OfficeD``-``OfficeN``)
  ``n_pairs`` random cross-database pairs, each a day-night or a night-day combination with equal
  probability. The pairs depend only on the seed and the database sizes, so every method and both
  resolutions see the same pairs ("for any given database, the same set of image pairs is used for
  all experiments").
* **Methods** (Table 3.1): ``<feature> two-point`` and ``<feature> five-point`` for ORB-500,
  ORB-1500, SIFT, SURF, BRISK on the raw fisheye images at full and half resolution (masked below
  the horizon, Section 3.2.3.1), and ``Min-warping`` on the unfolded half-resolution images (its
  rows in the full-resolution tables are the half-resolution ones, as in the dissertation). SURF is
  reported as unavailable where OpenCV lacks it (the non-free module is not in the pip wheels).
* **Errors** (Section 3.2.4.1): orientation and bearing errors in the floor plane
  (:mod:`floorbot.experiments.pose_metrics`); the bearing is excluded below 5 cm. A pair for which
  a method gives no estimate (too few features or matches, only degenerate RANSAC samples) is
  recorded with its reason and counted as a failure; it is left out of the error statistics, which
  therefore come with failure counts. Min-warping always finds a best hypothesis; only an image
  pair without any vertical edge (e.g. a black image) is recorded as ``no-estimate:textureless``.
* **Times** (Section 3.2.4.2): single-core wall-clock times per phase — feature extraction (incl.
  the bearing vectors), matching, RANSAC; unfolding + preprocessing, column distances (scale-plane
  stack), search. "Homing" = preprocessing of the current image + estimation for the pair (the
  snapshot's preprocessing is cached, Section 3.3.2). Workers run OpenCV and numba single-threaded.
* **Tilt** (Section 3.2.4.3, Figure 3.18): the current view is tilted by 0.2°-3.0° in the four
  cardinal directions; for the feature methods the current bearings are rotated, for min-warping
  the current image is unfolded with the tilted mapping (both unfoldings bilinear, footnote 6).
* **Vector fields** (Figures 3.26/3.29): bearings from every location of ``OfficeD`` (and of
  ``OfficeN``) with the reference's heading to the reference image near grid position (5, 5).
* **LM refinement** (Tables 3.4/3.12): optionally every feature estimate is repeated with the same
  RANSAC seed and Levenberg-Marquardt refinement of the consensus set.

Every estimate is one row of a per-pair table (:class:`PairTable`, ``pairs.csv``); all tables
and figures are derived from it. Pairs are evaluated in chunks through joblib (``n_jobs =
workers``; a dask cluster can run them through joblib's dask backend). Each estimate has its own
RNG seed (derived from the run seed and the pair/method/tilt indices), so results do not depend on
the number of workers or the chunking.
"""

from __future__ import annotations

import contextlib
import csv
import io
import math
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict, dataclass, field, replace
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from joblib import Parallel, delayed
from numpy.typing import NDArray

from floorbot.errors import EstimationFailure, InputError
from floorbot.experiments.imagedb import ImageDatabase
from floorbot.experiments.pose_metrics import (
    MIN_BEARING_DISTANCE_M,
    angular_error,
    relative_pose_truth,
    sample_pairs,
)
from floorbot.experiments.posedb import BASES, DAY_NIGHT, build_databases, open_database
from floorbot.experiments.report import side_by_side
from floorbot.experiments.thesis import ThesisTable

if TYPE_CHECKING:
    from floorbot.vision.minwarp import MinWarpingParams

MINWARP = "Min-warping"
MINWARP_FULL = "Min-warping, full search"  # compass acceleration off (evidence row, our addition)
MINWARP_METHODS: tuple[str, ...] = (MINWARP, MINWARP_FULL)
ESTIMATORS: tuple[str, ...] = ("two-point", "five-point")
FEATURE_METHODS: tuple[str, ...] = ("ORB-500", "ORB-1500", "SIFT", "SURF", "BRISK")
UNAVAILABLE_NOTE = "unavailable (non-free, not in pip OpenCV)"
CONDITIONS: tuple[str, ...] = ("same_db", "day_night")


def method_label(feature: str, estimator: str) -> str:
    """The Table 3.1 row name, e.g. ``"ORB-500 two-point"``."""
    return f"{feature} {estimator}"


def _default_tilts() -> tuple[float, ...]:
    return tuple(round(0.2 * k, 1) for k in range(1, 16))


@dataclass(frozen=True)
class PoseEvalParams:
    """Settings of the Chapter 3 evaluation (defaults: the dissertation's protocol).

    ``min_warping_full_search`` adds the row ``Min-warping, full search``: the same scale-plane
    stacks searched over all ``n_psi`` orientations instead of the compass-selected 30 % (our
    addition, evidence for what compass acceleration costs on the rendered rooms; main pairs
    only, not the tilt and vector-field experiments).

    ``min_warping_params`` replaces the min-warping settings (default
    :class:`~floorbot.vision.minwarp.MinWarpingParams`: Table A.2, with WarpingSIMD's double
    search and edge-filter order), e.g. for the ablation of ``docs/experiments-pose.md``.

    ``feature_methods`` are Table 3.1's by default; ``"BRISK-2.4"``
    (:data:`~floorbot.vision.features.LEGACY_FEATURE_METHODS`: BRISK with OpenCV 2.4's detector,
    emulated) may be added for comparison; its rows have no dissertation values.

    ``five_point_pairs`` limits the five-point estimators to the first pairs of every pair set
    (``None``: all); ``tilt_pairs`` pairs per database enter the tilt experiment (the dissertation
    used all 10 000; our default of 500 keeps the 60 tilts affordable). ``min_bin_count`` is the
    Figure 3.7 rule (bins with fewer pairs are dropped).
    """

    n_pairs: int = 10_000  # per database and per day-night database pair (Section 3.2.1)
    resolutions: tuple[str, ...] = ("full", "half")
    feature_methods: tuple[str, ...] = FEATURE_METHODS
    estimators: tuple[str, ...] = ESTIMATORS
    min_warping: bool = True
    min_warping_resolution: str = "half"  # Section 3.2.4.2
    min_warping_full_search: bool = True  # also search every orientation (no compass)
    min_warping_params: MinWarpingParams | None = None  # None: MinWarpingParams() (Table A.2)
    max_trials: int = 1000  # RANSAC iteration limit (Section 3.2.3.2)
    residual_threshold: float = 3e-5  # ε (Section 3.2.3.2)
    five_point_pairs: int | None = None
    refine: bool = True  # also run LM refinement (Tables 3.4, 3.12), full resolution only
    tilt_deg: tuple[float, ...] = field(default_factory=_default_tilts)  # Section 3.3.3
    tilt_directions_deg: tuple[float, ...] = (0.0, 90.0, 180.0, 270.0)
    tilt_feature_method: str = "ORB-1500"
    tilt_estimators: tuple[str, ...] = ESTIMATORS
    tilt_resolution: str = "full"
    tilt_pairs: int = 500
    vector_fields: bool = True
    vector_field_estimators: tuple[str, ...] = ESTIMATORS
    bin_m: float = 0.10
    min_bin_count: int = 100
    chunk_size: int = 25
    seed: int = 0

    def __post_init__(self) -> None:
        src = "PoseEvalParams"
        if self.n_pairs < 1:
            raise InputError(src, f"must be >= 1, got {self.n_pairs}", "n_pairs")
        for r in (*self.resolutions, self.min_warping_resolution, self.tilt_resolution):
            if r not in ("full", "half"):
                raise InputError(src, f"resolution must be 'full' or 'half', got {r!r}")
        for e in (*self.estimators, *self.vector_field_estimators, *self.tilt_estimators):
            if e not in ESTIMATORS:
                raise InputError(src, f"unknown estimator {e!r}; known: {', '.join(ESTIMATORS)}")
        from floorbot.vision.features import known_feature_methods

        known = known_feature_methods()
        for m in self.feature_methods:
            if m not in known:
                raise InputError(src, f"unknown feature method {m!r}; known: {', '.join(known)}")
        if self.chunk_size < 1:
            raise InputError(src, "must be >= 1", "chunk_size")
        if self.min_warping_params is not None:
            from floorbot.vision.minwarp import MinWarpingParams

            if not isinstance(self.min_warping_params, MinWarpingParams):
                raise InputError(
                    src,
                    f"expected MinWarpingParams, got {type(self.min_warping_params).__name__}",
                    "min_warping_params",
                )
        if self.tilt_deg and self.tilt_resolution not in self.resolutions:
            raise InputError(
                src,
                f"{self.tilt_resolution!r} is not among the evaluated resolutions "
                f"{self.resolutions}",
                "tilt_resolution",
            )

    @classmethod
    def quick(cls) -> PoseEvalParams:
        """The ``--quick`` smoke run: half resolution, 30 pairs per set, five-point on 3 of them,
        two tilts with the two-point estimator, two-point vector fields, no LM run, bins of at
        least 10 pairs."""
        return cls(
            n_pairs=30,
            resolutions=("half",),
            five_point_pairs=3,
            refine=False,
            tilt_deg=(1.0, 3.0),
            tilt_resolution="half",
            tilt_pairs=5,
            tilt_estimators=("two-point",),
            vector_field_estimators=("two-point",),
            min_bin_count=10,
        )

    @property
    def all_resolutions(self) -> tuple[str, ...]:
        """Resolutions whose databases are needed."""
        res = list(self.resolutions)
        if self.min_warping and self.min_warping_resolution not in res:
            res.append(self.min_warping_resolution)
        return tuple(r for r in ("full", "half") if r in res)


# ------------------------------------------------------------------------------------ pairs
@dataclass(frozen=True)
class PairSet:
    """The pairs of one database (``same_db``) or one day-night database pair (``day_night``).

    ``snap_db``/``cur_db`` name the database of each pair's snapshot and current image (base
    names, e.g. ``"LabD"``), ``snap_idx``/``cur_idx`` the image indices, all (N,).
    """

    condition: str
    name: str
    snap_db: tuple[str, ...]
    snap_idx: NDArray[np.int64]
    cur_db: tuple[str, ...]
    cur_idx: NDArray[np.int64]

    def __len__(self) -> int:
        return len(self.snap_idx)


def sample_pair_sets(sizes: dict[str, int], n_pairs: int, seed: int) -> list[PairSet]:
    """The pair sets of Section 3.2.1 for databases of the given sizes (base name -> images).

    Each database and each day-night pair has its own generator
    (``default_rng([seed, k])``), so adding a database never changes the others' pairs. If a set
    has fewer distinct pairs than ``n_pairs``, all of them are used.
    """
    out = []
    for k, base in enumerate(BASES):
        if base not in sizes:
            continue
        n = sizes[base]
        rng = np.random.default_rng([seed, k])
        p = sample_pairs(n, min(n_pairs, n * (n - 1)), rng)
        out.append(PairSet("same_db", base, (base,) * len(p), p[:, 0], (base,) * len(p), p[:, 1]))
    for k, (day, night) in enumerate(DAY_NIGHT):
        if day not in sizes or night not in sizes:
            continue
        rng = np.random.default_rng([seed, 100 + k])
        nd, nn = sizes[day], sizes[night]
        p = sample_pairs(nd, min(n_pairs, nd * nn), rng, nn)
        flip = rng.random(len(p)) < 0.5  # night-day instead of day-night
        snap_db = tuple(night if f else day for f in flip)
        cur_db = tuple(day if f else night for f in flip)
        snap_idx = np.where(flip, p[:, 1], p[:, 0])
        cur_idx = np.where(flip, p[:, 0], p[:, 1])
        out.append(PairSet("day_night", f"{day}-{night}", snap_db, snap_idx, cur_db, cur_idx))
    return out


# ------------------------------------------------------------------------------------ the table
COLUMNS: tuple[tuple[str, type], ...] = (
    ("experiment", str),  # main / refine / tilt / field
    ("condition", str),
    ("set", str),
    ("resolution", str),
    ("method", str),
    ("pair", int),
    ("snap_db", str),
    ("snap_idx", int),
    ("cur_db", str),
    ("cur_idx", int),
    ("tilt_deg", float),
    ("tilt_dir_deg", float),
    ("distance_m", float),
    ("true_orient_rad", float),
    ("true_bearing_rad", float),
    ("est_orient_rad", float),
    ("est_bearing_rad", float),
    ("orient_err_deg", float),
    ("bearing_err_deg", float),
    ("outcome", str),  # "ok" or "no-estimate:<reason>"
    ("n_matches", int),
    ("n_inliers", int),
    ("prep_ms", float),
    ("match_ms", float),  # feature matching / min-warping column distances
    ("est_ms", float),  # RANSAC / min-warping search
    ("homing_ms", float),
)


@dataclass
class PairTable:
    """Column-wise per-estimate results (one row per pair, method, experiment and tilt)."""

    columns: dict[str, NDArray[Any]]

    @classmethod
    def from_rows(cls, rows: Sequence[dict[str, Any]]) -> PairTable:
        """Build from row dicts with the keys of :data:`COLUMNS`."""
        cols: dict[str, NDArray[Any]] = {}
        for name, kind in COLUMNS:
            vals = [r[name] for r in rows]
            if kind is str:
                cols[name] = np.array(vals, dtype=object)
            else:
                cols[name] = np.array(vals, dtype=np.float64 if kind is float else np.int64)
        return cls(cols)

    def __len__(self) -> int:
        return len(self.columns["method"])

    def __getitem__(self, name: str) -> NDArray[Any]:
        return self.columns[name]

    def select(self, **where: Any) -> PairTable:
        """Rows where every given column equals the value (a tuple value means any of them)."""
        ok = np.ones(len(self), dtype=bool)
        for k, v in where.items():
            col = self.columns[k]
            ok &= np.isin(col, list(v)) if isinstance(v, tuple) else (col == v)
        return PairTable({k: c[ok] for k, c in self.columns.items()})

    def to_csv(self) -> str:
        """CSV text (floats with ``repr`` precision, NaN as ``nan``)."""
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        names = [n for n, _ in COLUMNS]
        w.writerow(names)
        for i in range(len(self)):
            w.writerow([_cell(self.columns[n][i]) for n in names])
        return buf.getvalue()

    @classmethod
    def from_csv(cls, text: str) -> PairTable:
        """Parse :meth:`to_csv` output."""
        reader = csv.DictReader(io.StringIO(text))
        rows: list[dict[str, Any]] = []
        kinds = dict(COLUMNS)
        for r in reader:
            rows.append({k: kinds[k](v) if kinds[k] is not str else v for k, v in r.items()})
        return cls.from_rows(rows)


def _cell(v: Any) -> str:
    if isinstance(v, float | np.floating):
        return repr(float(v))
    return str(v)


# ------------------------------------------------------------------------------------ workers
@lru_cache(maxsize=4)
def _minwarping(params: MinWarpingParams | None = None, full_search: bool = False) -> Any:
    """One min-warping estimator per process and variant (building its search template takes
    ~1 s): ``params`` (default :class:`~floorbot.vision.minwarp.MinWarpingParams`), with
    compass acceleration off if ``full_search``."""
    from floorbot.vision.minwarp import MinWarping, MinWarpingParams

    p = params if params is not None else MinWarpingParams()
    return MinWarping(replace(p, compass_search_fraction=1.0) if full_search else p)


_WARM: dict[str, bool] = {}  # per process: which compiled kernels have been warmed up


def _single_thread(warm: str = "") -> None:
    """Single-threaded OpenCV and numba; compile the ``warm`` kernels once per process so that
    no timed call includes just-in-time compilation."""
    import cv2

    cv2.setNumThreads(1)
    try:
        import numba

        numba.set_num_threads(1)
    except Exception:  # pragma: no cover - numba without threading layer
        pass
    if warm and not _WARM.get(warm):
        _WARM[warm] = True
        rng = np.random.default_rng(0)
        if warm == "features":
            from floorbot.vision.relpose import estimate_relative_pose_from_bearings

            b = rng.normal(size=(40, 3))
            for est in ESTIMATORS:
                with contextlib.suppress(EstimationFailure):
                    estimate_relative_pose_from_bearings(est, b, b + 0.01, rng)
        elif warm == "minwarp":
            mw = _minwarping()
            img = rng.integers(0, 256, (48, 288), dtype=np.uint8)
            mw.estimate(mw.prepare(img), mw.prepare(img[:, ::-1].copy()))


@dataclass(frozen=True)
class _Feat:
    """Features of one image: descriptors, robot-frame bearings, extraction time."""

    method: str
    descriptors: NDArray[Any]
    bearings: NDArray[np.float64]
    extract_ms: float


def _extract_chunk(
    db_path: str, indices: Sequence[int], method: str, camera: Any, mask: Any
) -> list[_Feat]:
    from floorbot.vision.features import extract_features
    from floorbot.vision.relpose import bearings_in_robot

    _single_thread()
    db = ImageDatabase(db_path)
    out = []
    for i in indices:
        img = db.image(int(i))
        t0 = time.perf_counter()
        f = extract_features(img, method, mask)
        b = bearings_in_robot(camera, f.keypoints_px) if len(f) else np.empty((0, 3))
        ms = (time.perf_counter() - t0) * 1e3
        out.append(_Feat(method, f.descriptors, np.asarray(b, np.float64), ms))
    return out


def _unfold_chunk(
    db_path: str,
    indices: Sequence[int],
    camera: Any,
    bilinear: bool,
    mw_params: MinWarpingParams | None = None,
) -> list[tuple[NDArray[np.uint8], float]]:
    from floorbot.camera.unfold import Unfolder, UnfoldParams

    _single_thread("minwarp")
    db = ImageDatabase(db_path)
    unf = Unfolder(camera, UnfoldParams(interpolation="bilinear" if bilinear else "nearest"))
    mw = _minwarping(mw_params)
    out = []
    for i in indices:
        img = db.image(int(i))
        t0 = time.perf_counter()
        u = unf.unfold(img)
        mw.prepare(u)  # timed as part of "unfolding / preprocessing" (Table 3.9)
        out.append((u, (time.perf_counter() - t0) * 1e3))
    return out


@dataclass(frozen=True)
class _Task:
    """One pair to estimate, with the tilts to apply to the current view."""

    experiment: str
    condition: str
    set_name: str
    pair: int
    snap: tuple[str, int]
    cur: tuple[str, int]
    truth: tuple[float, float, float]  # orientation, bearing, distance
    tilts: tuple[tuple[float, float], ...]  # (alpha_deg, direction_deg); (0, 0) = untilted
    estimators: tuple[str, ...]
    refine: bool
    seed: tuple[int, ...]


def _row(
    task: _Task,
    resolution: str,
    method: str,
    tilt: tuple[float, float],
    est: tuple[float, float] | None,
    outcome: str,
    n_matches: int,
    n_inliers: int,
    prep_ms: float,
    match_ms: float,
    est_ms: float,
    experiment: str | None = None,
) -> dict[str, Any]:
    to, tb, d = task.truth
    eo, eb = est if est is not None else (math.nan, math.nan)
    oe = float(np.degrees(angular_error(eo, to)))
    be = float(np.degrees(angular_error(eb, tb))) if d >= MIN_BEARING_DISTANCE_M else math.nan
    return {
        "experiment": experiment or task.experiment,
        "condition": task.condition,
        "set": task.set_name,
        "resolution": resolution,
        "method": method,
        "pair": task.pair,
        "snap_db": task.snap[0],
        "snap_idx": task.snap[1],
        "cur_db": task.cur[0],
        "cur_idx": task.cur[1],
        "tilt_deg": tilt[0],
        "tilt_dir_deg": tilt[1],
        "distance_m": d,
        "true_orient_rad": to,
        "true_bearing_rad": tb,
        "est_orient_rad": eo,
        "est_bearing_rad": eb,
        "orient_err_deg": oe,
        "bearing_err_deg": be,
        "outcome": outcome,
        "n_matches": n_matches,
        "n_inliers": n_inliers,
        "prep_ms": prep_ms,
        "match_ms": match_ms,
        "est_ms": est_ms,
        "homing_ms": prep_ms + match_ms + est_ms,
    }


def _tilt_rotation(tilt: tuple[float, float]) -> NDArray[np.float64]:
    from floorbot.camera.tilt import robot_from_tilted

    return np.asarray(robot_from_tilted(math.radians(tilt[0]), math.radians(tilt[1])))


def _feature_chunk(
    tasks: Sequence[_Task],
    feats: dict[tuple[str, int], _Feat],
    resolution: str,
    method: str,
    max_trials: int,
    threshold: float,
) -> list[dict[str, Any]]:
    from floorbot.vision.features import Features, match_features
    from floorbot.vision.relpose import (
        RelativePoseParams,
        estimate_relative_pose_from_bearings,
    )

    _single_thread("features")
    rows = []
    base = RelativePoseParams(residual_threshold=threshold, max_trials=max_trials)
    refined = replace(base, refine=True)
    for t in tasks:
        fs, fc = feats[t.snap], feats[t.cur]
        t0 = time.perf_counter()
        m = match_features(
            Features(method, np.empty((len(fc.bearings), 2)), fc.descriptors, (0, 0)),
            Features(method, np.empty((len(fs.bearings), 2)), fs.descriptors, (0, 0)),
        )
        b_cur = fc.bearings[m.pairs[:, 0]]
        b_snap = fs.bearings[m.pairs[:, 1]]
        match_ms = (time.perf_counter() - t0) * 1e3
        for k_tilt, tilt in enumerate(t.tilts):
            bc = b_cur if tilt[0] == 0.0 else b_cur @ _tilt_rotation(tilt).T
            for k_est, est in enumerate(t.estimators):
                variants = [("main", base)] + ([("refine", refined)] if t.refine else [])
                for exp, params in variants:
                    rng = np.random.default_rng([*t.seed, k_tilt, k_est])
                    t1 = time.perf_counter()
                    try:
                        r = estimate_relative_pose_from_bearings(
                            est, b_snap, bc, rng, params, method=method
                        )
                        value: tuple[float, float] | None = (r.orientation_rad, r.bearing_rad)
                        outcome, n_in = "ok", r.n_inliers
                    except EstimationFailure as exc:
                        value, n_in = None, 0
                        outcome = f"no-estimate:{getattr(exc, 'reason', 'failure')}"
                    est_ms = (time.perf_counter() - t1) * 1e3
                    rows.append(
                        _row(
                            t,
                            resolution,
                            method_label(method, est),
                            tilt,
                            value,
                            outcome,
                            len(m),
                            n_in,
                            fc.extract_ms,
                            match_ms,
                            est_ms,
                            experiment="refine" if exp == "refine" else None,
                        )
                    )
    return rows


def _minwarp_chunk(
    tasks: Sequence[_Task],
    unfolded: dict[tuple[str, int], tuple[NDArray[np.uint8], float]],
    db_paths: dict[str, str],
    camera: Any,
    resolution: str,
    full_search: bool = False,
    mw_params: MinWarpingParams | None = None,
) -> list[dict[str, Any]]:
    from floorbot.camera.unfold import Unfolder, UnfoldParams

    _single_thread("minwarp")
    mw = _minwarping(mw_params)
    mw_full = _minwarping(mw_params, True) if full_search else None
    cache: dict[tuple[str, int], Any] = {}
    bilinear: Unfolder | None = None
    dbs: dict[str, ImageDatabase] = {}

    def prepared(key: tuple[str, int]) -> Any:
        if key not in cache:
            cache[key] = mw.prepare(unfolded[key][0])
        return cache[key]

    rows = []
    stack = None
    for t in tasks:
        tilted = any(a != 0.0 for a, _ in t.tilts)
        if tilted:
            if bilinear is None:
                bilinear = Unfolder(camera, UnfoldParams(interpolation="bilinear"))
            for name in (t.snap[0], t.cur[0]):
                dbs.setdefault(name, ImageDatabase(db_paths[name]))
            raw_cur = dbs[t.cur[0]].image(t.cur[1])
            snap = mw.prepare(bilinear.unfold(dbs[t.snap[0]].image(t.snap[1])))
        else:
            snap = prepared(t.snap)
        for tilt in t.tilts:
            if tilted:
                assert bilinear is not None
                a, b = math.radians(tilt[0]), math.radians(tilt[1])
                t0 = time.perf_counter()
                cur = mw.prepare(bilinear.unfold(raw_cur, tilt=(a, b) if a else None))
                prep_ms = (time.perf_counter() - t0) * 1e3
            else:
                cur = prepared(t.cur)
                prep_ms = unfolded[t.cur][1]
            if not (cur.abs_sums[0].any() and snap.abs_sums[0].any()):
                # no vertical edges at all: any hypothesis matches equally well
                rows.append(
                    _row(
                        t,
                        resolution,
                        MINWARP,
                        tilt,
                        None,
                        "no-estimate:textureless",
                        0,
                        0,
                        prep_ms,
                        0.0,
                        0.0,
                    )
                )
                continue
            t1 = time.perf_counter()
            stack = mw.scale_plane_stack(cur, snap, out=stack)  # one buffer per chunk
            stack_ms = (time.perf_counter() - t1) * 1e3
            variants = [(MINWARP, mw)]
            if mw_full is not None and t.experiment == "main":
                variants.append((MINWARP_FULL, mw_full))
            for name, estimator in variants:
                t2 = time.perf_counter()
                res = estimator.search(stack)
                search_ms = (time.perf_counter() - t2) * 1e3
                est = (res.orientation_rad, res.bearing_rad)
                rows.append(
                    _row(t, resolution, name, tilt, est, "ok", 0, 0, prep_ms, stack_ms, search_ms)
                )
    return rows


# ------------------------------------------------------------------------------------ driver
@dataclass
class PoseEvalResult:
    """Everything ``eval pose`` measured."""

    params: PoseEvalParams
    pairs: PairTable
    images: list[dict[str, Any]]  # per image and method: features / preprocessing time
    unavailable: dict[str, str]  # feature method -> reason
    n_pairs: dict[str, int]  # pair set -> pairs
    elapsed_s: float = 0.0


def _chunks(seq: Sequence[Any], size: int) -> list[Sequence[Any]]:
    return [seq[i : i + size] for i in range(0, len(seq), size)]


def _truth(
    xyt: dict[str, NDArray[np.float64]], snap: tuple[str, int], cur: tuple[str, int]
) -> tuple[float, float, float]:
    o, b, d = relative_pose_truth(xyt[snap[0]][snap[1]], xyt[cur[0]][cur[1]])
    return float(o), float(b), float(d)


def _reference_index(db: ImageDatabase) -> int:
    """Image nearest grid position (5, 5) scaled to the database's grid, heading 0 (Fig. 3.26)."""
    g = db.meta.get("grid", {})
    n_x, n_y = int(g.get("n_x", 16)), int(g.get("n_y", 12))
    ti, tj = round(5 * (n_x - 1) / 15), round(5 * (n_y - 1) / 11)
    gi, gj, h = db.column("grid_i"), db.column("grid_j"), db.column("heading_index")
    cost = np.abs(gi - ti) + np.abs(gj - tj) + 100 * (h != 0)
    return int(np.argmin(cost))


def build_tasks(
    sets: Sequence[PairSet],
    dbs: dict[str, ImageDatabase],
    params: PoseEvalParams,
    *,
    feature: bool,
    resolution: str,
) -> list[_Task]:
    """All estimation tasks of one method family at one resolution."""
    xyt = {
        k: np.stack([d.column("x"), d.column("y"), d.column("theta")], axis=1)
        for k, d in dbs.items()
    }
    tasks: list[_Task] = []
    untilted = ((0.0, 0.0),)
    for s_i, s in enumerate(sets):
        for p in range(len(s)):
            snap = (s.snap_db[p], int(s.snap_idx[p]))
            cur = (s.cur_db[p], int(s.cur_idx[p]))
            ests = params.estimators
            if params.five_point_pairs is not None and p >= params.five_point_pairs:
                ests = tuple(e for e in ests if e != "five-point")
            tasks.append(
                _Task(
                    "main",
                    s.condition,
                    s.name,
                    p,
                    snap,
                    cur,
                    _truth(xyt, snap, cur),
                    untilted,
                    ests if feature else (),
                    feature and params.refine and resolution == "full",
                    (params.seed, 0, s_i, p),
                )
            )
    # tilt experiment: same-database pairs, current view tilted (feature methods at
    # tilt_resolution, min-warping at its own resolution)
    if params.tilt_deg and (not feature or resolution == params.tilt_resolution):
        tilts = tuple(
            (float(a), float(d)) for a in params.tilt_deg for d in params.tilt_directions_deg
        )
        for s_i, s in enumerate(sets):
            if s.condition != "same_db":
                continue
            for p in range(min(params.tilt_pairs, len(s))):
                snap = (s.snap_db[p], int(s.snap_idx[p]))
                cur = (s.cur_db[p], int(s.cur_idx[p]))
                ests = tuple(e for e in params.tilt_estimators if e in params.estimators)
                if params.five_point_pairs is not None and p >= params.five_point_pairs:
                    ests = tuple(e for e in ests if e != "five-point")
                tasks.append(
                    _Task(
                        "tilt",
                        s.condition,
                        s.name,
                        p,
                        snap,
                        cur,
                        _truth(xyt, snap, cur),
                        tilts,
                        ests if feature else (),
                        False,
                        (params.seed, 1, s_i, p),
                    )
                )
    # vector fields: OfficeD reference vs. OfficeD and OfficeN images with its heading
    if params.vector_fields and "OfficeD" in dbs:
        ref_db = dbs["OfficeD"]
        ref = _reference_index(ref_db)
        h_ref = ref_db.column("heading_index")[ref]
        for c_i, (cond, other) in enumerate((("same_db", "OfficeD"), ("day_night", "OfficeN"))):
            if other not in dbs:
                continue
            hs = dbs[other].column("heading_index")
            for j in np.flatnonzero(hs == h_ref):
                if other == "OfficeD" and j == ref:
                    continue
                snap, cur = ("OfficeD", ref), (other, int(j))
                tasks.append(
                    _Task(
                        "field",
                        cond,
                        f"OfficeD-{other}" if cond == "day_night" else "OfficeD",
                        int(j),
                        snap,
                        cur,
                        _truth(xyt, snap, cur),
                        untilted,
                        params.vector_field_estimators if feature else (),
                        False,
                        (params.seed, 2, c_i, int(j)),
                    )
                )
    return tasks


def _needed(tasks: Iterable[_Task]) -> dict[str, list[int]]:
    out: dict[str, set[int]] = {}
    for t in tasks:
        for db, i in (t.snap, t.cur):
            out.setdefault(db, set()).add(i)
    return {k: sorted(v) for k, v in out.items()}


def load_databases(
    db_dir: str | os.PathLike[str],
    resolution: str,
    *,
    quick: bool,
    build_missing: bool,
    workers: int,
    seed: int,
    progress: Callable[[str], None] | None = None,
) -> dict[str, ImageDatabase]:
    """Open the four databases of one resolution, building missing ones if asked.

    Raises
    ------
    InputError
        A database is missing (and ``build_missing`` is false), or its images do not have the
        calibrated camera's size at this resolution.
    """
    from floorbot.camera.calibration import calibrated_robot_camera

    if build_missing:
        build_databases(
            db_dir,
            resolutions=(resolution,),  # type: ignore[arg-type]
            quick=quick,
            seed=seed,
            workers=workers,
            progress=progress,
        )
    dbs = {b: open_database(db_dir, b, resolution, quick=quick) for b in BASES}
    cam = calibrated_robot_camera(resolution)
    for d in dbs.values():
        if d.shape != (cam.height, cam.width):
            raise InputError(
                str(d.path),
                f"images are {d.shape[1]}x{d.shape[0]}, expected {cam.width}x{cam.height} for "
                f"resolution {resolution!r}",
            )
    sizes = {len(d) for d in dbs.values()}
    if len(sizes) != 1:
        raise InputError(str(db_dir), f"databases of resolution {resolution} differ in size")
    return dbs


def run_pose_eval(
    dbs_by_res: dict[str, dict[str, ImageDatabase]],
    params: PoseEvalParams,
    *,
    workers: int = 1,
    camera_for: Callable[[str], Any] | None = None,
    progress: Callable[[str], None] | None = None,
) -> PoseEvalResult:
    """Run the evaluation on opened databases (``{resolution: {base: database}}``).

    Parameters
    ----------
    camera_for : callable, optional
        ``resolution -> camera`` (default :func:`~floorbot.camera.calibration.
        calibrated_robot_camera`); tests pass the model of their synthetic images.

    Raises
    ------
    InputError
        Before any work, if ``thesis-tables.yaml`` cannot be found: the report needs the
        dissertation's values (:func:`~floorbot.experiments.thesis.thesis_tables_path`).
    """
    from floorbot.experiments.thesis import thesis_tables_path
    from floorbot.vision.features import FeatureMask, get_feature_method

    thesis_tables_path()  # fail now, not after hours of estimates when the report is written

    if camera_for is None:
        from floorbot.camera.calibration import calibrated_robot_camera

        camera_for = calibrated_robot_camera
    assert camera_for is not None
    say = progress or (lambda _m: None)
    t_start = time.perf_counter()
    ref_res = params.all_resolutions[0]
    for res in params.all_resolutions:
        if res not in dbs_by_res:
            raise InputError("databases", f"no {res}-resolution databases given")
    sizes = {b: len(d) for b, d in dbs_by_res[ref_res].items()}
    for res in params.all_resolutions:
        if {b: len(d) for b, d in dbs_by_res[res].items()} != sizes:
            raise InputError("databases", f"{res}-resolution databases differ from {ref_res}")
    sets = sample_pair_sets(sizes, params.n_pairs, params.seed)
    rows: list[dict[str, Any]] = []
    images: list[dict[str, Any]] = []
    unavailable: dict[str, str] = {}
    par = Parallel(n_jobs=workers)

    for res in params.all_resolutions:
        dbs = dbs_by_res[res]
        cam = camera_for(res)
        paths = {b: str(d.path) for b, d in dbs.items()}
        if res in params.resolutions:
            tasks = build_tasks(sets, dbs, params, feature=True, resolution=res)
            mask = FeatureMask.from_camera(cam)
            for method in params.feature_methods:
                try:
                    get_feature_method(method)
                except InputError as exc:
                    unavailable[method] = f"{UNAVAILABLE_NOTE}: {exc}"
                    continue
                say(f"{res}: extracting {method} features")
                need = _needed(tasks)
                jobs = [(db, list(c)) for db, idx in need.items() for c in _chunks(idx, 16)]
                parts = par(
                    delayed(_extract_chunk)(paths[db], c, method, cam, mask) for db, c in jobs
                )
                feats: dict[tuple[str, int], _Feat] = {}
                for (db, c), part in zip(jobs, parts, strict=True):
                    for i, f in zip(c, part, strict=True):
                        feats[(db, i)] = f
                        images.append(
                            {
                                "resolution": res,
                                "method": method,
                                "db": db,
                                "idx": i,
                                "n_features": len(f.bearings),
                                "prep_ms": f.extract_ms,
                            }
                        )
                mtasks = [
                    t
                    for t in tasks
                    if t.experiment != "tilt" or method == params.tilt_feature_method
                ]
                say(f"{res}: {method}: {len(mtasks)} pairs")
                chunks = _chunks(mtasks, params.chunk_size)
                results = par(
                    delayed(_feature_chunk)(
                        c,
                        {k: feats[k] for t in c for k in (t.snap, t.cur)},
                        res,
                        method,
                        params.max_trials,
                        params.residual_threshold,
                    )
                    for c in chunks
                )
                for r in results:
                    rows.extend(r)
                del feats
        if params.min_warping and res == params.min_warping_resolution:
            tasks = build_tasks(sets, dbs, params, feature=False, resolution=res)
            say(f"{res}: unfolding for min-warping")
            need = _needed(tasks)
            jobs = [(db, list(c)) for db, idx in need.items() for c in _chunks(idx, 32)]
            parts = par(
                delayed(_unfold_chunk)(paths[db], c, cam, False, params.min_warping_params)
                for db, c in jobs
            )
            unf: dict[tuple[str, int], tuple[NDArray[np.uint8], float]] = {}
            for (db, c), part in zip(jobs, parts, strict=True):
                for i, u in zip(c, part, strict=True):
                    unf[(db, i)] = u
                    images.append(
                        {
                            "resolution": res,
                            "method": MINWARP,
                            "db": db,
                            "idx": i,
                            "n_features": 0,
                            "prep_ms": u[1],
                        }
                    )
            say(f"{res}: {MINWARP}: {len(tasks)} pairs")
            chunks = _chunks(tasks, params.chunk_size)
            results = par(
                delayed(_minwarp_chunk)(
                    c,
                    {k: unf[k] for t in c for k in (t.snap, t.cur)},
                    paths,
                    cam,
                    res,
                    params.min_warping_full_search,
                    params.min_warping_params,
                )
                for c in chunks
            )
            for r in results:
                rows.extend(r)
    return PoseEvalResult(
        params,
        PairTable.from_rows(rows),
        images,
        unavailable,
        {s.name: len(s) for s in sets},
        time.perf_counter() - t_start,
    )


# ------------------------------------------------------------------------------------ report
def _t(name: str, columns: Sequence[str], rows: Mapping[str, Sequence[Any]]) -> ThesisTable:
    return ThesisTable(name, tuple(columns), {k: tuple(v) for k, v in rows.items()})


_PHASES: tuple[str, ...] = (
    "extract_median",
    "extract_p95",
    "match_median",
    "match_p95",
    "ransac_median",
    "ransac_p95",
)


def _phase_rows(values: str) -> dict[str, tuple[float, ...]]:
    out = {}
    for line in values.strip().splitlines():
        *name, a, b, c, d, e, f = line.split()
        out[" ".join(name)] = tuple(float(x) for x in (a, b, c, d, e, f))
    return out


# Dissertation tables not in thesis-tables.yaml, transcribed from Section 3.3 (ms, degrees).
THESIS_EXTRA: dict[str, ThesisTable] = {
    "table_3_4_lm_full_res": _t(
        "table_3_4_lm_full_res",
        ("orient_median", "orient_p95", "bearing_median", "bearing_p95"),
        {
            "ORB-500 two-point": (0.38, 2.44, 0.83, 6.20),
            "ORB-500 five-point": (1.36, 44.87, 5.00, 112.65),
            "ORB-1500 two-point": (0.27, 0.98, 0.52, 2.55),
            "ORB-1500 five-point": (0.55, 16.41, 2.05, 40.38),
            "SIFT two-point": (0.23, 0.69, 0.49, 2.27),
            "SIFT five-point": (0.36, 9.99, 0.96, 19.94),
            "SURF two-point": (0.23, 0.75, 0.49, 2.07),
            "SURF five-point": (0.57, 12.32, 2.06, 27.41),
            "BRISK two-point": (0.24, 0.83, 0.51, 2.11),
            "BRISK five-point": (0.96, 24.88, 3.90, 56.86),
        },
    ),
    "table_3_5_embedded_full": _t(
        "table_3_5_embedded_full",
        _PHASES,
        _phase_rows("""
            ORB-500 two-point 192.1 196.7 47.3 47.5 34.9 191.1
            ORB-500 five-point 192.1 196.7 47.3 47.4 1567.2 1590.2
            ORB-1500 two-point 218.1 221.8 428.0 428.6 74.8 515.1
            ORB-1500 five-point 218.1 221.8 427.9 428.5 1929.8 1978.7
            SIFT two-point 2667.8 2802.3 1034.1 1360.1 77.7 576.2
            SIFT five-point 2667.8 2802.3 1033.8 1359.5 1988.2 2099.2
            SURF two-point 3582.1 3927.1 983.3 1214.5 184.0 570.6
            SURF five-point 3582.1 3927.1 983.3 1214.5 1960.0 2052.7
            BRISK two-point 163.0 185.1 125.0 243.0 114.7 291.7
            BRISK five-point 163.0 185.1 125.0 243.0 1623.5 1714.9"""),
    ),
    "table_3_6_desktop_full": _t(
        "table_3_6_desktop_full",
        _PHASES,
        _phase_rows("""
            ORB-500 two-point 16.8 17.9 3.9 3.9 3.7 20.2
            ORB-500 five-point 16.8 17.9 3.9 3.9 135.4 137.8
            ORB-1500 two-point 20.0 20.6 34.2 34.3 8.0 55.1
            ORB-1500 five-point 20.0 20.6 34.3 34.3 171.5 176.5
            SIFT two-point 222.7 234.1 55.6 73.5 8.4 61.8
            SIFT five-point 222.7 234.1 56.0 76.4 179.6 191.8
            SURF two-point 386.0 420.1 52.8 65.1 19.7 61.0
            SURF five-point 386.0 420.1 53.0 66.0 175.5 184.7
            BRISK two-point 21.3 23.5 9.8 19.0 12.1 31.2
            BRISK five-point 21.3 23.5 9.8 19.0 140.4 150.7"""),
    ),
    "table_3_7_embedded_half": _t(
        "table_3_7_embedded_half",
        _PHASES,
        _phase_rows("""
            ORB-500 two-point 66.2 67.3 46.7 47.3 38.1 196.3
            ORB-500 five-point 66.2 67.3 46.7 47.3 1573.9 1612.8
            ORB-1500 two-point 87.6 90.6 365.5 397.7 74.7 497.1
            ORB-1500 five-point 87.6 90.6 365.4 397.7 1881.4 1939.1
            SIFT two-point 866.5 930.4 204.0 262.3 30.6 268.2
            SIFT five-point 866.5 930.4 203.6 262.4 1664.3 1715.0
            SURF two-point 987.2 1093.6 159.0 192.6 71.6 253.6
            SURF five-point 987.2 1093.6 158.8 192.5 1644.2 1682.8
            BRISK two-point 59.2 66.7 29.9 51.1 53.7 149.5
            BRISK five-point 59.2 66.7 29.9 51.1 1511.8 1552.4"""),
    ),
    "table_3_8_desktop_half": _t(
        "table_3_8_desktop_half",
        _PHASES,
        _phase_rows("""
            ORB-500 two-point 7.0 7.3 3.8 3.9 4.1 21.3
            ORB-500 five-point 7.0 7.3 3.8 3.9 136.3 138.7
            ORB-1500 two-point 9.5 10.4 29.3 31.8 8.0 53.3
            ORB-1500 five-point 9.5 10.4 29.3 31.8 169.2 175.0
            SIFT two-point 72.7 78.2 11.5 14.8 3.3 28.6
            SIFT five-point 72.7 78.2 11.5 14.7 146.3 151.4
            SURF two-point 108.7 119.0 9.0 10.9 7.6 26.9
            SURF five-point 108.7 119.0 9.0 11.0 142.1 146.0
            BRISK two-point 7.5 8.5 2.4 4.0 5.6 15.7
            BRISK five-point 7.5 8.5 2.4 4.0 129.3 133.3"""),
    ),
    "table_3_12_homing_lm_full_res_ms": _t(
        "table_3_12_homing_lm_full_res_ms",
        ("desktop_median", "desktop_p95"),
        {
            "ORB-500 two-point": (26.8, 41.9),
            "ORB-500 five-point": (157.4, 161.2),
            "ORB-1500 two-point": (69.1, 111.4),
            "ORB-1500 five-point": (229.3, 239.4),
            "SIFT two-point": (300.3, 345.9),
            "SIFT five-point": (459.2, 501.2),
            "SURF two-point": (470.2, 527.3),
            "SURF five-point": (614.0, 666.1),
            "BRISK two-point": (48.2, 72.5),
            "BRISK five-point": (172.6, 193.8),
        },
    ),
    "table_3_15_ransac_day_night_ms": _t(
        "table_3_15_ransac_day_night_ms",
        ("day_night_median", "day_night_p95", "same_db_median", "same_db_p95"),
        {
            "ORB-500 two-point": (18.8, 20.4, 3.7, 20.2),
            "ORB-500 five-point": (134.4, 136.1, 135.4, 137.8),
            "ORB-1500 two-point": (51.1, 55.0, 8.0, 55.1),
            "ORB-1500 five-point": (168.0, 172.0, 171.5, 176.5),
            "SIFT two-point": (57.3, 65.5, 8.4, 61.8),
            "SIFT five-point": (176.8, 182.9, 179.6, 191.8),
            "SURF two-point": (53.4, 60.2, 19.7, 61.0),
            "SURF five-point": (169.3, 176.0, 175.5, 184.7),
            "BRISK two-point": (24.9, 28.3, 12.1, 31.2),
            "BRISK five-point": (142.0, 146.2, 140.4, 150.7),
        },
    ),
}


def method_rows(params: PoseEvalParams) -> list[str]:
    """Row names in Table 3.1 order (every feature method and estimator, then min-warping)."""
    rows = [method_label(f, e) for f in params.feature_methods for e in params.estimators]
    if params.min_warping:
        rows += [MINWARP, MINWARP_FULL] if params.min_warping_full_search else [MINWARP]
    return rows


def _stats(v: NDArray[np.float64]) -> tuple[float, float, float]:
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (math.nan, math.nan, math.nan)
    return (float(v.mean()), float(np.median(v)), float(np.percentile(v, 95)))


def _p(v: NDArray[np.float64]) -> tuple[float, float]:
    v = v[np.isfinite(v)]
    if v.size == 0:
        return (math.nan, math.nan)
    return (float(np.median(v)), float(np.percentile(v, 95)))


def _rows_for(res: PoseEvalResult, method: str, resolution: str, **where: Any) -> PairTable:
    r = res.params.min_warping_resolution if method in MINWARP_METHODS else resolution
    return res.pairs.select(method=method, resolution=r, **where)


def error_stats(
    res: PoseEvalResult, condition: str, resolution: str, experiment: str = "main"
) -> dict[str, dict[str, Any]]:
    """Per method: mean/median/p95 of the orientation and bearing errors (degrees), counts and
    the median homing time (Tables 3.1, 3.2, 3.13, 3.14)."""
    out: dict[str, dict[str, Any]] = {}
    for m in method_rows(res.params):
        feat = m.split(" ")[0]
        if feat in res.unavailable:
            out[m] = {"orient_mean": UNAVAILABLE_NOTE, "unavailable": True}
            continue
        t = _rows_for(res, m, resolution, condition=condition, experiment=experiment)
        if len(t) == 0:
            continue
        om, omed, o95 = _stats(t["orient_err_deg"])
        bm, bmed, b95 = _stats(t["bearing_err_deg"])
        failed = int((t["outcome"] != "ok").sum())
        out[m] = {
            "orient_mean": om,
            "orient_median": omed,
            "orient_p95": o95,
            "bearing_mean": bm,
            "bearing_median": bmed,
            "bearing_p95": b95,
            "n_pairs": len(t),
            "n_failed": failed,
            "homing_ms_median": _p(t["homing_ms"])[0],
            "homing_ms_mean": float(np.nanmean(t["homing_ms"])),
            "resolution": (
                res.params.min_warping_resolution if m in MINWARP_METHODS else resolution
            ),
        }
    return out


def summary(res: PoseEvalResult) -> dict[str, Any]:
    """The ``summary.json`` content: per condition and method the headline errors (degrees) and
    the median homing time (ms), at the primary resolution (full if evaluated, else half;
    min-warping always at its own), plus the same per resolution."""
    keys = ("orient_median", "orient_p95", "bearing_median", "bearing_p95", "homing_ms_median")
    extra = ("orient_mean", "bearing_mean", "n_pairs", "n_failed", "resolution")
    primary = "full" if "full" in res.params.resolutions else "half"

    def pick(stats: dict[str, dict[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for m, s in stats.items():
            if s.get("unavailable"):
                out[m] = {"unavailable": UNAVAILABLE_NOTE}
                continue
            out[m] = {k: _json_num(s[k]) for k in (*keys, *extra)}
        return out

    doc: dict[str, Any] = {
        "primary_resolution": primary,
        "n_pairs_per_set": res.n_pairs,
        "elapsed_s": round(res.elapsed_s, 1),
        "unavailable": res.unavailable,
    }
    for cond in CONDITIONS:
        doc[cond] = pick(error_stats(res, cond, primary))
    doc["by_resolution"] = {
        r: {c: pick(error_stats(res, c, r)) for c in CONDITIONS} for r in res.params.resolutions
    }
    doc["compass_loss"] = compass_loss(res)
    if res.params.min_warping:
        from floorbot.vision.minwarp import MinWarpingParams

        mwp = res.params.min_warping_params or MinWarpingParams()
        doc["min_warping_params"] = {k: _json_num(v) for k, v in asdict(mwp).items()}
    return doc


#: Distance bands (m) of :func:`compass_loss`.
COMPASS_BANDS: tuple[tuple[float, float], ...] = (
    (0.0, 1.0),
    (1.0, 1.5),
    (1.5, 2.0),
    (2.0, math.inf),
)


def compass_loss(res: PoseEvalResult) -> dict[str, dict[str, Any]]:
    """How often compass acceleration loses the full search's orientation (our addition).

    Per condition, over the main pairs that have both a ``Min-warping`` and a
    ``Min-warping, full search`` estimate: the fraction whose orientation estimates differ,
    overall and per capture-distance band (:data:`COMPASS_BANDS`). Both searches read the same
    scale-plane stack, so a difference means the compass's 30 % of orientations did not contain
    the full search's optimum. Empty if the full search was not run.
    """
    out: dict[str, dict[str, Any]] = {}
    if not (res.params.min_warping and res.params.min_warping_full_search):
        return out
    r = res.params.min_warping_resolution
    for cond in CONDITIONS:
        sel = {"resolution": r, "condition": cond, "experiment": "main"}
        comp = res.pairs.select(method=MINWARP, **sel)
        full = res.pairs.select(method=MINWARP_FULL, **sel)
        keys = {
            (s, int(i)): j for j, (s, i) in enumerate(zip(full["set"], full["pair"], strict=True))
        }
        idx = [
            (j, keys.get((s, int(i))))
            for j, (s, i) in enumerate(zip(comp["set"], comp["pair"], strict=True))
        ]
        idx = [(j, k) for j, k in idx if k is not None]
        if not idx:
            continue
        jc, jf = (np.array(v, dtype=np.int64) for v in zip(*idx, strict=True))
        d = np.angle(np.exp(1j * (comp["est_orient_rad"][jc] - full["est_orient_rad"][jf])))
        lost = np.abs(d) > 1e-9
        dist = comp["distance_m"][jc]
        bands: dict[str, Any] = {}
        for lo, hi in COMPASS_BANDS:
            b = (dist >= lo) & (dist < hi)
            name = f"{lo:g}-{hi:g} m" if math.isfinite(hi) else f">= {lo:g} m"
            bands[name] = {
                "n_pairs": int(b.sum()),
                "lost": float(lost[b].mean()) if b.any() else None,
            }
        out[cond] = {"n_pairs": int(lost.size), "lost": float(lost.mean()), "by_distance": bands}
    return out


def _compass_table(loss: dict[str, dict[str, Any]]) -> str:
    head = "### Min-warping compass acceleration (our addition)\n\n"
    if not loss:
        return head + "Not measured (needs the full-search row).\n"
    bands = [
        f"{lo:g}-{hi:g} m" if math.isfinite(hi) else f">= {lo:g} m" for lo, hi in COMPASS_BANDS
    ]
    lines = [
        head + "Fraction of pairs whose compass-accelerated orientation differs from the full "
        "search's (the compass's 30 % of orientations missed the optimum), by capture distance; "
        "pairs in brackets. The dissertation reports no such figure.\n",
        "| condition | all | " + " | ".join(bands) + " |",
        "|---|---|" + "---|" * len(bands),
    ]
    for cond, v in loss.items():
        cells = []
        for b in bands:
            x = v["by_distance"][b]
            cells.append("—" if x["lost"] is None else f"{100 * x['lost']:.1f} % ({x['n_pairs']})")
        lines.append(
            f"| {cond} | {100 * v['lost']:.1f} % ({v['n_pairs']}) | " + " | ".join(cells) + " |"
        )
    return "\n".join(lines) + "\n"


def _json_num(v: Any) -> Any:
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def _fmt_title(n: str, text: str) -> str:
    return f"Table {n}: {text}"


def report_tables(res: PoseEvalResult) -> dict[str, str]:
    """Every table as Markdown (our value beside the dissertation's), keyed by file stem."""
    from floorbot.experiments.thesis import thesis_table

    p = res.params
    out: dict[str, str] = {}
    err_cols = ["orient_mean", "orient_median", "orient_p95", "bearing_mean", "bearing_median"]
    err_cols += ["bearing_p95", "n_failed"]
    specs = [
        ("3.1", "same_db", "full", "table_3_1_same_db_full_res"),
        ("3.2", "same_db", "half", "table_3_2_same_db_half_res"),
        ("3.13", "day_night", "full", "table_3_13_day_night_full_res"),
        ("3.14", "day_night", "half", "table_3_14_day_night_half_res"),
    ]
    for num, cond, r, yaml_name in specs:
        stem = f"table_{num.replace('.', '_')}"
        if r not in p.resolutions:
            out[stem] = f"### Table {num}\n\nNot measured ({r} resolution not evaluated).\n"
            continue
        text = side_by_side(
            _fmt_title(num, f"errors (deg), {cond}, {r} resolution (failures: no estimate)"),
            error_stats(res, cond, r),
            thesis_table(yaml_name),
            err_cols,
        )
        out[stem] = text
    out["table_3_3"] = _features_table(res)
    if "full" in p.resolutions and p.refine:
        out["table_3_4"] = _lm_table(res)
    else:
        out["table_3_4"] = "### Table 3.4\n\nNot measured (needs full resolution and refine).\n"
    for r, (num_emb, num_desk) in (("full", ("3.5", "3.6")), ("half", ("3.7", "3.8"))):
        stem = f"table_{num_emb.replace('.', '_')}_{num_desk.split('.')[1]}"
        if r not in p.resolutions:
            out[stem] = f"### Tables {num_emb}/{num_desk}\n\nNot measured ({r} resolution).\n"
            continue
        ours = _phase_times(res, r)
        out[stem] = (
            side_by_side(
                _fmt_title(num_desk, f"feature-method times (ms), {r} resolution, vs. desktop"),
                ours,
                THESIS_EXTRA[f"table_{num_desk.replace('.', '_')}_desktop_{r}"],
                _PHASES,
            )
            + "\n"
            + side_by_side(
                _fmt_title(num_emb, f"the same vs. the embedded Atom N2600 ({r} resolution)"),
                ours,
                THESIS_EXTRA[f"table_{num_emb.replace('.', '_')}_embedded_{r}"],
                _PHASES,
            )
        )
    if p.min_warping:
        out["table_3_9"] = _minwarp_times(res)
        out["table_compass"] = _compass_table(compass_loss(res))
    for num, r, yaml_name in (
        ("3.10", "full", "table_3_10_homing_full_res_ms"),
        ("3.11", "half", "table_3_11_homing_half_res_ms"),
    ):
        stem = f"table_{num.replace('.', '_')}"
        if r not in p.resolutions:
            out[stem] = f"### Table {num}\n\nNot measured ({r} resolution not evaluated).\n"
            continue
        ours = {}
        for m, s in error_stats(res, "same_db", r).items():
            if s.get("unavailable"):
                ours[m] = {"desktop_median": UNAVAILABLE_NOTE}
                continue
            med, p95 = _p(_rows_for(res, m, r, condition="same_db", experiment="main")["homing_ms"])
            ours[m] = {"desktop_median": med, "desktop_p95": p95}
        out[stem] = side_by_side(
            _fmt_title(
                num, f"homing time (ms), same_db, {r} resolution; ours in the desktop columns"
            ),
            ours,
            thesis_table(yaml_name),
            ["desktop_median", "desktop_p95", "embedded_median", "embedded_p95"],
        )
    if "full" in p.resolutions and p.refine:
        ours = {}
        for m in method_rows(p):
            t = _rows_for(res, m, "full", condition="same_db", experiment="refine")
            if m not in MINWARP_METHODS and len(t):
                med, p95 = _p(t["homing_ms"])
                ours[m] = {"desktop_median": med, "desktop_p95": p95}
        out["table_3_12"] = side_by_side(
            _fmt_title("3.12", "homing time with LM refinement (ms), full resolution"),
            ours,
            THESIS_EXTRA["table_3_12_homing_lm_full_res_ms"],
            ["desktop_median", "desktop_p95"],
        )
    else:
        out["table_3_12"] = "### Table 3.12\n\nNot measured (needs full resolution and refine).\n"
    r15 = "full" if "full" in p.resolutions else "half"
    ours15 = {}
    for m in method_rows(p):
        if m in MINWARP_METHODS or m.split(" ")[0] in res.unavailable:
            continue
        vals: dict[str, float] = {}
        for cond in CONDITIONS:
            med, p95 = _p(_rows_for(res, m, r15, condition=cond, experiment="main")["est_ms"])
            vals[f"{cond}_median"], vals[f"{cond}_p95"] = med, p95
        ours15[m] = vals
    out["table_3_15"] = side_by_side(
        _fmt_title(
            "3.15",
            f"RANSAC times (ms), day-night vs. same database, {r15} resolution "
            "(the dissertation's are full resolution)",
        ),
        ours15,
        THESIS_EXTRA["table_3_15_ransac_day_night_ms"],
        ["day_night_median", "day_night_p95", "same_db_median", "same_db_p95"],
    )
    return out


def _phase_times(res: PoseEvalResult, r: str) -> dict[str, dict[str, Any]]:
    ours: dict[str, dict[str, Any]] = {}
    for m in method_rows(res.params):
        if m in MINWARP_METHODS:
            continue
        feat = m.split(" ")[0]
        if feat in res.unavailable:
            ours[m] = {"extract_median": UNAVAILABLE_NOTE}
            continue
        ext = np.array(
            [i["prep_ms"] for i in res.images if i["method"] == feat and i["resolution"] == r]
        )
        t = _rows_for(res, m, r, condition="same_db", experiment="main")
        em, e95 = _p(ext)
        mm, m95 = _p(t["match_ms"])
        rm, r95 = _p(t["est_ms"])
        ours[m] = dict(zip(_PHASES, (em, e95, mm, m95, rm, r95), strict=True))
    return ours


def _minwarp_times(res: PoseEvalResult) -> str:
    from floorbot.experiments.thesis import thesis_table

    r = res.params.min_warping_resolution
    ext = np.array(
        [i["prep_ms"] for i in res.images if i["method"] == MINWARP and i["resolution"] == r]
    )
    t = res.pairs.select(method=MINWARP, resolution=r, condition="same_db", experiment="main")
    um, u95 = _p(ext)
    dm, d95 = _p(t["match_ms"])
    sm, s95 = _p(t["est_ms"])
    ours = {
        "desktop": {
            "unfold_median": um,
            "unfold_p95": u95,
            "distances_median": dm,
            "distances_p95": d95,
            "search_median": sm,
            "search_p95": s95,
        },
        "embedded": {},
    }
    if res.params.min_warping_full_search:
        tf = res.pairs.select(
            method=MINWARP_FULL, resolution=r, condition="same_db", experiment="main"
        )
        fm, f95 = _p(tf["est_ms"])
        ours["desktop, full search (no compass)"] = {
            "unfold_median": um,
            "unfold_p95": u95,
            "distances_median": dm,
            "distances_p95": d95,
            "search_median": fm,
            "search_p95": f95,
        }
    return side_by_side(
        "Table 3.9: min-warping times (ms); ours in the desktop row",
        ours,
        thesis_table("table_3_9_min_warping_times_ms"),
        [
            "unfold_median",
            "unfold_p95",
            "distances_median",
            "distances_p95",
            "search_median",
            "search_p95",
        ],
    )


TABLE_3_3_HALF_RES: dict[str, tuple[int, int, int, int]] = {
    "ORB-500 (half-res)": (494, 498, 266, 262),
    "ORB-1500 (half-res)": (1382, 1387, 745, 733),
    "SIFT (half-res)": (710, 711, 422, 415),
    "SURF (half-res)": (621, 620, 354, 350),
    "BRISK (half-res)": (299, 289, 166, 159),
}
"""The half-resolution rows of Table 3.3 (features mean / median, matches mean / median), which
``thesis-tables.yaml`` lacks."""


def table_3_3_row(method: str, resolution: str) -> str:
    """The row name of a feature method in :func:`table_3_3_reference` (``"SIFT"`` at full,
    ``"SIFT (half-res)"`` at half resolution)."""
    return method if resolution == "full" else f"{method} (half-res)"


def table_3_3_reference() -> ThesisTable:
    """Table 3.3 with its full-resolution rows (``"SIFT"``) from ``thesis-tables.yaml`` and its
    half-resolution rows (``"SIFT (half-res)"``) from :data:`TABLE_3_3_HALF_RES`."""
    from floorbot.experiments.thesis import thesis_table

    ref = thesis_table("table_3_3_features_and_matches")
    return ThesisTable(ref.name, ref.columns, {**ref.rows, **TABLE_3_3_HALF_RES})


def _features_table(res: PoseEvalResult) -> str:

    ours: dict[str, dict[str, Any]] = {}
    for r in res.params.resolutions:
        for f in res.params.feature_methods:
            name = table_3_3_row(f, r)
            if f in res.unavailable:
                ours[name] = {"features_mean": UNAVAILABLE_NOTE}
                continue
            n = np.array(
                [i["n_features"] for i in res.images if i["method"] == f and i["resolution"] == r],
                dtype=np.float64,
            )
            est = res.params.estimators[0]
            t = res.pairs.select(
                method=method_label(f, est), resolution=r, condition="same_db", experiment="main"
            )
            mt = t["n_matches"].astype(np.float64)
            ours[name] = {
                "features_mean": float(n.mean()) if n.size else math.nan,
                "features_median": float(np.median(n)) if n.size else math.nan,
                "matches_mean": float(mt.mean()) if mt.size else math.nan,
                "matches_median": float(np.median(mt)) if mt.size else math.nan,
            }
    return side_by_side(
        "Table 3.3: features per image and matches per same-database pair",
        ours,
        table_3_3_reference(),
        ["features_mean", "features_median", "matches_mean", "matches_median"],
    )


def _lm_table(res: PoseEvalResult) -> str:
    ours: dict[str, dict[str, Any]] = {}
    for m in method_rows(res.params):
        if m in MINWARP_METHODS:
            continue
        t = _rows_for(res, m, "full", condition="same_db", experiment="refine")
        if len(t) == 0:
            continue
        om, o95 = _p(t["orient_err_deg"])
        bm, b95 = _p(t["bearing_err_deg"])
        ours[m] = {"orient_median": om, "orient_p95": o95, "bearing_median": bm, "bearing_p95": b95}
    return side_by_side(
        "Table 3.4: errors (deg) with LM refinement, same_db, full resolution",
        ours,
        THESIS_EXTRA["table_3_4_lm_full_res"],
        ["orient_median", "orient_p95", "bearing_median", "bearing_p95"],
    )


def images_csv(res: PoseEvalResult) -> str:
    """Per image and method: number of features and preprocessing / extraction time."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    keys = ["resolution", "method", "db", "idx", "n_features", "prep_ms"]
    w.writerow(keys)
    for i in res.images:
        w.writerow([_cell(i[k]) for k in keys])
    return buf.getvalue()


def write_outputs(
    res: PoseEvalResult,
    out_dir: str | os.PathLike[str],
    poses: dict[str, NDArray[np.float64]] | None = None,
) -> dict[str, Any]:
    """Write ``pairs.csv``, ``images.csv``, ``tables.md`` (+ one ``.md`` per table), the
    figures (PNG) and ``summary.json`` into ``out_dir``, each atomically. Returns the summary.

    ``poses`` (database base name -> (N, 3) ``x, y, theta``) enables the vector-field figures.
    """
    from floorbot.atomic import atomic_write_json, atomic_write_text
    from floorbot.experiments.pose_figures import write_figures

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "pairs.csv", res.pairs.to_csv())
    atomic_write_text(out / "images.csv", images_csv(res))
    tables = report_tables(res)
    for stem, text in tables.items():
        atomic_write_text(out / f"{stem}.md", text)
    atomic_write_text(out / "tables.md", "\n".join(tables.values()))
    figures = write_figures(res, out, poses)
    doc = summary(res)
    doc["figures"] = sorted(figures)
    doc["tables"] = sorted(f"{s}.md" for s in tables)
    atomic_write_json(out / "summary.json", doc)
    return doc
