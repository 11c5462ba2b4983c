"""The proposer on IPC STRIPS tasks against Fast Downward and pyperplan, in the same run.

    nice -n 10 /work/venv/bin/python tests/benchmarks/bench_pddl.py --tasks 10 --limit 60
    nice -n 10 /work/venv/bin/python tests/benchmarks/bench_pddl.py --domains rovers --tasks 5
    # domains nobody here tuned for: a folder of domain folders
    ... bench_pddl.py --root /path/to/ipc --domains parking mystery --planners fd-opt gstl-seq
    # in parts, on a frozen copy of the code, then one table:
    ... bench_pddl.py --tasks 1-5 --code /tmp/copy --json a.json; ... --tasks 6-10 --json b.json
    ... bench_pddl.py --report a.json b.json
    # in parts by planners (fd-opt ... gstl-par, then gstl-sat): --report joins a task's rows

For each shared domain (``/work/shared/benchmarks/pddl``; psr-small has one domain file per task)
and its first ``--tasks`` tasks, every planner runs in its own subprocess, killed at ``--limit``
seconds:

- ``fd-opt``: Fast Downward A* with LM-cut (up-fast-downward's ``fast-downward-opt``; FD reads
  the task as gstl does, ``either`` types compiled away by :mod:`gstl.pddl.either`);
- ``fd-lama``: Fast Downward's ``lama-first`` alias (``fast-downward`` engine);
- ``pp-bfs``: pyperplan breadth-first search (optimal length);
- ``gstl-main``: gstl sequential mode from ``--baseline`` (default /work/main: today's code,
  imported by the worker through PYTHONPATH), the "no domain worse than today" column;
- ``gstl-seq``: gstl sequential (optimal) mode of this checkout;
- ``gstl-par``: gstl parallel mode (GRAPHPLAN steps; printed steps:actions);
- ``gstl-sat``: gstl ``--satisficing`` (anytime; ``n/a`` until the proposer offers it, see
  ``satisficing_plan``); its time is the first plan's, its length the best within the limit;
- ``gstl-seq-search`` (extra): ``gstl-seq`` with the A* bound (``--search-bound``);
- ``gstl-sat-main`` (extra): the same from ``--baseline``, old against new satisficing in one run;
- ``gstl-sat-relaxed`` (extra): ``gstl-sat`` with ``--semantics relaxed`` (relaxed exists-steps in
  the program without term mutexes), against the default in one run.

gstl planners read the facts of ``gstl import-pddl`` (the import is timed apart, once per task);
every plan they return is checked against the PDDL by unified-planning's validator, in this
process after the worker ends (not timed): an invalid plan is reported as ``INVALID``. Times
are wall-clock inside the subprocess from reading the task to the plan (interpreter start-up
and library imports excluded); FD's include its own translation. Once a planner fails a task of
a domain, its larger tasks are skipped (``skip``), unless ``--no-skip``.

Printed: one row per task (plan length / seconds), then per domain the coverage of each planner,
the geometric mean of the time ratio gstl / fd-opt over the tasks both solve, the ratio of
gstl-seq to gstl-main, and the satisficing plan length over the optimal one, against the goals
of issue 16: gstl-seq coverage >= fd-opt and geo-mean ratio <= 2; gstl-sat coverage >= fd-lama
and length <= 1.5x optimal; gstl-seq no worse than gstl-main (coverage, and geo-mean ratio <= 1
within noise: the machine is shared, ratios in one run are what count).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
import tempfile
import time
from pathlib import Path

from worker import run_worker  # sibling module: benchmarks run as scripts

from gstl.errors import GstlError

BENCH = Path("/work/shared/benchmarks/pddl")
DOMAINS = ("blocks", "gripper", "logistics", "miconic", "rovers", "satellite", "sokoban",
           "transport", "zenotravel", "psr-small")
PLANNERS = ("fd-opt", "fd-lama", "pp-bfs", "gstl-main", "gstl-seq", "gstl-par", "gstl-sat")
EXTRA = ("pp-gbf", "gstl-seq-t2", "gstl-seq-search", "gstl-sat-main", "gstl-sat-relaxed")
#: sequential-optimal planners: their lengths must agree
OPTIMAL = ("fd-opt", "pp-bfs", "gstl-main", "gstl-seq", "gstl-seq-t2", "gstl-seq-search")


class NotAvailable(Exception):
    """The gstl code under test has no such mode yet."""


class NoPlanWithinLimit(Exception):
    """The satisficing search stopped at its time limit without a plan: no proof that none
    exists (reported as a timeout, not as "noplan")."""


# --------------------------------------------------------------------------- workers


def join_rows(parts) -> list[dict]:
    """The rows of several --json files as one: parts split by tasks follow each other, and
    parts split by planners (the same task run by other planners) join into one row."""
    rows: dict[tuple[str, str], dict] = {}
    for part in parts:
        for row in part:
            key = (row["domain"], row["task"])
            if key in rows:
                rows[key]["results"].update(row["results"])
            else:
                rows[key] = {**row, "results": dict(row["results"])}
    return list(rows.values())


def domain_file(folder: Path, task: Path) -> Path:
    """psr-small pairs domainNN.pddl with taskNN.pddl; the others share domain.pddl."""
    own = folder / task.name.replace("task", "domain")
    return own if own != task and own.is_file() else folder / "domain.pddl"


def satisficing_plan(theory, problem, limit: float, max_horizon: int, on_plan=None,
                     semantics: str | None = None):
    """The anytime satisficing mode (issue 16, h16b): ``(seconds to the first plan, best plan
    within the limit)``; ``on_plan(first, best)`` after each better plan. Raises NotAvailable
    while the proposer has no ``satisficing`` option; adapt this one function to its interface
    when it lands."""
    import inspect

    from gstl.planning.proposer import Proposer

    if "satisficing" not in inspect.signature(Proposer).parameters:
        raise NotAvailable
    start = time.perf_counter()
    proposer = Proposer(theory, problem, max_horizon=max_horizon, satisficing=True,
                        time_limit=limit, semantics=semantics)
    # the search's clock starts at candidates(): the setup above is part of the limit too
    proposer.time_limit = max(limit - (time.perf_counter() - start), 1.0)
    first, best = None, None
    for cand in proposer.candidates():
        first = first or time.perf_counter() - start
        if best is None or len(cand.actions()) < len(best.actions()):
            best = cand
            if on_plan is not None:
                on_plan(first, best)
        if time.perf_counter() - start > limit:
            break
    if best is None and getattr(getattr(proposer, "satisficer", None), "stopped",
                                "time limit") == "time limit":
        raise NoPlanWithinLimit
    return first, best


def _result(elapsed: float, cand) -> dict:
    return {"status": "ok", "time": elapsed, "length": len(cand.actions()),
            "steps": cand.horizon, "plan": [sorted(step) for step in cand.steps]}


def work(planner: str, domain: str, task: str, facts: str, max_horizon: int,
         limit: float) -> dict:
    """Run one planner on one task in this (sub)process; return length, steps and time."""
    if planner.startswith("gstl"):
        from gstl.planning.proposer import Proposer
        from gstl.theory import load

        start = time.perf_counter()
        theory, problem = load(facts)
        if planner.startswith("gstl-sat"):
            try:
                # the worker is killed at the limit, so the anytime search gets what is left of
                # it after reading the task (a plan found after 3 s was lost when reading and
                # the full 0.9 * limit overran the limit on a loaded machine)
                read = time.perf_counter() - start

                def found(first: float, best) -> None:
                    # each better plan as it comes: a worker killed at the limit (a level
                    # grounding past it) keeps what it found (transport05: a plan at 0.9 s was
                    # lost as "timeout"); run_worker reads the last line
                    print(json.dumps(_result(first + read, best)), flush=True)

                elapsed, cand = satisficing_plan(theory, problem, max(0.9 * limit - read, 1.0),
                                                 max_horizon, on_plan=found,
                                                 semantics="relaxed" if planner.endswith(
                                                     "-relaxed") else None)
                if elapsed is not None:      # from reading the task, as for the other modes
                    elapsed += read
            except NotAvailable:
                return {"status": "n/a"}
            except NoPlanWithinLimit:
                return {"status": "timeout"}
        else:
            cand = Proposer(theory, problem, max_horizon=max_horizon,
                            sequential=planner != "gstl-par",
                            threads=2 if planner.endswith("-t2") else 1,
                            # (a baseline older than the A* bound has no such argument)
                            **({"search_bound": True} if planner.endswith("-search")
                               else {})).first()
            elapsed = time.perf_counter() - start
        if cand is None:
            return {"status": "noplan", "time": elapsed}
        return _result(elapsed, cand)
    if planner.startswith("fd"):
        from unified_planning.shortcuts import OneshotPlanner, get_environment

        from gstl.pddl.importer import read_pddl  # either types compiled away, as gstl reads them

        get_environment().credits_stream = None
        start = time.perf_counter()
        problem = read_pddl(domain, task)
        if planner == "fd-opt":
            engine = OneshotPlanner(name="fast-downward-opt")
        else:
            engine = OneshotPlanner(name="fast-downward",
                                    params={"fast_downward_alias": "lama-first"})
        with engine:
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
        max_horizon: int, code: dict[str, str], actions: dict[str, str]) -> dict:
    """One planner in a subprocess, killed at the limit (gstl-main on the baseline's code); a
    gstl plan is then checked here against the PDDL (``actions``: fact name -> PDDL text)."""
    if planner.startswith("gstl-sat") and not code["sat-main" if planner == "gstl-sat-main"
                                                   else "sat"]:
        return {"status": "n/a"}
    baseline = planner in ("gstl-main", "gstl-sat-main")
    result = run_worker(__file__, [planner, str(domain), str(task), str(facts),
                                   str(max_horizon), str(limit)], limit,
                        pythonpath=code["main"] if baseline else code["seq"])
    if result.get("status") == "ok" and result["time"] > limit:
        return {"status": "timeout"}
    if result.get("status") == "ok" and "plan" in result:
        from gstl.pddl.validate import validate_steps

        verdict = validate_steps(domain, task, result.pop("plan"), actions)
        if not verdict.valid:
            return {"status": "INVALID", "error": verdict.reason}
    return result


def has_satisficing(code: str) -> bool:
    """Whether the checkout's Proposer offers ``satisficing`` (asked in a subprocess, so that
    this process's own gstl is not the one asked)."""
    import subprocess

    probe = ("import inspect; from gstl.planning.proposer import Proposer; "
             "print('satisficing' in inspect.signature(Proposer).parameters)")
    # cwd: ``python -c`` puts the working directory first on sys.path, before PYTHONPATH
    out = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                         env={**os.environ, "PYTHONPATH": code}, cwd=code)
    return out.stdout.strip() == "True"


