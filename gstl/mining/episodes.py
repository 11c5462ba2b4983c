"""Hand–object episodes: every manipulation of a demonstration, whether it changed a relation.

Half of real manipulations change no relation (hold, lift and pour, put back). An episode is a
run of one hand instance engaging one object instance (contact or carrying, noise-filtered as
the terms are). Its kind:

- ``held``: the object never moved during the run;
- ``moved and put back``: it moved, and ends less than ε (the neighbour distance) from where it
  started, inside the neighbourhood it came from;
- ``moved``: it moved and ended elsewhere.

Contact with a still object lying more than half inside a longer episode of the same hand is
incidental (the hand gripping the spoon brushes the cup beside it) and is no episode, as in
action mining.

The mined action explaining an episode is found later (the episode's hand run kept as an
action occurrence), so every manipulation is reported, explained or not.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gstl.frames import FrameTable
from gstl.mining.always import column_runs
from gstl.mining.hands import HandSignals

KINDS = ("held", "moved and put back", "moved")


@dataclass(frozen=True)
class Episode:
    agent: str
    object: str
    object_type: str
    first: int
    last: int
    kind: str


def episodes(table: FrameTable, hands: HandSignals, eps: float) -> list[Episode]:
    """Every run of ``hands.engaged`` (already noise-filtered), ordered by start frame."""
    b = table.boxes
    centre = (b[..., 0::2] + b[..., 1::2]) / 2
    out: list[Episode] = []
    for (h, k), (starts, ends) in zip(hands.pairs, column_runs(hands.engaged), strict=True):
        for s, e in zip(starts, ends, strict=True):
            moved = bool(hands.moving[s:e + 1, k].any())
            if not moved:
                kind = "held"
            else:
                shift = np.linalg.norm(centre[e, k] - centre[s, k])
                kind = "moved and put back" if shift < eps else "moved"
            out.append(Episode(table.objects[h], table.objects[k], table.types[k],
                               int(s) + table.first_frame, int(e) + table.first_frame, kind))
    out.sort(key=lambda x: (x.first, x.agent, x.object))
    return [e for e in out if not _incidental(e, out)]


def _incidental(episode: Episode, all_episodes: list[Episode]) -> bool:
    if episode.kind != "held":
        return False
    length = episode.last - episode.first + 1
    covered = np.zeros(length, dtype=bool)
    for other in all_episodes:
        if (other.agent != episode.agent or other is episode
                or other.last - other.first + 1 <= length):
            continue
        lo, hi = max(other.first, episode.first), min(other.last, episode.last)
        if lo <= hi:
            covered[lo - episode.first:hi - episode.first + 1] = True
    return 2 * int(covered.sum()) > length
