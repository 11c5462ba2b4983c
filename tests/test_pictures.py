"""The pictures explain themselves: units, legends, sections, hidden rows said so, sizes bounded,
mutexes optional, overlay frames numbered. Real solvers, real matplotlib and OpenCV."""

from __future__ import annotations

from pathlib import Path

import cv2
import matplotlib.pyplot as plt
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from matplotlib.image import imread

from gstl.frames import read_frame_table
from gstl.mining.generalise import mine
from gstl.mining.timeline import plot_timeline, timeline_figure
from gstl.ontology import read_ontology
from gstl.planning.gantt import SECTIONS, draw_gantt, gantt_figure, gantt_rows
from gstl.planning.graph_plot import draw_planning_graph, graph_figure, mutex_count
from gstl.planning.loop import Planner
from gstl.planning.proposer import Proposer
from gstl.planning.schedule import Occurrence, Schedule
from gstl.theory import load
from gstl.video.io import ColorSource, VideoWriter
from gstl.video.overlay import (
    FONT,
    Caption,
    annotate_video,
    draw_header,
    draw_overlay,
    header_height,
)

ROOT = Path(__file__).resolve().parent.parent
TABLE = ROOT / "asp" / "table_setting"
MINING = ROOT / "tests" / "data" / "mining"


@pytest.fixture(scope="module")
def planned():
    theory, problem = load(TABLE / "domain.lp", TABLE / "problem.lp")
    result = Planner(theory, problem).plan()
    assert result.schedule is not None
    return result.schedule, problem


def _legend_texts(fig) -> list[str]:
    return [t.get_text() for ax in fig.axes if ax.get_legend()
            for t in ax.get_legend().get_texts()] + \
        [t.get_text() for leg in fig.legends for t in leg.get_texts()]


# --------------------------------------------------------------------------- Gantt


def test_gantt_axis_in_seconds_and_lines_in_the_legend(planned, tmp_path):
    schedule, problem = planned
    fig = gantt_figure(schedule, goal=problem.goal)
    try:
        assert fig.axes[0].get_xlabel() == "time (s)"
        texts = _legend_texts(fig)
        assert f"deadline {float(schedule.deadline):g} s" in texts
        assert f"makespan {float(schedule.makespan):g} s" in texts
        assert "goal terms" in texts and "agent: its actions" in texts
    finally:
        plt.close(fig)
    rows = draw_gantt(schedule, tmp_path / "g.png", goal=problem.goal)
    assert imread(tmp_path / "g.png").shape[0] > 100
    goal_rows = {r.name for r in rows if r.section == "goal"}
    assert goal_rows == set(problem.goal) & {o.term for o in schedule.occurrences}


terms = st.sampled_from(["cup_top_empty", "cup_top_plate", "fork_left_cup", "plate_left_empty",
                         "spoon_right_plate", "s1", "s2star"])


@settings(max_examples=60, deadline=None)
@given(st.lists(st.tuples(terms, st.integers(1, 20), st.integers(0, 10), st.booleans(),
                          st.booleans()), max_size=12),
       st.sets(terms), st.booleans())
def test_gantt_rows_against_a_reference(occs, goal, show_empty):
    occurrences = tuple(Occurrence(f"o{i}", t, start, None if open_ else start + length,
                                   "init" if init else "a1@1")
                        for i, (t, start, length, open_, init) in enumerate(occs))
    schedule = Schedule((), occurrences, makespan=30, deadline=40)
    rows, hidden = gantt_rows(schedule, goal, show_empty=show_empty)
    every = {o.term for o in occurrences}
    expect_hidden = set() if show_empty else {t for t in every if t.endswith("_empty")} - goal
    assert set(hidden) == expect_hidden
    assert {r.name for r in rows} == every - expect_hidden
    for r in rows:
        initial = any(o.term == r.name and o.source == "init" for o in occurrences)
        want = "goal" if r.name in goal else "initial" if initial else "made by an action"
        assert r.section == want
        assert len(r.bars) == sum(o.term == r.name for o in occurrences)
    order = [list(SECTIONS).index(r.section) for r in rows]
    assert order == sorted(order)


def test_gantt_title_says_what_it_hid():
    occ = (Occurrence("o1", "cup_top_empty", 1, None, "init"),
           Occurrence("o2", "cup_top_plate", 3, None, "a1@1"))
    fig = gantt_figure(Schedule((), occ, makespan=5, deadline=8))
    try:
        assert "1 *_empty term rows hidden" in fig.axes[0].get_title()
        assert [t.get_text() for t in fig.axes[0].get_yticklabels()] == ["cup_top_plate"]
    finally:
        plt.close(fig)


# --------------------------------------------------------------------------- timeline


@pytest.fixture(scope="module")
def mined():
    tables = [read_frame_table(MINING / "approach_a.csv"), read_frame_table(MINING /
                                                                          "approach_b.csv")]
    return mine(tables, read_ontology(ROOT / "data" / "ontology.txt"), fps=[10, 10],
                names=["approach_a", "approach_b"])


