"""One random sample consensus (RANSAC) estimator for every robust fit in floorbot.

The scheme follows Fischler and Bolles [44] as used in Section 3.2.3.2 (feature-based relative
pose) and Sections 4.2.1.4 and 4.2.2.2 (tilt estimation): draw a minimal sample, build a model
hypothesis from it, count the data in consensus with the hypothesis (absolute residual below a
threshold), keep the hypothesis with the largest consensus set, stop early once an outlier-free
sample has been drawn with high probability, and optionally refine the winner on its consensus
set.

The interface is the one of ``skimage.measure.ransac``: a *model class* provides

``from_estimate(data) -> model | None``  (classmethod)
    Build a model from a sample. ``data`` is a tuple of arrays that share their first dimension
    (one row per datum, e.g. ``(bearings_in_snapshot, bearings_in_current)``). Returns ``None``
    when the sample is degenerate (no model can be built); it must not raise for degenerate
    samples.
``residuals(data) -> (N,) float``
    Residual of every datum with respect to the model; the absolute value is compared with the
    threshold. Non-finite residuals count as outliers.

A model class may also provide, for speed, the optional classmethod

``batch_residuals(samples, data) -> (ok (B,) bool, residuals (B, N) float)``
    The residuals of the models of B samples at once (``samples`` is ``data`` indexed by a
    (B, s) index array, so each array gains a leading axis B); ``ok[b]`` is ``False`` where
    ``from_estimate`` would return ``None``. It must give exactly the residuals that
    ``from_estimate(sample).residuals(data)`` gives. :func:`ransac` then evaluates the trials in
    blocks of :data:`BATCH` but compares and stops trial by trial as before, so the result is
    the same as the one-by-one loop (only the generator's state after the call differs: a block's
    unused samples are drawn); the winning model is rebuilt once with ``from_estimate``. Without
    it every trial costs a Python round trip (~0.1 ms for the two-point model), which dominates
    pairs that run all 1 000 trials.

Two hooks make the estimator serve all four floorbot users without subclassing:

``sample_selector(rng, n_data, min_samples) -> (min_samples,) intp``
    Replaces uniform sampling without replacement, e.g. to draw pixel pairs from different
    image regions. See :func:`uniform_sample`.
``stopping_rule(progress: RansacProgress) -> bool``
    Called after every trial; returning ``True`` ends the search. The default is
    :func:`adaptive_stopping` with ``stop_probability`` (the usual ``N = log(1 - p) /
    log(1 - w^s)``); :func:`consensus_probability_stopping` is the ``q_n > q_min`` rule of
    Section 4.2.1.4.

No-estimate outcome
-------------------
:func:`ransac` never raises because of the *values* of the data: too few data, or no sample
giving a model, yields a :class:`RansacResult` whose ``model`` is ``None`` and whose ``failure``
is a :class:`RansacFailure` member (a ``StrEnum``, so an evaluation can count outcomes by
``result.failure``). Malformed *arguments* (mismatched lengths, non-positive threshold, ...)
raise :class:`floorbot.errors.InputError`.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol, TypeVar, runtime_checkable

import numpy as np
from numpy.typing import NDArray

from floorbot.errors import InputError

__all__ = [
    "RansacFailure",
    "RansacModel",
    "RansacProgress",
    "RansacResult",
    "adaptive_stopping",
    "consensus_probability_stopping",
    "ransac",
    "required_trials",
    "uniform_sample",
]

_EPS = np.finfo(np.float64).eps

BATCH = 32
"""Trials evaluated per block by a model class with ``batch_residuals``."""

ModelT = TypeVar("ModelT", bound="RansacModel")

Data = tuple[NDArray[Any], ...]


@runtime_checkable
class RansacModel(Protocol):
    """What :func:`ransac` needs from a model (see the module docstring)."""

    @classmethod
    def from_estimate(cls: type[ModelT], data: Data) -> ModelT | None:
        """Build a model from a sample; ``None`` for a degenerate sample."""
        ...

    def residuals(self, data: Data) -> NDArray[np.float64]:
        """(N,) residuals of every datum."""
        ...


class RansacFailure(enum.StrEnum):
    """Why :func:`ransac` produced no model (``RansacResult.failure``)."""

    TOO_FEW_DATA = "too-few-data"
    """Fewer data than ``min_samples``; no trial was run."""
    NO_VALID_MODEL = "no-valid-model"
    """Every sample was degenerate (``from_estimate`` returned ``None``)."""


@dataclass(frozen=True)
class RansacProgress:
    """State handed to a stopping rule after each trial.

    Attributes
    ----------
    n_trials : int
        Trials run so far, degenerate samples included.
    n_data : int
        Number of data N.
    min_samples : int
        Sample size s.
    best_n_inliers : int
        Size of the largest consensus set so far (0 before the first model).
    best_residual_sum : float
        Sum of the absolute inlier residuals of the best model (``inf`` before the first model).
    """

    n_trials: int
    n_data: int
    min_samples: int
    best_n_inliers: int
    best_residual_sum: float

    @property
    def inlier_ratio(self) -> float:
        """Lower bound ``w = best_n_inliers / n_data`` on the inlier fraction ([147])."""
        return self.best_n_inliers / self.n_data if self.n_data else 0.0


StoppingRule = Callable[[RansacProgress], bool]
SampleSelector = Callable[[np.random.Generator, int, int], NDArray[np.intp]]
Refiner = Callable[[Any, Data], Any]


@dataclass(frozen=True)
class RansacResult:
    """Outcome of :func:`ransac`.

    Attributes
    ----------
    model : object or None
        The final model (refined if ``refine`` succeeded); ``None`` means no estimate.
    inliers : (N,) bool ndarray
        Consensus set of the best RANSAC hypothesis (the data ``refine`` was given). All
        ``False`` when there is no model.
    n_trials : int
        Trials run (degenerate samples included).
    n_degenerate : int
        Trials whose sample gave no model.
    failure : RansacFailure or None
        Why there is no model; ``None`` when there is one.
    residuals : (N,) float ndarray or None
        Residuals of all data with respect to the final model.
    refined : bool
        Whether ``model`` is the output of ``refine`` (``False`` when no refiner was given or it
        returned ``None``).
    consensus_model : object or None
        The best hypothesis before refinement.
    """

    model: Any
    inliers: NDArray[np.bool_]
    n_trials: int
    n_degenerate: int = 0
    failure: RansacFailure | None = None
    residuals: NDArray[np.float64] | None = None
    refined: bool = False
    consensus_model: Any = field(default=None, repr=False)

    @property
    def ok(self) -> bool:
        """Whether there is an estimate."""
        return self.model is not None

    @property
    def n_inliers(self) -> int:
        """Size of the consensus set."""
        return int(np.count_nonzero(self.inliers))


def required_trials(n_inliers: int, n_data: int, sample_size: int, probability: float) -> float:
    """Trials needed to draw one all-inlier sample with the given probability.

    ``N = log(1 - p) / log(1 - w^s)`` with the inlier ratio ``w = n_inliers / n_data`` and the
    sample size ``s`` (Fischler and Bolles [44]; Figure 3.6 uses the same formula with
    ``p = 0.95``). Both logarithm arguments are clamped to ``[eps, 1 - eps]`` as in OpenGV's
    ``sac::Ransac``, so ``w = 1`` gives a single trial and ``w = 0`` gives ``inf``.

    Parameters
    ----------
    n_inliers, n_data : int
        Best consensus size and number of data.
    sample_size : int
        Data per sample (``s``).
    probability : float
        Wanted probability ``p`` in [0, 1).

    Returns
    -------
    float
        The required number of trials (``inf`` when ``n_inliers == 0``).
    """
    if probability <= 0.0:
        return 0.0
    if n_inliers <= 0 or n_data <= 0:
        return math.inf
    w = min(1.0, n_inliers / n_data)
    nom = max(_EPS, 1.0 - probability)
    denom = min(1.0 - _EPS, max(_EPS, 1.0 - w**sample_size))
    return math.ceil(math.log(nom) / math.log(denom))


def adaptive_stopping(stop_probability: float = 0.99) -> StoppingRule:
    """The standard adaptive termination rule.

    Stop once ``n_trials >= required_trials(best_n_inliers, n_data, min_samples, p)``: the
    estimated probability that at least one sample so far was outlier-free exceeds ``p``
    (Section 3.2.3.2; OpenGV's default ``p = 0.99``).
    """
    if not 0.0 <= stop_probability < 1.0:
        raise InputError("stop_probability", f"must be in [0, 1), got {stop_probability!r}")

    def rule(progress: RansacProgress) -> bool:
        return progress.n_trials >= required_trials(
            progress.best_n_inliers, progress.n_data, progress.min_samples, stop_probability
        )

    return rule


def consensus_probability_stopping(
    q_min: float = 0.9999, sample_size: int | None = None
) -> StoppingRule:
    """The termination rule of Section 4.2.1.4 (tilt estimation, after [44, 147]).

    With the lower bound ``p_n = |C_n| / |F|`` on the fraction of correct data (``C_n`` the
    largest consensus set after ``n`` trials), the probability of having drawn at least one
    correct sample is ``q_n = 1 - (1 - p_n^s)^n``; stop once ``q_n > q_min``. The dissertation
    draws pixel pairs (``s = 2``) and uses ``q_min = 0.9999``.

    Parameters
    ----------
    q_min : float
        Required probability, in (0, 1).
    sample_size : int, optional
        ``s``; defaults to the ``min_samples`` passed to :func:`ransac`.
    """
    if not 0.0 < q_min < 1.0:
        raise InputError("q_min", f"must be in (0, 1), got {q_min!r}")
    if sample_size is not None and sample_size < 1:
        raise InputError("sample_size", f"must be >= 1, got {sample_size!r}")

    def rule(progress: RansacProgress) -> bool:
        s = progress.min_samples if sample_size is None else sample_size
        p_n = progress.inlier_ratio
        if p_n <= 0.0:
            return False
        miss = 1.0 - p_n**s
        q_n = 1.0 - miss**progress.n_trials if miss > 0.0 else 1.0
        return q_n > q_min

    return rule


def uniform_sample(rng: np.random.Generator, n_data: int, min_samples: int) -> NDArray[np.intp]:
    """Draw ``min_samples`` distinct indices uniformly from ``range(n_data)``.

    For small samples from many data, i.i.d. draws ``floor(n_data * U[0, 1))`` are rejected
    until distinct (uniform over ordered distinct tuples up to the 2^-53 resolution of ``U``, and
    several times faster than ``Generator.choice`` or ``Generator.integers``); otherwise
    ``Generator.choice(..., replace=False)`` is used.
    """
    if 4 * min_samples <= n_data:
        while True:
            idx = (rng.random(min_samples) * n_data).astype(np.intp)
            if len(set(idx.tolist())) == min_samples:
                return idx
    return rng.choice(n_data, size=min_samples, replace=False).astype(np.intp, copy=False)


def _uniform_rows(rng: np.random.Generator, n_data: int, min_samples: int) -> NDArray[np.intp]:
    """:data:`BATCH` draws of :func:`uniform_sample`'s i.i.d. scheme at once, the rows with a
    repeated index removed: the samples that consecutive :func:`uniform_sample` calls return,
    in the same order (requires ``4 * min_samples <= n_data``)."""
    idx = (rng.random((BATCH, min_samples)) * n_data).astype(np.intp)
    srt = np.sort(idx, axis=1)
    distinct = np.all(srt[:, 1:] != srt[:, :-1], axis=1)
    return idx[distinct]


def _trials(
    arrays: Data,
    model_class: type[Any],
    min_samples: int,
    rng: np.random.Generator,
    select: SampleSelector | None,
    threshold: float,
) -> Iterator[tuple[NDArray[np.intp], Any, NDArray[np.float64] | None, int]]:
    """Endless ``(sample indices, model or None, |residuals| or None, consensus size)`` of
    successive trials.

    ``model`` is ``None`` with residuals given when the batch path evaluated the trial (the
    caller rebuilds the winner); both are ``None`` (and the size 0) for a degenerate sample.
    """
    n = int(arrays[0].shape[0])
    batch = getattr(model_class, "batch_residuals", None)
    if batch is not None and select is None and 4 * min_samples <= n:
        while True:
            rows = _uniform_rows(rng, n, min_samples)
            if not len(rows):
                continue
            ok, res = batch(tuple(a[rows] for a in arrays), arrays)
            res = np.abs(np.asarray(res, dtype=np.float64))
            counts = np.count_nonzero(res < threshold, axis=1)  # NaN compares False: outlier
            for b in range(len(rows)):
                yield rows[b], None, (res[b] if ok[b] else None), int(counts[b])
    choose = select if select is not None else uniform_sample
    while True:
        idx = np.asarray(choose(rng, n, min_samples), dtype=np.intp)
        model = model_class.from_estimate(tuple(a[idx] for a in arrays))
        if model is None:
            yield idx, None, None, 0
        else:
            res = np.abs(np.asarray(model.residuals(arrays), dtype=np.float64))
            yield idx, model, res, int(np.count_nonzero(res < threshold))


def _as_data(data: NDArray[Any] | Sequence[NDArray[Any]]) -> Data:
    if isinstance(data, np.ndarray):
        arrays: Data = (data,)
    else:
        arrays = tuple(np.asarray(d) for d in data)
    if not arrays:
        raise InputError("data", "needs at least one array")
    n = arrays[0].shape[0] if arrays[0].ndim else -1
    for i, a in enumerate(arrays):
        if a.ndim == 0 or a.shape[0] != n:
            shapes = [x.shape for x in arrays]
            reason = f"arrays must share their first dimension, got {shapes}"
            raise InputError("data", reason, f"[{i}]")
    return arrays


def ransac(
    data: NDArray[Any] | Sequence[NDArray[Any]],
    model_class: type[Any],
    min_samples: int,
    residual_threshold: float,
    *,
    max_trials: int = 1000,
    stop_probability: float = 0.99,
    rng: np.random.Generator,
    refine: Refiner | None = None,
    sample_selector: SampleSelector | None = None,
    stopping_rule: StoppingRule | None = None,
) -> RansacResult:
    """Robustly fit ``model_class`` to ``data`` by random sample consensus.

    Parameters
    ----------
    data : ndarray or sequence of ndarray
        One array, or several arrays sharing their first dimension N (one row per datum).
        Samples are handed to ``model_class.from_estimate`` as a tuple of row subsets.
    model_class : type
        Provides ``from_estimate(data) -> model | None`` and ``model.residuals(data)``.
    min_samples : int
        Sample size s (for the relative-pose models, solver size plus the extra correspondences
        used for disambiguation, Section 3.2.3.2).
    residual_threshold : float
        A datum is an inlier when ``|residual| < residual_threshold`` (strict, as OpenGV).
    max_trials : int
        Upper bound on trials (the dissertation's N_R = 1000, Sections 3.2.3.2 and 4.2.1.4).
    stop_probability : float
        ``p`` of the default :func:`adaptive_stopping` rule; ignored when ``stopping_rule`` is
        given.
    rng : numpy.random.Generator
        Source of all randomness.
    refine : callable, optional
        ``refine(model, inlier_data) -> model | None``, run once on the consensus set of the
        best hypothesis (e.g. Levenberg-Marquardt, Table 3.4). ``None`` from the refiner keeps
        the unrefined model.
    sample_selector : callable, optional
        ``(rng, n_data, min_samples) -> indices``; default :func:`uniform_sample`.
    stopping_rule : callable, optional
        ``(RansacProgress) -> bool``; default ``adaptive_stopping(stop_probability)``.

    Returns
    -------
    RansacResult
        ``model is None`` with ``failure`` set when there is no estimate (see the module
        docstring). Hypotheses are ranked by consensus size, ties broken by the lower sum of
        absolute inlier residuals (as scikit-image); the first best hypothesis is kept.
    """
    arrays = _as_data(data)
    n = int(arrays[0].shape[0])
    if int(min_samples) != min_samples or min_samples < 1:
        raise InputError("min_samples", f"must be a positive integer, got {min_samples!r}")
    min_samples = int(min_samples)
    if not (np.isfinite(residual_threshold) and residual_threshold > 0):
        raise InputError("residual_threshold", f"must be positive, got {residual_threshold!r}")
    if int(max_trials) != max_trials or max_trials < 1:
        raise InputError("max_trials", f"must be a positive integer, got {max_trials!r}")
    if stopping_rule is None and not 0.0 <= stop_probability < 1.0:
        raise InputError("stop_probability", f"must be in [0, 1), got {stop_probability!r}")

    no_inliers = np.zeros(n, dtype=bool)
    if n < min_samples:
        return RansacResult(None, no_inliers, 0, failure=RansacFailure.TOO_FEW_DATA)

    best_model: Any = None
    best_sample: NDArray[np.intp] | None = None
    best_inliers = no_inliers
    best_count = 0
    best_sum = math.inf
    n_trials = 0
    n_degenerate = 0
    needed, needed_for = math.inf, -1
    trials = _trials(arrays, model_class, min_samples, rng, sample_selector, residual_threshold)
    for idx, model, res, count in trials:
        n_trials += 1
        if res is None:
            n_degenerate += 1
        elif count >= best_count:
            inl = res < residual_threshold  # NaN compares False: an outlier
            res_sum = float(res[inl].sum())
            if count > best_count or best_sample is None or res_sum < best_sum:
                best_model, best_sample, best_inliers, best_count = model, idx, inl, count
                best_sum = res_sum
        if n_trials >= max_trials:
            break
        if best_sample is None:
            continue
        if stopping_rule is None:
            # adaptive_stopping(stop_probability), its bound recomputed only when it can change
            if best_count != needed_for:
                needed = required_trials(best_count, n, min_samples, stop_probability)
                needed_for = best_count
            if n_trials >= needed:
                break
        elif stopping_rule(RansacProgress(n_trials, n, min_samples, best_count, best_sum)):
            break

    if best_sample is not None and best_model is None:  # evaluated in a batch: rebuild it
        best_model = model_class.from_estimate(tuple(a[best_sample] for a in arrays))
        if best_model is None:
            raise RuntimeError(
                f"{model_class.__name__}.batch_residuals disagrees with from_estimate"
            )
    if best_model is None:
        return RansacResult(
            None, no_inliers, n_trials, n_degenerate, failure=RansacFailure.NO_VALID_MODEL
        )

    final = best_model
    refined = False
    if refine is not None and best_count > 0:
        candidate = refine(best_model, tuple(a[best_inliers] for a in arrays))
        if candidate is not None:
            final, refined = candidate, True
    residuals = np.asarray(final.residuals(arrays), dtype=np.float64)
    return RansacResult(
        final,
        best_inliers,
        n_trials,
        n_degenerate,
        residuals=residuals,
        refined=refined,
        consensus_model=best_model,
    )
