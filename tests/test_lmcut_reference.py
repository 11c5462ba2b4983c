"""The fast LM-cut (``gstl.planning.bounds.LMCut``: levels resumed and spliced, units grouped by
preconditions) against the full recomputation it replaced (``tests/helpers/reference_lmcut``):
the same cuts, unit for unit, in every state the A* bound reaches, in either tie order, and the
same work counted. Random tasks include conditional effects, shared precondition sets (groups
of several units) and chains of ties, which zero-cost units after a cut reorder."""

from __future__ import annotations

import math

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.bounds import LMCut
from gstl.planning.search_bound import BoundSearch
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl
from tests.helpers.reference_lmcut import ReferenceLMCut
from tests.helpers.tasks import strips_tasks, tasks

SETTINGS = settings(max_examples=150, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


@st.composite
def wide_tasks(draw):
    """Up to 12 terms and 30 actions whose preconditions come from a few sets (so that units
    share them), goals of up to 5 terms: many cuts, ties and zero-cost chains."""
    terms = [f"t{i}" for i in range(draw(st.integers(4, 12)))]
    some = st.frozensets(st.sampled_from(terms), max_size=3)
    pool = draw(st.lists(some, min_size=1, max_size=6))
    actions = {}
    for i in range(draw(st.integers(1, 30))):
        pre = draw(st.sampled_from(pool)) if draw(st.booleans()) else draw(some)
        add = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=3))
        actions[f"a{i}"] = Action(f"a{i}", pre, add, draw(some))
    init = draw(st.frozensets(st.sampled_from(terms), max_size=4))
    goal = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=5))
    return DomainTheory({t: None for t in terms}, actions), Problem(init, goal)


def check_same_cuts(theory: DomainTheory, problem: Problem, states: int = 60) -> None:
    search = BoundSearch(theory, problem)
    search.run(math.inf)
    reached = sorted(search.g, key=sorted)[:states] or [frozenset()]
    for reverse in (False, True):
        fast, reference = LMCut(theory, problem, reverse), ReferenceLMCut(theory, problem,
                                                                          reverse)
        for state in reached:
            names = [search.names[i] for i in state]
            assert fast.cuts(fast.ids(names)) == reference.cuts(reference.ids(names)), names
        assert fast.work == reference.work


@SETTINGS
@given(wide_tasks())
def test_the_same_cuts_as_the_full_recomputation(task):
    check_same_cuts(*task)


@SETTINGS
@given(st.one_of(strips_tasks(), tasks(max_actions=5, conditional=True)))
def test_the_same_cuts_on_the_small_tasks_and_with_conditional_effects(task):
    check_same_cuts(*task)


@needs_pddl
@needs_bench
def test_the_same_cuts_on_ipc_states():
    # states of the A* bound's first expansions on tasks of five domains (several hundred LM-cut
    # rounds each, levels resumed and spliced, satellite's and zenotravel's grouped units)
    from gstl.pddl.importer import import_pddl

    for domain in ("gripper", "satellite", "zenotravel", "sokoban", "transport"):
        grounded = import_pddl(BENCH / domain / "domain.pddl", BENCH / domain / "task01.pddl")
        search = BoundSearch(grounded.theory, grounded.problem)
        search.run(2e5)
        states = sorted(search.g, key=sorted)[:40]
        fast = LMCut(grounded.theory, grounded.problem)
        reference = ReferenceLMCut(grounded.theory, grounded.problem)
        for state in states:
            assert fast.cuts(state) == reference.cuts(state), domain
        assert fast.work == reference.work
