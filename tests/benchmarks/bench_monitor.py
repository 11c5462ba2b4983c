"""Benchmark: the vectorised monitor on long signals, against the brute-force reference.

Run as a script (``python tests/benchmarks/bench_monitor.py [--frames 100000]``). It builds a
random-walk frame table of 10 objects and monitors a mined-style action formula with three
spatial terms (always operands chained by overlap-untils), then

* times the monitor (graph arrays + evaluation) at 1/4, 1/2 and all of the frames and prints
  the growth ratio per doubling (goal: 2× frames ≤ 2.2× time);
* times the reference monitor on a slice of the 10,000-frame signal, extrapolates it linearly to
  10,000 frames (the reference is linear in frames for fixed windows; it says so in the table)
  and prints the speed-up (goal: ≥ 100×).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import gstl  # noqa: E402
from gstl.frames import FrameTable  # noqa: E402
from gstl.monitor import Monitor  # noqa: E402
from gstl.ontology import read_ontology  # noqa: E402
from gstl.resources import data_dir  # noqa: E402
from gstl.space.graph import build_signal  # noqa: E402
from tests.helpers.reference_monitor import ReferenceMonitor  # noqa: E402

FORMULA = gstl.parse(
    "[]_[0,40] C_E^2 (cup & N_E^back plate) U^o_[30,40] "
    "[]_[30,80] C_E^2 (hand & N_E^<*,*,*> cup) U^o_[70,80] "
    "[]_[70,200] C_E^2 (cup & N_E^top plate)")
PLAIN = gstl.parse(
    "[]_[0,100] (C_E^2 (cup & N_E^back plate) U^o_[10,30] C_E^2 (hand & N_E^<*,*,*> cup)) "
    "| <>_[0,200] C_E^2 (cup & N_E^top plate)")
TYPES = ["cup", "cup", "plate", "plate", "fork", "spoon", "hand", "hand", "table", "spoon"]


def random_walk(frames: int, seed: int = 1) -> FrameTable:
    """10 boxes (5–20 cm) wandering in a 1 m cube: steps of ~5 mm, pulled back towards their
    home positions (a mean-reverting walk), so that the scene statistics (how many neighbours)
    do not drift with the length of the signal."""
    rng = np.random.default_rng(seed)
    k = len(TYPES)
    size = rng.uniform(0.05, 0.2, (k, 3))
    home = rng.uniform(0.1, 0.6, (k, 3))
    steps = rng.normal(0, 0.005, (frames, k, 3))
    pos = np.empty((frames, k, 3))
    current = home.copy()
    for t in range(frames):
        current += 0.002 * (home - current) + steps[t]
        pos[t] = current
    boxes = np.empty((frames, k, 6))
    boxes[..., 0::2] = pos
    boxes[..., 1::2] = pos + size
    objects = tuple(f"{t}_{i}" for i, t in enumerate(TYPES))
    return FrameTable(0, objects, tuple(TYPES), boxes, "random walk")


def fast(table: FrameTable, formula, ontology) -> tuple[float, float, np.ndarray]:
    t0 = time.process_time()
    signal = build_signal(table, ontology)
    t1 = time.process_time()
    truth = Monitor(signal).holds(formula)
    t2 = time.process_time()
    return t1 - t0, t2 - t1, truth


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100_000)
    parser.add_argument("--reference-frames", type=int, default=1_000,
                        help="slice of the 10,000-frame signal the reference runs on")
    args = parser.parse_args()
    ontology = read_ontology(data_dir() / "ontology.txt")
    full = random_walk(args.frames)
    fast(full.slice(0, 1000), FORMULA, ontology)  # warm-up

    print(f"monitor, 10 objects, formula: {FORMULA}")
    print(f"{'frames':>8} {'graph s':>9} {'monitor s':>10} {'total s':>9} {'x prev':>7}"
          f" {'holds':>6} {'edges/frame':>12}")
    previous = None
    ratios = []
    for n in (args.frames // 4, args.frames // 2, args.frames):
        best = min((fast(full.slice(0, n), FORMULA, ontology) for _ in range(5)),
                   key=lambda r: r[0] + r[1])
        total = best[0] + best[1]
        ratio = "" if previous is None else f"{total / previous:.2f}"
        if previous is not None:
            ratios.append(total / previous)
        edges = build_signal(full.slice(0, n), ontology).edges.size / n
        print(f"{n:>8} {best[0]:>9.3f} {best[1]:>10.3f} {total:>9.3f} {ratio:>7}"
              f" {int(best[2].sum()):>6} {edges:>12.1f}")
        previous = total
    plain = fast(full, PLAIN, ontology)
    print(f"plain until/always/eventually formula at {args.frames} frames: "
          f"{plain[0] + plain[1]:.3f} s (graph {plain[0]:.3f} s)")

    ten_k = full.slice(0, min(10_000, args.frames))
    g, m, truth = min((fast(ten_k, FORMULA, ontology) for _ in range(5)),
                      key=lambda r: r[0] + r[1])
    part = ten_k.slice(0, args.reference_frames)
    t0 = time.process_time()
    ref = ReferenceMonitor(part, ontology, 0.05, 0.01)
    ref_truth = [ref.holds(FORMULA, t) for t in range(part.n_frames)]
    ref_time = (time.process_time() - t0) * ten_k.n_frames / part.n_frames
    _, _, fast_part = fast(part, FORMULA, ontology)
    assert ref_truth == [bool(v) for v in fast_part], "reference and monitor disagree"
    print(f"\nat {ten_k.n_frames} frames: monitor {g + m:.3f} s; reference timed on "
          f"{part.n_frames} frames and extrapolated linearly: {ref_time:.1f} s; "
          f"speed-up {ref_time / (g + m):.0f}x (answers agree on the slice)")
    print(f"growth per doubling: {', '.join(f'{r:.2f}' for r in ratios)} (goal <= 2.2)")


if __name__ == "__main__":
    main()
