"""Plan files in the formats other planning tools read: IPC, PDDL 2.1 timed plans, gstl's JSON.

One job: a plan (steps, or a verified schedule) → the text of one named format, written whole
or not at all. ``gstl validate`` reads every file written here back.

* **ipc** — one ``(op args)`` a line, as Fast Downward and VAL write them: an action's
  ``pddl_action/2`` text where the task came from PDDL (``gstl import-pddl``), else its name
  ``(a3)``; then ``; cost = N (unit cost)``. A parallel step is written in action-name order
  (its actions do not interfere, so any order is the same plan).
* **pddl21** — ``start: (action) [duration]`` a line, three decimals: ``start`` is the start of
  the action's hand term, ``duration`` the hand term's length (the time the hand is busy), from
  the verified schedule. A time that needs more digits is written with all it needs; a time
  with no finite decimal (1/3) is refused rather than rounded.
* **json** — exactly what ``--json`` prints.

The format follows the file's suffix unless named (:data:`SUFFIXES`; anything else is json).
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Sequence
from fractions import Fraction
from pathlib import Path

from gstl.errors import GstlError, atomic_output
from gstl.planning.schedule import Schedule
from gstl.theory import DomainTheory, Number

FORMATS = ("ipc", "pddl21", "json")
SUFFIXES = {".ipc": "ipc", ".plan": "ipc", ".soln": "ipc", ".sol": "ipc",
            ".pddl21": "pddl21", ".tplan": "pddl21", ".json": "json"}
#: digits after the point beyond which a time is called unwritable (it still has an exact
#: decimal, but not one a planner's parser is likely to take)
_MAX_DIGITS = 12


def plan_format(path: str | os.PathLike[str], fmt: str | None = None) -> str:
    """The named format, or the one the file's suffix stands for (json for any other)."""
    if fmt is not None:
        if fmt not in FORMATS:
            raise GstlError(f"plan format must be one of {', '.join(FORMATS)}, found {fmt!r}")
        return fmt
    return SUFFIXES.get(Path(path).suffix.lower(), "json")


def _pddl_texts(theory: DomainTheory) -> dict[str, str]:
    from gstl.pddl.importer import pddl_actions

    return pddl_actions(theory)


def action_text(name: str, texts: dict[str, str]) -> str:
    """``(op args)`` for one action: its PDDL text, normalised to one pair of parentheses."""
    text = texts.get(name)
    if text is None:
        return f"({name})"
    return "(" + " ".join(text.strip().strip("()").split()) + ")"


def ipc_text(theory: DomainTheory, steps: Sequence[Iterable[str]],
             notes: Iterable[str] = ()) -> str:
    """The IPC plan of ``steps``: one action a line, steps in order, a step in name order."""
    texts = _pddl_texts(theory)
    actions = [a for step in steps for a in sorted(step)]
    if not actions:
        raise GstlError("the plan has no actions: an IPC plan file needs at least one line")
    lines = [action_text(a, texts) for a in actions]
    lines += [f"; {note}" for note in notes]
    lines.append(f"; cost = {len(actions)} (unit cost)")
    return "\n".join(lines) + "\n"


def decimal(value: Number, what: str,
            instead: str = "write --plan-format json instead") -> str:
    """``value`` with three decimals, or as many more as it needs; never rounded."""
    exact = Fraction(value)
    for digits in range(3, _MAX_DIGITS + 1):
        scaled = exact * 10 ** digits
        if scaled.denominator == 1:
            sign = "-" if scaled < 0 else ""
            whole, part = divmod(abs(scaled.numerator), 10 ** digits)
            return f"{sign}{whole}.{part:0{digits}d}"
    raise GstlError(f"{what} is {exact}, which has no exact decimal of at most {_MAX_DIGITS} "
                    f"digits: PDDL would round it ({instead})")


def pddl21_text(theory: DomainTheory, schedule: Schedule) -> str:
    """The PDDL 2.1 timed plan: each action at its hand term's start, for its hand term's
    length, in the order of the schedule (start, step, name)."""
    texts = _pddl_texts(theory)
    _check_step_order(schedule)
    lines = []
    for a in schedule.ordered():
        start = decimal(a.start, f"the start of {a.label}")
        length = decimal(a.end - a.start, f"the hand term length of {a.label}")
        lines.append(f"{start}: {action_text(a.action, texts)} [{length}]")
    if not lines:
        raise GstlError("the plan has no actions: a PDDL 2.1 plan file needs at least one line")
    lines.append(f"; makespan = {decimal(schedule.makespan, 'the makespan')}")
    return "\n".join(lines) + "\n"


def _check_step_order(schedule: Schedule) -> None:
    """A timed plan's reader makes one step of the actions that start together, in start order
    (PDDL 2.1 has no steps): refuse a schedule that reading would reorder or merge."""
    acts = schedule.ordered()
    for x, y in zip(acts, acts[1:], strict=False):
        if x.step > y.step or (x.start == y.start and x.step != y.step):
            raise GstlError(f"{y.label} starts at {decimal(y.start, 'a start')} with or before "
                            f"{x.label}, of another step: a PDDL 2.1 plan would read them as one "
                            "step or in the other order (write --plan-format json or ipc)")


def write_plan_file(path: str | os.PathLike[str], text: str) -> Path:
    """Write one plan file whole, or leave nothing (and no earlier file replaced) on failure."""
    target = Path(path)
    if target.is_dir():
        raise GstlError("the plan file names a directory", file=target)
    try:
        with atomic_output(target) as handle:
            handle.write(text)
    except OSError as error:
        raise GstlError(f"cannot write the plan file ({error.strerror})", file=target) from None
    return target


def target_format(path: str | os.PathLike[str], fmt: str | None, *, timed: bool) -> str:
    """The format a command will write, checked before it plans: a PDDL 2.1 plan needs times,
    which only a verified schedule has (``gstl plan``, not ``gstl propose``)."""
    fmt = plan_format(path, fmt)
    if fmt == "pddl21" and not timed:
        raise GstlError("a PDDL 2.1 plan needs times, and gstl propose has none (it orders "
                        "actions only): write --plan-format ipc or json, or use gstl plan",
                        file=path)
    if Path(path).is_dir():
        raise GstlError("the plan file names a directory", file=path)
    return fmt


def save_plan(path: str | os.PathLike[str], fmt: str, theory: DomainTheory,
              steps: Sequence[Iterable[str]], *, schedule: Schedule | None = None,
              json_text: str | None = None, notes: Iterable[str] = ()) -> Path:
    """Write the plan in ``fmt``: ``steps`` for ipc, ``schedule`` for pddl21, ``json_text``
    (what ``--json`` prints) for json."""
    if fmt == "json":
        if json_text is None:
            raise ValueError("json plan files need the --json text")
        text = json_text.rstrip("\n") + "\n"
    elif fmt == "pddl21":
        if schedule is None:
            raise ValueError("pddl21 plan files need a schedule")
        text = pddl21_text(theory, schedule)
    else:
        text = ipc_text(theory, steps, notes)
    return write_plan_file(path, text)
