"""BRISK keypoint detection as OpenCV 2.4 and OpenCV 3+ do it (our emulation, for Table 3.3).

Why
---
Table 3.3 reports 623 BRISK keypoints per full-resolution database image (299 at half
resolution), found with OpenCV 2.4.9's BRISK (threshold 30, 3 octaves). OpenCV 5.1's BRISK
(``cv2.xfeatures2d.BRISK_create(30, 3)``) finds more than twice as many on our renders (1371 /
969, see Result), whose SIFT counts match the dissertation's. The BRISK detector changed
between the two versions; this module emulates both so that the change can be measured on the
same images instead of guessed. The feature method ``"BRISK-2.4"``
(:data:`floorbot.vision.features.LEGACY_FEATURE_METHODS`) uses the ``"opencv2.4"`` policy with
this OpenCV's BRISK descriptor; ``floorbot eval density``, ``floorbot bench pose`` and the pose
evaluation can run it beside ``"BRISK"``.

What is emulated
----------------
The scale-space detection of ``BriskScaleSpace`` and ``BriskLayer`` (``features2d/brisk.cpp``)
with its integer and float32 arithmetic, followed by what ``detect`` does after it: the mask
(``KeyPointsFilter::runByPixelsMask``) and the removal of keypoints too close to the border for
the descriptor pattern (``computeDescriptorsAndOrOrientation``). The pyramid is the same in
both versions: layer 0 is the image, layer 1 its two-thirds sample, and layers ``2k`` / ``2k+1``
the half samples of layers ``2k-2`` / ``2k-1`` (``cv2.resize``, ``INTER_AREA``). Corners are
detected with OpenCV itself (AGAST or FAST, see below), their scores are written into each
layer's uint8 score map, and the rest is a port, compiled with numba: the non-maximum test
(``isMax2D``), the 3-D refinement (``refine3D`` with ``getScoreMaxAbove`` / ``getScoreMaxBelow``,
``subpixel2D``, ``refine1D`` / ``refine1D_1`` / ``refine1D_2``), the single-layer path
(``octaves == 0``) and the top-layer path. Scores are lazy as in OpenCV: ``getAgastScore(x, y,
t)`` returns the stored score if it is above 2, else computes the corner score and *stores* it,
and ``isMax2D`` reads the map raw; the keypoints of each layer are refined in the detector's
row-major order, layer by layer, so the result depends on which cells earlier refinements (in
this layer and in the layers above and below) filled, exactly as in OpenCV. ``getScoreAbove`` /
``getScoreBelow``, the area-smoothed ``getAgastScore(x, y, t, scale > 1)`` and ``value()``
exist in both versions' source but are never called, so they are not ported. Keypoint angles
are not computed (the ``angle`` column is -1; OpenCV's ``detect`` fills in the orientation,
which does not change which keypoints are found).

The policies
------------
``"opencv3"`` (OpenCV 3.0 ... 5.x)
    Every layer detects corners with AGAST ``OAST_9_16`` without non-maximum suppression, and
    each corner's exact score is written into the layer's score map before the non-maximum
    loop. Lazy scores are ``agast_cornerScore<OAST_9_16>`` (a binary search from the given
    threshold: 0 for a pixel that is no corner); ``subpixel2D`` picks ``(delta_x, delta_y)`` of
    the better boundary candidate.
``"opencv2.4"`` (OpenCV 2.4.x on x86-64, where ``CV_SSE2`` is always on)
    The base layer detects with FAST 9_16 *with* non-maximum suppression (score strictly above
    all 8 neighbours, non-corners counting 0), and only the survivors' scores are written;
    derived layers detect with FAST 9_16 without suppression, whose keypoint response is 0 in
    2.4, so their score maps start empty. Lazy scores are FAST's ``cornerScore<16>``, whose
    SSE2 branch ignores its threshold argument and returns ``v - 1``, ``v`` being the best
    9-pixel arc's ``max(min d, -max d)`` (``d`` = centre minus circle pixel): for a corner
    this is AGAST's score, for a pixel that is no corner it is negative, and
    ``getAgastScore`` casts it to uchar, so a non-corner cell stores ``256 + v - 1`` (mostly
    > 200). Refinements that read such cells of the layer above or below (the score must not
    exceed the centre's) reject the keypoint. ``subpixel2D`` has the 2.4 bug ``delta_y =
    delta_x1`` (resp. ``delta_x2``) on the boundary branch.
``"opencv2.4-scalar"``
    As ``"opencv2.4"`` with the scalar branch of ``cornerScore<16>`` (a 2.4 build without SSE2,
    e.g. ARM): it returns ``max(threshold, v) - 1``, i.e. 255 for every non-corner cell.

Everything else (pyramid, refinement formulas, float32 rounding, thresholds, border removal) is
the same in both versions' source. AGAST ``OAST_9_16`` and FAST 9_16 define the same corners
(9 contiguous of the 16 circle pixels strictly brighter than centre + threshold or strictly
darker than centre - threshold, 3-pixel image border) in the same row-major order, and
``agast_cornerScore<OAST_9_16>`` equals ``cornerScore<16>`` on corners (both: the largest
threshold at which the pixel is still a corner); likewise ``AGAST_5_8`` / ``cornerScore<8>`` for
the layer-0 "intra octave below" guess, which is the same in both versions.

Validation
----------
``"opencv3"`` reproduces ``cv2.xfeatures2d.BRISK_create(30, 3).detect`` of OpenCV 5.1 exactly:
the same keypoints in the same order, per layer, with identical float32 positions, sizes and
responses, on the rendered database images 0, 100, ..., 700 of LabD / LabN / OfficeD / OfficeN
(32 images at full and 32 at half resolution, ``octaves`` 0 to 4) and on images 0, 128, ...,
640 (24 per resolution) both whole and cropped and masked as :func:`~floorbot.vision.features.
extract_features` does. The tests check this on seeded synthetic textures. ``"opencv2.4"``
cannot be checked against OpenCV 2.4 here (no build for Python 3.11); it differs from
``"opencv3"`` only in the three points above, each read from the 2.4 source.

Result
------
Mean keypoints per image on the 24 renders 0, 128, ..., 640 of the four databases, cropped and
masked with the calibrated camera's :class:`~floorbot.vision.features.FeatureMask` (what
floorbot's BRISK sees), layers 0-5 in brackets:

=============  =========================================  ======================================
policy         full resolution (Table 3.3: 623)           half resolution (Table 3.3: 299)
=============  =========================================  ======================================
opencv3        1371 (377, 273, 258, 197, 170, 98)         969 (428, 202, 198, 80, 47, 13)
opencv2.4      322 (165, 35, 59, 27, 22, 14)              195 (156, 10, 18, 4, 5, 2)
2.4-scalar     316                                        191
=============  =========================================  ======================================

One change at a time (full resolution): 2.4's detection and score writing alone give 1215, its
``subpixel2D`` bug alone 1372, its wrapped lazy scores alone 372. The wrapped scores are the
change that matters: the detector change explains more than the gap, 2.4 finding 0.23 (full) /
0.20 (half) times the keypoints of 5.1 where Table 3.3 has 0.45 / 0.31 times our 5.1 counts.
"""

