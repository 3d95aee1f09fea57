"""Leave-one-environment-out parameter search (Sections 5.2.3.3-5.2.3.4, 5.3.3).

For a parameter combination (C, gamma, w, rho) and a feature set, every environment is held out
once: the border classifier is trained on the edges of all maps of the other environments and
each held-out map is segmented with its ground-truth room count; the combination is ranked by
the mean held-out impurity (Table 5.5 also lists the median). The *uniform* baseline
(Section 5.3.3) needs no training. Combinations run in parallel with joblib, locally or on a
dask.distributed cluster (``scheduler`` = its address).

The grids are Table 5.4's (``full``, ``fine``, ``extrafine``) and Table 5.9's extensions for the
feature-set experiments (``basic`` and ``no-camera``/``no-ceiling`` extensions).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import joblib
import numpy as np
import scipy.sparse
from numpy.typing import NDArray
from tqdm import tqdm

from floorbot.errors import InputError
from floorbot.experiments.rooms_eval import Dataset
from floorbot.rooms import (
    FEATURE_NAMES,
    FEATURE_SETS,
    BorderClassifier,
    GraphParams,
    NormalizedCutClustering,
    impurity,
)


def _span(start: float, step: float, stop: float) -> list[float]:
    """Table 5.4's n:s:m = {n + k s | n + k s in [n, m]}."""
    n = int(np.floor((stop - start) / step + 1e-9)) + 1
    return [start + k * step for k in range(n)]


def _combos(
    log2_c: list[float], log2_g: list[float], w: list[float], rho: list[float]
) -> list[tuple[float, float, float, float]]:
    return [
        (2.0**c, 2.0**g, float(ww), float(r))
        for c, g, ww, r in itertools.product(log2_c, log2_g, w, rho)
    ]


#: Search spaces (Tables 5.4 and 5.9) as (C, gamma, w, rho) lists.
GRIDS: dict[str, list[tuple[float, float, float, float]]] = {
    "full": _combos(_span(-9, 2, 9), _span(-15, 2, -1), [20, 40, 60], _span(20, 20, 120)),
    "fine": _combos(_span(-9, 1, 5), _span(-9, 1, 0), [40], _span(50, 10, 80)),
    "extrafine": _combos(_span(-6.5, 0.5, 0.5), _span(-5.5, 0.5, -0.5), [40], [50, 60, 70]),
    "basic": _combos(_span(-9, 2, 9), _span(-15, 2, -1), [40], _span(20, 20, 120)),
    "no-camera": _combos(_span(-9, 2, 11), _span(-15, 2, 1), [40], [2.5, 5, 10, 20]),
    "no-ceiling": _combos(_span(-9, 2, 15), _span(-19, 2, -1), [40], _span(20, 20, 120)),
    "default": [(2.0**-3, 2.0**-3, 40.0, 60.0)],
}


@dataclass(frozen=True)
class SearchResult:
    """Held-out impurities of one parameter combination."""

    C: float
    gamma: float
    border_weight: float
    rho: float
    features: tuple[str, ...]
    impurities: tuple[float, ...]

    @property
    def mean(self) -> float:
        return float(np.mean(self.impurities))

    @property
    def median(self) -> float:
        return float(np.median(self.impurities))


def _segment_map(
    ds: Dataset,
    k: int,
    clf: BorderClassifier | None,
    cols: list[int],
    seed: int,
    true_rho: float | None = None,
) -> float:
    rows = ds.map_edges(k)
    edges = ds.edges[rows]
    weights = 1.0 / np.maximum(ds.X[rows, 0], GraphParams().min_length_m)
    if true_rho is not None:
        weights = np.where(ds.y[rows] == 1, weights / true_rho, weights)
    elif clf is not None:
        X = ds.X[rows][:, cols]
        ok = np.all(np.isfinite(X), axis=1)
        border = np.zeros(len(rows), bool)
        if ok.any():
            border[ok] = clf.predict(X[ok]).astype(bool)
        weights = np.where(border, weights / clf.rho, weights)
    n = int(ds.n_nodes[k])
    ends = np.concatenate([edges[:, 0], edges[:, 1]]), np.concatenate([edges[:, 1], edges[:, 0]])
    W = scipy.sparse.coo_matrix((np.concatenate([weights, weights]), ends), shape=(n, n)).tocsr()
    rooms = ds.map_rooms(k)
    connected = np.asarray(W.sum(axis=1)).ravel() > 0
    labels = np.zeros(n, np.int64)
    m = min(int(ds.n_rooms[k]), int(connected.sum()))
    sub = W[connected][:, connected]
    labels[connected] = NormalizedCutClustering(m, random_state=seed).fit_predict(sub)
    return impurity(labels[connected], rooms[connected])


