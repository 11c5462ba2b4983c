""""Always" formulas: one □[first,last]τ per maximal run of each term (Section 5).

Merging consecutive frames with the same term set and taking, per term, the maximal intervals
gives the same runs as run-length encoding each term's signal, which is what this module does.

Perception noise is handled before the runs are taken, per term signal:

1. gaps (frames where the term is missing) of at most ``max_gap`` frames between two runs are
   bridged, so a detection dropout does not split a run;
2. runs shorter than ``min_run`` frames are dropped, so a flicker does not invent a term;
3. filtering never makes two **exclusive** terms hold at one frame. ``fork_left_empty`` is, by
   definition, the absence of every ``fork_left_*`` pair term: for a type with one instance in
   the table the two cannot hold together. Filtered one by one they can: where a relation
   starts with a flicker (the pair term on at frame 511, off at 512–513 while the empty term is
   on, then on for good), bridging the gaps of both makes them overlap for three frames. The
   action mined over that transition then has windows that force its precondition
   (``glass_back_empty``) and its effect (``glass_back_jug``) to overlap, so Definition 4
   rightly calls it inconsistent and drops it, and a manipulation goes unexplained. At such
   frames the measurement decides: each frame keeps the term that held there before filtering,
   and the pieces left shorter than ``min_run`` are dropped like any flicker. Frames where only
   one of the two holds are not touched.

Defaults (:data:`DEFAULT_MIN_RUN` = 5 frames, :data:`DEFAULT_MAX_GAP` = 3 frames) are meant for
video at 10–30 fps: a flicker of up to 4 frames and a dropout of up to 3 disappear. Set both to 1
and 0 to switch the filter off.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass

import numpy as np

from gstl.errors import GstlError
from gstl.logic.ast import Always, interval
from gstl.mining.terms import MinedTerm, TermSignals

DEFAULT_MIN_RUN = 5
DEFAULT_MAX_GAP = 3


def runs_of(signal: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Start and end indices (inclusive) of the True runs of a Boolean vector."""
    padded = np.concatenate(([0], signal.astype(np.int8), [0]))
    change = np.flatnonzero(np.diff(padded))
    return change[0::2], change[1::2] - 1


