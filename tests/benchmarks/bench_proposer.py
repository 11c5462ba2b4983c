"""Benchmark of the proposer on generated table-setting tasks with chains of interference.

    /tmp/venv/bin/python tests/benchmarks/bench_proposer.py [--max-n 20] [--hands 1]

For N = 3 ... max-n objects (tests/benchmarks/chain.py: moving object i disturbs object i+1):
time to the first plan and to all minimal plans, multi-shot (one clingo Control grown level
by level) against re-grounding from scratch at every horizon, as a ratio measured in the same
run; and the breadth-first reference (gstl.planning.reference) while it takes under a few
seconds. Every plan found is checked with the simulator. Goals: first plan at N = 12 under 1 s;
multi-shot at least as fast as re-grounding (ratio regrounding / multi-shot >= 1).
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))

from gstl.planning.proposer import Proposer  # noqa: E402
from gstl.planning.reference import minimal_horizon  # noqa: E402
from gstl.planning.simulator import simulate  # noqa: E402
from tests.benchmarks.chain import chain_task  # noqa: E402


def timed(fn, *args, **kwargs):
    start = time.perf_counter()
    value = fn(*args, **kwargs)
    return value, time.perf_counter() - start


def first_plan(theory, problem, horizon, mode):
    return Proposer(theory, problem, max_horizon=horizon, mode=mode).first()


def every_minimal(theory, problem, horizon, mode):
    return Proposer(theory, problem, max_horizon=horizon, mode=mode).all_minimal()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--min-n", type=int, default=3)
    parser.add_argument("--max-n", type=int, default=20)
    parser.add_argument("--hands", type=int, default=1)
    parser.add_argument("--all-up-to", type=int, default=7,
                        help="enumerate all minimal plans up to this N (there are N! of them)")
    parser.add_argument("--bfs-budget", type=float, default=3.0,
                        help="stop running the reference once one call takes longer (s)")
    args = parser.parse_args(argv)
    print(f"chain tasks, {args.hands} hand(s); times in seconds; ratio = regrounding / multishot")
    print(f"{'N':>3} {'h':>3} {'first':>8} {'first-rg':>9} {'ratio':>6} "
          f"{'all':>8} {'all-rg':>8} {'ratio':>6} {'#plans':>7} {'bfs':>8} {'bfs h':>6}")
    bfs_on = True
    ratios_first, ratios_all, first_at_12 = [], [], None
    for n in range(args.min_n, args.max_n + 1):
        theory, problem = chain_task(n, args.hands)
        horizon = n + 2
        first, t_first = timed(first_plan, theory, problem, horizon, "multishot")
        first_rg, t_first_rg = timed(first_plan, theory, problem, horizon, "regrounding")
        assert first is not None and simulate(theory, problem, first.steps).valid
        assert first_rg is not None and first_rg.horizon == first.horizon
        ratios_first.append(t_first_rg / t_first)
        if n == 12:
            first_at_12 = t_first
        row = f"{n:>3} {first.horizon:>3} {t_first:8.3f} {t_first_rg:9.3f} " \
              f"{t_first_rg / t_first:6.2f} "
        if n <= args.all_up_to:
            every, t_all = timed(every_minimal, theory, problem, horizon, "multishot")
            every_rg, t_all_rg = timed(every_minimal, theory, problem, horizon, "regrounding")
            assert every == every_rg
            assert all(simulate(theory, problem, c.steps).valid for c in every)
            ratios_all.append(t_all_rg / t_all)
            row += f"{t_all:8.3f} {t_all_rg:8.3f} {t_all_rg / t_all:6.2f} {len(every):>7} "
        else:
            row += f"{'-':>8} {'-':>8} {'-':>6} {'-':>7} "
        if bfs_on:
            h, t_bfs = timed(minimal_horizon, theory, problem, max_horizon=horizon)
            assert h == first.horizon, (h, first.horizon)
            row += f"{t_bfs:8.3f} {h:>6}"
            bfs_on = t_bfs < args.bfs_budget
        else:
            row += f"{'-':>8} {'-':>6}"
        print(row, flush=True)

    def geo(xs):
        prod = 1.0
        for x in xs:
            prod *= x
        return prod ** (1 / len(xs)) if xs else float("nan")

    print(f"geometric mean ratio regrounding/multishot: first plan {geo(ratios_first):.2f}, "
          f"all minimal {geo(ratios_all):.2f}")
    if first_at_12 is not None:
        print(f"first plan at N = 12: {first_at_12:.3f} s (goal < 1 s: "
              f"{'met' if first_at_12 < 1 else 'NOT met'})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
