"""``gstl corpus``: realistic frame tables with ground truth, for measuring the miner."""

from __future__ import annotations

import argparse
import json
import logging
from pathlib import Path

from gstl.errors import GstlError, check_output_dir

log = logging.getLogger("gstl")

DESCRIPTION = """\
Write frame tables shaped like real bimanual recordings (no rendering): 30 fps, 500-750 frames,
5-7 objects of distinct types, two hands (left_hand_1, right_hand_1) often busy at once, moves
that change a relation, holds, pours and stirs that change none, carrying one object by another,
hands hovering 3-6 cm from objects they do not touch, and measurement noise (jitter with y the
noisiest, slow drift, size jitter, depth glitches when a hand passes in front, dropped rows).

Per take: TAKE.csv (frame,object,type,x0,x1,y0,y1,z0,z1 in metres) and TAKE.truth.json (fps,
objects, and per manipulation the agent, object, carried objects, contact frames first/last,
kind held | moved_and_put_back | moved, and the relations just before and after). The folder
also gets ontology.txt with the corpus's types (pass it to gstl mine --ontology).
Take i of a corpus has seed SEED+i and is named take_<seed>; the same seed gives the same files.
Held-out sets: --noise scales every measurement noise, --objects sets the range of objects per
take, --sizes spreads the objects' sizes (the defaults are the measured figures; other values
are recorded in each truth file under "variation").

Example:
  gstl corpus --takes 20 --seed 1 -o /tmp/corpus
  gstl mine /tmp/corpus/take_1.csv --ontology /tmp/corpus/ontology.txt --json
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "corpus", help="generate realistic frame tables with ground truth",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--takes", type=int, default=8, metavar="N",
                        help="how many takes (default 8)")
    parser.add_argument("--seed", type=int, default=1, metavar="S",
                        help="seed of the first take (default 1)")
    parser.add_argument("-o", "--output", type=Path, required=True, metavar="DIR",
                        help="output folder (created if missing)")
    parser.add_argument("--out-dir", dest="output", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--noise", type=float, default=1.0, metavar="X",
                        help="scale of the measurement noise (default 1: as measured)")
    parser.add_argument("--objects", default="5-7", metavar="LO-HI",
                        help="scene objects per take (default 5-7)")
    parser.add_argument("--sizes", type=float, default=0.0, metavar="S",
                        help="spread object sizes by a factor in [1-S, 1+S], S < 0.5 (default 0)")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: each take's files and counts")
    parser.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from gstl.video.corpus import Variation, generate_take, take_seeds, write_take

    if args.takes < 1:
        raise GstlError(f"--takes must be at least 1, found {args.takes}")
    if args.seed < 0:
        raise GstlError(f"--seed must not be negative, found {args.seed}")
    lo, sep, hi = args.objects.partition("-")
    try:
        objects = (int(lo), int(hi or lo))
    except ValueError:
        raise GstlError(f"--objects must be LO-HI (two integers), found {args.objects!r}") \
            from None
    variation = Variation(args.noise, objects, args.sizes)
    variation.check()
    check_output_dir(args.output)
    report = []
    for seed in take_seeds(args.takes, args.seed):
        take = generate_take(seed, variation=variation)
        csv_path, truth_path = write_take(take, args.output)
        report.append({"table": str(csv_path), "truth": str(truth_path), "seed": seed,
                       "frames": take.measured.n_frames,
                       "manipulations": len(take.manipulations)})
        log.info("%s: %d frames, %d objects, %d manipulations", csv_path,
                 take.measured.n_frames, len(take.objects) - 2, len(take.manipulations))
    if args.json:
        print(json.dumps({"folder": str(args.output), "takes": report}, indent=2))
    return 0
