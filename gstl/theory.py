"""The domain theory and the planning problem as ASP facts (the schema of ``asp/README.md``).

Mined and hand-written theories share one schema, modelled on plasp's::

    term(s1).  gstl(s1, "C_E^2 (cup & N_E^back plate)").
    action(a1).  agent(a1, hand).  hand_term(a1, a1p).
    pre(a1, s1).  add(a1, s1star).  del(a1, s1).
    duration(a1, 5, 5).   support(a1, 3).   formula(a1, "...").
    init(s1).  goal(s1star).  deadline(40).

Reading goes through clingo itself, so a syntax error comes back with clingo's file and line.
Files are data: ``#script`` and ``#include`` outside the file's folder are refused unless trusted.
"""

from __future__ import annotations

import os
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from fractions import Fraction
from pathlib import Path

import clingo

from gstl.errors import GstlError, atomic_output

Number = int | Fraction


@dataclass(frozen=True)
class ConditionalEffect:
    """``term`` is added (or deleted) by the action when every term of ``condition`` held just
    before it started: ``add_if(A, T, C)`` / ``del_if(A, T, C)``, C a term or a tuple of terms."""

    term: str
    condition: frozenset[str]
    positive: bool = True  # add (True) or delete (False)


@dataclass(frozen=True)
class Action:
    name: str
    pre: frozenset[str]
    add: frozenset[str]
    delete: frozenset[str]
    agent: str | None = None
    hand_term: str | None = None
    duration: tuple[Number, Number] | None = None  # (min, max) in the domain's time unit
    support: int | None = None
    formula: str | None = None
    conditional: frozenset[ConditionalEffect] = frozenset()
    #: Mined theories: the learned bounds of the two overlap windows of the formula, the
    #: precondition with the hand term (α1, β1) and the hand term with the effect (α2, β2), and
    #: of the hand term's own length, in the domain's time unit. None where not stated: the
    #: verifier then reads ``duration`` as both overlaps (the paper's timing model).
    overlap_pre: tuple[Number, Number] | None = None
    overlap_effect: tuple[Number, Number] | None = None
    hand_duration: tuple[Number, Number] | None = None
    #: The type of agent that performs the action (``hand``) when ``agent`` names an instance.
    agent_type: str | None = None

    def effects_in(self, state: frozenset[str]) -> tuple[frozenset[str], frozenset[str]]:
        """What the action adds and really removes when it starts in ``state`` (its
        unconditional effects plus the conditional ones whose condition holds there); adding
        wins over deleting, as in ``(state - deletes) | adds``."""
        adds = set(self.add)
        dels = set(self.delete)
        for effect in self.conditional:
            if effect.condition <= state:
                (adds if effect.positive else dels).add(effect.term)
        return frozenset(adds), frozenset(dels - adds)

    @property
    def may_add(self) -> frozenset[str]:
        """Every term some execution of the action adds."""
        return self.add | {e.term for e in self.conditional if e.positive}

    @property
    def may_delete(self) -> frozenset[str]:
        """Every term some execution of the action may remove (over-approximation for mutexes)."""
        return (self.delete | {e.term for e in self.conditional if not e.positive}) - self.add


@dataclass(frozen=True)
class DomainTheory:
    terms: Mapping[str, str | None]  # term name → its GSTL text (None when not given)
    actions: Mapping[str, Action]
    source: str | None = None
    #: Facts outside the schema, kept verbatim so a round trip loses nothing.
    extra: tuple[str, ...] = ()

    @property
    def agents(self) -> frozenset[str]:
        return frozenset(a.agent for a in self.actions.values() if a.agent is not None)


@dataclass(frozen=True)
class Problem:
    init: frozenset[str]
    goal: frozenset[str]
    deadline: Number | None = None
    source: str | None = None
    durations: Mapping[str, tuple[Number, Number]] = field(default_factory=dict)


_SCRIPT = re.compile(r"#script\b")
_INCLUDE = re.compile(r'#include\s*"([^"]*)"\s*\.')


