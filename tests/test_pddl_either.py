"""``(either …)`` types: compiled away exactly, checked against pyperplan, which reads them itself.

pyperplan parses and grounds ``either`` with its own code, so it is the independent path: its
breadth-first search gives the optimal length, and every gstl plan is replayed on pyperplan's
ground task. unified-planning's validator checks the same plans on the compiled task.
"""

from __future__ import annotations

import logging
import random
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.pddl.either import compile_either
from gstl.pddl.importer import import_pddl
from gstl.pddl.validate import validate_sequence, validate_steps
from gstl.planning.proposer import Proposer
from tests.helpers.pddl import BENCH, needs_bench, needs_pddl

pytestmark = needs_pddl

# vans may carry but not drive; a drone flies anywhere; a parcel is in a vehicle or a drone
COURIER = """(define (domain courier)
  (:requirements :strips :typing)
  (:types truck van - vehicle
          vehicle parcel place drone)
  (:predicates (at ?x - (either vehicle parcel drone) ?p - place)
               (in ?x - parcel ?v - (either vehicle drone))
               (road ?a ?b - place))
  (:action drive
    :parameters (?v - (either truck drone) ?a ?b - place)
    :precondition (and (at ?v ?a) (road ?a ?b))
    :effect (and (not (at ?v ?a)) (at ?v ?b)))
  (:action load
    :parameters (?x - parcel ?v - (either truck vehicle drone) ?p - place)
    :precondition (and (at ?x ?p) (at ?v ?p))
    :effect (and (not (at ?x ?p)) (in ?x ?v)))
  (:action unload
    :parameters (?x - parcel ?v - (either vehicle drone) ?p - place)
    :precondition (and (in ?x ?v) (at ?v ?p))
    :effect (and (not (in ?x ?v)) (at ?x ?p))))
"""


def courier_task(seed: int) -> str:
    """A small random courier task: a ring of places with chords, one vehicle of each kind."""
    rng = random.Random(seed)
    places = [f"p{i}" for i in range(rng.randint(3, 4))]
    roads = {(a, b) for a, b in zip(places, places[1:] + places[:1], strict=True)}
    roads |= {tuple(rng.sample(places, 2)) for _ in range(rng.randint(0, 2))}
    roads |= {(b, a) for a, b in roads}
    movers = {"truck1": "truck", "van1": "van", "drone1": "drone"}
    parcels = ["c1", "c2"]
    init = [f"(road {a} {b})" for a, b in sorted(roads)]
    init += [f"(at {m} {rng.choice(places)})" for m in movers]
    init += [f"(at {c} {rng.choice(places)})" for c in parcels]
    goal = [f"(at {c} {rng.choice(places)})" for c in parcels]
    if rng.random() < 0.3:
        goal.append(f"(at truck1 {rng.choice(places)})")
    objects = " ".join(f"{m} - {k}" for m, k in movers.items())
    objects += " " + " ".join(f"{c} - parcel" for c in parcels)
    objects += " " + " ".join(f"{p} - place" for p in places)
    return (f"(define (problem courier-{seed}) (:domain courier)\n (:objects {objects})\n"
            f" (:init {' '.join(init)})\n (:goal (and {' '.join(goal)})))\n")


def write(folder: Path, domain: str, task: str) -> tuple[Path, Path]:
    (folder / "domain.pddl").write_text(domain)
    (folder / "task.pddl").write_text(task)
    return folder / "domain.pddl", folder / "task.pddl"


def pyperplan(domain: Path, task: Path):
    """pyperplan's ground task and its breadth-first optimal plan (None if unsolvable)."""
    from pyperplan.planner import _ground, _parse
    from pyperplan.search import breadth_first_search

    logging.disable(logging.CRITICAL)
    ground = _ground(_parse(str(domain), str(task)))
    return ground, breadth_first_search(ground)


def replay(ground, texts: list[str]) -> bool:
    """The plan on pyperplan's ground task: each action applicable in turn, the goal at the end."""
    operators = {op.name: op for op in ground.operators}
    state = ground.initial_state
    for text in texts:
        op = operators.get(text)
        if op is None or not op.applicable(state):
            return False
        state = op.apply(state)
    return ground.goal_reached(state)


