"""A verified schedule: every term occurrence with its interval, every action with its windows.

The verifier's output, and what every later stage reads: the JSON object of ``gstl plan --json``,
the text timeline, the Gantt chart, and the *term-level signal* (one Boolean array per term over
integer time) on which tests re-check φ and ψ independently of the SMT encoding.

Times are the domain's unit (seconds), closed intervals, origin 1 (the first time step, as in the
mined signals; see the README, "Timing model"). An occurrence that nothing deletes persists to
the end of the plan: ``end`` is ``None``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from gstl.logic.ast import Always, And, Atom, Eventually, Formula, Not, Or, Until
from gstl.space.allen import Allen, relation
from gstl.theory import Number


def _num(value: Number) -> int | float:
    """JSON-friendly number: whole numbers as int."""
    if isinstance(value, Fraction):
        return int(value) if value.denominator == 1 else float(value)
    return value


@dataclass(frozen=True)
class Occurrence:
    """One maximal interval in which a term holds: from the initial scene or an action's effect
    (``source``) until an action deletes it (``ended_by``) or for good (``end is None``)."""

    id: str
    term: str
    start: Number
    end: Number | None
    source: str  # "init" or an instance label "a1@1"
    ended_by: str | None = None
    hand: bool = False

    def covers(self, t: Number) -> bool:
        return self.start <= t and (self.end is None or t <= self.end)

    def to_json(self) -> dict:
        return {"id": self.id, "term": self.term, "start": _num(self.start),
                "end": None if self.end is None else _num(self.end), "source": self.source,
                "ended_by": self.ended_by, "hand": self.hand}


@dataclass(frozen=True)
class Window:
    """A □ window of an action's formula: the term must hold throughout [lo, hi]."""

    term: str
    role: str  # "pre", "hand", "effect" or "cond"
    lo: Number
    hi: Number
    occurrence: str

    def to_json(self) -> dict:
        return {"term": self.term, "role": self.role, "start": _num(self.lo),
                "end": _num(self.hi), "occurrence": self.occurrence}


@dataclass(frozen=True)
class Link:
    """An Allen-until between two windows of one action, with its solved until-window."""

    left: int
    relation: Allen
    right: int
    lo: Number
    hi: Number

    def to_json(self) -> dict:
        return {"left": self.left, "relation": self.relation.value, "right": self.right,
                "start": _num(self.lo), "end": _num(self.hi)}


@dataclass(frozen=True)
class ActionTiming:
    """One action of the plan: its hand term's interval is the action's [start, end]."""

    action: str
    step: int  # 1-based step of the proposer's candidate
    agent: str | None
    start: Number
    end: Number
    duration: Number | None
    windows: tuple[Window, ...] = ()
    links: tuple[Link, ...] = ()
    parameters: Mapping[str, Number] = field(default_factory=dict)
    #: the effects that fired in the state just before the action's step (unconditional ones
    #: and conditional ones whose condition held): every add has an occurrence from this action
    #: unless the term already held, every delete ends one
    adds: tuple[str, ...] = ()
    deletes: tuple[str, ...] = ()

    @property
    def label(self) -> str:
        return f"{self.action}@{self.step}"

    def to_json(self) -> dict:
        return {"action": self.action, "step": self.step, "agent": self.agent,
                "start": _num(self.start), "end": _num(self.end),
                "duration": None if self.duration is None else _num(self.duration),
                "windows": [w.to_json() for w in self.windows],
                "links": [link.to_json() for link in self.links],
                "parameters": {k: _num(v) for k, v in sorted(self.parameters.items())},
                "effects": {"add": list(self.adds), "del": list(self.deletes)}}


@dataclass(frozen=True)
class Schedule:
    """The timed plan of one candidate order."""

    actions: tuple[ActionTiming, ...]
    occurrences: tuple[Occurrence, ...]
    makespan: Number
    origin: Number = 1
    deadline: Number | None = None
    goal_time: Number | None = None  # the witness of ψ's ◇
    notes: tuple[str, ...] = ()  # what the verifier read differently, e.g. an unread duration

    def ordered(self) -> list[ActionTiming]:
        return sorted(self.actions, key=lambda a: (a.start, a.step, a.action))

    def plan_json(self) -> list[dict]:
        return [{"action": a.action, "start": _num(a.start), "end": _num(a.end),
                 "step": a.step, "agent": a.agent} for a in self.ordered()]

    def to_json(self) -> dict:
        return {"plan": self.plan_json(), "makespan": _num(self.makespan),
                "origin": _num(self.origin),
                "deadline": None if self.deadline is None else _num(self.deadline),
                "goal_time": None if self.goal_time is None else _num(self.goal_time),
                "actions": [a.to_json() for a in self.ordered()],
                "occurrences": [o.to_json() for o in self.occurrences],
                "notes": list(self.notes)}

    def timeline(self) -> str:
        """Human-readable: one line per action with its windows, then every occurrence."""
        lines = []
        for a in self.ordered():
            who = f" [{a.agent}]" if a.agent else ""
            parts = " ".join(f"{w.term}[{_fmt(w.lo)},{_fmt(w.hi)}]" for w in a.windows)
            lines.append(f"{_fmt(a.start):>6} – {_fmt(a.end):<6} {a.action}{who}  {parts}")
        lines.append(f"makespan {_fmt(self.makespan)}"
                     + (f" (deadline {_fmt(self.deadline)})" if self.deadline is not None else ""))
        lines.append("term occurrences:")
        for occ in sorted(self.occurrences, key=lambda o: (o.start, o.term)):
            end = "…" if occ.end is None else _fmt(occ.end)
            lines.append(f"  {occ.term:<12} [{_fmt(occ.start)}, {end}]  from {occ.source}"
                         + (f", ended by {occ.ended_by}" if occ.ended_by else ""))
        lines += [f"note: {n}" for n in self.notes]
        return "\n".join(lines)

    # ---------------------------------------------------------------- term-level signal

    def length(self) -> int:
        """Integer time steps 0..length-1 cover the plan, the deadline and one step beyond."""
        top = max([self.makespan, self.deadline or 0]
                  + [o.end for o in self.occurrences if o.end is not None])
        return int(np.ceil(float(top))) + 2

    def term_signals(self, length: int | None = None) -> dict[str, np.ndarray]:
        """``term → (T,) bool``: the union of the term's occurrences over integer time."""
        n = self.length() if length is None else length
        out: dict[str, np.ndarray] = {}
        for occ in self.occurrences:
            arr = out.setdefault(occ.term, np.zeros(n, dtype=bool))
            lo = int(np.ceil(float(occ.start)))
            hi = n - 1 if occ.end is None else int(np.floor(float(occ.end)))
            arr[max(lo, 0):hi + 1] = True
        return out


