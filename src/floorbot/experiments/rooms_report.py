"""Chapter 5's tables on our maps, beside the dissertation's (``floorbot rooms eval``).

From a dataset (``floorbot rooms dataset``):

* Table 5.8: per environment the maps, mean node count and the ground truth's room count (world
  room polygons the nodes fall into, and rooms after small ones are merged,
  :class:`~floorbot.experiments.rooms_eval.RoomTruthParams`) beside the operator's counts;
* Table 5.1: P(border | short / long edge) and the class fractions;
* Table 5.3: per-feature ROC AUC and Youden's J over all edges of all maps;
* the border edges by the opening they cross (a door with a lintel, a passageway without), each
  group's AUC of l, L and Ẽ against all non-border edges (our analysis: what Ẽ can see);
* Table 5.7: room-count estimation under leave-one-environment-out (m̃₁ node-count regression,
  m̃₂ eigenvalue gaps of the map graph with weights 1 / l);
* Table 5.10: mean and median held-out impurity ×100 for the default feature set, the uniform
  baseline and the four ablations, each at the parameters Table 5.10 selected for it (or at
  the best of a grid search when ``grid`` is given), and per map the default classifier's
  held-out border edges found and interior edges flagged;
* the sensitivity of the normalised cut to classifier errors (our analysis): the held-out
  impurity of simulated classifiers that find each true border edge with a given recall and
  flag other edges at a given false-positive rate, beside the default classifier's own rates.

The dissertation's values are the constants below, copied from the shared reference
``thesis-tables.yaml`` (tables 5.1, 5.3, 5.7, 5.8 and 5.10).
"""

from __future__ import annotations

import json
import math
import re
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import scipy.sparse
from joblib import Parallel, delayed
from numpy.typing import NDArray
from sklearn.metrics import roc_auc_score, roc_curve

from floorbot.atomic import atomic_write_json, atomic_write_text
from floorbot.errors import InputError
from floorbot.experiments.rooms_eval import (
    FEATURE_SIGN,
    OPENING_DOOR,
    OPENING_NONE,
    OPENING_PASSAGE,
    OPENING_TOLERANCE_M,
    TABLE_5_3,
    Dataset,
)
from floorbot.experiments.rooms_search import (
    SearchResult,
    evaluate_borders,
    evaluate_true_borders,
    evaluate_with_predictions,
    held_out_order,
    held_out_predictions,
    noisy_borders,
    search,
)
from floorbot.rooms import (
    FEATURE_NAMES,
    FEATURE_SETS,
    EigengapRoomCount,
    GraphParams,
    NodeCountRoomCount,
    laplacian_eigen,
)

#: Table 5.10: (log2 C, log2 gamma, w, rho, mean x100, median x100) per experiment.
TABLE_5_10: dict[str, tuple[float, float, float, float, float, float]] = {
    "default": (-3, -3, 40, 60, 3.13, 1.04),
    "no-camera": (-1, -3, 40, 5, 10.87, 9.67),
    "no-pano": (5, -13, 40, 100, 3.76, 1.07),
    "no-ceiling": (15, -13, 40, 60, 3.89, 1.37),
    "no-obst": (-5, -3, 40, 80, 3.69, 1.21),
}
TABLE_5_10_UNIFORM = (12.91, 15.46)
#: The heading of the ``rooms segment`` outputs given without a group.
SEGMENTED = "Segmented maps"
#: The simulated classifiers of the sensitivity table: (recall, false-positive rate).
SENSITIVITY = tuple(
    (recall, fpr) for recall in (1.0, 0.95, 0.9, 0.8, 0.6) for fpr in (0.0, 0.02, 0.05)
)
#: Table 5.7: mean |e|, p(e = 0), p(|e| <= 1).
TABLE_5_7 = {"node-count regression": (0.68, 0.42, 0.90), "eigenvalue gap": (0.77, 0.45, 0.81)}
#: Table 5.1: P(border | short), P(border | long), P(short), P(border).
TABLE_5_1 = (0.008, 0.043, 0.498, 0.026)
#: Table 5.8: (maps, mean map nodes, rooms) per environment.
TABLE_5_8: dict[str, tuple[int, int, int]] = {
    "Sim1": (3, 2806, 9),
    "Sim2": (3, 1988, 9),
    "Sim3": (3, 787, 5),
    "Sim4": (3, 783, 5),
    "Sim5": (3, 1688, 7),
    "Real1": (5, 656, 3),
    "Real2": (8, 760, 4),
    "Real3": (3, 649, 2),
}


