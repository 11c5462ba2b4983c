"""The landmark count of sequential mode (encodings/landmarks.lp): what it derives on a one-lift
task, and that it never cuts a horizon that has a plan (random tasks, random predicates)."""

from __future__ import annotations

import clingo
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.landmarks import landmarks
from gstl.planning.proposer import SEQUENTIAL_PHASES, Proposer
from gstl.planning.reference import minimal_horizon
from gstl.theory import DomainTheory, load
from tests.helpers.grounding import ground
from tests.helpers.tasks import tasks

#: One passenger from floor f1 to floor f2, the lift at f0: move, board, move, depart.
LIFT = """
term(lift_f0). term(lift_f1). term(lift_f2). term(boarded). term(served).
action(board). pre(board, lift_f1). add(board, boarded).
action(depart). pre(depart, lift_f2). pre(depart, boarded). add(depart, served).
del(depart, boarded).
action(up_f0_f1). pre(up_f0_f1, lift_f0). add(up_f0_f1, lift_f1). del(up_f0_f1, lift_f0).
action(up_f0_f2). pre(up_f0_f2, lift_f0). add(up_f0_f2, lift_f2). del(up_f0_f2, lift_f0).
action(up_f1_f2). pre(up_f1_f2, lift_f1). add(up_f1_f2, lift_f2). del(up_f1_f2, lift_f1).
action(down_f2_f1). pre(down_f2_f1, lift_f2). add(down_f2_f1, lift_f1). del(down_f2_f1, lift_f2).
init(lift_f0). goal(served).
"""


def grounded(facts: str, horizon: int) -> clingo.Control:
    """The sequential encodings with the driver's landmark facts, grounded as the driver does."""
    theory, problem = load_text(facts)
    return ground(facts + landmarks(theory, problem).facts(str), horizon, SEQUENTIAL_PHASES)


def load_text(facts: str):
    import tempfile
    from pathlib import Path

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "task.lp"
        path.write_text(facts)
        return load(path)


def fact_args(ctl: clingo.Control, name: str, arity: int) -> set[str]:
    return {",".join(str(a) for a in atom.symbol.arguments)
            for atom in ctl.symbolic_atoms.by_signature(name, arity) if atom.is_fact}


def test_the_lift_must_reach_both_floors_and_board_first():
    theory, problem = load_text(LIFT)
    found = landmarks(theory, problem)
    assert found.edges == {("boarded", "served", "root"), ("lift_f2", "served", "root"),
                           ("lift_f1", "boarded", "served")}
    assert found.shares == {"served": 60, "boarded": 60, "lift_f2": 60, "lift_f1": 60}
    assert found.initial == {"served", "boarded", "lift_f2", "lift_f1"}
    ctl = grounded(LIFT, 3)
    # four open landmarks in the initial state: three steps are too few, decided by the grounder
    assert fact_args(ctl, "open_term", 2) >= {"served,0", "boarded,0", "lift_f2,0", "lift_f1,0"}
    ctl.assign_external(clingo.Function("query", [clingo.Number(3)]), True)
    assert ctl.solve().unsatisfiable
    assert ctl.statistics["solving"]["solvers"]["choices"] == 0


def test_first_achievers_and_a_truck_that_must_come_back():
    """A truck at p fetches a package from q and brings it to p: from the start the truck must
    be at q and then at p again, though it is at p now (the count without that: 3 of 4)."""
    task = """
    term(truck_p). term(truck_q). term(pkg_q). term(pkg_in). term(pkg_p).
    action(go_pq). pre(go_pq, truck_p). add(go_pq, truck_q). del(go_pq, truck_p).
    action(go_qp). pre(go_qp, truck_q). add(go_qp, truck_p). del(go_qp, truck_q).
    action(load_q). pre(load_q, truck_q). pre(load_q, pkg_q). add(load_q, pkg_in).
    del(load_q, pkg_q).
    action(load_p). pre(load_p, truck_p). pre(load_p, pkg_p). add(load_p, pkg_in).
    del(load_p, pkg_p).
    action(unload_p). pre(unload_p, truck_p). pre(unload_p, pkg_in). add(unload_p, pkg_p).
    del(unload_p, pkg_in).
    action(unload_q). pre(unload_q, truck_q). pre(unload_q, pkg_in). add(unload_q, pkg_q).
    del(unload_q, pkg_in).
    init(truck_p). init(pkg_q). goal(pkg_p).
    """
    theory, problem = load_text(task)
    found = landmarks(theory, problem)
    # loading at p needs the package at p already: only loading at q comes first
    assert found.initial == {"pkg_p", "pkg_in", "truck_q"}
    assert ("truck_p", "truck_q") in found.again
    ctl = grounded(task, 3)
    assert "truck_p,3" in fact_args(ctl, "again", 2)
    ctl.assign_external(clingo.Function("query", [clingo.Number(3)]), True)
    assert ctl.solve().unsatisfiable
    assert ctl.statistics["solving"]["solvers"]["choices"] == 0
    cand = Proposer(theory, problem, sequential=True).first()
    assert cand.actions() == ("go_pq", "load_q", "go_qp", "unload_p")


def test_the_lift_plan_has_four_steps(tmp_path):
    facts = tmp_path / "lift.lp"
    facts.write_text(LIFT)
    cand = Proposer(*load(facts), sequential=True).first()
    assert cand is not None and cand.actions() == ("up_f0_f1", "board", "up_f1_f2", "depart")


def test_a_conditional_achiever_needs_its_condition():
    """g comes only from push's effect where c holds: c is a landmark of g; make's adds are
    unconditional, so nothing else is; the count then rules out one step."""
    task = """
    term(c). term(g). term(p). term(h).
    action(push). pre(push, p). add_if(push, g, c). add_if(push, h, (c, p)).
    action(make). add(make, c). add(make, p).
    init(p). goal(g).
    """
    theory, problem = load_text(task)
    found = landmarks(theory, problem)
    assert found.edges == {("c", "g", "root"), ("p", "g", "root")}
    assert found.initial == {"g", "c"}
    assert Proposer(theory, problem, sequential=True).first().actions() == ("make", "push")


@st.composite
def labelled_tasks(draw, conditional=False):
    """A random task whose terms carry random PDDL predicates, so groups form at random."""
    theory, problem = draw(tasks(max_actions=5, conditional=conditional))
    heads = {t: draw(st.sampled_from(["p", "q"])) for t in theory.terms}
    extra = tuple(f'pddl_atom({t}, "({heads[t]} {t})").' for t in sorted(theory.terms))
    return DomainTheory(theory.terms, theory.actions, extra=extra), problem


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(labelled_tasks())
def test_the_count_never_cuts_a_horizon_with_a_plan(task):
    theory, problem = task
    expected = minimal_horizon(theory, problem, max_horizon=6, sequential=True)
    cand = Proposer(theory, problem, max_horizon=6, sequential=True).first()
    assert (cand.horizon if cand else None) == expected


@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(labelled_tasks(conditional=True))
def test_the_count_never_cuts_a_horizon_with_conditional_effects(task):
    """Conditional achievers (preconditions plus condition) keep the count sound."""
    test_the_count_never_cuts_a_horizon_with_a_plan.hypothesis.inner_test(task)
