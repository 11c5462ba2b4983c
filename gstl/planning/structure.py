"""What the PDDL texts of a ground task tell the proposer about its names.

``gstl import-pddl`` keeps each name's PDDL text: ``pddl_atom(at_ball1_rooma, "(at ball1
rooma)")``, ``pddl_action(pick_ball1_rooma_left, "(pick ball1 rooma left)")``. A term's predicate
(``at``) lets :mod:`gstl.planning.landmarks` group preconditions into disjunctive landmarks ("the
ball is in one of the grippers"); an action's arguments are the objects it acts on, which
:mod:`gstl.planning.symmetry` needs. Theories written by hand have no such texts, and then
nothing here applies.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

import clingo

from gstl.theory import DomainTheory

_TOKEN = re.compile(r"\(\s*[^\s()]+|[^\s()]+")


def pddl_texts(extra: Iterable[str], name: str) -> dict[str, str]:
    """The ``name(Key, "text")`` facts among a theory's extra facts, as key → text."""
    out: dict[str, str] = {}
    for fact in extra:
        if fact.startswith(name + "("):
            symbol = clingo.parse_term(fact.rstrip("."))
            key, text = symbol.arguments
            out[key.string if key.type == clingo.SymbolType.String else str(key)] = text.string
    return out


def heads(text: str) -> list[str]:
    """The names in head position: ["at"] for "(at b r)", ["not", "at"] for "(not (at b r))"."""
    return [tok[1:].strip() for tok in _TOKEN.findall(text) if tok.startswith("(")]


def arguments(text: str) -> list[str]:
    """The object tokens of "(pick ball1 rooma left)" or "(not (at ball1 rooma))"."""
    return [tok for tok in _TOKEN.findall(text) if not tok.startswith("(")]


def swap_objects(text: str, o: str, p: str) -> str:
    """The text with objects o and p exchanged (heads are left alone)."""
    def swap(match: re.Match[str]) -> str:
        tok = match.group(0)
        if tok.startswith("("):
            return tok
        return p if tok == o else o if tok == p else tok

    return _TOKEN.sub(swap, text)


def term_predicates(theory: DomainTheory) -> dict[str, str]:
    """Each term's PDDL predicate ("at"; "not at" for a complement), where it has a text."""
    out = {}
    for term, text in pddl_texts(theory.extra, "pddl_atom").items():
        names = heads(text)
        if term in theory.terms and names:
            out[term] = " ".join(names)
    return out
