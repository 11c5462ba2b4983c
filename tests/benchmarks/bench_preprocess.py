"""Benchmark of ``gstl preprocess`` on a 640x480 demo with five colour profiles.

Measures, in one run, frames per second of: a bare loop that only decodes and converts to HSV;
the straightforward pipeline (for each colour: threshold, opening, closing, median filter,
connected components) at full resolution and at the profile's detection resolution; the fast
segmenter alone; and the whole of ``preprocess`` (decoding, segmenter, tracking, depth lifting)
with the default ``surface`` lifting and with the original ``nearest`` lifting (the cost of
lifting through occlusion: their ratio, also in CPU time, which a loaded machine disturbs less).
Each repeat measures all of them one after the other, so the ratios (taken within a repeat) see
the same machine load; the medians over repeats are printed. Checks that the fast segmenter's
detections are identical to the straightforward pipeline's at the same resolution, and times
``--jobs 2`` against ``--jobs 1`` on two videos (with their CPU time: on a loaded machine the
wall-clock speed-up is bounded by the free cores, the CPU time shows what parallelism costs).

OpenCV runs single-threaded here (``--cv-threads``), as in ``preprocess`` workers, so that every
pipeline is measured per core; ``preprocess`` still decodes in a background thread.

Run: ``python tests/benchmarks/bench_preprocess.py [--repeat 3] [--reference-frames 120]``
"""

from __future__ import annotations

import argparse
import dataclasses
import resource
import shutil
import statistics
import tempfile
import time
from itertools import islice
from pathlib import Path

import cv2

from gstl.cli import main
from gstl.resources import data_dir
from gstl.video.detect import Segmenter, segment_reference
from gstl.video.io import ColorSource
from gstl.video.preprocess import preprocess_video
from gstl.video.profile import read_profile

DIR = data_dir() / "table_setting"


def fps(fn, n: int) -> float:
    start = time.perf_counter()
    fn()
    return n / (time.perf_counter() - start)


def cpu_self() -> float:
    usage = resource.getrusage(resource.RUSAGE_SELF)
    return usage.ru_utime + usage.ru_stime


