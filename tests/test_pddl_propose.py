"""The proposer on imported IPC tasks: every plan checked twice (the project's simulator on the
facts, unified-planning's validator on the original PDDL); sequential lengths equal Fast
Downward's optimal ones; parallel horizons equal the breadth-first reference's."""

from __future__ import annotations

import json
from functools import cache
from pathlib import Path

import pytest

from gstl.cli import main
from gstl.pddl.importer import GroundTask, import_pddl
from gstl.pddl.validate import validate_steps
from gstl.planning.proposer import Proposer
from gstl.planning.reference import minimal_horizon
from gstl.planning.simulator import simulate
from tests.helpers.pddl import BENCH, fd_optimal, needs_bench, needs_pddl

pytestmark = [needs_bench, needs_pddl]

#: The two smallest tasks of each domain.
SAMPLE = [(d, t) for d in ("blocks", "gripper", "logistics", "miconic")
          for t in ("task01", "task02")]
#: Sequential mode: the same sample plus the third task of gripper (23 steps, ten
#: interchangeable objects), logistics and miconic, and logistics task04 (27 steps: every
#: shorter horizon is ruled out by the initial landmarks, and the plan comes from a parallel
#: plan within the action budget).
SEQUENTIAL = SAMPLE + [("gripper", "task03"), ("logistics", "task03"), ("miconic", "task03"),
                       ("logistics", "task04")]
#: The breadth-first reference enumerates every executable step: tiny tasks only.
TINY = {("blocks", "task01"), ("blocks", "task02"), ("gripper", "task01"), ("gripper", "task02"),
        ("miconic", "task01"), ("miconic", "task02")}



def paths(domain: str, task: str) -> tuple[Path, Path]:
    return BENCH / domain / "domain.pddl", BENCH / domain / f"{task}.pddl"


@cache
def imported(domain: str, task: str) -> GroundTask:
    return import_pddl(*paths(domain, task))


def check_twice(domain: str, task: str, steps) -> None:
    grounded = imported(domain, task)
    run = simulate(grounded.theory, grounded.problem, steps)
    assert run.valid, run.problems
    verdict = validate_steps(*paths(domain, task), steps, grounded.actions)
    assert verdict.valid, verdict.reason


@pytest.mark.parametrize(("domain", "task"), SAMPLE)
def test_parallel_plans_valid_and_minimal(domain, task):
    grounded = imported(domain, task)
    cand = Proposer(grounded.theory, grounded.problem, max_horizon=30).first()
    assert cand is not None
    check_twice(domain, task, cand.steps)
    if (domain, task) in TINY:
        assert cand.horizon == minimal_horizon(grounded.theory, grounded.problem, max_horizon=30)


@pytest.mark.parametrize(("domain", "task"), SEQUENTIAL)
def test_sequential_length_is_fast_downward_optimal(domain, task):
    grounded = imported(domain, task)
    cand = Proposer(grounded.theory, grounded.problem, max_horizon=40, sequential=True).first()
    assert cand is not None and all(len(step) == 1 for step in cand.steps)
    check_twice(domain, task, cand.steps)
    assert cand.horizon == len(fd_optimal(*paths(domain, task)))


def test_cli_import_then_propose(tmp_path, capsys):
    domain, task = paths("gripper", "task01")
    facts, problem = tmp_path / "domain.lp", tmp_path / "problem.lp"
    assert main(["import-pddl", str(domain), str(task), "-o", str(facts),
                 "--problem-out", str(problem)]) == 0
    capsys.readouterr()
    assert main(["propose", str(facts), str(problem), "--sequential", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["horizon"] == 11
    check_twice("gripper", "task01", [[a] for a in result["candidates"][0]["actions"]])


def test_exported_table_setting_gives_the_same_plans(table_setting, tmp_path, capsys):
    """Round trip: facts → PDDL → facts, and the proposer's plans do not change."""
    assert main(["export-pddl", str(table_setting / "domain.lp"),
                 str(table_setting / "problem.lp"), "-o", str(tmp_path)]) == 0
    grounded = import_pddl(tmp_path / "domain.pddl", tmp_path / "problem.pddl")
    for sequential in (False, True):
        before = Proposer(table_setting / "domain.lp", table_setting / "problem.lp",
                          sequential=sequential).all_minimal()
        after = Proposer(grounded.theory, grounded.problem, sequential=sequential).all_minimal()
        assert before and after == before
        for cand in after:
            verdict = validate_steps(tmp_path / "domain.pddl", tmp_path / "problem.pddl",
                                     cand.steps, grounded.actions)
            assert verdict.valid, verdict.reason
