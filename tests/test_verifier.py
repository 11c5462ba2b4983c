"""The verifier on the paper's table-setting example: exact numbers, cores, re-checks.

The domain is the paper's with a1's side effect s4 conditional on s2 (``add_if(a1, s4, s2)``,
tests/data/table_setting/conditional.lp): the paper's numbers come out with every effect that
fires encoded.
"""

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
from gstl.planning.spatial import checker_for
from gstl.planning.temporal.constraints import Lin, allen_constraints, eq, ge
from gstl.planning.temporal.solve import least_solution
from gstl.planning.verifier import FEASIBLE, TEMPORAL, UNSUPPORTED, Rule, Verifier
from gstl.space.allen import Allen, relation
from gstl.space.graph import build_signal
from gstl.theory import load, load_durations, with_durations
from tests.helpers.occurrence_checks import assert_sound

PAPER = {  # Section 7.2.2, eq. (smt result)
    "a3": [("s3", 1, 7), ("a3p", 2, 13), ("s3star", 8, 14)],
    "a2": [("s2", 13, 19), ("a2p", 14, 25), ("s2star", 20, 26)],
    "a1": [("s1", 25, 31), ("a1p", 26, 37), ("s1star", 32, 38)],
}


@pytest.fixture(scope="module")
def table():
    from tests.helpers.paths import ROOT

    return load(ROOT / "tests/data/table_setting/conditional.lp",
                ROOT / "asp/table_setting/problem.lp")


def fired_states(theory, problem, steps):
    """Reference simulation with conditional effects: the state before each step, and per
    instance label the (adds, deletes) that fire there; None when a precondition fails."""
    state = frozenset(problem.init)
    states, fired = [state], {}
    for k, step in enumerate(steps, start=1):
        acts = [theory.actions[n] for n in sorted(step)]
        if any(not a.pre <= state for a in acts):
            return None
        effects = {f"{a.name}@{k}": a.effects_in(state) for a in acts}
        fired.update(effects)
        removed = frozenset().union(*(d for _, d in effects.values()))
        added = frozenset().union(*(ad for ad, _ in effects.values()))
        state = (state - removed) | added
        states.append(state)
    return states, fired


def assert_every_effect_encoded(theory, problem, verdict):
    """The schedule's occurrences carry every effect the state simulation says fires."""
    states, fired = fired_states(theory, problem, verdict.steps)
    sched = verdict.schedule
    for a in sched.actions:
        adds, dels = fired[a.label]
        assert (set(a.adds), set(a.deletes)) == (set(adds), set(dels)), a.label
        before = states[a.step - 1]
        removed = set().union(*(d for lab, (_, d) in fired.items()
                                if lab.endswith(f"@{a.step}")))
        for t in adds:
            mine = [o for o in sched.occurrences if o.term == t and o.source == a.label]
            if t in before and t not in removed:  # already held: the occurrence persists
                assert any(o.term == t and o.covers(a.end) for o in sched.occurrences)
            else:
                assert len(mine) == 1, (a.label, t)
        for t in dels:
            if t in before:
                assert [o for o in sched.occurrences if o.term == t and o.ended_by == a.label]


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
    assert "s4" not in occ  # s2 was gone before a1: its conditional effect does not fire
    assert not paper_verdict.notes and not sched.notes


def _signal(schedule):
    n = schedule.length()
    rows = [(t, "cup_1", "cup", 0, 1, 0, 1, 0, 1) for t in range(n)]
    from tests.helpers.paths import ROOT

    ontology = read_ontology(ROOT / "data" / "ontology.txt")
    return build_signal(from_rows(rows), ontology), schedule.term_signals(n)


