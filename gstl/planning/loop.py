"""The proposer ⇄ verifier loop (Section 6.2, Fig. "framework"): from a vague task to a timed plan.

    planner = Planner(theory, problem)          # durations, task, deadline, solvers by name
    result = planner.plan()                     # PlanResult: feasible | infeasible | no_plan
    result.to_json()

The task ψ drives both halves: the proposer (clingo) plans for ψ's goals and never deletes a
term ψ maintains throughout the plan (``encodings/task.lp``), the verifier (pySMT for time,
PySAT for space) schedules against ψ's window. Candidate orders come minimal horizon first. A
failed candidate goes back as feedback: the exact order is forbidden, and the actions in the
conflict core become a nogood (when no group of the core hinges on which occurrence supports a
precondition, the conflict holds for every plan with those actions at those steps). The loop
ends at the first verified plan, or — with ``all_candidates`` — after verifying every candidate
of the minimal horizon, returning the one with the smallest makespan.
"""

from __future__ import annotations

import enum
import os
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field, replace

from gstl.errors import GstlError
from gstl.logic.ast import Formula
from gstl.planning.schedule import Schedule
from gstl.planning.spatial import DEFAULT_SAT
from gstl.planning.task import Task, default_task, goals_of, read_task, task_fact
from gstl.planning.temporal import DEFAULT_SMT, DeadlineReading, TermIndex
from gstl.planning.temporal.constraints import show
from gstl.planning.validation import Validation, recheck
from gstl.planning.verifier import Status, Verdict, Verifier
from gstl.resources import encodings_dir
from gstl.theory import DomainTheory, Number, Problem, with_durations


class PlanStatus(enum.StrEnum):
    FEASIBLE = "feasible"
    INFEASIBLE = "infeasible"
    NO_PLAN = "no_plan"


FEASIBLE = PlanStatus.FEASIBLE
INFEASIBLE = PlanStatus.INFEASIBLE
NO_PLAN = PlanStatus.NO_PLAN


