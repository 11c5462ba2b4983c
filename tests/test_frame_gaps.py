"""Frame numbers with no row: read as frames where nothing was seen, or refused on request.

Real loggers drop frames; the reading must keep the frame numbers (so durations stay as
recorded), say which frames it read so, and still refuse a first column that is not a frame
count. Mining a take with dropped frames must find what it finds without them.
"""

from __future__ import annotations

import csv
import json
import logging
import random
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.frames import from_rows, read_frame_table
from gstl.video.corpus import read_truth
from tests.benchmarks.fidelity import Span, episode_score, report_episodes, truth_spans

HEADER = "frame,object,type,x0,x1,y0,y1,z0,z1\n"
SHIPPED = Path(__file__).resolve().parent / "data" / "realistic"


def cup_rows(frames) -> list[tuple]:
    return [(f, "cup_1", "cup", 0.0, 0.1, 0.0, 0.1, 0.0, 0.1) for f in frames]


@settings(max_examples=60, deadline=None)
@given(st.sets(st.integers(0, 60), min_size=1))
def test_missing_frame_numbers_are_the_frames_where_nothing_is_seen(kept):
    frames = sorted(kept)
    span = frames[-1] - frames[0] + 1
    if span - len(frames) > len(frames):  # more missing than present: refused (below)
        with pytest.raises(GstlError, match="more than have one"):
            from_rows(cup_rows(frames))
        return
    table = from_rows(cup_rows(frames))
    assert table.first_frame == frames[0] and table.n_frames == span
    assert list(table.frames[table.present[:, 0]]) == frames
    empty = {f for a, b in table.empty_frames() for f in range(a, b + 1)}
    assert empty == set(range(frames[0], frames[-1] + 1)) - set(frames)
    assert np.isnan(table.boxes[~table.present]).all()


def test_refuse_keeps_the_old_reading(tmp_path):
    path = tmp_path / "frames.csv"
    path.write_text(HEADER + "1,cup_1,cup,0,1,0,1,0,1\n3,cup_1,cup,0,1,0,1,0,1\n")
    assert read_frame_table(path).empty_frames() == [(2, 2)]
    with pytest.raises(GstlError, match="gap in frames") as info:
        read_frame_table(path, gaps="refuse")
    assert info.value.line == 3
    with pytest.raises(GstlError, match="frame gaps are read as one of"):
        read_frame_table(path, gaps="interpolate")


def test_timestamps_instead_of_frame_numbers_are_refused(tmp_path):
    path = tmp_path / "frames.csv"
    path.write_text(HEADER + "".join(f"{ms},cup_1,cup,0,1,0,1,0,1\n" for ms in (0, 33, 67, 100)))
    with pytest.raises(GstlError, match="97 of the frame numbers 0..100") as info:
        read_frame_table(path)
    assert info.value.file == str(path)


def test_scene_and_check_refuse_a_frame_with_no_row(tmp_path, capsys, caplog):
    path = tmp_path / "frames.csv"
    path.write_text(HEADER + "".join(f"{f},cup_1,cup,0,0.1,0,0.1,0,0.1\n" for f in (1, 2, 5, 6)))
    assert main(["-q", "scene", str(path), "--frame", "3", "--as", "init"]) == 2
    err = capsys.readouterr().err
    assert "frame 3 has no row" in err and err.count("\n") == 1
    assert main(["check", "C_E^2 (cup)", "--frames", str(path), "--at", "4"]) == 2
    assert "--at 4 names a frame with no row" in capsys.readouterr().err
    with caplog.at_level(logging.WARNING, logger="gstl.check"):
        assert main(["check", "C_E^2 (cup)", "--frames", str(path), "--at", "5"]) == 0
    out = capsys.readouterr().out
    assert "[1, 2]" in out and "[5, 6]" in out
    assert "2 frame(s) with no row, read as frames where nothing was seen: 3-4" in caplog.text
    assert main(["check", "C_E^2 (cup)", "--frames", str(path), "--frame-gaps", "refuse"]) == 2
    assert "gap in frames: frame 5 follows frame 2" in capsys.readouterr().err


def drop_frames(source: Path, target: Path, seed: int, share: float, burst: int) -> set[int]:
    """``source`` without the rows of a random share of its frames and of one burst of
    ``burst`` consecutive frames (first and last kept)."""
    with source.open(newline="") as handle:
        rows = list(csv.reader(handle))
    frames = sorted({int(r[0]) for r in rows[1:]})
    rng = random.Random(seed)
    gone = {f for f in frames[1:-1] if rng.random() < share}
    if burst:
        start = rng.choice(frames[10:-10 - burst])
        gone |= set(range(start, start + burst))
    with target.open("w", newline="") as handle:
        writer = csv.writer(handle, lineterminator="\n")
        writer.writerow(rows[0])
        writer.writerows(r for r in rows[1:] if int(r[0]) not in gone)
    return gone


def mined_episodes(path: Path, capsys, caplog) -> tuple[list[Span], str]:
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="gstl.mining"):
        assert main(["-q", "mine", str(path), "--json",
                     "--ontology", str(SHIPPED / "ontology.txt")]) == 0
    found = report_episodes(json.loads(capsys.readouterr().out), path.stem)
    return [Span(e["agent"], e["object"], e["first"], e["last"]) for e in found], caplog.text


@pytest.mark.parametrize("take", ["take_1", "take_2", "take_3"])
def test_a_take_with_dropped_frames_is_mined_as_well(take, tmp_path, capsys, caplog):
    """2 % of the frames dropped, one here and one there: the episodes found score as they do
    on the whole take. With a burst of 6 more, on the 60 takes of three held-out sets (corpus
    seeds 7001, 500, 9001): recall 0.99 → 0.99, precision 1.00 → 0.99, right actions 59 → 59
    of 65 (59 → 58 before glitches read through unseen frames: an unseen frame inside a depth
    glitch hid it, and the grasp split in two)."""
    truth = truth_spans(read_truth(SHIPPED / f"{take}.truth.json"))
    whole, _ = mined_episodes(SHIPPED / f"{take}.csv", capsys, caplog)
    gone = drop_frames(SHIPPED / f"{take}.csv", tmp_path / f"{take}.csv", 3, 0.02, 0)
    dropped, err = mined_episodes(tmp_path / f"{take}.csv", capsys, caplog)
    assert f"{len(gone)} frame(s) with no row" in err
    before, after = episode_score(whole, truth), episode_score(dropped, truth)
    assert after.recall >= before.recall - 1e-9
    assert after.precision >= before.precision - 1e-9
