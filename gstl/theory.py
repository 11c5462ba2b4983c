"""The domain theory and the planning problem as ASP facts (the schema of ``asp/README.md``).

Mined and hand-written theories share one schema, modelled on plasp's::

    term(s1).  gstl(s1, "C_E^2 (cup & N_E^back plate)").
    action(a1).  agent(a1, hand).  hand_term(a1, a1p).
    pre(a1, s1).  add(a1, s1star).  del(a1, s1).
    duration(a1, 5, 5).   support(a1, 3).   formula(a1, "...").
    init(s1).  goal(s1star).  deadline(40).

This module is the one reader, validator and writer of the schema (``SCHEMA``). Files are data:
they are decoded as UTF-8, scanned (refused: every directive except a trusted ``#include`` of
the same folder, every ``@``, every integer literal beyond 32 bits), parsed with clingo's AST and
kept only where the whitelist allows (facts, and normal rules of a lifted domain, grounded to
their unique answer). Clingo wraps a long integer literal before the AST shows it, so literals
are checked twice: by the scanner, which reads strings, comments, names and numbers as clingo's
lexer does, and, in rules, by comparing each literal's symbol with the source text at its AST
location span (clingo's columns count bytes). A plain ground fact skips the walk of its
arguments: clingo's print of it must read back (``parse_term``) as a term that prints the same.
"""

from __future__ import annotations

import difflib
import functools
import os
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field, replace
from fractions import Fraction
from pathlib import Path

import clingo
from clingo import ast

from gstl.errors import GstlError, atomic_output, decode_user_bytes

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


# --------------------------------------------------------------------------- the schema


@dataclass(frozen=True)
class Predicate:
    """One predicate of the fact schema. ``key`` is how many leading arguments name the thing a
    singleton describes (``duration/3``: the action), None when the predicate may repeat."""

    name: str
    arity: int
    #: "domain", "problem", "durations" (durations files only) or "extra" (kept verbatim in
    #: ``DomainTheory.extra`` for the modules that read them)
    part: str
    key: int | None
    meaning: str

    @property
    def signature(self) -> str:
        return f"{self.name}/{self.arity}"


#: The one table of the schema (documented in ``asp/README.md``, in this order).
SCHEMA: tuple[Predicate, ...] = (
    Predicate("term", 1, "domain", None, "a spatial term"),
    Predicate("gstl", 2, "domain", 1, "a term's GSTL text"),
    Predicate("action", 1, "domain", None, "an action primitive"),
    Predicate("agent", 2, "domain", 1, "the agent an action occupies"),
    Predicate("hand_term", 2, "domain", 1, "the term that holds while the agent acts"),
    Predicate("pre", 2, "domain", None, "a precondition"),
    Predicate("add", 2, "domain", None, "an effect that makes a term true"),
    Predicate("del", 2, "domain", None, "an effect that makes a term false"),
    Predicate("add_if", 3, "domain", None, "a conditional add effect"),
    Predicate("del_if", 3, "domain", None, "a conditional delete effect"),
    Predicate("duration", 3, "domain", 1, "an action's duration bounds"),
    Predicate("support", 2, "domain", 1, "how many demonstrations showed an action"),
    Predicate("formula", 2, "domain", 1, "an action's parametric GSTL formula"),
    Predicate("overlap", 4, "domain", 2, "the bounds of an overlap window of a formula"),
    Predicate("hand_duration", 3, "domain", 1, "the bounds of the hand term's length"),
    Predicate("agent_type", 2, "domain", 1, "the type of agent that performs an action"),
    Predicate("init", 1, "problem", None, "a term of the initial scene"),
    Predicate("goal", 1, "problem", None, "a goal term"),
    Predicate("deadline", 1, "problem", 0, "the task's deadline"),
    Predicate("duration", 2, "durations", 1, "a fixed duration (durations files only)"),
    Predicate("task", 1, "extra", 0, "the task formula psi as GSTL text"),
    Predicate("pddl_atom", 2, "extra", 1, "the PDDL atom a term stands for (gstl import-pddl)"),
    Predicate("pddl_action", 2, "extra", 1,
              "the PDDL action an action stands for (gstl import-pddl)"),
    Predicate("pddl_source", 2, "extra", 0,
              "the PDDL domain and task files a theory was imported from"),
    # The metric model (gstl/planning/metric.py): mined placements and the scene's boxes.
    Predicate("part_of", 2, "extra", 1, "the ontology's parthood, child and parent type"),
    Predicate("neighbour_distance", 1, "extra", 0, "ε of the metric model, metres"),
    Predicate("allen_tolerance", 1, "extra", 0, "δ of the metric model, metres"),
    Predicate("moves", 2, "extra", 1, "the object an action moves"),
    Predicate("placement", 6, "extra", 1,
              "where an action leaves its object: reference and centre offset, metres"),
    Predicate("carries", 2, "extra", None, "an object that moves with the action's object"),
    Predicate("box", 8, "extra", 1, "an object of the scene: type and box, metres"),
    Predicate("agent_instance", 2, "extra", 1, "an agent seen in the scene, and its type"),
    Predicate("demonstrated", 3, "extra", 2,
              "demonstration D performed action A as its K-th (mined theories)"),
)
_SIGNATURES = {(p.name, p.arity): p for p in SCHEMA}
#: What a domain or problem file may state (a durations file: ``DURATION_FACTS``).
THEORY_FACTS = frozenset(s for s, p in _SIGNATURES.items() if p.part != "durations")
DURATION_FACTS = frozenset({("duration", 2), ("duration", 3)})
#: Kept verbatim in ``DomainTheory.extra`` (written by other tools; read by the modules that
#: need them, and passed to the proposer).
_EXTRA_FACTS = frozenset(s for s, p in _SIGNATURES.items() if p.part == "extra")
#: Clingo's integers are 32-bit and it wraps a longer literal without a word.
_MAX_INT = 2**31 - 1


