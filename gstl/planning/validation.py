"""The plan validator: every plan gstl returns is re-checked here, apart from the verifier.

The verifier (:mod:`gstl.planning.verifier`) builds a schedule with an SMT encoding; this module
takes the *result* — the steps and the :class:`~gstl.planning.schedule.Schedule` — and checks it
with other means, so that a defect of the encoding cannot pass unnoticed:

* **State transitions.** The steps are simulated from the initial terms: preconditions and
  interference with :func:`gstl.planning.simulator.step_problems`, effects with
  :meth:`gstl.theory.Action.effects_in` (conditional effects read in the state before the step),
  goals in the last state.
* **The schedule against the states.** Every occurrence starts at the origin (an initial term)
  or inside the hand term of an action that adds it, and ends inside the hand term of an action
  that deletes it; every effect that fires has its occurrence unless the term already held (no
  effect is ever dropped); every precondition holds when its action starts; every
  hand term occurrence is exactly its action's interval; one agent does one thing at a time (its
  hand terms stand in Allen ``b``); the makespan covers every window and, with a deadline, is
  within it.
* **Timing, by monitoring.** Each term's Boolean signal is built from its occurrences and the
  offline monitor (:class:`gstl.monitor.Monitor`) evaluates each action's GSTL formula with its
  solved parameters, and the task ψ (the verifier's formula, or ◇[0,deadline] of the goals).

The time grid: schedules may hold Fractions (durations such as 2.5 s). Every time of the schedule
and every bound of the monitored formulas is multiplied by ``scale`` = 2·L, L the least common
multiple of their denominators, so every endpoint is a whole grid point and the monitor (whole
frames only) reads them exactly. The factor 2 puts a grid point strictly between any two times
that differ by 1/L or more, so two occurrences of one term that do not share a time stay two
runs of its signal (on the bare grid L, [1,5] and [6,9] would merge into one run and hide the
moment the term is false). Times outside the signal are false, as in the monitor.

``validate`` returns a :class:`Validation` (immutable): ``valid``, every failure with its step,
action, term and rule, and what was checked. :class:`InvalidPlan` is raised by the planner when
a plan it was about to return fails: that is a bug of gstl, not of the input.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from fractions import Fraction
from pathlib import Path

import numpy as np

from gstl.errors import GstlError
from gstl.logic.ast import (
    Always,
    And,
    Atom,
    Bound,
    Eventually,
    Formula,
    Interval,
    Not,
    Or,
    Until,
    UntilLink,
    instantiate,
    is_spatial,
    parameters,
)
from gstl.planning.schedule import ActionTiming, Occurrence, Schedule
from gstl.planning.simulator import interference, simulate
from gstl.space.allen import Allen, relation
from gstl.theory import DomainTheory, Number, Problem

#: The longest signal the validator builds (grid points); finer schedules are refused.
MAX_GRID = 2_000_000

#: The rules a failure can name.
RULES = ("unknown-action", "precondition", "interference", "goal", "states", "occurrence", "effect",
         "hand", "agent", "duration", "makespan", "deadline", "window", "formula", "task", "pddl")


@dataclass(frozen=True)
class Failure:
    """One check that failed: the rule, where (step, action, term) and what was wrong."""

    rule: str
    message: str
    step: int | None = None
    action: str | None = None
    term: str | None = None

    def text(self) -> str:
        where = ""
        if self.step is not None:
            where = f"step {self.step}" + (f" ({self.action})" if self.action else "") + ": "
        elif self.action:
            where = f"{self.action}: "
        return where + self.message

    def to_json(self) -> dict:
        return {"rule": self.rule, "step": self.step, "action": self.action, "term": self.term,
                "message": self.message, "text": self.text()}


@dataclass(frozen=True)
class Validation:
    """The outcome of re-checking one plan."""

    valid: bool
    failures: tuple[Failure, ...]
    steps_simulated: int
    formulas_monitored: int
    checks: tuple[str, ...]  # which families of checks ran ("states", "agents", …)
    scale: int = 1  # grid points per time unit of the monitored signals
    states: tuple[frozenset[str], ...] = ()

    def summary(self) -> str:
        head = "valid" if self.valid else f"INVALID ({len(self.failures)} failure(s))"
        monitored = (f", monitored {self.formulas_monitored} formula"
                     f"{'s' if self.formulas_monitored != 1 else ''}")
        pddl = ", checked by unified-planning" if "pddl" in self.checks else ""
        return (f"{head} (simulated {self.steps_simulated} step"
                f"{'s' if self.steps_simulated != 1 else ''}{monitored}{pddl})")

    def to_json(self) -> dict:
        return {"valid": self.valid, "failures": [f.to_json() for f in self.failures],
                "steps_simulated": self.steps_simulated,
                "formulas_monitored": self.formulas_monitored, "checks": list(self.checks),
                "scale": self.scale}


class InvalidPlan(RuntimeError):
    """A plan the planner was about to return failed its re-check: a defect of gstl (the
    verifier and the validator disagree), never a property of the input."""

    def __init__(self, validation: Validation) -> None:
        first = validation.failures[0]
        super().__init__(f"internal error: a verified plan failed its re-check "
                         f"[{first.rule}] {first.text()}"
                         + (f" (and {len(validation.failures) - 1} more)"
                            if len(validation.failures) > 1 else ""))
        self.validation = validation


# --------------------------------------------------------------------------- state transitions


def steps_of(schedule: Schedule) -> list[list[str]]:
    """The proposer's steps of a schedule (actions grouped by their step number)."""
    by_step: dict[int, list[str]] = {}
    for a in schedule.actions:
        by_step.setdefault(a.step, []).append(a.action)
    return [sorted(by_step[k]) for k in sorted(by_step)]


