"""Colour detection (Section 7.1.1): HSV threshold, opening, closing, median filter, connected
components, and tracking so that instance ids stay stable across frames.

Two segmenters with identical output. :func:`segment_reference` is the straightforward pipeline,
one full-image pass per colour. :func:`Segmenter` thresholds every colour at once: HSV ranges are
boxes, so one 8-bit lookup per channel gives a bit per range and their AND a bit per type; the
bounding region of every type comes from two OR-reductions of that label image, and the filters
and components then run only on each type's padded region, which is small because objects are.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np

from gstl.video.profile import Profile


@dataclass
class Component:
    """A connected component of one type, at detection resolution: box ``x, y, w, h``, pixel
    count, and its mask cropped to the box."""

    type: str
    x: int
    y: int
    w: int
    h: int
    area: int
    mask: np.ndarray = field(repr=False)  # bool (h, w)

    def key(self) -> tuple:
        return (self.type, self.x, self.y, self.w, self.h, self.area)


def _small(image: np.ndarray, profile: Profile) -> np.ndarray:
    scale = profile.scale_for(image.shape[1])
    if scale == 1.0:
        return image
    size = (round(image.shape[1] * scale), round(image.shape[0] * scale))
    return cv2.resize(image, size, interpolation=cv2.INTER_AREA)


def _filters(mask: np.ndarray, profile: Profile) -> np.ndarray:
    if profile.kernel > 1:
        kernel = np.ones((profile.kernel, profile.kernel), np.uint8)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel)
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, kernel)
    if profile.median > 1:
        mask = cv2.medianBlur(mask, profile.median)
    return mask


def _components(mask: np.ndarray, type_: str, min_area: int, ox: int, oy: int) -> list[Component]:
    n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
    out = []
    for k in range(1, n):
        x, y, w, h, area = (int(v) for v in stats[k])
        if area < min_area:
            continue
        out.append(Component(type_, x + ox, y + oy, w, h, area,
                             labels[y:y + h, x:x + w] == k))
    return out


def segment_reference(image: np.ndarray, profile: Profile) -> list[Component]:
    """The straightforward pipeline: for each colour, threshold the whole image, filter, label."""
    hsv = cv2.cvtColor(_small(image, profile), cv2.COLOR_BGR2HSV)
    out = []
    for color in profile.objects:
        mask = np.zeros(hsv.shape[:2], np.uint8)
        for lo, hi in color.ranges:
            mask |= cv2.inRange(hsv, np.array(lo, np.uint8), np.array(hi, np.uint8))
        out += _components(_filters(mask, profile), color.type, color.min_area, 0, 0)
    return out


class Segmenter:
    """The fast pipeline; build once per profile, call per frame."""

    def __init__(self, profile: Profile) -> None:
        self.profile = profile
        ranges = [(t, lo, hi) for t, c in enumerate(profile.objects) for lo, hi in c.ranges]
        self._two_bytes = len(ranges) > 8
        dtype = np.uint16 if self._two_bytes else np.uint8
        lut = np.zeros((256, 1, 3), dtype)
        values = np.arange(256)
        for bit, (_, lo, hi) in enumerate(ranges):
            for c in range(3):
                inside = (values >= lo[c]) & (values <= hi[c])
                lut[inside, 0, c] |= dtype(1 << bit)
        # cv2.LUT on one channel is much faster than on three: one table per channel
        self._luts = [[np.ascontiguousarray(((lut[:, 0, c] >> (8 * byte)) & 0xFF)
                                            .astype(np.uint8)) for c in range(3)]
                      for byte in range(2 if self._two_bytes else 1)]
        type_lut = np.zeros((len(self._luts), 256), np.uint8)
        for bit, (t, _, _) in enumerate(ranges):
            byte, b = divmod(bit, 8)
            type_lut[byte, (np.arange(256) >> b) & 1 == 1] |= np.uint8(1 << t)
        self._type_lut = type_lut
        r = profile.kernel // 2
        self._pad = 4 * r + profile.median // 2 + 2
        self._kernel = np.ones((profile.kernel, profile.kernel), np.uint8)

    def labels(self, hsv: np.ndarray) -> np.ndarray:
        """Bit t set where the pixel lies in one of type t's ranges."""
        h, s, v = cv2.split(hsv)
        out = None
        for (lh, ls, lv), type_lut in zip(self._luts, self._type_lut, strict=True):
            inside = cv2.bitwise_and(cv2.bitwise_and(cv2.LUT(h, lh), cv2.LUT(s, ls)),
                                     cv2.LUT(v, lv))
            bits = cv2.LUT(inside, type_lut)
            out = bits if out is None else cv2.bitwise_or(out, bits)
        return out

    def __call__(self, image: np.ndarray) -> list[Component]:
        profile = self.profile
        hsv = cv2.cvtColor(_small(image, profile), cv2.COLOR_BGR2HSV)
        labels = self.labels(hsv)
        height, width = labels.shape
        # the bounding box of every type at once: OR of the labels over rows and over columns
        columns = np.bitwise_or.reduce(labels, axis=0)
        rows = np.bitwise_or.reduce(labels, axis=1)
        out = []
        p = self._pad
        for t, color in enumerate(profile.objects):
            xs = np.flatnonzero(columns & (1 << t))
            if not len(xs):
                continue
            ys = np.flatnonzero(rows & (1 << t))
            x0, y0 = max(int(xs[0]) - p, 0), max(int(ys[0]) - p, 0)
            x1, y1 = min(int(xs[-1]) + 1 + p, width), min(int(ys[-1]) + 1 + p, height)
            roi = cv2.compare(cv2.bitwise_and(labels[y0:y1, x0:x1], 1 << t), 0, cv2.CMP_GT)
            out += _components(_filters(roi, profile), color.type, color.min_area, x0, y0)
        return out