def cpu_children() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def main_bench() -> None:
    parser = argparse.ArgumentParser()
    parser.add_argument("--repeat", type=int, default=3, help="repeats (medians are printed)")
    parser.add_argument("--reference-frames", type=int, default=120,
                        help="frames for the (slow) straightforward pipeline")
    parser.add_argument("--cv-threads", type=int, default=1, help="cv2.setNumThreads")
    args = parser.parse_args()
    cv2.setNumThreads(args.cv_threads)
    video, depth = DIR / "demo1.mp4", DIR / "demo1_depth.npz"
    profile = read_profile(DIR / "profile.json")
    full = dataclasses.replace(profile, detect_width=10**6)
    n_all = len(ColorSource(video))
    n_ref = min(args.reference_frames, n_all)
    print(f"video {video.name}: 640x480, {n_all} frames, {len(profile.objects)} colours, "
          f"detection width {profile.detect_width}; straightforward pipeline on {n_ref} frames; "
          f"cv2 threads {args.cv_threads}; {args.repeat} repeats")

    def bare():
        for image in ColorSource(video):
            cv2.cvtColor(image, cv2.COLOR_BGR2HSV)

    def reference(p):
        def run():
            for image in islice(ColorSource(video), n_ref):
                segment_reference(image, p)
        return run

    segment = Segmenter(profile)

    def fast():
        for image in ColorSource(video):
            segment(image)

    cpu_used: dict[str, list[float]] = {"surface": [], "nearest": []}

    def whole(lift: str = "surface"):
        def run():
            start = time.process_time()
            preprocess_video(video, depth, profile, lift=lift)
            cpu_used[lift].append(time.process_time() - start)
        return run

    measures = {
        "bare decode+HSV": (bare, n_all),
        "straightforward (full res)": (reference(full), n_ref),
        "straightforward (detect res)": (reference(profile), n_ref),
        "fast segmenter (decode incl.)": (fast, n_all),
        "preprocess (all, with depth)": (whole(), n_all),
        "preprocess --lift nearest": (whole("nearest"), n_all),
    }
    runs: dict[str, list[float]] = {name: [] for name in measures}
    ratios: dict[str, list[float]] = {"full": [], "same": [], "bare": [], "nearest": []}
    for _ in range(args.repeat):
        got = {name: fps(fn, n) for name, (fn, n) in measures.items()}
        for name, value in got.items():
            runs[name].append(value)
        pre = got["preprocess (all, with depth)"]
        ratios["full"].append(pre / got["straightforward (full res)"])
        ratios["same"].append(pre / got["straightforward (detect res)"])
        ratios["bare"].append(pre / got["bare decode+HSV"])
        ratios["nearest"].append(pre / got["preprocess --lift nearest"])
    for name, values in runs.items():
        print(f"  {name:32s} {statistics.median(values):8.1f} fps  "
              f"({', '.join(f'{v:.0f}' for v in values)})")

    def ratio(key: str) -> str:
        values = ratios[key]
        return f"{statistics.median(values):.2f} ({', '.join(f'{v:.2f}' for v in values)})"

    print(f"preprocess / straightforward full res : {ratio('full')}x  (goal ≥ 4)")
    print(f"preprocess / straightforward same res : {ratio('same')}x")
    print(f"preprocess / bare loop                : {ratio('bare')}  (goal ≥ 0.25)")
    print(f"surface / nearest lifting (fps)       : {ratio('nearest')}  (goal close to 1)")
    cpu_ratio = [n / s for s, n in zip(cpu_used["surface"], cpu_used["nearest"], strict=True)]
    print(f"surface / nearest lifting (CPU time)  : {statistics.median(cpu_ratio):.2f} "
          f"({', '.join(f'{v:.2f}' for v in cpu_ratio)})")
    same, checked = True, 0
    for image in ColorSource(video):
        fast_keys = sorted((c.key(), c.mask.tobytes()) for c in segment(image))
        ref_keys = sorted((c.key(), c.mask.tobytes())
                          for c in segment_reference(image, profile))
        same &= fast_keys == ref_keys
        checked += 1
    print(f"identical detections (fast vs straightforward, {checked} frames): {same}")

    with tempfile.TemporaryDirectory() as tmp:
        t = Path(tmp)
        for name in ("a", "b"):
            shutil.copy(video, t / f"{name}.mp4")
            shutil.copy(depth, t / f"{name}_depth.npz")
        times: dict[int, list[float]] = {1: [], 2: []}
        cpu: dict[int, list[float]] = {1: [], 2: []}
        speedups = []
        for _ in range(args.repeat):
            for jobs in (1, 2):
                start, c0 = time.perf_counter(), cpu_self() + cpu_children()
                code = main(["-q", "preprocess", str(t / "a.mp4"), str(t / "b.mp4"),
                             "--profile", str(DIR / "profile.json"), "-o",
                             str(t / f"out{jobs}"), "--jobs", str(jobs)])
                assert code == 0
                times[jobs].append(time.perf_counter() - start)
                cpu[jobs].append(cpu_self() + cpu_children() - c0)
            speedups.append(times[1][-1] / times[2][-1])
        same_out = all((t / "out1" / f).read_bytes() == (t / "out2" / f).read_bytes()
                       for f in ("a.csv", "b.csv"))
        med = {j: statistics.median(v) for j, v in times.items()}
        print(f"two videos: --jobs 1 {med[1]:.2f} s (CPU {statistics.median(cpu[1]):.2f} s), "
              f"--jobs 2 {med[2]:.2f} s (CPU {statistics.median(cpu[2]):.2f} s), speed-up "
              f"{statistics.median(speedups):.2f}x ({', '.join(f'{s:.2f}' for s in speedups)}) "
              f"(goal close to 2); identical tables: {same_out}")


if __name__ == "__main__":
    main_bench()
