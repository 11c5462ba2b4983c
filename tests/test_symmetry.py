"""Interchangeable objects: found only where a swap really maps the task onto itself, and breaking
their symmetry never changes the minimal horizon (against the breadth-first reference)."""

from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from gstl.planning.proposer import Proposer
from gstl.planning.reference import minimal_horizon
from gstl.planning.simulator import simulate
from gstl.planning.symmetry import object_symmetry
from gstl.theory import Action, DomainTheory, Problem
from tests.helpers.pddl import needs_pddl


def gripper(balls: dict[str, tuple[str, str]], grippers: int = 2, robot: str = "ra",
            ) -> tuple[DomainTheory, Problem]:
    """A ground gripper task, with the PDDL texts import-pddl would write: balls maps each ball
    to (initial room, goal room); rooms ra and rb."""
    rooms, hands = ("ra", "rb"), [f"g{i}" for i in range(1, grippers + 1)]
    terms: dict[str, str] = {}
    actions: dict[str, Action] = {}
    texts: list[str] = []

    def term(*parts: str) -> str:
        name = "_".join(parts).replace("-", "_")
        terms[name] = "(" + " ".join(parts) + ")"
        return name

    def action(pre, add, delete, *parts: str) -> None:
        name = "_".join(parts).replace("-", "_")
        actions[name] = Action(name, frozenset(pre), frozenset(add), frozenset(delete))
        texts.append(f'pddl_action({name}, "({" ".join(parts)})").')

    for a in rooms:
        for b in rooms:
            if a != b:
                action([term("at-robby", a)], [term("at-robby", b)], [term("at-robby", a)],
                       "move", a, b)
    for ball in balls:
        for room in rooms:
            for hand in hands:
                at, carry = term("at", ball, room), term("carry", ball, hand)
                free, robby = term("free", hand), term("at-robby", room)
                action([at, robby, free], [carry], [at, free], "pick", ball, room, hand)
                action([carry, robby], [at, free], [carry], "drop", ball, room, hand)
    texts += [f'pddl_atom({name}, "{text}").' for name, text in terms.items()]
    init = {f"at_robby_{robot}", *(f"free_{h}" for h in hands),
            *(f"at_{b}_{start}" for b, (start, _) in balls.items())}
    goal = {f"at_{b}_{end}" for b, (_, end) in balls.items()}
    theory = DomainTheory({t: None for t in terms}, actions, extra=tuple(sorted(texts)))
    return theory, Problem(frozenset(init), frozenset(goal))


def test_balls_with_one_start_and_goal_are_interchangeable():
    theory, problem = gripper({"b1": ("ra", "rb"), "b2": ("ra", "rb"), "b3": ("ra", "rb"),
                               "b4": ("rb", "rb")})
    sym = object_symmetry(theory, problem)
    assert sym.classes == (("b1", "b2", "b3"), ("g1", "g2"))
    assert sym.involves["pick_b2_ra_g1"] == {"b2", "g1"}
    assert "move_ra_rb" not in sym.involves          # rooms differ: the robot starts in ra
    facts = sym.facts(str)
    assert "interchangeable(b1, b2)." in facts and "interchangeable(b1, b3)." not in facts


def test_an_edited_action_breaks_the_class():
    theory, problem = gripper({"b1": ("ra", "rb"), "b2": ("ra", "rb"), "b3": ("ra", "rb")})
    pick = theory.actions["pick_b3_ra_g1"]
    heavy = Action(pick.name, pick.pre | {"free_g2"}, pick.add, pick.delete)  # b3 needs both
    edited = DomainTheory(theory.terms, {**theory.actions, pick.name: heavy}, extra=theory.extra)
    assert object_symmetry(edited, problem).classes == (("b1", "b2"),)


