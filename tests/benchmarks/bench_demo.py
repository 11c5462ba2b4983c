"""Benchmark: ``gstl demo`` wall time per stage and in total (run by hand, not by pytest).

``python tests/benchmarks/bench_demo.py`` runs the whole pipeline on the bundled data twice —
preprocessing with one job (the baseline) and with two — and prints, per stage, seconds and the
share of the total, plus the two-job/one-job ratio measured in the same run. The plan stage is
split into the proposer and the verifier (temporal, optimisation, spatial) from the verifier's
own timings. Goal: under 60 s in total on 2 cores, preprocess dominating.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from gstl.pipeline import run_demo  # noqa: E402


def stages(run) -> dict[str, float]:
    verify = {"temporal": 0.0, "optimise": 0.0, "spatial": 0.0}
    for verdict in run.result.verdicts:
        for key in verify:
            verify[key] += verdict.timings.get(key, 0.0)
    plan = run.seconds["plan"]
    out = {"preprocess": run.seconds["preprocess"], "mine": run.seconds["mine"],
           "scene": run.seconds["scene"], "propose": max(plan - sum(verify.values()), 0.0),
           "verify": sum(verify.values())}
    out["total"] = sum(out.values())
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=1)
    args = parser.parse_args()
    rows = {}
    for jobs in (1, 2):
        best = None
        for _ in range(args.repeat):
            run = run_demo(jobs=jobs)
            times = stages(run)
            if best is None or times["total"] < best["total"]:
                best = times
        rows[jobs] = best
        plan = [run.legend.get(s["action"], s["action"]) for s in run.result.plan]
        print(f"jobs={jobs}: plan {', '.join(plan)}, makespan {run.result.makespan}")
    print(f"{'stage':<12}{'1 job s':>10}{'share':>8}{'2 jobs s':>10}{'share':>8}{'2/1':>7}")
    for stage in rows[1]:
        one, two = rows[1][stage], rows[2][stage]
        ratio = two / one if one > 0 else float("nan")
        print(f"{stage:<12}{one:>10.2f}{one / rows[1]['total']:>8.0%}"
              f"{two:>10.2f}{two / rows[2]['total']:>8.0%}{ratio:>7.2f}")
    verdict = "met" if rows[2]["total"] < 60 else "MISSED"
    print(f"goal: total under 60 s with 2 jobs: {rows[2]['total']:.1f} s ({verdict})")


if __name__ == "__main__":
    main()
