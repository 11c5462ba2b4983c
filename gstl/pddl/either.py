"""Compile PDDL ``(either t1 … tn)`` types away, exactly, before unified-planning reads a task.

unified-planning's reader does not accept ``either`` (IPC's zenotravel declares
``(at ?x - (either person aircraft) ?c - city)``). The compilation keeps the task's meaning:

- a predicate argument typed ``(either …)`` is declared with the alternatives' nearest common
  ancestor instead. The declaration's type only says which atoms are well formed, so the one thing
  the wider type would let through, an ill-typed atom, is checked here instead
  (:func:`check_atoms`): every initial and goal atom and every use in an action must name an
  object or a parameter of one of the alternatives;
- an action parameter typed ``(either …)`` splits the action into one action per choice of
  alternatives (a parameter's alternatives cover disjoint sets of objects once nested ones are
  dropped, because PDDL types form a tree), so the ground actions are the same;
  :meth:`EitherCompilation.original` maps a split action back to the name the domain gave it;
- ``forall`` in an effect over an ``either`` variable becomes one ``forall`` per alternative;
- an object, a constant or a type declared ``- (either …)`` (an object of several types at once)
  is refused, naming the file and line.

The text is read by a small S-expression reader with character positions (PDDL's lexical syntax
is parentheses, names and ``;`` comments), and only the ``either`` spans are rewritten: every
other character, and so every line number unified-planning reports, stays where it was.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from itertools import product
from pathlib import Path

from gstl.errors import GstlError

# --------------------------------------------------------------------------- S-expressions


class UnbalancedText(GstlError):
    """The text is not one balanced S-expression (unified-planning may place the fault better)."""


@dataclass(frozen=True)
class Node:
    """A name (``items`` is None) or a parenthesised list, with its span in the text."""

    start: int
    end: int  # one past the last character
    text: str = ""
    items: tuple[Node, ...] | None = None

    @property
    def is_list(self) -> bool:
        return self.items is not None

    def word(self) -> str:
        return self.text.lower() if not self.is_list else ""

    def head(self) -> str:
        return self.items[0].word() if self.items else ""


def _line(text: str, position: int) -> int:
    return text.count("\n", 0, position) + 1


def parse_sexpr(text: str, source: Path) -> Node:
    """The one top-level list of a PDDL file."""
    stack: list[list[Node]] = [[]]
    opened: list[int] = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if c == ";":
            while i < n and text[i] != "\n":
                i += 1
        elif c.isspace():
            i += 1
        elif c == "(":
            stack.append([])
            opened.append(i)
            i += 1
        elif c == ")":
            if not opened:
                raise UnbalancedText("PDDL syntax error: unbalanced ')'", file=source,
                                line=_line(text, i))
            items = stack.pop()
            stack[-1].append(Node(opened.pop(), i + 1, items=tuple(items)))
            i += 1
        else:
            j = i
            while j < n and not text[j].isspace() and text[j] not in "();":
                j += 1
            stack[-1].append(Node(i, j, text=text[i:j]))
            i = j
    if opened:
        raise UnbalancedText("PDDL syntax error: '(' is never closed", file=source,
                        line=_line(text, opened[-1]))
    top = [node for node in stack[0] if node.is_list]
    if len(top) != 1 or len(stack[0]) != 1 or top[0].head() != "define":
        raise UnbalancedText("PDDL syntax error: expected one (define ...) form", file=source)
    return top[0]


@dataclass(frozen=True)
class Typed:
    """One entry of a typed list: a name, its type (a name or a tuple of alternatives), and the
    span of an ``(either …)`` type in the text (None otherwise)."""

    name: str
    types: tuple[str, ...]
    either: Node | None


def typed_list(items: Sequence[Node], source: Path, text: str) -> list[Typed]:
    """``?a ?b - t ?c - (either u v) ?d`` → entries; names without a type are ``object``."""
    out: list[Typed] = []
    pending: list[Node] = []
    i = 0
    while i < len(items):
        node = items[i]
        if not node.is_list and node.text == "-":
            if i + 1 >= len(items) or not pending:
                raise GstlError("PDDL syntax error: '-' without a name before and a type after",
                                file=source, line=_line(text, node.start))
            kind = items[i + 1]
            if kind.is_list:
                if kind.head() != "either" or len(kind.items) < 2 or any(
                        t.is_list for t in kind.items[1:]):
                    raise GstlError("PDDL syntax error: a type is a name or (either name ...)",
                                    file=source, line=_line(text, kind.start))
                types, either = tuple(t.word() for t in kind.items[1:]), kind
            else:
                types, either = (kind.word(),), None
            out.extend(Typed(p.word(), types, either) for p in pending)
            pending = []
            i += 2
            continue
        if node.is_list:
            raise GstlError("PDDL syntax error: expected a name in a typed list", file=source,
                            line=_line(text, node.start))
        pending.append(node)
        i += 1
    out.extend(Typed(p.word(), ("object",), None) for p in pending)
    return out


# --------------------------------------------------------------------------- types


@dataclass(frozen=True)
class TypeTree:
    """PDDL's type hierarchy: each type's one parent (``object`` is the root)."""

    parent: Mapping[str, str]

    def ancestors(self, kind: str) -> list[str]:
        chain = [kind]
        while chain[-1] != "object" and chain[-1] in self.parent and len(chain) <= len(self.parent):
            chain.append(self.parent[chain[-1]])
        if chain[-1] != "object":
            chain.append("object")
        return chain

    def is_subtype(self, kind: str, of: str) -> bool:
        return of in self.ancestors(kind)

    def common_ancestor(self, kinds: Iterable[str]) -> str:
        kinds = list(kinds)
        shared = self.ancestors(kinds[0])
        for kind in kinds[1:]:
            theirs = set(self.ancestors(kind))
            shared = [t for t in shared if t in theirs]
        return shared[0]

    def maximal(self, kinds: Iterable[str]) -> tuple[str, ...]:
        """Alternatives without those nested in another: what is left covers disjoint objects."""
        kinds = list(dict.fromkeys(kinds))
        return tuple(k for k in kinds if not any(o != k and self.is_subtype(k, o) for o in kinds))


# --------------------------------------------------------------------------- compilation


@dataclass(frozen=True)
class Variant:
    """One action of a split: its name, and each split parameter's position and type."""

    name: str
    original: str
    choice: tuple[tuple[int, str], ...]


