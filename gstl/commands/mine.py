"""``gstl mine``: frame tables of demonstrations → a parametric GSTL domain theory (ASP facts)."""

from __future__ import annotations

import argparse
import logging
import math
import sys
from pathlib import Path

from gstl.errors import GstlError, check_output, output_set
from gstl.frames import add_frame_gap_option, note_empty_frames, read_frame_table
from gstl.mining.always import DEFAULT_MAX_GAP, DEFAULT_MIN_RUN
from gstl.mining.generalise import DEFAULT_FPS, Settings, demo_names, mine, read_fps, replay
from gstl.mining.hands import (
    DEFAULT_CONTACT,
    DEFAULT_CONTACT_MARGIN,
    DEFAULT_MIN_MOTION,
    DEFAULT_REACH,
    DEFAULT_SPEED,
    DEFAULT_WINDOW,
)
from gstl.mining.report import gstl_text, header, json_text
from gstl.mining.terms import (
    DEFAULT_BRIDGE,
    DEFAULT_EPS,
    DEFAULT_MARGIN,
    DEFAULT_REST,
    DEFAULT_TOL,
    DEFAULT_TOL_MARGIN,
)
from gstl.ontology import read_ontology
from gstl.resources import data_dir
from gstl.theory import theory_to_facts

log = logging.getLogger("gstl.mining")