# --------------------------------------------------------------------------- reading

Where = tuple[str, int]  # (file, line)


@dataclass(frozen=True)
class Facts:
    """The ground atoms of some fact files, each with the file and line that states it (a fact)
    or derives it (the first rule with its predicate in the head)."""

    atoms: tuple[clingo.Symbol, ...]
    where: Mapping[clingo.Symbol, Where]
    source: str


def _decode(path: Path, data: bytes) -> str:
    """UTF-8 text without a BOM; clingo reads C strings, so a NUL byte would cut the file."""
    text = decode_user_bytes(data, path)
    if "\0" in text:
        raise GstlError("a NUL character in a fact file", file=path,
                        line=text.count("\n", 0, text.index("\0")) + 1)
    return text


#: what ``_Scanner.directives`` may skip at once: a run of ASCII characters that start no
#: token it looks at (no quote, %, #, @, letter, digit, underscore), or an ASCII name that
#: ends before an ASCII character or the end (never before a non-ASCII one, which
#: ``str.isalnum`` might count as part of the name; possessive, so a name is never split)
_SKIP = re.compile(r"(?:[^\"%#@A-Za-z0-9_\x80-\U0010FFFF]+"
                   r"|_*+[A-Za-z][A-Za-z0-9_']*+(?![^\x00-\x7f]))+")


class _Scanner:
    """Clingo's lexical layer as far as directives need it: strings (with backslash escapes,
    ending at the line's end at the latest), ``%`` line comments and nested ``%* … *%`` block
    comments. Whatever is outside them is code; every ``#`` there starts a directive."""

    def __init__(self, text: str, path: Path) -> None:
        self.text, self.path, self.pos = text, path, 0

    def line(self, pos: int) -> int:
        return self.text.count("\n", 0, pos) + 1

    def skip_comment(self) -> bool:
        text, pos = self.text, self.pos
        if not text.startswith("%", pos):
            return False
        if not text.startswith("%*", pos):
            end = text.find("\n", pos)
            self.pos = len(text) if end < 0 else end
            return True
        depth, pos = 1, pos + 2
        while depth and pos < len(text):
            if text.startswith("%*", pos):
                depth, pos = depth + 1, pos + 2
            elif text.startswith("*%", pos):
                depth, pos = depth - 1, pos + 2
            else:
                pos += 1
        if depth:
            raise GstlError("a %* block comment is not closed", file=self.path,
                            line=self.line(self.pos))
        self.pos = pos
        return True

    def skip_trivia(self) -> None:
        while self.pos < len(self.text):
            if self.text[self.pos].isspace():
                self.pos += 1
            elif not self.skip_comment():
                return

    def string(self) -> str | None:
        """The string literal at the position (unescaped), or None."""
        text = self.text
        if not text.startswith('"', self.pos):
            return None
        out: list[str] = []
        pos = self.pos + 1
        while pos < len(text) and text[pos] not in '"\n':
            if text[pos] == "\\" and pos + 1 < len(text):
                out.append({"n": "\n", "t": "\t"}.get(text[pos + 1], text[pos + 1]))
                pos += 2
            else:
                out.append(text[pos])
                pos += 1
        self.pos = pos + 1
        return "".join(out)

    def directives(self, fast: bool = True) -> Iterable[tuple[str, int]]:
        """Every directive ``#name`` in code, with its offset. On the way, refuses an ``@``
        (a script call) and an integer literal beyond clingo's 32 bits (clingo would wrap it
        silently): a digit that does not continue a name starts a literal, as in clingo.

        ``fast`` skips runs of plain ASCII code and whole ASCII names by one regular
        expression (``_SKIP``) instead of character by character: the same tokens, since
        anything else (a name running into a non-ASCII character, a digit, a special
        character) goes the character-wise way (a 7 MB transport task: 1.6 s -> 0.1 s;
        tests/test_fact_reader.py compares both ways)."""
        text = self.text
        size = len(text)
        skip = _SKIP.match if fast else None
        while self.pos < size:
            if skip is not None and (run := skip(text, self.pos)):
                self.pos = run.end()
                continue
            char = text[self.pos]
            if not char.isascii():
                self.not_ascii()
            if char == '"':
                self.string()
            elif char == "%":
                self.skip_comment()
            elif char == "#":
                start = self.pos
                self.pos += 1
                while self.pos < size and text[self.pos].isascii() and (
                        text[self.pos].isalnum() or text[self.pos] == "_"):
                    self.pos += 1
                yield text[start:self.pos], start
            elif char == "@":
                end = self.pos + 1
                while end < size and (text[end].isalnum() or text[end] in "_'"):
                    end += 1
                call = text[self.pos:end]
                message = (f"{call}(…) calls a script; fact files cannot run anything"
                           if call[1:2].isalpha() else
                           "@ is not allowed in a fact file (weak constraints and their "
                           "priorities make the domain an optimisation problem)")
                raise GstlError(message, file=self.path, line=self.line(self.pos))
            elif char.isalpha() or char == "_":  # a name is _* letter [A-Za-z0-9_']*
                while self.pos < size and text[self.pos] == "_":
                    self.pos += 1
                if self.pos < size and text[self.pos].isalpha():
                    while self.pos < size and text[self.pos].isascii() and (
                            text[self.pos].isalnum() or text[self.pos] in "_'"):
                        self.pos += 1
            elif char.isdigit():
                self.number()
            else:
                self.pos += 1

    def not_ascii(self) -> None:
        """Clingo's tokens outside strings and comments are ASCII; its lexer reports a stray
        UTF-8 byte in a message its Python logger cannot decode, and that aborts the process
        (PANIC: exception in nothrow scope), so the character is refused here first."""
        text, pos = self.text, self.pos
        column = len(text[text.rfind("\n", 0, pos) + 1:pos].encode()) + 1
        raise GstlError(f"{text[pos]!r} (U+{ord(text[pos]):04X}) outside a string: clingo "
                        "names, numbers and operators are ASCII (write it in a quoted string)",
                        file=self.path, line=self.line(pos), column=column)

    def number(self) -> None:
        text, start = self.text, self.pos
        end = start + 1
        while end < len(text) and text[end].isascii() and (text[end].isalnum() or text[end] == "_"):
            end += 1
        written = text[start:end]
        try:
            value = int(written, 0) if written[1:2] in ("x", "o", "b") else int(written)
        except ValueError:
            value = None  # not a number clingo reads either: its parser reports it
        if value is not None and value > _MAX_INT:
            line = self.line(start)
            column = len(text[text.rfind("\n", 0, start) + 1:start].encode()) + 1
            raise GstlError(f"the number {written} is outside clingo's integer range "
                            f"(at most {_MAX_INT}; a larger value can be written as a string, "
                            f'"{value}")', file=self.path, line=line, column=column)
        self.pos = end