from __future__ import annotations

import math
from typing import Any

import cv2
import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from floorbot.errors import ImageFormatError, InputError

__all__ = ["POLICIES", "detect_brisk"]

_cv: Any = cv2  # the cv2 type stubs lag behind the 5.x module layout

POLICIES = ("opencv3", "opencv2.4", "opencv2.4-scalar")
# how a lazily computed 9_16 score is obtained, by policy (see the module docstring)
_SCORE_AGAST, _SCORE_FAST_SSE2, _SCORE_FAST_SCALAR = 0, 1, 2
_SCORE_MODE = {
    "opencv3": _SCORE_AGAST,
    "opencv2.4": _SCORE_FAST_SSE2,
    "opencv2.4-scalar": _SCORE_FAST_SCALAR,
}

_BASIC_SIZE = np.float32(12.0)  # BriskScaleSpace::basicSize_

# Bresenham circle of radius 3 (FAST makeOffsets order) and the 3 x 3 ring, as (dx, dy)
_RING16_DX = np.array([0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1], np.int64)
_RING16_DY = np.array([3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3], np.int64)
_RING8_DX = np.array([0, 1, 1, 1, 0, -1, -1, -1], np.int64)
_RING8_DY = np.array([1, 1, 0, -1, -1, -1, 0, 1], np.int64)

_F0 = np.float32(0.0)
_F05 = np.float32(0.5)
_F1 = np.float32(1.0)
_F2 = np.float32(2.0)
_F3 = np.float32(3.0)
_F4 = np.float32(4.0)
_F6 = np.float32(6.0)
_F8 = np.float32(8.0)
_F15 = np.float32(1.5)
_F075 = np.float32(0.75)
_F025 = np.float32(0.25)
_F07 = np.float32(0.7)
_F18 = np.float32(18.0)
_F1024 = np.float32(1024.0)
_F2048 = np.float32(2048.0)
_F3072 = np.float32(3072.0)
_F_TWO_THIRDS = np.float32(2.0 / 3.0)
_F_FOUR_THIRDS = np.float32(4.0 / 3.0)


# --- corner scores ----------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _best_arc(img, p, cols, ring_dx, ring_dy, arc, d):
    """``max`` over the ring's arcs of ``arc`` pixels of ``max(min d, -max d)``, d = c - pixel."""
    n = ring_dx.shape[0]
    c = np.int64(img[p])
    for k in range(n):
        d[k] = c - np.int64(img[p + ring_dy[k] * cols + ring_dx[k]])
        d[k + n] = d[k]
    best = -1000
    for k in range(n):
        lo = 1000
        hi = -1000
        for j in range(arc):
            v = d[k + j]
            lo = min(lo, v)
            hi = max(hi, v)
        best = max(best, max(lo, -hi))
    return best


@njit(cache=True, error_model="numpy")
def _score_from_arc(v, threshold, mode):
    """The corner-score function's value for the best arc ``v`` and its threshold argument."""
    if mode == _SCORE_AGAST:  # binary search upwards from `threshold`
        return max(threshold, v - 1)
    if mode == _SCORE_FAST_SSE2:  # cornerScore, SSE2 branch: ignores `threshold`
        return v - 1
    return max(threshold, v) - 1  # cornerScore, scalar branch


@njit(cache=True, error_model="numpy")
def _score16(imgs, scores, base, rows, cols, x, y, threshold, mode, d):
    """``BriskLayer::getAgastScore(int x, int y, int threshold)``: cached, writes the map."""
    if x < 3 or y < 3 or x >= cols - 3 or y >= rows - 3:
        return 0
    p = base + y * cols + x
    stored = np.int64(scores[p])
    if stored > 2:
        return stored
    v = _best_arc(imgs, p, cols, _RING16_DX, _RING16_DY, 9, d)
    s = _score_from_arc(v, threshold - 1, mode) & 0xFF  # stored as uchar
    if s < threshold:
        s = 0
    scores[p] = s
    return s


@njit(cache=True, error_model="numpy")
def _score58(imgs, base, rows, cols, x, y, threshold, mode, d):
    """``BriskLayer::getAgastScore_5_8``: 5 of the 8 pixels around; not cached."""
    if x < 2 or y < 2 or x >= cols - 2 or y >= rows - 2:
        return 0
    p = base + y * cols + x
    v = _best_arc(imgs, p, cols, _RING8_DX, _RING8_DY, 5, d)
    s = _score_from_arc(v, threshold - 1, mode)
    if s < threshold:
        s = 0
    return s


@njit(cache=True, error_model="numpy")
def _score_f(imgs, scores, base, rows, cols, xf, yf, threshold, mode, d):
    """``getAgastScore(float xf, float yf, int threshold)``: bilinear, touches 4 cells."""
    x = int(xf)
    rx1 = xf - np.float32(x)
    rx = _F1 - rx1
    y = int(yf)
    ry1 = yf - np.float32(y)
    ry = _F1 - ry1
    s00 = np.float32(_score16(imgs, scores, base, rows, cols, x, y, threshold, mode, d))
    s10 = np.float32(_score16(imgs, scores, base, rows, cols, x + 1, y, threshold, mode, d))
    s01 = np.float32(_score16(imgs, scores, base, rows, cols, x, y + 1, threshold, mode, d))
    s11 = np.float32(_score16(imgs, scores, base, rows, cols, x + 1, y + 1, threshold, mode, d))
    val = rx * ry * s00 + rx1 * ry * s10 + rx * ry1 * s01 + rx1 * ry1 * s11
    return int(val) & 0xFF


