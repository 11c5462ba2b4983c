"""The noise floor of the right-actions score: what an ideal still-stretch reader gets right.

Per relation-changing manipulation of a generated corpus, the take is generated again from the
seed and variation in its truth file (generation is deterministic), and the relations just
before and just after it are read from the **measured** boxes, each scene object's box the
median over the frames where its **true** box stays as it is at that moment (its true still
window: the longest a still stretch can be, cut exactly where the object moves). No miner can
read a still object better from its boxes alone: what is left is drift, size drift and slow
slides of the measurement, which no average over a still stretch removes. A manipulation whose
relation changes this reader gets wrong is beyond any box-median reading of one take.

Run::

    python tests/benchmarks/noise_floor.py --corpus /tmp/h/s7001
    python tests/benchmarks/noise_floor.py --corpus /tmp/h/s7001 \\
        --details OUT   # OUT: the --details output of bench_mining_fidelity.py (cross-table)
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


def ideal_boxes(take, t: int) -> dict[str, np.ndarray]:
    """Scene objects' measured boxes at frame index t, each its true still window's median."""
    true, measured = take.truth.boxes, take.measured.boxes
    out = {}
    for k, (name, typ) in enumerate(zip(take.truth.objects, take.truth.types, strict=True)):
        if typ == "hand":
            continue
        a, b = _window(true, k, t)
        with warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # never seen: NaN, no relation
            out[name] = np.nanmedian(measured[a:b + 1, k], axis=0)
    return out


def ideal_verdicts(truth: dict) -> dict[str, bool]:
    """Per moved manipulation id: whether the ideal reader gets its relation changes right."""
    take = generate_take(truth["seed"], truth["take"], variation_of(truth))
    out = {}
    for m in take.manipulations:
        if m.kind != "moved":
            continue
        movers = [m.object, *m.carried]
        # the frames just before and after (1-based first/last → indices first-2, last)
        before = relations(ideal_boxes(take, m.first - 2), movers)
        after = relations(ideal_boxes(take, m.last), movers)
        want_b, want_a = set(m.before), set(m.after)
        out[m.id] = before - after == want_b - want_a and after - before == want_a - want_b
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", type=Path, required=True)
    parser.add_argument("--details", type=Path, help="bench_mining_fidelity.py --details output")
    args = parser.parse_args()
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
