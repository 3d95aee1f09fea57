"""``floorbot rooms``: room segmentation of the robot's maps (Chapter 5).

* ``floorbot rooms maps --out DIR [--set all|table58|unseen|section534] [--only NAME...]
  [--workers N] [--scheduler ADDRESS] [--redo]`` — the cleaning runs with node images that the
  experiments use: Table 5.8's 31 maps in 8 environments, ten unseen R2V apartments and Section
  5.3.4's ten (Sim1–Sim5 from another start, five of Sim6), each into ``DIR/<name>`` (finished
  ones kept, so a killed sweep resumes);
* ``floorbot rooms experiment --maps DIR --out DIR [--jobs N] [--results-page PAGE]`` — the
  whole evaluation on the maps of ``rooms maps``: the dataset of Table 5.8's 31 maps, the
  default model trained on it, the ten unseen apartments segmented three ways (uniform, the
  model with the ground truth's room count, the model with its m̃₁ estimate), Section 5.3.4's
  maps (uniform, and the new starts by a model trained without their environment, Sim6's by
  the default model) and ``rooms eval`` over all of it (``docs/results/rooms.md``);
* ``floorbot rooms features MAP [--world WORLD]`` — per-feature ROC AUC and Youden's J over all
  edges of a map (ground truth from ``node_truth.csv`` beside it), beside Table 5.3;
* ``floorbot rooms dataset --maps DIR... --out FILE`` — the feature table of many maps (cached:
  rerunning with the same maps and parameters reuses the file);
* ``floorbot rooms train --dataset FILE --out MODEL [--features SET] [--exclude-env NAME...]``
  — train the border classifier (and the node-count room estimate) on a dataset, optionally
  without the maps of some environments, write a model file;
* ``floorbot rooms search --dataset FILE --grid GRID [--features SET] [--jobs N]
  [--scheduler ADDRESS]`` — the leave-one-environment-out parameter search (Tables 5.4-5.6,
  5.9/5.10) ranked by mean held-out impurity, with the uniform baseline beside it;
* ``floorbot rooms eval --dataset FILE --out DIR [--grid GRID] [--segmented DIR...]
  [--segmented-group HEADING DIR...]... [--figures DIR...] [--results-page PAGE]`` — Tables 5.1,
  5.3, 5.7 and 5.10 on the dataset beside the dissertation's, the held-out impurity per map,
  the normalised cut's sensitivity to classifier errors, and tables of ``rooms segment``
  outputs (one per group) (``tables.md``, ``tables.json``; with ``--results-page`` also the
  results page, e.g. ``docs/results/rooms.md``, showing the ``--figures`` directories' plots);
* ``floorbot rooms segment MAP [--rooms M | --rooms-from-truth] [--model FILE | --uniform]
  [--world WORLD] --out DIR``
  — segment one map with a model file, the shipped default model, or the uniform baseline;
  writes ``node_rooms.csv``, ``rooms.png`` and ``summary.json`` (rooms found and, with ground
  truth, impurity, precision and recall).

MAP is a map file or a cleaning run's directory holding ``map.sqlite``.
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import numpy as np

from floorbot.atomic import atomic_write_bytes, atomic_write_json, atomic_write_text
from floorbot.cli.db import add_results_page
from floorbot.errors import InputError
from floorbot.experiments.results_page import write_results_page
from floorbot.experiments.rooms_eval import (
    TRUTH_FILE,
    RoomTruthParams,
    build_dataset,
    feature_rocs,
    labelled_map,
    load_dataset,
    map_path,
    plot_segmentation,
    read_node_truth,
    truth_rooms,
    world_of,
)
from floorbot.experiments.rooms_maps import (
    MAP_SETS,
    SIM6_MAPS,
    START_MAPS,
    TABLE_5_8_MAPS,
    UNSEEN_MAPS,
    make_room_maps,
)
from floorbot.experiments.rooms_report import build_report, report_markdown, write_report
from floorbot.experiments.rooms_search import (
    GRIDS,
    SearchRun,
    evaluate,
    plot_search,
    search,
    search_report_markdown,
)
from floorbot.mapping import load_map
from floorbot.rooms import (
    DEFAULT_MODEL_PATH,
    EDGE_WEIGHTINGS,
    FEATURE_NAMES,
    FEATURE_SETS,
    BorderClassifier,
    NodeCountRoomCount,
    RoomModel,
    compute_edge_features,
    load_default_model,
    load_model,
    save_model,
    segment_features,
    segmentation_scores,
)


def _fmt(x: float) -> str:
    return "   n/a" if not np.isfinite(x) else f"{x:6.3f}"


def _features(args: argparse.Namespace) -> int:
    lm = labelled_map(
        args.map, args.world, truth=args.truth, truth_params=RoomTruthParams(args.min_room_area)
    )
    rocs = feature_rocs(lm.features, lm.border)
    g = lm.features.graph
    print(
        f"{lm.name}: {g.n_nodes} nodes, {g.n_edges} edges after Algorithm 1, "
        f"{int(lm.border.sum())} room-border edges, {lm.n_rooms} rooms "
        f"({lm.n_polygon_rooms} room polygons; {lm.environment})"
    )
    print(f"{'feature':<14} {'edges':>6} {'border':>6} {'AUC':>6} {'J':>6}   Table 5.3 AUC / J")
    for r in rocs:
        note = (
            f"  (unavailable: {lm.features.unavailable[r.feature]})"
            if (r.feature in lm.features.unavailable)
            else ""
        )
        print(
            f"{r.feature:<14} {r.n_edges:>6} {r.n_border:>6} {_fmt(r.auc)} {_fmt(r.youden_j)}"
            f"   {r.table_5_3_auc:.2f} / {r.table_5_3_j:.2f}{note}"
        )
    return 0


def _maps(args: argparse.Namespace) -> int:
    maps = MAP_SETS[args.set]
    if args.only:
        known = {m.name for m in maps}
        unknown = [n for n in args.only if n not in known]
        if unknown:
            raise InputError("--only", f"no map {unknown[0]!r} in the set {args.set!r}")
        maps = tuple(m for m in maps if m.name in set(args.only))
    records = make_room_maps(args.out, maps, args.workers, args.scheduler, redo=args.redo)
    print("| map | world | seed | nodes | coverage | failure | |")
    print("|---|---|---|---:|---:|---|---|")
    for m, r in zip(maps, records, strict=True):
        failure = r["failure"]["reason"] if r["failure"] else "none"
        cov = "-" if r["coverage"] is None else f"{100 * r['coverage']:.1f} %"
        state = "made" if r["made"] else "kept"
        print(
            f"| {m.name} | {Path(m.world).stem} | {m.seed} | {r['nodes']} | {cov} | {failure} "
            f"| {state} |"
        )
    crashed = [r["name"] for r in records if r["failure"] and r["failure"]["reason"] == "crash"]
    if crashed:
        print(f"crashed (traceback.txt in each directory): {', '.join(crashed)}")
    return 1 if crashed else 0


def _rooms_command(argv: list[str]) -> int:
    """Run one ``floorbot rooms ...`` command line in this process (the experiment's steps)."""
    parser = argparse.ArgumentParser(prog="floorbot")
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(argv)
    return int(args.func(args))


#: The results page's headings of the experiment's segmentations.
UNSEEN_HEADING = "Unseen apartments"
START_HEADING = (
    "Section 5.3.4: Sim1-Sim5 from another start, by classifiers trained without the environment"
)
SIM6_HEADING = "Section 5.3.4: five maps of Sim6, by the default model"


def _experiment(args: argparse.Namespace) -> int:
    maps, out = Path(args.maps), Path(args.out)
    missing = [m.name for m in MAP_SETS["all"] if not (maps / m.name / "map.sqlite").is_file()]
    if missing:
        raise InputError(
            str(maps),
            f"{len(missing)} maps missing (e.g. {missing[0]}); run 'floorbot rooms maps --out "
            f"{maps}' first",
        )
    ds, model, seg = out / "ds-train.npz", out / "default-model.joblib", out / "seg"
    train_maps = [str(maps / m.name) for m in TABLE_5_8_MAPS]
    steps = [
        ["rooms", "dataset", "--maps", *train_maps, "--out", str(ds)],
        ["rooms", "train", "--dataset", str(ds), "--out", str(model)],
    ]
    variants = {
        "uniform": ["--uniform"],
        "default": ["--model", str(model), "--rooms-from-truth"],
        "default-m1": ["--model", str(model)],
    }
    segmented = {v: [seg / f"{m.name}-{v}" for m in UNSEEN_MAPS] for v in variants}
    for m in UNSEEN_MAPS:
        run = maps / m.name
        for v, extra in variants.items():
            world = ["--world", str(run / "world.yaml")]
            steps.append(
                ["rooms", "segment", str(run), *extra, *world, "--out", str(seg / f"{m.name}-{v}")]
            )
    # Section 5.3.4: the new starts, each by a classifier trained without its environment, and
    # Sim6's maps by the default model (trained on all of Table 5.8's maps, none of Sim6)
    section = {"start": [], "sim6": []}
    for group, specs in (("start", START_MAPS), ("sim6", SIM6_MAPS)):
        for m in specs:
            run, world = maps / m.name, ["--world", str(maps / m.name / "world.yaml")]
            m_model = model
            if group == "start":
                m_model = out / "models" / f"default-without-{m.world}.joblib"
                train = ["rooms", "train", "--dataset", str(ds), "--exclude-env", m.world]
                steps.append([*train, "--out", str(m_model)])
            for v, extra in (
                ("uniform", ["--uniform"]),
                ("default", ["--model", str(m_model), "--rooms-from-truth"]),
            ):
                d = seg / f"{m.name}-{v}"
                steps.append(["rooms", "segment", str(run), *extra, *world, "--out", str(d)])
                section[group].append(d)
    for argv in steps:  # the steps are the rooms commands themselves
        rc = _rooms_command(argv)
        if rc != 0:
            return rc
    # figures: the model's segmentations (given m) of the best, the median and the worst unseen
    # apartment by impurity, and the uniform baseline's of the median one
    impurity = {
        d: json.loads((d / "summary.json").read_text(encoding="utf-8"))["scores"]["impurity"]
        for d in segmented["default"]
    }
    ranked = sorted(segmented["default"], key=lambda d: (impurity[d], d.name))
    median = ranked[len(ranked) // 2]
    uniform_median = seg / median.name.replace("-default", "-uniform")
    figures = list(dict.fromkeys([ranked[0], median, ranked[-1], uniform_median]))
    argv = ["rooms", "eval", "--dataset", str(ds), "--out", str(out / "eval")]
    argv += ["--jobs", str(args.jobs)]
    argv += ["--segmented-group", UNSEEN_HEADING, *(str(d) for v in variants for d in segmented[v])]
    argv += ["--segmented-group", START_HEADING, *map(str, section["start"])]
    argv += ["--segmented-group", SIM6_HEADING, *map(str, section["sim6"])]
    argv += ["--figures", *map(str, figures)]
    if args.results_page:
        argv += ["--results-page", args.results_page]
    return _rooms_command(argv)


def _dataset(args: argparse.Namespace) -> int:
    ds, reused = build_dataset(
        list(args.maps),
        args.out,
        world=args.world,
        truth_params=RoomTruthParams(args.min_room_area),
    )
    state = "reused (same maps and parameters)" if reused else "written"
    print(
        f"{args.out}: {len(ds.map_names)} maps, {len(ds.y)} edges, {int(ds.y.sum())} border "
        f"edges, {state}"
    )
    return 0


def _train(args: argparse.Namespace) -> int:
    ds, _ = load_dataset(args.dataset)
    if args.exclude_env:
        ds = ds.without_environments(list(args.exclude_env))
    names = FEATURE_SETS[args.features]
    cols = [FEATURE_NAMES.index(n) for n in names]
    X = ds.X[:, cols]
    ok = np.all(np.isfinite(X), axis=1)
    if not ok.any():
        raise InputError(args.dataset, f"no edge has all features of the set {args.features!r}")
    clf = BorderClassifier(
        C=args.C,
        gamma=args.gamma,
        border_weight=args.border_weight,
        rho=args.rho,
        features=names,
        edge_weighting=args.edge_weighting,
        calibration_folds=args.calibration_folds,
        interior_fraction=args.interior_sample,
        random_state=0,
    ).fit(X[ok], ds.y[ok], groups=ds.edge_map[ok])
    room_count = NodeCountRoomCount().fit(ds.n_nodes, ds.n_rooms) if len(ds.n_nodes) >= 3 else None
    save_model(RoomModel(clf, room_count=room_count, trained_on=tuple(ds.map_names)), args.out)
    print(
        f"{args.out}: trained on {int(ok.sum())} edges of {len(ds.map_names)} maps "
        f"({int(ds.y[ok].sum())} border), features {args.features}"
        + (f", without {', '.join(args.exclude_env)}" if args.exclude_env else "")
    )
    return 0


def _search(args: argparse.Namespace) -> int:
    ds, _ = load_dataset(args.dataset)
    t0 = time.perf_counter()
    results = search(
        ds,
        args.grid,
        args.features,
        n_jobs=args.jobs,
        scheduler=args.scheduler,
        progress=True,
        limit=args.limit,
        sample=args.sample,
        sample_seed=args.sample_seed,
        interior_fraction=args.interior_sample,
    )
    wall = time.perf_counter() - t0
    uniform = evaluate(ds, None)
    subset = how = ""
    if len(results) < len(GRIDS[args.grid]):
        how = f"first {args.limit}" if args.limit else f"sample of seed {args.sample_seed}"
        subset = f" of {len(GRIDS[args.grid])} ({how})"
    print(
        f"{args.grid} grid, {len(results)} combinations{subset}, features {args.features}, "
        f"{ds.n_maps} maps in {len(set(ds.environments))} environments"
        + (
            f", trained on {args.interior_sample:g} of the interior edges"
            if args.interior_sample < 1
            else ""
        )
        + f": {wall:.1f} s wall "
        f"({args.jobs} jobs{', ' + args.scheduler if args.scheduler else ''}), "
        f"{wall / len(results):.1f} s per combination"
    )
    print(f"{'log2 C':>7} {'log2 g':>7} {'w':>4} {'rho':>5} {'mean x100':>10} {'median x100':>12}")
    for r in results[: args.top]:
        print(
            f"{np.log2(r.C):7.1f} {np.log2(r.gamma):7.1f} {r.border_weight:4.0f} {r.rho:5.1f} "
            f"{100 * r.mean:10.2f} {100 * r.median:12.2f}"
        )
    print(f"{'uniform':>26} {100 * uniform.mean:10.2f} {100 * uniform.median:12.2f}")
    print("dissertation (Table 5.10): Default 3.13 / 1.04, uniform 12.91 / 15.46")
    if args.out:
        atomic_write_json(
            args.out,
            {
                "grid": args.grid,
                "grid_size": len(GRIDS[args.grid]),
                "limit": args.limit,
                "sample": args.sample,
                "sample_seed": args.sample_seed,
                "interior_sample": args.interior_sample,
                "features": args.features,
                "wall_seconds": wall,
                "jobs": args.jobs,
                "uniform": {"mean": uniform.mean, "median": uniform.median},
                "results": [
                    {
                        "C": r.C,
                        "gamma": r.gamma,
                        "w": r.border_weight,
                        "rho": r.rho,
                        "mean": r.mean,
                        "median": r.median,
                        "impurities": list(r.impurities),
                    }
                    for r in results
                ],
            },
        )
    if args.results_page:
        run = SearchRun(
            args.grid,
            how,
            args.features,
            args.interior_sample,
            ds.n_maps,
            len(set(ds.environments)),
            wall,
            args.jobs,
        )
        with tempfile.TemporaryDirectory() as tmp:
            figure = Path(tmp) / f"search-{args.grid}.png"
            plot_search(results, figure)
            page = write_results_page(
                args.results_page,
                f"Room segmentation (Chapter 5): `floorbot rooms search --grid {args.grid}`",
                search_report_markdown(run, results, uniform, top=args.top),
                [figure],
            )
        print(f"written: {page}")
    return 0


def _eval(args: argparse.Namespace) -> int:
    ds, _ = load_dataset(args.dataset)
    figures = [Path(d) / "rooms.png" for d in args.figures]
    for f in figures:
        if not f.is_file():
            raise InputError(str(f), "no such plot; run 'floorbot rooms segment' first")
    groups = [(g[0], g[1:]) for g in args.segmented_group]
    for name, dirs in groups:
        if not dirs:
            raise InputError("--segmented-group", f"{name!r}: give the heading, then directories")
    report = build_report(
        ds,
        args.grid,
        n_jobs=args.jobs,
        scheduler=args.scheduler,
        segmented=args.segmented,
        segmented_groups=groups,
    )
    path = write_report(report, args.out)
    print(report_markdown(report))
    print(f"written: {path}")
    if args.results_page:
        # the plots are all called rooms.png: copy each under its directory's name first
        named = []
        for f in figures:
            dst = Path(args.out) / "figures" / f"{f.parent.name}.png"
            atomic_write_bytes(dst, f.read_bytes())
            named.append(dst)
        page = write_results_page(
            args.results_page,
            "Room segmentation (Chapter 5): `floorbot rooms eval`",
            path.read_text(encoding="utf-8"),
            named,
        )
        print(f"written: {page}")
    return 0


def _segment(args: argparse.Namespace) -> int:
    path = map_path(args.map)
    loaded = load_map(path)
    model = None if args.uniform else load_model(args.model) if args.model else load_default_model()
    params = model.feature_params if model else None
    t0 = time.perf_counter()
    features = compute_edge_features(loaded.topo, loaded.obstacles, params)
    t_features = time.perf_counter() - t0
    world = None
    truth = None
    true_poses = None
    if args.world or args.truth:
        world = world_of(loaded, args.world)
        true_poses = read_node_truth(args.truth or path.parent / TRUTH_FILE)
        if len(true_poses) != features.graph.n_nodes:
            raise InputError(
                str(args.truth or path.parent / TRUTH_FILE),
                f"{len(true_poses)} nodes, the map has {features.graph.n_nodes}",
            )
        truth = truth_rooms(
            world, true_poses[:, :2], features.graph.edges, RoomTruthParams(args.min_room_area)
        )
    n_rooms = args.rooms
    rooms_from = "--rooms"
    if args.rooms_from_truth:
        if truth is None:
            raise InputError("--rooms-from-truth", "needs the ground truth: --world or --truth")
        n_rooms = len(np.unique(truth))
        rooms_from = "ground truth"
    elif n_rooms is None:
        if model is not None and model.room_count is not None:
            n_rooms = int(model.room_count.predict([loaded.topo.n_nodes])[0])
            rooms_from = "model estimate"
        elif truth is not None:
            # the operator's count of Table 5.8: the ground truth's rooms the nodes fall into
            n_rooms = len(np.unique(truth))
            rooms_from = "ground truth"
        else:
            raise InputError(
                "--rooms",
                "give the room count (the model has no room-count estimate; with --world the "
                "ground truth's count is used)",
            )
    t0 = time.perf_counter()
    seg = segment_features(
        features, n_rooms, model.classifier if model else None, random_state=args.seed
    )
    t_segment = time.perf_counter() - t0
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    atomic_write_text(
        out / "node_rooms.csv",
        "node,room\n" + "".join(f"{i},{r}\n" for i, r in enumerate(seg.labels.tolist())),
    )
    summary: dict[str, object] = {
        "map": str(path),
        "nodes": features.graph.n_nodes,
        "edges": features.graph.n_edges,
        "rooms": len(np.unique(seg.labels)),
        "rooms_requested": int(n_rooms),
        "rooms_estimated": rooms_from == "model estimate",
        "rooms_from": rooms_from,
        "classifier": "uniform (no classifier)" if model is None else "BorderClassifier",
        "model_file": None
        if model is None
        else str(Path(args.model).resolve() if args.model else DEFAULT_MODEL_PATH),
        "model_params": model.classifier.get_params() if model else None,
        "predicted_border_edges": int(seg.predicted_border.sum()),
        "unclassified_edges": seg.n_unclassified_edges,
        "unavailable_features": features.unavailable,
        "isolated_nodes": seg.isolated_nodes.tolist(),
        "components": seg.n_components,
        "seconds_features": round(t_features, 3),
        "seconds_segmentation": round(t_segment, 3),
    }
    positions = features.graph.positions
    if truth is not None and world is not None and true_poses is not None:
        summary["scores"] = segmentation_scores(seg.labels, truth).as_dict()
        summary["world"] = world.name
        summary["min_room_area_m2"] = args.min_room_area
        positions = true_poses[:, :2]
    plot_segmentation(positions, seg.labels, out / "rooms.png", world, title=path.parent.name)
    atomic_write_json(out / "summary.json", summary)
    scores = summary.get("scores")
    extra = ""
    if isinstance(scores, dict):
        extra = (
            f", impurity {scores['impurity']:.4f}, precision {scores['precision_pooled']:.3f}, "
            f"recall {scores['recall_pooled']:.3f}"
        )
    print(f"{out}: {summary['rooms']} rooms{extra}")
    return 0


def _add_interior_sample(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--interior-sample",
        type=float,
        default=1.0,
        metavar="F",
        help="train on every border edge and this fraction of the interior edges, the border "
        "weight scaled by it (default 1: all edges, the dissertation's training; 0.05 trains "
        "in seconds)",
    )


def _add_min_room_area(parser: argparse.ArgumentParser) -> None:
    default = RoomTruthParams().min_room_area_m2
    parser.add_argument(
        "--min-room-area",
        type=float,
        default=default,
        metavar="M2",
        help=f"ground truth: rooms below this floor area join a neighbour (default {default})",
    )


def register(sub: argparse._SubParsersAction) -> None:
    """Add the ``rooms`` commands (maps, features, dataset, train, search, eval, segment)."""
    p = sub.add_parser("rooms", help="room segmentation of the robot's maps (Chapter 5)")
    rsub = p.add_subparsers(dest="rooms_command", metavar="ROOMS_COMMAND")

    def _help(_args: argparse.Namespace) -> int:
        p.print_help()
        return 1

    p.set_defaults(func=_help)

    mp = rsub.add_parser("maps", help="the cleaning runs (with node images) of the experiments")
    mp.add_argument("--out", required=True, help="directory of the runs (one per map)")
    mp.add_argument("--set", choices=sorted(MAP_SETS), default="all", help="which maps (all)")
    mp.add_argument("--only", nargs="+", metavar="NAME", help="only these maps of the set")
    mp.add_argument("--workers", type=int, default=1, help="joblib processes (default 1)")
    mp.add_argument("--scheduler", help="dask.distributed scheduler address (default: local)")
    mp.add_argument("--redo", action="store_true", help="run finished maps again")
    mp.set_defaults(func=_maps)

    ex = rsub.add_parser("experiment", help="the whole evaluation on the maps of 'rooms maps'")
    ex.add_argument("--maps", required=True, help="directory of 'floorbot rooms maps'")
    ex.add_argument("--out", required=True, help="output directory")
    ex.add_argument("--jobs", type=int, default=1, help="joblib workers of the eval (default 1)")
    add_results_page(ex)
    ex.set_defaults(func=_experiment)

    fe = rsub.add_parser("features", help="per-feature ROC AUC and Youden's J (Table 5.3)")
    fe.add_argument("map", metavar="MAP", help="map file or cleaning-run directory")
    fe.add_argument("--world", help="world of the run (default: the map's metadata)")
    fe.add_argument("--truth", help=f"node truth CSV (default: {TRUTH_FILE} beside the map)")
    _add_min_room_area(fe)
    fe.set_defaults(func=_features)

    ds = rsub.add_parser("dataset", help="the feature table of many maps (cached)")
    ds.add_argument("--maps", nargs="+", required=True, metavar="DIR", help="maps or run dirs")
    ds.add_argument("--out", required=True, help="dataset file (.npz)")
    ds.add_argument("--world", help="world of every map (default: each map's metadata)")
    _add_min_room_area(ds)
    ds.set_defaults(func=_dataset)

    tr = rsub.add_parser("train", help="train the border classifier on a dataset")
    tr.add_argument("--dataset", required=True, help="file from 'floorbot rooms dataset'")
    tr.add_argument("--out", required=True, help="model file to write")
    tr.add_argument("--features", choices=sorted(FEATURE_SETS), default="default")
    tr.add_argument("--C", type=float, default=2.0**-3, help="SVC C (default 2^-3)")
    tr.add_argument("--gamma", type=float, default=2.0**-3, help="RBF gamma (default 2^-3)")
    tr.add_argument("--border-weight", type=float, default=40.0, help="class weight w (40)")
    tr.add_argument("--rho", type=float, default=60.0, help="edge-weight factor rho (60)")
    tr.add_argument(
        "--edge-weighting",
        choices=EDGE_WEIGHTINGS,
        default="binary",
        help="binary: predicted borders' weights / rho (Section 5.2.3); platt: weights times "
        "1 + (1/rho - 1) p_b with Platt's border probability (the Outlook, Section 5.6)",
    )
    tr.add_argument(
        "--calibration-folds",
        type=int,
        default=5,
        help="platt: folds of maps the sigmoid is calibrated on (5; at most the map count)",
    )
    tr.add_argument(
        "--exclude-env",
        action="append",
        default=[],
        metavar="NAME",
        help="leave out the maps of this environment (repeatable; Section 5.3.4)",
    )
    _add_interior_sample(tr)
    tr.set_defaults(func=_train)

    se = rsub.add_parser("search", help="leave-one-environment-out parameter search")
    se.add_argument("--dataset", required=True, help="file from 'floorbot rooms dataset'")
    se.add_argument("--grid", choices=sorted(GRIDS), default="full", help="Table 5.4/5.9 space")
    se.add_argument("--features", choices=sorted(FEATURE_SETS), default="default")
    se.add_argument("--jobs", type=int, default=1, help="joblib workers (default 1)")
    se.add_argument("--scheduler", help="dask.distributed scheduler address (default: local)")
    se.add_argument("--top", type=int, default=8, help="rows to print (default 8)")
    sub_grid = se.add_mutually_exclusive_group()
    sub_grid.add_argument("--limit", type=int, help="run only the grid's first K combinations")
    sub_grid.add_argument("--sample", type=int, help="run K combinations drawn at random")
    se.add_argument("--sample-seed", type=int, default=0, help="seed of --sample (default 0)")
    se.add_argument("--out", help="write all results as JSON")
    _add_interior_sample(se)
    add_results_page(se)
    se.set_defaults(func=_search)

    ev = rsub.add_parser("eval", help="Tables 5.1, 5.3, 5.7, 5.10 beside the dissertation's")
    ev.add_argument("--dataset", required=True, help="file from 'floorbot rooms dataset'")
    ev.add_argument("--out", required=True, help="output directory")
    ev.add_argument(
        "--grid",
        choices=sorted(GRIDS),
        help="search this grid per feature set (default: Table 5.10's parameters of each row)",
    )
    ev.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="joblib workers: the rows, or the --grid search (default 1)",
    )
    ev.add_argument("--scheduler", help="dask.distributed scheduler address for --grid")
    ev.add_argument(
        "--segmented",
        nargs="+",
        default=[],
        metavar="DIR",
        help="'rooms segment' output directories (with ground truth) to tabulate",
    )
    ev.add_argument(
        "--segmented-group",
        nargs="+",
        action="append",
        default=[],
        metavar="HEADING DIR",
        help="a heading, then 'rooms segment' directories: a table of their own (repeatable)",
    )
    ev.add_argument(
        "--figures",
        nargs="+",
        default=[],
        metavar="DIR",
        help="'rooms segment' output directories whose rooms.png the results page shows",
    )
    add_results_page(ev)
    ev.set_defaults(func=_eval)

    sg = rsub.add_parser("segment", help="segment one map into rooms")
    sg.add_argument("map", metavar="MAP", help="map file or cleaning-run directory")
    count = sg.add_mutually_exclusive_group()
    count.add_argument(
        "--rooms",
        type=int,
        help="room count m (default: the model's estimate, else the ground truth's with --world)",
    )
    count.add_argument(
        "--rooms-from-truth",
        action="store_true",
        help="m = the ground truth's room count (the operator's, Table 5.8; needs --world/--truth)",
    )
    which = sg.add_mutually_exclusive_group()
    which.add_argument("--model", help="model file (default: the shipped default model)")
    which.add_argument(
        "--uniform",
        action="store_true",
        help="the uniform baseline of Section 5.3.3 (weights 1 / l, no classifier)",
    )
    sg.add_argument("--world", help="world for ground truth and the plot's walls")
    sg.add_argument("--truth", help=f"node truth CSV (default: {TRUTH_FILE} beside the map)")
    sg.add_argument("--seed", type=int, default=0, help="k-means seed (default 0)")
    sg.add_argument("--out", required=True, help="output directory")
    _add_min_room_area(sg)
    sg.set_defaults(func=_segment)
