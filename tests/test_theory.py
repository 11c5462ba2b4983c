"""The fact schema: reading, validating and writing domain theories and problems."""

from __future__ import annotations

import pytest

from gstl.errors import GstlError
from gstl.theory import (
    ConditionalEffect,
    load,
    load_durations,
    load_facts,
    problem_to_facts,
    theory_from_symbols,
    theory_to_facts,
    with_durations,
)


def test_table_setting_loads(table_setting):
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    assert set(theory.actions) == {"a1", "a2", "a3", "a4"}
    a1 = theory.actions["a1"]
    assert a1.pre == {"s1"} and a1.add == {"s1star"} and a1.delete == {"s1", "s2"}
    assert a1.conditional == {ConditionalEffect("s4", frozenset({"s2"}))}   # add_if(a1, s4, s2)
    assert a1.agent == "hand" and a1.hand_term == "a1p" and a1.duration == (5, 5)
    assert theory.terms["s4"] == "C_E^2 (fork & N_E^left empty)"
    assert problem.init == {"s1", "s2", "s3"} and problem.deadline == 40


def test_facts_round_trip(tmp_path, table_setting):
    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    (tmp_path / "d.lp").write_text(theory_to_facts(theory, header="written by a test"))
    (tmp_path / "p.lp").write_text(problem_to_facts(problem))
    again, problem2 = load(tmp_path / "d.lp", tmp_path / "p.lp")
    assert again.actions == theory.actions and again.terms == theory.terms
    assert problem2.init == problem.init and problem2.goal == problem.goal


def test_durations_override(table_setting):
    theory, _ = load(table_setting / "domain.lp", table_setting / "problem.lp")
    slow = load_durations(table_setting / "slow_plate.lp")
    assert with_durations(theory, {"a4": (10, 10)}).actions["a4"].duration == (10, 10)
    with pytest.raises(GstlError, match="unknown action"):
        with_durations(theory, {"a9": (1, 1)})
    assert slow == {"a4": (10, 10)}


def _write(tmp_path, text, name="d.lp"):
    path = tmp_path / name
    path.write_text(text)
    return path


@pytest.mark.parametrize(
    ("text", "needle"),
    [
        ("term(s).\naction(a).\npre(a, t).\n", "undeclared term t"),
        ("term(s).\npre(a, s).\n", "undeclared action a"),
        ("term(s).\naction(a).\n", "no preconditions and no effects"),
        ('term(s).\naction(a).\npre(a,s).\nduration(a, "x", 1).\n', "must be a number"),
        ("term(s).\naction(a).\npre(a,s).\nduration(a, 5, 2).\n", "above max"),
        ("term(s).\ngoal(s).\ndeadline(-1).\n", "must not be negative"),
    ],
)
def test_bad_facts(tmp_path, text, needle):
    with pytest.raises(GstlError, match=needle):
        load(_write(tmp_path, text), need_goal=False)


def test_syntax_error_names_file_and_line(tmp_path):
    path = _write(tmp_path, "term(s).\nterm(t\n")
    with pytest.raises(GstlError) as info:
        load_facts([path])
    assert info.value.file == str(path) and info.value.line in (2, 3)


def test_empty_goal(tmp_path):
    with pytest.raises(GstlError, match="empty goal"):
        load(_write(tmp_path, "term(s).\naction(a).\npre(a,s).\n"),
             _write(tmp_path, "init(s).\n", "p.lp"))


def test_rules_derive_facts_but_constraints_and_choices_are_refused(tmp_path):
    text = "term(s).\ngoal(X) :- term(X), not foo.\nfoo :- init(s).\n"
    derived = load_facts([_write(tmp_path, text)])
    assert {str(s) for s in derived} == {"term(s)", "goal(s)"}
    for rule in (":- term(s).", "{ init(s) }.", "not init(s).", "init(s) ; goal(s)."):
        with pytest.raises(GstlError, match="deterministic") as info:
            load_facts([_write(tmp_path, f"term(s).\n{rule}\n")])
        assert info.value.line == 2


def test_scripts_and_outside_includes_refused(tmp_path):
    sub = tmp_path / "dom"
    sub.mkdir()
    (tmp_path / "secret.lp").write_text("term(x).\n")
    (sub / "inside.lp").write_text("term(y).\n")
    for trust in (False, True):
        with pytest.raises(GstlError, match="#script"):
            load_facts([_write(sub, '#script (python)\nimport os\n#end.\nterm(s).\n')],
                       trust=trust)
        with pytest.raises(GstlError, match="reaches outside" if trust else "--trust"):
            load_facts([_write(sub, '#include "../secret.lp".\n')], trust=trust)
    with pytest.raises(GstlError, match="--trust"):
        load_facts([_write(sub, '#include "inside.lp".\n')])
    assert {str(s) for s in load_facts([_write(sub, '#include "inside.lp".\n')], trust=True)} \
        == {"term(y)"}


def test_symbols_split():
    import clingo

    atoms = [clingo.parse_term(t) for t in ("term(s)", "action(a)", "add(a,s)", "custom(1)")]
    theory, problem = theory_from_symbols(atoms)
    assert theory.extra == ("custom(1).",)
    assert not problem.goal