def column_runs(matrix: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """:func:`runs_of` for every column of a (frames, columns) Boolean matrix in one pass."""
    n, m = matrix.shape
    none = (np.zeros(0, dtype=np.intp), np.zeros(0, dtype=np.intp))
    out = [none] * m
    used = np.flatnonzero(matrix.any(axis=0))  # columns that never hold have no runs
    if len(used) == 0:
        return out
    padded = np.zeros((len(used), n + 2), dtype=np.int8)
    padded[:, 1:-1] = matrix[:, used].T
    col, pos = np.nonzero(np.diff(padded, axis=1))
    cuts = np.searchsorted(col, np.arange(len(used) + 1))
    for q, j in enumerate(used):
        change = pos[cuts[q]:cuts[q + 1]]
        out[j] = (change[0::2], change[1::2] - 1)
    return out


def _clean_runs(starts: np.ndarray, ends: np.ndarray, min_run: int, max_gap: int
                ) -> tuple[np.ndarray, np.ndarray]:
    if max_gap > 0 and len(starts) > 1:
        gaps = starts[1:] - ends[:-1] - 1
        keep = np.concatenate(([True], gaps > max_gap))
        starts = starts[keep]
        ends = np.concatenate((ends[:-1][keep[1:]], ends[-1:]))
    long = ends - starts + 1 >= min_run
    return starts[long], ends[long]


def clean(signal: np.ndarray, min_run: int = DEFAULT_MIN_RUN,
          max_gap: int = DEFAULT_MAX_GAP) -> np.ndarray:
    """Bridge gaps of at most ``max_gap`` frames, then drop runs shorter than ``min_run``."""
    starts, ends = runs_of(signal)
    if len(starts) == 0:
        return signal.copy()
    starts, ends = _clean_runs(starts, ends, min_run, max_gap)
    marks = np.zeros(len(signal) + 1, dtype=np.int32)
    np.add.at(marks, starts, 1)
    np.add.at(marks, ends + 1, -1)
    return np.cumsum(marks[:-1]) > 0


def check_filter(min_run: int, max_gap: int) -> None:
    if min_run < 1:
        raise GstlError(f"--min-run must be at least 1 frame, found {min_run}")
    if max_gap < 0:
        raise GstlError(f"--max-gap must not be negative, found {max_gap}")


def exclusive_terms(terms: Sequence[MinedTerm], single: Iterable[str]
                    ) -> list[tuple[int, int]]:
    """Index pairs (pair term, empty term) that cannot hold at one frame: ``X_dir_Y`` and
    ``X_dir_empty`` for a type X with one instance (``single``), specific terms only."""
    single = frozenset(single)
    empty = {(t.shape.subject, t.shape.direction): j for j, t in enumerate(terms)
             if t.kind == "empty" and not t.shape.is_general and t.shape.subject in single}
    return [(j, empty[(t.shape.subject, t.shape.direction)]) for j, t in enumerate(terms)
            if t.kind == "pair" and not t.shape.is_general
            and (t.shape.subject, t.shape.direction) in empty]


def _exclusive_resolved(raw: np.ndarray, out: np.ndarray, pairs: Iterable[tuple[int, int]],
                        min_run: int) -> set[int]:
    """Where the filtered signals ``out`` make both terms of an exclusive pair hold, keep at
    each frame the one that held ``raw``, then drop the pieces shorter than ``min_run``; the
    columns changed (in place)."""
    changed: set[int] = set()
    for a, b in pairs:
        both = out[:, a] & out[:, b]
        if not both.any():
            continue
        out[both, a] = raw[both, a]
        out[both, b] = raw[both, b]
        changed |= {a, b}
    for j in changed:
        out[:, j] = clean(out[:, j], min_run, 0)
    return changed


def denoise(signals: TermSignals, min_run: int = DEFAULT_MIN_RUN,
            max_gap: int = DEFAULT_MAX_GAP, single: Iterable[str] = ()) -> TermSignals:
    """The same terms with every signal cleaned (see the module docstring); ``single``: the
    types with one instance in the table, whose pair and empty terms exclude each other."""
    check_filter(min_run, max_gap)
    out = signals.signals.copy(order="K")
    runs = column_runs(signals.signals)
    for j, (starts, ends) in enumerate(runs):
        if len(starts) == 0:
            continue
        new_starts, new_ends = _clean_runs(starts, ends, min_run, max_gap)
        if len(new_starts) == len(starts) and np.array_equal(new_ends, ends):
            continue  # nothing bridged, nothing dropped
        column = np.zeros(signals.n_frames, dtype=bool)
        for a, b in zip(new_starts, new_ends, strict=True):
            column[a:b + 1] = True
        out[:, j] = column
        runs[j] = (new_starts, new_ends)
    for j in _exclusive_resolved(signals.signals, out, exclusive_terms(signals.terms, single),
                                 min_run):
        runs[j] = runs_of(out[:, j])
    cleaned = signals.with_signals(out)
    cleaned.runs = runs  # the runs of the cleaned signals, for always_runs
    return cleaned


@dataclass(frozen=True)
class AlwaysRun:
    """□[first,last] term: the term holds on every frame of the closed interval."""

    term: MinedTerm
    first: int
    last: int

    @property
    def formula(self) -> Always:
        return Always(interval(self.first, self.last), self.term.formula)


def always_runs(signals: TermSignals, kinds: Iterable[str] | None = None) -> list[AlwaysRun]:
    """Every maximal run of every term, ordered by start frame, then term name."""
    wanted = None if kinds is None else frozenset(kinds)
    out: list[AlwaysRun] = []
    runs = signals.runs if signals.runs is not None else column_runs(signals.signals)
    for term, (starts, ends) in zip(signals.terms, runs, strict=True):
        if wanted is not None and term.kind not in wanted:
            continue
        base = signals.first_frame
        out.extend(AlwaysRun(term, int(s) + base, int(e) + base)
                   for s, e in zip(starts, ends, strict=True))
    out.sort(key=lambda r: (r.first, r.term.name, r.last))
    return out


def segments(signals: TermSignals) -> list[tuple[int, int]]:
    """The paper's merge step: maximal frame ranges with the exact same term set."""
    change = np.flatnonzero(np.any(signals.signals[1:] != signals.signals[:-1], axis=1)) + 1
    bounds = np.concatenate(([0], change, [signals.n_frames]))
    base = signals.first_frame
    return [(int(a) + base, int(b) - 1 + base) for a, b in zip(bounds[:-1], bounds[1:],
                                                                strict=True)]