@dataclass(frozen=True)
class Report:
    """All tables as plain data (see :func:`report_markdown`)."""

    table_5_1: dict[str, float]
    table_5_8: list[dict[str, Any]]
    table_5_3: list[dict[str, Any]]
    table_5_7: dict[str, dict[str, float]]
    table_5_10: list[dict[str, Any]]
    n_maps: int
    n_environments: int
    n_edges: int
    per_map: list[dict[str, Any]] = field(default_factory=list)
    segmented: list[dict[str, Any]] = field(default_factory=list)
    border_openings: list[dict[str, Any]] = field(default_factory=list)
    sensitivity: list[dict[str, Any]] = field(default_factory=list)


def _table_5_1(ds: Dataset) -> dict[str, float]:
    short = ds.X[:, 0] < 0.2
    y = ds.y.astype(bool)
    return {
        "p_border_short": float(y[short].mean()) if short.any() else math.nan,
        "p_border_long": float(y[~short].mean()) if (~short).any() else math.nan,
        "p_short": float(short.mean()),
        "p_border": float(y.mean()),
    }


def table_5_8_name(map_name: str, environment: str) -> str:
    """Table 5.8's environment a map stands for: ``simK`` / ``realK`` as the map name's first
    dash-separated part or as the world's name (``sim3-s0`` and world ``sim3`` are Sim3, an R2V
    plan's map ``real2-072d-s1`` is Real2), else the world's name."""
    for name in (map_name.split("-")[0], environment):
        m = re.fullmatch(r"(sim|real)(\d+)", name.lower())
        if m:
            return f"{m.group(1).capitalize()}{m.group(2)}"
    return environment


def _span(values: list[int]) -> str:
    lo, hi = min(values), max(values)
    return str(lo) if lo == hi else f"{lo}-{hi}"


def _table_5_8(ds: Dataset) -> list[dict[str, Any]]:
    rows = []
    for env in dict.fromkeys(ds.environments):
        ks = [k for k in range(ds.n_maps) if ds.environments[k] == env]
        label = table_5_8_name(ds.map_names[ks[0]], env)
        ref = TABLE_5_8.get(label)
        rows.append(
            {
                "environment": label,
                "world": env,
                "maps": len(ks),
                "nodes_mean": float(np.mean(ds.n_nodes[ks])),
                "polygon_rooms": _span([int(ds.n_polygon_rooms[k]) for k in ks]),
                "rooms": _span([int(ds.n_rooms[k]) for k in ks]),
                "thesis_maps": ref[0] if ref else None,
                "thesis_nodes": ref[1] if ref else None,
                "thesis_rooms": ref[2] if ref else None,
            }
        )
    return rows


def _roc(name: str, values: np.ndarray, y: np.ndarray) -> tuple[float, float]:
    """ROC AUC and Youden's J of one feature (oriented by :data:`FEATURE_SIGN`) over the edges
    where it is finite; NaN when those edges hold one class only."""
    ok = np.isfinite(values)
    y = np.asarray(y)[ok]
    if not 0 < y.sum() < len(y):
        return math.nan, math.nan
    score = FEATURE_SIGN[name] * values[ok]
    fpr, tpr, _ = roc_curve(y, score)
    return float(roc_auc_score(y, score)), float(np.max(tpr - fpr))


def _median(values: np.ndarray) -> float:
    finite = values[np.isfinite(values)]
    return float(np.median(finite)) if len(finite) else math.nan


