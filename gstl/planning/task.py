"""The task ψ of a planning problem: the goals, the window they must be reached in, the □
conditions to maintain. One reading of ψ for both halves of the loop: the proposer plans for
ψ's goals (and never deletes a term ψ maintains for the whole plan), the verifier schedules
against ψ's window.

The supported fragment (anything else is refused, naming it)::

    ψ = ◇[a,b] (g1 & … & gn)  [ & □[c,d] s  |  & □[c,d] !s ]…

with numeric bounds, each gi and s a term (its name or its GSTL text). The problem's own goals
and deadline are the task ``◇[0,deadline] (goals)``. A task is given as ``--task`` or as a
``task("ψ")`` fact of the problem file.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import clingo

from gstl.errors import GstlError
from gstl.logic.ast import Always, And, Atom, Eventually, Formula, Not, is_spatial
from gstl.theory import DomainTheory, Number, Problem

SUPPORTED = ("supported: <>_[a,b] (g1 & ... & gn), optionally & []_[c,d] s or & []_[c,d] !s "
             "(terms to maintain or to keep false), with numeric bounds and term names")


@dataclass(frozen=True)
class Condition:
    """□[lo, hi] term (``positive``) or □[lo, hi] ¬term: maintained during the window."""

    term: str
    lo: Number
    hi: Number
    positive: bool = True

    def text(self) -> str:
        return f"[]_[{_show(self.lo)},{_show(self.hi)}] {'' if self.positive else '!'}{self.term}"


@dataclass(frozen=True)
class Task:
    """ψ = ◇[lo, hi] (∧ goals) ∧ □ conditions; ``hi`` None: no deadline."""

    goals: frozenset[str]
    lo: Number = 0
    hi: Number | None = None
    conditions: tuple[Condition, ...] = ()

    @property
    def deadline(self) -> Number | None:
        return self.hi

    def text(self) -> str:
        goals = " & ".join(sorted(self.goals))
        head = (f"<> ({goals})" if self.hi is None
                else f"<>_[{_show(self.lo)},{_show(self.hi)}] ({goals})")
        return " & ".join([head, *(c.text() for c in self.conditions)])

    def formula(self, horizon: Number) -> Formula:
        """ψ as a GSTL formula over term names, for a monitor; a task without a deadline is
        read up to ``horizon`` (the end of the schedule it is checked on)."""
        from gstl.logic.ast import Interval

        goals = sorted(self.goals)
        body: Formula = Atom(goals[0])
        for g in goals[1:]:
            body = And(body, Atom(g))
        hi = self.hi if self.hi is not None else max(horizon, self.lo)
        out: Formula = Eventually(Interval(self.lo, hi), body)
        for c in self.conditions:
            atom: Formula = Atom(c.term) if c.positive else Not(Atom(c.term))
            out = And(out, Always(Interval(c.lo, c.hi), atom))
        return out

    def relaxed(self) -> Task:
        """The same task without its deadline (the goals may hold at any time after lo)."""
        return replace(self, hi=None)

    def maintained(self, origin: Number, until: Number | None) -> tuple[list[str], list[str]]:
        """The conditions that cover the whole plan, for the proposer: terms that must hold
        (and so never be deleted) and terms that must never hold. A □ window covers the plan
        when it starts at or before the origin and ends at or after ``until`` (the deadline
        the makespan is bounded by, None when it is not); the other windows are left to the
        verifier alone."""
        keep: list[str] = []
        avoid: list[str] = []
        for c in self.conditions:
            if c.lo <= origin and until is not None and c.hi >= until:
                (keep if c.positive else avoid).append(c.term)
        return sorted(set(keep)), sorted(set(avoid))


def default_task(problem: Problem, deadline: Number | None = None) -> Task:
    """The problem's own task ◇[0, deadline] (∧ goals)."""
    return Task(frozenset(problem.goal), 0, problem.deadline if deadline is None else deadline)


def read_task(formula: Formula, name_of, *, source: str = "--task") -> Task:
    """ψ in the supported fragment, or a GstlError saying what is supported.

    ``name_of(f)`` maps a spatial formula to the term it names (or None)."""
    parts: list[Formula] = []

    def split(f: Formula) -> None:
        if isinstance(f, And) and not is_spatial(f):
            split(f.left)
            split(f.right)
        else:
            parts.append(f)

    split(formula)
    eventually = [p for p in parts if isinstance(p, Eventually)]
    if len(eventually) != 1:
        raise GstlError(f"task {formula}: needs exactly one <>_[a,b] of the goals; {SUPPORTED}",
                        file=source)
    ev = eventually[0]
    lo, hi = _bounds(ev, formula, source)
    goals = _terms(ev.arg, name_of, formula, source)
    conditions: list[Condition] = []
    for p in parts:
        if p is ev:
            continue
        if not isinstance(p, Always):
            raise GstlError(f"task {formula}: {p} is not a []_[c,d] condition; {SUPPORTED}",
                            file=source)
        clo, chi = _bounds(p, formula, source)
        arg, positive = (p.arg.arg, False) if isinstance(p.arg, Not) else (p.arg, True)
        for term in _terms(arg, name_of, formula, source, negated=not positive):
            conditions.append(Condition(term, clo, chi, positive))
    return Task(frozenset(goals), lo, hi, tuple(conditions))


def _bounds(f: Eventually | Always, whole: Formula, source: str) -> tuple[Number, Number]:
    try:
        return f.interval.lo.value(), f.interval.hi.value()
    except ValueError:
        raise GstlError(f"task {whole}: the window of {f} has parameters; {SUPPORTED}",
                        file=source) from None


def _terms(f: Formula, name_of, whole: Formula, source: str, negated: bool = False) -> list[str]:
    """The terms of a conjunction of terms (a term's GSTL text counts as the term)."""
    if is_spatial(f):
        name = name_of(f)
        if name is not None:
            return [name]
        if isinstance(f, And) and not negated:
            return _terms(f.left, name_of, whole, source) + _terms(f.right, name_of, whole, source)
        if isinstance(f, Atom):
            raise GstlError(f"task formula mentions unknown term(s) {f.name}", file=source)
    raise GstlError(f"task {whole}: {f} is not a term or a conjunction of terms; {SUPPORTED}",
                    file=source)


def task_fact(theory: DomainTheory, problem: Problem) -> tuple[str, str] | None:
    """The text of a ``task("ψ")`` fact and where it came from, or None.

    Read from the problem when the reader keeps it there (``Problem.task``), else from the
    facts the reader passed through (``DomainTheory.extra``), parsed with clingo's term parser."""
    where = problem.source or theory.source or "problem"
    text = getattr(problem, "task", None)
    if isinstance(text, str):
        return text, where
    found: list[str] = []
    for fact in theory.extra:
        symbol = clingo.parse_term(fact.strip().removesuffix("."))
        if symbol.type == clingo.SymbolType.Function and symbol.name == "task":
            args = symbol.arguments
            if len(args) != 1 or args[0].type != clingo.SymbolType.String:
                raise GstlError(f'{fact} must be task("<the task formula>")', file=where)
            found.append(args[0].string)
    if len(found) > 1:
        raise GstlError(f"{len(found)} task/1 facts; a problem has one task", file=where)
    return (found[0], where) if found else None


def goals_of(task: Task, problem: Problem) -> Problem:
    """The problem the proposer plans for: ψ's goals and deadline."""
    return replace(problem, goal=frozenset(task.goals), deadline=task.hi)


def _show(x: Number) -> str:
    from gstl.planning.temporal.constraints import show

    return show(x)


__all__ = ["Condition", "Task", "default_task", "goals_of", "read_task",
                          "task_fact"]
