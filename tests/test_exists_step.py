"""Exists-step parallel plans: every plan linearises into a valid sequential plan, the minimal
horizon is that of a breadth-first search over exists-steps (reference.exists_steps, from the
conflict rules), and never larger than the forall-step (GRAPHPLAN) horizon."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings

from gstl.errors import GstlError
from gstl.planning.exists_step import ExistsStepCandidate, conflict, step_order, step_runs
from gstl.planning.proposer import Proposer
from gstl.planning.reference import exists_steps, minimal_horizon
from gstl.planning.simulator import apply_step, simulate_sequence
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def exists_horizon(theory, problem, order, max_horizon):
    return minimal_horizon(theory, problem, max_horizon,
                           steps=lambda state: exists_steps(theory, state, order))


def check(task):
    theory, problem = task
    proposer = Proposer(theory, problem, max_horizon=4, semantics="exists")
    cand = proposer.first()
    order = proposer.step_order
    expected = exists_horizon(theory, problem, order, 4)
    forall = minimal_horizon(theory, problem, max_horizon=4)
    if cand is None:
        assert expected is None and forall is None
        return
    assert isinstance(cand, ExistsStepCandidate)
    assert cand.horizon == expected
    assert forall is None or cand.horizon <= forall
    assert simulate_sequence(theory, problem, cand.actions()).valid, cand
    state = frozenset(problem.init)
    for step in cand.steps:          # each step means what exists_step.lp says it means
        assert step_runs(theory, state, step, order), (cand, step)
        state = apply_step(theory, state, step)


@SETTINGS
@given(tasks())
def test_exists_plans_linearise_and_are_minimal(task):
    check(task)


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_exists_plans_with_conditional_effects(task):
    check(task)


def test_exists_steps_hold_what_forall_steps_forbid():
    """a deletes b's precondition: GRAPHPLAN needs two steps, an exists-step runs b then a."""
    theory = DomainTheory({t: None for t in ("p", "q", "r")}, {
        "a": Action("a", frozenset({"p"}), frozenset({"q"}), frozenset({"p"})),
        "b": Action("b", frozenset({"p"}), frozenset({"r"}), frozenset()),
    })
    problem = Problem(frozenset({"p"}), frozenset({"q", "r"}))
    assert Proposer(theory, problem).first().horizon == 2
    cand = Proposer(theory, problem, semantics="exists").first()
    assert cand.horizon == 1 and cand.actions() == ("b", "a")
    assert step_order(theory) == {"b": 0, "a": 1}
    assert conflict(theory.actions["a"], theory.actions["b"]) is not None
    assert conflict(theory.actions["b"], theory.actions["a"]) is None


def test_a_cycle_of_conflicts_has_no_plan():
    """a and b each delete the other's precondition: no order runs both, so no step holds them
    and no sequence either."""
    theory = DomainTheory({t: None for t in ("p", "q", "r", "s")}, {
        "a": Action("a", frozenset({"p"}), frozenset({"r"}), frozenset({"q"})),
        "b": Action("b", frozenset({"q"}), frozenset({"s"}), frozenset({"p"})),
    })
    problem = Problem(frozenset({"p", "q"}), frozenset({"r", "s"}))
    assert Proposer(theory, problem, semantics="exists").first() is None


def test_bad_semantics_refused():
    theory = DomainTheory({"p": None}, {"a": Action("a", frozenset(), frozenset({"p"}),
                                                    frozenset())})
    problem = Problem(frozenset(), frozenset({"p"}))
    with pytest.raises(GstlError, match="semantics"):
        Proposer(theory, problem, semantics="relaxed")
    with pytest.raises(GstlError, match="sequential"):
        Proposer(theory, problem, semantics="exists", sequential=True)


@needs_bench
@needs_pddl
@pytest.mark.parametrize(("domain", "task"), [("logistics", "task01"),
                                              ("miconic", "task02"), ("rovers", "task01")])
def test_imported_tasks_fewer_steps_and_valid(domain, task):
    """On IPC tasks: never more steps than forall, and unified-planning accepts the sequence."""
    from gstl.pddl.importer import import_pddl
    from gstl.pddl.validate import validate_steps

    paths = BENCH / domain / "domain.pddl", BENCH / domain / f"{task}.pddl"
    grounded = import_pddl(*paths)
    forall = Proposer(grounded.theory, grounded.problem, max_horizon=30).first()
    exists = Proposer(grounded.theory, grounded.problem, max_horizon=30,
                      semantics="exists").first()
    assert exists.horizon <= forall.horizon
    assert simulate_sequence(grounded.theory, grounded.problem, exists.actions()).valid
    verdict = validate_steps(*paths, exists.linear_steps(), grounded.actions)
    assert verdict.valid, verdict.reason


def _reaches(theory, start, goal):
    """Is there a chain of conflicts start -> ... -> goal (breadth-first, the reference)?"""
    seen, frontier = {start}, [start]
    while frontier:
        nxt = []
        for x in frontier:
            for y in theory.actions:
                if y not in seen and conflict(theory.actions[x], theory.actions[y]):
                    seen.add(y)
                    nxt.append(y)
        frontier = nxt
    return goal in seen


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_order_puts_the_disturbed_action_first(task):
    """x conflicts with y (x before y could disturb y) and no chain of conflicts leads back from
    y to x: then y comes first."""
    theory, _ = task
    order = step_order(theory)
    assert sorted(order.values()) == list(range(len(theory.actions)))
    for x in theory.actions:
        for y in theory.actions:
            if conflict(theory.actions[x], theory.actions[y]) and not _reaches(theory, y, x):
                assert order[y] < order[x], (x, y)


def test_cli_plan_file_is_the_linearisation(table_setting, tmp_path, capsys):
    from gstl.cli import main

    out = tmp_path / "plan.ipc"
    domain, problem = table_setting / "two_hands.lp", table_setting / "problem.lp"
    assert main(["propose", str(domain), str(problem), "--semantics", "exists",
                 "--plan-file", str(out)]) == 0
    assert "exists-steps" in capsys.readouterr().out
    assert main(["validate", str(domain), str(problem), str(out)]) == 0