def _table_5_3(ds: Dataset) -> list[dict[str, Any]]:
    rows = []
    for c, name in enumerate(FEATURE_NAMES):
        v = ds.X[:, c]
        auc, j = _roc(name, v, ds.y)
        rows.append(
            {
                "feature": name,
                "edges": int(np.isfinite(v).sum()),
                "auc": auc,
                "youden_j": j,
                "thesis_auc": TABLE_5_3[name][0],
                "thesis_j": TABLE_5_3[name][1],
            }
        )
    return rows


#: Features whose AUC the border-opening table gives per group.
_OPENING_FEATURES = ("length", "passage_width", "doorway")


def _border_openings(ds: Dataset) -> list[dict[str, Any]]:
    """Border edges grouped by the opening they cross, each group against all non-border edges
    (empty when the dataset has no ``edge_opening``)."""
    if ds.edge_opening is None:
        return []
    border = ds.y == 1
    groups = (
        ("a door with lintel", border & (ds.edge_opening == OPENING_DOOR)),
        ("a passage without lintel", border & (ds.edge_opening == OPENING_PASSAGE)),
        ("no opening", border & (ds.edge_opening == OPENING_NONE)),
        ("all border edges", border),
    )
    map_envs = [table_5_8_name(n, e) for n, e in zip(ds.map_names, ds.environments, strict=True)]
    envs = np.asarray(map_envs)[ds.edge_map]
    rows = []
    for label, sel in groups:
        row: dict[str, Any] = {"group": label, "edges": int(sel.sum())}
        row["per_environment"] = {
            str(e): int(c) for e, c in zip(*np.unique(envs[sel], return_counts=True), strict=True)
        }
        against = sel | ~border  # the group against all non-border edges
        for name in _OPENING_FEATURES:
            c = FEATURE_NAMES.index(name)
            row[f"auc_{name}"] = _roc(name, ds.X[against, c], sel[against].astype(np.int64))[0]
            row[f"median_{name}"] = _median(ds.X[sel, c])
        rows.append(row)
    nb = ~border
    rows.append(
        {
            "group": "non-border edges",
            "edges": int(nb.sum()),
            "per_environment": {},
            **{f"auc_{n}": math.nan for n in _OPENING_FEATURES},
            **{f"median_{n}": _median(ds.X[nb, FEATURE_NAMES.index(n)]) for n in _OPENING_FEATURES},
        }
    )
    return rows


def map_eigenvalues(ds: Dataset, k: int, count: int) -> np.ndarray:
    """The ``count`` smallest eigenvalues of map k's graph (weights 1 / l)."""
    rows = ds.map_edges(k)
    e = ds.edges[rows]
    w = 1.0 / np.maximum(ds.X[rows, 0], GraphParams().min_length_m)
    n = int(ds.n_nodes[k])
    ends = np.concatenate([e[:, 0], e[:, 1]]), np.concatenate([e[:, 1], e[:, 0]])
    W = scipy.sparse.coo_matrix((np.concatenate([w, w]), ends), shape=(n, n)).tocsr()
    keep = np.asarray(W.sum(axis=1)).ravel() > 0
    sub = W[keep][:, keep]
    return laplacian_eigen(sub, min(count, sub.shape[0]))[0]


def _errors_summary(errors: list[int]) -> dict[str, float]:
    e = np.abs(np.asarray(errors))
    return {
        "mean_abs_error": float(e.mean()),
        "p_exact": float((e == 0).mean()),
        "p_within_1": float((e <= 1).mean()),
    }


