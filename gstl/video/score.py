"""Scoring detections against the renderer's ground truth: 2D IoU per type over frames where the
object is not occluded, and agreement of the directional relation between nearby pairs."""

from __future__ import annotations

import csv
import os
from collections import defaultdict
from dataclasses import dataclass

import numpy as np

from gstl.frames import FrameTable
from gstl.space.directions import box_distance, directions_of, relation3

VISIBLE = 0.9  # a ground-truth object counts as not occluded from this visible fraction


def read_truth2d(path: str | os.PathLike[str]) -> dict[tuple[int, str], tuple]:
    out = {}
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            out[(int(row["frame"]), row["object"])] = (
                int(row["u0"]), int(row["v0"]), int(row["u1"]), int(row["v1"]),
                float(row["visible"]))
    return out


def iou(a, b) -> float:
    w = min(a[2], b[2]) - max(a[0], b[0])
    h = min(a[3], b[3]) - max(a[1], b[1])
    if w <= 0 or h <= 0:
        return 0.0
    inter = w * h
    return inter / ((a[2] - a[0]) * (a[3] - a[1]) + (b[2] - b[0]) * (b[3] - b[1]) - inter)


def mean_iou(truth2d: dict, boxes2d: list[tuple], frames: set[int] | None = None,
             visible: float = VISIBLE) -> dict[str, float]:
    """Mean IoU per type over (frame, object) with the object visible; ids as in the truth
    (a missing detection counts 0)."""
    detected = {(f, obj): (u0, v0, u1, v1) for f, obj, _, u0, v0, u1, v1 in boxes2d}
    scores: dict[str, list[float]] = defaultdict(list)
    for (f, obj), (u0, v0, u1, v1, vis) in truth2d.items():
        if vis < visible or (frames is not None and f not in frames):
            continue
        box = detected.get((f, obj))
        scores[obj.rsplit("_", 1)[0]].append(0.0 if box is None else iou((u0, v0, u1, v1), box))
    return {t: float(np.mean(v)) for t, v in sorted(scores.items())}


def label(a, b, tol: float) -> frozenset[str]:
    return frozenset(directions_of(relation3(a, b, tol)))


@dataclass
class Agreement:
    agree: int
    total: int
    disagreements: list[tuple]

    @property
    def rate(self) -> float:
        return self.agree / self.total if self.total else 1.0


def relation_agreement(truth: FrameTable, detected: FrameTable, epsilon: float, delta: float,
                       frames: set[int] | None = None) -> Agreement:
    """Per (frame, ordered pair within ε in the truth): do the direction sets agree?"""
    col = {o: k for k, o in enumerate(detected.objects)}
    agree = total = 0
    bad = []
    for t in range(truth.n_frames):
        f = truth.first_frame + t
        if frames is not None and f not in frames:
            continue
        td = f - detected.first_frame
        for i, a in enumerate(truth.objects):
            for j, b in enumerate(truth.objects):
                if j <= i:
                    continue
                ba, bb = truth.boxes[t, i], truth.boxes[t, j]
                if np.isnan(ba[0]) or np.isnan(bb[0]) or box_distance(ba, bb) >= epsilon:
                    continue
                total += 1
                want = label(ba, bb, delta)
                got = None
                if 0 <= td < detected.n_frames and a in col and b in col:
                    da, db = detected.boxes[td, col[a]], detected.boxes[td, col[b]]
                    if not (np.isnan(da[0]) or np.isnan(db[0])):
                        got = label(da, db, delta)
                if got == want:
                    agree += 1
                else:
                    bad.append((f, a, b, sorted(want), None if got is None else sorted(got)))
    return Agreement(agree, total, bad)
