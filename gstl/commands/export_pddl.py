"""``gstl export-pddl``: write a domain theory and a problem as PDDL for any STRIPS planner."""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

from gstl.commands.plan import parse_number
from gstl.errors import GstlError
from gstl.pddl.exporter import export_pddl
from gstl.theory import load

log = logging.getLogger("gstl")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "export-pddl",
        help="write domain/problem facts as a propositional PDDL domain and task",
        description=(
            "Write the theory as one propositional STRIPS domain (each term a 0-ary predicate,\n"
            "each action a parameterless action) and the problem as its task. Facts PDDL has no\n"
            "word for (agents, hand terms, durations, GSTL texts, the deadline) go into\n"
            "'; gstl:' comment lines, which gstl import-pddl reads back.\n"
            "--durative writes PDDL 2.1 durative actions instead, for temporal planners:\n"
            "?duration is the hand term's length (what a PDDL 2.1 plan's [duration] is for\n"
            "gstl validate), bounded by the verifier's least and greatest for the action (a\n"
            "move of duration d holds the hand d + step + d), conditions and deletes 'at start',\n"
            "adds 'at end', conditional effects as 'when'. Proposer rules (--encoding) are\n"
            "not facts and PDDL cannot carry them: export refuses them rather than drop them.\n\n"
            "Example: gstl export-pddl asp/table_setting/domain.lp asp/table_setting/problem.lp"
            " -o out/"),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("domain", help="domain theory fact file")
    parser.add_argument("problem", help="problem fact file (init, goal)")
    parser.add_argument("-o", "--output", required=True, metavar="DIR",
                        help="directory for domain.pddl and problem.pddl")
    parser.add_argument("--durative", action="store_true",
                        help="write PDDL 2.1 :durative-action (every action needs duration/3, "
                             "hand_duration/3 or both overlap/4 bounds)")
    parser.add_argument("--durations", metavar="FILE",
                        help="with --durative: duration(A, Min, Max) facts overriding the "
                             "domain's, read as gstl plan reads them")
    parser.add_argument("--time-step", metavar="S", default="1",
                        help="with --durative: the timing model's step, as for gstl plan "
                             "(default 1; e.g. 1/30 for a theory mined in seconds)")
    parser.add_argument("--encoding", action="append", default=[], metavar="EXTRA.lp",
                        help="refused with one line: proposer rules have no PDDL form, and "
                             "export never drops them silently")
    parser.add_argument("--name", help="PDDL domain name (default: the domain file's folder)")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: the files written and their counts")
    parser.add_argument("--trust", action="store_true",
                        help="allow #include of files inside the including file's folder; "
                             "never #script")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    if args.encoding:
        raise GstlError("PDDL cannot express proposer rules (--encoding): the exported task "
                        "would plan without them; plan with gstl plan --encoding instead",
                        file=args.encoding[0])
    time_step = parse_number(args.time_step, "--time-step")
    if time_step <= 0:
        raise GstlError(f"--time-step must be positive, found {args.time_step}")
    theory, problem = load(args.domain, args.problem, trust=args.trust)
    if args.durations:
        from gstl.planning.loop import timed_theory
        from gstl.theory import load_durations

        if not args.durative:
            raise GstlError("--durations needs --durative (a STRIPS domain has no durations)")
        theory = timed_theory(theory, problem, load_durations(args.durations, trust=args.trust,
                                                              actions=theory.actions))
    name = args.name or Path(args.domain).resolve().parent.name or "gstl"
    domain_path, task_path = export_pddl(theory, problem, args.output, name=name,
                                        durative=args.durative, time_step=time_step)
    log.info("wrote %s and %s (%d predicates, %d actions)", domain_path, task_path,
             len(theory.terms), len(theory.actions))
    if args.json:
        print(json.dumps({"domain": str(domain_path), "problem": str(task_path),
                          "predicates": len(theory.terms), "actions": len(theory.actions)},
                         indent=2))
    return 0