# --- refinement -------------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _std_max(a, b):
    """``std::max(a, b)``: ``b`` if ``a < b`` else ``a``."""
    return b if a < b else a


@njit(cache=True, error_model="numpy")
def _quad(c1, c2, c3, c4, c5, c6, dx, dy):
    """The fitted quadratic at ``(dx, dy)``, in float32 and C++ evaluation order."""
    t = np.float32(c1) * dx * dx + np.float32(c2) * dy * dy
    t = t + np.float32(c3) * dx
    t = t + np.float32(c4) * dy
    t = t + np.float32(c5) * dx * dy
    t = t + np.float32(c6)
    return t / _F18


@njit(cache=True, error_model="numpy")
def _clamp1(v):
    """``v`` clamped to [-1, 1] (NaN stays NaN, as in OpenCV's if / else if)."""
    if v > _F1:
        return _F1
    if v < -_F1:
        return -_F1
    return v


@njit(cache=True, error_model="numpy")
def _subpixel2d(s_0_0, s_0_1, s_0_2, s_1_0, s_1_1, s_1_2, s_2_0, s_2_1, s_2_2, bug):
    """``BriskScaleSpace::subpixel2D`` -> ``(max, delta_x, delta_y)``; ``s_i_j`` at (x+i-1, y+j-1).

    ``bug`` reproduces OpenCV 2.4's boundary branch, which returns ``delta_y = delta_x``.
    """
    tmp1 = s_0_0 + s_0_2 - 2 * s_1_1 + s_2_0 + s_2_2
    coeff1 = 3 * (tmp1 + s_0_1 - ((s_1_0 + s_1_2) << 1) + s_2_1)
    coeff2 = 3 * (tmp1 - ((s_0_1 + s_2_1) << 1) + s_1_0 + s_1_2)
    tmp2 = s_0_2 - s_2_0
    tmp3 = s_0_0 + tmp2 - s_2_2
    tmp4 = tmp3 - 2 * tmp2
    coeff3 = -3 * (tmp3 + s_0_1 - s_2_1)
    coeff4 = -3 * (tmp4 + s_1_0 - s_1_2)
    coeff5 = (s_0_0 - s_0_2 - s_2_0 + s_2_2) << 2
    coeff6 = (
        -(s_0_0 + s_0_2 - ((s_1_0 + s_0_1 + s_1_2 + s_2_1) << 1) - 5 * s_1_1 + s_2_0 + s_2_2)
    ) << 1

    h_det = 4 * coeff1 * coeff2 - coeff5 * coeff5
    if h_det == 0:
        return np.float32(coeff6) / _F18, _F0, _F0

    if not (h_det > 0 and coeff1 < 0):
        # the maximum is at one of the four patch corners
        tmp_max = coeff3 + coeff4 + coeff5
        delta_x = _F1
        delta_y = _F1
        tmp = -coeff3 + coeff4 - coeff5
        if tmp > tmp_max:
            tmp_max = tmp
            delta_x = -_F1
            delta_y = _F1
        tmp = coeff3 - coeff4 - coeff5
        if tmp > tmp_max:
            tmp_max = tmp
            delta_x = _F1
            delta_y = -_F1
        tmp = -coeff3 - coeff4 + coeff5
        if tmp > tmp_max:
            tmp_max = tmp
            delta_x = -_F1
            delta_y = -_F1
        return np.float32(tmp_max + coeff1 + coeff2 + coeff6) / _F18, delta_x, delta_y

    neg_det = np.float32(-h_det)
    delta_x = np.float32(2 * coeff2 * coeff3 - coeff4 * coeff5) / neg_det
    delta_y = np.float32(2 * coeff1 * coeff4 - coeff3 * coeff5) / neg_det
    tx = delta_x > 1.0
    tx_ = (not tx) and delta_x < -1.0
    ty = delta_y > 1.0
    ty_ = delta_y < -1.0
    if tx or tx_ or ty or ty_:
        dx1 = _F0
        dx2 = _F0
        dy1 = _F0
        dy2 = _F0
        if tx:
            dx1 = _F1
            dy1 = _clamp1(np.float32(-(coeff4 + coeff5)) / np.float32(2 * coeff2))
        elif tx_:
            dx1 = -_F1
            dy1 = _clamp1(np.float32(-(coeff4 - coeff5)) / np.float32(2 * coeff2))
        if ty:
            dy2 = _F1
            dx2 = _clamp1(np.float32(-(coeff3 + coeff5)) / np.float32(2 * coeff1))
        elif ty_:
            dy2 = -_F1
            dx2 = _clamp1(np.float32(-(coeff3 - coeff5)) / np.float32(2 * coeff1))
        max1 = _quad(coeff1, coeff2, coeff3, coeff4, coeff5, coeff6, dx1, dy1)
        max2 = _quad(coeff1, coeff2, coeff3, coeff4, coeff5, coeff6, dx2, dy2)
        if max1 > max2:
            return max1, dx1, (dx1 if bug else dy1)
        return max2, dx2, (dx2 if bug else dy2)

    return _quad(coeff1, coeff2, coeff3, coeff4, coeff5, coeff6, delta_x, delta_y), delta_x, delta_y


@njit(cache=True, error_model="numpy")
def _refine1d_fit(s_05, s0, s05, ka, kb, kc, lo, hi, div):
    """The parabola fit shared by ``refine1D``, ``refine1D_1`` and ``refine1D_2``: the scores
    below, at and above (in 1/1024) weighted by the integer coefficients ``ka``, ``kb``, ``kc``
    give the parabola's terms; the scale is clamped to ``[lo, hi]`` and the maximum divided by
    ``div`` -> ``(scale, max)``."""
    i_05 = int(1024.0 * np.float64(s_05) + 0.5)
    i0 = int(1024.0 * np.float64(s0) + 0.5)
    i05 = int(1024.0 * np.float64(s05) + 0.5)
    a = ka[0] * i_05 + ka[1] * i0 + ka[2] * i05
    if a >= 0:
        if s0 >= s_05 and s0 >= s05:
            return _F1, s0
        if s_05 >= s0 and s_05 >= s05:
            return lo, s_05
        if s05 >= s0 and s05 >= s_05:
            return hi, s05
    b = kb[0] * i_05 + kb[1] * i0 + kb[2] * i05
    ret = np.float32(-b) / np.float32(2 * a)
    if ret < lo:
        ret = lo
    elif ret > hi:
        ret = hi
    c = kc[0] * i_05 + kc[1] * i0 + kc[2] * i05
    mx = np.float32(c) + np.float32(a) * ret * ret + np.float32(b) * ret
    return ret, mx / div


