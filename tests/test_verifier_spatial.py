"""The spatial SAT check against a brute-force layout search, and a spatial failure in the loop."""

from __future__ import annotations

import itertools

from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.logic import parse
from gstl.planning.loop import Planner
from gstl.planning.spatial import SpatialChecker, checker_for
from gstl.planning.verifier import SPATIAL, Verifier
from gstl.space.allen import relation
from gstl.space.directions import DIRECTIONS
from gstl.theory import load
from tests.helpers.occurrence_checks import assert_sound

OBJECTS = ("cup", "fork", "plate")


def test_table_terms(table_setting):
    theory, _ = load(table_setting / "domain.lp", table_setting / "problem.lp")
    checker = checker_for(theory)
    assert checker.objects == ("cup", "fork", "hand", "plate", "spoon")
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
