"""Plan files (``--plan-file``/``--plan-format``) and ``export-pddl --durative``: every file a
writer produces is read back by ``gstl validate``, an imported task's IPC file by
unified-planning's own plan reader and validator, and the durative domain by its PDDL reader."""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.planning.planfile import decimal, pddl21_text, plan_format
from gstl.planning.schedule import ActionTiming, Schedule
from tests.helpers.paths import ROOT

TABLE = ROOT / "asp" / "table_setting"
DOMAIN, PROBLEM = str(TABLE / "domain.lp"), str(TABLE / "problem.lp")
BENCH = Path("/work/shared/benchmarks/pddl")


def plan_lines(path: Path) -> list[str]:
    """The non-comment lines of a plan file."""
    return [line for line in path.read_text().splitlines() if line and not line.startswith(";")]


# ---------------------------------------------------------------- formats and numbers


@pytest.mark.parametrize(("name", "fmt"), [
    ("p.ipc", "ipc"), ("p.plan", "ipc"), ("p.SOLN", "ipc"), ("sas_plan.sol", "ipc"),
    ("p.pddl21", "pddl21"), ("p.tplan", "pddl21"), ("p.json", "json"), ("plan", "json"),
    ("p.txt", "json")])
def test_format_from_the_suffix(name, fmt):
    assert plan_format(name) == fmt
    assert plan_format(name, "ipc") == "ipc"  # a named format wins


@given(st.integers(-10**6, 10**6), st.integers(0, 6), st.integers(0, 6))
def test_decimal_is_exact_with_at_least_three_digits(numerator, twos, fives):
    value = Fraction(numerator, 2 ** twos * 5 ** fives)
    text = decimal(value, "t")
    assert Fraction(text) == value
    assert len(text.split(".")[1]) >= 3


@given(st.integers(1, 10**6), st.sampled_from([3, 7, 30, 90]))
def test_decimal_refuses_to_round(numerator, denominator):
    value = Fraction(numerator, denominator)
    assume(value.denominator % 3 == 0 or value.denominator % 7 == 0)  # not cancelled away
    with pytest.raises(GstlError, match="no exact decimal"):
        decimal(value, "t")


def timing(name: str, step: int, start: int, end: int) -> ActionTiming:
    return ActionTiming(name, step, None, start, end, None)


def test_pddl21_refuses_steps_a_reader_would_merge_or_reorder():
    from gstl.theory import load

    theory, _ = load(DOMAIN, PROBLEM)
    same_start = Schedule((timing("a1", 1, 2, 13), timing("a3", 2, 2, 13)), (), 13)
    with pytest.raises(GstlError, match="a3@2 starts at 2.000 with or before a1@1"):
        pddl21_text(theory, same_start)
    later_first = Schedule((timing("a1", 1, 5, 13), timing("a3", 2, 2, 13)), (), 13)
    with pytest.raises(GstlError, match="a1@1 starts at 5.000 with or before a3@2"):
        pddl21_text(theory, later_first)
    one_step = Schedule((timing("a1", 1, 2, 13), timing("a3", 1, 2, 7)), (), 13)
    assert pddl21_text(theory, one_step) == ("2.000: (a1) [11.000]\n2.000: (a3) [5.000]\n"
                                              "; makespan = 13.000\n")


# ---------------------------------------------------------------- the table-setting domain


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize(("name", "fmt"), [("p.ipc", None), ("p.tplan", None),
                                           ("p.json", None), ("plain", "pddl21")])
