"""From an RGB-D video to a frame table: detect, track, lift (the ``gstl preprocess`` pipeline).

Also lifts 2D boxes or masks from any other detector (a CSV ``frame,object,type,u0,v0,u1,v1``
with an optional ``mask`` column naming a mask image), so the frame table does not depend on
the HSV detector.
"""

from __future__ import annotations

import csv
import io
import json
import logging
import math
import os
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import cv2
import numpy as np

from gstl.errors import GstlError, read_user_text
from gstl.frames import FrameTable, from_rows
from gstl.video.camera import Camera
from gstl.video.detect import Component, Segmenter, Tracker
from gstl.video.io import ColorSource, DepthSource, VideoWriter, check_aligned, prefetch
from gstl.video.lift import MaskLifter, lift_box, lift_mask, lift_mask_2d
from gstl.video.overlay import draw_overlay
from gstl.video.profile import Profile

BOX_COLUMNS = ("frame", "object", "type", "u0", "v0", "u1", "v1")
LIFTS = ("surface", "nearest")
log = logging.getLogger("gstl")


@dataclass
class Result:
    """The frame table and the 2D boxes (full-resolution pixels, end exclusive) per frame."""

    table: FrameTable
    boxes2d: list[tuple] = field(default_factory=list)


def sidecar(video: str | os.PathLike[str]) -> Path:
    """``demo1.mp4`` → ``demo1.json`` (fps, camera, script), written by ``gstl synth``."""
    p = Path(video)
    return p.with_name(p.stem + ".json") if p.is_file() else p.with_name(p.name + ".json")


def find_depth(video: str | os.PathLike[str]) -> Path | None:
    """The depth stack beside a video: ``<stem>_depth.npz``, ``<stem>_depth/`` or
    ``<stem>.depth.npz``."""
    p = Path(video)
    stem = p.stem if p.is_file() else p.name
    for candidate in (p.with_name(f"{stem}_depth.npz"), p.with_name(f"{stem}_depth"),
                      p.with_name(f"{stem}.depth.npz")):
        if candidate.exists():
            return candidate
    return None


def resolve_camera(video: str | os.PathLike[str], profile: Profile,
                   camera: Camera | None, width: int, height: int) -> Camera | None:
    """The explicit camera, else the profile's, else the one in the video's sidecar JSON; its
    intrinsics rescaled when the video has another resolution of the same aspect.

    A profile's camera that another pose or lens than the video's own sidecar records is
    refused, not used: a profile is shared by videos, the sidecar is this video's, and lifting
    with the wrong pose moves every box by centimetres without any error (a render at another
    --pitch with the bundled profile: boxes 10-17 cm off)."""
    from_profile = camera is None and profile.camera is not None
    if camera is None:
        camera = profile.camera
    side = sidecar(video)
    if camera is None:
        if side.exists():
            from gstl.video.camera import read_camera

            camera = read_camera(side)
    elif from_profile and side.exists():
        own = _sidecar_camera(side)
        if own is not None and not _same_camera(camera, own):
            raise GstlError(
                f"the profile's camera ({profile.source or 'profile'}) is not the camera in "
                f"the video's sidecar {side.name} (another pose or lens); pass --camera with "
                "the one the video was taken with", file=str(video))
    if camera is None:
        return None
    if (camera.width, camera.height) != (width, height):
        if abs(camera.width * height - camera.height * width) > max(width, height):
            raise GstlError(f"camera intrinsics are for {camera.width}x{camera.height} images "
                            f"but the video is {width}x{height}", file=str(video))
        camera = camera.scaled(width / camera.width)
        camera = Camera(width, height, camera.fx, camera.fy, camera.cx, camera.cy,
                        camera.position, camera.rotation, camera.depth_scale)
    return camera


def _sidecar_camera(side: Path) -> Camera | None:
    """The camera a sidecar records, or None when it records none (not every JSON beside a
    video is gstl's)."""
    try:
        data = json.loads(side.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError):
        return None
    if not isinstance(data, dict) or not isinstance(data.get("camera"), dict):
        return None
    try:
        return Camera.from_dict(data["camera"], str(side))
    except GstlError:
        return None


