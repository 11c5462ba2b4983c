"""The plan validator: verified plans pass, each kind of broken plan fails naming its rule."""

from __future__ import annotations

import dataclasses
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from gstl.planning.loop import Planner
from gstl.planning.schedule import Schedule
from gstl.planning.validation import InvalidPlan, recheck, validate
from gstl.planning.verifier import Verifier
from gstl.theory import Action, ConditionalEffect, DomainTheory, Problem, load, with_durations
from tests.helpers.paths import ROOT
from tests.helpers.pddl import needs_pddl
from tests.helpers.recheck import RECHECKED

TABLE = ROOT / "asp" / "table_setting"
BENCH = Path("/work/shared/benchmarks/pddl")


@pytest.fixture(scope="module")
def table():
    return load(TABLE / "domain.lp", TABLE / "problem.lp")


@pytest.fixture(scope="module")
def paper(table):
    theory, problem = table
    verdict = Verifier(theory, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assert verdict.feasible
    return verdict


def rules(validation) -> set[str]:
    return {f.rule for f in validation.failures}


def timing(schedule: Schedule, action: str):
    return next(a for a in schedule.actions if a.action == action)


def with_action(schedule: Schedule, action: str, **changes) -> Schedule:
    acts = tuple(dataclasses.replace(a, **changes) if a.action == action else a
                 for a in schedule.actions)
    return dataclasses.replace(schedule, actions=acts)


# ---------------------------------------------------------------- verified plans pass


def test_paper_plan_is_valid_and_says_what_was_checked(table, paper):
    v = validate(*table, paper.steps, paper.schedule)
    assert v.valid and v.failures == ()
    assert v.steps_simulated == 3 and v.formulas_monitored == 4  # three actions and ψ
    assert v.checks == ("states", "agents", "makespan", "durations", "occurrences", "formulas")
    assert v.summary() == "valid (simulated 3 steps, monitored 4 formulas)"
    from gstl.planning.simulator import simulate

    assert v.states[-1] == simulate(*table, paper.steps).states[-1]
    assert "s4" not in v.states[-1]  # a1 adds s4 only where s2 held: a2 ended it
    assert v.to_json()["valid"] is True


def test_planner_attaches_the_recheck(table):
    before = dict(RECHECKED)
    result = Planner(*table).plan()
    assert result.validation is not None and result.validation.valid
    assert result.to_json()["validation"]["formulas_monitored"] == 4
    assert "re-checked: valid (simulated 3 steps, monitored 4 formulas)" in result.text()
    # the suite-wide hook counted this plan: every returned plan was re-checked
    assert RECHECKED["returned"] == before["returned"] + 1
    assert RECHECKED["rechecked"] == RECHECKED["returned"]


def test_no_plan_has_no_validation(table):
    theory, problem = table
    result = Planner(theory, problem, deadline=10).plan()
    assert result.schedule is None and result.validation is None


def test_fractional_durations_use_a_finer_grid(table):
    theory, problem = table
    half = with_durations(theory, {a: (Fraction(5, 2), Fraction(5, 2)) for a in theory.actions})
    verdict = Verifier(half, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    v = validate(half, problem, verdict.steps, verdict.schedule)
    assert v.valid, v.failures
    assert v.scale == 4  # endpoints on halves; doubled so runs one point apart stay apart


def test_two_hands_in_parallel_are_valid():
    theory, problem = load(TABLE / "two_hands.lp", TABLE / "problem.lp")
    verdict = Verifier(theory, problem).verify([{"a1_left", "a3_right"}, {"a4_left"}])
    assert validate(theory, problem, verdict.steps, verdict.schedule).valid


def test_every_feasible_candidate_of_all_is_rechecked(table):
    result = Planner(*table, all_candidates=True).plan()
    assert sum(v.feasible for v in result.verdicts) >= 2
    assert result.validation.valid


# ---------------------------------------------------------------- broken plans fail


def test_wrong_order_names_step_action_and_term(table):
    v = validate(*table, [["a2"], ["a3"], ["a1"]])
    first = v.failures[0]
    assert not v.valid
    assert (first.rule, first.step, first.action, first.term) == ("precondition", 2, "a3", "s3")
    assert first.text() == "step 2 (a3): precondition s3 does not hold"


def test_goal_not_reached(table):
    v = validate(*table, [["a3"], ["a2"]])
    assert rules(v) == {"goal"} and v.failures[0].term == "s1star"


def test_unknown_action(table):
    v = validate(*table, [["fly"]])
    assert "unknown-action" in rules(v)


def test_one_hand_in_one_step(table):
    v = validate(*table, [["a1", "a3"], ["a4"]])
    assert "interference" in rules(v)


def test_overlapping_hand_terms_of_one_agent(table, paper):
    a2 = timing(paper.schedule, "a2")
    bad = with_action(paper.schedule, "a2", start=a2.start - 3, end=a2.end - 3)
    v = validate(*table, paper.steps, bad)
    assert "agent" in rules(v)
    failure = next(f for f in v.failures if f.rule == "agent")
    assert failure.action == "a2" and failure.term == "a2p" and "overlap" in failure.message


def test_missed_deadline(table, paper):
    v = validate(*table, paper.steps, paper.schedule, deadline=37)
    assert "deadline" in rules(v)
    assert "makespan 38 is after the deadline 37" in v.failures[0].message
    assert "task" not in rules(v)  # ◇[0,37] still holds: the goals hold from 32 on


def test_broken_formula_window(table, paper):
    a1 = timing(paper.schedule, "a1")
    w = a1.windows[0]
    moved = (dataclasses.replace(w, lo=w.lo - 2),) + a1.windows[1:]
    v = validate(*table, paper.steps, with_action(paper.schedule, "a1", windows=moved))
    assert "window" in rules(v)
    assert any(f.action == "a1" and f.term == "s1" for f in v.failures)


def test_broken_parameters_fail_the_monitor(table, paper):
    a1 = timing(paper.schedule, "a1")
    params = dict(a1.parameters)
    params["t2"] = params["t2"] + 1  # s1 no longer ends where the schedule says
    v = validate(*table, paper.steps, with_action(paper.schedule, "a1", parameters=params))
    assert "formula" in rules(v) or "window" in rules(v)


def test_missing_effect_occurrence(table, paper):
    occs = tuple(o for o in paper.schedule.occurrences if o.term != "s3star")
    v = validate(*table, paper.steps, dataclasses.replace(paper.schedule, occurrences=occs))
    assert {"effect", "formula", "task"} <= rules(v)
    assert any(f.rule == "effect" and f.term == "s3star" and f.action == "a3"
               for f in v.failures)


def test_occurrence_ended_outside_its_deleter(table, paper):
    occs = tuple(dataclasses.replace(o, end=o.end + 20) if o.term == "s2" else o
                 for o in paper.schedule.occurrences)
    v = validate(*table, paper.steps, dataclasses.replace(paper.schedule, occurrences=occs))
    assert "occurrence" in rules(v)


def test_initial_term_late(table, paper):
    occs = tuple(dataclasses.replace(o, start=3) if o.term == "s1" else o
                 for o in paper.schedule.occurrences)
    v = validate(*table, paper.steps, dataclasses.replace(paper.schedule, occurrences=occs))
    assert "occurrence" in rules(v)


def test_makespan_understated(table, paper):
    v = validate(*table, paper.steps, dataclasses.replace(paper.schedule, makespan=30))
    assert "makespan" in rules(v)


def test_planner_raises_on_a_plan_that_fails(table):
    theory, problem = table
    planner = Planner(theory, problem)
    verdict = planner.verifier.verify([{"a3"}, {"a2"}, {"a1"}])
    bad = dataclasses.replace(verdict, schedule=dataclasses.replace(verdict.schedule,
                                                                    makespan=30))
    with pytest.raises(InvalidPlan, match=r"internal error.*\[makespan\]"):
        recheck(planner, [bad], bad)
    assert recheck(planner, [verdict], verdict).valid


# ---------------------------------------------------------------- the PDDL second opinion


@needs_pddl
@pytest.mark.skipif(not (BENCH / "gripper").exists(), reason="PDDL benchmarks not present")
def test_pddl_validator_runs_with_the_original_files():
    from gstl.pddl.importer import import_pddl

    folder = BENCH / "gripper"
    grounded = import_pddl(folder / "domain.pddl", folder / "task01.pddl")
    theory, problem = grounded.theory, grounded.problem
    plan = Planner(theory, problem, sequential=True).plan()
    steps = [[a["action"]] for a in plan.plan]
    files = (folder / "domain.pddl", folder / "task01.pddl")
    v = validate(theory, problem, steps, pddl=files)
    assert v.valid and "pddl" in v.checks
    short = validate(theory, problem, steps[:-1], pddl=files)
    assert {"goal", "pddl"} <= rules(short)


# ---------------------------------------------------------------- against a brute force


TERMS = ["p", "q", "r", "s"]
term_sets = st.frozensets(st.sampled_from(TERMS), max_size=3)


@st.composite
def actions(draw, name: str, conditional: bool) -> Action:
    effects = frozenset()
    if conditional:
        effects = frozenset(ConditionalEffect(draw(st.sampled_from(TERMS)),
                                              draw(term_sets.filter(bool)), draw(st.booleans()))
                            for _ in range(draw(st.integers(0, 2))))
    add, delete = draw(term_sets), draw(term_sets)
    if not (add or delete or effects):
        add = frozenset({"p"})
    return Action(name, draw(term_sets), add, delete,
                  agent=draw(st.sampled_from([None, "left", "right"])),
                  conditional=effects)


@st.composite
def worlds(draw, conditional: bool = True):
    n = draw(st.integers(1, 4))
    acts = {f"a{i}": draw(actions(f"a{i}", conditional)) for i in range(n)}
    theory = DomainTheory({t: None for t in TERMS}, acts)
    problem = Problem(draw(term_sets), draw(term_sets))
    return theory, problem


def reference(theory: DomainTheory, problem: Problem, steps) -> tuple[bool, list]:
    """Brute force, from the schema's words: every precondition holds, no two actions of a step
    share an agent or undo what the other needs or adds, then (state − deletes) ∪ adds, with a
    conditional effect counting where its condition held before the step; goals at the end."""
    state = set(problem.init)
    states = [frozenset(state)]
    ok = True
    for step in steps:
        acts = [theory.actions[n] for n in step]
        eff = {}
        for a in acts:
            adds = set(a.add) | {c.term for c in a.conditional
                                 if c.positive and c.condition <= state}
            dels = set(a.delete) | {c.term for c in a.conditional
                                    if not c.positive and c.condition <= state}
            eff[a.name] = (adds, dels - adds)
            ok &= a.pre <= state
        for a in acts:
            for b in acts:
                if a is b:
                    continue
                if a.agent is not None and a.agent == b.agent:
                    ok = False
                if eff[a.name][1] & (b.pre | eff[b.name][0]):
                    ok = False
        removed = set().union(*(eff[a.name][1] for a in acts))
        added = set().union(*(eff[a.name][0] for a in acts))
        state = (state - removed) | added
        states.append(frozenset(state))
    return ok and problem.goal <= state, states


@settings(max_examples=300, deadline=None)
@given(worlds(conditional=True), st.data())
def test_sequential_plans_agree_with_brute_force(world, data):
    theory, problem = world
    names = sorted(theory.actions)
    steps = data.draw(st.lists(st.sampled_from(names).map(lambda a: [a]), max_size=5))
    v = validate(theory, problem, steps)
    ok, states = reference(theory, problem, steps)
    assert v.valid == ok, v.failures
    assert list(v.states) == states


@settings(max_examples=300, deadline=None)
@given(worlds(conditional=False), st.data())
def test_parallel_plans_agree_with_brute_force(world, data):
    theory, problem = world
    names = sorted(theory.actions)
    steps = data.draw(st.lists(st.lists(st.sampled_from(names), min_size=1, max_size=3,
                                        unique=True), max_size=4))
    v = validate(theory, problem, steps)
    ok, states = reference(theory, problem, steps)
    assert v.valid == ok, v.failures
    assert list(v.states) == states


# ---------------------------------------------------------------- side effects and claims


def test_defeated_side_effect_only_where_a_standing_term_contradicts_it(table, paper):
    theory, problem = table
    # a3,a2,a1: a1's side effect s4 is absent, rightly: s2star stands and has no common layout
    assert not any(o.term == "s4" for o in paper.schedule.occurrences)
    assert validate(theory, problem, paper.steps, paper.schedule).valid
    # a1,a4,a3: s4 must appear (nothing standing contradicts it); without it the plan fails
    verdict = Verifier(theory, problem).verify([{"a1"}, {"a4"}, {"a3"}])
    occs = tuple(o for o in verdict.schedule.occurrences if o.term != "s4")
    v = validate(theory, problem, verdict.steps,
                 dataclasses.replace(verdict.schedule, occurrences=occs))
    assert any(f.rule == "effect" and f.term == "s4" and f.action == "a1" for f in v.failures)


def test_overlapping_occurrences_of_one_term(table, paper):
    extra = next(o for o in paper.schedule.occurrences if o.term == "s3star")
    twin = dataclasses.replace(extra, id="s3star#9", start=extra.start + 1)
    bad = dataclasses.replace(paper.schedule, occurrences=paper.schedule.occurrences + (twin,))
    v = validate(*table, paper.steps, bad)
    assert any(f.rule == "occurrence" and "overlap" in f.message for f in v.failures)


def test_reported_goal_time_is_checked(table, paper):
    assert validate(*table, paper.steps, paper.schedule).valid
    early = dataclasses.replace(paper.schedule, goal_time=20)
    v = validate(*table, paper.steps, early)
    assert any(f.rule == "task" and "goal time 20" in f.message for f in v.failures)


# ---------------------------------------------------------------- timing, against references


@settings(max_examples=10, deadline=None)
@given(st.lists(st.sampled_from([1, 2, 3, Fraction(3, 2), Fraction(5, 2), 6]), min_size=3,
                max_size=3))
def test_verified_schedules_with_any_durations_are_valid(table, durations):
    theory, problem = table
    timed = with_durations(theory, {a: (d, d) for a, d in zip(["a1", "a2", "a3"], durations,
                                                                strict=True)})
    verdict = Verifier(timed, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assume(verdict.feasible)  # long moves miss the deadline 40
    v = validate(timed, problem, verdict.steps, verdict.schedule)
    assert v.valid, v.failures


def windows_covered(schedule: Schedule) -> bool:
    """Reference, in exact numbers: every window lies inside one occurrence of its term."""
    for a in schedule.actions:
        for w in a.windows:
            if not any(o.term == w.term and o.start <= w.lo and (o.end is None or w.hi <= o.end)
                       for o in schedule.occurrences):
                return False
    return True


@settings(max_examples=60, deadline=None)
@given(st.data())
def test_uncovered_windows_are_always_caught(table, paper, data):
    occs = list(paper.schedule.occurrences)
    i = data.draw(st.integers(0, len(occs) - 1))
    o = occs[i]
    delta = data.draw(st.sampled_from([-3, -1, Fraction(-1, 2), Fraction(1, 2), 1, 3]))
    if o.end is not None and data.draw(st.booleans()):
        changed = dataclasses.replace(o, end=max(o.end + delta, o.start))
    else:
        changed = dataclasses.replace(o, start=max(o.start + delta, 0))
    occs[i] = changed
    bad = dataclasses.replace(paper.schedule, occurrences=tuple(occs))
    v = validate(*table, paper.steps, bad)
    if not windows_covered(bad):
        assert not v.valid
    if changed == o:
        assert v.valid


def test_move_durations_and_overlaps_are_checked(table, paper):
    theory, problem = table
    slow = with_durations(theory, {"a2": (10, 10)})
    v = validate(slow, problem, paper.steps, paper.schedule)  # made with 5 s per move
    assert any(f.rule == "duration" and f.action == "a2" and "bounds [10, 10]" in f.message
               for f in v.failures)
    a3 = timing(paper.schedule, "a3")
    pre, hand, effect = a3.windows
    longer = (pre, dataclasses.replace(hand, lo=hand.lo - 1), effect)
    v = validate(theory, problem, paper.steps, with_action(paper.schedule, "a3", windows=longer))
    assert any(f.rule == "duration" and "overlaps a3p by 6, not by the move duration 5"
               in f.message for f in v.failures)


def test_reported_until_windows_are_checked(table, paper):
    a2 = timing(paper.schedule, "a2")
    links = (dataclasses.replace(a2.links[0], lo=a2.links[0].lo + 1),) + a2.links[1:]
    v = validate(*table, paper.steps, with_action(paper.schedule, "a2", links=links))
    assert any(f.rule == "window" and f.action == "a2" and "until window" in f.message
               for f in v.failures)
