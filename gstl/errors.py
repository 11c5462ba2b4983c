"""One error type for everything a user can get wrong.

The CLI turns a :class:`GstlError` into a single line on stderr and exit code 2; anything else is
a bug in gstl and keeps its traceback.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import IO


class GstlError(Exception):
    """Bad input: says where (file, line, column or frame) and what was expected."""

    def __init__(
        self,
        message: str,
        *,
        file: str | os.PathLike[str] | None = None,
        line: int | None = None,
        column: int | None = None,
        frame: int | None = None,
    ) -> None:
        super().__init__(message)
        self.message = message
        self.file = None if file is None else str(file)
        self.line = line
        self.column = column
        self.frame = frame

    def where(self) -> str:
        parts: list[str] = []
        if self.file is not None:
            parts.append(self.file)
        if self.line is not None:
            parts.append(f"line {self.line}")
        if self.column is not None:
            parts.append(f"column {self.column}")
        if self.frame is not None:
            parts.append(f"frame {self.frame}")
        return ", ".join(parts)

    def __str__(self) -> str:
        where = self.where()
        return f"{where}: {self.message}" if where else self.message


class NoPlan(Exception):
    """Valid input, but no plan or no schedule exists (CLI exit code 1)."""

    def __init__(self, message: str, reasons: list[str] | None = None) -> None:
        super().__init__(message)
        self.reasons = list(reasons or [])


def _problem(path: Path, inputs: Iterable[str | os.PathLike[str]]) -> str | None:
    """Why ``path`` cannot be an output file, or None when it can (so far as can be seen)."""
    if path.is_dir():
        return "is a folder; expected a file name"
    target = Path(os.path.realpath(path))
    for source in inputs:
        source = Path(source)
        if source.exists() and target.exists() and os.path.samefile(source, target):
            return f"is also an input ({source}); name another output"
    ancestor = target.parent
    while not ancestor.exists():
        ancestor = ancestor.parent
    if not ancestor.is_dir():
        return f"cannot be created: {ancestor} is a file, not a folder"
    return None


def check_output(path: str | os.PathLike[str],
                 inputs: Iterable[str | os.PathLike[str]] = ()) -> Path:
    """Refuse, before any work, an output that is a folder, an input, or under a file."""
    problem = _problem(Path(path), inputs)
    if problem:
        raise GstlError(problem, file=path)
    return Path(path)


def check_output_dir(path: str | os.PathLike[str]) -> Path:
    """Make the output folder ``path`` now, so a command that writes into it fails before its
    work rather than after."""
    folder = Path(path)
    if folder.exists() and not folder.is_dir():
        raise GstlError("is a file, not a folder; expected a folder for the outputs",
                        file=folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        probe, name = tempfile.mkstemp(dir=folder, prefix=".gstl-probe.")
        os.close(probe)
        os.unlink(name)
    except OSError as error:
        raise GstlError(f"cannot write here: {error.strerror}", file=folder) from None
    return folder


class Outputs:
    """The output files of one command, written all or none.

    Each file is first written under a unique temporary name beside its target; :meth:`commit`
    renames them all into place, and a failure anywhere removes every temporary file. A symlink
    is followed (its target is written); a device or FIFO is written into, never replaced."""

    def __init__(self, inputs: Iterable[str | os.PathLike[str]] = ()) -> None:
        self.inputs = [Path(p) for p in inputs]
        self._staged: list[tuple[Path, Path, bool]] = []  # (temporary, target, special)

    def _stage(self, path: str | os.PathLike[str]) -> Path:
        check_output(path, self.inputs)
        target = Path(os.path.realpath(path))
        special = target.exists() and not target.is_file()
        folder = Path(tempfile.gettempdir()) if special else target.parent
        try:
            folder.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{target.stem}.",
                                       suffix=f".part{target.suffix}")
        except OSError as error:
            raise GstlError(f"cannot write here: {error.strerror}", file=path) from None
        os.close(fd)
        self._staged.append((Path(tmp), target, special))
        return Path(tmp)

    @contextmanager
    def open(self, path: str | os.PathLike[str], mode: str = "w") -> Iterator[IO]:
        """A handle on the staged file for ``path``."""
        with open(self._stage(path), mode) as handle:
            yield handle

    def path(self, path: str | os.PathLike[str]) -> Path:
        """A staged file name for writers that want one (OpenCV, matplotlib); it keeps the
        target's suffix, which those writers read the format from."""
        return self._stage(path)

    def commit(self) -> None:
        mask = _umask()
        for tmp, target, special in self._staged:
            try:
                if special:
                    with open(tmp, "rb") as source, open(target, "wb") as sink:
                        shutil.copyfileobj(source, sink)
                    tmp.unlink()
                else:
                    os.chmod(tmp, 0o666 & ~mask)  # mkstemp makes 0600
                    os.replace(tmp, target)
            except OSError as error:
                raise GstlError(f"cannot write: {error.strerror}", file=target) from None
        self._staged.clear()

    def discard(self) -> None:
        for tmp, _, _ in self._staged:
            if tmp.exists():
                tmp.unlink()
        self._staged.clear()


