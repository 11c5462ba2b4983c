"""The spatial SAT check against a brute-force layout search, and a spatial failure in the loop."""

from __future__ import annotations

import itertools
import os
import subprocess
import sys

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.errors import GstlError
from gstl.logic import parse
from gstl.monitor import Monitor
from gstl.ontology import parse_ontology
from gstl.planning.loop import Planner
from gstl.planning.spatial import SpatialChecker, SpatialOutcome, checker_for
from gstl.planning.verifier import SPATIAL, Verifier
from gstl.planning.witness import falsified, witness_signal
from gstl.space.allen import relation
from gstl.space.directions import DIRECTIONS
from gstl.theory import load
from tests.helpers.occurrence_checks import assert_sound

OBJECTS = ("cup", "fork", "plate")


def test_table_terms(table_setting):
    theory, _ = load(table_setting / "domain.lp", table_setting / "problem.lp")
    checker = checker_for(theory)
    # the domain closure: one instance of every leaf type of data/ontology.txt
    assert checker.objects == ("cup_1", "fork_1", "hand_1", "plate_1", "spoon_1", "table_1")
    assert checker.closure.nodes[:4] == ("scene", "body_part", "furniture", "tool")
    assert checker.check_terms(["s1", "s2", "s3"]) == (True, ())
    assert checker.check_terms(["s2star", "s4"]) == (False, ("s2star", "s4"))
    assert checker.check_terms(["s1", "s1star", "a1p"]) == (False, ("s1", "s1star"))
    ok, core = checker.check_terms(["s3", "s3star", "s2star", "a2p"])
    assert not ok and set(core) == {"s2star", "s3", "s3star"}


def _brute(reqs) -> bool:
    """Some integer layout (endpoints 0..5 per axis) realises every "u dir v"."""
    spans = [(s, e) for s in range(6) for e in range(s + 1, 6)]
    for k in range(3):
        ok = False
        for boxes in itertools.product(spans, repeat=len(OBJECTS)):
            pos = dict(zip(OBJECTS, boxes, strict=True))
            if all(relation(pos[u], pos[v]) in DIRECTIONS[d][k] for u, d, v in reqs):
                ok = True
                break
        if not ok:
            return False
    return True


req = st.tuples(st.sampled_from(OBJECTS), st.sampled_from(sorted(DIRECTIONS)),
                st.sampled_from(OBJECTS)).filter(lambda r: r[0] != r[2])


@settings(max_examples=40, deadline=None)
@given(st.lists(req, min_size=1, max_size=4, unique=True))
def test_sat_check_matches_brute_force(reqs):
    terms = {f"t{i}": parse(f"C_E^2 ({u} & N_E^{d} {v})") for i, (u, d, v) in enumerate(reqs)}
    checker = SpatialChecker(terms)
    ok, core = checker.check_terms(sorted(terms))
    assert ok == _brute(reqs)
    if not ok:
        assert not _brute([reqs[int(t[1:])] for t in core])
    checker.close()


CONFLICT_DOMAIN = """
% bad sets the goal in one move, but its precondition (fork left of plate) overlaps its hand term,
% written here as "plate left of fork": no layout has both at once. prep+good take two moves.
term(s0). gstl(s0, "C_E^2 (cup & N_E^back plate)").
term(fl). gstl(fl, "C_E^2 (fork & N_E^left plate)").
term(s1). gstl(s1, "C_E^2 (cup & N_E^top plate)").
term(g).  gstl(g,  "C_E^2 (spoon & N_E^right plate)").
term(hb). gstl(hb, "C_E^2 (plate & N_E^left fork)").
term(hc). gstl(hc, "C_E^2 (hand & N_E^<*,*,*> cup)").
term(hs). gstl(hs, "C_E^2 (hand & N_E^<*,*,*> spoon)").
action(bad). agent(bad, hand). hand_term(bad, hb). pre(bad, fl). add(bad, g). del(bad, fl).
duration(bad, 2, 2).
action(prep). agent(prep, hand). hand_term(prep, hc). pre(prep, s0). add(prep, s1). del(prep, s0).
duration(prep, 3, 3).
action(good). agent(good, hand). hand_term(good, hs). pre(good, s1). add(good, g).
duration(good, 3, 3).
init(s0). init(fl). goal(g). deadline(60).
"""


def test_temporal_passes_spatial_fails_and_the_loop_moves_on(tmp_path):
    path = tmp_path / "conflict.lp"
    path.write_text(CONFLICT_DOMAIN)
    theory, problem = load(path, path)
    v = Verifier(theory, problem, spatial=False).verify([{"bad"}])
    assert v.feasible  # time alone is fine
    v = Verifier(theory, problem).verify([{"bad"}])
    assert v.status == SPATIAL
    assert "fl and hb" in v.reasons[0] and "no layout" in v.reasons[0]
    result = Planner(theory, problem).plan()
    assert result.status == "feasible"
    assert [p["action"] for p in result.plan] == ["prep", "good"]
    assert result.candidates_tried == 2
    assert result.verdicts[0].status == SPATIAL
    assert_sound(checker_for(theory), [result.schedule])


