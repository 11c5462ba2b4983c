"""Perception under occlusion: a hand carrying the spoon passes between the camera and a cup that
nothing moves. The cup's box must stay where the ground truth has it (and ``cup_back_plate``
hold), its visible fraction must say how much of it was seen, and the original ``nearest``
lifting must fail on the same clip. Also the surface rule against a reference, the ``visible``
column of frame tables, and the bound on holding a hidden box."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import cv2
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gstl.cli import main
from gstl.errors import GstlError
from gstl.frames import from_rows, read_frame_table, write_frame_table
from gstl.resources import data_dir
from gstl.space.directions import directions_of, relation3
from gstl.video.demos import occlusion_script
from gstl.video.lift import surface_range
from gstl.video.score import read_truth2d
from gstl.video.synth import default_camera

PROFILE = data_dir() / "table_setting" / "profile.json"
DELTA = 0.01
STILL = ("cup_1", "plate_1")  # nothing moves them
TOLERANCE = 0.02  # metres, per axis, for the centre of a still object's box
FRAMES = 44  # the carry past the cup ends before this at every pitch tested


def _render(out: Path, *extra: str, size: str = "320x240", step: int = 1) -> Path:
    assert main(["-q", "synth", "--size", size, "--depth-step", str(step), "--frames",
                 str(FRAMES), "-o", str(out), *extra]) == 0
    return out


def _preprocess(clip: Path, profile: Path, out: Path, *extra: str, name: str = "occlusion"):
    assert main(["-q", "preprocess", str(clip / f"{name}.mp4"), "--profile", str(profile),
                 "-o", str(out), *extra]) == 0
    return read_frame_table(out)


def _centre_errors(table, truth, obj: str) -> np.ndarray:
    """Per frame of the truth, the largest centre error over the axes (inf where missing)."""
    k, j = table.objects.index(obj), truth.objects.index(obj)
    out = np.full(truth.n_frames, np.inf)
    for t in range(truth.n_frames):
        i = truth.first_frame + t - table.first_frame
        if 0 <= i < table.n_frames and table.present[i, k]:
            a, b = table.boxes[i, k], truth.boxes[t, j]
            out[t] = np.max(np.abs((a[::2] + a[1::2]) / 2 - (b[::2] + b[1::2]) / 2))
    return out


def _cup_back_plate(table) -> np.ndarray:
    """Per frame: does the paper's ``cup_back_plate`` hold (cup within reach, behind only)?"""
    c, p = table.objects.index("cup_1"), table.objects.index("plate_1")
    return np.array([table.present[t, c] and table.present[t, p] and set(directions_of(
        relation3(table.boxes[t, c], table.boxes[t, p], DELTA))) == {"back"}
        for t in range(table.n_frames)])


def _hidden_frames(clip: Path, obj: str, below: float, name: str = "occlusion") -> list[int]:
    """Frames where the truth shows less than ``below`` of what ``obj`` shows unoccluded."""
    truth2d = read_truth2d(clip / f"{name}_truth2d.csv")
    seen = {f: v[4] for (f, o), v in truth2d.items() if o == obj}
    whole = max(seen.values())
    return sorted(f for f, v in seen.items() if v < below * whole)


@pytest.fixture(scope="module")
def clip(tmp_path_factory) -> Path:
    return _render(tmp_path_factory.mktemp("occlusion"), "--demo", "occlusion")


@pytest.fixture(scope="module")
def full(tmp_path_factory) -> Path:
    """The book hides the cup wholly for a few frames."""
    return _render(tmp_path_factory.mktemp("occlusion_full"), "--demo", "occlusion-full")


@pytest.mark.parametrize("name", ["occlusion", "occlusion_full"])
def test_still_objects_keep_their_boxes_through_the_occlusion(clip, full, tmp_path, name):
    folder = clip if name == "occlusion" else full
    truth = read_frame_table(folder / f"{name}_truth.csv")
    hidden = _hidden_frames(folder, "cup_1", 0.5, name)
    assert hidden, "the hand must hide most of the cup in some frames"
    assert _cup_back_plate(truth).all()
    table = _preprocess(folder, PROFILE, tmp_path / "surface.csv", name=name)
    for obj in STILL:
        errors = _centre_errors(table, truth, obj)
        assert np.all(errors < TOLERANCE), (obj, np.flatnonzero(errors >= TOLERANCE) + 1)
    assert _cup_back_plate(table).all()
    # the original lifting, on the same clip, moves the cup or the plate, or loses the cup
    old = _preprocess(folder, PROFILE, tmp_path / "nearest.csv", "--lift", "nearest", name=name)
    assert old.visible is None
    assert max(np.max(_centre_errors(old, truth, obj)) for obj in STILL) >= 2 * TOLERANCE
    assert not _cup_back_plate(old).all()


