"""At-most-one invariants (gstl/planning/invariants.py): every set the check accepts is never
broken by any reachable state (breadth-first over sequences, the reference), and the groups come
from the PDDL texts of an imported task."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.invariants import at_most_one_groups, is_at_most_one
from gstl.planning.satisficing import Satisficer
from gstl.planning.simulator import apply_step, simulate_sequence
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.tasks import TERMS, tasks


def reachable(theory: DomainTheory, problem: Problem) -> set[frozenset[str]]:
    seen = {frozenset(problem.init)}
    frontier = list(seen)
    while frontier:
        state = frontier.pop()
        for action in theory.actions.values():
            if action.pre <= state:
                after = apply_step(theory, state, [action.name])
                if after not in seen:
                    seen.add(after)
                    frontier.append(after)
    return seen


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tasks(max_actions=5), st.frozensets(st.sampled_from(TERMS), min_size=2, max_size=4))
def test_accepted_sets_hold_in_every_reachable_state(task, group):
    theory, problem = task
    group = group & frozenset(theory.terms)
    if is_at_most_one(theory, problem, group):
        assert all(len(state & group) <= 1 for state in reachable(theory, problem))


def line_task() -> tuple[DomainTheory, Problem]:
    """A robot on a line of three cells, with the PDDL texts gstl import-pddl would keep."""
    cells = ["c0", "c1", "c2"]
    acts = {}
    for a, b in zip(cells, cells[1:], strict=False):
        for x, y in ((a, b), (b, a)):
            acts[f"move_{x}_{y}"] = Action(f"move_{x}_{y}", frozenset({f"at_{x}"}),
                                           frozenset({f"at_{y}", f"seen_{y}"}),
                                           frozenset({f"at_{x}"}))
    terms = [f"{p}_{c}" for p in ("at", "seen") for c in cells]
    extra = tuple(f'pddl_atom({t}, "({t.split("_")[0]} {t.split("_")[1]})").' for t in terms)
    theory = DomainTheory({t: None for t in terms}, acts, extra=extra)
    return theory, Problem(frozenset({"at_c0", "seen_c0"}), frozenset({"at_c2"}))


@pytest.mark.parametrize("semantics", ["exists", "relaxed"])
def test_the_light_program_with_invariants(semantics):
    theory, problem = line_task()
    search = Satisficer(theory, problem, time_limit=60, max_horizon=6, semantics=semantics,
                        invariants=True)
    assert "invariants" in [e.stem for e in search._program(mutexes=False).encodings]
    found = search.run()
    assert found and search.stopped == "optimal" and found[-1].length == 2
    assert all(simulate_sequence(theory, problem, p.actions).valid for p in found)


def test_groups_from_pddl_texts():
    # (at c) for every cell is one group; (seen c) is not (nothing removes it)
    theory, problem = line_task()
    cells = ["c0", "c1", "c2"]
    assert at_most_one_groups(theory, problem) == [frozenset(f"at_{c}" for c in cells)]
    # two robots' places are not one group
    assert at_most_one_groups(theory, Problem(frozenset({"at_c0", "at_c1"}),
                                              frozenset({"at_c2"}))) == []
