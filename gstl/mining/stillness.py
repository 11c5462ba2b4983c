"""Still stretches: the box of an object that does not move, estimated once per stretch.

A still object's measured box jitters (std of the centre 0.3 / 0.9 / 0.5 cm in x / y / z on
real takes) while the object itself has not moved. Read frame by frame, a relation whose true
gap lies within about a centimetre of ε flips between frames; a hysteresis that holds it once
it started then turns every such pair into neighbours (a gap of 5.5 cm dips below 5 cm at some
frame of a long take, and the relation ends only beyond ε + margin). Neither is a measurement of
the scene: between two moves nothing changed.

So each object's track is cut into **still stretches**, the maximal runs of frames where its
motion signal (:func:`gstl.mining.hands.moving_objects`) is off and has been off for ``guard``
frames on either side, and during a stretch its box is
the stretch's per-coordinate median (frames where it is unseen left out). The median of N
frames has the jitter's spread shrunk by about √N (less for correlated jitter), and a glitch or
the tail of a move at the stretch's ends does not shift it. A relation between two still
objects is then read once from their stretch boxes, with ε and δ as they are, and changes only
where one of them starts or stops moving — the situation the paper's "Always" formulas describe.
The guard is the motion signal's time resolution: the speed is the difference of two averages
over the motion window, so a move is seen up to one window after it starts (a cup lifted with
its plate may be flagged a few frames after the plate); within a window of a moving run the
object's own measured box is read, with hysteresis.
Slow drift of the measurement (up to 8 cm over a take) is not removed: it is a shift of the
whole stretch, which no average undoes.
"""

from __future__ import annotations

import warnings
from collections.abc import Iterable, Sequence

import numpy as np


