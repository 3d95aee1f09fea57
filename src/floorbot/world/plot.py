"""Top-down plots of worlds (floor plans) with matplotlib, composable into other figures.

:func:`plot_world` draws into a given :class:`matplotlib.axes.Axes` (or a new one on a fresh
:class:`matplotlib.figure.Figure` with the Agg canvas), never through ``pyplot``, so no global
figure state leaks and the simulator can draw trajectories on top of the plan. Drawing order
(``zorder``): rooms 0, floor features 1, furniture 2-3, walls 4, openings 5, windows 6, lamps 7,
home 8, so overlays at ``zorder >= 9`` lie above the plan.
"""

from __future__ import annotations

import math
import os
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import FancyArrow, Patch, Rectangle
from matplotlib.patches import Polygon as MplPolygon
from shapely.ops import polylabel

from floorbot.atomic import atomic_savefig
from floorbot.body import RobotGeometry
from floorbot.world.model import World

#: Room colours, cycled in room order.
ROOM_COLORS = (
    "#fde2c8",
    "#d6ecd2",
    "#d4e4f7",
    "#f6d5e5",
    "#e8e0f5",
    "#fff3b0",
    "#d2f0ef",
    "#f2dcd0",
    "#e3efc9",
    "#dcdcdc",
)
_FURNITURE_SOLID = "#8d6e63"
_FURNITURE_RAISED = "#bcaaa4"
_INVISIBLE = "#00acc1"  # laser-invisible materials
_WALL = "#37474f"
_DOOR = "#c62828"
_PASSAGE = "#ef6c00"
_WINDOW = "#64b5f6"


def new_axes(size_in: tuple[float, float] = (10.0, 7.0), dpi: int = 120) -> Axes:
    """A fresh Axes on its own Agg figure (no pyplot)."""
    fig = Figure(figsize=size_in, dpi=dpi)
    FigureCanvasAgg(fig)
    ax: Axes = fig.add_subplot(1, 1, 1)
    return ax