def check_clingo_text(path: str | os.PathLike[str]) -> None:
    """An encoding clingo loads as it is (``--encoding``) must be UTF-8 without a NUL and have
    only ASCII outside its strings and comments: clingo's lexer would report the stray byte in
    a message its Python logger cannot decode, which aborts the whole process."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as error:
        raise GstlError(f"cannot read encoding ({error.strerror})", file=path) from None
    if data.startswith(b"\xef\xbb\xbf"):  # clingo loads the file itself and lexes the BOM
        raise GstlError("starts with a byte-order mark, which clingo reads as code; save the "
                        "encoding as UTF-8 without a BOM", file=path, line=1)
    scanner = _Scanner(_decode(path, data), path)
    text, size = scanner.text, len(scanner.text)
    while scanner.pos < size:
        char = text[scanner.pos]
        if char == '"':
            scanner.string()
        elif char == "%":
            scanner.skip_comment()
        elif not char.isascii():
            scanner.not_ascii()
        else:
            scanner.pos += 1


def _refuse_directives(path: Path, text: str, trust: bool,
                       ) -> tuple[str, list[tuple[Path, int]]]:
    """The text with its ``#include`` directives blanked out (trusted ones, inside the folder)
    and the files they include; any other directive is refused."""
    scanner = _Scanner(text, path)
    blanked = text
    includes: list[tuple[Path, int]] = []
    for name, start in scanner.directives():
        line = scanner.line(start)
        if name != "#include":
            raise GstlError(f"{name or '#'} is not allowed in a fact file (files are data; "
                            "only facts and rules, no directives)", file=path, line=line)
        if not trust:
            raise GstlError("#include is refused in a fact file (pass --trust to include a "
                            "file of the same folder)", file=path, line=line)
        scanner.skip_trivia()
        target = scanner.string()
        scanner.skip_trivia()
        if target is None or not scanner.text.startswith(".", scanner.pos):
            raise GstlError('#include needs a quoted file name and a full stop: '
                            '#include "file.lp".', file=path, line=line)
        scanner.pos += 1
        folder = path.parent.resolve()
        resolved = (folder / target).resolve()
        if folder not in resolved.parents:
            raise GstlError(f'#include "{target}" reaches outside {path.parent} (--trust '
                            "allows files of the including file's folder only)",
                            file=path, line=line)
        includes.append((resolved, line))
        span = blanked[start:scanner.pos]
        blanked = blanked[:start] + "".join(c if c == "\n" else " " for c in span) + \
            blanked[scanner.pos:]
    return blanked, includes


class _Reader:
    """Reads fact files into one clingo program, statement by statement, keeping only what the
    whitelist allows: facts and normal rules over plain terms."""

    def __init__(self, trust: bool) -> None:
        self.trust = trust
        self.statements: list[ast.AST] = []
        self.heads: dict[tuple[str, int], Where] = {}    # predicate → first statement defining it
        self.read: dict[tuple[str, int], Where] = {}    # predicates some rule body reads
        self.facts: dict[clingo.Symbol, Where] = {}
        self.has_rules = False
        self._open: list[Path] = []

    def read_file(self, path: Path) -> None:
        resolved = path.resolve()
        if resolved in self._open:
            raise GstlError("#include cycle: " + " → ".join(str(p) for p in self._open),
                            file=path)
        try:
            data = path.read_bytes()
        except OSError as error:
            raise GstlError(f"cannot read fact file ({error.strerror})", file=path) from None
        text, includes = _refuse_directives(path, _decode(path, data), self.trust)
        self._open.append(resolved)
        try:
            for target, _line in includes:
                self.read_file(target)
            self._parse(path, text)
        finally:
            self._open.pop()

    def _parse(self, path: Path, text: str) -> None:
        messages: list[str] = []
        lines = text.split("\n")
        parsed: list[ast.AST] = []
        try:
            ast.parse_string(text, parsed.append,
                             logger=lambda _code, message: messages.append(message))
        except RuntimeError as error:
            raise _located(messages + [str(error)], path) from None
        for statement in parsed:
            self._statement(path, lines, statement)

    def _statement(self, path: Path, lines: list[str], statement: ast.AST) -> None:
        loc = statement.location
        begin = loc.begin
        line = begin.line
        if begin.filename != "<string>":  # clingo followed an include the scanner missed
            raise GstlError("an #include reached the parser", file=path, line=line)
        kind = statement.ast_type
        if kind == ast.ASTType.Comment:
            return
        if kind == ast.ASTType.Program:
            if (begin, statement.name, len(statement.parameters)) == (loc.end, "base", 0):
                return  # the implicit #program base. the parser puts first
            raise GstlError("#program is not allowed in a fact file", file=path, line=line)
        if kind != ast.ASTType.Rule:
            raise GstlError(f"{_first_line(statement)!r} is not allowed in a fact file (files "
                            "are data: facts and normal rules only)", file=path, line=line)
        if self._plain_fact(path, statement, line):
            return
        head = statement.head
        atom = head.atom if head.ast_type == ast.ASTType.Literal else None
        if (atom is None or head.sign != ast.Sign.NoSign
                or atom.ast_type != ast.ASTType.SymbolicAtom):
            raise GstlError(f"{_first_line(statement)!r}: a fact file holds facts and normal "
                            "rules with one positive head atom (no constraints, choices, "
                            "disjunctions or negated heads: the domain must be deterministic)",
                            file=path, line=line)
        signature, symbol = self._atom(path, lines, atom.symbol, line)
        body = statement.body
        for literal in body:
            if not (literal.ast_type == ast.ASTType.Literal
                    and literal.sign in (ast.Sign.NoSign, ast.Sign.Negation)):
                raise GstlError(f"{_first_line(statement)!r}: a rule body holds atoms, negated "
                                "atoms and comparisons only", file=path, line=line)
            inner = literal.atom
            inner_kind = inner.ast_type
            if inner_kind == ast.ASTType.SymbolicAtom:
                self.read.setdefault(self._atom(path, lines, inner.symbol, line)[0],
                                     (str(path), line))
            elif inner_kind == ast.ASTType.Comparison:
                self._term(path, lines, inner.term, line)
                for guard in inner.guards:
                    self._term(path, lines, guard.term, line)
            else:
                raise GstlError(f"{_first_line(statement)!r}: a rule body holds atoms, negated "
                                "atoms and comparisons only", file=path, line=line)
        self.heads.setdefault(signature, (str(path), line))
        if body or symbol is None:  # a rule, or a fact with variables (the grounder: unsafe)
            self.has_rules = True
            statement = _relocated(statement, str(path))
        else:
            self.facts.setdefault(symbol, (str(path), line))
        self.statements.append(statement)

    def _plain_fact(self, path: Path, statement: ast.AST, line: int) -> bool:
        """A ground fact of plain values, the bulk of a fact file, read at the cost of two
        calls: clingo prints the statement, reads the print back as a term, and the term
        prints the same (no arithmetic, pool, variable or negation; numbers and ``@`` were
        checked by the scanner). Anything else goes through the full walk."""
        text = str(statement)
        if not text.endswith("."):
            return False
        try:
            symbol = clingo.parse_term(text[:-1], logger=_quiet)
        except RuntimeError:
            return False
        if f"{symbol}." != text or symbol.type != clingo.SymbolType.Function:
            return False
        name = symbol.name
        if not name or not symbol.positive:
            return False
        where = (str(path), line)
        self.heads.setdefault((name, len(symbol.arguments)), where)
        self.facts.setdefault(symbol, where)
        self.statements.append(statement)
        return True

    def _atom(self, path: Path, lines: list[str], term: ast.AST, line: int,
              ) -> tuple[tuple[str, int], clingo.Symbol | None]:
        """The atom's predicate, and its symbol when it is ground."""
        kind = term.ast_type
        if kind == ast.ASTType.Function:
            name = term.name
            if name and not term.external:
                arguments = [self._term(path, lines, a, line) for a in term.arguments]
                symbol = None if None in arguments else clingo.Function(name, arguments)
                return (name, len(arguments)), symbol
        elif kind == ast.ASTType.SymbolicTerm:
            symbol = term.symbol
            if symbol.type == clingo.SymbolType.Function and symbol.name:
                return (symbol.name, len(symbol.arguments)), symbol
        raise GstlError(f"{str(term)!r} is not an atom of the fact schema (a predicate "
                        "name with arguments)", file=path, line=line)

    def _term(self, path: Path, lines: list[str], term: ast.AST, line: int,
              ) -> clingo.Symbol | None:
        """Check a term; its value when it is ground (None when it has variables)."""
        kind = term.ast_type
        if kind == ast.ASTType.Variable:
            return None
        if kind == ast.ASTType.SymbolicTerm:
            symbol = term.symbol
            kind = symbol.type
            if kind == clingo.SymbolType.Number:
                _check_number(path, lines, term, symbol)
            elif kind in (clingo.SymbolType.Infimum, clingo.SymbolType.Supremum):
                raise GstlError(f"{symbol} is not a value of the fact schema", file=path,
                                line=line)
            return symbol
        if kind == ast.ASTType.Function:
            if term.external:
                raise GstlError(f"@{term.name}(…) calls a script; fact files cannot run "
                                "anything", file=path, line=line)
            arguments = [self._term(path, lines, a, line) for a in term.arguments]
            return None if None in arguments else clingo.Function(term.name, arguments)
        if kind == ast.ASTType.UnaryOperation and term.operator_type == ast.UnaryOperator.Minus:
            argument = term.argument
            if (argument.ast_type == ast.ASTType.SymbolicTerm
                    and argument.symbol.type == clingo.SymbolType.Number):
                symbol = argument.symbol
                _check_number(path, lines, argument, symbol)
                return clingo.Number(-symbol.number)
        raise GstlError(f"{str(term)!r}: arithmetic, intervals and pools are not allowed in a "
                        "fact file (write the values)", file=path, line=line)


