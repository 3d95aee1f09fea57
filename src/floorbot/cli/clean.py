"""``floorbot clean``: a cleaning run of the robot in a simulated world.

``floorbot clean WORLD [--seed N] [--vision oracle|minwarping] [--tilt-correction]
[--images none|nodes] [--workers N] [--max-minutes M] [--no-edge-lanes] [--no-beam-clearing]
[--start X,Y,HEADING_DEG] --out DIR`` cleans
``WORLD`` (anything ``floorbot world show`` accepts) from its home pose (or ``--start``, in
world metres and degrees; Section 5.3.4's maps from a different start) with the robot of
``floorbot.control`` and writes into ``DIR`` the map file, ``node_truth.csv`` (evaluation only),
``summary.json``, ``lanes.png`` (Figures 2.26/2.27), ``nodes_vs_distance.png`` (Figure 2.31) and
``coverage.png``. A progress bar shows the simulated time, the nodes and the coverage so far.
``--images nodes`` then renders every node's missing images from its true pose into the map file
(Section 5.3.1) in ``--workers`` processes (default: all cores). ``--no-edge-lanes`` leaves out
the edge lanes after the part-lane plan, ``--no-beam-clearing`` keeps every laser point the
beams later pass through (each the dissertation's behaviour).
"""

from __future__ import annotations

import argparse
import math
import sys

from tqdm import tqdm

from floorbot.control.loop import Robot
from floorbot.errors import InputError
from floorbot.experiments.cleaning import IMAGE_MODES, VISION_MODES, CleanConfig, clean
from floorbot.progress import shows_progress
from floorbot.sim.simulator import Simulator
from floorbot.world.resolve import resolve_world


def parse_start(text: str | None) -> tuple[float, float, float] | None:
    """``X,Y,HEADING_DEG`` (metres, degrees) as (x, y, heading rad), or None."""
    if text is None:
        return None
    parts = text.split(",")
    try:
        x, y, deg = (float(v) for v in parts)
    except ValueError:
        raise InputError(
            "--start", f"must be X,Y,HEADING_DEG (three numbers), got {text!r}"
        ) from None
    if not all(math.isfinite(v) for v in (x, y, deg)):
        raise InputError("--start", f"must be finite numbers, got {text!r}")
    return (x, y, math.radians(deg))


def _clean(args: argparse.Namespace) -> int:
    if not (math.isfinite(args.max_minutes) and args.max_minutes > 0):
        raise InputError("--max-minutes", f"must be a positive number, got {args.max_minutes}")
    config = CleanConfig(
        seed=args.seed,
        vision=args.vision,
        tilt_correction=args.tilt_correction,
        images=args.images,
        image_workers=args.workers,
        max_minutes=args.max_minutes,
        edge_lanes=not args.no_edge_lanes,
        beam_clearing=not args.no_beam_clearing,
        start=parse_start(args.start),
    )
    world = resolve_world(args.world, seed=args.seed)
    total_s = 60.0 * args.max_minutes
    shown = shows_progress(not args.quiet)
    with tqdm(
        total=round(total_s), unit="sim s", desc=world.name, file=sys.stderr, disable=not shown
    ) as bar:

        def progress(robot: Robot, sim: Simulator) -> None:
            t = robot.cycle * sim.params.cycle_s
            bar.update(max(0, round(t) - bar.n))
            bar.set_postfix(
                nodes=robot.topo.n_nodes,
                coverage=f"{100 * sim.truth.coverage().coverage:.1f}%",
                refresh=False,
            )

        s = clean(world, args.out, config, progress=progress, progress_images=shown)
    fail = s["failure"]["reason"] if s["failure"] else "none"
    print(
        f"{args.out}: {s['world']} seed {s['seed']} ({s['vision']}): coverage "
        f"{100 * s['coverage']:.1f} % of {s['reachable_m2']:.1f} m², "
        f"path {s['path_length_m']:.1f} m "
        f"({s['path_ratio']}x ideal), {s['nodes']} nodes, {s['lanes']} lanes, home error "
        f"{100 * s['home_error_m']:.1f} cm, {s['sim_time_s'] / 60:.1f} sim min in "
        f"{s['wall_time_s']:.0f} s, failure {fail}"
    )
    img = s.get("node_images")
    if img:
        median = img["render_median_s"]
        per = "" if median is None else f", median {1e3 * median:.0f} ms per image"
        print(f"{args.out}: {img['nodes']} node images rendered in {img['wall_s']:.0f} s{per}")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Add ``clean``."""
    p = sub.add_parser("clean", help="clean a simulated world with the robot (Chapter 2)")
    p.add_argument(
        "world", metavar="WORLD", help="built-in name, world .yaml, R2V .txt or ipa .png"
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the run (default 0)")
    p.add_argument("--vision", choices=VISION_MODES, default="oracle", help="relative-pose source")
    p.add_argument(
        "--tilt-correction", action="store_true", help="tilt-corrected min-warping (Chapter 4)"
    )
    # validated by CleanConfig (one-line error) rather than argparse's usage message
    p.add_argument(
        "--images",
        default="none",
        metavar="{" + ",".join(IMAGE_MODES) + "}",
        help="nodes: render each node's images from its true pose after the run (default none)",
    )
    p.add_argument(
        "--workers",
        type=int,
        default=None,
        help="processes rendering the node images (default: all cores)",
    )
    p.add_argument(
        "--no-edge-lanes",
        action="store_true",
        help="no edge lanes after the part-lane plan (the dissertation's behaviour)",
    )
    p.add_argument(
        "--no-beam-clearing",
        action="store_true",
        help="keep the laser points later beams pass through (the dissertation's obstacle map)",
    )
    p.add_argument(
        "--max-minutes", type=float, default=240.0, help="simulated-time limit (default 240)"
    )
    p.add_argument(
        "--start",
        default=None,
        metavar="X,Y,HEADING_DEG",
        help="start and home pose in the world frame (m, m, deg) instead of the world's home",
    )
    p.add_argument("--out", required=True, help="output directory")
    p.add_argument(
        "--quiet", action="store_true", help="no progress bar (stderr, shown on a terminal)"
    )
    p.set_defaults(func=_clean)