def simulate_steps(theory: DomainTheory, problem: Problem, steps: Sequence[Iterable[str]],
                   ) -> tuple[list[frozenset[str]], list[Failure]]:
    """The states a plan passes through and what fails on the way. Interference is the
    simulator's (:func:`gstl.planning.simulator.interference`) plus, for conditional effects,
    what the actions really delete in the state; effects are ``Action.effects_in``."""
    state = frozenset(problem.init)
    states = [state]
    failures: list[Failure] = []
    for k, step in enumerate(steps, start=1):
        names = sorted(step)
        known = []
        for name in names:
            action = theory.actions.get(name)
            if action is None:
                failures.append(Failure("unknown-action", f"unknown action {name}", k, name))
                continue
            known.append(action)
            missing = sorted(action.pre - state)
            if missing:
                failures.append(Failure("precondition", f"precondition {', '.join(missing)} "
                                        "does not hold", k, name, missing[0]))
        effects = {a.name: a.effects_in(state) for a in known}
        for i, a in enumerate(known):
            for b in known[i + 1:]:
                why = interference(a, b)
                if why:
                    failures.append(Failure("interference", why, k, b.name))
                    continue
                for x, y in ((a, b), (b, a)):  # conditional effects can interfere, too
                    hit = effects[x.name][1] & (y.pre | effects[y.name][0])
                    if hit:
                        failures.append(Failure(
                            "interference", f"{x.name} deletes {', '.join(sorted(hit))} "
                            f"(a conditional effect in this state), which {y.name} needs or "
                            "adds", k, y.name, sorted(hit)[0]))
        removed = frozenset().union(*(effects[a.name][1] for a in known))
        added = frozenset().union(*(effects[a.name][0] for a in known))
        state = frozenset((state - removed) | added)
        states.append(state)
    missing = problem.goal - state
    for term in sorted(missing):
        failures.append(Failure("goal", f"goal {term} does not hold at the end of the plan",
                                term=term))
    if not failures and not any(theory.actions[n].conditional for s in steps for n in s):
        # the simulator itself must tell the same story (it reads unconditional effects)
        other = simulate(theory, problem, steps)
        if list(other.states) != states or not other.valid:
            failures.append(Failure("states", "the simulator disagrees: "
                                    + "; ".join(other.problems or ["other states"])))
    return states, failures


# --------------------------------------------------------------------------- the time grid


def _denominators(values: Iterable[Number | None]) -> int:
    lcm = 1
    for v in values:
        if v is None:
            continue
        d = Fraction(v).denominator
        lcm = lcm * d // math.gcd(lcm, d)
    return lcm


def _schedule_times(schedule: Schedule) -> list[Number | None]:
    out: list[Number | None] = [schedule.makespan, schedule.origin, schedule.deadline,
                                schedule.goal_time]
    for o in schedule.occurrences:
        out += [o.start, o.end]
    for a in schedule.actions:
        out += [a.start, a.end]
        out += [x for w in a.windows for x in (w.lo, w.hi)]
        out += [x for lk in a.links for x in (lk.lo, lk.hi)]
        out += list(a.parameters.values())
    return out


def _formula_bounds(formula: Formula) -> list[Number]:
    out: list[Number] = []
    for node in formula.walk():
        intervals: list[Interval] = []
        if isinstance(node, Always | Eventually):
            intervals.append(node.interval)
        elif isinstance(node, Until):
            intervals += [lk.interval for lk in node.links if lk.interval is not None]
        for iv in intervals:
            out += [iv.lo.value(), iv.hi.value()]
    return out


