"""The proposer on the paper's table-setting domain: minimal horizon, candidates, feedback."""

from __future__ import annotations

import pytest

from gstl.errors import GstlError
from gstl.planning.proposer import Candidate, Proposer
from gstl.planning.reference import minimal_plans, prune
from gstl.planning.simulator import simulate
from gstl.theory import DomainTheory, Problem, load


@pytest.fixture
def table(table_setting):
    return load(table_setting / "domain.lp", table_setting / "problem.lp")


def plans(cands):
    return {c.actions() for c in cands}


def test_no_plan_with_two_levels(table):
    theory, problem = table
    proposer = Proposer(theory, problem, max_horizon=2)
    assert proposer.all_minimal() == []
    assert list(proposer.candidates()) == []
    reasons = proposer.explain()
    assert reasons == ["3 goal(s) (s1star, s2star, s3star) must be made true, but the agents "
                       "(hand) make at most 1 per level: 2 level(s) are too few (the maximum "
                       "horizon)"]


def test_three_levels_give_the_papers_plans(table):
    theory, problem = table
    found = Proposer(theory, problem).all_minimal()
    assert {c.horizon for c in found} == {3}
    assert ("a3", "a2", "a1") in plans(found) and ("a1", "a4", "a3") in plans(found)
    # every candidate, reported: the paper's two plus the two that move the spoon in between
    assert plans(found) == {("a3", "a2", "a1"), ("a1", "a4", "a3"),
                            ("a1", "a3", "a4"), ("a3", "a1", "a4")}
    for cand in found:
        assert simulate(theory, problem, cand.steps).valid


def test_breadth_first_reference_agrees(table):
    theory, problem = table
    horizon, reference = minimal_plans(theory, problem, max_horizon=4)
    found = Proposer(theory, problem).all_minimal()
    assert horizon == 3
    assert {prune(theory, problem, p) for p in reference} == {c.steps for c in found}


def test_generator_yields_the_minimal_horizon_first(table):
    theory, problem = table
    proposer = Proposer(theory, problem, max_horizon=6)
    got = list(proposer.candidates())
    assert [c.horizon for c in got] == [3, 3, 3, 3]   # longer plans need idle actions
    assert len(set(got)) == 4


def test_multishot_and_regrounding_agree(table):
    theory, problem = table
    a = Proposer(theory, problem).all_minimal()
    b = Proposer(theory, problem, mode="regrounding").all_minimal()
    assert a == b


def test_sequential_plans(table):
    theory, problem = table
    found = Proposer(theory, problem, sequential=True).all_minimal()
    assert plans(found) == plans(Proposer(theory, problem).all_minimal())
    assert all(len(s) == 1 for c in found for s in c.steps)


def test_two_hands_share_a_level(table_setting):
    theory, problem = load(table_setting / "two_hands.lp", table_setting / "problem.lp")
    found = Proposer(theory, problem).all_minimal()
    assert {c.horizon for c in found} == {2}
    assert all(any(len(step) == 2 for step in c.steps) for c in found)
    for cand in found:
        assert simulate(theory, problem, cand.steps).valid
        for step in cand.steps:        # never two actions of one hand in one step
            hands = [theory.actions[a].agent for a in step]
            assert len(hands) == len(set(hands))
    horizon, reference = minimal_plans(theory, problem, max_horizon=3)
    assert horizon == 2
    assert {prune(theory, problem, p) for p in reference} == {c.steps for c in found}
    sequential = Proposer(theory, problem, sequential=True).all_minimal()
    assert {c.horizon for c in sequential} == {3}


def test_domain_rule_changes_the_plans_without_python(table, table_setting):
    theory, problem = table
    found = Proposer(theory, problem,
                     extra_encodings=[table_setting / "plate_first.lp"]).all_minimal()
    assert plans(found) == {("a3", "a2", "a1")}


def test_forbid_removes_exactly_that_plan(table):
    theory, problem = table
    proposer = Proposer(theory, problem)
    first = next(iter(proposer.candidates()))
    proposer.forbid(first)
    rest = proposer.all_minimal()
    assert first not in rest and len(rest) == 3


def test_feedback_while_iterating(table):
    theory, problem = table
    proposer = Proposer(theory, problem, max_horizon=5)
    seen = []
    for cand in proposer.candidates():
        seen.append(cand)
        if cand.actions()[0] == "a1":
            proposer.add_nogood([("a1", 1)])   # never start with the cup again
        else:
            proposer.forbid(cand)
    assert len(seen) == len(set(seen))
    assert sum(1 for c in seen if c.actions()[0] == "a1") == 1
    assert plans(seen) >= {("a3", "a2", "a1"), ("a3", "a1", "a4")}


def test_nogood_over_two_steps(table):
    theory, problem = table
    proposer = Proposer(theory, problem)
    proposer.add_nogood([("a1", 1), ("a4", 2)])
    assert ("a1", "a4", "a3") not in plans(proposer.all_minimal())
    assert len(proposer.all_minimal()) == 3


