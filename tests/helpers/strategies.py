"""Hypothesis strategies for random GSTL values, shared by the syntax, monitor and planner tests.

Size is controlled by ``max_leaves`` (the number of atoms/empties in a term or formula). The
defaults draw from the table-setting vocabulary so that random formulas also mean something on
the bundled frame tables; ``weird_names=True`` adds names that need quoting in the text syntax.

    from tests.helpers.strategies import formulas, spatial_terms
    @given(formulas(max_leaves=6, parametric=False, max_time=20))
"""

from __future__ import annotations

from collections.abc import Sequence
from fractions import Fraction

from hypothesis import strategies as st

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
    Until,
    UntilLink,
)
from gstl.space.allen import Allen
from gstl.space.directions import DIRECTIONS

TABLE_SETTING = ("cup", "plate", "fork", "spoon", "hand", "table", "tool", "body_part",
                 "furniture", "scene")
PARAMETERS = ("t1", "t2", "alpha1", "beta1", "c_i", "t_i0", "d_i", "e1", "epsilon")
NODES = ("cup_1", "plate_2", "fork_1", "hand_0", "1")

# Names the printer must quote: keywords, capitals, spaces, quotes, backslashes, non-ASCII.
_WEIRD = st.sampled_from(["empty", "not", "Cup", "U", "body part", 'say "hi"', "a\\b", "ñame",
                          "", "E", "x-y", "#c"])


def names(pool: Sequence[str] = TABLE_SETTING, weird: bool = False) -> st.SearchStrategy[str]:
    out = st.sampled_from(list(pool))
    return st.one_of(out, _WEIRD, st.text(max_size=4)) if weird else out


def numbers(max_abs: int = 50, fractions: bool = True) -> st.SearchStrategy[int | Fraction]:
    ints = st.integers(-max_abs, max_abs)
    if not fractions:
        return ints
    frac = st.builds(lambda n, d: Fraction(n, d), st.integers(-4 * max_abs, 4 * max_abs),
                     st.sampled_from([2, 3, 4, 5, 8, 10, 7]))
    return st.one_of(ints, frac).map(lambda v: int(v) if Fraction(v).denominator == 1 else v)


def bounds(params: Sequence[str] = PARAMETERS, max_terms: int = 3,
           weird_names: bool = False) -> st.SearchStrategy[Bound]:
    """Linear bounds ``const + Σ coef·param`` (coefficients may be negative or fractional)."""
    coef = st.one_of(st.just(1), st.just(-1), numbers(5)).filter(lambda c: c != 0)
    terms = st.dictionaries(names(params, weird_names), coef, max_size=max_terms)
    return st.builds(Bound.make, numbers(), terms)


def numeric_intervals(max_time: int = 50, fractions: bool = False
                      ) -> st.SearchStrategy[Interval]:
    """Numeric intervals ``[lo, hi]`` with ``0 <= lo <= hi <= max_time``."""
    point = st.integers(0, max_time) if not fractions else st.builds(
        lambda n, d: Fraction(n, d), st.integers(0, 4 * max_time), st.just(4)).map(
        lambda v: min(v, max_time))
    return st.tuples(point, point).map(lambda p: Interval(Bound.of(min(p)), Bound.of(max(p))))


def intervals(parametric: bool = True, max_time: int = 50,
              weird_names: bool = False) -> st.SearchStrategy[Interval]:
    numeric = numeric_intervals(max_time, fractions=parametric)
    if not parametric:
        return numeric

    def ordered(lo: Bound, hi: Bound) -> Interval:
        if lo.is_number and hi.is_number and lo.const > hi.const:
            lo, hi = hi, lo
        return Interval(lo, hi)

    b = bounds(weird_names=weird_names)
    return st.one_of(numeric, st.builds(ordered, b, b))


def scopes(weird_names: bool = False) -> st.SearchStrategy[Quant | NodeSet]:
    nodes = st.frozensets(names(NODES, weird_names), min_size=1, max_size=3)
    return st.one_of(st.sampled_from(list(Quant)), st.builds(NodeSet, nodes))


_RELATION_SETS = st.frozensets(st.sampled_from(list(Allen)), min_size=1)


def neighbourhoods(named_only: bool = False) -> st.SearchStrategy[Neighbourhood]:
    named = st.sampled_from([*DIRECTIONS, "any"]).map(lambda n: Neighbourhood(name=n))
    if named_only:
        return named
    triple = st.tuples(_RELATION_SETS, _RELATION_SETS, _RELATION_SETS).map(
        lambda axes: Neighbourhood(axes=axes))
    return st.one_of(named, triple)


def spatial_terms(
    max_leaves: int = 8,
    atoms: Sequence[str] = TABLE_SETTING,
    *,
    weird_names: bool = False,
    node_sets: bool = True,
    named_directions_only: bool = False,
) -> st.SearchStrategy[Formula]:
    """Random spatial terms (no temporal operator) with at most ``max_leaves`` leaves."""
    scope = scopes(weird_names) if node_sets else st.sampled_from(list(Quant))
    leaves = st.one_of(st.builds(Atom, names(atoms, weird_names)), st.just(Empty()))

    def extend(inner: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        return st.one_of(
            st.builds(Not, inner),
            st.builds(And, inner, inner),
            st.builds(Or, inner, inner),
            st.builds(Parent, scope, inner),
            st.builds(Child, scope, inner),
            st.builds(Neighbor, scope, neighbourhoods(named_directions_only), inner),
        )

    return st.recursive(leaves, extend, max_leaves=max_leaves)


def formulas(
    max_leaves: int = 8,
    atoms: Sequence[str] = TABLE_SETTING,
    *,
    parametric: bool = True,
    max_time: int = 50,
    relations: Sequence[Allen] = tuple(Allen),
    max_chain: int = 3,
    optional_windows: bool = True,
    term_leaves: int = 3,
    weird_names: bool = False,
) -> st.SearchStrategy[Formula]:
    """Random temporal formulas over small spatial terms (each with ≤ ``term_leaves`` leaves).

    ``parametric=False`` keeps every interval numeric within ``[0, max_time]`` (for monitors);
    ``relations`` limits the Allen relations of until links; ``max_chain`` bounds the operands
    of an until chain.
    """
    terms = spatial_terms(term_leaves, atoms, weird_names=weird_names)
    window = intervals(parametric, max_time, weird_names)
    link_window = st.one_of(st.none(), window) if optional_windows else window
    links = st.builds(UntilLink, st.sampled_from(list(relations)), link_window)

    def chain(inner: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        return st.integers(2, max_chain).flatmap(
            lambda n: st.builds(
                Until,
                st.tuples(*[inner] * n),
                st.tuples(*[links] * (n - 1)),
            )
        )

    def extend(inner: st.SearchStrategy[Formula]) -> st.SearchStrategy[Formula]:
        return st.one_of(
            st.builds(Not, inner),
            st.builds(And, inner, inner),
            st.builds(Or, inner, inner),
            st.builds(Always, window, inner),
            st.builds(Eventually, window, inner),
            chain(inner),
        )

    return st.recursive(terms, extend, max_leaves=max_leaves)


__all__ = [
    "TABLE_SETTING", "PARAMETERS", "names", "numbers", "bounds", "numeric_intervals",
    "intervals", "scopes", "neighbourhoods", "spatial_terms", "formulas",
]
