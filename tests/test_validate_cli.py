"""``gstl validate``: every plan format, valid and invalid, and bad input with exit 2."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from gstl.cli import main
from tests.helpers.paths import ROOT
from tests.helpers.pddl import needs_pddl

TABLE = ROOT / "asp" / "table_setting"
DOMAIN, PROBLEM = str(TABLE / "domain.lp"), str(TABLE / "problem.lp")
BENCH = Path("/work/shared/benchmarks/pddl")


def validate(capsys, plan: Path, *extra: str, domain: str = DOMAIN, problem: str = PROBLEM):
    code = main(["validate", domain, problem, str(plan), *extra])
    out, err = capsys.readouterr()
    return code, out, err


@pytest.fixture(scope="module")
def plan_json() -> dict:
    """``gstl plan --json`` of the paper's plan a3, a2, a1 (makespan 38)."""
    from gstl.planning.loop import PlanResult
    from gstl.planning.verifier import Verifier
    from gstl.theory import load

    verdict = Verifier(*load(DOMAIN, PROBLEM)).verify([{"a3"}, {"a2"}, {"a1"}])
    return PlanResult("feasible", verdict.schedule, 1, [], [verdict]).to_json()


def write(tmp_path: Path, name: str, content) -> Path:
    path = tmp_path / name
    path.write_text(content if isinstance(content, str) else json.dumps(content))
    return path


# ---------------------------------------------------------------- gstl's JSON


def test_plan_json_valid(capsys, tmp_path, plan_json):
    code, out, _ = validate(capsys, write(tmp_path, "plan.json", plan_json))
    assert code == 0
    assert out.strip() == "valid (simulated 3 steps, monitored 4 formulas)"


def test_plan_cli_output_validates(capsys, tmp_path):
    assert main(["plan", DOMAIN, PROBLEM, "--json"]) == 0
    out = capsys.readouterr().out
    assert json.loads(out)["validation"]["valid"] is True
    code, out, _ = validate(capsys, write(tmp_path, "p.json", out))
    assert code == 0 and out.startswith("valid")
    assert main(["plan", DOMAIN, PROBLEM]) == 0
    assert "re-checked: valid (simulated 3 steps, monitored 4 formulas)" in capsys.readouterr().out


def test_plan_json_as_validation_json(capsys, tmp_path, plan_json):
    code, out, _ = validate(capsys, write(tmp_path, "plan.json", plan_json), "--json")
    data = json.loads(out)
    assert code == 0 and data["valid"] is True and data["formulas_monitored"] == 4


def test_plan_json_wrong_order(capsys, tmp_path, plan_json):
    bad = json.loads(json.dumps(plan_json))
    for a in bad["actions"]:  # a2 first: a2 deletes s3, a3 needs it
        a["step"] = {"a2": 1, "a3": 2, "a1": 3}[a["action"]]
    code, out, _ = validate(capsys, write(tmp_path, "bad.json", bad))
    assert code == 1
    assert out.splitlines()[0] == "invalid: step 2 (a3): precondition s3 does not hold"


def test_plan_json_overlapping_hands(capsys, tmp_path, plan_json):
    bad = json.loads(json.dumps(plan_json))
    a2 = next(a for a in bad["actions"] if a["action"] == "a2")
    a2["start"] -= 3
    code, out, _ = validate(capsys, write(tmp_path, "bad.json", bad))
    assert code == 1 and "overlap" in out and "a2" in out


def test_plan_json_missed_deadline(capsys, tmp_path, plan_json):
    code, out, _ = validate(capsys, write(tmp_path, "plan.json", plan_json), "--deadline", "37")
    assert code == 1 and "after the deadline 37" in out
    bad = dict(plan_json, deadline=30)  # the JSON's own deadline is the default
    code, out, _ = validate(capsys, write(tmp_path, "bad.json", bad))
    assert code == 1 and "deadline 30" in out


def test_plan_json_broken_formula_window(capsys, tmp_path, plan_json):
    bad = json.loads(json.dumps(plan_json))
    a3 = next(a for a in bad["actions"] if a["action"] == "a3")
    a3["parameters"]["t6"] += 30  # the effect window now reaches past s3star's... and more
    a3["windows"][2]["end"] += 30
    a3["parameters"]["t5"] = a3["parameters"]["t6"]
    a3["windows"][2]["start"] = a3["windows"][2]["end"]
    code, out, _ = validate(capsys, write(tmp_path, "bad.json", bad), "--json")
    data = json.loads(out)
    assert code == 1 and data["valid"] is False
    assert any(f["rule"] == "formula" and f["action"] == "a3" for f in data["failures"])


