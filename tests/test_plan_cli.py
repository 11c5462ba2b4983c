"""``gstl plan`` end to end: the paper's story, JSON, Gantt, exit codes, bad input."""

from __future__ import annotations

import json

import pytest

from gstl.cli import main
from gstl.planning.loop import Planner
from gstl.planning.spatial import checker_for
from gstl.theory import load
from tests.occurrence_checks import assert_sound


@pytest.fixture(scope="module")
def checker():
    from tests.conftest import ROOT

    d = ROOT / "asp" / "table_setting"
    checker = checker_for(load(d / "domain.lp", d / "problem.lp")[0])
    yield checker
    checker.close()


def _args(root, *extra):
    d = root / "asp" / "table_setting"
    return ["plan", str(d / "domain.lp"), str(d / "problem.lp"), *extra]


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
    assert not any(o["term"] == "s4" for o in out["occurrences"])  # defeated by s2star
    assert any("s4" in n and "s2star" in n for n in out["notes"])
    assert out["status"] == "feasible" and out["makespan"] == 38
    assert out["candidates_tried"] == 1
    assert [p["start"] for p in out["plan"]] == [2, 14, 26]
    assert {"action", "start", "end"} <= set(out["plan"][0])
    assert any(o["term"] == "s1star" and o["end"] is None for o in out["occurrences"])


def test_slow_plate_loop_returns_a3_a2_a1(root, capsys, tmp_path, checker):
    gantt = tmp_path / "plan.png"
    code = main(_args(root, "--durations", str(root / "asp/table_setting/slow_plate.lp"),
                      "--all", "--json", "--gantt", str(gantt)))
    assert code == 0
    out = json.loads(capsys.readouterr().out)
    assert [p["action"] for p in out["plan"]] == ["a3", "a2", "a1"] and out["makespan"] == 38
    assert_sound(checker, [out])
    by_order = {",".join(s[0] for s in c["order"]): c for c in out["candidates"]}
    assert by_order["a1,a4,a3"]["status"] == "temporal"
    assert "deadline 40" in by_order["a1,a4,a3"]["reasons"][0]
    assert gantt.read_bytes()[:4] == b"\x89PNG"


def test_text_timeline_and_infeasible_exit(root, capsys, tmp_path, fork_path):
    assert main(_args(root, "--encoding", fork_path)) == 0
    text = capsys.readouterr().out
    assert "makespan 38" in text and "s1star" in text
    assert "note: side effect s4 of a1@3 not added" in text
    gantt = tmp_path / "none.png"
    assert main(_args(root, "--deadline", "30", "--gantt", str(gantt))) == 1
    captured = capsys.readouterr()
    assert "infeasible" in captured.out and "deadline 30" in captured.out
    assert not gantt.exists()


@pytest.mark.parametrize("extra, message", [
    (["--deadline", "-5"], "must not be negative"),
    (["--deadline", "soon"], "must be a number"),
    (["--smt-solver", "nosuch"], "available: z3"),
    (["--sat-solver", "nosuch"], "cadical153"),
    (["--task", "<>_[0,40] (s1star & teapot)"], "unknown term(s) teapot"),
    (["--max-horizon", "-1"], "--max-horizon"),
    (["--gantt", "plan.txt"], ".png"),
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
    assert message in capsys.readouterr().err


def test_no_plan(tmp_path, capsys):
    path = tmp_path / "d.lp"
    path.write_text('term(s). term(t). term(h). gstl(s, "C_E^2 (cup & N_E^top plate)").\n'
                    "action(a). agent(a, hand). hand_term(a, h). pre(a, t). add(a, s).\n"
                    "init(s). goal(t).\n")
    assert main(["plan", str(path), str(path), "--json", "--max-horizon", "3"]) == 1
    out = json.loads(capsys.readouterr().out)
    assert out["status"] == "no_plan" and out["candidates_tried"] == 0 and out["reasons"]


def test_planner_api(table_setting, checker):
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    result = Planner(theory, problem, durations={"a4": 10}).plan()
    assert result.status == "feasible" and result.makespan == 38
    assert [p["action"] for p in result.plan] == ["a3", "a2", "a1"]
    assert result.to_json()["candidates_tried"] == result.candidates_tried >= 1
    assert all(v.status == "temporal" for v in result.verdicts[:-1])
    assert_sound(checker, [v.schedule for v in result.verdicts if v.schedule is not None])
    with pytest.raises(Exception, match="negative"):
        Planner(theory, problem, durations={"a4": -1})
