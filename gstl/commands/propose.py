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

--semantics exists: parallel steps in the exists-step sense (encodings/exists_step.lp): a step's
actions run one by one in a fixed order, so far fewer steps are needed; the plan printed is that
linearisation (the default, forall, is GRAPHPLAN's: any order of a step runs, as the verifier
of `gstl plan` needs).

--satisficing: an anytime search, NOT OPTIMAL: a first valid plan fast, then shorter ones until
--time-limit (exists-steps, or with --semantics relaxed relaxed ones in the program without term
mutexes; horizons skipped ahead geometrically, then an action bound, see
gstl/planning/satisficing.py). Each plan is printed when found, with its time, after the
validator's simulation has checked it; the last one is the shortest found.

Examples:
  gstl propose asp/table_setting/domain.lp asp/table_setting/problem.lp --all --plot-graph graph.png
  gstl propose task.lp --satisficing --time-limit 30 --json
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "propose", help="propose candidate plans (planning graph + backward extraction)",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("domain", metavar="DOMAIN.lp", help="domain theory facts")
    parser.add_argument("problem", metavar="PROBLEM.lp", nargs="?",
                        help="problem facts (init, goal); optional when DOMAIN.lp holds them "
                             "too, as `gstl import-pddl -o` writes")
    parser.add_argument("--max-horizon", type=int, default=None, metavar="N",
                        help="give up after N action levels (default 20; 200 with "
                             "--satisficing)")
    parser.add_argument("--all", action="store_true",
                        help="every candidate at the minimal horizon")
    parser.add_argument("--sequential", action="store_true", help="one action per step")
    parser.add_argument("--search-bound", action="store_true",
                        help="--sequential only: horizons the solver leaves undecided alternate "
                             "with an A* search with LM-cut whose bound skips them "
                             "(gstl/planning/search_bound.py); faster where LM-cut is "
                             "informative (zenotravel), up to 4x slower where not (gripper)")
    parser.add_argument("--semantics", choices=("forall", "exists", "relaxed"), default=None,
                        help="parallel steps: forall (GRAPHPLAN's mutexes, the default) or "
                             "exists (a fixed order inside a step; the linearisation is "
                             "printed); --satisficing only: relaxed (exists-steps whose "
                             "actions may use what the earlier ones of the step add, in the "
                             "program without term mutexes)")
    parser.add_argument("--satisficing", action="store_true",
                        help="anytime, not optimal: a first plan fast, then shorter ones "
                             "until --time-limit; every plan printed with its time")
    parser.add_argument("--invariants", action="store_true",
                        help="--satisficing only: the program without term mutexes states the "
                             "task's at-most-one invariants (gstl/planning/invariants.py)")
    parser.add_argument("--no-greedy", action="store_true",
                        help="--satisficing only: no greedy best-first search (h^FF, "
                             "gstl/planning/greedy.py) beside the solver's programs")
    parser.add_argument("--time-limit", type=float, default=None, metavar="SECONDS",
                        help="--satisficing only: stop after SECONDS (default 60)")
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
    if args.max_horizon is None:
        args.max_horizon = 200 if args.satisficing else 20
    if args.max_horizon < 0:
        raise GstlError(f"--max-horizon must be 0 or more, found {args.max_horizon}")
    for flag, given in (("--time-limit", args.time_limit is not None),
                        ("--invariants", args.invariants),
                        ("--no-greedy", args.no_greedy),
                        ("--semantics relaxed", args.semantics == "relaxed")):
        if given and not args.satisficing:
            raise GstlError(f"{flag} needs --satisficing")
    if args.satisficing:
        for flag, given in (("--all", args.all), ("--sequential", args.sequential),
                            ("--plot-graph", args.plot_graph)):
            if given:
                raise GstlError(f"--satisficing cannot be combined with {flag}")
    if args.search_bound and not args.sequential:
        raise GstlError("--search-bound needs --sequential")
    if args.sequential and args.semantics == "exists":
        raise GstlError("--semantics exists is for parallel plans; --sequential has one "
                        "action per step")
    if args.plot_graph:
        check_output(args.plot_graph, [p for p in (args.domain, args.problem) if p])
    if args.plan_file:
        from gstl.planning.planfile import target_format

        check_output(args.plan_file, [p for p in (args.domain, args.problem) if p])
        plan_format = target_format(args.plan_file, args.plan_format, timed=False)
    theory, problem = load(args.domain, args.problem, trust=args.trust)
    if args.satisficing:
        return _satisficing(args, theory, problem,
                            plan_format if args.plan_file else None)
    proposer = Proposer(theory, problem, max_horizon=args.max_horizon,
                        extra_encodings=args.encoding, sequential=args.sequential,
                        trust=args.trust, threads=args.threads,
                        semantics=args.semantics or "forall", search_bound=args.search_bound)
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
    exists = args.semantics == "exists"
    if exists:   # the steps are not parallel: what runs is the linearisation, checked here
        from gstl.planning.validation import simulate_steps

        for cand in found:
            _, failures = simulate_steps(theory, problem, cand.linear_steps())
            if failures:
                raise RuntimeError("internal error: an exists-step plan does not linearise: "
                                   + failures[0].text())
    as_json = json.dumps({"horizon": found[0].horizon,
                          "semantics": "exists-step" if exists else "forall-step",
                          "candidates": [candidate_json(c) for c in found]}, indent=2)
    if args.plan_file:
        from gstl.planning.planfile import save_plan

        notes = [f"candidate 1 of {len(found)} at horizon {found[0].horizon} (the first "
                 "found; --plan-format json keeps all)"] if len(found) > 1 else []
        notes += [f"candidate {k}: {c}" for k, c in enumerate(found[1:], start=2)]
        steps = found[0].linear_steps() if exists else found[0].steps
        save_plan(args.plan_file, plan_format, theory, steps, json_text=as_json, notes=notes)
    if args.json:
        print(as_json)
        return 0
    label = "candidates" if args.all else "first candidate"
    kind = (" exists-steps (each step runs in the order shown)" if exists else "")
    print(f"{label} at the minimal horizon {found[0].horizon}{kind} "
          f"({len(found)} plan{'s' if len(found) != 1 else ''}):")
    for number, cand in enumerate(found, start=1):
        print(f"  {number}. {cand}")
    return 0


