"""Ground the proposer's encodings with plain clingo calls, phase by phase as the driver does."""

from __future__ import annotations

import clingo

from gstl.planning.proposer import PHASES
from gstl.resources import encodings_dir


def ground(facts: str, horizon: int, phases=PHASES) -> clingo.Control:
    """base, then step(t) and check(t) in separate calls, as the driver does."""
    ctl = clingo.Control(["-Wno-atom-undefined", "0"])
    ctl.add("base", [], facts)
    for phase in phases:
        ctl.load(str(encodings_dir() / f"{phase}.lp"))
    ctl.ground([("base", [])])
    ctl.ground([("check", [clingo.Number(0)])])
    for t in range(1, horizon + 1):
        ctl.ground([("step", [clingo.Number(t)])])
        ctl.ground([("check", [clingo.Number(t)])])
    return ctl
