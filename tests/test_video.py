"""Perception: profile, camera, the fast segmenter against the straightforward one, the CLI and
its bad-input paths (on short clips rendered here)."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.frames import read_frame_table
from gstl.resources import data_dir
from gstl.video.camera import Camera
from gstl.video.detect import Segmenter, Tracker, segment_reference
from gstl.video.profile import profile_from_dict, read_profile

PROFILE = data_dir() / "table_setting" / "profile.json"


@pytest.fixture(scope="module")
def clip(tmp_path_factory) -> Path:
    """Twelve frames of demo 1 at 320x240 with depth at full size."""
    out = tmp_path_factory.mktemp("clip")
    assert main(["-q", "synth", "--demo", "1", "--frames", "12", "--size", "320x240",
                 "--depth-step", "1", "-o", str(out)]) == 0
    return out


def _profile_dict() -> dict:
    data = json.loads(PROFILE.read_text())
    data["camera"] = json.loads((PROFILE.parent / "camera.json").read_text())
    return data


# --- profile and camera -------------------------------------------------------------------------

def test_bundled_profile_reads():
    profile = read_profile(PROFILE)
    assert profile.types == ("cup", "plate", "fork", "spoon", "hand")
    assert len(profile.objects[0].ranges) == 2  # red wraps around
    assert profile.camera is not None and 0.05 <= profile.epsilon <= 0.08


@pytest.mark.parametrize("change, words", [
    (lambda d: d.update(colour=1), "colour: unknown key"),
    (lambda d: d["objects"]["cup"].update(hue=1), "objects.cup.hue: unknown key"),
    (lambda d: d["objects"]["cup"]["hsv"][0][1].__setitem__(0, 200), "out of range 0–179"),
    (lambda d: d["objects"]["plate"]["hsv"][0][0].__setitem__(1, -3), "out of range 0–255"),
    (lambda d: d["objects"]["fork"]["hsv"][0][0].__setitem__(0, 90), "low 90 above high"),
    (lambda d: d.update(kernel=4), "kernel: expected an odd integer"),
    (lambda d: d["camera"].update(fx=-1), "camera.fx"),
])
def test_bad_profile_names_file_and_key(tmp_path, change, words):
    data = _profile_dict()
    change(data)
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(data))
    with pytest.raises(GstlError) as error:
        read_profile(path)
    assert str(path) in str(error.value) and words in str(error.value)


def test_toml_profile(tmp_path):
    path = tmp_path / "p.toml"
    path.write_text('min_area = 5\n[objects.cup]\nhsv = [[[0, 100, 50], [8, 255, 255]]]\n')
    profile = read_profile(path)
    assert profile.types == ("cup",) and profile.min_area == 5


@pytest.mark.parametrize("line, words", [
    ("epsilon = nan", "epsilon: expected a positive finite number"),
    ("depth_jump = inf", "depth_jump: expected a positive finite number"),
    ("camera = {width = 64, height = 48, fx = 50, fy = 50, cx = nan, cy = 24, "
     "position = [0, 0, 1], rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}",
     "camera.cx: expected a finite number"),
    ("camera = {width = 64, height = 48, fx = 50, fy = 50, cx = 32, cy = 24, "
     "position = [0, inf, 1], rotation = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}",
     "camera.position: expected [x, y, z]"),
])
def test_toml_profile_refuses_nan_and_inf(tmp_path, line, words):
    """TOML, unlike the strict JSON reader, has nan and inf: the schema refuses them."""
    path = tmp_path / "p.toml"
    path.write_text(f'{line}\n[objects.cup]\nhsv = [[[0, 100, 50], [8, 255, 255]]]\n')
    with pytest.raises(GstlError) as error:
        read_profile(path)
    assert str(path) in str(error.value) and words in str(error.value)


def test_camera_projection_roundtrip():
    cam = Camera.look_at(640, 480, 60.0, (0.0, -0.3, 0.75), (0.0, 0.44, 0.0))
    points = np.array([[0.1, 0.4, 0.0], [-0.3, 0.6, 0.2]])
    u, v, z = cam.project(points)
    assert np.allclose(cam.backproject(u, v, z), points)
    # x right → u grows; z up → v shrinks
    assert u[0] > cam.cx and cam.project(np.array([[0.1, 0.4, 0.1]]))[1][0] < v[0]
    half = cam.scaled(0.5)
    assert np.allclose(half.project(points)[0], (u + 0.5) / 2 - 0.5)
    assert Camera.from_dict(cam.to_dict()) == cam


# --- the fast segmenter is the straightforward pipeline -----------------------------------------

def _image(seed: int, width: int, height: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    image = np.full((height, width, 3), (170, 185, 198), np.uint8)
    colours = [(40, 35, 190), (190, 110, 30), (50, 160, 40), (160, 40, 150), (120, 160, 225),
               (30, 30, 140)]
    for _ in range(rng.integers(0, 9)):
        c = tuple(int(v) for v in colours[rng.integers(len(colours))])
        x, y = int(rng.integers(-10, width)), int(rng.integers(-10, height))
        if rng.random() < 0.5:
            cv2.rectangle(image, (x, y), (x + int(rng.integers(1, 60)),
                                         y + int(rng.integers(1, 30))), c, -1)
        else:
            cv2.circle(image, (x, y), int(rng.integers(1, 25)), c, -1)
    noise = rng.normal(0, rng.uniform(0, 25), image.shape)
    return np.clip(image + noise, 0, 255).astype(np.uint8)


def _keys(components):
    return sorted((c.key(), c.mask.tobytes()) for c in components)


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 10**6), kernel=st.sampled_from([1, 3, 5]),
       median=st.sampled_from([1, 3, 5]), width=st.sampled_from([64, 160, 320, 640]))
def test_fast_segmenter_matches_reference(seed, kernel, median, width):
    data = _profile_dict()
    data.update(kernel=kernel, median=median, min_area=3)
    profile = profile_from_dict(data)
    image = _image(seed, width, width * 3 // 4)
    assert _keys(Segmenter(profile)(image)) == _keys(segment_reference(image, profile))


def test_fast_segmenter_matches_reference_on_demo(clip):
    profile = read_profile(PROFILE)
    capture = cv2.VideoCapture(str(clip / "demo1.mp4"))
    ok, image = capture.read()
    capture.release()
    assert ok
    fast = Segmenter(profile)(image)
    assert _keys(fast) == _keys(segment_reference(image, profile))
    assert {c.type for c in fast} == {"cup", "plate", "fork", "spoon", "hand"}


def test_tracker_merges_split_and_keeps_ids():
    from gstl.video.detect import Component

    def comp(x, w=10):
        return Component("fork", x, 10, w, 5, w * 5, np.ones((5, w), bool))

    tracker = Tracker(max_gap=3, width=320)
    first = tracker.update(1, [comp(10, 40)])
    assert [i.id for i in first] == ["fork_1"]
    split = tracker.update(2, [comp(10), comp(40)])  # the hand covers the middle
    assert [i.id for i in split] == ["fork_1"] and split[0].w == 40
    far = tracker.update(3, [comp(250)])  # far away: another fork
    assert [i.id for i in far] == ["fork_2"]


# --- the command line ---------------------------------------------------------------------------

def _run(capsys, *argv):
    code = main(list(argv))
    return code, capsys.readouterr().err


def test_preprocess_writes_frame_table_and_overlay(clip, tmp_path, capsys):
    out, overlay, boxes = tmp_path / "f.csv", tmp_path / "o.mp4", tmp_path / "b.csv"
    code, err = _run(capsys, "-q", "preprocess", str(clip / "demo1.mp4"), "--depth",
                     str(clip / "demo1_depth.npz"), "--profile", str(PROFILE), "-o", str(out),
                     "--plot-overlay", str(overlay), "--save-boxes", str(boxes))
    assert code == 0, err
    table = read_frame_table(out)
    assert table.n_frames == 12 and set(table.types) == {"cup", "plate", "fork", "spoon", "hand"}
    truth = read_frame_table(clip / "demo1_truth.csv")
    assert np.nanmax(np.abs(table.boxes - truth.boxes)) < 0.03
    assert cv2.VideoCapture(str(overlay)).get(cv2.CAP_PROP_FRAME_COUNT) == 12
    # another detector's boxes give nearly the same table
    lifted = tmp_path / "l.csv"
    code, err = _run(capsys, "preprocess", "--boxes", str(boxes), "--depth",
                     str(clip / "demo1_depth.npz"), "--profile", str(PROFILE), "-o", str(lifted))
    assert code == 0, err
    other = read_frame_table(lifted)
    assert other.objects == table.objects
    centre = lambda b: (b[..., ::2] + b[..., 1::2]) / 2  # noqa: E731
    assert np.nanmax(np.abs(centre(other.boxes) - centre(table.boxes))[..., :2]) < 0.03


def test_image_folder_and_png_depth(clip, tmp_path, capsys):
    frames, depth = tmp_path / "rgb", tmp_path / "depth"
    frames.mkdir()
    depth.mkdir()
    capture = cv2.VideoCapture(str(clip / "demo1.mp4"))
    from gstl.video.io import DepthSource

    for k, d in enumerate(DepthSource(clip / "demo1_depth.npz"), 1):
        ok, image = capture.read()
        cv2.imwrite(str(frames / f"{k}.png"), image)
        cv2.imwrite(str(depth / f"{k:03d}.png"), d)
    out = tmp_path / "f.csv"
    code, err = _run(capsys, "preprocess", str(frames), "--depth", str(depth), "--profile",
                     str(PROFILE), "-o", str(out))
    assert code == 0, err
    assert read_frame_table(out).n_frames == 12


def test_several_videos_with_jobs(clip, tmp_path, capsys):
    for name in ("a", "b"):
        shutil.copy(clip / "demo1.mp4", tmp_path / f"{name}.mp4")
        shutil.copy(clip / "demo1_depth.npz", tmp_path / f"{name}_depth.npz")
    out = tmp_path / "out"
    code, err = _run(capsys, "preprocess", str(tmp_path / "a.mp4"), str(tmp_path / "b.mp4"),
                     "--profile", str(PROFILE), "-o", str(out), "--jobs", "2")
    assert code == 0, err
    assert read_frame_table(out / "a.csv") == read_frame_table(out / "b.csv")


def test_without_depth_needs_the_flag(clip, tmp_path, capsys):
    video = tmp_path / "v.mp4"
    shutil.copy(clip / "demo1.mp4", video)
    out = tmp_path / "f.csv"
    code, err = _run(capsys, "preprocess", str(video), "--profile", str(PROFILE), "-o", str(out))
    assert code == 2 and "front/back cannot be computed" in err and not out.exists()
    code, err = _run(capsys, "preprocess", str(video), "--profile", str(PROFILE), "-o", str(out),
                     "--no-depth-2d")
    assert code == 0, err
    table = read_frame_table(out)
    assert np.all(table.boxes[..., 2:4] == 0)  # no y: front/back never hold


def _expect_error(capsys, tmp_path, argv, *words):
    out = tmp_path / "never.csv"
    code, err = _run(capsys, "preprocess", *argv, "-o", str(out))
    assert code == 2, err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    for word in words:
        assert word in err
    assert not out.exists() and not list(tmp_path.glob(".never*"))


def test_bad_inputs(clip, tmp_path, capsys):
    video, depth = str(clip / "demo1.mp4"), str(clip / "demo1_depth.npz")
    prof = ["--profile", str(PROFILE)]
    _expect_error(capsys, tmp_path, [str(tmp_path / "nope.mp4"), "--depth", depth, *prof],
                  "nope.mp4", "no such video")
    junk = tmp_path / "junk.mp4"
    junk.write_text("not a video")
    _expect_error(capsys, tmp_path, [str(junk), "--depth", depth, *prof], "junk.mp4",
                  "cannot read")
    # truncated: an MJPG clip cut short keeps its header's frame count
    avi = tmp_path / "clip.avi"
    writer = cv2.VideoWriter(str(avi), cv2.VideoWriter_fourcc(*"MJPG"), 15, (320, 240))
    capture = cv2.VideoCapture(video)
    for _ in range(12):
        writer.write(capture.read()[1])
    writer.release()
    cut = tmp_path / "cut.avi"
    cut.write_bytes(avi.read_bytes()[: avi.stat().st_size // 2])
    _expect_error(capsys, tmp_path, [str(cut), "--depth", depth, *prof], "cut.avi")
    # depth with other frame count / size
    from gstl.video.io import DepthSource

    stack = np.stack(list(DepthSource(depth)))
    np.savez(tmp_path / "short.npz", depth=stack[:7])
    _expect_error(capsys, tmp_path, [video, "--depth", str(tmp_path / "short.npz"), *prof],
                  "short.npz", "7 frames", "has 12")
    np.savez(tmp_path / "small.npz", depth=stack[:, :180, :240])
    _expect_error(capsys, tmp_path, [video, "--depth", str(tmp_path / "small.npz"), *prof],
                  "small.npz", "240x180")
    # bad profile
    bad = _profile_dict()
    bad["objects"]["cup"]["hsv"][0][1][2] = 300
    (tmp_path / "bad.json").write_text(json.dumps(bad))
    _expect_error(capsys, tmp_path, [video, "--depth", depth, "--profile",
                                     str(tmp_path / "bad.json")],
                  "bad.json", "objects.cup.hsv[0]", "out of range")
    # a frame with no object
    empty = tmp_path / "empty.avi"
    writer = cv2.VideoWriter(str(empty), cv2.VideoWriter_fourcc(*"MJPG"), 15, (320, 240))
    capture = cv2.VideoCapture(video)
    for k in range(12):
        image = capture.read()[1]
        writer.write(np.full_like(image, 128) if k == 4 else image)
    writer.release()
    _expect_error(capsys, tmp_path, [str(empty), "--depth", depth, *prof], "empty.avi",
                  "frame 5", "no object found")


def test_synth_bad_size(tmp_path, capsys):
    code, err = _run(capsys, "synth", "--demo", "1", "--size", "big", "-o", str(tmp_path))
    assert code == 2 and "WIDTHxHEIGHT" in err


def test_webm_writer_keeps_stderr_clean_and_the_video_readable(tmp_path, capfd):
    """OpenCV's FFmpeg backend prints a tag warning for a VP8 writer (this OpenCV: checked
    first, with cv2's own writer); gstl's writer silences it and still writes a video OpenCV
    reads back."""
    from gstl.video.io import VideoWriter

    frame = np.full((48, 64, 3), 90, np.uint8)
    raw = cv2.VideoWriter(str(tmp_path / "raw.webm"), cv2.VideoWriter_fourcc(*"VP80"), 10,
                          (64, 48))
    raw.write(frame)
    raw.release()
    warned = capfd.readouterr().err
    with VideoWriter(tmp_path / "quiet.webm", 10) as writer:
        writer.write(frame)
    assert capfd.readouterr().err == ""
    assert warned == "" or "VP80" in warned  # what there was to silence
    capture = cv2.VideoCapture(str(tmp_path / "quiet.webm"))
    ok, back = capture.read()
    assert ok and back.shape == frame.shape