def _scaled(formula: Formula, k: int) -> Formula:
    """The formula with every interval bound multiplied by ``k`` (numeric bounds only)."""

    def iv(i: Interval) -> Interval:
        return Interval(Bound.of(i.lo.value() * k), Bound.of(i.hi.value() * k))

    def go(f: Formula) -> Formula:
        if isinstance(f, Not):
            return Not(go(f.arg))
        if isinstance(f, And):
            return And(go(f.left), go(f.right))
        if isinstance(f, Or):
            return Or(go(f.left), go(f.right))
        if isinstance(f, Always):
            return Always(iv(f.interval), go(f.arg))
        if isinstance(f, Eventually):
            return Eventually(iv(f.interval), go(f.arg))
        if isinstance(f, Until):
            return Until(tuple(go(op) for op in f.operands),
                         tuple(UntilLink(lk.relation, None if lk.interval is None
                                         else iv(lk.interval)) for lk in f.links))
        return f

    return go(formula)


def _grid(value: Number, scale: int) -> int:
    scaled = Fraction(value) * scale
    if scaled.denominator != 1:  # pragma: no cover - the scale is built from these values
        raise AssertionError(f"time {value} is not on the grid 1/{scale}")
    return int(scaled)


def term_signals(schedule: Schedule, scale: int, length: int) -> dict[str, np.ndarray]:
    """``term → (length,) bool`` on the grid ``scale`` points per time unit: the union of the
    term's occurrences; an occurrence nothing ends runs to the end of the signal, and the
    initial scene's terms hold from time 0 (the scene is there before the plan's origin, so a
    task's □[0, b] reads it as the verifier does)."""
    out: dict[str, np.ndarray] = {}
    for occ in schedule.occurrences:
        arr = out.setdefault(occ.term, np.zeros(length, dtype=bool))
        lo = 0 if occ.source == "init" else _grid(occ.start, scale)
        hi = length - 1 if occ.end is None else _grid(occ.end, scale)
        arr[max(lo, 0):hi + 1] = True
    return out


def _blank_signal(length: int):
    """A scene with no objects over ``length`` grid points: the monitor then reads only the
    term signals bound by name (the formulas here are over terms, not boxes)."""
    from gstl.frames import FrameTable
    from gstl.ontology import Ontology
    from gstl.space.graph import build_signal

    table = FrameTable(0, (), (), np.zeros((length, 0, 6)))
    return build_signal(table, Ontology({"validator_object": "validator_scene"},
                                        "validator_scene"))


# --------------------------------------------------------------------------- term names


class _Names:
    """Each term's GSTL text parsed once, to name the spatial terms of formulas and ψ."""

    def __init__(self, theory: DomainTheory) -> None:
        from gstl.logic import parse

        self.names = set(theory.terms)
        self.by_ast: dict[Formula, list[str]] = {}
        for name, text in sorted(theory.terms.items()):
            if not text:
                continue
            try:
                f = parse(text)
            except GstlError:
                continue
            self.by_ast.setdefault(f, []).append(name)

    def candidates(self, f: Formula) -> list[str]:
        out = list(self.by_ast.get(f, []))
        if isinstance(f, Atom) and f.name in self.names and f.name not in out:
            out.append(f.name)
        return out

    def over_terms(self, f: Formula) -> Formula:
        """ψ with each spatial sub-formula that is a term's text replaced by the term's name."""
        if is_spatial(f):
            found = self.candidates(f)
            if len(found) == 1:
                return Atom(found[0])
        if isinstance(f, Not):
            return Not(self.over_terms(f.arg))
        if isinstance(f, And):
            return And(self.over_terms(f.left), self.over_terms(f.right))
        if isinstance(f, Or):
            return Or(self.over_terms(f.left), self.over_terms(f.right))
        if isinstance(f, Always):
            return Always(f.interval, self.over_terms(f.arg))
        if isinstance(f, Eventually):
            return Eventually(f.interval, self.over_terms(f.arg))
        if isinstance(f, Until):
            return Until(tuple(self.over_terms(op) for op in f.operands), f.links)
        return f


# --------------------------------------------------------------------------- the validator


@dataclass
class _Run:
    """The working state of one validation (mutable while it runs; the result is not)."""

    theory: DomainTheory
    problem: Problem
    failures: list[Failure] = field(default_factory=list)
    checks: list[str] = field(default_factory=list)

    def fail(self, rule: str, message: str, timing: ActionTiming | None = None,
             term: str | None = None, step: int | None = None) -> None:
        if timing is not None:
            step, action = timing.step, timing.action
        else:
            action = None
        self.failures.append(Failure(rule, message, step, action, term))


