"""Tests of the compiled BRISK orientation and descriptor (floorbot.vision.brisk_descriptor).

The reference is this OpenCV's own ``BRISK::compute``: every check asks for the same kept
keypoints, float32-equal angles and equal descriptor bytes.
"""

from __future__ import annotations

import math
from typing import Any

import cv2
import numpy as np
import pytest
from numpy.typing import NDArray

from floorbot.errors import ImageFormatError, InputError
from floorbot.vision.brisk_descriptor import BriskDescriptor

_cv: Any = cv2


def _brisk(pattern_scale: float = 1.0) -> Any:
    create = getattr(_cv, "BRISK_create", None) or _cv.xfeatures2d.BRISK_create
    return create(30, 3, pattern_scale)


def _texture(seed: int, shape: tuple[int, int], blur: float = 1.5) -> NDArray[np.uint8]:
    """Gaussian-smoothed uniform noise, stretched to 0..255."""
    rng = np.random.default_rng(seed)
    img = rng.random(shape, dtype=np.float32)
    if blur > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur)
    return cv2.normalize(img, None, 0, 255, cv2.NORM_MINMAX).astype(np.uint8)


def _opencv_compute(
    brisk: Any,
    image: NDArray[np.uint8],
    x: NDArray[np.float32],
    y: NDArray[np.float32],
    size: NDArray[np.float32],
    angle: NDArray[np.float32] | None = None,
) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.uint8]]:
    """OpenCV's kept keypoints (as ``x, y, size`` rows), angles and descriptors."""
    angles = np.full(x.shape, -1.0, np.float32) if angle is None else angle
    kps = [
        cv2.KeyPoint(float(a), float(b), float(s), float(t))
        for a, b, s, t in zip(x, y, size, angles, strict=True)
    ]
    kept, desc = brisk.compute(image, kps)
    rows = np.array([(k.pt[0], k.pt[1], k.size) for k in kept], np.float32).reshape(-1, 3)
    ang = np.array([k.angle for k in kept], np.float32)
    if desc is None:
        desc = np.zeros((0, 64), np.uint8)
    return rows, ang, desc


def _assert_same_as_opencv(
    image: NDArray[np.uint8],
    x: NDArray[np.float32],
    y: NDArray[np.float32],
    size: NDArray[np.float32],
    pattern_scale: float = 1.0,
    angle: NDArray[np.float32] | None = None,
) -> int:
    """Compare with OpenCV and return the number of kept keypoints."""
    ours = BriskDescriptor(pattern_scale)
    kept, ang, desc = ours.compute(image, x, y, size)
    cv_rows, cv_ang, cv_desc = _opencv_compute(_brisk(pattern_scale), image, x, y, size, angle)
    rows = np.column_stack([x[kept], y[kept], size[kept]])
    assert np.array_equal(rows, cv_rows, equal_nan=True), "kept keypoints differ"
    assert np.array_equal(ang, cv_ang), f"{np.sum(ang != cv_ang)} angles differ"
    differ = np.any(desc != cv_desc, axis=1)
    assert not differ.any(), f"{differ.sum()} of {len(desc)} descriptors differ"
    return len(kept)


