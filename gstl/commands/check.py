"""``gstl check``: monitor a GSTL formula on a frame table and print when it holds."""

from __future__ import annotations

import argparse
import json
import logging
import math
from pathlib import Path

from gstl.errors import GstlError
from gstl.frames import add_frame_gap_option, note_empty_frames, read_frame_table
from gstl.logic import parse
from gstl.monitor import Monitor, intervals
from gstl.ontology import read_ontology
from gstl.resources import data_dir
from gstl.robustness import Robustness
from gstl.space.graph import DEFAULT_EPS, DEFAULT_TOL, build_signal

log = logging.getLogger("gstl.check")

DESCRIPTION = f"""\
Monitor a GSTL formula on a frame table (Definition 3, evaluated at the root of the
hierarchical graph) and print the intervals of frames where it holds. Exit status 0 when it
holds at the first frame (or at --at), 1 when it does not, 2 on bad input.

Defaults: eps = {DEFAULT_EPS} (boxes closer than this are neighbours) and tol = {DEFAULT_TOL}
(endpoints closer than this are equal), both in the frame table's units (metres).

Example:
  gstl check "C_E^2 (cup & N_E^back plate)" --frames data/examples/table.csv
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "check", help="print when a GSTL formula holds on a frame table",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("formula", help="the formula in the GSTL text syntax")
    parser.add_argument("--frames", required=True, type=Path, metavar="TABLE.csv",
                        help="frame table (frame,object,type,x0,x1,y0,y1,z0,z1)")
    parser.add_argument("--ontology", type=Path, metavar="FILE",
                        help="parthood file (default: the bundled data/ontology.txt)")
    parser.add_argument("--eps", type=float, default=DEFAULT_EPS,
                        help=f"neighbour distance threshold (default {DEFAULT_EPS})")
    parser.add_argument("--tol", type=float, default=DEFAULT_TOL,
                        help=f"endpoint tolerance of the Allen relations (default {DEFAULT_TOL})")
    parser.add_argument("--at", type=int, metavar="FRAME",
                        help="frame number whose truth sets the exit status (default: first)")
    parser.add_argument("--json", action="store_true", help="print the result as JSON")
    add_frame_gap_option(parser)
    parser.add_argument("--robustness", action="store_true",
                        help="also print the signed margin in metres at --at (how far boxes "
                             "must move to flip the verdict; gstl.robustness)")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    formula = parse(args.formula, source="formula")
    ontology_path = args.ontology or data_dir() / "ontology.txt"
    ontology = read_ontology(ontology_path)
    table = read_frame_table(args.frames, args.frame_gaps)
    note_empty_frames(table, log)
    signal = build_signal(table, ontology, eps=args.eps, tol=args.tol)
    first, last = table.first_frame, table.first_frame + table.n_frames - 1
    at = first if args.at is None else args.at
    if not first <= at <= last:
        raise GstlError(f"--at {at} is outside the table's frames {first}..{last}",
                        file=args.frames)
    if not table.present[at - first].any():
        raise GstlError(f"--at {at} names a frame with no row: nothing was seen there",
                        file=args.frames, frame=at)
    truth = Monitor(signal).holds(formula)
    runs = [(first + a, first + b) for a, b in intervals(truth)]
    verdict = bool(truth[at - first])
    margin = Robustness(signal).robustness(formula)[at - first] if args.robustness else None
    if args.json:
        result = {"formula": str(formula), "frames": [first, last],
                  "intervals": [list(r) for r in runs], "at": at, "holds": verdict}
        if margin is not None:  # ±inf as text: no move flips it
            result["robustness"] = float(margin) if math.isfinite(margin) else str(margin)
        print(json.dumps(result))
    else:
        if runs:
            for a, b in runs:
                print(f"[{a}, {b}]")
        else:
            print(f"never holds in frames {first}..{last}")
        print(f"at frame {at}: {'holds' if verdict else 'does not hold'}")
        if margin is not None:
            print(f"robustness at frame {at}: {margin:+.4f} m")
    return 0 if verdict else 1
