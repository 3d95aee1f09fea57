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
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import joblib
import numpy as np
import scipy.sparse
from matplotlib.figure import Figure
from numpy.typing import NDArray
from tqdm import tqdm

from floorbot.atomic import atomic_savefig
from floorbot.errors import InputError
from floorbot.experiments.rooms_eval import Dataset
from floorbot.experiments.thesis import thesis_table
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


def _feature_table(
    ds: Dataset, features: tuple[str, ...]
) -> tuple[NDArray[np.float64], NDArray[np.bool_]]:
    """The dataset's columns of ``features`` (E, k) and which edges have all of them."""
    X = ds.X[:, [FEATURE_NAMES.index(f) for f in features]]
    return X, np.all(np.isfinite(X), axis=1)


def _base_weights(ds: Dataset, k: int) -> NDArray[np.float64]:
    """Map ``k``'s edge weights 1 / l (Section 5.2.1), in its edges' rows."""
    return 1.0 / np.maximum(ds.X[ds.map_edges(k), 0], GraphParams().min_length_m)


def _border_weights(
    ds: Dataset, k: int, border: NDArray[np.bool_], rho: float
) -> NDArray[np.float64]:
    """Map ``k``'s weights 1 / l with its edges flagged in ``border`` divided by rho."""
    weights = _base_weights(ds, k)
    return np.where(border, weights / rho, weights)


def _segment_map(ds: Dataset, k: int, border: NDArray[np.bool_], rho: float, seed: int) -> float:
    """Held-out impurity of map ``k`` when its edges flagged in ``border`` are divided by rho."""
    return _cluster_map(ds, k, _border_weights(ds, k, border, rho), seed)


def _segment_map_factors(ds: Dataset, k: int, factors: NDArray[np.float64], seed: int) -> float:
    """Held-out impurity of map ``k`` when its edges' weights 1 / l are multiplied by
    ``factors`` (its edges' rows)."""
    return _cluster_map(ds, k, _base_weights(ds, k) * factors, seed)


def _cluster_map(ds: Dataset, k: int, weights: NDArray[np.float64], seed: int) -> float:
    labels, connected = _map_labels(ds, k, weights, seed)
    return impurity(labels[connected], ds.map_rooms(k)[connected])


def _map_labels(
    ds: Dataset, k: int, weights: NDArray[np.float64], seed: int
) -> tuple[NDArray[np.int64], NDArray[np.bool_]]:
    """Map ``k``'s node labels by the normalised cut with its ground-truth room count, and
    which nodes have an edge (the others keep label 0 and take no part)."""
    edges = ds.edges[ds.map_edges(k)]
    n = int(ds.n_nodes[k])
    ends = np.concatenate([edges[:, 0], edges[:, 1]]), np.concatenate([edges[:, 1], edges[:, 0]])
    W = scipy.sparse.coo_matrix((np.concatenate([weights, weights]), ends), shape=(n, n)).tocsr()
    connected = np.asarray(W.sum(axis=1)).ravel() > 0
    labels = np.zeros(n, np.int64)
    m = min(int(ds.n_rooms[k]), int(connected.sum()))
    sub = W[connected][:, connected]
    labels[connected] = NormalizedCutClustering(m, random_state=seed).fit_predict(sub)
    return labels, connected


