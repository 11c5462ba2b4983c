"""The GSTL text syntax: parser (lark, LALR) and printers to ASCII, Unicode and LaTeX.

The ASCII syntax stays close to the paper: ``C_E^2 (hand & N_E^<*,*,*> cup)`` is C²∃(hand ∧
N∃^⟨*,*,*⟩ cup) and ``[]_[t1,t2] s U^o_[alpha1,beta1] []_[t3,t4] h`` is □ s ⊔ᵒ □ h. The grammar
is the file ``gstl.lark`` beside this module. :func:`to_text` is canonical and
``parse(to_text(f)) == f`` holds for every formula, so texts can be stored in fact files and read
back unchanged.
"""

from __future__ import annotations

import json
import re
from collections.abc import Callable
from fractions import Fraction
from functools import cache
from importlib import resources

from lark import Lark, Token, Transformer
from lark.exceptions import (
    UnexpectedCharacters,
    UnexpectedEOF,
    UnexpectedInput,
    UnexpectedToken,
    VisitError,
)

from gstl.errors import GstlError
from gstl.logic.ast import (
    Always,
    And,
    Atom,
    Bound,
    Child,
    Empty,
    Eventually,
    Formula,
    Interval,
    Neighbor,
    Neighbourhood,
    NodeSet,
    Not,
    Or,
    Parent,
    Quant,
    Scope,
    Until,
    UntilLink,
)
from gstl.space.allen import ALIASES, Allen
from gstl.space.directions import DIRECTION_ALIASES, DIRECTIONS

# --------------------------------------------------------------------------- parsing


class _SyntaxError(Exception):
    """Raised inside the transformer with the offending token; turned into a GstlError."""

    def __init__(self, message: str, token: Token | None) -> None:
        super().__init__(message)
        self.message = message
        self.token = token


def _name(token: Token) -> str:
    text = str(token)
    return json.loads(text) if text.startswith('"') else text


def _number(token: Token) -> int | Fraction:
    text = str(token)
    if "/" in text:
        num, den = text.split("/")
        if int(den) == 0:
            raise _SyntaxError(f"division by zero in number {text!r}", token)
        value = Fraction(Fraction(num), int(den))
    else:
        value = Fraction(text)
    return int(value) if value.denominator == 1 else value


def _relation(token: Token) -> Allen:
    try:
        return ALIASES[str(token)]
    except KeyError:
        valid = ", ".join(r.value for r in Allen)
        raise _SyntaxError(
            f"unknown Allen relation {str(token)!r} (expected one of {valid})", token
        ) from None


def _tokens(children: list) -> list[Token]:
    return [c for c in children if isinstance(c, Token)]


_MAX_POWER = 100  # deeper than any part-of hierarchy; keeps recursive consumers safe


