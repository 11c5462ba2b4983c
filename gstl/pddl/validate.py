"""Check a plan against the original PDDL with unified-planning's sequential plan validator.

The second opinion on every plan of an imported task: the project's simulator checks the plan on
the ground facts, this checks it on the lifted PDDL the facts came from, with a validator nobody
here wrote. A parallel step is checked in two orders (sorted and reversed); a step whose actions
interfere fails in at least one of them for the tasks we test.
"""

from __future__ import annotations

import os
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from gstl.errors import GstlError
from gstl.pddl.either import EitherCompilation
from gstl.pddl.importer import _quiet_environment, read_task


@dataclass(frozen=True)
class Verdict:
    valid: bool
    reason: str  # empty when valid


def _instances(problem, compiled: EitherCompilation, texts: Iterable[str], source: Path):
    """The user's ground actions as the compiled task's (a split action by its objects' types)."""
    from unified_planning.plans import ActionInstance

    out = []
    for text in texts:
        words = text.strip().strip("()").split()
        if not words:
            raise GstlError(f"empty PDDL action {text!r}", file=source)
        try:
            objects = [problem.object(w) for w in words[1:]]
            kinds = [str(o.type.name).lower() if o.type is not None else "object"
                     for o in objects]
            action = problem.action(compiled.variant(words[0], kinds))
        except Exception:
            raise GstlError(f"PDDL action {text} names an unknown action or object",
                            file=source) from None
        out.append(ActionInstance(action, objects))
    return out


def validate_sequence(domain: str | os.PathLike[str], task: str | os.PathLike[str],
                      plan: Sequence[str], *, read=None) -> Verdict:
    """Validate a sequence of ground PDDL actions, ``["(pick ball1 rooma left)", ...]``."""
    from unified_planning.engines import ValidationResultStatus
    from unified_planning.plans import SequentialPlan
    from unified_planning.shortcuts import PlanValidator

    _quiet_environment()
    problem, compiled = read if read is not None else read_task(domain, task)
    plan_ = SequentialPlan(_instances(problem, compiled, plan, Path(task)))
    with PlanValidator(name="sequential_plan_validator") as validator:
        result = validator.validate(problem, plan_)
    if result.status == ValidationResultStatus.VALID:
        return Verdict(True, "")
    reason = result.reason.name.lower() if result.reason is not None else "invalid"
    detail = f" at action {result.inapplicable_action}" if result.inapplicable_action else ""
    return Verdict(False, f"{reason}{detail}")


def validate_steps(domain: str | os.PathLike[str], task: str | os.PathLike[str],
                   steps: Sequence[Iterable[str]], pddl_action: Mapping[str, str]) -> Verdict:
    """Validate a (parallel) plan of fact-schema action names, mapped through ``pddl_action``."""
    read = read_task(domain, task)
    try:
        ordered = [sorted(pddl_action[a] for a in step) for step in steps]
    except KeyError as missing:
        raise GstlError(f"action {missing.args[0]} has no pddl_action fact") from None
    forward = [text for step in ordered for text in step]
    verdict = validate_sequence(domain, task, forward, read=read)
    if not verdict.valid or all(len(step) < 2 for step in ordered):
        return verdict
    backward = [text for step in ordered for text in reversed(step)]
    verdict = validate_sequence(domain, task, backward, read=read)
    if not verdict.valid:
        return Verdict(False, f"a step's actions interfere (reversed order: {verdict.reason})")
    return verdict