def _same_camera(a: Camera, b: Camera) -> bool:
    """One camera, up to the resolution (intrinsics scale with it) and printing rounding
    (1e-6: a value written with six decimals)."""
    if a.width != b.width:
        a = a.scaled(b.width / a.width)
    ours = (a.height, a.fx, a.fy, a.cx, a.cy, *a.position, *np.ravel(a.rotation))
    theirs = (b.height, b.fx, b.fy, b.cx, b.cy, *b.position, *np.ravel(b.rotation))
    return bool(np.allclose(ours, theirs, rtol=1e-6, atol=1e-6))


class Amodal:
    """Occlusion: the hand on a cup hides its back, on a plate's rim hides the rim, and the
    visible part's box then *meets* the hand's instead of lying under it. An object's metric
    size does not change with the view, so each track remembers its usual size (a high
    percentile over its history); in a frame where its 2D box touches another instance and an
    axis came out shorter by more than the tolerance δ, that axis is extended to the usual size
    on the occluder's side.
    """

    def __init__(self, tolerance: float = 0.01, margin: int = 2, every: int = 10) -> None:
        self.tolerance = tolerance
        self.margin = margin
        self.every = every  # frames between updates of the usual size
        self.history: dict[str, list[np.ndarray]] = {}
        self.usual: dict[str, np.ndarray] = {}

    def complete(self, instances: list, boxes: dict[str, np.ndarray]) -> None:
        m = self.margin
        for inst in instances:
            box = boxes.get(inst.id)
            if box is None:
                continue
            size = box[1::2] - box[::2]
            past = self.history.setdefault(inst.id, [])
            past.append(size)
            if len(past) < 5:
                continue
            if inst.id not in self.usual or len(past) % self.every == 0:
                self.usual[inst.id] = np.percentile(np.asarray(past[-600:]), 90, axis=0)
            usual = self.usual[inst.id]
            short = size < usual - self.tolerance
            if not short.any():
                continue
            x0, y0, x1, y1 = inst.box
            best, occluder = 0, None
            for other in instances:
                if other.id == inst.id or other.type == inst.type or other.id not in boxes:
                    continue
                ox0, oy0, ox1, oy1 = other.box
                w = min(x1, ox1) - max(x0, ox0) + 2 * m
                h = min(y1, oy1) - max(y0, oy0) + 2 * m
                if w > 0 and h > 0 and w * h > best:
                    best, occluder = w * h, boxes[other.id]
            if occluder is None:
                continue
            centre = (box[::2] + box[1::2]) / 2
            other_centre = (occluder[::2] + occluder[1::2]) / 2
            for a in np.nonzero(short)[0]:
                if other_centre[a] >= centre[a]:
                    box[2 * a + 1] = box[2 * a] + usual[a]
                else:
                    box[2 * a] = box[2 * a + 1] - usual[a]


@dataclass
class _View:
    """A track's last confident view: frame, 3D box, surface depth range and gap, and its mask
    at detection resolution (origin ``x, y``)."""

    frame: int
    box: np.ndarray
    depth: tuple[float, float]
    gap: float
    x: int
    y: int
    mask: np.ndarray