def validate(theory: DomainTheory, problem: Problem,
             steps: Sequence[Iterable[str]] | None = None, schedule: Schedule | None = None, *,
             deadline: Number | None = None, task: Formula | None = None,
             makespan_by_deadline: bool = True, timed_only: bool = False,
             pddl: tuple[str | Path, str | Path] | None = None,
             sat_solver: str | None = None) -> Validation:
    """Re-check a plan: ``steps`` (parallel steps of action names) and, where there is one, its
    ``schedule``. ``deadline``/``task`` are what the verifier was given (default: the
    problem's). ``timed_only``: the schedule holds only action intervals (a PDDL 2.1 timed plan):
    the states, orders, agents and deadline are checked, no occurrences or formulas.
    ``pddl`` = (domain, task) files also runs unified-planning's validator on the steps."""
    if steps is None:
        if schedule is None:
            raise ValueError("validate needs steps or a schedule")
        steps = steps_of(schedule)
    steps = [sorted(s) for s in steps]
    run = _Run(theory, problem)
    states, failures = simulate_steps(theory, problem, steps)
    run.failures += failures
    run.checks.append("states")
    deadline = problem.deadline if deadline is None else deadline
    monitored = 0
    scale = 1
    if schedule is not None:
        _check_steps_match(run, schedule, steps)
        _check_agents(run, schedule)
        _check_makespan(run, schedule, deadline, makespan_by_deadline, timed_only)
        run.checks += ["agents", "makespan"]
        if not timed_only and not any(f.rule == "unknown-action" for f in run.failures):
            _check_durations(run, schedule)
            run.checks.append("durations")
            _check_occurrences(run, schedule, states, sat_solver, task)
            run.checks.append("occurrences")
            monitored, scale = _monitor(run, schedule, deadline, task)
            run.checks.append("formulas")
    if pddl is not None:
        _check_pddl(run, steps, pddl)
        run.checks.append("pddl")
    return Validation(not run.failures, tuple(run.failures), len(steps), monitored,
                      tuple(run.checks), scale, tuple(states))


def _check_steps_match(run: _Run, schedule: Schedule, steps: list[list[str]]) -> None:
    if steps_of(schedule) != steps:
        run.fail("window", f"the schedule's actions by step {steps_of(schedule)} are not the "
                 f"plan's steps {steps}")


def _check_agents(run: _Run, schedule: Schedule) -> None:
    """One agent does one thing at a time: its actions' hand intervals stand in Allen b, in
    step order."""
    by_agent: dict[str, list[ActionTiming]] = {}
    for a in sorted(schedule.actions, key=lambda a: (a.step, a.start, a.action)):
        if a.end < a.start:
            run.fail("hand", f"hand interval [{_fmt(a.start)}, {_fmt(a.end)}] is reversed", a)
        if a.agent is not None:
            by_agent.setdefault(a.agent, []).append(a)
    for agent, acts in sorted(by_agent.items()):
        for i, x in enumerate(acts):
            for y in acts[i + 1:]:
                if x.step == y.step:
                    run.fail("agent", f"agent {agent} does {x.label} and {y.label} in one step", y)
                elif relation((x.start, x.end), (y.start, y.end)) is not Allen.BEFORE:
                    run.fail("agent", f"agent {agent}: {x.label} [{_fmt(x.start)}, "
                             f"{_fmt(x.end)}] and {y.label} [{_fmt(y.start)}, {_fmt(y.end)}] "
                             "overlap (one agent does one thing at a time)", y,
                             _hand_term(run.theory, y))


def _within(value: Number, bounds: tuple[Number, Number]) -> bool:
    return bounds[0] <= value <= bounds[1]


