"""The Allen table (gstl/space/allen.py) and the direction table (gstl/space/directions.py)."""

from __future__ import annotations

import itertools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.space.allen import (
    ALL,
    UNTIL_RELATIONS,
    Allen,
    compose,
    composition_table,
    parse_relation,
    relation,
)
from gstl.space.directions import (
    DIRECTIONS,
    OPPOSITE,
    SHARED,
    admits,
    box_distance,
    directions_of,
    relation3,
)

A = Allen
point = st.one_of(st.integers(-20, 20).map(float), st.floats(-20, 20, allow_nan=False))
proper = st.tuples(point, point).filter(lambda p: p[0] != p[1]).map(lambda p: tuple(sorted(p)))


@pytest.mark.parametrize(("x", "y", "rel"), [
    ((1, 75), (75, 183), A.MEETS),
    ((1, 75), (76, 183), A.BEFORE),
    ((1, 117), (75, 183), A.OVERLAPS),
    ((75, 183), (1, 117), A.OVERLAPPED_BY),
    ((2, 3), (1, 5), A.DURING),
    ((1, 5), (2, 3), A.CONTAINS),
    ((1, 3), (1, 5), A.STARTS),
    ((1, 5), (1, 3), A.STARTED_BY),
    ((3, 5), (1, 5), A.FINISHES),
    ((1, 5), (3, 5), A.FINISHED_BY),
    ((1, 5), (1, 5), A.EQUAL),
    ((76, 183), (1, 75), A.AFTER),
    ((75, 183), (1, 75), A.MET_BY),
])
def test_relation_on_the_briefs_examples(x, y, rel):
    assert relation(x, y) is rel


def test_tolerance_makes_close_endpoints_equal():
    assert relation((0.0, 1.0), (1.005, 2.0), tol=0.01) is A.MEETS
    assert relation((0.0, 1.0), (1.005, 2.0)) is A.BEFORE
    assert relation((0.0, 1.0), (0.004, 1.006), tol=0.01) is A.EQUAL


@given(proper, proper)
def test_converse(x, y):
    assert relation(y, x) is relation(x, y).converse
    assert relation(x, y).converse.converse is relation(x, y)


def test_converse_pairs_and_until_relations():
    assert {r.value for r in ALL} == {"b", "m", "o", "s", "d", "f", "e", "fi", "di", "si",
                                      "oi", "mi", "bi"}
    assert A.EQUAL.converse is A.EQUAL
    for r in ALL:
        if r.value.endswith("i"):
            assert r.converse.value == r.value[:-1]
    assert set(UNTIL_RELATIONS) | {r.converse for r in UNTIL_RELATIONS} == set(ALL)


@settings(max_examples=400)
@given(proper, proper, proper)
def test_composition_contains_every_brute_force_triple(x, y, z):
    assert relation(x, z) in composition_table()[relation(x, y), relation(y, z)]


def test_composition_is_exactly_brute_force_on_a_wider_grid():
    found = {key: set() for key in composition_table()}
    spans = [(s, e) for s in range(8) for e in range(s + 1, 8)]
    for x, y, z in itertools.product(spans, repeat=3):
        found[relation(x, y), relation(y, z)].add(relation(x, z))
    assert {k: frozenset(v) for k, v in found.items()} == composition_table()


def test_composition_landmarks_and_converse_law():
    table = composition_table()
    assert table[A.BEFORE, A.BEFORE] == {A.BEFORE}
    assert table[A.MEETS, A.MEETS] == {A.BEFORE}
    assert table[A.EQUAL, A.OVERLAPS] == {A.OVERLAPS}
    assert table[A.BEFORE, A.AFTER] == ALL
    assert table[A.OVERLAPS, A.OVERLAPS] == {A.BEFORE, A.MEETS, A.OVERLAPS}
    assert sum(len(v) for v in table.values()) == 409  # the textbook count
    for r1, r2 in itertools.product(ALL, repeat=2):
        conv = frozenset(r.converse for r in table[r1, r2])
        assert conv == table[r2.converse, r1.converse]
    assert compose(frozenset({A.BEFORE, A.MEETS}), A.BEFORE) == {A.BEFORE}


def test_parse_relation_spellings():
    assert parse_relation("o^-1") is A.OVERLAPPED_BY
    assert parse_relation("≡") is A.EQUAL
    with pytest.raises(KeyError, match="unknown Allen relation"):
        parse_relation("x")


# --------------------------------------------------------------------------- directions


def test_direction_table_of_the_design_brief():
    lower, upper = {A.BEFORE, A.MEETS}, {A.AFTER, A.MET_BY}
    assert SHARED == {A.OVERLAPS, A.OVERLAPPED_BY, A.STARTS, A.STARTED_BY, A.DURING,
                      A.CONTAINS, A.FINISHES, A.FINISHED_BY, A.EQUAL}
    assert DIRECTIONS["left"] == (lower, SHARED, SHARED)
    assert DIRECTIONS["right"] == (upper, SHARED, SHARED)
    assert DIRECTIONS["front"] == (SHARED, lower, SHARED)
    assert DIRECTIONS["back"] == (SHARED, upper, SHARED)
    assert DIRECTIONS["below"] == (SHARED, SHARED, lower)
    assert DIRECTIONS["top"] == (SHARED, SHARED, upper)


def test_cup_on_plate_is_top_and_small_beside_large_is_left():
    plate = (-0.12, 0.12, 0.40, 0.64, 0.75, 0.77)
    cup = (-0.04, 0.04, 0.48, 0.56, 0.772, 0.87)
    assert directions_of(relation3(cup, plate, tol=0.01)) == ["top"]
    fork = (-0.18, -0.15, 0.42, 0.60, 0.75, 0.76)
    assert relation3(fork, plate, 0.01) == (A.BEFORE, A.DURING, A.STARTS)
    assert directions_of(relation3(fork, plate, 0.01)) == ["left"]
    assert box_distance(fork, plate) == pytest.approx(0.03)


box = st.tuples(proper, proper, proper).map(lambda axes: tuple(v for ax in axes for v in ax))


@given(box, box)
def test_opposite_directions_are_converse(a, b):
    for name, direction in DIRECTIONS.items():
        assert admits(direction, relation3(a, b)) == admits(
            DIRECTIONS[OPPOSITE[name]], relation3(b, a))
    assert len(directions_of(relation3(a, b))) <= 3
    assert box_distance(a, b) == box_distance(b, a) >= 0


@given(proper, proper, st.sampled_from([0.0, 0.01, 0.5, 2.0]))
def test_converse_holds_with_tolerance(x, y, tol):
    # thin intervals make several endpoints "equal" at once; the rules stay converse-symmetric
    assert relation(y, x, tol) is relation(x, y, tol).converse