@dataclass(frozen=True)
class EitherCompilation:
    """The rewritten texts and what it takes to read the task's plans and atoms as the user's."""

    domain_text: str
    task_text: str
    types: TypeTree = field(default_factory=lambda: TypeTree({}))
    #: (predicate, argument position) → the alternatives its declaration allowed
    widened: Mapping[tuple[str, int], tuple[str, ...]] = field(default_factory=dict)
    #: original action name → its variants (only actions that were split)
    variants: Mapping[str, tuple[Variant, ...]] = field(default_factory=dict)

    @property
    def changed(self) -> bool:
        return bool(self.widened or self.variants)

    def original(self, name: str) -> str:
        """The domain's own name for a (possibly split) action."""
        for original, variants in self.variants.items():
            if any(v.name == name for v in variants):
                return original
        return name

    def variant(self, name: str, object_types: Sequence[str]) -> str:
        """The split action that takes objects of these types (the name itself if unsplit)."""
        for variant in self.variants.get(name.lower(), ()):
            if all(i < len(object_types) and self.types.is_subtype(object_types[i], kind)
                   for i, kind in variant.choice):
                return variant.name
        return name


def _section(define: Node, keyword: str) -> list[Node]:
    return [node for node in define.items[1:] if node.is_list and node.head() == keyword]


def _keyword_value(items: Sequence[Node], keyword: str) -> Node | None:
    for i, node in enumerate(items[:-1]):
        if not node.is_list and node.word() == keyword:
            return items[i + 1]
    return None


def _same_lines(original: str, replacement: str) -> str:
    """Pad a replacement with the newlines of the text it replaces, so later lines keep their
    numbers."""
    missing = original.count("\n") - replacement.count("\n")
    return replacement + "\n" * max(missing, 0)