def _random_keypoints(
    seed: int, shape: tuple[int, int], n: int, size_range: tuple[float, float]
) -> tuple[NDArray[np.float32], NDArray[np.float32], NDArray[np.float32]]:
    """Positions over the whole image and a little beyond (the border band included), a
    quarter of them on the integer / half-integer grid; uniform sizes."""
    rng = np.random.default_rng(seed)
    rows, cols = shape
    x = rng.uniform(-2, cols + 2, n).astype(np.float32)
    y = rng.uniform(-2, rows + 2, n).astype(np.float32)
    x[: n // 4] = np.round(x[: n // 4])
    y[: n // 4] = np.round(y[: n // 4] * 2) / 2
    size = rng.uniform(*size_range, n).astype(np.float32)
    return x, y, size


def test_detected_keypoints_match_opencv() -> None:
    img = _texture(1, (240, 320))
    kps = _brisk().detect(img)
    x = np.array([k.pt[0] for k in kps], np.float32)
    y = np.array([k.pt[1] for k in kps], np.float32)
    size = np.array([k.size for k in kps], np.float32)
    layers = {k.octave for k in kps}
    assert len(layers) >= 4, "the texture should give keypoints on most pyramid layers"
    assert _assert_same_as_opencv(img, x, y, size) > 300


@pytest.mark.parametrize(
    ("seed", "shape", "blur"), [(2, (301, 457), 1.5), (3, (240, 240), 0.0), (4, (97, 131), 3.0)]
)
def test_random_keypoints_match_opencv(seed: int, shape: tuple[int, int], blur: float) -> None:
    img = _texture(seed, shape, blur)
    x, y, size = _random_keypoints(seed, shape, 1500, (8.0, 100.0))
    assert _assert_same_as_opencv(img, x, y, size) > 20


def test_keypoints_at_the_border_of_every_scale_match_opencv() -> None:
    rows, cols = 211, 173
    img = _texture(5, (rows, cols), 0.0)
    ours = BriskDescriptor()
    xs, ys, ss = [], [], []
    for s in range(64):
        size = np.float32(7.2 * 2 ** ((s + 0.1) * math.log2(30) / 64))
        b = float(ours.border_px[s])
        for off in (-1.0, -0.5, -1e-3, 0.0, 0.5):
            xs += [b + off, cols - b + off, cols / 2, cols / 2]
            ys += [rows / 2, rows / 2, b + off, rows - b + off]
            ss += [size] * 4
    x, y, size = (np.array(v, np.float32) for v in (xs, ys, ss))
    kept = _assert_same_as_opencv(img, x, y, size)
    assert 0 < kept < len(x)


@pytest.mark.parametrize("pattern_scale", [0.3, 2.5])
def test_small_and_large_sigma_match_opencv(pattern_scale: float) -> None:
    # 0.3: the inner rings have sigma < 0.5 at small scales (OpenCV's bilinear branch);
    # 2.5: boxes of tens of pixels, read from the integral image
    img = _texture(6, (400, 480))
    sizes = (8.0, 40.0) if pattern_scale < 1 else (8.0, 25.0)
    x, y, size = _random_keypoints(6, img.shape, 1500, sizes)
    ours = BriskDescriptor(pattern_scale)
    sigma = ours._box[:, 0, :60]
    if pattern_scale < 1:
        assert (sigma < 0.5).any()
    assert _assert_same_as_opencv(img, x, y, size, pattern_scale) > 50


def test_sigma_one_float_step_above_half_matches_opencv() -> None:
    # a pattern scale whose ring-1 sigma at scale 0 is 0.5 + 6e-8: boxes one pixel wide, the
    # narrowest that the box branch (and the integral-image sum) has to handle
    pattern_scale = 0.5049256086349487
    sigma = BriskDescriptor(pattern_scale)._box[0, 0, :60]
    assert 0.5 <= sigma[sigma >= 0.5].min() < 0.5 + 1e-6
    img = _texture(7, (300, 500), 0.0)
    rng = np.random.default_rng(7)
    n = 3000
    x = rng.uniform(0, 500, n).astype(np.float32)
    y = rng.uniform(0, 300, n).astype(np.float32)
    x[:500] = np.round(x[:500])  # integer positions put box edges on pixel boundaries
    size = np.full(n, 7.2, np.float32)
    assert _assert_same_as_opencv(img, x, y, size, pattern_scale) > 1000


def test_sizes_at_scale_boundaries_match_opencv() -> None:
    # sizes for which numpy's float32 log (unlike the C library's logf) picks the next scale
    size = np.array([11.311304, 11.928689, 26.472383, 80.81154, 94.7793], np.float32)
    img = _texture(13, (400, 400))
    x = np.full(size.shape, 200.0, np.float32)
    assert _assert_same_as_opencv(img, x, x + np.float32(0.25), size) == 5


def test_preset_angles_are_ignored_as_by_opencv() -> None:
    img = _texture(8, (200, 260))
    x, y, size = _random_keypoints(8, img.shape, 800, (8.0, 40.0))
    angle = np.random.default_rng(8).uniform(0, 360, x.shape).astype(np.float32)
    _assert_same_as_opencv(img, x, y, size, angle=angle)
    a = BriskDescriptor().compute(img, x, y, size)
    assert np.all((a[1] >= 0) & (a[1] < 360))


def test_degenerate_sizes_match_opencv() -> None:
    # size 0, negative or infinite: scale index 0 (x86's int of -inf / nan); huge: scale 63
    img = _texture(9, (300, 300))
    size = np.array([0.0, -5.0, np.inf, np.nan, 1e-3, 1e4, 1e30, 7.2], np.float32)
    x = np.full(size.shape, 150.0, np.float32)
    y = np.full(size.shape, 150.0, np.float32)
    assert _assert_same_as_opencv(img, x, y, size) == 6  # the two huge ones leave the image


def test_empty_and_all_removed() -> None:
    img = _texture(10, (50, 60))
    ours = BriskDescriptor()
    for x in (np.zeros(0, np.float32), np.array([1.0, 59.0], np.float32)):
        kept, angle, desc = ours.compute(img, x, x, np.full(x.shape, 12.0, np.float32))
        assert kept.shape == (0,) and angle.shape == (0,) and desc.shape == (0, 64)
        assert kept.dtype == np.intp and angle.dtype == np.float32 and desc.dtype == np.uint8


def test_output_types_and_input_conversion() -> None:
    img = _texture(11, (120, 140))
    x, y, size = _random_keypoints(11, img.shape, 200, (8.0, 20.0))
    ours = BriskDescriptor()
    kept, angle, desc = ours.compute(img, x, y, size)
    assert kept.dtype == np.intp and angle.dtype == np.float32 and desc.dtype == np.uint8
    assert desc.shape == (kept.size, ours.descriptor_size) == (kept.size, 64)
    assert np.all(np.diff(kept) > 0)
    # lists, float64 and non-contiguous inputs give the same result
    strided = np.repeat(size, 2)[::2]
    again = ours.compute(np.asfortranarray(img), list(x), y.astype(np.float64), strided)
    for a, b in zip((kept, angle, desc), again, strict=True):
        assert np.array_equal(a, b)


def test_bad_input_errors_name_the_argument() -> None:
    ours = BriskDescriptor()
    img = _texture(12, (64, 64))
    x = np.full(3, 30.0, np.float32)
    with pytest.raises(ImageFormatError, match="image"):
        ours.compute(np.dstack([img, img, img]), x, x, x)
    with pytest.raises(ImageFormatError, match="image"):
        ours.compute(img.astype(np.float32), x, x, x)
    with pytest.raises(InputError, match=r"^y: "):
        ours.compute(img, x, x[:2], x)
    with pytest.raises(InputError, match=r"^size: "):
        ours.compute(img, x, x, x[:1])
    with pytest.raises(InputError, match=r"^x: "):
        ours.compute(img, x.reshape(3, 1), x, x)
    with pytest.raises(InputError, match=r"^x: "):
        ours.compute(img, np.array(["a", "b", "c"]), x, x)
    with pytest.raises(InputError, match=r"^y: "):
        ours.compute(img, x, np.array([30.0, np.nan, 30.0], np.float32), x)
    with pytest.raises(ImageFormatError, match="image"):
        ours.compute(np.broadcast_to(np.uint8(0), (2, 2**23)), x, x, x)
    for bad in (0.0, -1.0, float("nan")):
        with pytest.raises(InputError, match=r"^pattern_scale: "):
            BriskDescriptor(bad)
