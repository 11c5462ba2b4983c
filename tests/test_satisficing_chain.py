"""The satisficing search's program without term mutexes, with exists-steps in the chain
encoding (encodings/exists_chain.lp), and Rintanen's goal-support heuristic
(heuristics.GoalSupport): real clingo, tiny random tasks, a breadth-first search over
exists-steps (reference.exists_steps, from the conflict table) as the reference."""

from __future__ import annotations

import time

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.reference import exists_steps, minimal_horizon
from gstl.planning.satisficing import Satisficer, _Run, chain_facts
from gstl.planning.simulator import simulate_sequence
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.satisficing_checks import first_horizon
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=30, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
HORIZON = 4


def check_chain(theory, problem):
    search = Satisficer(theory, problem, time_limit=60, max_horizon=HORIZON, semantics="exists")
    light = search._program(mutexes=False)
    assert "exists_chain" in [e.stem for e in light.encodings]
    assert "exists_step" not in [e.stem for e in light.encodings]
    run = _Run(light, time.monotonic() + 600, time.monotonic)
    h, plan = first_horizon(run, HORIZON)
    order = search.proposer.step_order
    expected = minimal_horizon(theory, problem, HORIZON,
                               steps=lambda state: exists_steps(theory, state, order))
    assert h == expected
    if h is not None:
        assert simulate_sequence(theory, problem, plan).valid, plan


@SETTINGS
@given(tasks())
def test_chain_encoding_has_the_exists_step_horizon(task):
    check_chain(*task)


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_chain_encoding_with_conditional_effects(task):
    check_chain(*task)


def test_chain_encoding_two_agents():
    # one agent does one thing per step: the pairwise same_agent rule stays in the chain file
    acts = {
        "l1": Action("l1", frozenset(), frozenset({"x"}), frozenset(), agent="left"),
        "l2": Action("l2", frozenset(), frozenset({"y"}), frozenset(), agent="left"),
        "r1": Action("r1", frozenset(), frozenset({"z"}), frozenset(), agent="right"),
    }
    theory = DomainTheory({t: None for t in "xyz"}, acts)
    problem = Problem(frozenset(), frozenset({"x", "y", "z"}))
    check_chain(theory, problem)


def test_chain_facts_follow_the_order():
    acts = {
        "b": Action("b", frozenset({"p"}), frozenset({"q"}), frozenset({"p"})),
        "a": Action("a", frozenset(), frozenset({"p"}), frozenset()),
        "c": Action("c", frozenset({"q"}), frozenset({"r"}), frozenset()),
    }
    theory = DomainTheory({t: None for t in "pqr"}, acts)
    text = chain_facts(theory, {"b": 0, "c": 1, "a": 2})
    assert text.splitlines() == ["chain_next(p, b, a).", "chain_next(q, b, c)."]


@SETTINGS
@given(tasks(), st.booleans())
def test_goal_support_heuristic_keeps_every_plan_reachable(task, chain):
    # the heuristic orders decisions only: a task with a plan of at most 6 actions is solved
    # and proved optimal within the horizons, as without it; every plan is valid
    theory, problem = task
    search = Satisficer(theory, problem, time_limit=120, max_horizon=6, heuristic=True,
                        chain=chain)
    found = search.run()
    for plan in found:
        assert simulate_sequence(theory, problem, plan.actions).valid, plan
    optimum = minimal_horizon(theory, problem, max_horizon=6, sequential=True)
    if optimum is not None:
        assert found and search.stopped == "optimal"
        assert found[-1].length == optimum
    else:
        assert not found