def test_visible_fraction_follows_the_occlusion(clip, tmp_path):
    table = _preprocess(clip, PROFILE, tmp_path / "surface.csv")
    k = table.objects.index("cup_1")
    visible = {table.first_frame + t: v for t, v in enumerate(table.visible[:, k])}
    hidden = set(_hidden_frames(clip, "cup_1", 0.8))
    whole = set(range(1, FRAMES + 1)) - set(_hidden_frames(clip, "cup_1", 0.97))
    assert hidden and whole
    assert all(visible[f] < 0.9 for f in hidden), {f: visible[f] for f in hidden}
    assert all(visible[f] >= 0.9 for f in whole), {f: visible[f] for f in whole}
    mostly = _hidden_frames(clip, "cup_1", 0.15)
    assert all(visible[f] < 0.3 for f in mostly)
    with open(tmp_path / "surface.csv", newline="") as handle:
        header = next(csv.reader(handle))
    assert header[-1] == "visible"


@pytest.mark.parametrize("hold", [0, 2, 10])
def test_hold_is_bounded(full, tmp_path, hold):
    """A wholly hidden cup keeps its last box, flagged visible = 0, for at most --hold frames;
    then it is lost until it is seen again."""
    name = "occlusion_full"
    gone = _hidden_frames(full, "cup_1", 0.01, name)
    assert len(gone) >= 3, "the book hides the cup wholly for some frames"
    table = _preprocess(full, PROFILE, tmp_path / "t.csv", "--hold", str(hold), name=name)
    k = table.objects.index("cup_1")
    present = {table.first_frame + t for t in np.flatnonzero(table.present[:, k])}
    held = [f for f in gone if f in present]
    assert held == gone[:hold]
    assert all(table.visible[f - table.first_frame, k] == 0 for f in held)
    assert set(range(1, FRAMES + 1)) - set(gone) <= present


@pytest.mark.parametrize("pitch, noise, carried, palette, size, step", [
    (30.0, 1.0, "spoon", False, "320x240", 1), (60.0, 2.0, "spoon", False, "320x240", 1),
    (40.0, 0.5, "spoon", True, "320x240", 1), (25.0, 4.0, "book", False, "320x240", 1),
    (65.0, 2.0, "book", True, "320x240", 1), (45.0, 1.5, "book", False, "256x192", 1),
    (50.0, 1.0, "spoon", False, "480x360", 2)])
def test_other_cameras_noise_and_colours(tmp_path, pitch, noise, carried, palette, size, step):
    """Another camera elevation, sensor noise, palette (with its own profile) and resolution
    (depth at half the colour size too): the rule is not tuned to the bundled view. (From about
    75° the camera sees little but the cup's top, a limit of lifting any view, occluded or
    not.)"""
    profile = PROFILE
    name = "occlusion" if carried == "spoon" else "occlusion_full"
    extra = ["--pitch", str(pitch), "--noise", str(noise)]
    if palette:
        colors = {"cup": (40, 190, 210), "plate": (180, 170, 40), "spoon": (60, 180, 60)}
        width, height = (int(v) for v in size.split("x"))
        script = occlusion_script(default_camera(width, height, pitch), colors, carried)
        (tmp_path / "script.json").write_text(json.dumps(script.to_dict()))
        extra += ["--script", str(tmp_path / "script.json")]
        data = json.loads(PROFILE.read_text())
        data["camera"] = json.loads((PROFILE.parent / "camera.json").read_text())
        data["objects"] = {t: {"hsv": [_hsv_range(c)]} for t, c in colors.items()}
        data["objects"]["hand"] = json.loads(PROFILE.read_text())["objects"]["hand"]
        profile = tmp_path / "profile.json"
        profile.write_text(json.dumps(data))
    else:
        extra += ["--demo", "occlusion" if carried == "spoon" else "occlusion-full"]
    clip = _render(tmp_path / "clip", *extra, size=size, step=step)
    assert _hidden_frames(clip, "cup_1", 0.5, name), "the hand must hide most of the cup"
    truth = read_frame_table(clip / f"{name}_truth.csv")
    table = _preprocess(clip, profile, tmp_path / "surface.csv", "--camera",
                        str(clip / "camera.json"), name=name)
    for obj in STILL:
        errors = _centre_errors(table, truth, obj)
        assert np.all(errors < TOLERANCE), (obj, np.flatnonzero(errors >= TOLERANCE) + 1)
    assert _cup_back_plate(table).all()


