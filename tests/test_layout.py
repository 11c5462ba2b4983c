"""Boxes at real distances (gstl.planning.layout): answers that depend on the layout alone."""

from __future__ import annotations

import itertools

import pytest

from gstl.planning import layout
from gstl.space.allen import Allen

A, B, O = Allen.AFTER, Allen.BEFORE, Allen.OVERLAPS
PAIRS = [(0, 1), (0, 2), (1, 2)]

#: A layout only the exact (nonlinear) pass decides: both linear passes leave it open.
EXACT = {(0, 1, 0): O, (0, 1, 1): B, (0, 1, 2): B, (0, 2, 0): A, (0, 2, 1): A, (0, 2, 2): A,
         (1, 2, 0): A, (1, 2, 1): A, (1, 2, 2): A}
NEAR = frozenset([(0, 1), (1, 2)])


def test_the_exact_pass_decides_it():
    answer = layout._place(3, EXACT, NEAR, PAIRS)
    assert isinstance(answer, list) and answer      # no boxes: a core, a clause for the SAT side


def test_the_limit_is_a_count_of_work_not_a_time(monkeypatch):
    """With no resource units to spend, the exact pass is undecided on every machine."""
    monkeypatch.setattr(layout, "RLIMIT", 1)
    with pytest.raises(layout.Undecided):
        layout._place(3, EXACT, NEAR, PAIRS)


def test_answers_do_not_depend_on_earlier_placements():
    """Each pass has its own z3 context: the same layout, asked before and after others, gets
    the same answer (in a shared context nlsat's order follows the history: one placement
    decided in 0.1 s in a fresh process hit a 5 s timeout after 225 others)."""
    first = layout._place(3, EXACT, NEAR, PAIRS)
    for rels in itertools.islice(itertools.product([A, B, O], repeat=3), 20):
        rel = {(u, v, k): rels[k] for u, v in PAIRS for k in range(3)}
        layout._place(3, rel, NEAR, PAIRS)
    assert layout._place(3, EXACT, NEAR, PAIRS) == first