@njit(cache=True, error_model="numpy")
def _refine1d(s_05, s0, s05):
    """``refine1D`` (around an octave) -> ``(scale, max)``."""
    return _refine1d_fit(
        s_05, s0, s05, (16, -24, 8), (-40, 54, -14), (24, -27, 6), _F075, _F15, _F3072
    )


@njit(cache=True, error_model="numpy")
def _refine1d_1(s_05, s0, s05):
    """``refine1D_1`` (around an intra-octave) -> ``(scale, max)``."""
    return _refine1d_fit(
        s_05,
        s0,
        s05,
        (9, -18, 9),
        (-21, 36, -15),
        (12, -16, 6),
        _F_TWO_THIRDS,
        _F_FOUR_THIRDS,
        _F2048,
    )


@njit(cache=True, error_model="numpy")
def _refine1d_2(s_05, s0, s05):
    """``refine1D_2`` (around octave 0) -> ``(scale, max)``."""
    return _refine1d_fit(s_05, s0, s05, (2, -4, 2), (-5, 8, -3), (3, -3, 1), _F07, _F15, _F1024)


@njit(cache=True, error_model="numpy")
def _is_max2d(scores, base, cols, x, y):
    """``BriskScaleSpace::isMax2D``: reads the score map raw (no recomputation)."""
    p = base + y * cols + x
    center = np.int64(scores[p])
    s_10 = np.int64(scores[p - 1])
    s10 = np.int64(scores[p + 1])
    s0_1 = np.int64(scores[p - cols])
    s01 = np.int64(scores[p + cols])
    s_11 = np.int64(scores[p + cols - 1])
    s11 = np.int64(scores[p + cols + 1])
    s1_1 = np.int64(scores[p - cols + 1])
    s_1_1 = np.int64(scores[p - cols - 1])
    if (
        center < s_10
        or center < s10
        or center < s0_1
        or center < s01
        or center < s_11
        or center < s11
        or center < s1_1
        or center < s_1_1
    ):
        return False
    smoothed = 4 * center + 2 * (s_10 + s10 + s0_1 + s01) + s_1_1 + s1_1 + s_11 + s11
    for dy in range(-1, 2):
        for dx in range(-1, 2):
            if dx == 0 and dy == 0:
                continue
            if np.int64(scores[p + dy * cols + dx]) != center:
                continue
            q = p + dy * cols + dx
            other = (
                np.int64(scores[q - cols - 1])
                + 2 * np.int64(scores[q - cols])
                + np.int64(scores[q - cols + 1])
                + 2 * np.int64(scores[q - 1])
                + 4 * np.int64(scores[q])
                + 2 * np.int64(scores[q + 1])
                + np.int64(scores[q + cols - 1])
                + 2 * np.int64(scores[q + cols])
                + np.int64(scores[q + cols + 1])
            )
            if other > smoothed:
                return False
    return True


@njit(cache=True, error_model="numpy")
def _patch_subpixel(imgs, scores, base, rows, cols, x, y, mode, bug, d):
    """subpixel2D of the 3 x 3 integer-indexed scores around (x, y) (int getAgastScore)."""
    s_0_0 = _score16(imgs, scores, base, rows, cols, x - 1, y - 1, 1, mode, d)
    s_1_0 = _score16(imgs, scores, base, rows, cols, x, y - 1, 1, mode, d)
    s_2_0 = _score16(imgs, scores, base, rows, cols, x + 1, y - 1, 1, mode, d)
    s_2_1 = _score16(imgs, scores, base, rows, cols, x + 1, y, 1, mode, d)
    s_1_1 = _score16(imgs, scores, base, rows, cols, x, y, 1, mode, d)
    s_0_1 = _score16(imgs, scores, base, rows, cols, x - 1, y, 1, mode, d)
    s_0_2 = _score16(imgs, scores, base, rows, cols, x - 1, y + 1, 1, mode, d)
    s_1_2 = _score16(imgs, scores, base, rows, cols, x, y + 1, 1, mode, d)
    s_2_2 = _score16(imgs, scores, base, rows, cols, x + 1, y + 1, 1, mode, d)
    return _subpixel2d(s_0_0, s_0_1, s_0_2, s_1_0, s_1_1, s_1_2, s_2_0, s_2_1, s_2_2, bug)


@njit(cache=True, error_model="numpy")
def _patch_subpixel_f(imgs, scores, base, rows, cols, px, py, mode, bug, d):
    """As :func:`_patch_subpixel` through the float getAgastScore (integer-valued points)."""
    fx = np.float32(px)
    fy = np.float32(py)
    s_0_0 = _score_f(imgs, scores, base, rows, cols, fx - _F1, fy - _F1, 1, mode, d)
    s_1_0 = _score_f(imgs, scores, base, rows, cols, fx, fy - _F1, 1, mode, d)
    s_2_0 = _score_f(imgs, scores, base, rows, cols, fx + _F1, fy - _F1, 1, mode, d)
    s_2_1 = _score_f(imgs, scores, base, rows, cols, fx + _F1, fy, 1, mode, d)
    s_1_1 = _score_f(imgs, scores, base, rows, cols, fx, fy, 1, mode, d)
    s_0_1 = _score_f(imgs, scores, base, rows, cols, fx - _F1, fy, 1, mode, d)
    s_0_2 = _score_f(imgs, scores, base, rows, cols, fx - _F1, fy + _F1, 1, mode, d)
    s_1_2 = _score_f(imgs, scores, base, rows, cols, fx, fy + _F1, 1, mode, d)
    s_2_2 = _score_f(imgs, scores, base, rows, cols, fx + _F1, fy + _F1, 1, mode, d)
    return _subpixel2d(s_0_0, s_0_1, s_0_2, s_1_0, s_1_1, s_1_2, s_2_0, s_2_1, s_2_2, bug)


