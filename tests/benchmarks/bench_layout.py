"""How much of z3's work limit (gstl.planning.layout.RLIMIT) the spatial layout's placements use.

The layout's passes stop at RLIMIT resource units (a count, so the answer does not depend on the
machine); the old scheme stopped at 5 s of wall clock. This asks whether a placement the old
scheme decided could now come out undecided: each random placement is run with no unit limit
and a wall-clock limit of ``--seconds``, and the units its largest pass used are compared with
RLIMIT.

Placements: 3-5 boxes on a half-unit grid (ε = 1), the Allen relations and the ε-neighbours of
a real scene (which has boxes), or, for ``--mixed`` of them, each axis's relations taken from
another random scene and the neighbours drawn at random (which mostly has none: z3 must prove
it), then one relation or neighbour fact changed for a third of them.

    python tests/benchmarks/bench_layout.py --trials 400 --seed 1

Prints the answers (scene / core / undecided within the wall clock), the largest pass's units
(median, 99th percentile, maximum), and how many placements decided within the wall clock used
more than RLIMIT in a pass (those the old scheme decided and RLIMIT leaves undecided).
"""

from __future__ import annotations

import argparse
import collections
import random
import time
from fractions import Fraction

import numpy as np
import z3

from gstl.planning import layout
from gstl.space.allen import Allen, relation


def random_placement(rng: random.Random, mixed: float) -> tuple[int, dict, set, list]:
    n = rng.choice([3, 4, 5])

    def interval() -> tuple[Fraction, Fraction]:
        lo = rng.randint(0, 8)
        return Fraction(lo, 2), Fraction(lo + rng.randint(1, 4), 2)

    boxes = [tuple(end for _ in range(3) for end in interval()) for _ in range(n)]
    pairs = [(u, v) for u in range(n) for v in range(u + 1, n)]
    rel = {(u, v, k): relation(boxes[u][2 * k:2 * k + 2], boxes[v][2 * k:2 * k + 2])
           for u, v in pairs for k in range(3)}
    adj = {p for p in pairs if layout.distance2(boxes[p[0]], boxes[p[1]]) < 1}
    if rng.random() < mixed:
        for k in range(3):
            if rng.random() < 0.5:
                other = [interval() for _ in range(n)]
                for u, v in pairs:
                    rel[u, v, k] = relation(other[u], other[v])
        adj = {p for p in pairs if rng.random() < 0.5}
    if rng.random() < 1 / 3:
        if rng.random() < 0.5:
            rel[rng.choice(sorted(rel))] = rng.choice(list(Allen))
        else:
            adj ^= {rng.choice(pairs)}
    return n, rel, adj, pairs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=400)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--mixed", type=float, default=0.7,
                        help="share of placements whose relations come from several scenes")
    parser.add_argument("--seconds", type=float, default=5.0,
                        help="the wall-clock limit of each pass (the old scheme's)")
    args = parser.parse_args()
    limit = layout.RLIMIT
    layout.RLIMIT = 10 ** 15                    # no unit limit: measure what is used
    layout.GUARD_MS = int(args.seconds * 1000)
    used: list[int] = []
    check = z3.Solver.check

    def counted(self, *assumptions):
        answer = check(self, *assumptions)
        stats = self.statistics()
        used.append(int(stats.get_key_value("rlimit count")) if "rlimit count" in stats.keys()
                    else 0)
        return answer

    z3.Solver.check = counted
    rng = random.Random(args.seed)
    answers: collections.Counter[str] = collections.Counter()
    largest, decided = [], []
    began = time.monotonic()
    for _ in range(args.trials):
        n, rel, adj, pairs = random_placement(rng, args.mixed)
        used.clear()
        try:
            found = layout._place(n, rel, frozenset(adj), pairs)
            answers["scene" if isinstance(found, layout.Scene) else "core"] += 1
            decided.append(True)
        except layout.Undecided:
            answers["undecided"] += 1
            decided.append(False)
        largest.append(max(used, default=0))
    units = np.asarray(largest)
    lost = units[np.asarray(decided)] > limit
    print(f"{args.trials} placements in {time.monotonic() - began:.1f} s: "
          + ", ".join(f"{k} {v}" for k, v in sorted(answers.items())))
    print(f"units of the largest pass: median {np.median(units):,.0f}, 99th percentile "
          f"{np.percentile(units, 99):,.0f}, max {units.max():,.0f}; RLIMIT {limit:,}")
    print(f"decided within {args.seconds:g} s but over RLIMIT (undecided now): {lost.sum()} of "
          f"{len(lost)}; any pass over RLIMIT/5: {(units > limit / 5).sum()}; "
          f"max / RLIMIT = {units.max() / limit:.3f}")


if __name__ == "__main__":
    main()
