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
lifted with its jug) and the longer episode covers it. Two runs of one hand that are one grasp
(each more than half inside the other) are not told apart by which is a frame longer: the
gripping hand touches the plate or board under the glass it holds, over the same frames. The
episode is the object the hand grips: level with it (the two boxes share some height), where
the support is touched only at its top face, else the nearer one.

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
from gstl.mining.hands import HandSignals, box_distance2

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
    # id(episode) -> per frame of it: the hand–object box gap, whether they share some height
    gaps: dict[int, np.ndarray] = {}
    levels: dict[int, np.ndarray] = {}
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
            episode = Episode(table.objects[h], table.objects[k], table.types[k],
                              int(s) + table.first_frame, int(e) + table.first_frame, kind,
                              rider=rider)
            hand, obj = b[s:e + 1, h], b[s:e + 1, k]
            with np.errstate(invalid="ignore"):
                gaps[id(episode)] = np.sqrt(box_distance2(hand.T, obj.T))
                common = np.minimum(hand[:, 5], obj[:, 5]) - np.maximum(hand[:, 4], obj[:, 4])
                levels[id(episode)] = np.where(np.isnan(common), np.nan, common > 0)
            out.append(episode)
    out.sort(key=lambda x: (x.first, x.agent, x.object))
    kept = [e for e in out if not _incidental(e, out, (levels, gaps))]
    kept_ids = {id(e) for e in kept}
    riders = [o for o in out if id(o) not in kept_ids and o.kind != "held"]
    return [replace(e, carried=tuple(sorted({
        o.object for o in riders if o.agent == e.agent and _inside(o, e)}))) for e in kept]


def _inside(inner: Episode, outer: Episode) -> bool:
    shared = min(inner.last, outer.last) - max(inner.first, outer.first) + 1
    return 2 * shared > inner.last - inner.first + 1


Signals = tuple[dict[int, np.ndarray], dict[int, np.ndarray]]


def _median(signal: dict[int, np.ndarray], e: Episode, lo: int, hi: int, unseen: float
            ) -> float:
    """The median of an episode's per-frame signal over frames lo..hi (unseen frames left
    out; ``unseen`` when none is seen)."""
    part = signal[id(e)][lo - e.first:hi - e.first + 1]
    part = part[~np.isnan(part)]
    return float(np.median(part)) if len(part) else unseen


def _grips(a: Episode, b: Episode, lo: int, hi: int, signals: Signals) -> bool:
    """Whether the hand grips ``a``'s object rather than ``b``'s over frames lo..hi.

    A grip is level with the object: the hand's box shares some height with it in most
    frames. A hand above an object's box (or below it) touches only its top (bottom) face:
    the board or plate under the cup it grips. When both are level, or neither, the object
    the hand stands nearer to (median box gap) is the one it grips."""
    levels, gaps = signals
    level_a, level_b = (_median(levels, e, lo, hi, 0.0) > 0.5 for e in (a, b))
    if level_a != level_b:
        return level_a
    return _median(gaps, a, lo, hi, np.inf) < _median(gaps, b, lo, hi, np.inf)


def _dominates(other: Episode, episode: Episode, lo: int, hi: int, signals: Signals) -> bool:
    """Whether ``other`` is what the hand handled in the frames lo..hi it shares with
    ``episode`` (same hand).

    A rider yields to what the hand holds itself. Two runs of the same standing (both riders or
    neither) that are one grasp, each lying more than half inside the other (the glass held
    and the plate under it that the gripping hand touches too, the cup carried and the board
    it stands on, the plate carried and the jug on it), go to the object the hand grips over
    the shared frames (:func:`_grips`): which run is a frame longer says nothing. Otherwise
    the longer run wins (a brush of the cup beside the spoon the hand grips is shorter than
    the grip)."""
    if episode.rider and not other.rider:
        return True
    shared = hi - lo + 1
    length, other_length = episode.last - episode.first + 1, other.last - other.first + 1
    if episode.rider == other.rider and 2 * shared > length and 2 * shared > other_length:
        if _grips(other, episode, lo, hi, signals):
            return True
        if _grips(episode, other, lo, hi, signals):
            return False
    return other_length > length


def _incidental(episode: Episode, all_episodes: list[Episode], signals: Signals) -> bool:
    """Whether more than half of the episode lies inside episodes of the same hand that
    dominate it (:func:`_dominates`)."""
    length = episode.last - episode.first + 1
    covered = np.zeros(length, dtype=bool)
    for other in all_episodes:
        if other.agent != episode.agent or other is episode:
            continue
        lo, hi = max(other.first, episode.first), min(other.last, episode.last)
        if lo <= hi and _dominates(other, episode, lo, hi, signals):
            covered[lo - episode.first:hi - episode.first + 1] = True
    return 2 * int(covered.sum()) > length
