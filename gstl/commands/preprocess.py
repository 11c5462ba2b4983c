"""``gstl preprocess``: RGB-D video → frame table (HSV detection, tracking, depth lifting)."""

from __future__ import annotations

import argparse
import json
import logging
import sys
from pathlib import Path

from gstl.errors import GstlError, check_output, check_output_dir

log = logging.getLogger("gstl")

DESCRIPTION = """\
Turn demonstration videos into frame tables (frame,object,type,x0,x1,y0,y1,z0,z1; metres, x
right, y away from the camera, z up, table surface z = 0). Per frame: HSV threshold of every
colour of the profile, opening and closing, median filter, connected components, one instance per
component with ids kept across frames (cup_1, …), the mask's depth back-projected with the
camera's intrinsics and pose, robust percentiles → a 3D box.

Lifting keeps each object's own surface (--lift surface, the default): the dominant depth mode of
its mask, so pixels of a hand or carried object in front do not pull the box to the camera. A
partly hidden object keeps the extent of its last confidently seen box on the hidden side, a
fully hidden one its last box for up to --hold frames; the table's 'visible' column gives the
fraction seen (0 for a held box). --lift nearest is the original lifting (no 'visible' column).

VIDEO is a video file or a folder of images. Depth (16-bit, millimetres; .npz, .npy or a folder
of PNGs) comes from --depth, else from <stem>_depth.npz beside the video. Without depth,
front/back cannot be computed; --no-depth-2d then works in x and z only (y = 0). The camera comes
from --camera, else the profile's 'camera', else the sidecar <stem>.json; a profile's camera
that is not the one the sidecar records is refused (pass --camera). --boxes lifts 2D boxes
(or masks) of another detector instead of running the HSV detector.

Example:
  gstl preprocess data/table_setting/demo1.mp4 --depth data/table_setting/demo1_depth.npz \\
      --profile data/table_setting/profile.json -o demo1_frames.csv
  gstl preprocess data/table_setting/demo?.mp4 --profile data/table_setting/profile.json \\
      -o frames/ --jobs 2
"""


