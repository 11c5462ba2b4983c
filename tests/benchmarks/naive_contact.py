"""The naive contact rule, the baseline of the mining-fidelity benchmark.

An episode is a maximal run of frames in which one hand's box is within 1 cm of an object's box,
kept when it lasts at least 15 frames. A frame where either box is missing breaks the run.
"""

from __future__ import annotations

import numpy as np

from gstl.frames import FrameTable

THRESHOLD = 0.01  # metres
MIN_FRAMES = 15


def box_gaps(table: FrameTable, a: int, b: int) -> np.ndarray:
    """Minimal distance between the boxes of objects a and b in every frame (NaN if absent)."""
    x, y = table.boxes[:, a], table.boxes[:, b]
    total = np.zeros(table.n_frames)
    for k in range(3):
        gap = np.maximum(np.maximum(x[:, 2 * k] - y[:, 2 * k + 1], y[:, 2 * k] - x[:, 2 * k + 1]),
                         0.0)
        total += gap * gap
    return np.sqrt(total)


def runs(mask: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs of True as (start, end) indices, inclusive."""
    padded = np.r_[False, mask, False].astype(np.int8)
    edges = np.diff(padded)
    starts, ends = np.flatnonzero(edges == 1), np.flatnonzero(edges == -1) - 1
    return list(zip(starts.tolist(), ends.tolist(), strict=True))


def naive_episodes(table: FrameTable, hand_type: str = "hand", threshold: float = THRESHOLD,
                   min_frames: int = MIN_FRAMES) -> list[dict]:
    """``{"agent", "object", "first", "last"}`` per episode, frames as in the table."""
    hands = [k for k, t in enumerate(table.types) if t == hand_type]
    scene = [k for k, t in enumerate(table.types) if t != hand_type]
    out = []
    for h in hands:
        for o in scene:
            with np.errstate(invalid="ignore"):
                near = box_gaps(table, h, o) <= threshold  # NaN compares False
            for s, e in runs(near):
                if e - s + 1 >= min_frames:
                    out.append({"agent": table.objects[h], "object": table.objects[o],
                                "first": table.first_frame + s, "last": table.first_frame + e})
    return sorted(out, key=lambda ep: (ep["first"], ep["agent"], ep["object"]))
