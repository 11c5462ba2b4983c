"""Hand–object episodes: every manipulation of a demonstration, whether it changed a relation.

Half of real manipulations change no relation (hold, lift and pour, put back). An episode is a
run of one hand instance engaging one object instance (contact or carrying, noise-filtered as
the terms are). Its kind:

- ``held``: the object never moved during the run;
- ``moved and put back``: it moved, and ends less than ε (the neighbour distance) from where it
  started, inside the neighbourhood it came from;
- ``moved``: it moved and ended elsewhere.

One hand grasps one thing at a time. A run of a hand with an object lying more than half inside
a longer run of the same hand (or, when the object was mostly carried through another, inside a
run of the same hand on an object it touched) is no episode of its own: when the object stayed
still, the contact was incidental (the hand gripping the spoon brushes the cup beside it), as in
action mining; when it moved, it rode on what the hand held (the cup on the carried plate, a lid
lifted with its jug) and the longer episode covers it.

A run shorter than ``min_episode`` (1 s) is no manipulation: real manipulations last 50–620
frames (1.7–21 s at 30 fps), while a hand passing over an object, or a box whose depth jumps
towards a hand passing in front of it, touches it for a fraction of a second.

The mined action explaining an episode is found later (the episode's hand run kept as an
action occurrence), so every manipulation is reported, explained or not.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from gstl.frames import FrameTable
from gstl.mining.always import column_runs
from gstl.mining.hands import HandSignals

KINDS = ("held", "moved and put back", "moved")
#: Shortest episode (seconds); see the module docstring.
DEFAULT_MIN_EPISODE = 1.0


@dataclass(frozen=True)
class Episode:
    agent: str
    object: str
    object_type: str
    first: int
    last: int
    kind: str
    #: objects that moved with the episode's object inside it (riders, not episodes of their own)
    carried: tuple[str, ...] = ()
    #: the hand handled the object mostly by carrying it through another (a rider)
    rider: bool = False


def episodes(table: FrameTable, hands: HandSignals, eps: float, fps: float = 30.0,
             min_episode: float = DEFAULT_MIN_EPISODE) -> list[Episode]:
    """Every run of ``hands.engaged`` (already noise-filtered) lasting ``min_episode`` seconds
    or more and not inside a longer run of the same hand, ordered by start frame."""
    shortest = max(1, int(round(min_episode * fps)))
    b = table.boxes
    centre = (b[..., 0::2] + b[..., 1::2]) / 2
    out: list[Episode] = []
    carried = hands.carried
    for q, ((h, k), (starts, ends)) in enumerate(zip(hands.pairs, column_runs(hands.engaged),
                                                      strict=True)):
        for s, e in zip(starts, ends, strict=True):
            if e - s + 1 < shortest:
                continue
            moved = bool(hands.moving[s:e + 1, k].any())
            if not moved:
                kind = "held"
            else:
                shift = np.linalg.norm(centre[e, k] - centre[s, k])
                kind = "moved and put back" if shift < eps else "moved"
            rider = carried is not None and 2 * int(carried[s:e + 1, q].sum()) > e - s + 1
            out.append(Episode(table.objects[h], table.objects[k], table.types[k],
                               int(s) + table.first_frame, int(e) + table.first_frame, kind,
                               rider=rider))
    out.sort(key=lambda x: (x.first, x.agent, x.object))
    kept = [e for e in out if not _incidental(e, out)]
    kept_ids = {id(e) for e in kept}
    riders = [o for o in out if id(o) not in kept_ids and o.kind != "held"]
    return [replace(e, carried=tuple(sorted({
        o.object for o in riders if o.agent == e.agent and _inside(o, e)}))) for e in kept]


def _inside(inner: Episode, outer: Episode) -> bool:
    shared = min(inner.last, outer.last) - max(inner.first, outer.first) + 1
    return 2 * shared > inner.last - inner.first + 1


def _incidental(episode: Episode, all_episodes: list[Episode]) -> bool:
    """Whether more than half of the episode lies inside longer episodes of the same hand (or,
    for a rider, inside episodes of the same hand that are no riders: a rider's run is as long
    as its carrier's at most)."""
    length = episode.last - episode.first + 1
    covered = np.zeros(length, dtype=bool)
    for other in all_episodes:
        if other.agent != episode.agent or other is episode:
            continue
        if other.last - other.first + 1 <= length and not (episode.rider and not other.rider):
            continue
        lo, hi = max(other.first, episode.first), min(other.last, episode.last)
        if lo <= hi:
            covered[lo - episode.first:hi - episode.first + 1] = True
    return 2 * int(covered.sum()) > length