def plot_world(
    world: World,
    ax: Axes | None = None,
    *,
    show_rooms: bool = True,
    show_labels: bool = True,
    show_furniture: bool = True,
    show_lights: bool = True,
    show_home: bool = True,
    show_scale: bool = True,
    show_legend: bool = True,
    robot_height_m: float | None = None,
    title: str | None = None,
) -> Axes:
    """Draw a world's floor plan into ``ax`` and return it.

    Parameters
    ----------
    world : World
        The world to draw.
    ax : Axes, optional
        Target axes; a new Agg figure is created if omitted.
    show_rooms, show_labels : bool
        Fill ground-truth rooms in distinct colours / label them with name and area.
    show_furniture, show_lights, show_home, show_scale, show_legend : bool
        Toggle furniture, lamps and window lights, the home pose arrow, the 1 m scale bar and
        the legend.
    robot_height_m : float, optional
        Furniture parts starting below this height are drawn solid (they block the robot),
        parts above it hatched and transparent (the robot drives underneath). Defaults to
        :class:`~floorbot.body.RobotGeometry`'s height (0.085 m).
    title : str, optional
        Axes title; defaults to the world's name with its passageway contrast and lighting.

    Returns
    -------
    Axes
        ``ax``, with equal aspect and metre axes.
    """
    if ax is None:
        ax = new_axes()
    h_robot = RobotGeometry().height_m if robot_height_m is None else robot_height_m

    if show_rooms:
        for i, room in enumerate(world.rooms):
            ax.add_patch(
                MplPolygon(
                    np.asarray(room.polygon),
                    closed=True,
                    facecolor=ROOM_COLORS[i % len(ROOM_COLORS)],
                    edgecolor="none",
                    zorder=0,
                )
            )
    for feat in world.floor_features:
        hatch = "...." if feat.kind == "carpet" else None
        ax.add_patch(
            MplPolygon(
                np.asarray(feat.polygon),
                closed=True,
                facecolor="#a1887f" if feat.kind == "carpet" else "#ffcc80",
                alpha=0.35 if feat.kind == "carpet" else 0.9,
                hatch=hatch,
                edgecolor="#795548",
                linewidth=0.4,
                zorder=1,
            )
        )

    if show_furniture:
        for furn in world.furniture:
            for part in sorted(furn.parts, key=lambda b: -b.z_min_m):
                corners = part.corners()
                invisible = not part.surface.laser_visible
                if part.z_min_m < h_robot:
                    face = _INVISIBLE if invisible else _FURNITURE_SOLID
                    edge = _INVISIBLE if invisible else "#3e2723"
                    ax.add_patch(
                        MplPolygon(
                            corners,
                            closed=True,
                            facecolor=face,
                            edgecolor=edge,
                            linewidth=0.6 if invisible else 0.4,
                            zorder=3,
                        )
                    )
                else:
                    ax.add_patch(
                        MplPolygon(
                            corners,
                            closed=True,
                            facecolor=_INVISIBLE if invisible else _FURNITURE_RAISED,
                            alpha=0.35,
                            hatch="////",
                            edgecolor="#6d4c41",
                            linewidth=0.5,
                            zorder=2,
                        )
                    )

    for piece in world.wall_pieces:
        if piece.role == "lintel":
            continue
        color = _WALL if piece.role == "wall" else "#78909c"  # sills/heads under windows
        ax.add_patch(
            MplPolygon(
                piece.box.corners(),
                closed=True,
                facecolor=color,
                edgecolor=color,
                linewidth=0.3,
                zorder=4,
            )
        )

    for op in world.openings:
        xs, ys = (op.start[0], op.end[0]), (op.start[1], op.end[1])
        if op.has_lintel:
            ax.add_patch(
                MplPolygon(
                    _segment_box(op.start, op.end, op.thickness_m),
                    closed=True,
                    facecolor="none",
                    edgecolor=_DOOR,
                    linewidth=1.0,
                    zorder=5,
                )
            )
            ax.plot(xs, ys, color=_DOOR, linewidth=1.0, zorder=5)
        else:
            ax.plot(xs, ys, color=_PASSAGE, linewidth=1.6, linestyle=(0, (2, 1.5)), zorder=5)

    for win in world.windows:
        ax.plot(
            (win.start[0], win.end[0]),
            (win.start[1], win.end[1]),
            color=_WINDOW,
            linewidth=3.0,
            solid_capstyle="butt",
            zorder=6,
        )

    if show_lights:
        lamps = [li for li in world.lights if li.kind == "lamp"]
        window_lights = [li for li in world.lights if li.kind == "window"]
        if lamps:
            ax.scatter(
                [li.position[0] for li in lamps],
                [li.position[1] for li in lamps],
                s=[18.0 + 12.0 * li.intensity for li in lamps],
                marker="*",
                color="#fbc02d",
                edgecolors="#5d4037",
                linewidths=0.4,
                zorder=10,
            )
        if window_lights:
            ax.scatter(
                [li.position[0] for li in window_lights],
                [li.position[1] for li in window_lights],
                s=10.0,
                marker="o",
                color="#ffee58",
                edgecolors="#1565c0",
                linewidths=0.4,
                zorder=10,
            )

    if show_rooms and show_labels:
        for room in world.rooms:
            if room.shape.is_empty:
                continue
            anchor = polylabel(room.shape, tolerance=0.05)
            ax.text(
                anchor.x,
                anchor.y,
                f"{room.name}\n{room.shape.area:.1f} m²",
                ha="center",
                va="center",
                fontsize=7,
                color="#263238",
                zorder=9,
                bbox={"boxstyle": "round,pad=0.15", "fc": "white", "ec": "none", "alpha": 0.6},
            )

    if show_home:
        home = world.home
        r = RobotGeometry().radius_m
        ax.add_patch(
            MplPolygon(
                _circle(home.x, home.y, r),
                closed=True,
                facecolor="none",
                edgecolor="#2e7d32",
                linewidth=1.2,
                zorder=8,
            )
        )
        ax.add_patch(
            FancyArrow(
                home.x,
                home.y,
                0.9 * r * math.cos(home.theta),
                0.9 * r * math.sin(home.theta),
                width=0.03,
                head_width=0.12,
                head_length=0.1,
                length_includes_head=True,
                color="#2e7d32",
                zorder=8,
            )
        )

    x0, y0, x1, y1 = world.bounds
    pad = 0.4
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(y0 - pad - (0.5 if show_scale else 0.0), y1 + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if show_scale:
        _scale_bar(ax, x0, y0 - pad - 0.25)
    if show_legend:
        _legend(ax, world, show_furniture, show_lights, show_home)
    ax.set_title(
        title
        if title is not None
        else f"{world.name}: contrast {world.passage_contrast}, lighting {world.lighting}"
    )
    return ax


def _legend(ax: Axes, world: World, furniture: bool, lights: bool, home: bool) -> None:
    handles: list[Any] = [
        Patch(facecolor=_WALL, label="wall"),
        Patch(facecolor="none", edgecolor=_DOOR, label="door (lintel)"),
        Line2D([], [], color=_PASSAGE, linestyle=(0, (2, 1.5)), label="passage (no lintel)"),
        Line2D([], [], color=_WINDOW, linewidth=3, label="window"),
    ]
    if furniture:
        handles += [
            Patch(facecolor=_FURNITURE_SOLID, label="furniture below robot height"),
            Patch(facecolor=_FURNITURE_RAISED, alpha=0.35, hatch="////", label="raised furniture"),
        ]
        if any(not p.surface.laser_visible for f in world.furniture for p in f.parts):
            handles.append(Patch(facecolor=_INVISIBLE, label="glass/chrome/velvet"))
    if world.floor_features:
        handles += [
            Patch(facecolor="#a1887f", alpha=0.35, hatch="....", label="carpet"),
            Patch(facecolor="#ffcc80", alpha=0.9, edgecolor="#795548", label="threshold"),
        ]
    if lights:
        handles += [
            Line2D([], [], marker="*", color="#fbc02d", linestyle="none", label="lamp"),
            Line2D(
                [],
                [],
                marker="o",
                color="#ffee58",
                markeredgecolor="#1565c0",
                linestyle="none",
                label="window light",
            ),
        ]
    if home:
        handles.append(Line2D([], [], color="#2e7d32", marker=">", label="home"))
    ax.legend(
        handles=handles,
        loc="upper left",
        bbox_to_anchor=(1.01, 1.0),
        fontsize=7,
        frameon=False,
        borderaxespad=0.0,
    )


def _scale_bar(ax: Axes, x: float, y: float, length_m: float = 1.0) -> None:
    """A checkered scale bar (as in Figures 5.14/5.15), ``length_m`` long in 0.5 m squares."""
    n = 2
    w = length_m / n
    for i in range(n):
        ax.add_patch(
            Rectangle(
                (x + i * w, y),
                w,
                0.1,
                facecolor="black" if i % 2 == 0 else "white",
                edgecolor="black",
                linewidth=0.6,
                zorder=9,
            )
        )
    ax.text(x + length_m + 0.1, y + 0.05, f"{length_m:g} m", va="center", fontsize=7, zorder=9)


def _segment_box(a: tuple[float, float], b: tuple[float, float], depth: float) -> np.ndarray:
    ux, uy = b[0] - a[0], b[1] - a[1]
    n = math.hypot(ux, uy)
    nx, ny = -uy / n * depth / 2.0, ux / n * depth / 2.0
    return np.array(
        [
            [a[0] + nx, a[1] + ny],
            [b[0] + nx, b[1] + ny],
            [b[0] - nx, b[1] - ny],
            [a[0] - nx, a[1] - ny],
        ]
    )


def _circle(x: float, y: float, r: float, n: int = 48) -> np.ndarray:
    t = np.linspace(0.0, 2.0 * math.pi, n, endpoint=False)
    return np.column_stack([x + r * np.cos(t), y + r * np.sin(t)])


def save_world_plot(world: World, path: str | os.PathLike[str], dpi: int = 150) -> None:
    """Plot a world on a new figure sized to its extent and write it atomically (PNG, SVG, PDF)."""
    x0, y0, x1, y1 = world.bounds
    w = max(x1 - x0, 1.0)
    h = max(y1 - y0, 1.0)
    scale = min(11.0 / w, 9.0 / h, 1.6)
    fig = Figure(figsize=(w * scale + 3.0, h * scale + 1.4), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_subplot(1, 1, 1)
    plot_world(world, ax)
    fig.tight_layout()
    atomic_savefig(fig, path, dpi=dpi)
