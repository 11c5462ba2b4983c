"""Boxes at real distances (gstl.planning.layout): answers that depend on the layout alone."""

from __future__ import annotations

import itertools

import pytest

from gstl.planning import layout
from gstl.space.allen import Allen

A, B, O = Allen.AFTER, Allen.BEFORE, Allen.OVERLAPS
PAIRS = [(0, 1), (0, 2), (1, 2)]

#: Box 0 lies after box 1 on every axis, box 2 between them on y and z (after 1 on every axis,
#: before 0 on y and z, overlapping it on x). 0 and 1 are neighbours, 0 and 2 are not: but every
#: gap of (0, 2) is at most the same gap of (0, 1), so (0, 2) would be neighbours too. No scene;
#: nlsat alone (``SolverFor("QF_NRA")``) did not decide it in 60 s.
IMPOSSIBLE = {(0, 1, 0): A, (0, 1, 1): A, (0, 1, 2): A, (0, 2, 0): O, (0, 2, 1): A,
              (0, 2, 2): A, (1, 2, 0): B, (1, 2, 1): B, (1, 2, 2): B}


def _facts(rel: dict, adj: list) -> list:
    return sorted([("rel", *key) for key in rel] + [("adj", *pair) for pair in PAIRS])


def test_a_layout_nlsat_alone_cannot_decide_is_decided_and_its_whole_model_excluded():
    answer = layout.place(3, IMPOSSIBLE, [(0, 1)], PAIRS)
    assert not isinstance(answer, layout.Scene)
    # the fallback keeps no core: every fact of the model, a clause true of every scene
    assert answer == _facts(IMPOSSIBLE, [(0, 1)])


def test_the_limit_is_a_count_of_work_not_a_time(monkeypatch):
    """With no resource units to spend, the exact pass is undecided on every machine."""
    monkeypatch.setattr(layout, "RLIMIT", 1)
    layout._remembered.cache_clear()
    try:
        with pytest.raises(layout.Undecided):
            layout._place(3, IMPOSSIBLE, frozenset([(0, 1)]), PAIRS)
    finally:
        layout._remembered.cache_clear()


def test_answers_do_not_depend_on_earlier_placements():
    """Each pass has its own z3 context: the same layout, asked before and after others, gets
    the same answer (in the shared context nlsat's order followed the history)."""
    first = layout._place(3, IMPOSSIBLE, frozenset([(0, 1)]), PAIRS)
    for rels in itertools.islice(itertools.product([A, B, O], repeat=3), 20):
        rel = {(u, v, k): rels[k] for u, v in PAIRS for k in range(3)}
        layout._place(3, rel, frozenset([(0, 1)]), PAIRS)
    assert layout._place(3, IMPOSSIBLE, frozenset([(0, 1)]), PAIRS) == first
