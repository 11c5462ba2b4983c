"""PDDL test inputs (the shared benchmarks, the bundled tasks) and Fast Downward as a reference."""

from __future__ import annotations

import contextlib
import importlib.util
import tempfile
from pathlib import Path

import pytest

from tests.helpers.paths import ROOT

BENCH = ROOT.parent / "shared" / "benchmarks" / "pddl"
if not BENCH.exists():  # the working tree may live elsewhere; the benchmarks stay in /work/shared
    BENCH = Path("/work/shared/benchmarks/pddl")
needs_bench = pytest.mark.skipif(not BENCH.exists(), reason="PDDL benchmarks not available")
DATA = ROOT / "tests" / "data" / "pddl"


def fd_optimal(domain: Path, task: Path) -> list[str]:
    """Fast Downward's optimal plan (A* with LM-cut) as PDDL action texts."""
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner

    problem = PDDLReader().parse_problem(str(domain), str(task))
    with own_directory(), OneshotPlanner(name="fast-downward-opt") as planner:
        result = planner.solve(problem)
    return [f"({' '.join([a.action.name, *(str(p) for p in a.actual_parameters)])})"
            for a in result.plan.actions]


@contextlib.contextmanager
def own_directory():
    """A fresh working directory for one Fast Downward run: its translator writes output.sas to
    the working directory, so two test workers planning at once read each other's task (a
    gripper plan, with its pick, came back for another task)."""
    with tempfile.TemporaryDirectory() as folder, contextlib.chdir(folder):
        yield


#: Tests that run unified-planning or Fast Downward; `pip install '.[test]'` brings them.
needs_pddl = pytest.mark.skipif(importlib.util.find_spec("unified_planning") is None,
                                reason="needs gstl[pddl] (pip install '.[pddl]')")