# --- tracking -----------------------------------------------------------------------------------

@dataclass
class Instance:
    """A tracked object in one frame: the union of its components."""

    id: str
    type: str
    x: int
    y: int
    w: int
    h: int
    mask: np.ndarray = field(repr=False)  # bool (h, w), at detection resolution

    @property
    def box(self) -> tuple[int, int, int, int]:
        return (self.x, self.y, self.x + self.w, self.y + self.h)


def _merge(id_: str, comps: list[Component]) -> Instance:
    x0 = min(c.x for c in comps)
    y0 = min(c.y for c in comps)
    x1 = max(c.x + c.w for c in comps)
    y1 = max(c.y + c.h for c in comps)
    mask = np.zeros((y1 - y0, x1 - x0), bool)
    for c in comps:
        mask[c.y - y0:c.y - y0 + c.h, c.x - x0:c.x - x0 + c.w] |= c.mask
    return Instance(id_, comps[0].type, x0, y0, x1 - x0, y1 - y0, mask)


def _overlap(a: tuple[int, int, int, int], b: tuple[int, int, int, int], margin: int) -> float:
    w = min(a[2], b[2]) - max(a[0], b[0]) + 2 * margin
    h = min(a[3], b[3]) - max(a[1], b[1]) + 2 * margin
    if w <= 0 or h <= 0:
        return 0.0
    area_a = (a[2] - a[0]) * (a[3] - a[1])
    area_b = (b[2] - b[0]) * (b[3] - b[1])
    return w * h / max(1, area_a + area_b - w * h)


@dataclass
class _Track:
    id: str
    box: tuple[int, int, int, int]
    last: int
    velocity: tuple[float, float] = (0.0, 0.0)

    def predicted(self, frame: int) -> tuple[int, int, int, int]:
        steps = frame - self.last
        dx, dy = (round(v * steps) for v in self.velocity)
        x0, y0, x1, y1 = self.box
        return (x0 + dx, y0 + dy, x1 + dx, y1 + dy)


class Tracker:
    """Keeps ids (``cup_1``, ``cup_2``…) by overlap with where each track was last seen,
    moved on by its last velocity.

    Components of one type that overlap the same track are one object split by an occluder (the
    hand across a fork) and are merged. A component that overlaps no track joins the nearest
    track of its type within a fifth of the image width (a fast move), else starts a new track.
    A track unseen for more than ``max_gap`` frames is forgotten.
    """

    def __init__(self, max_gap: int = 15, width: int = 320, margin: int = 2) -> None:
        self.max_gap = max_gap
        self.jump = width / 5
        self.margin = margin
        self.tracks: dict[str, list[_Track]] = {}
        self.counter: dict[str, int] = {}

    def update(self, frame: int, components: list[Component]) -> list[Instance]:
        out: list[Instance] = []
        by_type: dict[str, list[Component]] = {}
        for c in components:
            by_type.setdefault(c.type, []).append(c)
        for type_, comps in by_type.items():
            tracks = [t for t in self.tracks.get(type_, []) if frame - t.last <= self.max_gap + 1]
            self.tracks[type_] = tracks
            predicted = {t.id: t.predicted(frame) for t in tracks}
            assigned: dict[str, list[Component]] = {}
            fresh: list[Component] = []
            for c in sorted(comps, key=lambda c: -c.area):
                box = (c.x, c.y, c.x + c.w, c.y + c.h)
                scores = [(_overlap(box, predicted[t.id], self.margin), t) for t in tracks]
                best = max(scores, key=lambda s: s[0], default=(0.0, None))
                if best[0] > 0:
                    assigned.setdefault(best[1].id, []).append(c)
                else:
                    fresh.append(c)
            for c in fresh:
                cx, cy = c.x + c.w / 2, c.y + c.h / 2
                dist = []
                for t in tracks:
                    b = predicted[t.id]
                    gap_x = max(b[0] - cx, cx - b[2], 0.0)
                    gap_y = max(b[1] - cy, cy - b[3], 0.0)
                    dist.append((gap_x + gap_y, t))
                dist = [(d, t) for d, t in dist if d <= self.jump]
                if dist:
                    assigned.setdefault(min(dist, key=lambda dt: dt[0])[1].id, []).append(c)
                    continue
                number = self.counter.get(type_, 0) + 1
                self.counter[type_] = number
                track = _Track(f"{type_}_{number}", (c.x, c.y, c.x + c.w, c.y + c.h), frame)
                tracks.append(track)
                predicted[track.id] = track.box
                assigned[track.id] = [c]
            for track in tracks:
                if track.id in assigned:
                    instance = _merge(track.id, assigned[track.id])
                    old, new = track.box, instance.box
                    steps = max(frame - track.last, 1)
                    if track.last < frame:
                        track.velocity = (((new[0] + new[2]) - (old[0] + old[2])) / 2 / steps,
                                          ((new[1] + new[3]) - (old[1] + old[3])) / 2 / steps)
                    track.box, track.last = new, frame
                    out.append(instance)
        return out
