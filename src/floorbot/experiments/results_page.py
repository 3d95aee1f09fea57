"""The current results page of an experiment (``docs/results/<experiment>.md``).

Every ``floorbot eval`` command takes ``--results-page PAGE``: after writing its ``--out`` directory
it writes ``PAGE`` (atomically), a Markdown page with the command that produced it, the code
version, the machine and the date, then the command's own report (headings one level down;
``tables.md`` of ``eval pose``, ``report.md`` of ``eval tilt``, ``daynight.md``, ``density.md``) and
the figures, copied into the directory ``PAGE``'s stem beside it (``docs/results/pose/`` for
``docs/results/pose.md``). Regenerating a page replaces the page and its figure directory; the
history is in git.
"""

from __future__ import annotations

import os
import platform
import shlex
import shutil
import subprocess
import sys
from collections.abc import Sequence
from datetime import UTC, datetime
from pathlib import Path

from floorbot import __version__
from floorbot.atomic import atomic_write_bytes, atomic_write_text

__all__ = [
    "code_version",
    "machine_description",
    "numpy_simd",
    "results_header",
    "write_results_page",
]


#: Paths that the results commands write themselves: changes there do not make a checkout dirty.
RESULTS_DIR = "docs/results"


def code_version(checkout: str | Path | None = None) -> str:
    """``floorbot <version>``, with the git commit of the source tree when it is a checkout
    (``+dirty`` if it has uncommitted changes outside :data:`RESULTS_DIR`, whose pages and
    figures the commands that cite the commit are writing). ``checkout``: the directory to
    ask (default: the one this module lies in)."""
    src = Path(__file__).resolve().parents[2] if checkout is None else Path(checkout)
    try:
        commit = subprocess.run(
            ["git", "-C", str(src), "rev-parse", "--short=10", "HEAD"],
            capture_output=True, text=True, check=True, timeout=10,
        ).stdout.strip()  # fmt: skip
        dirty = subprocess.run(
            ["git", "-C", str(src), "status", "--porcelain", "--untracked-files=no", "--",
             ".", f":(top,exclude){RESULTS_DIR}"],
            capture_output=True, text=True, check=True, timeout=10,
        ).stdout.strip()  # fmt: skip
    except (OSError, subprocess.SubprocessError):
        return f"floorbot {__version__}"
    return f"floorbot {__version__}, commit {commit}{'+dirty' if dirty else ''}"


def _cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8").splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def numpy_simd() -> str:
    """The SIMD levels numpy dispatches to on this machine (e.g. ``X86_V3 X86_V4``).

    Runs are bit-identical on one machine, but numpy's vectorized ``exp``/``sin``/``cos`` round
    their last bits differently at different levels (AVX2 against AVX-512), and a long cleaning
    run can diverge from that: the level belongs beside a page's figures
    (``NPY_DISABLE_CPU_FEATURES`` lowers it to reproduce another machine's run). numpy exposes
    the table only privately (:func:`numpy.show_runtime` reads it); without it the result is
    ``"unknown"``.
    """
    try:
        from numpy._core._multiarray_umath import __cpu_dispatch__, __cpu_features__
    except ImportError:
        return "unknown"
    found = [f for f in __cpu_dispatch__ if __cpu_features__.get(f)]
    return " ".join(found) if found else "baseline"


def machine_description() -> str:
    """CPU model, core count, numpy's SIMD levels, load average and Python/OS of this machine."""
    load = os.getloadavg() if hasattr(os, "getloadavg") else (float("nan"),) * 3
    return (
        f"{_cpu_model()}, {os.cpu_count()} cores (numpy SIMD {numpy_simd()}), load average "
        f"{load[0]:.1f} at the end of the run; Python {platform.python_version()} on "
        f"{platform.system()} {platform.release()}"
    )


def results_header(
    title: str, command: str, regenerate: str, code: str, machine: str, date: str
) -> str:
    """The head of a results page (the format :func:`write_results_page` writes)."""
    return (
        f"# {title}\n\n"
        f"- **Command:** `{command}`\n"
        f"- **Code:** {code}\n"
        f"- **Machine:** {machine}\n"
        f"- **Date:** {date}\n"
        f"- **Regenerate:** `{regenerate}`\n"
    )


def _demoted(markdown: str) -> str:
    """``markdown`` with every heading one level down, below the page's own heading."""
    return "\n".join("#" + line if line.startswith("#") else line for line in markdown.split("\n"))


def write_results_page(
    page: str | os.PathLike[str],
    title: str,
    report_markdown: str,
    figures: Sequence[str | os.PathLike[str]] = (),
    argv: Sequence[str] | None = None,
) -> Path:
    """Write the results page ``page`` with ``report_markdown`` and copies of ``figures``.

    Parameters
    ----------
    page : path-like
        The ``.md`` page; its figures go to the directory of the same stem beside it.
    title : str
        The page's heading.
    report_markdown : str
        The command's report, included with its headings one level down.
    figures : sequence of path-like
        Image files to copy and show, in order.
    argv : sequence of str, optional
        The command line (default ``sys.argv``), shown as ``floorbot ARGS``.

    Returns
    -------
    Path
        The page.
    """
    out = Path(page)
    args = list(sys.argv[1:] if argv is None else argv)
    command = shlex.join(["floorbot", *args])
    fig_dir = out.with_suffix("")
    if fig_dir.exists():
        shutil.rmtree(fig_dir)
    names = []
    for f in figures:
        src = Path(f)
        atomic_write_bytes(fig_dir / src.name, src.read_bytes())
        names.append(src.name)
    date = datetime.now(UTC).strftime("%Y-%m-%d %H:%M UTC")
    text = results_header(title, command, command, code_version(), machine_description(), date)
    text += "\n" + _demoted(report_markdown.strip()) + "\n"
    if names:
        text += "\n## Figures\n\n" + "\n".join(
            f"![{name}]({fig_dir.name}/{name})" for name in names
        ) + "\n"  # fmt: skip
    atomic_write_text(out, text)
    return out
