"""The timeline is physically possible: effects start after what their action ends, conditional
side effects only where their condition held, and the spatial check over every occurrence of a
stretch.

The property of every schedule here (``tests/occurrence_checks.py``): no two occurrences that
the spatial checker finds jointly unsatisfiable overlap, and every add of an action starts after
the occurrences the same action deletes have ended.
"""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.loop import Planner
from gstl.planning.simulator import apply_step, step_problems
from gstl.planning.spatial import checker_for
from gstl.planning.verifier import FEASIBLE, SPATIAL, UNSUPPORTED, Verifier
from gstl.theory import Problem, load
from tests.helpers.occurrence_checks import assert_sound, contradicting_overlaps, occurrences

ROOT = Path(__file__).resolve().parent.parent
CLEARING = ROOT / "asp" / "clearing_table"
TABLE = ROOT / "asp" / "table_setting"
CONDITIONAL = ROOT / "tests" / "data" / "table_setting" / "conditional.lp"


@pytest.fixture(scope="module")
def clearing():
    theory, problem2 = load(CLEARING / "domain.lp", CLEARING / "problem2.lp")
    checker = checker_for(theory)
    yield theory, problem2, checker
    checker.close()


@pytest.fixture(scope="module")
def table():
    theory, problem = load(CONDITIONAL, TABLE / "problem.lp")
    checker = checker_for(theory)
    yield theory, problem, checker
    checker.close()


def _occ(schedule, term):
    found = [o for o in occurrences(schedule) if o.term == term]
    assert len(found) == 1, (term, found)
    return found[0]


# --------------------------------------------------------------------------- clearing_table


def test_clearing_side_effects_wait_for_the_cup_to_leave_the_plate(clearing):
    """The reported bug: c_behind_plate and p_clear overlapped c_on_plate [1,5]."""
    theory, problem2, checker = clearing
    assert not checker.check_terms(["c_on_plate", "c_behind_plate"])[0]
    result = Planner(theory, problem2, extra_encodings=[CLEARING / "rules.lp"],
                     all_candidates=True).plan()
    assert result.status == "feasible" and result.makespan == 42
    schedules = [v.schedule for v in result.verdicts if v.schedule is not None]
    assert len(schedules) == 4  # every rule-abiding order of horizon 4 is feasible
    assert_sound(checker, schedules)
    for sched in schedules:
        on_plate = _occ(sched, "c_on_plate")
        assert on_plate.ended_by.startswith("cup_to_table")
        for side in ("c_behind_plate", "p_clear"):
            assert _occ(sched, side).start == on_plate.end + 1  # at once, not before
        assert _occ(sched, "c_on_table").start == on_plate.end + 1


def test_clearing_every_verified_order_is_sound(clearing):
    """Every order the proposer offers for problem2 without the rule, and both problems."""
    theory, problem2, checker = clearing
    problem1 = load(CLEARING / "domain.lp", CLEARING / "problem.lp")[1]
    for problem in (problem1, problem2):
        result = Planner(theory, problem, all_candidates=True).plan()
        assert result.status == "feasible"
        assert_sound(checker, [v.schedule for v in result.verdicts if v.schedule is not None])


def _random_plan(theory, init, data, max_len=5):
    state, steps = frozenset(init), []
    for _ in range(data.draw(st.integers(1, max_len))):
        ready = sorted(n for n in theory.actions if not step_problems(theory, state, [n], 1))
        if not ready:
            break
        name = data.draw(st.sampled_from(ready))
        steps.append({name})
        state = apply_step(theory, state, [name])
    return steps


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data(), st.sampled_from(["clearing", "table"]))
def test_any_executable_order_gets_a_sound_schedule(data, domain):
    """Random executable orders of either domain (no goal, no deadline): when the verifier
    returns a schedule, no contradicting occurrences overlap; a spatial rejection names the
    terms that cannot hold together."""
    theory, checker = _DOMAINS[domain]
    problem = Problem(_INIT[domain], frozenset(), None)
    steps = _random_plan(theory, problem.init, data)
    if not steps:
        return
    v = Verifier(theory, problem).verify(steps)
    if v.schedule is not None:
        assert_sound(checker, [v.schedule])
    else:
        assert v.status in (SPATIAL, UNSUPPORTED), v.reasons
        if v.status == SPATIAL:
            assert "no layout satisfies" in v.reasons[0]


_DOMAINS = {}
_INIT = {}


@pytest.fixture(scope="module", autouse=True)
def _domains(clearing, table):
    for name, (theory, problem, checker) in (("clearing", clearing), ("table", table)):
        _DOMAINS[name] = (theory, checker)
        _INIT[name] = problem.init
    yield
    _DOMAINS.clear()
    _INIT.clear()


# --------------------------------------------------------------------------- table setting


def test_paper_order_does_not_fire_s4(table):
    """a1's side effect s4 (fork left of empty) needs s2 (fork left of cup) just before a1; in
    a3,a2,a1 a2 has ended s2, so s4 does not happen and the paper's 38 stands, with nothing
    dropped and nothing to note."""
    theory, problem, checker = table
    assert not checker.check_terms(["s2star", "s4"])[0]
    v = Verifier(theory, problem).verify([{"a3"}, {"a2"}, {"a1"}])
    assert v.status == FEASIBLE and v.schedule.makespan == 38
    assert "s4" not in {o.term for o in occurrences(v.schedule)}
    a1 = next(a for a in v.schedule.actions if a.action == "a1")
    assert a1.adds == ("s1star",) and a1.deletes == ("s1", "s2")
    assert not v.notes and not v.schedule.notes
    assert_sound(checker, [v.schedule])