def hard_edge_training(
    ds: Dataset,
    maps: NDArray[np.int64],
    params: tuple[float, float, float, float],
    features: tuple[str, ...] = FEATURE_NAMES,
    interior_fraction: float = 0.05,
    rounds: int = 3,
    seed: int = 0,
) -> tuple[BorderClassifier, NDArray[np.bool_]]:
    """The Outlook's training scheme (Section 5.6): grow a training set of the edges that
    matter to the cut. Start from every border edge of ``maps`` and ``interior_fraction`` of
    their interior edges (drawn with ``numpy.random.default_rng(seed)``); then, ``rounds``
    times, train, segment every map of ``maps`` with its ground-truth room count, and add the
    interior edges the cut ran through. The dissertation gives no class weight for the smaller
    set; ours keeps Table 5.5's balance: the border class's weight is ``w`` times the fraction of
    the maps' interior edges in the set (a sampled interior edge stands for those left out).

    Returns the classifier trained on the final set and that set ((E,) bool over the dataset).
    """
    if not 0.0 < interior_fraction <= 1.0:
        raise InputError("interior_fraction", f"must be within (0, 1], got {interior_fraction}")
    if rounds < 0:
        raise InputError("rounds", f"must be >= 0, got {rounds}")
    X, ok = _feature_table(ds, features)
    ok &= np.isin(ds.edge_map, maps)
    border = ok & (ds.y == 1)
    interior = ok & (ds.y == 0)
    rng = np.random.default_rng(seed)
    chosen = border | (interior & (rng.random(len(ds.y)) < interior_fraction))
    C, gamma, w, rho = params

    def fit(train: NDArray[np.bool_]) -> BorderClassifier:
        share = train[interior].sum() / max(1, interior.sum())
        clf = BorderClassifier(C, gamma, w * share, rho, features=features)
        return clf.fit(X[train], ds.y[train])

    clf = fit(chosen)
    for _ in range(rounds):
        added = np.zeros(len(ds.y), bool)
        for k in maps:
            rows = ds.map_edges(int(k))
            usable = ok[rows]
            found = np.zeros(len(rows), bool)
            if usable.any():
                found[usable] = clf.predict(X[rows][usable]).astype(bool)
            labels, _ = _map_labels(ds, int(k), _border_weights(ds, int(k), found, rho), seed)
            e = ds.edges[rows]
            cut = labels[e[:, 0]] != labels[e[:, 1]]
            added[rows] = cut & interior[rows]
        if not (added & ~chosen).any():
            break
        chosen |= added
        clf = fit(chosen)
    return clf, chosen


def held_out_hard_predictions(
    ds: Dataset,
    params: tuple[float, float, float, float],
    features: tuple[str, ...] = FEATURE_NAMES,
    interior_fraction: float = 0.05,
    rounds: int = 3,
    seed: int = 0,
) -> NDArray[np.bool_]:
    """:func:`held_out_predictions` with classifiers trained by :func:`hard_edge_training` on
    the maps of the other environments."""
    envs = np.asarray(ds.environments)

    def fit_without(env: str, held_out: NDArray[np.bool_]) -> BorderClassifier:
        maps = np.flatnonzero(envs != env)
        return hard_edge_training(ds, maps, params, features, interior_fraction, rounds, seed)[0]

    return _leave_one_environment_out(ds, *_feature_table(ds, features), fit_without)[0]


def _leave_one_environment_out(
    ds: Dataset,
    X: NDArray[np.float64],
    ok: NDArray[np.bool_],
    fit_without: Callable[[str, NDArray[np.bool_]], BorderClassifier],
) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """Every edge's border prediction and weight factor (:meth:`BorderClassifier.classify`) by
    ``fit_without(env, held_out)``, the classifier trained without environment ``env``
    (``held_out``: (E,) bool, its edges), on the feature table ``X`` and its complete rows
    ``ok`` (:func:`_feature_table`). Edges lacking a feature are not borders (factor 1)."""
    envs = np.asarray(ds.environments)
    predicted = np.zeros(len(ds.y), bool)
    factors = np.ones(len(ds.y))
    for env in dict.fromkeys(ds.environments):
        held_out = np.isin(ds.edge_map, np.flatnonzero(envs == env))
        clf = fit_without(env, held_out)
        test = held_out & ok
        if test.any():
            predicted[test], factors[test] = clf.classify(X[test])
    return predicted, factors


def held_out_order(ds: Dataset) -> list[int]:
    """Map indices in the order :func:`evaluate` lists their impurities (environments in
    first-seen order, maps of one environment in dataset order)."""
    envs = np.asarray(ds.environments)
    return [int(k) for env in dict.fromkeys(ds.environments) for k in np.flatnonzero(envs == env)]


def held_out_predictions(
    ds: Dataset,
    params: tuple[float, float, float, float],
    features: tuple[str, ...] = FEATURE_NAMES,
    interior_fraction: float = 1.0,
) -> NDArray[np.bool_]:
    """(E,) bool: every edge's border prediction by the classifier trained without its map's
    environment (leave one environment out; edges lacking a feature of ``features`` are not
    borders). ``interior_fraction``: :class:`BorderClassifier`'s training sample."""
    return held_out_classification(ds, params, features, interior_fraction=interior_fraction)[0]


