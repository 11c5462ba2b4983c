"""``gstl validate``: re-check a plan file against a domain and a problem, apart from the planner.

Three plan formats, told apart by their content (``--format`` forces one):

* **json** — gstl's own: ``gstl plan --json`` (steps, and the schedule with every occurrence:
  the full timing is checked) or ``gstl propose --json`` (every candidate's steps);
* **ipc** — one ``(op args)`` per line, ``;`` comments; an action is found through its
  ``pddl_action/2`` text where the task came from PDDL, else by its name, ``(a3)``;
* **timed** — PDDL 2.1: ``start: (op args) [duration]`` per line. The given times are checked
  (orders, agents, deadline); each action's hand term is [start, start+duration].
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Iterator
from dataclasses import dataclass
from fractions import Fraction

from gstl.errors import GstlError, loads_json, read_user_text
from gstl.planning.schedule import ActionTiming, Link, Occurrence, Schedule, Window
from gstl.planning.simulator import interference
from gstl.planning.validation import Failure, Validation, pddl_source, validate
from gstl.space.allen import Allen
from gstl.theory import DomainTheory, Number, Problem

DESCRIPTION = """\
Re-check PLAN for PROBLEM.lp with the actions of DOMAIN.lp, independently of the planner:
simulate the steps (preconditions, interference, effects, goals), check the schedule against
the states (occurrences, one agent one thing at a time, makespan and deadline), and monitor each
action's GSTL formula and the task psi on the term signals. PLAN is gstl's JSON (gstl plan
--json or gstl propose --json), an IPC plan ("(op args)" lines) or a PDDL 2.1 timed plan
("0.000: (op args) [5.000]" lines). Exit 0 valid, 1 invalid (the first failing step and term),
2 on bad input.

Example:
  gstl plan asp/table_setting/domain.lp asp/table_setting/problem.lp --json > plan.json
  gstl validate asp/table_setting/domain.lp asp/table_setting/problem.lp plan.json
