"""The verifier on the paper's table-setting example: exact numbers, cores, re-checks."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.errors import GstlError
from gstl.frames import from_rows
from gstl.logic import parse
from gstl.logic.ast import Always, Until, instantiate
from gstl.monitor import Monitor
from gstl.ontology import read_ontology
from gstl.planning.schedule import hand_chain_ok, holds
from gstl.planning.simulator import simulate
from gstl.planning.spatial import checker_for
from gstl.planning.temporal import Lin, allen_constraints, eq, ge, least_solution
from gstl.planning.verifier import FEASIBLE, TEMPORAL, UNSUPPORTED, Verifier
from gstl.space.allen import Allen, relation
from gstl.space.graph import build_signal
from gstl.theory import load, with_durations
from tests.occurrence_checks import assert_sound

PAPER = {  # Section 7.2.2, eq. (smt result)
    "a3": [("s3", 1, 7), ("a3p", 2, 13), ("s3star", 8, 14)],
    "a2": [("s2", 13, 19), ("a2p", 14, 25), ("s2star", 20, 26)],
    "a1": [("s1", 25, 31), ("a1p", 26, 37), ("s1star", 32, 38)],
}


@pytest.fixture(scope="module")
def table():
    from tests.conftest import ROOT

    return load(ROOT / "asp/table_setting/domain.lp", ROOT / "asp/table_setting/problem.lp")


@pytest.fixture(scope="module")
def paper_verdict(table):
    theory, problem = table
    return Verifier(theory, problem).verify([{"a3"}, {"a2"}, {"a1"}])


def test_paper_schedule_is_reproduced_exactly(paper_verdict):
    assert paper_verdict.status == FEASIBLE
    sched = paper_verdict.schedule
    assert sched.makespan == 38
    for a in sched.actions:
        assert [(w.term, w.lo, w.hi) for w in a.windows] == PAPER[a.action]
    assert [(p["action"], p["start"], p["end"]) for p in sched.plan_json()] == [
        ("a3", 2, 13), ("a2", 14, 25), ("a1", 26, 37)]
    links = {a.action: [(lk.lo, lk.hi) for lk in a.links] for a in sched.actions}
    assert links == {"a3": [(2, 7), (8, 13)], "a2": [(14, 19), (20, 25)],
                     "a1": [(26, 31), (32, 37)]}
    occ = {o.term: (o.start, o.end) for o in sched.occurrences if not o.hand}
    assert occ["s2"] == (1, 19) and occ["s3star"] == (8, None)


def _signal(schedule):
    n = schedule.length()
    rows = [(t, "cup_1", "cup", 0, 1, 0, 1, 0, 1) for t in range(n)]
    from tests.conftest import ROOT

    ontology = read_ontology(ROOT / "data" / "ontology.txt")
    return build_signal(from_rows(rows), ontology), schedule.term_signals(n)


def recheck(theory, problem, verdict, deadline=None):
    """Independent of the SMT encoding: simulate the order, monitor φ and ψ on term signals."""
    sched = verdict.schedule
    assert simulate(theory, problem, verdict.steps).valid
    signal, terms = _signal(sched)
    monitor = Monitor(signal, terms=terms)
    assert hand_chain_ok(sched, terms) == []
    for a in sched.actions:
        formula = parse(theory.actions[a.action].formula)
        inst = instantiate(formula, a.parameters)
        named = Until(tuple(Always(op.interval, parse(w.term))
                            for op, w in zip(inst.operands, a.windows, strict=True)), inst.links)
        assert monitor.holds(named)[0], f"{a.action}: {named}"
        assert holds(named, terms, 0)
    d = problem.deadline if deadline is None else deadline
    goals = " & ".join(sorted(problem.goal))
    psi = parse(f"<>_[0,{d}] ({goals})")
    assert monitor.holds(psi)[0]
    assert holds(psi, terms, 0)
    assert sched.makespan <= d
    assert_sound(_checker(theory), [sched])


_CHECKERS: dict[int, object] = {}


@pytest.fixture(scope="module", autouse=True)
def _close_checkers():
    yield
    for _, checker in _CHECKERS.values():
        checker.close()
    _CHECKERS.clear()


def _checker(theory):
    if id(theory) not in _CHECKERS:
        _CHECKERS[id(theory)] = (theory, checker_for(theory))
    return _CHECKERS[id(theory)][1]


def test_paper_schedule_rechecked_by_monitor_and_simulator(table, paper_verdict):
    recheck(*table, paper_verdict)


def test_slow_plate_makes_a1_a4_a3_infeasible_naming_the_deadline(table):
    theory, problem = table
    slow = with_durations(theory, {"a4": (10, 10)})
    v = Verifier(slow, problem).verify([{"a1"}, {"a4"}, {"a3"}])
    assert v.status == TEMPORAL and v.schedule is None
    assert "deadline 40" in v.reasons[0]
    assert any("duration of a4: 10" in c for c in v.core)
    assert any("a4@2" in c and "move duration" in c for c in v.core)
    assert ("a4", 2) in v.nogood
    again = Verifier(slow, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assert again.feasible and again.schedule.makespan == 38
    assert_sound(_checker(theory), [again.schedule])


def test_every_minimal_candidate_rechecked(table):
    theory, problem = table
    verifier = Verifier(theory, problem)
    for order in ([{"a1"}, {"a3"}, {"a4"}], [{"a1"}, {"a4"}, {"a3"}], [{"a3"}, {"a1"}, {"a4"}]):
        v = verifier.verify(order)
        assert v.feasible and v.schedule.makespan == 38
        recheck(theory, problem, v)


def test_unsupported_precondition(table):
    theory, problem = table
    v = Verifier(theory, problem).verify([{"a2"}, {"a3"}, {"a1"}])  # a2 deletes s3
    assert v.status == UNSUPPORTED
    assert "s3" in v.reasons[0] and "a2@1" in v.reasons[0]
    assert set(v.nogood) == {("a2", 1), ("a3", 2)}


def test_duration_bounds_and_fractions(table):
    theory, problem = table
    ranged = with_durations(theory, {"a3": (2, 5)})
    v = Verifier(ranged, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assert v.feasible and v.schedule.makespan == 32  # a3 takes its minimum, 2
    assert_sound(_checker(theory), [v.schedule])
    half = with_durations(theory, {a: (2.5, 2.5) for a in theory.actions})
    v = Verifier(half, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assert v.feasible and float(v.schedule.makespan) == pytest.approx(23)
    assert_sound(_checker(theory), [v.schedule])


def test_deadline_override_and_no_deadline(table):
    theory, problem = table
    assert not Verifier(theory, problem, deadline=37).verify([{"a3"}, {"a2"}, {"a1"}]).feasible
    v = Verifier(theory, problem, deadline=38).verify([{"a3"}, {"a2"}, {"a1"}])
    assert v.feasible
    assert_sound(_checker(theory), [v.schedule])
    with pytest.raises(GstlError, match="negative"):
        Verifier(theory, problem, deadline=-1)


def test_task_formula(table):
    theory, problem = table
    task = parse("<>_[0,40] (s1star & s3star) & []_[0,5] !s2star")
    v = Verifier(theory, problem, task=task).verify([{"a3"}, {"a2"}, {"a1"}])
    assert v.feasible
    assert_sound(_checker(theory), [v.schedule])
    with pytest.raises(GstlError, match="unknown term"):
        Verifier(theory, problem, task=parse("<>_[0,40] (s1star & nothere)"))


def test_solvers_by_name(table):
    theory, problem = table
    for sat in ("minisat22", "glucose4"):
        v = Verifier(theory, problem, sat_solver=sat).verify([{"a3"}, {"a2"}, {"a1"}])
        assert v.feasible and v.schedule.makespan == 38
        assert_sound(_checker(theory), [v.schedule])
    with pytest.raises(GstlError, match="available: z3"):
        Verifier(theory, problem, smt_solver="nosuch")
    with pytest.raises(GstlError, match="cadical153"):
        Verifier(theory, problem, sat_solver="nosuch")


def test_two_hands_work_in_parallel():
    from tests.conftest import ROOT

    theory, problem = load(ROOT / "asp/table_setting/two_hands.lp",
                           ROOT / "asp/table_setting/problem.lp")
    v = Verifier(theory, problem).verify([{"a1_left", "a3_right"}, {"a4_left"}])
    assert v.feasible
    starts = {a.action: a.start for a in v.schedule.actions}
    assert starts["a1_left"] == starts["a3_right"] == 2  # both hands at once
    assert v.schedule.makespan < 38
    assert hand_chain_ok(v.schedule, v.schedule.term_signals()) == []
    assert_sound(_checker(theory), [v.schedule])


# ---------------------------------------------------------------- the pieces, against references


spans = st.tuples(st.integers(0, 8), st.integers(0, 8)).map(sorted).map(tuple)


@settings(max_examples=200, deadline=None)
@given(spans, spans, st.sampled_from(list(Allen)))
def test_allen_inequalities_match_the_table(x, y, rel):
    values = {"l1": x[0], "h1": x[1], "l2": y[0], "h2": y[1]}
    atoms = allen_constraints(rel, (Lin.of("l1"), Lin.of("h1")), (Lin.of("l2"), Lin.of("h2")))
    sat = all((a.lin.value(values) == 0) if a.eq else (a.lin.value(values) >= 0) for a in atoms)
    if x[0] < x[1] and y[0] < y[1]:
        assert sat == (relation(x, y) is rel)


@settings(max_examples=100, deadline=None)
@given(st.lists(st.tuples(st.integers(0, 2), st.integers(0, 2), st.integers(-3, 4)),
                min_size=1, max_size=6))
def test_least_solution_is_pointwise_least(cons):
    names = [f"x{i}" for i in range(3)]
    atoms = [ge(names[i], names[j], c) for i, j, c in cons if i != j]
    atoms += [ge(8, n) for n in names]  # bounded: brute force over 0..8
    best = least_solution(atoms, names)
    sols = [dict(zip(names, vals, strict=True)) for vals in itertools.product(range(9), repeat=3)
            if all(a.lin.value(dict(zip(names, vals, strict=True))) >= 0 for a in atoms)]
    if not sols:
        assert best is None
    else:
        assert best == {n: min(s[n] for s in sols) for n in names}
        assert best in sols


def test_least_solution_substitutes_fixed_values():
    atoms = [eq("d", 5), eq(Lin.of("h") - Lin.of("l"), "d"), ge("l", 2)]
    assert least_solution(atoms, ["d", "h", "l"]) == {"d": 5, "h": 7, "l": 2}
