"""Benchmark: mining 25k–100k frames × 10 objects (9 scene objects and a hand).

Prints frames per second for the per-frame terms alone and for the whole per-demonstration
pipeline (terms, noise filter, Always runs, Until step, actions), and the growth of the run time
from 25k to 100k frames (4.0 is linear). Wall-clock and CPU time (``time.process_time``) are
both given: on a shared machine the wall clock also counts other processes. The baseline,
measured in the same run, is one numpy pass that computes every pair's box distance at every
frame (the least a per-frame reader of relations does); the pipeline's time is printed as a
multiple of it. Run: ``python tests/benchmarks/bench_mining.py``.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np

from gstl.frames import FrameTable
from gstl.mining.generalise import Settings, mine_demo
from gstl.mining.terms import spatial_terms
from gstl.ontology import parse_ontology

ONTOLOGY = parse_ontology("""
tool : scene
body_part : scene
cup : tool
plate : tool
fork : tool
spoon : tool
bowl : tool
knife : tool
glass : tool
napkin : tool
jug : tool
hand : body_part
""")
TYPES = ("cup", "plate", "fork", "spoon", "bowl", "knife", "glass", "napkin", "jug", "hand")


def table(n: int, seed: int = 0) -> FrameTable:
    """Objects on a 0.6 m table that move now and then (piecewise constant), a wandering hand."""
    rng = np.random.default_rng(seed)
    k = len(TYPES)
    size = rng.uniform(0.03, 0.12, (k, 3))
    centres = np.empty((n, k, 3))
    for j in range(k):
        moves = np.sort(rng.choice(n, size=max(1, n // 2000), replace=False))
        spots = rng.uniform(0.0, 0.6, (len(moves) + 1, 3)) * [1, 1, 0.1]
        seg = np.searchsorted(moves, np.arange(n), side="right")
        centres[:, j] = spots[seg]
    centres[:, -1] += rng.normal(0, 0.01, (n, 3)).cumsum(axis=0) % 0.6
    lo, hi = centres - size / 2, centres + size / 2
    boxes = np.stack([lo[..., 0], hi[..., 0], lo[..., 1], hi[..., 1], lo[..., 2], hi[..., 2]],
                     axis=-1)
    objects = tuple(f"{t}_1" for t in TYPES)
    return FrameTable(1, objects, TYPES, boxes, "bench")


def best_of(fn, repeat: int = 3) -> tuple[float, float]:
    """The shortest (wall-clock, CPU) time of ``repeat`` runs."""
    wall, cpu = [], []
    for _ in range(repeat):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall.append(time.perf_counter() - w0)
        cpu.append(time.process_time() - c0)
    return min(wall), min(cpu)


def all_distances(t: FrameTable) -> np.ndarray:
    """The baseline: every pair's box distance at every frame, in one numpy pass."""
    b = t.boxes
    i, j = np.triu_indices(b.shape[1], 1)
    lo, hi = b[:, :, 0::2], b[:, :, 1::2]
    gap = np.maximum(np.maximum(lo[:, i] - hi[:, j], lo[:, j] - hi[:, i]), 0.0)
    return np.sqrt((gap * gap).sum(axis=-1))


def main() -> None:
    rows = []
    for n in (25_000, 50_000, 100_000):
        t = table(n)
        base, base_cpu = best_of(lambda t=t: all_distances(t))
        terms, _ = best_of(lambda t=t: spatial_terms(t, ONTOLOGY))
        whole, whole_cpu = best_of(lambda t=t: mine_demo(t, ONTOLOGY, name="bench", fps=30.0,
                                                         settings=Settings()), repeat=2)
        rows.append((n, terms, whole, whole_cpu))
        print(f"{n:>7} frames: terms {n / terms:>9,.0f} frames/s ({terms:.2f} s), "
              f"whole pipeline {n / whole:>9,.0f} frames/s ({whole:.2f} s; CPU "
              f"{n / whole_cpu:,.0f} frames/s); baseline (all distances) {n / base:,.0f} "
              f"frames/s: pipeline = x{whole / base:.1f} the baseline (CPU "
              f"x{whole_cpu / base_cpu:.1f})")
    (n0, t0, w0, _), (n1, t1, w1, c1) = rows[0], rows[-1]
    print(f"growth {n0 // 1000}k -> {n1 // 1000}k frames (x{n1 / n0:.0f}): terms x{t1 / t0:.2f}, "
          f"whole pipeline x{w1 / w0:.2f} (linear = x{n1 / n0:.1f})")
    print(f"goal: >= 50,000 frames/s for 10 objects; measured {n1 / w1:,.0f} frames/s wall-clock "
          f"({(n1 / w1) / 50_000:.2f} of the goal), {n1 / c1:,.0f} frames/s CPU "
          f"({(n1 / c1) / 50_000:.2f} of the goal)")


if __name__ == "__main__":
    print(Path(__file__).name)
    main()