def _quiet(_code: clingo.MessageCode, _message: str) -> None:
    """A clingo logger that prints nothing (the reader reports errors itself)."""


def _first_line(statement: ast.AST) -> str:
    return str(statement).split("\n")[0]


def _check_number(path: Path, lines: list[str], term: ast.AST, symbol: clingo.Symbol) -> None:
    """Clingo wraps an integer literal beyond 32 bits; the source text at the literal's span
    (clingo counts columns in bytes) says what was written."""
    begin, end = term.location.begin, term.location.end
    written = lines[begin.line - 1].encode()[begin.column - 1:end.column - 1].decode(
        errors="replace")
    try:
        value = int(written, 0) if written[1:2] in ("x", "o", "b") else int(written)
    except ValueError:
        raise GstlError(f"cannot read the number {written!r}", file=path,
                        line=begin.line, column=begin.column) from None
    if value > _MAX_INT or value != symbol.number:
        raise GstlError(f"the number {written} is outside clingo's integer range "
                        f"(at most {_MAX_INT}; a larger value can be written as a string, "
                        f'"{value}")', file=path, line=begin.line, column=begin.column)


def _relocated(node: ast.AST, filename: str) -> ast.AST:
    """The statement with the file's name in its locations, for the grounder's messages."""
    changes = {}
    for key in node.child_keys:
        value = getattr(node, key)
        if isinstance(value, ast.AST):
            changes[key] = _relocated(value, filename)
        elif not isinstance(value, (str, int, clingo.Symbol)) and value is not None:
            changes[key] = [_relocated(v, filename) for v in value]
    if "location" in node.keys():
        loc = node.location
        changes["location"] = ast.Location(
            ast.Position(filename, loc.begin.line, loc.begin.column),
            ast.Position(filename, loc.end.line, loc.end.column))
    return node.update(**changes)