@dataclass
class PlanResult:
    """What ``gstl plan`` prints: the plan, its occurrences and makespan, or the reasons."""

    status: PlanStatus
    schedule: Schedule | None = None
    candidates_tried: int = 0
    reasons: list[str] = field(default_factory=list)
    verdicts: list[Verdict] = field(default_factory=list)
    seconds: float = 0.0
    deadline: Number | None = None
    deadline_reading: DeadlineReading = DeadlineReading.MAKESPAN
    #: The independent re-check of the returned plan (gstl.planning.validation).
    validation: Validation | None = None
    #: With every candidate verified: the feasible orders of least makespan, and the rule that
    #: chose among them (``TIE_RULE``); one order when nothing tied.
    ties: list[tuple[tuple[str, ...], ...]] = field(default_factory=list)
    tie_choice: str | None = None
    #: Without every candidate verified: how the plan was picked (``FIRST_RULE``), since another
    #: candidate of the horizon might have a smaller makespan or tie with it.
    selection: str | None = None

    def __post_init__(self) -> None:
        self.status = PlanStatus(self.status)

    @property
    def plan(self) -> list[dict]:
        return self.schedule.plan_json() if self.schedule is not None else []

    @property
    def makespan(self) -> Number | None:
        return self.schedule.makespan if self.schedule is not None else None

    def summary(self) -> str:
        """The answer in one line. For an infeasible task: the least makespan any candidate
        reaches with the deadline relaxed, and every order that reaches it (ties are all
        named, in the order they were verified)."""
        if self.schedule is not None:
            line = (f"feasible plan ({self.candidates_tried} candidate(s) tried): "
                    + ", ".join(a["action"] for a in self.plan))
            if len(self.ties) > 1:
                line += (f"; {len(self.ties)} orders tie at makespan {show(self.makespan)}: "
                         + "; ".join(_order_text(t) for t in self.ties)
                         + f" — {TIE_RULE}: {self.tie_choice}")
            return line
        if self.status is PlanStatus.NO_PLAN:
            return "no plan: " + (self.reasons[0] if self.reasons else "no candidate")
        relaxed = [v for v in self.verdicts if v.relaxed_makespan is not None]
        if relaxed and self.deadline is not None:
            best = min(v.relaxed_makespan for v in relaxed)
            orders = "; ".join(", ".join(a for s in v.steps for a in s) for v in relaxed
                               if v.relaxed_makespan == best)
            if self.deadline_reading is DeadlineReading.MAKESPAN and best > self.deadline:
                return (f"infeasible: best makespan {show(best)} s ({orders}) > deadline "
                        f"{show(self.deadline)} s")
            return (f"infeasible: no candidate meets the task by {show(self.deadline)} s; "
                    f"without the deadline the best makespan is {show(best)} s ({orders})")
        rules = sorted({v.rule.value for v in self.verdicts if v.rule is not None})
        return (f"infeasible: none of {len(self.verdicts)} candidate(s) has a schedule "
                f"(rules: {', '.join(rules)})")

    def to_json(self) -> dict:
        out: dict = {"status": self.status.value, "summary": self.summary(), "plan": self.plan,
                     "makespan": None, "candidates_tried": self.candidates_tried,
                     "occurrences": [], "reasons": self.reasons}
        if self.schedule is not None:
            sched = self.schedule.to_json()
            out.update({"makespan": sched["makespan"], "occurrences": sched["occurrences"],
                        "actions": sched["actions"], "deadline": sched["deadline"],
                        "goal_time": sched["goal_time"], "origin": sched["origin"],
                        "notes": sched["notes"]})
        out["candidates"] = [_candidate_json(v) for v in self.verdicts]
        out["ties"] = [[list(step) for step in t] for t in self.ties]
        out["tie_rule"] = TIE_RULE if self.ties else None
        out["tie_choice"] = self.tie_choice
        out["selection"] = self.selection
        out["seconds"] = round(self.seconds, 4)
        if self.validation is not None:
            out["validation"] = self.validation.to_json()
        return out

    def text(self, verbose: bool = False) -> str:
        """The summary first; the timeline of a plan; one line per candidate; the reasons of
        each failed candidate only when ``verbose``."""
        lines = [self.summary()]
        if self.selection is not None:
            lines.append(f"chosen: {self.selection}")
        if self.schedule is not None:
            lines.append(self.schedule.timeline())
            chosen = [v for v in self.verdicts if v.schedule is self.schedule]
            for note in (chosen[0].notes if chosen else []):
                if note not in self.schedule.notes:
                    lines.append(f"note: {note}")
            if self.validation is not None:
                lines.append(f"re-checked: {self.validation.summary()}")
        elif self.status is PlanStatus.NO_PLAN:
            lines += [f"  - {r}" for r in self.reasons[1:]]
        if len(self.verdicts) > 1 or (self.verdicts and self.schedule is None):
            lines.append("candidates:")
            for v in self.verdicts:
                lines.append(f"  {v.summary()}")
                if verbose:
                    lines += [f"      - {r}" for r in v.reasons]
            if not verbose and self.schedule is None:
                lines.append("(-v gives each candidate's reasons)")
        return "\n".join(lines)


FIRST_RULE = ("the first candidate the verifier accepted, in the proposer's order; the other "
              "candidates of its horizon were not verified (--all verifies them all, keeps the "
              "least makespan and names every tie)")
TIE_RULE = ("among orders of least makespan, prefer one a demonstration performed (the "
            "first such demonstration by name, from demonstrated/3 facts), then the order's "
            "action names")


def _order_text(steps: tuple[tuple[str, ...], ...]) -> str:
    return ", ".join("+".join(step) for step in steps)


def demonstrated_orders(theory: DomainTheory) -> dict[str, tuple[str, ...]]:
    """Demonstration name → the actions it performed, from ``demonstrated(D, K, A)`` facts."""
    import clingo

    rows: dict[str, list[tuple[int, str]]] = {}
    for fact in theory.extra:
        try:
            sym = clingo.parse_term(fact.rstrip().rstrip("."))
        except RuntimeError:
            continue
        if sym.type != clingo.SymbolType.Function or sym.name != "demonstrated" \
                or len(sym.arguments) != 3:
            continue
        d, k, a = sym.arguments
        name = d.string if d.type == clingo.SymbolType.String else str(d)
        action = a.string if a.type == clingo.SymbolType.String else str(a)
        rows.setdefault(name, []).append((k.number if k.type == clingo.SymbolType.Number
                                          else 0, action))
    return {name: tuple(a for _, a in sorted(items)) for name, items in sorted(rows.items())}


def break_tie(verdicts: Sequence[Verdict], theory: DomainTheory) -> tuple[Verdict, str]:
    """The verdict ``TIE_RULE`` picks among feasible verdicts of equal makespan, and why."""
    shown = demonstrated_orders(theory)

    def rank(v: Verdict) -> tuple:
        order = tuple(a for step in v.steps for a in step)
        demos = [name for name, seq in shown.items() if seq == order]
        return (0 if demos else 1, demos[0] if demos else "", [list(s) for s in v.steps])

    chosen = min(verdicts, key=rank)
    order = tuple(a for step in chosen.steps for a in step)
    demos = [name for name, seq in shown.items() if seq == order]
    why = (f"{_order_text(chosen.steps)}, performed in demonstration {demos[0]}" if demos
           else f"{_order_text(chosen.steps)}, no demonstration performed any tied order; "
           "first by action names")
    return chosen, why


