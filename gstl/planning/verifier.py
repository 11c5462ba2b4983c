"""The verifier (Algorithm 4): a candidate order → an executable timed plan, or why not.

First the temporal check (:mod:`gstl.planning.temporal`, pySMT) finds every term occurrence's
interval and the minimal makespan; then the spatial check (:mod:`gstl.planning.spatial`, PySAT)
asks whether the layout of each stretch of the schedule (every term occurrence that holds there)
can exist. A spatial conflict is fed back into the temporal check as "these occurrences must not
all overlap" and the schedule is solved again, so an order only fails spatially when no timing
separates the conflicting terms (two occurrences that both persist never can). No effect is
ever dropped to make an order consistent: a side effect that contradicts a standing term is a
spatial conflict naming both.

When the theory carries a metric model (mined placements, the scene's boxes), the order is first
replayed on those boxes (:mod:`gstl.planning.metric`): a precondition or goal that the geometry
does not give is a metric failure, whatever the timing.

Every verdict names the check (``status``) and the rule that decided (``rule``). An order that
only the deadline blocks is verified again with the deadline relaxed, so the verdict can say
how long it would take (``relaxed_makespan``).

``Verdict.nogood`` is the conflict as (action, step) pairs — the actions whose constraints are in
the unsat core — for :meth:`gstl.planning.proposer.Proposer.add_nogood`.
"""

from __future__ import annotations

import enum
import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field, replace

from gstl.errors import GstlError
from gstl.logic.ast import Formula
from gstl.planning.metric import NoScene, metric_model, replay
from gstl.planning.schedule import Schedule
from gstl.planning.spatial import DEFAULT_SAT, SpatialChecker, SpatialOutcome, checker_for
from gstl.planning.task import Task, default_task, read_task
from gstl.planning.temporal import (
    DEFAULT_SMT,
    EPSILON,
    ORIGIN,
    DeadlineReading,
    Group,
    Kind,
    TemporalEncoder,
    TermIndex,
    check_smt_solver,
    solve_temporal,
)
from gstl.planning.temporal.constraints import number_of, show
from gstl.theory import DomainTheory, Number, Problem


class Status(enum.StrEnum):
    """Which check a candidate passed or failed."""

    FEASIBLE = "feasible"
    TEMPORAL = "temporal"  # no schedule meets the timing constraints
    SPATIAL = "spatial"  # every schedule demands an impossible layout
    METRIC = "metric"  # the replay of the learned placements breaks a precondition or goal
    UNSUPPORTED = "unsupported"  # a precondition is not supported (the order is not executable)


class Rule(enum.StrEnum):
    """The rule that decided an infeasible candidate."""

    PSI = "psi"  # the task ψ: its ◇ window (the goals too late) or a □ condition
    MAKESPAN = "makespan"  # every action completes by the deadline
    SPATIAL = "spatial"  # no layout has the terms that must hold together
    METRIC = "metric"  # the plan replayed on the scene's boxes (gstl.planning.metric)
    TEMPORAL = "temporal"  # an action's own formula, durations, or one agent's order
    UNSUPPORTED = "unsupported"  # a precondition or an effect window has nothing to read


FEASIBLE = Status.FEASIBLE
TEMPORAL = Status.TEMPORAL
SPATIAL = Status.SPATIAL
UNSUPPORTED = Status.UNSUPPORTED
_RULE_OF = {Kind.PSI: Rule.PSI, Kind.MAKESPAN: Rule.MAKESPAN}


