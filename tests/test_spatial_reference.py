"""The spatial SAT check against a brute-force model finder, on small hierarchical graphs.

The reference enumerates every scene of a tiny domain closure: per axis every arrangement of the
instances' intervals (whole endpoints on a grid of 2K points, which realises every arrangement
of K intervals), kept as the class of each pair's relation; every choice of neighbours among
the pairs of one layer, with boxes that share a point on every axis always neighbours (distance
0 < ε). It evaluates terms on all scenes at once with numpy, by its own reading of Definition 3.
A scene that satisfies the terms must make the SAT check say yes; a yes must come with a model
whose scene the project's monitor reads as satisfying every term (the checker's self-check);
a no names terms the reference cannot satisfy together either.
"""

from __future__ import annotations

import itertools
from functools import cache, reduce

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.errors import GstlError
from gstl.logic.ast import (
    And,
    Atom,
    Child,
    Empty,
    Formula,
    Neighbor,
    Neighbourhood,
    NodeSet,
    Not,
    Or,
    Parent,
    Quant,
)
from gstl.ontology import parse_ontology
from gstl.planning.spatial import SpatialChecker
from gstl.space.allen import Allen, relation
from gstl.space.directions import DIRECTIONS

ONTOLOGY = parse_ontology("tool : scene\nbody_part : scene\ncup : tool\nplate : tool\n"
                          "hand : body_part\n")
PARENT = {"body_part": "scene", "tool": "scene", "cup_1": "tool", "plate_1": "tool",
          "hand_1": "body_part"}
TYPE = {"scene": "scene", "body_part": "body_part", "tool": "tool", "cup_1": "cup",
        "plate_1": "plate", "hand_1": "hand"}
IS_A = {"cup": {"cup", "tool", "scene"}, "plate": {"plate", "tool", "scene"},
        "hand": {"hand", "body_part", "scene"}, "tool": {"tool", "scene"},
        "body_part": {"body_part", "scene"}, "scene": {"scene"}}
CATEGORIES = ("scene", "body_part", "tool")
NAMES = ("cup", "plate", "hand", "tool", "body_part", "scene")

A = Allen
#: Relation classes the reference tells apart; every direction it draws is a union of them.
COARSE = (frozenset({A.BEFORE}), frozenset({A.MEETS}), frozenset({A.AFTER}),
          frozenset({A.MET_BY}), frozenset(Allen) - {A.BEFORE, A.MEETS, A.AFTER, A.MET_BY})
FINE = tuple(frozenset({r}) for r in Allen)


def _block(blocks, r: Allen) -> int:
    return next(i for i, b in enumerate(blocks) if r in b)