def _check_durations(run: _Run, schedule: Schedule) -> None:
    """The timing model of the design brief: the move duration d of each action is within its
    ``duration/3`` bounds, and the precondition's window overlaps the hand term, the hand term
    the effect's window, by d — or by the mined ``overlap/4`` bounds where the theory states
    them; the hand term's length is within ``hand_duration/3`` where stated."""
    for a in schedule.actions:
        action = run.theory.actions.get(a.action)
        if action is None:
            continue
        d = a.duration
        if action.duration is not None and (d is None or not _within(d, action.duration)):
            run.fail("duration", f"move duration {_fmt(d)} is outside the bounds "
                     f"[{_fmt(action.duration[0])}, {_fmt(action.duration[1])}] of "
                     f"{a.action}", a)
        if action.hand_duration is not None and not _within(a.end - a.start,
                                                            action.hand_duration):
            run.fail("duration", f"hand term length {_fmt(a.end - a.start)} is outside "
                     f"hand_duration [{_fmt(action.hand_duration[0])}, "
                     f"{_fmt(action.hand_duration[1])}]", a, _hand_term(run.theory, a))
        for lk in a.links:
            if lk.relation is not Allen.OVERLAPS or not (
                    0 <= lk.left < len(a.windows) and 0 <= lk.right < len(a.windows)):
                continue
            w1, w2 = a.windows[lk.left], a.windows[lk.right]
            roles = (w1.role, w2.role)
            if roles == ("pre", "hand"):
                stated, which = action.overlap_pre, "pre"
            elif roles == ("hand", "effect"):
                stated, which = action.overlap_effect, "effect"
            else:
                continue
            overlap = w1.hi - w2.lo
            if stated is not None:
                ok, want = _within(overlap, stated), f"[{_fmt(stated[0])}, {_fmt(stated[1])}]"
            elif d is not None:
                ok, want = overlap == d, f"the move duration {_fmt(d)}"
            else:
                continue
            if not ok:
                run.fail("duration", f"{w1.term} overlaps {w2.term} by {_fmt(overlap)}, not "
                         f"by {want} (overlap {which})", a, w2.term if which == "pre"
                         else w1.term)


def _hand_term(theory: DomainTheory, a: ActionTiming) -> str:
    hand = next((w.term for w in a.windows if w.role == "hand"), None)
    if hand is not None:
        return hand
    action = theory.actions.get(a.action)
    return (action.hand_term if action and action.hand_term else None) or f"{a.action}'"


def _check_makespan(run: _Run, schedule: Schedule, deadline: Number | None,
                    by_deadline: bool, timed_only: bool) -> None:
    ends = [a.end for a in schedule.actions] + [w.hi for a in schedule.actions
                                                for w in a.windows]
    top = max(ends, default=schedule.origin)
    if schedule.makespan < top:
        run.fail("makespan", f"makespan {_fmt(schedule.makespan)} is before the end of the "
                 f"plan, {_fmt(top)}")
    if timed_only and schedule.makespan != top:
        run.fail("makespan", f"makespan {_fmt(schedule.makespan)} is not the plan's end "
                 f"{_fmt(top)}")
    if deadline is not None and by_deadline and max(top, schedule.makespan) > deadline:
        late = max(schedule.actions, key=lambda a: a.end, default=None)
        run.fail("deadline", f"makespan {_fmt(max(top, schedule.makespan))} is after the "
                 f"deadline {_fmt(deadline)}", late)


def _check_occurrences(run: _Run, schedule: Schedule, states: list[frozenset[str]],
                       sat_solver: str | None, task: Formula | None) -> None:
    """The occurrences tell the same story as the simulated states."""
    theory = run.theory
    timing = {a.label: a for a in schedule.actions}
    occs = list(schedule.occurrences)
    ids = [o.id for o in occs]
    for oid in sorted({i for i in ids if ids.count(i) > 1}):
        run.fail("occurrence", f"occurrence id {oid} is used twice")
    by_term: dict[str, list[Occurrence]] = {}
    for o in occs:
        by_term.setdefault(o.term, []).append(o)
    for term, group in sorted(by_term.items()):  # one term's occurrences are disjoint
        group.sort(key=lambda o: o.start)
        for x, y in zip(group, group[1:], strict=False):
            if x.end is None or y.start <= x.end:
                run.fail("occurrence", f"occurrences {x.id} and {y.id} of {term} overlap",
                         term=term)
    if schedule.goal_time is not None and task is None:
        missing = sorted(g for g in run.problem.goal
                         if not any(o.term == g and o.covers(schedule.goal_time) for o in occs))
        if missing:
            run.fail("task", f"the goals {', '.join(missing)} do not hold at the reported goal "
                     f"time {_fmt(schedule.goal_time)}", term=missing[0])
    checker = None
    try:
        for occ in occs:
            _check_one_occurrence(run, schedule, occ, timing)
        numbers = sorted({t.step for t in schedule.actions})
        for index, k in enumerate(numbers):
            before = states[index]  # the step's state, whatever its number in the schedule
            for a in sorted((t for t in schedule.actions if t.step == k),
                            key=lambda t: t.action):
                action = theory.actions[a.action]
                adds, dels = action.effects_in(before)
                hand = [o for o in occs if o.hand and o.source == a.label]
                if len(hand) != 1 or (hand[0].start, hand[0].end) != (a.start, a.end):
                    run.fail("hand", f"the hand term of {a.label} needs one occurrence exactly "
                             f"[{_fmt(a.start)}, {_fmt(a.end)}], found "
                             f"{[(o.id, o.start, o.end) for o in hand]}", a,
                             _hand_term(theory, a))
                for term in sorted(action.pre):
                    if not any(o.term == term and not o.hand and o.covers(a.start)
                               for o in occs):
                        run.fail("precondition", f"precondition {term} does not hold when "
                                 f"{a.label} starts at {_fmt(a.start)}", a, term)
                for term in sorted(dels):
                    held = [o for o in occs if o.term == term and not o.hand
                            and o.covers(a.start)]
                    if held and not any(o.ended_by == a.label for o in held):
                        run.fail("effect", f"{a.label} deletes {term}, but its occurrence "
                                 f"{held[0].id} is not ended by it", a, term)
                for term in sorted(adds):
                    if any(o.term == term and not o.hand and o.source == a.label
                           for o in occs):
                        continue
                    if term in before and term not in dels:
                        continue  # already holds: the add keeps the occurrence
                    run.fail("effect", f"{a.label} adds {term}, but no occurrence of "
                             f"{term} starts with it (no effect is ever dropped)", a, term)
    finally:
        if checker is not None:
            checker.close()