@njit(cache=True, error_model="numpy")
def _ring_sum(imgs, scores, b, r, c, x, y, mode, d):
    """``2 * (4-neighbours) + (diagonals)`` of the int scores around (x, y)."""
    s4 = (
        _score16(imgs, scores, b, r, c, x - 1, y, 1, mode, d)
        + _score16(imgs, scores, b, r, c, x + 1, y, 1, mode, d)
        + _score16(imgs, scores, b, r, c, x, y + 1, 1, mode, d)
        + _score16(imgs, scores, b, r, c, x, y - 1, 1, mode, d)
    )
    sd = (
        _score16(imgs, scores, b, r, c, x + 1, y + 1, 1, mode, d)
        + _score16(imgs, scores, b, r, c, x - 1, y + 1, 1, mode, d)
        + _score16(imgs, scores, b, r, c, x + 1, y - 1, 1, mode, d)
        + _score16(imgs, scores, b, r, c, x - 1, y - 1, 1, mode, d)
    )
    return 2 * s4 + sd


@njit(cache=True, error_model="numpy")
def _window_sample(k, n, lo, hi):
    """Sample ``k`` of ``n`` along one axis of the window ``[lo, hi]`` -> (float position, cell):
    the fractional edges at ``lo`` / ``hi`` (cells ``int(lo) + 1`` / ``int(hi)``), the integers
    between."""
    if k == 0:
        return lo, int(lo) + 1
    if k == n - 1:
        return hi, int(hi)
    i = int(lo) + k
    return np.float32(i), i


@njit(cache=True, error_model="numpy")
def _scan_window(imgs, scores, b, r, c, x_1, x1, y_1, y1, threshold, tie_break, mode, d):
    """The maximum search of ``getScoreMaxAbove`` / ``getScoreMaxBelow`` -> (max, ok, x, y).

    Scans the window ``[x_1, x1] x [y_1, y1]`` of another layer row by row: its border samples
    through the float getAgastScore (at the fractional edges ``x_1``, ``x1``, ``y_1``, ``y1``
    and the integers between), its inner cells through the int one. Any sample above
    ``threshold``, except on the bottom row, fails the search (``ok`` False). ``tie_break``
    (``getScoreMaxBelow``) moves the maximum to an inner cell of equal score whose smoothed
    neighbourhood is larger. The position is reported as OpenCV does: ``int(x_1) + 1`` for the
    left edge, ``int(x1)`` for the right one (likewise in y).
    """
    ix_1, ix1, iy_1, iy1 = int(x_1), int(x1), int(y_1), int(y1)
    n_cols = ix1 - ix_1 + 2
    n_rows = iy1 - iy_1 + 2
    thr = np.float32(threshold)
    mx = np.float32(-1.0)  # below any score: the first sample always becomes the maximum
    max_x = ix_1 + 1
    max_y = iy_1 + 1
    for row in range(n_rows):
        yf, y = _window_sample(row, n_rows, y_1, y1)
        for col in range(n_cols):
            xf, ix = _window_sample(col, n_cols, x_1, x1)
            inner = 0 < row < n_rows - 1 and 0 < col < n_cols - 1
            if inner:
                t = np.float32(_score16(imgs, scores, b, r, c, ix, y, 1, mode, d))
            else:
                t = np.float32(_score_f(imgs, scores, b, r, c, xf, yf, 1, mode, d))
            if row < n_rows - 1 and t > thr:
                return _F0, False, 0, 0
            if tie_break and inner and t == mx:
                t1 = _ring_sum(imgs, scores, b, r, c, ix, y, mode, d)
                t2 = _ring_sum(imgs, scores, b, r, c, max_x, max_y, mode, d)
                if t1 > t2:
                    max_x = ix
                    max_y = y
            if t > mx:
                mx = t
                max_x = ix
                max_y = y
    return mx, True, max_x, max_y


@njit(cache=True, error_model="numpy")
def _saturate_delta(dx, dy):
    """Clamp ``(dx, dy)`` to [-1, 1]; the flag says whether neither needed it."""
    inside = not (dx > _F1 or dx < -_F1 or dy > _F1 or dy < -_F1)
    return _clamp1(dx), _clamp1(dy), inside


@njit(cache=True, error_model="numpy")
def _score_max_above(
    imgs, scores, offs, rows, cols, layer, x_layer, y_layer, threshold, mode, bug, d
):
    """``getScoreMaxAbove`` -> ``(max, ismax, dx, dy)``."""
    la = layer + 1
    b, r, c = offs[la], rows[la], cols[la]
    if layer % 2 == 0:  # octave
        x_1 = np.float32(4 * x_layer - 1 - 2) / _F6
        x1 = np.float32(4 * x_layer - 1 + 2) / _F6
        y_1 = np.float32(4 * y_layer - 1 - 2) / _F6
        y1 = np.float32(4 * y_layer - 1 + 2) / _F6
    else:  # intra
        x_1 = np.float32(6 * x_layer - 1 - 3) / _F8
        x1 = np.float32(6 * x_layer - 1 + 3) / _F8
        y_1 = np.float32(6 * y_layer - 1 - 3) / _F8
        y1 = np.float32(6 * y_layer - 1 + 3) / _F8
    mx, ok, max_x, max_y = _scan_window(
        imgs, scores, b, r, c, x_1, x1, y_1, y1, threshold, False, mode, d
    )
    if not ok:
        return _F0, False, _F0, _F0
    refined, dx_1, dy_1 = _patch_subpixel(imgs, scores, b, r, c, max_x, max_y, mode, bug, d)
    real_x = np.float32(max_x) + dx_1
    real_y = np.float32(max_y) + dy_1
    if layer % 2 == 0:
        dx = (real_x * _F6 + _F1) / _F4 - np.float32(x_layer)
        dy = (real_y * _F6 + _F1) / _F4 - np.float32(y_layer)
    else:
        dx = (real_x * _F8 + _F1) / _F6 - np.float32(x_layer)
        dy = (real_y * _F8 + _F1) / _F6 - np.float32(y_layer)
    dx, dy, inside = _saturate_delta(dx, dy)
    return (_std_max(refined, mx) if inside else mx), True, dx, dy