_CLINGO_POS = re.compile(r"^(?P<file>.+?):(?P<line>\d+):(?P<col>\d+)(-\d+(:\d+)?)?: (?P<msg>.*)$")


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


def _located(messages: list[str], path: Path) -> GstlError:
    error = clingo_error(messages, f"{path}: cannot parse")
    if error.file in (None, "<string>"):
        error.file = str(path)
    return error


def read_facts(paths: Iterable[str | os.PathLike[str]], *, trust: bool = False,
               schema: frozenset[tuple[str, int]] = THEORY_FACTS) -> Facts:
    """Read fact files (facts, and rules that derive facts: a lifted domain) and ground them to
    their unique answer: its atoms of the ``schema``'s predicates. A predicate outside the
    schema must be read by a rule (a helper such as ``movable/1``, which lives only while
    grounding); a predicate a rule reads must be stated or be in the schema."""
    reader = _Reader(trust)
    files = [Path(p) for p in paths]
    for path in files:
        reader.read_file(path)
    source = ", ".join(str(p) for p in files)
    for signature, (file, line) in reader.heads.items():
        if signature not in schema and signature not in reader.read:
            raise GstlError(_unknown(signature, schema), file=file, line=line)
    for signature, (file, line) in reader.read.items():
        if signature not in schema and signature not in reader.heads:
            raise GstlError(f"a rule reads {signature[0]}/{signature[1]}, which no fact or rule "
                            "states (and the schema does not have)", file=file, line=line)
    if not reader.has_rules:  # plain facts: no grounding needed
        atoms = tuple(reader.facts)
        return Facts(atoms, dict(reader.facts), source)
    messages: list[str] = []
    ctl = clingo.Control(["--warn=none"], logger=lambda _c, m: messages.append(m))
    try:
        with ast.ProgramBuilder(ctl) as builder:
            for statement in reader.statements:
                builder.add(statement)
        ctl.ground([("base", [])])
    except RuntimeError as error:
        raise clingo_error([*messages, str(error)], "grounding failed") from None
    undecided = sorted(str(sa.symbol) for sa in ctl.symbolic_atoms if not sa.is_fact)
    models = 0
    if not undecided:
        with ctl.solve(yield_=True) as handle:
            for _model in handle:
                models += 1
                if models > 1:
                    break
    if undecided or models != 1:
        shown = ", ".join(undecided[:3]) + (" …" if len(undecided) > 3 else "")
        raise GstlError("the rules do not have one answer (a domain must be deterministic: "
                        f"no even or odd loops through negation); undecided: {shown or 'all'}",
                        file=source)
    where: dict[clingo.Symbol, Where] = {}
    atoms: list[clingo.Symbol] = []
    for sa in ctl.symbolic_atoms:
        symbol = sa.symbol
        signature = (symbol.name, len(symbol.arguments))
        if signature not in schema:
            continue  # a helper predicate, read by the rules that derive schema facts
        atoms.append(symbol)
        where[symbol] = reader.facts.get(symbol) or reader.heads[signature]
    return Facts(tuple(atoms), where, source)


def _unknown(signature: tuple[str, int], schema: frozenset[tuple[str, int]]) -> str:
    known = sorted(f"{n}/{a}" for n, a in schema)
    text = f"{signature[0]}/{signature[1]}"
    close = difflib.get_close_matches(text, known, n=1, cutoff=0.6)
    hint = f" (did you mean {close[0]}?)" if close else ""
    return (f"unknown predicate {text}{hint}: not in the fact schema (asp/README.md) and read "
            "by no rule")


def load_facts(paths: Iterable[str | os.PathLike[str]], *,
               trust: bool = False) -> list[clingo.Symbol]:
    """The ground atoms of fact files in the theory schema (see :func:`read_facts`)."""
    return list(read_facts(paths, trust=trust).atoms)


def _name(sym: clingo.Symbol) -> str:
    """A name as gstl keeps it: a string's text, otherwise the symbol as clingo prints it
    (``move(cup,left)`` for a compound action of a lifted domain)."""
    text = str(sym)  # one call into clingo; only a string prints with a leading quote
    return sym.string if text.startswith('"') else text


@functools.lru_cache(maxsize=1 << 16)
def symbol_text(name: str) -> str:
    """A name as clingo text: the name itself when it reads back as that name, else a
    string (``_name`` reads both back the same). Cached: writing a task's facts asks for each
    term's text once per action that mentions it (transport task07: 79,000 calls, 6 s)."""
    try:
        symbol = clingo.parse_term(name, logger=_quiet)
        if str(symbol) == name and symbol.type != clingo.SymbolType.String:
            return name
    except (RuntimeError, ValueError):
        pass
    return _quote(name)