def test_conditional_effects_are_swapped_too():
    from dataclasses import replace

    from gstl.theory import ConditionalEffect

    theory, problem = gripper({"b1": ("ra", "rb"), "b2": ("ra", "rb"), "b3": ("ra", "rb")})

    def with_effect(names, effect_of):
        actions = dict(theory.actions)
        for name in names:
            actions[name] = replace(actions[name], conditional=frozenset({effect_of(name)}))
        return DomainTheory(theory.terms, actions, extra=theory.extra)

    # every move drops ball b3 where the robot carries it in g1: b3 is no longer like b1, b2
    drop = ConditionalEffect("carry_b3_g1", frozenset({"carry_b3_g1"}), False)
    edited = with_effect(["move_ra_rb", "move_rb_ra"], lambda _: drop)
    assert object_symmetry(edited, problem).classes == (("b1", "b2"),)
    # the same effect for each ball's own pick (renamed with it): the class stays
    picks = [n for n in theory.actions if n.startswith("pick_") and n.endswith("_ra_g1")]
    same = with_effect(picks, lambda n: ConditionalEffect(
        "at_robby_rb", frozenset({f"carry_{n.split('_')[1]}_g2"}), True))
    assert object_symmetry(same, problem).classes[0] == ("b1", "b2", "b3")


def test_no_pddl_texts_no_symmetry(table_setting):
    from gstl.theory import load

    theory, problem = load(table_setting / "domain.lp", table_setting / "problem.lp")
    assert not object_symmetry(theory, problem)


ROOMS = st.sampled_from(["ra", "rb"])


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(ROOMS, ROOMS), min_size=1, max_size=4), st.integers(1, 2), ROOMS,
       st.booleans())
def test_breaking_symmetry_keeps_the_minimal_horizon(balls, grippers, robot, sequential):
    theory, problem = gripper({f"b{i}": rooms for i, rooms in enumerate(balls, start=1)},
                              grippers, robot)
    expected = minimal_horizon(theory, problem, max_horizon=12, sequential=sequential)
    proposer = Proposer(theory, problem, max_horizon=12, sequential=sequential)
    if len(set(balls)) < len(balls) or grippers == 2:
        assert proposer.symmetry
    cand = proposer.first()
    assert (cand.horizon if cand else None) == expected
    if cand is not None:
        assert simulate(theory, problem, cand.steps).valid
    plain = Proposer(theory, problem, max_horizon=12, sequential=sequential, symmetry=False)
    again = plain.first()
    assert (again.horizon if again else None) == expected


def test_feedback_and_rules_switch_symmetry_breaking_off(tmp_path):
    """Two balls, one gripper: forbidding the plan that moves b1 first leaves its mirror image,
    which breaking symmetry would rule out; the proposer must still find it at horizon 7."""
    theory, problem = gripper({"b1": ("ra", "rb"), "b2": ("ra", "rb")}, grippers=1)
    proposer = Proposer(theory, problem, sequential=True)
    first = proposer.first()
    assert first.horizon == 7 and proposer.symmetry
    proposer.forbid(first)
    second = proposer.first()
    assert second.horizon == 7 and second != first
    rule = tmp_path / "rule.lp"
    rule.write_text("#program step(t).\n:- do(pick_b1_ra_g1, 1).\n")
    assert not Proposer(theory, problem, extra_encodings=[rule]).symmetry
    assert Proposer(theory, problem, sequential=True, extra_encodings=[rule]).first().horizon == 7


@needs_pddl
def test_briefcase_objects_are_interchangeable_and_the_horizon_kept(tmp_path):
    """Imported with when/forall: three papers at home, all wanted at the office. Moving the
    briefcase moves each paper inside it (a conditional effect naming the paper, not an
    argument of move); breaking the papers' symmetry keeps the breadth-first optimum."""
    from gstl.pddl.importer import import_pddl
    from tests.helpers.pddl import DATA

    task = tmp_path / "task.pddl"
    task.write_text("(define (problem three) (:domain briefcase)"
                    " (:objects home office - location p1 p2 p3 - portable)"
                    " (:init (at-b home) (at p1 home) (at p2 home) (at p3 home))"
                    " (:goal (and (at p1 office) (at p2 office) (at p3 office))))")
    grounded = import_pddl(DATA / "briefcase" / "domain.pddl", task)
    theory, problem = grounded.theory, grounded.problem
    assert object_symmetry(theory, problem).classes == (("p1", "p2", "p3"),)
    for sequential in (True, False):
        expected = minimal_horizon(theory, problem, max_horizon=6, sequential=sequential)
        cand = Proposer(theory, problem, max_horizon=6, sequential=sequential).first()
        assert cand.horizon == expected == (4 if sequential else 2)
        assert simulate(theory, problem, cand.steps).valid