@njit(cache=True, error_model="numpy")
def _score_max_below(
    imgs, scores, offs, rows, cols, layer, x_layer, y_layer, threshold, mode, bug, d
):
    """``getScoreMaxBelow`` -> ``(max, ismax, dx, dy)``."""
    if layer % 2 == 0:  # octave
        x_1 = np.float32(8 * x_layer + 1 - 4) / _F6
        x1 = np.float32(8 * x_layer + 1 + 4) / _F6
        y_1 = np.float32(8 * y_layer + 1 - 4) / _F6
        y1 = np.float32(8 * y_layer + 1 + 4) / _F6
    else:
        x_1 = np.float32(6 * x_layer + 1 - 3) / _F4
        x1 = np.float32(6 * x_layer + 1 + 3) / _F4
        y_1 = np.float32(6 * y_layer + 1 - 3) / _F4
        y1 = np.float32(6 * y_layer + 1 + 3) / _F4
    lb = layer - 1
    b, r, c = offs[lb], rows[lb], cols[lb]
    mx, ok, max_x, max_y = _scan_window(
        imgs, scores, b, r, c, x_1, x1, y_1, y1, threshold, True, mode, d
    )
    if not ok:
        return _F0, False, _F0, _F0
    refined, dx_1, dy_1 = _patch_subpixel(imgs, scores, b, r, c, max_x, max_y, mode, bug, d)
    real_x = np.float64(np.float32(max_x) + dx_1)
    real_y = np.float64(np.float32(max_y) + dy_1)
    if layer % 2 == 0:  # computed in double, as in OpenCV
        dx = np.float32((real_x * 6.0 + 1.0) / 8.0) - np.float32(x_layer)
        dy = np.float32((real_y * 6.0 + 1.0) / 8.0) - np.float32(y_layer)
    else:
        dx = np.float32((real_x * 4.0 - 1.0) / 6.0) - np.float32(x_layer)
        dy = np.float32((real_y * 4.0 - 1.0) / 6.0) - np.float32(y_layer)
    dx, dy, inside = _saturate_delta(dx, dy)
    return (_std_max(refined, mx) if inside else mx), True, dx, dy


@njit(cache=True, error_model="numpy")
def _refine3d(
    imgs, scores, offs, rows, cols, scales, offsets, layer, x_layer, y_layer, mode, bug, d
):
    """``refine3D`` -> ``(score, ismax, x, y, scale)`` in image coordinates."""
    b, r, c = offs[layer], rows[layer], cols[layer]
    lscale = scales[layer]
    loff = offsets[layer]
    fxl = np.float32(x_layer)
    fyl = np.float32(y_layer)
    center = _score16(imgs, scores, b, r, c, x_layer, y_layer, 1, mode, d)
    max_above, ismax, dxa, dya = _score_max_above(
        imgs, scores, offs, rows, cols, layer, x_layer, y_layer, center, mode, bug, d
    )
    if not ismax:
        return _F0, False, _F0, _F0, _F0

    if layer % 2 == 0:  # octave
        if layer == 0:  # guess the lower intra-octave from the 5_8 scores
            s_0_0 = _score58(imgs, b, r, c, x_layer - 1, y_layer - 1, 1, mode, d)
            s_1_0 = _score58(imgs, b, r, c, x_layer, y_layer - 1, 1, mode, d)
            s_2_0 = _score58(imgs, b, r, c, x_layer + 1, y_layer - 1, 1, mode, d)
            s_2_1 = _score58(imgs, b, r, c, x_layer + 1, y_layer, 1, mode, d)
            s_1_1 = _score58(imgs, b, r, c, x_layer, y_layer, 1, mode, d)
            s_0_1 = _score58(imgs, b, r, c, x_layer - 1, y_layer, 1, mode, d)
            s_0_2 = _score58(imgs, b, r, c, x_layer - 1, y_layer + 1, 1, mode, d)
            s_1_2 = _score58(imgs, b, r, c, x_layer, y_layer + 1, 1, mode, d)
            s_2_2 = _score58(imgs, b, r, c, x_layer + 1, y_layer + 1, 1, mode, d)
            max_below = max(s_0_0, s_1_0, s_2_0, s_2_1, s_1_1, s_0_1, s_0_2, s_1_2, s_2_2)
            _, dxb, dyb = _subpixel2d(
                s_0_0, s_0_1, s_0_2, s_1_0, s_1_1, s_1_2, s_2_0, s_2_1, s_2_2, bug
            )
            max_below_f = np.float32(max_below)
        else:
            max_below_f, ismax, dxb, dyb = _score_max_below(
                imgs, scores, offs, rows, cols, layer, x_layer, y_layer, center, mode, bug, d
            )
            if not ismax:
                return _F0, False, _F0, _F0, _F0
        max_layer, dxl, dyl = _patch_subpixel(imgs, scores, b, r, c, x_layer, y_layer, mode, bug, d)
        s0 = _std_max(np.float32(center), max_layer)
        if layer == 0:
            scale, mx = _refine1d_2(max_below_f, s0, max_above)
        else:
            scale, mx = _refine1d(max_below_f, s0, max_above)
        if scale > 1.0:
            r0 = (_F15 - scale) / _F05
            x, y = _blend(r0, dxl, dyl, dxa, dya, fxl, fyl, lscale, loff)
        elif layer == 0:
            r0 = (scale - _F05) / _F05
            x, y = _blend(r0, dxl, dyl, dxb, dyb, fxl, fyl, _F1, _F0)
        else:
            r0 = (scale - _F075) / _F025
            x, y = _blend(r0, dxl, dyl, dxb, dyb, fxl, fyl, lscale, loff)
    else:  # intra-octave
        max_below_f, ismax, dxb, dyb = _score_max_below(
            imgs, scores, offs, rows, cols, layer, x_layer, y_layer, center, mode, bug, d
        )
        if not ismax:
            return _F0, False, _F0, _F0, _F0
        max_layer, dxl, dyl = _patch_subpixel(imgs, scores, b, r, c, x_layer, y_layer, mode, bug, d)
        s0 = _std_max(np.float32(center), max_layer)
        scale, mx = _refine1d_1(max_below_f, s0, max_above)
        if scale > 1.0:
            r0 = _F4 - scale * _F3
            x, y = _blend(r0, dxl, dyl, dxa, dya, fxl, fyl, lscale, loff)
        else:
            r0 = scale * _F3 - _F2
            x, y = _blend(r0, dxl, dyl, dxb, dyb, fxl, fyl, lscale, loff)
    return mx, True, x, y, scale * lscale


