"""Ground a STRIPS PDDL task (with conditional effects) into the fact schema of ``asp/README.md``.

Parsing is unified-planning's (``PDDLReader``), so typing, constants, equality and negative
preconditions come from a maintained library, not from a parser written here; the one thing its
reader lacks, ``(either …)`` types, is compiled away exactly first (:mod:`.either`). Grounding is
relaxed reachability as one clingo program (:mod:`.grounder`): the actions Fast Downward's
reachability grounder keeps, without unified-planning's cost per ground action (transport
task10, 8334 actions: 106 s through unified-planning, 21 s here on a loaded machine, most of it
building the theory). ``grounder="unified-planning"`` (``--grounder``) grounds with
unified-planning's (Fast Downward's) grounder instead; the tests hold the two equal.

Each ground atom becomes one term, each ground action one action, with clingo-safe names:
``(on a b)`` → ``on_a_b``, ``(stack a b)`` → ``stack_a_b``. Extra facts ``pddl_atom(T, "(on a b)")``
and ``pddl_action(A, "(stack a b)")`` keep the way back to PDDL.

Negative preconditions (and negative goals) are compiled away: an atom p used negatively gets a
complement term ``not_p`` (``pddl_atom(not_p, "(not (p))")``) that holds initially iff p does not,
and every action that adds p deletes ``not_p`` and vice versa.

Conditional effects (``when``, with a conjunction of literals as condition) become ``add_if`` /
``del_if`` facts; a negative literal in a condition reads the complement term, and the complement
of an atom a conditional effect changes changes with it under the same condition. ``forall`` in
an effect is expanded over the task's objects by unified-planning's quantifier remover before
grounding (exact: the objects are finite). An action that may add and delete one atom that has a
complement, under conditions that can hold together, is refused: "adding wins" would leave both
the atom and its complement true. Action costs (``:action-costs``, ``(:metric minimize
(total-cost))``) are read when every action costs the same positive amount: a plan with the
fewest actions is then a cheapest one, which is what gstl finds; other costs are refused.
Anything else (numeric fluents, durative actions, disjunctive or quantified conditions, derived
predicates) is refused naming the feature and the file. Comment lines ``; gstl: FACT.``
(written by :mod:`gstl.pddl.exporter`) carry the schema facts PDDL has no word for (agents, hand
terms, durations, GSTL texts, the deadline), so an exported theory comes back whole.
"""

from __future__ import annotations

import os
import re
import warnings
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path

import clingo

from gstl.errors import GstlError, NoPlan, atomic_output, output_set, read_user_text
from gstl.pddl.either import UnbalancedText, check_atoms, compile_either
from gstl.planning.structure import pddl_texts
from gstl.theory import (
    DomainTheory,
    Problem,
    problem_to_facts,
    theory_from_symbols,
    theory_to_facts,
)

#: Problem-kind features of unified-planning that a STRIPS task may have.
ALLOWED = frozenset({"ACTION_BASED", "FLAT_TYPING", "HIERARCHICAL_TYPING", "NEGATIVE_CONDITIONS",
                     "EQUALITIES", "PLAN_LENGTH", "CONDITIONAL_EFFECTS", "FORALL_EFFECTS"})

