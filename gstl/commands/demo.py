"""``gstl demo``: the paper's whole story on the bundled table-setting demonstrations."""

from __future__ import annotations

import argparse
import json
import logging
import sys

from gstl.errors import GstlError, check_output_dir

DESCRIPTION = """\
Preprocess the six bundled RGB-D demonstrations of a person setting a dinner table, mine the
domain theory (spatial terms, Always formulas, action primitives), take the initial scene from a
recording of the unset table, learn the goal from the demonstrations (the terms that hold at the
end of all of them), plan with psi = <>_[0,40] (goal) and 5 s per move, verify, and print the
timed plan. Writes the mined theory (.lp and .gstl), the problem, the plan JSON, the Gantt chart,
the mined-intervals timeline, the frame tables and one overlay video to -o/--output.

Example:
  gstl demo -o gstl-demo
  gstl demo --json --deadline 30 --move-seconds 4
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "demo", help="run the whole pipeline on the bundled table-setting data",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("-o", "--output", metavar="DIR", default="gstl-demo",
                        help="folder for the outputs (default: gstl-demo)")
    parser.add_argument("--out", dest="output", help=argparse.SUPPRESS)
    parser.add_argument("--deadline", type=float, default=40.0, help="seconds (default 40)")
    parser.add_argument("--move-seconds", type=float, default=5.0,
                        help="duration of every move in seconds (default 5)")
    parser.add_argument("--jobs", type=int, default=2, help="parallel preprocessing (default 2)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="preprocess on a Dask cluster (needs gstl[dask])")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from gstl.pipeline import plan_lines, run_demo, temporary_overlay, to_json, write_outputs

    if args.deadline <= 0 or args.move_seconds <= 0:
        raise GstlError("--deadline and --move-seconds must be positive")
    log = logging.getLogger("gstl")
    out = check_output_dir(args.output)  # before the seconds of work, not after
    overlay = temporary_overlay()
    try:
        demo = run_demo(deadline=args.deadline, move_seconds=args.move_seconds, jobs=args.jobs,
                        scheduler=args.scheduler, overlay=overlay, progress=log.info)
        outputs = write_outputs(demo, out)
    finally:
        if overlay.exists():
            overlay.unlink()
    if args.json:
        print(json.dumps(to_json(demo, outputs), indent=2, ensure_ascii=False))
    else:
        print("\n".join(plan_lines(demo, out)))
        timing = ", ".join(f"{k} {v:.1f} s" for k, v in demo.seconds.items())
        print(f"stages: {timing}")
        print(f"outputs in {out}/: " + ", ".join(sorted(outputs)))
    sys.stdout.flush()
    return 0 if demo.result.schedule is not None else 1