def _check_one_occurrence(run: _Run, schedule: Schedule, occ: Occurrence,
                          timing: Mapping[str, ActionTiming]) -> None:
    theory = run.theory
    if occ.end is not None and occ.end < occ.start:
        run.fail("occurrence", f"occurrence {occ.id} of {occ.term} ends before it starts",
                 term=occ.term)
    if occ.source == "init":
        if occ.term not in run.problem.init:
            run.fail("occurrence", f"occurrence {occ.id}: {occ.term} is not an initial term",
                     term=occ.term)
        elif occ.start != schedule.origin:
            run.fail("occurrence", f"initial term {occ.term} starts at {_fmt(occ.start)}, not "
                     f"at the origin {_fmt(schedule.origin)}", term=occ.term)
    else:
        a = timing.get(occ.source)
        if a is None:
            run.fail("occurrence", f"occurrence {occ.id} of {occ.term} comes from "
                     f"{occ.source}, which is no action of the plan", term=occ.term)
        elif not occ.hand and occ.term not in theory.actions[a.action].may_add:
            run.fail("occurrence", f"occurrence {occ.id}: {a.label} does not add {occ.term}",
                     a, occ.term)
        elif not a.start <= occ.start <= a.end:
            run.fail("occurrence", f"{occ.term} (occurrence {occ.id}) starts at "
                     f"{_fmt(occ.start)}, outside the hand term of {a.label} "
                     f"[{_fmt(a.start)}, {_fmt(a.end)}]", a, occ.term)
    if occ.ended_by is not None and not occ.hand:
        b = timing.get(occ.ended_by)
        if b is None:
            run.fail("occurrence", f"occurrence {occ.id} of {occ.term} is ended by "
                     f"{occ.ended_by}, which is no action of the plan", term=occ.term)
        elif occ.term not in theory.actions[b.action].may_delete:
            run.fail("occurrence", f"occurrence {occ.id}: {b.label} does not delete "
                     f"{occ.term}", b, occ.term)
        elif occ.end is None or not b.start <= occ.end <= b.end:
            run.fail("occurrence", f"{occ.term} (occurrence {occ.id}) ends at "
                     f"{_fmt(occ.end)}, outside the hand term of {b.label} "
                     f"[{_fmt(b.start)}, {_fmt(b.end)}]", b, occ.term)
    elif occ.end is not None and not occ.hand:
        run.fail("occurrence", f"occurrence {occ.id} of {occ.term} ends at {_fmt(occ.end)} "
                 "but no action ends it", term=occ.term)


# --------------------------------------------------------------------------- monitoring


def _action_formula(run: _Run, names: _Names, a: ActionTiming) -> Formula | None:
    """The action's formula instantiated with its solved parameters, over term names; checked
    against the schedule's windows and links. None (with a failure) when it cannot be built."""
    try:
        return _build_action_formula(run, names, a)
    except ValueError as error:  # a reversed interval: the parameters or windows are wrong
        run.fail("window", f"the schedule's times give no formula of {a.action}: {error}", a)
        return None