#: The words a user knows for unified-planning's feature names.
FEATURE_WORDS = {
    "CONDITIONAL_EFFECTS": "conditional effects (when)",
    "FORALL_EFFECTS": "universally quantified effects (forall in :effect)",
    "DISJUNCTIVE_CONDITIONS": "disjunctive conditions (or / imply)",
    "EXISTENTIAL_CONDITIONS": "existentially quantified conditions (exists)",
    "UNIVERSAL_CONDITIONS": "universally quantified conditions (forall)",
    "CONTINUOUS_TIME": "durative actions (:durative-action)",
    "DISCRETE_TIME": "durative actions (:durative-action)",
    "TIMED_EFFECTS": "timed initial literals",
    "TIMED_GOALS": "timed goals",
    "INCREASE_EFFECTS": "numeric fluents or action costs (increase)",
    "DECREASE_EFFECTS": "numeric fluents (decrease)",
    "REAL_FLUENTS": "numeric fluents (:functions)",
    "INT_FLUENTS": "numeric fluents (:functions)",
    "NUMERIC_FLUENTS": "numeric fluents (:functions)",
    "OBJECT_FLUENTS": "object fluents",
    "SIMPLE_NUMERIC_PLANNING": "numeric fluents (:functions)",
    "GENERAL_NUMERIC_PLANNING": "numeric fluents (:functions)",
    "ACTIONS_COST": "action costs (:metric)",
    "FINAL_VALUE": "a numeric :metric",
    "MAKESPAN": "a makespan :metric",
    "HIERARCHICAL": "hierarchical tasks (HDDL)",
    "TRAJECTORY_CONSTRAINTS": "trajectory constraints (:constraints)",
    "STATE_INVARIANTS": "state invariants (:constraints)",
    "FLUENTS_IN_BOOLEAN_ASSIGNMENTS": "effects assigning a fluent's value",
}

#: Constructs unified-planning cannot even parse; found in the comment-free text first, so the
#: message names the feature rather than a parse position.
_UNPARSED = [
    (re.compile(r"\(\s*:derived\b", re.I), "derived predicates (:derived)"),
    (re.compile(r"\(\s*:constraints\b", re.I), "trajectory constraints (:constraints)"),
    (re.compile(r"\(\s*preference\b", re.I), "preferences"),
    (re.compile(r"\(\s*:durative-action\b", re.I), "durative actions (:durative-action)"),
]

_ANNOTATION = re.compile(r"^\s*;+\s*gstl:\s*(?P<fact>.*?)\s*\.?\s*$")
_ANNOTATED = {"term": 1, "gstl": 2, "agent": 2, "hand_term": 2, "duration": 3, "support": 2,
              "formula": 2, "deadline": 1}


@dataclass(frozen=True)
class GroundTask:
    """A grounded PDDL task in the fact schema, with the way back to PDDL."""

    theory: DomainTheory
    problem: Problem
    atoms: Mapping[str, str]  # term → "(on a b)" (complements: "(not (on a b))")
    actions: Mapping[str, str]  # action → "(stack a b)"
    grounder: str
    #: the cost every action has (a plan costs it times its length), or None: no action costs
    action_cost: int | float | None = None


def _quiet_environment() -> None:
    try:
        import unified_planning.shortcuts as up
    except ImportError:
        raise GstlError("needs gstl[pddl]: pip install 'gstl[pddl]' (unified_planning is "
                        "missing)") from None  # the words of gstl.cli for a missing extra

    up.get_environment().credits_stream = None


def _strip_comments(text: str) -> str:
    return "\n".join(line.split(";", 1)[0] for line in text.splitlines())


#: a control character PDDL has no token for (whitespace aside); unified-planning's parser
#: meets one with an AttributeError that would read as a syntax error about 'value'
_CONTROL = re.compile(r"[\x00-\x08\x0b\x0e-\x1f\x7f]")


def _read_text(path: Path) -> str:
    text = read_user_text(path, "PDDL file")
    stray = _CONTROL.search(text)
    if stray:
        start = text.rfind("\n", 0, stray.start()) + 1
        raise GstlError(f"control character U+{ord(stray.group()):04X} is not PDDL (names, "
                        "parentheses and whitespace only)", file=path,
                        line=text.count("\n", 0, stray.start()) + 1,
                        column=stray.start() - start + 1)
    return text


_POSITION = re.compile(r"line:?\s*(?P<line>\d+),\s*col:?\s*(?P<col>\d+)")