def test_plan_json_missing_occurrence(capsys, tmp_path, plan_json):
    bad = dict(plan_json, occurrences=[o for o in plan_json["occurrences"]
                                       if o["term"] != "s2star"])
    code, out, _ = validate(capsys, write(tmp_path, "bad.json", bad))
    assert code == 1 and "s2star" in out


def test_propose_json(capsys, tmp_path):
    assert main(["propose", DOMAIN, PROBLEM, "--all", "--json"]) == 0
    proposed = json.loads(capsys.readouterr().out)
    code, out, _ = validate(capsys, write(tmp_path, "cands.json", proposed))
    assert code == 0 and out.count("valid (simulated 3 steps") == len(proposed["candidates"])
    proposed["candidates"][0]["steps"] = [["a2"], ["a3"], ["a1"]]
    code, out, _ = validate(capsys, write(tmp_path, "bad.json", proposed), "--json")
    data = json.loads(out)
    assert code == 1 and data["valid"] is False and data["candidates"][0]["valid"] is False
    assert all(c["valid"] for c in data["candidates"][1:])


# ---------------------------------------------------------------- IPC and timed plans


def test_ipc_plan(capsys, tmp_path):
    good = "; found by hand\n(a3)\n(A2)  ; spacing and case as PDDL ignores them\n( a1 )\n" \
           "; cost = 3 (unit cost)\n"
    code, out, _ = validate(capsys, write(tmp_path, "plan.ipc", good))
    assert code == 0 and out.startswith("valid (simulated 3 steps")
    code, out, _ = validate(capsys, write(tmp_path, "bad.ipc", "(a2)\n(a3)\n(a1)\n"))
    assert code == 1 and out.startswith("invalid: step 2 (a3): precondition s3 does not hold")


def test_timed_plan(capsys, tmp_path):
    good = "0.000: (a3) [11.000]\n12.000: (a2) [11.000]\n24.000: (a1) [11.000]\n"
    code, out, _ = validate(capsys, write(tmp_path, "plan.txt", good))
    assert code == 0 and out.startswith("valid")
    overlap = "0.000: (a3) [11.000]\n10.000: (a2) [11.000]\n22.000: (a1) [11.000]\n"
    code, out, _ = validate(capsys, write(tmp_path, "overlap.txt", overlap))
    assert code == 1 and "overlap" in out and "step 2 (a2)" in out
    late = "0.000: (a3) [11.000]\n12.000: (a2) [11.000]\n30.000: (a1) [11.000]\n"
    code, out, _ = validate(capsys, write(tmp_path, "late.txt", late))
    assert code == 1 and "makespan 41 is after the deadline 40" in out
    order = "0: (a2) [5]\n6: (a3) [5]\n12: (a1) [5]\n"
    code, out, _ = validate(capsys, write(tmp_path, "order.txt", order))
    assert code == 1 and "precondition s3 does not hold" in out


def test_two_hands_timed_plan_runs_in_parallel(capsys, tmp_path):
    two = str(TABLE / "two_hands.lp")
    plan = "0: (a1_left) [11]\n0: (a3_right) [11]\n12: (a4_left) [11]\n"
    code, out, _ = validate(capsys, write(tmp_path, "p.txt", plan), domain=two)
    assert code == 0, out
    clash = "0: (a1_left) [11]\n5: (a2_right) [11]\n20: (a4_left) [11]\n"
    code, out, _ = validate(capsys, write(tmp_path, "c.txt", clash), domain=two)
    assert code == 1 and "at the same time" in out


def test_format_forced(capsys, tmp_path):
    path = write(tmp_path, "plan.json", "(a3)\n(a2)\n(a1)\n")
    code, _, err = validate(capsys, path, "--format", "json")
    assert code == 2 and "not JSON" in err
    code, out, _ = validate(capsys, path, "--format", "ipc")
    assert code == 0


# ---------------------------------------------------------------- bad input: exit 2


