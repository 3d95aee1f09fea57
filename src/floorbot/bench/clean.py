"""``floorbot bench clean``: cleaning runs over many worlds and seeds (Section 2.6, Table 5.8).

``floorbot bench clean [--worlds W ...] [--seeds N] [--workers N] [--scheduler ADDRESS]
[--max-minutes M] [--out DIR]`` runs ``floorbot clean`` (oracle mode) for every world and seed
``0 .. N-1``, each into ``DIR/<world>/seed<k>``, in joblib worker processes, or on an existing
dask.distributed cluster with ``--scheduler``. A run that raises is recorded as a failure with
its traceback (``DIR/<world>/seed<k>/traceback.txt``) and never takes the sweep down. It prints,
per world, the distributions of coverage, path length over the ideal bound, simulated time and
failures, and the mean node count beside the dissertation's Table 5.8; ``DIR/sweep.json`` holds
every run's summary. ``--results-page PAGE`` also writes the results page (``docs/results/
clean.md``): the table, one row per run, and each world's first run's lanes and coverage
plots.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

from floorbot.atomic import atomic_write_bytes, atomic_write_json
from floorbot.experiments.cleaning import TABLE_5_8_NODES
from floorbot.experiments.results_page import write_results_page
from floorbot.experiments.sweep import run_jobs

#: The dissertation's simulated apartments (Table 5.8).
DEFAULT_WORLDS = ("sim1", "sim2", "sim3", "sim4", "sim5")


def sweep(
    worlds: Sequence[str],
    seeds: int,
    out_dir: str | os.PathLike[str],
    workers: int = 1,
    scheduler: str | None = None,
    max_minutes: float = 240.0,
) -> list[dict[str, Any]]:
    """Run every world × seed; returns the summaries in job order and writes ``sweep.json``."""
    out = Path(out_dir)
    jobs = [(w, s, str(out / Path(w).stem / f"seed{s}")) for w in worlds for s in range(seeds)]
    results = run_jobs(jobs, workers, scheduler, max_minutes)
    atomic_write_json(out / "sweep.json", results)
    return results


def table(results: Sequence[dict[str, Any]]) -> str:
    """Per world: coverage, path ratio, simulated time, failures, nodes beside Table 5.8."""
    lines = [
        "| world | runs | coverage median (min) | path/ideal median (max) | sim min median "
        "| home reached | failures | nodes mean | Table 5.8 nodes |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    by_world: dict[str, list[dict[str, Any]]] = {}
    for r in results:
        by_world.setdefault(str(r["world"]), []).append(r)
    for world, rs in by_world.items():
        ok = [r for r in rs if not r.get("crashed")]
        fails = [r["failure"]["reason"] for r in rs if r.get("failure")]
        ref = TABLE_5_8_NODES.get(world)
        if ok:
            cov = np.array([r["coverage"] for r in ok])
            ratio = np.array([r["path_ratio"] for r in ok])
            sim = np.array([r["sim_time_s"] for r in ok]) / 60.0
            home = sum(bool(r["returned_home"]) and r["home_error_m"] <= 0.10 for r in ok)
            nodes = float(np.mean([r["nodes"] for r in ok]))
            lines.append(
                f"| {world} | {len(rs)} | {100 * np.median(cov):.1f} % ({100 * cov.min():.1f}) "
                f"| {np.median(ratio):.2f} ({ratio.max():.2f}) | {np.median(sim):.1f} "
                f"| {home}/{len(rs)} | {', '.join(fails) or 'none'} | {nodes:.0f} "
                f"| {ref if ref is not None else '-'} |"
            )
        else:
            lines.append(
                f"| {world} | {len(rs)} | - | - | - | 0/{len(rs)} | {', '.join(fails)} | - "
                f"| {ref if ref is not None else '-'} |"
            )
    return "\n".join(lines)


def path_split(summary: dict[str, Any]) -> str:
    """The path in units of the ideal path: part lanes / travel to them / the edge pass (its
    lanes and its travel) / the way home, from ``path_by_activity_m``; ``-`` without it."""
    act = summary.get("path_by_activity_m")
    ideal = summary.get("ideal_path_length_m") or 0.0
    if not act or ideal <= 0.0:
        return "-"
    edge = sum(v for k, v in act.items() if "edge" in k)
    lanes = act.get("lane", 0.0)
    home = act.get("home", 0.0)
    travel = sum(act.values()) - edge - lanes - home
    return " / ".join(f"{v / ideal:.2f}" for v in (lanes, travel, edge, home))


def run_rows(results: Sequence[dict[str, Any]]) -> str:
    """One row per run: coverage, path (and where it goes), times, lanes, collisions, home and
    pose errors."""
    lines = [
        "| world | seed | coverage | path/ideal | lanes / travel / edge pass / home | sim min "
        "| wall s | nodes | lanes (edge) "
        "| collisions | home error cm | pose error median/p95 cm | failure "
        "| ceiling at 2 / 4 cm clearance |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in results:
        if r.get("crashed"):
            lines.append(
                f"| {r['world']} | {r['seed']} | - | - | - | - | - | - | - | - | - | - "
                f"| crash: {r['failure']['detail']} | - |"
            )
            continue
        pe = r["pose_error_m"]
        fail = r["failure"]["reason"] if r.get("failure") else "none"
        ceil = r.get("coverage_ceiling")
        ceiling = (
            f"{100 * ceil['clearance_2cm']:.1f} / {100 * ceil['clearance_4cm']:.1f} %"
            if ceil
            else "-"
        )
        lines.append(
            f"| {r['world']} | {r['seed']} | {100 * r['coverage']:.1f} % | {r['path_ratio']:.2f} "
            f"| {path_split(r)} | {r['sim_time_s'] / 60:.1f} | {r['wall_time_s']:.0f} "
            f"| {r['nodes']} "
            f"| {r['lanes']} ({r.get('edge_lanes', 0)}) | {r['collisions']} "
            f"| {100 * r['home_error_m']:.1f} | {100 * pe['median']:.1f} / {100 * pe['p95']:.1f} "
            f"| {fail} | {ceiling} |"
        )
    return "\n".join(lines)


#: Worlds whose plots a results page shows at most (the lowest-coverage ones and the two best).
MAX_PAGE_WORLDS = 8


def write_page(
    page: str | os.PathLike[str],
    results: Sequence[dict[str, Any]],
    out_dir: str | os.PathLike[str],
    wall_s: float,
    argv: Sequence[str] | None = None,
) -> Path:
    """The results page of a sweep: the table, the runs, and the lanes and coverage plots of
    each world's first run (copied under ``<world>-seed<k>-`` names; every run's plots stay in
    its output directory); with more than :data:`MAX_PAGE_WORLDS` worlds, those of the
    lowest-coverage runs and of the two best."""
    out = Path(out_dir)
    figures: list[Path] = []
    firsts: dict[str, dict[str, Any]] = {}
    for r in results:
        firsts.setdefault(str(r["world"]), r)
    chosen = list(firsts.values())
    if len(chosen) > MAX_PAGE_WORLDS:
        # many worlds: the plots of the lowest-coverage runs and of the two best
        ok = sorted((r for r in chosen if not r.get("crashed")), key=lambda r: r["coverage"])
        chosen = ok[: MAX_PAGE_WORLDS - 2] + ok[-2:]
    for r in chosen:
        run = out / Path(str(r.get("spec", r["world"]))).stem / f"seed{r['seed']}"
        for name in ("lanes.png", "coverage.png"):
            src = run / name
            if src.exists():
                dst = out / "figures" / f"{r['world']}-seed{r['seed']}-{name}"
                atomic_write_bytes(dst, src.read_bytes())
                figures.append(dst)
    report = (
        "Oracle-mode cleaning runs (`floorbot clean`), each world × seed; coverage is the "
        "covered share of the reachable floor (simulator ground truth), the ideal path is the "
        "reachable area / 0.30 m. Table 5.8 gives the dissertation's mean node counts. Per "
        "run, the path is split (in units of the ideal path) into the part lanes, the travel "
        "to their starts (failed approaches included), the edge pass (its lanes and the travel "
        "to them) and the way home (`summary.json`'s `path_by_activity_m`).\n\n"
        f"{table(results)}\n\n## Runs\n\n{run_rows(results)}\n\n"
        f"{len(results)} runs in {wall_s:.0f} s wall.\n"
    )
    return write_results_page(page, "Cleaning runs (oracle)", report, figures, argv)


def main(repeats: int | None = None, argv: Sequence[str] | None = None) -> None:
    """Run the sweep (``repeats`` is the number of seeds when given) and print the table."""
    p = argparse.ArgumentParser(prog="floorbot bench clean")
    p.add_argument("--worlds", nargs="+", default=list(DEFAULT_WORLDS))
    p.add_argument("--seeds", type=int, default=3)
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--scheduler", default=None, help="dask.distributed scheduler address")
    p.add_argument("--max-minutes", type=float, default=240.0)
    p.add_argument("--out", default="out/bench-clean")
    p.add_argument("--results-page", default=None, help="write this results page (Markdown)")
    args = p.parse_args(list(argv or []))
    seeds = repeats if repeats is not None else args.seeds
    t0 = time.perf_counter()
    results = sweep(args.worlds, seeds, args.out, args.workers, args.scheduler, args.max_minutes)
    wall = time.perf_counter() - t0
    print(table(results))
    print(f"{len(results)} runs in {wall:.0f} s wall; summaries in {args.out}")
    if args.results_page:
        cmd = ["bench", "clean", *(argv or [])]
        page = write_page(args.results_page, results, args.out, wall, cmd)
        print(f"results page: {page}")


if __name__ == "__main__":
    import sys

    main(argv=sys.argv[1:])