@contextmanager
def output_set(inputs: Iterable[str | os.PathLike[str]] = ()) -> Iterator[Outputs]:
    """Several outputs committed together when the block ends without an error."""
    outputs = Outputs(inputs)
    try:
        yield outputs
        outputs.commit()
    finally:
        outputs.discard()


@contextmanager
def atomic_output(path: str | os.PathLike[str], mode: str = "w",
                  inputs: Iterable[str | os.PathLike[str]] = ()) -> Iterator[IO]:
    """Write to a temporary file beside ``path`` and move it into place only on success,
    so a failed run never leaves a half-written output."""
    with output_set(inputs) as outputs, outputs.open(path, mode) as handle:
        yield handle


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def atomic_path(path: str | os.PathLike[str],
                inputs: Iterable[str | os.PathLike[str]] = ()) -> Iterator[Path]:
    """Like :func:`atomic_output` for writers that want a file name (OpenCV, matplotlib)."""
    with output_set(inputs) as outputs:
        yield outputs.path(path)


def read_user_text(path: str | os.PathLike[str], what: str) -> str:
    """The UTF-8 text of a user file (a leading BOM dropped); a byte that is not UTF-8 is a
    :class:`GstlError` naming its line rather than a ``UnicodeDecodeError`` traceback."""
    try:
        with open(path, "rb") as handle:
            data = handle.read()
    except IsADirectoryError:
        raise GstlError(f"is a folder; expected a {what}", file=path) from None
    except OSError as error:
        raise GstlError(f"cannot read {what} ({error.strerror})", file=path) from None
    return decode_user_bytes(data, path)


def decode_user_bytes(data: bytes, path: str | os.PathLike[str]) -> str:
    """``data`` as UTF-8 text without a leading BOM; a byte that is not UTF-8 is a
    :class:`GstlError` naming the file and its line."""
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise GstlError(f"not UTF-8 text (byte 0x{data[error.start]:02x} cannot be decoded)",
                        file=path, line=data[:error.start].count(b"\n") + 1) from None


def _json_constant(name: str) -> float:
    raise ValueError(f"{name} is not a JSON number")


def _json_float(text: str) -> float:
    value = float(text)
    if value in (float("inf"), float("-inf")):
        raise ValueError(f"{text[:40]} is beyond a double's range")
    return value


def _json_int(text: str) -> int:
    if len(text.lstrip("-")) > 4000:  # Python's int() refuses more than 4300 digits
        raise ValueError(f"an integer of {len(text)} digits")
    return int(text)


def loads_json(text: str, file: str | os.PathLike[str] | None = None) -> object:
    """Strict JSON (RFC 8259): no NaN or Infinity, no number that overflows a double; every
    fault is a :class:`GstlError` naming the file and, for syntax, the line and column."""
    try:
        return json.loads(text, parse_constant=_json_constant, parse_float=_json_float,
                          parse_int=_json_int)
    except json.JSONDecodeError as error:
        raise GstlError(f"not JSON: {error.msg}", file=file, line=error.lineno,
                        column=error.colno) from None
    except (ValueError, RecursionError) as error:
        message = "nested too deeply" if isinstance(error, RecursionError) else str(error)
        raise GstlError(f"not JSON: {message}", file=file) from None
