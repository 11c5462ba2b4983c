"""The verifier (Algorithm 4): a candidate order → an executable timed plan, or why not.

First the temporal check (:mod:`gstl.planning.temporal`, pySMT) finds every term occurrence's
interval and the minimal makespan; then the spatial check (:mod:`gstl.planning.spatial`, PySAT)
asks whether the layout of each stretch of the schedule (every term occurrence that holds there)
can exist. A spatial conflict is fed back into the temporal check as "these occurrences must not
all overlap" and the schedule is solved again, so an order only fails spatially when no timing
separates the conflicting terms (two occurrences that both persist never can). The same SAT
checker tells the encoder which side effects a standing term defeats (frame axiom, see
:mod:`gstl.planning.temporal`).

``Verdict.nogood`` is the conflict as (action, step) pairs — the actions whose constraints are in
the unsat core — for :meth:`gstl.planning.proposer.Proposer.add_nogood`.
"""

from __future__ import annotations

import time
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from gstl.errors import GstlError
from gstl.logic.ast import Formula
from gstl.planning.schedule import Schedule
from gstl.planning.spatial import DEFAULT_SAT, SpatialChecker, SpatialOutcome, checker_for
from gstl.planning.temporal import (
    DEFAULT_SMT,
    EPSILON,
    ORIGIN,
    Group,
    Lin,
    Number,
    TemporalEncoder,
    TermIndex,
    check_smt_solver,
    check_task,
    disj,
    ge,
    solve_temporal,
)
from gstl.theory import DomainTheory, Problem

FEASIBLE = "feasible"
TEMPORAL = "temporal"  # no schedule meets the timing constraints
SPATIAL = "spatial"  # every schedule demands an impossible layout
UNSUPPORTED = "unsupported"  # a precondition is not supported (the order is not executable)


@dataclass
class Verdict:
    """The verifier's answer for one candidate."""

    status: str
    steps: tuple[tuple[str, ...], ...]
    schedule: Schedule | None = None
    reasons: list[str] = field(default_factory=list)
    core: list[str] = field(default_factory=list)
    nogood: list[tuple[str, int]] = field(default_factory=list)
    spatial: SpatialOutcome | None = None
    notes: list[str] = field(default_factory=list)
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def feasible(self) -> bool:
        return self.status == FEASIBLE

    @property
    def order(self) -> str:
        return ",".join("+".join(s) for s in self.steps)

    def to_json(self) -> dict:
        out = {"status": self.status, "order": [list(s) for s in self.steps],
               "reasons": self.reasons, "core": self.core,
               "nogood": [[a, k] for a, k in self.nogood], "notes": self.notes}
        if self.schedule is not None:
            out.update(self.schedule.to_json())
        return out


def _pairs(labels: Iterable[str]) -> list[tuple[str, int]]:
    out = []
    for label in labels:
        action, _, step = label.rpartition("@")
        if action and step.isdigit():
            out.append((action, int(step)))
    return sorted(set(out), key=lambda p: (p[1], p[0]))


