"""The overlay video: each frame with its tracked boxes and, in a header strip above the image
(so no label covers the scene), the frame number and time, the current action and the terms
that hold.

``gstl preprocess`` knows only the boxes, so its header names the frame alone; the demo knows
the mined runs and actions, and rewrites the header with them (:func:`annotate_video`).
Labels are drawn after every box, on a dark plate, so a hand's box never hides a name.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import cv2
import numpy as np

FONT = cv2.FONT_HERSHEY_SIMPLEX
WHITE, YELLOW, CYAN = (255, 255, 255), (0, 220, 255), (255, 230, 120)


@dataclass(frozen=True)
class Caption:
    """What the header says about one frame beyond its number."""

    action: str | None = None
    terms: tuple[str, ...] = ()
    heading: str = "holds"  # says which terms ``terms`` are, when a filter chose them


def _scale(width: int) -> float:
    return max(0.8, width / 800)


def header_height(width: int, lines: int = 3) -> int:
    """Text lines (one: the frame alone; three: with a caption); a function of the width and
    the lines alone, so a header can be found again and replaced; even, since video codecs
    round odd heights."""
    return 2 * int(round((lines * 24 * _scale(width) + 8) / 2))


def _label(image: np.ndarray, text: str, x: int, y: int, scale: float, colour) -> None:
    (w, h), base = cv2.getTextSize(text, FONT, scale, 1)
    x = min(max(x, 0), max(image.shape[1] - w - 2, 0))
    y = min(max(y, h + 2), image.shape[0] - base - 1)
    cv2.rectangle(image, (x - 1, y - h - 2), (x + w + 1, y + base), (30, 30, 30), -1)
    cv2.putText(image, text, (x, y), FONT, scale, colour, 1, cv2.LINE_AA)


def draw_boxes(image: np.ndarray, boxes: Sequence[tuple]) -> np.ndarray:
    """Boxes ``(frame, object, type, u0, v0, u1, v1)``; hands drawn first, every label last."""
    out = image.copy()
    scale = _scale(out.shape[1])
    order = sorted(boxes, key=lambda b: b[2] != "hand")
    for _, _, type_, u0, v0, u1, v1 in order:
        colour = YELLOW if type_ == "hand" else WHITE
        cv2.rectangle(out, (int(u0), int(v0)), (int(u1) - 1, int(v1) - 1), colour, 2)
    for _, obj, type_, u0, v0, _u1, v1 in order:
        # objects above their box, hands below theirs: a hand grasps from above
        y = int(v1) + int(18 * scale) if type_ == "hand" else int(v0) - 4
        _label(out, obj, int(u0), y, 0.55 * scale, YELLOW if type_ == "hand" else WHITE)
    return out


def draw_header(image: np.ndarray, frame: int, fps: float | None,
                caption: Caption | None = None) -> np.ndarray:
    """``image`` with the header strip on top (a new, taller array): one line without a
    caption, three with one."""
    h, w = image.shape[:2]
    top = header_height(w, 1 if caption is None else 3)
    out = np.zeros((h + top, w, 3), np.uint8)
    out[top:] = image
    scale = 0.6 * _scale(w)
    line = int(24 * _scale(w))
    when = f"  t = {(frame - 1) / fps:.2f} s" if fps else ""
    cv2.putText(out, f"frame {frame}{when}", (6, line), FONT, scale, WHITE, 1, cv2.LINE_AA)
    if caption is not None:
        action = caption.action or "no action"
        cv2.putText(out, f"action: {action}", (6, 2 * line), FONT, scale, YELLOW, 1,
                    cv2.LINE_AA)
        _wrapped(out, f"{caption.heading}: " + (", ".join(caption.terms) or "-"), 6, 3 * line,
                 0.8 * scale, w - 12)
    return out


def _wrapped(image: np.ndarray, text: str, x: int, y: int, scale: float, width: int) -> None:
    """One line; if too long, cut at a comma with a count of what was left out."""
    if cv2.getTextSize(text, FONT, scale, 1)[0][0] > width:
        parts = text.split(", ")
        for keep in range(len(parts) - 1, 0, -1):
            short = ", ".join(parts[:keep]) + f", ... (+{len(parts) - keep})"
            if cv2.getTextSize(short, FONT, scale, 1)[0][0] <= width:
                text = short
                break
    cv2.putText(image, text, (x, y), FONT, scale, CYAN, 1, cv2.LINE_AA)


def draw_overlay(image: np.ndarray, boxes: Sequence[tuple], frame: int,
                 fps: float | None = None, caption: Caption | None = None) -> np.ndarray:
    """One overlay frame: boxes and labels, then the header."""
    return draw_header(draw_boxes(image, boxes), frame, fps, caption)


def annotate_video(source: str | os.PathLike[str], target: str | os.PathLike[str],
                   caption: Callable[[int], Caption], fps: float | None = None) -> None:
    """Replace the one-line header of every frame of a preprocess overlay video by the
    three-line one with ``caption(frame)``."""
    from gstl.video.io import ColorSource, VideoWriter

    video = ColorSource(source)
    rate = fps or video.fps or 15.0
    with VideoWriter(target, rate) as writer:
        for k, image in enumerate(video, 1):
            top = header_height(image.shape[1], 1)
            writer.write(draw_header(image[top:], k, rate, caption(k)))