def _candidate_json(verdict: Verdict) -> dict:
    full = verdict.to_json()
    keys = ("order", "status", "rule", "makespan", "relaxed_makespan", "relaxed_rule", "reasons",
            "core")
    return {k: full.get(k) for k in keys}


def _durations(values: Mapping[str, object] | None) -> dict[str, tuple[Number, Number]]:
    out: dict[str, tuple[Number, Number]] = {}
    for name, value in (values or {}).items():
        lo, hi = value if isinstance(value, tuple | list) else (value, value)
        for v in (lo, hi):
            if isinstance(v, bool) or not (isinstance(v, int | float) or hasattr(v, "numerator")):
                raise GstlError(f"duration of {name} must be a number, found {v!r}")
            if v < 0:
                raise GstlError(f"duration of {name} must not be negative, found {v}")
        if hi < lo:
            raise GstlError(f"duration of {name}: min {lo} is above max {hi}")
        out[name] = (lo, hi)
    return out


def _timed(theory: DomainTheory, durations: Mapping[str, object]) -> DomainTheory:
    """A duration given for a plan is the paper's timing model for that action (the move's
    duration is both overlaps): it replaces the action's learned overlap and hand-term bounds,
    which the verifier would otherwise read instead of ``duration``."""
    actions = {n: replace(a, overlap_pre=None, overlap_effect=None, hand_duration=None)
               if n in durations else a for n, a in theory.actions.items()}
    return replace(theory, actions=actions)


def timed_theory(theory: DomainTheory, problem: Problem,
                 durations: Mapping[str, object] | None = None) -> DomainTheory:
    """The theory as the planner reads it: the problem's and the given durations (``--durations``)
    override the domain's; one place, so plan, validate and export-pddl read the same times."""
    merged = dict(problem.durations)
    merged.update(_durations(durations))
    return _timed(with_durations(theory, merged), merged) if merged else theory


def resolve_task(theory: DomainTheory, problem: Problem, task: Task | Formula | None,
                 deadline: Number | None) -> Task:
    """ψ from the argument, else from the problem's ``task("ψ")`` fact, else the problem's
    goals and deadline; a deadline given beside a task must agree with it."""
    from gstl.logic import parse

    source = "--task"
    if task is None:
        fact = task_fact(theory, problem)
        if fact is not None:
            text, source = fact
            task = parse(text, source=source)
    if task is None:
        return default_task(problem, deadline)
    if not isinstance(task, Task):
        task = read_task(task, TermIndex(theory).name_of, source=source)
    if deadline is not None and task.hi is not None and task.hi != deadline:
        raise GstlError(f"the deadline {show(deadline)} and the task's deadline {show(task.hi)} "
                        "differ (give one of them)")
    if deadline is not None and task.hi is None:
        task = replace(task, hi=deadline)
    return task