def check_safe(path: Path, text: str, trust: bool) -> None:
    """Domain and problem files are data: no embedded scripts, no includes outside the folder."""
    if trust:
        return
    for number, line in enumerate(text.splitlines(), start=1):
        code = line.split("%", 1)[0]
        if _SCRIPT.search(code):
            raise GstlError("#script in a fact file is refused (pass --trust to allow it)",
                            file=path, line=number)
        for target in _INCLUDE.findall(code):
            resolved = (path.parent / target).resolve()
            if path.parent.resolve() not in resolved.parents:
                raise GstlError(
                    f'#include "{target}" reaches outside {path.parent} '
                    "(pass --trust to allow it)", file=path, line=number)


_CLINGO_POS = re.compile(r"^(?P<file>[^:]+):(?P<line>\d+):(?P<col>\d+)(-\d+(:\d+)?)?: (?P<msg>.*)$")


def clingo_error(messages: list[str], fallback: str) -> GstlError:
    """Turn clingo's logged messages into one GstlError naming file and line."""
    for text in messages:
        first = text.strip().splitlines()[0] if text.strip() else ""
        match = _CLINGO_POS.match(first)
        if match:
            msg = match["msg"].replace("error: ", "").strip()
            return GstlError(msg, file=match["file"], line=int(match["line"]),
                             column=int(match["col"]))
    detail = messages[0].strip().splitlines()[0] if messages else fallback
    return GstlError(detail)


def load_facts(paths: Iterable[str | os.PathLike[str]], *,
               trust: bool = False) -> list[clingo.Symbol]:
    """Ground the files with clingo and return every atom of the (unique) answer."""
    messages: list[str] = []

    def logger(_code: clingo.MessageCode, message: str) -> None:
        messages.append(message)

    ctl = clingo.Control(["--warn=none"], logger=logger)
    for raw in paths:
        path = Path(raw)
        try:
            text = path.read_text()
        except OSError as error:
            raise GstlError(f"cannot read fact file ({error.strerror})", file=path) from None
        check_safe(path, text, trust)
        if not trust:
            _check_facts_only(path)
        try:
            ctl.load(str(path))
        except RuntimeError as error:
            raise clingo_error([*messages, str(error)], f"{path}: cannot parse") from None
    try:
        ctl.ground([("base", [])])
    except RuntimeError as error:
        raise clingo_error([*messages, str(error)], "grounding failed") from None
    return [sa.symbol for sa in ctl.symbolic_atoms if sa.is_fact]


def _check_facts_only(path: Path) -> None:
    """Fact files hold facts: a rule, constraint or choice would make planning depend on data."""
    from clingo import ast

    problems: list[tuple[int, str]] = []

    def visit(statement: ast.AST) -> None:
        kind = statement.ast_type
        if kind in (ast.ASTType.Program, ast.ASTType.Comment, ast.ASTType.Definition):
            return
        if (kind == ast.ASTType.Rule and not statement.body
                and statement.head.ast_type == ast.ASTType.Literal
                and statement.head.sign == ast.Sign.NoSign):
            return
        problems.append((statement.location.begin.line, str(statement).split("\n")[0]))

    try:
        ast.parse_files([str(path)], visit, logger=lambda *_: None)
    except RuntimeError:
        return  # syntax errors are reported by the grounding pass with clingo's message
    if problems:
        line, text = problems[0]
        raise GstlError(f"fact files hold facts only; found {text!r} (move rules to an "
                        "encoding and pass it with --encoding)", file=path, line=line)


def _name(sym: clingo.Symbol) -> str:
    return str(sym) if sym.type != clingo.SymbolType.String else sym.string


def _number(sym: clingo.Symbol, what: str, source: str | None) -> Number:
    if sym.type == clingo.SymbolType.Number:
        return sym.number
    if sym.type == clingo.SymbolType.String:
        try:
            value = Fraction(sym.string)
        except ValueError:
            pass
        else:
            return int(value) if value.denominator == 1 else value
    raise GstlError(f"{what} must be a number, found {sym}", file=source)


