"""Unit tests of the encodings themselves, with plain clingo calls (no Python driver)."""

from __future__ import annotations

import clingo
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.proposer import PHASES, SEQUENTIAL_PHASES, conditional_facts, planning_facts
from gstl.planning.reference import executable_steps
from gstl.planning.simulator import apply_step
from gstl.theory import load
from tests.helpers.grounding import ground
from tests.helpers.tasks import tasks


def facts(ctl: clingo.Control, name: str, level: int | None = None) -> set[tuple[str, ...]]:
    """Atoms name(...) that the grounder derived as facts, without their level (the only
    number among the arguments)."""
    out = set()
    for atom in ctl.symbolic_atoms:
        sym = atom.symbol
        if sym.name != name:
            continue
        at = [i for i, a in enumerate(sym.arguments) if a.type == clingo.SymbolType.Number][0]
        if level is None or sym.arguments[at].number == level:
            assert atom.is_fact, f"{sym} should be computed by the grounder, not guessed"
            out.add(tuple(str(a) for i, a in enumerate(sym.arguments) if i != at))
    return out


@pytest.fixture
def table(table_setting) -> str:
    """The paper's task as the driver passes it (add_if(a1, s4, s2) normalised)."""
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    return planning_facts(theory, problem) + conditional_facts(theory)


def no_hand(text: str) -> str:
    return "\n".join(line.replace("agent(", "% agent(") for line in text.splitlines())


def test_levels_grow_with_noop_persistence(table):
    ctl = ground(table, 2)
    assert facts(ctl, "term_at", 0) == {("s1",), ("s2",), ("s3",)}
    assert facts(ctl, "action_at", 1) == {("a1",), ("a2",), ("a3",)}     # no s4 yet for a4
    assert facts(ctl, "action_at", 2) == {("a1",), ("a2",), ("a3",), ("a4",)}
    assert {("s1",), ("s2",), ("s3",)} <= facts(ctl, "term_at", 2)       # still there: no-ops
    assert facts(ctl, "new_term", 1) == {("s1star",), ("s2star",), ("s3star",), ("s4",)}


def test_action_mutexes_follow_the_definitions(table):
    ctl = ground(no_hand(table), 2)
    because = {(a, b, r) for a, b, r in facts(ctl, "action_mutex_because", 2) if a < b}
    assert because == {("a1", "a2", "interference"),            # a1 deletes s2, a2 needs it
                       ("a2", "a3", "interference"),            # a2 deletes s3, a3 needs it
                       ("a1", "a4", "inconsistent_effects"),    # a1 adds s4, a4 deletes it
                       ("a1", "a4", "competing_needs"),         # s1 and s4 mutex at level 1
                       ("a2", "a4", "competing_needs")}         # s2 and s4 mutex at level 1
    # the paper lists a3-a4 as mutex; by the definitions only the shared hand makes it so
    with_hand = ground(table, 2)
    assert ("a3", "a4", "same_agent") in facts(with_hand, "action_mutex_because", 2)


def test_term_mutexes(table):
    ctl = ground(table, 2)
    level1 = facts(ctl, "term_mutex", 1)
    assert {("s1star", "s2star"), ("s2star", "s3star"), ("s1star", "s3star")} <= level1
    assert ("s2star", "s3") in level1           # why {a1, noop, a3} fails at level 2
    assert facts(ctl, "goal_mutex", 1) and not facts(ctl, "goal_mutex", 2)
    # s2star and s4: a1 adds s4 only where s2 held, a2 (the other way to s2star) deletes s2,
    # and a4 (the third) deletes s4 -- no state has both
    assert facts(ctl, "term_mutex", 2) == {("s1", "s1star"), ("s1", "s4"), ("s1star", "s2"),
                                           ("s2", "s2star"), ("s2", "s4"), ("s3", "s3star"),
                                           ("s2star", "s4")}


def test_level_off(table):
    ctl = ground(table, 4)
    assert facts(ctl, "level_off", 3) == {()} and not facts(ctl, "level_off", 2)
    assert facts(ctl, "goals_nonmutex", 2) == {()}   # the paper's test passes at level 2,
    assert facts(ctl, "short_of_capacity", 2) == {()}   # but one hand needs three levels
    assert facts(ctl, "goals_ready", 3) == {()} and not facts(ctl, "goals_ready", 2)


def models(ctl: clingo.Control, horizon: int) -> list[list[str]]:
    ctl.assign_external(clingo.Function("query", [clingo.Number(horizon)]), True)
    out: list[list[str]] = []
    ctl.solve(on_model=lambda m: out.append(sorted(str(s) for s in m.symbols(shown=True))))
    return sorted(out)


