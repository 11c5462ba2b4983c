"""The linear algebra of the temporal check: expressions, named groups, eq. (smt pi), Allen.

Every constraint the encoder builds is a tree of :class:`Atom_` (``lin ≥ 0`` or ``lin = 0``)
under :class:`Conj` and :class:`Disj`, collected in named :class:`Group` s, the unit of unsat
cores. A group's :class:`Kind` says which rule of the model it states, so the planner and the
verdict read kinds, never the names' text.

The predicates of eq. (smt pi), with the design brief's corrections, over the interval [α, β] of
one occurrence of a term τ (β None: the occurrence persists)::

    π = τ at t          ⇔  α ≤ t ≤ β
    π = ¬τ at t         ⇔  t < α ∨ t > β
    π = □[t1,t2] τ      ⇔  α ≤ t1 ∧ t2 ≤ β
    π = □[t1,t2] ¬τ     ⇔  t2 < α ∨ t1 > β

Time is discrete: strict ``<`` means a gap of one time step (``tick``, one time unit unless the
verifier is given another).
"""

from __future__ import annotations

import enum
import itertools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from fractions import Fraction
from functools import cache

from gstl.space.allen import Allen, relation
from gstl.theory import Number


class Kind(enum.StrEnum):
    """The rule of the model a group states."""

    INIT = "init"  # the initial scene holds from the origin
    DURATION = "duration"  # a move's duration, overlap or hand-term length
    WINDOW = "window"  # a □ window is an interval; the hand term is the action
    SUPPORT = "support"  # a window reads one particular occurrence of its term
    CAUSAL = "causal"  # deletes end occurrences in the hand term, effects start after them
    ALLEN = "allen"  # the Allen relation of an until and its window
    BOUNDARY = "boundary"  # a term changes where its until says
    MODEL = "model"  # the timing model: effect after precondition, the ε extension
    AGENT = "agent"  # one agent's hand terms are ⊔ᵇ-ordered
    PSI = "psi"  # the task ψ: ◇ of the goals within its window, its □ conditions
    MAKESPAN = "makespan"  # every action completes by the deadline
    SPATIAL = "spatial"  # two occurrences that no layout has together must not overlap

    @property
    def causal(self) -> bool:
        """The group hinges on which occurrence supports a precondition, which other actions
        of a plan could change: its conflict is no nogood for the actions alone."""
        return self in (Kind.SUPPORT, Kind.CAUSAL)


# --------------------------------------------------------------------------- linear constraints


class Lin:
    """``const + Σ coef·var``: a linear expression over the schedule's time variables."""

    __slots__ = ("coefs", "const")

    def __init__(self, coefs: Mapping[str, Number] | None = None, const: Number = 0) -> None:
        self.coefs = {k: v for k, v in (coefs or {}).items() if v != 0}
        self.const = const

    @staticmethod
    def of(x: Lin | str | Number) -> Lin:
        if isinstance(x, Lin):
            return x
        if isinstance(x, str):
            return Lin({x: 1})
        return Lin({}, x)

    def __add__(self, other: Lin | str | Number) -> Lin:
        o = Lin.of(other)
        coefs = dict(self.coefs)
        for k, v in o.coefs.items():
            coefs[k] = coefs.get(k, 0) + v
        return Lin(coefs, self.const + o.const)

    def __neg__(self) -> Lin:
        return Lin({k: -v for k, v in self.coefs.items()}, -self.const)

    def __sub__(self, other: Lin | str | Number) -> Lin:
        return self + (-Lin.of(other))

    def value(self, values: Mapping[str, Number]) -> Number:
        return self.const + sum(v * values[k] for k, v in self.coefs.items())


@dataclass(frozen=True)
class Atom_:
    """``lin ≥ 0`` (or ``lin = 0`` when ``eq``)."""

    lin: Lin
    eq: bool = False


@dataclass(frozen=True)
class Conj:
    parts: tuple

@dataclass(frozen=True)
class Disj:
    parts: tuple


def ge(a: Lin | str | Number, b: Lin | str | Number, c: Number = 0) -> Atom_:
    """a ≥ b + c."""
    return Atom_(Lin.of(a) - Lin.of(b) - c)


def eq(a: Lin | str | Number, b: Lin | str | Number, c: Number = 0) -> Atom_:
    """a = b + c."""
    return Atom_(Lin.of(a) - Lin.of(b) - c, eq=True)


def conj(*parts) -> Conj:
    return Conj(tuple(parts))


def disj(*parts) -> Disj:
    return Disj(tuple(parts))


# --------------------------------------------------------------------------- eq. (smt pi)


def holds_at(alpha: Lin, beta: Lin | None, t: Lin) -> Conj:
    """π = τ at t ⇔ α ≤ t ≤ β (β None: the occurrence persists)."""
    return conj(ge(t, alpha)) if beta is None else conj(ge(t, alpha), ge(beta, t))


def not_at(alpha: Lin, beta: Lin | None, t: Lin, tick: Number = 1) -> Disj:
    """π = ¬τ at t ⇔ t < α ∨ t > β (corrected form; strict = one time step ``tick``)."""
    if beta is None:
        return disj(ge(alpha, t, tick))
    return disj(ge(alpha, t, tick), ge(t, beta, tick))


