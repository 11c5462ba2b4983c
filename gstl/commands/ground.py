"""``gstl ground``: a domain (facts, or a lifted domain's rules) as the ground facts it means."""

from __future__ import annotations

import argparse
import json
import sys

from gstl.errors import atomic_output

DESCRIPTION = """\
Read DOMAIN.lp (and PROBLEM.lp) with the fact reader gstl plan uses, ground the rules of a
lifted domain (actions written as schemas with variables) to their unique answer, validate the
result against the fact schema (asp/README.md) and print it as ground facts in the schema's
canonical order: terms, then each action's facts, then the problem. Exit 2 on bad input.

Example:
  gstl ground asp/table_setting/two_hands.lp asp/table_setting/problem.lp -o two_hands.ground.lp
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "ground", help="print a (lifted) domain as ground facts of the schema",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("domain", metavar="DOMAIN.lp", help="domain theory (facts and rules)")
    parser.add_argument("problem", metavar="PROBLEM.lp", nargs="?",
                        help="problem facts (init, goal, deadline)")
    parser.add_argument("-o", "--output", metavar="FILE", help="write the facts to FILE")
    parser.add_argument("--json", action="store_true",
                        help="print the ground facts as a JSON list")
    parser.add_argument("--trust", action="store_true",
                        help="allow #include of files inside the including file's folder (read "
                             "by the same reader, same rules); nothing more: never #script or "
                             "any other directive")
    parser.set_defaults(func=run)


def ground_text(domain: str, problem: str | None = None, *, trust: bool = False) -> str:
    """The ground facts of the files, written by the schema's one writer."""
    from gstl.theory import load, problem_to_facts, theory_to_facts

    theory, prob = load(domain, problem, trust=trust, need_goal=False)
    sources = domain + (f" and {problem}" if problem else "")
    text = theory_to_facts(theory, header=f"Ground facts of {sources} (gstl ground).")
    if prob.init or prob.goal or prob.deadline is not None:
        text += "\n% problem\n" + problem_to_facts(prob)
    return text


def run(args: argparse.Namespace) -> int:
    text = ground_text(args.domain, args.problem, trust=args.trust)
    inputs = [p for p in (args.domain, args.problem) if p]
    if args.output:
        with atomic_output(args.output, inputs=inputs) as handle:
            handle.write(text)
    if args.json:
        facts = [line for line in text.splitlines() if line and not line.startswith("%")]
        print(json.dumps({"facts": facts, "output": args.output}, indent=2, ensure_ascii=False))
    elif not args.output:
        sys.stdout.write(text)
    return 0