@settings(max_examples=12, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(seed=st.integers(0, 10_000))
def test_either_tasks_plan_like_pyperplan(seed, tmp_path_factory):
    folder = tmp_path_factory.mktemp("courier")
    domain, task = write(folder, COURIER, courier_task(seed))
    ground, optimal = pyperplan(domain, task)
    grounded = import_pddl(domain, task)
    cand = Proposer(grounded.theory, grounded.problem, max_horizon=14, sequential=True).first()
    if optimal is None:
        assert cand is None
        return
    assert cand is not None and len(cand.actions()) == len(optimal)
    texts = [grounded.actions[a] for step in cand.steps for a in sorted(step)]
    assert all(not t.split()[0].endswith(("truck", "drone", "vehicle")) for t in texts), texts
    assert replay(ground, texts)
    assert validate_steps(domain, task, cand.steps, grounded.actions).valid
    # the same ground actions: split variants add none and lose none
    assert set(grounded.actions.values()) <= {op.name for op in ground.operators}


def test_vans_cannot_drive(tmp_path):
    """The split keeps the parameter's alternatives; widening to ``vehicle`` would let vans go."""
    task = ("(define (problem stuck) (:domain courier) (:objects v - van c - parcel a b - place)"
            " (:init (road a b) (at v a) (at c a)) (:goal (at c b)))")
    domain, task_path = write(tmp_path, COURIER, task)
    grounded = import_pddl(domain, task_path)
    assert not any(text.startswith("(drive") for text in grounded.actions.values())
    proposer = Proposer(grounded.theory, grounded.problem, max_horizon=6, sequential=True)
    assert proposer.first() is None
    assert pyperplan(domain, task_path)[1] is None


def test_compiled_text_keeps_line_numbers(tmp_path):
    domain, task = write(tmp_path, COURIER, courier_task(1))
    compiled = compile_either(COURIER, task.read_text(), domain, task)
    assert "(either" not in compiled.domain_text.lower()
    lines, new = COURIER.splitlines(), compiled.domain_text.splitlines()
    for i in range(len(lines) - 1):  # the copies go on the last line
        if "(either" not in lines[i] and "(:action" not in lines[i]:
            assert new[i] == lines[i]
    assert {v.name for v in compiled.variants["drive"]} == {"drive-either-truck",
                                                           "drive-either-drone"}
    assert {v.name for v in compiled.variants["load"]} == {"load-either-vehicle",
                                                          "load-either-drone"}
    assert compiled.widened["at", 0] == ("vehicle", "parcel", "drone")


def test_syntax_error_after_an_either_names_its_own_line(tmp_path, capsys):
    bad = COURIER.replace(":effect (and (not (in ?x ?v))", ":effekt (and (not (in ?x ?v))")
    domain, task = write(tmp_path, bad, courier_task(2))
    line = next(i for i, text in enumerate(bad.splitlines(), 1) if ":effekt" in text)
    assert main(["import-pddl", str(domain), str(task), "-o", str(tmp_path / "f.lp")]) == 2
    err = capsys.readouterr().err
    assert f"{domain}, line {line}" in err and "Traceback" not in err, err
    assert not (tmp_path / "f.lp").exists()


@pytest.mark.parametrize("where, text, message", [
    ("task", "(define (problem p) (:domain courier) (:objects x - (either van drone) a - place)"
             " (:init (at x a)) (:goal (at x a)))", "an object of several types"),
    ("domain", COURIER.replace("truck van - vehicle", "truck van - (either vehicle drone)"),
     "several parents"),
    ("task", "(define (problem p) (:domain courier) (:objects a b - place c - parcel)"
             " (:init (at a b) (at c a)) (:goal (at c b)))", "at argument 1 a place"),
    ("domain", COURIER.replace("(:action unload", "(:action teleport :parameters (?a ?b - place)"
                               " :precondition (at ?a ?b) :effect (not (at ?a ?b)))\n"
                               "  (:action unload"), "action teleport gives at argument 1"),
])
def test_either_misuse_is_refused(where, text, message, tmp_path, capsys):
    domain_text = text if where == "domain" else COURIER
    task_text = text if where == "task" else courier_task(3)
    domain, task = write(tmp_path, domain_text, task_text)
    assert main(["import-pddl", str(domain), str(task), "-o", str(tmp_path / "f.lp")]) == 2
    err = capsys.readouterr().err
    assert message in err and str(domain if where == "domain" else task) in err, err
    assert "Traceback" not in err and not (tmp_path / "f.lp").exists()


FORALL = """(define (domain alarm)
  (:requirements :strips :typing :conditional-effects)
  (:types guard dog cat room)
  (:predicates (in ?x - (either guard dog cat) ?r - room) (awake ?x - (either guard dog cat))
               (bell ?r - room))
  (:action ring :parameters (?r - room)
    :precondition (bell ?r)
    :effect (forall (?x - (either guard dog)) (when (in ?x ?r) (awake ?x)))))
"""


def test_forall_over_either_expands_per_alternative(tmp_path):
    task = ("(define (problem p) (:domain alarm) (:objects g - guard d - dog c - cat r - room)"
            " (:init (bell r) (in g r) (in d r) (in c r)) (:goal (and (awake g) (awake d))))")
    domain, task_path = write(tmp_path, FORALL, task)
    grounded = import_pddl(domain, task_path)
    ring = grounded.theory.actions["ring_r"]
    # (in x r) never changes, so the grounder may make the effects unconditional
    woken = ring.add | {effect.term for effect in ring.conditional}
    assert woken == {"awake_g", "awake_d"}  # not the cat
    cand = Proposer(grounded.theory, grounded.problem, max_horizon=3, sequential=True).first()
    assert cand is not None and len(cand.actions()) == 1
    assert validate_sequence(domain, task_path, ["(ring r)"]).valid


@needs_bench
def test_zenotravel_imports_and_plans_optimally(tmp_path):
    domain = BENCH / "zenotravel" / "domain.pddl"
    for name in ("task01.pddl", "task02.pddl"):
        ground, optimal = pyperplan(domain, BENCH / "zenotravel" / name)
        grounded = import_pddl(domain, BENCH / "zenotravel" / name)
        cand = Proposer(grounded.theory, grounded.problem, max_horizon=10,
                        sequential=True).first()
        texts = [grounded.actions[a] for step in cand.steps for a in sorted(step)]
        assert len(texts) == len(optimal) and replay(ground, texts)
