"""The PDDL bridge without the proposer: import, export, external validation, bad input.

A breadth-first search over the imported facts (the simple reference here) must find plans of
the optimal length that unified-planning's validator accepts on the original PDDL.
"""

from __future__ import annotations

import warnings
from collections import deque
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import NoPlan
from gstl.pddl.exporter import export_pddl
from gstl.pddl.importer import import_pddl, pddl_actions, write_facts
from gstl.pddl.validate import validate_sequence, validate_steps
from gstl.theory import Action, ConditionalEffect, DomainTheory, Problem, load
from tests.helpers.pddl import BENCH, DATA, fd_optimal, needs_bench, needs_pddl, own_directory

pytestmark = needs_pddl


def bfs(theory: DomainTheory, problem: Problem, limit: int = 200_000) -> list[str] | None:
    """Shortest sequential plan by breadth-first search over states (sets of terms)."""
    start = frozenset(problem.init)
    parent: dict[frozenset[str], tuple[frozenset[str], str] | None] = {start: None}
    queue = deque([start])
    while queue and len(parent) < limit:
        state = queue.popleft()
        if problem.goal <= state:
            plan = []
            while parent[state] is not None:
                state, name = parent[state]
                plan.append(name)
            return plan[::-1]
        for action in theory.actions.values():
            if action.pre <= state:
                adds, dels = action.effects_in(state)
                nxt = (state - dels) | adds
                if nxt not in parent:
                    parent[nxt] = (state, action.name)
                    queue.append(nxt)
    return None


LIGHTS = """(define (domain lights)
  (:requirements :strips :typing :negative-preconditions :equality)
  (:types lamp)
  (:constants master - lamp)
  (:predicates (on ?l - lamp) (broken ?l - lamp))
  (:action switch-on :parameters (?l - lamp)
    :precondition (and (not (on ?l)) (not (broken ?l)) (on master))
    :effect (on ?l))
  (:action switch-off :parameters (?l ?m - lamp)
    :precondition (and (on ?l) (on ?m) (not (= ?l ?m)))
    :effect (not (on ?l))))
"""
LIGHTS_TASK = """(define (problem two) (:domain lights)
  (:objects l1 l2 l3 - lamp)
  (:init (on master) (on l2) (broken l3))
  (:goal (and (on l1) (not (on l2)))))
"""


@pytest.fixture
def lights(tmp_path):
    (tmp_path / "domain.pddl").write_text(LIGHTS)
    (tmp_path / "task.pddl").write_text(LIGHTS_TASK)
    return tmp_path / "domain.pddl", tmp_path / "task.pddl"


# --------------------------------------------------------------------------- import


@needs_bench
def test_gripper_names_and_way_back():
    domain = BENCH / "gripper" / "domain.pddl"
    grounded = import_pddl(domain, BENCH / "gripper" / "task01.pddl")
    assert grounded.atoms["carry_ball1_left"] == "(carry ball1 left)"
    assert grounded.atoms["at_robby_rooma"] == "(at-robby rooma)"
    assert grounded.actions["pick_ball1_rooma_left"] == "(pick ball1 rooma left)"
    pick = grounded.theory.actions["pick_ball1_rooma_left"]
    # Static type predicates (ball, room, gripper) are gone; the dynamic ones remain.
    assert pick.pre == {"at_ball1_rooma", "at_robby_rooma", "free_left"}
    assert pick.add == {"carry_ball1_left"} and pick.delete == {"at_ball1_rooma", "free_left"}
    assert grounded.problem.goal == {f"at_ball{i}_roomb" for i in range(1, 5)}


def simulate(theory: DomainTheory, state: frozenset[str], plan: list[str]) -> frozenset[str]:
    for name in plan:
        action = theory.actions[name]
        assert action.pre <= state, f"{name} is not applicable"
        state = (state - action.delete) | action.add
    return state


