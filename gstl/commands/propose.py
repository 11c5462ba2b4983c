"""``gstl propose``: candidate plans from the planning graph (the proposer alone, no timing)."""

from __future__ import annotations

import argparse
import json

from gstl.errors import GstlError, NoPlan, check_output
from gstl.planning.proposer import Candidate, Proposer
from gstl.theory import load

DESCRIPTION = """\
Expand the planning graph of DOMAIN.lp for PROBLEM.lp level by level (term and action mutexes,
no-op persistence) and extract plans backward from the goals, with clingo. Prints the first
candidate at the minimal horizon, or every one with --all. Exit 1 when there is no plan (the
reasons name the goal terms), 2 on bad input.

Example:
  gstl propose asp/table_setting/domain.lp asp/table_setting/problem.lp --all --plot-graph graph.png
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "propose", help="propose candidate plans (planning graph + backward extraction)",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("domain", metavar="DOMAIN.lp", help="domain theory facts")
    parser.add_argument("problem", metavar="PROBLEM.lp", nargs="?",
                        help="problem facts (init, goal); optional when DOMAIN.lp holds them "
                             "too, as `gstl import-pddl -o` writes")
    parser.add_argument("--max-horizon", type=int, default=20, metavar="N",
                        help="give up after N action levels (default 20)")
    parser.add_argument("--all", action="store_true",
                        help="every candidate at the minimal horizon")
    parser.add_argument("--sequential", action="store_true", help="one action per step")
    parser.add_argument("--threads", type=int, default=1, metavar="N",
                        help="N competing clasp solvers (faster on hard tasks; the first "
                             "candidate may then vary from run to run)")
    parser.add_argument("--encoding", action="append", default=[], metavar="EXTRA.lp",
                        help="extra rules (domain rules, constraints); repeatable")
    parser.add_argument("--plot-graph", metavar="FILE.png",
                        help="draw the planning graph with its mutex links")
    parser.add_argument("--graph", dest="plot_graph", help=argparse.SUPPRESS)
    parser.add_argument("--no-mutex", action="store_true",
                        help="leave the mutex links out of the --plot-graph drawing")
    parser.add_argument("--json", action="store_true", help="print JSON")
    parser.add_argument("--plan-file", metavar="FILE",
                        help="also write the candidate(s) to FILE (only when there is one)")
    parser.add_argument("--plan-format", choices=("ipc", "json"),
                        help="FILE's format: ipc ((op args) lines; with --all the first "
                             "candidate, the others named in a comment) or json (what --json "
                             "prints); default from the suffix: .ipc/.plan/.soln/.sol ipc, "
                             "else json. No pddl21: the proposer has no times")
    parser.add_argument("--trust", action="store_true",
                        help="allow #include of files inside the including file's folder "
                             "(read by the same reader, same rules); nothing more: never "
                             "#script or any other directive")
    parser.set_defaults(func=run)


def candidate_json(cand: Candidate) -> dict:
    return {"horizon": cand.horizon, "steps": [sorted(s) for s in cand.steps],
            "actions": list(cand.actions())}


def run(args: argparse.Namespace) -> int:
    if args.max_horizon < 0:
        raise GstlError(f"--max-horizon must be 0 or more, found {args.max_horizon}")
    if args.plot_graph:
        check_output(args.plot_graph, [p for p in (args.domain, args.problem) if p])
    if args.plan_file:
        from gstl.planning.planfile import target_format

        check_output(args.plan_file, [p for p in (args.domain, args.problem) if p])
        plan_format = target_format(args.plan_file, args.plan_format, timed=False)
    theory, problem = load(args.domain, args.problem, trust=args.trust)
    proposer = Proposer(theory, problem, max_horizon=args.max_horizon,
                        extra_encodings=args.encoding, sequential=args.sequential,
                        trust=args.trust, threads=args.threads)
    if args.all:
        found = proposer.all_minimal()
    else:
        first = proposer.first()
        found = [first] if first is not None else []
    if args.plot_graph:
        from gstl.planning.graph_plot import draw_planning_graph

        graph = proposer.graph(found[0].horizon if found else None)
        draw_planning_graph(graph, args.plot_graph, plans=found, no_mutex=args.no_mutex)
    if not found:
        raise NoPlan(f"no plan for goal(s) {', '.join(sorted(problem.goal))} "
                     f"within {args.max_horizon} step(s)", proposer.explain())
    as_json = json.dumps({"horizon": found[0].horizon,
                          "candidates": [candidate_json(c) for c in found]}, indent=2)
    if args.plan_file:
        from gstl.planning.planfile import save_plan

        notes = [f"candidate 1 of {len(found)} at horizon {found[0].horizon} (the first "
                 "found; --plan-format json keeps all)"] if len(found) > 1 else []
        notes += [f"candidate {k}: {c}" for k, c in enumerate(found[1:], start=2)]
        save_plan(args.plan_file, plan_format, theory, found[0].steps, json_text=as_json,
                  notes=notes)
    if args.json:
        print(as_json)
        return 0
    label = "candidates" if args.all else "first candidate"
    print(f"{label} at the minimal horizon {found[0].horizon} "
          f"({len(found)} plan{'s' if len(found) != 1 else ''}):")
    for number, cand in enumerate(found, start=1):
        print(f"  {number}. {cand}")
    return 0
