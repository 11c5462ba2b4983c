"""The noise floor of the right-actions score: what an ideal still-stretch reader gets right.

Per relation-changing manipulation of a generated corpus, the take is generated again from the
seed and variation in its truth file (generation is deterministic), and the relations just
before and just after it are read from the **measured** boxes, each scene object's box the
median over the frames where its **true** box stays as it is at that moment (its true still
window: the longest a still stretch can be, cut exactly where the object moves). No miner can
read a still object better from its boxes alone: what is left is drift, size drift and slow
slides of the measurement, which no average over a still stretch removes. A manipulation whose
relation changes this reader gets wrong is beyond any box-median reading of one take.

**Other idealised readers** (``--readers``), each still given the true windows, to test whether
some other estimate of a still box beats the window's median: ``local:W`` (the W frames of the
window nearest the manipulation: follows drift and slides), ``head:W`` (the window's first W
frames: the box as it was placed, before any slide), ``slide:W:T`` (``head:W`` when a W-frame
running median of the centre departs from the head's by more than T metres times the take's
noise scale, else the median), ``rigid`` (the window's centre with the object's size taken over
the whole take: a rigid object's size is a constant), ``trim:Q`` (the mean with a share Q cut
from either end, per coordinate) and ``mean``. On the 7 held-out sets of
bench_mining_fidelity.py (156 relation-changing manipulations) none beat the median: median
132, local:5 90, local:40 114, local:160 112, head:30 97, head:60 104, slide:60:0.03 131,
rigid 131, trim:0.1 132, trim:0.2 132, mean 126 (session h12f). A prior does: ``rest:B``, the
medians with a box that stands on another set down on it (the miner's reading, the band B in
metres times the take's noise scale): rest:0.01 135, rest:0.02 135, rest:0.03 135.

Run::

    python tests/benchmarks/noise_floor.py --corpus /tmp/h/s7001
    python tests/benchmarks/noise_floor.py --corpus /tmp/h/s7001 \\
        --details OUT   # OUT: the --details output of bench_mining_fidelity.py (cross-table)
    python tests/benchmarks/noise_floor.py --corpus /tmp/h/s7001 --readers median local:40 rigid
"""

from __future__ import annotations

import argparse
import json
import re
import sys
import warnings
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from gstl.mining.stillness import rest_on_supports  # noqa: E402
from gstl.mining.terms import DEFAULT_TOL  # noqa: E402
from gstl.video.corpus import Variation, generate_take, relations  # noqa: E402


def variation_of(truth: dict) -> Variation:
    v = truth.get("variation")
    return Variation() if not v else Variation(v["noise"], tuple(v["objects"]), v["sizes"])


def _window(true: np.ndarray, k: int, t: int) -> tuple[int, int]:
    """The frames around t where object k's true box is the one at t."""
    same = np.all(np.abs(true[:, k] - true[t, k]) <= 1e-6, axis=1)
    a = t
    while a > 0 and same[a - 1]:
        a -= 1
    b = t
    while b + 1 < len(same) and same[b + 1]:
        b += 1
    return a, b


def _median(rows: np.ndarray) -> np.ndarray:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # never seen: NaN, no relation
        return np.nanmedian(rows, axis=0)


def _box(centre: np.ndarray, size: np.ndarray) -> np.ndarray:
    out = np.empty(6)
    out[0::2], out[1::2] = centre - size / 2, centre + size / 2
    return out


def _centre(rows: np.ndarray) -> np.ndarray:
    return (rows[..., 0::2] + rows[..., 1::2]) / 2


def _trimmed(rows: np.ndarray, share: float) -> np.ndarray:
    rows = rows[~np.isnan(rows[:, 0])]
    cut = int(len(rows) * share)
    if len(rows) - 2 * cut <= 0:
        return _median(rows)
    return np.sort(rows, axis=0)[cut:len(rows) - cut].mean(axis=0)


