"""``gstl data``: where the bundled data is, so a pip install can run the README's examples."""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from gstl.errors import GstlError, check_output_dir
from gstl.resources import shared_dir

ROOTS = ("asp", "data", "encodings")

DESCRIPTION = """\
Print the path of bundled data: the fact files (asp/), the recordings and ontology (data/) and
the encodings (encodings/), inside the installed package or the source checkout. NAME is a path
inside one of them; without NAME, the three folders are printed. --copy DIR copies NAME there
(DIR/<last part of NAME>) so the examples can be edited.

Example:
  gstl data asp/table_setting/domain.lp
  gstl plan "$(gstl data asp/table_setting/domain.lp)" "$(gstl data asp/table_setting/problem.lp)"
  gstl data data/table_setting --copy ./mine-demo
"""


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "data", help="print the path of the bundled data (or copy it)",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("name", nargs="?", metavar="NAME",
                        help="a path inside asp/, data/ or encodings/ (default: the three)")
    parser.add_argument("--copy", metavar="DIR", type=Path,
                        help="copy NAME into this folder instead of only printing its path")
    parser.add_argument("--json", action="store_true", help="print the paths as JSON")
    parser.set_defaults(func=run)


def locate(name: str) -> Path:
    """The bundled file or folder ``name`` (``asp/table_setting/domain.lp``)."""
    parts = Path(name).parts
    if not parts or parts[0] not in ROOTS or ".." in parts or Path(name).is_absolute():
        raise GstlError(f"{name!r}: expected a path inside {', '.join(r + '/' for r in ROOTS)}")
    path = shared_dir(parts[0]).joinpath(*parts[1:])
    if not path.exists():
        raise GstlError(f"{name!r}: no such bundled file or folder")
    return path


def run(args: argparse.Namespace) -> int:
    paths = [locate(args.name)] if args.name else [shared_dir(r) for r in ROOTS]
    if args.copy is not None:
        if not args.name:
            raise GstlError("--copy needs a NAME (e.g. data/table_setting)")
        folder = check_output_dir(args.copy)
        source = paths[0]
        target = folder / source.name
        if target.exists():
            raise GstlError("exists already; remove it or copy elsewhere", file=target)
        if source.is_dir():
            shutil.copytree(source, target)
        else:
            shutil.copy2(source, target)
        paths = [target]
    if args.json:
        print(json.dumps({"paths": [str(p) for p in paths]}))
    else:
        print("\n".join(str(p) for p in paths))
    return 0