@needs_bench
@pytest.mark.parametrize("domain", ["blocks", "gripper", "logistics", "miconic"])
def test_imported_facts_agree_with_original_pddl(domain, tmp_path):
    """Fast Downward's optimal plan runs on the facts; BFS on the facts finds one as short
    that the validator accepts on the PDDL (BFS only where the state space is small)."""
    folder = BENCH / domain
    task = folder / "task01.pddl"
    grounded = import_pddl(folder / "domain.pddl", task)
    write_facts(grounded, tmp_path / "facts.lp")
    theory, problem = load(tmp_path / "facts.lp")  # the written file reads back through clingo
    assert set(theory.actions) == set(grounded.theory.actions)
    name_of = {text: name for name, text in pddl_actions(theory).items()}
    optimal = [name_of[text] for text in fd_optimal(folder / "domain.pddl", task)]
    assert problem.goal <= simulate(theory, problem.init, optimal)
    if domain == "logistics":
        return
    plan = bfs(theory, problem)
    assert plan is not None and len(plan) == len(optimal)
    texts = [pddl_actions(theory)[a] for a in plan]
    assert validate_sequence(folder / "domain.pddl", task, texts).valid
    assert not validate_sequence(folder / "domain.pddl", task, texts[:-1]).valid


def test_negative_preconditions_compile_to_complements(lights):
    grounded = import_pddl(*lights)
    theory, problem = grounded.theory, grounded.problem
    assert grounded.atoms["not_on_l1"] == "(not (on l1))"
    assert {"not_on_l1", "on_l2", "on_master"} <= problem.init
    assert "not_on_l2" not in problem.init and problem.goal == {"on_l1", "not_on_l2"}
    on = theory.actions["switch_on_l1"]
    assert on.pre == {"not_on_l1", "on_master"} and on.add == {"on_l1"}
    assert on.delete == {"not_on_l1"}
    assert "switch_on_l3" not in theory.actions  # broken: pruned by the grounder
    assert "switch_off_l1_l1" not in theory.actions  # (= ?l ?m) excluded
    plan = bfs(theory, problem)
    assert len(plan) == 2
    verdict = validate_steps(*lights, [[a] for a in plan], grounded.actions)
    assert verdict.valid, verdict.reason


def test_cli_import_writes_facts(lights, tmp_path, capsys):
    out = tmp_path / "facts.lp"
    assert main(["import-pddl", str(lights[0]), str(lights[1]), "-o", str(out),
                 "--problem-out", str(tmp_path / "problem.lp")]) == 0
    theory, problem = load(out, tmp_path / "problem.lp")
    assert "switch_on_l1" in theory.actions and problem.goal == {"on_l1", "not_on_l2"}
    assert "init(" not in out.read_text()


# --------------------------------------------------------------------------- bad input

BASE = """(define (domain d) (:requirements :strips :typing) (:types x)
 (:predicates (p ?a - x) (q ?a - x)) {extra}
 {action})"""
TASK = "(define (problem t) (:domain d) (:objects a b - x) (:init (p a)) (:goal (q a)))"
REFUSED = {
    "disjunctive conditions": ("", "(:action go :parameters (?a - x)"
                                   " :precondition (or (p ?a) (q ?a)) :effect (q ?a))"),
    "universally quantified conditions": ("", "(:action go :parameters (?a - x) :precondition"
                                              " (forall (?b - x) (p ?b)) :effect (q ?a))"),
    "existentially quantified conditions": ("", "(:action go :parameters (?a - x) :precondition"
                                                " (exists (?b - x) (p ?b)) :effect (q ?a))"),
    "numeric fluents": ("(:functions (f ?a - x))", "(:action go :parameters (?a - x) :precondition"
                        " (p ?a) :effect (and (q ?a) (increase (f ?a) 1)))"),
    "durative actions": ("", "(:durative-action go :parameters (?a - x) :duration (= ?duration 2)"
                             " :condition (at start (p ?a)) :effect (at end (q ?a)))"),
    "derived predicates": ("", "(:derived (q ?a - x) (p ?a))"),
}


