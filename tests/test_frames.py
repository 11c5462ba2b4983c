"""The frame table reader: the boundary between perception and logic."""

from __future__ import annotations

import math

import numpy as np
import pytest

from gstl.errors import GstlError
from gstl.frames import from_rows, read_frame_table, write_frame_table

HEADER = "frame,object,type,x0,x1,y0,y1,z0,z1\n"


def write(tmp_path, body: str, header: str = HEADER):
    path = tmp_path / "frames.csv"
    path.write_text(header + body)
    return path


def test_round_trip(tmp_path):
    rows = [
        (1, "cup_1", "cup", 0.0, 0.1, 0.2, 0.3, 0.0, 0.1),
        (1, "plate_1", "plate", 0.0, 0.2, 0.0, 0.2, 0.0, 0.02),
        (2, "plate_1", "plate", 0.0, 0.2, 0.0, 0.2, 0.0, 0.02),
    ]
    table = from_rows(rows)
    assert table.objects == ("cup_1", "plate_1")
    assert table.types == ("cup", "plate")
    assert table.n_frames == 2
    assert table.present.tolist() == [[True, True], [False, True]]
    out = tmp_path / "out.csv"
    write_frame_table(table, out)
    assert read_frame_table(out) == table
    assert list(read_frame_table(out).rows())[0][:3] == (1, "cup_1", "cup")


@pytest.mark.parametrize(
    ("body", "header", "needle", "line"),
    [
        ("1,cup_1,cup,0,1,0,1,0,1\n", "frame,object,type,x0,x1,y0,y1,z0\n", "missing column", 1),
        ("1,cup_1,cup,0,abc,0,1,0,1\n", HEADER, "not numeric", 2),
        ("1,cup_1,cup,0,1,0,1,0,1\n1,cup_1,cup,0,1,0,1,0,1\n", HEADER, "duplicate", 3),
        ("2,cup_1,cup,0,1,0,1,0,1\n1,cup_1,cup,0,1,0,1,0,1\n", HEADER, "out of order", 3),
        ("1,cup_1,cup,1,0,0,1,0,1\n", HEADER, "x0 > x1", 2),
        ("1,cup_1,cup,0,1,0,1,0,1\n2,cup_1,fork,0,1,0,1,0,1\n", HEADER, "changes type", 3),
        ("x,cup_1,cup,0,1,0,1,0,1\n", HEADER, "not an integer", 2),
    ],
)
def test_bad_tables_name_file_and_line(tmp_path, body, header, needle, line):
    path = write(tmp_path, body, header)
    with pytest.raises(GstlError) as info:
        read_frame_table(path)
    assert needle in str(info.value)
    assert info.value.file == str(path)
    assert info.value.line == line


def test_empty_and_missing(tmp_path):
    with pytest.raises(GstlError, match="empty frame table"):
        read_frame_table(write(tmp_path, "", ""))
    with pytest.raises(GstlError, match="no rows"):
        read_frame_table(write(tmp_path, ""))
    with pytest.raises(GstlError, match="cannot read"):
        read_frame_table(tmp_path / "nope.csv")


def test_absent_objects_are_nan():
    table = from_rows([(5, "a", "cup", 0, 1, 0, 1, 0, 1), (6, "b", "fork", 0, 1, 0, 1, 0, 1)])
    assert table.first_frame == 5
    assert math.isnan(table.boxes[1, 0, 0]) and not np.isnan(table.boxes[1, 1]).any()