def _build_action_formula(run: _Run, names: _Names, a: ActionTiming) -> Formula | None:
    from gstl.logic import parse

    action = run.theory.actions[a.action]
    windows = a.windows
    if action.formula:
        try:
            f = parse(action.formula)
        except GstlError:
            f = None
        if isinstance(f, Until) and all(isinstance(op, Always) for op in f.operands):
            inst = instantiate(f, dict(a.parameters))
            left = parameters(inst)
            if left:
                run.fail("formula", f"formula of {a.action}: the schedule gives no value to "
                         f"parameter(s) {', '.join(sorted(left))}", a)
                return None
            if len(inst.operands) != len(windows):
                run.fail("window", f"formula of {a.action} has {len(inst.operands)} windows, "
                         f"the schedule {len(windows)}", a)
                return None
            ops = []
            for op, w in zip(inst.operands, windows, strict=True):
                found = names.candidates(op.arg)
                term = w.term if w.term in found else (found[0] if len(found) == 1 else None)
                if term is None:
                    run.fail("formula", f"formula of {a.action}: the spatial term {op.arg} "
                             "names no single term", a)
                    return None
                if term != w.term:
                    run.fail("window", f"the schedule's window of {w.term} stands where the "
                             f"formula has {term}", a, w.term)
                lo, hi = op.interval.lo.value(), op.interval.hi.value()
                if (lo, hi) != (w.lo, w.hi):
                    run.fail("window", f"the schedule reports window [{_fmt(w.lo)}, "
                             f"{_fmt(w.hi)}] of {w.term}; the formula with its parameters "
                             f"gives [{_fmt(lo)}, {_fmt(hi)}]", a, w.term)
                ops.append(Always(op.interval, Atom(term)))
            reported = {(lk.left, lk.right): lk for lk in a.links}
            for k, link in enumerate(inst.links):
                got = reported.get((k, k + 1))
                if got is None or got.relation is not link.relation:
                    run.fail("window", f"the schedule reports no {link.relation.value}-link "
                             f"between windows {k} and {k + 1} of the formula", a)
                elif link.interval is not None and (
                        (link.interval.lo.value(), link.interval.hi.value()) != (got.lo, got.hi)):
                    run.fail("window", f"the schedule reports until window [{_fmt(got.lo)}, "
                             f"{_fmt(got.hi)}] for link {k}; the formula with its parameters "
                             f"gives [{_fmt(link.interval.lo.value())}, "
                             f"{_fmt(link.interval.hi.value())}]", a)
            return Until(tuple(ops), inst.links)
    # no usable formula: the verifier's default chain, read from the windows and links
    if not windows:
        return None
    parts: list[Formula] = [Always(Interval(Bound.of(w.lo), Bound.of(w.hi)), Atom(w.term))
                            for w in windows]
    for lk in a.links:
        if not (0 <= lk.left < len(windows) and 0 <= lk.right < len(windows)):
            run.fail("window", f"link {lk.left}-{lk.right} names no window", a)
            continue
        w1, w2 = windows[lk.left], windows[lk.right]
        parts.append(Until(
            (Always(Interval(Bound.of(w1.lo), Bound.of(w1.hi)), Atom(w1.term)),
             Always(Interval(Bound.of(w2.lo), Bound.of(w2.hi)), Atom(w2.term))),
            (UntilLink(lk.relation, Interval(Bound.of(lk.lo), Bound.of(lk.hi))),)))
    out = parts[0]
    for p in parts[1:]:
        out = And(out, p)
    return out


def _task(run: _Run, names: _Names, deadline: Number | None, task: Formula | None,
          horizon: int, scale: int) -> Formula | None:
    if task is not None:
        return names.over_terms(task)
    goals = sorted(run.problem.goal)
    if not goals:
        return None
    body: Formula = Atom(goals[0])
    for g in goals[1:]:
        body = And(body, Atom(g))
    hi = deadline if deadline is not None else Fraction(horizon - 1, scale)
    return Eventually(Interval(Bound.of(0), Bound.of(hi)), body)