class Planner:
    """Proposer candidate → temporal check → spatial check → plan or feedback."""

    def __init__(self, theory: DomainTheory, problem: Problem, *,
                 durations: Mapping[str, object] | None = None, deadline: Number | None = None,
                 task: Task | Formula | None = None, smt_solver: str = DEFAULT_SMT,
                 sat_solver: str = DEFAULT_SAT, max_horizon: int = 20,
                 extra_encodings: Sequence[str | os.PathLike[str]] = (),
                 all_candidates: bool = False, sequential: bool = False,
                 trust: bool = False,
                 deadline_reading: DeadlineReading | str = DeadlineReading.MAKESPAN,
                 time_step: Number = 1) -> None:
        theory = timed_theory(theory, problem, durations)
        if deadline is not None and deadline < 0:
            raise GstlError(f"the deadline must not be negative, found {deadline}")
        self.task = resolve_task(theory, problem, task, deadline)
        self.theory = theory
        self.problem = problem
        self.verifier = Verifier(theory, problem, task=self.task, smt_solver=smt_solver,
                                 sat_solver=sat_solver, deadline_reading=deadline_reading,
                                 time_step=time_step)
        self.max_horizon = max_horizon
        self.extra_encodings = tuple(extra_encodings)
        self.all_candidates = all_candidates
        self.sequential = sequential
        self.trust = trust

    def proposer(self):
        """The proposer for ψ's goals; ψ's □ conditions over the whole plan go in as
        ``maintain/1`` and ``avoid/1`` facts read by ``encodings/task.lp``."""
        from gstl.planning.proposer import Proposer

        keep, avoid = self._whole_plan_conditions()
        theory, encodings = self.theory, self.extra_encodings
        if keep or avoid:
            facts = [f"maintain({t})." for t in keep] + [f"avoid({t})." for t in avoid]
            theory = replace(theory, extra=tuple(theory.extra) + tuple(facts))
            encodings = (*encodings, encodings_dir() / "task.lp")
        return Proposer(theory, goals_of(self.task, self.problem), max_horizon=self.max_horizon,
                        extra_encodings=encodings, sequential=self.sequential, trust=self.trust)

    def plan(self) -> PlanResult:
        started = time.perf_counter()
        proposer = self.proposer()
        verdicts: list[Verdict] = []
        best: Verdict | None = None
        horizon: int | None = None
        for cand in proposer.candidates():
            if self.all_candidates and horizon is not None and cand.horizon > horizon:
                break
            if horizon is None:
                horizon = cand.horizon
            verdict = self.verifier.verify(cand.steps)
            verdicts.append(verdict)
            if verdict.feasible:
                if best is None or (verdict.schedule.makespan < best.schedule.makespan):
                    best = verdict
                if not self.all_candidates:
                    break
                continue
            self._feedback(proposer, cand, verdict)
        ties: list[Verdict] = []
        choice = None
        if best is not None and self.all_candidates:
            ties = [v for v in verdicts if v.feasible
                    and v.schedule.makespan == best.schedule.makespan]
            best, choice = break_tie(ties, self.theory)
        result = self._result(proposer, verdicts, best)
        result.ties = [v.steps for v in ties]
        result.tie_choice = choice
        if best is not None and not self.all_candidates:
            result.selection = FIRST_RULE
        result.validation = recheck(self, verdicts, best)
        result.seconds = time.perf_counter() - started
        return result

    def _feedback(self, proposer, cand, verdict: Verdict) -> None:
        """Forbid the order; the core's actions become a nogood when it is a proper subset and
        no group of the core hinges on causal support (which other actions could change)."""
        proposer.forbid(cand)
        if verdict.nogood and not self.all_candidates and verdict.status is not Status.UNSUPPORTED:
            total = sum(len(s) for s in cand.steps)
            causal = any(kind.causal for kind in verdict.kinds)
            if len(verdict.nogood) < total and not causal:
                proposer.add_nogood(verdict.nogood)

    def _whole_plan_conditions(self) -> tuple[list[str], list[str]]:
        """ψ's □ conditions that cover every plan the verifier can accept: from the origin to
        the deadline when the makespan is bounded by it (:meth:`Task.maintained`)."""
        reading = self.verifier.deadline_reading
        until = self.task.hi if reading is DeadlineReading.MAKESPAN else None
        return self.task.maintained(self.verifier.origin, until)

    def _task_reasons(self) -> list[str]:
        """ψ's whole-plan conditions that the initial scene already breaks."""
        keep, avoid = self._whole_plan_conditions()
        init = self.problem.init
        return ([f"the task maintains {t} from the start, which the initial scene does not hold"
                 for t in keep if t not in init]
                + [f"the task keeps {t} false from the start, which the initial scene holds"
                   for t in avoid if t in init])

    def _result(self, proposer, verdicts: list[Verdict], best: Verdict | None) -> PlanResult:
        deadline, reading = self.task.hi, self.verifier.deadline_reading
        if best is not None:
            return PlanResult(FEASIBLE, best.schedule, len(verdicts), [], verdicts,
                              deadline=deadline, deadline_reading=reading)
        if verdicts:
            reasons = [f"{v.order}: {r}" for v in verdicts for r in v.reasons]
            return PlanResult(INFEASIBLE, None, len(verdicts), reasons, verdicts,
                              deadline=deadline, deadline_reading=reading)
        reasons = self._task_reasons() + (list(proposer.explain()) or [
            f"the proposer found no candidate within {self.max_horizon} step(s)"])
        return PlanResult(NO_PLAN, None, 0, reasons, verdicts, deadline=deadline,
                          deadline_reading=reading)


__all__ = ["FEASIBLE", "INFEASIBLE", "NO_PLAN", "PlanResult", "PlanStatus", "Planner",
           "resolve_task"]
