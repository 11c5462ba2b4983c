"""The frame table: the boundary between perception and logic.

CSV, one row per object per frame: ``frame,object,type,x0,x1,y0,y1,z0,z1`` (``object`` an instance
id such as ``cup_1``, ``type`` its class). Held in memory as a dense array ``boxes[frame, object]``
with NaN where an object is absent, so the monitor and the miner can work on whole time axes.

An optional tenth column ``visible`` (in [0, 1]) is the fraction of the object the camera saw in
that frame: ``gstl preprocess`` writes it; below 1 the box was completed from the object's last
confidently seen box where something hid it, and 0 means fully hidden, the box held from before.
Tables without the column load as fully visible; readers of boxes may ignore it.

**Frames with no row.** A frame number between the first and the last that no row names is a
frame in which nothing was seen (``gaps="unseen"``, the default): real loggers drop frames, and
``gstl preprocess`` itself writes no row for a frame without a detection. Its boxes are NaN, as
for any object not seen, so the frame numbers (and with them every duration) stay as recorded.
A table that misses more frame numbers than it has is refused all the same: its first column
is then not a frame count (timestamps in ms, a frame step of 2, a sample of a take; half is
where a dropped frame stops being the exception).
``gaps="refuse"`` refuses any missing frame.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from gstl.errors import GstlError, atomic_output, decode_user_bytes

COLUMNS = ("frame", "object", "type", "x0", "x1", "y0", "y1", "z0", "z1")
BOX_COLUMNS = COLUMNS[3:]
VISIBLE = "visible"  # the optional column
#: How a frame number with no row is read (module docstring): "unseen" or "refuse".
FRAME_GAPS = ("unseen", "refuse")
DEFAULT_FRAME_GAPS = "unseen"


@dataclass(frozen=True, eq=False)
class FrameTable:
    """Boxes of every object over contiguous frames ``first_frame … first_frame+n-1``."""

    first_frame: int
    objects: tuple[str, ...]
    types: tuple[str, ...]
    boxes: np.ndarray  # shape (n_frames, n_objects, 6), NaN where the object is not seen
    source: str | None = None
    visible: np.ndarray | None = None  # (n_frames, n_objects) in [0, 1]; None: all seen whole

    @property
    def n_frames(self) -> int:
        return int(self.boxes.shape[0])

    @property
    def frames(self) -> np.ndarray:
        return np.arange(self.first_frame, self.first_frame + self.n_frames)

    @property
    def present(self) -> np.ndarray:
        """``present[t, k]``: object k is seen at frame index t."""
        return ~np.isnan(self.boxes[:, :, 0])

    @property
    def visibility(self) -> np.ndarray:
        """``visible`` with 1 for every present box of a table without the column."""
        if self.visible is not None:
            return self.visible
        return np.where(self.present, 1.0, np.nan)

    def type_of(self, obj: str) -> str:
        return self.types[self.objects.index(obj)]

    def rows(self, visible: bool = False) -> Iterable[tuple]:
        """``(frame, object, type, x0 … z1)`` per present box, and its visible fraction last
        when ``visible``."""
        vis = self.visibility if visible else None
        for t in range(self.n_frames):
            for k, obj in enumerate(self.objects):
                box = self.boxes[t, k]
                if not math.isnan(box[0]):
                    row = (self.first_frame + t, obj, self.types[k], *map(float, box))
                    yield row + (float(vis[t, k]),) if visible else row

    def slice(self, start: int, stop: int) -> FrameTable:
        """Frames with index in [start, stop)."""
        return FrameTable(self.first_frame + start, self.objects, self.types,
                          self.boxes[start:stop], self.source,
                          None if self.visible is None else self.visible[start:stop])

    def empty_frames(self) -> list[tuple[int, int]]:
        """Runs ``(first, last)`` of frame numbers in which no object is seen (in a table read
        from a file: the frames no row names)."""
        from gstl.monitor import intervals  # the monitor reads tables: imported when used

        f = self.first_frame
        return [(f + a, f + b) for a, b in intervals(~self.present.any(axis=1))]

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, FrameTable) and self.first_frame == other.first_frame
                and self.objects == other.objects and self.types == other.types
                and np.array_equal(self.boxes, other.boxes, equal_nan=True)
                and np.array_equal(self.visibility, other.visibility, equal_nan=True))


def from_rows(rows: Sequence[tuple], source: str | None = None,
              gaps: str = DEFAULT_FRAME_GAPS) -> FrameTable:
    """Build a table from ``(frame, object, type, x0, x1, y0, y1, z0, z1)`` tuples (validated),
    each with an optional visible fraction last (all rows or none)."""
    return _build(((i + 1, row) for i, row in enumerate(rows)), source, line_offset=0,
                  gaps=gaps)


def read_frame_table(path: str | os.PathLike[str], gaps: str = DEFAULT_FRAME_GAPS
                     ) -> FrameTable:
    """Read and validate a frame-table CSV; every problem names the file and line. ``gaps``:
    how a frame number with no row is read (module docstring)."""
    name = str(path)
    try:
        with open(path, "rb") as handle:
            raw = handle.read()
    except OSError as error:
        raise GstlError(f"cannot read frame table ({error.strerror})", file=name) from None
    text = decode_user_bytes(raw, name)  # a BOM (Excel) is not a column
    reader = csv.reader(io.StringIO(text, newline=""))
    try:
        return _read_rows(reader, name, gaps)
    except csv.Error as error:  # a NUL byte, an unclosed quote, a field beyond csv's limit
        raise GstlError(f"not CSV: {error}", file=name, line=reader.line_num) from None


def _check_gaps(gaps: str) -> None:
    if gaps not in FRAME_GAPS:
        raise GstlError(f"frame gaps are read as one of {', '.join(FRAME_GAPS)}, found {gaps!r}")


def _read_rows(reader: Iterator[list[str]], name: str, gaps: str) -> FrameTable:
    """The header and rows of a frame table, every problem with its line."""
    try:
        header = next(reader)
    except StopIteration:
        raise GstlError("empty frame table (expected a header line)", file=name) from None
    header = [h.strip() for h in header]
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise GstlError(
            f"missing column(s) {', '.join(missing)}; expected {','.join(COLUMNS)}",
            file=name, line=1)
    index = [header.index(c) for c in COLUMNS]
    if VISIBLE in header:
        index.append(header.index(VISIBLE))
    records = []
    for row in reader:
        if not row or all(not cell.strip() for cell in row):
            continue
        if len(row) < len(header):
            raise GstlError(f"expected {len(header)} fields, found {len(row)}",
                            file=name, line=reader.line_num)
        records.append((reader.line_num, tuple(row[i].strip() for i in index)))
    return _build(records, name, line_offset=0, gaps=gaps)


def _build(records: Iterable[tuple[int, tuple]], source: str | None,
           line_offset: int, gaps: str = DEFAULT_FRAME_GAPS) -> FrameTable:
    _check_gaps(gaps)
    frames: list[int] = []
    objs: list[str] = []
    boxes: list[list[float]] = []
    visible: list[float] = []
    types: dict[str, str] = {}
    seen: set[tuple[int, str]] = set()
    last = None
    missing = 0  # frame numbers no row names (gaps="unseen")
    for line, row in records:
        where = {"file": source, "line": line + line_offset}
        try:
            frame = int(row[0])
        except (TypeError, ValueError):
            raise GstlError(f"frame {row[0]!r} is not an integer", **where) from None
        obj, typ = str(row[1]), str(row[2])
        if not obj or not typ:
            raise GstlError("object and type must not be empty", **where)
        try:
            box = [float(v) for v in row[3:9]]
        except (TypeError, ValueError):
            raise GstlError(f"box of {obj} is not numeric: {list(row[3:9])}", **where) from None
        if any(math.isnan(v) or math.isinf(v) for v in box):
            raise GstlError(f"box of {obj} has a non-finite value", **where)
        for k, axis in enumerate("xyz"):
            if box[2 * k] > box[2 * k + 1]:
                raise GstlError(f"box of {obj} has {axis}0 > {axis}1", **where)
        if len(row) > 9:
            try:
                fraction = float(row[9])
            except (TypeError, ValueError):
                raise GstlError(f"visible of {obj} is not a number: {row[9]!r}",
                                **where) from None
            if not 0.0 <= fraction <= 1.0:  # also rejects NaN
                raise GstlError(f"visible of {obj} is {row[9]!r}, expected a fraction in [0, 1]",
                                **where)
            visible.append(fraction)
        elif visible:
            raise GstlError(f"no visible fraction for {obj} (earlier rows have one)", **where)
        if last is not None and frame < last:
            raise GstlError(f"frames out of order: frame {frame} after frame {last}", **where)
        if last is not None and frame > last + 1:
            if gaps == "refuse":
                raise GstlError(f"gap in frames: frame {frame} follows frame {last}", **where)
            missing += frame - last - 1
        last = frame
        if (frame, obj) in seen:
            raise GstlError(f"duplicate row for object {obj} in frame {frame}", **where)
        seen.add((frame, obj))
        if types.setdefault(obj, typ) != typ:
            raise GstlError(f"object {obj} changes type from {types[obj]} to {typ}", **where)
        if visible and len(visible) != len(frames) + 1:
            raise GstlError(f"no visible fraction for an earlier row than {obj}'s", **where)
        frames.append(frame)
        objs.append(obj)
        boxes.append(box)
    if not frames:
        raise GstlError("empty frame table (no rows)", file=source)
    if missing > frames[-1] - frames[0] + 1 - missing:
        raise GstlError(f"{missing} of the frame numbers {frames[0]}..{frames[-1]} have no row, "
                        f"more than have one: expected consecutive frame numbers (with frames "
                        f"dropped here and there), not timestamps or a sample", file=source)
    objects = tuple(sorted(types))
    first = frames[0]
    dense = np.full((frames[-1] - first + 1, len(objects), 6), np.nan)
    col = {o: k for k, o in enumerate(objects)}
    at = (np.asarray(frames) - first, [col[o] for o in objs])
    dense[at] = np.asarray(boxes)
    seen_fraction = None
    if visible:
        seen_fraction = np.full(dense.shape[:2], np.nan)
        seen_fraction[at] = np.asarray(visible)
    return FrameTable(first, objects, tuple(types[o] for o in objects), dense, source,
                      seen_fraction)


def add_frame_gap_option(parser) -> None:
    """The ``--frame-gaps`` option of every command that reads a frame table."""
    parser.add_argument("--frame-gaps", choices=FRAME_GAPS, default=DEFAULT_FRAME_GAPS,
                        help="a frame number with no row: a frame where nothing was seen "
                             "(unseen, the default: loggers drop frames) or an error (refuse)")


def note_empty_frames(table: FrameTable, log) -> None:
    """One warning line naming the frames of ``table`` in which nothing was seen."""
    runs = table.empty_frames()
    if not runs:
        return
    n = sum(b - a + 1 for a, b in runs)
    shown = ", ".join(str(a) if a == b else f"{a}-{b}" for a, b in runs[:8])
    more = f" and {len(runs) - 8} more run(s)" if len(runs) > 8 else ""
    log.warning("%s: %d frame(s) with no row, read as frames where nothing was seen: %s%s "
                "(--frame-gaps refuse refuses them)", table.source or "frame table", n, shown,
                more)


def write_frame_table(table: FrameTable, path: str | os.PathLike[str], digits: int = 4) -> None:
    """Write whole or not at all; the ``visible`` column when the table has it."""
    with_visible = table.visible is not None
    with atomic_output(Path(path), "w") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(COLUMNS + ((VISIBLE,) if with_visible else ()))
        for frame, obj, typ, *values in table.rows(visible=with_visible):
            cells = [f"{v:.{digits}f}" for v in values[:6]]
            if with_visible:
                cells.append(f"{values[6]:.3f}")
            writer.writerow([frame, obj, typ, *cells])