def register(subparsers) -> None:
    parser = subparsers.add_parser(
        "preprocess", help="detect objects in RGB-D videos and write frame tables",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("videos", nargs="*", metavar="VIDEO", help="video files or image folders")
    parser.add_argument("--depth", nargs="+", metavar="PATH", help="depth stack per video")
    parser.add_argument("--profile", required=True, help="colour profile (JSON or TOML)")
    parser.add_argument("--camera", help="camera JSON (intrinsics and pose); overrides the profile")
    parser.add_argument("-o", "--output", required=True,
                        help="frame table CSV (one video) or folder (several)")
    parser.add_argument("--no-depth-2d", action="store_true",
                        help="without depth: work in x and z only (no front/back)")
    parser.add_argument("--boxes", metavar="CSV",
                        help="lift these 2D boxes/masks (frame,object,type,u0,v0,u1,v1[,mask]) "
                             "instead of detecting")
    parser.add_argument("--save-boxes", metavar="CSV",
                        help="also write the detected 2D boxes (the --boxes format); one video")
    parser.add_argument("--plot-overlay", metavar="PATH",
                        help="video with boxes and labels drawn (a folder with several videos)")
    parser.add_argument("--overlay", dest="plot_overlay", help=argparse.SUPPRESS)
    parser.add_argument("--lift", choices=("surface", "nearest"), default="surface",
                        help="surface: the object's own depth mode, boxes kept through "
                             "occlusion (default); nearest: the original lifting")
    parser.add_argument("--hold", type=int, default=10, metavar="N",
                        help="frames a fully hidden object keeps its last box (10)")
    parser.add_argument("--jobs", type=int, default=1, help="videos processed in parallel")
    parser.add_argument("--scheduler", metavar="ADDRESS",
                        help="process the videos on a Dask cluster (needs gstl[dask])")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: each video's frames, objects and outputs")
    parser.set_defaults(func=run)


def _one_call(call: tuple):
    """One picklable argument, as :func:`gstl.parallel.run_all` passes it."""
    return _one(*call)


def _one(video: str, depth: str | None, profile_path: str, camera_path: str | None,
         two_d: bool, overlay: str | None, progress: bool, lift: str = "surface",
         hold: int = 10):
    """Worker: returns (frame table, 2D boxes) or the error's one-line text."""
    import cv2

    from gstl.video.camera import read_camera
    from gstl.video.preprocess import preprocess_video
    from gstl.video.profile import read_profile

    if not progress:
        cv2.setNumThreads(1)
    try:
        profile = read_profile(profile_path)
        camera = read_camera(camera_path) if camera_path else None
        result = preprocess_video(video, depth, profile, camera=camera, two_d=two_d,
                                  overlay=overlay, progress=progress, lift=lift, hold=hold)
        return result.table, result.boxes2d, None
    except GstlError as error:
        return None, None, str(error)


def run(args: argparse.Namespace) -> int:
    from gstl.frames import write_frame_table
    from gstl.video.camera import read_camera
    from gstl.video.preprocess import find_depth, preprocess_boxes, write_boxes
    from gstl.video.profile import read_profile

    inputs = [p for p in (*args.videos, *(args.depth or ()), args.profile, args.camera,
                          args.boxes) if p]
    if args.boxes or len(args.videos) == 1:
        check_output(args.output, inputs)  # before any reading, so an input is never replaced
    profile = read_profile(args.profile)  # fail early on a bad profile
    camera = read_camera(args.camera) if args.camera else None
    progress = sys.stderr.isatty() and not args.quiet
    if args.jobs < 1:
        raise GstlError(f"--jobs {args.jobs}: expected at least 1")
    if args.hold < 0:
        raise GstlError(f"--hold {args.hold}: expected a number of frames ≥ 0")
    if args.boxes:
        if not args.depth or len(args.depth) != 1:
            raise GstlError("--boxes needs exactly one --depth PATH")
        result = preprocess_boxes(args.boxes, args.depth[0], profile, camera,
                                  args.videos[0] if args.videos else None, args.lift)
        write_frame_table(result.table, args.output)
        if args.json:
            print(json.dumps({"videos": [_report(args.boxes, result.table, args.output, None)]}))
        return 0
    if not args.videos:
        raise GstlError("no VIDEO given (or use --boxes CSV with --depth)")
    several = len(args.videos) > 1
    if args.depth is not None and len(args.depth) != len(args.videos):
        raise GstlError(f"{len(args.videos)} video(s) but {len(args.depth)} --depth path(s)")
    if several and args.save_boxes:
        raise GstlError("--save-boxes takes one video")
    jobs = []
    for k, video in enumerate(args.videos):
        depth = args.depth[k] if args.depth else None
        if depth is None and not args.no_depth_2d:
            found = find_depth(video)
            depth = str(found) if found else None
        stem = Path(video).stem if Path(video).suffix else Path(video).name
        out = Path(args.output) / f"{stem}.csv" if several else Path(args.output)
        overlay = None
        if args.plot_overlay:
            overlay = (str(Path(args.plot_overlay) / f"{stem}_overlay.webm") if several
                       else args.plot_overlay)
        if several:
            check_output_dir(args.output)
            if overlay:
                check_output_dir(args.plot_overlay)
        for path in (out, overlay, args.save_boxes):
            if path:
                check_output(path, inputs)
        jobs.append((video, depth, out, overlay))
    names = [j[2] for j in jobs]
    if len(set(names)) != len(names):
        raise GstlError("two videos have the same name; their frame tables would collide")
    calls = [(v, d, args.profile, args.camera, args.no_depth_2d, o, progress and not several,
              args.lift, args.hold) for v, d, _, o in jobs]
    from gstl.parallel import run_all

    results = run_all(_one_call, calls, jobs=args.jobs, scheduler=args.scheduler)
    for _, _, error in results:
        if error:
            raise GstlError(error)
    reports = []
    for (video, _, out, overlay), (table, boxes2d, _) in zip(jobs, results, strict=True):
        write_frame_table(table, out)
        reports.append(_report(video, table, out, overlay))
        log.info("%s: %d frames, %d objects → %s", video, table.n_frames, len(table.objects),
                 out)
        if args.save_boxes:
            write_boxes(args.save_boxes, boxes2d)
    if args.json:
        print(json.dumps({"videos": reports}, indent=2, ensure_ascii=False))
    return 0


def _report(video: str, table, out, overlay) -> dict:
    return {"video": str(video), "frames": table.n_frames, "objects": list(table.objects),
            "output": str(out), "overlay": None if overlay is None else str(overlay)}