def _table_5_7(ds: Dataset) -> dict[str, dict[str, float]]:
    envs = np.asarray(ds.environments)
    count = int(ds.n_rooms.max()) + 2
    eig = [map_eigenvalues(ds, k, count) for k in range(ds.n_maps)]
    e1: list[int] = []
    e2: list[int] = []
    for env in dict.fromkeys(ds.environments):
        test = np.flatnonzero(envs == env)
        train = np.flatnonzero(envs != env)
        if len(train) >= 3:
            m1 = NodeCountRoomCount().fit(ds.n_nodes[train], ds.n_rooms[train])
            e1 += (m1.predict(ds.n_nodes[test]) - ds.n_rooms[test]).tolist()
        if (ds.n_rooms[train] > 1).any():
            m2 = EigengapRoomCount().fit([eig[k] for k in train], ds.n_rooms[train])
            e2 += (m2.predict([eig[k] for k in test]) - ds.n_rooms[test]).tolist()
    out: dict[str, dict[str, float]] = {}
    for name, errs in (("node-count regression", e1), ("eigenvalue gap", e2)):
        ref = dict(
            zip(
                ("thesis_mean_abs_error", "thesis_p_exact", "thesis_p_within_1"),
                TABLE_5_7[name],
                strict=True,
            )
        )
        out[name] = {**(_errors_summary(errs) if errs else {}), **ref, "maps": len(errs)}
    return out


def _per_map(
    ds: Dataset,
    uniform: tuple[float, ...],
    default: tuple[float, ...] | None,
    true_borders: tuple[float, ...],
    predicted: NDArray[np.bool_] | None,
) -> list[dict[str, Any]]:
    rows = []
    for i, k in enumerate(held_out_order(ds)):
        y = ds.y[ds.map_edges(k)] == 1
        p = predicted[ds.map_edges(k)] if predicted is not None else None
        rows.append(
            {
                "map": ds.map_names[k],
                "environment": ds.environments[k],
                "nodes": int(ds.n_nodes[k]),
                "rooms": int(ds.n_rooms[k]),
                "border_edges": int(ds.y[ds.map_edges(k)].sum()),
                "uniform_x100": 100 * uniform[i],
                "default_x100": 100 * default[i] if default is not None else math.nan,
                "true_borders_x100": 100 * true_borders[i],
                "default_found": int((p & y).sum()) if p is not None else None,
                "default_false": int((p & ~y).sum()) if p is not None else None,
            }
        )
    return rows


def _timed_evaluate(
    ds: Dataset, params: tuple[float, float, float, float] | None, features: tuple[str, ...]
) -> tuple[SearchResult, float, NDArray[np.bool_]]:
    t0 = time.perf_counter()
    res, predicted = evaluate_with_predictions(ds, params, features)
    return res, time.perf_counter() - t0, predicted