class Occlusion:
    """Visible fractions, and boxes that do not shrink or vanish behind an occluder.

    Something in front hides part of an object: pixels of the object's last confident mask that
    now see a surface nearer than the object's (by more than the lifting's gap) or belong to
    another instance's mask (the hand's), and mask pixels the lifting found nearer than the
    surface. The visible fraction is the surface pixels over those and the surface pixels
    together. A frame seen from ``confident`` up with no axis shorter than in the last confident
    view by more than ``tolerance`` is a confident view. In any other frame of a still object,
    every side of its box that moved in gets the view's back (the hidden sides, wherever the
    occluder is in 3D): a still object does not shrink. Still means: its 2D box lies in the
    view's (:meth:`view_of`) and no side of its 3D box lies outside the view's by more than
    ``tolerance``; a moving (carried) object is left to :class:`Amodal`.

    A still object not found, or found without depth, while most of its last mask is hidden
    keeps its last box with visible 0 for at most ``hold`` frames, then is lost. A confident
    view older than ``recent`` frames (the tracker's memory) no longer counts.
    """

    def __init__(self, hold: int = 10, confident: float = 0.9, tolerance: float = 0.01,
                 hidden: float = 0.5, margin: int = 2,
                 size: tuple[int, int] | None = None, recent: int = 15) -> None:
        self.hold, self.confident, self.tolerance, self.hidden = hold, confident, tolerance, hidden
        self.margin, self.size, self.recent = margin, size, recent
        self.views: dict[str, _View] = {}
        self.last: dict[str, tuple] = {}  # id → (frame, type, box, box2d, frames held, still)
        self._still: set[str] = set()  # ids found this frame where their view was

    def _fresh(self, obj: str, frame: int) -> _View | None:
        view = self.views.get(obj)
        return view if view is not None and frame - view.frame <= self.recent else None

    def view_of(self, inst, frame: int) -> _View | None:
        """The instance's last confident view if the object has not moved since: a recent view
        whose 2D box (widened by ``margin`` pixels) holds the instance's. Only then does what
        covers the view's pixels now hide the object; a moved object left them. Not at the
        image's edge (``size``, detection pixels), which cuts a box that an occluder does not."""
        view = self._fresh(inst.id, frame)
        if view is None:
            return None
        h, w = view.mask.shape
        m = self.margin
        x0, y0, x1, y1 = inst.box
        if self.size is not None and (min(x0, y0) < m or x1 > self.size[0] - m
                                      or y1 > self.size[1] - m):
            return None
        if (x0 >= view.x - m and y0 >= view.y - m and x1 <= view.x + w + m
                and y1 <= view.y + h + m):
            return view
        return None

    def prior(self, inst, frame: int) -> tuple[float, float] | None:
        """The depth range of the object's surface in its last confident view, if it has not
        moved since (:meth:`view_of`)."""
        view = self.view_of(inst, frame)
        return None if view is None else view.depth

    @staticmethod
    def _hidden(d: np.ndarray, labels: np.ndarray, view: _View, own: int = -1,
                inst=None) -> tuple[int, int]:
        """Pixels of the view's mask (less ``inst``'s mask) that show something, and those of
        them hidden: nearer than the view's surface, or in another instance's mask (``labels``:
        instance index per pixel, -1 for none; ``own`` the object's index)."""
        h, w = view.mask.shape
        window = d[view.y:view.y + h, view.x:view.x + w]
        others = labels[view.y:view.y + h, view.x:view.x + w]
        region = view.mask.copy()
        if inst is not None:
            x0, y0 = max(inst.x, view.x), max(inst.y, view.y)
            x1, y1 = min(inst.x + inst.w, view.x + w), min(inst.y + inst.h, view.y + h)
            if x0 < x1 and y0 < y1:
                region[y0 - view.y:y1 - view.y, x0 - view.x:x1 - view.x] &= ~inst.mask[
                    y0 - inst.y:y1 - inst.y, x0 - inst.x:x1 - inst.x]
        other = (others >= 0) & (others != own)
        shown = region & ((window > 0) | other)
        hidden = shown & ((window < np.float32(view.depth[0] - view.gap)) | other)
        return int(np.count_nonzero(shown)), int(np.count_nonzero(hidden))

    def complete(self, frame: int, instances: list, lifted: dict, d: np.ndarray
                 ) -> tuple[dict[str, tuple[np.ndarray, float]], list[tuple]]:
        """Boxes with visible fractions of the lifted instances (``lifted``: id → Lifted), and
        held ``(id, type, box, box2d)`` of objects hidden in this frame. ``d``: the frame's depth
        at detection resolution."""
        out: dict[str, tuple[np.ndarray, float]] = {}
        self._still = set()
        labels = np.full(d.shape, -1, np.int16)
        for index, inst in enumerate(instances):
            labels[inst.y:inst.y + inst.h, inst.x:inst.x + inst.w][inst.mask] = index
        for index, inst in enumerate(instances):
            view = self.view_of(inst, frame)
            got = lifted.get(inst.id)
            if got is None:
                if view is not None:
                    self._still.add(inst.id)
                continue
            box = got.box.copy()
            if view is not None and (np.any(box[::2] < view.box[::2] - self.tolerance)
                                     or np.any(box[1::2] > view.box[1::2] + self.tolerance)):
                view = None  # a side moved out: the object moves (a hidden one only shrinks)
            if view is not None:
                self._still.add(inst.id)
            covered = self._hidden(d, labels, view, index, inst)[1] if view is not None else 0
            visible = got.surface / (got.surface + got.nearer + covered)
            short = [] if view is None else [
                a for a in range(3) if box[2 * a + 1] - box[2 * a]
                < view.box[2 * a + 1] - view.box[2 * a] - self.tolerance]
            if visible >= self.confident and not short:
                self.views[inst.id] = _View(frame, box.copy(), got.depth, got.gap, inst.x,
                                            inst.y, inst.mask)
            elif view is not None:  # a still object does not shrink: the rest is hidden
                np.minimum(box[::2], view.box[::2], out=box[::2])
                np.maximum(box[1::2], view.box[1::2], out=box[1::2])
            out[inst.id] = (box, visible)
        held = []
        index_of = {inst.id: index for index, inst in enumerate(instances)}
        for obj, (last, type_, box, box2d, n_held, still) in list(self.last.items()):
            if obj in out or last != frame - 1 or not still:
                continue
            view = self._fresh(obj, frame)
            if view is None or n_held >= self.hold:
                continue
            seen, near = self._hidden(d, labels, view, index_of.get(obj, -1))
            if seen and near >= self.hidden * seen:
                held.append((obj, type_, box, box2d))
                self.last[obj] = (frame, type_, box, box2d, n_held + 1, True)
        return out, held

    def shown(self, frame: int, obj: str, type_: str, box: np.ndarray, box2d: tuple) -> None:
        """Record the box written for ``obj`` in ``frame`` (what a hidden object keeps, if it was
        where its last confident view was)."""
        self.last[obj] = (frame, type_, box.copy(), box2d, 0, obj in self._still)