def recheck(theory, problem, verdict, deadline=None):
    """Independent of the SMT encoding: simulate the order, monitor φ and ψ on term signals."""
    sched = verdict.schedule
    states, _ = fired_states(theory, problem, verdict.steps)
    assert problem.goal <= states[-1]
    assert_every_effect_encoded(theory, problem, verdict)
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
    from tests.helpers.paths import ROOT

    theory, problem = table
    slow = with_durations(theory, load_durations(ROOT / "asp/table_setting/slow_plate.lp"))
    v = Verifier(slow, problem).verify([{"a1"}, {"a4"}, {"a3"}])
    assert v.status == TEMPORAL and v.schedule is None
    assert v.rule is Rule.PSI  # the goals cannot all hold by 40: ψ itself decides
    assert v.reasons[0].startswith("no schedule satisfies the task ψ = <>_[0,40]")
    assert any(c.startswith("task ψ = <>_[0,40]") for c in v.core)
    assert not any("makespan ≤ deadline" in c for c in v.core)
    assert any("duration of a4: 10" in c for c in v.core)
    assert any("a4@2" in c and "move duration" in c for c in v.core)
    assert ("a4", 2) in v.nogood
    # without the deadline: a1 [2,13], a4 [14,35] (10 + 1 + 10), a3 [36,47], s3star to 48
    assert v.relaxed_makespan == 48 and v.relaxed_rule is None
    assert v.summary() == "a1,a4,a3: temporal (rule psi, makespan 48 without the deadline)"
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
    late = Verifier(theory, problem, deadline=37).verify([{"a3"}, {"a2"}, {"a1"}])
    # the goals hold from 32 <= 37, but the hand lets go at 38: the makespan rule decides
    assert not late.feasible and late.rule is Rule.MAKESPAN
    assert any("makespan ≤ deadline" in c for c in late.core)
    assert not any(c.startswith("task ψ") for c in late.core)
    assert late.relaxed_makespan == 38
    paper = Verifier(theory, problem, deadline=37, deadline_reading="psi")
    v = paper.verify([{"a3"}, {"a2"}, {"a1"}])  # the paper's reading: ψ only
    assert v.feasible and v.schedule.makespan == 38 and v.schedule.goal_time <= 37
    assert not paper.verify([{"a3"}, {"a2"}, {"a1"}]).core
    assert Verifier(theory, problem, deadline=31,
                    deadline_reading="psi").verify([{"a3"}, {"a2"}, {"a1"}]).rule is Rule.PSI
    with pytest.raises(GstlError, match="psi or makespan"):
        Verifier(theory, problem, deadline_reading="soon")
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
    for outside in ("<>_[0,40] (s1star | s3star)", "[]_[0,40] s1", "<>_[0,a] s1star",
                    "<>_[0,40] s1star & <>_[0,30] s3star", "<>_[0,40] s1star & !s2"):
        with pytest.raises(GstlError, match="supported: <>_"):
            Verifier(theory, problem, task=parse(outside))
    with pytest.raises(GstlError, match="differ"):
        Verifier(theory, problem, deadline=30, task=parse("<>_[0,40] s1star"))


def test_maintained_term_checked_on_the_schedule(table):
    """□[0,40] s3 (the spoon stays left of the fork): a3 deletes s3, so no schedule; the
    verdict's rule is ψ and the core cites the condition."""
    theory, problem = table
    task = parse("<>_[0,40] (s1star) & []_[0,40] s3")
    keep = Verifier(theory, problem, task=task)
    assert keep.verify([{"a1"}]).feasible
    v = keep.verify([{"a3"}, {"a1"}])
    assert v.rule is Rule.PSI and any("[]_[0,40] s3" in c for c in v.core)
    avoid = Verifier(theory, problem, task=parse("<>_[0,40] s1star & []_[0,40] !s3star"))
    assert avoid.verify([{"a3"}, {"a1"}]).rule is Rule.PSI
    alone = Verifier(theory, problem, task=parse("<>_[0,40] s3star")).verify([{"a3"}])
    assert alone.schedule.makespan == 14  # s3 [1,7], a3p [2,13], s3star [8,14]
    held = Verifier(theory, problem, task=parse("<>_[0,40] s3star & []_[0,9] s3")).verify(
        [{"a3"}])
    s3 = next(o for o in held.schedule.occurrences if o.term == "s3")
    assert (s3.start, s3.end) == (1, 9) and held.schedule.makespan == 16  # a3 waits for 9


