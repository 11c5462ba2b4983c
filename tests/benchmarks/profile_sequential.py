"""Where sequential mode spends its time on the shared IPC tasks, horizon by horizon.

    nice -n 10 /work/venv/bin/python tests/benchmarks/profile_sequential.py --tasks 3 --limit 30

For each task: the PDDL import (unified-planning parse + grounding + fact writing), the driver's
set-up (theory load, landmarks, symmetry), then per horizon the clingo grounding of step(t) and
check(t) and every solve call (its result and seconds), and the parallel-plan detour. Each task
runs in its own subprocess, killed at ``--limit``; what it printed before then is kept.
The timing wraps the driver's methods from outside (this script only measures).
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

BENCH = Path("/work/shared/benchmarks/pddl")
DOMAINS = ("blocks", "gripper", "logistics", "miconic", "rovers", "satellite", "sokoban",
           "transport", "zenotravel", "psr-small")


def domain_file(folder: Path, task: Path) -> Path:
    own = folder / task.name.replace("task", "domain")
    return own if own.is_file() else folder / "domain.pddl"


def profile(domain: str, task: str, facts: str) -> None:
    """Run sequential mode with timers around grounding and solving; print as it goes."""
    from gstl.pddl.importer import import_pddl, write_facts
    from gstl.planning.proposer import Proposer, _Search
    from gstl.theory import load

    t0 = time.perf_counter()
    grounded = import_pddl(domain, task)
    write_facts(grounded, Path(facts))
    t1 = time.perf_counter()
    theory, problem = load(facts)
    t2 = time.perf_counter()
    print(f"  import {t1 - t0:.2f}s  load {t2 - t1:.2f}s  terms {len(theory.terms)} "
          f"actions {len(theory.actions)}", flush=True)

    level, solve = _Search._level, _Search._solve_once
    parallel = _Search._parallel_plan

    def timed_level(self, ctl, h):
        s = time.perf_counter()
        level(self, ctl, h)
        if self.p._budget is None:
            print(f"  h={h:<3} ground {time.perf_counter() - s:6.2f}s", flush=True)

    def timed_solve(self):
        s = time.perf_counter()
        result, model = solve(self)
        if self.p._budget is None:
            tag = "sat" if model is not None else ("unknown" if result.unknown else "unsat")
            print(f"  h={self.horizon:<3} solve  {time.perf_counter() - s:6.2f}s {tag}", flush=True)
        return result, model

    def timed_parallel(self, symmetry):
        s = time.perf_counter()
        out = parallel(self, symmetry)
        print(f"  h={self.horizon:<3} parallel detour {time.perf_counter() - s:6.2f}s "
              f"{'found' if out is not None else 'none'}", flush=True)
        return out

    _Search._level, _Search._solve_once = timed_level, timed_solve
    _Search._parallel_plan = timed_parallel
    s = time.perf_counter()
    p = Proposer(theory, problem, max_horizon=200, sequential=True)
    print(f"  setup (landmarks, symmetry, facts) {time.perf_counter() - s:.2f}s", flush=True)
    s = time.perf_counter()
    cand = p.first()
    print(f"  plan {len(cand.actions()) if cand else None} in {time.perf_counter() - s:.2f}s "
          f"(total {time.perf_counter() - t0:.2f}s)", flush=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", type=int, default=3)
    parser.add_argument("--limit", type=float, default=30.0)
    parser.add_argument("--domains", nargs="*", default=list(DOMAINS))
    parser.add_argument("--verbose", action="store_true", help="every horizon's line")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        for domain in args.domains:
            folder = BENCH / domain
            for task in sorted(folder.glob("task*.pddl"))[: args.tasks]:
                print(f"{domain}/{task.stem}", flush=True)
                cmd = [sys.executable, __file__, "--worker", str(domain_file(folder, task)),
                       str(task), str(Path(tmp) / "f.lp")]
                try:
                    proc = subprocess.run(cmd, capture_output=True, text=True,
                                          timeout=args.limit)
                    out = proc.stdout + (proc.stderr.strip().splitlines() or [""])[-1]
                except subprocess.TimeoutExpired as error:
                    out = (error.stdout or b"").decode() + "  TIMEOUT"
                print(out.rstrip() if args.verbose else summarise(out), flush=True)
                if "TIMEOUT" in out:
                    break   # larger tasks of this domain: skipped
    return 0


def summarise(out: str) -> str:
    """One line: import, grounding total, refuted horizons (count, seconds, slowest), the
    solve that found the plan, the parallel detour, and the end."""
    ground, refuted, slowest, found, detour, end = 0.0, [], (0.0, 0), "", "", ""
    head = out.splitlines()[0] if out.strip() else ""
    for line in out.splitlines():
        words = line.split()
        if len(words) >= 3 and words[1] == "ground":
            ground += float(words[2][:-1])
        elif len(words) >= 4 and words[1] == "solve":
            seconds, h = float(words[2][:-1]), int(words[0][2:])
            if words[3] == "unsat":
                refuted.append(seconds)
                slowest = max(slowest, (seconds, h))
            else:
                found += f" {words[3]}@{h} {seconds:.2f}s"
        elif "detour" in line:
            detour = f" detour {words[3]} {words[4]}"
        elif words and words[0] == "plan":
            end = " " + " ".join(words)
    end = end or " TIMEOUT"
    return (f"  {head.strip()[:40]} | ground {ground:.2f}s | refuted {len(refuted)} in "
            f"{sum(refuted):.2f}s (slowest {slowest[0]:.2f}s at h={slowest[1]}) |{found}{detour}"
            f" |{end}")


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--worker":
        profile(*sys.argv[2:5])
        sys.exit(0)
    sys.exit(main())
