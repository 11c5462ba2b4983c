"""The ``gstl`` command line.

Each subcommand lives in its own module under :mod:`gstl.commands` and exposes
``register(subparsers)``; the module sets ``func`` on its parser. This file only discovers them,
parses, and turns errors into exit codes: 2 for bad input, 1 for "no plan / infeasible", 0 else.

Conventions every command follows, so a user learns them once:

- ``-o/--output`` names every output (a file, or a folder for commands that write several);
- ``--json`` prints the result as one JSON object on stdout;
- ``-v``/``-q`` may stand anywhere on the line, before or after the command;
- every picture or video is ``--plot-<what> FILE`` (``--plot-gantt``, ``--plot-graph``,
  ``--plot-timeline``, ``--plot-overlay``), its format read from FILE's suffix;
- ε and δ default to :data:`gstl.space.graph.DEFAULT_EPS` / ``DEFAULT_TOL`` everywhere.

A user error is one line on stderr and exit 2; a closed stdout pipe ends quietly (exit 141, as a
shell reports SIGPIPE); third-party warnings and banners stay off stderr unless ``-v``.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import pkgutil
import sys
import warnings
from collections.abc import Sequence

from gstl import commands
from gstl.errors import GstlError, NoPlan

log = logging.getLogger("gstl")

#: The extra that brings each optional top-level module, for "needs gstl[...]" errors.
EXTRAS = {"unified_planning": "pddl", "up_fast_downward": "pddl", "pyperplan": "pddl",
          "dask": "dask", "distributed": "dask"}


class _Parser(argparse.ArgumentParser):
    """argparse exits with 2 on usage errors already; keep its message to one line."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("gstl")
    except PackageNotFoundError:
        from gstl import __version__

        return __version__


def _add_verbosity(parser: argparse.ArgumentParser, default: object) -> None:
    """-v/-q on the top parser and again on each command, so they work on either side of it;
    a command's copies default to SUPPRESS and so never undo the top parser's."""
    taken = {s for action in parser._actions for s in action.option_strings}
    for action in parser._actions:
        if action.dest in ("verbose", "quiet"):
            action.default = default  # a command's own -v (plan's) must not undo ``gstl -v``
    if "-v" not in taken:
        parser.add_argument("-v", "--verbose", action="store_true", default=default,
                            help="say more: progress, and third-party warnings")
    if "-q" not in taken:
        parser.add_argument("-q", "--quiet", action="store_true", default=default,
                            help="print only errors and results")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="gstl",
        description="Mine GSTL skills from RGB-D demonstrations and plan with them.",
    )
    parser.add_argument("--version", action="version", version=f"gstl {_version()}",
                        help="print gstl's version and exit")
    _add_verbosity(parser, False)
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"gstl.commands.{info.name}")
        module.register(subparsers)
    for sub in subparsers.choices.values():
        _add_verbosity(sub, argparse.SUPPRESS)
    return parser


def _quiet_third_parties(verbose: bool) -> None:
    """Keep FFmpeg's, OpenCV's and numpy's chatter off stderr unless asked for with -v (the
    caller scopes the warning filter to one command)."""
    if verbose:
        logging.captureWarnings(True)
        return
    os.environ.setdefault("OPENCV_LOG_LEVEL", "OFF")
    os.environ.setdefault("OPENCV_FFMPEG_LOGLEVEL", "-8")  # AV_LOG_QUIET
    warnings.simplefilter("ignore")


def _missing_extra(error: ModuleNotFoundError) -> GstlError | None:
    module = (error.name or "").split(".")[0]
    extra = EXTRAS.get(module)
    if extra is None:
        return None
    return GstlError(f"needs gstl[{extra}]: pip install 'gstl[{extra}]' ({module} is missing)")


def _run(args: argparse.Namespace) -> int:
    try:
        return int(args.func(args) or 0)
    except ModuleNotFoundError as error:
        missing = _missing_extra(error)
        if missing is None:
            raise
        raise missing from None
    except IsADirectoryError as error:
        raise GstlError("is a folder; expected a file", file=error.filename) from None
    except (FileNotFoundError, PermissionError, NotADirectoryError) as error:
        raise GstlError(error.strerror or str(error), file=error.filename) from None


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.verbose and args.quiet:
        parser.error("-v and -q exclude each other")
    level = logging.DEBUG if args.verbose else logging.ERROR if args.quiet else logging.INFO
    logging.basicConfig(level=level, format="%(message)s", stream=sys.stderr)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        with warnings.catch_warnings():
            _quiet_third_parties(args.verbose)
            code = _run(args)
        sys.stdout.flush()
        return code
    except GstlError as error:
        print(f"gstl {args.command}: error: {error}", file=sys.stderr)
        return 2
    except NoPlan as failure:
        print(f"gstl {args.command}: {failure}", file=sys.stderr)
        for reason in failure.reasons:
            print(f"  - {reason}", file=sys.stderr)
        return 1
    except BrokenPipeError:
        # The reader left (``gstl plan --json | head -1``): stop quietly, and point stdout at
        # /dev/null so the interpreter's last flush cannot complain either.
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 141
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