def test_plan_file_round_trip(capsys, tmp_path, name, fmt):
    path = tmp_path / name
    extra = ["--plan-format", fmt] if fmt else []
    code, out, _ = run(capsys, "plan", DOMAIN, PROBLEM, "--json", "--plan-file", str(path),
                       *extra)
    assert code == 0
    printed = json.loads(out)
    code, out, err = run(capsys, "validate", DOMAIN, PROBLEM, str(path))
    assert (code, err) == (0, "") and out.startswith("valid (simulated 3 steps")
    actions = printed["actions"]
    texts = plan_lines(path)
    kind = fmt or plan_format(name)
    if kind == "json":
        assert json.loads(path.read_text()) == {**printed, "seconds": json.loads(
            path.read_text())["seconds"]}
    elif kind == "ipc":
        assert texts == [f"({a['action']})" for a in actions]
        assert path.read_text().splitlines()[-1] == f"; cost = {len(actions)} (unit cost)"
    else:
        assert texts == [f"{a['start']}.000: ({a['action']}) [{a['end'] - a['start']}.000]"
                         for a in actions]


def test_plan_file_of_the_chosen_order_among_ties(capsys, tmp_path):
    path = tmp_path / "p.ipc"
    code, out, _ = run(capsys, "plan", DOMAIN, PROBLEM, "--all", "--json",
                       "--plan-file", str(path))
    assert code == 0
    printed = json.loads(out)
    assert plan_lines(path) == [f"({a['action']})" for a in printed["actions"]]
    if len(printed["ties"]) > 1:  # the comment names every tied order and the rule
        assert printed["tie_rule"] in path.read_text()


def test_propose_plan_files(capsys, tmp_path):
    ipc, js = tmp_path / "c.ipc", tmp_path / "c.json"
    code, out, _ = run(capsys, "propose", DOMAIN, PROBLEM, "--all", "--json")
    assert code == 0
    printed = json.loads(out)
    assert run(capsys, "propose", DOMAIN, PROBLEM, "--all", "--plan-file", str(ipc))[0] == 0
    assert run(capsys, "propose", DOMAIN, PROBLEM, "--all", "--plan-file", str(js))[0] == 0
    assert json.loads(js.read_text()) == printed
    first = printed["candidates"][0]["actions"]
    assert plan_lines(ipc) == [f"({a})" for a in first]
    comments = [line for line in ipc.read_text().splitlines() if line.startswith(";")]
    assert len(comments) == len(printed["candidates"]) + 1  # one per other candidate, cost
    for path in (ipc, js):
        code, out, _ = run(capsys, "validate", DOMAIN, PROBLEM, str(path))
        assert code == 0, out


def test_propose_refuses_pddl21(capsys, tmp_path):
    code, _, err = run(capsys, "propose", DOMAIN, PROBLEM, "--plan-file",
                       str(tmp_path / "c.tplan"))
    assert code == 2 and "gstl propose has none" in err
    assert len(err.strip().splitlines()) == 1
    with pytest.raises(SystemExit) as exit_:  # not among propose's --plan-format choices
        main(["propose", DOMAIN, PROBLEM, "--plan-file", str(tmp_path / "c.ipc"),
              "--plan-format", "pddl21"])
    assert exit_.value.code == 2
    assert not list(tmp_path.iterdir())


def test_no_plan_no_plan_file(capsys, tmp_path):
    path = tmp_path / "p.ipc"
    code, _, err = run(capsys, "plan", DOMAIN, PROBLEM, "--deadline", "20",
                       "--plan-file", str(path))
    assert code == 1 and f"{path} not written" in err
    assert not path.exists()


def test_plan_file_naming_a_directory_is_exit_2(capsys, tmp_path):
    code, _, err = run(capsys, "plan", DOMAIN, PROBLEM, "--plan-file", str(tmp_path))
    assert code == 2 and "is a folder" in err and err.count("\n") == 1


# ---------------------------------------------------------------- an imported IPC task


@pytest.fixture(scope="module")
def gripper(tmp_path_factory):
    folder = BENCH / "gripper"
    if not folder.exists():
        pytest.skip("PDDL benchmarks not present")
    out = tmp_path_factory.mktemp("gripper") / "facts.lp"
    assert main(["import-pddl", str(folder / "domain.pddl"), str(folder / "task01.pddl"),
                 "-o", str(out)]) == 0
    return folder, out