class _Build(Transformer):
    """Parse tree → AST, checking what the grammar cannot (names, intervals, powers)."""

    # Boolean structure ---------------------------------------------------------------------
    def or_(self, c):
        return Or(c[0], c[2])

    def and_(self, c):
        return And(c[0], c[2])

    def until(self, c):
        operands = tuple(c[0::2])
        links = tuple(c[1::2])
        return Until(operands, links)

    def link(self, c):
        relation = _relation(c[2])
        interval = c[4] if len(c) > 4 else None
        return UntilLink(relation, interval)

    def group(self, c):
        return c[1]

    def not_(self, c):
        return Not(c[1])

    def empty(self, c):
        return Empty()

    def atom(self, c):
        return Atom(_name(c[0]))

    # Spatial operators -----------------------------------------------------------------------
    def _power(self, c, build):
        scope = c[1]
        times = 1
        if len(c) == 4:
            token = c[2]
            times = int(token)
            if not 1 <= times <= _MAX_POWER:
                raise _SyntaxError(
                    f"power ^{token} out of range (expected at least 1, at most {_MAX_POWER})",
                    token,
                )
        out = c[-1]
        for _ in range(times):
            out = build(scope, out)
        return out

    def parent(self, c):
        return self._power(c, Parent)

    def child(self, c):
        return self._power(c, Child)

    def neighbour(self, c):
        return Neighbor(c[1], c[3], c[4])

    def quant(self, c):
        return Quant.EXISTS if str(c[1]) in ("E", "∃") else Quant.FORALL

    def nodeset(self, c):
        return NodeSet(frozenset(t for t in c[2:-1] if not isinstance(t, Token)))

    def node(self, c):
        return _name(c[0])

    def power(self, c):
        return c[1]

    def named(self, c):
        token = c[0]
        text = str(token)
        if text == "any":
            return Neighbourhood(name="any")
        if text not in DIRECTION_ALIASES:
            raise _SyntaxError(
                f"unknown direction {text!r} (expected one of {', '.join(DIRECTIONS)}, "
                "or <Rx,Ry,Rz>)",
                token,
            )
        return Neighbourhood(name=DIRECTION_ALIASES[text])

    def triple(self, c):
        axes = (c[1], c[3], c[5])
        return Neighbourhood(axes=axes)

    def all_relations(self, c):
        return frozenset(Allen)

    def one_relation(self, c):
        return frozenset([_relation(c[0])])

    def relation_set(self, c):
        return frozenset(_relation(t) for t in c[1:-1] if t.type == "REL")

    # Temporal operators ----------------------------------------------------------------------
    def always(self, c):
        return Always(c[2], c[3])

    def eventually(self, c):
        return Eventually(c[2], c[3])

    def interval(self, c):
        lo, hi = c[1], c[3]
        try:
            return Interval(lo, hi)
        except ValueError:
            raise _SyntaxError(
                f"reversed interval [{bound_text(lo)},{bound_text(hi)}]: "
                "expected lower bound <= upper bound",
                c[0],
            ) from None

    # Bounds ----------------------------------------------------------------------------------
    def number(self, c):
        return Bound(_number(c[0]))

    def param(self, c):
        return Bound(0, ((_name(c[0]), 1),))

    def scaled(self, c):
        return Bound.make(0, {p: _number(c[0]) * k for p, k in c[2].terms})

    def scaled_right(self, c):
        return Bound.make(0, {p: _number(c[2]) * k for p, k in c[0].terms})

    def add(self, c):
        return c[0] + c[2]

    def sub(self, c):
        return c[0] - c[2]

    def neg(self, c):
        return -c[1]

    def bterm(self, c):  # "( bound )"
        return c[1]


