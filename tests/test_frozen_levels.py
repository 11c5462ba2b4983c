"""Levels past level-off copied from the level-off level (encodings/frozen.lp) are exactly the
levels the encodings would derive, and the plans found over them are the reference's
(opt-in: ``_freeze=True``, see proposer.FREEZE)."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.proposer import Proposer, _Search
from gstl.planning.reference import minimal_plans
from gstl.planning.simulator import simulate
from tests.helpers.tasks import tasks

SETTINGS = settings(max_examples=40, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
HORIZON = 6


def graph_and_level_off(theory, problem, sequential: bool, freeze: bool):
    proposer = Proposer(theory, problem, max_horizon=HORIZON, sequential=sequential)
    proposer._freeze = freeze
    search = _Search(proposer)
    for _ in search.horizons(stop_at_level_off=False):
        pass
    graph = search.read_graph()
    return (graph.terms, graph.actions, graph.term_mutexes, graph.action_mutexes,
            search.level_off_at)


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.booleans())
def test_copied_levels_equal_derived_ones(task, sequential):
    theory, problem = task
    assert (graph_and_level_off(theory, problem, sequential, freeze=True)
            == graph_and_level_off(theory, problem, sequential, freeze=False))


@SETTINGS
@given(tasks(), st.booleans())
def test_plans_past_level_off_match_the_reference(task, sequential):
    """Horizons up to 6 on tasks of a few terms: most level off early, so the minimal horizon
    is often searched over copied levels."""
    theory, problem = task
    horizon, reference = minimal_plans(theory, problem, max_horizon=HORIZON,
                                       sequential=sequential)
    cand = Proposer(theory, problem, max_horizon=HORIZON, sequential=sequential,
                    _freeze=True).first()
    if horizon is None:
        assert cand is None
        return
    assert cand is not None and cand.horizon == horizon
    assert simulate(theory, problem, cand.steps).valid


def test_a_level_past_level_off_is_not_derived_again():
    """p -> q -> r, b consuming q: q and r are mutex at level 2 (b deletes q), compatible at 3
    (a re-adds q beside r's no-op), and level 4 is level 3 again: levelled off at 4, so level 5
    is a copy (frozen/1 holds, expand/1 does not)."""
    from gstl.theory import Action, DomainTheory, Problem

    theory = DomainTheory({t: None for t in "pqrs"}, {
        "a": Action("a", frozenset("p"), frozenset("q"), frozenset()),
        "b": Action("b", frozenset("q"), frozenset("r"), frozenset("q")),
    })
    search = _Search(Proposer(theory, Problem(frozenset("p"), frozenset("s")), max_horizon=5,
                              sequential=True, _freeze=True))
    assert list(search.horizons(stop_at_level_off=False)) == [0, 1, 2, 3, 4, 5]
    assert search.level_off_at == 4
    assert search._fact("frozen", 5) and not search._fact("expand", 5)
    assert search._fact("expand", 4) and not search._fact("frozen", 4)
    assert search._fact("term_mutex", "q", "r", 2) and not search._fact("term_mutex", "q", "r", 5)
    assert search._fact("level_off", 5) and search._fact("term_at", "r", 5)