# --------------------------------------------------------------------------- the whole language


def _checker(**texts: str) -> SpatialChecker:
    return SpatialChecker({k: parse(v) for k, v in texts.items()}, self_check=True)


def test_parent_terms_are_encoded_not_skipped():
    """The mined templates' P∃ forms (Section 5): the parent of an object is its category."""
    c = _checker(
        tool_left_of_tool="C_E^2 (P_E tool & N_E^left P_E tool)",
        fork_left_of_tool="C_E^2 (fork & N_E^left P_E tool)",
        hand_at_tool="C_E^2 (hand & N_E^<*,*,*> P_E tool)",
        body_part_left="C_E^2 (P_E body_part & N_E^left P_E body_part)",
        hand_a_tool="C_E^2 (hand & P_E tool)",
        fork_alone="C_E^2 (fork & N_A^<*,*,*> empty)",
        parent_is_root="C_E (P_E scene & P_A scene)",
    )
    assert c.unchecked == frozenset()
    assert c.check_terms(["tool_left_of_tool", "fork_left_of_tool", "hand_at_tool"]) == (True, ())
    # the only body part is the hand: nothing of its layer left of it is a body part
    assert c.check_terms(["body_part_left"]) == (False, ("body_part_left",))
    assert c.check_terms(["hand_a_tool"]) == (False, ("hand_a_tool",))
    assert c.check_terms(["fork_left_of_tool", "fork_alone"]) == (
        False, ("fork_alone", "fork_left_of_tool"))
    assert c.check_terms(["parent_is_root"]) == (True, ())


def test_nested_children_and_neighbours():
    """C inside N inside C: some tool category has a child left of a neighbour that is below
    something; C_A over every category of the root; node sets over categories."""
    c = _checker(
        nested="C_E (tool & C_E (fork & N_E^left (plate & N_E^below cup)))",
        one_cup="C_E (tool & C_E (cup & N_E^left (plate & N_E^below cup)))",
        below_cup="C_E^2 (plate & N_E^below cup)",
        nothing_on_plate="C_E^2 (plate & N_E^below empty)",
        every_category="C_A (tool | body_part | furniture)",
        not_every="C_A tool",
        only_tools="C_{tool} (C_A (P_E tool))",
        cup_fixed="C_{tool} C_E (cup & N_E^left plate)",
    )
    assert c.check_terms(["nested"]) == (True, ())
    # with one cup, the cup cannot be both left of the plate and above it
    assert c.check_terms(["one_cup"]) == (False, ("one_cup",))
    assert c.check_terms(["nested", "nothing_on_plate"]) == (
        False, ("nested", "nothing_on_plate"))
    assert c.check_terms(["below_cup", "nothing_on_plate"]) == (
        False, ("below_cup", "nothing_on_plate"))
    assert c.check_terms(["every_category", "only_tools", "cup_fixed"]) == (True, ())
    assert c.check_terms(["not_every"]) == (False, ("not_every",))


def test_a_satisfiable_answer_comes_with_a_scene_the_monitor_accepts(table_setting):
    """Real boxes: relations and neighbours (distance < ε) come from the boxes themselves."""
    theory, _ = load(table_setting / "domain.lp", table_setting / "problem.lp")
    checker = checker_for(theory)
    names = ["s3star", "s2star", "s1star", "a4p"]
    scene = checker.scene(names)
    assert scene is not None
    monitor = Monitor(witness_signal(checker.closure, scene), checker.terms)
    for name in names:
        assert monitor.spatial(checker.terms[name])[0, 0], name
    assert falsified(checker.closure, scene, checker.terms, ["s3star", "s3"]) == ["s3"]
    assert checker.scene(["s2star", "s4"]) is None


def test_instances_per_type():
    terms = {"two": parse("C_E^2 (cup & N_E^left cup)"),
             "named": parse("C_E^2 (cup & N_{cup_3}^left cup)")}
    assert SpatialChecker({"two": terms["two"]}).check_terms(["two"]) == (False, ("two",))
    many = SpatialChecker({"two": terms["two"]}, instances={"cup": 2}, self_check=True)
    assert many.objects[:2] == ("cup_1", "cup_2")
    assert many.check_terms(["two"]) == (True, ())
    assert SpatialChecker(dict(terms), instances=2).objects.count("plate_2") == 1
    named = SpatialChecker(dict(terms), self_check=True)
    assert named.objects[:3] == ("cup_1", "cup_2", "cup_3")
    assert named.check_terms(["named"]) == (True, ())
    with pytest.raises(GstlError, match="not leaf types"):
        SpatialChecker(dict(terms), instances={"tool": 2})
    with pytest.raises(GstlError, match="whole number"):
        SpatialChecker(dict(terms), instances=0)


