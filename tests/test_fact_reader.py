"""The fact reader (``gstl/theory.py``): files are data, read by clingo's parser and refused
unless the schema allows them; lifted domains; ``gstl ground``; the writer's round trip.

Every bypass of issue 13 is its own test, through ``gstl plan`` and through the Python API. An
outside file ``outside.lp`` holds the goals a bypass would smuggle in (``goal(s2star)``, not a
goal of the task); a refused load is exit 2 naming the file and line.
"""

from __future__ import annotations

import json
from fractions import Fraction
from pathlib import Path

import clingo
import pytest
from clingo.script import enable_python
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.planning.loop import Planner
from gstl.planning.proposer import Proposer
from gstl.theory import (
    SCHEMA,
    Action,
    ConditionalEffect,
    DomainTheory,
    Problem,
    load,
    load_durations,
    load_facts,
    planning_facts,
    problem_to_facts,
    theory_to_facts,
)
from tests.helpers.paths import ROOT

TABLE = ROOT / "asp" / "table_setting"
LIFTED = ROOT / "tests" / "data" / "lifted"


@pytest.fixture
def task(tmp_path):
    """A folder with the table-setting domain, and an outside file with other goals."""
    folder = tmp_path / "task"
    folder.mkdir()
    (folder / "domain.lp").write_text((TABLE / "domain.lp").read_text())
    outside = tmp_path / "outside.lp"
    outside.write_text("init(s1). init(s2). init(s3).\ngoal(s2star).\n")
    return folder, outside


def _problem(folder: Path, text: str | bytes, name: str = "problem.lp") -> Path:
    path = folder / name
    if isinstance(text, bytes):
        path.write_bytes(text)
    else:
        path.write_text(text)
    return path


def _plan_cli(capsys, folder: Path, problem: Path, *extra: str) -> tuple[int, str]:
    code = main(["plan", str(folder / "domain.lp"), str(problem), *extra])
    return code, capsys.readouterr().err


def _refused(capsys, folder: Path, problem: Path, needle: str, line: int | None = None,
             ) -> GstlError:
    """Refused by ``gstl plan`` (exit 2, one line) and by the API (load, Proposer, Planner)."""
    code, err = _plan_cli(capsys, folder, problem)
    assert code == 2, err
    assert needle in err and str(problem) in err and "Traceback" not in err
    assert len(err.strip().splitlines()) == 1
    with pytest.raises(GstlError, match=needle) as info:
        load(folder / "domain.lp", problem)
    assert info.value.file == str(problem)
    if line is not None:
        assert info.value.line == line
    with pytest.raises(GstlError, match=needle):
        Proposer(folder / "domain.lp", problem)
    return info.value


# --------------------------------------------------------------------------- bypasses


def test_include_after_a_percent_in_a_string(task, capsys):
    folder, outside = task
    problem = _problem(folder, f'init(s1).\nnote("%"). #include "{outside}".\n')
    _refused(capsys, folder, problem, "#include", line=2)


def test_include_with_the_path_on_the_next_line(task, capsys):
    folder, outside = task
    _refused(capsys, folder, _problem(folder, f'#include\n"{outside}".\n'), "#include", line=1)


def test_include_with_the_full_stop_on_the_next_line(task, capsys):
    folder, outside = task
    _refused(capsys, folder, _problem(folder, f'#include "{outside}"\n.\n'), "#include", line=1)


def test_include_after_a_block_comment(task, capsys):
    folder, outside = task
    problem = _problem(folder, f'init(s1).\n#include %* a %* nested *% comment *% "{outside}".\n')
    _refused(capsys, folder, problem, "#include", line=2)


def test_include_of_an_in_folder_file_that_includes_an_outside_file(task, capsys):
    folder, outside = task
    inner = _problem(folder, f'#include "{outside}".\n', "inner.lp")
    problem = _problem(folder, '#include "inner.lp".\n')
    _refused(capsys, folder, problem, "#include", line=1)
    code, err = _plan_cli(capsys, folder, problem, "--trust")
    assert code == 2 and "reaches outside" in err and str(inner) in err


