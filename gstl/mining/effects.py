"""Sound effects of one mined action from its observed occurrences (add, del, add_if, del_if).

Each occurrence gives the scene state just before the hand term and just after it. Per term T:

- **added** when T holds after every occurrence and did not hold before some; when T holds after
  some occurrences only, it is a *conditional* add ``add_if(A, T, C)``: C holds before every
  occurrence that added T and fails before every occurrence after which T does not hold. When no
  such C exists the add is left out (a planner then cannot count on T: never wrong) and the
  action is flagged inexact.
- **deleted** when T held before some occurrence and not after it, and **whenever T is about an
  object the action moves** (the hand's object, or one carried with it), subject or reference,
  unless some demonstration shows T holding across the move: moving the fork ends "the spoon is
  left of the fork" even though no demonstration moved the fork while the spoon lay there. When T
  held across some occurrences and ended in others, the delete is conditional ``del_if(A, T, C)``
  (C holds before every occurrence that ended T and fails before every one that kept it); without
  such C it is unconditional (the theory forgets T: never wrong) and the action is inexact.

C is one term where one will do; among the terms that qualify, the rule picks a relation between
two objects before an ``empty`` term, the figure/ground order, then the name; the others are
kept as ``ties``. When no single term qualifies, C is the conjunction of every term that held
before all the occurrences that need it, if that separates them.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass

from gstl.theory import ConditionalEffect


@dataclass(frozen=True)
class Observed:
    """One occurrence: the state before and after, and the object types it moved."""

    before: frozenset[str]
    after: frozenset[str]
    moved: frozenset[str]


@dataclass(frozen=True)
class Effects:
    add: frozenset[str]
    delete: frozenset[str]
    conditional: frozenset[ConditionalEffect]
    exact: bool
    #: (term, chosen condition term, the other single terms that would do as well)
    ties: tuple[tuple[str, str, tuple[str, ...]], ...] = ()


def _condition(positive: Sequence[Observed], negative: Sequence[Observed],
               rank: Callable[[str], tuple]) -> tuple[frozenset[str], tuple[str, ...]] | None:
    """A set of terms true before every ``positive`` occurrence and not before any ``negative``
    one (its chosen single term first, with the other qualifying single terms), or None."""
    common = frozenset.intersection(*(o.before for o in positive))
    singles = sorted((t for t in common if all(t not in o.before for o in negative)), key=rank)
    if singles:
        return frozenset({singles[0]}), tuple(singles[1:])
    if common and all(not common <= o.before for o in negative):
        return common, ()
    return None


def sound_effects(observed: Sequence[Observed], vocabulary: Iterable[str],
                  mentions: Mapping[str, frozenset[str]], rank: Callable[[str], tuple]
                  ) -> Effects:
    """The effects explaining ``observed`` (see the module docstring).

    ``vocabulary``: every scene term seen in the demonstrations; ``mentions[T]``: the object
    types T is about (subject and reference); ``rank``: the preference among condition terms.
    """
    moved = frozenset().union(*(o.moved for o in observed))
    seen = set().union(*(o.before | o.after for o in observed))
    about_moved = {t for t in vocabulary if mentions.get(t, frozenset()) & moved}
    add: set[str] = set()
    delete: set[str] = set()
    conditional: set[ConditionalEffect] = set()
    ties: list[tuple[str, str, tuple[str, ...]]] = []
    exact = True
    for term in sorted(seen | about_moved):
        before = [o for o in observed if term in o.before]
        after = [o for o in observed if term in o.after]
        added = [o for o in after if term not in o.before]
        across = [o for o in before if term in o.after]
        ended = [o for o in before if term not in o.after]
        if len(after) == len(observed):
            if added:
                add.add(term)
            continue
        if added:
            found = _condition(added, [o for o in observed if term not in o.after], rank)
            if found is None:
                exact = False
            else:
                conditional.add(ConditionalEffect(term, found[0], True))
                if found[1]:
                    ties.append((term, next(iter(found[0])), found[1]))
        if not ended and not (term in about_moved and not across):
            continue
        if not across:
            delete.add(term)
            continue
        found = _condition(ended, across, rank)
        if found is None:
            delete.add(term)
            exact = False
        else:
            conditional.add(ConditionalEffect(term, found[0], False))
            if found[1]:
                ties.append((term, next(iter(found[0])), found[1]))
    return Effects(frozenset(add), frozenset(delete), frozenset(conditional), exact,
                   tuple(ties))
