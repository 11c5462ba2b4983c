"""Sequential mode (one action per step) on IPC STRIPS tasks: the proposer with its refutation
aids against the proposer without them, and against Fast Downward's optimal search, same run.

    /tmp/venv/bin/python tests/benchmarks/bench_sequential.py [--limit 60] [--no-fd]
        [--tasks blocks:1-8 gripper:1-3 logistics:1-3 miconic:1-6]

Per task, each planner runs in its own subprocess with a wall-clock limit (times from reading
the facts to the first plan; interpreter start-up and imports excluded):
  state   ``Proposer(sequential=True)``: state-transition extraction, horizons below the first
          plan refuted with relevance off, object symmetry broken (``symmetry.lp``) and the
          landmark count (``landmarks.lp``);
  plain   the baseline: the same without symmetry breaking and without the landmark count
          (``symmetry=False``; a temporary encodings folder with ``landmarks.lp`` emptied; the
          parallel plan within the action budget stays);
  fd-opt  Fast Downward A* with LM-cut through up-fast-downward (its translation included).
Printed: ground actions, optimal length, seconds, plain/state and state/fd-opt ratios; lengths
must agree (optimal planners). Goal (issue 8): state within 3x of fd-opt.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
import tempfile
import time
from pathlib import Path

from ipc import geo, selected  # sibling modules: benchmarks run as scripts
from worker import run_worker

DEFAULT = ["blocks:1-8", "gripper:1-3", "logistics:1-3", "miconic:1-6"]
def baseline_encodings(folder: Path) -> Path:
    """The encodings without the landmark count."""
    from gstl.resources import encodings_dir

    out = folder / "plain_baseline"
    shutil.copytree(encodings_dir(), out)
    (out / "landmarks.lp").write_text("% no landmark count (the baseline)\n")
    return out


def work(planner: str, facts: str, domain: str, task: str, encodings: str) -> dict:
    """One planner on one task, in this (sub)process."""
    if planner in ("state", "plain"):
        from gstl.planning.proposer import Proposer
        from gstl.planning.simulator import simulate
        from gstl.theory import load

        start = time.perf_counter()
        theory, problem = load(facts)
        if planner == "state":
            proposer = Proposer(theory, problem, max_horizon=200, sequential=True)
        else:
            proposer = Proposer(theory, problem, max_horizon=200, sequential=True,
                                encodings=encodings, symmetry=False)
        cand = proposer.first()
        elapsed = time.perf_counter() - start
        if cand is None:
            return {"status": "noplan", "time": elapsed}
        assert all(len(step) == 1 for step in cand.steps)
        assert simulate(theory, problem, cand.steps).valid
        return {"status": "ok", "time": elapsed, "length": cand.horizon}
    from unified_planning.io import PDDLReader
    from unified_planning.shortcuts import OneshotPlanner, get_environment

    get_environment().credits_stream = None
    start = time.perf_counter()
    parsed = PDDLReader().parse_problem(domain, task)
    with OneshotPlanner(name="fast-downward-opt") as engine:
        result = engine.solve(parsed)
    elapsed = time.perf_counter() - start
    if result.plan is None:
        return {"status": result.status.name.lower(), "time": elapsed}
    return {"status": "ok", "time": elapsed, "length": len(result.plan.actions)}


def run(planner: str, facts: Path, domain: Path, task: Path, encodings: Path,
        limit: float) -> dict:
    return run_worker(__file__, [planner, str(facts), str(domain), str(task), str(encodings)],
                      limit)


def cell(result: dict) -> str:
    return f"{result['time']:.2f}" if result["status"] == "ok" else result["status"]


def ratio(a: dict, b: dict) -> float | None:
    if a["status"] == "ok" and b["status"] == "ok":
        return a["time"] / b["time"]
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="*", default=DEFAULT, help="DOMAIN:FIRST-LAST")
    parser.add_argument("--limit", type=float, default=60.0, help="seconds per planner and task")
    parser.add_argument("--no-fd", action="store_true", help="skip Fast Downward")
    args = parser.parse_args()
    from gstl.pddl.importer import import_pddl, write_facts

    planners = ["state", "plain"] + ([] if args.no_fd else ["fd-opt"])
    print(f"{'task':<18}{'actions':>8}{'length':>7}" + "".join(f"{p:>9}" for p in planners)
          + f"{'plain/state':>12}{'state/fd':>9}")
    speedups, to_fd = [], []
    with tempfile.TemporaryDirectory() as tmp:
        encodings = baseline_encodings(Path(tmp))
        for domain, task in selected(args.tasks):
            facts = Path(tmp) / f"{domain}-{task.stem}.lp"
            grounded = import_pddl(task.parent / "domain.pddl", task)
            write_facts(grounded, facts)
            results = {p: run(p, facts, task.parent / "domain.pddl", task, encodings, args.limit)
                       for p in planners}
            lengths = {r["length"] for r in results.values() if r["status"] == "ok"}
            up = ratio(results["plain"], results["state"])
            fd = ratio(results["state"], results["fd-opt"]) if "fd-opt" in results else None
            speedups += [up] if up else []
            to_fd += [fd] if fd else []
            print(f"{domain + '/' + task.stem:<18}{len(grounded.theory.actions):>8}"
                  f"{'/'.join(map(str, sorted(lengths))) or '-':>7}"
                  + "".join(f"{cell(results[p]):>9}" for p in planners)
                  + (f"{up:>12.2f}" if up else f"{'-':>12}") + (f"{fd:>9.2f}" if fd else "")
                  + ("   <- lengths differ!" if len(lengths) > 1 else ""), flush=True)

    print(f"geometric means: plain/state {geo(speedups):.2f} (> 1: state is faster); "
          f"state/fd-opt {geo(to_fd):.2f} (goal <= 3)")
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        _, _, planner, facts, domain, task, encodings = sys.argv
        print(json.dumps(work(planner, facts, domain, task, encodings)))
        sys.exit(0)
    sys.exit(main())