def _pairs(color: ColorSource, depth: DepthSource | None):
    """Colour and depth frame ``k`` together (one decoding thread for both: fewer threads
    competing for the GIL on a busy machine)."""
    images = iter(color)
    depths = iter(depth) if depth is not None else None
    try:
        for image in images:
            yield image, next(depths) if depths is not None else None
    finally:
        images.close()
        if depths is not None:
            depths.close()


def preprocess_video(video: str | os.PathLike[str], depth: str | os.PathLike[str] | None,
                     profile: Profile, *, camera: Camera | None = None, two_d: bool = False,
                     overlay: str | os.PathLike[str] | None = None,
                     progress: bool = False, lift: str = "surface", hold: int = 10) -> Result:
    """Detect, track and lift every frame of ``video``. Without ``depth`` only ``two_d``
    (x, z from the image) is possible.

    ``lift``: ``surface`` lifts each object's own surface and keeps boxes through occlusion
    (:class:`Occlusion`, at most ``hold`` frames fully hidden), with a visible fraction per
    box; ``nearest`` is the original lifting (every mask pixel that agrees with its neighbours,
    no visible fractions). See :mod:`gstl.video.lift`."""
    if lift not in LIFTS:
        raise GstlError(f"lift {lift!r}: expected one of {', '.join(LIFTS)}")
    if hold < 0:
        raise GstlError(f"hold {hold}: expected a number of frames ≥ 0")
    color = ColorSource(video)
    depth_source = None
    if depth is not None:
        depth_source = DepthSource(depth)
        check_aligned(color, depth_source)
    elif not two_d:
        raise GstlError("no depth given: front/back cannot be computed without depth "
                        "(pass --depth PATH, or --no-depth-2d to work in x and z only)",
                        file=str(video))
    cam = resolve_camera(video, profile, camera, color.width, color.height)
    if cam is None and not two_d:
        raise GstlError("no camera intrinsics and pose: add 'camera' to the profile or a "
                        f"sidecar {sidecar(video).name} (or pass --camera)", file=str(video))
    segment = Segmenter(profile)
    scale = profile.scale_for(color.width)
    size = (round(color.width * scale), round(color.height * scale))
    tracker = Tracker(profile.max_gap, size[0])
    lifter = None
    if depth_source is not None:
        lifter = MaskLifter(cam, scale, size, (depth_source.width, depth_source.height),
                            profile.depth_percentiles, profile.depth_jump)
    rows: list[tuple] = []
    boxes2d: list[tuple] = []
    fps = color.fps or 15.0
    writer = VideoWriter(overlay, fps) if overlay else None
    frames = prefetch(_pairs(color, depth_source))
    amodal = Amodal(profile.delta)
    surface = lift == "surface" and lifter is not None
    occlusion = Occlusion(hold, tolerance=profile.delta, size=size, recent=profile.max_gap)
    below: list[int] = []  # frames with a detection wholly below the table surface
    from tqdm import tqdm

    bar = tqdm(total=len(color), unit="frame", disable=not progress, desc=Path(video).name,
               leave=False)
    try:
        if writer:
            writer.__enter__()
        for k, (image, depth_image) in enumerate(frames, 1):
            frame_boxes = []
            n_rows = len(rows)
            components = segment(image)
            if lifter is not None:
                lifter.frame(depth_image)
                kept = [c for c in components if not _below_table(lifter, c, profile.delta)]
                if len(kept) < len(components):
                    below.append(k)
                components = kept
            instances = tracker.update(k, components)
            lifted = {}
            visible: dict[str, float] = {}
            held: list[tuple] = []
            if surface:
                surfaces = {}
                for inst in instances:
                    got = lifter.surface(inst.mask, inst.x, inst.y, occlusion.prior(inst, k))
                    if got is not None:
                        surfaces[inst.id] = got
                completed, held = occlusion.complete(k, instances, surfaces, lifter.depth())
                lifted = {obj: box for obj, (box, _) in completed.items()}
                visible = {obj: v for obj, (_, v) in completed.items()}
            else:
                for inst in instances:
                    if lifter is not None:
                        box = lifter(inst.mask, inst.x, inst.y)
                    else:
                        box = lift_mask_2d(inst.mask, inst.x, inst.y, scale, cam, color.width,
                                           color.height)
                    if box is not None:
                        lifted[inst.id] = box
            if depth_image is not None:
                amodal.complete(instances, lifted)
            for inst in instances:
                box = lifted.get(inst.id)
                if box is None:
                    continue
                box2d = (int(round(inst.x / scale)), int(round(inst.y / scale)),
                         int(round((inst.x + inst.w) / scale)),
                         int(round((inst.y + inst.h) / scale)))
                if surface:
                    rows.append((k, inst.id, inst.type, *map(float, box),
                                 round(visible[inst.id], 3)))
                    occlusion.shown(k, inst.id, inst.type, box, box2d)
                else:
                    rows.append((k, inst.id, inst.type, *map(float, box)))
                frame_boxes.append((k, inst.id, inst.type, *box2d))
            for obj, type_, box, box2d in held:
                rows.append((k, obj, type_, *map(float, box), 0.0))
                frame_boxes.append((k, obj, type_, *box2d))
            if len(rows) == n_rows:
                raise GstlError("no object found in this frame (check the profile's HSV ranges "
                                "and the depth)", file=str(video), frame=k)
            boxes2d += frame_boxes
            if writer:
                writer.write(draw_overlay(image, frame_boxes, k, fps))
            bar.update(1)
    except BaseException as error:
        if writer:
            writer.__exit__(type(error), error, None)
        raise
    finally:
        bar.close()
        frames.close()
    if writer:
        writer.__exit__(None, None, None)
    if below:
        log.info("%s: a detection in %d frame(s) (first %d) lies below the table surface "
                 "(the floor past the table's edge, of a profile colour): not an object, "
                 "not tracked", Path(video).name, len(below), below[0])
    return Result(from_rows(rows, source=str(video)), boxes2d)