def _syntax_error(error: Exception, path: Path) -> GstlError:
    """unified-planning reports pyparsing positions or 'line: N, col C' in the message."""
    line = getattr(error, "lineno", None)
    column = getattr(error, "col", None)
    message = str(error).strip().splitlines()[0] if str(error).strip() else type(error).__name__
    if isinstance(error, KeyError) and error.args:  # unified-planning: an undeclared name
        message = f"{error.args[0]!r} is not declared (no such type, predicate or object)"
    if line is None:
        match = _POSITION.search(str(error))
        if match:
            line, column = int(match["line"]), int(match["col"])
    message = re.sub(r"\s*\(at char \d+\), \(line:\d+, col:\d+\)", "", message)
    message = re.sub(r"[.,]?\s*(Error )?from line:.*$", "", message, flags=re.I)
    return GstlError(f"PDDL syntax error: {message}", file=path, line=line, column=column)


def _parse(domain_text: str, task_text: str | None):
    _quiet_environment()
    from unified_planning.io import PDDLReader

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return PDDLReader().parse_problem_string(domain_text, task_text)


def _parse_or_explain(domain_text: str, task_text: str, domain: Path, task: Path):
    try:
        return _parse(domain_text, task_text)
    except Exception as error:  # pyparsing, SyntaxError, UPException: all bad input here
        try:  # which file is wrong? the domain alone tells
            _parse(domain_text, None)
        except Exception as domain_error:
            raise _syntax_error(domain_error, domain) from None
        raise _syntax_error(error, task) from None


def read_task(domain: str | os.PathLike[str], task: str | os.PathLike[str], *,
              with_cost: bool = False):
    """Parse with unified-planning, ``either`` types compiled away first (:mod:`.either`),
    the metric dropped when every action costs the same (:func:`uniform_cost`); refuse what
    is not STRIPS.
    Returns (``up.model.Problem``, the ``EitherCompilation``), and the uniform cost (or None)
    as a third item when ``with_cost``."""
    _quiet_environment()
    domain, task = Path(domain), Path(task)
    texts = {}
    for path in (domain, task):
        texts[path] = _read_text(path)
        code = _strip_comments(texts[path])
        for pattern, feature in _UNPARSED:
            match = pattern.search(code)
            if match:
                line = code.count("\n", 0, match.start()) + 1
                raise GstlError(f"PDDL feature outside STRIPS: {feature}", file=path, line=line)
    try:
        compiled = compile_either(texts[domain], texts[task], domain, task)
    except UnbalancedText:  # unified-planning's message places the fault better, if it fails
        _parse_or_explain(texts[domain], texts[task], domain, task)
        raise
    problem = _parse_or_explain(compiled.domain_text, compiled.task_text, domain, task)
    cost = uniform_cost(problem, compiled, domain)
    if cost is not None:
        problem = problem.clone()
        problem.clear_quality_metrics()
    refuse_non_strips(problem, domain)
    check_atoms(problem, compiled, domain, task)
    return (problem, compiled, cost) if with_cost else (problem, compiled)


def uniform_cost(problem, compiled=None, source: str | os.PathLike[str] | None = None):
    """The one cost every action has under ``(:metric minimize (total-cost))``, or None when
    the task has no action costs. Raises a GstlError when costs differ, are not positive, or
    depend on the state: gstl plans for the fewest actions, which is the cheapest plan exactly
    when every action costs the same positive amount."""
    from unified_planning.model.metrics import MinimizeActionCosts

    metrics = list(problem.quality_metrics)
    if len(metrics) != 1 or not isinstance(metrics[0], MinimizeActionCosts):
        return None  # no metric, or one refuse_non_strips names
    metric = metrics[0]
    costs: dict[str, object] = {}
    for action in problem.actions:
        name = compiled.original(action.name) if compiled is not None else action.name
        cost = metric.get_action_cost(action)
        if cost is None or not (cost.is_int_constant() or cost.is_real_constant()):
            raise GstlError(f"the cost of {name} depends on the state ({cost}): not supported "
                            "(gstl plans for the fewest actions)", file=source)
        costs.setdefault(name, cost.constant_value())
    values = sorted(set(costs.values()))
    if len(values) > 1 or (values and values[0] <= 0):
        shown = ", ".join(f"{n} costs {c}" for n, c in sorted(costs.items())[:4])
        raise GstlError("action costs differ or are not positive (" + shown
                        + ("" if len(costs) <= 4 else ", …") + "): gstl plans for the fewest "
                        "actions, the cheapest plan only when every action costs the same "
                        "positive amount", file=source)
    return values[0] if values else None


