"""``gstl plan``: the proposer ⇄ verifier loop, from a task to a timed, verified plan."""

from __future__ import annotations

import argparse
import json
import sys
from fractions import Fraction
from pathlib import Path

from gstl.errors import GstlError, check_output

DESCRIPTION = """\
Plan for PROBLEM.lp with the actions of DOMAIN.lp: the proposer (clingo) offers candidate
orders, minimal horizon first; the verifier schedules each one with pySMT (every term
occurrence's interval, the minimal makespan) and checks the spatial layout of every stretch with
PySAT. A failed candidate goes back to the proposer as a nogood. The task psi (--task, or a
task("psi") fact of PROBLEM.lp; default <>_[0,deadline] (goals)) gives the proposer its goals and
the verifier its deadline. Prints a one-line answer, then the timeline or one line per
candidate (-v: each candidate's reasons; --json: everything); exit 0 with a plan, 1 infeasible
/ no plan, 2 on bad input.

Example:
  gstl plan asp/table_setting/domain.lp asp/table_setting/problem.lp \\
      --durations asp/table_setting/slow_plate.lp --all --plot-gantt plan.png
  gstl plan asp/table_setting/domain.lp asp/table_setting/problem.lp \\
      --task "<>_[0,30] (s1star & s3star) & []_[0,30] !s2star"
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "plan", help="plan and verify: timed schedule with pySMT, layout with PySAT",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("domain", metavar="DOMAIN.lp", help="domain theory facts")
    parser.add_argument("problem", metavar="PROBLEM.lp", nargs="?",
                        help="problem facts (init, goal, deadline); optional when DOMAIN.lp "
                             "holds them too")
    parser.add_argument("--deadline", metavar="T", help="deadline (overrides deadline/1)")
    parser.add_argument("--durations", metavar="FILE",
                        help="duration(A, Min, Max) facts overriding the domain's; a duration "
                             "given here is both overlaps of A (the paper's timing model) and "
                             "replaces A's learned overlap/hand_duration bounds")
    parser.add_argument("--task", metavar="TEXT",
                        help='task psi over term names: <>_[a,b] (goals), optionally & '
                             '[]_[c,d] s (maintain s) or & []_[c,d] !s, e.g. '
                             '"<>_[0,40] (s1star & s2star)"; its goals and deadline replace '
                             "the problem's")
    parser.add_argument("--deadline-reading", choices=("makespan", "psi"), default="makespan",
                        help="what the deadline bounds: makespan (default: the goals hold and "
                             "every action has ended by it) or psi (only the goals, as in the "
                             "paper's psi = <>_[0,40] (goals))")
    parser.add_argument("--time-step", metavar="S", default="1",
                        help="the timing model's step: strict < and the effect's extension "
                             "beyond the hand term (default 1 time unit; e.g. 1/30 for a theory "
                             "mined in seconds from 30 fps video)")
    parser.add_argument("-v", "--verbose", action="store_true",
                        help="print every failed candidate's reasons")
    parser.add_argument("--max-horizon", type=int, default=20, metavar="N",
                        help="give up after N action levels (default 20)")
    parser.add_argument("--encoding", action="append", default=[], metavar="EXTRA.lp",
                        help="extra proposer rules; repeatable")
    parser.add_argument("--smt-solver", default="z3", metavar="NAME",
                        help="pySMT solver (default z3)")
    parser.add_argument("--sat-solver", default="cadical153", metavar="NAME",
                        help="PySAT solver (default cadical153)")
    parser.add_argument("--all", action="store_true",
                        help="verify every candidate of the minimal horizon; keep the best")
    parser.add_argument("--sequential", action="store_true", help="one action per step")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--plot-gantt", metavar="FILE.png",
                        help="draw the schedule as a Gantt chart (.png, .svg or .pdf)")
    parser.add_argument("--gantt", dest="plot_gantt", help=argparse.SUPPRESS)
    parser.add_argument("--show-empty", action="store_true",
                        help="draw the *_empty term rows in the --plot-gantt chart too")
    parser.add_argument("--plan-file", metavar="FILE",
                        help="also write the plan to FILE (only when there is one)")
    parser.add_argument("--plan-format", choices=("ipc", "pddl21", "json"),
                        help="FILE's format: ipc ((op args) lines), pddl21 ('start: (op) "
                             "[length]' of each hand term) or json (what --json prints); "
                             "default from the suffix: .ipc/.plan/.soln/.sol ipc, "
                             ".pddl21/.tplan pddl21, else json")
    parser.add_argument("--trust", action="store_true",
                        help="allow #include of files inside the including file's folder "
                             "(read by the same reader, same rules); nothing more: never "
                             "#script or any other directive")
    parser.set_defaults(func=run)


def parse_number(text: str, what: str, file: str | None = None) -> int | Fraction:
    """A non-negative number from the command line or a fact file."""
    try:
        value = Fraction(text.strip())
    except (ValueError, ZeroDivisionError):
        raise GstlError(f"{what} must be a number, found {text!r}", file=file) from None
    if value < 0:
        raise GstlError(f"{what} must not be negative, found {text}", file=file)
    return int(value) if value.denominator == 1 else value


def run(args: argparse.Namespace) -> int:
    from gstl.planning.loop import Planner
    from gstl.theory import load, load_durations

    if args.max_horizon < 0:
        raise GstlError(f"--max-horizon must be 0 or more, found {args.max_horizon}")
    deadline = None if args.deadline is None else parse_number(args.deadline, "--deadline")
    time_step = parse_number(args.time_step, "--time-step")
    if time_step == 0:
        raise GstlError("--time-step must be positive, found 0")
    if args.plot_gantt:
        if Path(args.plot_gantt).suffix.lower() not in (".png", ".svg", ".pdf"):
            raise GstlError("--plot-gantt needs a .png, .svg or .pdf file name",
                            file=args.plot_gantt)
        check_output(args.plot_gantt, [p for p in (args.domain, args.problem, args.durations)
                                       if p])
    if args.plan_file:
        from gstl.planning.planfile import target_format

        check_output(args.plan_file, [p for p in (args.domain, args.problem, args.durations)
                                      if p])
        plan_format = target_format(args.plan_file, args.plan_format, timed=True)
    theory, problem = load(args.domain, args.problem, trust=args.trust)
    durations = load_durations(args.durations, trust=args.trust,
                                                actions=theory.actions) if args.durations else None
    task = None
    if args.task:
        from gstl.logic import parse

        task = parse(args.task, source="--task")
    planner = Planner(theory, problem, durations=durations, deadline=deadline, task=task,
                      smt_solver=args.smt_solver, sat_solver=args.sat_solver,
                      max_horizon=args.max_horizon, extra_encodings=args.encoding,
                      all_candidates=args.all, sequential=args.sequential, trust=args.trust,
                      deadline_reading=args.deadline_reading, time_step=time_step)
    result = planner.plan()
    if args.plot_gantt and result.schedule is not None:
        from gstl.planning.gantt import draw_gantt

        draw_gantt(result.schedule, args.plot_gantt,
                   title=", ".join(a["action"] for a in result.plan), goal=problem.goal,
                   show_empty=args.show_empty)
    if args.plan_file and result.schedule is not None:
        from gstl.planning.planfile import save_plan
        from gstl.planning.validation import steps_of

        save_plan(args.plan_file, plan_format, planner.theory, steps_of(result.schedule),
                  schedule=result.schedule, notes=[result.summary()],
                  json_text=json.dumps(result.to_json(), indent=2, ensure_ascii=False))
    if args.json:
        print(json.dumps(result.to_json(), indent=2, ensure_ascii=False))
    else:
        print(result.text(verbose=args.verbose))
    if result.schedule is None:
        for name in (args.plot_gantt, args.plan_file):
            if name:
                print(f"gstl plan: no schedule, {name} not written", file=sys.stderr)
        return 1
    return 0