def _hsv_range(bgr: tuple[int, int, int]) -> list[list[int]]:
    h, s, v = (int(c) for c in cv2.cvtColor(np.uint8([[bgr]]), cv2.COLOR_BGR2HSV)[0, 0])
    return [[max(h - 8, 0), int(s * 0.6), int(v * 0.35)], [min(h + 8, 179), 255, 255]]


# --- the surface rule against a reference -------------------------------------------------------

def _reference_range(depths: list[float], gap: float) -> tuple[float, float]:
    """Sorted depths split where neighbours are more than ``gap`` apart; the largest part,
    the farther one on a tie."""
    parts: list[list[float]] = []
    for z in sorted(depths):
        if parts and z - parts[-1][-1] <= gap:
            parts[-1].append(z)
        else:
            parts.append([z])
    best = max(range(len(parts)), key=lambda i: (len(parts[i]), i))
    return parts[best][0], parts[best][-1]


@settings(max_examples=60, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n_parts=st.integers(1, 3),
       width=st.integers(2, 30), height=st.integers(1, 20))
def test_surface_range_is_the_reference(seed, n_parts, width, height):
    rng = np.random.default_rng(seed)
    jump = 0.012
    centres = rng.uniform(0.4, 3.0, n_parts)
    which = rng.integers(0, n_parts, (height, width))
    d = (centres[which] + rng.normal(0, 0.004, (height, width))).astype(np.float32)
    valid = rng.random((height, width)) < 0.9
    if valid.sum() < 2:
        return
    low, high, gap = surface_range(d, valid, jump)
    assert gap >= jump
    assert (low, high) == pytest.approx(_reference_range(list(d[valid]), gap), abs=0)


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 2**32 - 1), n_near=st.integers(1, 15),
       distance=st.floats(0.05, 0.6), noise=st.floats(0.0005, 0.004))
def test_occluder_pixels_do_not_change_the_surface(seed, n_near, distance, noise):
    """Fewer occluder pixels than surface pixels, nearer by more than the gap: same range."""
    rng = np.random.default_rng(seed)
    h, w = 12, 10
    slope = rng.uniform(-0.002, 0.002)
    d = (1.0 + slope * np.arange(h)[:, None] + rng.normal(0, noise, (h, w))).astype(np.float32)
    valid = np.ones((h, w), bool)
    before = surface_range(d, valid, 0.012)
    hidden = d.copy()
    spots = rng.choice(h * w, n_near, replace=False)
    hidden.flat[spots] = np.float32(before[0] - before[2] - distance)
    low, high, _ = surface_range(hidden, valid, 0.012)
    kept = np.delete(d.ravel(), spots)
    assert (low, high) == (float(kept.min()), float(kept.max()))


def test_the_prior_picks_the_object_behind_a_larger_occluder():
    """More occluder pixels than object pixels: the largest part is the occluder's, but the
    depth of the object's last confident view picks the object."""
    d = np.full((10, 10), 0.62, np.float32)
    d[:, 7:] = np.linspace(1.00, 1.02, 10, dtype=np.float32)[:, None]
    valid = np.ones(d.shape, bool)
    assert surface_range(d, valid, 0.012)[:2] == pytest.approx((0.62, 0.62))
    low, high, _ = surface_range(d, valid, 0.012, prior=(0.99, 1.03))
    assert (low, high) == pytest.approx((1.0, 1.02))
    assert surface_range(d, valid, 0.012, prior=(2.0, 2.1))[:2] == pytest.approx((0.62, 0.62))


# --- the frame table's visible column -----------------------------------------------------------

def test_visible_column_round_trip_and_old_tables(tmp_path):
    rows = [(1, "cup_1", "cup", 0, 0.1, 0, 0.1, 0, 0.1, 1.0),
            (2, "cup_1", "cup", 0, 0.1, 0, 0.1, 0, 0.1, 0.25)]
    table = from_rows(rows)
    write_frame_table(table, tmp_path / "t.csv")
    again = read_frame_table(tmp_path / "t.csv")
    assert again == table and list(again.visible[:, 0]) == [1.0, 0.25]
    old = from_rows([r[:9] for r in rows])
    assert old.visible is None and list(old.visibility[:, 0]) == [1.0, 1.0]
    assert old != table  # the fractions are part of the table
    write_frame_table(old, tmp_path / "old.csv")
    assert "visible" not in (tmp_path / "old.csv").read_text().splitlines()[0]
    assert read_frame_table(tmp_path / "old.csv") == old
    assert table.slice(1, 2).visible.tolist() == [[0.25]]