class Verifier:
    """Checks candidates of one problem; the SAT instance and term index are built once."""

    def __init__(self, theory: DomainTheory, problem: Problem, *,
                 deadline: Number | None = None, task: Formula | None = None,
                 smt_solver: str = DEFAULT_SMT, sat_solver: str = DEFAULT_SAT,
                 origin: Number = ORIGIN, epsilon: Number = EPSILON, minimise: bool = True,
                 spatial: bool = True, max_refinements: int = 20) -> None:
        if deadline is not None and deadline < 0:
            raise GstlError(f"the deadline must not be negative, found {deadline}")
        check_smt_solver(smt_solver)
        self.theory = theory
        self.problem = problem
        self.deadline = problem.deadline if deadline is None else deadline
        self.terms = TermIndex(theory)
        if task is not None:
            check_task(task, theory, self.terms)
        self.task = task
        self.smt_solver = smt_solver
        self.sat_solver = sat_solver
        self.origin = origin
        self.epsilon = epsilon
        self.minimise = minimise
        self.max_refinements = max_refinements
        self._checker: SpatialChecker | None = None
        self._clash: dict[tuple[str, str], bool] = {}
        if spatial:
            from gstl.planning.spatial import check_sat_solver

            check_sat_solver(sat_solver)
        self.use_spatial = spatial

    @property
    def checker(self) -> SpatialChecker:
        if self._checker is None:
            self._checker = checker_for(self.theory, self.sat_solver)
        return self._checker

    def encode(self, steps: Sequence[Iterable[str]]) -> TemporalEncoder:
        return TemporalEncoder(self.theory, self.problem, steps, deadline=self.deadline,
                               task=self.task, origin=self.origin, epsilon=self.epsilon,
                               terms=self.terms,
                               contradicts=self.contradicts if self.use_spatial else None)

    def contradicts(self, a: str, b: str) -> bool:
        """No layout has terms ``a`` and ``b`` at once (cached per pair; unreadable terms
        contradict nothing)."""
        key = (a, b) if a <= b else (b, a)
        if key not in self._clash:
            ok, core = self.checker.check_terms(list(key))
            self._clash[key] = not ok and len(core) == 2
        return self._clash[key]

    def verify(self, steps: Sequence[Iterable[str]]) -> Verdict:
        """Temporal check, then spatial check (with refinement), for one candidate."""
        steps_t = tuple(tuple(sorted(s)) for s in steps)
        t0 = time.perf_counter()
        enc = self.encode(steps_t)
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
                status = UNSUPPORTED if enc.unsupported else TEMPORAL
                reasons = list(out.reasons)
                if extra:
                    status = SPATIAL
                    reasons = spatial_reasons + [
                        "no schedule keeps those terms apart in time: " + out.reasons[0]]
                return Verdict(status, steps_t, None, reasons, out.core, _pairs(out.conflict),
                               last_spatial, enc.notes, timings)
            schedule = out.schedule
            assert schedule is not None
            if not self.use_spatial:
                return Verdict(FEASIBLE, steps_t, schedule, [], notes=enc.notes, timings=timings)
            t2 = time.perf_counter()
            sp = self.checker.check(schedule, self.problem.goal if self.task is None else ())
            timings["spatial"] += time.perf_counter() - t2
            last_spatial = sp
            if sp.feasible:
                notes = list(enc.notes)  # the spatial check skips no term (sp.unchecked empty)
                return Verdict(FEASIBLE, steps_t, schedule, [], spatial=sp, notes=notes,
                               timings=timings)
            spatial_reasons += sp.reasons
            group = self._separate(enc, sp)
            if group is None:
                return Verdict(SPATIAL, steps_t, None, spatial_reasons, [],
                               _pairs(i.label for i in enc.insts), sp, enc.notes, timings)
            extra.append(group)
        return Verdict(SPATIAL, steps_t, None,
                       spatial_reasons + ["gave up separating spatial conflicts in time"],
                       [], _pairs(i.label for i in enc.insts), last_spatial, enc.notes, timings)

    def _separate(self, enc: TemporalEncoder, sp: SpatialOutcome) -> Group | None:
        """"Not all of these occurrences at once": one of them ends before another starts.
        None when no timing can separate them (e.g. both persist to the end of the plan)."""
        spans: list[tuple[Lin, Lin | None, set[str]]] = []
        by_id = {o.id: o for o in enc.occs}
        labels: set[str] = set()
        for ref in sp.refs:
            if ref == "goal":
                if enc.goal_var is None:
                    return None
                spans.append((Lin.of(enc.goal_var), Lin.of(enc.goal_var), set()))
                labels |= {i.label for i in enc.insts}
            else:
                occ = by_id[ref.removeprefix("occ:")]
                who = {occ.source, occ.ended_by} - {"init", None}
                spans.append((occ.alpha, occ.beta, who))  # type: ignore[arg-type]
                labels |= who  # type: ignore[arg-type]
        apart = [ge(b[0], a[1], 1) for a in spans for b in spans
                 if a is not b and a[1] is not None]
        if len(spans) < 2 or not apart:
            return None
        terms = " and ".join(sp.conflict)
        return Group(f"spatial: {terms} cannot hold at the same time (no layout)",
                     disj(*apart), frozenset(labels), "spatial")

    def close(self) -> None:
        if self._checker is not None:
            self._checker.close()
            self._checker = None
