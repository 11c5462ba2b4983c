"""The greedy best-first search (gstl/planning/greedy.py) against breadth-first search on random
small tasks, conditional effects included: a plan iff one exists, every plan valid; successors
those of the simulator; the same plans and work under another hash seed; in the satisficing
search, its plans are shortened by the solver and it stays off where the program has more
rules than the theory."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.planning.greedy import GreedySearch
from gstl.planning.satisficing import Satisficer
from gstl.planning.simulator import apply_step
from gstl.planning.validation import simulate_steps
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.hash_seed import outputs_under_hash_seeds
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl
from tests.helpers.tasks import optimal_length, strips_tasks, tasks

SETTINGS = settings(max_examples=150, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def valid(theory, problem, plan) -> bool:
    _, failures = simulate_steps(theory, problem, [[a] for a in plan])
    return not failures


def check_search(theory, problem, slices, preferred=True, deferred=True):
    best = optimal_length(theory, problem)
    search = GreedySearch(theory, problem, preferred=preferred, deferred=deferred)
    for work in slices:
        search.run(work)
        assert not (search.exhausted and best is not None)
    search.run(math.inf)                 # to the end: a plan, or proof that none exists
    if best is None:
        assert search.plan is None and search.exhausted
    else:
        assert search.plan is not None and not search.exhausted
        assert len(search.plan) >= best and valid(theory, problem, search.plan)


@SETTINGS
@given(strips_tasks(), st.lists(st.integers(0, 300), max_size=4), st.booleans(),
       st.booleans())
def test_a_plan_iff_one_exists(task, slices, preferred, deferred):
    check_search(*task, slices, preferred, deferred)


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.lists(st.integers(0, 300), max_size=4),
       st.booleans())
def test_conditional_effects_plan_iff_one_exists(task, slices, deferred):
    check_search(*task, slices, deferred=deferred)


@SETTINGS
@given(tasks(max_actions=5, conditional=True), st.data())
def test_successors_are_the_simulators(task, data):
    theory, problem = task
    search = GreedySearch(theory, problem)
    terms = sorted(search.id)
    state = frozenset(data.draw(st.sets(st.sampled_from(terms))))
    bits = search.state_of(state)
    applicable = [search.actions[i][0] for i in search.applicable(bits)]
    assert applicable == [a.name for a in theory.actions.values() if a.pre <= state]
    for i in search.applicable(bits):
        name = search.actions[i][0]
        assert search.terms_of(search.successor(bits, i)) == apply_step(theory, state, [name])


def test_dead_ends_are_pruned_and_none_proves_no_plan():
    # b is never made true again once c is: every state after "spoil" is a dead end
    actions = {"spoil": Action("spoil", frozenset({"a"}), frozenset({"c"}), frozenset({"a"})),
               "need": Action("need", frozenset({"a", "b"}), frozenset({"g"}), frozenset()),
               "make": Action("make", frozenset({"a"}), frozenset({"b"}), frozenset())}
    theory = DomainTheory({t: None for t in "abcg"}, actions)
    search = GreedySearch(theory, Problem(frozenset({"a"}), frozenset({"g"})))
    search.run(math.inf)
    assert search.plan == ("make", "need")
    # without "make": no plan, and the search says so
    theory = DomainTheory({t: None for t in "abcg"},
                          {k: v for k, v in actions.items() if k != "make"})
    search = GreedySearch(theory, Problem(frozenset({"a"}), frozenset({"g"})))
    search.run(math.inf)
    assert search.plan is None and search.exhausted
    found = Satisficer(theory, Problem(frozenset({"a"}), frozenset({"g"})), time_limit=60).run()
    assert found == []


# ---- in the satisficing search


def _detour_task() -> tuple[DomainTheory, Problem]:
    """The goal g in one action (``bad``) or three (``s1``, ``s2``, ``s3``)."""
    a = {"bad": Action("bad", frozenset({"p"}), frozenset({"g"}), frozenset()),
         "s1": Action("s1", frozenset({"p"}), frozenset({"q"}), frozenset()),
         "s2": Action("s2", frozenset({"q"}), frozenset({"r"}), frozenset()),
         "s3": Action("s3", frozenset({"r"}), frozenset({"g"}), frozenset())}
    return (DomainTheory({t: None for t in "pqrg"}, a),
            Problem(frozenset({"p"}), frozenset({"g"})))


def test_an_extra_encoding_banning_an_action_is_respected(tmp_path):
    theory, problem = _detour_task()
    ban = tmp_path / "ban.lp"
    ban.write_text("#program step(t).\n:- do(bad, t).\n")
    search = Satisficer(theory, problem, time_limit=60, extra_encodings=[ban])
    found = search.run()
    assert search.greedy_search is None          # the driver search models the theory only
    assert found and all("bad" not in p.actions for p in found)
    assert found[-1].actions == ("s1", "s2", "s3")
    # without the ban the greedy search finds the one-action plan first
    search = Satisficer(theory, problem, time_limit=60)
    found = search.run()
    assert found[0].source == "greedy" and found[-1].actions == ("bad",)


def test_cli_no_greedy(tmp_path, capsys):
    theory, problem = _detour_task()
    from gstl.theory import write_problem, write_theory

    write_theory(theory, tmp_path / "d.lp")
    write_problem(problem, tmp_path / "p.lp")
    args = ["propose", str(tmp_path / "d.lp"), str(tmp_path / "p.lp")]
    assert main([*args, "--satisficing", "--no-greedy", "--json"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert '"source": "greedy"' not in "".join(lines) and '"source": "solver"' in lines[0]
    assert main([*args, "--no-greedy"]) == 2            # needs --satisficing
    assert "needs --satisficing" in capsys.readouterr().err


@needs_bench
@needs_pddl
def test_the_solver_shortens_the_greedy_plan():
    from gstl.pddl.importer import import_pddl

    g = import_pddl(BENCH / "gripper" / "domain.pddl", BENCH / "gripper" / "task01.pddl")
    search = Satisficer(g.theory, g.problem, time_limit=120)
    found = search.run()
    assert found[0].source == "greedy" and found[0].length == 13   # h^FF's plan, not optimal
    assert found[-1].length == 11 and search.stopped == "optimal"
    assert all(valid(g.theory, g.problem, p.actions) for p in found)
    assert [p.length for p in found] == sorted({p.length for p in found}, reverse=True)


@needs_bench
@needs_pddl
def test_the_plan_and_the_work_do_not_depend_on_the_hash_seed():
    # sets of strings iterate in another order under another PYTHONHASHSEED: the search's
    # expansions, its work and its plan must not follow them (sokoban task02: a few hundred
    # expansions, ties among equal h)
    script = """if True:
        from gstl.planning.greedy import GreedySearch
        from gstl.pddl.importer import import_pddl
        from tests.helpers.pddl import BENCH
        g = import_pddl(BENCH / "sokoban" / "domain.pddl", BENCH / "sokoban" / "task02.pddl")
        s = GreedySearch(g.theory, g.problem)
        s.run(float("inf"))
        print(s.plan, s.expanded, s.evaluated, s.work)
    """
    outputs = outputs_under_hash_seeds(script)
    assert len(outputs) == 1 and "None" not in outputs.pop()


@pytest.mark.parametrize("deferred", [True, False])
def test_preferred_operators_come_from_the_relaxed_plan(deferred):
    # from p, the relaxed plan is s1, s2, s3 or bad: one preferred action applicable in p
    theory, problem = _detour_task()
    search = GreedySearch(theory, problem, deferred=deferred)
    h, preferred = search._evaluate(search.state_of(problem.init))
    assert h == 1 and [search.actions[i][0] for i in preferred] == ["bad"]


def test_a_relaxed_conditional_effect_needs_its_condition():
    # g comes only from a's effect when c, and nothing makes c true: a dead end at the start
    from gstl.theory import ConditionalEffect

    a = Action("a", frozenset(), frozenset({"p"}), frozenset(),
               conditional=frozenset({ConditionalEffect("g", frozenset({"c"}))}))
    make = Action("make", frozenset({"p"}), frozenset({"c"}), frozenset())
    for actions, h in (({"a": a}, None), ({"a": a, "make": make}, 2)):
        theory = DomainTheory({t: None for t in "cgp"}, actions)
        search = GreedySearch(theory, Problem(frozenset(), frozenset({"g"})))
        assert search._evaluate(search.state_of(()))[0] == h