def _below_table(lifter: MaskLifter, component: Component, tolerance: float) -> bool:
    """Whether most of the component's points (its median) lie more than ``tolerance`` below
    the table surface (z = 0 by the frame table's definition): background past the table's
    edge, not an object or hand on or above the table. Pitch 70 renders of the bundled demos:
    the dark floor 0.7 m past the table's far edge (y = 1.6-1.7 m, z = -0.76 m) passes the
    skin ranges in specks of 15-62 pixels (of 320x240), each of which the tracker took for
    another hand (hand_2 ... hand_9); one of them had one pixel on the table's edge."""
    z = lifter.median_height(component.mask, component.x, component.y)
    return z is not None and z < -tolerance


def read_boxes(path: str | os.PathLike[str]) -> dict[int, list[tuple]]:
    """2D boxes of another detector: ``frame,object,type,u0,v0,u1,v1[,mask]`` per row."""
    name = str(path)
    reader = csv.reader(io.StringIO(read_user_text(path, "boxes file"), newline=""))
    try:
        return _read_box_rows(reader, name)
    except csv.Error as error:  # a NUL byte, an unclosed quote, a field beyond csv's limit
        raise GstlError(f"not CSV: {error}", file=name, line=reader.line_num) from None


def _read_box_rows(reader: Iterator[list[str]], name: str) -> dict[int, list[tuple]]:
    """The header and rows of a boxes file, every problem with its line."""
    out: dict[int, list[tuple]] = {}
    header = [h.strip() for h in next(reader, [])]
    missing = [c for c in BOX_COLUMNS if c not in header]
    if missing:
        raise GstlError(f"missing column(s) {', '.join(missing)}; expected "
                        f"{','.join(BOX_COLUMNS)}[,mask]", file=name, line=1)
    index = [header.index(c) for c in BOX_COLUMNS]
    mask_col = header.index("mask") if "mask" in header else None
    for row in reader:
        if not row or all(not c.strip() for c in row):
            continue
        line = reader.line_num
        try:
            frame = int(row[index[0]])
            u0, v0, u1, v1 = (float(row[i]) for i in index[3:])
        except (ValueError, IndexError):
            raise GstlError("expected an integer frame and numeric u0,v0,u1,v1", file=name,
                            line=line) from None
        if not all(math.isfinite(v) for v in (u0, v0, u1, v1)):
            raise GstlError("u0,v0,u1,v1 must be finite numbers", file=name, line=line)
        if u1 <= u0 or v1 <= v0:
            raise GstlError("empty box (need u0 < u1 and v0 < v1)", file=name, line=line)
        mask = row[mask_col].strip() if mask_col is not None and mask_col < len(row) else ""
        out.setdefault(frame, []).append(
            (row[index[1]].strip(), row[index[2]].strip(), u0, v0, u1, v1,
             str(Path(name).parent / mask) if mask else None, line))
    if not out:
        raise GstlError("no boxes", file=name)
    return out