def parse_number(text: str) -> Number | None:
    """An integer, decimal or fraction ("2.5", "5/2"); None when the text is not one."""
    try:
        value = Fraction(text)
    except (ValueError, ZeroDivisionError):
        return None
    return int(value) if value.denominator == 1 else value


def _value(sym: clingo.Symbol) -> Number | None:
    if sym.type == clingo.SymbolType.Number:
        return sym.number
    if sym.type == clingo.SymbolType.String:
        return parse_number(sym.string)
    return None


class _Places:
    """Where an atom was stated, for error messages: its file and line when known."""

    def __init__(self, where: Mapping[clingo.Symbol, Where] | None, source: str | None) -> None:
        self.where = where or {}
        self.source = source

    def error(self, message: str, atom: clingo.Symbol | None = None) -> GstlError:
        place = self.where.get(atom) if atom is not None else None
        if place is None:
            return GstlError(message, file=self.source)
        return GstlError(message, file=place[0], line=place[1])

    def number(self, atom: clingo.Symbol, sym: clingo.Symbol, what: str) -> Number:
        value = _value(sym)
        if value is None:
            raise self.error(f"{what} must be a number (an integer, or a string such as "
                             f'"2.5" or "5/2"), found {sym}', atom)
        return value

    def bounds(self, atom: clingo.Symbol, name: str, lo_sym: clingo.Symbol,
               hi_sym: clingo.Symbol, what: str) -> tuple[Number, Number]:
        lo = self.number(atom, lo_sym, f"{what} of {name}")
        hi = self.number(atom, hi_sym, f"{what} of {name}")
        if lo < 0 or hi < 0:
            raise self.error(f"{what} of {name} must not be negative, found ({lo}, {hi})", atom)
        if hi < lo:
            raise self.error(f"{what} of {name}: min {lo} is above max {hi}", atom)
        return lo, hi

    def singletons(self, entries: Iterable[tuple[clingo.Symbol, str, list[clingo.Symbol]]],
                   ) -> None:
        """A singleton (one deadline, one duration of an action...) stated twice differently
        is an error; the same value twice is not. ``entries``: (atom, name, arguments)."""
        seen: dict[tuple, clingo.Symbol] = {}
        files = list(dict.fromkeys(f for f, _line in self.where.values()))
        order = {f: i for i, f in enumerate(files)}

        def stated(entry) -> tuple:  # the later statement is the one refused
            place = self.where.get(entry[0])
            text = str(entry[0])
            return (0, 0, text) if place is None else (order[place[0]], place[1], text)

        keyed = []
        for entry in entries:
            pred = _SIGNATURES.get((entry[1], len(entry[2])))
            if pred is not None and pred.key is not None:
                keyed.append((pred, entry))
        keyed.sort(key=lambda item: stated(item[1]))
        for pred, (atom, _, args) in keyed:
            key = (pred.name, pred.arity, tuple(args[:pred.key]))
            first = seen.setdefault(key, atom)
            if first != atom and _canonical(first) != _canonical(atom):
                there = self.where.get(first)
                at = f" ({there[0]}, line {there[1]})" if there else ""
                raise self.error(f"{pred.signature} stated twice differently: {first}{at} and "
                                 f"{atom}", atom)

    def gstl_text(self, atom: clingo.Symbol, sym: clingo.Symbol, what: str) -> str:
        if sym.type != clingo.SymbolType.String:
            raise self.error(f'{what} must be a quoted GSTL text, found {sym}', atom)
        problem = _gstl_problem(sym.string)
        if problem is not None:
            message, line, column = problem
            at = f" (line {line}, column {column} of the text)" \
                if line is not None and column is not None else ""
            raise self.error(f"{what}: {message}{at}", atom)
        return sym.string


@functools.lru_cache(maxsize=4096)
def _gstl_problem(text: str) -> tuple[str, int | None, int | None] | None:
    """Why a GSTL text does not parse (message, line, column), or None; texts repeat across
    the actions of a domain, so each is parsed once."""
    from gstl.logic import parse

    try:
        parse(text)
    except GstlError as error:
        return error.message, error.line, error.column
    return None


def _canonical(atom: clingo.Symbol) -> tuple:
    return tuple(v if (v := _value(a)) is not None else a for a in atom.arguments)