def _satisficing(args: argparse.Namespace, theory, problem, plan_format: str | None) -> int:
    """The anytime search: one line per plan as it is found (JSON lines with --json), then the
    shortest plan and why the search stopped; NOT OPTIMAL unless the search proved it."""
    from gstl.planning.satisficing import DEFAULT_SEMANTICS, Satisficer
    from gstl.planning.validation import pddl_source

    limit = 60.0 if args.time_limit is None else args.time_limit
    search = Satisficer(theory, problem, time_limit=limit,
                        max_horizon=args.max_horizon,
                        semantics=args.semantics or DEFAULT_SEMANTICS,
                        invariants=args.invariants, greedy=not args.no_greedy,
                        threads=args.threads, trust=args.trust, extra_encodings=args.encoding)
    found = []
    for number, plan in enumerate(search.plans(), start=1):
        found.append(plan)
        if args.json:
            print(json.dumps({"plan": number, **plan.to_json()}), flush=True)
        else:
            print(f"plan {number}: {plan.length} action(s), found at {plan.seconds:.2f} s "
                  f"(solver: {plan.horizon} step(s), {plan.solver_length} action(s) before "
                  "elimination), valid", flush=True)
    if not found:
        why = {"no plan": "none exists: the planning graph levels off before the goals "
                          "appear together",
               "time limit": f"none found within {limit:g} s (not a proof that none exists)"}
        raise NoPlan(f"no plan for goal(s) {', '.join(sorted(problem.goal))}: "
                     + why.get(search.stopped or "",
                               f"none within {args.max_horizon} step(s)"), [])
    best = found[-1]
    pddl = pddl_source(theory)
    pddl_valid = None
    if pddl is not None:
        from gstl.pddl.importer import pddl_actions
        from gstl.pddl.validate import validate_steps

        verdict = validate_steps(pddl[0], pddl[1], [[a] for a in best.actions],
                                 pddl_actions(theory))
        if not verdict.valid:
            raise RuntimeError("internal error: unified-planning's validator rejects the "
                               f"satisficing plan: {verdict.reason}")
        pddl_valid = True
    optimal = ("proved optimal (no shorter plan exists)" if search.proved_optimal
               else f"not proven optimal (stopped: {search.stopped})")
    summary = {"best": best.length, "plans": len(found), "proved_optimal":
               search.proved_optimal, "stopped": search.stopped, "pddl_valid": pddl_valid,
               "actions": list(best.actions)}
    if plan_format is not None:
        from gstl.planning.planfile import save_plan

        save_plan(args.plan_file, plan_format, theory, [[a] for a in best.actions],
                  json_text=json.dumps(summary, indent=2),
                  notes=[f"satisficing plan, {best.length} actions, {optimal}"])
    if args.json:
        print(json.dumps({"summary": True, **summary}))
        return 0
    print(f"shortest plan found: {best.length} action(s), {optimal}"
          + (", checked by unified-planning" if pddl_valid else "") + ":")
    for k, action in enumerate(best.actions, start=1):
        print(f"  {k}. {action}")
    return 0
