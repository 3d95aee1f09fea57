"""Test-suite-wide hooks: a short report of measured figures at the end of the run.

Tests that measure something worth seeing on a passing run (e.g. how many real floor plans
imported) call the ``suite_report`` fixture; the lines appear in pytest's terminal summary.
"""

from __future__ import annotations

from collections.abc import Callable

import pytest

_LINES: list[str] = []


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
