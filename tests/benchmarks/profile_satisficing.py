"""Where the satisficing search spends its time, on one task: every level grounded and every
solve, per program (light: no term mutexes; whole: the full graph), with seconds and outcome.

    nice -n 10 /work/venv/bin/python tests/benchmarks/profile_satisficing.py FACTS.lp
        [--limit 60] [--heuristic NAME]

Prints one line per event (time since start, program, event, horizon, seconds, outcome), then
totals per program: grounding seconds, solving seconds, solves per outcome, the first plan.
"""

from __future__ import annotations

import argparse
import collections
import time

from gstl.planning import satisficing
from gstl.theory import load


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("facts")
    parser.add_argument("--limit", type=float, default=60.0)
    parser.add_argument("--heuristic", default=None)
    parser.add_argument("--pairs", action="store_true", help="exists_step.lp, not the chain")
    parser.add_argument("--first-only", action="store_true", help="light program: first plan only")
    parser.add_argument("--quiet", action="store_true", help="totals only")
    parser.add_argument("--no-inertia", action="store_true", help="light program without "
                        "encodings/inertia.lp")
    args = parser.parse_args()
    start = time.monotonic()
    theory, problem = load(args.facts)
    loaded = time.monotonic() - start
    totals: dict[str, collections.Counter] = collections.defaultdict(collections.Counter)
    names: dict[int, str] = {}

    def who(run) -> str:
        return names.setdefault(id(run), "light" if len(names) == 0 else "whole")

    level, solve = satisficing._Run._level, satisficing._Run.solve

    def traced_level(self) -> None:
        began = time.monotonic()
        level(self)
        took = time.monotonic() - began
        totals[who(self)]["ground"] += took
        if not args.quiet:
            print(f"{time.monotonic() - start:7.2f} {who(self):5} level {self.grounded:3} "
                  f"{took:6.2f}")

    def traced_solve(self, h, conflicts):
        began = time.monotonic()
        outcome, plan = solve(self, h, conflicts)
        took = time.monotonic() - began
        totals[who(self)]["solve"] += took
        totals[who(self)][outcome] += 1
        if not args.quiet or outcome == "sat":
            print(f"{time.monotonic() - start:7.2f} {who(self):5} solve {h:3} {took:6.2f} "
                  f"{outcome} c={conflicts}" + (f" len={len(plan)}" if plan else ""))
        return outcome, plan

    init = satisficing._Run.__init__

    def traced_init(self, proposer, *rest, **kw) -> None:
        init(self, proposer, *rest, **kw)
        kind = "whole" if any(e.stem == "mutex" for e in proposer.encodings) else "light"
        names[id(self)] = kind
        totals[kind]["ground"] += self.base_seconds
        print(f"{time.monotonic() - start:7.2f} {kind:5} base      {self.base_seconds:6.2f}")

    satisficing._Run.__init__ = traced_init
    satisficing._Run._level = traced_level
    satisficing._Run.solve = traced_solve
    kwargs = {"chain": False} if args.pairs else {}
    if args.no_inertia:
        kwargs["inertia"] = False
    if args.first_only:
        kwargs["light_after"] = False
    if args.heuristic is not None:
        kwargs["heuristic"] = args.heuristic == "goals"
    search = satisficing.Satisficer(theory, problem, time_limit=args.limit, **kwargs)
    first = None
    for plan in search.plans():
        first = first or plan
        print(f"{time.monotonic() - start:7.2f} PLAN length {plan.length} (solver "
              f"{plan.solver_length}) horizon {plan.horizon}")
    print(f"load {loaded:.2f} s; stopped: {search.stopped}; optimal: {search.proved_optimal}")
    for name, c in totals.items():
        print(f"{name}: ground {c['ground']:.2f} s, solve {c['solve']:.2f} s, "
              f"sat {c['sat']} unsat {c['unsat']} unknown {c['unknown']} timeout {c['timeout']}")
    if first:
        print(f"first plan at {first.seconds:.2f} s, length {first.length}")


if __name__ == "__main__":
    main()
