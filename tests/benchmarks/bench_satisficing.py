"""Parallel semantics and the anytime satisficing mode on IPC STRIPS tasks, against Fast
Downward in the same run.

    nice -n 10 /work/venv/bin/python tests/benchmarks/bench_satisficing.py [--limit 30]
        [--sat-limit 30] [--first 4] [--domains blocks gripper ...] [--tasks blocks:1-3 ...]

Per task, each planner runs in its own subprocess with a wall-clock limit (times from reading
the facts, or the PDDL for FD, to the plan; interpreter start-up and imports excluded):
  forall  ``Proposer(theory, problem, max_horizon=200).first()``: today's parallel mode,
          GRAPHPLAN's forall-steps (steps = minimal parallel horizon);
  exists  ``Proposer(..., semantics="exists").first()``: exists-steps (``exists_step.lp``),
          the plan is the linearisation;
  sat     ``Satisficer(theory, problem, time_limit=SAT_LIMIT).plans()``: the first plan's time
          and length, the last (shortest) plan's length and time, and whether it was proved
          optimal; the subprocess gets SAT_LIMIT + 20 s (grounding may overrun the limit);
  lama    Fast Downward ``lama-first`` (up-fast-downward's default alias), translation included;
  opt     Fast Downward A* with LM-cut (``fast-downward-opt``), the optimal length.
Every gstl plan is re-checked by the simulator (sequence) in the worker. Printed: per task the
cells, then per domain coverage, geometric means of exists/forall time and steps, sat-first/lama
time, and sat-final/opt and sat-final/lama length. Goals (issue 16): sat coverage >= lama's,
sat-final length <= 1.5x optimal.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

from ipc import geo, selected  # sibling modules: benchmarks run as scripts
from worker import run_worker

DOMAINS = ["blocks", "gripper", "logistics", "miconic", "rovers", "satellite", "sokoban",
           "transport", "zenotravel", "psr-small"]
PLANNERS = ["forall", "exists", "sat", "lama", "opt"]


def domain_file(task: Path) -> Path:
    """psr-small has one domain file per task (domainNN.pddl beside taskNN.pddl)."""
    own = task.parent / task.name.replace("task", "domain")
    return own if own.is_file() else task.parent / "domain.pddl"


def work(planner: str, facts: str, domain: str, task: str, sat_limit: str) -> dict:
    """One planner on one task, in this (sub)process."""
    if planner in ("forall", "exists", "sat"):
        from gstl.planning.simulator import simulate_sequence
        from gstl.theory import load

        start = time.perf_counter()
        theory, problem = load(facts)
        if planner == "sat":
            from gstl.planning.satisficing import Satisficer

            search = Satisficer(theory, problem, time_limit=float(sat_limit))
            setup = time.perf_counter() - start   # plan times count from plans(); add this
            found = []
            for plan in search.plans():
                assert simulate_sequence(theory, problem, plan.actions).valid
                found.append(plan)
            if not found:
                return {"status": "noplan", "time": time.perf_counter() - start}
            return {"status": "ok", "time": setup + found[0].seconds,
                    "length": found[0].length, "steps": found[0].horizon,
                    "final": found[-1].length, "final_time": setup + found[-1].seconds,
                    "plans": len(found), "optimal": search.proved_optimal}
        from gstl.planning.proposer import Proposer

        proposer = Proposer(theory, problem, max_horizon=200,
                            semantics="exists" if planner == "exists" else "forall")
        cand = proposer.first()
        elapsed = time.perf_counter() - start
        if cand is None:
            return {"status": "noplan", "time": elapsed}
        assert simulate_sequence(theory, problem, cand.actions()).valid
        return {"status": "ok", "time": elapsed, "length": len(cand.actions()),
                "steps": cand.horizon}
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    start = time.perf_counter()
    parsed = PDDLReader().parse_problem(domain, task)
    name = "fast-downward" if planner == "lama" else "fast-downward-opt"
    with OneshotPlanner(name=name) as engine:
        result = engine.solve(parsed)
    elapsed = time.perf_counter() - start
    if result.plan is None:
        return {"status": result.status.name.lower(), "time": elapsed}
    return {"status": "ok", "time": elapsed, "length": len(result.plan.actions)}


def cell(r: dict, what: str = "time") -> str:
    if r["status"] != "ok":
        return r["status"][:7]
    if what == "time":
        return f"{r['time']:.2f}"
    return str(r[what])


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--domains", nargs="*", default=DOMAINS)
    parser.add_argument("--first", type=int, default=4, help="first N tasks of each domain")
    parser.add_argument("--tasks", nargs="*", default=None, help="DOMAIN:FIRST-LAST instead")
    parser.add_argument("--limit", type=float, default=30.0,
                        help="seconds per planner and task (forall, exists, FD)")
    parser.add_argument("--sat-limit", type=float, default=None,
                        help="the satisficing mode's --time-limit (default: --limit)")
    args = parser.parse_args()
    sat_limit = args.limit if args.sat_limit is None else args.sat_limit
    from gstl.pddl.importer import import_pddl, write_facts

    head = (f"{'task':<20}{'opt':>10}{'lama':>10}{'forall':>14}{'exists':>14}"
            f"{'sat first':>12}{'sat final':>14}")
    print(f"limit {args.limit:g} s, satisficing time limit {sat_limit:g} s; "
          "cells: length/steps@seconds")
    print(head)
    rows: dict[str, list[dict]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for domain, task in selected(args.tasks or [f"{d}:1-{args.first}" for d in args.domains]):
            dom = domain_file(task)
            facts = Path(tmp) / f"{domain}-{task.stem}.lp"
            try:
                write_facts(import_pddl(dom, task), facts)
            except Exception as error:  # an import failure is a result, not a crash
                print(f"{domain + '/' + task.stem:<20}import failed: {error}")
                continue
            res = {}
            for p in PLANNERS:
                limit = sat_limit + 20 if p == "sat" else args.limit
                res[p] = run_worker(__file__, [p, str(facts), str(dom), str(task),
                                               str(sat_limit)], limit)
            rows.setdefault(domain, []).append(res)

            def lt(r: dict, steps: bool = False) -> str:
                if r["status"] != "ok":
                    return r["status"][:7]
                mid = f"/{r['steps']}" if steps else ""
                return f"{r['length']}{mid}@{r['time']:.1f}"

            sat = res["sat"]
            final = (f"{sat['final']}@{sat['final_time']:.1f}{'*' if sat['optimal'] else ''}"
                     if sat["status"] == "ok" else sat["status"][:7])
            print(f"{domain + '/' + task.stem:<20}{lt(res['opt']):>10}{lt(res['lama']):>10}"
                  f"{lt(res['forall'], True):>14}{lt(res['exists'], True):>14}"
                  f"{lt(sat):>12}{final:>14}", flush=True)
    print("\n* proved optimal by the satisficing search")
    print(f"\n{'domain':<12}{'cover opt/lama/forall/exists/sat':>34}{'ex/fa time':>11}"
          f"{'ex/fa steps':>12}{'sat1/lama t':>12}{'fin/opt len':>12}{'fin/lama len':>13}"
          f"{'max fin/opt':>12}")
    for domain, results in rows.items():
        cover = [sum(r[p]["status"] == "ok" for r in results)
                 for p in ("opt", "lama", "forall", "exists", "sat")]

        def both(a: str, b: str, results: list[dict] = results) -> list[tuple[dict, dict]]:
            return [(r[a], r[b]) for r in results
                    if r[a]["status"] == "ok" and r[b]["status"] == "ok"]

        ex_fa = [a["time"] / b["time"] for a, b in both("exists", "forall")]
        ex_fa_steps = [a["steps"] / b["steps"] for a, b in both("exists", "forall")]
        sat_lama = [a["time"] / b["time"] for a, b in both("sat", "lama")]
        fin_opt = [a["final"] / b["length"] for a, b in both("sat", "opt") if b["length"]]
        fin_lama = [a["final"] / b["length"] for a, b in both("sat", "lama") if b["length"]]
        print(f"{domain:<12}{'/'.join(map(str, cover)) + f' of {len(results)}':>34}"
              f"{geo(ex_fa):>11.2f}{geo(ex_fa_steps):>12.2f}{geo(sat_lama):>12.2f}"
              f"{geo(fin_opt):>12.2f}{geo(fin_lama):>13.2f}"
              f"{max(fin_opt, default=float('nan')):>12.2f}", flush=True)
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        _, _, planner, facts, domain, task, sat_limit = sys.argv
        print(json.dumps(work(planner, facts, domain, task, sat_limit)))
        sys.exit(0)
    sys.exit(main())