def read_pddl(domain: str | os.PathLike[str], task: str | os.PathLike[str]):
    """Parse with unified-planning; refuse what is not STRIPS. Returns a ``up.model.Problem``."""
    return read_task(domain, task)[0]


def remove_quantifiers(problem):
    """``forall`` effects expanded over the objects (unified-planning's quantifier remover);
    returns (problem, map back to the original action instances or None)."""
    if "FORALL_EFFECTS" not in problem.kind.features:
        return problem, None
    from unified_planning.engines import CompilationKind
    from unified_planning.shortcuts import Compiler

    kind = CompilationKind.QUANTIFIERS_REMOVING
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with Compiler(problem_kind=problem.kind, compilation_kind=kind) as remover:
            result = remover.compile(problem, kind)
    return result.problem, result.map_back_action_instance


def refuse_non_strips(problem, source: str | os.PathLike[str] | None = None) -> None:
    """Raise a GstlError naming the first feature of ``problem`` outside (typed) STRIPS."""
    extra = sorted(set(problem.kind.features) - ALLOWED)
    if extra:
        words = sorted({FEATURE_WORDS.get(f, f.lower().replace("_", " ")) for f in extra})
        raise GstlError(f"PDDL feature outside STRIPS: {', '.join(words)}", file=source)


def ground(problem):
    """Ground with the best grounder unified-planning offers; returns (result, grounder name)."""
    from unified_planning.engines import CompilationKind
    from unified_planning.shortcuts import Compiler

    _quiet_environment()
    last: Exception | None = None
    for name in ("fast-downward-reachability-grounder", "up_grounder"):
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                with Compiler(name=name) as grounder:
                    return grounder.compile(problem, CompilationKind.GROUNDING), grounder.name
        except Exception as error:  # engine not installed or not applicable: try the next one
            last = error
    raise GstlError(f"cannot ground the PDDL task: {last}")


# --------------------------------------------------------------------------- naming


_UNSAFE = re.compile(r"[^a-z0-9]+")


class Names:
    """Clingo-safe, unique, readable constants for PDDL ground atoms and actions."""

    def __init__(self) -> None:
        self.used: set[str] = set()

    def fresh(self, parts: Iterable[str]) -> str:
        words = [_UNSAFE.sub("_", p.lower()).strip("_") or "x" for p in parts]
        base = "_".join(words)
        if not base[0].isalpha():
            base = "p_" + base
        name, n = base, 1
        while name in self.used or name == "not":
            n += 1
            name = f"{base}_{n}"
        self.used.add(name)
        return name


def pddl_text(name: str, args: Iterable[str]) -> str:
    return "(" + " ".join([name, *args]) + ")"


def _atom(node) -> tuple[str, tuple[str, ...]]:
    return node.fluent().name, tuple(str(a.object().name) for a in node.args)


def _literals(node, source) -> Iterable[tuple[bool, tuple[str, tuple[str, ...]]]]:
    """Flatten a grounded condition into (positive?, atom) pairs."""
    if node.is_and():
        for arg in node.args:
            yield from _literals(arg, source)
    elif node.is_bool_constant():
        if not node.bool_constant_value():
            raise NoPlan("the goal or a precondition is false in every state (after grounding)")
    elif node.is_fluent_exp():
        yield True, _atom(node)
    elif node.is_not() and node.arg(0).is_fluent_exp():
        yield False, _atom(node.arg(0))
    else:
        raise GstlError(f"PDDL feature outside STRIPS: condition {node}", file=source)


# --------------------------------------------------------------------------- import