@pytest.mark.parametrize(("content", "expected"), [
    ("(a3)\n(fly)\n", "line 2: unknown action (fly)"),
    ("(a3)\na2\n", "line 2: expected one action"),
    ("0.000: (a3) [11.000]\nsoon: (a2) [5]\n", "line 2: start time must be a number"),
    ("0.000: (a3) [11.000]\n1: a2 [5]\n", "line 2: expected '(action)'"),
    ("0.000: (a3)\n", "line 1: expected '[duration]'"),
    ("0.000: (a3) [-1]\n", "line 1: duration must not be negative"),
    ("; nothing\n", "no action lines"),
    ('{"status": "infeasible", "plan": []}', "holds no plan (status infeasible)"),
    ('{"actions": [{"action": "a3"}], "occurrences": [], "makespan": 1}',
     "actions[0]: missing field 'step'"),
    ('{"plan": [', "not JSON"),
    ('{"horizon": 3, "candidates": [{"steps": [["a9"]]}]}', "unknown action a9"),
])
def test_bad_plan_file_names_file_and_line(capsys, tmp_path, content, expected):
    path = write(tmp_path, "plan.txt", content)
    code, out, err = validate(capsys, path)
    assert code == 2 and out == ""
    assert str(path) in err and expected in err
    assert "Traceback" not in err and len(err.strip().splitlines()) == 1


def test_bad_json_field_type(capsys, tmp_path, plan_json):
    bad = json.loads(json.dumps(plan_json))
    bad["actions"][0]["start"] = "early"
    code, _, err = validate(capsys, write(tmp_path, "bad.json", bad))
    assert code == 2 and "actions[0].start: expected a number" in err


def test_unreadable_plan(capsys, tmp_path):
    code, _, err = validate(capsys, tmp_path / "missing.txt")
    assert code == 2 and "cannot read plan file" in err


# ---------------------------------------------------------------- PDDL tasks


@pytest.fixture(scope="module")
def gripper(tmp_path_factory):
    folder = BENCH / "gripper"
    if not folder.exists():
        pytest.skip("PDDL benchmarks not present")
    out = tmp_path_factory.mktemp("gripper") / "facts.lp"
    assert main(["import-pddl", str(folder / "domain.pddl"), str(folder / "task01.pddl"),
                 "-o", str(out)]) == 0
    return folder, out


GRIPPER_PLAN = """\
(pick ball1 rooma left)
(pick ball2 rooma right)
(move rooma roomb)
(drop ball1 roomb left)
(drop ball2 roomb right)
(move roomb rooma)
(pick ball3 rooma left)
(pick ball4 rooma right)
(move rooma roomb)
(drop ball3 roomb left)
(drop ball4 roomb right)
"""


@needs_pddl
def test_ipc_plan_of_an_imported_task(capsys, tmp_path, gripper):
    folder, facts = gripper
    pddl = ["--pddl", str(folder / "domain.pddl"), str(folder / "task01.pddl")]
    plan = write(tmp_path, "plan.ipc", GRIPPER_PLAN + "; cost = 11 (unit cost)\n")
    code, out, _ = validate(capsys, plan, *pddl, domain=str(facts), problem=str(facts))
    assert code == 0
    assert out.strip() == ("valid (simulated 11 steps, monitored 0 formulas, checked by "
                           "unified-planning)")
    assert main(["validate", str(facts), str(plan)]) == 0  # the problem is in the fact file
    capsys.readouterr()
    # import-pddl names its PDDL files (pddl_source/2): the second opinion runs by itself
    code, out, _ = validate(capsys, plan, domain=str(facts), problem=str(facts))
    assert code == 0 and "checked by unified-planning" in out
    bare = tmp_path / "bare.lp"
    bare.write_text("".join(line for line in facts.read_text().splitlines(keepends=True)
                            if not line.startswith("pddl_source(")))
    code, out, _ = validate(capsys, plan, domain=str(bare), problem=str(bare))
    assert code == 0 and "--pddl" in out  # says the second opinion did not run
    short = write(tmp_path, "short.ipc", "\n".join(GRIPPER_PLAN.splitlines()[:-1]))
    code, out, _ = validate(capsys, short, *pddl, domain=str(facts), problem=str(facts))
    assert code == 1 and "goal at_ball4_roomb does not hold" in out
    assert "unified-planning's validator rejects the plan" in out
    wrong = write(tmp_path, "wrong.ipc", "(pick ball1 rooma left)\n(fly ball1)\n")
    code, _, err = validate(capsys, wrong, domain=str(facts), problem=str(facts))
    assert code == 2 and "line 2: unknown action (fly ball1)" in err


