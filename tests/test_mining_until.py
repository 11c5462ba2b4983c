"""The Until step of Algorithm 1 on "Always" formulas (Section 5 and 7.1.2)."""

from __future__ import annotations

from gstl.logic.ast import Always, interval
from gstl.mining.paper import TERMS
from gstl.mining.paper import hand_term as hand
from gstl.mining.until import primitives, until_formulas
from gstl.space.allen import Allen

VIDEO1 = [("s1", 1, 117), ("s2", 1, 75), ("s3", 1, 494), ("s4", 118, 339), ("a1p", 75, 183),
          ("s1star", 126, 669), ("a4p", 274, 386), ("s2star", 340, 669), ("a3p", 458, 584),
          ("s3star", 535, 669)]


def always(name: str, lo: int, hi: int) -> Always:
    return Always(interval(lo, hi), TERMS[name])


def test_paper_video1_gives_exactly_the_papers_three_until_formulas():
    out = until_formulas([always(*row) for row in VIDEO1])
    assert [str(f) for f in out] == [
        "[]_[1, 117] C_E^2 (cup & N_E^back plate) U^o_[75, 117] []_[75, 183] "
        "C_E^2 (hand & N_E^<*,*,*> cup) U^o_[126, 183] []_[126, 669] C_E^2 (cup & N_E^top plate)",
        "[]_[118, 339] C_E^2 (fork & N_E^left empty) U^o_[274, 339] []_[274, 386] "
        "C_E^2 (hand & N_E^<*,*,*> plate) U^o_[340, 386] []_[340, 669] "
        "C_E^2 (fork & N_E^left plate)",
        "[]_[1, 494] C_E^2 (spoon & N_E^left fork) U^o_[458, 494] []_[458, 584] "
        "C_E^2 (hand & N_E^<*,*,*> spoon) U^o_[535, 584] []_[535, 669] "
        "C_E^2 (spoon & N_E^right plate)",
    ]
    assert all(len(f.operands) == 3 and [k.relation for k in f.links] == [Allen.OVERLAPS] * 2
               for f in out)


def test_input_order_does_not_matter():
    rows = [always(*row) for row in VIDEO1]
    assert until_formulas(rows[::-1]) == until_formulas(rows)


def test_meets_is_not_overlaps():
    # s2 [1,75] meets a1' [75,183]: it is no precondition of a1 (only s1 is)
    out = primitives([always("s2", 1, 75), always("a1p", 75, 183), always("s1star", 126, 669)])
    assert out == []


def test_precondition_and_effect_must_share_an_object():
    # s1 (cup, plate) and s4 (fork) overlap a1' the right way but share nothing
    out = primitives([always("s1", 1, 117), always("a1p", 75, 183), always("s4", 118, 339)])
    assert out == []


def test_hand_object_must_appear_in_precondition_or_effect():
    # the hand holds the spoon, but fork-left-of-cup → fork-left-of-plate is not about it
    rows = [always("s2", 1, 100), Always(interval(50, 150), hand("spoon")),
            always("s2star", 120, 200)]
    assert primitives(rows) == []
    rows[1] = Always(interval(50, 150), hand("plate"))  # the a4 reading: ν1 only in τ3
    assert len(primitives(rows)) == 1


def test_two_runs_of_one_term_are_two_formulas():
    rows = [always("s1", 1, 50), Always(interval(40, 80), hand("cup")), always("s1star", 70, 90),
            always("s1", 100, 150), Always(interval(140, 180), hand("cup")),
            always("s1star", 170, 200)]
    out = primitives(rows)
    assert [p.windows for p in out] == [((40, 50), (70, 80)), ((140, 150), (170, 180))]
