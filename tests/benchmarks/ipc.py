"""The shared IPC tasks the planning benchmarks read, picked by ``domain:A-B`` specs, and the
geometric mean their ratios are reported with. A sibling module: benchmarks run as scripts."""

from __future__ import annotations

import math
from pathlib import Path

BENCH = Path("/work/shared/benchmarks/pddl")


def selected(specs: list[str]) -> list[tuple[str, Path]]:
    """``("blocks", …/task01.pddl)`` for each existing task a ``domain:A-B`` (or ``domain:N``)
    spec names, in spec order."""
    out = []
    for spec in specs:
        domain, _, numbers = spec.partition(":")
        low, _, high = numbers.partition("-")
        for i in range(int(low), int(high or low) + 1):
            task = BENCH / domain / f"task{i:02d}.pddl"
            if task.is_file():
                out.append((domain, task))
    return out


def geo(xs: list[float]) -> float:
    """Geometric mean (nan for none)."""
    return math.exp(sum(map(math.log, xs)) / len(xs)) if xs else float("nan")
