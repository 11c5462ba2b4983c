"""Depth glitches in a frame table: a box that jumps away and back within a moment is unseen there.

When a hand passes in front of an object, the depth lifted inside the object's mask is the
hand's for about ten frames: the object's box jumps towards the camera by centimetres and
comes back, while nothing moved it (issue 12 measured a 6 cm jump for ten frames). Read as a
position, the jump breaks the object's relations and the grasp of the hand holding it. It is
no measurement of the object: those frames are read as unseen, which every later step already
handles (relations and contacts are held through unseen frames when they hold on both sides).

Only scene objects are read (a hand moves on its own, fast). A glitch is a run of at
most ``longest`` frames that the box enters with one frame-to-frame step larger than
:data:`JUMP` along some axes and leaves with another along the same axes, landing back within
:data:`JUMP` of where it was before the run along them, every frame of the run lying more than
half of :data:`JUMP` away from there (jitter that steps out and back is no offset held for
several frames). Both jumps are **single steps**, with no jump just before or after them: a
quick move out and back, a lift and set-down, ramps over several frames. An object **carried**
while the other hand passes in front of it travels on during the glitch: when the box does not
land back along every axis, a step counts as a jump only as far as it departs from the steps
beside it (the object's own travel), and the other axes may end anywhere. On 9 held-out sets
of 20 generated takes each (tests/benchmarks/bench_glitches.py), of the true glitch frames 88 %
were found at a precision of 93 % when every axis had to land back and no single step was asked
(51 % of those during manipulations), 90 % at a precision of 100 % so (87 % during
manipulations).
:data:`JUMP` is four standard
deviations of the frame-to-frame change of a still box (95th percentile 0.5 / 1.7 / 0.6 cm in
x / y / z, as measured on 20 real takes; a Gaussian's 95th percentile is 1.96 σ): 1.0 / 3.5 /
1.2 cm. Jitter passes that in one frame with probability below 1e-4 per axis, and twice, out
and back to where it was, practically never; a hand moving an object does not jump out and back
within less than the shortest manipulation (50 frames), so ``longest`` is the dropout bridge of
the mining settings. A take that jitters more than the figures gets four of its own standard
deviations (:func:`jump_sizes`).

Frames where the box is unseen inside a run (a lost detection, a frame the logger dropped) say
nothing about where it was: the frames seen decide whether the run is held away, and a step to
or from an unseen frame is no step beside a jump.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable
from dataclasses import replace

import numpy as np

from gstl.frames import FrameTable
from gstl.mining.noise import STEP_P95, step_std

#: A step beyond this many standard deviations of the jitter is a jump (:data:`JUMP`).
SIGMAS = 4.0
JUMP = tuple(SIGMAS * p / 1.96 for p in STEP_P95)


def jump_sizes(centre: np.ndarray, scene: list[int]) -> np.ndarray:
    """Per axis, :data:`JUMP` or, when the take jitters more than the measured figures, four
    of its own standard deviations of the frame-to-frame change (a robust estimate: 1.4826
    times the median absolute change of the scene objects' centres; moves are few frames)."""
    nominal = np.asarray(JUMP)
    own = step_std(centre, scene)
    return nominal if own is None else np.maximum(nominal, SIGMAS * own)


def glitch_frames(table: FrameTable, longest: int, agents: Iterable[str] = ()) -> np.ndarray:
    """``glitch[t, k]``: frame t of object k lies inside a glitch (see the module docstring).
    Agents (hands) are not read: they move on their own, and fast."""
    n, k_count = table.n_frames, len(table.objects)
    out = np.zeros((n, k_count), dtype=bool)
    if longest <= 0 or n < 3:
        return out
    b = table.boxes
    centre = (b[..., 0::2] + b[..., 1::2]) / 2  # (frames, objects, 3)
    skip = frozenset(agents)
    jump = jump_sizes(centre, [k for k, t in enumerate(table.types) if t not in skip])
    with np.errstate(invalid="ignore"):
        step = np.abs(np.diff(centre, axis=0)) / jump  # NaN where a box is unseen
        jumped = step > 1  # (frames - 1, objects, 3): a jump from t to t + 1, per axis
        big = jumped.any(axis=-1)  # (frames - 1, objects): along some axis
    for k in np.flatnonzero(big.any(axis=0)):
        if table.types[k] in skip:
            continue
        steps = np.flatnonzero(big[:, k])
        i = 0
        while i < len(steps):
            a = steps[i]  # the box leaves at a → a + 1
            landed = None
            for j in range(i + 1, len(steps)):
                e = steps[j]  # ... and jumps again at e → e + 1
                if e - a > longest:
                    break
                # where it lands against where it left: a few frames each side, so that one
                # frame's jitter (y: 1.7 cm at the 95th percentile) does not count as a move
                with np.errstate(invalid="ignore"), warnings.catch_warnings():
                    warnings.simplefilter("ignore", RuntimeWarning)  # all unseen: NaN
                    left = np.nanmedian(centre[max(a - 2, 0):a + 1, k], axis=0)
                    landed_at = np.nanmedian(centre[e + 1:e + 4, k], axis=0)
                back = np.abs(landed_at - left) / jump
                away = np.abs(centre[a + 1:e + 1, k] - centre[a, k]) / jump
                # the axes the box left by: a single jump there (a quick move out and back,
                # a lift and set-down, ramp over several frames), a single jump back, landing
                # within JUMP of where it left
                out_, in_ = _single(jumped[:, k], a), _single(jumped[:, k], e)
                if not (back < 1).all():
                    # an object carried while a hand passes in front of it travels on along
                    # the other axes: there a step is a jump only off the steps beside it
                    out_ &= _off_trend(centre[:, k], a) > jump
                    in_ &= _off_trend(centre[:, k], e) > jump
                # frames unseen inside the run (a lost detection, a dropped frame) say
                # nothing about where the box was: the frames seen decide
                if out_.any() and in_[out_].all() and (back[out_] < 1).all() \
                        and _held_away(away[:, out_]):
                    landed = j
                    break
            if landed is None:
                i += 1
                continue
            out[a + 1:steps[landed] + 1, k] = True
            i = landed + 1
    return out


def _held_away(away: np.ndarray) -> bool:
    """Every frame of the run that is seen lies more than half a jump away (``away[frame,
    axis]`` in jumps), and one is."""
    seen = ~np.isnan(away).any(axis=-1)
    return bool(seen.any() and (away[seen].max(axis=-1) > 0.5).all())


def _off_trend(centre: np.ndarray, t: int) -> np.ndarray:
    """Per axis: how far the step t → t + 1 of the centres ``centre[t, 3]`` departs from the
    mean of the steps just before and after it (a travelling object's own steps)."""
    steps = np.diff(centre[max(t - 1, 0):t + 3], axis=0)
    here = steps[1 if t > 0 else 0]
    rest = np.delete(steps, 1 if t > 0 else 0, axis=0)
    rest = rest[~np.isnan(rest).any(axis=-1)]  # a step to or from an unseen frame: unknown
    with np.errstate(invalid="ignore"):
        return np.abs(here - rest.mean(axis=0)) if len(rest) else np.abs(here)


def _single(jumped: np.ndarray, t: int) -> np.ndarray:
    """Per axis: the step at t is a jump and the steps just before and after it are none."""
    out = jumped[t].copy()
    if t > 0:
        out &= ~jumped[t - 1]
    if t + 1 < len(jumped):
        out &= ~jumped[t + 1]
    return out


def without_glitches(table: FrameTable, longest: int, agents: Iterable[str] = ()
                     ) -> FrameTable:
    """The table with the boxes inside glitches unseen (NaN); the same table when none."""
    glitch = glitch_frames(table, longest, agents)
    if not glitch.any():
        return table
    boxes = table.boxes.copy()
    boxes[glitch] = np.nan
    return replace(table, boxes=boxes)