def _table_5_10(
    ds: Dataset, grid: str | None, n_jobs: int, scheduler: str | None
) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    def has_all(name: str) -> bool:
        cols = [FEATURE_NAMES.index(f) for f in FEATURE_SETS[name]]
        return bool(np.all(np.isfinite(ds.X[:, cols]), axis=1).any())

    available = {name: has_all(name) for name in TABLE_5_10}
    # the uniform row and, without a grid, every row at its fixed parameters: independent
    # leave-one-environment-out evaluations, run in n_jobs processes (the same results)
    tasks: list[tuple[tuple[float, float, float, float] | None, tuple[str, ...]]] = [
        (None, FEATURE_NAMES)
    ]
    if grid is None:
        tasks += [
            ((2.0 ** ref[0], 2.0 ** ref[1], ref[2], ref[3]), FEATURE_SETS[name])
            for name, ref in TABLE_5_10.items()
            if available[name]
        ]
    done = Parallel(n_jobs=min(n_jobs, len(tasks)), backend="loky")(
        delayed(_timed_evaluate)(ds, params, features) for params, features in tasks
    )
    (uniform, uniform_s, _), fixed = done[0], iter(done[1:])
    rows: list[dict[str, Any]] = [
        {
            "experiment": "uniform",
            "seconds": uniform_s,
            "mean_x100": 100 * uniform.mean,
            "median_x100": 100 * uniform.median,
            "thesis_mean_x100": TABLE_5_10_UNIFORM[0],
            "thesis_median_x100": TABLE_5_10_UNIFORM[1],
        }
    ]
    default: tuple[float, ...] | None = None
    predicted: NDArray[np.bool_] | None = None
    for name, ref in TABLE_5_10.items():
        row: dict[str, Any] = {
            "experiment": name,
            "thesis_params": list(ref[:4]),
            "thesis_mean_x100": ref[4],
            "thesis_median_x100": ref[5],
        }
        if not available[name]:
            row["unavailable"] = "no edge has all features of this set"
            rows.append(row)
            continue
        border: NDArray[np.bool_] | None = None
        if grid is None:
            res, seconds, border = next(fixed)
        else:
            t0 = time.perf_counter()
            res = search(ds, grid, name, n_jobs=n_jobs, scheduler=scheduler)[0]
            seconds = time.perf_counter() - t0
            if name == "default":
                params = (res.C, res.gamma, res.border_weight, res.rho)
                border = held_out_predictions(ds, params, FEATURE_SETS[name])
        row.update(
            seconds=seconds,
            params=[math.log2(res.C), math.log2(res.gamma), res.border_weight, res.rho],
            mean_x100=100 * res.mean,
            median_x100=100 * res.median,
        )
        if border is not None:
            y = ds.y == 1
            row.update(
                recall=float((border & y).sum() / max(1, y.sum())),
                false_positive_rate=float((border & ~y).sum() / max(1, (~y).sum())),
            )
        rows.append(row)
        if name == "default":
            default, predicted = res.impurities, border
    t0 = time.perf_counter()
    truth = evaluate_true_borders(ds, TABLE_5_10["default"][3])
    rows.append(
        {
            "experiment": "true borders",
            "seconds": time.perf_counter() - t0,
            "params": [math.nan, math.nan, math.nan, truth.rho],
            "mean_x100": 100 * truth.mean,
            "median_x100": 100 * truth.median,
            "thesis_mean_x100": math.nan,
            "thesis_median_x100": math.nan,
        }
    )
    return rows, _per_map(ds, uniform.impurities, default, truth.impurities, predicted)


def _sensitivity(ds: Dataset, rho: float, seed: int = 0) -> list[dict[str, Any]]:
    """Held-out impurity of simulated classifiers (:func:`noisy_borders`) at each
    :data:`SENSITIVITY` recall and false-positive rate."""
    rows = []
    for recall, fpr in SENSITIVITY:
        imp = np.asarray(evaluate_borders(ds, noisy_borders(ds, recall, fpr, seed), rho, seed))
        rows.append(
            {
                "recall": recall,
                "false_positive_rate": fpr,
                "mean_x100": 100 * float(imp.mean()),
                "median_x100": 100 * float(np.median(imp)),
            }
        )
    return rows


def read_segmented(dirs: Sequence[str | Path], group: str = SEGMENTED) -> list[dict[str, Any]]:
    """One row per ``floorbot rooms segment`` output directory (its ``summary.json``; the
    scores need ground truth, i.e. ``--world`` or ``--truth``), each in the table ``group``."""
    rows = []
    for d in dirs:
        path = Path(d) / "summary.json"
        try:
            summary = json.loads(path.read_text())
        except FileNotFoundError:
            raise InputError(
                str(path), "no such file; run 'floorbot rooms segment' first"
            ) from None
        except (OSError, ValueError) as exc:
            raise InputError(str(path), f"not a segmentation summary ({exc})") from None
        scores = summary.get("scores")
        if not isinstance(scores, dict):
            raise InputError(str(path), "no scores: segment with --world for ground truth")
        rows.append(
            {
                "group": group,
                "dir": Path(d).name,
                "map": Path(str(summary.get("map", ""))).parent.name,
                "world": summary.get("world", ""),
                "classifier": "uniform" if summary.get("model_params") is None else "model",
                "nodes": summary.get("nodes"),
                "rooms_truth": scores["n_rooms"],
                "rooms_requested": summary.get("rooms_requested"),
                "rooms_from": summary.get("rooms_from"),
                **{k: scores[k] for k in _SCORE_KEYS},
            }
        )
    return rows