"""

FORMATS = ("json", "ipc", "timed")


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = subparsers.add_parser(
        "validate", help="re-check a plan file (gstl JSON, IPC or PDDL 2.1 timed plan)",
        description=DESCRIPTION, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("domain", metavar="DOMAIN.lp", help="domain theory facts")
    parser.add_argument("problem", metavar="PROBLEM.lp", nargs="?",
                        help="problem facts (init, goal, deadline); optional when DOMAIN.lp "
                             "holds them too, as `gstl import-pddl -o` writes")
    parser.add_argument("plan", metavar="PLAN", help="the plan file")
    parser.add_argument("--format", choices=FORMATS, help="the plan's format (default: detect)")
    parser.add_argument("--deadline", metavar="T",
                        help="deadline (default: the JSON's, else the problem's deadline/1)")
    parser.add_argument("--durations", metavar="FILE",
                        help="duration(A, Min, Max) facts the plan was made with")
    parser.add_argument("--task", metavar="TEXT", help="task formula psi the plan was made for")
    parser.add_argument("--pddl", nargs=2, metavar=("DOMAIN.pddl", "TASK.pddl"),
                        help="also run unified-planning's validator on the original PDDL")
    parser.add_argument("--json", action="store_true", help="print the validation as JSON")
    parser.add_argument("--trust", action="store_true",
                        help="allow #script and outside #include in the fact files")
    parser.set_defaults(func=run)


# --------------------------------------------------------------------------- plan files


@dataclass(frozen=True)
class PlanFile:
    """One plan read from a file: its steps and, where the file gives times, a schedule."""

    steps: tuple[tuple[str, ...], ...]
    schedule: Schedule | None = None
    timed_only: bool = False  # the schedule has action intervals only (a timed plan)
    deadline: Number | None = None  # the deadline the JSON says it was verified against
    label: str = "plan"


def detect(text: str) -> str:
    """json for a JSON object; timed when the first plan line reads ``start: (…``; else ipc."""
    if text.lstrip().startswith("{"):
        return "json"
    for _, line in _lines(text):
        head, sep, _rest = line.partition(":")
        if sep and _is_number(head.strip()):
            return "timed"
        return "ipc"
    return "ipc"


def _lines(text: str) -> Iterator[tuple[int, str]]:
    """(line number, content) of every line that is not blank or a ``;`` comment."""
    for number, raw in enumerate(text.splitlines(), start=1):
        line = raw.split(";", 1)[0].strip()
        if line:
            yield number, line


def _is_number(text: str) -> bool:
    try:
        Fraction(text)
    except (ValueError, ZeroDivisionError):
        return False
    return True


def _number(text: str, what: str, file: str, line: int) -> Number:
    try:
        value = Fraction(text.strip())
    except (ValueError, ZeroDivisionError):
        raise GstlError(f"{what} must be a number, found {text.strip()!r}", file=file,
                        line=line) from None
    if value < 0:
        raise GstlError(f"{what} must not be negative, found {text.strip()}", file=file,
                        line=line)
    return int(value) if value.denominator == 1 else value


class ActionNames:
    """Plan-file action texts → the theory's action names: through ``pddl_action/2`` texts
    (case and spacing as PDDL ignores them), or the action's own name ``(a3)``."""

    def __init__(self, theory: DomainTheory) -> None:
        from gstl.pddl.importer import pddl_actions

        self.theory = theory
        self.by_text = {self.key(text): name for name, text in pddl_actions(theory).items()}

    @staticmethod
    def key(text: str) -> str:
        return " ".join(text.strip().lower().strip("()").split())

    def find(self, expr: str, file: str, line: int) -> str:
        if not (expr.startswith("(") and expr.endswith(")")) or "(" in expr[1:-1] \
                or ")" in expr[1:-1]:
            raise GstlError(f"expected one action as (name args), found {expr!r}", file=file,
                            line=line)
        words = expr[1:-1].split()
        if not words:
            raise GstlError("empty action ()", file=file, line=line)
        name = self.by_text.get(self.key(expr))
        if name is None and len(words) == 1:
            # PDDL names ignore case; the theory's are lower-case clingo constants
            name = next((n for n in (words[0], words[0].lower()) if n in self.theory.actions),
                        None)
        if name is None:
            how = ("no pddl_action/2 text or action name matches it" if self.by_text
                   else "the domain has no such action")
            raise GstlError(f"unknown action {expr} ({how})", file=file, line=line)
        return name


def read_ipc(text: str, theory: DomainTheory, file: str) -> PlanFile:
    names = ActionNames(theory)
    steps = [(names.find(line, file, number),) for number, line in _lines(text)]
    if not steps:
        raise GstlError("the plan file has no action lines", file=file)
    return PlanFile(tuple(steps))


def read_timed(text: str, theory: DomainTheory, file: str) -> PlanFile:
    """``start: (op args) [duration]``; actions that start together form one step."""
    names = ActionNames(theory)
    rows: list[tuple[Number, Number, str, int]] = []
    for number, line in _lines(text):
        head, sep, rest = line.partition(":")
        if not sep:
            raise GstlError(f"expected 'start: (action) [duration]', found {line!r}",
                            file=file, line=number)
        start = _number(head, "start time", file, number)
        rest = rest.strip()
        close = rest.find(")")
        if not rest.startswith("(") or close < 0:
            raise GstlError(f"expected '(action)' after the start time, found {rest!r}",
                            file=file, line=number)
        name = names.find(rest[:close + 1], file, number)
        tail = rest[close + 1:].strip()
        if not (tail.startswith("[") and tail.endswith("]")):
            raise GstlError(f"expected '[duration]' after the action, found {tail!r}",
                            file=file, line=number)
        duration = _number(tail[1:-1], "duration", file, number)
        rows.append((start, duration, name, number))
    if not rows:
        raise GstlError("the plan file has no action lines", file=file)
    starts = sorted({r[0] for r in rows})
    step_of = {s: k for k, s in enumerate(starts, start=1)}
    actions = []
    for start, duration, name, _ in rows:
        action = theory.actions[name]
        hand = action.hand_term or f"{name}'"
        end = start + duration
        actions.append(ActionTiming(name, step_of[start], action.agent, start, end, duration,
                                    (Window(hand, "hand", start, end, ""),)))
    steps = [tuple(sorted(a.action for a in actions if a.step == k))
             for k in range(1, len(starts) + 1)]
    makespan = max(a.end for a in actions)
    schedule = Schedule(tuple(actions), (), makespan, origin=min(starts))
    return PlanFile(tuple(steps), schedule, timed_only=True)


# --------------------------------------------------------------------------- gstl's JSON


class _Json:
    """Typed access to a JSON plan; every error names the file and the field's path."""

    def __init__(self, file: str) -> None:
        self.file = file

    def error(self, path: str, expected: str, found: object) -> GstlError:
        return GstlError(f"{path}: expected {expected}, found {json.dumps(found)[:60]}",
                         file=self.file)

    def obj(self, value: object, path: str) -> dict:
        if not isinstance(value, dict):
            raise self.error(path, "an object", value)
        return value

    def field(self, obj: dict, key: str, path: str):
        if key not in obj:
            raise GstlError(f"{path}: missing field {key!r}", file=self.file)
        return obj[key]

    def list(self, value: object, path: str) -> list:
        if not isinstance(value, list):
            raise self.error(path, "a list", value)
        return value

    def str(self, value: object, path: str, optional: bool = False) -> str | None:
        if value is None and optional:
            return None
        if not isinstance(value, str) or not value:
            raise self.error(path, "a name", value)
        return value

    def num(self, value: object, path: str, optional: bool = False) -> Number | None:
        if value is None and optional:
            return None
        if isinstance(value, bool) or not isinstance(value, int | float):
            raise self.error(path, "a number", value)
        frac = _exact(value) if isinstance(value, float) else Fraction(value)
        if frac < 0:
            raise self.error(path, "a number ≥ 0", value)
        return int(frac) if frac.denominator == 1 else frac

    def int(self, value: object, path: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise self.error(path, "a step number ≥ 1", value)
        return value

    def index(self, value: object, path: str) -> int:
        if isinstance(value, bool) or not isinstance(value, int) or value < 0:
            raise self.error(path, "a window index ≥ 0", value)
        return value

    def bool(self, value: object, path: str) -> bool:
        if not isinstance(value, bool):
            raise self.error(path, "true or false", value)
        return value


def _exact(value: float) -> Fraction:
    """The number a JSON float stands for. gstl writes exact Fractions as floats (62/3 as
    20.666666666666668): the simplest fraction whose float is exactly the value is taken (one
    rule for every number, denominators up to 10^6), else the float's decimal text."""
    simple = Fraction(value).limit_denominator(10**6)
    return simple if float(simple) == value else Fraction(repr(value))


def read_json(text: str, theory: DomainTheory, file: str) -> list[PlanFile]:
    data = loads_json(text, file)
    j = _Json(file)
    data = j.obj(data, "the plan")
    if "candidates" in data and "status" not in data:  # gstl propose --json
        plans = []
        for i, cand in enumerate(j.list(data["candidates"], "candidates")):
            path = f"candidates[{i}]"
            cand = j.obj(cand, path)
            steps = _steps(j, j.field(cand, "steps", path), f"{path}.steps", theory)
            plans.append(PlanFile(steps, label=f"candidate {i + 1}"))
        if not plans:
            raise GstlError("candidates: the JSON holds no candidate", file=file)
        return plans
    if "status" in data and not data.get("actions"):
        raise GstlError(f"the JSON holds no plan (status {data['status']})", file=file)
    actions = tuple(_timing(j, a, f"actions[{i}]", theory)
                    for i, a in enumerate(j.list(j.field(data, "actions", "the plan"),
                                                 "actions")))
    occurrences = tuple(_occurrence(j, o, f"occurrences[{i}]")
                        for i, o in enumerate(j.list(j.field(data, "occurrences", "the plan"),
                                                     "occurrences")))
    deadline = j.num(data.get("deadline"), "deadline", optional=True)
    schedule = Schedule(actions, occurrences, j.num(j.field(data, "makespan", "the plan"),
                                                    "makespan"),
                        origin=j.num(data.get("origin", 1), "origin"), deadline=deadline,
                        goal_time=j.num(data.get("goal_time"), "goal_time", optional=True))
    by_step: dict[int, list[str]] = {}
    for a in actions:
        by_step.setdefault(a.step, []).append(a.action)
    steps = tuple(tuple(sorted(by_step[k])) for k in sorted(by_step))
    return [PlanFile(steps, schedule, deadline=deadline)]


def _action(j: _Json, value: object, path: str, theory: DomainTheory) -> str:
    name = j.str(value, path)
    if name not in theory.actions:
        raise GstlError(f"{path}: unknown action {name}", file=j.file)
    return name


def _steps(j: _Json, value: object, path: str, theory: DomainTheory) -> tuple:
    return tuple(tuple(_action(j, a, f"{path}[{k}][{i}]", theory)
                       for i, a in enumerate(j.list(step, f"{path}[{k}]")))
                 for k, step in enumerate(j.list(value, path)))


def _timing(j: _Json, value: object, path: str, theory: DomainTheory) -> ActionTiming:
    a = j.obj(value, path)
    windows = tuple(
        Window(j.str(j.field(w, "term", p), f"{p}.term"),
               j.str(j.field(w, "role", p), f"{p}.role"),
               j.num(j.field(w, "start", p), f"{p}.start"),
               j.num(j.field(w, "end", p), f"{p}.end"),
               j.str(w.get("occurrence"), f"{p}.occurrence", optional=True) or "")
        for i, w0 in enumerate(j.list(a.get("windows", []), f"{path}.windows"))
        for p in [f"{path}.windows[{i}]"] for w in [j.obj(w0, p)])
    links = []
    for i, lk0 in enumerate(j.list(a.get("links", []), f"{path}.links")):
        p = f"{path}.links[{i}]"
        lk = j.obj(lk0, p)
        rel = j.str(j.field(lk, "relation", p), f"{p}.relation")
        try:
            allen = Allen(rel)
        except ValueError:
            raise j.error(f"{p}.relation", "an Allen relation", rel) from None
        links.append(Link(j.index(j.field(lk, "left", p), f"{p}.left"), allen,
                          j.index(j.field(lk, "right", p), f"{p}.right"),
                          j.num(j.field(lk, "start", p), f"{p}.start"),
                          j.num(j.field(lk, "end", p), f"{p}.end")))
    params = j.obj(a.get("parameters", {}), f"{path}.parameters")
    return ActionTiming(
        _action(j, j.field(a, "action", path), f"{path}.action", theory),
        j.int(j.field(a, "step", path), f"{path}.step"),
        j.str(a.get("agent"), f"{path}.agent", optional=True),
        j.num(j.field(a, "start", path), f"{path}.start"),
        j.num(j.field(a, "end", path), f"{path}.end"),
        j.num(a.get("duration"), f"{path}.duration", optional=True),
        windows, tuple(links),
        {k: j.num(v, f"{path}.parameters.{k}") for k, v in sorted(params.items())})


def _occurrence(j: _Json, value: object, path: str) -> Occurrence:
    o = j.obj(value, path)
    return Occurrence(j.str(j.field(o, "id", path), f"{path}.id"),
                      j.str(j.field(o, "term", path), f"{path}.term"),
                      j.num(j.field(o, "start", path), f"{path}.start"),
                      j.num(j.field(o, "end", path), f"{path}.end", optional=True),
                      j.str(j.field(o, "source", path), f"{path}.source"),
                      j.str(o.get("ended_by"), f"{path}.ended_by", optional=True),
                      j.bool(o.get("hand", False), f"{path}.hand"))


def read_plan(path: str, theory: DomainTheory, fmt: str | None = None) -> list[PlanFile]:
    """The plan(s) in a file, in the given or detected format."""
    text = read_user_text(path, "plan file")
    fmt = fmt or detect(text)
    if fmt == "json":
        return read_json(text, theory, path)
    if fmt == "timed":
        return [read_timed(text, theory, path)]
    return [read_ipc(text, theory, path)]


# --------------------------------------------------------------------------- checking


def overlap_interference(theory: DomainTheory, schedule: Schedule) -> list[Failure]:
    """Actions of different steps that run at the same time must not interfere either (a
    timed plan's steps are its distinct start times)."""
    out = []
    acts = sorted(schedule.actions, key=lambda a: (a.start, a.step, a.action))
    for i, x in enumerate(acts):
        for y in acts[i + 1:]:
            if x.step == y.step or y.start > x.end or (x.agent is not None
                                                        and x.agent == y.agent):
                continue  # one step: simulated; one agent: the agent check names it
            why = interference(theory.actions[x.action], theory.actions[y.action])
            if why:
                out.append(Failure("interference", f"{why} (they run at the same time)",
                                   y.step, y.action))
    return out


def check(theory: DomainTheory, problem: Problem, plan: PlanFile, *,
          deadline: Number | None = None, task=None, pddl=None) -> Validation:
    result = validate(theory, problem, [list(s) for s in plan.steps], plan.schedule,
                      deadline=deadline if deadline is not None else plan.deadline, task=task,
                      timed_only=plan.timed_only, pddl=pddl)
    if plan.timed_only and plan.schedule is not None:
        extra = overlap_interference(theory, plan.schedule)
        if extra:
            failures = result.failures + tuple(extra)
            result = Validation(False, failures, result.steps_simulated,
                                result.formulas_monitored, result.checks, result.scale,
                                result.states)
    return result


def run(args: argparse.Namespace) -> int:
    from gstl.commands.plan import parse_number
    from gstl.planning.loop import timed_theory
    from gstl.theory import load, load_durations

    theory, problem = load(args.domain, args.problem, trust=args.trust)
    durations = (load_durations(args.durations, trust=args.trust, actions=theory.actions)
                 if args.durations else None)
    theory = timed_theory(theory, problem, durations)
    deadline = None if args.deadline is None else parse_number(args.deadline, "--deadline")
    task = None
    if args.task:
        from gstl.logic import parse
        from gstl.planning.temporal import check_task

        task = parse(args.task, source="--task")
        check_task(task, theory)
    pddl = tuple(args.pddl) if args.pddl else pddl_source(theory)
    if pddl is not None:
        from gstl.pddl.importer import _quiet_environment

        _quiet_environment()  # a missing extra is bad input: exit 2 naming it
    plans = read_plan(args.plan, theory, args.format)
    results = [check(theory, problem, p, deadline=deadline, task=task, pddl=pddl)
               for p in plans]
    ok = all(r.valid for r in results)
    if args.json:
        if len(plans) == 1:
            out = results[0].to_json()
        else:
            out = {"valid": ok, "candidates": [
                {"candidate": p.label, "steps": [list(s) for s in p.steps], **r.to_json()}
                for p, r in zip(plans, results, strict=True)]}
        print(json.dumps(out, indent=2, ensure_ascii=False))
        return 0 if ok else 1
    for plan, result in zip(plans, results, strict=True):
        prefix = f"{plan.label}: " if len(plans) > 1 else ""
        if result.valid:
            print(f"{prefix}{result.summary()}")
            continue
        print(f"{prefix}invalid: {result.failures[0].text()}")
        for failure in result.failures[1:]:
            print(f"  - {failure.text()}")
    if pddl is None and ActionNames(theory).by_text:
        print("note: the PDDL validator did not run (pass --pddl DOMAIN.pddl TASK.pddl)")
    return 0 if ok else 1
