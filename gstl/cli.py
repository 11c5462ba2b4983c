"""The ``gstl`` command line.

Each subcommand lives in its own module under :mod:`gstl.commands` and exposes
``register(subparsers)``; the module sets ``func`` on its parser. This file only discovers them,
parses, and turns errors into exit codes: 2 for bad input, 1 for "no plan / infeasible", 0 else.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import pkgutil
import sys
from collections.abc import Sequence

from gstl import commands
from gstl.errors import GstlError, NoPlan

log = logging.getLogger("gstl")


class _Parser(argparse.ArgumentParser):
    """argparse exits with 2 on usage errors already; keep its message to one line."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog="gstl",
        description="Mine GSTL skills from RGB-D demonstrations and plan with them.",
    )
    verbosity = parser.add_mutually_exclusive_group()
    verbosity.add_argument("-v", "--verbose", action="store_true", help="say more")
    verbosity.add_argument("-q", "--quiet", action="store_true", help="only errors and results")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        if info.name.startswith("_"):
            continue
        module = importlib.import_module(f"gstl.commands.{info.name}")
        module.register(subparsers)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    level = logging.DEBUG if args.verbose else logging.ERROR if args.quiet else logging.INFO
    logging.basicConfig(level=level, format="%(message)s", stream=sys.stderr)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    try:
        return int(args.func(args) or 0)
    except GstlError as error:
        print(f"gstl {args.command}: error: {error}", file=sys.stderr)
        return 2
    except NoPlan as failure:
        print(f"gstl {args.command}: {failure}", file=sys.stderr)
        for reason in failure.reasons:
            print(f"  - {reason}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    sys.exit(main())