def _monitor(run: _Run, schedule: Schedule, deadline: Number | None,
             task: Formula | None) -> tuple[int, int]:
    """Monitor every action's formula and ψ on the term signals; (formulas monitored, scale)."""
    from gstl.monitor import Monitor

    names = _Names(run.theory)
    formulas: list[tuple[ActionTiming | None, Formula]] = []
    for a in schedule.ordered():
        f = _action_formula(run, names, a)
        if f is not None:
            formulas.append((a, f))
    base = _denominators([*_schedule_times(schedule), deadline]
                         + [b for _, f in formulas for b in _formula_bounds(f)]
                         + ([b for b in _formula_bounds(task)] if task is not None else []))
    scale = 2 * base
    top = max([Fraction(x) for x in _schedule_times(schedule) if x is not None]
              + [Fraction(deadline if deadline is not None else 0)])
    length = int(top * scale) + 2 * scale + 1
    if length > MAX_GRID:
        raise GstlError(f"the schedule's times need {length} grid points (1/{scale} time "
                        f"unit); at most {MAX_GRID} are monitored")
    psi = _task(run, names, deadline, task, length, scale)
    if psi is not None:
        formulas.append((None, psi))
    signals = term_signals(schedule, scale, length)
    for term in run.theory.terms:
        signals.setdefault(term, np.zeros(length, dtype=bool))
    for _, f in formulas:
        for atom in _atoms(f):
            if atom not in signals:
                signals[atom] = np.zeros(length, dtype=bool)
    monitor = Monitor(_blank_signal(length), signals)
    for a, f in formulas:
        try:
            ok = bool(monitor.holds(_scaled(f, scale))[0])
        except GstlError as error:
            run.fail("task" if a is None else "formula", f"cannot monitor {f}: {error}", a)
            continue
        if not ok:
            if a is None:
                run.fail("task", f"the task ψ = {f} does not hold on the schedule")
            else:
                run.fail("formula", f"formula {f} of {a.label} does not hold on the "
                         "schedule's term signals", a, _first_window_failing(a, signals, scale))
    return len(formulas), scale


def _atoms(f: Formula) -> set[str]:
    return {node.name for node in f.walk() if isinstance(node, Atom)}


def _first_window_failing(a: ActionTiming, signals: Mapping[str, np.ndarray],
                          scale: int) -> str | None:
    """The first window whose term does not hold throughout it (for the failure's term)."""
    for w in a.windows:
        arr = signals.get(w.term)
        lo, hi = _grid(w.lo, scale), _grid(w.hi, scale)
        if arr is None or lo < 0 or hi >= len(arr) or not arr[lo:hi + 1].all():
            return w.term
    return a.windows[0].term if a.windows else None


def recheck(planner, verdicts: Sequence, best) -> Validation | None:
    """What :meth:`gstl.planning.loop.Planner.plan` calls before it returns: every feasible
    verdict is re-checked with what its verifier was given (deadline, task, SAT solver; the
    original PDDL where the theory names it), so no schedule in the result escapes; the
    returned plan's validation is given back. A failure raises :class:`InvalidPlan`."""
    verifier = planner.verifier
    pddl = pddl_source(planner.theory)
    chosen = None
    for verdict in verdicts:
        if not verdict.feasible or verdict.schedule is None:
            continue
        task = verifier.task
        problem = replace(planner.problem, goal=frozenset(task.goals))
        result = validate(planner.theory, problem, verdict.steps, verdict.schedule,
                          deadline=verifier.deadline,
                          task=task.formula(verdict.schedule.makespan),
                          makespan_by_deadline=verifier.deadline_reading == "makespan",
                          sat_solver=verifier.sat_solver, pddl=pddl)
        if not result.valid:
            raise InvalidPlan(result)
        if verdict is best:
            chosen = result
    return chosen


# --------------------------------------------------------------------------- PDDL


def pddl_source(theory: DomainTheory) -> tuple[str, str] | None:
    """The PDDL files a theory was imported from, where its facts say
    (``pddl_source("domain.pddl", "task.pddl")``)."""
    from gstl.planning.structure import pddl_texts

    found = pddl_texts(theory.extra, "pddl_source")
    if len(found) == 1:
        (domain, task), = found.items()
        return domain, task
    return None


def _check_pddl(run: _Run, steps: list[list[str]], pddl: tuple[str | Path, str | Path]) -> None:
    from gstl.pddl.importer import pddl_actions
    from gstl.pddl.validate import validate_steps

    texts = pddl_actions(run.theory)
    missing = sorted({a for s in steps for a in s if a not in texts})
    if missing:
        run.fail("pddl", f"action(s) {', '.join(missing)} have no pddl_action text")
        return
    verdict = validate_steps(pddl[0], pddl[1], steps, texts)
    if not verdict.valid:
        run.fail("pddl", f"unified-planning's validator rejects the plan: {verdict.reason}")


def _fmt(value: Number | None) -> str:
    if value is None:
        return "-"
    if isinstance(value, Fraction):
        return str(value.numerator) if value.denominator == 1 else f"{float(value):g}"
    return f"{value:g}" if isinstance(value, float) else str(value)


__all__ = ["Failure", "InvalidPlan", "MAX_GRID", "RULES", "Validation", "pddl_source",
           "recheck", "simulate_steps", "steps_of", "term_signals", "validate"]
