"""``gstl synth``: render RGB-D table-setting demonstrations with ground truth."""

from __future__ import annotations

import argparse
import json
import logging
import sys

from gstl.errors import GstlError, atomic_output, check_output_dir, loads_json, read_user_text

log = logging.getLogger("gstl")

DESCRIPTION = """\
Render demonstrations of a hand setting a dinner table, seen by a pinhole camera in front of and
above the table: colour video (mp4v .mp4 or MJPG .avi), depth (16-bit millimetres, .npz), the
ground-truth frame table (metres; x right, y away from the camera, z up, table surface z = 0),
visible 2D boxes, and a JSON sidecar with fps, camera intrinsics and pose, and the script.

Demos 1-3 follow approach A (spoon, fork, cup), 4-6 approach B (cup, plate, spoon); 'unset' is a
short clip of the unset table without a hand; 'occlusion' a hand carrying the spoon across the
view in front of the cup (which nothing moves), to test lifting under occlusion;
'occlusion-full' the same with a grey book (no profile colour), which hides the cup wholly for a
few frames. --pitch renders from another camera elevation, --noise scales the sensor noise.
Rendering is deterministic.

Example:
  gstl synth --demo all -o data/table_setting
  gstl synth --demo 2 --size 320x240 --depth-step 1 -o /tmp/small
  gstl synth --demo occlusion --size 320x240 --depth-step 1 --pitch 35 --noise 2 -o /tmp/occ
"""


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "synth", help="render synthetic RGB-D table-setting demonstrations",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    what = parser.add_mutually_exclusive_group(required=True)
    what.add_argument("--demo", help="1-6, 'unset', 'occlusion', 'occlusion-full', or 'all' "
                                     "(the six demos and 'unset')")
    what.add_argument("--script", help="a script JSON (the 'script' of a demo's sidecar)")
    parser.add_argument("-o", "--output", required=True, metavar="DIR", help="output folder")
    parser.add_argument("--out-dir", dest="output", help=argparse.SUPPRESS)
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: each demo's files and frame count")
    parser.add_argument("--size", default="640x480", help="colour WIDTHxHEIGHT (640x480)")
    parser.add_argument("--depth-step", type=int, default=2,
                        help="depth at 1/N of the colour size (2: 320x240 for 640x480)")
    parser.add_argument("--fps", type=float, default=15.0, help="frames per second (15)")
    parser.add_argument("--frames", type=int, help="render only the first N frames")
    parser.add_argument("--format", choices=("mp4", "avi"), default="mp4",
                        help="colour video container: mp4 (mp4v) or avi (MJPG)")
    parser.add_argument("--pitch", type=float,
                        help="camera elevation in degrees below the horizon, 5-85 (default: the "
                             "bundled pose, about 45)")
    parser.add_argument("--noise", type=float, default=1.0,
                        help="factor on the sensor's colour and depth noise (1)")
    parser.set_defaults(func=run)


def _size(text: str) -> tuple[int, int]:
    try:
        w, h = (int(v) for v in text.lower().split("x"))
    except ValueError:
        raise GstlError(f"--size {text!r}: expected WIDTHxHEIGHT, e.g. 320x240") from None
    if w < 64 or h < 48 or w * 3 != h * 4:
        raise GstlError(f"--size {text!r}: expected a 4:3 size of at least 64x48")
    return w, h


def run(args: argparse.Namespace) -> int:
    from gstl.video.demos import N_DEMOS, demo_script, occlusion_script, unset_script
    from gstl.video.synth import default_camera, script_from_json, write_demo

    width, height = _size(args.size)
    if args.depth_step < 1 or width % args.depth_step or height % args.depth_step:
        raise GstlError(f"--depth-step {args.depth_step}: must divide the width and height")
    if args.pitch is not None and not 5 <= args.pitch <= 85:
        raise GstlError(f"--pitch {args.pitch:g}: expected degrees in 5-85")
    if not 0 <= args.noise <= 20:
        raise GstlError(f"--noise {args.noise:g}: expected a factor in 0-20")
    camera = default_camera(width, height, args.pitch)
    if args.script:
        data = loads_json(read_user_text(args.script, "demo script"), args.script)
        if isinstance(data, dict) and isinstance(data.get("script"), dict):
            data = data["script"]  # a rendered demo's sidecar holds its script
        scripts = [(script_from_json(data, args.script), 7)]
    elif args.demo == "all":
        scripts = [(demo_script(n), n) for n in range(1, N_DEMOS + 1)] + [(unset_script(), 0)]
    elif args.demo == "unset":
        scripts = [(unset_script(), 0)]
    elif args.demo == "occlusion":
        scripts = [(occlusion_script(camera), 8)]
    elif args.demo == "occlusion-full":
        scripts = [(occlusion_script(camera, carried="book"), 9)]
    elif args.demo.isdigit() and 1 <= int(args.demo) <= N_DEMOS:
        scripts = [(demo_script(int(args.demo)), int(args.demo))]
    else:
        raise GstlError(f"--demo {args.demo!r}: expected 1-{N_DEMOS}, 'unset', 'occlusion', "
                        "'occlusion-full' or 'all'")
    progress = sys.stderr.isatty() and not args.quiet
    out = check_output_dir(args.output)
    report = []
    for script, seed in scripts:
        frames = args.frames
        if script.name == "unset" and frames is None:
            frames = 5
        meta = write_demo(script, out, camera, args.fps, seed, "." + args.format, frames,
                          progress, args.depth_step, args.noise)
        log.info("%s: %d frames → %s", script.name, meta["frames"], out / meta["video"])
        report.append({"demo": script.name, "frames": meta["frames"],
                       "video": str(out / meta["video"])})
    with atomic_output(out / "camera.json") as handle:
        json.dump(camera.to_dict(), handle, indent=1)
        handle.write("\n")
    if args.json:
        print(json.dumps({"folder": str(out), "demos": report,
                          "camera": str(out / "camera.json")}, indent=2))
    return 0
