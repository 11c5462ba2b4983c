"""The GSTL abstract syntax (Definition 2 of the paper): immutable, hashable dataclasses.

Spatial terms τ ::= μ | empty | ¬τ | τ∧τ | τ∨τ | P_A τ | C_A τ | N_A^⟨Rx,Ry,Rz⟩ τ
Formulas    φ ::= τ | ¬φ | φ∧φ | φ∨φ | □_I φ | ◇_I φ | φ ⊔^R_I φ ⊔^R_I φ …

The Boolean connectives are shared by terms and formulas: a formula is a *spatial term* exactly
when it contains no temporal operator (:func:`is_spatial`). ``A`` in the spatial operators is a
:class:`Quant` (∃ or ∀ over the related nodes) or a :class:`NodeSet` of node ids. Interval bounds
are linear expressions over named temporal parameters (:class:`Bound`), so a formula can be
parametric and be instantiated with values.

Text syntax and printing live in :mod:`gstl.logic.syntax`; ``str(formula)`` gives the text back.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from enum import StrEnum
from fractions import Fraction

from gstl.space.allen import Allen
from gstl.space.directions import ANY, DIRECTIONS, Direction

Number = int | Fraction


def _num(value: float | int | Fraction) -> Number:
    """Exact numbers keep parse/print round trips exact; floats enter as their decimal text."""
    if isinstance(value, bool):
        raise TypeError("a bound is not a boolean")
    if isinstance(value, int):
        return value
    frac = Fraction(str(value)) if isinstance(value, float) else Fraction(value)
    return int(frac) if frac.denominator == 1 else frac


# --------------------------------------------------------------------------- interval bounds


@dataclass(frozen=True, order=True)
class Bound:
    """``const + Σ coef·param``: a number (no terms) or a parametric bound such as ``t_i0+c_i+5``.

    ``terms`` is sorted by parameter name and never holds a zero coefficient, so equal bounds are
    equal objects.
    """

    const: Number = 0
    terms: tuple[tuple[str, Number], ...] = ()

    @staticmethod
    def of(value: Bound | str | float | int | Fraction) -> Bound:
        if isinstance(value, Bound):
            return value
        if isinstance(value, str):
            return Bound(0, ((value, 1),))
        return Bound(_num(value))

    @staticmethod
    def make(const: float | int | Fraction, terms: Mapping[str, float | int | Fraction]) -> Bound:
        clean = tuple(sorted((k, _num(v)) for k, v in terms.items() if v != 0))
        return Bound(_num(const), clean)

    @property
    def is_number(self) -> bool:
        return not self.terms

    @property
    def parameters(self) -> frozenset[str]:
        return frozenset(name for name, _ in self.terms)

    def __add__(self, other: Bound | float | int) -> Bound:
        other = Bound.of(other)
        coefs = dict(self.terms)
        for name, coef in other.terms:
            coefs[name] = coefs.get(name, 0) + coef
        return Bound.make(self.const + other.const, coefs)

    def __neg__(self) -> Bound:
        return Bound.make(-self.const, {k: -v for k, v in self.terms})

    def __sub__(self, other: Bound | float | int) -> Bound:
        return self + (-Bound.of(other))

    def substitute(self, values: Mapping[str, Bound | float | int | Fraction]) -> Bound:
        out = Bound(self.const)
        for name, coef in self.terms:
            if name in values:
                value = Bound.of(values[name])
                out = out + Bound.make(value.const * coef, {k: v * coef for k, v in value.terms})
            else:
                out = out + Bound.make(0, {name: coef})
        return out

    def __str__(self) -> str:
        from gstl.logic.syntax import bound_text

        return bound_text(self)

    def value(self) -> Number:
        if self.terms:
            raise ValueError(f"bound {self} still has parameters {sorted(self.parameters)}")
        return self.const


@dataclass(frozen=True)
class Interval:
    """A closed interval ``[lo, hi]`` of time; numeric intervals must have ``lo <= hi``."""

    lo: Bound
    hi: Bound

    def __post_init__(self) -> None:
        object.__setattr__(self, "lo", Bound.of(self.lo))
        object.__setattr__(self, "hi", Bound.of(self.hi))
        if self.lo.is_number and self.hi.is_number and self.lo.const > self.hi.const:
            raise ValueError(f"reversed interval [{self.lo}, {self.hi}]: lower bound above upper")

    @property
    def parameters(self) -> frozenset[str]:
        return self.lo.parameters | self.hi.parameters

    def __str__(self) -> str:
        return f"[{self.lo}, {self.hi}]"

    @property
    def is_numeric(self) -> bool:
        return self.lo.is_number and self.hi.is_number

    def substitute(self, values: Mapping[str, Bound | float | int | Fraction]) -> Interval:
        return Interval(self.lo.substitute(values), self.hi.substitute(values))


# --------------------------------------------------------------------------- spatial operators


class Quant(StrEnum):
    """The ∃/∀ readings of P_A, C_A, N_A: over all related nodes, some or every one."""

    EXISTS = "E"
    FORALL = "A"


@dataclass(frozen=True)
class NodeSet:
    """An explicit node set A of the spatial operators, by node id (e.g. ``cup_1``)."""

    nodes: frozenset[str]

    def __post_init__(self) -> None:
        object.__setattr__(self, "nodes", frozenset(self.nodes))
        if not self.nodes:
            raise ValueError("an explicit node set needs at least one node")


Scope = Quant | NodeSet


@dataclass(frozen=True)
class Neighbourhood:
    """The ⟨Rx,Ry,Rz⟩ of a neighbour operator: a named direction or one relation set per axis.

    ``name`` is ``left``…``top`` for the six shorthands, ``any`` for ⟨*,*,*⟩, or ``None`` for an
    explicit triple. Equality is structural: ``left`` and its spelled-out triple differ as syntax
    but :attr:`relations` agree.
    """

    name: str | None = None
    axes: tuple[frozenset[Allen], frozenset[Allen], frozenset[Allen]] | None = None

    def __post_init__(self) -> None:
        if (self.name is None) == (self.axes is None):
            raise ValueError("a neighbourhood is either a named direction or an explicit triple")
        if self.name is not None and self.name != "any" and self.name not in DIRECTIONS:
            raise ValueError(
                f"unknown direction {self.name!r} (expected one of any, {', '.join(DIRECTIONS)})"
            )
        if self.axes is not None:
            axes = tuple(frozenset(a) for a in self.axes)
            if len(axes) != 3 or not all(axes):
                raise ValueError("an explicit direction has three non-empty relation sets")
            object.__setattr__(self, "axes", axes)
            if axes == ANY:  # ⟨*,*,*⟩ has one spelling, so parse(print(f)) == f
                object.__setattr__(self, "axes", None)
                object.__setattr__(self, "name", "any")

    @property
    def relations(self) -> Direction:
        if self.name == "any":
            return ANY
        if self.name is not None:
            return DIRECTIONS[self.name]
        assert self.axes is not None
        return self.axes


# --------------------------------------------------------------------------- the formula nodes


class Formula:
    """Base of every node. ``str()`` prints the ASCII text syntax."""

    __slots__ = ()

    def children(self) -> tuple[Formula, ...]:
        return ()

    def __str__(self) -> str:
        from gstl.logic.syntax import to_text

        return to_text(self)

    def walk(self) -> Iterator[Formula]:
        yield self
        for child in self.children():
            yield from child.walk()

    # Python operators as a thin convenience layer.
    def __and__(self, other: Formula) -> And:
        return And(self, other)

    def __or__(self, other: Formula) -> Or:
        return Or(self, other)

    def __invert__(self) -> Not:
        return Not(self)


@dataclass(frozen=True, repr=True)
class Atom(Formula):
    """An atomic predicate μ: a node's type or category (``cup``, ``tool``, ``hand``)."""

    name: str


