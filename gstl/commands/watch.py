"""``gstl watch``: follow a plan's execution in a recording or a stream, catch deviations."""

from __future__ import annotations

import argparse
import csv
import json
import sys
from collections.abc import Iterator
from pathlib import Path

from gstl.errors import GstlError, loads_json, read_user_text

DESCRIPTION = """\
Follow the execution of PLAN.json (gstl plan --json output) in FRAMES: a frame-table CSV, a
video with --profile (preprocessed as gstl preprocess does), or - for frame-table CSV lines on
stdin (header first). The theory's terms are monitored online frame by frame; a term changes
once it has held --min-run frames. Each action is followed by its formulas, monitored online:
started (its hand term begins, its precondition held within --max-gap frames before) and done
(every term it adds holds). Deviations: effect_late (not done within the scheduled length +
--slack), term_broken (a term the remaining plan needs stops holding and no running action
deletes it), unplanned_action (a theory action that is not the next planned step),
deadline_unreachable (the remaining schedule from now ends after the deadline). A warning
(low_margin) says a term the remaining plan needs still holds but a move of less than
--warn-margin metres could break it (its robustness margin, as gstl check --robustness).
--replan plans again from the observed scene with the time left once the scene is at rest
(no hand term holds, nothing moves). Exit 0 when the goal holds by the deadline, 1 when not,
2 on bad input.

Example:
  gstl demo --out D
  gstl watch D/domain.lp D/problem.lp D/plan.json D/frames/demo4.csv --fps 15 \\
      --durations D/durations.lp --replan
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "watch", help="follow a plan's execution, report deviations, replan",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("domain", metavar="DOMAIN.lp", help="the domain theory the plan is for")
    parser.add_argument("problem", metavar="PROBLEM.lp", help="the planning problem (init, goal)")
    parser.add_argument("plan", metavar="PLAN.json", help="gstl plan --json output")
    parser.add_argument("frames", metavar="FRAMES", help="frame table CSV, video, or -")
    parser.add_argument("--profile", help="colour profile: FRAMES is a video to preprocess")
    parser.add_argument("--fps", type=float,
                        help="frames per second (default: the fps stored beside FRAMES, as "
                             "gstl synth and the demo's recordings write it; needed for -)")
    parser.add_argument("--min-run", type=int, default=None, metavar="N",
                        help="frames a term's new value must hold before it counts (default: "
                             "the miner's 5)")
    parser.add_argument("--max-gap", type=int, default=None, metavar="N",
                        help="frames a precondition may end before the hand term begins and "
                             "still start the action (default: the miner's 3)")
    parser.add_argument("--warn-margin", type=float, default=None, metavar="M",
                        help="warn when a needed term's margin falls below M metres (default: "
                             "a quarter of the theory's allen_tolerance δ, 2.5 mm for 1 cm: "
                             "half of the at most δ/2 margin of objects side by side on one "
                             "surface; 0: no warnings)")
    parser.add_argument("--slack", type=float, default=0.0, metavar="S",
                        help="seconds a started action may overrun its scheduled length "
                             "(default 0)")
    parser.add_argument("--replan", action="store_true", help="plan again on a deviation")
    parser.add_argument("--durations", metavar="FILE",
                        help="duration facts for replanning (as given to gstl plan)")
    parser.add_argument("--all", action="store_true",
                        help="replanning verifies every candidate of the minimal horizon "
                             "(ties reported by gstl plan's rule)")
    parser.add_argument("--json", action="store_true", help="one JSON object per event")
    parser.add_argument("--trust", action="store_true", help="as for gstl plan")
    parser.set_defaults(func=run)


def _stdin_rows(reader: Iterator[list[str]]) -> Iterator[list[str]]:
    """The CSV rows of stdin, a byte that is not UTF-8 or a line csv cannot read (a NUL, an
    unclosed quote) an error naming its line rather than a traceback mid-stream."""
    try:
        yield from reader
    except UnicodeDecodeError as error:  # stdin is decoded a block at a time: no exact line
        raise GstlError(f"not UTF-8 text (byte 0x{error.object[error.start]:02x}) after line "
                        f"{reader.line_num}", file="<stdin>") from None  # type: ignore[attr-defined]
    except csv.Error as error:
        raise GstlError(f"not CSV: {error}", file="<stdin>",
                        line=reader.line_num) from None  # type: ignore[attr-defined]


def _stdin_frames() -> Iterator:
    """One-frame tables from CSV lines on stdin, as each frame's last row arrives."""
    from gstl.frames import COLUMNS, VISIBLE, from_rows

    reader = csv.reader(sys.stdin)
    lines_in = _stdin_rows(reader)
    try:
        header = [h.strip() for h in next(lines_in)]
    except StopIteration:
        raise GstlError("no header line on stdin", file="<stdin>") from None
    missing = [c for c in COLUMNS if c not in header]
    if missing:
        raise GstlError(f"missing column(s) {', '.join(missing)}; expected {','.join(COLUMNS)}",
                        file="<stdin>", line=1)
    index = [header.index(c) for c in COLUMNS] + ([header.index(VISIBLE)]
                                                    if VISIBLE in header else [])
    rows: list[tuple] = []
    lines: list[int] = []

    def flush():
        try:
            return from_rows(rows, source="<stdin>")
        except GstlError as error:
            line = lines[error.line - 1] if error.line else None
            raise GstlError(error.message, file="<stdin>", line=line) from None

    for row in lines_in:
        if not row or all(not c.strip() for c in row):
            continue
        if len(row) < len(header):
            raise GstlError(f"expected {len(header)} fields, found {len(row)}", file="<stdin>",
                            line=reader.line_num)
        cells = tuple(row[i].strip() for i in index)
        if rows and cells[0] != rows[-1][0]:
            yield flush()
            rows, lines = [], []
        rows.append(cells)
        lines.append(reader.line_num)
    if rows:
        yield flush()


