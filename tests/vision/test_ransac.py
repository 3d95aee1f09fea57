"""Tests of the shared RANSAC estimator (floorbot.vision.ransac)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from floorbot.errors import InputError
from floorbot.vision.ransac import (
    RansacFailure,
    RansacProgress,
    adaptive_stopping,
    consensus_probability_stopping,
    ransac,
    required_trials,
    uniform_sample,
)


class LineModel:
    """y = a x + b fitted to (N, 2) points; residual is the vertical distance."""

    def __init__(self, a: float, b: float) -> None:
        self.a, self.b = a, b

    @classmethod
    def from_estimate(cls, data):
        (pts,) = data
        x, y = pts[:, 0], pts[:, 1]
        if np.ptp(x) < 1e-12:
            return None
        a, b = np.polyfit(x, y, 1)
        return cls(float(a), float(b))

    def residuals(self, data):
        (pts,) = data
        return pts[:, 1] - (self.a * pts[:, 0] + self.b)


class NeverModel:
    @classmethod
    def from_estimate(cls, data):
        return None

    def residuals(self, data):  # pragma: no cover - never built
        raise AssertionError


def line_data(rng, n=200, inlier_ratio=0.6, noise=0.01):
    x = rng.uniform(-5, 5, n)
    y = 2.0 * x - 1.0 + rng.normal(0, noise, n)
    n_out = round((1 - inlier_ratio) * n)
    y[:n_out] = rng.uniform(-20, 20, n_out)
    outlier = np.zeros(n, dtype=bool)
    outlier[:n_out] = True
    return np.stack([x, y], axis=1), outlier


def test_recovers_line_with_outliers():
    rng = np.random.default_rng(1)
    pts, outlier = line_data(rng)
    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(2))
    assert res.ok and res.failure is None
    assert res.model.a == pytest.approx(2.0, abs=0.01)
    assert res.model.b == pytest.approx(-1.0, abs=0.02)
    # almost every inlier found, no gross outlier accepted
    assert np.count_nonzero(res.inliers & outlier) <= 2
    assert res.n_inliers >= 0.95 * np.count_nonzero(~outlier)
    assert res.residuals is not None and res.residuals.shape == (pts.shape[0],)


def test_tuple_data_and_mismatched_lengths():
    rng = np.random.default_rng(0)
    pts, _ = line_data(rng)
    res = ransac((pts,), LineModel, 2, 0.05, rng=np.random.default_rng(0))
    assert res.ok
    with pytest.raises(InputError, match="first dimension"):
        ransac((pts, pts[:-1]), LineModel, 2, 0.05, rng=np.random.default_rng(0))


def test_adaptive_termination_fewer_trials_with_more_inliers():
    trials = {}
    for ratio in (0.95, 0.5):
        pts, _ = line_data(np.random.default_rng(5), n=400, inlier_ratio=ratio)
        res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(6))
        assert res.ok
        trials[ratio] = res.n_trials
        # stopped by the adaptive rule, not by the limit, and not before it was satisfied
        assert res.n_trials < 1000
        assert res.n_trials >= required_trials(res.n_inliers, 400, 2, 0.99)
    assert trials[0.95] < trials[0.5]


def test_noise_free_stops_at_required_trials():
    x = np.linspace(-1, 1, 100)
    pts = np.stack([x, 3 * x + 1], axis=1)
    res = ransac(pts, LineModel, 2, 1e-6, rng=np.random.default_rng(0))
    # the first sample is outlier-free: w = 1 needs a single trial
    assert res.n_trials == 1
    assert res.n_inliers == 100


def test_max_trials_is_respected_without_early_stop():
    pts, _ = line_data(np.random.default_rng(3), inlier_ratio=0.3)
    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(3), max_trials=7)
    assert res.n_trials == 7


def test_too_few_data_is_a_no_estimate_outcome():
    pts = np.array([[0.0, 1.0]])
    res = ransac(pts, LineModel, 2, 0.1, rng=np.random.default_rng(0))
    assert not res.ok
    assert res.model is None
    assert res.failure is RansacFailure.TOO_FEW_DATA
    assert res.failure == "too-few-data"
    assert res.n_trials == 0
    assert res.inliers.shape == (1,) and not res.inliers.any()


def test_all_degenerate_samples_is_a_no_estimate_outcome():
    pts = np.zeros((20, 2))
    res = ransac(pts, NeverModel, 2, 0.1, rng=np.random.default_rng(0), max_trials=50)
    assert res.model is None
    assert res.failure is RansacFailure.NO_VALID_MODEL
    assert res.n_trials == 50 and res.n_degenerate == 50
    # vertical-line data: LineModel is degenerate on every sample
    pts = np.stack([np.ones(10), np.arange(10.0)], axis=1)
    res = ransac(pts, LineModel, 2, 0.1, rng=np.random.default_rng(0), max_trials=20)
    assert res.failure is RansacFailure.NO_VALID_MODEL


def test_nan_residuals_are_outliers():
    pts, _ = line_data(np.random.default_rng(4), inlier_ratio=0.9)
    pts[:5, 1] = np.nan  # residuals NaN for these; samples containing them give NaN models
    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(4))
    assert res.ok
    assert not res.inliers[:5].any()
    assert res.model.a == pytest.approx(2.0, abs=0.01)


def test_determinism():
    pts, _ = line_data(np.random.default_rng(8), inlier_ratio=0.5)
    a = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(9))
    b = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(9))
    assert a.n_trials == b.n_trials
    assert np.array_equal(a.inliers, b.inliers)
    assert (a.model.a, a.model.b) == (b.model.a, b.model.b)


def test_refine_gets_only_inliers_and_none_keeps_model():
    pts, _ = line_data(np.random.default_rng(10))
    seen = {}

    def refine(model, inlier_data):
        seen["n"] = inlier_data[0].shape[0]
        return LineModel.from_estimate(inlier_data)

    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(1), refine=refine)
    assert res.refined
    assert seen["n"] == res.n_inliers
    assert res.consensus_model is not res.model
    # least squares over all inliers is closer to the truth than a two-point hypothesis
    assert abs(res.model.a - 2.0) <= abs(res.consensus_model.a - 2.0) + 1e-3

    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(1), refine=lambda m, d: None)
    assert not res.refined and res.model is res.consensus_model


def test_custom_sample_selector_is_used():
    pts, _ = line_data(np.random.default_rng(11), n=100)
    drawn = []

    def second_half(rng, n_data, min_samples):
        idx = rng.choice(np.arange(n_data // 2, n_data), size=min_samples, replace=False)
        drawn.append(idx)
        return idx

    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(0), sample_selector=second_half)
    assert len(drawn) == res.n_trials
    assert all((d >= 50).all() for d in drawn)


def test_custom_stopping_rule():
    pts, _ = line_data(np.random.default_rng(12), inlier_ratio=0.99)
    calls = []

    def stop_after_five(progress: RansacProgress) -> bool:
        calls.append(progress)
        return progress.n_trials >= 5

    res = ransac(
        pts, LineModel, 2, 0.05, rng=np.random.default_rng(0), stopping_rule=stop_after_five
    )
    assert res.n_trials == 5
    assert [c.n_trials for c in calls] == [1, 2, 3, 4, 5]
    assert calls[-1].n_data == 200 and calls[-1].min_samples == 2


def test_required_trials_values():
    assert required_trials(10, 10, 8, 0.99) == 1
    assert math.isinf(required_trials(0, 10, 2, 0.99))
    assert required_trials(50, 100, 2, 0.99) == math.ceil(math.log(0.01) / math.log(0.75))
    # Figure 3.6: five-point (+3) needs far more trials than two-point (+1) at 50 % inliers
    assert required_trials(50, 100, 8, 0.95) == 766  # log(0.05) / log(1 - 0.5^8) = 765.4
    assert required_trials(50, 100, 3, 0.95) == 23


def test_consensus_probability_rule_matches_formula():
    rule = consensus_probability_stopping(q_min=0.9999, sample_size=2)
    p_n = 0.4
    n_needed = math.ceil(math.log(1 - 0.9999) / math.log(1 - p_n**2))
    below = RansacProgress(n_needed - 1, 100, 2, 40, 0.0)
    above = RansacProgress(n_needed + 1, 100, 2, 40, 0.0)
    assert not rule(below)
    assert rule(above)
    assert not rule(RansacProgress(10_000, 100, 2, 0, math.inf))
    # inside ransac: stops well before the limit on clean data
    pts, _ = line_data(np.random.default_rng(13), inlier_ratio=0.8)
    res = ransac(pts, LineModel, 2, 0.05, rng=np.random.default_rng(0), stopping_rule=rule)
    assert res.n_trials < 1000
    q = 1 - (1 - (res.n_inliers / 200) ** 2) ** res.n_trials
    assert q > 0.9999


def test_adaptive_stopping_rule_and_argument_checks():
    rule = adaptive_stopping(0.99)
    assert rule(RansacProgress(17, 100, 2, 50, 0.0))
    assert not rule(RansacProgress(16, 100, 2, 50, 0.0))
    with pytest.raises(InputError):
        adaptive_stopping(1.0)
    with pytest.raises(InputError):
        consensus_probability_stopping(0.0)
    pts, _ = line_data(np.random.default_rng(0))
    with pytest.raises(InputError):
        ransac(pts, LineModel, 0, 0.1, rng=np.random.default_rng(0))
    with pytest.raises(InputError):
        ransac(pts, LineModel, 2, -1.0, rng=np.random.default_rng(0))
    with pytest.raises(InputError):
        ransac(pts, LineModel, 2, 0.1, rng=np.random.default_rng(0), max_trials=0)


@pytest.mark.parametrize(("n", "s"), [(1000, 8), (9, 8), (3, 3)])
def test_uniform_sample_distinct_and_in_range(n, s):
    rng = np.random.default_rng(0)
    for _ in range(50):
        idx = uniform_sample(rng, n, s)
        assert idx.shape == (s,)
        assert len(set(idx.tolist())) == s
        assert idx.min() >= 0 and idx.max() < n


def test_uniform_sample_is_uniform():
    rng = np.random.default_rng(1)
    draws = np.concatenate([uniform_sample(rng, 20, 3) for _ in range(4000)])
    counts = np.bincount(draws, minlength=20)
    expected = 4000 * 3 / 20
    # chi-square with 19 dof: 99.9th percentile is ~43.8
    chi2 = float(((counts - expected) ** 2 / expected).sum())
    assert chi2 < 43.8


class BatchLineModel(LineModel):
    """LineModel with the optional batch hook (the same arithmetic, B samples at once)."""

    calls = 0

    @classmethod
    def batch_residuals(cls, samples, data):
        cls.calls += 1
        (pts,) = samples
        (all_pts,) = data
        ok = np.ptp(pts[:, :, 0], axis=1) >= 1e-12
        res = np.full((len(pts), len(all_pts)), np.inf)
        for b in np.flatnonzero(ok):
            res[b] = cls.from_estimate((pts[b],)).residuals(data)
        return ok, res


@pytest.mark.parametrize("inlier_ratio", [0.9, 0.4, 0.05])
def test_batch_hook_gives_the_one_by_one_result(inlier_ratio):
    # the batch path (default sampler) and the one-by-one loop (explicit uniform_sample) see the
    # same samples in the same order, so every output agrees exactly
    pts, _ = line_data(np.random.default_rng(2), n=150, inlier_ratio=inlier_ratio)
    pts[:3, 0] = pts[3, 0]  # some degenerate samples
    BatchLineModel.calls = 0
    a = ransac(pts, BatchLineModel, 2, 0.05, rng=np.random.default_rng(9), max_trials=300)
    assert BatchLineModel.calls >= 1
    b = ransac(
        pts,
        BatchLineModel,
        2,
        0.05,
        rng=np.random.default_rng(9),
        max_trials=300,
        sample_selector=uniform_sample,
    )
    assert (a.n_trials, a.n_degenerate) == (b.n_trials, b.n_degenerate)
    assert np.array_equal(a.inliers, b.inliers)
    assert (a.model.a, a.model.b) == (b.model.a, b.model.b)
    if inlier_ratio == 0.05:
        assert a.n_trials == 300


def test_batch_rows_are_the_consecutive_uniform_samples():
    from floorbot.vision.ransac import BATCH, _uniform_rows

    rows = _uniform_rows(np.random.default_rng(4), 12, 3)
    rng = np.random.default_rng(4)
    seq = np.array([uniform_sample(rng, 12, 3) for _ in range(len(rows))])
    assert BATCH // 2 < len(rows) <= BATCH  # 3 of 12 indices distinct: ~76 % of the rows
    assert np.array_equal(seq, rows)


@pytest.mark.parametrize("inlier_ratio", [0.9, 0.4, 0.05])
@pytest.mark.parametrize("p", [0.0, 0.5, 0.99])
def test_default_stop_equals_the_explicit_adaptive_rule(inlier_ratio, p):
    # without a stopping_rule, ransac() evaluates adaptive_stopping's bound only when the best
    # consensus changes; the explicit rule, called after every trial, must stop at the same trial
    pts, _ = line_data(np.random.default_rng(5), n=120, inlier_ratio=inlier_ratio)
    runs = [
        ransac(
            pts,
            LineModel,
            2,
            0.05,
            rng=np.random.default_rng(1),
            max_trials=400,
            stop_probability=p,
            stopping_rule=rule,
        )
        for rule in (None, adaptive_stopping(p))
    ]
    a, b = runs
    assert a.n_trials == b.n_trials
    assert np.array_equal(a.inliers, b.inliers)
    assert (a.model.a, a.model.b) == (b.model.a, b.model.b)
    if inlier_ratio == 0.9 and p > 0:
        assert a.n_trials < 50  # the rule did stop early