@cache
def _parser() -> Lark:
    grammar = resources.files("gstl.logic").joinpath("gstl.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer="contextual", maybe_placeholders=False)


#: How each terminal is named in "expected ..." messages; prefix starters collapse to "a term".
_DESCRIBE: dict[str, str] = {
    "NAME": "a name", "NODE": "a node id", "STRING": "a quoted name", "INT": "an integer",
    "NUMBER": "a number", "REL": "an Allen relation", "EMPTY": "'empty'", "NOTKW": "'not'",
    "NOT": "'!'", "AND": "'&'", "OR": "'|'", "UNTIL": "'U'", "PARENT": "'P'", "CHILD": "'C'",
    "NEIGHBOUR": "'N'", "EXISTS": "'E'", "FORALL": "'A'", "ALWAYS": "'[]'",
    "EVENTUALLY": "'<>'", "CARET": "'^'", "UNDERSCORE": "'_'", "LPAR": "'('", "RPAR": "')'",
    "LBRACK": "'['", "RBRACK": "']'", "LBRACE": "'{'", "RBRACE": "'}'", "LANGLE": "'<'",
    "RANGLE": "'>'", "COMMA": "','", "STAR": "'*'", "PLUS": "'+'", "MINUS": "'-'",
    "$END": "end of input",
}
_TERM_START = {"NAME", "STRING", "EMPTY", "NOTKW", "NOT", "PARENT", "CHILD", "NEIGHBOUR",
               "ALWAYS", "EVENTUALLY", "LPAR"}
_ORDER = list(_DESCRIBE)


def _expected(names: set[str]) -> str:
    names = {n for n in names if n in _DESCRIBE}
    words: list[str] = []
    if names == {"NAME", "LANGLE"}:
        return f"a direction ({', '.join(DIRECTIONS)}) or '<'"
    if _TERM_START <= names and "NUMBER" not in names:
        words.append("a formula")
        names -= _TERM_START
    elif {"NUMBER", "NAME", "MINUS", "LPAR"} <= names:
        words.append("a bound (number or parameter)")
        names -= {"NUMBER", "NAME", "STRING", "MINUS", "LPAR"}
    words += [_DESCRIBE[n] for n in sorted(names, key=_ORDER.index)]
    if not words:
        return "nothing more"
    if len(words) == 1:
        return words[0]
    return ", ".join(words[:-1]) + " or " + words[-1]


def _found(token: Token) -> str:
    if token.type == "$END":
        return "end of input"
    return repr(str(token))


def _accepts_at(text: str, pos: int) -> set[str]:
    """The terminals the parser accepts just before offset ``pos``.

    LALR's merged states over-report what an error state expects (``(a & b`` would seem to
    accept end of input), so the tokens before the error are replayed and the parser asked.
    """
    ip = _parser().parse_interactive(text)
    try:
        for token in ip.iter_parse():
            if token.start_pos >= pos:
                break
    except UnexpectedInput:
        pass
    return set(ip.accepts())


def parse(text: str, *, source: str | None = None) -> Formula:
    """Parse GSTL text; a malformed text raises :class:`GstlError` with line, column and what
    was expected."""
    if not isinstance(text, str):
        raise GstlError(f"a formula must be text, not {type(text).__name__}", file=source)
    try:
        tree = _parser().parse(text)
        return _Build().transform(tree)
    except VisitError as err:
        inner = err.orig_exc
        if isinstance(inner, _SyntaxError):
            tok = inner.token
            raise GstlError(
                inner.message,
                file=source,
                line=getattr(tok, "line", None),
                column=getattr(tok, "column", None),
            ) from None
        if isinstance(inner, ValueError):
            raise GstlError(str(inner), file=source) from None
        raise
    except UnexpectedToken as err:
        tok = err.token
        line, column = err.line, err.column
        if tok.type == "$END" or line in (None, -1):
            line, column = _end_position(text)
        word = _capitalised_word(text, _pos(tok, text))
        if word is not None:
            raise _lower_case_error(text, *word, source) from None
        raise GstlError(
            f"unexpected {_found(tok)}; expected {_expected(_accepts_at(text, _pos(tok, text)))}",
            file=source,
            line=line,
            column=column,
        ) from None
    except UnexpectedCharacters as err:
        word = _capitalised_word(text, err.pos_in_stream)
        if word is not None:
            raise _lower_case_error(text, *word, source) from None
        char = text[err.pos_in_stream] if err.pos_in_stream < len(text) else ""
        allowed = _accepts_at(text, err.pos_in_stream)
        raise GstlError(
            f"unexpected character {char!r}; expected {_expected(allowed)}",
            file=source,
            line=err.line,
            column=err.column,
        ) from None
    except UnexpectedEOF as err:
        line, column = _end_position(text)
        raise GstlError(
            f"unexpected end of input; expected {_expected(set(err.expected))}",
            file=source,
            line=line,
            column=column,
        ) from None
    except RecursionError:
        raise GstlError("formula nested too deeply", file=source) from None
    except UnexpectedInput as err:  # any other lark complaint, still one line
        raise GstlError(f"malformed formula: {err}".splitlines()[0], file=source,
                        line=getattr(err, "line", None),
                        column=getattr(err, "column", None)) from None


def _capitalised_word(text: str, pos: int) -> tuple[int, str] | None:
    """``Cup`` lexes as the operator ``C`` then ``up``; name that mistake instead."""
    if 0 <= pos < len(text) and text[pos].isupper():
        start = pos  # an upper-case word where no operator letter fits, such as ``Tool``
    elif 0 < pos < len(text) and text[pos - 1] in "PCNU" and text[pos].isalnum():
        start = pos - 1
    else:
        return None
    if "STRING" not in _accepts_at(text, start):  # only where a (quotable) name may stand
        return None
    end = start + 1
    while end < len(text) and (text[end].isalnum() or text[end] == "_"):
        end += 1
    if start > 0 and (text[start - 1].isalnum() or text[start - 1] == "_"):
        return None
    return start, text[start:end]


def _lower_case_error(text: str, start: int, name: str, source: str | None) -> GstlError:
    return GstlError(
        f"unexpected {name!r}: names start with a lower-case letter "
        f"(expected {name.lower()!r}, or quoted \"{name}\")",
        file=source,
        line=text.count("\n", 0, start) + 1,
        column=start - (text.rfind("\n", 0, start) + 1) + 1,
    )


def _pos(token: Token, text: str) -> int:
    start = getattr(token, "start_pos", None)
    return len(text) if token.type == "$END" or start is None else start


def _end_position(text: str) -> tuple[int, int]:
    lines = text.split("\n")
    return len(lines), len(lines[-1]) + 1


# --------------------------------------------------------------------------- ASCII printer

_NAME_RE = re.compile(r"[a-z][a-z0-9_]*\Z")
_NODE_RE = re.compile(r"[A-Za-z0-9_]+\Z")
_KEYWORDS = {"empty", "not"}

# Precedence levels: the larger binds tighter.
_OR, _AND, _UNTIL, _PREFIX = 1, 2, 3, 4


def _level(f: Formula) -> int:
    if isinstance(f, Or):
        return _OR
    if isinstance(f, And):
        return _AND
    if isinstance(f, Until):
        return _UNTIL
    return _PREFIX


def _quote_name(name: str, pattern: re.Pattern[str] = _NAME_RE) -> str:
    if pattern.match(name) and name not in _KEYWORDS:
        return name
    return json.dumps(name)  # ASCII escapes keep the text syntax ASCII


def number_text(value: int | Fraction) -> str:
    """Integers as such, fractions as exact decimals when they have one, else ``p/q``."""
    if isinstance(value, int) or value.denominator == 1:
        return str(int(value))
    den = value.denominator
    twos = fives = 0
    while den % 2 == 0:
        den //= 2
        twos += 1
    while den % 5 == 0:
        den //= 5
        fives += 1
    if den != 1:
        return f"{value.numerator}/{value.denominator}"
    digits = max(twos, fives)
    scaled = abs(value) * 10**digits
    whole, frac = divmod(int(scaled), 10**digits)
    sign = "-" if value < 0 else ""
    return f"{sign}{whole}.{frac:0{digits}d}"


def bound_text(b: Bound, name: Callable[[str], str] | None = None) -> str:
    """``c_i + t_i0 + 5``: parameters in name order, then the constant; ``2*c - 3``.

    ``name`` renders a parameter (the Unicode and LaTeX printers pass α₁ / ``\\alpha_1``)."""
    name = name or _quote_name
    parts: list[tuple[bool, str]] = []  # (negative, magnitude text)
    for param, coef in b.terms:
        mag = abs(coef)
        text = name(param) if mag == 1 else f"{number_text(mag)}*{name(param)}"
        parts.append((coef < 0, text))
    if b.const != 0 or not parts:
        parts.append((b.const < 0, number_text(abs(b.const))))
    first_neg, first = parts[0]
    out = ("-" if first_neg else "") + first
    for negative, text in parts[1:]:
        out += (" - " if negative else " + ") + text
    return out


def _interval_text(i: Interval) -> str:
    return f"[{bound_text(i.lo)}, {bound_text(i.hi)}]"


def _scope_text(s: Scope) -> str:
    if isinstance(s, Quant):
        return s.value
    return "{" + ", ".join(_quote_name(n, _NODE_RE) for n in sorted(s.nodes)) + "}"


def _slot_text(rels: frozenset[Allen]) -> str:
    if rels == frozenset(Allen):
        return "*"
    ordered = [r.value for r in Allen if r in rels]
    return ordered[0] if len(ordered) == 1 else "{" + ",".join(ordered) + "}"


def _direction_text(d: Neighbourhood) -> str:
    if d.name == "any":
        return "<*,*,*>"
    if d.name is not None:
        return d.name
    assert d.axes is not None
    return "<" + ",".join(_slot_text(a) for a in d.axes) + ">"


def _power_run(f: Formula) -> tuple[int, Formula]:
    """How many identical P/C operators (same class and scope) start at ``f``."""
    kind, scope, n = type(f), f.scope, 0  # type: ignore[attr-defined]
    while type(f) is kind and f.scope == scope:  # type: ignore[attr-defined]
        n += 1
        f = f.arg  # type: ignore[attr-defined]
    return n, f


def _text(f: Formula, need: int) -> str:
    out = _text_bare(f)
    return f"({out})" if _level(f) < need else out


def _text_bare(f: Formula) -> str:
    if isinstance(f, Atom):
        return _quote_name(f.name)
    if isinstance(f, Empty):
        return "empty"
    if isinstance(f, Not):
        return "!" + _text(f.arg, _PREFIX)
    if isinstance(f, Or):
        return f"{_text(f.left, _OR)} | {_text(f.right, _AND)}"
    if isinstance(f, And):
        return f"{_text(f.left, _AND)} & {_text(f.right, _UNTIL)}"
    if isinstance(f, Parent | Child):
        n, rest = _power_run(f)
        letter = "P" if isinstance(f, Parent) else "C"
        power = f"^{n}" if n > 1 else ""
        return f"{letter}_{_scope_text(f.scope)}{power} {_text(rest, _PREFIX)}"
    if isinstance(f, Neighbor):
        return (f"N_{_scope_text(f.scope)}^{_direction_text(f.direction)} "
                f"{_text(f.arg, _PREFIX)}")
    if isinstance(f, Always):
        return f"[]_{_interval_text(f.interval)} {_text(f.arg, _PREFIX)}"
    if isinstance(f, Eventually):
        return f"<>_{_interval_text(f.interval)} {_text(f.arg, _PREFIX)}"
    if isinstance(f, Until):
        out = _text(f.operands[0], _PREFIX)
        for link, operand in zip(f.links, f.operands[1:], strict=True):
            window = "" if link.interval is None else "_" + _interval_text(link.interval)
            out += f" U^{link.relation.value}{window} {_text(operand, _PREFIX)}"
        return out
    raise TypeError(f"not a GSTL formula: {f!r}")


def to_text(f: Formula) -> str:
    """The canonical ASCII text of a formula (what ``str(formula)`` returns)."""
    return _text_bare(f)


# --------------------------------------------------------------------------- Unicode / LaTeX

_GREEK = {"alpha": ("α", r"\alpha"), "beta": ("β", r"\beta"), "epsilon": ("ε", r"\epsilon"),
          "gamma": ("γ", r"\gamma"), "delta": ("δ", r"\delta"), "tau": ("τ", r"\tau"),
          "mu": ("μ", r"\mu"), "nu": ("ν", r"\nu")}
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
_SUPER_DIGITS = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")
_SUPER_LETTERS = {"b": "ᵇ", "m": "ᵐ", "o": "ᵒ", "s": "ˢ", "d": "ᵈ", "f": "ᶠ"}


def _superscript(symbol: str) -> str:
    """``o`` → ``ᵒ``, ``b⁻¹`` → ``ᵇ⁻¹``; ``≡`` has no superscript form and stays ``^≡``."""
    head, inverse = (symbol[:-2], "⁻¹") if symbol.endswith("⁻¹") else (symbol, "")
    if head in _SUPER_LETTERS:
        return _SUPER_LETTERS[head] + inverse
    return "^" + symbol


def _split_param(name: str) -> tuple[str, str]:
    """``alpha1`` → (alpha, 1), ``t_i0`` → (t, i0), ``c_i`` → (c, i), ``epsilon`` → (epsilon,)."""
    if "_" in name:
        head, _, sub = name.partition("_")
        return head, sub
    m = re.match(r"([A-Za-z]+)([0-9]+)\Z", name)
    if m:
        return m.group(1), m.group(2)
    return name, ""


def _param_unicode(name: str) -> str:
    head, sub = _split_param(name)
    head = _GREEK.get(head, (head, ""))[0]
    if not sub:
        return head
    if sub.isdigit():
        return head + sub.translate(_SUB)
    return f"{head}_{sub}"


def _param_latex(name: str) -> str:
    head, sub = _split_param(name)
    head = _GREEK[head][1] if head in _GREEK else (head if len(head) == 1 else
                                                     r"\mathit{" + _latex_escape(head) + "}")
    if not sub:
        return head
    sub = _latex_escape(sub)
    return f"{head}_{sub}" if len(sub) == 1 else f"{head}_{{{sub}}}"


def _latex_escape(s: str) -> str:
    return s.replace("\\", r"\textbackslash{}").replace("_", r"\_").replace("{", r"\{") \
        .replace("}", r"\}").replace("&", r"\&").replace("#", r"\#").replace("%", r"\%") \
        .replace("$", r"\$").replace("^", r"\^{}")


class _Style:
    """What differs between the Unicode and the LaTeX rendering."""

    def __init__(self, latex: bool) -> None:
        self.latex = latex

    def name(self, s: str) -> str:
        return r"\mathit{" + _latex_escape(s) + "}" if self.latex else s

    def bound(self, b: Bound) -> str:
        text = bound_text(b, _param_latex if self.latex else _param_unicode)
        return text.replace("*", r"\," if self.latex else "·")

    def interval(self, i: Interval) -> str:
        return f"[{self.bound(i.lo)},{self.bound(i.hi)}]"

    def scope(self, s: Scope) -> str:
        if isinstance(s, Quant):
            if self.latex:
                return r"\exists" if s is Quant.EXISTS else r"\forall"
            return "∃" if s is Quant.EXISTS else "∀"
        nodes = ", ".join(self.name(n) for n in sorted(s.nodes))
        return r"\{" + nodes + r"\}" if self.latex else "{" + nodes + "}"

    def slot(self, rels: frozenset[Allen]) -> str:
        if rels == frozenset(Allen):
            return "*"
        names = [r.latex if self.latex else r.symbol for r in Allen if r in rels]
        if len(names) == 1:
            return names[0]
        return (r"\{" + ",".join(names) + r"\}") if self.latex else "{" + ",".join(names) + "}"

    def direction(self, d: Neighbourhood) -> str:
        if d.name == "any":
            inner = "*,*,*"
        elif d.name is not None:
            return r"\mathit{" + d.name + "}" if self.latex else d.name
        else:
            assert d.axes is not None
            inner = ",".join(self.slot(a) for a in d.axes)
        return (r"\langle " + inner + r"\rangle") if self.latex else "⟨" + inner + "⟩"


def _render(f: Formula, st: _Style, need: int = 0) -> str:
    out = _render_bare(f, st)
    if _level(f) < need:
        return r"\left(" + out + r"\right)" if st.latex else f"({out})"
    return out


def _render_bare(f: Formula, st: _Style) -> str:
    L = st.latex
    if isinstance(f, Atom):
        return st.name(f.name)
    if isinstance(f, Empty):
        return r"\mathit{empty}" if L else "empty"
    if isinstance(f, Not):
        return (r"\neg " if L else "¬") + _render(f.arg, st, _PREFIX)
    if isinstance(f, Or):
        op = r" \lor " if L else " ∨ "
        return _render(f.left, st, _OR) + op + _render(f.right, st, _AND)
    if isinstance(f, And):
        op = r" \land " if L else " ∧ "
        return _render(f.left, st, _AND) + op + _render(f.right, st, _UNTIL)
    if isinstance(f, Parent | Child):
        n, rest = _power_run(f)
        letter = "P" if isinstance(f, Parent) else "C"
        if L:
            power = "" if n == 1 else f"^{n}" if n < 10 else f"^{{{n}}}"
            head = rf"\mathbf{{{letter}}}{power}_{{{st.scope(f.scope)}}}"
        else:
            power = str(n).translate(_SUPER_DIGITS) if n > 1 else ""
            head = f"{letter}{power}_{st.scope(f.scope)}"
        return f"{head} {_render(rest, st, _PREFIX)}"
    if isinstance(f, Neighbor):
        if L:
            head = rf"\mathbf{{N}}_{{{st.scope(f.scope)}}}^{{{st.direction(f.direction)}}}"
        else:
            direction = st.direction(f.direction)
            if f.direction.name not in (None, "any"):
                direction = "{" + direction + "}"
            head = f"N_{st.scope(f.scope)}^{direction}"
        return f"{head} {_render(f.arg, st, _PREFIX)}"
    if isinstance(f, Always | Eventually):
        if L:
            op = r"\Box" if isinstance(f, Always) else r"\Diamond"
            head = f"{op}_{{{st.interval(f.interval)}}}"
        else:
            head = ("□" if isinstance(f, Always) else "◇") + "_" + st.interval(f.interval)
        return f"{head} {_render(f.arg, st, _PREFIX)}"
    if isinstance(f, Until):
        out = _render(f.operands[0], st, _PREFIX)
        for link, operand in zip(f.links, f.operands[1:], strict=True):
            rel = link.relation.latex if L else link.relation.symbol
            if L:
                window = "" if link.interval is None else f"_{{{st.interval(link.interval)}}}"
                op = rf"\sqcup^{{{rel}}}{window}"
            else:
                window = "" if link.interval is None else "_" + st.interval(link.interval)
                op = f"⊔{_superscript(rel)}{window}"
            out += f" {op} {_render(operand, st, _PREFIX)}"
        return out
    raise TypeError(f"not a GSTL formula: {f!r}")


def to_unicode(f: Formula) -> str:
    """The paper's notation for reports: ``C²∃ (hand ∧ N∃^⟨*,*,*⟩ cup)``, ``□_[t₁,t₂] …``."""
    return _render_bare(f, _Style(latex=False))


def to_latex(f: Formula) -> str:
    """LaTeX math (without ``$``): ``\\mathbf{C}^{2}_{\\exists} …``, ``\\Box_{[1,117]} …``."""
    return _render_bare(f, _Style(latex=True))


__all__ = ["parse", "to_text", "bound_text", "number_text", "to_unicode", "to_latex"]