def _frames(args: argparse.Namespace) -> tuple[Iterator, float | None]:
    from gstl.frames import read_frame_table
    from gstl.mining.generalise import read_fps

    if args.frames == "-":
        if args.profile:
            raise GstlError("--profile needs a video file, not - (stdin carries frame rows)")
        return _stdin_frames(), None
    path = Path(args.frames)
    if not path.exists():
        raise GstlError("no such file", file=path)
    fps = read_fps(path)
    if args.profile:
        from gstl.video.preprocess import find_depth, preprocess_video
        from gstl.video.profile import read_profile

        table = preprocess_video(path, find_depth(path), read_profile(args.profile)).table
    else:
        if path.suffix.lower() != ".csv":
            raise GstlError("a video needs --profile; otherwise FRAMES must be a .csv frame "
                            "table", file=path)
        # a dropped frame would reach the watcher as a frame with nothing in it, which it
        # would read as a deviation: the monitor refuses gaps (mine, scene and check do not)
        table = read_frame_table(path, gaps="refuse")
    return (table.slice(i, i + 1) for i in range(table.n_frames)), fps


def run(args: argparse.Namespace) -> int:
    from gstl.mining.always import DEFAULT_MAX_GAP, DEFAULT_MIN_RUN
    from gstl.theory import load, load_durations
    from gstl.watch import Watcher

    theory, problem = load(args.domain, args.problem, trust=args.trust)
    plan = loads_json(read_user_text(args.plan, "plan"), args.plan)
    durations = (load_durations(args.durations, trust=args.trust, actions=theory.actions)
                 if args.durations else None)
    frames, stored_fps = _frames(args)
    fps = args.fps if args.fps is not None else stored_fps
    if fps is None:
        raise GstlError("no fps stored beside the frames; give --fps", file=args.frames)
    watcher = Watcher(theory, problem, plan, fps=fps, slack=args.slack, replan=args.replan,
                      min_run=DEFAULT_MIN_RUN if args.min_run is None else args.min_run,
                      durations=durations, all_candidates=args.all, source=args.plan,
                      warn_margin=args.warn_margin,
                      max_gap=DEFAULT_MAX_GAP if args.max_gap is None else args.max_gap)
    for frame in frames:
        for event in watcher.update(frame):
            print(json.dumps(event.to_json(), ensure_ascii=False) if args.json
                  else event.text(), flush=True)
    if not args.json:
        deadline = "" if watcher.deadline is None else f" (deadline {watcher.deadline:g} s)"
        if watcher.goal_time is None:
            print(f"goal not reached by the last frame{deadline}")
        else:
            print(f"goal reached at {watcher.goal_time:.2f} s{deadline}"
                  + ("" if watcher.succeeded else ": too late"))
    return 0 if watcher.succeeded else 1