def stretches(still: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(starts, ends), inclusive, of the runs of True of a Boolean vector."""
    padded = np.concatenate(([False], still, [False]))
    change = np.flatnonzero(padded[1:] != padded[:-1])
    return change[0::2], change[1::2] - 1


def still_frames(moving: np.ndarray, guard: int = 0) -> np.ndarray:
    """``still[t, k]``: object k does not move at any frame within ``guard`` frames of t."""
    n = moving.shape[0]
    if guard <= 0 or n == 0:
        return ~moving
    count = np.zeros((n + 1,) + moving.shape[1:], dtype=np.int64)
    np.cumsum(moving, axis=0, out=count[1:])
    lo = np.maximum(np.arange(n) - guard, 0)
    hi = np.minimum(np.arange(n) + guard + 1, n)
    return count[hi] - count[lo] == 0


def still_boxes(boxes: np.ndarray, still: np.ndarray,
                objects: Iterable[int] | None = None) -> np.ndarray:
    """``boxes[t, k, 6]`` with every still stretch of object k (runs of ``still[:, k]``)
    replaced by the stretch's per-coordinate median; other frames and unseen (NaN) frames as
    they are. ``objects``: only these (default all)."""
    out = boxes.copy()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # a stretch never seen: NaN median
        for k in range(boxes.shape[1]) if objects is None else objects:
            seen = ~np.isnan(boxes[:, k, 0])
            count = np.concatenate(([0], np.cumsum(~seen)))
            for a, b in zip(*stretches(still[:, k]), strict=True):
                rows = slice(a, b + 1)
                if count[b + 1] == count[a]:  # seen throughout: the plain median is faster
                    out[rows, k] = np.median(boxes[rows, k], axis=0)
                else:
                    median = np.nanmedian(boxes[rows, k], axis=0)
                    out[rows, k] = np.where(seen[rows, None], median, np.nan)
    return out


def joint_stretches(boxes: np.ndarray, moving: np.ndarray, velocity: np.ndarray,
                    pairs: Sequence[tuple[int, int]], speed: float, guard: int,
                    min_run: int) -> dict[int, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """Per pair index p of ``pairs`` (i, j) that moves together at some frame: ``(mask[t],
    a[t, 6], b[t, 6])``, the frames of its joint stretches where both are seen and the boxes
    of i and j there, in j's frame, replaced by their medians over each stretch."""
    from gstl.mining.hands import drop_short, hysteresis

    out = {}
    for p, (i, j) in enumerate(pairs):
        both = np.flatnonzero(moving[:, i] & moving[:, j])
        if not len(both):  # most pairs never move at once
            continue
        with np.errstate(invalid="ignore"):
            diff = velocity[both, i] - velocity[both, j]
            if not (np.einsum("ij,ij->i", diff, diff) < speed * speed).any():
                continue
            diff = velocity[:, i] - velocity[:, j]
            rel = np.sqrt(np.einsum("ij,ij->i", diff, diff))
            together = moving[:, i] & moving[:, j] & (rel < speed)
        with np.errstate(invalid="ignore"):
            apart = hysteresis(rel > speed, rel < speed / 2)
        apart = drop_short(apart[:, None], min_run)
        calm = still_frames(apart, guard)[:, 0]
        seen = ~(np.isnan(boxes[:, i, 0]) | np.isnan(boxes[:, j, 0]))
        centre = (boxes[:, j, 0::2] + boxes[:, j, 1::2]) / 2
        shift = np.repeat(centre, 2, axis=-1)  # (frames, 6): j's centre per coordinate
        mask = np.zeros(len(calm), dtype=bool)
        a = np.full((len(calm), 6), np.nan)
        b = np.full((len(calm), 6), np.nan)
        count = np.concatenate(([0], np.cumsum(together)))
        for s, e in zip(*stretches(calm), strict=True):
            if count[e + 1] == count[s]:
                continue  # still together, never moved together: the own stretches decide
            rows = np.arange(s, e + 1)[seen[s:e + 1]]
            if not len(rows):
                continue
            mask[rows] = True
            a[rows] = np.median(boxes[rows, i] - shift[rows], axis=0)
            b[rows] = np.median(boxes[rows, j] - shift[rows], axis=0)
        if mask.any():
            out[p] = (mask, a, b)
    return out


def rest_on_supports(boxes: np.ndarray, still: np.ndarray, objects: Sequence[int],
                     tol: float, band: float, inplace: bool = False) -> np.ndarray:
    """``boxes`` with a still object that stands on another still one set down on it.

    Rigid objects do not sink into each other, and a stacked object rests on what is under it:
    when the footprints of two still boxes share more than ``tol`` in x and in y, and the
    upper box's bottom lies within ``band`` of the lower box's top (nearer to that top than to
    the lower box's bottom: two objects side by side on the table are no stack), the measured
    gap or overlap in z is noise (the height of a tall box drifts with its measured size), and
    the upper box is shifted in z to touch. The nearest support wins; one pass (a stack of
    three is set down on the measured middle box). Other frames and unseen boxes as they are.
    ``boxes`` are still boxes (:func:`still_boxes`: constant over each still stretch);
    ``inplace``: change them rather than a copy.
    """
    objects = list(objects)
    if band <= 0 or len(objects) < 2 or not len(boxes):
        return boxes if inplace else boxes.copy()
    # a still box changes only where its stretch (or its being seen) does: the test runs once
    # per run of frames where neither changes for any object, on that run's first frame
    calm = still[:, objects]
    unseen = np.isnan(boxes[:, objects, 0])
    cut = ((calm[1:] != calm[:-1]) | (unseen[1:] != unseen[:-1])).any(axis=1)
    starts = np.concatenate(([0], 1 + np.flatnonzero(cut)))
    sub, calm = boxes[starts][:, objects], calm[starts]
    best = np.full((len(starts), len(objects)), np.inf)
    shift = np.zeros_like(best)
    with np.errstate(invalid="ignore"):
        for a in range(len(objects)):
            for b in range(len(objects)):
                if a == b:
                    continue
                # footprints shared in x first: most pairs never share one, and the rest of
                # the test runs on the frames that pass
                shared = (np.minimum(sub[:, a, 1], sub[:, b, 1])
                          - np.maximum(sub[:, a, 0], sub[:, b, 0])) > tol
                t = np.flatnonzero(shared & calm[:, a] & calm[:, b])
                if not len(t):
                    continue
                bx, by = sub[t, a], sub[t, b]
                d = bx[:, 4] - by[:, 5]
                near = ((np.abs(d) < band) & (np.abs(d) < np.abs(bx[:, 4] - by[:, 4]))
                        & ((np.minimum(bx[:, 3], by[:, 3])
                            - np.maximum(bx[:, 2], by[:, 2])) > tol)
                        & (np.abs(d) < best[t, a]))
                t, d = t[near], d[near]
                best[t, a] = np.abs(d)
                shift[t, a] = d
    out = boxes if inplace else boxes.copy()
    if not shift.any():
        return out
    run = np.zeros(len(boxes), dtype=np.int64)
    run[starts[1:]] = 1
    run = np.cumsum(run)
    for a, x in enumerate(objects):
        if shift[:, a].any():
            down = shift[run, a]
            out[:, x, 4] -= down
            out[:, x, 5] -= down
    return out