def test_approach_b_fires_s4_after_what_a1_ends(table):
    theory, problem, checker = table
    v = Verifier(theory, problem).verify([{"a1"}, {"a4"}, {"a3"}])
    assert v.feasible and v.schedule.makespan == 38 and not v.schedule.notes
    a1 = next(a for a in v.schedule.actions if a.action == "a1")
    assert a1.adds == ("s1star", "s4")
    s4 = _occ(v.schedule, "s4")
    assert s4.source == "a1@1" and s4.ended_by == "a4@2"
    assert a1.start <= s4.start <= a1.end  # a side effect: it starts inside the hand term
    for gone in ("s1", "s2"):
        assert _occ(v.schedule, gone).end < s4.start  # a1 deletes them
    assert_sound(checker, [v.schedule])


def test_schedule_json_lists_the_fired_effects(table):
    theory, problem, _ = table
    v = Verifier(theory, problem).verify([{"a1"}, {"a4"}, {"a3"}])
    effects = {a["action"]: a["effects"] for a in v.to_json()["actions"]}
    assert effects["a1"] == {"add": ["s1star", "s4"], "del": ["s1", "s2"]}
    assert effects["a4"] == {"add": ["s2star"], "del": ["s4"]}


# --------------------------------------------------------------------------- the stretch check

STANDING = """
% put_plate sets the plate left of the fork (pl) but does not end "fork left of plate" (fl);
% clear_spoon ends fl as a side delete. No window of any formula reads fl after the origin, so
% only a check over every occurrence of a stretch sees fl and pl overlap when put_plate runs
% first. In the other order fl has ended before pl starts. No formula/2: the verifier's default
% chain precondition ⊔ᵒ hand ⊔ᵒ effect.
term(s0). gstl(s0, "C_E^2 (cup & N_E^back plate)").
term(s1). gstl(s1, "C_E^2 (spoon & N_E^right plate)").
term(fl). gstl(fl, "C_E^2 (fork & N_E^left plate)").
term(pl). gstl(pl, "C_E^2 (plate & N_E^left fork)").
term(g).  gstl(g,  "C_E^2 (spoon & N_E^left plate)").
term(hp). gstl(hp, "C_E^2 (hand & N_E^<*,*,*> plate)").
term(hs). gstl(hs, "C_E^2 (hand & N_E^<*,*,*> spoon)").
action(put_plate). agent(put_plate, hand). hand_term(put_plate, hp).
pre(put_plate, s0). add(put_plate, pl). del(put_plate, s0). duration(put_plate, 3, 3).
action(clear_spoon). agent(clear_spoon, hand). hand_term(clear_spoon, hs).
pre(clear_spoon, s1). add(clear_spoon, g). del(clear_spoon, s1). del(clear_spoon, fl).
duration(clear_spoon, 3, 3).
init(s0). init(s1). init(fl). goal(pl). goal(g). deadline(60).
"""


def test_stretch_check_covers_occurrences_outside_windows(tmp_path):
    path = tmp_path / "standing.lp"
    path.write_text(STANDING)
    theory, problem = load(path, path)
    checker = checker_for(theory)
    try:
        bad = [{"put_plate"}, {"clear_spoon"}]
        timed = Verifier(theory, problem, spatial=False).verify(bad)
        assert timed.feasible and contradicting_overlaps(checker, timed.schedule)
        v = Verifier(theory, problem).verify(bad)
        assert v.status == SPATIAL
        assert "fl and pl" in v.reasons[0] and "no layout" in v.reasons[0]
        assert "no schedule keeps those terms apart" in v.reasons[-1]
        good = Verifier(theory, problem).verify([{"clear_spoon"}, {"put_plate"}])
        assert good.feasible
        assert_sound(checker, [good.schedule])
        result = Planner(theory, problem, sequential=True, all_candidates=True).plan()
        assert [p["action"] for p in result.plan] == ["clear_spoon", "put_plate"]
        assert {v.order: v.status for v in result.verdicts} == {
            "put_plate,clear_spoon": SPATIAL, "clear_spoon,put_plate": FEASIBLE}
    finally:
        checker.close()


def test_a_main_effect_against_a_standing_term_is_a_named_conflict(tmp_path):
    """No effect is ever dropped: pl against an fl that nothing deletes is a conflict."""
    text = STANDING.replace("del(clear_spoon, fl).", "").replace("goal(g).", "")
    path = tmp_path / "standing.lp"
    path.write_text(text)
    theory, problem = load(path, path)
    v = Verifier(theory, problem).verify([{"put_plate"}])
    assert v.status == SPATIAL
    assert "fl and pl" in v.reasons[0]
    assert "fl#1 from init, never deleted" in v.reasons[0]
    assert "pl#1 from put_plate@1, never deleted" in v.reasons[0]