def read_box(spec: str, take, k: int, t: int, side: str) -> np.ndarray:
    """Object k's box at frame index t by the reader ``spec`` (module docstring) from the
    measured boxes of its true still window; ``side``: ``before`` or ``after`` the move."""
    true, measured = take.truth.boxes, take.measured.boxes
    a, b = _window(true, k, t)
    name, *args = spec.split(":")
    rows = measured[a:b + 1, k]
    if name == "median":
        return _median(rows)
    if name == "local":
        w = int(args[0])
        return _median(measured[max(a, t - w):t + 1, k] if side == "before"
                       else measured[t:min(b, t + w) + 1, k])
    if name in ("head", "slide"):
        w = int(args[0])
        head = _median(rows[:w + 1])
        if name == "head":
            return head
        limit = float(args[1]) * take.variation.noise
        centre, anchor = _centre(rows), _centre(head)
        for s in range(0, max(1, len(rows) - w + 1), max(1, w // 2)):
            part = centre[s:s + w][~np.isnan(centre[s:s + w, 0])]
            if len(part) and np.max(np.abs(np.median(part, axis=0) - anchor)) > limit:
                return head
        return _median(rows)
    if name == "rigid":
        every = measured[:, k]
        return _box(_centre(_median(rows)), _median(every[:, 1::2] - every[:, 0::2]))
    if name == "trim":
        return _trimmed(rows, float(args[0]))
    if name == "mean":
        return _trimmed(rows, 0.0)
    raise ValueError(f"unknown reader {spec!r}")


def ideal_boxes(take, t: int, reader: str = "median", side: str = "before"
                ) -> dict[str, np.ndarray]:
    """Scene objects' measured boxes at frame index t, each read from its true still window
    (by default the window's median); ``rest:B``: the medians, then a box standing on another
    set down on it within B metres times the take's noise scale, as the miner does
    (:func:`gstl.mining.stillness.rest_on_supports`)."""
    name, *args = reader.split(":")
    scene = [(k, n) for k, (n, typ) in enumerate(zip(take.truth.objects, take.truth.types,
                                                     strict=True)) if typ != "hand"]
    if name != "rest":
        return {n: read_box(reader, take, k, t, side) for k, n in scene}
    boxes = np.stack([read_box("median", take, k, t, side) for k, _ in scene])[None]
    band = float(args[0]) * take.variation.noise
    rested = rest_on_supports(boxes, np.ones(boxes.shape[:2], dtype=bool),
                              list(range(len(scene))), DEFAULT_TOL, band)[0]
    return {n: rested[i] for i, (_, n) in enumerate(scene)}


def ideal_verdicts(truth: dict, reader: str = "median") -> dict[str, bool]:
    """Per moved manipulation id: whether the ideal reader gets its relation changes right."""
    take = generate_take(truth["seed"], truth["take"], variation_of(truth))
    out = {}
    for m in take.manipulations:
        if m.kind != "moved":
            continue
        movers = [m.object, *m.carried]
        # the frames just before and after (1-based first/last → indices first-2, last)
        before = relations(ideal_boxes(take, m.first - 2, reader, "before"), movers)
        after = relations(ideal_boxes(take, m.last, reader, "after"), movers)
        want_b, want_a = set(m.before), set(m.after)
        out[m.id] = before - after == want_b - want_a and after - before == want_a - want_b
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", type=Path, required=True)
    parser.add_argument("--details", type=Path, help="bench_mining_fidelity.py --details output")
    parser.add_argument("--readers", nargs="+", metavar="SPEC",
                        help="score these idealised readers instead (module docstring)")
    args = parser.parse_args()
    if args.readers:
        truths = [json.loads(p.read_text()) for p in sorted(args.corpus.glob("*.truth.json"))]
        for spec in args.readers:
            verdicts = [ok for truth in truths for ok in ideal_verdicts(truth, spec).values()]
            print(f"corpus {args.corpus}: reader {spec} {sum(verdicts)}/{len(verdicts)} right")
        return
    miner: dict[tuple[str, str], bool] = {}
    if args.details:
        for line in args.details.read_text().splitlines():
            found = re.match(r"^(take_\d+) (m\d+) \S+ \S+: (.*)$", line)
            if found:
                miner[(found.group(1), found.group(2))] = ": right" in found.group(3)
    right = total = 0
    table: dict[tuple[bool, bool], int] = {}
    for path in sorted(args.corpus.glob("*.truth.json")):
        truth = json.loads(path.read_text())
        for mid, ok in ideal_verdicts(truth).items():
            right += ok
            total += 1
            key = (truth["take"], mid)
            if key in miner:
                table[(miner[key], ok)] = table.get((miner[key], ok), 0) + 1
                if not miner[key]:
                    print(f"{truth['take']} {mid}: miner wrong, ideal reader "
                          f"{'right' if ok else 'wrong too (noise floor)'}")
    print(f"corpus {args.corpus}: ideal still-window reader {right}/{total} right")
    if table:
        for (m, i), n in sorted(table.items(), reverse=True):
            print(f"  miner {'right' if m else 'wrong'}, ideal {'right' if i else 'wrong'}: {n}")


if __name__ == "__main__":
    main()