@dataclass
class Verdict:
    """The verifier's answer for one candidate."""

    status: Status
    steps: tuple[tuple[str, ...], ...]
    schedule: Schedule | None = None
    reasons: list[str] = field(default_factory=list)
    core: list[str] = field(default_factory=list)
    nogood: list[tuple[str, int]] = field(default_factory=list)
    spatial: SpatialOutcome | None = None
    notes: list[str] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)
    rule: Rule | None = None  # None when feasible
    kinds: frozenset[Kind] = frozenset()  # the kinds of the groups in the core
    #: with the deadline relaxed (only for orders the deadline blocked): the minimal makespan
    #: of a fully verified schedule, or None when there is none even then
    relaxed_makespan: Number | None = None
    relaxed_rule: Rule | None = None  # what blocks the order even without the deadline

    @property
    def feasible(self) -> bool:
        return self.status is Status.FEASIBLE

    @property
    def order(self) -> str:
        return ",".join("+".join(s) for s in self.steps)

    def summary(self) -> str:
        """One line: the order, the check and rule, the relaxed makespan when known."""
        if self.feasible:
            span = f" makespan {show(self.schedule.makespan)}" if self.schedule else ""
            return f"{self.order}: feasible{span}"
        extra = ""
        if self.relaxed_makespan is not None:
            extra = f", makespan {show(self.relaxed_makespan)} without the deadline"
        elif self.relaxed_rule is not None:
            extra = f"; without the deadline still rule {self.relaxed_rule.value}"
        return f"{self.order}: {self.status.value} (rule {self.rule.value}{extra})"

    def to_json(self) -> dict:
        out = {"status": self.status.value, "rule": None if self.rule is None else self.rule.value,
               "order": [list(s) for s in self.steps], "reasons": self.reasons,
               "core": self.core, "nogood": [[a, k] for a, k in self.nogood],
               "notes": self.notes,
               "relaxed_makespan": None if self.relaxed_makespan is None
               else _json_number(self.relaxed_makespan),
               "relaxed_rule": None if self.relaxed_rule is None else self.relaxed_rule.value}
        if self.schedule is not None:
            out.update(self.schedule.to_json())
        return out


def _json_number(x: Number) -> int | float:
    x = number_of(x)
    return x if isinstance(x, int) else float(x)


def _pairs(labels: Iterable[str]) -> list[tuple[str, int]]:
    out = []
    for label in labels:
        action, _, step = label.rpartition("@")
        if action and step.isdigit():
            out.append((action, int(step)))
    return sorted(set(out), key=lambda p: (p[1], p[0]))


