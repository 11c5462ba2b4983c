"""Benchmark of the verifier on generated chain domains: 10, 20 and 50 actions in one order.

Each chain domain has n actions c1..cn for one hand: ci needs p(i-1), adds p(i), deletes p(i-1);
the terms alternate between a few spatial relations of four objects, so the spatial check has
real work. Times are reported separately for the temporal check (pySMT/z3, one solve), the
makespan optimisation (lower bound + search + earliest schedule) and the spatial check (PySAT),
the independent re-check (gstl.planning.validation), and as ratios against the 10-action chain
measured in the same run. Goal: a 20-action plan fully verified and re-checked in under 0.5 s.

    /tmp/venv/bin/python tests/benchmarks/bench_verifier.py [--repeat 3]
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
import time
from pathlib import Path

from gstl.planning.validation import validate
from gstl.planning.verifier import Verifier
from gstl.theory import load

RELATIONS = ["C_E^2 (cup & N_E^back plate)", "C_E^2 (fork & N_E^left plate)",
             "C_E^2 (spoon & N_E^right plate)", "C_E^2 (cup & N_E^top plate)"]


def chain_domain(n: int) -> str:
    lines = []
    for i in range(n + 1):
        lines.append(f'term(p{i}). gstl(p{i}, "{RELATIONS[i % len(RELATIONS)]}").')
    lines.append('term(h). gstl(h, "C_E^2 (hand & N_E^<*,*,*> cup)").')
    for i in range(1, n + 1):
        lines.append(f"action(c{i}). agent(c{i}, hand). hand_term(c{i}, h). pre(c{i}, p{i - 1}). "
                     f"add(c{i}, p{i}). del(c{i}, p{i - 1}). duration(c{i}, 5, 5).")
    lines.append(f"init(p0). goal(p{n}). deadline({12 * n + 10}).")
    return "\n".join(lines) + "\n"


def measure(n: int, repeat: int) -> dict[str, float]:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / f"chain{n}.lp"
        path.write_text(chain_domain(n))
        theory, problem = load(path, path)
    steps = [{f"c{i}"} for i in range(1, n + 1)]
    runs: list[dict[str, float]] = []
    for _ in range(repeat):
        verifier = Verifier(theory, problem)
        _ = verifier.checker  # the SAT instance of the domain, built once per domain
        t0 = time.perf_counter()
        verdict = verifier.verify(steps)
        verified = time.perf_counter() - t0
        assert verdict.feasible, verdict.reasons
        t1 = time.perf_counter()  # the independent re-check every returned plan gets
        check = validate(theory, problem, verdict.steps, verdict.schedule,
                         deadline=verifier.deadline,
                         task=verifier.task.formula(verdict.schedule.makespan))
        recheck = time.perf_counter() - t1
        assert check.valid, check.summary()
        runs.append({**verdict.timings, "verify": verified, "recheck": recheck,
                     "total": verified + recheck})
        verifier.close()
    return {k: statistics.median(r[k] for r in runs) for k in runs[0]}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    sizes = (10, 20, 50)
    results = {n: measure(n, args.repeat) for n in sizes}
    base = results[sizes[0]]
    keys = ("encode", "temporal", "optimise", "spatial", "verify", "recheck", "total")
    print(f"{'actions':>8} " + " ".join(f"{k:>10}" for k in keys) + "   ratio(total vs 10)")
    for n in sizes:
        r = results[n]
        print(f"{n:>8} " + " ".join(f"{r[k]:>9.3f}s" for k in keys)
              + f"   x{r['total'] / base['total']:.2f}")
    goal = results[20]["total"]
    print(f"20-action plan fully verified and re-checked in {goal:.3f} s "
          f"({'meets' if goal < 0.5 else 'misses'} the 0.5 s goal)")


if __name__ == "__main__":
    main()