def _splice(text: str, edits: Iterable[tuple[int, int, str]]) -> str:
    for start, end, new in sorted(edits, reverse=True):
        text = text[:start] + _same_lines(text[start:end], new) + text[end:]
    return text


def _refuse_typed_objects(define: Node, keywords: Iterable[str], text: str, source: Path) -> None:
    for keyword in keywords:
        for section in _section(define, keyword):
            for entry in typed_list(section.items[1:], source, text):
                if entry.either is not None:
                    raise GstlError(f"PDDL typing not supported: {entry.name} declared "
                                    f"- (either {' '.join(entry.types)}) in {keyword} (an object "
                                    "of several types)", file=source,
                                    line=_line(text, entry.either.start))


def _types(define: Node, text: str, source: Path) -> TypeTree:
    parent: dict[str, str] = {}
    for section in _section(define, ":types"):
        for entry in typed_list(section.items[1:], source, text):
            if entry.either is not None:
                raise GstlError(f"PDDL typing not supported: type {entry.name} with several "
                                f"parents (either {' '.join(entry.types)})", file=source,
                                line=_line(text, entry.either.start))
            if entry.name != "object":
                parent[entry.name] = entry.types[0]
    return TypeTree(parent)


def _effect_edits(node: Node, tree: TypeTree, text: str, source: Path,
                  edits: list[tuple[int, int, str]]) -> None:
    """``(forall (?x - (either a b)) E)`` → ``(and (forall (?x - a) E) (forall (?x - b) E))``."""
    if not node.is_list:
        return
    if node.head() == "forall" and len(node.items) == 3 and node.items[1].is_list:
        entries = typed_list(node.items[1].items, source, text)
        split = [e for e in entries if e.either is not None]
        if split:
            inner = node.items[2]
            body = text[inner.start:inner.end]
            options = [tree.maximal(e.types) for e in split]
            parts = []
            for choice in product(*options):
                chosen = dict(zip((e.name for e in split), choice, strict=True))
                variables = " ".join(f"{e.name} - {chosen.get(e.name, e.types[0])}"
                                     for e in entries)
                parts.append(f"(forall ({variables}) {body})")
            edits.append((node.start, node.end, "(and " + " ".join(parts) + ")"))
            return  # the body is copied whole; an either inside it would be a nested quantifier
    for item in node.items:
        _effect_edits(item, tree, text, source, edits)


def _same_domain(define: Node, problem: Node, task_text: str, task: Path) -> None:
    """The task names the domain it is for; another domain's task is refused, not planned."""
    declared = define.items[1] if len(define.items) > 1 else None
    if declared is None or not declared.is_list or declared.head() != "domain" \
            or len(declared.items) < 2:
        return  # unified-planning reports a malformed header
    wanted = next((node for node in _section(problem, ":domain") if len(node.items) > 1), None)
    if wanted is not None and wanted.items[1].word() != declared.items[1].word():
        raise GstlError(f"the task is for domain {wanted.items[1].text}, but the domain file "
                        f"defines {declared.items[1].text}", file=task,
                        line=_line(task_text, wanted.start))


