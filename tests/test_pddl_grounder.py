"""The clingo grounder (gstl.pddl.grounder) against unified-planning's (Fast Downward's).

Both must give the same ground task: the same actions with the same preconditions, effects and
conditional effects, the same initial and goal terms, on every shared domain and on generated
lifted tasks with typing, constants, equality, negative and static literals, ``when`` and
``forall``.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.pddl.importer import GroundTask, import_pddl
from tests.helpers.pddl import BENCH, DATA, needs_bench, needs_pddl

pytestmark = needs_pddl


def ground_task_key(grounded: GroundTask):
    """The task in PDDL words, independent of the names chosen for terms and actions, and of
    literals over terms no action changes (decided by the initial state: unified-planning keeps
    some of them, the clingo grounder removes them; either way they hold or never do), and of
    deletes of terms that are never true (unified-planning keeps them; an action left with no
    effect is never in a plan)."""
    atoms, init = grounded.atoms, grounded.problem.init
    theory = grounded.theory
    added = {t for a in theory.actions.values() for t in a.add}
    added |= {c.term for a in theory.actions.values() for c in a.conditional if c.positive}
    true_ever = added | init
    changed = {t for a in theory.actions.values() for t in a.add | a.delete} & true_ever
    changed |= {c.term for a in theory.actions.values() for c in a.conditional} & true_ever

    def decided(terms):
        """The PDDL atoms of the changeable terms, or None if a fixed one is false."""
        if any(t not in init for t in terms - changed):
            return None
        return frozenset(atoms[t] for t in terms & changed)

    actions = {}
    for name, action in theory.actions.items():
        pre = decided(action.pre)
        if pre is None:
            continue
        conditional = frozenset((cond, atoms[c.term], c.positive) for c in action.conditional
                                if (cond := decided(c.condition)) is not None
                                and c.term in true_ever)
        add = frozenset(atoms[t] for t in action.add)
        delete = frozenset(atoms[t] for t in action.delete & true_ever)
        if add or delete or conditional:
            actions[grounded.actions[name]] = (pre, add, delete, conditional)
    problem = grounded.problem
    return (actions, frozenset(atoms[t] for t in problem.init & changed),
            frozenset(atoms[t] for t in problem.goal),
            frozenset(t for t in problem.goal - changed if t not in init))


def assert_same_grounding(domain: Path, task: Path) -> GroundTask:
    ours = import_pddl(domain, task)
    reference = import_pddl(domain, task, grounder="unified-planning")
    mine, theirs = ground_task_key(ours), ground_task_key(reference)
    assert set(mine[0]) == set(theirs[0]), "different ground actions"
    for text in mine[0]:
        assert mine[0][text] == theirs[0][text], text
    assert mine[1:] == theirs[1:]
    return ours


def shared_tasks():
    if not BENCH.exists():
        return []
    tasks = []
    for folder in sorted(BENCH.iterdir()):
        for task in sorted(folder.glob("task*.pddl"))[:1]:
            own = folder / task.name.replace("task", "domain")
            tasks.append(pytest.param(own if own.is_file() else folder / "domain.pddl", task,
                                      id=folder.name))
    return tasks


@needs_bench
@pytest.mark.parametrize(("domain", "task"), shared_tasks())
def test_shared_domains_ground_alike(domain, task):
    assert_same_grounding(domain, task)


@pytest.mark.parametrize("name", ["briefcase", "lights"])
def test_bundled_tasks_ground_alike(name):
    assert_same_grounding(DATA / name / "domain.pddl", DATA / name / "task01.pddl")


# ---------------------------------------------------------------------- generated lifted tasks

TYPES = {"thing": None, "box": "thing", "tool": "thing", "place": None}
#: predicate → parameter types; `fixed` is static unless an action happens to change it.
PREDICATES = {"at": ("thing", "place"), "held": ("thing",), "fixed": ("place",),
              "link": ("place", "place"), "free": ()}


@st.composite
def lifted_tasks(draw):
    """A typed domain and task: random parameters, literals (negative, equality, constants),
    effects, ``when`` and ``forall``; some predicates stay static by chance."""
    objects = {"b1": "box", "b2": "box", "t1": "tool", "p1": "place", "p2": "place",
               "p3": "place"}
    constants = {"home": "place"}
    every = {**objects, **constants}

    def subtype(kind, of):
        while kind is not None:
            if kind == of:
                return True
            kind = TYPES[kind]
        return False

    def argument(kind, params):
        fitting = [p for p, k in params if subtype(k, kind)]
        fitting += [c for c, k in constants.items() if subtype(k, kind)]
        return draw(st.sampled_from(fitting)) if fitting else None

    def literal(params, allow_negative=True, allow_equality=True):
        pairs = [(a, b) for a, ka in params for b, kb in params
                 if a < b and (subtype(ka, kb) or subtype(kb, ka))]  # else ill-typed
        if allow_equality and pairs and draw(st.booleans()) and draw(st.booleans()):
            a, b = draw(st.sampled_from(pairs))
            text = f"(= {a} {b})"
            return f"(not {text})" if draw(st.booleans()) else text
        predicate = draw(st.sampled_from(sorted(PREDICATES)))
        args = [argument(k, params) for k in PREDICATES[predicate]]
        if None in args:
            return None
        text = f"({' '.join([predicate, *args])})"
        return f"(not {text})" if allow_negative and draw(st.booleans()) else text

    actions = []
    for index in range(draw(st.integers(2, 4))):
        params = [(f"?x{i}", draw(st.sampled_from(sorted(TYPES))))
                  for i in range(draw(st.integers(0, 3)))]
        pre = [lit for _ in range(draw(st.integers(0, 3))) if (lit := literal(params))]
        effects = [lit for _ in range(draw(st.integers(1, 3)))
                   if (lit := literal(params, allow_equality=False))]
        if draw(st.booleans()):
            condition = literal(params)
            effect = literal(params, allow_equality=False)
            if condition and effect:
                effects.append(f"(when {condition} {effect})")
        if draw(st.booleans()):
            inner = literal([*params, ("?y", "box")], allow_equality=False)
            if inner and "?y" in inner:
                effects.append(f"(forall (?y - box) {inner})")
        if not effects:
            continue
        declared = " ".join(f"{p} - {k}" for p, k in params)
        actions.append(f"(:action a{index} :parameters ({declared})\n"
                       f"  :precondition (and {' '.join(pre)})\n"
                       f"  :effect (and {' '.join(effects)}))")
    types = " ".join([*(f"{t} - {f}" for t, f in TYPES.items() if f),
                      *(t for t, f in TYPES.items() if not f)])
    predicates = " ".join(
        f"({p} {' '.join(f'?v{i} - {k}' for i, k in enumerate(ks))})" for p, ks in
        PREDICATES.items())
    domain = (f"(define (domain gen)\n (:requirements :strips :typing :negative-preconditions"
              f" :equality :conditional-effects)\n (:types {types})\n"
              f" (:constants home - place)\n (:predicates {predicates})\n"
              + "\n".join(actions) + ")")

    def ground_atom():
        predicate = draw(st.sampled_from(sorted(PREDICATES)))
        args = [draw(st.sampled_from(sorted(o for o, k in every.items() if subtype(k, t))))
                for t in PREDICATES[predicate]]
        return f"({' '.join([predicate, *args])})"

    init = sorted({ground_atom() for _ in range(draw(st.integers(0, 6)))})
    goal = [ground_atom() for _ in range(draw(st.integers(1, 2)))]
    goal = [f"(not {g})" if draw(st.booleans()) else g for g in goal]
    task = ("(define (problem g) (:domain gen)\n (:objects "
            + " ".join(f"{o} - {k}" for o, k in objects.items())
            + f")\n (:init {' '.join(init)})\n (:goal (and {' '.join(goal)})))")
    return domain, task


def transitions(grounded: GroundTask, depth: int = 3) -> dict:
    """The transition system from the initial state, ``depth`` steps deep, in PDDL words:
    state -> {(action, next state)}, states as their true atoms among those that change between
    the states seen (one grounding keeps an atom that never changes, the other drops it), no-op
    transitions left out (one grounding drops an action that never changes anything)."""
    atoms = grounded.atoms

    def words(state):
        return frozenset(atoms[t] for t in state if not atoms[t].startswith("(not "))

    start = frozenset(grounded.problem.init)
    seen, frontier, edges = {start}, [start], []
    for _ in range(depth):
        after = []
        for state in frontier:
            for name, action in grounded.theory.actions.items():
                if action.pre <= state:
                    adds, dels = action.effects_in(state)
                    nxt = (state - dels) | adds
                    edges.append((state, grounded.actions[name], nxt))
                    if nxt not in seen:
                        seen.add(nxt)
                        after.append(nxt)
        frontier = after
    every = [words(s) for s in seen]
    varying = frozenset().union(*every) - frozenset.intersection(*every)
    system: dict = {"states": {w & varying for w in every}, "edges": set()}
    for state, action, nxt in edges:
        if words(state) != words(nxt):
            system["edges"].add((words(state) & varying, action, words(nxt) & varying))
    goal = grounded.problem.goal
    system["goal states"] = {words(s) & varying for s in seen if goal <= s}
    return system


# No shrinking: each example grounds twice through unified-planning (a second or two), and the
# failure message prints the whole task, which is small.
@settings(max_examples=25, deadline=None, phases=[Phase.explicit, Phase.reuse, Phase.generate],
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(lifted_tasks())
def test_generated_tasks_behave_alike(tmp_path, texts):
    """Literals on atoms that never change are kept by one grounder and removed by the other,
    so generated tasks are compared by what they do: the same transitions and goal states."""
    domain, task = tmp_path / "domain.pddl", tmp_path / "task.pddl"
    domain.write_text(texts[0])
    task.write_text(texts[1])
    try:
        try:
            reference = import_pddl(domain, task, grounder="unified-planning")
        except GstlError as error:
            if "may both add and delete" in error.message:
                return  # refused where an effect can fire; ours may know that it never fires
            with pytest.raises(GstlError) as ours_error:
                import_pddl(domain, task)
            assert ours_error.value.file == error.file  # unified-planning words it differently
            return
        ours = import_pddl(domain, task)
        assert transitions(ours) == transitions(reference)
    except Exception as error:  # show the task that broke it
        raise AssertionError(f"{texts[0]}\n{texts[1]}") from error


def test_cli_grounder_option(tmp_path, capsys):
    folder = DATA / "lights"
    out = tmp_path / "f.lp"
    assert main(["import-pddl", str(folder / "domain.pddl"), str(folder / "task01.pddl"),
                 "-o", str(out), "--grounder", "unified-planning", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["grounder"] == "Fast Downward Reachability Grounder" and out.exists()
    with pytest.raises(SystemExit) as refused:  # argparse: usage, one line, exit 2
        main(["import-pddl", str(folder / "domain.pddl"), str(folder / "task01.pddl"),
              "-o", str(tmp_path / "g.lp"), "--grounder", "nonsense"])
    assert refused.value.code == 2 and not (tmp_path / "g.lp").exists()
    assert "invalid choice: 'nonsense'" in capsys.readouterr().err