def theory_from_symbols(atoms: Iterable[clingo.Symbol], source: str | None = None, *,
                        where: Mapping[clingo.Symbol, Where] | None = None,
                        ) -> tuple[DomainTheory, Problem]:
    """Split atoms into the domain theory and the problem; validate references, numbers,
    singletons and GSTL texts. ``where`` gives each atom's file and line for the messages."""
    places = _Places(where, source)
    terms: dict[str, str | None] = {}
    acts: dict[str, dict] = {}
    init: set[str] = set()
    goal: set[str] = set()
    deadline: Number | None = None
    extra: list[str] = []
    # Each atom's name and arguments are read once: every read is a call into clingo, and a
    # grounded PDDL task has tens of thousands of atoms.
    pending: list[tuple[clingo.Symbol, str, list[clingo.Symbol]]] = []
    kept: list[tuple[clingo.Symbol, str, list[clingo.Symbol]]] = []
    for atom in atoms:
        entry = (atom, atom.name, atom.arguments)
        sig = (entry[1], len(entry[2]))
        if sig in _EXTRA_FACTS:
            kept.append(entry)
            extra.append(f"{atom}.")
        elif sig in THEORY_FACTS:
            pending.append(entry)
        else:
            extra.append(f"{atom}.")
    places.singletons(pending + kept)
    for atom, _pred, args in kept:
        if _pred == "task":
            places.gstl_text(atom, args[0], "the task formula")
    order = {"term": 0, "action": 1}
    pending.sort(key=lambda e: order.get(e[1], 2))  # declarations first; stable: file order

    def act(name: str, what: Callable[[], str], atom: clingo.Symbol) -> dict:
        if name not in acts:
            raise places.error(f"{what()} mentions undeclared action {name} (add "
                               f"action({symbol_text(name)}).)", atom)
        return acts[name]

    def known(term: str, what: Callable[[], str], atom: clingo.Symbol) -> str:
        if term not in terms:
            raise places.error(f"{what()} mentions undeclared term {term} (add "
                               f"term({symbol_text(term)}).)", atom)
        return term

    for atom, pred, args in pending:
        names = [_name(a) for a in args]

        def what(pred: str = pred, names: list[str] = names) -> str:  # for messages only
            return (f"{pred}({', '.join(names)})" if pred not in ("gstl", "formula")
                    else f"{pred}({names[0]}, …)")

        if pred == "term":
            terms.setdefault(names[0], None)
        elif pred == "action":
            acts.setdefault(names[0], {"pre": set(), "add": set(), "del": set(), "cond": set()})
        elif pred == "gstl":
            known(names[0], what, atom)
            terms[names[0]] = places.gstl_text(atom, args[1], f"the GSTL text of {names[0]}")
        elif pred in ("pre", "add", "del"):
            act(names[0], what, atom)[pred].add(known(names[1], what, atom))
        elif pred in ("add_if", "del_if"):
            parts = args[2].arguments if (args[2].type == clingo.SymbolType.Function
                                          and args[2].name == "") else [args[2]]
            condition = frozenset(known(_name(c), what, atom) for c in parts)
            act(names[0], what, atom)["cond"].add(ConditionalEffect(
                known(names[1], what, atom), condition, pred == "add_if"))
        elif pred == "agent":
            act(names[0], what, atom)["agent"] = names[1]
        elif pred == "hand_term":
            act(names[0], what, atom)["hand_term"] = known(names[1], what, atom)
        elif pred == "duration":
            bounds = places.bounds(atom, names[0], args[1], args[2], "duration")
            act(names[0], what, atom)["duration"] = bounds
        elif pred == "overlap":
            part = names[1]
            if part not in ("pre", "effect"):
                raise places.error(f"{what()}: the window is pre or effect", atom)
            bounds = places.bounds(atom, names[0], args[2], args[3], "overlap")
            act(names[0], what, atom)[f"overlap_{part}"] = bounds
        elif pred == "hand_duration":
            bounds = places.bounds(atom, names[0], args[1], args[2], "hand duration")
            act(names[0], what, atom)["hand_duration"] = bounds
        elif pred == "agent_type":
            act(names[0], what, atom)["agent_type"] = names[1]
        elif pred == "support":
            support = places.number(atom, args[1], f"support of {names[0]}")
            if not isinstance(support, int) or support < 0:
                raise places.error(f"support of {names[0]} must be a count, found {args[1]}",
                                   atom)
            act(names[0], what, atom)["support"] = support
        elif pred == "formula":
            act(names[0], what, atom)["formula"] = places.gstl_text(
                atom, args[1], f"the formula of {names[0]}")
        elif pred == "init":
            init.add(known(names[0], what, atom))
        elif pred == "goal":
            goal.add(known(names[0], what, atom))
        elif pred == "deadline":
            deadline = places.number(atom, args[0], "deadline")
            if deadline < 0:
                raise places.error(f"deadline must not be negative, found {deadline}", atom)
    actions: dict[str, Action] = {}
    for name, info in sorted(acts.items()):
        if not info["pre"] and not info["add"] and not info["del"] and not info["cond"]:
            raise places.error(f"action {name} has no preconditions and no effects")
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
    """Load a domain file and (optionally) a problem file (facts, or a lifted domain's rules)."""
    paths = [domain] + ([problem] if problem is not None else [])
    facts = read_facts(paths, trust=trust)
    theory, prob = theory_from_symbols(facts.atoms, facts.source, where=facts.where)
    if need_goal and not prob.goal:
        raise GstlError("the problem has an empty goal (add goal(...) facts)",
                        file=problem if problem is not None else domain)
    return theory, prob


def validate(theory: DomainTheory, problem: Problem) -> None:
    """What :func:`load` checks, for theories and problems built in Python."""
    where = problem.source or theory.source
    if not problem.goal:
        raise GstlError("the problem has an empty goal (add goal(...) facts)", file=where)
    if not theory.actions:
        raise GstlError("the domain has no actions (add action(...) facts)", file=theory.source)
    for what, names in (("init", problem.init), ("goal", problem.goal)):
        for term in sorted(names):
            if term not in theory.terms:
                raise GstlError(f"{what}({term}) mentions undeclared term {term} "
                                f"(add term({symbol_text(term)}).)", file=where)
    for action in theory.actions.values():
        if not (action.pre or action.add or action.delete or action.conditional):
            raise GstlError(f"action {action.name} has no preconditions and no effects",
                            file=theory.source)
        named = [("pre", t) for t in sorted(action.pre)] + \
            [("add", t) for t in sorted(action.add)] + \
            [("del", t) for t in sorted(action.delete)] + \
            [("hand_term", t) for t in [action.hand_term] if t is not None]
        for effect in sorted(action.conditional, key=effect_key):
            pred = "add_if" if effect.positive else "del_if"
            named += [(pred, t) for t in [effect.term, *sorted(effect.condition)]]
        for pred, term in named:
            if term not in theory.terms:
                raise GstlError(f"{pred}({action.name}, {term}) mentions undeclared term "
                                f"{term} (add term({symbol_text(term)}).)", file=theory.source)


# --------------------------------------------------------------------------- writing


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", "\\n") + '"'