def held_out_classification(
    ds: Dataset,
    params: tuple[float, float, float, float],
    features: tuple[str, ...] = FEATURE_NAMES,
    edge_weighting: str = "binary",
    calibration_folds: int = 5,
    interior_fraction: float = 1.0,
) -> tuple[NDArray[np.bool_], NDArray[np.float64]]:
    """Leave one environment out: every edge's border prediction ((E,) bool) and weight factor
    ((E,) float64, :meth:`BorderClassifier.weight_factors`) by the classifier trained without
    its map's environment. Edges lacking a feature of ``features`` are not borders (factor 1).
    With ``edge_weighting="platt"`` the sigmoid's calibration folds are grouped by map;
    ``interior_fraction`` < 1 trains each classifier on a sample of the interior edges
    (:class:`BorderClassifier`, seed 0)."""
    X, ok = _feature_table(ds, features)
    C, gamma, w, rho = params

    def fit_without(env: str, held_out: NDArray[np.bool_]) -> BorderClassifier:
        train = ~held_out & ok
        if len(np.unique(ds.y[train])) < 2:
            raise InputError(f"environment {env}", "the other environments lack border edges")
        clf = BorderClassifier(
            C,
            gamma,
            w,
            rho,
            features=features,
            edge_weighting=edge_weighting,
            calibration_folds=calibration_folds,
            interior_fraction=interior_fraction,
            random_state=0,
        )
        return clf.fit(X[train], ds.y[train], groups=ds.edge_map[train])

    return _leave_one_environment_out(ds, X, ok, fit_without)


def evaluate_borders(
    ds: Dataset, border: NDArray[np.bool_], rho: float, seed: int = 0
) -> tuple[float, ...]:
    """Each map's impurity (in :func:`evaluate`'s order) when the edges flagged in ``border``
    ((E,) bool over the dataset) are divided by ``rho``."""
    return tuple(
        _segment_map(ds, k, border[ds.map_edges(k)], rho, seed) for k in held_out_order(ds)
    )


def evaluate_factors(ds: Dataset, factors: NDArray[np.float64], seed: int = 0) -> tuple[float, ...]:
    """Each map's impurity (in :func:`evaluate`'s order) when the edges' weights are multiplied
    by ``factors`` ((E,) over the dataset; e.g. the Platt factors of
    :func:`held_out_classification`)."""
    return tuple(
        _segment_map_factors(ds, k, factors[ds.map_edges(k)], seed) for k in held_out_order(ds)
    )


def evaluate_with_predictions(
    ds: Dataset,
    params: tuple[float, float, float, float] | None,
    features: tuple[str, ...] = FEATURE_NAMES,
    seed: int = 0,
    interior_fraction: float = 1.0,
) -> tuple[SearchResult, NDArray[np.bool_]]:
    """:func:`evaluate`, and the held-out border predictions it segmented with ((E,) bool; none
    for the uniform baseline)."""
    if params is None:
        border = np.zeros(len(ds.y), bool)
        rho = 1.0
    else:
        border = held_out_predictions(ds, params, features, interior_fraction)
        rho = params[3]
    c, g, w, r = params if params is not None else (np.nan, np.nan, np.nan, np.nan)
    result = SearchResult(c, g, w, r, tuple(features), evaluate_borders(ds, border, rho, seed))
    return result, border


def evaluate(
    ds: Dataset,
    params: tuple[float, float, float, float] | None,
    features: tuple[str, ...] = FEATURE_NAMES,
    seed: int = 0,
    interior_fraction: float = 1.0,
) -> SearchResult:
    """Leave-one-environment-out impurities of one combination (None: the uniform baseline);
    ``interior_fraction`` < 1: every classifier trained on a sample of the interior edges
    (:class:`BorderClassifier`)."""
    return evaluate_with_predictions(ds, params, features, seed, interior_fraction)[0]


def evaluate_true_borders(ds: Dataset, rho: float = 60.0, seed: int = 0) -> SearchResult:
    """Impurities when every ground-truth border edge, and no other, is divided by ``rho``: a
    perfect border classifier, the bound of what the features can give the normalised cut (our
    analysis, not the dissertation's). Maps in the order of :func:`evaluate`."""
    nan = float("nan")
    return SearchResult(nan, nan, nan, rho, (), evaluate_borders(ds, ds.y == 1, rho, seed))


