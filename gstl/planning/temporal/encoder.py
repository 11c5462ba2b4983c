"""The temporal encoding (Section 6.2.2, Algorithm 4): an ordered plan → named constraint groups.

The plan formula φ = a′₁ ⊔ᵇ a′₂ ⊔ᵇ … (one agent's hand terms strictly ordered), every action's
parametric formula (precondition ⊔ᵒ hand ⊔ᵒ effect) and the task ψ are rewritten into ∧(∨π)
with the predicates of eq. (smt pi) (:mod:`gstl.planning.temporal.constraints`). Each term
*occurrence* has its own interval variables. Every Allen-until becomes its two □ windows, the
Allen relation of the windows as endpoint inequalities and the boundary conditions of
Algorithm 4 (the term that hands over is false just after the overlap, the one taking over
false just before it). The timing model and its conventions are in the README ("Timing model").

Effects: the encoder knows the candidate's order, so it simulates the states the plan passes
through and gives each action instance exactly the effects that fire in the state just before
its step (``Action.effects_in``: unconditional effects, and conditional ones whose condition
held). Every fired effect is encoded; none is dropped. An added term with no window in the
action's formula (a side effect) starts inside the hand term; every add starts after the
occurrences the same action deletes have ended, and a deleted occurrence ends inside the hand
term. A side effect that contradicts a term that stands is not resolved here: the spatial
check finds the overlap and reports both terms (:mod:`gstl.planning.verifier`).

Causal soundness: every precondition is bound to the occurrence that holds when its step
starts (from the initial scene or the latest earlier effect), and a deleting action's hand term
ends that occurrence, so nothing uses it after.
"""

from __future__ import annotations

import enum
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from gstl.errors import GstlError
from gstl.logic.ast import Always, Atom, Bound, Formula, Until, is_spatial
from gstl.planning.task import Task, default_task
from gstl.planning.temporal.constraints import (
    Group,
    Kind,
    Lin,
    allen_constraints,
    always,
    always_not,
    boundary_points,
    conj,
    disj,
    eq,
    ge,
    holds_at,
    not_at,
    number_of,
    separation,
    show,
    show_lin,
    until_window,
)
from gstl.space.allen import Allen
from gstl.theory import Action, DomainTheory, Number, Problem

ORIGIN = 1
EPSILON = 1


class DeadlineReading(enum.StrEnum):
    """What the deadline bounds. ``makespan``: ψ's ◇ and the end of every action (the task is
    done when the goals hold and the hand has let go; the default). ``psi``: ψ's ◇ only, the
    paper's ψ = ◇[0,40](goal)."""

    MAKESPAN = "makespan"
    PSI = "psi"


@dataclass
class _Occ:
    id: str
    term: str
    alpha: Lin
    beta: Lin | None  # None: persists
    source: str
    ended_by: str | None = None
    hand: bool = False


@dataclass
class _Win:
    term: str
    role: str
    lo: Lin
    hi: Lin
    occ: _Occ | None
    late: str | None = None  # a free start variable the report pushes to its latest value


@dataclass
class _Inst:
    action: Action
    step: int
    label: str
    agent: str
    duration: Lin | None
    windows: list[_Win] = field(default_factory=list)
    links: list[tuple[int, Allen, int, Bound | None, Bound | None]] = field(default_factory=list)
    params: dict[str, str] = field(default_factory=dict)
    adds: frozenset[str] = frozenset()  # the effects that fire in the state before the step
    deletes: frozenset[str] = frozenset()


def _label(action: str, step: int) -> str:
    return f"{action}@{step}"