def test_trust_includes_files_of_the_folder_with_the_same_rules(task, capsys):
    folder, _outside = task
    _problem(folder, "init(s1). init(s2). init(s3).\ngoal(s1star). goal(s2star). goal(s3star).\n",
             "goals.lp")
    problem = _problem(folder, '#include\n "goals.lp"\n.\n')
    _theory, prob = load(folder / "domain.lp", problem, trust=True)
    assert prob.goal == {"s1star", "s2star", "s3star"}
    _problem(folder, "gaol(s1star).\n", "goals.lp")  # included files are checked the same way
    with pytest.raises(GstlError, match="gaol/1") as info:
        load(folder / "domain.lp", problem, trust=True)
    assert info.value.file == str(folder / "goals.lp")
    _problem(folder, '#include "problem.lp".\n', "goals.lp")
    with pytest.raises(GstlError, match="cycle"):
        load(folder / "domain.lp", problem, trust=True)


PAYLOAD = '#script (python)\nopen({target!r}, "w").write("ran")\n#end.\n'


def test_script_after_a_percent_in_a_string_with_a_syntax_error(task, capsys, tmp_path):
    folder, _outside = task
    target = tmp_path / "payload-ran"
    problem = _problem(folder, 'note("%"). ' + PAYLOAD.format(target=str(target)) + "x(.\n")
    _refused(capsys, folder, problem, "#script", line=1)
    code, err = _plan_cli(capsys, folder, problem, "--trust")
    assert code == 2 and "#script" in err
    assert not target.exists()


def test_script_never_runs_through_the_api_where_clingo_runs_python(task, tmp_path):
    folder, _outside = task
    target = tmp_path / "payload-ran"
    script = PAYLOAD.format(target=str(target)) + "init(s1). goal(s1star).\n"
    # the payload is real: a clingo Control (Python scripting on) loading the file runs it
    witness = tmp_path / "witness"
    enable_python()
    ctl = clingo.Control()
    ctl.add("base", [], PAYLOAD.format(target=str(witness)))
    ctl.ground([("base", [])])
    assert witness.read_text() == "ran"
    problem = _problem(folder, script)
    for trust in (False, True):
        with pytest.raises(GstlError, match="#script"):
            load(folder / "domain.lp", problem, trust=trust)
        with pytest.raises(GstlError, match="#script"):
            Proposer(folder / "domain.lp", problem, trust=trust)
    assert not target.exists()


@pytest.mark.parametrize("text, needle", [
    ("#const n = 3.\n", "#const"),
    ("#show goal/1.\n", "#show"),
    ("#external goal(s1).\n", "#external"),
    ("#program step(t).\n", "#program"),
    ("#minimize { 1 : goal(s1) }.\n", "#minimize"),
    ("#defined goal/1.\n", "#defined"),
    ("goal(@pick(1)).\n", "@pick"),
    ("goal(s1star) :- init(@f).\n", "@f"),
    ("deadline(3+4).\n", "arithmetic"),
    ("deadline(1..3).\n", "arithmetic"),
    (":- goal(s1).\n", "deterministic"),
    ("{ goal(s1star) }.\n", "deterministic"),
    ("goal(s1star) ; goal(s2star).\n", "deterministic"),
    ("not goal(s1).\n", "deterministic"),
    ("-goal(s1).\n", "not an atom"),
    (":~ goal(s1star). [1@1]\n", "weak constraints"),
    (":~ goal(s1star). [1]\n", "not allowed"),
])
def test_directives_scripts_and_non_determinism_refused(task, capsys, text, needle):
    folder, _outside = task
    problem = _problem(folder, "init(s1). init(s2). init(s3).\ngoal(s1star).\n" + text)
    _refused(capsys, folder, problem, needle, line=3)


# --------------------------------------------------------------------------- numbers


def test_a_duration_beyond_32_bits_is_refused_not_wrapped(task, capsys):
    folder, _outside = task
    problem = _problem(folder, "init(s1). goal(s1star).\n"
                               "duration(a1, 4294967301, 4294967301).\n")
    error = _refused(capsys, folder, problem, "4294967301", line=2)
    assert "integer range" in error.message and error.column == 14