def test_no_effect_is_ever_dropped():
    from gstl.planning import temporal, verifier
    from gstl.planning.temporal import encoder

    for module in (temporal, encoder, verifier):
        assert not hasattr(module, "Defeated")
    assert not hasattr(encoder.TemporalEncoder, "_defeater")
    assert not hasattr(verifier.Verifier, "contradicts")


def test_the_unconditional_s4_makes_the_paper_order_spatially_infeasible():
    """As the paper writes it, a1 adds s4 (fork left of empty) in every state: in a3,a2,a1 it
    stands beside s2star (fork left of plate), which nothing deletes. True reasons, both named."""
    from tests.helpers.paths import ROOT

    theory, problem = load(ROOT / "tests/data/table_setting/unconditional.lp",
                           ROOT / "asp/table_setting/problem.lp")
    v = Verifier(theory, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assert v.status == "spatial" and v.rule is Rule.SPATIAL and v.schedule is None
    assert "no layout satisfies s2star and s4 together" in v.reasons[0]
    assert "s4#1 from a1@3, never deleted" in v.reasons[0]
    assert "s2star#1 from a2@2, never deleted" in v.reasons[0]
    timed = Verifier(theory, problem, spatial=False).verify([{"a3"}, {"a2"}, {"a1"}])
    assert timed.feasible and any(o.term == "s4" and o.source == "a1@3"
                                  for o in timed.schedule.occurrences)


def test_a_conditional_effect_that_did_not_fire_supports_nothing(table):
    theory, problem = table
    v = Verifier(theory, problem).verify([{"a3"}, {"a2"}, {"a1"}, {"a4"}])
    assert v.status == UNSUPPORTED and v.rule is Rule.UNSUPPORTED
    assert v.reasons == ["precondition s4 of a4@4 is not supported (a1@3 adds it only when s2 "
                         "held just before it, which was not so)"]
    assert set(v.nogood) == {("a1", 3), ("a4", 4)}


def _random_order(theory, problem, data, max_len=5):
    steps = []
    for _ in range(data.draw(st.integers(1, max_len))):
        states = fired_states(theory, problem, steps)
        ready = sorted(n for n, a in theory.actions.items() if a.pre <= states[0][-1])
        if not ready:
            break
        steps.append({data.draw(st.sampled_from(ready))})
    return steps


@settings(max_examples=10, deadline=None)
@given(st.data())
def test_every_fired_effect_has_its_occurrence(table, data):
    """Random executable orders (no deadline, no goal): a returned schedule carries every
    effect that fires, conditional ones included; a rejection is spatial with the terms."""
    from gstl.theory import Problem

    theory, problem = table
    free = Problem(problem.init, frozenset(), None)
    steps = _random_order(theory, free, data)
    if not steps:
        return
    v = Verifier(theory, free).verify(steps)
    if v.schedule is not None:
        assert_every_effect_encoded(theory, free, v)
        assert_sound(_checker(theory), [v.schedule])
    else:
        assert v.rule is Rule.SPATIAL and "no layout satisfies" in v.reasons[0], v.reasons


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
    from tests.helpers.paths import ROOT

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


# ---------------------------------------------------------------- learned timing bounds

bounds = st.tuples(st.integers(0, 4), st.integers(0, 4)).map(sorted).map(tuple)


@settings(max_examples=40, deadline=None)
@given(bounds, bounds, st.tuples(st.integers(1, 9), st.integers(1, 9)).map(sorted).map(tuple))
def test_overlap_and_hand_duration_bounds_are_read(table, pre, effect, hand):
    """overlap(a3, pre|effect, …) and hand_duration(a3, …) bound the two overlap windows and the
    hand term's length (hi - lo), read back from the schedule; feasible exactly when the
    reference says so: each overlap is at least one step, and the hand term spans both
    overlaps and the step between precondition and effect."""
    from dataclasses import replace

    theory, problem = table
    a3 = replace(theory.actions["a3"], overlap_pre=pre, overlap_effect=effect,
                 hand_duration=hand)
    mined = replace(theory, actions={**theory.actions, "a3": a3})
    v = Verifier(mined, problem, task=parse("<>_[0,100] s3star")).verify([{"a3"}])
    op, oe = max(pre[0], 1), max(effect[0], 1)
    expected = op <= pre[1] and oe <= effect[1] and op + oe + 1 <= hand[1]
    assert v.feasible == expected, v.reasons
    if v.feasible:
        (a,) = v.schedule.actions
        p, h, e = a.windows
        assert (p.role, h.role, e.role) == ("pre", "hand", "effect")
        assert pre[0] <= p.hi - h.lo <= pre[1]
        assert effect[0] <= h.hi - e.lo <= effect[1]
        assert hand[0] <= h.hi - h.lo <= hand[1]
        assert a.duration is None  # duration(a3, 5, 5) is not read, and the verdict says so
        assert v.notes == ["duration of a3 not read: overlap/4 facts bound both of its overlap "
                           "windows"]
    else:
        assert v.rule is Rule.TEMPORAL


def test_one_learned_overlap_leaves_duration_for_the_other(table):
    from dataclasses import replace

    theory, problem = table
    a3 = replace(theory.actions["a3"], overlap_pre=(2, 2))
    mined = replace(theory, actions={**theory.actions, "a3": a3})
    v = Verifier(mined, problem, task=parse("<>_[0,100] s3star")).verify([{"a3"}])
    (a,) = v.schedule.actions
    p, h, e = a.windows
    assert (p.hi - h.lo, h.hi - e.lo, a.duration) == (2, 5, 5)
    assert v.schedule.makespan == 11 and not v.notes  # s3 [1,4], a3p [2,10], s3star [5,11]


def test_time_step_below_one_unit(table):
    """Overlaps learned in seconds (0.4..0.8 s) need a step finer than the default one unit:
    with a tenth of a second the windows and the ε extension keep to it."""
    from dataclasses import replace
    from fractions import Fraction

    theory, problem = table
    a3 = replace(theory.actions["a3"], overlap_pre=(Fraction(2, 5), Fraction(4, 5)),
                 overlap_effect=(Fraction(2, 5), Fraction(4, 5)))
    mined = replace(theory, actions={**theory.actions, "a3": a3})
    task = parse("<>_[0,40] s3star")
    coarse = Verifier(mined, problem, task=task).verify([{"a3"}])
    assert coarse.rule is Rule.TEMPORAL  # an overlap of at least one whole step is needed
    assert any("overlap(a3, pre, …)): 0.4..0.8" in c for c in coarse.core)
    tenth = Fraction(1, 10)
    v = Verifier(mined, problem, task=task, time_step=tenth).verify([{"a3"}])
    (a,) = v.schedule.actions
    p, h, e = a.windows
    assert Fraction(2, 5) <= p.hi - h.lo <= Fraction(4, 5)
    assert Fraction(2, 5) <= h.hi - e.lo <= Fraction(4, 5)
    assert e.lo - p.hi == tenth and e.hi - h.hi == tenth and h.lo - p.lo == tenth
    assert v.schedule.makespan == Fraction(21, 10)  # s3 from 1, a3p [1.1, 2], s3star to 2.1
    with pytest.raises(GstlError, match="positive"):
        Verifier(mined, problem, time_step=0)


def test_verdict_kinds_are_the_kinds_of_its_core(table):
    """The planner reads the kinds of the core's groups (never their names' text): a core that
    hinges on which occurrence supports a precondition gives no nogood."""
    from gstl.planning.temporal import Kind

    theory, problem = table
    slow = with_durations(theory, {"a4": (10, 10)})
    verifier = Verifier(slow, problem)
    steps = [{"a1"}, {"a4"}, {"a3"}]
    v = verifier.verify(steps)
    kinds = {g.name: g.kind for g in verifier.encode([tuple(s) for s in steps]).groups}
    assert v.kinds == {kinds[c] for c in v.core}
    assert Kind.PSI in v.kinds and Kind.MAKESPAN not in v.kinds
    assert {k for k in Kind if k.causal} == {Kind.SUPPORT, Kind.CAUSAL}
