"""``gstl plan`` end to end: the paper's story, JSON, Gantt, exit codes, bad input, the task.

The domain is the paper's with a1's side effect s4 conditional on s2
(tests/data/table_setting/conditional.lp); the problem is asp/table_setting/problem.lp.
"""

from __future__ import annotations

import json

import pytest

from gstl.cli import main
from gstl.planning.loop import FIRST_RULE, Planner, PlanStatus
from gstl.planning.reference import minimal_plans
from gstl.planning.spatial import checker_for
from gstl.planning.verifier import Rule
from gstl.theory import Problem, load
from tests.helpers.occurrence_checks import assert_sound
from tests.helpers.paths import ROOT

DOMAIN = ROOT / "tests" / "data" / "table_setting" / "conditional.lp"
PROBLEM = ROOT / "asp" / "table_setting" / "problem.lp"


@pytest.fixture(scope="module")
def checker():
    checker = checker_for(load(DOMAIN, PROBLEM)[0])
    yield checker
    checker.close()


def _args(root, *extra, domain=DOMAIN, problem=PROBLEM):
    return ["plan", str(domain), str(problem), *extra]


PAPER_ORDERS = {("a3", "a2", "a1"), ("a1", "a4", "a3"), ("a1", "a3", "a4"), ("a3", "a1", "a4")}


@pytest.fixture
def fork_path(tmp_path):
    """A domain rule leaving only the paper's a3, a2, a1 (the plate is never moved)."""
    rule = tmp_path / "fork_path.lp"
    rule.write_text("#program step(t).\n:- do(a4, t).\n")
    return str(rule)


def test_plan_json_five_seconds(root, capsys, checker, fork_path):
    assert main(_args(root, "--json")) == 0
    out = json.loads(capsys.readouterr().out)
    assert_sound(checker, [out])
    assert tuple(p["action"] for p in out["plan"]) in PAPER_ORDERS   # whichever comes first
    assert out["status"] == "feasible" and out["makespan"] == 38
    assert main(_args(root, "--json", "--encoding", fork_path)) == 0
    out = json.loads(capsys.readouterr().out)
    assert [p["action"] for p in out["plan"]] == ["a3", "a2", "a1"]
    assert not any(o["term"] == "s4" for o in out["occurrences"])  # its condition s2 is gone
    assert out["notes"] == []
    assert out["summary"] == "feasible plan (1 candidate(s) tried): a3, a2, a1"
    assert out["selection"] == FIRST_RULE and out["tie_rule"] is None  # says it did not compare
    assert out["status"] == "feasible" and out["makespan"] == 38
    assert out["candidates_tried"] == 1
    assert [p["start"] for p in out["plan"]] == [2, 14, 26]
    assert {"action", "start", "end"} <= set(out["plan"][0])
    assert any(o["term"] == "s1star" and o["end"] is None for o in out["occurrences"])


def test_slow_plate_loop_returns_a3_a2_a1(root, capsys, tmp_path, checker):
    gantt = tmp_path / "plan.png"
    code = main(_args(root, "--durations", str(root / "asp/table_setting/slow_plate.lp"),
                      "--all", "--json", "--plot-gantt", str(gantt)))
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert [p["action"] for p in out["plan"]] == ["a3", "a2", "a1"] and out["makespan"] == 38
    assert out["selection"] is None  # every candidate verified: the least makespan, no "first"
    assert_sound(checker, [out])
    for c in out["candidates"]:  # every order that moves the plate misses the deadline
        if ["a4"] in c["order"]:
            # a4 last: the hand lets go after 40 s (makespan); a4 before a3: the goals come late
            assert c["status"] == "temporal" and c["rule"] in ("psi", "makespan")
            assert c["relaxed_makespan"] == 48
            if c["rule"] == "psi":
                assert "ψ = <>_[0,40]" in c["reasons"][0]
    assert gantt.read_bytes()[:4] == b"\x89PNG"


def test_text_timeline_and_infeasible_exit(root, capsys, tmp_path, fork_path):
    assert main(_args(root, "--encoding", fork_path)) == 0
    text = capsys.readouterr().out
    assert "makespan 38" in text and "s1star" in text and "note:" not in text
    gantt = tmp_path / "none.png"
    assert main(_args(root, "--deadline", "30", "--plot-gantt", str(gantt))) == 1
    captured = capsys.readouterr()
    assert not gantt.exists()
    assert main(_args(root, "--deadline", "30", "--json")) == 1
    out = json.loads(capsys.readouterr().out)
    relaxed = {", ".join(s[0] for s in c["order"]): c["relaxed_makespan"]
               for c in out["candidates"]}
    best = min(m for m in relaxed.values() if m is not None)
    tied = "; ".join(o for o, m in relaxed.items() if m == best)
    assert best == 38 and "a3, a2, a1" in tied
    line = f"infeasible: best makespan 38 s ({tied}) > deadline 30 s"
    assert out["summary"] == line
    first, *rest = captured.out.splitlines()
    assert first == line  # the answer in one line first
    assert all(c["rule"] == "psi" for c in out["candidates"])
    for c in out["candidates"]:
        order = ",".join(s[0] for s in c["order"])
        assert f"  {order}: temporal (rule psi, makespan 38 without the deadline)" in rest
    assert "constraints in conflict" not in captured.out  # the cores only under -v
    assert main(_args(root, "--deadline", "30", "-v")) == 1
    verbose = capsys.readouterr().out
    assert verbose.splitlines()[0] == line and "constraints in conflict" in verbose