def compile_either(domain_text: str, task_text: str, domain: Path, task: Path,
                   ) -> EitherCompilation:
    """The task with every ``either`` compiled away (the texts unchanged when there is none)."""
    define = parse_sexpr(domain_text, domain)
    problem = parse_sexpr(task_text, task)
    _same_domain(define, problem, task_text, task)
    _refuse_typed_objects(define, (":constants",), domain_text, domain)
    _refuse_typed_objects(problem, (":objects",), task_text, task)
    tree = _types(define, domain_text, domain)
    edits: list[tuple[int, int, str]] = []
    widened: dict[tuple[str, int], tuple[str, ...]] = {}
    for keyword in (":predicates", ":functions"):
        for section in _section(define, keyword):
            for declaration in section.items[1:]:
                if not declaration.is_list or not declaration.items:
                    continue
                for position, entry in enumerate(
                        typed_list(declaration.items[1:], domain, domain_text)):
                    if entry.either is not None:
                        widened[declaration.head(), position] = tree.maximal(entry.types)
                        edits.append((entry.either.start, entry.either.end,
                                      tree.common_ancestor(entry.types)))
    names = {node.items[1].word() for node in _section(define, ":action") if len(node.items) > 1}
    variants: dict[str, tuple[Variant, ...]] = {}
    appended: list[str] = []
    for action in _section(define, ":action"):
        parameters = _keyword_value(action.items, ":parameters")
        effect = _keyword_value(action.items, ":effect")
        if effect is not None:
            _effect_edits(effect, tree, domain_text, domain, edits)
        if parameters is None or not parameters.is_list:
            continue
        entries = typed_list(parameters.items, domain, domain_text)
        split = [(i, e) for i, e in enumerate(entries) if e.either is not None]
        if not split:
            continue
        name_node = action.items[1]
        original = name_node.word()
        made = []
        for choice in product(*(tree.maximal(e.types) for _, e in split)):
            name = "-".join([original, "either", *choice])
            while name in names:
                name += "-x"
            names.add(name)
            made.append(Variant(name, original, tuple(
                (i, kind) for (i, _), kind in zip(split, choice, strict=True))))
        variants[original] = tuple(made)
        inside = [e for e in edits if action.start <= e[0] and e[1] <= action.end]
        for n, variant in enumerate(made):
            local = [(name_node.start, name_node.end, variant.name)]
            local += [(e.either.start, e.either.end, kind)
                      for (_, e), (_, kind) in zip(split, variant.choice, strict=True)]
            if n == 0:  # the first variant takes the action's place
                edits.extend(local)
            else:  # the others go at the end of the domain
                shifted = [(a - action.start, b - action.start, t) for a, b, t in local + inside]
                appended.append(_splice(domain_text[action.start:action.end], shifted))
    if appended:
        close = define.end - 1  # the define's closing parenthesis
        edits.append((close, close, " ".join(appended) + " "))
    return EitherCompilation(_splice(domain_text, edits), task_text, tree, widened, variants)


# --------------------------------------------------------------------------- atoms


def _type_name(kind) -> str:
    return "object" if kind is None else str(kind.name).lower()


def _argument_type(node) -> str | None:
    if node.is_parameter_exp():
        return _type_name(node.parameter().type)
    if node.is_variable_exp():
        return _type_name(node.variable().type)
    if node.is_object_exp():
        return _type_name(node.object().type)
    return None


def _wrong_arguments(node, compilation: EitherCompilation) -> Iterable[tuple[str, int, str]]:
    """(predicate, position, type) of every argument outside its declared alternatives."""
    stack = [node]
    while stack:
        current = stack.pop()
        if current.is_fluent_exp():
            name = str(current.fluent().name).lower()
            for position, argument in enumerate(current.args):
                allowed = compilation.widened.get((name, position))
                kind = _argument_type(argument)
                if allowed is not None and kind is not None and not any(
                        compilation.types.is_subtype(kind, a) for a in allowed):
                    yield name, position, kind
        stack.extend(current.args)


def check_atoms(problem, compilation: EitherCompilation, domain: Path, task: Path) -> None:
    """Refuse what the ``either`` declarations forbid and their common ancestor would allow."""
    if not compilation.widened:
        return

    def refuse(found: tuple[str, int, str], where: str, source: Path) -> None:
        name, position, kind = found
        allowed = " or ".join(compilation.widened[name, position])
        raise GstlError(f"PDDL type error: {where} gives {name} argument {position + 1} "
                        f"a {kind}, declared (either {allowed.replace(' or ', ' ')})",
                        file=source)

    for action in problem.actions:
        nodes = list(action.preconditions)
        for effect in action.effects:
            nodes += [effect.fluent, effect.value, effect.condition]
        for node in nodes:
            for found in _wrong_arguments(node, compilation):
                refuse(found, f"action {action.name}", domain)
    for fluent, value in problem.explicit_initial_values.items():
        if value.is_bool_constant() and value.bool_constant_value():
            for found in _wrong_arguments(fluent, compilation):
                refuse(found, f"initial atom {fluent}", task)
    for goal in problem.goals:
        for found in _wrong_arguments(goal, compilation):
            refuse(found, "the goal", task)
