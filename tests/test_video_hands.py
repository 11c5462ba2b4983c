"""Hand identities from real renders at a steep camera (issue 12 item 4: each hand instance is
an agent, so a phantom hand is a phantom agent). At pitch 70 the dark floor past the table's far
edge passes the skin ranges in specks of 15-62 pixels; on 0f2badb the tracker took them for
hand_2 ... hand_9 of a one-hand demonstration, and merged nearer ones into hand_1's box. A second
hand made of the first's own pixels (mirrored across the image, with its depth) must stay a
second hand."""

from __future__ import annotations

import csv
import json
from collections import defaultdict
from pathlib import Path

import cv2
import numpy as np
import pytest

from gstl.cli import main
from gstl.frames import read_frame_table
from gstl.resources import data_dir
from gstl.video.io import ColorSource, DepthSource

PROFILE = data_dir() / "table_setting" / "profile.json"
DELTA = 0.01  # the profile's endpoint tolerance
FRAMES = 90  # demo 1 at pitch 70, 320x240: a floor speck far from the hand at frame 82
WIDTH, HEIGHT = 320, 240


@pytest.fixture(scope="module")
def steep(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("pitch70")
    assert main(["-q", "synth", "--demo", "1", "--pitch", "70", "--size", f"{WIDTH}x{HEIGHT}",
                 "--depth-step", "1", "--frames", str(FRAMES), "-o", str(out)]) == 0
    return out


def _truth2d(path: Path) -> dict[int, dict[str, tuple[int, int, int, int]]]:
    out: dict[int, dict[str, tuple[int, int, int, int]]] = defaultdict(dict)
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            out[int(row["frame"])][row["object"]] = tuple(
                int(row[c]) for c in ("u0", "v0", "u1", "v1"))
    return out


def _boxes(path: Path) -> dict[int, dict[str, tuple[int, int, int, int]]]:
    out: dict[int, dict[str, tuple[int, int, int, int]]] = defaultdict(dict)
    with open(path, newline="") as handle:
        for row in csv.DictReader(handle):
            if row["type"] == "hand":
                out[int(row["frame"])][row["object"]] = tuple(
                    int(float(row[c])) for c in ("u0", "v0", "u1", "v1"))
    return out


def _preprocess(video: Path, camera: Path, tmp_path: Path, depth: Path | None = None):
    table, boxes = tmp_path / "frames.csv", tmp_path / "boxes.csv"
    extra = ["--depth", str(depth)] if depth is not None else []
    assert main(["-q", "preprocess", str(video), *extra, "--profile", str(PROFILE),
                 "--camera", str(camera), "-o", str(table), "--save-boxes", str(boxes)]) == 0
    return read_frame_table(table), _boxes(boxes)


def _grown(box: tuple[int, int, int, int], by: int) -> tuple[int, int, int, int]:
    return (box[0] - by, box[1] - by, box[2] + by, box[3] + by)


def _inside(box, outer) -> bool:
    return (box[0] >= outer[0] and box[1] >= outer[1] and box[2] <= outer[2]
            and box[3] <= outer[3])


# the opening, closing and median (3 px each) move a mask's edge by at most a pixel or two
EDGE = 2


def test_one_hand_stays_one_hand_at_a_steep_camera(steep, tmp_path):
    table, boxes = _preprocess(steep / "demo1.mp4", steep / "camera.json", tmp_path)
    hands = {o for o, t in zip(table.objects, table.types, strict=True) if t == "hand"}
    assert hands == {"hand_1"}
    assert len(boxes) == FRAMES
    truth = _truth2d(steep / "demo1_truth2d.csv")
    for frame, found in boxes.items():
        # no floor speck merged into the hand: its box is the hand's own
        assert _inside(found["hand_1"], _grown(truth[frame]["hand_1"], EDGE)), frame
    hand = table.boxes[:, table.objects.index("hand_1"), 4]
    assert np.nanmin(hand) > -DELTA


def _mirror_hand(steep: Path, out: Path) -> tuple[Path, Path, dict]:
    """The render with its hand's pixels (colour and depth) copied to the mirror image across
    the vertical centre line: with the camera's principal point on that line and no roll, the
    mirrored pixels are the same hand at -x. Lossless PNG frames and a plain depth stack."""
    colour = out / "two_hands"
    colour.mkdir()
    truth = _truth2d(steep / "demo1_truth2d.csv")
    profile = json.loads(PROFILE.read_text())
    (lo, hi), = profile["objects"]["hand"]["hsv"]
    depths = []
    mirrored: dict[int, tuple[int, int, int, int]] = {}
    pairs = zip(ColorSource(steep / "demo1.mp4"), DepthSource(steep / "demo1_depth.npz"),
                strict=True)
    for k, (image, depth) in enumerate(pairs, 1):
        u0, v0, u1, v1 = truth[k]["hand_1"]
        skin = cv2.inRange(cv2.cvtColor(image, cv2.COLOR_BGR2HSV), np.array(lo, np.uint8),
                           np.array(hi, np.uint8)) > 0
        own = np.zeros_like(skin)
        own[v0:v1, u0:u1] = skin[v0:v1, u0:u1]  # the hand, not floor specks elsewhere
        flipped = own[:, ::-1]
        image, depth = image.copy(), depth.copy()
        image[flipped] = image[:, ::-1][flipped]
        depth[flipped] = depth[:, ::-1][flipped]
        cv2.imwrite(str(colour / f"{k:04d}.png"), image)
        depths.append(depth)
        mirrored[k] = (WIDTH - u1, v0, WIDTH - u0, v1)
    np.savez(out / "two_hands_depth.npz", depth=np.stack(depths))
    return colour, out / "two_hands_depth.npz", mirrored


def test_two_hands_stay_two_hands(steep, tmp_path):
    colour, depth, mirrored = _mirror_hand(steep, tmp_path)
    table, boxes = _preprocess(colour, steep / "camera.json", tmp_path, depth)
    hands = {o for o, t in zip(table.objects, table.types, strict=True) if t == "hand"}
    assert hands == {"hand_1", "hand_2"}
    truth = _truth2d(steep / "demo1_truth2d.csv")
    apart = 0
    for frame in range(1, FRAMES + 1):
        a, b = truth[frame]["hand_1"], mirrored[frame]
        if a[0] > b[2] or b[0] > a[2]:  # not touching: two blobs
            apart += 1
            found = sorted(boxes[frame].values())
            assert len(found) == 2, frame
            expected = sorted((a, b))
            assert all(_inside(f, _grown(t, EDGE))
                       for f, t in zip(found, expected, strict=True)), frame
    assert apart > FRAMES / 2
