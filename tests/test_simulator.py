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