_SCORE_KEYS = (
    "impurity",
    "precision_pooled",
    "recall_pooled",
    "precision_per_segment",
    "recall_per_segment",
)


def build_report(
    ds: Dataset,
    grid: str | None = None,
    n_jobs: int = 1,
    scheduler: str | None = None,
    segmented: Sequence[str | Path] = (),
    segmented_groups: Sequence[tuple[str, Sequence[str | Path]]] = (),
) -> Report:
    """All tables for a dataset (see the module docstring), and tables of the segmentations in
    the ``floorbot rooms segment`` output directories ``segmented`` and, one table each, of the
    ``(heading, directories)`` of ``segmented_groups`` (e.g. the unseen maps, Section 5.3.4's)."""
    groups = [(SEGMENTED, list(segmented))] if segmented else []
    groups += [(str(name), list(dirs)) for name, dirs in segmented_groups]
    names = [name for name, _ in groups]
    if len(set(names)) != len(names):
        raise InputError("--segmented-group", f"headings must be unique, got {names}")
    if len(set(ds.environments)) < 2:
        raise InputError("dataset", "the tables need maps of at least two environments")
    table_5_10, per_map = _table_5_10(ds, grid, n_jobs, scheduler)
    return Report(
        table_5_1=_table_5_1(ds),
        table_5_8=_table_5_8(ds),
        table_5_3=_table_5_3(ds),
        table_5_7=_table_5_7(ds),
        table_5_10=table_5_10,
        n_maps=ds.n_maps,
        n_environments=len(set(ds.environments)),
        n_edges=len(ds.y),
        per_map=per_map,
        segmented=[row for name, dirs in groups for row in read_segmented(dirs, name)],
        border_openings=_border_openings(ds),
        sensitivity=_sensitivity(ds, TABLE_5_10["default"][3]),
    )


def _f(x: object, digits: int = 2) -> str:
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "n/a"
    return f"{x:.{digits}f}" if isinstance(x, float) else str(x)


