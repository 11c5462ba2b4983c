"""The plan simulator: states, preconditions, interference, goals."""

from __future__ import annotations

from gstl.planning.simulator import interference, simulate, simulate_sequence, step_problems
from gstl.theory import load


def _table(table_setting):
    return load(table_setting / "domain.lp", table_setting / "problem.lp")


def test_paper_plans_reach_the_goals(table_setting):
    theory, problem = _table(table_setting)
    for plan in (["a3", "a2", "a1"], ["a1", "a4", "a3"]):
        run = simulate_sequence(theory, problem, plan)
        assert run.valid, run.problems
        assert problem.goal <= run.states[-1]
    run = simulate_sequence(theory, problem, ["a3", "a2", "a1"])
    assert run.states[1] == {"s1", "s2", "s3star"}
    assert run.states[3] == {"s1star", "s2star", "s3star"}   # s2 gone: a1 adds no s4


def test_missing_precondition_is_reported(table_setting):
    theory, problem = _table(table_setting)
    run = simulate_sequence(theory, problem, ["a1", "a2", "a3"])   # a1 deletes s2, a2 needs it
    assert not run.valid
    assert any("a2 needs s2" in p for p in run.problems)


def test_goals_not_reached(table_setting):
    theory, problem = _table(table_setting)
    run = simulate_sequence(theory, problem, ["a3"])
    assert not run.reached and "do not hold at the end" in run.problems[-1]


def test_one_hand_cannot_do_two_things(table_setting):
    theory, problem = _table(table_setting)
    why = interference(theory.actions["a1"], theory.actions["a3"])
    assert why is not None and "agent hand" in why
    assert not simulate(theory, problem, [{"a1", "a3"}, {"a4"}]).valid


def test_two_hands_share_a_step(table_setting):
    theory, problem = load(table_setting / "two_hands.lp", table_setting / "problem.lp")
    assert simulate(theory, problem, [{"a1_left", "a3_right"}, {"a4_left"}]).valid
    # a1 deletes s2, the precondition of a2: interference even with two hands
    problems = step_problems(theory, problem.init, {"a1_left", "a2_right"}, 1)
    assert problems and "delete s2" in problems[0]


def test_unknown_action(table_setting):
    theory, problem = _table(table_setting)
    run = simulate(theory, problem, [{"fly"}])
    assert "unknown action fly" in run.problems[0]


def test_a1_adds_s4_only_where_s2_held(table_setting):
    theory, problem = _table(table_setting)
    assert "s4" in simulate_sequence(theory, problem, ["a1"]).states[1]
    run = simulate_sequence(theory, problem, ["a3", "a2", "a1"])
    assert "s4" not in run.states[3]          # a2 deleted s2 before a1
    assert not simulate_sequence(theory, problem, ["a3", "a2", "a1", "a4"]).valid


def _cond(name, pre=(), add=(), delete=(), cond=(), agent=None):
    from gstl.theory import Action, ConditionalEffect

    effects = frozenset(ConditionalEffect(t, frozenset(c), positive) for t, c, positive in cond)
    return Action(name, frozenset(pre), frozenset(add), frozenset(delete), agent=agent,
                  conditional=effects)


def test_conditional_effects_interfere_by_what_they_may_do():
    moves = _cond("move", pre=["at_a"], add=["at_b"], delete=["at_a"],
                  cond=[("in_b", ["held"], True), ("in_a", ["held"], False)])
    grab = _cond("grab", add=["held"])
    read = _cond("read", pre=["in_a"], add=["seen"])
    other = _cond("other", add=["x"])
    why = interference(moves, grab)             # grab changes move's condition: order matters
    assert why is not None and "held, a condition" in why
    why = interference(moves, read)             # move may delete in_a, read's precondition
    assert why is not None and "may delete in_a" in why
    assert interference(moves, other) is None
    # the step's effects fire as in the state before it
    from gstl.theory import DomainTheory, Problem

    theory = DomainTheory({t: None for t in ["at_a", "at_b", "in_a", "in_b", "held", "x"]},
                          {a.name: a for a in (moves, other)})
    run = simulate(theory, Problem(frozenset({"at_a", "in_a", "held"}), frozenset({"in_b"})),
                   [{"move", "other"}])
    assert run.valid and run.states[1] == {"at_b", "in_b", "held", "x"}
    run = simulate(theory, Problem(frozenset({"at_a", "in_a"}), frozenset({"in_b"})), [{"move"}])
    assert not run.reached and run.states[1] == {"at_b", "in_a"}


def test_every_order_of_an_executable_step_gives_its_state():
    """The claim behind parallel steps, on random tasks with conditional effects: for every
    executable step in every state, each order of its actions, run one by one, ends in
    apply_step's state."""
    from itertools import permutations

    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    from gstl.planning.reference import executable_steps
    from gstl.planning.simulator import apply_step
    from tests.helpers.tasks import TERMS, tasks

    @settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(tasks(max_actions=5, conditional=True), st.frozensets(st.sampled_from(TERMS)))
    def check(task, state):
        theory, _ = task
        state = state & set(theory.terms)
        for step in executable_steps(theory, state):
            for order in permutations(sorted(step)):
                now = state
                for name in order:
                    now = apply_step(theory, now, [name])
                assert now == apply_step(theory, state, step), (sorted(state), order)

    check()