@dataclass(frozen=True)
class Empty(Formula):
    """``empty``: satisfied by no node, so ``N_E^left empty`` states there is no such neighbour."""


@dataclass(frozen=True)
class Not(Formula):
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True)
class And(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True)
class Or(Formula):
    left: Formula
    right: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.left, self.right)


@dataclass(frozen=True)
class Parent(Formula):
    """P_A τ: τ holds at the parent(s) of the current node."""

    scope: Scope
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True)
class Child(Formula):
    """C_A τ: τ holds at the children of the current node; C²∃ is two nested ∃-children."""

    scope: Scope
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True)
class Neighbor(Formula):
    """N_A^⟨Rx,Ry,Rz⟩ τ: some/every neighbour u with τ, where *the current node* stands in
    ⟨Rx,Ry,Rz⟩ to u ("cup & N_E^top plate" = the cup is on top of a plate; design brief)."""

    scope: Scope
    direction: Neighbourhood
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True)
class Always(Formula):
    """□_I φ."""

    interval: Interval
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True)
class Eventually(Formula):
    """◇_I φ (= ¬□_I¬φ)."""

    interval: Interval
    arg: Formula

    def children(self) -> tuple[Formula, ...]:
        return (self.arg,)


@dataclass(frozen=True)
class UntilLink:
    """One ⊔^R_I between two neighbouring operands of an :class:`Until` chain."""

    relation: Allen
    interval: Interval | None = None


