"""The second domain, ``asp/clearing_table/``: written only as files, planned by ``gstl plan``.

Every plan the CLI returns is re-run by the simulator; the domain rule ``rules.lp`` ("the plate
goes onto the tray before any cup") is checked against a plain Python reading of it, and a
brute-force search over action sequences says independently that problem2 needs it.
"""

from __future__ import annotations

import itertools
import json
import re
import shlex
from pathlib import Path

import pytest

from gstl import parse
from gstl.cli import main
from gstl.logic.ast import Always, Until, atoms
from gstl.ontology import read_ontology
from gstl.planning.simulator import simulate, simulate_sequence
from gstl.theory import load

ROOT = Path(__file__).resolve().parent.parent
DOMAIN_DIR = ROOT / "asp" / "clearing_table"
D = "asp/clearing_table"

#: What the folder's README tells the user to run (checked against the README below).
COMMANDS = [
    f"gstl propose {D}/domain.lp {D}/problem.lp --all",
    f"gstl plan {D}/domain.lp {D}/problem.lp",
    f"gstl propose {D}/domain.lp {D}/problem2.lp --all",
    f"gstl propose {D}/domain.lp {D}/problem2.lp --all --encoding {D}/rules.lp",
    f"gstl plan {D}/domain.lp {D}/problem2.lp",
    f"gstl plan {D}/domain.lp {D}/problem2.lp --encoding {D}/rules.lp",
]

CUP_ONTO_TRAY = {"cup_to_tray", "cup_plate_to_tray"}


def breaks_rule(steps) -> bool:
    """The rule of rules.lp read in Python: plate_to_tray at a step where a cup went onto the
    tray at that step or before."""
    cup_seen = False
    for step in steps:
        cup_seen = cup_seen or bool(CUP_ONTO_TRAY & set(step))
        if "plate_to_tray" in step and cup_seen:
            return True
    return False


def run_json(command: str, capsys, *extra: str) -> tuple[int, dict]:
    argv = shlex.split(command)[1:] + ["--json", *extra]
    argv = [str(ROOT / a) if a.startswith(D) else a for a in argv]
    code = main(argv)
    return code, json.loads(capsys.readouterr().out)


def plan_steps(plan: list[dict]) -> list[list[str]]:
    """The JSON plan back into parallel steps (by its step numbers, else one per action)."""
    if plan and all("step" in a for a in plan):
        steps: dict[int, list[str]] = {}
        for a in plan:
            steps.setdefault(a["step"], []).append(a["action"])
        return [steps[k] for k in sorted(steps)]
    return [[a["action"]] for a in plan]


@pytest.fixture(scope="module")
def theory():
    return load(DOMAIN_DIR / "domain.lp", need_goal=False)[0]


@pytest.fixture(scope="module")
def problems():
    return {name: load(DOMAIN_DIR / "domain.lp", DOMAIN_DIR / f"{name}.lp")[1]
            for name in ("problem", "problem2")}


# --------------------------------------------------------------------------- the files


def test_readme_lists_the_commands_the_tests_run():
    text = (DOMAIN_DIR / "README.md").read_text()
    listed = [line.strip() for line in text.splitlines() if line.startswith("gstl ")]
    assert listed == COMMANDS


def test_terms_carry_gstl_over_the_ontology(theory):
    types = set(read_ontology(DOMAIN_DIR / "ontology.txt").parent)
    for name, text in theory.terms.items():
        assert text is not None, name
        f = parse(text)
        assert str(f) == text, f"{name}: not in canonical form"
        assert atoms(f) <= types, name


def test_actions_are_complete_chains(theory):
    for action in theory.actions.values():
        assert action.agent == "hand" and action.hand_term in theory.terms
        assert action.duration is not None and action.pre and action.add and action.delete
        chain = parse(action.formula)
        assert isinstance(chain, Until) and len(chain.operands) == 3
        assert all(isinstance(op, Always) for op in chain.operands)
        pre, hand, effect = (str(op.arg) for op in chain.operands)
        assert pre in {theory.terms[t] for t in action.pre}
        assert hand == theory.terms[action.hand_term]
        assert effect in {theory.terms[t] for t in action.add}