@njit(cache=True, error_model="numpy")
def _blend(r0, dx0, dy0, dx1, dy1, fx, fy, scale, offset):
    """``refine3D``'s position: the sub-pixel offsets of this layer (weight ``r0``) and of the
    layer above or below (``1 - r0``) added to the cell ``(fx, fy)``, then mapped to image
    coordinates by the layer's ``scale`` and ``offset``."""
    r1 = _F1 - r0
    x = (r0 * dx0 + r1 * dx1 + fx) * scale + offset
    y = (r0 * dy0 + r1 * dy1 + fy) * scale + offset
    return x, y


@njit(cache=True, error_model="numpy")
def _get_keypoints(
    imgs, scores, offs, rows, cols, scales, offsets, kx, ky, kstart, threshold, mode, bug
):
    """``BriskScaleSpace::getKeypoints`` after corner detection.

    Returns ``(x, y, size, response, layer)`` arrays (float32, int64) in OpenCV's order.
    """
    n_layers = offs.shape[0]
    n_max = kx.shape[0]
    out_x = np.empty(n_max, np.float32)
    out_y = np.empty(n_max, np.float32)
    out_size = np.empty(n_max, np.float32)
    out_resp = np.empty(n_max, np.float32)
    out_layer = np.empty(n_max, np.int64)
    d = np.empty(32, np.int64)  # circle differences, scratch
    n = 0
    for i in range(n_layers):
        b, r, c = offs[i], rows[i], cols[i]
        for k in range(kstart[i], kstart[i + 1]):
            px = kx[k]
            py = ky[k]
            if not _is_max2d(scores, b, c, px, py):
                continue
            if n_layers == 1 or i == n_layers - 1:
                if n_layers > 1:  # top layer: only check the layer below
                    center = _score_f(
                        imgs, scores, b, r, c, np.float32(px), np.float32(py), threshold, mode, d
                    )
                    _, ismax, _, _ = _score_max_below(
                        imgs, scores, offs, rows, cols, i, px, py, center, mode, bug, d
                    )
                    if not ismax:
                        continue
                mx, dx, dy = _patch_subpixel_f(imgs, scores, b, r, c, px, py, mode, bug, d)
                out_x[n] = (np.float32(px) + dx) * scales[i] + offsets[i]
                out_y[n] = (np.float32(py) + dy) * scales[i] + offsets[i]
                out_size[n] = _BASIC_SIZE * scales[i]
                out_resp[n] = mx
                out_layer[n] = i
                n += 1
                continue
            score, ismax, x, y, scale = _refine3d(
                imgs, scores, offs, rows, cols, scales, offsets, i, px, py, mode, bug, d
            )
            if not ismax:
                continue
            if score > np.float32(threshold):
                out_x[n] = x
                out_y[n] = y
                out_size[n] = _BASIC_SIZE * scale
                out_resp[n] = score
                out_layer[n] = i
                n += 1
    return out_x[:n], out_y[:n], out_size[:n], out_resp[:n], out_layer[:n]


