"""Benchmark: how faithfully mining explains realistic bimanual takes (issue 12, item 9).

Per take, alone: ``gstl mine TAKE.csv --json --ontology ONTOLOGY`` and the naive contact rule
(a hand box within 1 cm of an object box for at least 15 frames). Printed side by side, in one
run: recall and precision of the episodes against the ground truth, and the share of
relation-changing manipulations that became actions with the right object, precondition and
effects (scoring rules: ``tests/benchmarks/fidelity.py``), then where gstl stands against the
goals. Until the miner reports episodes, its episode columns say "not available".

Run by hand::

    python tests/benchmarks/bench_mining_fidelity.py                  # the shipped 8 takes
    python tests/benchmarks/bench_mining_fidelity.py --takes 20 --seed 101   # generated now
    python tests/benchmarks/bench_mining_fidelity.py --details        # one line per verdict
    python tests/benchmarks/bench_mining_fidelity.py --mine-option=--per-frame  # old reading

Held-out sets (kept out of the repository; each generated once, then read with ``--corpus``)::

    gstl corpus --takes 20 --seed 7001 -o /tmp/h/s7001
    gstl corpus --takes 20 --seed 8001 -o /tmp/h/s8001 --noise 1.5 --objects 6-8 --sizes 0.2
    gstl corpus --takes 20 --seed 9001 -o /tmp/h/s9001 --noise 0.5 --objects 4-6
    gstl corpus --takes 20 --seed 500 -o /tmp/h/s500
    gstl corpus --takes 20 --seed 10001 -o /tmp/h/s10001 --noise 1.2 --objects 5-8 --sizes 0.3
    gstl corpus --takes 20 --seed 11001 -o /tmp/h/s11001 --noise 0.8 --objects 6-7 --sizes 0.1
    gstl corpus --takes 20 --seed 12001 -o /tmp/h/s12001 --noise 1.3 --objects 4-7 --sizes 0.25
    gstl corpus --takes 20 --seed 13001 -o /tmp/h/s13001 --noise 1.1 --objects 5-7 --sizes 0.2
    gstl corpus --takes 20 --seed 14001 -o /tmp/h/s14001 --noise 1.0 --objects 5-7 --sizes 0.2
    gstl corpus --takes 20 --seed 15001 -o /tmp/h/s15001 --noise 0.9 --objects 5-7 --sizes 0.15
    gstl corpus --takes 20 --seed 16001 -o /tmp/h/s16001 --noise 1.4 --objects 6-8 --sizes 0.3
    python tests/benchmarks/bench_mining_fidelity.py --corpus /tmp/h/s7001 --details

"Decidable truth only" leaves out manipulations whose truth turns on a gap within noise of ε or
on an endpoint comparison within noise of δ (``eps_margin``, ``tol_margin`` in the truth; both
scaled by the set's noise). Right actions, session h12f (support set-down on), before → after
(same files, deterministic miner): 7001 19 → 19/23, 8001 16 → 17/21, 9001 28 → 28/28, 500 12 →
12/14, 10001 25 → 25/28, 11001 16 → 16/20, 12001 18 → 20/22 (134 → 137/156); untouched 13001 20
→ 21/24, new 14001 18 → 18/26; episodes unchanged on every set. Session h12g (a put back is
an episode, not an action; glitches of carried objects), before → after: 14001 18 → 19/26,
the other 8 sets as they were (176 → 177/206); episode precision 10001 0.95 → 0.97, 12001
0.95 → 0.96, 14001 0.96 → 0.98, recall 13001 0.98 → 1.00; new, untouched while working: 15001
19 → 20/25 (episode precision 0.89 → 0.93), 16001 19 → 20/26 (0.95 → 0.96). Of the 206
relation-changing manipulations of the first 9 sets, 4 share their typed change (object type,
relations ended and started) with a manipulation of another take of their set: a consensus
across takes has next to nothing to agree on here. Session h12h (of two runs of one hand that
are one grasp, the episode is the object the hand grips, not the support under it), episodes
matched / found before → after (truth unchanged): 7001 49/50 → 49/49, 8001 52/56 → 52/52, 9001
50/52 → 50/50, 500 47/48 → 48/48, 10001 62/64 → 62/63, 11001 47/51 → 49/49, 12001 53/55 →
54/55, 13001 58/61 → 58/59, 14001 54/55 → 54/54 (recall 0.990 → 0.998, precision 0.959 →
0.994 over the 477 manipulations); right actions unchanged (177/206); untouched 15001 50/54 →
52/52, 16001 54/56 → 54/55; the shipped 8 takes 23/24 → 23/23.

What no box-median reading of one take can get right (drift, size drift, slides of the
measurement): ``tests/benchmarks/noise_floor.py --corpus DIR --details OUT``.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from gstl.frames import read_frame_table  # noqa: E402
from gstl.video.corpus import KINDS  # noqa: E402
from tests.benchmarks.fidelity import (  # noqa: E402
    GOALS,
    Score,
    Span,
    action_score,
    episode_score,
    load_report,
    match,
    report_episodes,
    truth_spans,
    undecidable_reason,
)
from tests.benchmarks.naive_contact import naive_episodes  # noqa: E402

SHIPPED = ROOT / "tests" / "data" / "realistic"
#: Child processes run the gstl of this tree.
ENV = {**os.environ, "PYTHONPATH": os.pathsep.join(
    [str(ROOT), *filter(None, [os.environ.get("PYTHONPATH")])])}


def mine(csv_path: Path, ontology: Path, options: tuple[str, ...] = ()
         ) -> tuple[dict | None, str]:
    """The miner's JSON report of one take, or None and its one-line error."""
    proc = subprocess.run(
        [sys.executable, "-m", "gstl.cli", "-q", "mine", str(csv_path), "--json",
         "--ontology", str(ontology), *options], capture_output=True, text=True, cwd=ROOT,
        env=ENV)
    if proc.returncode != 0:
        lines = proc.stderr.strip().splitlines()
        return None, lines[-1] if lines else f"exit code {proc.returncode}"
    return load_report(proc.stdout, str(csv_path)), "ok"


