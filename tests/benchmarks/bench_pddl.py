"""The proposer on IPC STRIPS tasks against Fast Downward and pyperplan, in the same run.

    /tmp/venv/bin/python tests/benchmarks/bench_pddl.py --tasks 8 --limit 30

For each domain (blocks, gripper, logistics, miconic) and its first ``--tasks`` tasks, every
planner runs in its own subprocess with a wall-clock limit: the proposer in parallel and in
sequential mode (on facts from ``gstl import-pddl``; the import is timed apart), Fast Downward
through up-fast-downward (``fast-downward-opt``: A* with LM-cut; ``fast-downward``: its
satisficing default) and pyperplan (breadth-first search; greedy best-first with h_FF). Times
are wall-clock inside the subprocess from reading the task to the plan (interpreter start-up and
library imports excluded); FD's include its own translation. Once a planner fails a task of a
domain, its larger tasks are skipped (marked ``skip``).

Printed: one row per task (plan length / seconds; parallel mode as steps:actions), then per
domain the coverage of each planner and the time ratio of sequential mode to FD-optimal on the
tasks both solve, against the goals (coverage >= pyperplan BFS; ratio <= 3). ``gstl-seq-t2`` is
sequential mode with two competing clasp solvers (``threads=2``); FD and pyperplan use one core.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

from worker import run_worker  # sibling module: benchmarks run as scripts

BENCH = Path("/work/shared/benchmarks/pddl")
DOMAINS = ("blocks", "gripper", "logistics", "miconic")
PLANNERS = ("gstl-par", "gstl-seq", "gstl-seq-t2", "fd-opt", "fd-sat", "pp-bfs", "pp-gbf")
#: sequential-optimal planners: their lengths must agree
OPTIMAL = ("gstl-seq", "gstl-seq-t2", "fd-opt", "pp-bfs")


# --------------------------------------------------------------------------- workers


def _pddl_plan(result) -> list[str]:
    return [f"({' '.join([a.action.name, *(str(p) for p in a.actual_parameters)])})"
            for a in result.plan.actions]


def work(planner: str, domain: str, task: str, facts: str, max_horizon: int) -> dict:
    """Run one planner on one task in this (sub)process; return length, steps and time."""
    if planner.startswith("gstl"):
        from gstl.planning.proposer import Proposer
        from gstl.theory import load

        start = time.perf_counter()
        theory, problem = load(facts)
        cand = Proposer(theory, problem, max_horizon=max_horizon,
                        sequential=planner.startswith("gstl-seq"),
                        threads=2 if planner.endswith("-t2") else 1).first()
        elapsed = time.perf_counter() - start
        if cand is None:
            return {"status": "noplan", "time": elapsed}
        return {"status": "ok", "time": elapsed, "length": len(cand.actions()),
                "steps": cand.horizon}
    if planner.startswith("fd"):
        from unified_planning.io import PDDLReader
        from unified_planning.shortcuts import OneshotPlanner, get_environment

        get_environment().credits_stream = None
        start = time.perf_counter()
        problem = PDDLReader().parse_problem(domain, task)
        name = "fast-downward-opt" if planner == "fd-opt" else "fast-downward"
        with OneshotPlanner(name=name) as engine:
            result = engine.solve(problem)
        elapsed = time.perf_counter() - start
        if result.plan is None:
            return {"status": result.status.name.lower(), "time": elapsed}
        return {"status": "ok", "time": elapsed, "length": len(result.plan.actions)}
    if planner.startswith("pp"):
        import logging

        from pyperplan.heuristics.relaxation import hFFHeuristic
        from pyperplan.planner import search_plan
        from pyperplan.search import breadth_first_search, greedy_best_first_search

        logging.disable(logging.CRITICAL)
        start = time.perf_counter()
        if planner == "pp-bfs":
            plan = search_plan(domain, task, breadth_first_search, None)
        else:
            plan = search_plan(domain, task, greedy_best_first_search, hFFHeuristic)
        elapsed = time.perf_counter() - start
        if plan is None:
            return {"status": "noplan", "time": elapsed}
        return {"status": "ok", "time": elapsed, "length": len(plan)}
    raise ValueError(planner)


def run(planner: str, domain: Path, task: Path, facts: Path, limit: float,
        max_horizon: int) -> dict:
    """One planner in a subprocess, killed at the limit."""
    return run_worker(__file__, [planner, str(domain), str(task), str(facts), str(max_horizon)],
                      limit)


def import_task(domain: Path, task: Path, out: Path) -> tuple[float, int, int]:
    from gstl.pddl.importer import import_pddl, write_facts

    start = time.perf_counter()
    grounded = import_pddl(domain, task)
    write_facts(grounded, out)
    return time.perf_counter() - start, len(grounded.theory.terms), len(grounded.theory.actions)


# --------------------------------------------------------------------------- report


def cell(result: dict, planner: str) -> str:
    if result["status"] != "ok":
        return result["status"]
    if planner == "gstl-par":
        return f"{result['steps']}:{result['length']}/{result['time']:.2f}"
    return f"{result['length']}/{result['time']:.2f}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=int, default=8, help="first N tasks of each domain")
    parser.add_argument("--limit", type=float, default=30.0, help="seconds per planner and task")
    parser.add_argument("--domains", nargs="*", default=list(DOMAINS))
    parser.add_argument("--planners", nargs="*", default=list(PLANNERS))
    parser.add_argument("--max-horizon", type=int, default=200)
    parser.add_argument("--no-skip", action="store_true",
                        help="run larger tasks even after a planner failed a smaller one")
    parser.add_argument("--json", help="also write all results here")
    args = parser.parse_args()

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        # Warm up: library imports and engine discovery are not the import's own cost.
        first = BENCH / args.domains[0]
        import_task(first / "domain.pddl", sorted(first.glob("task*.pddl"))[0], Path(tmp) / "w.lp")
        for domain in args.domains:
            folder = BENCH / domain
            tasks = sorted(folder.glob("task*.pddl"))[: args.tasks]
            failed: set[str] = set()
            for task in tasks:
                facts = Path(tmp) / f"{domain}-{task.stem}.lp"
                seconds, terms, actions = import_task(folder / "domain.pddl", task, facts)
                row = {"domain": domain, "task": task.stem, "import": seconds, "terms": terms,
                       "actions": actions, "results": {}}
                for planner in args.planners:
                    if planner in failed and not args.no_skip:
                        result = {"status": "skip"}
                    else:
                        result = run(planner, folder / "domain.pddl", task, facts, args.limit,
                                     args.max_horizon)
                    if result["status"] != "ok":
                        failed.add(planner)
                    row["results"][planner] = result
                rows.append(row)
                print(format_row(row, args.planners), flush=True)
    print()
    print(summary(rows, args.planners, args.domains))
    if args.json:
        Path(args.json).write_text(json.dumps(rows, indent=1))
    return 0


def header(planners: list[str]) -> str:
    return f"{'task':<16}{'import':>8}{'terms':>7}{'acts':>6}" + "".join(
        f"{p:>15}" for p in planners)


_printed_header = False


def format_row(row: dict, planners: list[str]) -> str:
    global _printed_header
    line = (f"{row['domain'] + '/' + row['task']:<16}{row['import']:>8.2f}{row['terms']:>7}"
            f"{row['actions']:>6}" + "".join(f"{cell(row['results'][p], p):>15}"
                                              for p in planners))
    lengths = {row["results"][p].get("length") for p in OPTIMAL
               if p in planners and row["results"][p]["status"] == "ok"}
    if len(lengths) > 1:
        line += "   <- optimal lengths differ!"
    if not _printed_header:
        _printed_header = True
        return header(planners) + "\n" + line
    return line


def summary(rows: list[dict], planners: list[str], domains: list[str]) -> str:
    seq = [p for p in ("gstl-seq", "gstl-seq-t2") if p in planners]
    out = ["coverage (solved/tasks); time ratio gstl-seq / fd-opt over the tasks both solve "
           "(geometric mean, worst, tasks over 3x; goal <= 3); -t2: two competing solvers",
           f"{'domain':<12}" + "".join(f"{p:>12}" for p in planners)
           + "".join(f"{p + '/opt':>26}" for p in seq) + f"{'goal':>24}"]
    for domain in domains:
        mine = [r for r in rows if r["domain"] == domain]
        solved = {p: sum(r["results"][p]["status"] == "ok" for r in mine) for p in planners}
        cells, verdict_ratio = [], None
        for p in seq:
            ratios = [r["results"][p]["time"] / r["results"]["fd-opt"]["time"]
                      for r in mine if "fd-opt" in planners
                      and r["results"][p]["status"] == "ok"
                      and r["results"]["fd-opt"]["status"] == "ok"]
            if ratios:
                geo = math.exp(sum(map(math.log, ratios)) / len(ratios))
                cells.append(f"{geo:>10.2f} {max(ratios):>7.2f} {sum(x > 3 for x in ratios):>3}"
                             f"/{len(ratios):<3}")
                verdict_ratio = geo if verdict_ratio is None else verdict_ratio
            else:
                cells.append(f"{'-':>26}")
        goals = []
        if "pp-bfs" in planners:
            best = max(solved.get(p, 0) for p in ("gstl-par", *seq) if p in planners)
            goals.append("cov ok" if best >= solved["pp-bfs"] else "cov SHORT")
        if verdict_ratio is not None:
            goals.append("time ok" if verdict_ratio <= 3 else "time SHORT")
        out.append(f"{domain:<12}" + "".join(f"{solved[p]:>9}/{len(mine):<2}" for p in planners)
                   + "".join(cells) + f"{', '.join(goals):>24}")
    return "\n".join(out)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        _, _, planner, domain, task, facts, horizon = sys.argv
        os.environ.setdefault("PYTHONWARNINGS", "ignore")
        print(json.dumps(work(planner, domain, task, facts, int(horizon))))
        sys.exit(0)
    sys.exit(main())