def _check_duration(name: str, lo: Number, hi: Number, source: str | None) -> None:
    if lo < 0 or hi < 0:
        raise GstlError(f"duration of {name} must not be negative, found ({lo}, {hi})",
                        file=source)
    if hi < lo:
        raise GstlError(f"duration of {name}: min {lo} is above max {hi}", file=source)


_DOMAIN = {"term": 1, "gstl": 2, "action": 1, "agent": 2, "hand_term": 2, "pre": 2, "add": 2,
           "del": 2, "add_if": 3, "del_if": 3, "duration": 3, "support": 2, "formula": 2,
           "overlap": 4, "hand_duration": 3, "agent_type": 2}
_PROBLEM = {"init": 1, "goal": 1, "deadline": 1}


def theory_from_symbols(atoms: Iterable[clingo.Symbol], source: str | None = None,
                        ) -> tuple[DomainTheory, Problem]:
    """Split atoms into the domain theory and the problem; validate references."""
    terms: dict[str, str | None] = {}
    acts: dict[str, dict] = {}
    init: set[str] = set()
    goal: set[str] = set()
    deadline: Number | None = None
    extra: list[str] = []
    pending: list[tuple[str, list[clingo.Symbol]]] = []
    for atom in atoms:
        sig = (atom.name, len(atom.arguments))
        if sig in _DOMAIN.items() or sig in _PROBLEM.items():
            pending.append((atom.name, list(atom.arguments)))
        else:
            extra.append(f"{atom}.")
    order = ["term", "action"]
    pending.sort(key=lambda item: (order.index(item[0]) if item[0] in order else 2, str(item[1])))

    def act(name: str, what: str) -> dict:
        if name not in acts:
            raise GstlError(f"{what} mentions undeclared action {name} (add action({name}).)",
                            file=source)
        return acts[name]

    def known(term: str, what: str) -> str:
        if term not in terms:
            raise GstlError(f"{what} mentions undeclared term {term} (add term({term}).)",
                            file=source)
        return term

    for pred, args in pending:
        names = [_name(a) for a in args]
        if pred == "term":
            terms.setdefault(names[0], None)
        elif pred == "action":
            acts.setdefault(names[0], {"pre": set(), "add": set(), "del": set(), "cond": set()})
        elif pred == "gstl":
            known(names[0], f"gstl({names[0]}, …)")
            terms[names[0]] = names[1]
        elif pred in ("pre", "add", "del"):
            act(names[0], f"{pred}({names[0]}, {names[1]})")[pred].add(
                known(names[1], f"{pred}({names[0]}, {names[1]})"))
        elif pred in ("add_if", "del_if"):
            what = f"{pred}({names[0]}, {names[1]}, {args[2]})"
            parts = args[2].arguments if (args[2].type == clingo.SymbolType.Function
                                          and args[2].name == "") else [args[2]]
            condition = frozenset(known(_name(c), what) for c in parts)
            act(names[0], what)["cond"].add(ConditionalEffect(
                known(names[1], what), condition, pred == "add_if"))
        elif pred == "agent":
            act(names[0], f"agent({names[0]}, …)")["agent"] = names[1]
        elif pred == "hand_term":
            act(names[0], f"hand_term({names[0]}, …)")["hand_term"] = known(
                names[1], f"hand_term({names[0]}, {names[1]})")
        elif pred == "duration":
            lo = _number(args[1], f"duration of {names[0]}", source)
            hi = _number(args[2], f"duration of {names[0]}", source)
            _check_duration(names[0], lo, hi, source)
            act(names[0], f"duration({names[0]}, …)")["duration"] = (lo, hi)
        elif pred == "overlap":
            part = names[1]
            if part not in ("pre", "effect"):
                raise GstlError(f"overlap({names[0]}, {part}, …): the window is pre or effect",
                                file=source)
            lo = _number(args[2], f"overlap of {names[0]}", source)
            hi = _number(args[3], f"overlap of {names[0]}", source)
            _check_duration(names[0], lo, hi, source)
            act(names[0], f"overlap({names[0]}, …)")[f"overlap_{part}"] = (lo, hi)
        elif pred == "hand_duration":
            lo = _number(args[1], f"hand duration of {names[0]}", source)
            hi = _number(args[2], f"hand duration of {names[0]}", source)
            _check_duration(names[0], lo, hi, source)
            act(names[0], f"hand_duration({names[0]}, …)")["hand_duration"] = (lo, hi)
        elif pred == "agent_type":
            act(names[0], f"agent_type({names[0]}, …)")["agent_type"] = names[1]
        elif pred == "support":
            act(names[0], f"support({names[0]}, …)")["support"] = int(
                _number(args[1], f"support of {names[0]}", source))
        elif pred == "formula":
            act(names[0], f"formula({names[0]}, …)")["formula"] = names[1]
        elif pred == "init":
            init.add(known(names[0], f"init({names[0]})"))
        elif pred == "goal":
            goal.add(known(names[0], f"goal({names[0]})"))
        elif pred == "deadline":
            deadline = _number(args[0], "deadline", source)
            if deadline < 0:
                raise GstlError(f"deadline must not be negative, found {deadline}", file=source)
    actions: dict[str, Action] = {}
    for name, info in sorted(acts.items()):
        if not info["pre"] and not info["add"] and not info["del"] and not info["cond"]:
            raise GstlError(f"action {name} has no preconditions and no effects", file=source)
        actions[name] = Action(
            name=name, pre=frozenset(info["pre"]), add=frozenset(info["add"]),
            delete=frozenset(info["del"]), agent=info.get("agent"),
            hand_term=info.get("hand_term"), duration=info.get("duration"),
            support=info.get("support"), formula=info.get("formula"),
            conditional=frozenset(info["cond"]), overlap_pre=info.get("overlap_pre"),
            overlap_effect=info.get("overlap_effect"), hand_duration=info.get("hand_duration"),
            agent_type=info.get("agent_type"))
    theory = DomainTheory(dict(sorted(terms.items())), actions, source, tuple(sorted(extra)))
    problem = Problem(frozenset(init), frozenset(goal), deadline, source)
    return theory, problem