class Verifier:
    """Checks candidates of one problem; the SAT instance and term index are built once.

    ``task`` is ψ (a :class:`Task` or a formula of its fragment); without it, the problem's
    ``◇[0, deadline] (goals)``. ``deadline`` overrides the problem's deadline (not a task's).
    ``deadline_reading`` says what the deadline bounds (:class:`DeadlineReading`).
    ``time_step`` is the discrete model's step (strict < and the ε extension; one time unit by
    default): a mined theory in seconds needs it as fine as its overlaps, e.g. one frame."""

    def __init__(self, theory: DomainTheory, problem: Problem, *,
                 deadline: Number | None = None, task: Task | Formula | None = None,
                 smt_solver: str = DEFAULT_SMT, sat_solver: str = DEFAULT_SAT,
                 origin: Number = ORIGIN, epsilon: Number | None = None, minimise: bool = True,
                 spatial: bool = True, max_refinements: int = 20,
                 deadline_reading: DeadlineReading | str = DeadlineReading.MAKESPAN,
                 time_step: Number = 1) -> None:
        if deadline is not None and deadline < 0:
            raise GstlError(f"the deadline must not be negative, found {deadline}")
        if time_step <= 0:
            raise GstlError(f"the time step must be positive, found {time_step}")
        check_smt_solver(smt_solver)
        try:
            self.deadline_reading = DeadlineReading(deadline_reading)
        except ValueError:
            raise GstlError(f"the deadline reading is psi or makespan, found "
                            f"{deadline_reading!r}") from None
        self.theory = theory
        self.problem = problem
        self.terms = TermIndex(theory)
        if task is None:
            task = default_task(problem, deadline)
        elif not isinstance(task, Task):
            task = read_task(task, self.terms.name_of)
        if deadline is not None and task.hi is not None and number_of(task.hi) != deadline:
            raise GstlError(f"the deadline {show(deadline)} and the task's deadline "
                            f"{show(task.hi)} differ (give one of them)")
        if deadline is not None and task.hi is None:
            task = replace(task, hi=deadline)
        self.task = task
        self.deadline = task.hi
        self.smt_solver = smt_solver
        self.sat_solver = sat_solver
        self.origin = origin
        self.time_step = number_of(time_step)
        self.epsilon = EPSILON * self.time_step if epsilon is None else epsilon
        self.minimise = minimise
        self.max_refinements = max_refinements
        self._checker: SpatialChecker | None = None
        if spatial:
            from gstl.planning.spatial import check_sat_solver

            check_sat_solver(sat_solver)
        self.use_spatial = spatial
        #: the metric model, and why there is none although the theory has placements
        self.metric, self.metric_note = None, None
        try:
            self.metric = metric_model(theory, problem)
        except NoScene as missing:
            self.metric_note = f"metric check not run: {missing}"

    @property
    def checker(self) -> SpatialChecker:
        if self._checker is None:
            self._checker = checker_for(self.theory, self.sat_solver)
        return self._checker

    def encode(self, steps: Sequence[Iterable[str]], task: Task | None = None,
               ) -> TemporalEncoder:
        return TemporalEncoder(self.theory, self.problem, steps, task=task or self.task,
                               origin=self.origin, epsilon=self.epsilon, terms=self.terms,
                               deadline_reading=self.deadline_reading, tick=self.time_step)

    def verify(self, steps: Sequence[Iterable[str]]) -> Verdict:
        """Temporal check, then spatial check (with refinement), for one candidate; an order
        the deadline blocks is checked again without it (``relaxed_makespan``)."""
        if self.metric is not None:
            t0 = time.perf_counter()
            replayed = replay(self.metric, self.theory, self.problem, steps)
            if not replayed.feasible:
                return Verdict(Status.METRIC, tuple(tuple(sorted(s)) for s in steps), None,
                               replayed.reasons, notes=list(replayed.notes),
                               timings={"metric": time.perf_counter() - t0}, rule=Rule.METRIC)
        verdict = self._verify(steps, self.task)
        if self.metric_note is not None:
            verdict.notes.append(self.metric_note)
        if verdict.rule in (Rule.PSI, Rule.MAKESPAN) and self.task.hi is not None:
            t0 = time.perf_counter()
            relaxed = self._verify(steps, self.task.relaxed())
            verdict.timings["relaxed"] = time.perf_counter() - t0
            if relaxed.feasible:
                verdict.relaxed_makespan = relaxed.schedule.makespan
            else:
                verdict.relaxed_rule = relaxed.rule
                verdict.reasons += [f"without the deadline: {r}" for r in relaxed.reasons]
        return verdict

    def _verify(self, steps: Sequence[Iterable[str]], task: Task) -> Verdict:
        steps_t = tuple(tuple(sorted(s)) for s in steps)
        t0 = time.perf_counter()
        enc = self.encode(steps_t, task)
        timings = {"encode": time.perf_counter() - t0, "temporal": 0.0, "optimise": 0.0,
                   "spatial": 0.0}
        extra: list[Group] = []
        spatial_reasons: list[str] = []
        last_spatial: SpatialOutcome | None = None
        for _ in range(self.max_refinements + 1):
            t1 = time.perf_counter()
            out = solve_temporal(enc, self.smt_solver, minimise=self.minimise, extra=extra)
            timings["temporal"] += out.timings.get("solve", time.perf_counter() - t1)
            timings["optimise"] += out.timings.get("optimise", 0.0)
            if not out.feasible:
                status, rule = Status.TEMPORAL, _RULE_OF.get(out.decided_by, Rule.TEMPORAL)
                reasons = list(out.reasons)
                if enc.unsupported:
                    status, rule = Status.UNSUPPORTED, Rule.UNSUPPORTED
                elif extra:
                    status = Status.SPATIAL
                    if out.decided_by is None:
                        rule = Rule.SPATIAL
                    reasons = spatial_reasons + [
                        "no schedule keeps those terms apart in time: " + out.reasons[0]]
                return Verdict(status, steps_t, None, reasons, out.core, _pairs(out.conflict),
                               last_spatial, enc.notes, timings, rule, out.kinds)
            schedule = out.schedule
            assert schedule is not None
            if not self.use_spatial:
                return Verdict(FEASIBLE, steps_t, schedule, [], notes=enc.notes, timings=timings)
            t2 = time.perf_counter()
            sp = self.checker.check(schedule, task.goals)
            timings["spatial"] += time.perf_counter() - t2
            last_spatial = sp
            if sp.feasible:
                notes = list(enc.notes)  # the spatial check skips no term (sp.unchecked empty)
                return Verdict(FEASIBLE, steps_t, schedule, [], spatial=sp, notes=notes,
                               timings=timings)
            spatial_reasons += sp.reasons
            group = enc.separation(sp.refs, sp.conflict)
            if group is None:
                return Verdict(SPATIAL, steps_t, None, spatial_reasons, [],
                               _pairs(i.label for i in enc.insts), sp, enc.notes, timings,
                               Rule.SPATIAL, frozenset({Kind.SPATIAL}))
            extra.append(group)
        return Verdict(SPATIAL, steps_t, None,
                       spatial_reasons + ["gave up separating spatial conflicts in time"],
                       [], _pairs(i.label for i in enc.insts), last_spatial, enc.notes, timings,
                       Rule.SPATIAL, frozenset({Kind.SPATIAL}))

    def close(self) -> None:
        if self._checker is not None:
            self._checker.close()
            self._checker = None
