"""Sequential mode under clasp configurations and the variants of encodings/heuristic.lp.

    nice -n 10 /work/venv/bin/python tests/benchmarks/bench_clasp.py --limit 30

Every variant runs on the same tasks of every shared domain (``--tasks`` picks them, e.g.
``blocks/task08``; the default is two or three per domain that sequential mode solves in 0.3 to
30 s today), each in its own subprocess killed at ``--limit``. Printed: seconds per task and
variant, then per domain the geometric-mean time ratio of each variant to ``default`` (clasp's
own configuration, no domain heuristic) over the tasks both solve, and the solved count. A
timeout counts as the limit in the ratio. A variant is worth keeping only where it helps on
(nearly) every domain: gstl/planning/heuristics.py holds the one chosen.

Plan lengths must agree across variants (they change the search, never the plans that exist);
a row where they differ is marked.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

from bench_pddl import BENCH, domain_file, import_task
from worker import run_worker  # sibling module: benchmarks run as scripts

VARIANTS: dict[str, tuple[str, ...]] = {
    "default": (),
    "trendy": ("--configuration=trendy",),
    "crafty": ("--configuration=crafty",),
    "jumpy": ("--configuration=jumpy",),
    "handy": ("--configuration=handy",),
    "frumpy": ("--configuration=frumpy",),
    "act-false": ("--heuristic=Domain", "-c", "seq_heuristic=1"),
    "goal-back": ("--heuristic=Domain", "-c", "seq_heuristic=2"),
    "relaxed": ("--heuristic=Domain", "-c", "seq_heuristic=3"),
}
TASKS = ("blocks/task08", "blocks/task10", "gripper/task03", "gripper/task04",
         "logistics/task04", "logistics/task09", "miconic/task07", "miconic/task10",
         "rovers/task03", "rovers/task05", "satellite/task03", "satellite/task04",
         "sokoban/task01", "sokoban/task02", "transport/task02", "transport/task03",
         "psr-small/task10", "psr-small/task03")


def work(facts: str, variant: str) -> dict:
    from gstl.planning import heuristics
    from gstl.planning.proposer import Proposer
    from gstl.theory import load

    heuristics.SEQUENTIAL_OPTIONS = VARIANTS[variant]
    start = time.perf_counter()
    theory, problem = load(facts)
    cand = Proposer(theory, problem, max_horizon=300, sequential=True).first()
    elapsed = time.perf_counter() - start
    if cand is None:
        return {"status": "noplan", "time": elapsed}
    return {"status": "ok", "time": elapsed, "length": len(cand.actions())}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="*", default=list(TASKS))
    parser.add_argument("--variants", nargs="*", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--limit", type=float, default=30.0)
    parser.add_argument("--code", default=str(Path(__file__).resolve().parents[2]),
                        help="checkout whose gstl runs (default: this one)")
    args = parser.parse_args()
    rows: list[tuple[str, dict[str, dict]]] = []
    print(f"{'task':<18}" + "".join(f"{v:>11}" for v in args.variants), flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.tasks:
            domain, stem = name.split("/")
            task = BENCH / domain / f"{stem}.pddl"
            facts = Path(tmp) / f"{domain}-{stem}.lp"
            import_task(domain_file(BENCH / domain, task), task, facts)
            results = {v: run_worker(__file__, [str(facts), v], args.limit,
                                     pythonpath=args.code) for v in args.variants}
            rows.append((name, results))
            cells = [f"{r['time']:.2f}" if r["status"] == "ok" else r["status"]
                     for r in results.values()]
            lengths = {r.get("length") for r in results.values() if r["status"] == "ok"}
            print(f"{name:<18}" + "".join(f"{c:>11}" for c in cells)
                  + ("   <- lengths differ!" if len(lengths) > 1 else ""), flush=True)
    print()
    print("geometric-mean time ratio to default per domain (timeout = the limit); solved")
    print(f"{'domain':<12}" + "".join(f"{v:>11}" for v in args.variants))
    domains = list(dict.fromkeys(n.split("/")[0] for n, _ in rows))
    for domain in domains + ["all"]:
        mine = [r for n, r in rows if domain in ("all", n.split("/")[0])]
        cells = []
        for v in args.variants:
            ratios = [(r[v]["time"] if r[v]["status"] == "ok" else args.limit)
                      / max(r["default"]["time"] if r["default"]["status"] == "ok"
                            else args.limit, 1e-3)
                      for r in mine if "default" in r]
            solved = sum(r[v]["status"] == "ok" for r in mine)
            geo = math.exp(sum(map(math.log, ratios)) / len(ratios)) if ratios else float("nan")
            cells.append(f"{geo:.2f}/{solved}")
        print(f"{domain:<12}" + "".join(f"{c:>11}" for c in cells))
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        os.environ.setdefault("PYTHONWARNINGS", "ignore")
        print(json.dumps(work(sys.argv[2], sys.argv[3])))
        sys.exit(0)
    sys.exit(main())