class TermIndex:
    """Parsed GSTL text of every term, to map a formula's operands and ψ's atoms to terms."""

    def __init__(self, theory: DomainTheory) -> None:
        from gstl.logic import parse

        self.names = set(theory.terms)
        self.by_ast: dict[Formula, str] = {}
        self.ast: dict[str, Formula] = {}
        for name, text in theory.terms.items():
            if text is None:
                continue
            try:
                f = parse(text)
            except GstlError:
                continue
            self.ast[name] = f
            self.by_ast.setdefault(f, name)

    def name_of(self, f: Formula, prefer: Iterable[str] = ()) -> str | None:
        if isinstance(f, Atom) and f.name in self.names:
            return f.name
        for name in prefer:
            if self.ast.get(name) == f:
                return name
        return self.by_ast.get(f)


def _bound_lin(b: Bound, params: dict[str, str], label: str) -> Lin:
    coefs: dict[str, Number] = {}
    for name, coef in b.terms:
        var = params.setdefault(name, f"{label}.{name}")
        coefs[var] = coefs.get(var, 0) + coef
    return Lin(coefs, b.const)


class TemporalEncoder:
    """Builds the named constraint groups of one candidate (steps of parallel actions)."""

    def __init__(self, theory: DomainTheory, problem: Problem, steps: Sequence[Iterable[str]], *,
                 task: Task | None = None, origin: Number = ORIGIN, epsilon: Number = EPSILON,
                 terms: TermIndex | None = None,
                 deadline_reading: DeadlineReading = DeadlineReading.MAKESPAN,
                 tick: Number = 1) -> None:
        self.theory = theory
        self.problem = problem
        self.steps = [sorted(s) for s in steps]
        self.task = task if task is not None else default_task(problem)
        self.deadline = None if self.task.hi is None else number_of(self.task.hi)
        self.deadline_reading = DeadlineReading(deadline_reading)
        self.origin = origin
        self.epsilon = epsilon
        self.tick = number_of(tick)
        self.terms = terms or TermIndex(theory)
        self.groups: list[Group] = []
        self.vars: set[str] = set()
        self.window_ends: list[Lin] = []
        self.occs: list[_Occ] = []
        self.insts: list[_Inst] = []
        self.unsupported: list[tuple[str, str, frozenset[str]]] = []
        self.goal_var: str | None = None
        self.notes: list[str] = []
        self.constants: list[Number] = [origin, epsilon, self.tick]
        if self.deadline is not None:
            self.constants.append(self.deadline)
        self.constants += [number_of(x) for c in self.task.conditions for x in (c.lo, c.hi)]
        self.constants.append(number_of(self.task.lo))
        self._build()

    # ---------------------------------------------------------------- helpers

    def var(self, name: str) -> str:
        self.vars.add(name)
        return name

    def add(self, name: str, formula, labels: Iterable[str] = (), kind: Kind = Kind.MODEL,
            ) -> None:
        self.groups.append(Group(name, formula, frozenset(labels), kind))

    def _lin(self, lin: Lin) -> Lin:
        for k in lin.coefs:
            self.vars.add(k)
        return lin

    # ---------------------------------------------------------------- build

    def _build(self) -> None:
        current: dict[str, _Occ] = {}
        last: dict[str, _Occ] = {}
        for term in sorted(self.problem.init):
            occ = self._new_occ(term, "init")
            self.add(f"initial scene: {term} holds from time {show(self.origin)}",
                     conj(eq(occ.alpha, self.origin)), kind=Kind.INIT)
            current[term] = occ
            last[term] = occ
        deleted_by: dict[str, str] = {}
        unfired: dict[str, tuple[str, str]] = {}  # term → (instance, its unmet condition)
        for k, names in enumerate(self.steps, start=1):
            state = frozenset(current)  # what holds just before the step
            made: list[tuple[_Inst, list[tuple[str, _Occ | None]]]] = []
            for name in names:
                if name not in self.theory.actions:
                    raise GstlError(f"candidate step {k} names unknown action {name}")
                inst = self._instance(self.theory.actions[name], k)
                inst.adds, inst.deletes = inst.action.effects_in(state)
                for effect in sorted(inst.action.conditional, key=lambda e: e.term):
                    if effect.positive and effect.term not in inst.adds:
                        unfired[effect.term] = (inst.label, " & ".join(sorted(effect.condition)))
                bound: list[tuple[str, _Occ | None]] = []
                for term in sorted(inst.action.pre):
                    occ = current.get(term)
                    if occ is None:
                        why = (f"deleted by {deleted_by[term]}" if term in deleted_by
                               else "{} adds it only when {} held just before it, which was "
                               "not so".format(*unfired[term]) if term in unfired
                               else "not in the initial scene and added by no earlier step")
                        culprit = deleted_by.get(term) or (
                            unfired[term][0] if term in unfired else None)
                        labels = {inst.label} | ({culprit} if culprit else set())
                        self.unsupported.append((
                            f"precondition {term} of {inst.label} is not supported ({why})",
                            term, frozenset(labels)))
                    bound.append((term, occ))
                made.append((inst, bound))
            # bind windows to occurrences, then apply deletes and adds after the step
            for inst, bound in made:
                self._bind(inst, dict(bound), current)
            for inst, _ in made:
                for term in sorted(inst.deletes):
                    occ = current.pop(term, None)
                    if occ is not None:
                        occ.ended_by = inst.label
                        deleted_by[term] = inst.label
                        self._end_occ(occ, inst)
            for inst, _ in made:
                ended = [o for o in self.occs if o.ended_by == inst.label and not o.hand]
                for term in sorted(inst.adds):
                    if term in current:
                        continue  # already holds: the add keeps the occurrence
                    occ = self._effect_occ(inst, term)
                    for gone in ended:  # the effect starts after what the action ends
                        self.add(f"{inst.label}: {term} starts after {gone.term} ends "
                                 f"({inst.label} deletes it)",
                                 conj(ge(occ.alpha, gone.beta, self.tick)), {inst.label},
                                 kind=Kind.CAUSAL)
                    prev = last.get(term)
                    if prev is not None and prev.beta is not None:
                        self.add(f"occurrences of {term} do not overlap",
                                 conj(ge(occ.alpha, prev.beta, self.tick)),
                                 {inst.label} | ({prev.ended_by} if prev.ended_by else set()),
                                 kind=Kind.CAUSAL)
                    current[term] = occ
                    last[term] = occ
                    unfired.pop(term, None)
            for inst, _ in made:
                self._unfired_windows(inst, state)
            self.insts.extend(inst for inst, _ in made)
        for inst in self.insts:
            self._encode_instance(inst)
        self._agents()
        self._task()

    def _unfired_windows(self, inst: _Inst, state: frozenset[str]) -> None:
        """An effect window of the formula whose term the action does not add in this state
        (a conditional effect whose condition did not hold) has nothing to read."""
        for w in inst.windows:
            if w.role == "effect" and w.occ is None:
                conds = [e for e in inst.action.conditional if e.term == w.term and e.positive]
                held = " or ".join(" & ".join(sorted(e.condition)) for e in conds) or "never"
                self.unsupported.append((
                    f"{inst.label}: the formula's effect window reads {w.term}, which "
                    f"{inst.action.name} adds only when {held} held before it; not so before "
                    f"step {inst.step} (state {', '.join(sorted(state)) or 'empty'})",
                    w.term, frozenset({inst.label})))

    def _new_occ(self, term: str, source: str, hand: bool = False) -> _Occ:
        idx = len(self.occs)
        oid = f"{term}#{sum(o.term == term for o in self.occs) + 1}"
        a = self.var(f"occ{idx}.start")
        occ = _Occ(oid, term, Lin.of(a), None, source, hand=hand)
        self.occs.append(occ)
        return occ

    def _end_occ(self, occ: _Occ, inst: _Inst) -> None:
        """A deleting action's hand term ends the occurrence."""
        idx = self.occs.index(occ)
        occ.beta = Lin.of(self.var(f"occ{idx}.end"))
        hand = inst.windows[self._hand_index(inst)]
        self.add(f"{inst.label} deletes {occ.term} during its hand term",
                 conj(ge(occ.beta, hand.lo), ge(hand.hi, occ.beta)),
                 {inst.label} | ({occ.source} if occ.source != "init" else set()),
                 kind=Kind.CAUSAL)
        self.add(f"occurrence {occ.id} of {occ.term} is an interval", conj(ge(occ.beta, occ.alpha)),
                 kind=Kind.CAUSAL)

    def _effect_occ(self, inst: _Inst, term: str) -> _Occ:
        occ = self._new_occ(term, inst.label)
        windowed = False
        for w in inst.windows:
            if w.term == term and w.role == "effect":
                w.occ = occ
                windowed = True
        if not windowed:
            hand = inst.windows[self._hand_index(inst)]
            self.add(f"{inst.label} adds {term} during its hand term (side effect)",
                     conj(ge(occ.alpha, hand.lo), ge(hand.hi, occ.alpha)), {inst.label},
                     kind=Kind.CAUSAL)
        return occ

    @staticmethod
    def _hand_index(inst: _Inst) -> int:
        return next(i for i, w in enumerate(inst.windows) if w.role == "hand")

    # ---------------------------------------------------------------- one action

    def _bounded(self, what: str, lin: Lin, bounds: tuple[Number, Number], label: str,
                 suffix: str = "") -> None:
        lo, hi = (number_of(x) for x in bounds)
        self.constants += [lo, hi]
        self.add(f"{what}: {show(lo)}" + ("" if lo == hi else f"..{show(hi)}") + suffix,
                 conj(eq(lin, lo)) if lo == hi else conj(ge(lin, lo), ge(hi, lin)), {label},
                 kind=Kind.DURATION)

    def _instance(self, action: Action, step: int) -> _Inst:
        label = _label(action.name, step)
        needs_d = action.overlap_pre is None or action.overlap_effect is None
        d: Lin | None = Lin.of(self.var(f"{label}.d")) if needs_d else None
        if action.duration is not None and d is not None:
            self._bounded(f"duration of {action.name}", d, action.duration, label, " per move")
        elif action.duration is not None:
            note = (f"duration of {action.name} not read: overlap/4 facts bound both of its "
                    "overlap windows")
            if note not in self.notes:
                self.notes.append(note)
        inst = _Inst(action, step, label, action.agent or label, d)
        chain = self._chain(action)
        if chain is None:
            chain = self._default_chain(action)
        windows, links = chain
        for term, role, lo_b, hi_b in windows:
            lo = self._lin(_bound_lin(lo_b, inst.params, label))
            hi = self._lin(_bound_lin(hi_b, inst.params, label))
            late = None
            if role in ("pre", "cond") and len(lo.coefs) == 1 and lo.const == 0:
                late = next(iter(lo.coefs))
            inst.windows.append(_Win(term, role, lo, hi, None, late))
        inst.links = links
        if not any(w.role == "hand" for w in inst.windows):
            hand = action.hand_term or f"{action.name}'"
            lo, hi = Lin.of(self.var(f"{label}.hand.lo")), Lin.of(self.var(f"{label}.hand.hi"))
            inst.windows.append(_Win(hand, "hand", lo, hi, None))
        hw = inst.windows[self._hand_index(inst)]
        hw.occ = self._new_occ(hw.term, label, hand=True)
        hw.occ.beta = Lin.of(self.var(f"occ{self.occs.index(hw.occ)}.end"))
        hw.occ.ended_by = label
        if action.hand_duration is not None:
            self._bounded(f"{label}: length of hand term {hw.term} (hand_duration of "
                          f"{action.name})", hw.hi - hw.lo, action.hand_duration, label)
        return inst

    def _chain(self, action: Action):
        """The action's formula as □ windows and until links, or None to use the default."""
        if not action.formula:
            return None
        from gstl.logic import parse

        try:
            f = parse(action.formula)
        except GstlError as error:
            self.notes.append(f"formula of {action.name} unparseable ({error}); "
                              "using precondition ⊔ᵒ hand ⊔ᵒ effect")
            return None
        if not isinstance(f, Until) or not all(
                isinstance(op, Always) and is_spatial(op.arg) for op in f.operands):
            self.notes.append(f"formula of {action.name} is not a chain of □ windows; "
                              "using precondition ⊔ᵒ hand ⊔ᵒ effect")
            return None
        windows = []
        prefer = [action.hand_term or "", *sorted(action.pre), *sorted(action.may_add),
                  *sorted(action.delete)]
        for op in f.operands:
            name = self.terms.name_of(op.arg, prefer)
            if name is None:
                raise GstlError(f"formula of action {action.name}: the spatial term {op.arg} is "
                                "no declared term (add term/1 and gstl/2 facts for it)",
                                file=self.theory.source)
            windows.append((name, self._role(action, name), op.interval.lo, op.interval.hi))
        links = [(k, link.relation, k + 1,
                  None if link.interval is None else link.interval.lo,
                  None if link.interval is None else link.interval.hi)
                 for k, link in enumerate(f.links)]
        return windows, links

    @staticmethod
    def _role(action: Action, term: str) -> str:
        if term == action.hand_term:
            return "hand"
        if term in action.pre:
            return "pre"
        if term in action.may_add:
            return "effect"
        return "cond"

    def _default_chain(self, action: Action):
        """precondition ⊔ᵒ hand ⊔ᵒ effect, one window per precondition and per added term."""
        windows: list[tuple[str, str, Bound, Bound]] = []
        hand = action.hand_term or f"{action.name}'"
        for t in sorted(action.pre):
            windows.append((t, "pre", Bound.of(f"{t}.lo"), Bound.of(f"{t}.hi")))
        h = len(windows)
        windows.append((hand, "hand", Bound.of("hand.lo"), Bound.of("hand.hi")))
        for t in sorted(action.add - action.pre):
            windows.append((t, "effect", Bound.of(f"{t}.lo"), Bound.of(f"{t}.hi")))
        links = [(i, Allen.OVERLAPS, h, None, None) for i in range(h)]
        links += [(h, Allen.OVERLAPS, j, None, None) for j in range(h + 1, len(windows))]
        return windows, links

    def _bind(self, inst: _Inst, pre: dict[str, _Occ | None], current: dict[str, _Occ]) -> None:
        for w in inst.windows:
            if w.role in ("pre", "cond"):
                w.occ = pre.get(w.term) or current.get(w.term)
                if w.occ is None and w.role == "cond":
                    self.unsupported.append((f"{inst.label} needs {w.term}, which does not hold "
                                             "when its step starts", w.term,
                                             frozenset({inst.label})))
            elif w.role == "effect" and w.term in current and w.term not in inst.deletes:
                w.occ = current[w.term]  # already holds; it persists through the action

    def _overlap(self, inst: _Inst, w1: _Win, w2: _Win) -> None:
        """w1 ⊔ᵒ w2 with one of them the hand term: the overlap's length is the move duration
        (the paper's model) or lies within the learned overlap/4 bounds."""
        L, action = inst.label, inst.action
        pre_side = w2.role == "hand"
        what = (f"precondition {w1.term} overlaps hand term {w2.term}" if pre_side
                else f"hand term {w1.term} overlaps effect {w2.term}")
        bounds = action.overlap_pre if pre_side else action.overlap_effect
        if bounds is not None:
            part = "pre" if pre_side else "effect"
            self._bounded(f"{L}: {what} (overlap({action.name}, {part}, …))", w1.hi - w2.lo,
                          bounds, L)
            return
        assert inst.duration is not None
        self.add(f"{L}: {what} by the move duration of {action.name}",
                 conj(eq(w1.hi - w2.lo, inst.duration)), {L}, kind=Kind.DURATION)

    def _encode_instance(self, inst: _Inst) -> None:
        L = inst.label
        fresh = {id(w.occ) for w in inst.windows
                 if w.occ is not None and (w.occ.source == L)}
        ends_here = {id(w.occ) for w in inst.windows
                     if w.occ is not None and w.occ.ended_by == L}
        for w in inst.windows:
            self.window_ends.append(w.hi)
            self.add(f"{L}: the window [{show_lin(w.lo)}, {show_lin(w.hi)}] of {w.term} is an "
                     "interval", conj(ge(w.hi, w.lo), ge(w.lo, self.origin)), {L},
                     kind=Kind.WINDOW)
            if w.occ is None:
                continue
            if w.role == "hand":
                self.add(f"{L}: hand term {w.term} holds exactly during the action",
                         conj(eq(w.occ.alpha, w.lo), eq(w.occ.beta, w.hi)), {L},
                         kind=Kind.WINDOW)
            else:
                src = {w.occ.source} - {"init"}
                self.add(f"{L}: □ {w.term} throughout its window (occurrence {w.occ.id} "
                         f"from {w.occ.source})",
                         always(w.occ.alpha, w.occ.beta, w.lo, w.hi), {L} | src,
                         kind=Kind.SUPPORT)
        pre = [w for w in inst.windows if w.role == "pre"]
        eff = [w for w in inst.windows if w.role == "effect"]
        for i, rel, j, alo, ahi in inst.links:
            w1, w2 = inst.windows[i], inst.windows[j]
            self.add(f"{L}: window of {w1.term} {rel.value} window of {w2.term} (⊔{rel.value})",
                     conj(*allen_constraints(rel, (w1.lo, w1.hi), (w2.lo, w2.hi), self.tick)), {L},
                     kind=Kind.ALLEN)
            ulo, uhi = until_window(rel, (w1.lo, w1.hi), (w2.lo, w2.hi))
            for b, target in ((alo, ulo), (ahi, uhi)):
                if b is not None:
                    self.add(f"{L}: until window of ⊔{rel.value}",
                             conj(eq(self._lin(_bound_lin(b, inst.params, L)), target)), {L},
                             kind=Kind.ALLEN)
            (s1, e1), (s2, e2) = boundary_points(rel)
            for w, starts, ends in ((w1, s1, e1), (w2, s2, e2)):
                if w.occ is None:
                    continue
                if starts and id(w.occ) in fresh:
                    self.add(f"{L}: {w.term} starts with its window (boundary of ⊔{rel.value}: "
                             f"¬{w.term} just before)",
                             not_at(w.occ.alpha, w.occ.beta, w.lo - self.tick, self.tick), {L},
                             kind=Kind.BOUNDARY)
                if ends and id(w.occ) in ends_here:
                    self.add(f"{L}: {w.term} ends with its window (boundary of ⊔{rel.value}: "
                             f"¬{w.term} just after)",
                             not_at(w.occ.alpha, w.occ.beta, w.hi + self.tick, self.tick), {L},
                             kind=Kind.BOUNDARY)
            if rel is Allen.OVERLAPS and (w1.role == "hand" or w2.role == "hand"):
                self._overlap(inst, w1, w2)
            if w1.role == "hand" and w2.role == "effect":
                self.add(f"{L}: effect {w2.term} lasts ε={show(self.epsilon)} beyond the hand "
                         "term", conj(eq(w2.hi, w1.hi, self.epsilon)), {L}, kind=Kind.MODEL)
        for p in pre:
            for e in eff:
                self.add(f"{L}: effect {e.term} starts after precondition {p.term} ends",
                         conj(ge(e.lo, p.hi, self.tick)), {L}, kind=Kind.MODEL)

    def _agents(self) -> None:
        """φ: one agent's hand terms in step order, each ⊔ᵇ the next."""
        by_agent: dict[str, list[_Inst]] = {}
        for inst in self.insts:
            by_agent.setdefault(inst.agent, []).append(inst)
        for agent, insts in by_agent.items():
            for x, y in zip(insts, insts[1:], strict=False):
                hx = x.windows[self._hand_index(x)]
                hy = y.windows[self._hand_index(y)]
                self.add(f"agent {agent}: {x.label} ⊔ᵇ {y.label} (one hand does one thing at a "
                         "time)", conj(*allen_constraints(Allen.BEFORE, (hx.lo, hx.hi),
                                                          (hy.lo, hy.hi), self.tick)),
                         {x.label, y.label}, kind=Kind.AGENT)

    # ---------------------------------------------------------------- the task ψ

    def task_text(self) -> str:
        return self.task.text()

    def _task(self) -> None:
        """ψ: a witness time in ψ's window at which every goal holds (one of its occurrences
        covers it), each □ condition over its window; the makespan rule when it applies."""
        labels = {i.label for i in self.insts}
        task = self.task
        if (self.deadline is not None and self.deadline_reading is DeadlineReading.MAKESPAN
                and self.window_ends):
            self.add(f"every action completes by the deadline {show(self.deadline)} "
                     "(makespan ≤ deadline)",
                     conj(*(ge(self.deadline, hi) for hi in self.window_ends)), labels,
                     kind=Kind.MAKESPAN)
        if task.goals:
            w = Lin.of(self.var("task.witness"))
            self.goal_var = "task.witness"
            lo = number_of(task.lo)
            window = [ge(w, lo)]
            if self.deadline is not None:
                window.append(ge(self.deadline, w))
            goals = [disj(*(holds_at(o.alpha, o.beta, w) for o in self._occs_of(g)))
                     for g in sorted(task.goals)]
            self.add(f"task ψ = {task.text()}: the goals hold together at one time in "
                     f"[{show(lo)}, {'∞' if self.deadline is None else show(self.deadline)}]",
                     conj(*window, *goals), labels, kind=Kind.PSI)
        for c in task.conditions:
            t1 = max(number_of(c.lo), self.origin)  # ψ is read on the plan's timeline
            t2 = number_of(c.hi)
            if t2 < t1:
                continue
            occs = self._occs_of(c.term)
            f = (disj(*(always(o.alpha, o.beta, Lin.of(t1), Lin.of(t2)) for o in occs))
                 if c.positive else
                 conj(*(always_not(o.alpha, o.beta, Lin.of(t1), Lin.of(t2), self.tick)
                        for o in occs)))
            self.add(f"task ψ: {c.text()} (from the origin {show(self.origin)})", f, labels,
                     kind=Kind.PSI)

    def _occs_of(self, term: str) -> list[_Occ]:
        return [o for o in self.occs if o.term == term and not o.hand]

    # ---------------------------------------------------------------- spatial feedback

    def separation(self, refs: Iterable[str], terms: Iterable[str]) -> Group | None:
        """The spatial checker's conflict (occurrence refs ``occ:<id>`` and ``goal``) as "not
        all of these at once"; None when no timing can separate them."""
        spans: list[tuple[Lin, Lin | None]] = []
        by_id = {o.id: o for o in self.occs}
        labels: set[str] = set()
        for ref in refs:
            if ref == "goal":
                if self.goal_var is None:
                    return None
                spans.append((Lin.of(self.goal_var), Lin.of(self.goal_var)))
                labels |= {i.label for i in self.insts}
            else:
                occ = by_id[ref.removeprefix("occ:")]
                who = {occ.source, occ.ended_by} - {"init", None}
                spans.append((occ.alpha, occ.beta))
                labels |= who  # type: ignore[arg-type]
        return separation(f"spatial: {' and '.join(terms)} cannot hold at the same time "
                          "(no layout)", spans, labels, self.tick)