@pytest.mark.parametrize("literal", ["0x100000005", "0o40000000005", "2147483648",
                                     "00000000004294967301"])
def test_every_spelling_of_a_long_literal_is_refused(tmp_path, literal):
    path = tmp_path / "d.lp"
    path.write_text(f'term(s). action(a). pre(a, s).\nnote("{literal}"). a_1{literal}.\n'
                    f"support(a, {literal}).\n")
    with pytest.raises(GstlError, match="integer range") as info:
        load_facts([path])
    assert info.value.line == 3  # not the string, not the name on line 2


def test_a_deadline_beyond_32_bits_is_refused_not_wrapped(task, capsys):
    folder, _outside = task
    problem = _problem(folder, "init(s1). goal(s1star).\ndeadline(4294967336).\n")
    _refused(capsys, folder, problem, "integer range", line=2)
    # the largest literal is fine, and a larger value may be given as a string
    _problem(folder, f"init(s1). goal(s1star).\ndeadline({2**31 - 1}).\n")
    assert load(folder / "domain.lp", folder / "problem.lp")[1].deadline == 2**31 - 1
    _problem(folder, 'init(s1). goal(s1star).\ndeadline("4294967336").\n')
    assert load(folder / "domain.lp", folder / "problem.lp")[1].deadline == 4294967336


@pytest.mark.parametrize("text, needle, line", [
    ("deadline(10).\ndeadline(50).\n", "deadline/1 stated twice differently", 3),
    ("duration(a1, 5, 5).\nduration(a1, 3, 3).\n", "duration/3 stated twice differently", 3),
    ("agent(a1, left).\n", "agent/2 stated twice differently", 2),
    ("hand_term(a1, a2p).\n", "hand_term/2 stated twice differently", 2),
    ('gstl(s1, "C_E^2 (cup & N_E^top plate)").\n', "gstl/2 stated twice differently", 2),
    ('support(a1, 2).\nsupport(a1, 3).\n', "support/2 stated twice differently", 3),
    ('formula(a9, "C_E^2 cup").\nformula(a9, "C_E^2 plate").\n', "formula/2 stated twice", 3),
    ('deadline("1/0").\n', "deadline must be a number", 2),
    ('deadline("soon").\n', "deadline must be a number", 2),
    ('duration(a9, "x", 5).\n', "duration of a9 must be a number", 2),
])
def test_singletons_and_numbers(task, capsys, text, needle, line):
    folder, _outside = task
    problem = _problem(folder, "init(s1). goal(s1star).\n" + text)
    _refused(capsys, folder, problem, needle, line=line)


