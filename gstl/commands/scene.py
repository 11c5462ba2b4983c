"""``gstl scene``: one observed frame as initial or goal facts of a planning problem."""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

from gstl.commands.mine import add_term_options, settings_from
from gstl.errors import GstlError, atomic_output, check_output
from gstl.frames import add_frame_gap_option, note_empty_frames, read_frame_table
from gstl.mining.always import DEFAULT_MAX_GAP, DEFAULT_MIN_RUN
from gstl.mining.generalise import DEFAULT_FPS, read_fps
from gstl.mining.scene import scene_agents, scene_facts, scene_terms, term_signals
from gstl.ontology import read_ontology
from gstl.resources import data_dir
from gstl.theory import load

log = logging.getLogger("gstl.scene")

DESCRIPTION = f"""\
Turn one frame of a frame table into init(T) or goal(T) facts, with the term/1 and gstl/2 facts
that declare them, named as `gstl mine` names them (cup_back_plate, fork_left_empty, ...), so
"the camera shows the current table" becomes a planning problem.

--as init writes the scene state: every relation between objects and every "empty" term.
--as goal writes only the relations between objects (what must hold, not what must be absent).
--as init also lists the agents seen in the frame (a comment line and agent_instance(I, Type))
and the boxes of every object seen (box/8, for the verifier's metric check).
With --domain, only terms that the domain theory knows are written. The term signals are
noise-filtered as in mining (--min-run {DEFAULT_MIN_RUN}, --max-gap {DEFAULT_MAX_GAP} frames).

Example:
  gstl scene demo1.csv --frame 1 --as init -o problem.lp
  gstl scene demo1.csv --frame last --as goal --domain asp/mined/domain.lp >> problem.lp
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "scene", help="turn one observed frame into init or goal facts",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("frames", type=Path, metavar="FRAMES.csv", help="frame table")
    parser.add_argument("--frame", required=True, metavar="N",
                        help="frame number, or 'first' / 'last'")
    parser.add_argument("--as", dest="role", required=True, choices=("init", "goal"),
                        help="write init/1 or goal/1 facts")
    parser.add_argument("-o", "--output", type=Path, metavar="FILE",
                        help="write here (default: standard output)")
    parser.add_argument("--domain", type=Path, metavar="DOMAIN.lp",
                        help="keep only terms this domain theory declares")
    parser.add_argument("--deadline", type=float, help="also write deadline(D) (goal only)")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: the frame, its terms and the facts")
    parser.add_argument("--ontology", type=Path, metavar="FILE",
                        help="parthood file (default: the bundled data/ontology.txt)")
    parser.add_argument("--fps", type=float, help="frames per second (default: FRAMES.json, "
                        "else 30)")
    add_frame_gap_option(parser)
    add_term_options(parser)
    parser.set_defaults(func=run)


def _frame(text: str, first: int, last: int, source: Path) -> int:
    if text == "first":
        return first
    if text == "last":
        return last
    try:
        frame = int(text)
    except ValueError:
        raise GstlError(f"--frame expects a frame number, 'first' or 'last', found {text!r}"
                        ) from None
    if not first <= frame <= last:
        raise GstlError(f"frame {frame} is outside the table's frames {first}..{last}",
                        file=source, frame=frame)
    return frame


def run(args: argparse.Namespace) -> int:
    ontology = read_ontology(args.ontology or data_dir() / "ontology.txt")
    inputs = [p for p in (args.frames, args.domain, args.ontology) if p]
    if args.output:
        check_output(args.output, inputs)
    table = read_frame_table(args.frames, args.frame_gaps)
    note_empty_frames(table, log)
    last = table.first_frame + table.n_frames - 1
    frame = _frame(args.frame, table.first_frame, last, args.frames)
    if not table.present[frame - table.first_frame].any():
        raise GstlError(f"frame {frame} has no row: nothing was seen there to describe",
                        file=args.frames, frame=frame)
    if args.deadline is not None and (args.role != "goal" or args.deadline < 0):
        raise GstlError("--deadline needs --as goal and a non-negative number")
    known = None
    if args.domain is not None:
        theory, _ = load(args.domain, need_goal=False)
        known = set(theory.terms)
    settings = settings_from(args)
    fps = args.fps if args.fps is not None else (read_fps(args.frames) or DEFAULT_FPS)
    if not fps > 0:
        raise GstlError(f"--fps must be positive, found {fps}")
    signals = term_signals(table, ontology, settings, fps)
    terms = scene_terms(signals, frame, args.role, known)
    agents = scene_agents(table, ontology, settings, frame) if args.role == "init" else None
    text = scene_facts(terms, args.role, f"{args.role} facts of frame {frame} of "
                       f"{signals.source or 'the frame table'}", args.deadline, agents)
    if args.role == "init":  # the scene's boxes, for the verifier's metric check
        from gstl.mining.placement import scene_box_facts

        boxes = scene_box_facts(table, frame)
        text += "% the scene's boxes (metres), for the metric check\n" + "".join(
            f"{b}\n" for b in boxes)
    if args.output:
        with atomic_output(args.output, inputs=inputs) as handle:
            handle.write(text)
    if args.json:
        print(json.dumps({"frame": frame, "as": args.role, "terms": sorted(map(str, terms)),
                          "facts": text, "output": None if args.output is None
                          else str(args.output)}, indent=2, ensure_ascii=False))
    elif not args.output:
        sys.stdout.write(text)
    return 0