def _refuse_clash(text: str, add: set, delete: set, conditional: set, negated: set,
                  source: Path) -> None:
    """An atom with a complement that the action may both add and delete, under conditions that
    can hold together: adding wins for the atom, and would win for its complement as well."""
    adds = [(frozenset(), frozenset(), a) for a in add]
    dels = [(frozenset(), frozenset(), a) for a in delete]
    for c_pos, c_neg, atom, positive in conditional:
        (adds if positive else dels).append((c_pos, c_neg, atom))
    for a_pos, a_neg, atom in adds:
        for d_pos, d_neg, other in dels:
            if atom == other and atom in negated and not ((a_pos | d_pos) & (a_neg | d_neg)):
                raise GstlError(f"{text} may both add and delete {pddl_text(atom[0], atom[1])}, "
                                "which is also used negated: not supported (make the "
                                "conditions exclusive)", file=source)



def _annotations(paths: Iterable[Path]) -> list[clingo.Symbol]:
    """The ``; gstl: FACT.`` comment lines, parsed by clingo, schema facts only."""
    facts = []
    for path in paths:
        for number, line in enumerate(_read_text(path).splitlines(), start=1):
            match = _ANNOTATION.match(line)
            if not match:
                continue
            try:
                symbol = clingo.parse_term(match["fact"])
            except RuntimeError:
                symbol = None
            if (symbol is None or symbol.type != clingo.SymbolType.Function
                    or _ANNOTATED.get(symbol.name) != len(symbol.arguments)):
                raise GstlError(f"bad gstl annotation {match['fact']!r}: expected one of "
                                + ", ".join(f"{k}/{v}" for k, v in _ANNOTATED.items()),
                                file=path, line=number)
            facts.append(symbol)
    return facts


def _reference_ground(lifted, unquantify, compiled, domain: Path, task: Path):
    """Ground with unified-planning's grounder (Fast Downward's, if installed): the reference
    the clingo grounder is tested against. Returns what :func:`_clingo_ground` returns."""
    from unified_planning.plans import ActionInstance

    result, grounder = ground(lifted)
    grounded = result.problem
    ground_actions = []  # (ground name parts, pddl text, pre+, pre-, add, del, conditional)
    for action in grounded.actions:
        original = result.map_back_action_instance(ActionInstance(action))
        if unquantify is not None:
            original = unquantify(original)
        args = tuple(str(p.object().name) for p in original.actual_parameters)
        name = compiled.original(original.action.name)
        text = pddl_text(name, args)
        pos, neg, add, delete = set(), set(), set(), set()
        conditional: set[tuple[frozenset, frozenset, tuple, bool]] = set()  # (c+, c-, atom, add?)
        for condition in action.preconditions:
            for positive, atom in _literals(condition, domain):
                (pos if positive else neg).add(atom)
        for effect in action.effects:
            if not effect.value.is_bool_constant() or not effect.fluent.is_fluent_exp():
                raise GstlError(f"PDDL feature outside STRIPS: computed effect in {text}",
                                file=domain)
            positive = effect.value.bool_constant_value()
            if effect.is_conditional() and not (effect.condition.is_bool_constant()
                                                and effect.condition.bool_constant_value()):
                if effect.condition.is_bool_constant():
                    continue  # its condition is false in every state: it never fires
                c_pos, c_neg = set(), set()
                for literal, atom in _literals(effect.condition, domain):
                    (c_pos if literal else c_neg).add(atom)
                if not c_pos & c_neg:  # else it can never fire
                    conditional.add((frozenset(c_pos), frozenset(c_neg), _atom(effect.fluent),
                                     positive))
                continue
            (add if positive else delete).add(_atom(effect.fluent))
        delete -= add  # PDDL applies deletes before adds
        if add or delete or conditional:
            ground_actions.append(((name, *args), text, pos, neg, add, delete,
                                   conditional))
    goal_pos, goal_neg = set(), set()
    for goal in grounded.goals:
        for positive, atom in _literals(goal, task):
            (goal_pos if positive else goal_neg).add(atom)
    true_init = {_atom(f) for f, v in grounded.initial_values.items()
                 if f.is_fluent_exp() and v.is_bool_constant() and v.bool_constant_value()}

    return ground_actions, goal_pos, goal_neg, true_init, grounder


