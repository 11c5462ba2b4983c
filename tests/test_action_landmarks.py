"""LM-cut's cuts as action landmarks (bounds.lm_cut_landmarks, encodings/action_landmarks.lp):
pairwise disjoint, as many as LM-cut's bound, hit by every plan of the task (checked against
every plan up to one step past the optimum, found by brute force), and sequential mode with
the count (opt-in, ``_action_landmarks=True``) keeps the reference's optimal length."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.bounds import lm_cut, lm_cut_landmarks
from gstl.planning.proposer import Proposer
from gstl.planning.reference import executable_steps, minimal_horizon
from gstl.planning.simulator import apply_step, simulate
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=60, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def sequential_plans(theory, problem, longest: int) -> list[tuple[str, ...]]:
    """Every sequential plan of at most ``longest`` actions (the reference: brute force)."""
    out = []

    def extend(state, prefix):
        if problem.goal <= state:
            out.append(prefix)
        if len(prefix) == longest:
            return
        for step in executable_steps(theory, state, sequential=True):
            (action,) = step
            extend(apply_step(theory, state, step), prefix + (action,))

    extend(frozenset(problem.init), ())
    return out


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.booleans())
def test_cuts_are_disjoint_landmarks_of_every_plan(task, reverse):
    theory, problem = task
    cuts = lm_cut_landmarks(theory, problem, reverse)
    optimum = minimal_horizon(theory, problem, 6, sequential=True)
    if cuts is None:
        assert optimum is None
        return
    assert len(cuts) == lm_cut(theory, problem, reverse)
    assert all(cut and cut <= set(theory.actions) for cut in cuts)
    assert sum(len(c) for c in cuts) == len(frozenset().union(*cuts))   # disjoint
    if optimum is None:
        return
    for plan in sequential_plans(theory, problem, optimum + 1):
        assert all(cut & set(plan) for cut in cuts), (plan, cuts)


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_sequential_optimum_with_the_count(task):
    theory, problem = task
    optimum = minimal_horizon(theory, problem, 6, sequential=True)
    cand = Proposer(theory, problem, max_horizon=6, sequential=True,
                    _action_landmarks=True).first()
    if optimum is None:
        assert cand is None
    else:
        assert cand is not None and cand.horizon == optimum
        assert simulate(theory, problem, cand.steps).valid


def test_one_cut_per_independent_goal_and_no_slack_at_the_bound():
    """Three goals made by three separate actions, plus a useless action: LM-cut is 3 (the cuts
    {mp}, {mq}, {mr}), the optimum 3, and the plan never spends a step on the useless one."""
    actions = {name: Action(name, frozenset(), frozenset(add), frozenset())
               for name, add in (("mp", "p"), ("mq", "q"), ("mr", "r"), ("waste", "s"))}
    theory = DomainTheory({t: None for t in "pqrs"}, actions)
    problem = Problem(frozenset(), frozenset("pqr"))
    assert sorted(map(sorted, lm_cut_landmarks(theory, problem))) == [["mp"], ["mq"], ["mr"]]
    proposer = Proposer(theory, problem, max_horizon=5, sequential=True,
                        _action_landmarks=True)
    assert "cut_count(1, 3)." in proposer._facts   # both tie orders give these cuts: one family
    assert "cut_count(2," not in proposer._facts
    found = proposer.all_minimal()
    assert found and {c.horizon for c in found} == {3}
    assert all("waste" not in c.actions() for c in found)
