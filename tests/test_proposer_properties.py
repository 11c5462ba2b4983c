"""Property tests: the proposer against the breadth-first reference on random small domains."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.proposer import Proposer
from gstl.planning.reference import minimal_plans, prune
from gstl.planning.simulator import simulate
from gstl.planning.theory import Action, DomainTheory, Problem

TERMS = ("p", "q", "r", "s", "u")


@st.composite
def tasks(draw, max_actions: int = 4):
    terms = TERMS[: draw(st.integers(3, len(TERMS)))]
    subset = st.frozensets(st.sampled_from(terms), max_size=2)
    actions = {}
    for i in range(draw(st.integers(1, max_actions))):
        name = f"a{i}"
        add = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=2))
        actions[name] = Action(name, draw(subset), add, draw(subset),
                               agent=draw(st.sampled_from([None, "left", "right"])))
    init = draw(st.frozensets(st.sampled_from(terms), max_size=3))
    goal = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=3))
    return DomainTheory({t: None for t in terms}, actions), Problem(init, goal)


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