@needs_pddl
def test_pddl_source_fact_runs_the_pddl_validator(capsys, tmp_path, gripper):
    folder, facts = gripper
    named = tmp_path / "named.lp"
    named.write_text(facts.read_text() + f'\npddl_source("{folder / "domain.pddl"}", '
                     f'"{folder / "task01.pddl"}").\n')
    assert main(["plan", str(named), "--sequential"]) == 0
    assert "checked by unified-planning)" in capsys.readouterr().out.splitlines()[-1]
    short = write(tmp_path, "short.ipc", "\n".join(GRIPPER_PLAN.splitlines()[:-1]))
    code, out, _ = validate(capsys, short, domain=str(named), problem=str(named))
    assert code == 1 and "unified-planning's validator rejects the plan" in out


def test_missing_pddl_extra_is_exit_2_naming_it(tmp_path):
    """Without unified-planning installed (hidden from the import system in a fresh
    interpreter), --pddl is bad input that names the extra, not a traceback."""
    import subprocess
    import sys

    plan = write(tmp_path, "plan.ipc", "(a3)\n(a2)\n(a1)\n")
    code = ("import sys; sys.modules['unified_planning'] = None; "
            "sys.modules['unified_planning.shortcuts'] = None; from gstl.cli import main; "
            f"sys.exit(main(['validate', {DOMAIN!r}, {PROBLEM!r}, {str(plan)!r}, "
            "'--pddl', 'd.pddl', 't.pddl']))")
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=ROOT, timeout=120)
    assert run.returncode == 2, run.stderr
    assert "pip install 'gstl[pddl]'" in run.stderr and "Traceback" not in run.stderr


def test_fractional_plan_json_round_trip(capsys, tmp_path):
    durations = write(tmp_path, "d.lp", 'duration(a1, "5/2", "5/2"). duration(a2, "5/2", "5/2").'
                      '\nduration(a3, "4/3", "4/3"). duration(a4, "5/2", "5/2").\n')
    assert main(["plan", DOMAIN, PROBLEM, "--durations", str(durations), "--json"]) == 0
    out = capsys.readouterr().out
    assert json.loads(out)["validation"]["scale"] == 12  # thirds and halves, doubled
    plan = write(tmp_path, "plan.json", out)
    code, out, _ = validate(capsys, plan, "--durations", str(durations))
    assert code == 0 and out.startswith("valid")  # 20.666666666666668 read back as 62/3
    code, out, _ = validate(capsys, plan)  # checked against 5 s per move
    assert code == 1 and "move duration 1.33333 is outside the bounds [5, 5] of a3" in out


def _paths(value, prefix=()):
    """Every (path, value) inside a JSON value."""
    yield prefix, value
    if isinstance(value, dict):
        for k, v in value.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(value, list):
        for i, v in enumerate(value):
            yield from _paths(v, (*prefix, i))


def test_any_edit_of_the_json_is_answered_not_crashed(tmp_path, plan_json):
    """Every field replaced by any JSON value: exit 0, 1 or 2 with one line, never a
    traceback (the JSON reader accepts only what the schema allows)."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    paths = [p for p, _ in _paths(plan_json) if p and p[0] in ("actions", "occurrences",
                                                                "makespan", "deadline",
                                                                "origin", "goal_time")]
    values = st.sampled_from([None, -1, 0, 3, 2.5, 1e300, True, "x", "a1", [], {}, [1], {"a": 1}])

    @settings(max_examples=150, deadline=None,
              suppress_health_check=[HealthCheck.function_scoped_fixture])
    @given(st.sampled_from(paths), values)
    def edit(path, value):
        data = json.loads(json.dumps(plan_json))
        node = data
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
        plan = tmp_path / "edit.json"
        plan.write_text(json.dumps(data))
        code = main(["validate", DOMAIN, PROBLEM, str(plan)])
        assert code in (0, 1, 2)

    edit()


def test_any_plan_text_is_answered_not_crashed(tmp_path):
    """Random lines from the plan syntaxes' alphabet: exit 0, 1 or 2, never a traceback."""
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    pieces = st.sampled_from(["(", ")", "[", "]", ":", ";", " ", "a1", "a2", "a3", "a4", "0",
                              "1.5", "-2", "12.000", "{", "}", '"', "1/0", "nan", "\t"])
    lines = st.lists(st.lists(pieces, max_size=8).map("".join), max_size=5).map("\n".join)

    @settings(max_examples=200, deadline=None,
              suppress_health_check=[HealthCheck.function_scoped_fixture])
    @given(lines, st.sampled_from([None, "ipc", "timed", "json"]))
    def run(text, fmt):
        plan = tmp_path / "plan.txt"
        plan.write_text(text)
        code = main(["validate", DOMAIN, PROBLEM, str(plan),
                     *(["--format", fmt] if fmt else [])])
        assert code in (0, 1, 2)

    run()