DESCRIPTION = f"""\
Mine action primitives from demonstrations (Algorithm 1 of the paper) and generalise them into a
domain theory: terms with their GSTL text, actions with preconditions, add and delete effects
(side effects included, conditional ones as add_if/del_if), agent instance and type, bounds
in seconds of the hand term and both overlap windows, support, and each action's
parametric formula  []_[t1,t2] pre U^o_[alpha1,beta1] []_[t3,t4] hand U^o_[alpha2,beta2]
[]_[t5,t6] effect. Every pair of formulas is checked for consistency (Definition 4).

Noise: between two moves of an object its box is the median of that still stretch, and a
relation of two still objects is read from those boxes (--per-frame: from every frame's); else
a relation starts within eps and tol and ends beyond eps + --margin (or when it fails
with tol + --tol-margin); a hand term is contact by one hand instance (--contact; it ends when
the gap exceeds contact + --contact-margin while the hand moves away, or exceeds --reach) or
carrying (the object moved with one the hand touches; motion is a smoothed speed above --motion
per second). Lost detections and depth glitches shorter than --bridge seconds are held through.
The margins and the motion threshold are derived from the jitter of real recordings; a table
that jitters k times as much (its frame-to-frame change of the scene objects' centres, robust
std per axis) gets them k times wider (the noise scale, in --json; --noise-scale sets it).
Runs shorter than --min-run frames are dropped (default {DEFAULT_MIN_RUN}) after gaps of at most
--max-gap frames are bridged (default {DEFAULT_MAX_GAP}). fps: --fps, else "fps" in
FRAMES.json beside each table, else {DEFAULT_FPS:g}. Lengths are in the frame table's units.
Several hand instances are several agents: actions are then named
move_<object>_<n>_by_<instance>. A demonstration in which no action is found is a warning; its
hand-object episodes are still in --json.

Example:
  gstl mine demo1.csv demo2.csv --ontology data/ontology.txt -o asp/mined/domain.lp \\
    --plot-timeline t.png
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "mine", help="mine a domain theory from demonstration frame tables",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("frames", nargs="+", type=Path, metavar="FRAMES.csv",
                        help="frame tables, one per demonstration")
    parser.add_argument("--ontology", type=Path, metavar="FILE",
                        help="parthood file (default: the bundled data/ontology.txt)")
    parser.add_argument("-o", "--output", type=Path, metavar="DOMAIN.lp",
                        help="write the domain theory here (default: standard output)")
    parser.add_argument("--gstl", type=Path, metavar="FILE",
                        help="also write the formulas in the GSTL text syntax")
    parser.add_argument("--json", action="store_true",
                        help="print a JSON report (terms, actions, Always runs, replay)")
    parser.add_argument("--plot-timeline", type=Path, metavar="FILE.png",
                        help="draw the mined Always intervals per demonstration")
    parser.add_argument("--plot", dest="plot_timeline", type=Path, help=argparse.SUPPRESS)
    parser.add_argument("--show-empty", action="store_true",
                        help="draw the *_empty term rows in the --plot-timeline timeline too")
    parser.add_argument("--min-support", type=int, default=1, metavar="N",
                        help="keep actions seen in at least N demonstrations (default 1)")
    add_term_options(parser)
    parser.add_argument("--fps", type=float, help="frames per second of every table")
    add_frame_gap_option(parser)
    parser.add_argument("--jobs", type=int, default=1,
                        help="demonstrations mined in parallel (default 1)")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="mine the demonstrations on a Dask cluster (needs gstl[dask])")
    parser.set_defaults(func=run)


def add_term_options(parser: argparse.ArgumentParser) -> None:
    """The options of the term signals, shared by ``gstl mine`` and ``gstl scene``."""
    group = parser.add_argument_group("terms (lengths in the frame table's units, times in s)")
    group.add_argument("--eps", type=float, default=DEFAULT_EPS,
                       help=f"neighbour distance (default {DEFAULT_EPS})")
    group.add_argument("--tol", type=float, default=DEFAULT_TOL,
                       help=f"Allen endpoint tolerance (default {DEFAULT_TOL})")
    group.add_argument("--margin", type=float,
                       help="a relation ends only beyond eps + margin "
                       f"(default {DEFAULT_MARGIN} × the noise scale)")
    group.add_argument("--tol-margin", type=float,
                       help="... or when it fails with tol + tol-margin "
                       f"(default {DEFAULT_TOL_MARGIN} × the noise scale)")
    group.add_argument("--contact", type=float, default=DEFAULT_CONTACT,
                       help=f"hand-object contact distance (default {DEFAULT_CONTACT})")
    group.add_argument("--contact-margin", type=float, default=DEFAULT_CONTACT_MARGIN,
                       help="contact ends beyond contact + contact-margin "
                       f"(default {DEFAULT_CONTACT_MARGIN})")
    group.add_argument("--motion", type=float, metavar="SPEED",
                       help=f"an object moves above this speed per second (default "
                       f"{DEFAULT_SPEED} × the noise scale)")
    group.add_argument("--noise-scale", type=float, metavar="X",
                       help="multiply the defaults marked 'x the noise scale' by X (default: "
                       "each table's own jitter over the measured figures, at least 1)")
    group.add_argument("--motion-window", type=float, default=DEFAULT_WINDOW, metavar="S",
                       help=f"centre averaged over this many seconds (default {DEFAULT_WINDOW})")
    group.add_argument("--min-motion", type=float, default=DEFAULT_MIN_MOTION, metavar="S",
                       help=f"shorter motion is ignored (default {DEFAULT_MIN_MOTION})")
    group.add_argument("--reach", type=float, default=DEFAULT_REACH,
                       help="a grasp ends beyond this gap even with the hand still "
                       f"(default {DEFAULT_REACH})")
    group.add_argument("--bridge", type=float, default=DEFAULT_BRIDGE, metavar="S",
                       help="hold relations through lost detections and depth glitches "
                       f"shorter than this (default {DEFAULT_BRIDGE:.2f}; 0: off)")
    group.add_argument("--min-run", type=int, default=DEFAULT_MIN_RUN, metavar="FRAMES",
                       help=f"drop term runs shorter than this (default {DEFAULT_MIN_RUN})")
    group.add_argument("--max-gap", type=int, default=DEFAULT_MAX_GAP, metavar="FRAMES",
                       help=f"bridge gaps up to this long (default {DEFAULT_MAX_GAP})")
    group.add_argument("--rest", type=float, metavar="BAND",
                       help="a still box whose bottom lies within BAND of a still support's top "
                       f"is set down on it (default {DEFAULT_REST} × the noise scale; 0: off)")
    group.add_argument("--per-frame", action="store_true",
                       help="read every relation frame by frame (default: a still object's "
                       "box is its still stretch's median)")
    group.add_argument("--agent", action="append", metavar="TYPE",
                       help="agent type (repeatable; default: hand and body_part's children)")


#: Options whose default follows each table's noise scale: option name -> (field, default).
SCALED_OPTIONS = {"margin": ("margin", DEFAULT_MARGIN),
                  "tol_margin": ("tol_margin", DEFAULT_TOL_MARGIN),
                  "motion": ("speed", DEFAULT_SPEED),
                  "rest": ("rest", DEFAULT_REST)}


def settings_from(args: argparse.Namespace, min_support: int = 1) -> Settings:
    """The mining settings the options of :func:`add_term_options` give (an option given is
    taken as it is; the defaults of the others follow the noise scale)."""
    given = {name for name in SCALED_OPTIONS if getattr(args, name) is not None}
    for name, (_, default) in SCALED_OPTIONS.items():
        if getattr(args, name) is None:
            setattr(args, name, default)
    if args.noise_scale is not None and not 0 < args.noise_scale < math.inf:
        raise GstlError(f"--noise-scale must be positive and finite, found {args.noise_scale}")
    for name in ("margin", "tol_margin", "contact_margin", "min_motion", "bridge", "rest"):
        if not 0 <= getattr(args, name) < math.inf:
            raise GstlError(f"--{name.replace('_', '-')} must not be negative and be finite, "
                            f"found {getattr(args, name)}")
    for name in ("contact", "motion", "motion_window", "reach"):
        if not 0 < getattr(args, name) < math.inf:
            raise GstlError(f"--{name.replace('_', '-')} must be positive and finite, found "
                            f"{getattr(args, name)}")
    return Settings(eps=args.eps, tol=args.tol, min_run=args.min_run, max_gap=args.max_gap,
                    min_support=min_support,
                    agents=frozenset(args.agent) if args.agent else None, margin=args.margin,
                    tol_margin=args.tol_margin, contact=args.contact,
                    contact_margin=args.contact_margin, speed=args.motion,
                    window=args.motion_window, min_motion=args.min_motion,
                    reach=args.reach, bridge=args.bridge, still=not args.per_frame,
                    rest=args.rest,
                    noise=args.noise_scale,
                    fixed=frozenset(SCALED_OPTIONS[n][0] for n in given))


def run(args: argparse.Namespace) -> int:
    ontology = read_ontology(args.ontology or data_dir() / "ontology.txt")
    if args.fps is not None and not 0 < args.fps < math.inf:
        raise GstlError(f"--fps must be positive and finite, found {args.fps}")
    inputs = [*args.frames, *([args.ontology] if args.ontology else [])]
    for path in (args.output, args.gstl, args.plot_timeline):
        if path is not None:
            check_output(path, inputs)
    tables = [read_frame_table(path, args.frame_gaps) for path in args.frames]
    for table in tables:
        note_empty_frames(table, log)
    fps = []
    for path in args.frames:
        rate = args.fps if args.fps is not None else read_fps(path)
        fps.append(DEFAULT_FPS if rate is None else rate)
    settings = settings_from(args, args.min_support)
    result = mine(tables, ontology, fps=fps, names=demo_names([str(p) for p in args.frames]),
                  settings=settings, jobs=args.jobs, scheduler=args.scheduler)
    for demo in result.demos:
        if not demo.occurrences:
            log.warning("%s: no action found (no hand run overlaps a scene term ending and one "
                        "beginning; %d hand-object episode(s) are in --json)", demo.source,
                        len(demo.episodes))
    facts = theory_to_facts(result.theory, header(result))
    texts = {args.gstl: gstl_text(result)} if args.gstl else {}
    report = json_text(result) if args.json else None
    with output_set(inputs) as outputs:  # the theory, its text and the picture: all or none
        if args.output:
            with outputs.open(args.output) as handle:
                handle.write(facts)
        for path, text in texts.items():
            with outputs.open(path) as handle:
                handle.write(text)
        if args.plot_timeline:
            from gstl.mining.timeline import plot_timeline

            plot_timeline(result, outputs.path(args.plot_timeline), show_empty=args.show_empty)
    if report is not None:
        sys.stdout.write(report)
    elif not args.output:
        sys.stdout.write(facts)
    else:
        _summary(result)
    return 0


def _summary(result) -> None:
    for a in result.actions:
        tag = f" (paper {a.paper})" if a.paper else ""
        lo, hi = a.action.hand_duration
        print(f"{a.name}{tag}: {a.key[1]} -> {a.key[2]} by {a.key[0]} ({a.action.agent}), "
              f"hand term {float(lo):g}-{float(hi):g} s, support {a.action.support}")
    for demo in result.demos:
        steps = replay(result, demo)
        bad = [s for s in steps if not s.ok]
        state = "explained" if not bad else f"{len(bad)} step(s) not explained"
        kinds = [e.kind for e in demo.episodes]
        shown = ", ".join(f"{kinds.count(k)} {k}" for k in ("moved", "moved and put back", "held")
                          if k in kinds)
        print(f"replay {demo.name}: {len(steps) - 1} action(s), {state}; "
              f"{len(kinds)} hand-object episode(s){': ' + shown if shown else ''}")
    for x, y, gone in result.inconsistent:
        print(f"inconsistent pair {x}, {y}: dropped {gone}")