def evaluate(
    ds: Dataset,
    params: tuple[float, float, float, float] | None,
    features: tuple[str, ...] = FEATURE_NAMES,
    seed: int = 0,
) -> SearchResult:
    """Leave-one-environment-out impurities of one combination (None: the uniform baseline)."""
    cols = [FEATURE_NAMES.index(f) for f in features]
    envs = np.asarray(ds.environments)
    impurities = []
    for env in dict.fromkeys(ds.environments):
        clf = None
        if params is not None:
            train = np.isin(ds.edge_map, np.flatnonzero(envs != env))
            X = ds.X[train][:, cols]
            ok = np.all(np.isfinite(X), axis=1)
            y = ds.y[train][ok]
            if len(np.unique(y)) < 2:
                raise InputError(f"environment {env}", "the other environments lack border edges")
            C, gamma, w, rho = params
            clf = BorderClassifier(C, gamma, w, rho, features=features).fit(X[ok], y)
        for k in np.flatnonzero(envs == env):
            impurities.append(_segment_map(ds, int(k), clf, cols, seed))
    c, g, w, r = params if params is not None else (np.nan, np.nan, np.nan, np.nan)
    return SearchResult(c, g, w, r, tuple(features), tuple(impurities))


def evaluate_true_borders(ds: Dataset, rho: float = 60.0, seed: int = 0) -> SearchResult:
    """Impurities when every ground-truth border edge, and no other, is divided by ``rho``: a
    perfect border classifier, the bound of what the features can give the normalised cut (our
    analysis, not the dissertation's). Maps in the order of :func:`evaluate`."""
    envs = np.asarray(ds.environments)
    impurities = [
        _segment_map(ds, int(k), None, [], seed, true_rho=rho)
        for env in dict.fromkeys(ds.environments)
        for k in np.flatnonzero(envs == env)
    ]
    nan = float("nan")
    return SearchResult(nan, nan, nan, rho, (), tuple(impurities))


@contextmanager
def _backend(scheduler: str | None) -> Iterator[None]:
    if scheduler is None:
        yield
        return
    # Imported here, not at the top: dask.distributed takes ~3 s to import on this machine, and
    # every floorbot command imports this module through the CLI; only a cluster run needs it.
    from dask.distributed import Client

    with Client(scheduler), joblib.parallel_config(backend="dask"):
        yield


def grid_subset(
    grid: str, *, limit: int | None = None, sample: int | None = None, sample_seed: int = 0
) -> list[tuple[float, float, float, float]]:
    """The combinations of ``grid`` to run: all, the first ``limit``, or ``sample`` of them drawn
    without replacement (``numpy.random.default_rng(sample_seed)``, kept in grid order).

    A subset measures the per-combination cost on real data and probes part of a grid that
    would not fit in the time available; its best combination is the best *of the subset*.
    """
    if grid not in GRIDS:
        raise InputError("--grid", f"unknown grid {grid!r}; expected one of {sorted(GRIDS)}")
    combos = GRIDS[grid]
    if limit is not None and sample is not None:
        raise InputError("--limit", "give --limit or --sample, not both")
    for name, k in (("--limit", limit), ("--sample", sample)):
        if k is not None and k < 1:
            raise InputError(name, f"must be at least 1, got {k}")
    if limit is not None:
        return combos[:limit]
    if sample is not None and sample < len(combos):
        rng = np.random.default_rng(sample_seed)
        picked = np.sort(rng.choice(len(combos), size=sample, replace=False))
        return [combos[int(i)] for i in picked]
    return combos


def search(
    ds: Dataset,
    grid: str,
    feature_set: str = "default",
    *,
    n_jobs: int = 1,
    scheduler: str | None = None,
    seed: int = 0,
    progress: bool = False,
    limit: int | None = None,
    sample: int | None = None,
    sample_seed: int = 0,
) -> list[SearchResult]:
    """Run a grid (or the subset :func:`grid_subset` picks); results sorted by mean held-out
    impurity (best first)."""
    combos = grid_subset(grid, limit=limit, sample=sample, sample_seed=sample_seed)
    if feature_set not in FEATURE_SETS:
        raise InputError("--features", f"unknown feature set {feature_set!r}")
    if len(set(ds.environments)) < 2:
        raise InputError("dataset", "leave-one-environment-out needs maps of two environments")
    features = FEATURE_SETS[feature_set]
    with _backend(scheduler):
        results = joblib.Parallel(n_jobs=n_jobs)(
            joblib.delayed(evaluate)(ds, c, features, seed)
            for c in tqdm(combos, desc=f"search {grid}", disable=not progress)
        )
    return sorted(results, key=lambda r: (r.mean, r.median))


def impurities_x100(results: list[SearchResult]) -> NDArray[np.float64]:
    """(R, 2) mean and median impurity x100 of each result."""
    return np.array([[100 * r.mean, 100 * r.median] for r in results]).reshape(-1, 2)
