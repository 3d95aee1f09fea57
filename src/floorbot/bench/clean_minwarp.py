"""``floorbot bench clean_minwarp``: a min-warping cleaning run and where its wall time goes.

The issue's target: a min-warping run of Sim3 in at most 15 minutes of wall time, reported as
the split render / unfold / min-warping / filter. The dissertation's robot computed "about six
estimates per second while extending the map" on one Atom core (Section 3.2.4.2); the
simulator must in addition render every camera frame the robot reads.

``floorbot bench clean_minwarp [--world W] [--seed S] [--max-minutes M] [--tilt-correction]
[--project] [--out DIR]`` runs ``floorbot clean W --vision minwarping`` (``repeats`` runs with
seeds ``S, S + 1, ...``; default one: a whole run takes minutes) and prints, per run, the
wall-time split of the loop beside the target, with the counts behind each part (frames
rendered, images unfolded, pair estimates, estimates per simulated second) and the process's
CPU time (on a shared machine CPU / wall < 1 shows how much other processes took). A run cut by
``--max-minutes`` reports the coverage so far; with ``--project`` an oracle run of the same
world and seed gives the length of a whole run, and the wall time is projected to it at the
measured wall time per simulated second. Each run's outputs go to ``DIR/<world>/seed<k>``.
"""

from __future__ import annotations

import argparse
import time
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from floorbot.experiments.cleaning import CleanConfig, clean
from floorbot.world.resolve import resolve_world

#: The issue's target for a whole min-warping run of Sim3 (wall minutes, one core).
TARGET_WALL_MIN = 15.0

#: The parts of the split, in the order printed: (summary key, label, count key).
PARTS = (
    ("render", "render (simulator camera)", "frames_rendered"),
    ("unfold", "unfold + min-warping preprocessing", "images_prepared"),
    ("minwarping", "min-warping estimates", "estimates"),
    ("filter", "particle filter (predict + correct)", None),
)


def split_table(summary: dict[str, Any], cpu_s: float | None = None) -> str:
    """The wall-time split of one min-warping run's ``summary.json`` as a Markdown table."""
    vt = summary["vision_timing"]
    wall = float(summary["wall_time_s"])
    sim_s = float(summary["sim_time_s"])
    cycles = max(1, round(sim_s * 10.0))
    lines = [
        f"{summary['world']} seed {summary['seed']} (minwarping"
        f"{', tilt-corrected' if summary.get('tilt_correction') else ''}): "
        f"{sim_s / 60.0:.1f} sim min, {cycles} cycles, coverage {100 * summary['coverage']:.1f} %, "
        f"failure {summary['failure']['reason'] if summary['failure'] else 'none'}",
        "",
        "| part | wall s | share | ms per cycle | count | ms each |",
        "|---|---|---|---|---|---|",
    ]
    accounted = 0.0
    for key, label, count_key in PARTS:
        s = float(vt[key])
        accounted += s
        n = int(vt[count_key]) if count_key else cycles
        lines.append(
            f"| {label} | {s:.1f} | {100 * s / wall:.0f} % | {1e3 * s / cycles:.2f} | {n} "
            f"| {1e3 * s / max(n, 1):.2f} |"
        )
    rest = wall - accounted
    lines.append(
        f"| rest of the loop (simulator, obstacle map, automatons, nodes) | {rest:.1f} "
        f"| {100 * rest / wall:.0f} % | {1e3 * rest / cycles:.2f} | {cycles} | - |"
    )
    lines.append(f"| **total** | **{wall:.1f}** | 100 % | {1e3 * wall / cycles:.2f} | | |")
    lines.append("")
    cpu = f", process CPU {cpu_s:.0f} s (CPU / wall {cpu_s / wall:.2f})" if cpu_s else ""
    lines.append(
        f"wall {wall / 60.0:.1f} min for {sim_s / 60.0:.1f} sim min (target for a whole Sim3 run: "
        f"<= {TARGET_WALL_MIN:.0f} min){cpu}; {vt['estimates_per_sim_s']:.2f} estimates per "
        f"simulated second (the dissertation's robot: about 6)"
    )
    return "\n".join(lines)


def _run(world: str, seed: int, out: Path, max_minutes: float, tilt: bool) -> tuple[dict, float]:
    cfg = CleanConfig(seed=seed, vision="minwarping", tilt_correction=tilt, max_minutes=max_minutes)
    c0 = time.process_time()
    summary = clean(resolve_world(world, seed=seed), out, cfg)
    return summary, time.process_time() - c0


def main(repeats: int | None = None, argv: Sequence[str] | None = None) -> None:
    """Run ``repeats`` min-warping runs (default 1) and print each run's wall-time split."""
    p = argparse.ArgumentParser(prog="floorbot bench clean_minwarp")
    p.add_argument("--world", default="sim3")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-minutes", type=float, default=240.0, help="simulated minutes")
    p.add_argument("--tilt-correction", action="store_true")
    p.add_argument("--project", action="store_true", help="project a cut run (oracle length)")
    p.add_argument("--out", default="out/bench-clean-minwarp")
    args = p.parse_args(list(argv or []))
    n = 1 if repeats is None else repeats
    walls = []
    for k in range(n):
        seed = args.seed + k
        out = Path(args.out) / Path(args.world).stem / f"seed{seed}"
        summary, cpu = _run(args.world, seed, out, args.max_minutes, args.tilt_correction)
        print(split_table(summary, cpu))
        walls.append(float(summary["wall_time_s"]))
        if args.project and summary["failure"] and summary["failure"]["reason"] == "time_limit":
            oracle = clean(
                resolve_world(args.world, seed=seed),
                out / "oracle",
                CleanConfig(seed=seed, vision="oracle"),
            )
            rate = float(summary["wall_time_s"]) / float(summary["sim_time_s"])
            whole = rate * float(oracle["sim_time_s"])
            print(
                f"projected whole run: {oracle['sim_time_s'] / 60.0:.1f} sim min (the oracle "
                f"run's length) x {rate:.2f} wall s per sim s = {whole / 60.0:.1f} min wall "
                f"(target <= {TARGET_WALL_MIN:.0f} min)"
            )
        print()
    walls.sort()
    print(f"median wall over {n} run(s): {walls[len(walls) // 2] / 60.0:.1f} min")


if __name__ == "__main__":
    import sys

    main(argv=sys.argv[1:])
