"""Depth glitches in a frame table: a box that jumps away and back within a moment is unseen there.

When a hand passes in front of an object, the depth lifted inside the object's mask is the
hand's for about ten frames: the object's box jumps towards the camera by centimetres and
comes back, while nothing moved it (issue 12 measured a 6 cm jump for ten frames). Read as a
position, the jump breaks the object's relations and the grasp of the hand holding it. It is
no measurement of the object: those frames are read as unseen, which every later step already
handles (relations and contacts are held through unseen frames when they hold on both sides).

Only scene objects are read (a hand moves on its own, fast). A glitch is a run of at
most ``longest`` frames that the box enters with one frame-to-frame step larger than
:data:`JUMP` on some axis and leaves with another, landing back within :data:`JUMP` (on every
axis) of where it was before the run, every frame of the run lying more than half of
:data:`JUMP` away from there (jitter that steps out and back is no offset held for several
frames). :data:`JUMP` is four standard
deviations of the frame-to-frame change of a still box (95th percentile 0.5 / 1.7 / 0.6 cm in
x / y / z, as measured on 20 real takes; a Gaussian's 95th percentile is 1.96 σ): 1.0 / 3.5 /
1.2 cm. Jitter passes that in one frame with probability below 1e-4 per axis, and twice, out
and back to where it was, practically never; a hand moving an object does not jump out and back
within less than the shortest manipulation (50 frames), so ``longest`` is the dropout bridge of
the mining settings. A take that jitters more than the figures gets four of its own standard
deviations (:func:`jump_sizes`).
"""

from __future__ import annotations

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
        big = (step > 1).any(axis=-1)  # (frames - 1, objects): a jump from t to t + 1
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
                back = np.abs(centre[e + 1, k] - centre[a, k]) / jump
                away = np.abs(centre[a + 1:e + 1, k] - centre[a, k]) / jump
                if (back < 1).all() and (away.max(axis=-1) > 0.5).all():
                    landed = j
                    break
            if landed is None:
                i += 1
                continue
            out[a + 1:steps[landed] + 1, k] = True
            i = landed + 1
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