@cache
def arrangements(k: int, blocks: tuple[frozenset[Allen], ...]
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Every arrangement of k intervals with endpoints in 0..2k-1 (which realises them all),
    as ``(M, pairs)`` the class of each pair's relation (u < v), and ``(M, pairs)`` the gap
    between the two intervals in one such arrangement: of each class the tightest and the
    loosest (smallest and largest sum of gaps)."""
    spans = [(s, e) for s in range(2 * k) for e in range(s + 1, 2 * k)]
    pairs = list(itertools.combinations(range(k), 2))
    by_class: dict[tuple, set[tuple]] = {}
    for combo in itertools.product(spans, repeat=k):
        cls = tuple(_block(blocks, relation(combo[u], combo[v])) for u, v in pairs)
        gaps = tuple(max(combo[v][0] - combo[u][1], combo[u][0] - combo[v][1], 0)
                     for u, v in pairs)
        by_class.setdefault(cls, set()).add(gaps)
    rows = sorted({(cls, g) for cls, gs in by_class.items()
                   for g in (min(gs, key=sum), max(gs, key=sum))})
    return (np.array([c for c, _ in rows], dtype=np.int8).reshape(len(rows), -1),
            np.array([g for _, g in rows], dtype=np.int64).reshape(len(rows), -1))


#: Neighbour thresholds of the metric reference (grid units).
EPS = (1.5, 2.5, 4.0)


class Scenes:
    """Every scene of instances ``objects`` (one layer), as broadcast numpy axes.

    ``metric=False``: every arrangement with every choice of neighbours, touching boxes always
    neighbours (more than real boxes can do: the ε rule is relaxed). ``metric=True``: the
    sample arrangements with their gaps and neighbours by distance < ε for each ε of
    :data:`EPS` (less than real boxes can do: a grid)."""

    def __init__(self, objects: tuple[str, ...], blocks, metric: bool = False) -> None:
        self.objects = objects
        self.nodes = CATEGORIES + objects
        self.blocks = blocks
        self.converse = [_block(blocks, next(iter(b)).converse) for b in blocks]
        k = len(objects)
        self.pairs = list(itertools.combinations(range(k), 2))
        arr, gaps = arrangements(k, blocks)
        if not metric:  # the classes alone; gaps do not matter
            arr = np.unique(arr, axis=0)
        n_last = len(EPS) if metric else 2 ** len(self.pairs)
        shape = (len(arr),) * 3 + (n_last,)
        self.axis = []  # per axis: (pairs, broadcastable) class codes
        for a in range(3):
            view = [1, 1, 1, 1]
            view[a] = len(arr)
            self.axis.append([arr[:, p].reshape(view) for p in range(len(self.pairs))])
        self.valid = np.ones(shape, dtype=bool)
        if metric:
            eps2 = np.array(EPS).reshape(1, 1, 1, -1) ** 2
            self.adj = []
            for p in range(len(self.pairs)):
                d2 = sum(gaps[:, p].reshape([-1 if i == a else 1 for i in range(4)]) ** 2
                         for a in range(3))
                self.adj.append(d2 < eps2)
            return
        bits = np.arange(n_last).reshape(1, 1, 1, n_last)
        self.adj = [(bits >> p) & 1 == 1 for p in range(len(self.pairs))]
        apart = {_block(blocks, A.BEFORE), _block(blocks, A.AFTER)}
        assert all(len(blocks[b]) == 1 for b in apart)
        for p in range(len(self.pairs)):
            touching = np.ones(shape, dtype=bool)
            for a in range(3):
                touching = touching & ~np.isin(self.axis[a][p], list(apart))
            self.valid &= self.adj[p] | ~touching

    def _pair(self, v: str, u: str):
        i, j = self.objects.index(v), self.objects.index(u)
        return (self.pairs.index((i, j)), False) if i < j else (self.pairs.index((j, i)), True)

    def near(self, v: str, u: str, direction) -> np.ndarray:
        p, flip = self._pair(v, u)
        out = self.adj[p]
        for a, allowed in enumerate(direction):
            ok = [b for b, block in enumerate(self.blocks) if block <= allowed]
            assert frozenset().union(*(self.blocks[b] for b in ok)) == allowed
            code = self.axis[a][p]
            if flip:
                code = np.array(self.converse, dtype=np.int8)[code]
            out = out & np.isin(code, ok)
        return out

    def ev(self, f: Formula, v: str):
        """Truth of f at node v over all scenes (a bool or a broadcastable array)."""
        if isinstance(f, Atom):
            return f.name in IS_A[TYPE[v]]
        if isinstance(f, Empty):
            return False
        if isinstance(f, Not):
            return ~np.asarray(self.ev(f.arg, v))
        if isinstance(f, And):
            return np.logical_and(self.ev(f.left, v), self.ev(f.right, v))
        if isinstance(f, Or):
            return np.logical_or(self.ev(f.left, v), self.ev(f.right, v))
        if isinstance(f, Child | Parent):
            if isinstance(f, Child):
                related = [c for c in self.nodes if PARENT.get(c) == v]
            else:
                related = [PARENT[v]] if v in PARENT else []
            if isinstance(f.scope, NodeSet):
                related = [u for u in related if u in f.scope.nodes]
            vals = [self.ev(f.arg, u) for u in related]
            if f.scope is Quant.EXISTS:
                return _any(vals)
            return _all(vals)
        assert isinstance(f, Neighbor)
        if v in CATEGORIES:
            return f.scope is not Quant.EXISTS or isinstance(f.arg, Empty)
        others = [u for u in self.objects if u != v]
        if isinstance(f.scope, NodeSet):
            others = [u for u in others if u in f.scope.nodes]
        near = {u: self.near(v, u, f.direction.relations) for u in others}
        if isinstance(f.arg, Empty):
            return _all(~near[u] for u in others)
        if f.scope is Quant.EXISTS:
            return _any(near[u] & self.ev(f.arg, u) for u in others)
        return _all(~near[u] | self.ev(f.arg, u) for u in others)

    def satisfiable(self, terms) -> bool:
        ok = self.valid
        for f in terms:
            ok = ok & self.ev(f, "scene")
        return bool(np.any(ok))


def _any(values):
    return reduce(np.logical_or, values, False)


def _all(values):
    return reduce(np.logical_and, values, True)


@cache
def scenes(objects: tuple[str, ...], fine: bool, metric: bool = False) -> Scenes:
    return Scenes(objects, FINE if fine else COARSE, metric)


# --------------------------------------------------------------------------- random terms


def _scopes(nodes) -> st.SearchStrategy:
    sets = st.frozensets(st.sampled_from(nodes), min_size=1, max_size=2).map(NodeSet)
    return st.one_of(st.sampled_from([Quant.EXISTS, Quant.FORALL]), sets)


def _directions(fine: bool) -> st.SearchStrategy[Neighbourhood]:
    named = st.sampled_from(["any", *sorted(DIRECTIONS)]).map(lambda n: Neighbourhood(name=n))
    if not fine:
        return named
    axis = st.frozensets(st.sampled_from(list(Allen)), min_size=1, max_size=4)
    return st.one_of(named, st.tuples(axis, axis, axis).map(lambda t: Neighbourhood(axes=t)))


def terms(objects: tuple[str, ...], fine: bool) -> st.SearchStrategy[Formula]:
    nodes = CATEGORIES + objects
    names = [n for n in NAMES if n in CATEGORIES or f"{n}_1" in objects]
    leaves = st.one_of(st.sampled_from(names).map(Atom), st.just(Empty()))

    def grow(inner):
        return st.one_of(
            inner.map(Not),
            st.builds(And, inner, inner),
            st.builds(Or, inner, inner),
            st.builds(Child, _scopes(nodes), inner),
            st.builds(Parent, _scopes(nodes), inner),
            st.builds(Neighbor, _scopes(nodes), _directions(fine), inner),
        )

    body = st.recursive(leaves, grow, max_leaves=5)
    # most mined terms start at the root with C^2: draw that prefix often
    prefix = st.sampled_from(["", "C_E", "C_E^2", "C_A^2"])
    return st.builds(_prefixed, prefix, body)


def _prefixed(prefix: str, body: Formula) -> Formula:
    depth = {"": 0, "C_E": 1, "C_E^2": 2, "C_A^2": 2}[prefix]
    scope = Quant.FORALL if prefix.startswith("C_A") else Quant.EXISTS
    for _ in range(depth):
        body = Child(scope, body)
    return body


def _agree(objects: tuple[str, ...], fine: bool, fs: list[Formula]) -> None:
    """grid scene ⇒ SAT ⇒ relaxed scene, and a SAT scene the monitor accepts (self-check)."""
    named = {f"t{i}": f for i, f in enumerate(fs)}
    ontology = ONTOLOGY if objects == OBJECTS else TWO
    checker = SpatialChecker(named, ontology=ontology, self_check=True)
    try:
        assert checker.objects == tuple(sorted(objects))
        ok, core = checker.check_terms(sorted(named))
        grid = scenes(tuple(sorted(objects)), fine, metric=True)
        relaxed = scenes(tuple(sorted(objects)), fine)
        text = [str(f) for f in fs]
        if grid.satisfiable(fs):
            assert ok, text
        if ok:
            assert relaxed.satisfiable(fs), text
        else:
            assert core and set(core) <= set(named)
            assert not grid.satisfiable([named[c] for c in core]), text
    finally:
        checker.close()


OBJECTS = ("cup_1", "hand_1", "plate_1")
#: Two instances of one layer (every relation told apart is 13³ arrangements, not 409³).
FINE_OBJECTS = ("cup_1", "hand_1")
TWO = parse_ontology("tool : scene\nbody_part : scene\ncup : tool\nhand : body_part\n")


@settings(max_examples=60, deadline=None)
@given(st.lists(terms(OBJECTS, fine=False), min_size=1, max_size=3))
def test_sat_agrees_with_brute_force_on_three_objects(fs):
    _agree(OBJECTS, False, fs)


@settings(max_examples=40, deadline=None)
@given(st.lists(terms(OBJECTS, fine=False), min_size=1, max_size=2))
def test_negated_terms_agree_too(fs):
    """A term and its negation's companions: the encoding of ¬ is not one-sided."""
    _agree(OBJECTS, False, [Not(fs[0]), *fs[1:]])


def test_reference_is_a_real_check():
    """The reference finds both answers, and the closure's touching rule matters."""
    ref = scenes(OBJECTS, False)
    left = Neighbor(Quant.EXISTS, Neighbourhood(name="left"), Atom("plate"))
    right = Neighbor(Quant.EXISTS, Neighbourhood(name="right"), Atom("plate"))
    cup = lambda body: Child(Quant.EXISTS, Child(Quant.EXISTS, And(Atom("cup"), body)))  # noqa: E731
    assert ref.satisfiable([cup(left)])
    assert not ref.satisfiable([cup(left), cup(right)])
    fine = scenes(FINE_OBJECTS, True)
    inside = Neighbourhood(axes=(frozenset({A.DURING}),) * 3)
    hand_in_cup = Child(Quant.EXISTS, Child(Quant.EXISTS, And(
        Atom("hand"), Neighbor(Quant.EXISTS, inside, Atom("cup")))))
    assert fine.satisfiable([hand_in_cup])
    assert not fine.satisfiable([hand_in_cup, Not(hand_in_cup)])


def _c2(text_subject: str, body: Formula) -> Formula:
    return Child(Quant.EXISTS, Child(Quant.EXISTS, And(Atom(text_subject), body)))


def test_boxes_that_touch_are_neighbours():
    """cup inside plate inside hand puts the cup inside the hand: distance 0, so the hand is a
    neighbour of the cup although no term says so, and "every neighbour of the cup is a plate"
    fails. Without the closure's touching rule the check would call this layout possible."""
    def triple(r):
        return Neighbourhood(axes=(frozenset({r}),) * 3)

    terms = {
        "in": _c2("cup", Neighbor(Quant.EXISTS, triple(A.DURING), Atom("plate"))),
        "holds": _c2("hand", Neighbor(Quant.EXISTS, triple(A.CONTAINS), Atom("plate"))),
        "only_plates": _c2("cup", Neighbor(Quant.FORALL, Neighbourhood(name="any"),
                                           Atom("plate"))),
        "plates_or_hands": _c2("cup", Neighbor(Quant.FORALL, Neighbourhood(name="any"),
                                               Or(Atom("plate"), Atom("hand")))),
    }
    checker = SpatialChecker(terms, ontology=ONTOLOGY, self_check=True)
    assert checker.check_terms(["holds", "in"]) == (True, ())
    assert checker.check_terms(["holds", "in", "plates_or_hands"]) == (True, ())
    assert checker.check_terms(["holds", "in", "only_plates"]) == (
        False, ("holds", "in", "only_plates"))
    assert checker.check_terms(["in", "only_plates"]) == (True, ())


def test_neighbours_follow_distances():
    """hand is right of cup and of plate, all three level on y and z, and the hand is within ε
    of both; then cup and plate are within ε too, whatever their order on x (or they touch),
    so "every neighbour of the cup is a hand" fails. Free neighbour choices would allow it;
    the check asks z3 for real boxes and learns that no scene has these facts."""
    level = frozenset({A.EQUAL})

    def beside(r):
        return Neighbourhood(axes=(frozenset({r}), level, level))

    terms = {
        "cup_hand": _c2("hand", Neighbor(Quant.EXISTS, beside(A.AFTER), Atom("cup"))),
        "plate_hand": _c2("hand", Neighbor(Quant.EXISTS, beside(A.AFTER), Atom("plate"))),
        "only_hands": _c2("cup", Neighbor(Quant.FORALL, Neighbourhood(name="any"),
                                          Atom("hand"))),
    }
    checker = SpatialChecker(terms, ontology=ONTOLOGY, self_check=True)
    assert checker.check_terms(["cup_hand", "plate_hand"]) == (True, ())
    assert checker.check_terms(["cup_hand", "only_hands"]) == (True, ())
    assert checker.check_terms(["cup_hand", "only_hands", "plate_hand"]) == (
        False, ("cup_hand", "only_hands", "plate_hand"))
    assert checker.metric_clauses > 0


def test_two_instances_of_one_type_through_a_node_set():
    """``cup_2`` in a node set gives the closure a second cup."""
    two = Child(Quant.EXISTS, Child(Quant.EXISTS, And(
        Atom("cup"), Neighbor(NodeSet(frozenset({"cup_2"})), Neighbourhood(name="left"),
                              Atom("cup")))))
    checker = SpatialChecker({"t": two}, ontology=ONTOLOGY, self_check=True)
    assert checker.objects == ("cup_1", "cup_2", "hand_1", "plate_1")
    assert checker.check_terms(["t"]) == (True, ())
    with pytest.raises(GstlError, match="names no node"):
        SpatialChecker({"t": Child(NodeSet(frozenset({"mug_1"})), Atom("cup"))},
                       ontology=ONTOLOGY)


@settings(max_examples=60, deadline=None)
@given(st.lists(terms(FINE_OBJECTS, fine=True), min_size=1, max_size=3))
def test_sat_agrees_with_brute_force_on_every_relation(fs):
    """Two instances, every basic relation told apart, explicit direction triples."""
    _agree(FINE_OBJECTS, True, fs)
