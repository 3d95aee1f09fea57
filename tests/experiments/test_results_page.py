"""Results pages (floorbot.experiments.results_page): header, report, figures beside the page."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import floorbot
from floorbot import __version__
from floorbot.experiments.results_page import code_version, write_results_page


def test_page_states_command_code_machine_and_copies_the_figures(tmp_path):
    fig = tmp_path / "run" / "fig_3_7.png"
    fig.parent.mkdir()
    fig.write_bytes(b"\x89PNG fake")
    page = tmp_path / "docs" / "results" / "pose.md"
    argv = ["eval", "pose", "--out", "out/pose", "--results-page", str(page)]
    write_results_page(page, "Pose", "## Table 3.1\n\n| a |\n", [fig], argv=argv)
    text = page.read_text(encoding="utf-8")
    assert text.startswith("# Pose\n")
    assert f"- **Command:** `floorbot eval pose --out out/pose --results-page {page}`" in text
    assert f"- **Code:** floorbot {__version__}" in text and "- **Machine:** " in text
    assert "- **Regenerate:** `floorbot eval pose" in text and "\n### Table 3.1\n" in text
    assert (page.parent / "pose" / "fig_3_7.png").read_bytes() == b"\x89PNG fake"
    assert "![fig_3_7.png](pose/fig_3_7.png)" in text
    # regenerating without figures replaces the page and removes the old figures
    write_results_page(page, "Pose", "nothing\n", argv=argv)
    assert not (page.parent / "pose").exists() and "## Figures" not in page.read_text()


def test_code_version_names_the_commit_of_a_checkout():
    v = code_version()
    assert v.startswith(f"floorbot {__version__}")
    checkout = Path(floorbot.__file__).resolve().parents[2] / ".git"
    assert (", commit " in v) == checkout.exists()


def test_results_written_by_the_commands_do_not_make_the_checkout_dirty(tmp_path):
    def git(*args):
        subprocess.run(
            ["git", "-C", str(tmp_path), "-c", "user.name=t", "-c", "user.email=t@t", *args],
            check=True, capture_output=True,
        )  # fmt: skip

    (tmp_path / "docs" / "results").mkdir(parents=True)
    (tmp_path / "src.py").write_text("a = 1\n")
    (tmp_path / "docs" / "results" / "page.md").write_text("old\n")
    git("init", "-q")
    git("add", ".")
    git("commit", "-q", "-m", "init")
    clean = code_version(tmp_path)
    assert ", commit " in clean and not clean.endswith("+dirty")
    (tmp_path / "docs" / "results" / "page.md").write_text("regenerated\n")
    assert code_version(tmp_path) == clean
    (tmp_path / "src.py").write_text("a = 2\n")
    assert code_version(tmp_path) == clean + "+dirty"


def test_the_machine_line_names_numpys_simd_levels_and_follows_their_switch():
    script = (
        "from floorbot.experiments.results_page import machine_description, numpy_simd;"
        "print(numpy_simd()); print(machine_description())"
    )
    env = {**os.environ, "NPY_DISABLE_CPU_FEATURES": ""}
    full = subprocess.run([sys.executable, "-c", script], env=env, capture_output=True, text=True)
    levels, line = full.stdout.splitlines()
    assert f"(numpy SIMD {levels})" in line and levels != "unknown"
    highest = levels.split()[-1]
    if levels != "baseline" and len(levels.split()) > 1:
        env["NPY_DISABLE_CPU_FEATURES"] = highest
        lowered = subprocess.run(
            [sys.executable, "-c", script], env=env, capture_output=True, text=True
        )
        assert highest not in lowered.stdout.splitlines()[0].split()
