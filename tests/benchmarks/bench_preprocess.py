"""Benchmark of ``gstl preprocess`` on a 640x480 demo with five colour profiles.

Measures, in one run, frames per second of: a bare loop that only decodes and converts to HSV;
the straightforward pipeline (for each colour: threshold, opening, closing, median filter,
connected components) at full resolution and at the profile's detection resolution; the fast
segmenter alone; and the whole of ``preprocess`` (segmenter, tracking, depth lifting). Checks that
the fast segmenter's detections are identical to the straightforward pipeline's at the same
resolution, and times ``--jobs 2`` against ``--jobs 1`` on two videos.

Run: ``python tests/benchmarks/bench_preprocess.py [--frames N]``
"""

from __future__ import annotations

import argparse
import dataclasses
import shutil
import tempfile
import time
from pathlib import Path

import cv2

from gstl.cli import main
from gstl.resources import data_dir
from gstl.video.detect import Segmenter, segment_reference
from gstl.video.io import ColorSource
from gstl.video.preprocess import preprocess_video
from gstl.video.profile import read_profile

DIR = data_dir() / "table_setting"


def frames_of(video: Path, n: int) -> list:
    out = []
    for image in ColorSource(video):
        out.append(image)
        if len(out) == n:
            break
    return out


def fps(fn, n: int) -> float:
    start = time.perf_counter()
    fn()
    return n / (time.perf_counter() - start)


def main_bench() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--frames", type=int, default=0, help="limit frames (0 = all)")
    args = parser.parse_args()
    video, depth = DIR / "demo1.mp4", DIR / "demo1_depth.npz"
    profile = read_profile(DIR / "profile.json")
    full = dataclasses.replace(profile, detect_width=10**6)
    n = len(ColorSource(video)) if not args.frames else args.frames
    images = frames_of(video, n)
    n = len(images)
    print(f"video {video.name}: {images[0].shape[1]}x{images[0].shape[0]}, {n} frames, "
          f"{len(profile.objects)} colours, detection width {profile.detect_width}")

    def bare():
        for image in ColorSource(video):
            cv2.cvtColor(image, cv2.COLOR_BGR2HSV)

    def reference(p):
        def run():
            for image in ColorSource(video):
                segment_reference(image, p)
        return run

    segment = Segmenter(profile)

    def fast():
        for image in ColorSource(video):
            segment(image)

    def whole():
        preprocess_video(video, depth, profile)

    n_all = len(ColorSource(video))
    results = {
        "bare decode+HSV": fps(bare, n_all),
        "straightforward (full res)": fps(reference(full), n_all),
        "straightforward (detect res)": fps(reference(profile), n_all),
        "fast segmenter (decode incl.)": fps(fast, n_all),
        "preprocess (all, with depth)": fps(whole, n_all),
    }
    for name, value in results.items():
        print(f"  {name:32s} {value:8.1f} fps")
    pre = results["preprocess (all, with depth)"]
    base = results["straightforward (full res)"]
    print(f"preprocess / straightforward full res : {pre / base:.2f}x  (goal ≥ 4)")
    print(f"preprocess / straightforward same res : "
          f"{pre / results['straightforward (detect res)']:.2f}x")
    print(f"preprocess / bare loop                : {pre / results['bare decode+HSV']:.2f}"
          "  (goal ≥ 0.25)")
    same = all(sorted((c.key(), c.mask.tobytes()) for c in segment(im))
               == sorted((c.key(), c.mask.tobytes()) for c in segment_reference(im, profile))
               for im in images)
    print(f"identical detections (fast vs straightforward, {n} frames): {same}")

    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        for name in ("a", "b"):
            shutil.copy(video, t / f"{name}.mp4")
            shutil.copy(depth, t / f"{name}_depth.npz")
        times = {}
        for jobs in (1, 2):
            start = time.perf_counter()
            code = main(["-q", "preprocess", str(t / "a.mp4"), str(t / "b.mp4"), "--profile",
                         str(DIR / "profile.json"), "-o", str(t / f"out{jobs}"),
                         "--jobs", str(jobs)])
            assert code == 0
            times[jobs] = time.perf_counter() - start
        print(f"two videos: --jobs 1 {times[1]:.2f} s, --jobs 2 {times[2]:.2f} s, "
              f"speed-up {times[1] / times[2]:.2f}x (goal close to 2)")


if __name__ == "__main__":
    main_bench()