def noisy_borders(
    ds: Dataset, recall: float, false_positive_rate: float, seed: int = 0
) -> NDArray[np.bool_]:
    """(E,) bool: a classifier that finds each ground-truth border edge with probability
    ``recall`` and flags each other edge with probability ``false_positive_rate``, independently
    (``numpy.random.default_rng(seed)``). Our analysis, not the dissertation's: how much of each
    error kind the normalised cut tolerates."""
    for name, v in (("recall", recall), ("false_positive_rate", false_positive_rate)):
        if not 0.0 <= v <= 1.0:
            raise InputError(name, f"must be within [0, 1], got {v}")
    u = np.random.default_rng(seed).random(len(ds.y))
    return np.where(ds.y == 1, u < recall, u < false_positive_rate)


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
    interior_fraction: float = 1.0,
) -> list[SearchResult]:
    """Run a grid (or the subset :func:`grid_subset` picks); results sorted by mean held-out
    impurity (best first). ``interior_fraction`` < 1 trains every classifier on all border edges
    and that sample of the interior edges (:class:`BorderClassifier`): a combination then takes
    seconds instead of minutes, and the best parameters are those of that training."""
    combos = grid_subset(grid, limit=limit, sample=sample, sample_seed=sample_seed)
    if feature_set not in FEATURE_SETS:
        raise InputError("--features", f"unknown feature set {feature_set!r}")
    if len(set(ds.environments)) < 2:
        raise InputError("dataset", "leave-one-environment-out needs maps of two environments")
    if not 0.0 < interior_fraction <= 1.0:
        raise InputError("--interior-sample", f"must be within (0, 1], got {interior_fraction}")
    features = FEATURE_SETS[feature_set]
    with _backend(scheduler):
        results = joblib.Parallel(n_jobs=n_jobs)(
            joblib.delayed(evaluate)(ds, c, features, seed, interior_fraction)
            for c in tqdm(combos, desc=f"search {grid}", disable=not progress)
        )
    return sorted(results, key=lambda r: (r.mean, r.median))


def impurities_x100(results: list[SearchResult]) -> NDArray[np.float64]:
    """(R, 2) mean and median impurity x100 of each result."""
    return np.array([[100 * r.mean, 100 * r.median] for r in results]).reshape(-1, 2)


#: The dissertation's best rows of a search space (``thesis-tables.yaml``): Table 5.5 for
#: ``full``, Table 5.6 for ``extrafine`` (``fine`` is shown only as Figure 5.12).
THESIS_SEARCH_TABLES = {
    "full": ("Table 5.5", "table_5_5_full_search_best"),
    "extrafine": ("Table 5.6", "table_5_6_extrafine_search_best"),
}


@dataclass(frozen=True)
class SearchRun:
    """What a search ran, for its report: the grid, the subset, the training, the cost."""

    grid: str
    subset: str  # "" for the whole grid, else e.g. "sample of 150 (seed 0)"
    features: str
    interior_fraction: float
    n_maps: int
    n_environments: int
    wall_s: float
    jobs: int