@pytest.mark.parametrize("cell, words", [("1.5", "expected a fraction in [0, 1]"),
                                          ("nan", "expected a fraction in [0, 1]"),
                                          ("half", "not a number")])
def test_bad_visible_names_the_line(tmp_path, capsys, cell, words):
    path = tmp_path / "t.csv"
    path.write_text("frame,object,type,x0,x1,y0,y1,z0,z1,visible\n"
                    "1,cup_1,cup,0,0.1,0,0.1,0,0.1,1\n"
                    f"2,cup_1,cup,0,0.1,0,0.1,0,0.1,{cell}\n")
    with pytest.raises(GstlError) as error:
        read_frame_table(path)
    assert error.value.line == 3 and words in str(error.value)


def test_visible_on_some_rows_only_is_refused():
    rows = [(1, "cup_1", "cup", 0, 0.1, 0, 0.1, 0, 0.1),
            (2, "cup_1", "cup", 0, 0.1, 0, 0.1, 0, 0.1, 0.5)]
    with pytest.raises(GstlError, match="no visible fraction"):
        from_rows(rows)
    with pytest.raises(GstlError, match="no visible fraction"):
        from_rows(rows[::-1])


# --- bad options --------------------------------------------------------------------------------

@pytest.mark.parametrize("args, words", [
    (["preprocess", "x.mp4", "--profile", str(PROFILE), "-o", "o.csv", "--hold", "-1"],
     "--hold -1"),
    (["synth", "--demo", "occlusion", "--pitch", "95", "-o", "out"], "--pitch 95"),
    (["synth", "--demo", "occlusion", "--noise", "-1", "-o", "out"], "--noise -1"),
    # a pitch in range that puts the camera below the carry: was a ValueError traceback
    (["synth", "--demo", "occlusion", "--pitch", "10", "-o", "out"], "larger --pitch"),
    (["synth", "--demo", "occlusion-full", "--pitch", "5", "-o", "out"], "larger --pitch"),
])
def test_bad_options_are_one_line(tmp_path, capsys, monkeypatch, args, words):
    monkeypatch.chdir(tmp_path)
    assert main(args) == 2
    err = capsys.readouterr().err
    assert words in err and "Traceback" not in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "o.csv").exists() and not (tmp_path / "out").exists()


# --- the camera a video was taken with ----------------------------------------------------------

def test_a_profile_camera_that_is_not_the_videos_own_is_refused(tmp_path, capsys):
    """The bundled profile names the bundled camera; a render from another pitch records its
    own camera in its sidecar. Lifting with the profile's camera put every box 10-17 cm off,
    silently; now it is one line naming both and nothing is written, and --camera decides."""
    assert main(["-q", "synth", "--demo", "occlusion", "--size", "160x120", "--frames", "3",
                 "--pitch", "30", "-o", str(tmp_path / "p30")]) == 0
    video, out = tmp_path / "p30" / "occlusion.mp4", tmp_path / "frames.csv"
    capsys.readouterr()
    assert main(["preprocess", str(video), "--profile", str(PROFILE), "-o", str(out)]) == 2
    err = capsys.readouterr().err
    assert "occlusion.json" in err and "--camera" in err and len(err.strip().splitlines()) == 1
    assert not out.exists()
    assert main(["-q", "preprocess", str(video), "--profile", str(PROFILE), "--camera",
                 str(tmp_path / "p30" / "camera.json"), "-o", str(out)]) == 0
    assert out.exists()


def test_the_profile_camera_at_another_resolution_is_the_same_camera(tmp_path):
    """The bundled pose rendered smaller: the sidecar's intrinsics are the profile's scaled."""
    assert main(["-q", "synth", "--demo", "occlusion", "--size", "160x120", "--frames", "3",
                 "-o", str(tmp_path / "d")]) == 0
    out = tmp_path / "frames.csv"
    assert main(["-q", "preprocess", str(tmp_path / "d" / "occlusion.mp4"), "--profile",
                 str(PROFILE), "-o", str(out)]) == 0
    assert out.exists()