def test_everything_forbidden_explains_itself(table):
    theory, problem = table
    proposer = Proposer(theory, problem, max_horizon=4)
    assert proposer.explain() == []
    for cand in proposer.all_minimal():
        proposer.forbid(cand)
    assert proposer.all_minimal() == []
    reasons = proposer.explain()
    assert "extraction finds no plan" in reasons[0] and "feedback" in reasons[1]


def _theory(actions, terms):
    from gstl.theory import Action
    acts = {n: Action(n, frozenset(p), frozenset(a), frozenset(d), agent=g)
            for n, (p, a, d, g) in actions.items()}
    return DomainTheory({t: None for t in terms}, acts)


def test_goal_that_never_appears_is_named():
    theory = _theory({"go": ({"a"}, {"b"}, {"a"}, None)}, ["a", "b", "c"])
    proposer = Proposer(theory, Problem(frozenset({"a"}), frozenset({"b", "c"})))
    assert proposer.first() is None
    reasons = proposer.explain()
    assert reasons == ["goal c never appears (when the graph levels off at level 2)"]


def test_goals_mutex_at_level_off_are_named():
    # one switch: on and off can never hold together
    theory = _theory({"up": ({"off"}, {"on"}, {"off"}, None),
                      "down": ({"on"}, {"off"}, {"on"}, None)}, ["on", "off"])
    proposer = Proposer(theory, Problem(frozenset({"off"}), frozenset({"on", "off"})))
    assert proposer.all_minimal() == []
    assert proposer.explain() == [
        "goals off and on are still mutex when the graph levels off at level 2"]


def test_goals_already_true_give_the_empty_plan():
    theory = _theory({"go": ({"a"}, {"b"}, {"a"}, None)}, ["a", "b"])
    found = Proposer(theory, Problem(frozenset({"a"}), frozenset({"a"}))).all_minimal()
    assert found == [Candidate((), 0)]


def test_candidate_linearisation():
    cand = Candidate((frozenset({"b", "a"}), frozenset({"c"})), 2)
    assert cand.actions() == ("a", "b", "c")
    assert str(cand) == "a | b ; c"


def test_bad_theories_are_refused(table):
    theory, problem = table
    with pytest.raises(GstlError, match="empty goal"):
        Proposer(theory, Problem(problem.init, frozenset()))
    with pytest.raises(GstlError, match="undeclared term zz"):
        Proposer(theory, Problem(problem.init, frozenset({"zz"})))
    with pytest.raises(GstlError, match="unknown action"):
        Proposer(theory, problem).add_nogood([("a9", 1)])


def test_paths_and_trust(table_setting, tmp_path):
    domain = tmp_path / "d.lp"
    domain.write_text((table_setting / "domain.lp").read_text() + '\n#script (python)\n#end.\n')
    with pytest.raises(GstlError, match="#script"):
        Proposer(domain, table_setting / "problem.lp")
    ok = Proposer(table_setting / "domain.lp", table_setting / "problem.lp")
    assert len(ok.all_minimal()) == 4


def test_syntax_error_in_extra_encoding(table, tmp_path):
    theory, problem = table
    bad = tmp_path / "bad.lp"
    bad.write_text("#program step(t).\n:- do(a1, t) do(a2, t).\n")
    with pytest.raises(GstlError) as info:
        Proposer(theory, problem, extra_encodings=[bad]).first()
    assert info.value.file == str(bad) and info.value.line == 2


def test_competing_solvers_find_the_same_candidates(table):
    theory, problem = table
    single = Proposer(theory, problem).all_minimal()
    assert Proposer(theory, problem, threads=2).all_minimal() == single
    with pytest.raises(GstlError, match="at least 1"):
        Proposer(theory, problem, threads=0)


def test_an_action_that_makes_a_condition_false_is_not_idle():
    """use_g needs g and deletes it where c holds; only clear_c (which adds nothing needed)
    makes c false. Dropping it as idle would break the plan: relevance keeps it, since c is
    needed false before use_g (extraction.lp, needed_false/2)."""
    from gstl.theory import Action, ConditionalEffect

    actions = {
        "make_g": Action("make_g", frozenset({"p"}), frozenset({"g"}), frozenset()),
        "use_g": Action("use_g", frozenset({"g"}), frozenset({"q"}), frozenset(),
                        conditional=frozenset({ConditionalEffect("g", frozenset({"c"}), False)})),
        "clear_c": Action("clear_c", frozenset(), frozenset({"r"}), frozenset({"c"})),
    }
    theory = DomainTheory({t: None for t in "cgpqr"}, actions)
    problem = Problem(frozenset({"p", "c"}), frozenset({"g", "q"}))
    for sequential, horizon in ((True, 3), (False, 2)):
        found = Proposer(theory, problem, sequential=sequential).all_minimal()
        h, reference = minimal_plans(theory, problem, max_horizon=4, sequential=sequential)
        assert h == horizon and {c.horizon for c in found} == {horizon}
        assert any("clear_c" in c.actions() for c in found)   # (or make g again)
        assert {prune(theory, problem, p) for p in reference} == {c.steps for c in found}
        for cand in found:
            assert simulate(theory, problem, cand.steps).valid
    parallel = Proposer(theory, problem).all_minimal()
    assert {c.steps for c in parallel} == {(frozenset({"make_g", "clear_c"}),
                                            frozenset({"use_g"}))}
