"""Allen's interval algebra: the 13 basic relations, converse and composition.

This module is the single table of interval algebra that every other part (monitor, mining,
SAT encoding, verifier) reads. Relations compare closed intervals by their endpoints as numbers:
``[1,75]`` *meets* ``[75,183]``; *overlaps* needs ``s1 < s2 < e1 < e2``. Measured boxes compare
with a tolerance ``tol``: endpoints closer than ``tol`` count as equal.
"""

from __future__ import annotations

import itertools
from enum import StrEnum
from functools import cache


class Allen(StrEnum):
    """A basic Allen relation, read "X <rel> Y". Values are the ASCII names of the text syntax."""

    BEFORE = "b"
    MEETS = "m"
    OVERLAPS = "o"
    STARTS = "s"
    DURING = "d"
    FINISHES = "f"
    EQUAL = "e"
    FINISHED_BY = "fi"
    CONTAINS = "di"
    STARTED_BY = "si"
    OVERLAPPED_BY = "oi"
    MET_BY = "mi"
    AFTER = "bi"

    @property
    def converse(self) -> Allen:
        return _CONVERSE[self]

    @property
    def symbol(self) -> str:
        """Paper notation for reports: b, m, o, ≡, and ⁻¹ for inverses."""
        if self is Allen.EQUAL:
            return "≡"
        if self.value.endswith("i"):
            return self.value[:-1] + "⁻¹"
        return self.value

    @property
    def latex(self) -> str:
        if self is Allen.EQUAL:
            return r"\equiv"
        if self.value.endswith("i"):
            return self.value[:-1] + "^{-1}"
        return self.value

    def __str__(self) -> str:
        return self.value


ALL: frozenset[Allen] = frozenset(Allen)

_CONVERSE: dict[Allen, Allen] = {
    Allen.BEFORE: Allen.AFTER,
    Allen.MEETS: Allen.MET_BY,
    Allen.OVERLAPS: Allen.OVERLAPPED_BY,
    Allen.STARTS: Allen.STARTED_BY,
    Allen.DURING: Allen.CONTAINS,
    Allen.FINISHES: Allen.FINISHED_BY,
    Allen.EQUAL: Allen.EQUAL,
}
_CONVERSE.update({v: k for k, v in list(_CONVERSE.items())})

#: Accepted spellings in the text syntax, besides the canonical values.
ALIASES: dict[str, Allen] = {
    **{r.value: r for r in Allen},
    "≡": Allen.EQUAL,
    "eq": Allen.EQUAL,
    "=": Allen.EQUAL,
    **{r.value[:-1] + "^-1": r for r in Allen if r.value.endswith("i")},
    **{r.value[:-1] + "-1": r for r in Allen if r.value.endswith("i")},
    **{r.value[:-1] + "⁻¹": r for r in Allen if r.value.endswith("i")},
}

#: The relations of Definition 3's Allen-until; the inverses swap the arguments.
UNTIL_RELATIONS: tuple[Allen, ...] = (
    Allen.BEFORE,
    Allen.OVERLAPS,
    Allen.DURING,
    Allen.EQUAL,
    Allen.MEETS,
    Allen.STARTS,
    Allen.FINISHES,
)


def _cmp(a: float, b: float, tol: float) -> int:
    if abs(a - b) <= tol:
        return 0
    return -1 if a < b else 1


def relation(x: tuple[float, float], y: tuple[float, float], tol: float = 0.0) -> Allen:
    """The basic relation of closed interval ``x`` to ``y`` (``x[0] <= x[1]``).

    With a tolerance several endpoint comparisons can be "equal" at once (intervals thinner
    than ``tol``); the rules are tried in converse pairs at one priority each, so
    ``relation(y, x) == relation(x, y).converse`` always holds.
    """
    xs, xe = x
    ys, ye = y
    ss, se = _cmp(xs, ys, tol), _cmp(xs, ye, tol)
    es, ee = _cmp(xe, ys, tol), _cmp(xe, ye, tol)
    if es < 0:
        return Allen.BEFORE
    if se > 0:
        return Allen.AFTER
    if ss == 0 and ee == 0:
        return Allen.EQUAL
    if es == 0 and ss < 0 and ee < 0:
        return Allen.MEETS
    if se == 0 and ss > 0 and ee > 0:
        return Allen.MET_BY
    if ss == 0:
        return Allen.STARTS if ee < 0 else Allen.STARTED_BY
    if ee == 0:
        return Allen.FINISHES if ss > 0 else Allen.FINISHED_BY
    if ss < 0:
        return Allen.OVERLAPS if ee < 0 else Allen.CONTAINS
    return Allen.DURING if ee < 0 else Allen.OVERLAPPED_BY


@cache
def composition_table() -> dict[tuple[Allen, Allen], frozenset[Allen]]:
    """``table[r1, r2]`` = the relations X→Z possible when X r1 Y and Y r2 Z.

    Generated once by enumerating every configuration of three proper intervals with endpoints
    in 0..5 (six endpoints realise every ordering), so it cannot carry a transcription error.
    """
    table: dict[tuple[Allen, Allen], set[Allen]] = {
        (a, b): set() for a in Allen for b in Allen
    }
    intervals = [(s, e) for s in range(6) for e in range(s + 1, 6)]
    for x, y, z in itertools.product(intervals, repeat=3):
        table[relation(x, y), relation(y, z)].add(relation(x, z))
    return {key: frozenset(value) for key, value in table.items()}


def compose(r1: Allen | frozenset[Allen], r2: Allen | frozenset[Allen]) -> frozenset[Allen]:
    """Composition of (disjunctive) relations."""
    left = frozenset([r1]) if isinstance(r1, Allen) else r1
    right = frozenset([r2]) if isinstance(r2, Allen) else r2
    table = composition_table()
    out: set[Allen] = set()
    for a in left:
        for b in right:
            out |= table[a, b]
    return frozenset(out)


def parse_relation(name: str) -> Allen:
    """An Allen relation from any accepted spelling; ``KeyError`` names the valid ones."""
    try:
        return ALIASES[name]
    except KeyError:
        valid = ", ".join(r.value for r in Allen)
        raise KeyError(f"unknown Allen relation {name!r} (expected one of {valid})") from None
