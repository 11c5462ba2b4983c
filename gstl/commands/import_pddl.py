"""``gstl import-pddl``: ground a STRIPS PDDL task into the fact schema."""

from __future__ import annotations

import argparse
import json
import logging

from gstl.errors import check_output
from gstl.pddl.importer import GROUNDERS, header, import_pddl, write_facts

log = logging.getLogger("gstl")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "import-pddl",
        help="ground a STRIPS PDDL domain and task into domain/problem facts",
        description=(
            "Parse a STRIPS PDDL task with unified-planning and ground it by relaxed\n"
            "reachability in clingo. Typing, either types, constants, equality, negative\n"
            "preconditions, conditional effects (when, forall) are supported, and action costs\n"
            "when every action costs the same (the fewest actions are then the cheapest plan);\n"
            "numeric fluents, other action costs, durative actions, quantified or disjunctive\n"
            "conditions and derived predicates are refused. Each ground atom\n"
            "becomes a term (on a b -> on_a_b), each ground action an action; pddl_atom/2 and\n"
            "pddl_action/2 facts map names back.\n\n"
            "Example: gstl import-pddl blocks/domain.pddl blocks/task01.pddl -o facts.lp\n"
            "Example: gstl import-pddl gripper/domain.pddl gripper/task01.pddl -o domain.lp"
            " --problem-out problem.lp && gstl propose domain.lp problem.lp --sequential"),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("domain", help="PDDL domain file")
    parser.add_argument("task", help="PDDL problem (task) file")
    parser.add_argument("-o", "--output", required=True,
                        help="fact file to write (domain theory and problem together)")
    parser.add_argument("--problem-out", metavar="FILE",
                        help="write the problem facts (init, goal) here instead of into -o")
    parser.add_argument("--grounder", choices=GROUNDERS, default="clingo",
                        help="clingo (default): relaxed reachability as one logic program; "
                        "unified-planning: its (Fast Downward's) grounder, the same actions, "
                        "much slower on large tasks (a cross-check)")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: the files written and their counts")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    for path in (args.output, args.problem_out):
        if path:
            check_output(path, (args.domain, args.task))
    grounded = import_pddl(args.domain, args.task, args.grounder)
    write_facts(grounded, args.output, args.problem_out,
                note=header(args.domain, args.task, grounded), source=(args.domain, args.task))
    log.info("%s: %d terms, %d actions, %d initial, %d goal terms (%s)", args.output,
             len(grounded.theory.terms), len(grounded.theory.actions), len(grounded.problem.init),
             len(grounded.problem.goal), grounded.grounder)
    if grounded.action_cost is not None:
        log.info("every action costs %s: a plan with the fewest actions is a cheapest one",
                 grounded.action_cost)
    if args.json:
        print(json.dumps({"domain": args.output, "problem": args.problem_out,
                          "terms": len(grounded.theory.terms),
                          "actions": len(grounded.theory.actions),
                          "init": len(grounded.problem.init), "goal": len(grounded.problem.goal),
                          "grounder": grounded.grounder,
                          "action_cost": grounded.action_cost}, indent=2))
    return 0
