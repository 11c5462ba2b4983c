"""Action primitives from "Always" formulas: the Until template of Section 5 (eq. "templates").

Input: "Always" formulas □[first,last]τ with numeric intervals. Output: every chain

    (□[t1,t2]τ1) ⊔ᵒ[α1,β1] (□[t3,t4]τ2) ⊔ᵒ[α2,β2] (□[t5,t6]τ3)

where

- τ2 = C²∃(hand ∧ N∃^⟨*,*,*⟩ ν1) is a hand term (its subject an agent);
- τ1 and τ3 are scene terms (no agent in them, not the P∃ generalisations) about objects,
  C²∃(ν ∧ N∃^dir ν') or C²∃(ν ∧ N∃^dir empty), and τ1 ≠ τ3;
- τ1 o τ2 and τ2 o τ3 in Allen's algebra on the interval endpoints as numbers
  (:func:`gstl.space.allen.relation`): [1,75] *meets* [75,183] and does not overlap it;
- τ1 and τ3 share an object, and the hand's object ν1 appears in τ1 or τ3 — the paper's a4
  needs this reading: its precondition s4 is about the fork, not the plate the hand moves;
- the windows are the overlaps, [α1,β1] = [t3,t2] and [α2,β2] = [t5,t4].

Given the paper's video-1 "Always" list this yields exactly its three Until formulas.
"""

from __future__ import annotations

from bisect import bisect_left, bisect_right
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from gstl.logic.ast import Always, Formula, Until, UntilLink, interval
from gstl.mining.terms import ANY, DEFAULT_AGENTS, Shape, describe
from gstl.space.allen import Allen, relation


@dataclass(frozen=True)
class Primitive:
    """One instance of the action template, with numeric intervals."""

    pre: Always
    hand: Always
    effect: Always

    @property
    def windows(self) -> tuple[tuple[int, int], tuple[int, int]]:
        """[α1,β1] (precondition ∧ hand) and [α2,β2] (hand ∧ effect)."""
        return ((_lo(self.hand), _hi(self.pre)), (_lo(self.effect), _hi(self.hand)))

    @property
    def formula(self) -> Until:
        (a1, b1), (a2, b2) = self.windows
        return Until((self.pre, self.hand, self.effect),
                     (UntilLink(Allen.OVERLAPS, interval(a1, b1)),
                      UntilLink(Allen.OVERLAPS, interval(a2, b2))))

    @property
    def hand_object(self) -> str:
        shape = describe(self.hand.arg)
        assert shape is not None and shape.obj is not None
        return shape.obj


def _lo(f: Always) -> int:
    return int(f.interval.lo.value())


def _hi(f: Always) -> int:
    return int(f.interval.hi.value())


def _span(f: Always) -> tuple[int, int]:
    return (_lo(f), _hi(f))


def hand_shape(term: Formula, agents: Iterable[str]) -> Shape | None:
    """The shape of a hand term C²∃(agent ∧ N∃^⟨*,*,*⟩ ν), else None."""
    shape = describe(term)
    if (shape is None or shape.direction != ANY or shape.is_general or shape.obj is None
            or shape.subject not in frozenset(agents)):
        return None
    return shape


def scene_shape(term: Formula, agents: Iterable[str]) -> Shape | None:
    """The shape of a scene term (no agent, not generalised, a direction), else None."""
    shape = describe(term)
    if (shape is None or shape.is_parthood or shape.is_general or shape.direction == ANY
            or shape.objects & frozenset(agents)):
        return None
    return shape


def primitives(always: Sequence[Always], agents: Iterable[str] = DEFAULT_AGENTS
               ) -> list[Primitive]:
    """Every instance of the action template among ``always`` (ordered by hand, pre, effect)."""
    agents = frozenset(agents)
    for f in always:
        if not isinstance(f, Always) or not f.interval.is_numeric:
            raise ValueError(f"the Until step needs Always formulas with numeric intervals: {f}")
    hands = [(f, s) for f in always if (s := hand_shape(f.arg, agents)) is not None]
    scene = [(f, s) for f in always if (s := scene_shape(f.arg, agents)) is not None]
    by_end = sorted(scene, key=lambda fs: _hi(fs[0]))
    ends = [_hi(f) for f, _ in by_end]
    by_start = sorted(scene, key=lambda fs: _lo(fs[0]))
    starts = [_lo(f) for f, _ in by_start]
    out: list[Primitive] = []
    for hand, h in hands:
        nu1 = h.obj
        lo, hi = _span(hand)
        # τ1 o τ2 needs lo < end(τ1) < hi, τ2 o τ3 needs lo < start(τ3) < hi
        before = [(f, s) for f, s in by_end[bisect_right(ends, lo):bisect_left(ends, hi)]
                  if relation(_span(f), (lo, hi)) is Allen.OVERLAPS]
        after = [(f, s) for f, s in by_start[bisect_right(starts, lo):bisect_left(starts, hi)]
                 if relation((lo, hi), _span(f)) is Allen.OVERLAPS]
        for pre, s1 in before:
            for eff, s3 in after:
                if pre.arg == eff.arg or not (s1.objects & s3.objects):
                    continue
                if nu1 not in s1.objects | s3.objects:
                    continue
                out.append(Primitive(pre, hand, eff))
    text: dict[Formula, str] = {}  # a term's text, once per term (printing is not cheap)

    def shown(f: Formula) -> str:
        if f not in text:
            text[f] = str(f)
        return text[f]

    out.sort(key=lambda p: (_span(p.hand), shown(p.hand.arg), _span(p.pre), shown(p.pre.arg),
                            _span(p.effect), shown(p.effect.arg)))
    return out


def until_formulas(always: Sequence[Always], agents: Iterable[str] = DEFAULT_AGENTS
                   ) -> list[Until]:
    """Algorithm 1's Until step: the template instances as three-operand Until chains."""
    return [p.formula for p in primitives(always, agents)]
