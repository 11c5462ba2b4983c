"""Benchmark: replanning latency of ``gstl watch --replan`` on the table-setting task (by hand).

``python tests/benchmarks/bench_replan.py [--demo D]`` uses the files ``gstl demo --out D``
writes (runs the demo into a temporary folder without ``--demo``), watches the executions that
deviate (demo4 against the demo's plan; the rendered executions of tests/data/watch: the fork
put back, put back and moved again, the unplanned cup and plate moves; with the demo's 5 s
moves and with 2 s moves), and prints each replan's wall time: the planner call on the
observed scene, from the frame where the scene came to rest after the deviation. The baseline,
measured in the same run, is planning the original task from its initial scene with the same
planner settings (after one warm-up call); the ratio is replan / baseline. Goal: every replan
that finds a plan under 1 s (showing that none fits can take longer: the planner relaxes the
deadline to name the best makespan). Also prints the watcher's frames/s (replanning excluded).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

from gstl.frames import read_frame_table  # noqa: E402
from gstl.mining.generalise import read_fps  # noqa: E402
from gstl.planning.loop import Planner  # noqa: E402
from gstl.theory import load, load_durations  # noqa: E402
from gstl.watch import Watcher  # noqa: E402

SCENARIOS = ROOT / "tests" / "data" / "watch"


def run_watch(demo: Path, frames: Path, durations: dict, replan: bool = True,
              warn_margin: float | None = None) -> tuple[Watcher, list, float]:
    theory, problem = load(demo / "domain.lp", demo / "problem.lp")
    plan = json.loads((demo / "plan.json").read_text())
    watcher = Watcher(theory, problem, plan, fps=read_fps(frames) or 15, replan=replan,
                      durations=durations, warn_margin=warn_margin)
    table = read_frame_table(frames)
    clock = time.process_time()
    events = [e for t in range(table.n_frames) for e in watcher.update(table.slice(t, t + 1))]
    elapsed = time.process_time() - clock - sum(watcher.replan_cpu)
    return watcher, events, table.n_frames / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--demo", type=Path, help="a folder gstl demo --out wrote")
    args = parser.parse_args()
    demo = args.demo
    if demo is None:
        demo = Path(tempfile.mkdtemp(prefix="bench_replan_"))
        subprocess.run([sys.executable, "-m", "gstl.cli", "-q", "demo", "--out", str(demo)],
                       check=True, cwd=ROOT)
    theory, problem = load(demo / "domain.lp", demo / "problem.lp")
    slow = load_durations(demo / "durations.lp")
    fast = load_durations(SCENARIOS / "fast_moves.lp")
    Planner(theory, problem, durations=slow).plan()  # warm-up: imports, solver start-up
    clock, cpu = time.perf_counter(), time.process_time()
    Planner(theory, problem, durations=slow).plan()
    baseline, baseline_cpu = time.perf_counter() - clock, time.process_time() - cpu
    print(f"baseline: plan the task from its initial scene: {baseline:.3f} s wall, "
          f"{baseline_cpu:.3f} s process time")
    runs = [("demo4, 5 s moves", demo / "frames" / "demo4.csv", slow)]
    for name in ("fork_back", "fork_back_redo", "unplanned"):
        runs += [(f"{name}, 5 s moves", SCENARIOS / f"{name}.csv", slow),
                 (f"{name}, 2 s moves", SCENARIOS / f"{name}.csv", fast)]
    worst = worst_found = 0.0
    print(f"{'execution':28} {'frame':>6} {'wall s':>7} {'cpu s':>6} {'ratio':>6}  outcome "
          "(ratio: cpu / baseline cpu)")
    for name, frames, durations in runs:
        watcher, events, rate = run_watch(demo, frames, durations)
        replans = [e for e in events if e.event == "replanned"]
        for event, seconds, cpu in zip(replans, watcher.replan_seconds, watcher.replan_cpu,
                                       strict=True):
            worst = max(worst, cpu)
            if event.plan:
                worst_found = max(worst_found, cpu)
            outcome = (", ".join(s["action"] for s in event.plan) if event.plan
                       else event.reason.split(":")[0] + ": " + event.reason.split(": ", 2)[-1])
            print(f"{name:28} {event.frame:>6} {seconds:>7.3f} {cpu:>6.3f} "
                  f"{cpu / baseline_cpu:>6.2f}  {outcome[:60]}")
        print(f"{name:28} watcher {rate:.0f} frames/s (process time, replanning excluded)")
    print("\nwatcher alone (no replanning), process time:")
    for name in ("follows", "fork_drift"):
        frames = SCENARIOS / f"{name}.csv"
        on = run_watch(demo, frames, slow, replan=False)[2]
        off = run_watch(demo, frames, slow, replan=False, warn_margin=0.0)[2]
        print(f"{name:28} {on:.0f} frames/s with warnings, {off:.0f} without (--warn-margin 0)")
    print(f"worst replan that found a plan: {worst_found:.3f} s process time (goal < 1 s): "
          f"{'met' if worst_found < 1 else 'NOT met'}; worst of all replans: {worst:.3f} s")


if __name__ == "__main__":
    main()