def test_the_rule_file_holds_rules_not_facts_of_the_domain():
    text = (DOMAIN_DIR / "rules.lp").read_text()
    assert "#program step(t)." in text and re.search(r":- do\(plate_to_tray, t\)", text)


# --------------------------------------------------------------------------- planning


def test_plan_solves_the_first_problem(theory, problems, capsys):
    code, proposed = run_json(COMMANDS[0], capsys)
    assert code == 0 and proposed["horizon"] == 2 and len(proposed["candidates"]) == 2
    for cand in proposed["candidates"]:  # the rule has nothing to forbid here
        assert simulate(theory, problems["problem"], cand["steps"]).valid
        assert not breaks_rule(cand["steps"])
    code, out = run_json(COMMANDS[1], capsys)
    assert code == 0 and out["status"] == "feasible"
    steps = plan_steps(out["plan"])
    assert simulate(theory, problems["problem"], steps).valid
    assert sorted(a for s in steps for a in s) == ["cup_to_tray", "fork_into_cup"]
    assert out["makespan"] <= 25


def test_the_rule_changes_the_proposals(theory, problems, capsys):
    code, free = run_json(COMMANDS[2], capsys)
    assert code == 0 and free["horizon"] == 3
    code, ruled = run_json(COMMANDS[3], capsys)
    assert code == 0 and ruled["horizon"] == 4
    for cand in free["candidates"] + ruled["candidates"]:
        assert simulate(theory, problems["problem2"], cand["steps"]).valid, cand
    assert all(breaks_rule(c["steps"]) for c in free["candidates"])
    assert not any(breaks_rule(c["steps"]) for c in ruled["candidates"])
    assert len(ruled["candidates"]) == 4


def test_the_rule_changes_the_plan(theory, problems, capsys):
    code, free = run_json(COMMANDS[4], capsys)
    assert code == 0 and free["status"] == "feasible"
    wrong = plan_steps(free["plan"])
    assert simulate(theory, problems["problem2"], wrong).valid
    assert breaks_rule(wrong)  # physically wrong: the plate is laid on the tray after the cup

    code, ruled = run_json(COMMANDS[5], capsys, "--all")
    assert code == 0 and ruled["status"] == "feasible"
    right = plan_steps(ruled["plan"])
    assert simulate(theory, problems["problem2"], right).valid
    assert not breaks_rule(right) and right != wrong
    assert ruled["makespan"] <= 45 and ruled["makespan"] > free["makespan"]
    for cand in ruled["candidates"]:  # every verified order, not only the returned one
        assert not breaks_rule(cand["order"])
        assert simulate(theory, problems["problem2"], cand["order"]).valid


def test_brute_force_agrees_that_problem2_needs_the_rule(theory, problems):
    """Independent of clingo: the shortest valid plans by exhaustive search over sequences."""
    names = sorted(theory.actions)

    def shortest(allowed):
        for n in range(1, 6):
            found = [seq for seq in itertools.product(names, repeat=n)
                     if simulate_sequence(theory, problems["problem2"], seq).valid
                     and allowed([[a] for a in seq])]
            if found:
                return n, found
        return None, []

    n_free, free = shortest(lambda steps: True)
    n_rule, ruled = shortest(lambda steps: not breaks_rule(steps))
    assert (n_free, n_rule) == (3, 4)
    assert all(breaks_rule([[a] for a in seq]) for seq in free)
    assert ("cup_to_table", "plate_to_tray", "fork_into_cup", "cup_to_tray") in ruled


def test_missing_rule_file_is_one_line_exit_2(capsys):
    code = main(["plan", str(DOMAIN_DIR / "domain.lp"), str(DOMAIN_DIR / "problem2.lp"),
                 "--encoding", str(DOMAIN_DIR / "no_such_rules.lp")])
    assert code == 2
    err = capsys.readouterr().err.strip()
    assert "no_such_rules.lp" in err and "\n" not in err