def takes_in(folder: Path) -> list[tuple[Path, dict]]:
    out = []
    for truth_path in sorted(folder.glob("*.truth.json")):
        truth = json.loads(truth_path.read_text())
        out.append((folder / truth["table"], truth))
    return out


def fmt(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.2f}"


def run(folder: Path, details: bool, options: tuple[str, ...] = ()) -> None:
    ontology = folder / "ontology.txt"
    takes = takes_in(folder)
    n_manip = sum(len(t["manipulations"]) for _, t in takes)
    moved = sum(m["kind"] == "moved" for _, t in takes for m in t["manipulations"])
    print(f"corpus {folder}: {len(takes)} takes, {n_manip} manipulations, {moved} change a "
          "relation")
    naive = Score(0, 0, 0)
    mined = Score(0, 0, 0)
    episodes_available = True
    right = total = strict = 0
    clear = [0, 0]  # right, total among decidable manipulations
    failures, lines = [], []
    t_mine = t_naive = 0.0
    kinds = {k: [0, 0, 0] for k in KINDS}  # truth, found by naive, found by gstl
    same_kind = [0, 0]
    for csv_path, truth in takes:
        spans = truth_spans(truth)
        for m in truth["manipulations"]:
            kinds[m["kind"]][0] += 1
        t0 = time.perf_counter()
        table = read_frame_table(csv_path)
        found = [Span(e["agent"], e["object"], e["first"], e["last"])
                 for e in naive_episodes(table)]
        naive += episode_score(found, spans)
        t_naive += time.perf_counter() - t0
        for _, j in match(found, spans):
            kinds[truth["manipulations"][j]["kind"]][1] += 1
        t0 = time.perf_counter()
        report, status = mine(csv_path, ontology, options)
        t_mine += time.perf_counter() - t0
        if report is None:
            failures.append(f"{truth['take']}: {status}")
        episodes = report_episodes(report, truth["take"]) if report else []
        if report is not None and episodes is None:
            episodes_available = False
        if episodes:
            got = [Span(e.get("agent"), e["object"], e["first"], e["last"]) for e in episodes]
            mined += episode_score(got, spans)
            for i, j in match(got, spans):
                m = truth["manipulations"][j]
                kinds[m["kind"]][2] += 1
                same_kind[0] += str(episodes[i].get("kind", "")).replace(" ", "_") == m["kind"]
                same_kind[1] += 1
        else:
            mined += Score(0, 0, len(spans))
        r, n, why = action_score(report, truth)
        right, total = right + r, total + n
        strict += action_score(report, truth, carried_ok=False)[0]
        moved_ms = [m for m in truth["manipulations"] if m["kind"] == "moved"]
        for m, line in zip(moved_ms, why, strict=True):
            why_not = undecidable_reason(m, truth.get("variation", {}).get("noise", 1.0))
            if why_not is None:
                clear[0] += line.endswith(": right")
                clear[1] += 1
            else:
                line += f"  [undecidable: {why_not}]"
            lines.append(line)
    share = right / total if total else None
    print()
    print(f"{'':32}{'gstl mine':>12}{'naive rule':>12}")
    rec = mined.recall if episodes_available else None
    pre = mined.precision if episodes_available else None
    print(f"{'episodes recall':32}{fmt(rec) if episodes_available else 'not avail.':>12}"
          f"{fmt(naive.recall):>12}")
    print(f"{'episodes precision':32}{fmt(pre) if episodes_available else 'not avail.':>12}"
          f"{fmt(naive.precision):>12}")
    print(f"{'episodes found / truth':32}{f'{mined.found}/{mined.truth}':>12}"
          f"{f'{naive.found}/{naive.truth}':>12}")
    for kind, (n, by_naive, by_gstl) in kinds.items():
        if n:
            got = f"{by_gstl / n:.2f}" if episodes_available else "not avail."
            print(f"{'  recall, ' + kind.replace('_', ' '):32}{got:>12}{by_naive / n:>12.2f}")
    if same_kind[1]:
        print(f"{'matched episodes, right kind':32}{same_kind[0] / same_kind[1]:>12.2f}"
              f"{'(no kinds)':>12}")
    print(f"{'moved -> right action':32}{f'{right}/{total}':>12}{'(no actions)':>12}")
    print(f"{'  ... object = the touched one':32}{f'{strict}/{total}':>12}{'(no actions)':>12}")
    print(f"{'  ... decidable truth only':32}{f'{clear[0]}/{clear[1]}':>12}{'(no actions)':>12}")
    print(f"{'takes with no report':32}{len(failures):>12}{0:>12}")
    print(f"{'seconds (all takes)':32}{t_mine:>12.1f}{t_naive:>12.2f}")
    if t_naive > 0:
        print(f"time ratio mine / naive: {t_mine / t_naive:.0f}")
    for line in failures:
        print(f"  no report: {line}")
    print()
    print("goals: episodes recall >= {episode_recall}, precision >= {episode_precision}; "
          "relation-changing manipulations -> right actions >= {right_actions:.0%}".format(
              **GOALS))
    met = []
    if not episodes_available:
        met.append("episodes: not available (the report has no demos[].episodes)")
    else:  # n/a (0/0) meets no goal
        ok = (rec is not None and pre is not None and rec >= GOALS["episode_recall"]
              and pre >= GOALS["episode_precision"])
        met.append(f"episodes: recall {fmt(rec)}, precision {fmt(pre)} -> "
                   f"{'met' if ok else 'not met'}")
    ok = share is not None and share >= GOALS["right_actions"]
    met.append(f"right actions: {fmt(share)} -> {'met' if ok else 'not met'}")
    for line in met:
        print(f"  {line}")
    if details:
        print()
        for line in lines:
            print(line)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--corpus", type=Path, help="a folder of TAKE.csv + TAKE.truth.json")
    parser.add_argument("--takes", type=int, help="generate this many takes now instead")
    parser.add_argument("--seed", type=int, default=101, help="first seed when generating")
    parser.add_argument("--details", action="store_true", help="one line per verdict")
    parser.add_argument("--corpus-option", action="append", default=[], metavar="OPT",
                        help="passed to gstl corpus when generating "
                        "(--corpus-option=--noise=1.5)")
    parser.add_argument("--mine-option", action="append", default=[], metavar="OPT",
                        help="passed to gstl mine (--mine-option=--per-frame)")
    args = parser.parse_args()
    options = tuple(args.mine_option)
    if args.takes:
        with tempfile.TemporaryDirectory() as tmp:
            subprocess.run([sys.executable, "-m", "gstl.cli", "-q", "corpus", "--takes",
                            str(args.takes), "--seed", str(args.seed), "-o", tmp,
                            *args.corpus_option],
                           check=True, cwd=ROOT, env=ENV)
            run(Path(tmp), args.details, options)
    else:
        # resolved here: the miner runs in the checkout (cwd=ROOT), so a relative --corpus
        # failed every take with 'cannot read ontology' and scored them as not found
        run((args.corpus or SHIPPED).resolve(), args.details, options)


if __name__ == "__main__":
    main()
