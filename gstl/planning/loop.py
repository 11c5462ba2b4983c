"""The proposer ⇄ verifier loop (Section 6.2, Fig. "framework"): from a vague task to a timed plan.

    planner = Planner(theory, problem)          # durations, deadline, solvers by name
    result = planner.plan()                     # PlanResult: feasible | infeasible | no_plan
    result.to_json()

The proposer (clingo) offers candidate orders, minimal horizon first; each goes to the verifier
(pySMT for time, PySAT for space). A failed candidate goes back as feedback: the exact order is
forbidden, and the actions in the conflict core become a nogood (when the conflict does not
depend on which occurrence supports a precondition, it holds for every plan with those actions
at those steps). The loop ends at the first verified plan, or — with ``all_candidates`` — after
verifying every candidate of the minimal horizon, returning the one with the smallest makespan.
"""

from __future__ import annotations

import os
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field

from gstl.errors import GstlError
from gstl.logic.ast import Formula
from gstl.planning.schedule import Schedule
from gstl.planning.spatial import DEFAULT_SAT
from gstl.planning.temporal import DEFAULT_SMT, Number
from gstl.planning.validation import Validation, recheck
from gstl.planning.verifier import FEASIBLE, Verdict, Verifier
from gstl.theory import DomainTheory, Problem, with_durations

FEASIBLE_STATUS = "feasible"
INFEASIBLE = "infeasible"
NO_PLAN = "no_plan"


@dataclass
class PlanResult:
    """What ``gstl plan`` prints: the plan, its occurrences and makespan, or the reasons."""

    status: str
    schedule: Schedule | None = None
    candidates_tried: int = 0
    reasons: list[str] = field(default_factory=list)
    verdicts: list[Verdict] = field(default_factory=list)
    seconds: float = 0.0
    #: The independent re-check of the returned plan (gstl.planning.validation).
    validation: Validation | None = None

    @property
    def plan(self) -> list[dict]:
        return self.schedule.plan_json() if self.schedule is not None else []

    @property
    def makespan(self) -> Number | None:
        return self.schedule.makespan if self.schedule is not None else None

    def to_json(self) -> dict:
        out: dict = {"status": self.status, "plan": self.plan,
                     "makespan": None, "candidates_tried": self.candidates_tried,
                     "occurrences": [], "reasons": self.reasons}
        if self.schedule is not None:
            sched = self.schedule.to_json()
            out.update({"makespan": sched["makespan"], "occurrences": sched["occurrences"],
                        "actions": sched["actions"], "deadline": sched["deadline"],
                        "goal_time": sched["goal_time"], "origin": sched["origin"],
                        "notes": sched["notes"]})
        out["candidates"] = [{"order": [list(s) for s in v.steps], "status": v.status,
                              "makespan": None if v.schedule is None else
                              v.schedule.to_json()["makespan"],
                              "reasons": v.reasons} for v in self.verdicts]
        out["seconds"] = round(self.seconds, 4)
        if self.validation is not None:
            out["validation"] = self.validation.to_json()
        return out

    def text(self) -> str:
        lines = []
        if self.schedule is not None:
            lines.append(f"feasible plan ({self.candidates_tried} candidate(s) tried): "
                         + ", ".join(a["action"] for a in self.plan))
            lines.append(self.schedule.timeline())
            if self.validation is not None:
                lines.append(f"re-checked: {self.validation.summary()}")
        else:
            lines.append(f"{self.status.replace('_', ' ')} after {self.candidates_tried} "
                         "candidate(s)")
            lines += [f"  - {r}" for r in self.reasons]
        if len(self.verdicts) > 1 or (self.verdicts and self.schedule is None):
            lines.append("candidates:")
            for v in self.verdicts:
                span = f" makespan {v.schedule.to_json()['makespan']}" if v.schedule else ""
                lines.append(f"  {v.order}: {v.status}{span}")
        return "\n".join(lines)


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


class Planner:
    """Proposer candidate → temporal check → spatial check → plan or feedback."""

    def __init__(self, theory: DomainTheory, problem: Problem, *,
                 durations: Mapping[str, object] | None = None, deadline: Number | None = None,
                 task: Formula | None = None, smt_solver: str = DEFAULT_SMT,
                 sat_solver: str = DEFAULT_SAT, max_horizon: int = 20,
                 extra_encodings: Sequence[str | os.PathLike[str]] = (),
                 all_candidates: bool = False, sequential: bool = False,
                 trust: bool = False) -> None:
        merged = dict(problem.durations)
        merged.update(_durations(durations))
        if merged:
            theory = with_durations(theory, merged)
        self.theory = theory
        self.problem = problem
        self.verifier = Verifier(theory, problem, deadline=deadline, task=task,
                                 smt_solver=smt_solver, sat_solver=sat_solver)
        self.max_horizon = max_horizon
        self.extra_encodings = tuple(extra_encodings)
        self.all_candidates = all_candidates
        self.sequential = sequential
        self.trust = trust

    def proposer(self):
        from gstl.planning.proposer import Proposer

        return Proposer(self.theory, self.problem, max_horizon=self.max_horizon,
                        extra_encodings=self.extra_encodings, sequential=self.sequential,
                        trust=self.trust)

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
        result = self._result(proposer, verdicts, best)
        result.validation = recheck(self, verdicts, best)
        result.seconds = time.perf_counter() - started
        return result

    def _feedback(self, proposer, cand, verdict: Verdict) -> None:
        """Forbid the order; the core's actions become a nogood when it is a proper subset and
        does not hinge on causal support (which other actions could change)."""
        proposer.forbid(cand)
        if verdict.nogood and not self.all_candidates and verdict.status != "unsupported":
            total = sum(len(s) for s in cand.steps)
            causal = any("occurrence" in c or "deletes" in c or "adds" in c for c in verdict.core)
            if len(verdict.nogood) < total and not causal:
                proposer.add_nogood(verdict.nogood)

    def _result(self, proposer, verdicts: list[Verdict], best: Verdict | None) -> PlanResult:
        if best is not None:
            return PlanResult(FEASIBLE_STATUS, best.schedule, len(verdicts), [], verdicts)
        if verdicts:
            reasons = [f"{v.order}: {r}" for v in verdicts for r in v.reasons]
            return PlanResult(INFEASIBLE, None, len(verdicts), reasons, verdicts)
        reasons = list(proposer.explain()) or [
            f"the proposer found no candidate within {self.max_horizon} step(s)"]
        return PlanResult(NO_PLAN, None, 0, reasons, verdicts)


__all__ = ["FEASIBLE", "INFEASIBLE", "NO_PLAN", "PlanResult", "Planner"]