@pytest.mark.parametrize("command", ["plan", "propose"])
def test_ipc_file_of_an_imported_task(capsys, tmp_path, gripper, command):
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import PlanValidator

    from gstl.pddl.importer import _quiet_environment

    folder, facts = gripper
    path = tmp_path / "plan.ipc"
    code, _, _ = run(capsys, command, str(facts), "--plan-file", str(path))
    assert code == 0
    lines = plan_lines(path)
    assert lines and all(line.startswith(("(pick ", "(drop ", "(move ")) for line in lines)
    assert path.read_text().splitlines()[-1] == f"; cost = {len(lines)} (unit cost)"
    code, out, _ = run(capsys, "validate", str(facts), str(path))
    assert code == 0 and out.startswith("valid")
    # the independent validator reads the file itself, against the original PDDL
    _quiet_environment()
    reader = PDDLReader()
    problem = reader.parse_problem(str(folder / "domain.pddl"), str(folder / "task01.pddl"))
    plan = reader.parse_plan(problem, str(path))
    assert len(plan.actions) == len(lines)
    with PlanValidator(name="sequential_plan_validator") as validator:
        assert validator.validate(problem, plan).status is ValidationResultStatus.VALID
    # and rejects it without its last action: the check can fail
    short = tmp_path / "short.ipc"
    short.write_text("\n".join(lines[:-1]) + "\n")
    with PlanValidator(name="sequential_plan_validator") as validator:
        verdict = validator.validate(problem, reader.parse_plan(problem, str(short)))
    assert verdict.status is not ValidationResultStatus.VALID


# ---------------------------------------------------------------- export-pddl --durative


def read_pddl(folder: Path):
    from unified_planning.io import PDDLReader

    from gstl.pddl.importer import _quiet_environment

    _quiet_environment()
    return PDDLReader().parse_problem(str(folder / "domain.pddl"), str(folder / "problem.pddl"))


def test_durative_export_reads_in_unified_planning(capsys, tmp_path):
    from unified_planning.model import DurativeAction

    from gstl.theory import load

    theory, _ = load(DOMAIN, PROBLEM)
    assert main(["export-pddl", DOMAIN, PROBLEM, "-o", str(tmp_path), "--durative"]) == 0
    problem = read_pddl(tmp_path)
    assert {a.name for a in problem.actions} == set(theory.actions)
    for action in problem.actions:
        assert isinstance(action, DurativeAction)
        # duration(a, 5, 5): the hand is busy 5 + 1 + 5, as in the README's timing model
        assert (action.duration.lower.constant_value(),
                action.duration.upper.constant_value()) == (11, 11)
        conditions = {str(c) for cs in action.conditions.values() for c in cs}
        assert conditions == {*theory.actions[action.name].pre, "free_hand"}
    a1 = problem.action("a1")
    assert any(e.is_conditional() for es in a1.effects.values() for e in es)
    # a planner reads the conditional add at a1's end, only when s2 held at its start
    assert "if s2 then a1_s4_pending := true" in str(a1)
    assert "if a1_s4_pending then s4 := true" in str(a1)


def test_durative_duration_is_what_a_timed_plan_file_says(capsys, tmp_path):
    """One meaning of ?duration and [duration]: the timed plan gstl writes for the task fits the
    durative domain it exports, action by action."""
    out = tmp_path / "out"
    assert main(["export-pddl", DOMAIN, PROBLEM, "-o", str(out), "--durative", "-q"]) == 0
    durative = read_pddl(out)
    plan = tmp_path / "plan.pddl21"
    assert main(["plan", DOMAIN, PROBLEM, "--plan-file", str(plan), "-q"]) == 0
    capsys.readouterr()
    lines = [x for x in plan.read_text().splitlines() if x and not x.startswith(";")]
    assert lines
    for line in lines:
        name = line.split("(")[1].split(")")[0].strip()
        length = Fraction(line.rsplit("[", 1)[1].rstrip("]"))
        bounds = durative.action(name).duration
        assert bounds.lower.constant_value() <= length <= bounds.upper.constant_value()