def _fmt(value: Number | None) -> str:
    if value is None:
        return "-"
    v = _num(value)
    return f"{v:g}" if isinstance(v, float) else str(v)


# --------------------------------------------------------------------------- term evaluator


def _runs(x: np.ndarray) -> list[tuple[int, int]]:
    edges = np.diff(np.concatenate(([False], x, [False])).astype(np.int8))
    starts = np.flatnonzero(edges == 1)
    ends = np.flatnonzero(edges == -1) - 1
    return [(int(s), int(e)) for s, e in zip(starts, ends, strict=True)]


def _bounds(interval) -> tuple[int, int]:
    return int(interval.lo.value()), int(interval.hi.value())


def holds(formula: Formula, signals: Mapping[str, np.ndarray], t: int = 0) -> bool:
    """A term-level formula at time ``t``: atoms are term names with given truth arrays.

    ◇, □, ¬, ∧, ∨ read as in Definition 3 (windows relative to t, strong: outside the signal is
    false). An until chain of anchored □ operands (an instantiated action formula) holds when
    every □ holds and each neighbouring pair of *anchored windows* stands in its Allen relation
    with the boundary conditions of its until (the term changes where the relation says).
    A small, independent reading used to re-check verified schedules.
    """
    n = len(next(iter(signals.values()))) if signals else 0

    def val(f: Formula, s: int) -> bool:
        if isinstance(f, Atom):
            arr = signals.get(f.name)
            return bool(arr is not None and 0 <= s < n and arr[s])
        if isinstance(f, Not):
            return not val(f.arg, s)
        if isinstance(f, And):
            return val(f.left, s) and val(f.right, s)
        if isinstance(f, Or):
            return val(f.left, s) or val(f.right, s)
        if isinstance(f, Always):
            a, b = _bounds(f.interval)
            return all(0 <= u < n and val(f.arg, u) for u in range(s + a, s + b + 1))
        if isinstance(f, Eventually):
            a, b = _bounds(f.interval)
            return any(0 <= u < n and val(f.arg, u) for u in range(s + a, s + b + 1))
        if isinstance(f, Until):
            return _until(f, s)
        raise TypeError(f"term-level evaluator: unsupported {type(f).__name__}")

    def truth(f: Formula) -> np.ndarray:
        return np.array([val(f, u) for u in range(n)], dtype=bool)

    def _until(f: Until, s: int) -> bool:
        windows = []
        for op in f.operands:
            if not isinstance(op, Always):
                raise TypeError("term-level until: operands must be anchored □ windows")
            a, b = _bounds(op.interval)
            if not val(op, s):
                return False
            windows.append((s + a, s + b, truth(op.arg)))
        for (l1, h1, x1), link, (l2, h2, x2) in zip(windows, f.links, windows[1:], strict=False):
            if relation((l1, h1), (l2, h2)) is not link.relation:
                return False
            for lo, hi, x, (ol, oh) in ((l1, h1, x1, (l2, h2)), (l2, h2, x2, (l1, h1))):
                if ol < lo <= oh and 0 <= lo - 1 < n and x[lo - 1]:
                    return False  # the term must start where the other already holds
                if ol <= hi < oh and 0 <= hi + 1 < n and x[hi + 1]:
                    return False  # the term must end where the other still holds
        return True

    return val(formula, t)


def hand_chain_ok(schedule: Schedule, signals: Mapping[str, np.ndarray]) -> list[str]:
    """φ re-checked on the signal: each hand term's run is exactly its action's [start, end]
    and one agent's consecutive hand terms stand in Allen ``b``. Returns the violations."""
    problems: list[str] = []
    by_agent: dict[str, list[ActionTiming]] = {}
    for a in schedule.ordered():
        hand = next((w for w in a.windows if w.role == "hand"), None)
        if hand is not None and hand.term in signals:
            runs = _runs(signals[hand.term])
            if (int(a.start), int(a.end)) not in runs:
                problems.append(f"{a.label}: hand term {hand.term} does not run exactly "
                                f"[{_fmt(a.start)}, {_fmt(a.end)}] (runs {runs})")
        by_agent.setdefault(a.agent or a.label, []).append(a)
    for agent, acts in by_agent.items():
        for x, y in zip(acts, acts[1:], strict=False):
            rel = relation((x.start, x.end), (y.start, y.end))
            if rel is not Allen.BEFORE:
                problems.append(f"agent {agent}: {x.label} {rel.value} {y.label}, expected b")
    return problems