def always(alpha: Lin, beta: Lin | None, t1: Lin, t2: Lin) -> Conj:
    """π = □[t1,t2] τ ⇔ α ≤ t1 ∧ t2 ≤ β."""
    return conj(ge(t1, alpha)) if beta is None else conj(ge(t1, alpha), ge(beta, t2))


def always_not(alpha: Lin, beta: Lin | None, t1: Lin, t2: Lin, tick: Number = 1) -> Disj:
    """π = □[t1,t2] ¬τ ⇔ t2 < α ∨ t1 > β (corrected form)."""
    if beta is None:
        return disj(ge(alpha, t2, tick))
    return disj(ge(alpha, t2, tick), ge(t1, beta, tick))


# --------------------------------------------------------------------------- Allen as inequalities


@cache
def _sample(rel: Allen) -> tuple[tuple[int, int], tuple[int, int]]:
    """Two proper intervals standing in ``rel`` (read off the one Allen table)."""
    spans = [(s, e) for s in range(6) for e in range(s + 1, 6)]
    for x, y in itertools.product(spans, repeat=2):
        if relation(x, y) is rel:
            return x, y
    raise AssertionError(rel)


def _sign(a: int, b: int) -> int:
    return (a > b) - (a < b)


def allen_constraints(rel: Allen, w1: tuple[Lin, Lin], w2: tuple[Lin, Lin],
                      tick: Number = 1) -> list[Atom_]:
    """The endpoint (in)equalities of ``w1 rel w2`` in discrete time (< means one step)."""
    (l1, h1), (l2, h2) = _sample(rel)
    out: list[Atom_] = []
    for (p, q), (sp, sq) in (((w1[0], w2[0]), (l1, l2)), ((w1[0], w2[1]), (l1, h2)),
                             ((w1[1], w2[0]), (h1, l2)), ((w1[1], w2[1]), (h1, h2))):
        s = _sign(sp, sq)
        out.append(eq(p, q) if s == 0 else ge(q, p, tick) if s < 0 else ge(p, q, tick))
    return out


def until_window(rel: Allen, w1: tuple[Lin, Lin], w2: tuple[Lin, Lin]) -> tuple[Lin, Lin]:
    """[α, β] of ``w1 ⊔^rel_[α,β] w2``: the windows' common part, or for b/b⁻¹ the gap's ends
    (the paper's a′₃ ⊔ᵇ_[13,14] a′₂ for a′₃ = [2,13], a′₂ = [14,25])."""
    (l1, h1), (l2, h2) = _sample(rel)
    ends = {l1: w1[0], h1: w1[1], l2: w2[0], h2: w2[1]}
    if rel is Allen.BEFORE:
        return w1[1], w2[0]
    if rel is Allen.AFTER:
        return w2[1], w1[0]
    return ends[max(l1, l2)], ends[min(h1, h2)]


def boundary_points(rel: Allen) -> tuple[tuple[bool, bool], tuple[bool, bool]]:
    """Per window, whether its (start, end) lies inside the other window: there the term must
    change exactly (¬τ just before its start / just after its end), Algorithm 4's boundary
    conditions generalised to every relation."""
    (l1, h1), (l2, h2) = _sample(rel)

    def inside(lo: int, hi: int, ol: int, oh: int) -> tuple[bool, bool]:
        return ol < lo <= oh, ol <= hi < oh

    return inside(l1, h1, l2, h2), inside(l2, h2, l1, h1)



@dataclass(frozen=True)
class Group:
    """One named constraint of the encoding; the unit of unsat cores."""

    name: str
    formula: object
    labels: frozenset[str]
    kind: Kind


def separation(name: str, spans: Iterable[tuple[Lin, Lin | None]], labels: Iterable[str],
               tick: Number = 1) -> Group | None:
    """"Not all of these intervals at once": one of them ends before another starts. None when
    no timing can separate them (fewer than two, or none of them ever ends)."""
    spans = list(spans)
    apart = [ge(b[0], a[1], tick) for a in spans for b in spans
             if a is not b and a[1] is not None]
    if len(spans) < 2 or not apart:
        return None
    return Group(name, disj(*apart), frozenset(labels), Kind.SPATIAL)


def number_of(value: Number | float) -> Number:
    """An exact number: floats through their decimal text, whole fractions as int."""
    if isinstance(value, float):
        value = Fraction(str(value))
    if isinstance(value, Fraction) and value.denominator == 1:
        return int(value)
    return value


def show(x: Number) -> str:
    if isinstance(x, Fraction):
        return str(int(x)) if x.denominator == 1 else f"{float(x):g}"
    return str(x)


def show_lin(lin: Lin) -> str:
    parts = [k.split(".", 1)[-1] if c == 1 else f"{show(c)}·{k.split('.', 1)[-1]}"
             for k, c in lin.coefs.items()]
    if lin.const or not parts:
        parts.append(show(lin.const))
    return "+".join(parts)