def _num_text(value: Number) -> str:
    """A number as the reader reads it back exactly: an integer, else a string, decimal when
    the fraction has a finite decimal expansion ("2.5"), else "p/q"."""
    if isinstance(value, int) or value.denominator == 1:
        return str(int(value))
    rest, digits = value.denominator, 0
    for prime in (2, 5):
        count = 0
        while rest % prime == 0:
            rest, count = rest // prime, count + 1
        digits = max(digits, count)
    if rest != 1:
        return _quote(f"{value.numerator}/{value.denominator}")
    scaled = abs(value.numerator) * 10**digits // value.denominator
    sign = "-" if value < 0 else ""
    whole, part = divmod(scaled, 10**digits)
    return _quote(f"{sign}{whole}.{part:0{digits}d}")


def effect_key(effect: ConditionalEffect) -> tuple:
    return (effect.term, sorted(effect.condition), not effect.positive)


def condition_text(effect: ConditionalEffect) -> str:
    """The third argument of ``add_if``/``del_if``: one term, or a tuple for a conjunction."""
    names = [symbol_text(n) for n in sorted(effect.condition)]
    return names[0] if len(names) == 1 else "(" + ", ".join(names) + ")"


def _action_lines(action: Action, *, planning: bool = False) -> list[str]:
    """An action's facts in the canonical order; ``planning``: only those the proposer reads
    (name, agent, preconditions and effects, conditional ones included)."""
    a = symbol_text(action.name)
    lines = [f"action({a})."]
    if action.agent is not None:
        lines.append(f"agent({a}, {symbol_text(action.agent)}).")
    if action.hand_term is not None and not planning:
        lines.append(f"hand_term({a}, {symbol_text(action.hand_term)}).")
    lines += [f"pre({a}, {symbol_text(t)})." for t in sorted(action.pre)]
    lines += [f"add({a}, {symbol_text(t)})." for t in sorted(action.add)]
    lines += [f"del({a}, {symbol_text(t)})." for t in sorted(action.delete)]
    for effect in sorted(action.conditional, key=effect_key):
        pred = "add_if" if effect.positive else "del_if"
        lines.append(f"{pred}({a}, {symbol_text(effect.term)}, {condition_text(effect)}).")
    if planning:
        return lines
    if action.duration is not None:
        lo, hi = action.duration
        lines.append(f"duration({a}, {_num_text(lo)}, {_num_text(hi)}).")
    for part, bounds in (("pre", action.overlap_pre), ("effect", action.overlap_effect)):
        if bounds is not None:
            lines.append(f"overlap({a}, {part}, {_num_text(bounds[0])}, "
                         f"{_num_text(bounds[1])}).")
    if action.hand_duration is not None:
        lo, hi = action.hand_duration
        lines.append(f"hand_duration({a}, {_num_text(lo)}, {_num_text(hi)}).")
    if action.agent_type is not None:
        lines.append(f"agent_type({a}, {symbol_text(action.agent_type)}).")
    if action.support is not None:
        lines.append(f"support({a}, {action.support}).")
    if action.formula is not None:
        lines.append(f"formula({a}, {_quote(action.formula)}).")
    return lines


def theory_to_facts(theory: DomainTheory, header: str | None = None) -> str:
    """The theory in the schema's canonical order: terms, then each action's facts."""
    lines: list[str] = []
    if header:
        lines += [f"% {h}" for h in header.splitlines()]
        lines.append("")
    lines.append("% spatial terms")
    for name, text in theory.terms.items():
        lines.append(f"term({symbol_text(name)}).")
        if text is not None:
            lines.append(f"gstl({symbol_text(name)}, {_quote(text)}).")
    for action in theory.actions.values():
        lines += ["", f"% action {action.name}", *_action_lines(action)]
    if theory.extra:
        lines += ["", "% other facts", *theory.extra]
    return "\n".join(lines) + "\n"


def problem_to_facts(problem: Problem, header: str | None = None) -> str:
    lines: list[str] = [f"% {h}" for h in (header or "").splitlines() if header]
    lines += [f"init({symbol_text(t)})." for t in sorted(problem.init)]
    lines += [f"goal({symbol_text(t)})." for t in sorted(problem.goal)]
    if problem.deadline is not None:
        lines.append(f"deadline({_num_text(problem.deadline)}).")
    return "\n".join(lines) + "\n"


def planning_facts(theory: DomainTheory, problem: Problem) -> str:
    """The part of the schema the proposer reads (terms, actions with agents, preconditions
    and effects, conditional ones included; init and goal) plus the theory's other facts."""
    lines = [f"term({symbol_text(t)})." for t in theory.terms]
    for action in theory.actions.values():
        lines += _action_lines(action, planning=True)
    lines += [f"init({symbol_text(t)})." for t in sorted(problem.init)]
    lines += [f"goal({symbol_text(t)})." for t in sorted(problem.goal)]
    lines += list(theory.extra)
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
                   actions: Iterable[str] | None = None) -> dict[str, tuple[Number, Number]]:
    """A durations file: ``duration(Action, Min, Max).`` or ``duration(Action, D).`` facts;
    with ``actions`` (the domain's), a duration of any other action is refused at its line."""
    facts = read_facts([path], trust=trust, schema=DURATION_FACTS)
    places = _Places(facts.where, str(path))
    known = None if actions is None else set(actions)
    out: dict[str, tuple[Number, Number]] = {}
    for atom in sorted(facts.atoms):
        name = _name(atom.arguments[0])
        if known is not None and name not in known:
            listed = (f"the domain's actions: {', '.join(sorted(known)[:12])}" if known
                      else "the domain has no actions")
            raise places.error(f"duration of unknown action {name} ({listed})", atom)
        bounds = places.bounds(atom, name, atom.arguments[1], atom.arguments[-1], "duration")
        if out.get(name, bounds) != bounds:
            raise places.error(f"duration of {name} stated twice differently: {out[name]} and "
                               f"{bounds}", atom)
        out[name] = bounds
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