def test_timeline_in_seconds_with_named_bands_and_bounded_size(mined, tmp_path):
    panels = plot_timeline(mined, tmp_path / "t.png")
    height, width = imread(tmp_path / "t.png").shape[:2]
    assert height <= 2000 and width <= 2000
    assert [p.demo for p in panels] == ["approach_a", "approach_b"]
    kept = {a.name for a in mined.actions}
    for panel, demo in zip(panels, mined.demos, strict=True):
        assert len(panel.bands) == len(demo.occurrences)
        assert all(label.split(" = ")[0] in kept | {"unkept"} for label, _, _ in panel.bands)
        assert not any(r.endswith("_empty") for r in panel.rows)
        assert all(f"{e.agent} · {e.object}" in panel.rows for e in demo.episodes)
    fig, _ = timeline_figure(mined)
    try:
        assert {ax.get_xlabel() for ax in fig.axes if ax.get_xlabel()} == {"time (s)"}
        assert "hand term holds" in _legend_texts(fig)
        texts = {t.get_text() for ax in fig.axes for t in ax.texts}
        assert {label for p in panels for label, _, _ in p.bands} <= texts
    finally:
        plt.close(fig)
    shown = plot_timeline(mined, tmp_path / "all.png", show_empty=True)
    assert all(p.hidden == 0 for p in shown)
    assert sum(map(len, (p.rows for p in shown))) >= sum(map(len, (p.rows for p in panels)))


# --------------------------------------------------------------------------- planning graph


def test_graph_without_mutex_and_thinned(tmp_path):
    theory, problem = load(TABLE / "domain.lp", TABLE / "problem.lp")
    proposer = Proposer(theory, problem)
    found = proposer.first()
    graph = proposer.graph(found.horizon)
    total = mutex_count(graph)
    assert total > 0
    assert draw_planning_graph(graph, tmp_path / "all.png", plans=[found]) == total
    assert draw_planning_graph(graph, tmp_path / "none.png", no_mutex=True) == 0
    fig, drawn = graph_figure(graph, [found], max_mutex=total - 1)
    try:
        assert drawn == 0
        title = fig.axes[0].get_title()
        assert f"{total} mutex pairs not drawn" in title
        texts = _legend_texts(fig)
        assert "mutex" not in texts and any(t.startswith("plan 1:") for t in texts)
    finally:
        plt.close(fig)
    fig, _ = graph_figure(graph, no_mutex=True)
    try:
        assert "mutexes hidden" in fig.axes[0].get_title()
    finally:
        plt.close(fig)


# --------------------------------------------------------------------------- overlay


def _scene() -> tuple[np.ndarray, list[tuple]]:
    image = np.full((240, 320, 3), 120, np.uint8)
    boxes = [(7, "cup_1", "cup", 100, 80, 160, 150), (7, "hand_1", "hand", 110, 60, 170, 120)]
    return image, boxes


def _first_line(frame: int, fps: float, width: int) -> np.ndarray:
    """The header's first line drawn alone, to compare pixel for pixel."""
    reference = draw_header(np.zeros((10, width, 3), np.uint8), frame, fps)
    return reference[:header_height(width, 1)]


def test_overlay_frame_has_its_number_and_caption():
    image, boxes = _scene()
    out = draw_overlay(image, boxes, 7, fps=15)
    top = header_height(320, 1)
    assert out.shape == (240 + top, 320, 3)
    line = out[:top]
    assert line.any()
    assert np.array_equal(line, _first_line(7, 15, 320))
    assert not np.array_equal(line, _first_line(8, 15, 320))
    # the text's own pixels: "frame 7" is where putText puts it
    size = cv2.getTextSize("frame 7", FONT, 0.6 * 0.8, 1)[0]
    assert line[:, 6:6 + size[0]].max() == 255
    captioned = draw_overlay(image, boxes, 7, 15, Caption("move_cup_1", ("cup_top_plate",)))
    three = header_height(320)
    assert captioned.shape == (240 + three, 320, 3)
    assert np.array_equal(captioned[:top], line)
    assert captioned[top:three].any()
    assert np.array_equal(captioned[three:], out[top:])


def test_overlay_labels_are_not_covered_by_the_hand_box():
    image, boxes = _scene()
    out = draw_overlay(image, boxes, 7)[header_height(320, 1):]
    bare = draw_overlay(image, boxes[1:], 7)[header_height(320, 1):]
    # the cup's label sits above its box, inside the hand's box: drawn on its own dark plate
    (w, h), _ = cv2.getTextSize("cup_1", FONT, 0.55 * 0.8, 1)
    label = out[80 - 4 - h:80 - 4, 100:100 + w]
    assert (label == 30).all(axis=2).any() and (label == 255).all(axis=2).any()
    assert not np.array_equal(label, bare[80 - 4 - h:80 - 4, 100:100 + w])


def test_annotated_video_is_webm_with_captions(tmp_path):
    image, boxes = _scene()
    raw = tmp_path / "raw.avi"
    with VideoWriter(raw, 10) as writer:
        for k in range(1, 6):
            writer.write(draw_overlay(image, [(k, *b[1:]) for b in boxes], k, 10))
    target = tmp_path / "out.webm"
    annotate_video(raw, target, lambda k: Caption("a1" if k > 2 else None, ("s1",)))
    frames = list(ColorSource(target))
    assert len(frames) == 5
    assert frames[0].shape == (240 + header_height(320), 320, 3)
