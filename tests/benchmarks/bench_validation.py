"""Benchmark: what the re-check of every returned plan costs (run by hand, not by pytest).

``python tests/benchmarks/bench_validation.py`` plans the bundled tasks with ``Planner.plan``
(which re-checks every feasible candidate; "plan s" includes that) and times
:func:`gstl.planning.validation.validate` alone on the same schedules, in the same run; it
prints seconds and the ratio validation / planning. The baseline is the planning time measured
here, not a stored number.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from gstl.planning.loop import Planner  # noqa: E402
from gstl.planning.validation import validate  # noqa: E402
from gstl.theory import load  # noqa: E402

TASKS = [
    ("table_setting", "asp/table_setting/domain.lp", "asp/table_setting/problem.lp", True),
    ("two_hands", "asp/table_setting/two_hands.lp", "asp/table_setting/problem.lp", True),
    ("clearing_table", "asp/clearing_table/domain.lp", "asp/clearing_table/problem.lp", False),
]


def main() -> None:
    print(f"{'task':<16} {'plan s':>8} {'validate s':>11} {'ratio':>7}  feasible candidates")
    for name, domain, problem, every in TASKS:
        theory, prob = load(ROOT / domain, ROOT / problem)
        planner = Planner(theory, prob, all_candidates=every)
        t0 = time.perf_counter()
        result = planner.plan()
        plan_s = time.perf_counter() - t0
        feasible = [v for v in result.verdicts if v.feasible]
        t1 = time.perf_counter()
        for v in feasible:
            assert validate(planner.theory, prob, v.steps, v.schedule).valid
        check_s = time.perf_counter() - t1
        print(f"{name:<16} {plan_s:8.3f} {check_s:11.3f} {check_s / plan_s:7.3f}  "
              f"{len(feasible)}")


if __name__ == "__main__":
    main()