def _clingo_ground(lifted, compiled, domain: Path, task: Path):
    """Ground by relaxed reachability in clingo (:mod:`.grounder`)."""
    from gstl.pddl.grounder import ground_task

    try:
        grounded = ground_task(lifted)
    except GstlError as error:
        raise GstlError(error.message, file=domain) from None
    ground_actions = []
    for action in grounded.actions:
        name = compiled.original(action.name)
        text = pddl_text(name, action.args)
        conditional = {c for c in action.conditional if not c[0] & c[1]}  # else never fires
        delete = set(action.delete) - action.add  # PDDL applies deletes before adds
        if action.add or delete or conditional:
            ground_actions.append(((name, *action.args), text, set(action.pre),
                                   set(action.pre_not), set(action.add), delete, conditional))
    return (ground_actions, set(grounded.goal), set(grounded.goal_not), set(grounded.init),
            "gstl clingo reachability grounder")


#: The grounders :func:`import_pddl` knows: clingo's (default) and unified-planning's.
GROUNDERS = ("clingo", "unified-planning")


def import_pddl(domain: str | os.PathLike[str], task: str | os.PathLike[str],
                grounder: str = "clingo") -> GroundTask:
    """Parse, check and ground a STRIPS task; return it in the fact schema. ``grounder``
    "unified-planning" grounds with its (Fast Downward's) grounder instead: slower, the same
    actions, kept as the reference."""
    if grounder not in GROUNDERS:
        raise GstlError(f"unknown grounder {grounder!r}: expected one of {', '.join(GROUNDERS)}")
    domain, task = Path(domain), Path(task)
    parsed, compiled, cost = read_task(domain, task, with_cost=True)
    lifted, unquantify = remove_quantifiers(parsed)
    if grounder == "clingo":
        ground_actions, goal_pos, goal_neg, true_init, grounder = _clingo_ground(
            lifted, compiled, domain, task)
    else:
        ground_actions, goal_pos, goal_neg, true_init, grounder = _reference_ground(
            lifted, unquantify, compiled, domain, task)

    used = set(goal_pos) | goal_neg
    negated = set(goal_neg)
    for _, _, pos, neg, add, delete, conditional in ground_actions:
        used |= pos | neg | add | delete
        negated |= neg
        for c_pos, c_neg, atom, _ in conditional:
            used |= c_pos | c_neg | {atom}
            negated |= c_neg
    for _, text, _, _, add, delete, conditional in ground_actions:
        _refuse_clash(text, add, delete, conditional, negated, domain)

    names = Names()
    term_of = {atom: names.fresh([atom[0], *atom[1]]) for atom in sorted(used)}
    complement = {atom: names.fresh(["not", term_of[atom]]) for atom in sorted(negated)}
    atoms = {term_of[a]: pddl_text(a[0], a[1]) for a in sorted(used)}
    atoms.update({complement[a]: f"(not {pddl_text(a[0], a[1])})" for a in sorted(negated)})

    symbols: list[clingo.Symbol] = []

    def fact(name: str, *args: str | clingo.Symbol) -> None:
        symbols.append(clingo.Function(name, [
            a if isinstance(a, clingo.Symbol) else clingo.Function(a) for a in args]))

    for term, text in atoms.items():
        fact("term", term)
        fact("pddl_atom", term, clingo.String(text))
    actions: dict[str, str] = {}
    for parts, text, pos, neg, add, delete, conditional in sorted(ground_actions,
                                                                 key=lambda g: g[1]):
        name = names.fresh(parts)
        actions[name] = text
        fact("action", name)
        fact("pddl_action", name, clingo.String(text))
        for atom in sorted(pos):
            fact("pre", name, term_of[atom])
        for atom in sorted(neg):
            fact("pre", name, complement[atom])
        for atom in sorted(add):
            fact("add", name, term_of[atom])
            if atom in complement:
                fact("del", name, complement[atom])
        for atom in sorted(delete):
            fact("del", name, term_of[atom])
            if atom in complement:
                fact("add", name, complement[atom])
        for c_pos, c_neg, atom, positive in sorted(conditional, key=str):
            names_ = sorted([term_of[a] for a in c_pos] + [complement[a] for a in c_neg])
            condition = (clingo.Function(names_[0]) if len(names_) == 1 else
                         clingo.Tuple_([clingo.Function(n) for n in names_]))
            fact("add_if" if positive else "del_if", name, term_of[atom], condition)
            if atom in complement:
                fact("del_if" if positive else "add_if", name, complement[atom], condition)
    for atom in sorted(used & true_init):
        fact("init", term_of[atom])
    for atom in sorted(negated - true_init):
        fact("init", complement[atom])
    for atom in sorted(goal_pos):
        fact("goal", term_of[atom])
    for atom in sorted(goal_neg):
        fact("goal", complement[atom])

    for symbol in _annotations([domain, task]):
        # Terms that only annotations mention (hand terms) must still be declared.
        if symbol.name == "hand_term" or symbol.name == "gstl":
            term = symbol.arguments[-1 if symbol.name == "hand_term" else 0]
            if str(term) not in atoms:
                symbols.append(clingo.Function("term", [term]))
        if symbol.name == "term" and str(symbol.arguments[0]) in atoms:
            continue
        if (symbol.name in ("agent", "hand_term", "duration", "support", "formula")
                and str(symbol.arguments[0]) not in actions):
            continue  # the grounder pruned the action (unreachable or without effects)
        symbols.append(symbol)

    theory, problem = theory_from_symbols(symbols, source=f"{domain}, {task}")
    return GroundTask(theory, problem, atoms, actions, grounder, cost)


