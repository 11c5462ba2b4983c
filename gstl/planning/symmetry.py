"""Interchangeable objects of a grounded task, for breaking symmetry while horizons are refuted.

Two objects are interchangeable when exchanging them in every name maps the task onto itself:
each action onto an action with the exchanged preconditions, effects (conditional ones with
their conditions), agent and duration, the initial terms and the goals onto themselves
(gripper's balls, all in room A and wanted in room B; its two grippers). Such swaps compose,
so the objects fall into classes whose members can be permuted at will, and
``encodings/symmetry.lp`` may ask them to be first touched in order.

The structure comes from the ``pddl_atom/2`` and ``pddl_action/2`` facts that ``gstl import-pddl``
writes ("(pick ball1 rooma left)"): the arguments are the objects. Each swap is checked on the
ground facts themselves, not taken from the PDDL's types, so a hand-edited fact file cannot make
the proposer skip a horizon that has a plan. A theory without those facts has no symmetry here.
"""

from __future__ import annotations

import itertools
from collections import defaultdict
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from gstl.planning.structure import arguments, heads, pddl_texts, swap_objects
from gstl.theory import Action, DomainTheory, Problem


@dataclass(frozen=True)
class ObjectSymmetry:
    """Classes of interchangeable objects (each sorted, at least two members) and, for each
    action that involves a member, the members it involves."""

    classes: tuple[tuple[str, ...], ...] = ()
    involves: Mapping[str, frozenset[str]] = field(default_factory=dict)

    def __bool__(self) -> bool:
        return bool(self.classes)

    def facts(self, quote: Callable[[str], str]) -> str:
        """``interchangeable(O, P).`` for consecutive members, ``involves(A, O).`` per action."""
        lines = [f"interchangeable({quote(o)}, {quote(p)})."
                 for members in self.classes for o, p in itertools.pairwise(members)]
        for action, objects in sorted(self.involves.items()):
            lines += [f"involves({quote(action)}, {quote(o)})." for o in sorted(objects)]
        return "\n".join(lines) + ("\n" if lines else "")


class _Task:
    """The ground task indexed by PDDL text, for checking swaps."""

    def __init__(self, theory: DomainTheory, problem: Problem) -> None:
        self.theory, self.problem = theory, problem
        self.atom_text = pddl_texts(theory.extra, "pddl_atom")
        self.action_text = pddl_texts(theory.extra, "pddl_action")
        self.term_of = {text: term for term, text in self.atom_text.items()}
        self.action_of = {text: action for action, text in self.action_text.items()}
        self.complete = (set(self.action_text) == set(theory.actions)
                         and set(theory.terms) <= set(self.atom_text)
                         and len(self.term_of) == len(self.atom_text)
                         and len(self.action_of) == len(self.action_text))
        self.args = {name: set(arguments(text))
                     for name, text in [*self.atom_text.items(), *self.action_text.items()]}
        self.by_object: dict[str, set[str]] = defaultdict(set)
        for name, objects in self.args.items():
            for obj in objects:
                self.by_object[obj].add(name)
        #: term -> the actions whose facts name it (an action may name terms of objects it does
        #: not take as arguments: a conditional effect, or an edited fact file)
        self.mentioned_by: dict[str, set[str]] = defaultdict(set)
        for action in theory.actions.values():
            named = action.pre | action.add | action.delete
            for effect in action.conditional:
                named |= effect.condition | {effect.term}
            for term in named:
                self.mentioned_by[term].add(action.name)

    def signature(self, obj: str) -> tuple:
        """What a swap must preserve, as a cheap filter: the (head, position) places of the
        object in the actions, the initial terms and the goals."""
        places = []
        for name in self.by_object[obj]:
            text = self.atom_text.get(name) or self.action_text[name]
            where = ("init" if name in self.problem.init else "") + (
                "goal" if name in self.problem.goal else "")
            places.append((tuple(heads(text)), where,
                           tuple(i for i, a in enumerate(arguments(text)) if a == obj)))
        return tuple(sorted(places))

    def swaps(self, o: str, p: str) -> bool:
        """Is exchanging o and p a symmetry of the task?"""
        moved: dict[str, str] = {}
        for name in self.by_object[o] | self.by_object[p]:
            if name in self.atom_text:
                image = self.term_of.get(swap_objects(self.atom_text[name], o, p))
            else:
                image = self.action_of.get(swap_objects(self.action_text[name], o, p))
            if image is None:
                return False
            moved[name] = image

        def term(t: str) -> str:
            return moved.get(t, t)

        def terms(ts: Iterable[str]) -> frozenset[str]:
            return frozenset(map(term, ts))

        if terms(self.problem.init) != self.problem.init:
            return False
        if terms(self.problem.goal) != self.problem.goal:
            return False
        durations = self.problem.durations
        touched = self.by_object[o] | self.by_object[p]
        touched |= {a for t in touched if t in self.atom_text for a in self.mentioned_by[t]}

        def conditional(a: Action) -> frozenset[tuple]:
            return frozenset((term(e.term), terms(e.condition), e.positive)
                             for e in a.conditional)

        for name in touched:
            if name not in self.theory.actions:
                continue
            a: Action = self.theory.actions[name]
            b: Action = self.theory.actions[moved.get(name, name)]
            if (terms(a.pre) != b.pre or terms(a.add) != b.add or terms(a.delete) != b.delete
                    or conditional(a) != {(e.term, e.condition, e.positive)
                                          for e in b.conditional}
                    or a.agent != b.agent or a.duration != b.duration
                    or (a.hand_term and term(a.hand_term)) != b.hand_term
                    or durations.get(a.name) != durations.get(b.name)):
                return False
        return True


def object_symmetry(theory: DomainTheory, problem: Problem) -> ObjectSymmetry:
    """The classes of interchangeable objects of the task (empty without PDDL structure)."""
    task = _Task(theory, problem)
    if not task.complete:
        return ObjectSymmetry()
    groups: dict[tuple, list[str]] = defaultdict(list)
    for obj in sorted(task.by_object):
        groups[task.signature(obj)].append(obj)
    classes: list[list[str]] = []
    for members in groups.values():
        found: list[list[str]] = []
        for obj in members:
            # a swap with one member of a class means swaps with all (they compose)
            for cls in found:
                if task.swaps(cls[0], obj):
                    cls.append(obj)
                    break
            else:
                found.append([obj])
        classes += [cls for cls in found if len(cls) > 1]
    classes.sort()
    members = {obj for cls in classes for obj in cls}
    involves = {action: frozenset(task.args[action] & members)
                for action in theory.actions if task.args[action] & members}
    return ObjectSymmetry(tuple(tuple(cls) for cls in classes), involves)
