"""The six bundled demonstrations: their scripts and ground truth say what the miner needs, the
renderer reproduces them, and detection is accurate against the ground truth."""

from __future__ import annotations

import json

import numpy as np
import pytest

from gstl.frames import read_frame_table
from gstl.resources import data_dir
from gstl.space.directions import box_distance, directions_of, relation3
from gstl.video.demos import demo_script
from gstl.video.io import DepthSource
from gstl.video.preprocess import preprocess_video
from gstl.video.profile import read_profile
from gstl.video.score import mean_iou, read_truth2d, relation_agreement
from gstl.video.synth import render_script

DIR = data_dir() / "table_setting"
PROFILE = read_profile(DIR / "profile.json")
EPS, DELTA = PROFILE.epsilon, PROFILE.delta
DEMOS = range(1, 7)


def _meta(n: int) -> dict:
    return json.loads((DIR / f"demo{n}.json").read_text())


def _directions(table, t, a, b) -> set[str]:
    ka, kb = table.objects.index(a), table.objects.index(b)
    return set(directions_of(relation3(table.boxes[t, ka], table.boxes[t, kb], DELTA)))


def _near(table, t, a, b) -> bool:
    ka, kb = table.objects.index(a), table.objects.index(b)
    return box_distance(table.boxes[t, ka], table.boxes[t, kb]) < EPS


@pytest.mark.parametrize("n", DEMOS)
def test_initial_and_goal_layouts(n):
    truth = read_frame_table(DIR / f"demo{n}_truth.csv")
    first, last = 0, truth.n_frames - 1
    for a, b, d in (("cup_1", "plate_1", "back"), ("fork_1", "cup_1", "left"),
                    ("spoon_1", "fork_1", "left")):  # the paper's s1, s2, s3
        assert _near(truth, first, a, b) and _directions(truth, first, a, b) == {d}
    for a, b in (("fork_1", "plate_1"), ("spoon_1", "plate_1"), ("spoon_1", "cup_1")):
        assert not _near(truth, first, a, b)
    for a, b, d in (("cup_1", "plate_1", "top"), ("fork_1", "plate_1", "left"),
                    ("spoon_1", "plate_1", "right")):  # s1*, s2*, s3*
        assert _near(truth, last, a, b) and _directions(truth, last, a, b) == {d}
    order = [m["object"] for m in _meta(n)["moves"]]
    assert order == (["spoon_1", "fork_1", "cup_1"] if n <= 3 else
                     ["cup_1", "plate_1", "spoon_1"])


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    runs, start = [], None
    for t, f in enumerate(flags):
        if f and start is None:
            start = t
        if not f and start is not None:
            runs.append((start, t - 1))
            start = None
    if start is not None:
        runs.append((start, len(flags) - 1))
    return runs


@pytest.mark.parametrize("n", DEMOS)
def test_hand_terms_are_one_run_per_move(n):
    """C²∃(hand ∧ N∃ x) holds while the hand is within ε of x: once per move of x, only near
    the moved object, and the hand is far from everything between moves."""
    truth = read_frame_table(DIR / f"demo{n}_truth.csv")
    moves = _meta(n)["moves"]
    objects = [o for o in truth.objects if o != "hand_1"]
    near = {o: np.array([_near(truth, t, "hand_1", o) for t in range(truth.n_frames)])
            for o in objects}
    for o in objects:
        expected = [m for m in moves if m["object"] == o]
        runs = _runs(near[o])
        assert len(runs) == len(expected), (o, runs)
        for (start, end), move in zip(runs, expected, strict=True):
            frame0, frame1 = start + truth.first_frame, end + truth.first_frame
            assert move["start"] < frame0 <= move["grip_end"] <= move["release_end"] <= frame1
            assert frame1 < move["back_end"]
    anything = np.any(np.stack(list(near.values())), axis=0)
    assert len(_runs(anything)) == len(moves)


def test_rerender_reproduces_bundled_demo():
    meta = _meta(3)
    truth = read_frame_table(DIR / "demo3_truth.csv")
    from gstl.video.camera import Camera

    camera = Camera.from_dict(meta["camera"])
    step = camera.width // meta["depth_size"][0]
    depth = iter(DepthSource(DIR / "demo3_depth.npz"))
    assert meta["script"] == demo_script(3).to_dict()
    for frame in render_script(demo_script(3), camera, meta["fps"], meta["seed"], 8, step):
        t = frame.index - truth.first_frame
        for obj, _, *box in frame.truth:
            k = truth.objects.index(obj)
            assert np.allclose(truth.boxes[t, k], box, atol=6e-5)
        assert np.array_equal(next(depth), frame.depth)


@pytest.fixture(scope="module")
def detections():
    return {}


@pytest.mark.parametrize("n", DEMOS)
def test_detection_accuracy(n, detections):
    result = preprocess_video(DIR / f"demo{n}.mp4", DIR / f"demo{n}_depth.npz", PROFILE)
    truth = read_frame_table(DIR / f"demo{n}_truth.csv")
    assert result.table.objects == truth.objects  # the same ids: cup_1, fork_1, …
    ious = mean_iou(read_truth2d(DIR / f"demo{n}_truth2d.csv"), result.boxes2d)
    assert set(ious) == {"cup", "plate", "fork", "spoon", "hand"}
    assert min(ious.values()) >= 0.85, ious
    agreement = relation_agreement(truth, result.table, EPS, DELTA)
    assert agreement.total > 500
    assert agreement.rate >= 0.98, agreement.disagreements[:10]


def test_unset_recording():
    table = read_frame_table(DIR / "unset_truth.csv")
    assert "hand_1" not in table.objects and table.n_frames >= 3
    result = preprocess_video(DIR / "unset.mp4", DIR / "unset_depth.npz", PROFILE)
    assert result.table.objects == table.objects