def test_extraction_at_horizon_two_and_three(table):
    assert models(ground(table, 2), 2) == []
    assert models(ground(table, 3), 3) == sorted([
        ["do(a1,3)", "do(a2,2)", "do(a3,1)"], ["do(a1,1)", "do(a3,3)", "do(a4,2)"],
        ["do(a1,1)", "do(a3,2)", "do(a4,3)"], ["do(a1,2)", "do(a3,1)", "do(a4,3)"]])
    # without the one-hand restriction a1 and a3 share the first step
    assert ["do(a1,1)", "do(a3,1)", "do(a4,2)"] in models(ground(no_hand(table), 2), 2)


def test_sequential_encoding_has_no_action_pairs(table):
    ctl = ground(no_hand(table), 3, SEQUENTIAL_PHASES)
    assert not facts(ctl, "action_mutex")
    found = models(ctl, 3)
    assert found and all(len({a.split(",")[1] for a in m}) == 3 for m in found)
    # the same plans as backward extraction with one action per level
    assert found == models(ground(table, 3), 3)


def test_sequential_graph_is_computed_not_guessed(table):
    ctl = ground(no_hand(table), 3, SEQUENTIAL_PHASES)
    for name in ("term_at", "action_at", "term_mutex", "goals_ready"):
        assert facts(ctl, name)         # facts() asserts each atom is a fact


IDLE = """term(p). term(q). term(r). action(make_p). action(make_q). action(make_r).
add(make_p, p). add(make_q, q). pre(make_r, p). add(make_r, r). del(make_r, p).
init(q). goal(r)."""


def test_any_plan_switches_relevance_off():
    """At horizon 3 the only valid plans have an idle action (make_q re-adds q, or make_p
    after make_r): relevant extraction finds none, any valid plan counts under any_plan."""
    ctl = ground(IDLE, 3, SEQUENTIAL_PHASES)
    assert models(ground(IDLE, 2, SEQUENTIAL_PHASES), 2) == [["do(make_p,1)", "do(make_r,2)"]]
    assert models(ctl, 3) == []
    ctl.assign_external(clingo.Function("any_plan"), True)
    with ctl.solve(yield_=True) as handle:
        plan = sorted(str(s) for s in handle.model().symbols(shown=True))
    assert len(plan) == 3 and any(a.startswith("do(make_r,") for a in plan)


def test_feedback_parts(table):
    ctl = ground(table, 3)
    ctl.add("feedback_1", [], "forbidden(1, a3, 1). forbidden(1, a2, 2). forbidden(1, a1, 3).")
    ctl.ground([("feedback_1", []), ("forbid", [clingo.Number(1), clingo.Number(3)])])
    ctl.add("feedback_2", [], "nogood_atom(2, a1, 1). nogood_atom(2, a4, 2).")
    ctl.ground([("feedback_2", []), ("nogood", [clingo.Number(2)])])
    assert models(ctl, 3) == sorted([["do(a1,1)", "do(a3,2)", "do(a4,3)"],
                                     ["do(a1,2)", "do(a3,1)", "do(a4,3)"]])


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tasks(max_actions=5, conditional=True), st.booleans())
def test_conditional_graph_is_computed_and_sound(task, sequential):
    """With conditional effects the graph stays stratified (every term_at, action_at,
    effect_at, term_mutex is a fact before solving), and no state that some plan reaches in k
    steps (breadth-first, the simulator's semantics) lacks a term of level k or holds a mutex
    pair of level k."""
    theory, problem = task
    horizon = 3
    ctl = ground(planning_facts(theory, problem) + conditional_facts(theory), horizon,
                 SEQUENTIAL_PHASES if sequential else PHASES)
    levels = {k: {t for (t,) in facts(ctl, "term_at", k)} for k in range(horizon + 1)}
    mutexes = {k: facts(ctl, "term_mutex", k) for k in range(horizon + 1)}
    for name in ("action_at", "effect_at"):
        facts(ctl, name)
    frontier = {frozenset(problem.init)}
    for k in range(horizon + 1):
        for state in frontier:
            assert state <= levels[k], (k, sorted(state))
            assert not {(a, b) for a in state for b in state} & mutexes[k], (k, sorted(state))
        frontier = {apply_step(theory, state, step) for state in frontier
                    for step in executable_steps(theory, state, sequential)}


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(tasks(max_actions=5, conditional=True))
def test_action_mutexes_are_the_simulators_interference(task):
    """Apart from competing needs (which no state holding both preconditions meets), two actions
    of a level are mutex exactly when the simulator says they cannot share a step."""
    from gstl.planning.simulator import interference

    theory, problem = task
    ctl = ground(planning_facts(theory, problem) + conditional_facts(theory), 3)
    static = {"inconsistent_effects", "interference", "changes_condition", "same_agent"}
    reasons = facts(ctl, "action_mutex_because")
    for k in range(1, 4):
        present = sorted(a for (a,) in facts(ctl, "action_at", k))
        for i, a in enumerate(present):
            for b in present[i + 1:]:
                encoded = any((x, y, r) in reasons for x, y in ((a, b), (b, a)) for r in static)
                why = interference(theory.actions[a], theory.actions[b])
                assert encoded == (why is not None), (a, b, why)