def test_the_task_drives_the_proposer(root, capsys, checker):
    """--task plans for ψ's goals only: every candidate tried is a shortest plan for s1star and
    s3star (the BFS reference), never one for all three goals."""
    theory, problem = load(DOMAIN, PROBLEM)
    horizon, plans = minimal_plans(theory, Problem(problem.init, frozenset({"s1star", "s3star"})))
    shortest = {tuple(a for step in p for a in sorted(step)) for p in plans}
    assert horizon == 2 and shortest
    assert main(_args(root, "--task", "<>_[0,30] (s1star & s3star)", "--all", "--json")) == 0
    out = json.loads(capsys.readouterr().out)
    tried = {tuple(a for s in c["order"] for a in s) for c in out["candidates"]}
    assert tried <= shortest and tuple(p["action"] for p in out["plan"]) in shortest
    assert out["makespan"] == 26 and out["deadline"] == 30 and out["goal_time"] <= 30
    assert_sound(checker, [out])


def test_a_task_fact_in_the_problem_file(root, capsys, tmp_path):
    problem = tmp_path / "problem.lp"
    problem.write_text(PROBLEM.read_text() + '\ntask("<>_[0,30] (s1star & s3star)").\n')
    assert main(_args(root, "--json", problem=problem)) == 0
    out = json.loads(capsys.readouterr().out)
    assert {p["action"] for p in out["plan"]} == {"a1", "a3"} and out["deadline"] == 30
    problem.write_text(PROBLEM.read_text() + "\ntask(42).\n")
    assert main(_args(root, problem=problem)) == 2
    err = capsys.readouterr().err
    assert "line 7" in err and "quoted GSTL text" in err and err.count("\n") == 1


def test_maintained_terms_constrain_the_proposer(root, capsys):
    """□[0,40] s3 (the spoon stays where it is) forbids a2, which deletes s3: the fork must come
    to the plate by a1, a4 (the paper's domain as written, where a1 always adds s4)."""
    plain = ROOT / "tests" / "data" / "table_setting" / "unconditional.lp"
    assert main(_args(root, "--task", "<>_[0,40] s2star", "--json", domain=plain)) == 0
    assert [p["action"] for p in json.loads(capsys.readouterr().out)["plan"]] == ["a2"]
    task = "<>_[0,40] s2star & []_[0,40] s3"
    assert main(_args(root, "--task", task, "--json", domain=plain)) == 0
    out = json.loads(capsys.readouterr().out)
    assert [p["action"] for p in out["plan"]] == ["a1", "a4"]
    assert all("a2" not in [a for s in c["order"] for a in s] for c in out["candidates"])
    assert main(_args(root, "--task", "<>_[0,40] s2star & []_[0,40] s2", domain=plain)) == 1
    assert capsys.readouterr().out.startswith("no plan")
    assert main(_args(root, "--task", "<>_[0,40] s2star & []_[0,40] s4", domain=plain)) == 1
    assert capsys.readouterr().out.startswith(
        "no plan: the task maintains s4 from the start, which the initial scene does not hold")
    # a window shorter than the plan is the verifier's alone: a2 may delete s3 after 5
    assert main(_args(root, "--task", "<>_[0,40] s2star & []_[0,5] s3", "--json",
                      domain=plain)) == 0
    out = json.loads(capsys.readouterr().out)
    assert [p["action"] for p in out["plan"]] == ["a2"]
    s3 = next(o for o in out["occurrences"] if o["term"] == "s3")
    assert s3["ended_by"] == "a2@1" and s3["end"] >= 5