# --- pyramid, corners, post-filters -----------------------------------------------------------
def _pyramid(image: NDArray[np.uint8], n_layers: int) -> list[NDArray[np.uint8]]:
    """``BriskScaleSpace::constructPyramid``: full, 2/3, then half samples of the two."""
    layers = [image]
    if n_layers > 1:
        rows, cols = image.shape
        layers.append(_resize(image, 2 * (rows // 3), 2 * (cols // 3)))
    for i in range(2, n_layers, 2):
        for src in (layers[i - 2], layers[i - 1]):
            layers.append(_resize(src, src.shape[0] // 2, src.shape[1] // 2))
    return layers


def _resize(src: NDArray[np.uint8], rows: int, cols: int) -> NDArray[np.uint8]:
    if rows < 1 or cols < 1:
        raise InputError(
            "octaves", f"too many octaves for a {src.shape} layer: the next layer would be empty"
        )
    out = _cv.resize(src, (cols, rows), interpolation=cv2.INTER_AREA)
    return np.ascontiguousarray(out, dtype=np.uint8)


def _agast(threshold: int) -> Any:
    # OpenCV 5 moved AGAST to the contrib module xfeatures2d; OpenCV 3 / 4 have it at top level.
    mod = _cv if hasattr(_cv, "AgastFeatureDetector_create") else _cv.xfeatures2d
    return mod.AgastFeatureDetector_create(threshold, False, mod.AgastFeatureDetector_OAST_9_16)


def _corners(
    layer: NDArray[np.uint8], threshold: int, policy: str, base_layer: bool
) -> tuple[NDArray[np.int64], NDArray[np.int64], NDArray[np.float32]]:
    """``BriskLayer::getAgastPoints``: corner positions (row-major) and the scores it writes."""
    if policy == "opencv3":
        detector = _agast(threshold)
    else:  # 2.4: FAST 9_16, with non-max suppression on the base layer only
        detector = _cv.FastFeatureDetector_create(
            threshold, base_layer, cv2.FastFeatureDetector_TYPE_9_16
        )
    kps = detector.detect(layer, None)
    n = len(kps)
    pts = np.asarray(_cv.KeyPoint_convert(kps), np.float32).reshape(n, 2)
    resp = np.fromiter((k.response for k in kps), np.float32, n)
    return pts[:, 0].astype(np.int64), pts[:, 1].astype(np.int64), resp


def _pattern_border_px(pattern_scale: float = 1.0) -> NDArray[np.int64]:
    """``BRISK::sizeList_``: border (px) that each of the 64 pattern scales needs."""
    f = 0.85 * pattern_scale
    radii = [np.float32(f * r) for r in (0.0, 2.9, 4.9, 7.4, 10.8)]
    numbers = (1, 10, 14, 15, 20)
    lb_scale = np.float32(math.log(float(np.float32(30.0))) / math.log(2.0))
    lb_step = np.float32(lb_scale / np.float32(64))
    sizes = np.zeros(64, np.int64)
    sigma_scale = np.float32(1.3)
    for s in range(64):
        scale = np.float32(math.pow(2.0, float(np.float32(np.float32(s) * lb_step))))
        for ring, (radius, number) in enumerate(zip(radii, numbers, strict=True)):
            if ring == 0:
                sigma = sigma_scale * scale * np.float32(0.5)
            else:
                sigma = np.float32(
                    float(sigma_scale * scale) * float(radius) * math.sin(math.pi / number)
                )
            size = math.ceil(float(np.float32(scale * radius) + sigma)) + 1
            sizes[s] = max(sizes[s], size)
    return sizes


_BORDER_PX = _pattern_border_px()


def _inside_pattern_border(
    x: NDArray[np.float32],
    y: NDArray[np.float32],
    size: NDArray[np.float32],
    shape: tuple[int, int],
) -> NDArray[np.bool_]:
    """Keypoints that ``computeDescriptorsAndOrOrientation`` keeps (pattern inside the image)."""
    log2 = np.float32(0.693147180559945)
    lb_scalerange = np.float32(np.log(np.float32(30.0)) / log2)
    basic_size06 = np.float32(12.0) * np.float32(0.6)
    ratio = np.float32(64) / lb_scalerange
    lg = np.log((size / basic_size06).astype(np.float32)) / log2
    scale = np.trunc((ratio * lg).astype(np.float32).astype(np.float64) + 0.5).astype(np.int64)
    scale = np.clip(scale, 0, 63)
    border = _BORDER_PX[scale].astype(np.float32)
    rows, cols = shape
    return (x >= border) & (x < cols - border) & (y >= border) & (y < rows - border)


def detect_brisk(
    image: ArrayLike,
    threshold: int = 30,
    octaves: int = 3,
    policy: str = "opencv3",
    mask: ArrayLike | None = None,
) -> NDArray[np.float64]:
    """BRISK keypoints of a grey image as OpenCV 3+ or OpenCV 2.4 detect them.

    Parameters
    ----------
    image : (H, W) uint8 array_like
        Grey image.
    threshold : int
        AGAST/FAST detection threshold, 1..255 (OpenCV's default and Table A.3b: 30).
    octaves : int
        Number of octaves, >= 0 (default 3); 0 detects on the image only (one layer), else
        ``2 * octaves`` layers.
    policy : str
        ``"opencv3"`` (OpenCV 3.0 ... 5.x), ``"opencv2.4"`` (2.4 on x86-64) or
        ``"opencv2.4-scalar"`` (2.4 built without SSE2); see the module docstring.
    mask : (H, W) array_like, optional
        Keypoints whose rounded position falls on a zero of the mask are removed after
        detection (OpenCV's ``runByPixelsMask``).

    Returns
    -------
    (N, 6) float64 ndarray
        Columns ``x, y, size, angle, response, layer`` in OpenCV's order (layer by layer, row-major
        within a layer), x / y in pixels of ``image`` (OpenCV's convention, integer values at pixel
        centres), ``size`` the keypoint diameter in pixels, ``angle`` -1 (not computed),
        ``layer`` the pyramid layer (OpenCV's ``KeyPoint.octave``). The float32 values of
        OpenCV's keypoints, converted exactly.

    Raises
    ------
    ImageFormatError
        If ``image`` is not a 2-D uint8 array or ``mask`` does not have its shape.
    InputError
        For a threshold outside 1..255, negative ``octaves`` (or more than the image has room
        for), or an unknown ``policy``.
    """
    img = np.asarray(image)
    if img.ndim != 2 or img.dtype != np.uint8:
        raise ImageFormatError("image", f"expected a 2-D uint8 array, got {img.dtype} {img.shape}")
    if isinstance(threshold, bool) or not isinstance(threshold, int | np.integer):
        raise InputError("threshold", f"expected an integer, got {threshold!r}")
    if not 1 <= threshold <= 255:
        raise InputError("threshold", f"expected 1..255, got {threshold}")
    if isinstance(octaves, bool) or not isinstance(octaves, int | np.integer):
        raise InputError("octaves", f"expected an integer, got {octaves!r}")
    if octaves < 0:
        raise InputError("octaves", f"expected >= 0, got {octaves}")
    if policy not in POLICIES:
        raise InputError("policy", f"expected one of {', '.join(POLICIES)}, got {policy!r}")
    keep_mask = None
    if mask is not None:
        keep_mask = np.asarray(mask)
        if keep_mask.shape != img.shape:
            raise ImageFormatError(
                "mask", f"shape {keep_mask.shape} does not match the image's {img.shape}"
            )
    threshold = int(threshold)
    img = np.ascontiguousarray(img)

    n_layers = 1 if octaves == 0 else 2 * int(octaves)
    layers = _pyramid(img, n_layers)
    scales = [np.float32(1.0)]
    if n_layers > 1:
        scales.append(np.float32(1.5))
    for i in range(2, n_layers):
        scales.append(scales[i - 2] * np.float32(2.0))
    offsets = [np.float32(0.0)] + [np.float32(0.5) * s - np.float32(0.5) for s in scales[1:]]

    sizes = [lay.size for lay in layers]
    offs = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(np.int64)
    flat_imgs = np.concatenate([lay.ravel() for lay in layers])
    flat_scores = np.zeros(flat_imgs.shape[0], np.uint8)
    kxs, kys = [], []
    for i, lay in enumerate(layers):
        kx, ky, resp = _corners(lay, threshold, policy, base_layer=(i == 0))
        # scores_(y, x) = saturate_cast<uchar>(response); 0 for 2.4's unsuppressed FAST
        cells = offs[i] + ky * lay.shape[1] + kx
        flat_scores[cells] = np.clip(np.rint(resp), 0, 255).astype(np.uint8)
        kxs.append(kx)
        kys.append(ky)
    kstart = np.concatenate([[0], np.cumsum([k.size for k in kxs])]).astype(np.int64)

    x, y, size, resp, layer = _get_keypoints(
        flat_imgs,
        flat_scores,
        offs,
        np.array([lay.shape[0] for lay in layers], np.int64),
        np.array([lay.shape[1] for lay in layers], np.int64),
        np.array(scales, np.float32),
        np.array(offsets, np.float32),
        np.concatenate(kxs),
        np.concatenate(kys),
        kstart,
        threshold,
        _SCORE_MODE[policy],
        policy != "opencv3",
    )
    keep = _inside_pattern_border(x, y, size, img.shape)
    if keep_mask is not None:
        r = np.clip((y + np.float32(0.5)).astype(np.int64), 0, img.shape[0] - 1)
        c = np.clip((x + np.float32(0.5)).astype(np.int64), 0, img.shape[1] - 1)
        keep &= keep_mask[r, c] != 0
    out = np.column_stack([x, y, size, np.full(x.shape, -1.0), resp, layer]).astype(np.float64)
    return out[keep]