def import_task(domain: Path, task: Path, out: Path):
    """Seconds, and the grounded task (its ``actions`` map fact names to PDDL texts)."""
    from gstl.pddl.importer import import_pddl, write_facts

    start = time.perf_counter()
    grounded = import_pddl(domain, task)
    write_facts(grounded, out)
    return time.perf_counter() - start, grounded


# --------------------------------------------------------------------------- report


def cell(result: dict, planner: str) -> str:
    if result["status"] != "ok":
        return result["status"]
    if planner == "gstl-par":
        return f"{result['steps']}:{result['length']}/{result['time']:.2f}"
    return f"{result['length']}/{result['time']:.2f}"


def natural(path: Path) -> list:
    """task2 before task10, instance-9 before instance-10."""
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", path.name)]


def task_files(folder: Path) -> list[Path]:
    """A domain folder's tasks: every ``.pddl`` file but its domain files, in natural order."""
    return sorted((p for p in folder.glob("*.pddl") if not p.name.startswith("domain")),
                  key=natural)


def task_range(text: str) -> tuple[int, int]:
    """``N`` (tasks 1..N) or ``A-B``."""
    first, _, last = text.partition("-")
    return (int(first), int(last)) if last else (1, int(first))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=task_range, default=(1, 10),
                        help="the first N tasks of each domain, or tasks A-B (1-based)")
    parser.add_argument("--limit", type=float, default=60.0, help="seconds per planner and task")
    parser.add_argument("--root", type=Path, default=BENCH,
                        help="folder of domain folders (default: the shared benchmarks); a "
                        "domain folder holds domain.pddl (or domainN.pddl beside taskN.pddl) "
                        "and its tasks")
    parser.add_argument("--domains", nargs="*", metavar="DOMAIN",
                        help="domain folders under --root (default: the shared ten, or every "
                        "folder of another --root)")
    parser.add_argument("--planners", nargs="*", default=list(PLANNERS),
                        choices=PLANNERS + EXTRA, metavar="PLANNER")
    parser.add_argument("--baseline", default="/work/main",
                        help="checkout whose gstl runs as gstl-main")
    parser.add_argument("--code", default=str(Path(__file__).resolve().parents[2]),
                        help="checkout whose gstl runs as gstl-seq, -par, -sat (default: this "
                        "one; a copy keeps edits made during a long run out of it)")
    parser.add_argument("--max-horizon", type=int, default=300)
    parser.add_argument("--no-skip", action="store_true",
                        help="run larger tasks even after a planner failed a smaller one")
    parser.add_argument("--skip-from", nargs="*", default=[], metavar="JSON",
                        help="earlier parts of this run: a planner that failed a task of a "
                        "domain there is skipped on that domain here")
    parser.add_argument("--json", help="also write all results here (after every task)")
    parser.add_argument("--report", nargs="+", metavar="JSON",
                        help="only print the tables of earlier runs' --json files (joined)")
    args = parser.parse_args()
    if args.report:
        rows = join_rows(json.loads(Path(path).read_text()) for path in args.report)
        planners = [p for p in PLANNERS + EXTRA if any(p in r["results"] for r in rows)]
        domains = list(dict.fromkeys(r["domain"] for r in rows))
        print(header(planners))
        for row in rows:
            print(format_row(row, planners))
        print()
        print(summary(rows, planners, domains))
        return 0

    if args.domains is None:
        args.domains = (list(DOMAINS) if args.root == BENCH else
                        sorted(p.name for p in args.root.iterdir() if p.is_dir()))
    for domain in args.domains:
        if not task_files(args.root / domain):
            parser.error(f"{args.root / domain}: no PDDL tasks there")
    code = {"main": args.baseline, "seq": args.code, "sat": has_satisficing(args.code),
            "sat-main": "gstl-sat-main" in args.planners and has_satisficing(args.baseline)}
    rows = []
    print(header(args.planners), flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        # Warm up: library imports and engine discovery are not the import's own cost.
        warm = task_files(args.root / args.domains[0])[0]
        try:
            import_task(domain_file(warm.parent, warm), warm, Path(tmp) / "w.lp")
        except GstlError:
            pass  # reported with its task below
        for domain in args.domains:
            folder = args.root / domain
            tasks = task_files(folder)[args.tasks[0] - 1: args.tasks[1]]
            failed = {p for path in args.skip_from for r in json.loads(Path(path).read_text())
                      if r["domain"] == domain
                      for p, result in r["results"].items()
                      if result["status"] not in ("ok", "n/a")}
            for task in tasks:
                facts = Path(tmp) / f"{domain}-{task.stem}.lp"
                dom = domain_file(folder, task)
                try:
                    seconds, grounded = import_task(dom, task, facts)
                except GstlError as error:   # gstl cannot read the task: the others still run
                    print(f"{domain}/{task.stem}: gstl import-pddl: {error}", flush=True)
                    seconds, grounded = float("nan"), None
                row = {"domain": domain, "task": task.stem, "import": seconds,
                       "terms": len(grounded.theory.terms) if grounded else 0,
                       "actions": len(grounded.theory.actions) if grounded else 0,
                       "results": {}}
                for planner in args.planners:
                    if grounded is None and planner.startswith("gstl"):
                        result = {"status": "noimport"}
                    elif planner in failed and not args.no_skip:
                        result = {"status": "skip"}
                    else:
                        result = run(planner, dom, task, facts, args.limit, args.max_horizon,
                                     code, dict(grounded.actions) if grounded else {})
                    if result["status"] not in ("ok", "n/a"):
                        failed.add(planner)
                    row["results"][planner] = result
                rows.append(row)
                print(format_row(row, args.planners), flush=True)
                if args.json:
                    Path(args.json).write_text(json.dumps(rows, indent=1))
    print()
    print(summary(rows, args.planners, args.domains))
    return 0


def header(planners: list[str]) -> str:
    return f"{'task':<17}{'import':>7}{'terms':>6}{'acts':>6}" + "".join(
        f"{p:>14}" for p in planners)


def format_row(row: dict, planners: list[str]) -> str:
    line = (f"{row['domain'] + '/' + row['task']:<17}{row['import']:>7.2f}{row['terms']:>6}"
            f"{row['actions']:>6}" + "".join(f"{cell(row['results'][p], p):>14}"
                                              for p in planners))
    lengths = {row["results"][p].get("length") for p in OPTIMAL
               if p in planners and row["results"][p]["status"] == "ok"}
    if len(lengths) > 1:
        line += "   <- optimal lengths differ!"
    return line


def geo_ratio(mine: list[dict], a: str, b: str) -> tuple[float, int] | None:
    """Geometric mean of time(a) / time(b) over the tasks both solve, and their number."""
    ratios = [r["results"][a]["time"] / max(r["results"][b]["time"], 1e-3) for r in mine
              if r["results"][a]["status"] == "ok" and r["results"][b]["status"] == "ok"]
    if not ratios:
        return None
    return math.exp(sum(map(math.log, ratios)) / len(ratios)), len(ratios)


def optimal_length(row: dict) -> int | None:
    for p in OPTIMAL:
        result = row["results"].get(p)
        if result and result["status"] == "ok":
            return result["length"]
    return None


def _ratio_label(a: str, b: str) -> str:
    return a.removeprefix("gstl-") + "/" + b.removeprefix("gstl-")


def _ratio_width(a: str, b: str) -> int:
    return max(14, len(_ratio_label(a, b)) + 1)


def summary(rows: list[dict], planners: list[str], domains: list[str]) -> str:
    ratios = [(a, b) for a, b in (("gstl-seq", "fd-opt"), ("gstl-main", "fd-opt"),
                                  ("gstl-seq", "gstl-main"), ("gstl-par", "fd-opt"),
                                  ("gstl-sat", "fd-lama"), ("gstl-sat", "gstl-sat-main"),
                                  ("gstl-sat-relaxed", "gstl-sat"))
              if a in planners and b in planners]
    sats = ["gstl-sat"] + (["gstl-sat-main"] if "gstl-sat-main" in planners else [])
    out = ["coverage (solved/tasks); time ratios: geometric mean over the tasks both solve (n); "
           "sat/opt: gstl-sat plan length over the optimal one (mean, worst; sat-main/opt the "
           "baseline's)",
           f"{'domain':<11}" + "".join(f"{p:>{max(10, len(p) + 1)}}" for p in planners)
           + "".join(f"{_ratio_label(a, b):>{_ratio_width(a, b)}}" for a, b in ratios)
           + "".join(f"{s.removeprefix('gstl-') + '/opt':>13}" for s in sats) + "  goals"]
    for domain in domains:
        mine = [r for r in rows if r["domain"] == domain]
        if not mine:
            continue
        solved = {p: sum(r["results"][p]["status"] == "ok" for r in mine) for p in planners}
        cells, geo = [], {}
        for a, b in ratios:
            value = geo_ratio(mine, a, b)
            geo[a, b] = value[0] if value else None
            cell = f"{value[0]:.2f} ({value[1]:>2})" if value else "-"
            cells.append(f"{cell:>{_ratio_width(a, b)}}")
        lengths: list[float] = []
        for sat in sats:
            found = [r["results"][sat]["length"] / optimal_length(r) for r in mine
                     if sat in planners and r["results"][sat]["status"] == "ok"
                     and optimal_length(r)]
            lengths = lengths or found
            cells.append(f"{sum(found) / len(found):>7.2f} {max(found):>5.2f}" if found
                         else f"{'-':>13}")
        goals = []
        if all(r["results"].get(p, {}).get("status") == "noimport"
               for r in mine for p in planners if p.startswith("gstl")):
            goals.append("gstl cannot import the domain")
        elif "gstl-seq" in planners and "fd-opt" in planners:
            ok = solved["gstl-seq"] >= solved["fd-opt"] and (
                geo["gstl-seq", "fd-opt"] is None or geo["gstl-seq", "fd-opt"] <= 2)
            goals.append("seq ok" if ok else "seq SHORT")
        if goals[:1] == ["gstl cannot import the domain"]:
            pass
        elif "gstl-seq" in planners and "gstl-main" in planners:
            ok = solved["gstl-seq"] >= solved["gstl-main"]
            goals.append("vs-main ok" if ok else "vs-main WORSE")
        if goals[:1] == ["gstl cannot import the domain"]:
            pass
        elif "gstl-sat" in planners and "fd-lama" in planners:
            if any(r["results"]["gstl-sat"]["status"] == "n/a" for r in mine):
                goals.append("sat n/a")
            else:
                ok = solved["gstl-sat"] >= solved["fd-lama"] and all(x <= 1.5 for x in lengths)
                goals.append("sat ok" if ok else "sat SHORT")
        out.append(f"{domain:<11}" + "".join(f"{solved[p]:>{max(7, len(p) - 2)}}/{len(mine):<2}"
                                             for p in planners)
                   + "".join(cells) + "  " + ", ".join(goals))
    return "\n".join(out)


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        _, _, planner, domain, task, facts, horizon, limit = sys.argv
        os.environ.setdefault("PYTHONWARNINGS", "ignore")
        print(json.dumps(work(planner, domain, task, facts, int(horizon), float(limit))))
        sys.exit(0)
    sys.exit(main())