@pytest.mark.parametrize("feature", sorted(REFUSED))
def test_non_strips_refused_naming_feature(feature, tmp_path, capsys):
    extra, action = REFUSED[feature]
    (tmp_path / "d.pddl").write_text(BASE.format(extra=extra, action=action))
    (tmp_path / "t.pddl").write_text(TASK)
    out = tmp_path / "facts.lp"
    code = main(["import-pddl", str(tmp_path / "d.pddl"), str(tmp_path / "t.pddl"), "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 2 and feature in err and "d.pddl" in err
    assert len(err.strip().splitlines()) == 1 and not out.exists()


def test_syntax_error_names_file_and_line(tmp_path, capsys):
    good = BASE.format(extra="", action="(:action go :parameters (?a - x) :precondition (p ?a)"
                                        " :effect (q ?a))")
    (tmp_path / "d.pddl").write_text(good)
    (tmp_path / "t.pddl").write_text(TASK.replace("(:init (p a))", "(:init (p a)\n\n(:goal"))
    code = main(["import-pddl", str(tmp_path / "d.pddl"), str(tmp_path / "t.pddl"), "-o",
                 str(tmp_path / "f.lp")])
    err = capsys.readouterr().err
    assert code == 2 and "t.pddl, line 3" in err and "syntax error" in err
    (tmp_path / "d.pddl").write_text(good.replace("(:types x)", "(:types x)\n(:predicates"))
    code = main(["import-pddl", str(tmp_path / "d.pddl"), str(tmp_path / "t.pddl"), "-o",
                 str(tmp_path / "f.lp")])
    err = capsys.readouterr().err
    assert code == 2 and "d.pddl, line" in err and len(err.strip().splitlines()) == 1


def test_missing_file_and_bad_annotation(tmp_path, capsys):
    code = main(["import-pddl", str(tmp_path / "nope.pddl"), str(tmp_path / "t.pddl"), "-o",
                 str(tmp_path / "f.lp")])
    assert code == 2 and "nope.pddl" in capsys.readouterr().err
    (tmp_path / "d.pddl").write_text("; gstl: agent(go).\n" + BASE.format(
        extra="", action="(:action go :parameters (?a - x) :precondition (p ?a) :effect (q ?a))"))
    (tmp_path / "t.pddl").write_text(TASK)
    code = main(["import-pddl", str(tmp_path / "d.pddl"), str(tmp_path / "t.pddl"), "-o",
                 str(tmp_path / "f.lp")])
    err = capsys.readouterr().err
    assert code == 2 and "d.pddl, line 1" in err and "annotation" in err


# --------------------------------------------------------------------------- export


def test_table_setting_export_round_trip(table_setting, tmp_path, capsys):
    assert main(["export-pddl", str(table_setting / "domain.lp"),
                 str(table_setting / "problem.lp"), "-o", str(tmp_path)]) == 0
    text = (tmp_path / "domain.pddl").read_text()
    assert "(:action a1" in text and "; gstl: agent(a1, hand)." in text
    grounded = import_pddl(tmp_path / "domain.pddl", tmp_path / "problem.pddl")
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    assert grounded.theory.actions == theory.actions
    assert grounded.theory.terms == theory.terms
    assert (grounded.problem.init, grounded.problem.goal, grounded.problem.deadline) == (
        problem.init, problem.goal, problem.deadline)


def test_pyperplan_solves_exported_table_setting(table_setting, tmp_path):
    """pyperplan reads STRIPS only (no when): the paper's original domain, a1 adding s4 always."""
    from dataclasses import replace

    from pyperplan.planner import search_plan
    from pyperplan.search import breadth_first_search

    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    a1 = theory.actions["a1"]
    strips = replace(theory, actions={**theory.actions, "a1": replace(
        a1, add=a1.add | {"s4"}, conditional=frozenset())})
    domain, task = export_pddl(strips, problem, tmp_path, name="table-setting")
    plan = search_plan(str(domain), str(task), breadth_first_search, None)
    assert plan is not None and len(plan) == len(bfs(strips, problem)) == 3
    assert validate_sequence(domain, task, [op.name for op in plan]).valid


def test_export_error_paths(tmp_path, capsys):
    (tmp_path / "d.lp").write_text("action(a). pre(a, s).\n")
    (tmp_path / "p.lp").write_text("goal(s).\n")
    code = main(["export-pddl", str(tmp_path / "d.lp"), str(tmp_path / "p.lp"), "-o",
                 str(tmp_path / "out")])
    err = capsys.readouterr().err
    assert code == 2 and "undeclared term s" in err and not (tmp_path / "out").exists()


NAMES = st.sampled_from(["s1", "s2", "sA", "and", "at", "x_y", "x-y", "on_a_b", "t9", "goal"])


# --------------------------------------------------------------------------- conditional effects



def fd_blind(domain: Path, task: Path) -> list[str]:
    """Fast Downward's A* with the blind heuristic: optimal, and it supports conditional effects
    (its LM-cut configuration, fast-downward-opt, does not)."""
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        problem = PDDLReader().parse_problem(str(domain), str(task))
    with own_directory(), OneshotPlanner(
            name="fast-downward", params={"fast_downward_search_config": "astar(blind())"}
    ) as planner:
        result = planner.solve(problem)
    return [f"({' '.join([a.action.name, *(str(p) for p in a.actual_parameters)])})"
            for a in result.plan.actions]


def test_briefcase_when_and_forall_become_conditional_facts():
    domain, task = DATA / "briefcase" / "domain.pddl", DATA / "briefcase" / "task01.pddl"
    grounded = import_pddl(domain, task)
    move = grounded.theory.actions["move_home_office"]
    assert move.pre == {"at_b_home"} and move.add == {"at_b_office"}
    assert {(e.term, tuple(e.condition), e.positive) for e in move.conditional} == {
        ("at_paper_office", ("in_paper",), True), ("at_paper_home", ("in_paper",), False),
        ("at_pen_office", ("in_pen",), True), ("at_pen_home", ("in_pen",), False)}
    assert grounded.theory.actions["put_in_pen_home"].pre >= {"not_in_pen"}   # the complement
    plan = bfs(grounded.theory, grounded.problem)
    assert len(plan) == len(fd_blind(domain, task)) == 7
    assert validate_sequence(domain, task, [grounded.actions[a] for a in plan]).valid


def test_negative_conditions_read_the_complement():
    domain, task = DATA / "lights" / "domain.pddl", DATA / "lights" / "task01.pddl"
    grounded = import_pddl(domain, task)
    toggle = grounded.theory.actions["toggle_l1"]
    assert {(e.term, tuple(e.condition), e.positive) for e in toggle.conditional} == {
        ("on_l1", ("not_on_l1",), True), ("not_on_l1", ("not_on_l1",), False),
        ("on_l1", ("on_l1",), False), ("not_on_l1", ("on_l1",), True)}
    plan = bfs(grounded.theory, grounded.problem)
    assert len(plan) == len(fd_blind(domain, task)) == 2
    assert validate_sequence(domain, task, [grounded.actions[a] for a in plan]).valid


def test_adding_and_deleting_a_negated_atom_together_is_refused(tmp_path, capsys):
    action = ("(:action go :parameters (?a - x) :precondition (p ?a)"
              " :effect (and (not (p ?a)) (when (q ?a) (p ?a))))"
              " (:action mk :parameters (?a - x) :precondition (p ?a) :effect (q ?a))")
    (tmp_path / "d.pddl").write_text(BASE.format(extra="", action=action).replace(
        ":strips", ":strips :conditional-effects :negative-preconditions"))
    (tmp_path / "t.pddl").write_text(TASK.replace("(:goal (q a))", "(:goal (not (p a)))"))
    code = main(["import-pddl", str(tmp_path / "d.pddl"), str(tmp_path / "t.pddl"), "-o",
                 str(tmp_path / "f.lp")])
    err = capsys.readouterr().err
    assert code == 2 and "may both add and delete (p a)" in err and "d.pddl" in err
    assert not (tmp_path / "f.lp").exists()


def test_export_writes_when(table_setting, tmp_path):
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    domain, task = export_pddl(theory, problem, tmp_path)
    text = domain.read_text()
    assert ":conditional-effects" in text and "(when (and (s2)) (s4))" in text
    plan = fd_blind(domain, task)
    assert len(plan) == 3 and validate_sequence(domain, task, plan).valid


@st.composite
def strips_tasks(draw, conditional=False):
    terms = draw(st.lists(NAMES, min_size=2, max_size=6, unique=True))
    subsets = st.frozensets(st.sampled_from(terms), max_size=3)
    actions = {}
    for i in range(draw(st.integers(1, 5))):
        pre, add, delete = draw(subsets), draw(subsets), draw(subsets)
        effects = frozenset()
        if conditional:
            effects = draw(st.frozensets(st.builds(
                ConditionalEffect, st.sampled_from(terms),
                st.frozensets(st.sampled_from(terms), min_size=1, max_size=2), st.booleans()),
                max_size=2))
        if pre or add or delete or effects:
            actions[f"a{i}"] = Action(f"a{i}", pre, add, delete, conditional=effects)
    if not actions:
        actions["a0"] = Action("a0", frozenset(), frozenset(terms[:1]), frozenset())
    init = draw(subsets)
    goal = draw(st.frozensets(st.sampled_from(terms), min_size=1, max_size=3))
    return DomainTheory(dict.fromkeys(terms), actions), Problem(init, goal)


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(strips_tasks())
def test_export_import_keeps_optimal_plans(tmp_path, task):
    """Export + re-import may prune unreachable actions and static atoms, never plans."""
    theory, problem = task
    domain, pddl_task = export_pddl(theory, problem, tmp_path)
    reference = bfs(theory, problem)
    try:
        grounded = import_pddl(domain, pddl_task)
    except NoPlan:  # the grounder proved a goal unreachable
        assert reference is None
        return
    again = bfs(grounded.theory, grounded.problem)
    assert (reference is None) == (again is None)
    if reference is not None:
        assert len(again) == len(reference)
        assert validate_sequence(domain, pddl_task, [grounded.actions[a] for a in again]).valid


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(strips_tasks(conditional=True))
def test_export_import_keeps_optimal_plans_with_when(tmp_path, task):
    """Conditional effects survive export (when) and import (add_if/del_if): the optimal length
    is kept and unified-planning's validator accepts the re-imported plan on the exported PDDL."""
    test_export_import_keeps_optimal_plans.hypothesis.inner_test(tmp_path, task)


@pytest.mark.parametrize("name", ["briefcase", "lights"])
def test_proposed_plans_with_when_pass_the_validator(name):
    """Every candidate at the minimal horizon, sequential and parallel, is valid in the simulator
    and for unified-planning on the original PDDL (each parallel step in two orders); the
    sequential optimum is Fast Downward's, the parallel one the breadth-first reference's."""
    from gstl.planning.proposer import Proposer
    from gstl.planning.reference import minimal_horizon
    from gstl.planning.simulator import simulate as run

    domain, task = DATA / name / "domain.pddl", DATA / name / "task01.pddl"
    grounded = import_pddl(domain, task)
    optimum = len(fd_blind(domain, task))
    for sequential in (True, False):
        found = Proposer(grounded.theory, grounded.problem, sequential=sequential).all_minimal()
        expected = optimum if sequential else minimal_horizon(
            grounded.theory, grounded.problem, max_horizon=optimum)
        assert found and {c.horizon for c in found} == {expected}
        for cand in found:
            assert run(grounded.theory, grounded.problem, cand.steps).valid
            verdict = validate_steps(domain, task, cand.steps, grounded.actions)
            assert verdict.valid, (str(cand), verdict.reason)


def test_conjunctive_negative_condition_round_trips_through_the_facts(tmp_path):
    """(when (and (p ?a) (not (q ?a))) ...) becomes add_if(go_a, r_a, (not_q_a, p_a)); the facts
    written by import-pddl load back to the same theory, and export writes the when again."""
    domain = tmp_path / "d.pddl"
    domain.write_text(
        "(define (domain d) (:requirements :strips :typing :conditional-effects"
        " :negative-preconditions) (:types x) (:predicates (p ?a - x) (q ?a - x) (r ?a - x))"
        " (:action go :parameters (?a - x) :precondition (and)"
        "  :effect (and (q ?a) (when (and (p ?a) (not (q ?a))) (r ?a))))"
        " (:action mk :parameters (?a - x) :precondition (and) :effect (p ?a)))")
    task = tmp_path / "t.pddl"
    task.write_text("(define (problem t) (:domain d) (:objects a - x) (:init)"
                    " (:goal (r a)))")
    grounded = import_pddl(domain, task)
    go = grounded.theory.actions["go_a"]
    assert {(e.term, e.condition, e.positive) for e in go.conditional} == {
        ("r_a", frozenset({"p_a", "not_q_a"}), True)}
    assert go.add == {"q_a"} and go.delete == {"not_q_a"}
    write_facts(grounded, tmp_path / "facts.lp")
    assert "add_if(go_a, r_a, (not_q_a, p_a))." in (tmp_path / "facts.lp").read_text()
    theory, problem = load(tmp_path / "facts.lp")
    assert theory.actions == grounded.theory.actions and problem.goal == {"r_a"}
    plan = bfs(theory, problem)
    assert plan == ["mk_a", "go_a"]
    assert validate_sequence(domain, task, [grounded.actions[a] for a in plan]).valid
    out, pddl_task = export_pddl(theory, problem, tmp_path / "out")
    assert "(when (and (not_q_a) (p_a)) (r_a))" in out.read_text()
    assert len(fd_blind(out, pddl_task)) == 2


COSTS = """(define (domain c) (:requirements :strips :typing :action-costs) (:types x)
 (:predicates (p ?a - x) (q ?a - x) (r ?a - x)) (:functions (total-cost) - number)
 (:action one :parameters (?a - x) :precondition (p ?a)
   :effect (and (q ?a) (increase (total-cost) {one})))
 (:action two :parameters (?a - x) :precondition (p ?a)
   :effect (and (r ?a) {two}))
 (:action three :parameters (?a - x) :precondition (r ?a)
   :effect (and (q ?a) (not (p ?a)) (increase (total-cost) {one}))))"""
COST_TASK = ("(define (problem t) (:domain c) (:objects a b - x) (:init (p a) (p b)"
             " (= (total-cost) 0)) (:goal (and (q a) (q b))) (:metric minimize (total-cost)))")


@pytest.mark.parametrize("cost", [1, 3])
def test_uniform_action_costs_plan_for_the_fewest_actions(cost, tmp_path, capsys):
    """Every action costs the same: the fewest actions are a cheapest plan, so the metric is
    read and dropped; the shortest plan is as long as Fast Downward's cost-optimal one (A* on
    the task with its metric), and passes unified-planning's validator."""
    domain, task = tmp_path / "d.pddl", tmp_path / "t.pddl"
    domain.write_text(COSTS.format(one=cost, two=f"(increase (total-cost) {cost})"))
    task.write_text(COST_TASK)
    out = tmp_path / "f.lp"
    assert main(["import-pddl", str(domain), str(task), "-o", str(out), "--json"]) == 0
    assert f'"action_cost": {cost}' in capsys.readouterr().out
    grounded = import_pddl(domain, task)
    assert grounded.action_cost == cost
    plan = bfs(grounded.theory, grounded.problem)
    assert len(plan) == 2
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        problem = PDDLReader().parse_problem(str(domain), str(task))  # the metric kept
        assert problem.quality_metrics
        with own_directory(), OneshotPlanner(name="fast-downward-opt") as planner:
            optimal = planner.solve(problem).plan
    assert len(optimal.actions) == len(plan)  # FD minimised cost = cost x length
    assert validate_sequence(domain, task, [grounded.actions[a] for a in plan]).valid


@pytest.mark.parametrize(("one", "two", "named"), [
    (1, "(increase (total-cost) 2)", "one costs 1, three costs 1, two costs 2"),
    (1, "", "two costs 0"),  # no increase: the default cost 0
    (0, "(increase (total-cost) 0)", "one costs 0"),
])
def test_other_action_costs_are_refused(one, two, named, tmp_path, capsys):
    domain, task = tmp_path / "d.pddl", tmp_path / "t.pddl"
    domain.write_text(COSTS.format(one=one, two=two))
    task.write_text(COST_TASK)
    out = tmp_path / "f.lp"
    assert main(["import-pddl", str(domain), str(task), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "action costs differ or are not positive" in err and named in err, err
    assert "d.pddl" in err and len(err.strip().splitlines()) == 1 and not out.exists()


@pytest.mark.parametrize(("task", "expected"), [
    ("(define (problem p) (:domain elsewhere) (:objects a - x) (:init (p a)) (:goal (q a)))",
     "t.pddl, line 1: the task is for domain elsewhere, but the domain file defines d"),
    ("(define (problem p) (:domain d) (:objects a - y) (:init (p a)) (:goal (q a)))",
     "t.pddl: PDDL syntax error: 'y' is not declared (no such type, predicate or object)"),
])
def test_task_of_another_domain_or_undeclared_type_is_refused(task, expected, tmp_path,
                                                               capsys):
    (tmp_path / "d.pddl").write_text(BASE.format(
        extra="", action="(:action go :parameters (?a - x) :precondition (p ?a) :effect (q ?a))"))
    (tmp_path / "t.pddl").write_text(task)
    out = tmp_path / "f.lp"
    assert main(["import-pddl", str(tmp_path / "d.pddl"), str(tmp_path / "t.pddl"), "-o",
                 str(out)]) == 2
    err = capsys.readouterr().err
    assert expected in err and len(err.strip().splitlines()) == 1 and not out.exists(), err
