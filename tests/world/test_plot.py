"""Floor-plan plots: PNG output, composability, no pyplot state."""

from __future__ import annotations

import sys

import pytest
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Polygon as MplPolygon

from floorbot.world.catalog import load_builtin
from floorbot.world.plot import new_axes, plot_world, save_world_plot

PNG_MAGIC = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def sim1():
    return load_builtin("sim1")


def test_save_writes_valid_png(sim1, tmp_path):
    out = tmp_path / "plan.png"
    save_world_plot(sim1, out, dpi=60)
    data = out.read_bytes()
    assert data[:8] == PNG_MAGIC and len(data) > 10_000
    # IHDR width/height are positive
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert width > 300 and height > 200
    assert not list(tmp_path.glob(".plan.png.*"))  # atomic write left no temporary file


def test_draws_every_element(sim1):
    ax = plot_world(sim1)
    polys = [p for p in ax.patches if isinstance(p, MplPolygon)]
    n_parts = sum(len(f.parts) for f in sim1.furniture)
    n_walls = sum(1 for p in sim1.wall_pieces if p.role != "lintel")
    n_doors = sum(1 for o in sim1.openings if o.has_lintel)
    # + home circle and home arrow (FancyArrow is a Polygon)
    expected = len(sim1.rooms) + len(sim1.floor_features) + n_parts + n_walls + n_doors + 2
    assert len(polys) == expected
    # door lines + passage lines + windows
    lines = [ln for ln in ax.lines if isinstance(ln, Line2D)]
    assert len(lines) == len(sim1.openings) + len(sim1.windows)
    assert len(ax.texts) >= len(sim1.rooms)
    assert ax.get_legend() is not None
    assert len(ax.collections) == 2  # lamps and window lights


def test_raised_parts_are_hatched_and_transparent(sim1):
    ax = plot_world(sim1, show_rooms=False, show_legend=False)
    hatched = [p for p in ax.patches if p.get_hatch() == "////"]
    raised = sum(1 for f in sim1.furniture for p in f.parts if p.z_min_m >= 0.085)
    assert len(hatched) == raised > 0
    assert all(p.get_alpha() < 1 for p in hatched)


def test_toggles_remove_layers(sim1):
    full = plot_world(sim1)
    bare = plot_world(
        sim1,
        show_rooms=False,
        show_furniture=False,
        show_lights=False,
        show_home=False,
        show_legend=False,
        show_scale=False,
    )
    assert len(bare.patches) < len(full.patches)
    assert len(bare.collections) == 0 and bare.get_legend() is None and not bare.texts


def test_draws_into_given_axes_without_pyplot(sim1):
    pyplot_loaded = "matplotlib.pyplot" in sys.modules
    fig = Figure()
    ax = fig.add_subplot(1, 2, 2)
    out = plot_world(sim1, ax, title="custom")
    assert out is ax and ax.get_title() == "custom"
    assert ax.get_aspect() == 1.0
    x0, _, x1, _ = sim1.bounds
    lo, hi = ax.get_xlim()
    assert lo < x0 and hi > x1
    if not pyplot_loaded:
        assert "matplotlib.pyplot" not in sys.modules
    # composable: an overlay drawn afterwards stays on top
    (line,) = ax.plot([0, 1], [0, 1], zorder=11)
    assert line.get_zorder() > max(p.get_zorder() for p in ax.patches)


def test_new_axes_is_agg():
    ax = new_axes((3, 2), dpi=50)
    assert type(ax.figure.canvas).__name__ == "FigureCanvasAgg"