def test_unencodable_terms_are_errors():
    with pytest.raises(GstlError, match="unknown atomic predicate 'mug'"):
        SpatialChecker({"t": parse("C_E^2 (mug & N_E^left plate)")})
    with pytest.raises(GstlError, match="not a spatial term"):
        SpatialChecker({"t": parse("[]_[0,3] C_E^2 cup")})
    with pytest.raises(GstlError, match="names no node"):
        SpatialChecker({"t": parse("C_{mug_1} cup")})
    with pytest.raises(GstlError, match="no GSTL text"):
        SpatialChecker({"t": parse("C_E^2 (cup & N_E^left opaque)"), "opaque": None})
    with pytest.raises(GstlError, match="unknown term"):
        SpatialChecker({}).check_terms(["nothing"])
    with pytest.raises(AssertionError):
        SpatialOutcome(True, unchecked=("t",))


def test_terms_without_text_constrain_nothing():
    c = SpatialChecker({"opaque": None, "s": parse("C_E^2 (cup & N_E^top plate)")})
    assert c.check_terms(["opaque", "s"]) == (True, ())
    assert c.term_literal("opaque") is True


def test_the_domain_ontology_beside_the_domain_file(root):
    folder = root / "asp" / "clearing_table"
    theory, _ = load(folder / "domain.lp", folder / "problem.lp")
    checker = checker_for(theory)
    assert "tray_1" in checker.objects and "spoon_1" not in checker.objects
    other = parse_ontology("thing : scene\ncup : thing\nplate : thing\n")
    with pytest.raises(GstlError, match="unknown atomic predicate"):
        checker_for(theory, ontology=other)


BAD_TERMS = {
    "unknown type": ("C_E^2 (mug & N_E^back plate)", "unknown atomic predicate 'mug'"),
    "bad node id": ("C_E^2 (cup & N_{mug_1}^back plate)", "names no node"),
    "temporal": ("[]_[0,2] C_E^2 cup", "not a spatial term"),
}


@pytest.mark.parametrize("case", sorted(BAD_TERMS))
def test_plan_refuses_a_term_it_cannot_encode(tmp_path, table_setting, case):
    """Exit 2 and one line naming the term, never a plan with the term skipped."""
    text, message = BAD_TERMS[case]
    domain = (table_setting / "domain.lp").read_text()
    (tmp_path / "domain.lp").write_text(domain + f'\nterm(odd). gstl(odd, "{text}").\n')
    run = subprocess.run([sys.executable, "-m", "gstl.cli", "plan", str(tmp_path / "domain.lp"),
                          str(table_setting / "problem.lp")], capture_output=True, text=True)
    assert run.returncode == 2, run.stdout
    assert message in run.stderr and "term odd" in run.stderr
    assert len(run.stderr.strip().splitlines()) == 1


def test_table_plan_with_the_self_check(monkeypatch, table_setting):
    """The paper's plan (makespan 38) with every satisfiable answer re-read by the monitor."""
    monkeypatch.setenv("GSTL_SPATIAL_SELF_CHECK", "1")
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    planner = Planner(theory, problem)
    result = planner.plan()
    assert result.status == "feasible"
    assert result.schedule.makespan == 38
    assert not any("skipped" in n for v in result.verdicts for n in v.notes)


_LAYOUT_CLAUSES = """
import hashlib, sys
from gstl.planning.spatial import checker_for
from gstl.theory import load
theory, _ = load(sys.argv[1], sys.argv[2])
checker = checker_for(theory, instances=2)
checker.clauses, checker._top, checker.rel, checker.adj = [], 0, {}, {}
checker._algebra()          # the layout's clauses again (the solver was given the first ones)
assert checker.clauses
print(hashlib.sha256(repr(checker.clauses).encode()).hexdigest())
"""


def test_the_layout_clauses_do_not_follow_string_hashing(table_setting):
    # the composition clauses once listed relations in a frozenset's order, which follows
    # PYTHONHASHSEED: other SAT models, other layouts for z3, the demo's plan in 2-26 s
    digests = set()
    for seed in ("1", "2", "6"):
        run = subprocess.run([sys.executable, "-c", _LAYOUT_CLAUSES,
                              str(table_setting / "domain.lp"), str(table_setting / "problem.lp")],
                             capture_output=True, text=True, check=True,
                             env={**os.environ, "PYTHONHASHSEED": seed})
        digests.add(run.stdout.strip())
    assert len(digests) == 1