def test_identical_duplicates_and_numbers_as_strings_are_fine(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text('term(s). action(a). pre(a, s). goal(s).\ndeadline(40). deadline("40").\n'
                    'duration(a, "5/2", "2.5"). duration(a, "2.5", "5/2").\n')
    theory, prob = load(path)
    assert prob.deadline == 40 and theory.actions["a"].duration == (Fraction(5, 2),) * 2


def test_durations_file_duplicates(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text("duration(a1, 3, 3).\nduration(a1, 3).\nduration(a2, 5).\n")
    assert load_durations(path) == {"a1": (3, 3), "a2": (5, 5)}
    path.write_text("duration(a1, 3, 3).\nduration(a1, 4).\n")
    with pytest.raises(GstlError, match="twice differently"):
        load_durations(path)
    path.write_text("duration(a1, 3, 3).\ndeadline(4).\n")
    with pytest.raises(GstlError, match="unknown predicate deadline/1") as info:
        load_durations(path)
    assert info.value.line == 2


# --------------------------------------------------------------------------- text


def test_non_utf8_names_file_and_line(task, capsys):
    folder, _outside = task
    problem = _problem(folder, b"init(s1).\ngoal(s1star). % caf\xe9\n")
    _refused(capsys, folder, problem, "not UTF-8", line=2)


def test_a_nul_byte_is_refused(task, capsys):
    folder, _outside = task
    problem = _problem(folder, b"init(s1). goal(s1star).\n\0goal(s2star).\n")
    _refused(capsys, folder, problem, "NUL", line=2)


def test_a_bom_is_stripped(task, capfd):
    folder, _outside = task
    problem = _problem(folder, "\ufeffinit(s1). init(s2). init(s3).\ngoal(s1star).\n")
    code, err = _plan_cli(capfd, folder, problem)  # capfd: clingo prints PANIC from C++
    assert code == 0 and "PANIC" not in err
    assert load(folder / "domain.lp", problem)[1].goal == {"s1star"}


def test_an_unknown_predicate_is_refused_with_a_suggestion(task, capsys):
    folder, _outside = task
    problem = _problem(folder, "init(s1).\ngoal(s1star).\ngaol(s2star).\n")
    error = _refused(capsys, folder, problem, "unknown predicate gaol/1", line=3)
    assert "did you mean goal/1?" in error.message


def test_a_typo_in_a_gstl_text_names_the_fact_and_the_column(task, capsys):
    folder, _outside = task
    problem = _problem(folder, "init(s1). goal(s1star).\nterm(s9).\n"
                               'gstl(s9, "C_E^2 (cup & N_E^belw plate)").\n')
    error = _refused(capsys, folder, problem, "unknown direction 'belw'", line=3)
    assert "column 18 of the text" in error.message
    _problem(folder, 'init(s1). goal(s1star).\nformula(a9, "[]_[t1,t2] (").\n')
    with pytest.raises(GstlError, match="formula of a9") as info:
        load(folder / "domain.lp", folder / "problem.lp")
    assert info.value.line == 2


def test_a_syntax_error_names_the_file_and_line(task, capsys):
    folder, _outside = task
    problem = _problem(folder, "init(s1).\ngoal(s1star\n")
    code, err = _plan_cli(capsys, folder, problem)
    assert code == 2
    assert f"{problem}, line 3" in err or f"{problem}, line 2" in err


# --------------------------------------------------------------------------- lifted domains


def _ground_facts(path: Path) -> str:
    """A ground-facts file of tests/data without its header comment."""
    lines = path.read_text().splitlines(keepends=True)
    return "".join(lines[lines.index("% spatial terms\n"):])


@pytest.mark.parametrize("domain, ground", [
    (TABLE / "two_hands.lp", LIFTED / "two_hands.ground.lp"),
    (ROOT / "asp" / "clearing_table" / "domain.lp", LIFTED / "clearing_table.ground.lp"),
])
def test_lifted_examples_ground_to_the_facts_they_replaced(domain, ground, tmp_path, capsys):
    theory, _problem_ = load(domain, need_goal=False)
    assert theory_to_facts(theory) == _ground_facts(ground)
    out = tmp_path / "g.lp"
    assert main(["ground", str(domain), "-o", str(out)]) == 0
    assert _ground_facts(out) == _ground_facts(ground)
    assert main(["ground", str(domain)]) == 0
    assert capsys.readouterr().out == out.read_text()


def test_ground_with_a_problem_writes_it_after_the_domain(tmp_path, capsys):
    assert main(["ground", str(TABLE / "two_hands.lp"), str(TABLE / "problem.lp")]) == 0
    text = capsys.readouterr().out
    assert text.index("action(a1_left).") < text.index("% problem") < text.index("goal(s1star).")
    again = tmp_path / "again.lp"
    again.write_text(text)
    theory, problem = load(again)
    original, original_problem = load(TABLE / "two_hands.lp", TABLE / "problem.lp")
    assert (theory.terms, theory.actions) == (original.terms, original.actions)
    assert (problem.init, problem.goal, problem.deadline) == (
        original_problem.init, original_problem.goal, original_problem.deadline)
    assert main(["ground", str(tmp_path / "missing.lp"), "-o", str(tmp_path / "o.lp")]) == 2
    assert not (tmp_path / "o.lp").exists()


CLEARING = ROOT / "asp" / "clearing_table"


@pytest.mark.parametrize("domain, ground, problem, extra", [
    (CLEARING / "domain.lp", "clearing_table.ground.lp", CLEARING / "problem.lp", ()),
    (CLEARING / "domain.lp", "clearing_table.ground.lp", CLEARING / "problem2.lp", ()),
    (CLEARING / "domain.lp", "clearing_table.ground.lp", CLEARING / "problem2.lp",
     ("--encoding", str(CLEARING / "rules.lp"))),
    (TABLE / "two_hands.lp", "two_hands.ground.lp", TABLE / "problem.lp", ("--all",)),
])
def test_plans_of_a_lifted_domain_are_those_of_its_old_ground_facts(
        tmp_path, capsys, domain, ground, problem, extra):
    flat = tmp_path / "flat.lp"
    flat.write_text((LIFTED / ground).read_text())
    if (domain.parent / "ontology.txt").exists():  # the domain's ontology stays beside it
        (tmp_path / "ontology.txt").write_text((domain.parent / "ontology.txt").read_text())
    results = []
    for path in (domain, flat):
        assert main(["plan", str(path), str(problem), "--json", *extra]) == 0
        data = json.loads(capsys.readouterr().out)
        results.append((data["plan"], data["makespan"], data["candidates_tried"]))
    assert results[0] == results[1]


def test_compound_action_names_plan_end_to_end(capsys):
    runs = []
    for domain in (LIFTED / "move_hands.lp", TABLE / "two_hands.lp"):
        assert main(["plan", str(domain), str(TABLE / "problem.lp"), "--json"]) == 0
        runs.append(json.loads(capsys.readouterr().out))
    lifted, flat = runs
    renamed = [{**a, "action": a["action"].replace("move(", "").replace(",", "_")
                .replace(")", "")} for a in lifted["plan"]]
    assert renamed == flat["plan"] and lifted["makespan"] == flat["makespan"]
    assert lifted["plan"][0]["action"] == "move(a1,left)"
    theory, problem = load(LIFTED / "move_hands.lp", TABLE / "problem.lp")
    assert "action(move(a1,left))." in planning_facts(theory, problem)
    assert Planner(theory, problem).plan().schedule is not None


def test_helper_predicates_are_allowed_only_when_a_rule_reads_them(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text("movable(cup).\nterm(s).\naction(move(X)) :- movable(X).\n"
                    "pre(move(X), s) :- movable(X).\n")
    theory, _p = load(path, need_goal=False)
    assert set(theory.actions) == {"move(cup)"} and theory.extra == ()
    path.write_text("movable(cup).\nterm(s).\naction(a). pre(a, s).\n")
    with pytest.raises(GstlError, match="unknown predicate movable/1") as info:
        load(path, need_goal=False)
    assert info.value.line == 1


def test_a_rule_may_not_read_a_predicate_nothing_states(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text("term(s). action(a). pre(a, s).\ngoal(X) :- gaol(X).\n")
    with pytest.raises(GstlError, match="reads gaol/1, which no fact or rule states") as info:
        load(path, need_goal=False)
    assert info.value.line == 2
    path.write_text("term(s). action(a). pre(a, s).\ngoal(X) :- term(X), not add_if(a, X, s).\n")
    assert load(path)[1].goal == {"s"}  # schema predicates may be read without being stated


def test_a_task_formula_is_parsed_and_kept(tmp_path):
    path = tmp_path / "p.lp"
    path.write_text('term(s). action(a). pre(a, s). goal(s).\ntask("<>_[0,40] (s)").\n')
    assert load(path)[0].extra == ('task("<>_[0,40] (s)").',)
    path.write_text('term(s). action(a). pre(a, s). goal(s).\ntask("<>_[0,40] (s").\n')
    with pytest.raises(GstlError, match="the task formula") as info:
        load(path)
    assert info.value.line == 2


def test_pddl_texts_are_singletons_too(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text('term(s). action(a). pre(a, s).\npddl_atom(s, "(on a b)").\n'
                    'pddl_atom(s, "(on b a)").\n')
    with pytest.raises(GstlError, match="pddl_atom/2 stated twice differently") as info:
        load(path, need_goal=False)
    assert info.value.line == 3


@pytest.mark.parametrize("rules, needle", [
    ("p :- not q.\nq :- not p.\naction(b) :- p.\npre(b, s) :- q.\n", "one answer"),
    ("p :- not p.\naction(b) :- p.\npre(b, s) :- p.\n", "one answer"),
    ("action(A) :- term(B).\n", "unsafe"),
])
def test_rules_must_have_one_answer(tmp_path, rules, needle):
    path = tmp_path / "d.lp"
    path.write_text("term(s). action(a). pre(a, s).\n" + rules)
    with pytest.raises(GstlError, match=needle) as info:
        load(path, need_goal=False)
    assert info.value.file == str(path)


def test_stratified_negation_is_allowed(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text("term(s). term(t). heavy(t).\naction(lift(T)) :- term(T), not heavy(T).\n"
                    "pre(lift(T), T) :- action(lift(T)).\n")
    assert set(load(path, need_goal=False)[0].actions) == {"lift(s)"}


def test_conditional_effects_reach_the_planning_facts(tmp_path):
    path = tmp_path / "d.lp"
    path.write_text("term(s). term(t). term(u).\naction(a). pre(a, s).\n"
                    "add_if(a, t, (s, u)). del_if(a, s, u).\n")
    theory, problem = load(path, need_goal=False)
    facts = planning_facts(theory, Problem(frozenset({"s"}), frozenset({"t"})))
    assert "add_if(a, t, (s, u))." in facts and "del_if(a, s, u)." in facts


def test_every_schema_predicate_is_documented():
    readme = (ROOT / "asp" / "README.md").read_text()
    for pred in SCHEMA:
        assert f"`{pred.name}(" in readme, pred.signature


# --------------------------------------------------------------------------- round trip

NAMES = st.sampled_from(["s", "t2", "on(cup,plate)", "Big", "two words", "-3", "7", "x_y"])
TEXTS = st.sampled_from(["C_E^2 (cup & N_E^top plate)", "C_E^2 (fork & N_E^left empty)",
                         'C_E^2 (hand & N_E^<*,*,*> cup)'])
NUMBERS = st.one_of(st.integers(0, 2**31 - 1),
                    st.fractions(min_value=0, max_value=1000, max_denominator=12))


def _bounds(draw) -> tuple:
    lo, hi = sorted((draw(NUMBERS), draw(NUMBERS)))
    return (int(lo) if Fraction(lo).denominator == 1 else lo,
            int(hi) if Fraction(hi).denominator == 1 else hi)


@st.composite
def tasks(draw):
    names = sorted(draw(st.sets(NAMES, min_size=1, max_size=5)))
    terms = {n: draw(st.none() | TEXTS) for n in names}
    subset = st.lists(st.sampled_from(names), max_size=3).map(frozenset)
    actions = {}
    for index in range(draw(st.integers(1, 3))):
        name = draw(st.sampled_from([f"a{index}", f"move(a{index},left)", f"A {index}"]))
        conditional = frozenset(
            ConditionalEffect(draw(st.sampled_from(names)), draw(subset.filter(bool)),
                              draw(st.booleans()))
            for _ in range(draw(st.integers(0, 2))))
        actions[name] = Action(
            name, pre=draw(subset), add=draw(subset), delete=draw(subset) | {names[0]},
            agent=draw(st.none() | st.sampled_from(["hand", "left hand"])),
            hand_term=draw(st.none() | st.sampled_from(names)),
            duration=_bounds(draw) if draw(st.booleans()) else None,
            support=draw(st.none() | st.integers(0, 50)),
            formula=draw(st.none() | TEXTS), conditional=conditional,
            overlap_pre=_bounds(draw) if draw(st.booleans()) else None,
            agent_type=draw(st.none() | st.just("hand")))
    deadline = draw(st.none() | NUMBERS)
    if isinstance(deadline, Fraction) and deadline.denominator == 1:
        deadline = int(deadline)
    problem = Problem(draw(subset), draw(subset.filter(bool)), deadline)
    return DomainTheory(terms, actions), problem


@settings(max_examples=60, deadline=None)
@given(tasks())
def test_written_facts_read_back_equal(tmp_path_factory, drawn):
    theory, problem = drawn
    folder = tmp_path_factory.mktemp("roundtrip")
    (folder / "d.lp").write_text(theory_to_facts(theory, header="round trip"))
    (folder / "p.lp").write_text(problem_to_facts(problem))
    again, prob = load(folder / "d.lp", folder / "p.lp")
    assert dict(again.terms) == dict(theory.terms)
    assert dict(again.actions) == dict(theory.actions)
    assert (prob.init, prob.goal, prob.deadline) == (problem.init, problem.goal,
                                                     problem.deadline)
    assert theory_to_facts(again) == theory_to_facts(DomainTheory(dict(sorted(
        theory.terms.items())), dict(sorted(theory.actions.items()))))


@settings(max_examples=150, deadline=None)
@given(st.text(alphabet=st.characters(blacklist_categories=("Cs",), blacklist_characters="\0"),
               max_size=30),
       st.integers(-(2**31 - 1), 2**31 - 1))
def test_strings_and_numbers_read_back_as_written(tmp_path_factory, text, number):
    """Any string (``%``, ``#include``, ``@``, quotes, backslashes, newlines inside) and any
    32-bit number reach the theory unchanged: the scanner reads strings as clingo does."""
    folder = tmp_path_factory.mktemp("strings")
    quoted = '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'
    (folder / "d.lp").write_text(f"term(s). action(a). pre(a, s).\npddl_atom(s, {quoted}).\n"
                                 f"support(a, {abs(number)}). deadline({abs(number)}).\n")
    atoms = {a.name: a for a in load_facts([folder / "d.lp"])}
    assert atoms["pddl_atom"].arguments[1].string == text
    assert atoms["support"].arguments[1].number == abs(number)


def test_ground_quotes_names_that_are_not_clingo_terms_and_prints_nothing_else(tmp_path, capfd):
    path = tmp_path / "d.lp"
    path.write_text('term("two words"). action("A b"). pre("A b", "two words").\n')
    assert main(["ground", str(path)]) == 0
    out, err = capfd.readouterr()
    assert 'pre("A b", "two words").' in out and err == ""


def _scan(text: str, fast: bool):
    from gstl.theory import _Scanner

    try:
        return list(_Scanner(text, Path("x.lp")).directives(fast))
    except GstlError as error:
        return str(error)


# The characters the scanner treats apart (quotes, comments, directives, scripts, digits,
# names, escapes) and non-ASCII letters and digits that str.isalnum counts as name characters.
_PIECES = st.sampled_from(['"', "%", "%*", "*%", "#", "@", "\\", "\n", " ", ".", "(", ")", ",",
                           "'", "_", "a", "Z", "0", "7", "99999999999", "0x", "b", "é", "٣",
                           "²", "ß", "a٣", "include", "program", "term(a)"])


@settings(max_examples=400, deadline=None)
@given(st.lists(_PIECES, max_size=30).map("".join))
def test_the_fast_directive_scan_finds_what_the_character_wise_one_finds(text):
    # _SKIP is a shortcut for plain ASCII runs and names: the same directives, offsets and
    # refusals as reading one character at a time, whatever the text.
    assert _scan(text, True) == _scan(text, False)


def test_the_character_wise_scan_is_a_real_reference():
    # The property above compares two ways that could both be wrong: here they see what they
    # must (a directive after a name, none inside a string or comment, a long literal refused,
    # a non-ASCII character outside a string refused where it stands: clingo's lexer is ASCII,
    # and its report of the stray UTF-8 byte aborts the process, so it must not see one).
    assert _scan('abc #x. "#y" % #z\n', True) == [("#x", 4)]
    assert "outside clingo's integer range" in _scan("p(99999999999).", True)
    assert "column 14: '٣' (U+0663) outside a string" in _scan("ab99999999999٣.", True)
    assert "column 2: '٣' (U+0663) outside a string" in _scan("a٣99999999999.", True)
    assert "column 2: '٣'" in _scan("_٣99999999999.", True)
    assert _scan('p("٣"). % ٣\n', True) == []
