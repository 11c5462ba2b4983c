"""The A* bound (gstl/planning/search_bound.py) alone, no clingo: how many expansions a task
needs, what one costs, where it goes.

    nice -n 10 /work/venv/bin/python tests/benchmarks/profile_search_bound.py \
        --tasks zenotravel/task07 sokoban/task04 --limit 60 [--profile] [--code DIR]

Per task: the search runs in slices of work until a goal state is popped, the open list is
empty, or ``--limit`` seconds pass; printed are the expansions, the states evaluated (LM-cut
calls), the work units, seconds, microseconds per expansion and per work unit, and the bound
reached. ``--profile`` adds cProfile's top functions (cumulative and own time). Each task runs
in its own subprocess (``--code`` on its PYTHONPATH: a frozen copy of the code to compare).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
from pathlib import Path

BENCH = Path("/work/shared/benchmarks/pddl")
ROOT = Path(__file__).resolve().parents[2]


def domain_file(folder: Path, task: Path) -> Path:
    own = folder / task.name.replace("task", "domain")
    return own if own.is_file() else folder / "domain.pddl"


def measure(spec: str, limit: float, profile: bool, slice_work: float) -> dict:
    """Run the search on one task (``domain/taskNN``) until it ends or ``limit`` seconds."""
    import cProfile
    import io
    import pstats
    import time

    from gstl.pddl.importer import import_pddl
    from gstl.planning.search_bound import BoundSearch

    domain, name = spec.split("/")
    task = BENCH / domain / f"{name}.pddl"
    grounded = import_pddl(domain_file(BENCH / domain, task), task)
    profiler = cProfile.Profile() if profile else None
    start = time.perf_counter()
    if profiler:
        profiler.enable()
    search = BoundSearch(grounded.theory, grounded.problem)
    evaluated = 0
    while (search.plan is None and not search.exhausted
           and time.perf_counter() - start < limit):
        search.run(slice_work)
    seconds = time.perf_counter() - start
    if profiler:
        profiler.disable()
    evaluated = len(search.g)
    row = {"task": spec, "actions": len(grounded.theory.actions),
           "terms": len(search.lmcut.task.id), "expanded": search.expanded,
           "states": evaluated, "work": search.work, "seconds": round(seconds, 2),
           "us_per_expansion": round(1e6 * seconds / max(1, search.expanded), 1),
           "us_per_unit": round(1e6 * seconds / max(1, search.work), 4),
           "bound": search.bound, "solved": search.plan is not None,
           "h0": search.lmcut.value(search.lmcut.ids(grounded.problem.init))}
    if profiler:
        out = io.StringIO()
        stats = pstats.Stats(profiler, stream=out)
        stats.sort_stats("tottime").print_stats(12)
        row["profile"] = out.getvalue()
    return row


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", required=True, help="domain/taskNN ...")
    parser.add_argument("--limit", type=float, default=60.0)
    parser.add_argument("--profile", action="store_true")
    parser.add_argument("--slice", type=float, default=2e5, help="work units per run() call")
    parser.add_argument("--code", type=Path, default=ROOT, help="the gstl code to import")
    parser.add_argument("--json", type=Path, help="write the rows here")
    parser.add_argument("--one", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    if args.one:
        print(json.dumps(measure(args.one, args.limit, args.profile, args.slice)))
        return 0
    rows = []
    for spec in args.tasks:
        env = {**os.environ, "PYTHONPATH": str(args.code.resolve())}
        cmd = [sys.executable, __file__, "--tasks", spec, "--one", spec, "--limit",
               str(args.limit), "--slice", str(args.slice)] + (["--profile"] if args.profile
                                                                 else [])
        done = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=args.code)
        if done.returncode:
            print(spec, "failed:", done.stderr[-2000:], flush=True)
            continue
        row = json.loads(done.stdout.strip().splitlines()[-1])
        rows.append(row)
        profile = row.pop("profile", None)
        print(" ".join(f"{k}={v}" for k, v in row.items()), flush=True)
        if profile:
            print(profile, flush=True)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