def header(domain: str | os.PathLike[str], task: str | os.PathLike[str], grounded: GroundTask,
           ) -> str:
    return (f"Grounded from {domain} and {task} by gstl import-pddl ({grounded.grounder}).\n"
            f"{len(grounded.theory.terms)} terms, {len(grounded.theory.actions)} actions; "
            'pddl_atom/2 and pddl_action/2 give each name\'s PDDL text.')


def write_facts(grounded: GroundTask, path: str | os.PathLike[str],
                problem_path: str | os.PathLike[str] | None = None, *, note: str | None = None,
                source: tuple[str | os.PathLike[str], str | os.PathLike[str]] | None = None,
                ) -> None:
    """Write the theory (and the problem, into the same file unless ``problem_path``);
    ``source`` (domain, task) becomes a ``pddl_source/2`` fact, so every plan of the task is
    also checked by unified-planning's validator on the original PDDL."""
    theory = grounded.theory
    if source is not None:
        import json
        from dataclasses import replace

        domain, task = (json.dumps(str(Path(f).resolve()), ensure_ascii=False) for f in source)
        fact = f"pddl_source({domain}, {task})."
        theory = replace(theory, extra=tuple(theory.extra) + (fact,))
    theory_text = theory_to_facts(theory, note)
    problem_text = problem_to_facts(grounded.problem)
    if problem_path is None:
        with atomic_output(path) as handle:
            handle.write(theory_text + "\n% problem\n" + problem_text)
        return
    with output_set() as outputs:  # both files or neither
        with outputs.open(problem_path) as handle:
            handle.write(problem_text)
        with outputs.open(path) as handle:
            handle.write(theory_text)


def pddl_actions(theory: DomainTheory) -> dict[str, str]:
    """Read the ``pddl_action/2`` facts back from a loaded theory (action → PDDL text)."""
    return pddl_texts(theory.extra, "pddl_action")
