"""Property tests: the proposer against the breadth-first reference on random small domains."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.proposer import Proposer
from gstl.planning.reference import executable_steps, minimal_plans, prune
from gstl.planning.simulator import apply_step, simulate
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=60, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


@SETTINGS
@given(tasks(), st.booleans())
def test_minimal_plans_match_the_reference(task, sequential):
    theory, problem = task
    horizon, reference = minimal_plans(theory, problem, max_horizon=4, sequential=sequential)
    found = Proposer(theory, problem, max_horizon=4, sequential=sequential).all_minimal()
    if horizon is None:
        assert found == []
        return
    assert {c.horizon for c in found} == {horizon}
    for cand in found:
        assert simulate(theory, problem, cand.steps).valid, cand
    assert {c.steps for c in found} == {prune(theory, problem, p) for p in reference}


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.booleans())
def test_minimal_plans_with_conditional_effects(task, sequential):
    """Conditional effects (some deleting, some conditions of other effects): the same minimal
    horizon as the breadth-first search, and exactly its plans with the idle actions dropped."""
    test_minimal_plans_match_the_reference.hypothesis.inner_test(task, sequential)


@SETTINGS
@given(tasks(), st.lists(st.sampled_from(["forbid", "nogood", "none"]), min_size=1, max_size=6))
def test_forbidden_plans_never_return(task, feedback):
    theory, problem = task
    proposer = Proposer(theory, problem, max_horizon=4)
    forbidden, nogoods, seen = set(), [], []
    for i, cand in enumerate(proposer.candidates()):
        assert cand not in forbidden and cand not in seen
        atoms = {(a, k) for k, step in enumerate(cand.steps, start=1) for a in step}
        assert not any(ng <= atoms for ng in nogoods)
        assert simulate(theory, problem, cand.steps).valid
        seen.append(cand)
        what = feedback[i % len(feedback)]
        if what == "forbid":
            proposer.forbid(cand)
            forbidden.add(cand)
        elif what == "nogood" and atoms:
            ng = frozenset(sorted(atoms)[:2])
            proposer.add_nogood(ng)
            nogoods.append(ng)
        if len(seen) > 12:
            break
    for cand in proposer.all_minimal():
        assert cand not in forbidden


def relevant_plans(theory, problem, horizon, sequential=True):
    """Every valid plan of ``horizon`` steps without idle actions (the reference for
    extraction beyond the minimal horizon)."""
    out = set()

    def extend(state, prefix):
        if len(prefix) == horizon:
            if problem.goal <= state and prune(theory, problem, prefix) == prefix:
                out.add(prefix)
            return
        for step in executable_steps(theory, state, sequential=sequential):
            extend(apply_step(theory, state, step), prefix + (step,))

    extend(frozenset(problem.init), ())
    return out


@SETTINGS
@given(tasks(max_actions=3))
def test_sequential_candidates_at_every_horizon(task):
    """Sequential candidates, minimal horizon and beyond, are exactly the valid plans without
    idle actions (refutation with relevance off never skips a horizon that has one)."""
    theory, problem = task
    found = {}
    for cand in Proposer(theory, problem, max_horizon=3, sequential=True).candidates():
        found.setdefault(cand.horizon, set()).add(cand.steps)
    first = min(found, default=None)
    for h in range(4):
        expected = relevant_plans(theory, problem, h)
        if first is None or h < first:
            assert not expected
        else:
            assert found.get(h, set()) == expected, h


@SETTINGS
@given(tasks(max_actions=3, conditional=True), st.booleans())
def test_conditional_candidates_at_every_horizon(task, sequential):
    """With conditional effects, sequential and parallel: the candidates of every horizon up to
    3 are exactly the valid plans without idle actions, each valid in the simulator."""
    theory, problem = task
    found = {}
    for cand in Proposer(theory, problem, max_horizon=3, sequential=sequential).candidates():
        assert simulate(theory, problem, cand.steps).valid, cand
        found.setdefault(cand.horizon, set()).add(cand.steps)
    first = min(found, default=None)
    for h in range(4):
        expected = relevant_plans(theory, problem, h, sequential)
        if first is None or h < first:
            assert not expected
        else:
            assert found.get(h, set()) == expected, h
