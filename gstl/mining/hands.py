"""Who handles what: contact, motion and carrying, per hand instance and object instance.

A hand near an object says little on a crowded table (both hands work over it; at ε = 6 cm some
hand is "near" the bowl for most of a take). What marks a manipulation is **contact by one hand
instance** while the object moves with that hand or is held. This module computes, vectorised
over the time axis:

- ``moving[t, k]``: object k moves (its smoothed centre speed is above a threshold; hysteresis
  and a minimum run keep jitter from toggling it);
- ``engaged[t, q]`` for every (agent instance, scene object) pair q: the hand touches the object
  (box distance below ``contact``) and has not left it since. It **leaves** when the gap exceeds
  ``contact + contact_margin`` while the hand moves relative to the object (their smoothed
  velocities differ by more than the motion threshold), or when the gap exceeds ``reach``. A
  measured gap alone is no
  release: a held object's box drifts by centimetres against the hand's (up to 8 cm over a
  take), and a move pauses between its phases (the lift, the carry, the descent), while a hand
  letting go moves away. The object also counts as handled from a frame where it **moves with
  the hand** within ``reach`` (both move, their velocities differ by less than the motion
  threshold): a box that drifted several centimetres off its object may never come within
  ``contact`` of the hand that carries it. Handled so without a touch is not the hand's own
  contact (``carried`` below says so), so a rider moving with the hand stays a rider. A grasp
  first seen that way started when the hand came to rest at the object: it is held back
  through the frames before where the hand stays within ``reach`` and still relative to it
  (the hand sat on the knife from the grasp, the lift only showed it);
- a **push** too slow for the speed signal is motion (:func:`pushed`): the object ends a
  contact run displaced by more than ``contact + contact_margin``, as the hand's own box did;
- ``carried[t, q]``: the object rides on one the hand engages: it touched that object and moved
  with it (both move, their velocities differ by less than the motion threshold) at some frame
  of a stretch in which it stays within ``reach`` of it and the hand engages the carrier. The
  whole stretch is carrying, pauses included (a plate lifted with the cup on it is carried while
  it hangs still in the air): one manipulation, one move of both. Carrying is followed through
  stacks (a cup on a plate on a tray) up to the number of objects; ``engaged`` includes it.

Defaults, derived from the noise figures of real RGB-D recordings (30 fps; static objects: std of
the box centre 0.3/0.9/0.5 cm in x/y/z, frame-to-frame 95th percentile 0.5/1.7/0.6 cm, slow drift
up to 8 cm over a take; manipulations 50–620 frames):

- ``contact`` = 1.5 cm: a grasping hand's box touches the object's (distance ≈ 0); the gap
  between two boxes varies frame to frame by up to ≈ 1.7 cm (the 95th percentile of y), so a
  touch is read below 1.5 cm and kept until the gap exceeds 1.5 + 1.5 = 3 cm
  (``contact_margin`` = 1.5 cm ≈ that jitter), far below the neighbour distance ε (5 cm).
  Two objects carried together stay within ``contact + contact_margin`` of each other;
- motion: the centre is averaged over ``window`` = 0.5 s (15 frames at 30 fps) and the speed is
  the difference of two such averages, before and after the frame, over the time between them.
  Jitter is correlated from frame to frame (the ratio of the frame-to-frame 95th percentile to
  the std, 1.7/1.96/0.9 in y, gives an AR(1) coefficient ≈ 0.5; ≈ 0.6 in x, 0.8 in z), so
  averaging 15 frames cuts the std only by ≈ 2 (y) to 1.3 (z): a still object's smoothed speed
  then has std ≈ 1.6 cm/s (95th percentile 2.6, 99.9th 4.1 cm/s on tables with exactly these
  figures). The threshold ``speed`` = 6 cm/s lies above that, while a manipulation (20 cm in
  1–2 s, ≥ 10 cm/s) passes; drift (8 cm over 20 s, 0.4 cm/s) stays far below. Motion ends below
  half the threshold (hysteresis), and runs shorter than ``min_motion`` = 0.2 s are dropped (a
  jump of the detector is not a move).
- ``reach`` = 10 cm: the farthest a held object's box may stand from the hand's. The measured
  boxes of a hand and the object it holds separate by the drift of either (up to 8 cm over a
  take) plus the frame-to-frame jitter (95th percentile 1.7 cm in y): 8 + 1.7 ≈ 10 cm.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from gstl.errors import GstlError
from gstl.frames import FrameTable

#: Hand–object contact distance and its release margin (metres); see the module docstring.
DEFAULT_CONTACT = 0.015
DEFAULT_CONTACT_MARGIN = 0.015
#: Motion: speed threshold (m/s), averaging window (s), shortest motion run (s).
DEFAULT_SPEED = 0.06
DEFAULT_WINDOW = 0.5
DEFAULT_MIN_MOTION = 0.2
#: Farthest gap of a grasp (metres): the largest drift plus the jitter; see the docstring.
DEFAULT_REACH = 0.10


@dataclass(frozen=True)
class Motion:
    """Thresholds of the contact and motion signals (units of the frame table, seconds)."""

    contact: float = DEFAULT_CONTACT
    contact_margin: float = DEFAULT_CONTACT_MARGIN
    speed: float = DEFAULT_SPEED
    window: float = DEFAULT_WINDOW
    min_motion: float = DEFAULT_MIN_MOTION
    fps: float = 30.0
    reach: float = DEFAULT_REACH

    def check(self) -> None:
        for name in ("contact", "speed", "window", "fps", "reach"):
            if not getattr(self, name) > 0:
                raise GstlError(f"--{name.replace('_', '-')} must be positive, found "
                                f"{getattr(self, name)}")
        for name in ("contact_margin", "min_motion"):
            if not getattr(self, name) >= 0:
                raise GstlError(f"--{name.replace('_', '-')} must not be negative, found "
                                f"{getattr(self, name)}")


@dataclass(frozen=True, eq=False)
class HandSignals:
    """``engaged[t, q]``: agent instance ``pairs[q][0]`` handles scene object ``pairs[q][1]``
    (indices into the table's objects); ``moving[t, k]``: object k moves; ``carried[t, q]``:
    the handling is carrying through another object, not the hand's own contact."""

    objects: tuple[str, ...]
    pairs: tuple[tuple[int, int], ...]
    engaged: np.ndarray
    moving: np.ndarray
    carried: np.ndarray | None = None
    #: ``velocity[t, k, 3]``: the smoothed velocity the motion signal was read from
    velocity: np.ndarray | None = None

    def with_engaged(self, engaged: np.ndarray) -> HandSignals:
        carried = None if self.carried is None else self.carried & engaged
        return HandSignals(self.objects, self.pairs, engaged, self.moving, carried,
                           self.velocity)


def hysteresis(on: np.ndarray, off: np.ndarray, initial: np.ndarray | None = None,
               axis: int = 0) -> np.ndarray:
    """Along ``axis``: true from a frame where ``on`` holds until the next frame where ``off``
    holds (exclusive); before the first event, ``initial`` (default false). ``on`` wins where
    both hold."""
    on_t, off_t = np.moveaxis(on, axis, -1), np.moveaxis(off, axis, -1)
    shape = on_t.shape
    n = shape[-1]
    on2, off2 = on_t.reshape(-1, n), off_t.reshape(-1, n)
    state = on2.copy()
    # only rows with a frame where neither event holds need the scan (most pairs are far apart)
    rows = np.flatnonzero(~(on2 | off2).all(axis=1))
    if len(rows):
        sub_on, sub_off = on2[rows], off2[rows]
        code = 2 * np.arange(n, dtype=np.int32) + sub_on  # the last event wins; on over off
        last = np.maximum.accumulate(np.where(sub_on | sub_off, code, -1), axis=-1)
        sub = (last & 1).astype(bool) & (last >= 0)
        if initial is not None:
            sub |= (last < 0) & initial.reshape(-1)[rows][:, None]
        state[rows] = sub
    return np.moveaxis(state.reshape(shape), -1, axis)


def drop_short(signal: np.ndarray, min_len: int) -> np.ndarray:
    """Along axis 0 of a (frames, columns) Boolean array: runs shorter than ``min_len`` go."""
    if min_len <= 1 or signal.shape[0] == 0:
        return signal
    out = signal.copy()
    padded = np.zeros((signal.shape[0] + 2, signal.shape[1]), dtype=np.int8)
    padded[1:-1] = signal
    for j in range(signal.shape[1]):
        change = np.flatnonzero(np.diff(padded[:, j]))
        for a, b in zip(change[0::2], change[1::2], strict=True):
            if b - a < min_len:
                out[a:b, j] = False
    return out


def through_unseen(state: np.ndarray, unseen: np.ndarray) -> np.ndarray:
    """Along axis 0: a contact held when the hand or the object drops out of view lasts through
    the unseen frames only if it still holds at the next frame where both are seen (a hand
    grasping an object occludes it: the detector loses one of them for a few frames, and
    the grasp has not ended). Unseen frames after the last seen one end it."""
    n = state.shape[0]
    if n == 0 or not unseen.any():
        return state & ~unseen
    frames = np.arange(n).reshape(-1, 1)
    # per frame: the index of the next frame where both are seen (n if none)
    nxt = np.where(unseen, n, frames)
    nxt = np.minimum.accumulate(nxt[::-1], axis=0)[::-1]
    padded = np.concatenate([state & ~unseen, np.zeros((1, state.shape[1]), dtype=bool)])
    ahead = np.take_along_axis(padded, nxt, axis=0)
    return np.where(unseen, state & ahead, state)


def box_distance2(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Squared minimal distance between boxes ``a[6, ...]`` and ``b[6, ...]`` (NaN if absent)."""
    total = np.zeros(a.shape[1:])
    for k in range(3):
        gap = np.maximum(np.maximum(a[2 * k] - b[2 * k + 1], b[2 * k] - a[2 * k + 1]), 0.0)
        total += gap * gap
    return total


def smoothed_velocity(table: FrameTable, motion: Motion) -> np.ndarray:
    """``v[t, k, 3]``: difference of the centre averaged over ``window`` before and after t,
    per second (NaN where the object is not seen on both sides)."""
    b = table.boxes
    centre = b[..., 0::2] + b[..., 1::2]
    centre *= 0.5  # (frames, objects, 3)
    w = max(1, int(round(motion.window * motion.fps)))
    seen = ~np.isnan(centre)
    all_seen = bool(seen.all())
    filled = centre if all_seen else np.where(seen, centre, 0.0)
    n = centre.shape[0]

    def windows(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Sums over the w frames before t and the w frames after t, for every t."""
        total = np.empty((n + 1,) + values.shape[1:])
        total[0] = 0.0
        np.cumsum(values, axis=0, out=total[1:])
        before = total[:n].copy()  # values[t - w .. t - 1]: total[t] - total[max(t - w, 0)]
        if w < n:
            before[w:] -= total[:n - w]
        after = np.empty_like(before)  # values[t + 1 .. t + w]: total[min(t+1+w, n)] - total[t+1]
        k = max(0, n - w - 1)  # frames whose window ends inside the table
        after[:k] = total[w + 1:w + 1 + k]
        after[k:] = total[n]
        after -= total[1:n + 1]
        return before, after

    before_sum, after_sum = windows(filled)
    if all_seen:  # every object seen in every frame: the counts follow from the positions
        t = np.arange(n, dtype=float)
        before_count = np.minimum(t, w).reshape(-1, 1, 1)
        after_count = np.minimum(n - 1 - t, w).reshape(-1, 1, 1)
    else:
        before_count, after_count = windows(seen.astype(float))
    with np.errstate(invalid="ignore", divide="ignore"):
        before = np.where(before_count > 0, before_sum / np.maximum(before_count, 1), np.nan)
        after = np.where(after_count > 0, after_sum / np.maximum(after_count, 1), np.nan)
    span = (w + 1) / motion.fps  # seconds between the two window centres
    return (after - before) / span


def moving_objects(velocity: np.ndarray, motion: Motion) -> np.ndarray:
    """``moving[t, k]`` from the smoothed speed, with hysteresis and a minimum run."""
    speed = np.linalg.norm(velocity, axis=-1)
    known = ~np.isnan(speed)
    speed = np.where(known, speed, 0.0)
    state = hysteresis(speed > motion.speed, speed < motion.speed / 2)
    return drop_short(state, int(round(motion.min_motion * motion.fps)))


def _stretch_with(base: np.ndarray, seed: np.ndarray) -> np.ndarray:
    """The runs of the Boolean vector ``base`` that contain a frame where ``seed`` holds."""
    out = np.zeros_like(base)
    if not (base & seed).any():
        return out
    padded = np.concatenate(([False], base, [False]))
    change = np.flatnonzero(padded[1:] != padded[:-1])
    starts, ends = change[0::2], change[1::2]  # [start, end) per run
    count = np.concatenate(([0], np.cumsum(seed & base)))
    for a, b in zip(starts, ends, strict=True):
        if count[b] > count[a]:
            out[a:b] = True
    return out


def hand_signals(table: FrameTable, agents: Iterable[str], motion: Motion = Motion()
                 ) -> HandSignals:
    """Contact and carrying for every (agent instance, scene object) pair of the table."""
    motion.check()
    agent_set = frozenset(agents)
    types = table.types
    hands = [k for k, t in enumerate(types) if t in agent_set]
    scene = [k for k, t in enumerate(types) if t not in agent_set]
    pairs = tuple((h, k) for h in hands for k in scene)
    n = table.n_frames
    velocity = smoothed_velocity(table, motion)
    moving = moving_objects(velocity, motion)
    if not pairs:
        empty = np.zeros((n, 0), dtype=bool)
        return HandSignals(table.objects, pairs, empty, moving, empty, velocity)
    b = np.ascontiguousarray(table.boxes.transpose(2, 1, 0))  # (coordinate, object, frame)
    near2, far2 = motion.contact ** 2, (motion.contact + motion.contact_margin) ** 2
    reach2 = max(motion.reach, motion.contact + motion.contact_margin) ** 2
    H = [h for h, _ in pairs]
    K = [k for _, k in pairs]
    d2 = box_distance2(b[:, H], b[:, K])
    with np.errstate(invalid="ignore"):
        on = d2 < near2
        # a zero margin reads contact frame by frame (no memory: no release margin, no hold
        # through unseen frames, no hold while moving together)
        plain = motion.contact_margin == 0
        if plain:
            off = ~on
        else:  # NaN (a box unseen): neither; the hold through unseen frames decides
            rel = _relative_speed(velocity, H, K)
            off = (d2 > reach2) | ((d2 > far2) & (rel >= motion.speed))
            # moving with the hand, within reach, is a grasp too: a box that drifted off
            # the object may never come within the contact distance of the hand holding it
            # (it counts as carrying: handled, not touched)
            along = (rel < motion.speed) & moving[:, H].T & moving[:, K].T & (d2 <= reach2)
        engaged = hysteresis(on, off, axis=-1).T
        if not plain:
            engaged = through_unseen(engaged, np.isnan(d2).T)
        direct = engaged.copy()
        if not plain and along.any():
            start = on | (along & ~off)
            held = hysteresis(start, off, axis=-1)
            # a grasp first seen when the hand carries the object off (its box drifted off
            # the hand's, never within contact): the hand held it from when it came to rest at
            # it, the frames before where it stays within reach and still relative to it
            late = held & ~on
            late[:, 1:] &= ~held[:, :-1]
            if late.any():
                rest = (d2 <= reach2) & (rel < motion.speed)
                for q in np.flatnonzero(late.any(axis=1)):
                    start[q] |= _stretch_with(rest[q], late[q])
                held = hysteresis(start, off, axis=-1)
            engaged = through_unseen(held.T, np.isnan(d2).T)
    if not plain:
        moving = moving | pushed(table, direct, pairs, moving, motion)
    rows = np.flatnonzero(moving[:, scene].sum(axis=1) >= 2)  # carrying needs two moving
    if len(scene) > 1 and len(rows) and not plain:
        obj_pairs = [(i, j) for i in scene for j in scene if i != j]
        I = [i for i, _ in obj_pairs]
        J = [j for _, j in obj_pairs]
        sub = b[:, :, rows]
        with np.errstate(invalid="ignore"):
            dd = box_distance2(sub[:, I], sub[:, J]).T  # (rows, obj pairs)
            rel = np.linalg.norm(velocity[rows][:, I] - velocity[rows][:, J], axis=-1)
            together_rows = ((dd <= far2) & (rel < motion.speed) & moving[rows][:, I]
                             & moving[rows][:, J])
        live = np.flatnonzero(together_rows.any(axis=0))
        if len(live):
            together = np.zeros((n, len(live)), dtype=bool)
            together[rows] = together_rows[:, live]
            live_pairs = [obj_pairs[c] for c in live]
            with np.errstate(invalid="ignore"):
                d_ij = box_distance2(b[:, [i for i, _ in live_pairs]],
                                  b[:, [j for _, j in live_pairs]]).T
            within = ~(d_ij > reach2)  # an unseen box does not end the stretch
            q_of = {p: q for q, p in enumerate(pairs)}
            for _ in range(len(scene) - 1):  # follow stacks: carried by what is carried
                changed = False
                for c, (i, j) in enumerate(live_pairs):  # i carried by j
                    for h in hands:
                        carrier = engaged[:, q_of[(h, j)]]
                        if not (carrier & together[:, c]).any():
                            continue
                        add = _stretch_with(within[:, c] & carrier, together[:, c])
                        rider = engaged[:, q_of[(h, i)]]
                        if (add & ~rider).any():
                            engaged[:, q_of[(h, i)]] = rider | add
                            changed = True
                if not changed:
                    break
    return HandSignals(table.objects, pairs, engaged, moving, engaged & ~direct, velocity)


def pushed(table: FrameTable, direct: np.ndarray, pairs: tuple[tuple[int, int], ...],
           moving: np.ndarray, motion: Motion) -> np.ndarray:
    """``moving[t, k]`` for objects a hand moved too slowly for the speed signal: a contact
    run of one hand (``direct[t, q]``) in which object k never moves by speed, but its box
    ends displaced from where it started, by more than ``contact + contact_margin`` (the gap
    at which a grasp is let go) and, within half that displacement, as the hand's own box did.

    A knife slid 14 cm across the table over 15 s moves at about 1 cm/s, slower than the slow
    drift of a measured box (up to 8 cm over a take); the speed threshold, set above the
    jitter, never sees it, the object's still stretch then spans the whole take, and no
    relation it changed is read. What tells the push from drift is the hand: a measured box
    drifts on its own, while a pushed object travels with the hand that touches it. Ends of the
    run are read as medians over the motion window, so jitter does not move them. The whole
    run is motion (frames inside it are read as they are, with hysteresis)."""
    out = np.zeros_like(moving)
    w = max(1, int(round(motion.window * motion.fps)))
    least = motion.contact + motion.contact_margin
    b = table.boxes
    used = np.flatnonzero(direct.any(axis=0))
    if not len(used):
        return out
    padded = np.zeros((len(used), direct.shape[0] + 2), dtype=np.int8)
    padded[:, 1:-1] = direct[:, used].T
    col, pos = np.nonzero(np.diff(padded, axis=1))  # run starts and ends + 1, per column
    runs = [(s, e, *pairs[used[c]]) for c, s, e in zip(col[0::2], pos[0::2], pos[1::2] - 1,
                                                          strict=True)
            if e - s + 1 >= 2 * w and not moving[s:e + 1, pairs[used[c]][1]].any()]
    if not runs:
        return out
    # per run and end (first / last w frames), the centres of the object and the hand
    s_, e_, h_, k_ = (np.array(x) for x in zip(*runs, strict=True))
    frames = np.arange(w)
    heads = (s_[:, None] + frames)[:, :, None]  # (runs, w, 1)
    tails = (e_[:, None] + 1 - w + frames)[:, :, None]
    who = np.stack([k_, h_], axis=1)[:, None, :]  # (runs, 1, 2): object, hand
    centre = (b[..., 0::2] + b[..., 1::2]) / 2 if len(runs) > 64 else None

    def at(rows: np.ndarray) -> np.ndarray:
        if centre is not None:
            return centre[rows, who]
        box = b[rows, who]  # (runs, w, 2, 6)
        return (box[..., 0::2] + box[..., 1::2]) / 2

    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # unseen throughout: NaN, no push
        shift = np.nanmedian(at(tails), axis=1) - np.nanmedian(at(heads), axis=1)  # (runs, 2, 3)
    own = np.linalg.norm(shift[:, 0], axis=-1)
    apart = np.linalg.norm(shift[:, 0] - shift[:, 1], axis=-1)
    for r in np.flatnonzero((own > least) & (apart < own / 2)):
        out[s_[r]:e_[r] + 1, k_[r]] = True
    return out


def _relative_speed(velocity: np.ndarray, H: list[int], K: list[int]) -> np.ndarray:
    """``rel[q, t]``: the speed of hand ``H[q]`` relative to object ``K[q]`` (NaN if unknown)."""
    out = np.empty((len(H), velocity.shape[0]))
    for q, (h, k) in enumerate(zip(H, K, strict=True)):
        diff = velocity[:, h] - velocity[:, k]
        out[q] = np.sqrt(np.einsum("ij,ij->i", diff, diff))
    return out