def load(domain: str | os.PathLike[str], problem: str | os.PathLike[str] | None = None, *,
         trust: bool = False, need_goal: bool = True) -> tuple[DomainTheory, Problem]:
    """Load a domain file and (optionally) a problem file."""
    paths = [domain] + ([problem] if problem is not None else [])
    source = ", ".join(str(p) for p in paths)
    theory, prob = theory_from_symbols(load_facts(paths, trust=trust), source)
    if need_goal and not prob.goal:
        raise GstlError("the problem has an empty goal (add goal(...) facts)",
                        file=problem if problem is not None else domain)
    return theory, prob


# --------------------------------------------------------------------------- writing


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _num_text(value: Number) -> str:
    return str(value) if isinstance(value, int) else _quote(str(float(value)))


def effect_key(effect: ConditionalEffect) -> tuple:
    return (effect.term, sorted(effect.condition), not effect.positive)


def condition_text(effect: ConditionalEffect) -> str:
    """The third argument of ``add_if``/``del_if``: one term, or a tuple for a conjunction."""
    names = sorted(effect.condition)
    return names[0] if len(names) == 1 else "(" + ", ".join(names) + ")"


def theory_to_facts(theory: DomainTheory, header: str | None = None) -> str:
    lines: list[str] = []
    if header:
        lines += [f"% {h}" for h in header.splitlines()]
        lines.append("")
    lines.append("% spatial terms")
    for name, text in theory.terms.items():
        lines.append(f"term({name}).")
        if text is not None:
            lines.append(f"gstl({name}, {_quote(text)}).")
    for action in theory.actions.values():
        lines += ["", f"% action {action.name}", f"action({action.name})."]
        if action.agent is not None:
            lines.append(f"agent({action.name}, {action.agent}).")
        if action.hand_term is not None:
            lines.append(f"hand_term({action.name}, {action.hand_term}).")
        lines += [f"pre({action.name}, {t})." for t in sorted(action.pre)]
        lines += [f"add({action.name}, {t})." for t in sorted(action.add)]
        lines += [f"del({action.name}, {t})." for t in sorted(action.delete)]
        for effect in sorted(action.conditional, key=effect_key):
            pred = "add_if" if effect.positive else "del_if"
            lines.append(f"{pred}({action.name}, {effect.term}, {condition_text(effect)}).")
        if action.duration is not None:
            lo, hi = action.duration
            lines.append(f"duration({action.name}, {_num_text(lo)}, {_num_text(hi)}).")
        for part, bounds in (("pre", action.overlap_pre), ("effect", action.overlap_effect)):
            if bounds is not None:
                lines.append(f"overlap({action.name}, {part}, {_num_text(bounds[0])}, "
                             f"{_num_text(bounds[1])}).")
        if action.hand_duration is not None:
            lo, hi = action.hand_duration
            lines.append(f"hand_duration({action.name}, {_num_text(lo)}, {_num_text(hi)}).")
        if action.agent_type is not None:
            lines.append(f"agent_type({action.name}, {action.agent_type}).")
        if action.support is not None:
            lines.append(f"support({action.name}, {action.support}).")
        if action.formula is not None:
            lines.append(f"formula({action.name}, {_quote(action.formula)}).")
    if theory.extra:
        lines += ["", "% other facts", *theory.extra]
    return "\n".join(lines) + "\n"