def test_deadline_reading_option(root, capsys, fork_path):
    assert main(_args(root, "--deadline", "37", "--encoding", fork_path, "--json")) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["candidates"][0]["rule"] == "makespan"
    assert out["summary"] == "infeasible: best makespan 38 s (a3, a2, a1) > deadline 37 s"
    assert main(_args(root, "--deadline", "37", "--encoding", fork_path, "--json",
                      "--deadline-reading", "psi")) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["makespan"] == 38 and out["goal_time"] <= 37
    assert main(_args(root, "--deadline", "31", "--encoding", fork_path, "--json",
                      "--deadline-reading", "psi")) == 1
    out = json.loads(capsys.readouterr().out)  # the goals hold from 32 at the earliest
    assert out["candidates"][0]["rule"] == "psi"
    assert out["summary"] == ("infeasible: no candidate meets the task by 31 s; without the "
                              "deadline the best makespan is 38 s (a3, a2, a1)")


@pytest.mark.parametrize("extra, message", [
    (["--deadline", "-5"], "must not be negative"),
    (["--deadline", "soon"], "must be a number"),
    (["--smt-solver", "nosuch"], "available: z3"),
    (["--sat-solver", "nosuch"], "cadical153"),
    (["--task", "<>_[0,40] (s1star & teapot)"], "unknown term(s) teapot"),
    (["--task", "<>_[0,40] (s1star | s3star)"], "supported: <>_[a,b] (g1 & ... & gn)"),
    (["--task", "[]_[0,40] s1"], "supported: <>_[a,b]"),
    (["--task", "<>_[0,40] s1star", "--deadline", "30"], "differ"),
    (["--time-step", "0"], "--time-step must be positive"),
    (["--time-step", "fast"], "--time-step must be a number"),
    (["--max-horizon", "-1"], "--max-horizon"),
    (["--plot-gantt", "plan.txt"], ".png"),
])
def test_bad_input_exit_2(root, capsys, extra, message):
    assert main(_args(root, *extra)) == 2
    err = capsys.readouterr().err
    assert message in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.parametrize("fact, message", [
    ("duration(a4, -10, -10).", "must not be negative"),
    ('duration(a4, "ten", "ten").', "must be a number"),
    ("duration(a4, 10, 5).", "above max"),
    ("duration(a9, 1, 1).", "unknown action"),
])
def test_bad_durations_file(root, capsys, tmp_path, fact, message):
    path = tmp_path / "d.lp"
    path.write_text(fact + "\n")
    assert main(_args(root, "--durations", str(path))) == 2
    err = capsys.readouterr().err
    assert message in err and f"{path}, line 1" in err  # the unknown action named no file


def test_no_plan(tmp_path, capsys):
    path = tmp_path / "d.lp"
    path.write_text('term(s). term(t). term(h). gstl(s, "C_E^2 (cup & N_E^top plate)").\n'
                    "action(a). agent(a, hand). hand_term(a, h). pre(a, t). add(a, s).\n"
                    "init(s). goal(t).\n")
    assert main(["plan", str(path), str(path), "--json", "--max-horizon", "3"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "no_plan" and out["candidates_tried"] == 0 and out["reasons"]


def test_planner_api(checker):
    theory, problem = load(DOMAIN, PROBLEM)
    result = Planner(theory, problem, durations={"a4": 10}).plan()
    assert result.status is PlanStatus.FEASIBLE and result.makespan == 38
    assert [p["action"] for p in result.plan] == ["a3", "a2", "a1"]
    assert result.to_json()["candidates_tried"] == result.candidates_tried >= 1
    assert result.to_json()["status"] == "feasible"
    assert all(v.status == "temporal" and v.rule in (Rule.PSI, Rule.MAKESPAN)
               for v in result.verdicts[:-1])
    assert_sound(checker, [v.schedule for v in result.verdicts if v.schedule is not None])
    with pytest.raises(Exception, match="negative"):
        Planner(theory, problem, durations={"a4": -1})


def test_durations_override_learned_timing_bounds(tmp_path):
    """A duration given for the plan replaces an action's learned overlap and hand-term bounds
    (the paper's model for that action); without it the learned bounds are read."""
    text = DOMAIN.read_text() + "overlap(a3, pre, 2, 2). overlap(a3, effect, 2, 2).\n"
    path = tmp_path / "mined.lp"
    path.write_text(text)
    theory, problem = load(path, PROBLEM)
    learned = Planner(theory, problem, task=None).verifier.verify([{"a3"}, {"a2"}, {"a1"}])
    a3 = next(a for a in learned.schedule.actions if a.action == "a3")
    assert (a3.start, a3.end) == (2, 7) and a3.duration is None  # 2 + 1 + 2
    assert any("duration of a3 not read" in n for n in learned.notes)
    given = Planner(theory, problem, durations={"a3": 5}).verifier.verify(
        [{"a3"}, {"a2"}, {"a1"}])
    a3 = next(a for a in given.schedule.actions if a.action == "a3")
    assert (a3.start, a3.end, a3.duration) == (2, 13, 5) and given.schedule.makespan == 38
