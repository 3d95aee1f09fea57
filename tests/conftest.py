"""Test-suite-wide hooks: the real floor plans, and a short report of measured figures.

Tests that measure something worth seeing on a passing run (e.g. how many real floor plans
imported) call the ``suite_report`` fixture; the lines appear in pytest's terminal summary.

Tests on the real floor plans (``../shared/data/floorplans``, see its README) take them from the
``r2v_plans`` and ``ipa_maps`` fixtures. Without the data a user's run skips those tests with
the reason; under CI (the environment variable ``CI`` set, as every CI service does) the data is
part of the setup, so a missing collection fails the test instead of hiding it as a skip.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

import pytest

from floorbot.errors import InputError
from floorbot.paths import SHARED_ENV_VAR, shared_dir

#: The twelve ipa maps of the room-segmentation benchmark.
IPA_MAP_COUNT = 12

_LINES: list[str] = []


def floorplans_dir() -> Path:
    """``data/floorplans`` of the shared directory (:func:`floorbot.paths.shared_dir`)."""
    try:
        return shared_dir() / "data" / "floorplans"
    except InputError:
        return Path(os.environ.get(SHARED_ENV_VAR) or "../shared") / "data" / "floorplans"


def running_in_ci() -> bool:
    """Whether ``CI`` is set to anything but an explicit no (``""``, ``0``, ``false``)."""
    return os.environ.get("CI", "").strip().lower() not in ("", "0", "false", "no")


def require_data(what: str, files: list[Path], expected: str, minimum: int = 1) -> list[Path]:
    """``files`` if there are at least ``minimum``; else skip (a user) or fail (CI)."""
    if len(files) >= minimum:
        return files
    reason = (
        f"{what} not found: {len(files)} files, expected {expected} under {floorplans_dir()} "
        f"(set {SHARED_ENV_VAR} to the shared directory)"
    )
    if running_in_ci():
        pytest.fail(f"CI runs need the real floor plans: {reason}", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def r2v_plans() -> list[Path]:
    """The R2V collection's plans (``r2v/*.txt``), sorted."""
    d = floorplans_dir() / "r2v"
    files = sorted(d.glob("*.txt")) if d.is_dir() else []
    return require_data("the R2V collection", files, "*.txt plans")


@pytest.fixture(scope="session")
def ipa_maps() -> list[Path]:
    """The ipa base maps (``ipa/NAME.png``, not their furnished or ground-truth companions)."""
    d = floorplans_dir() / "ipa"
    files = (
        sorted(p for p in d.glob("*.png") if not p.stem.endswith(("_furnitures", "_segmentation")))
        if d.is_dir()
        else []
    )
    return require_data("the ipa maps", files, f"{IPA_MAP_COUNT} maps", IPA_MAP_COUNT)


@pytest.fixture(scope="session")
def suite_report() -> Callable[[str], None]:
    """Append one or more lines to the end-of-run report."""

    def add(text: str) -> None:
        _LINES.extend(text.splitlines())

    return add


def pytest_terminal_summary(terminalreporter: pytest.TerminalReporter) -> None:
    if _LINES:
        terminalreporter.section("floorbot measurements")
        for line in _LINES:
            terminalreporter.write_line(line)


@pytest.fixture
def dark_room():
    """A closed 3 x 3 m room without lights or windows: no light reaches the lens anywhere."""
    from floorbot.geometry import Pose2D
    from floorbot.world.model import Room, Wall, World

    return World(
        "dark-room",
        (Wall((0.0, 0.0), (3.0, 0.0)), Wall((3.0, 0.0), (3.0, 3.0)),
         Wall((3.0, 3.0), (0.0, 3.0)), Wall((0.0, 3.0), (0.0, 0.0))),
        Pose2D(1.5, 1.5, 0.0),
        rooms=(Room("r", "room", ((0, 0), (3, 0), (3, 3), (0, 3))),),
    )  # fmt: skip
