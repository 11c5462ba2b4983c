"""The A* bound (gstl/planning/search_bound.py) against breadth-first search on random small
tasks, conditional effects included: after any amount of work the bound never exceeds the
optimal sequential length; a plan it finds is valid and optimal; an empty open list only when
no plan exists. Sequential mode with the bound keeps the optimal lengths."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning import proposer
from gstl.planning.proposer import Proposer
from gstl.planning.search_bound import BoundSearch
from gstl.planning.simulator import simulate_sequence
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl
from tests.helpers.tasks import optimal_length, strips_tasks, tasks

SETTINGS = settings(max_examples=120, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def check_search(theory, problem, slices):
    best = optimal_length(theory, problem)
    search = BoundSearch(theory, problem)
    for work in slices:
        search.run(work)
        if best is None:
            assert search.plan is None
        else:
            assert search.bound <= best        # admissible after every slice
    search.run(math.inf)                       # to the end: a plan, or none exists
    if best is None:
        assert search.exhausted and search.bound == math.inf
    else:
        assert search.plan is not None and len(search.plan) == best == search.bound
        assert simulate_sequence(theory, problem, search.plan).valid


@SETTINGS
@given(strips_tasks(), st.lists(st.integers(0, 200), max_size=4))
def test_bound_admissible_and_plan_optimal(task, slices):
    check_search(*task, slices)


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.lists(st.integers(0, 200), max_size=4))
def test_conditional_effects_are_exact(task, slices):
    check_search(*task, slices)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_tasks(), st.sampled_from([1e-9, 1e6]))
def test_sequential_mode_with_the_search_bound_keeps_the_optimum(task, share):
    # every horizon the bound rules out has no plan, and the plan it confirms is optimal:
    # the first candidate is as long as the optimum. One conflict per first solve and one
    # expansion per slice (or the whole search at once), so that on these small tasks the
    # solver and the search alternate (without them no solve would run into its limit)
    theory, problem = task
    best = optimal_length(theory, problem)
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(proposer, "SEQUENTIAL_CONFLICTS", 1)
        p = Proposer(theory, problem, max_horizon=12, sequential=True, search_bound=True,
                     _search_share=share)
        found = p.first()
    if best is None or best > 12:
        assert found is None
    else:
        assert found is not None and len(found.actions()) == best
        assert simulate_sequence(theory, problem, found.actions()).valid


def test_the_search_bound_is_opt_in_and_sequential_only(tmp_path, capsys):
    from gstl.cli import main
    from gstl.errors import GstlError
    from gstl.theory import Action, DomainTheory, Problem

    theory = DomainTheory({"p": None}, {"a": Action("a", frozenset(), frozenset({"p"}),
                                                    frozenset())})
    problem = Problem(frozenset(), frozenset({"p"}))
    assert Proposer(theory, problem, sequential=True)._search_share is None
    with pytest.raises(GstlError, match="sequential"):
        Proposer(theory, problem, search_bound=True)
    facts = tmp_path / "task.lp"
    facts.write_text("term(p). action(a). add(a, p). goal(p).\n")
    assert main(["propose", str(facts), "--search-bound"]) == 2
    assert "--search-bound needs --sequential" in capsys.readouterr().err
    assert main(["propose", str(facts), "--sequential", "--search-bound"]) == 0


@needs_pddl
@needs_bench
def test_the_search_decides_horizons_on_an_ipc_task():
    # gripper task01 (optimum 11, LM-cut 9): with a solve limit of one conflict and the search
    # given all the work it needs at once, its bound refutes horizons 9 and 10 and its plan,
    # confirmed by the solver, is the witness of 11
    from gstl.pddl.importer import import_pddl

    grounded = import_pddl(BENCH / "gripper" / "domain.pddl", BENCH / "gripper" / "task01.pddl")
    theory, problem = grounded.theory, grounded.problem
    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(proposer, "SEQUENTIAL_CONFLICTS", 1)
        p = Proposer(theory, problem, max_horizon=20, sequential=True, search_bound=True,
                     _search_share=1e6)
        found = p.first()
    search = p._bound_search
    assert search is not None and search.plan is not None and p._lower == 11
    assert found is not None and len(found.actions()) == 11
    assert simulate_sequence(theory, problem, found.actions()).valid
