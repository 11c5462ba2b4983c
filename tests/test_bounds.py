"""Admissible bounds (gstl/planning/bounds.py) against brute force on random small tasks:
h^max <= LM-cut <= h+ (optimal relaxed plan) <= the optimal sequential plan length, and None
only when no plan exists; sequential mode started at the bound, and under every search setting
of heuristics.py / heuristic.lp, keeps the optimal length."""

from __future__ import annotations

from itertools import combinations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning import heuristics
from gstl.planning.bounds import h_max, lm_cut, lower_bound, relaxation
from gstl.planning.heuristics import relaxed_plan
from gstl.planning.proposer import Proposer
from gstl.planning.reference import minimal_horizon
from gstl.planning.simulator import simulate
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.tasks import optimal_length, strips_tasks, tasks

SETTINGS = settings(max_examples=80, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])
def h_plus(theory: DomainTheory, problem: Problem) -> int | None:
    """The optimal relaxed plan by brute force: the fewest units whose relaxed application
    (in some order) reaches the goals."""
    units = relaxation(theory)
    for size in range(len(units) + 1):
        for chosen in combinations(units, size):
            reached, rest = set(problem.init), list(chosen)
            progress = True
            while progress:
                progress = False
                for unit in list(rest):
                    if unit.pre <= reached:
                        reached |= unit.add
                        rest.remove(unit)
                        progress = True
            if not rest and problem.goal <= reached:
                return size
    return None


def check_bounds(theory: DomainTheory, problem: Problem) -> None:
    best, relaxed = optimal_length(theory, problem), h_plus(theory, problem)
    low, cut = h_max(theory, problem), lm_cut(theory, problem)
    if relaxed is None:
        assert low is None and cut is None and best is None
        return
    assert low is not None and cut is not None
    other = lm_cut(theory, problem, reverse=True)     # the other tie order
    assert other is not None
    assert low <= cut <= relaxed and low <= other <= relaxed   # LM-cut dominates h^max, < h+
    assert best is None or relaxed <= best
    assert lower_bound(theory, problem) == max(cut, other)


@SETTINGS
@given(strips_tasks())
def test_bounds_are_admissible(task):
    check_bounds(*task)


@SETTINGS
@given(tasks(max_actions=5, conditional=True))
def test_bounds_with_conditional_effects(task):
    """The relaxation adds every conditional effect's term: still below every plan."""
    check_bounds(*task)


def test_two_independent_goals_cost_two():
    theory = DomainTheory({"p": None, "q": None, "r": None},
                          {"mp": Action("mp", frozenset(), frozenset({"p"}), frozenset()),
                           "mq": Action("mq", frozenset(), frozenset({"q"}), frozenset()),
                           "mr": Action("mr", frozenset({"p", "q"}), frozenset({"r"}),
                                        frozenset())})
    problem = Problem(frozenset(), frozenset({"r"}))
    assert h_max(theory, problem) == 2   # mp (or mq), then mr
    assert lm_cut(theory, problem) == 3  # {mr}, {mp}, {mq}: three disjoint landmarks
    assert optimal_length(theory, problem) == 3


def test_an_unreachable_goal_has_no_bound():
    theory = DomainTheory({"p": None, "q": None},
                          {"mp": Action("mp", frozenset({"q"}), frozenset({"p"}), frozenset())})
    problem = Problem(frozenset(), frozenset({"p"}))
    assert h_max(theory, problem) is None and lm_cut(theory, problem) is None


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_tasks())
def test_sequential_mode_keeps_the_optimal_length(task):
    """Starting the horizons at the bound skips only horizons without a plan."""
    theory, problem = task
    best = minimal_horizon(theory, problem, max_horizon=8, sequential=True)
    cand = Proposer(theory, problem, max_horizon=8, sequential=True).first()
    assert (cand and cand.horizon) == (best if best is not None else None)


VARIANTS = [(), ("--configuration=trendy",), ("--heuristic=Domain", "-c", "seq_heuristic=1"),
            ("--heuristic=Domain", "-c", "seq_heuristic=2"),
            ("--heuristic=Domain", "-c", "seq_heuristic=3")]


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(strips_tasks(), st.sampled_from(VARIANTS))
def test_search_settings_keep_the_optimal_length(task, options):
    """heuristic.lp and clasp's configuration steer the search only: the optimal length is the
    breadth-first one under every variant bench_clasp.py measures."""
    theory, problem = task
    best = minimal_horizon(theory, problem, max_horizon=8, sequential=True)
    saved = heuristics.SEQUENTIAL_OPTIONS
    heuristics.SEQUENTIAL_OPTIONS = options
    try:
        cand = Proposer(theory, problem, max_horizon=8, sequential=True).first()
    finally:
        heuristics.SEQUENTIAL_OPTIONS = saved
    assert (cand and cand.horizon) == best
    assert cand is None or simulate(theory, problem, cand.steps).valid


def test_the_relaxed_plan_reaches_the_goals():
    """relaxed_plan (heuristic.lp's preference) applied in level order, deletes ignored,
    reaches the goals: a relaxed plan indeed."""
    theory = DomainTheory({"p": None, "q": None, "r": None},
                          {"mp": Action("mp", frozenset(), frozenset({"p"}), frozenset()),
                           "mq": Action("mq", frozenset({"p"}), frozenset({"q"}),
                                        frozenset({"p"})),
                           "mr": Action("mr", frozenset({"p", "q"}), frozenset({"r"}),
                                        frozenset())})
    plan = relaxed_plan(theory, Problem(frozenset(), frozenset({"r"})))
    assert plan == {"mp": 1, "mq": 2, "mr": 3}