def preprocess_boxes(boxes: str | os.PathLike[str], depth: str | os.PathLike[str],
                     profile: Profile, camera: Camera | None = None,
                     video: str | os.PathLike[str] | None = None,
                     lift: str = "surface") -> Result:
    """Lift another detector's boxes (or masks) with the depth frames; masks with ``lift``
    (each frame on its own: no visible fractions, no boxes kept through occlusion)."""
    if lift not in LIFTS:
        raise GstlError(f"lift {lift!r}: expected one of {', '.join(LIFTS)}")
    per_frame = read_boxes(boxes)
    depth_source = DepthSource(depth)
    cam = resolve_camera(video or boxes, profile, camera, depth_source.width, depth_source.height)
    if cam is None:
        raise GstlError("no camera intrinsics and pose: add 'camera' to the profile or pass "
                        "--camera", file=str(boxes))
    last = max(per_frame)
    if last > len(depth_source):
        raise GstlError(f"boxes refer to frame {last} but the depth has {len(depth_source)} "
                        "frames", file=str(boxes), frame=last)
    rows, boxes2d = [], []
    first = min(per_frame)
    for k, depth_image in enumerate(depth_source, 1):
        if k < first or k > last:
            continue
        n_rows = len(rows)
        for obj, type_, u0, v0, u1, v1, mask_file, _ in per_frame.get(k, []):
            if mask_file:
                mask = cv2.imread(mask_file, cv2.IMREAD_GRAYSCALE)
                if mask is None or mask.shape != depth_image.shape:
                    raise GstlError("mask image missing, unreadable or not the depth's size",
                                    file=mask_file, frame=k)
                sub = mask[int(v0):int(v1), int(u0):int(u1)] > 0
                box = lift_mask(sub, int(u0), int(v0), 1.0, depth_image, cam,
                                profile.depth_percentiles, profile.depth_jump, lift)
            else:
                box = lift_box(u0, v0, u1, v1, depth_image, cam, profile.depth_percentiles,
                               profile.delta, profile.max_object_depth)
            if box is not None:
                rows.append((k, obj, type_, *map(float, box)))
                boxes2d.append((k, obj, type_, u0, v0, u1, v1))
        if len(rows) == n_rows:
            raise GstlError("no box with valid depth in this frame", file=str(boxes), frame=k)
    return Result(from_rows(rows, source=str(boxes)), boxes2d)


def write_boxes(path: str | os.PathLike[str], boxes2d: list[tuple]) -> None:
    from gstl.errors import atomic_output

    with atomic_output(path) as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(BOX_COLUMNS)
        writer.writerows(boxes2d)


def video_fps(video: str | os.PathLike[str]) -> float | None:
    side = sidecar(video)
    if side.exists():
        try:
            return float(json.loads(side.read_text()).get("fps"))
        except (ValueError, TypeError, json.JSONDecodeError):
            return None
    return None
