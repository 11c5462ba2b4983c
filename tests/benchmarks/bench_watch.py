"""Benchmark (monitoring part of ``gstl watch``): the online monitor against re-running the
offline monitor on every prefix, run by hand: ``python tests/benchmarks/bench_watch.py``.

Formulas: the paper's three mined actions (Section 6.1, with their mined windows) over its terms
s1…s3*, a1′…a4′ (gstl.mining.paper). Signal: bench_monitor's mean-reverting random walk of 10
boxes, so scene statistics do not drift with length. It prints

* online vs offline-on-every-prefix on the same first frames, both giving each frame's newly
  decided verdicts, as a time ratio (and checks the verdicts agree);
* online frames/s at 1k, 10k and 100k frames, fed one frame per update — as a one-frame table
  without verdict objects (``advance``, what ``gstl watch`` does) and as a mapping object →
  (type, box) with verdicts (``update``) — and in blocks (a frame table chunk per update).
  Goals: ≥ 10,000 frames/s one frame at a time; flat cost per frame from 1k to 100k;
* the same formulas over a real recording (the bundled demo1's ground-truth table, looped to
  the length): objects at rest most of the time, which the incremental spatial terms exploit.
Times are process times, each the best of a few runs (one run at 100k).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402

import gstl  # noqa: E402
from gstl.frames import FrameTable, read_frame_table  # noqa: E402
from gstl.mining.paper import TERMS  # noqa: E402
from gstl.monitor import Monitor  # noqa: E402
from gstl.monitor_online import OnlineMonitor  # noqa: E402
from gstl.ontology import read_ontology  # noqa: E402
from gstl.resources import data_dir  # noqa: E402
from gstl.space.graph import build_signal  # noqa: E402
from tests.benchmarks.bench_monitor import random_walk  # noqa: E402

ACTIONS = {
    "a1": "[]_[1,117] s1 U^o_[75,117] []_[75,183] a1p U^o_[126,183] []_[126,669] s1star",
    "a4": "[]_[118,339] s4 U^o_[274,339] []_[274,386] a4p U^o_[340,386] []_[340,669] s2star",
    "a3": "[]_[1,494] s3 U^o_[458,494] []_[458,584] a3p U^o_[535,584] []_[535,669] s3star",
}
FORMULAS = {name: gstl.parse(text) for name, text in ACTIONS.items()}


def online_run(table, ontology, block: int | str, keep: bool = False) -> tuple[float, list]:
    """Seconds to feed ``table``; the verdicts too with ``keep`` (else they are only counted:
    a list of millions of verdicts would make the garbage collector's passes, not the monitor,
    grow with the length). Frames are sliced or converted inside the timed loop."""
    monitor = OnlineMonitor(ontology, FORMULAS, terms=TERMS)
    verdicts: list = []
    count = 0
    t0 = time.process_time()
    if block == "advance":
        for t in range(table.n_frames):
            monitor.advance(table.slice(t, t + 1))
    elif block:
        for start in range(0, table.n_frames, block):
            got = monitor.update(table.slice(start, start + block))
            count += len(got)
            if keep:
                verdicts += got
    else:
        present = table.present  # a property over the whole table: read it once
        objects = list(enumerate(zip(table.objects, table.types, strict=True)))
        for t in range(table.n_frames):
            frame = {obj: (typ, table.boxes[t, k].tolist())
                     for k, (obj, typ) in objects if present[t, k]}
            got = monitor.update(frame)
            count += len(got)
            if keep:
                verdicts += got
    return time.process_time() - t0, verdicts


def offline_every_prefix(table, ontology, horizons: dict[str, int]) -> tuple[float, list]:
    """Each frame: rebuild the prefix's signal, monitor it, read the newly decided times."""
    out = []
    t0 = time.process_time()
    for n in range(1, table.n_frames + 1):
        monitor = Monitor(build_signal(table.slice(0, n), ontology), TERMS)
        for name, formula in FORMULAS.items():
            t = n - 1 - horizons[name]
            if t >= 0:
                out.append((name, t, bool(monitor.holds(formula)[t])))
    return time.process_time() - t0, out


def best(runs: int, fn, *args):  # noqa: ANN001, ANN201
    results = [fn(*args) for _ in range(runs)]
    return min(results, key=lambda r: r[0])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--prefix-frames", type=int, default=1000,
                        help="frames for the online vs offline-on-every-prefix ratio")
    parser.add_argument("--block", type=int, default=256, help="frames per block update")
    parser.add_argument("--max-frames", type=int, default=100_000)
    args = parser.parse_args()
    ontology = read_ontology(data_dir() / "ontology.txt")
    full = random_walk(args.max_frames)
    horizons = OnlineMonitor(ontology, FORMULAS, terms=TERMS).horizons
    print(f"formulas: the paper's a1, a4, a3 (horizons {horizons} frames), 10 boxes")

    part = full.slice(0, args.prefix_frames)
    off_s, off = offline_every_prefix(part, ontology, horizons)
    on_s, on = best(3, online_run, part, ontology, 0, True)
    got = [(v.name, v.t, v.value) for v in on]
    assert sorted(got) == sorted(off), "online and offline-on-every-prefix disagree"
    print(f"\n{part.n_frames} frames, one frame per update, verdicts agree ({len(got)}):")
    print(f"  offline on every prefix {off_s:8.3f} s   online {on_s:8.3f} s   "
          f"ratio {off_s / on_s:.1f}x")

    demo = read_frame_table(data_dir() / "table_setting" / "demo1_truth.csv")
    loops = -(-args.max_frames // demo.n_frames)
    looped = FrameTable(0, demo.objects, demo.types, np.concatenate([demo.boxes] * loops),
                        "demo1 looped")
    modes = [("frame, advance", "advance"), ("frame, update", 0),
             (f"block {args.block}", args.block)]
    for title, signal in (("random walk of 10 boxes", full), ("demo1, looped", looped)):
        print(f"\n{title}:")
        print(f"{'frames':>8} {'mode':>15} {'seconds':>9} {'frames/s':>10} {'us/frame':>9}")
        for n in (1_000, 10_000, 100_000):
            if n > args.max_frames:
                continue
            table = signal.slice(0, n)
            for label, block in modes:
                seconds, _ = best(3 if n <= 1_000 else 1, online_run, table, ontology, block)
                print(f"{n:>8} {label:>15} {seconds:>9.3f} {n / seconds:>10.0f} "
                      f"{1e6 * seconds / n:>9.1f}", flush=True)


if __name__ == "__main__":
    main()
