"""Properties every returned schedule must have, checked from its occurrences alone.

Independent of the verifier's stretch loop: a plain pairwise sweep over the occurrences (from a
``Schedule`` or from the ``occurrences`` list of ``gstl plan --json``), asking the spatial
checker about each overlapping pair.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable
from typing import NamedTuple


class Occ(NamedTuple):
    id: str
    term: str
    start: float
    end: float | None
    source: str
    ended_by: str | None
    hand: bool


def occurrences(schedule_or_json) -> list[Occ]:
    """The occurrences of a Schedule, a schedule's JSON, or a list of occurrence dicts."""
    items = schedule_or_json
    if hasattr(items, "occurrences"):
        items = items.occurrences
    elif isinstance(items, dict):
        items = items["occurrences"]
    out = []
    for o in items:
        if isinstance(o, dict):
            out.append(Occ(o["id"], o["term"], o["start"], o["end"], o["source"],
                           o["ended_by"], o["hand"]))
        else:
            out.append(Occ(o.id, o.term, o.start, o.end, o.source, o.ended_by, o.hand))
    return out


def overlap(x: Occ, y: Occ) -> bool:
    inf = float("inf")
    return max(x.start, y.start) <= min(inf if x.end is None else x.end,
                                        inf if y.end is None else y.end)


def contradicting_overlaps(checker, schedule_or_json) -> list[tuple[str, str]]:
    """Pairs of occurrences that overlap in time although no layout has both terms."""
    bad = []
    for x, y in itertools.combinations(occurrences(schedule_or_json), 2):
        if overlap(x, y) and not checker.check_terms(sorted({x.term, y.term}))[0]:
            bad.append((x.id, y.id))
    return bad


def effects_before_deletes(schedule_or_json) -> list[tuple[str, str]]:
    """(effect, deleted) pairs where an action's add starts before an occurrence it deletes has
    ended (the timing model: effects start after what the action ends)."""
    occs = occurrences(schedule_or_json)
    bad = []
    for eff in occs:
        if eff.hand or eff.source == "init":
            continue
        for gone in occs:
            if gone.hand or gone.ended_by != eff.source:
                continue
            if gone.end is None or not gone.end < eff.start:
                bad.append((eff.id, gone.id))
    return bad


def assert_sound(checker, schedules: Iterable) -> None:
    """Both properties for every schedule given."""
    for s in schedules:
        assert contradicting_overlaps(checker, s) == []
        assert effects_before_deletes(s) == []