@dataclass(frozen=True)
class Until(Formula):
    """The Allen-until chain φ₀ ⊔^R₁_I₁ φ₁ ⊔^R₂_I₂ φ₂ …: each neighbouring pair stands in its
    relation with its window. A binary until is the two-operand case; the paper's action
    primitives (precondition ⊔ᵒ hand ⊔ᵒ effect) are three-operand chains."""

    operands: tuple[Formula, ...]
    links: tuple[UntilLink, ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "operands", tuple(self.operands))
        object.__setattr__(self, "links", tuple(self.links))
        if len(self.operands) < 2 or len(self.links) != len(self.operands) - 1:
            raise ValueError("an until chain has n >= 2 operands and n-1 links")

    def children(self) -> tuple[Formula, ...]:
        return self.operands

    def pairs(self) -> Iterator[tuple[Formula, UntilLink, Formula]]:
        for k, link in enumerate(self.links):
            yield self.operands[k], link, self.operands[k + 1]


# --------------------------------------------------------------------------- helpers


TEMPORAL = (Always, Eventually, Until)


def is_spatial(formula: Formula) -> bool:
    """A spatial term: no temporal operator anywhere inside."""
    return not any(isinstance(node, TEMPORAL) for node in formula.walk())


def intervals(formula: Formula) -> Iterator[Interval]:
    for node in formula.walk():
        if isinstance(node, Always | Eventually):
            yield node.interval
        elif isinstance(node, Until):
            for link in node.links:
                if link.interval is not None:
                    yield link.interval


def parameters(formula: Formula) -> frozenset[str]:
    """The temporal parameters a parametric formula still has."""
    out: set[str] = set()
    for interval in intervals(formula):
        out |= interval.parameters
    return frozenset(out)


def instantiate(formula: Formula, values: Mapping[str, Bound | float | int | Fraction]) -> Formula:
    """Replace temporal parameters by values (numbers or other bounds)."""

    def go(node: Formula) -> Formula:
        if isinstance(node, Not):
            return Not(go(node.arg))
        if isinstance(node, And):
            return And(go(node.left), go(node.right))
        if isinstance(node, Or):
            return Or(go(node.left), go(node.right))
        if isinstance(node, Always):
            return Always(node.interval.substitute(values), go(node.arg))
        if isinstance(node, Eventually):
            return Eventually(node.interval.substitute(values), go(node.arg))
        if isinstance(node, Until):
            links = tuple(
                UntilLink(link.relation, None if link.interval is None
                          else link.interval.substitute(values))
                for link in node.links
            )
            return Until(tuple(go(op) for op in node.operands), links)
        return node  # spatial terms carry no temporal parameters

    return go(formula)


def atoms(formula: Formula) -> frozenset[str]:
    return frozenset(node.name for node in formula.walk() if isinstance(node, Atom))


# Convenience constructors in the paper's words ------------------------------------------------

E = Quant.EXISTS
FORALL = Quant.FORALL


def child2(term: Formula) -> Child:
    """C²∃ τ, the prefix of every mined term (root → category → object)."""
    return Child(E, Child(E, term))


def near(subject: str | Formula, direction: str, obj: str | Formula) -> And:
    """``subject ∧ N∃^direction obj``: subject is <direction> of obj."""
    s = Atom(subject) if isinstance(subject, str) else subject
    o = Atom(obj) if isinstance(obj, str) else obj
    return And(s, Neighbor(E, Neighbourhood(name=direction), o))


def interval(lo: Bound | str | float | int, hi: Bound | str | float | int) -> Interval:
    return Interval(Bound.of(lo), Bound.of(hi))


__all__ = [
    "Bound", "Interval", "Quant", "NodeSet", "Neighbourhood", "Formula", "Atom", "Empty", "Not",
    "And", "Or", "Parent", "Child", "Neighbor", "Always", "Eventually", "UntilLink", "Until",
    "is_spatial", "parameters", "instantiate", "atoms", "child2", "near", "interval", "E",
    "FORALL",
]