def report_markdown(r: Report) -> str:
    """The tables as Markdown, ours beside the dissertation's."""
    t1 = r.table_5_1
    lines = [
        f"# Chapter 5 tables on {r.n_maps} maps of {r.n_environments} environments "
        f"({r.n_edges} edges)",
        "",
        "## Table 5.1: P(border | edge length)",
        "",
        "| | ours | thesis |",
        "|---|---:|---:|",
        f"| P(border \\| l < 0.2 m) | {_f(t1['p_border_short'], 3)} | {TABLE_5_1[0]} |",
        f"| P(border \\| l >= 0.2 m) | {_f(t1['p_border_long'], 3)} | {TABLE_5_1[1]} |",
        f"| P(l < 0.2 m) | {_f(t1['p_short'], 3)} | {TABLE_5_1[2]} |",
        f"| P(border) | {_f(t1['p_border'], 3)} | {TABLE_5_1[3]} |",
        "",
        "## Table 5.8: environments and the ground truth's rooms",
        "",
        "Rooms: the world room polygons the nodes fall into, then the ground truth's rooms after "
        "the minor polygons (below the minimum floor area, closets, balconies, pipe shafts) "
        "joined a neighbour (range over the maps), beside the operator's count.",
        "",
        "| environment | world | maps (thesis) | nodes mean (thesis) | room polygons | rooms | "
        "thesis rooms |",
        "|---|---|---:|---:|---:|---:|---:|",
        *(
            f"| {row['environment']} | {row['world']} | {row['maps']} ({_f(row['thesis_maps'])}) "
            f"| {row['nodes_mean']:.0f} ({_f(row['thesis_nodes'])}) | {row['polygon_rooms']} | "
            f"{row['rooms']} | {_f(row['thesis_rooms'])} |"
            for row in r.table_5_8
        ),
        "",
        "## Table 5.3: single-feature ROC",
        "",
        "| feature | edges | AUC | J | thesis AUC | thesis J |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    for row in r.table_5_3:
        lines.append(
            f"| {row['feature']} | {row['edges']} | {_f(row['auc'])} | {_f(row['youden_j'])} | "
            f"{row['thesis_auc']} | {row['thesis_j']} |"
        )
    lines += _openings_markdown(r.border_openings)
    lines += [
        "",
        "## Table 5.7: room-count estimation (leave one environment out)",
        "",
        "| method | maps | mean \\|e\\| | p(e=0) | p(\\|e\\|<=1) | thesis |",
        "|---|---:|---:|---:|---:|---|",
    ]
    for name, row in r.table_5_7.items():
        lines.append(
            f"| {name} | {row['maps']} | {_f(row.get('mean_abs_error'))} | "
            f"{_f(row.get('p_exact'))} | {_f(row.get('p_within_1'))} | "
            f"{row['thesis_mean_abs_error']} / {row['thesis_p_exact']} / "
            f"{row['thesis_p_within_1']} |"
        )
    lines += [
        "",
        "## Table 5.10: held-out impurity x100",
        "",
        "Each row is one leave-one-environment-out evaluation (one SVC training per environment, "
        "every map segmented); *wall s* is its wall time, i.e. the cost of one search combination. "
        "*true borders* (ours, not the dissertation's) divides exactly the ground truth's border "
        f"edges by rho = {TABLE_5_10['default'][3]:g}: a perfect classifier, the bound of what "
        "the features can give the normalised cut.",
        "",
        "| experiment | log2 C, log2 gamma, w, rho | mean | median | thesis mean | thesis median "
        "| wall s |",
        "|---|---|---:|---:|---:|---:|---:|",
    ]
    for row in r.table_5_10:
        params = row.get("params")
        p = ", ".join(_f(float(v), 1) for v in params) if params else "-"
        mean = row.get("unavailable") or _f(row.get("mean_x100"))
        lines.append(
            f"| {row['experiment']} | {p} | {mean} | {_f(row.get('median_x100'))} | "
            f"{_f(row['thesis_mean_x100'])} | {_f(row['thesis_median_x100'])} | "
            f"{_f(row.get('seconds'), 0)} |"
        )
    if r.per_map:
        lines += [
            "",
            "### Held-out impurity x100 per map (uniform, default and true-borders rows of Table "
            "5.10)",
            "",
            "*found* and *false*: the default classifier's held-out predictions, border edges it "
            "finds and interior edges it flags.",
            "",
            "| map | environment | nodes | rooms | border edges | found | false | uniform | "
            "default | true borders |",
            "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|",
        ]
        for row in r.per_map:
            lines.append(
                f"| {row['map']} | {row['environment']} | {row['nodes']} | {row['rooms']} | "
                f"{row['border_edges']} | {_f(row.get('default_found'))} | "
                f"{_f(row.get('default_false'))} | {_f(row['uniform_x100'])} | "
                f"{_f(row['default_x100'])} | {_f(row.get('true_borders_x100'))} |"
            )
    if r.sensitivity:
        lines += _sensitivity_markdown(r)
    if r.segmented:
        lines += _segmented_markdown(r.segmented)
    return "\n".join(lines) + "\n"


def _sensitivity_markdown(r: Report) -> list[str]:
    default = next((row for row in r.table_5_10 if row["experiment"] == "default"), {})
    recall, fpr = default.get("recall"), default.get("false_positive_rate")
    own = (
        f" The default classifier's held-out recall is {recall:.2f} at a false-positive rate of "
        f"{fpr:.3f}."
        if recall is not None and fpr is not None
        else ""
    )
    lines = [
        "",
        "### Sensitivity of the normalised cut to classifier errors",
        "",
        "Our analysis, not the dissertation's: held-out impurity x100 of simulated classifiers "
        "that find each ground-truth border edge with probability *recall* and flag each other "
        f"edge with probability *FP rate*, independently (seed 0), rho = "
        f"{TABLE_5_10['default'][3]:g}." + own,
        "",
        "| recall | FP rate | mean | median |",
        "|---:|---:|---:|---:|",
    ]
    for row in r.sensitivity:
        lines.append(
            f"| {row['recall']:.2f} | {row['false_positive_rate']:.2f} | "
            f"{_f(row['mean_x100'])} | {_f(row['median_x100'])} |"
        )
    return lines


def _openings_markdown(rows: list[dict[str, Any]]) -> list[str]:
    if not rows:
        return []
    out = [
        "",
        "### Border edges by the opening they cross",
        "",
        "Our analysis, not the dissertation's: each border edge by what its segment (true node "
        f"positions) passes within {100 * OPENING_TOLERANCE_M:g} cm of, each group's "
        "single-feature AUC against all "
        "non-border edges. The doorway feature Ẽ sees a lintel; a passageway without lintel "
        "gives it nothing to see.",
        "",
        "| border edges crossing | edges | per environment | l AUC | L AUC | Ẽ AUC | "
        "L median m | Ẽ median |",
        "|---|---:|---|---:|---:|---:|---:|---:|",
    ]
    for row in rows:
        per_env = ", ".join(f"{e} {c}" for e, c in row["per_environment"].items()) or "-"
        out.append(
            f"| {row['group']} | {row['edges']} | {per_env} | {_f(row['auc_length'])} | "
            f"{_f(row['auc_passage_width'])} | {_f(row['auc_doorway'])} | "
            f"{_f(row['median_passage_width'])} | {_f(row['median_doorway'], 1)} |"
        )
    return out


def _segmented_markdown(rows: list[dict[str, Any]]) -> list[str]:
    lines: list[str] = []
    for group in dict.fromkeys(row.get("group", SEGMENTED) for row in rows):
        sel = [row for row in rows if row.get("group", SEGMENTED) == group]
        lines += _segmented_group_markdown(group, sel)
    return lines


def _segmented_group_markdown(group: str, rows: list[dict[str, Any]]) -> list[str]:
    lines = [
        "",
        f"## {group} (`floorbot rooms segment`)",
        "",
        "Impurity x100; precision and recall of the ipa_room_segmentation measures on the nodes, "
        "pooled (size-weighted: pooled precision = purity) and per segment / per room "
        "(unweighted means).",
        "",
        "| map | classifier | nodes | rooms (truth / requested) | impurity | P pooled | "
        "R pooled | P per segment | R per room |",
        "|---|---|---:|---|---:|---:|---:|---:|---:|",
    ]
    for row in rows:
        lines.append(
            f"| {row['map']} | {row['classifier']} | {row['nodes']} | {row['rooms_truth']} / "
            f"{row['rooms_requested']} ({row['rooms_from']}) | {100 * row['impurity']:.2f} | "
            f"{row['precision_pooled']:.3f} | {row['recall_pooled']:.3f} | "
            f"{row['precision_per_segment']:.3f} | {row['recall_per_segment']:.3f} |"
        )
    lines += [
        "",
        "| classifier | maps | mean impurity | median impurity | P pooled | R pooled | "
        "P per segment | R per room |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for clf, rooms_from in dict.fromkeys((row["classifier"], row["rooms_from"]) for row in rows):
        sel = [row for row in rows if (row["classifier"], row["rooms_from"]) == (clf, rooms_from)]
        imp = np.array([row["impurity"] for row in sel])
        means = [float(np.mean([row[k] for row in sel])) for k in _SCORE_KEYS[1:]]
        lines.append(
            f"| {clf}, m from {rooms_from} | {len(sel)} | {100 * imp.mean():.2f} | "
            f"{100 * np.median(imp):.2f} | " + " | ".join(f"{m:.3f}" for m in means) + " |"
        )
    return lines


def write_report(r: Report, out_dir: str | Path) -> Path:
    """Write ``tables.md`` and ``tables.json`` into ``out_dir``; returns the Markdown path."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(out / "tables.md", report_markdown(r))
    atomic_write_json(out / "tables.json", r.__dict__)
    return out / "tables.md"