def test_duration_bounds_survive(tmp_path):
    text = (TABLE / "domain.lp").read_text().replace(
        "duration(a3, 5, 5)", "duration(a3, 2, \"4.5\"). hand_duration(a3, 6, \"9.5\")")
    domain = tmp_path / "domain.lp"
    domain.write_text(text)
    out = tmp_path / "out"
    assert main(["export-pddl", str(domain), PROBLEM, "-o", str(out), "--durative"]) == 0
    # the hand term is at least 2 + 1 + 2 long, and hand_duration narrows it to [6, 9.5]
    assert "(and (>= ?duration 6) (<= ?duration 9.5))" in (out / "domain.pddl").read_text()
    a3 = read_pddl(out).action("a3")
    assert (a3.duration.lower.constant_value(), a3.duration.upper.constant_value()) \
        == (6, Fraction(19, 2))


def test_hand_term_bounds_hold_for_every_verified_schedule():
    """The computed bounds are the verifier's: every hand term of a verified plan lies in them,
    and the least one is reached by the earliest schedule of a one-action plan."""
    from gstl.planning.loop import Planner
    from gstl.planning.temporal.hand_length import hand_term_bounds
    from gstl.theory import load

    theory, problem = load(DOMAIN, PROBLEM)
    bounds = {a: hand_term_bounds(theory, theory.actions[a]) for a in theory.actions}
    result = Planner(theory, problem).plan()
    assert result.schedule is not None
    for timing in result.schedule.ordered():
        lo, hi = bounds[timing.action]
        assert lo <= timing.end - timing.start and (hi is None or timing.end - timing.start <= hi)
    assert min(t.end - t.start for t in result.schedule.ordered()) == 11


def test_export_without_durative_is_todays(tmp_path):
    from gstl.pddl.exporter import domain_text
    from gstl.theory import load

    theory, _ = load(DOMAIN, PROBLEM)
    assert main(["export-pddl", DOMAIN, PROBLEM, "-o", str(tmp_path)]) == 0
    written = (tmp_path / "domain.pddl").read_text()
    assert written == domain_text(theory, "table_setting")[0]
    assert "(:action a1" in written and "durative" not in written


def test_durative_needs_durations(capsys, tmp_path, gripper):
    _, facts = gripper
    code, _, err = run(capsys, "export-pddl", str(facts), str(facts), "-o", str(tmp_path / "o"),
                       "--durative")
    assert code == 2 and "has no duration/3 fact" in err
    assert not (tmp_path / "o").exists() or not list((tmp_path / "o").iterdir())


def test_export_refuses_encoding_rules(capsys, tmp_path):
    rules = tmp_path / "rules.lp"
    rules.write_text(":- occurs(a2, T).\n")
    code, _, err = run(capsys, "export-pddl", DOMAIN, PROBLEM, "-o", str(tmp_path / "o"),
                       "--encoding", str(rules))
    assert code == 2 and "PDDL cannot express proposer rules" in err
    assert len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o").exists()


def test_pddl21_times_are_exact_or_refused(capsys, tmp_path):
    quarter, thirtieth = tmp_path / "quarter.tplan", tmp_path / "thirtieth.tplan"
    code, out, _ = run(capsys, "plan", DOMAIN, PROBLEM, "--time-step", "1/4", "--json",
                       "--plan-file", str(quarter))
    assert code == 0
    starts = [Fraction(str(a["start"])) for a in json.loads(out)["actions"]]
    assert [Fraction(line.split(":")[0]) for line in plan_lines(quarter)] == starts
    assert run(capsys, "validate", DOMAIN, PROBLEM, str(quarter))[0] == 0
    code, out, err = run(capsys, "plan", DOMAIN, PROBLEM, "--time-step", "1/30",
                         "--plan-file", str(thirtieth))
    assert code == 2 and "no exact decimal" in err and len(err.strip().splitlines()) == 1
    assert not thirtieth.exists()