def search_report_markdown(
    run: SearchRun, results: list[SearchResult], uniform: SearchResult, top: int = 10
) -> str:
    """The search's report (``rooms search --results-page``): what ran and what it cost, its
    ``top`` combinations by mean held-out impurity beside the dissertation's best rows of the same
    space (Tables 5.5/5.6) and the uniform baseline, and the figure's reading."""
    n = len(results)
    per = run.wall_s / max(n, 1)
    training = (
        f"every border edge and {run.interior_fraction:g} of the interior edges "
        "(`BorderClassifier(interior_fraction=...)`, the border weight scaled by the share kept, "
        "seed 0)"
        if run.interior_fraction < 1
        else "all edges (the dissertation's training)"
    )
    of = f" of {len(GRIDS[run.grid])} ({run.subset})" if run.subset else ""
    lines = [
        "## Leave-one-environment-out parameter search (Sections 5.2.3.3-5.2.3.4)",
        "",
        f"Grid `{run.grid}` (Tables 5.4/5.9): {n} combinations{of}, feature set `{run.features}`, "
        f"{run.n_maps} maps in {run.n_environments} environments; each classifier trained on "
        f"{training}. Every combination trains one classifier per held-out environment and "
        "segments that environment's maps with their ground-truth room count; ranked by the mean "
        "held-out impurity (Eq. 5.21, x100).",
        "",
        f"Wall time {run.wall_s:.0f} s on {run.jobs} worker(s), {per:.1f} s per combination; "
        f"projected to 40 workers (combinations are independent): "
        f"{run.wall_s * run.jobs / 40:.0f} s.",
        "",
    ]
    head = "| rank | log2 C | log2 γ | w | ρ | mean | median |"
    rule = "|---:|---:|---:|---:|---:|---:|---:|"
    thesis = THESIS_SEARCH_TABLES.get(run.grid)
    ref: list[tuple[Any, ...]] = []
    if thesis is not None:
        table = thesis_table(thesis[1])
        ref = [table.rows[k] for k in sorted(table.rows, key=int)]
        head += f" {thesis[0]}: log2 C, log2 γ, w, ρ | mean | median |"
        rule += "---|---:|---:|"
    lines += ["### Best combinations", "", head, rule]
    for i, r in enumerate(results[: max(top, len(ref))]):
        row = (
            f"| {i + 1} | {np.log2(r.C):g} | {np.log2(r.gamma):g} | {r.border_weight:g} | "
            f"{r.rho:g} | {100 * r.mean:.2f} | {100 * r.median:.2f} |"
        )
        if thesis is not None:
            row += (
                f" {', '.join(f'{v:g}' for v in ref[i][:4])} | {ref[i][4]:.2f} | {ref[i][5]:.2f} |"
                if i < len(ref)
                else " | | |"
            )
        lines.append(row)
    lines.append(
        f"| | uniform | | | | {100 * uniform.mean:.2f} | {100 * uniform.median:.2f} |"
        + (" uniform (Table 5.10) | 12.91 | 15.46 |" if thesis is not None else "")
    )
    means = np.array([100 * r.mean for r in results])
    lines += [
        "",
        f"Of the {n} combinations, {int((means <= means.min() + 0.5).sum())} lie within 0.5 of "
        f"the best ({means.min():.2f}) and {int((means <= means.min() + 1.0).sum())} within 1.0; "
        f"the median combination gives {np.median(means):.2f}, the worst {means.max():.2f} "
        f"(uniform {100 * uniform.mean:.2f}). The dissertation's Table 5.10 default is "
        "3.13 / 1.04.",
        "",
        "The figure shows the mean held-out impurity over log2 C and log2 γ, one panel per "
        "(w, ρ), the best of each panel starred (Figures 5.11/5.12).",
    ]
    return "\n".join(lines) + "\n"


def plot_search(results: list[SearchResult], path: str | Path) -> None:
    """Mean held-out impurity x100 over (log2 C, log2 gamma), a panel per (w, rho) that the
    results cover (Figures 5.11/5.12); cells the results lack are blank."""
    if not results:
        raise InputError("plot_search", "no results to plot")
    lc = sorted({float(np.log2(r.C)) for r in results})
    lg = sorted({float(np.log2(r.gamma)) for r in results})
    panels = sorted({(r.border_weight, r.rho) for r in results})
    means = np.array([100 * r.mean for r in results])
    vmin, vmax = float(means.min()), float(np.percentile(means, 95))
    cols = min(4, len(panels))
    rows = -(-len(panels) // cols)
    fig = Figure(figsize=(3.6 * cols + 1.2, 3.2 * rows), dpi=100, layout="constrained")
    axes = fig.subplots(rows, cols, squeeze=False)
    for ax in axes.ravel()[len(panels) :]:
        ax.set_visible(False)
    image = None
    for ax, (w, rho) in zip(axes.ravel(), panels, strict=False):
        grid = np.full((len(lg), len(lc)), np.nan)
        for r in results:
            if (r.border_weight, r.rho) == (w, rho):
                grid[lg.index(float(np.log2(r.gamma))), lc.index(float(np.log2(r.C)))] = (
                    100 * r.mean
                )
        dx = (lc[1] - lc[0]) / 2 if len(lc) > 1 else 0.5
        dy = (lg[1] - lg[0]) / 2 if len(lg) > 1 else 0.5
        image = ax.imshow(
            grid,
            origin="lower",
            aspect="auto",
            cmap="viridis_r",
            vmin=vmin,
            vmax=vmax,
            extent=(lc[0] - dx, lc[-1] + dx, lg[0] - dy, lg[-1] + dy),
        )
        if np.isfinite(grid).any():
            i, j = np.unravel_index(np.nanargmin(grid), grid.shape)
            ax.plot(lc[j], lg[i], "r*", ms=11)
            ax.annotate(f"{grid[i, j]:.2f}", (lc[j], lg[i]), color="r", xytext=(4, 4),
                        textcoords="offset points")  # fmt: skip
        ax.set_title(f"w = {w:g}, ρ = {rho:g}", fontsize=9)
        ax.set_xlabel("log2 C")
        ax.set_ylabel("log2 γ")
    if image is not None:
        fig.colorbar(image, ax=axes.ravel().tolist(), label="mean held-out impurity ×100")
    atomic_savefig(fig, path)
