"""Shared fixtures: paths of the repository's shipped folders."""

from __future__ import annotations

from pathlib import Path

import pytest

from tests.helpers.paths import ROOT
from tests.helpers.recheck import RECHECKED


@pytest.fixture
def root() -> Path:
    return ROOT


@pytest.fixture
def table_setting() -> Path:
    return ROOT / "asp" / "table_setting"


@pytest.fixture(autouse=True, scope="session")
def _every_returned_plan_is_rechecked():
    """Every plan the planner returns anywhere in the suite carries a valid re-check
    (gstl.planning.validation): the issue's "100 % of returned plans are re-checked"."""
    from gstl.planning.loop import Planner

    plan = Planner.plan

    def checked(self):
        result = plan(self)
        if result.schedule is not None:
            RECHECKED["returned"] += 1
            assert result.validation is not None, "Planner.plan returned a plan unchecked"
            assert result.validation.valid, result.validation.failures
            RECHECKED["rechecked"] += 1
        return result

    Planner.plan = checked
    yield
    Planner.plan = plan


def pytest_terminal_summary(terminalreporter) -> None:
    if RECHECKED["returned"]:
        terminalreporter.write_line(f"plans returned by Planner.plan: {RECHECKED['returned']}, "
                                    f"re-checked and valid: {RECHECKED['rechecked']}")
