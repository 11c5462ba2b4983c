"""Consistency of a domain theory (Definition 4): every pair of formulas can hold together.

Each formula becomes linear real constraints over its temporal parameters (pySMT, solved by z3):
every term occurrence □[lo,hi]τ (or ◇[lo,hi]τ, a point in [lo,hi]) gets an interval, ordered
lo ≤ hi and not before time 0; an Allen-until link adds its relation on the operands' endpoints
(o: lo1 < lo2 < hi1 < hi2, window [α,β] = [lo2, hi1]; the other relations by their endpoint
definition); an action's learned bounds restrict the hand term's length and both windows. Two
occurrences of terms that cannot hold at the same moment must not meet in time.

Parameters are the formula's own (every occurrence of an action is a fresh instance of its
schema), except those a pair is told to share: the miner checks two actions that start from the
same situation — the same precondition run and the same hand run of one agent — with t1…t4, α1,
β1 shared, and every action with its learned bounds, so that two actions whose effects exclude
each other after the same hand run, or whose bounds on the shared windows disagree, are
reported. With fresh parameters and no bounds two formulas can always be placed apart in time,
and the check could never fail. A pair is inconsistent when the two formulas force exclusive
terms to overlap — through fixed numbers, bounds, shared parameters, or a formula that
contradicts itself.

Which terms exclude each other is read off the shared direction table: for objects whose type
has a single instance in the demonstrations, "a is left of b" and "a is on top of b" cannot hold
together (some axis admits no common relation), nor "a is left of b" and "a is left of empty".
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction

from pysmt.shortcuts import GE, LE, LT, And, Equals, Or, Plus, Real, Solver, Symbol, Times
from pysmt.typing import REAL

from gstl.logic.ast import Always, Bound, Eventually, Formula, Until, is_spatial
from gstl.logic.ast import And as GAnd
from gstl.mining.terms import ANY, Shape, describe
from gstl.smt import z3_section
from gstl.space.allen import Allen
from gstl.space.directions import DIRECTIONS
from gstl.theory import Number


@dataclass(frozen=True)
class Bounds:
    """Learned bounds of an action formula: hand-term length and the two overlap windows."""

    hand: tuple[Number, Number] | None = None
    windows: tuple[tuple[Number, Number] | None, tuple[Number, Number] | None] = (None, None)


@dataclass
class _Occurrence:
    term: Formula
    lo: object
    hi: object


@dataclass
class _Encoding:
    occurrences: list[_Occurrence] = field(default_factory=list)
    constraints: list[object] = field(default_factory=list)


class UnsupportedFormula(ValueError):
    """The consistency check covers Always, Eventually, conjunction and Allen-until chains."""


@dataclass(frozen=True)
class _Tag:
    """Whose parameters: formula ``index``'s own, except the ``shared`` names (one unknown for
    every formula of the check)."""

    index: str
    shared: frozenset[str] = frozenset()

    def __str__(self) -> str:
        return self.index

    def symbol(self, name: str) -> object:
        return Symbol(f"{name}@{'shared' if name in self.shared else self.index}", REAL)


def _bound(b: Bound, tag: _Tag) -> object:
    parts = [Real(Fraction(b.const))]
    for name, coef in b.terms:
        parts.append(Times(Real(Fraction(coef)), tag.symbol(name)))
    return parts[0] if len(parts) == 1 else Plus(parts)


def _encode(f: Formula, tag: _Tag, enc: _Encoding, counter: list[int]) -> tuple[object, object]:
    """Constraints for ``f`` at time 0; returns the interval of its (last) occurrence."""
    if is_spatial(f):
        zero = Real(0)
        enc.occurrences.append(_Occurrence(f, zero, zero))
        return zero, zero
    if isinstance(f, Always | Eventually) and is_spatial(f.arg):
        lo, hi = _bound(f.interval.lo, tag), _bound(f.interval.hi, tag)
        enc.constraints += [LE(lo, hi), GE(lo, Real(0))]
        if isinstance(f, Eventually):
            counter[0] += 1
            point = Symbol(f"point{counter[0]}@{tag}", REAL)
            enc.constraints += [LE(lo, point), LE(point, hi)]
            lo = hi = point
        enc.occurrences.append(_Occurrence(f.arg, lo, hi))
        return lo, hi
    if isinstance(f, GAnd):
        _encode(f.left, tag, enc, counter)
        return _encode(f.right, tag, enc, counter)
    if isinstance(f, Until):
        spans = [_encode(op, tag, enc, counter) for op in f.operands]
        for k, link in enumerate(f.links):
            (lo1, hi1), (lo2, hi2) = spans[k], spans[k + 1]
            enc.constraints.append(_allen(link.relation, lo1, hi1, lo2, hi2))
            if link.interval is not None and link.relation is Allen.OVERLAPS:
                enc.constraints += [Equals(_bound(link.interval.lo, tag), lo2),
                                    Equals(_bound(link.interval.hi, tag), hi1)]
        return spans[-1]
    raise UnsupportedFormula(f"the consistency check does not handle {f}")


def _allen(rel: Allen, s1, e1, s2, e2) -> object:
    """Endpoint constraints of ``[s1,e1] rel [s2,e2]`` (closed intervals, as numbers)."""
    eq = Equals
    table = {
        Allen.BEFORE: And(LT(e1, s2)),
        Allen.MEETS: And(eq(e1, s2), LT(s1, e1), LT(s2, e2)),
        Allen.OVERLAPS: And(LT(s1, s2), LT(s2, e1), LT(e1, e2)),
        Allen.STARTS: And(eq(s1, s2), LT(e1, e2)),
        Allen.DURING: And(LT(s2, s1), LT(e1, e2)),
        Allen.FINISHES: And(LT(s2, s1), eq(e1, e2)),
        Allen.EQUAL: And(eq(s1, s2), eq(e1, e2)),
    }
    if rel in table:
        return table[rel]
    return _allen(rel.converse, s2, e2, s1, e1)


# --------------------------------------------------------------------------- exclusive terms


def _claim(shape: Shape) -> tuple[str, str, tuple] | None:
    """A pair term as "relation(a, b) ∈ sets", oriented so that a < b by name."""
    if shape.obj is None or shape.direction in (None, ANY) or shape.is_general:
        return None
    sets = DIRECTIONS[shape.direction]
    if shape.subject <= shape.obj:
        return shape.subject, shape.obj, sets
    return shape.obj, shape.subject, tuple(frozenset(r.converse for r in s) for s in sets)


def exclusive(a: Formula, b: Formula, single: Iterable[str]) -> bool:
    """Terms that cannot hold at the same moment (types in ``single`` have one instance)."""
    single = frozenset(single)
    sa, sb = describe(a), describe(b)
    if sa is None or sb is None or sa.is_general or sb.is_general:
        return False
    ca, cb = _claim(sa), _claim(sb)
    if ca and cb:
        if ca[:2] != cb[:2] or ca[0] == ca[1] or not {ca[0], ca[1]} <= single:
            return False
        return any(not (x & y) for x, y in zip(ca[2], cb[2], strict=True))
    for pair, empty in ((sa, sb), (sb, sa)):
        if pair.obj is not None and empty.obj is None and empty.direction not in (None, ANY):
            claim = _claim(pair)
            if claim is None or empty.subject not in single or pair.subject == pair.obj:
                continue
            sets = DIRECTIONS[pair.direction]
            if pair.subject == empty.subject and all(
                    s <= d for s, d in zip(sets, DIRECTIONS[empty.direction], strict=True)):
                return True
            if pair.obj == empty.subject and all(
                    frozenset(r.converse for r in s) <= d
                    for s, d in zip(sets, DIRECTIONS[empty.direction], strict=True)):
                return True
    return False


# --------------------------------------------------------------------------- the check


def _bounds_constraints(f: Formula, bounds: Bounds | None, tag: _Tag) -> list[object]:
    if bounds is None or not isinstance(f, Until) or len(f.operands) != 3:
        return []
    out = []
    hand = f.operands[1]
    if bounds.hand is not None and isinstance(hand, Always):
        length = Plus(_bound(hand.interval.hi, tag), Times(Real(-1), _bound(hand.interval.lo,
                                                                               tag)))
        out += [GE(length, Real(Fraction(bounds.hand[0]))),
                LE(length, Real(Fraction(bounds.hand[1])))]
    for link, window in zip(f.links, bounds.windows, strict=True):
        if window is None or link.interval is None:
            continue
        length = Plus(_bound(link.interval.hi, tag),
                      Times(Real(-1), _bound(link.interval.lo, tag)))
        out += [GE(length, Real(Fraction(window[0]))), LE(length, Real(Fraction(window[1])))]
    return out


def satisfiable(formulas: Sequence[Formula], bounds: Sequence[Bounds | None] | None = None,
                single: Iterable[str] = (), solver: str = "z3",
                shared: Iterable[str] = ()) -> bool:
    """Can all ``formulas`` hold together, each with its own parameters except those named in
    ``shared`` (the same unknown in every formula)?"""
    return z3_section(_satisfiable, formulas, bounds, single, solver, frozenset(shared))


def _satisfiable(formulas: Sequence[Formula], bounds: Sequence[Bounds | None] | None,
                 single: Iterable[str], solver: str, shared: frozenset[str]) -> bool:
    bounds = list(bounds) if bounds is not None else [None] * len(formulas)
    single = frozenset(single)
    enc = _Encoding()
    counter = [0]
    for i, (f, b) in enumerate(zip(formulas, bounds, strict=True)):
        tag = _Tag(str(i), shared)
        _encode(f, tag, enc, counter)
        enc.constraints += _bounds_constraints(f, b, tag)
    for x, y in itertools.combinations(enc.occurrences, 2):
        if exclusive(x.term, y.term, single):
            enc.constraints.append(Or(LT(x.hi, y.lo), LT(y.hi, x.lo)))
    with Solver(name=solver, logic="QF_LRA") as s:
        for c in enc.constraints:
            s.add_assertion(c)
        return bool(s.solve())


def inconsistent_pairs(formulas: Mapping[str, Formula],
                       bounds: Mapping[str, Bounds] | None = None,
                       single: Iterable[str] = (),
                       shared: Mapping[tuple[str, str], Iterable[str]] | None = None
                       ) -> list[tuple[str, str]]:
    """Definition 4: the pairs (and self-pairs) of named formulas that cannot hold together;
    ``shared[(a, b)]``: the parameters formulas a and b have in common."""
    bounds = bounds or {}
    shared = shared or {}
    single = frozenset(single)
    names = sorted(formulas)
    bad: list[tuple[str, str]] = []
    alone = {n: satisfiable([formulas[n]], [bounds.get(n)], single) for n in names}
    bad += [(n, n) for n in names if not alone[n]]
    for a, b in itertools.combinations(names, 2):
        if not (alone[a] and alone[b]):
            continue
        if not satisfiable([formulas[a], formulas[b]], [bounds.get(a), bounds.get(b)], single,
                           shared=shared.get((a, b), ())):
            bad.append((a, b))
    return bad
