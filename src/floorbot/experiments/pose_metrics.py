"""Ground truth and error statistics for visual relative-pose estimation (Section 3.2.4.1).

Conventions shared by min-warping and the feature methods: for a *snapshot* image taken at pose
``s`` and a *current* image at pose ``c`` (true camera poses in the world frame),

* the relative **orientation** ψ = wrap(θ_c − θ_s) is the current heading relative to the
  snapshot's;
* the **bearing** α = wrap(atan2(y_c − y_s, x_c − x_s) − θ_s) is the direction, in the snapshot's
  robot frame, from the snapshot position towards the current position.

Errors are absolute wrapped differences in the floor plane. The bearing is undefined for nearly
coincident positions; like the dissertation we exclude it below 5 cm.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from floorbot.geometry import wrap_angle

MIN_BEARING_DISTANCE_M = 0.05


def relative_pose_truth(
    snapshot_xyt: ArrayLike, current_xyt: ArrayLike
) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    """Ground-truth ``(orientation, bearing, distance)`` for (..., 3) pose arrays ``(x, y, θ)``."""
    s = np.asarray(snapshot_xyt, dtype=np.float64)
    c = np.asarray(current_xyt, dtype=np.float64)
    d = c[..., :2] - s[..., :2]
    orientation = np.asarray(wrap_angle(c[..., 2] - s[..., 2]))
    bearing = np.asarray(wrap_angle(np.arctan2(d[..., 1], d[..., 0]) - s[..., 2]))
    return orientation, bearing, np.hypot(d[..., 0], d[..., 1])


def angular_error(estimate: ArrayLike, truth: ArrayLike) -> NDArray[np.float64]:
    """Absolute wrapped difference in radians; NaN where ``estimate`` is NaN (no estimate)."""
    return np.abs(
        np.asarray(wrap_angle(np.asarray(estimate) - np.asarray(truth)), dtype=np.float64)
    )


@dataclass(frozen=True)
class ErrorStats:
    """Mean, median and 95th percentile of an error sample (degrees), with counts."""

    mean: float
    median: float
    p95: float
    n: int
    n_failed: int

    @classmethod
    def from_errors(cls, errors_rad: ArrayLike) -> ErrorStats:
        """Statistics over the finite entries; NaN entries count as failures."""
        e = np.degrees(np.asarray(errors_rad, dtype=np.float64))
        ok = np.isfinite(e)
        if not ok.any():
            return cls(float("nan"), float("nan"), float("nan"), 0, int(e.size))
        v = e[ok]
        return cls(
            float(v.mean()),
            float(np.median(v)),
            float(np.percentile(v, 95)),
            int(v.size),
            int((~ok).sum()),
        )


@dataclass(frozen=True)
class DistanceBins:
    """Error median and 95th percentile per distance bin (Figures 3.7-3.14)."""

    centers_m: NDArray[np.float64]
    median_deg: NDArray[np.float64]
    p95_deg: NDArray[np.float64]
    counts: NDArray[np.int64]


def bin_by_distance(
    distance_m: ArrayLike, errors_rad: ArrayLike, bin_m: float = 0.10, min_count: int = 100
) -> DistanceBins:
    """Bin errors by capture distance (10 cm bins); bins with fewer than ``min_count`` dropped."""
    d = np.asarray(distance_m, dtype=np.float64)
    e = np.degrees(np.asarray(errors_rad, dtype=np.float64))
    ok = np.isfinite(e) & np.isfinite(d)
    d, e = d[ok], e[ok]
    idx = np.floor(d / bin_m).astype(np.int64)
    centers, med, p95, counts = [], [], [], []
    for b in np.unique(idx):
        sel = e[idx == b]
        if sel.size < min_count:
            continue
        centers.append((b + 0.5) * bin_m)
        med.append(np.median(sel))
        p95.append(np.percentile(sel, 95))
        counts.append(sel.size)
    return DistanceBins(
        np.asarray(centers, dtype=np.float64),
        np.asarray(med, dtype=np.float64),
        np.asarray(p95, dtype=np.float64),
        np.asarray(counts, dtype=np.int64),
    )


def sample_pairs(
    n_images: int, n_pairs: int, rng: np.random.Generator, n_images_other: int | None = None
) -> NDArray[np.int64]:
    """Distinct random ordered image pairs, (n_pairs, 2) int64: ``(snapshot, current)``.

    Within one database (``n_images_other`` None) a pair never repeats an image; across two
    databases (day-night) index 0 refers to the first and index 1 to the second database.
    """
    m = n_images if n_images_other is None else n_images_other
    total = n_images * (n_images - 1) if n_images_other is None else n_images * m
    if n_pairs > total:
        raise ValueError(f"cannot draw {n_pairs} distinct pairs from {total}")
    flat = rng.choice(total, size=n_pairs, replace=False)
    if n_images_other is None:
        a = flat // (n_images - 1)
        b = flat % (n_images - 1)
        b = b + (b >= a)
    else:
        a, b = flat // m, flat % m
    return np.stack([a, b], axis=1).astype(np.int64)