def problem_to_facts(problem: Problem, header: str | None = None) -> str:
    lines: list[str] = [f"% {h}" for h in (header or "").splitlines() if header]
    lines += [f"init({t})." for t in sorted(problem.init)]
    lines += [f"goal({t})." for t in sorted(problem.goal)]
    if problem.deadline is not None:
        lines.append(f"deadline({_num_text(problem.deadline)}).")
    return "\n".join(lines) + "\n"


def write_theory(theory: DomainTheory, path: str | os.PathLike[str],
                 header: str | None = None) -> None:
    with atomic_output(path) as handle:
        handle.write(theory_to_facts(theory, header))


def write_problem(problem: Problem, path: str | os.PathLike[str],
                  header: str | None = None) -> None:
    with atomic_output(path) as handle:
        handle.write(problem_to_facts(problem, header))


def load_durations(path: str | os.PathLike[str], *, trust: bool = False,
                   ) -> dict[str, tuple[Number, Number]]:
    """A durations file: ``duration(Action, Min, Max).`` or ``duration(Action, D).`` facts."""
    out: dict[str, tuple[Number, Number]] = {}
    for atom in load_facts([path], trust=trust):
        if atom.name != "duration" or len(atom.arguments) not in (2, 3):
            raise GstlError(f"a durations file holds duration(Action, Min, Max) facts only; "
                            f"found {atom}", file=path)
        name = _name(atom.arguments[0])
        lo = _number(atom.arguments[1], f"duration of {name}", str(path))
        hi = _number(atom.arguments[-1], f"duration of {name}", str(path))
        _check_duration(name, lo, hi, str(path))
        out[name] = (lo, hi)
    if not out:
        raise GstlError("no duration(A, Min, Max) facts found", file=path)
    return out


def with_durations(theory: DomainTheory,
                   durations: Mapping[str, tuple[Number, Number]]) -> DomainTheory:
    """Override action durations (e.g. from ``--durations``)."""
    unknown = sorted(set(durations) - set(theory.actions))
    if unknown:
        raise GstlError(f"durations for unknown action(s) {', '.join(unknown)}")
    actions = {n: replace(a, duration=durations.get(n, a.duration))
               for n, a in theory.actions.items()}
    return replace(theory, actions=actions)
