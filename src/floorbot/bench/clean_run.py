"""``floorbot bench clean_run``: the wall time of one oracle cleaning run and where it goes.

``floorbot bench clean_run [--repeats N] [--world W] [--seed K] [--max-minutes M]`` runs
:func:`floorbot.experiments.cleaning.run_clean` (oracle relative poses, no images, no output
files) ``N`` times (default 1: a whole Sim1 run takes minutes, and the same seed repeats the
same run, so more repeats only average the machine's noise) and prints the medians of the run's
wall time, its CPU time and its split beside the issue's target (an oracle run of Sim1,
125 m², in at most 120 s wall on one core):

* simulator: the body's step (``SimRobotIO.step``: motion, lasers, contacts, coverage);
* localization: odometry prediction, the oracle's relative poses and the particle filter's
  correction;
* planning: the lane planner and the path planner (called by the automatons);
* obstacle checks: the automatons' swept-area checks on the obstacle map (clustering included);
* automatons, other: the rest of the automatons' ticks (steering, VFH+, lane bookkeeping);
* obstacle map, nodes: adding the cycle's laser points; node creation.

The machine's load average is printed before and after: on a shared machine the wall time is
partly time spent waiting for a core, the CPU time is not.
"""

from __future__ import annotations

import argparse
import os
import time
from collections.abc import Sequence

import numpy as np

from floorbot.experiments.cleaning import CleanConfig, CleanResult, run_clean
from floorbot.world.resolve import resolve_world

#: The issue's target for an oracle run of Sim1 with images off (s, wall, one core).
SIM1_TARGET_S = 120.0

#: The rows of the split, in print order.
SPLIT_ROWS = (
    "simulator",
    "localization",
    "planning",
    "obstacle checks",
    "automatons, other",
    "obstacle map",
    "nodes",
)


def split(result: CleanResult) -> dict[str, float]:
    """The run's wall time (s) by the parts of :data:`SPLIT_ROWS`, from the robot's timers.

    Planning and the obstacle checks run inside the automatons' ticks and are taken out of
    "automatons, other".
    """
    t = result.summary()["timing_s"]
    planning = t.get("lane_planning", 0.0) + t.get("path_planning", 0.0)
    checks = t["obstacle_checks"]
    return {
        "simulator": t["body"],
        "localization": t["localization"],
        "planning": planning,
        "obstacle checks": checks,
        "automatons, other": max(0.0, t["automatons"] - planning - checks),
        "obstacle map": t["obstacle_map"],
        "nodes": t["nodes"],
    }


def _load() -> str:
    return " ".join(f"{x:.2f}" for x in os.getloadavg())


def main(repeats: int | None = None, argv: Sequence[str] | None = None) -> None:
    """Run the cleaning run ``repeats`` times (default 1) and print the medians."""
    p = argparse.ArgumentParser(prog="floorbot bench clean_run")
    p.add_argument("--world", default="sim1", help="world to clean (default sim1)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--max-minutes", type=float, default=240.0, help="simulated-time limit")
    args = p.parse_args(list(argv or []))
    n = 1 if repeats is None else repeats
    world = resolve_world(args.world, seed=args.seed)
    config = CleanConfig(seed=args.seed, max_minutes=args.max_minutes)
    print(f"load average before: {_load()}")
    walls, cpus, splits = [], [], []
    last: CleanResult | None = None
    for _ in range(n):
        c0 = time.process_time()
        last = run_clean(world, config)
        cpus.append(time.process_time() - c0)
        walls.append(last.wall_time_s)
        splits.append(split(last))
    assert last is not None
    print(f"load average after: {_load()}")
    s = last.summary()
    target = SIM1_TARGET_S if world.name == "sim1" else None
    wall = float(np.median(walls))
    print(
        f"## Oracle cleaning run: {world.name} seed {args.seed}, images off, {n} repeat(s)\n\n"
        f"{s['sim_time_s']:.0f} simulated s ({round(s['sim_time_s'] / 0.1)} cycles), "
        f"{s['nodes']} nodes, coverage {100 * s['coverage']:.1f} %\n"
    )
    print("| part | median wall s | share |")
    print("|---|---:|---:|")
    for row in SPLIT_ROWS:
        v = float(np.median([sp[row] for sp in splits]))
        print(f"| {row} | {v:.1f} | {100 * v / wall:.0f} % |")
    ref = f"{target:.0f}" if target is not None else "-"
    ratio = f"{wall / target:.2f}" if target is not None else "-"
    print(
        f"| **run (wall)** | **{wall:.1f}** | target {ref} s (ours / target {ratio}) |\n"
        f"| run (CPU) | {float(np.median(cpus)):.1f} | |"
    )


if __name__ == "__main__":
    import sys

    main(argv=sys.argv[1:])
