"""Shared fixtures: paths of the repository's shipped folders, and one run of ``gstl demo`` for
the whole session (its preprocessing takes seconds; every test that needs it shares it)."""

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


@pytest.fixture(scope="session")
def demo_run(tmp_path_factory) -> tuple[int, dict, Path]:
    """``gstl -q demo -o DIR --json`` once: its exit code, its JSON and its output folder."""
    import contextlib
    import io
    import json

    from gstl.cli import main

    out = tmp_path_factory.mktemp("demo") / "demo"
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        code = main(["-q", "demo", "-o", str(out), "--json"])
    return code, json.loads(buffer.getvalue()), out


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


def pytest_sessionfinish(session) -> None:
    """Under pytest-xdist a worker hands its counts to the controller (pytest_testnodedown)."""
    output = getattr(session.config, "workeroutput", None)
    if output is not None:
        output["rechecked"] = dict(RECHECKED)


@pytest.hookimpl(optionalhook=True)
def pytest_testnodedown(node, error) -> None:
    for key, value in getattr(node, "workeroutput", {}).get("rechecked", {}).items():
        RECHECKED[key] += value


def pytest_terminal_summary(terminalreporter) -> None:
    if RECHECKED["returned"]:
        terminalreporter.write_line(f"plans returned by Planner.plan: {RECHECKED['returned']}, "
                                    f"re-checked and valid: {RECHECKED['rechecked']}")
