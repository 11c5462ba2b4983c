"""Reading and writing colour videos and depth stacks, with errors that name file and frame.

Colour: any video OpenCV reads (the bundled demos are mp4v ``.mp4``), or a folder of images
(sorted by name). Depth, registered to the colour camera (the same size, or 1/k of it in both
directions), in units of the camera's ``depth_scale`` (millimetres by default), 0 = no
measurement:

* ``.npz`` with ``depth`` (frames, height, width) uint16; or the compact lossless form the
  renderer writes, ``depth_first`` (height, width) plus ``depth_delta`` (frames-1, height, width),
  uint16 frame differences modulo 2**16 (the sensor's fixed-pattern noise makes them compress
  about five times better than the plain stack);
* ``.npy`` with the plain (frames, height, width) stack;
* a folder of 16-bit PNG images, one per frame, sorted by name (the TUM RGB-D layout).
"""

from __future__ import annotations

import contextlib
import logging
import os
import queue
import re
import sys
import threading
import zipfile
import zlib
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import TypeVar

import cv2
import numpy as np

from gstl.errors import GstlError, atomic_path

T = TypeVar("T")

IMAGE_SUFFIXES = {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff"}


def _natural(path: Path) -> list:
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", path.name)]


def image_files(folder: Path) -> list[Path]:
    return sorted((p for p in folder.iterdir() if p.suffix.lower() in IMAGE_SUFFIXES),
                  key=_natural)


class ColorSource:
    """Frames of a video file or an image folder: ``len()``, size, and iteration (BGR uint8)."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self.name = str(path)
        if not self.path.exists():
            raise GstlError("no such video file or image folder", file=self.name)
        if self.path.is_dir():
            self.files = image_files(self.path)
            if not self.files:
                raise GstlError("image folder holds no images (.png, .jpg, …)", file=self.name)
            first = self._imread(self.files[0], 1)
            self.height, self.width = first.shape[:2]
            self.count = len(self.files)
            self.fps = None
        else:
            self.files = []
            capture = cv2.VideoCapture(self.name)
            ok, first = capture.read() if capture.isOpened() else (False, None)
            if not ok or first is None:
                capture.release()
                raise GstlError("cannot read this file as a video (unknown format or damaged)",
                                file=self.name)
            self.height, self.width = first.shape[:2]
            self.count = int(capture.get(cv2.CAP_PROP_FRAME_COUNT))
            fps = capture.get(cv2.CAP_PROP_FPS)
            self.fps = float(fps) if fps and fps > 0 else None
            capture.release()
            if self.count <= 0:
                self.count = sum(1 for _ in self._video_frames(check=False))

    def __len__(self) -> int:
        return self.count

    def _imread(self, file: Path, frame: int) -> np.ndarray:
        image = cv2.imread(str(file), cv2.IMREAD_COLOR)
        if image is None:
            raise GstlError("cannot read image", file=str(file), frame=frame)
        return image

    def _video_frames(self, check: bool = True) -> Iterator[np.ndarray]:
        capture = cv2.VideoCapture(self.name)
        n = 0
        try:
            while True:
                ok, image = capture.read()
                if not ok:
                    break
                n += 1
                yield image
        finally:
            capture.release()
        if check and n < self.count:
            raise GstlError(f"video is truncated: frame {n + 1} of {self.count} cannot be "
                            "decoded", file=self.name, frame=n + 1)

    def __iter__(self) -> Iterator[np.ndarray]:
        if not self.files:
            yield from self._video_frames()
            return
        for k, file in enumerate(self.files, 1):
            image = self._imread(file, k)
            if image.shape[:2] != (self.height, self.width):
                raise GstlError(f"image is {image.shape[1]}x{image.shape[0]}, the first is "
                                f"{self.width}x{self.height}", file=str(file), frame=k)
            yield image


class _Member:
    """One (frames, height, width) array inside an ``.npz``, read a frame at a time: the
    decompression then runs as the frames are used (in :func:`prefetch`'s thread when there is
    one; zlib releases the GIL) and the whole stack is never in memory."""

    def __init__(self, path: Path, name: str) -> None:
        self.path, self.name = path, name
        with zipfile.ZipFile(path) as archive, archive.open(name) as stream:
            self.shape, self.dtype = self._header(stream)

    @staticmethod
    def _header(stream) -> tuple[tuple[int, ...], np.dtype]:
        version = np.lib.format.read_magic(stream)
        if version == (1, 0):
            shape, fortran, dtype = np.lib.format.read_array_header_1_0(stream)
        elif version == (2, 0):
            shape, fortran, dtype = np.lib.format.read_array_header_2_0(stream)
        else:
            raise ValueError(f"unsupported .npy version {version}")
        if fortran or dtype.hasobject:
            raise ValueError("expected a C-ordered numeric array")
        return shape, dtype

    def array(self) -> np.ndarray:
        """The whole array (the 2D first frame)."""
        with zipfile.ZipFile(self.path) as archive, archive.open(self.name) as stream:
            self._header(stream)
            data = stream.read()
        return np.frombuffer(data, self.dtype).reshape(self.shape)

    def frames(self) -> Iterator[np.ndarray]:
        size = int(np.prod(self.shape[1:])) * self.dtype.itemsize
        with zipfile.ZipFile(self.path) as archive, archive.open(self.name) as stream:
            self._header(stream)
            for _ in range(self.shape[0]):
                data = stream.read(size)
                if len(data) < size:
                    raise EOFError("the array ends early")
                yield np.frombuffer(data, self.dtype).reshape(self.shape[1:])


_STREAM_ERRORS = (OSError, ValueError, EOFError, zipfile.BadZipFile, zlib.error)


def _check_depth_dtype(dtype: np.dtype, name: str, frame: int | None = None) -> None:
    """Depth is 16-bit unsigned in the camera's units; anything else was cast to it silently
    (an 8-bit PNG read as millimetres put every box 65-92 cm off; floats in metres became 0
    and 1)."""
    if dtype != np.uint16:
        raise GstlError(f"depth is {dtype} ({dtype.itemsize * 8}-bit); expected 16-bit "
                        "unsigned integers in the camera's depth units (millimetres unless its "
                        "depth_scale says otherwise)", file=name, frame=frame)


class DepthSource:
    """A depth stack (see the module docstring); iteration yields uint16 (height, width)."""

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        self.name = str(path)
        self._stack: np.ndarray | None = None
        self._members: dict[str, _Member] = {}
        self.files: list[Path] = []
        if not self.path.exists():
            raise GstlError("no such depth file or folder", file=self.name)
        if self.path.is_dir():
            self.files = [p for p in image_files(self.path) if p.suffix.lower() in
                          {".png", ".tif", ".tiff"}]
            if not self.files:
                raise GstlError("depth folder holds no 16-bit PNG images", file=self.name)
            first = self._imread(self.files[0], 1)
            self.height, self.width = first.shape
            self.count = len(self.files)
            return
        try:
            if self.path.suffix == ".npy":
                self._stack = np.load(self.path, mmap_mode="r", allow_pickle=False)
            else:
                with zipfile.ZipFile(self.path) as archive:
                    names = {n.removesuffix(".npy") for n in archive.namelist()}
                keys = ["depth"] if "depth" in names else ["depth_first", "depth_delta"]
                if not set(keys) <= names:
                    raise GstlError("depth .npz needs the array 'depth' (or 'depth_first' "
                                    f"and 'depth_delta'); found {sorted(names)}",
                                    file=self.name)
                self._members = {k: _Member(self.path, k + ".npy") for k in keys}
        except GstlError:
            raise
        except _STREAM_ERRORS as error:
            raise GstlError(f"cannot read depth stack ({error})", file=self.name) from None
        for dtype in ([self._stack.dtype] if self._stack is not None else
                      [m.dtype for m in self._members.values()]):
            _check_depth_dtype(dtype, self.name)
        if self._stack is not None or "depth" in self._members:
            shape = self._stack.shape if self._stack is not None else \
                self._members["depth"].shape
            if len(shape) != 3:
                raise GstlError(f"depth stack must be (frames, height, width), found shape "
                                f"{shape}", file=self.name)
            self.count, self.height, self.width = shape
        else:
            first, delta = self._members["depth_first"].shape, self._members["depth_delta"].shape
            if len(first) != 2 or len(delta) != 3 or delta[1:] != first:
                raise GstlError("depth_first must be (height, width) and depth_delta "
                                "(frames-1, height, width)", file=self.name)
            self.height, self.width = first
            self.count = 1 + delta[0]

    def _imread(self, file: Path, frame: int) -> np.ndarray:
        image = cv2.imread(str(file), cv2.IMREAD_UNCHANGED)
        if image is None:
            raise GstlError("cannot read depth image", file=str(file), frame=frame)
        if image.ndim != 2:
            raise GstlError("depth image must have one channel (16-bit grey)", file=str(file),
                            frame=frame)
        _check_depth_dtype(image.dtype, str(file), frame)
        return image

    def __len__(self) -> int:
        return self.count

    def __iter__(self) -> Iterator[np.ndarray]:
        if self.files:
            for k, file in enumerate(self.files, 1):
                image = self._imread(file, k)
                if image.shape != (self.height, self.width):
                    raise GstlError("depth image size differs from the first", file=str(file),
                                    frame=k)
                yield image.astype(np.uint16, copy=False)
            return
        frame = 0
        try:
            for image in self._stream():
                frame += 1
                yield image
        except _STREAM_ERRORS as error:
            raise GstlError(f"cannot read depth stack ({error})", file=self.name,
                            frame=frame + 1) from None

    def _stream(self) -> Iterator[np.ndarray]:
        if self._stack is not None:
            for image in self._stack:
                yield np.array(image, np.uint16)  # read now, not when first used
        elif "depth" in self._members:
            for image in self._members["depth"].frames():
                yield image.astype(np.uint16, copy=False)
        else:
            current = self._members["depth_first"].array().astype(np.uint16)
            yield current
            for delta in self._members["depth_delta"].frames():
                current = current + delta.astype(np.uint16, copy=False)  # wraps modulo 2**16
                yield current


def prefetch(frames: Iterable[T], ahead: int = 4) -> Iterator[T]:
    """``frames``, produced by a background thread up to ``ahead`` items early: decoding (OpenCV,
    zlib) releases the GIL, so it overlaps the caller's work on the frames. Errors reach the
    caller at the frame where they happened; leaving the loop early stops the thread."""
    items: queue.Queue = queue.Queue(ahead)
    stop = threading.Event()
    done = object()

    def put(item) -> bool:
        while not stop.is_set():
            try:
                items.put(item, timeout=0.1)
                return True
            except queue.Full:
                continue
        return False

    def produce() -> None:
        iterator = iter(frames)
        try:
            for item in iterator:
                if not put((item, None)):
                    return
        except BaseException as error:  # re-raised in the caller's thread
            put((done, error))
            return
        finally:
            close = getattr(iterator, "close", None)
            if close is not None:
                close()  # release the video or file now, in this thread
        put((done, None))

    thread = threading.Thread(target=produce, name="gstl-prefetch", daemon=True)
    thread.start()
    try:
        while True:
            item, error = items.get()
            if item is done:
                if error is not None:
                    raise error
                return
            yield item
    finally:
        stop.set()
        thread.join()


def check_aligned(color: ColorSource, depth: DepthSource) -> None:
    """Depth must have one frame per colour frame, of the same size or 1/k of it (registered:
    depth pixel (i, j) measures colour pixel (k·i, k·j))."""
    if len(depth) != len(color):
        raise GstlError(f"depth has {len(depth)} frames but the video {color.name} has "
                        f"{len(color)}", file=depth.name, frame=min(len(depth), len(color)) + 1)
    step = color.width // depth.width if depth.width else 0
    if step < 1 or (depth.width * step, depth.height * step) != (color.width, color.height):
        raise GstlError(f"depth frames are {depth.width}x{depth.height} but video frames are "
                        f"{color.width}x{color.height} (depth must have the video's size or an "
                        "integer fraction of it)", file=depth.name, frame=1)


def fourcc_for(path: Path) -> str:
    """VP8 in WebM plays in browsers (VP9 too, but encodes ~7x slower here); MJPG for .avi."""
    suffix = path.suffix.lower()
    return {".avi": "MJPG", ".webm": "VP80"}.get(suffix, "mp4v")


@contextlib.contextmanager
def _quiet_c_stderr() -> Iterator[None]:
    """OpenCV's FFmpeg backend prints "tag 'VP80' is not supported ... WebM" on every VP8
    writer (then picks the right tag), past OPENCV_LOG_LEVEL; gstl checks ``isOpened()`` and
    reports a writer that failed itself, so the C library's stderr is silenced while the writer
    opens, unless gstl runs verbose."""
    if logging.getLogger("gstl").isEnabledFor(logging.DEBUG):
        yield
        return
    sys.stderr.flush()
    saved = os.dup(2)
    try:
        with open(os.devnull, "w") as null:
            os.dup2(null.fileno(), 2)
        yield
    finally:
        os.dup2(saved, 2)
        os.close(saved)


class VideoWriter:
    """Writes a colour video whole or not at all (``mp4v`` for .mp4, ``MJPG`` for .avi, VP8
    for .webm)."""

    def __init__(self, path: str | os.PathLike[str], fps: float) -> None:
        self.path = Path(path)
        self.fps = fps
        self._context = atomic_path(self.path)
        self._tmp: Path | None = None
        self._writer = None

    def __enter__(self) -> VideoWriter:
        self._tmp = self._context.__enter__()
        return self

    def write(self, image: np.ndarray) -> None:
        if self._writer is None:
            h, w = image.shape[:2]
            fourcc = cv2.VideoWriter_fourcc(*fourcc_for(self.path))
            with _quiet_c_stderr():
                self._writer = cv2.VideoWriter(str(self._tmp), fourcc, self.fps, (w, h))
            if not self._writer.isOpened():
                raise GstlError(f"OpenCV cannot write {fourcc_for(self.path)} video",
                                file=str(self.path))
        self._writer.write(image)

    def __exit__(self, *exc) -> bool:
        if self._writer is not None:
            self._writer.release()
        return bool(self._context.__exit__(*exc))


def write_depth(path: str | os.PathLike[str], frames: Iterable[np.ndarray]) -> None:
    """A depth stack: compact ``.npz`` (first frame + differences), or a folder of 16-bit PNGs
    when ``path`` has no suffix."""
    target = Path(path)
    stack = [np.asarray(f, np.uint16) for f in frames]
    if not stack:
        raise GstlError("no depth frames to write", file=str(target))
    if target.suffix == "":
        target.mkdir(parents=True, exist_ok=True)
        for k, image in enumerate(stack, 1):
            with atomic_path(target / f"{k:06d}.png") as tmp:
                cv2.imwrite(str(tmp), image)
        return
    first = stack[0]
    delta = np.stack([b - a for a, b in zip(stack, stack[1:], strict=False)]) if len(stack) > 1 \
        else np.zeros((0, *first.shape), np.uint16)
    with atomic_path(target) as tmp:
        with open(tmp, "wb") as handle:
            np.savez_compressed(handle, depth_first=first, depth_delta=delta)
