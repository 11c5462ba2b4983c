"""Ground a lifted STRIPS task by relaxed reachability, as one stratified clingo program.

Why not unified-planning's grounders: they build an expression tree per ground action, about
6 ms each (transport task10, 8334 actions: 40 s; Fast Downward's translator needs under a
second). Here the lifted actions become rules (plasp's and Fast Downward's relaxed exploration):

    act(I, (X1, ..., Xn)) :- type(X1, "t1"), ..., r(K, (... Xi ...)), ..., Xi != Xj.
    r(K, (...)) :- act(I, (X1, ..., Xn)), <the effect's positive conditions>.

``r/2`` is every atom reachable when deletes are ignored (initial atoms are facts), ``act/2``
every action whose positive preconditions and equalities can hold together. Negative literals
are left out of the rules (an over-approximation, so nothing reachable is lost) and checked
after solving, as Fast Downward's instantiation does:

- a *static* predicate is one no action changes; its literals are decided by the initial state
  and removed (an action or effect whose static literal is false is dropped);
- a negative literal on a fluent atom that is never reachable always holds, and is removed;
- a conditional effect whose positive condition is unreachable never fires, and is dropped,
  as is an action or effect whose literals contradict each other (p and not p);
- deleting an atom that is never reachable changes nothing, and is dropped.

The result is what :func:`gstl.pddl.importer.ground` (Fast Downward's reachability grounder
through unified-planning) returns, action for action; ``tests/test_pddl_grounder.py`` compares
them on every shared domain and on generated tasks.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import dataclass

import clingo

from gstl.errors import GstlError, NoPlan

#: A ground atom: predicate and object names.
Atom = tuple[str, tuple[str, ...]]
#: A lifted argument: ("v", parameter) or ("c", object).
Arg = tuple[str, str]


@dataclass(frozen=True)
class Literal:
    """A lifted literal: an atom (``predicate`` set) or an equality (``predicate`` None)."""

    positive: bool
    predicate: str | None
    args: tuple[Arg, ...]


@dataclass(frozen=True)
class GroundAction:
    """One reachable ground action, its literals over fluent atoms only."""

    name: str  # the lifted action's name (in the compiled task)
    args: tuple[str, ...]
    pre: frozenset[Atom]
    pre_not: frozenset[Atom]
    add: frozenset[Atom]
    delete: frozenset[Atom]
    #: (condition+, condition-, atom, adds?)
    conditional: frozenset[tuple[frozenset[Atom], frozenset[Atom], Atom, bool]]


@dataclass(frozen=True)
class GroundedTask:
    actions: tuple[GroundAction, ...]
    init: frozenset[Atom]  # every initial atom (static ones too)
    goal: frozenset[Atom]
    goal_not: frozenset[Atom]


class _False(Exception):
    """A literal that can never hold (a constant false)."""


def _arg(node) -> Arg:
    if node.is_parameter_exp():
        return "v", node.parameter().name
    if node.is_object_exp():
        return "c", str(node.object().name)
    raise GstlError(f"PDDL feature outside STRIPS: argument {node}")


def _flatten(node) -> Iterator[Literal]:
    """A condition as a conjunction of literals; raises _False for a constant false."""
    if node.is_and():
        for arg in node.args:
            yield from _flatten(arg)
    elif node.is_bool_constant():
        if not node.bool_constant_value():
            raise _False
    elif node.is_fluent_exp():
        yield Literal(True, node.fluent().name, tuple(_arg(a) for a in node.args))
    elif node.is_equals():
        yield Literal(True, None, tuple(_arg(a) for a in node.args))
    elif node.is_not() and (node.arg(0).is_fluent_exp() or node.arg(0).is_equals()):
        inner = next(_flatten(node.arg(0)))
        yield Literal(False, inner.predicate, inner.args)
    else:
        raise GstlError(f"PDDL feature outside STRIPS: condition {node}")


def _string(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _tuple(items: list[str]) -> str:
    return "(" + ",".join(items) + ("," if len(items) == 1 else "") + ")"


@dataclass(frozen=True)
class _Effect:
    atom: Literal  # positive: adds; negative: deletes
    condition: tuple[Literal, ...]


@dataclass(frozen=True)
class _Schema:
    name: str
    parameters: tuple[tuple[str, str], ...]  # (name, type)
    pre: tuple[Literal, ...]
    effects: tuple[_Effect, ...]


def _schemas(problem) -> list[_Schema]:
    schemas = []
    for action in problem.actions:
        try:
            pre = tuple(lit for c in action.preconditions for lit in _flatten(c))
        except _False:
            continue  # never applicable
        effects = []
        for effect in action.effects:
            if not effect.value.is_bool_constant() or not effect.fluent.is_fluent_exp():
                raise GstlError(f"PDDL feature outside STRIPS: computed effect in {action.name}")
            try:
                condition = (tuple(_flatten(effect.condition)) if effect.is_conditional()
                             else ())
            except _False:
                continue  # never fires
            fluent = effect.fluent
            atom = Literal(effect.value.bool_constant_value(), fluent.fluent().name,
                           tuple(_arg(a) for a in fluent.args))
            effects.append(_Effect(atom, condition))
        parameters = tuple((p.name, p.type.name) for p in action.parameters)
        schemas.append(_Schema(action.name, parameters, pre, tuple(effects)))
    return schemas


class _Program:
    """The relaxed-exploration rules of the lifted actions, as program text."""

    def __init__(self, schemas: list[_Schema]) -> None:
        self.schemas = schemas
        self.predicates: dict[str, int] = {}

    def predicate(self, name: str) -> int:
        return self.predicates.setdefault(name, len(self.predicates))

    def term(self, arg: Arg, variables: dict[str, str]) -> str:
        return variables[arg[1]] if arg[0] == "v" else _string(arg[1])

    def literal(self, lit: Literal, variables: dict[str, str]) -> str | None:
        args = [self.term(a, variables) for a in lit.args]
        if lit.predicate is None:
            return f"{args[0]} {'=' if lit.positive else '!='} {args[1]}"
        if not lit.positive:
            return None  # checked after solving
        return f"r({self.predicate(lit.predicate)},{_tuple(args)})"

    def rules(self) -> Iterator[str]:
        for index, schema in enumerate(self.schemas):
            variables = {name: f"X{i}" for i, (name, _) in enumerate(schema.parameters)}
            body = [f"type({variables[name]},{_string(kind)})"
                    for name, kind in schema.parameters]
            body += [text for lit in schema.pre
                     if (text := self.literal(lit, variables)) is not None]
            head = f"act({index},{_tuple(list(variables.values()))})"
            yield f"{head} :- {', '.join(body)}." if body else f"{head}."
            for effect in schema.effects:
                if not effect.atom.positive:
                    continue
                conditions = [text for lit in effect.condition
                              if (text := self.literal(lit, variables)) is not None]
                atom = self.literal(effect.atom, variables)
                yield f"{atom} :- {', '.join([head, *conditions])}."


def _types(problem) -> Iterator[tuple[str, str]]:
    """(object, type) for every object and each of its types up the hierarchy."""
    for obj in problem.all_objects:
        kind = obj.type
        seen = False
        while kind is not None:
            seen = seen or kind.name == "object"
            yield str(obj.name), kind.name
            kind = kind.father
        if not seen:
            yield str(obj.name), "object"


def _ground_atoms(node) -> Iterator[tuple[bool, Atom]]:
    for lit in _flatten(node):
        if lit.predicate is None:
            equal = lit.args[0][1] == lit.args[1][1]
            if equal != lit.positive:
                raise _False
            continue
        yield lit.positive, (lit.predicate, tuple(a[1] for a in lit.args))


def ground_task(problem) -> GroundedTask:
    """The reachable ground actions of a lifted unified-planning problem (quantifiers removed)."""
    schemas = _schemas(problem)
    fluent = {e.atom.predicate for s in schemas for e in s.effects}
    init: set[Atom] = set()
    for node, value in problem.explicit_initial_values.items():
        if node.is_fluent_exp() and value.is_bool_constant() and value.bool_constant_value():
            init.add((node.fluent().name, tuple(str(a.object().name) for a in node.args)))

    program = _Program(schemas)
    lines = list(program.rules())
    for obj, kind in sorted(set(_types(problem))):
        lines.append(f"type({_string(obj)},{_string(kind)}).")
    for name, args in sorted(init):
        lines.append(f"r({program.predicate(name)},{_tuple([_string(a) for a in args])}).")
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], "\n".join(lines) + "\n#show act/2. #show r/2.")
    ctl.ground([("base", [])])

    names = {index: name for name, index in program.predicates.items()}
    reachable: set[Atom] = set()
    instances: list[tuple[int, tuple[str, ...]]] = []
    for signature, store in (("r", reachable), ("act", None)):
        for symbol in ctl.symbolic_atoms.by_signature(signature, 2):
            sym = symbol.symbol
            args = tuple(a.string for a in sym.arguments[1].arguments)
            if store is None:
                instances.append((sym.arguments[0].number, args))
            else:
                store.add((names[sym.arguments[0].number], args))

    def holds(lit: Literal, binding: dict[str, str]) -> bool | Atom:
        """True/False when decided without the state, else the ground atom to keep."""
        args = tuple(binding[a[1]] if a[0] == "v" else a[1] for a in lit.args)
        if lit.predicate is None:
            return (args[0] == args[1]) == lit.positive
        atom = (lit.predicate, args)
        if lit.predicate not in fluent:
            return (atom in init) == lit.positive
        if atom not in reachable:
            return not lit.positive
        return atom

    def split(literals: Iterable[Literal], binding: dict[str, str]):
        pos, neg = set(), set()
        for lit in literals:
            verdict = holds(lit, binding)
            if verdict is False:
                return None
            if verdict is not True:
                (pos if lit.positive else neg).add(verdict)
        if pos & neg:
            return None  # p and not p: never holds
        return frozenset(pos), frozenset(neg)

    actions = []
    for index, args in sorted(instances):
        schema = schemas[index]
        binding = {name: value for (name, _), value in zip(schema.parameters, args, strict=True)}
        pre = split(schema.pre, binding)
        if pre is None:
            continue
        add, delete, conditional = set(), set(), set()
        for effect in schema.effects:
            condition = split(effect.condition, binding)
            if condition is None:
                continue
            atom = (effect.atom.predicate,
                    tuple(binding[a[1]] if a[0] == "v" else a[1] for a in effect.atom.args))
            if not effect.atom.positive and atom not in reachable:
                continue
            if condition == (frozenset(), frozenset()):
                (add if effect.atom.positive else delete).add(atom)
            else:
                conditional.add((*condition, atom, effect.atom.positive))
        actions.append(GroundAction(schema.name, args, *pre, frozenset(add), frozenset(delete),
                                    frozenset(conditional)))

    goal, goal_not = set(), set()  # as stated: the proposer names a goal no action reaches
    try:
        for node in problem.goals:
            for positive, atom in _ground_atoms(node):
                (goal if positive else goal_not).add(atom)
    except _False:
        raise NoPlan("the goal is false in every state (an equality in it is false)") from None
    return GroundedTask(tuple(actions), frozenset(init), frozenset(goal), frozenset(goal_not))
